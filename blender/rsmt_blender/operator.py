"""The operator (RSMT_OT_transition) and the panel (View3D sidebar, tab "RSMT").

The operator reads the armature's action into an rsmt clip (:mod:`rsmt_blender.convert`), runs the transition with
:class:`rsmt.runtime.Runtime` (onnxruntime on the exported graphs; no torch), and writes the generated frames back
as keyframes on the armature's own bones. The joint roles are found as the retargeter finds them
(``rsmt.runtime``'s clip path: :func:`rsmt.data.foreign.load_clip_for`), so any humanoid armature works.
"""

from __future__ import annotations

import os
import sys

import bpy
import numpy as np
from bpy.props import EnumProperty, IntProperty, PointerProperty, StringProperty

from . import convert

ROTATION_PATHS = {"QUATERNION": ("rotation_quaternion", 4), "AXIS_ANGLE": ("rotation_axis_angle", 4)}
MODEL_CONTEXT = 10  # rsmt.data.constants.CONTEXT_FRAMES: the model reads the 10 frames up to the context frame

_RUNTIMES: dict[str, object] = {}


class AddonError(Exception):
    """A one-line problem to report in Blender's report area."""


# --- finding rsmt and the export ---------------------------------------------------------------------------------------
def _prefs():
    addon = bpy.context.preferences.addons.get(__package__)
    return addon.preferences if addon else None


def _python_path() -> str:
    p = _prefs()
    return (getattr(p, "python_path", "") if p else "") or os.environ.get("RSMT_PYTHON_PATH", "")


def _export_path(explicit: str = "") -> str:
    p = _prefs()
    path = explicit or (getattr(p, "export_path", "") if p else "") or os.environ.get("RSMT_EXPORT", "")
    return bpy.path.abspath(path) if path else ""


def add_python_path() -> None:
    for folder in _python_path().split(os.pathsep):
        folder = bpy.path.abspath(folder) if folder else ""
        if folder and os.path.isdir(folder) and folder not in sys.path:
            sys.path.append(folder)


def runtime(explicit: str = ""):
    """The rsmt Runtime on the export the preferences (or $RSMT_EXPORT) name, cached per path."""
    add_python_path()
    try:
        from rsmt.runtime import Runtime
    except ImportError as e:
        raise AddonError(f"rsmt.runtime cannot be imported ({e}); set the add-on's Python path to a folder with rsmt, "
                         f"numpy and onnxruntime (docs/blender.md)") from None
    path = _export_path(explicit)
    if not path:
        raise AddonError("no rsmt export: set the add-on's export path to the folder of `rsmt export-onnx --out "
                         "DIR/rsmt.onnx` (docs/blender.md)")
    if path not in _RUNTIMES:
        _RUNTIMES[path] = Runtime(path, threads=1)
    return _RUNTIMES[path]


# --- reading an action -------------------------------------------------------------------------------------------------
def _fcurves(action, obj=None):
    """The F-curves of ``action`` (Blender 4.4+'s slotted actions: the slot ``obj`` uses, else the first with any)."""
    if not hasattr(action, "layers"):
        return list(action.fcurves)
    slot = None
    ad = getattr(obj, "animation_data", None) if obj is not None else None
    if ad is not None and ad.action == action:
        slot = ad.action_slot
    for layer in action.layers:
        for strip in layer.strips:
            for bag in strip.channelbags:
                if slot is None or bag.slot == slot:
                    return list(bag.fcurves)
    return []


def _bone_path(name: str, prop: str) -> str:
    return f'pose.bones["{bpy.utils.escape_identifier(name)}"].{prop}'


def _curve_table(action, obj):
    return {(fc.data_path, fc.array_index): fc for fc in _fcurves(action, obj)}


def _rotation_prop(pb):
    if pb.rotation_mode in ROTATION_PATHS:
        return ROTATION_PATHS[pb.rotation_mode]
    return "rotation_euler", 3


def _to_quaternion(pb, values):
    from mathutils import Euler, Quaternion

    if pb.rotation_mode == "QUATERNION":
        return Quaternion(values).normalized()
    if pb.rotation_mode == "AXIS_ANGLE":
        return Quaternion(values[1:], values[0])
    return Euler(values, pb.rotation_mode).to_quaternion()


