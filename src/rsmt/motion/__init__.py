"""Motion core: BVH I/O, quaternions and 6D rotations, skeletons, kinematics, mirroring."""

from rsmt.motion.bvh import BvhFile, motion_into_template, motion_to_bvh, read_bvh, write_bvh
from rsmt.motion.motion import Motion, frame_range
from rsmt.motion.skeleton import Skeleton, fk, global_to_local, ik
from rsmt.motion.spec import BoundSpec, SkeletonSpec, mirror

__all__ = ["BoundSpec", "BvhFile", "Motion", "Skeleton", "SkeletonSpec", "fk", "frame_range", "global_to_local",
           "ik", "mirror", "motion_into_template", "motion_to_bvh", "read_bvh", "write_bvh"]