def armature_rest(obj):
    """(names, parents, rest matrices (J, 4, 4), tails (J, 3)) of an armature object, in armature space."""
    bones = list(obj.data.bones)
    names = [b.name for b in bones]
    parents = [names.index(b.parent.name) if b.parent else -1 for b in bones]
    rest = np.array([np.array(b.matrix_local) for b in bones])
    tails = np.array([np.array(b.tail_local) for b in bones])
    return names, parents, rest, tails


def action_basis(obj, action, frames, names):
    """(F, J, 4, 4) pose-bone basis matrices of ``action`` at ``frames`` (its F-curves evaluated; a channel without
    a curve keeps the bone's current value)."""
    table = _curve_table(action, obj)
    F, J = len(frames), len(names)
    loc, rot = np.zeros((F, J, 3)), np.zeros((F, J, 4))
    for j, name in enumerate(names):
        pb = obj.pose.bones[name]
        prop, n = _rotation_prop(pb)
        static_rot, static_loc = list(getattr(pb, prop)), list(pb.location)
        rcurves = [table.get((_bone_path(name, prop), i)) for i in range(n)]
        lcurves = [table.get((_bone_path(name, "location"), i)) for i in range(3)]
        for f, frame in enumerate(frames):
            r = [c.evaluate(frame) if c else static_rot[i] for i, c in enumerate(rcurves)]
            loc[f, j] = [c.evaluate(frame) if c else static_loc[i] for i, c in enumerate(lcurves)]
            rot[f, j] = tuple(_to_quaternion(pb, r))
    return convert.basis_matrices(loc, rot)


def action_range(action) -> tuple[int, int]:
    start, end = action.frame_range
    return int(round(start)), int(round(end))


def scene_fps(scene) -> float:
    return scene.render.fps / scene.render.fps_base


def armature_clip(obj, action, fps, name):
    """(rsmt BvhFile of the armature playing ``action`` from its first to its last frame, first frame, pose
    matrices (F, J, 4, 4), the rest data)."""
    names, parents, rest, tails = armature_rest(obj)
    start, end = action_range(action)
    frames = list(range(start, end + 1))
    pose = convert.pose_matrices(rest, parents, action_basis(obj, action, frames, names))
    axes = convert.axes_of(np.array(obj.matrix_world.to_3x3()))
    clip = convert.to_bvh(names, parents, rest, tails, pose, axes, fps, name)
    return clip, start, pose, (names, parents, rest, axes)


# --- writing keys ------------------------------------------------------------------------------------------------------
def _ensure_curves(obj, action, data_path, n, frame):
    table = _curve_table(action, obj)
    curves = []
    for i in range(n):
        fc = table.get((data_path, i))
        if fc is None:
            obj.keyframe_insert(data_path=data_path, index=i, frame=frame)
            fc = _curve_table(action, obj).get((data_path, i))
            if fc is None:
                raise AddonError(f"cannot key {data_path}[{i}] on {obj.name!r}")
        curves.append(fc)
    return curves


def write_keys(obj, action, name, frames, values, prop, n, after, before):
    """Replace the keys of one bone property strictly between frames ``after`` and ``before`` by ``values``."""
    curves = _ensure_curves(obj, action, _bone_path(name, prop), n, after)
    for i, fc in enumerate(curves):
        points = fc.keyframe_points
        for k in range(len(points) - 1, -1, -1):
            if after < points[k].co[0] < before:
                points.remove(points[k], fast=True)
        for frame, v in zip(frames, values[:, i]):
            points.insert(frame, float(v), options={"FAST"})
        fc.update()


# --- the operator ------------------------------------------------------------------------------------------------------
class RSMT_OT_transition(bpy.types.Operator):
    """Replace the frames between the context frame and the target frame by an RSMT transition in the style clip's
    style"""

    bl_idname = "rsmt.transition"
    bl_label = "Generate Transition"
    bl_options = {"REGISTER", "UNDO"}

    context_frame: IntProperty(name="Last context frame", description="The transition starts after this frame")
    target_frame: IntProperty(name="Target frame", description="The pose the transition reaches at this frame")
    style_path: StringProperty(name="Style BVH", subtype="FILE_PATH", description="A BVH clip of the style")
    style_action: StringProperty(name="Style action", description="Or an action of this armature, by name")
    map_path: StringProperty(name="Joint map", subtype="FILE_PATH",
                             description="Joint roles by hand, as rsmt transition --map MAP.json (docs/retarget.md)")
    export_path: StringProperty(name="Export", subtype="FILE_PATH",
                                description="rsmt export-onnx's output (default: the add-on's preferences)")

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "ARMATURE"

    def execute(self, context):
        add_python_path()
        try:
            from rsmt.errors import RsmtError
        except ImportError as e:
            self.report({"ERROR"}, f"rsmt cannot be imported ({e}); set the add-on's Python path (docs/blender.md)")
            return {"CANCELLED"}
        wm = context.window_manager
        wm.progress_begin(0, 5)
        try:
            self._run(context, wm)
        except AddonError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        except RsmtError as e:
            self.report({"ERROR"}, str(e).splitlines()[0] if str(e) else type(e).__name__)
            return {"CANCELLED"}
        finally:
            wm.progress_end()
        return {"FINISHED"}

    def invoke(self, context, event):
        return self.execute(context)

    def _run(self, context, wm):
        obj = context.active_object
        if obj is None or obj.type != "ARMATURE":
            raise AddonError("select an armature")
        action = obj.animation_data.action if obj.animation_data else None
        if action is None:
            raise AddonError(f"armature {obj.name!r} has no action")
        start, end = action_range(action)
        cf, tf = int(self.context_frame), int(self.target_frame)
        if cf - start + 1 < MODEL_CONTEXT:
            raise AddonError(f"too few context frames: the model needs {MODEL_CONTEXT} frames up to the last context "
                             f"frame {cf}, and action {action.name!r} starts at frame {start}")
        if not cf + 1 < tf <= end:
            raise AddonError(f"the target frame {tf} must come at least 2 frames after the context frame {cf} and "
                             f"within action {action.name!r} (frames {start}..{end})")
        fps = scene_fps(context.scene)
        rt = runtime(self.export_path)
        wm.progress_update(1)
        clip, _, pose, (names, parents, rest, axes) = armature_clip(obj, action, fps, obj.name)
        style = self._style(obj, fps)
        wm.progress_update(2)
        frames = max(1, int(round((tf - cf) * rt.fps / fps)))
        given = None
        if self.map_path:
            from rsmt.motion.humanoid import load_map

            given = load_map(bpy.path.abspath(self.map_path))[0]
        own = None if given else self._as_character(rt, clip)
        if own is not None:  # the export's own character (rsmt export-onnx --character): its retargeters
            style = rt.load_clip(style, "style clip", given)[1]
            result = rt.character_transition(own, cf - start, own, tf - start, frames, style).resample(fps)
            how = f"the export's character ({len(own.skeleton.names)} joints)"
        else:  # any humanoid: the roles found and the retargeters built on this clip, as rsmt transition does
            _, out = rt.transition(clip, cf - start, clip, tf - start, frames, style, given=given)
            _, _, back = rt.load_clip(clip, "context clip", given)
            result = back.to_clip(out, fps) if back is not None else out.resample(fps)
            how = "retargeted on this action" if back is not None else "the model's skeleton"
        wm.progress_update(3)
        first = int(round((MODEL_CONTEXT - 1) * fps / rt.fps))  # the result's row of the context frame
        keyed = list(range(cf + 1, tf))
        rows = [min(first + f - cf, result.num_frames - 1) for f in keyed]
        part = result.slice(0, result.num_frames)
        part = type(part)(part.skeleton, part.rotations[rows], part.root_positions[rows], part.fps, part.meta)
        bones, basis = convert.to_basis(part, names, parents, rest, pose[[f - start for f in keyed]], axes)
        locations, rotations = convert.basis_parts(basis)
        wm.progress_update(4)
        self._write(obj, action, names, bones, locations, rotations, keyed, cf, tf)
        wm.progress_update(5)
        context.scene.frame_set(context.scene.frame_current)
        self.report({"INFO"}, f"RSMT: {len(keyed)} frames generated on {len(bones)} bones of {obj.name!r} ({how})")

    @staticmethod
    def _as_character(rt, clip):
        """The armature's clip as a Motion of the export's character when the export has one and this armature
        is it (the same joints, re-rooted at the same pelvis), else None."""
        ch = rt.character
        if ch is None or ch.skeleton.names[0] not in clip.names:
            return None
        motion = clip.to_motion(root=ch.skeleton.names[0])
        return motion if motion.skeleton.names == ch.skeleton.names else None

    def _style(self, obj, fps):
        if self.style_action:
            action = bpy.data.actions.get(self.style_action)
            if action is None:
                raise AddonError(f"style clip: no action named {self.style_action!r}")
            return armature_clip(obj, action, fps, action.name)[0]
        path = bpy.path.abspath(self.style_path) if self.style_path else ""
        if not path:
            raise AddonError("style clip: give a BVH file or an action")
        if not os.path.isfile(path):
            raise AddonError(f"style clip {path}: no such file")
        return path

    def _write(self, obj, action, names, bones, locations, rotations, frames, cf, tf):
        from mathutils import Quaternion

        for k, j in enumerate(bones):
            name = names[j]
            pb = obj.pose.bones[name]
            prop, n = _rotation_prop(pb)
            qs = [Quaternion(q) for q in rotations[:, k]]
            if pb.rotation_mode == "QUATERNION":
                values = np.array([tuple(q) for q in qs])
            elif pb.rotation_mode == "AXIS_ANGLE":
                values = np.array([(a, *axis) for axis, a in (q.to_axis_angle() for q in qs)])
            else:
                prev = _to_quaternion(pb, list(getattr(pb, prop))).to_euler(pb.rotation_mode)
                values = []
                for q in qs:
                    prev = q.to_euler(pb.rotation_mode, prev)
                    values.append(tuple(prev))
                values = np.array(values)
            write_keys(obj, action, name, frames, values, prop, n, cf, tf)
            if k == 0:  # the result's root (the pelvis) moves; the other bones keep their bone vectors
                write_keys(obj, action, name, frames, locations[:, k], "location", 3, cf, tf)


# --- the panel ---------------------------------------------------------------------------------------------------------
class RsmtSettings(bpy.types.PropertyGroup):
    context_frame: IntProperty(name="Last context frame", default=30, description="The transition starts after it")
    target_frame: IntProperty(name="Target frame", default=60, description="The pose reached at this frame")
    style_kind: EnumProperty(name="Style from", items=[("FILE", "BVH file", "A BVH clip of the style"),
                                                       ("ACTION", "Action", "Another action of this armature")])
    style_path: StringProperty(name="Style BVH", subtype="FILE_PATH")
    style_action: PointerProperty(name="Style action", type=bpy.types.Action)
    map_path: StringProperty(name="Joint map", subtype="FILE_PATH",
                             description="Optional: joint roles by hand (a JSON file, as rsmt transition --map)")


class RSMT_PT_panel(bpy.types.Panel):
    bl_label = "RSMT Transition"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "RSMT"

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.type == "ARMATURE"

    def draw(self, context):
        s = context.scene.rsmt
        col = self.layout.column()
        col.prop(s, "context_frame")
        col.prop(s, "target_frame")
        col.prop(s, "style_kind", expand=True)
        col.prop(s, "style_path" if s.style_kind == "FILE" else "style_action")
        col.prop(s, "map_path")
        op = col.operator(RSMT_OT_transition.bl_idname)
        op.context_frame, op.target_frame, op.map_path = s.context_frame, s.target_frame, s.map_path
        if s.style_kind == "FILE":
            op.style_path = s.style_path
        else:
            op.style_action = s.style_action.name if s.style_action else ""


CLASSES = (RsmtSettings, RSMT_OT_transition, RSMT_PT_panel)
