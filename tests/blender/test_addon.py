"""The Blender add-on (blender/rsmt_blender) headless, with bpy from PyPI: `make test-blender` (its own venv,
.venv-blender; not in `make test`, which ignores this folder; in `make test-all`).

A BVH imported with Blender's own importer, the add-on registered, the operator run; the F-curves are read back
through Blender's evaluation (frame_set, pose_bone.head) and checked against rsmt.runtime's transition on the same
file: positions within a stated bound, the feet on the ground, the target reached, torch never imported.
$RSMT_EXPORT names the export (`rsmt export-onnx --out build/blender-export/rsmt.onnx`, which the make target runs).
"""

import os
import sys
from pathlib import Path

import numpy as np
import pytest

bpy = pytest.importorskip("bpy")

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
EXPORT = str(Path(os.environ.get("RSMT_EXPORT", ROOT / "build" / "blender-export" / "rsmt.onnx")).resolve())
# `rsmt export-onnx --character tests/data/mixamo/idle.bvh`: the export's own character path
CHARACTER = str(Path(os.environ.get("RSMT_CHARACTER_EXPORT",
                                    ROOT / "build" / "blender-character" / "rsmt.onnx")).resolve())
MIXAMO = DATA / "mixamo" / "idle.bvh"
BANDAI = DATA / "bandai" / "dataset-2_walk_normal_001.bvh"
ELDERLY = DATA / "bandai" / "dataset-2_walk_elderly_001.bvh"
SHOTS = os.environ.get("RSMT_BLENDER_SHOTS")  # a folder: write the screenshot there (docs/blender.md)

# Blender's keys and rest matrices are float32; the runtime's reference reads the file in float64. Measured on these
# clips: 4e-4 cm (Mixamo) and 6e-4 cm (Bandai), the largest over every joint of every generated frame
BOUND_CM = 0.01


@pytest.fixture(scope="module", autouse=True)
def addon():
    if not Path(EXPORT).exists():
        pytest.skip(f"no export at {EXPORT}: run `make test-blender` (it exports one)")
    assert "torch" not in sys.modules
    os.environ["RSMT_EXPORT"] = EXPORT
    sys.path.insert(0, str(ROOT / "blender"))
    import addon_utils

    bpy.ops.wm.read_factory_settings(use_empty=True)
    addon_utils.enable("io_anim_bvh")
    import rsmt_blender

    rsmt_blender.register()
    yield rsmt_blender
    rsmt_blender.unregister()


def imported(path, rotate_mode="NATIVE"):
    """The armature Blender's BVH importer makes of ``path`` (the scene at the file's rate, its frames from 1; the
    bones' rotations as Euler angles in the file's order, or ``rotate_mode``)."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    bpy.ops.import_anim.bvh(filepath=str(path), update_scene_fps=True, update_scene_duration=True,
                            rotate_mode=rotate_mode)
    obj = bpy.context.active_object
    assert obj.type == "ARMATURE"
    return obj


def world_positions(obj, frames):
    """(F, J, 3) the bones' heads at ``frames`` as Blender evaluates the action, in the file's Y-up axes and units."""
    from rsmt_blender import convert

    A = convert.axes_of(np.array(obj.matrix_world.to_3x3()))
    out = []
    for f in frames:
        bpy.context.scene.frame_set(f)
        out.append([np.array(pb.head) for pb in obj.pose.bones])
    return np.array(out) @ A.T


def reference(path, context_frame, target_frame, frames, style):
    """rsmt.runtime's transition on the file itself: world positions by joint name (10 context + generated rows)."""
    from rsmt.runtime import Runtime

    bvh, _ = Runtime(EXPORT, threads=1).transition(path, context_frame, path, target_frame, frames, style)
    names = list(bvh.names)
    root = next(n for n in names if n.endswith("Hips")) if "joint_Root" in names else None
    motion = bvh.to_motion(root=root)
    return motion.skeleton.names, motion.positions()


@pytest.mark.parametrize("clip,cf,tf,style,mode", [(MIXAMO, 30, 60, ELDERLY, "NATIVE"),
                                                  (BANDAI, 120, 150, ELDERLY, "NATIVE"),
                                                  (MIXAMO, 30, 60, ELDERLY, "QUATERNION"),
                                                  (MIXAMO, 30, 60, ELDERLY, "TURNED")],
                         ids=["mixamo", "bandai", "mixamo-quaternion", "mixamo-turned-object"])
def test_operator_keys_the_runtimes_transition(clip, cf, tf, style, mode):
    obj = imported(clip, "NATIVE" if mode == "TURNED" else mode)
    if mode == "TURNED":  # the armature object turned and moved: the add-on reads its bones in their own space
        obj.rotation_euler, obj.location = (0.0, 0.0, 1.2), (80.0, -30.0, 5.0)
        bpy.context.view_layer.update()
    action = obj.animation_data.action
    start = int(action.frame_range[0])
    before = world_positions(obj, range(start, int(action.frame_range[1]) + 1))
    r = bpy.ops.rsmt.transition(context_frame=cf, target_frame=tf, style_path=str(style))
    assert r == {"FINISHED"}
    # the keys: one per generated frame on the pelvis's rotation, none left between them
    hips = next(pb for pb in obj.pose.bones if pb.name.endswith("Hips"))
    from rsmt_blender.operator import _bone_path, _fcurves

    keyed = {fc.data_path for fc in _fcurves(action, obj)}
    path = _bone_path(hips.name, "rotation_quaternion" if mode == "QUATERNION" else "rotation_euler")
    assert path in keyed
    curve = next(fc for fc in _fcurves(action, obj) if fc.data_path == path and fc.array_index == 0)
    between = sorted(k.co[0] for k in curve.keyframe_points if cf < k.co[0] < tf)
    assert between == list(range(cf + 1, tf))
    after = world_positions(obj, range(start, int(action.frame_range[1]) + 1))
    names = [pb.name for pb in obj.pose.bones]
    # frames outside the transition are untouched
    outside = [f - start for f in range(start, int(action.frame_range[1]) + 1) if not cf < f < tf]
    assert np.abs(after[outside] - before[outside]).max() < 1e-4
    # the generated frames are the runtime's on the same file (frames of the file: scene frame - start)
    ref_names, ref = reference(clip, cf - start, tf - start, tf - cf, style)
    cols = [names.index(n) for n in ref_names]
    got = after[[f - start for f in range(cf + 1, tf)]][:, cols]
    want = ref[10:10 + tf - cf - 1]
    if mode == "TURNED":  # the add-on's clip is the file's turned by the object's yaw: so is the runtime's result
        from rsmt_blender import convert

        turn = convert.axes_of(np.array(obj.matrix_world.to_3x3())) @ convert.Z_UP_TO_Y_UP.T
        want = want @ turn.T
    err = np.abs(got - want).max()
    print(f"{clip.name}: largest difference from rsmt.runtime {err:.2e} (file units)")
    assert err < BOUND_CM
    # the feet stay on the context's ground: the lowest joint of every generated frame within 2 cm below and 3 cm
    # above the context's lowest
    ground = before[: cf - start + 1, :, 1].min()
    lowest = after[[f - start for f in range(cf + 1, tf)], :, 1].min(axis=1)
    assert np.all(lowest > ground - 2.0) and np.all(lowest < ground + 3.0), (ground, lowest)
    # the target reached: the last keyed frame (tf - 1) is one step from the target pose at tf (the pelvis within
    # 6 cm, about a walking step per frame at 30 fps; the joints within 12 cm on average). Measured: pelvis 2.9 cm,
    # mean 9.9 cm (Mixamo: its fingers, which the model lacks, land up to 21 cm off) and pelvis 5.3 cm, mean 3.5 cm
    # (Bandai)
    last, target = after[tf - 1 - start], after[tf - start]
    pelvis = names.index(hips.name)
    assert np.linalg.norm(last[pelvis] - target[pelvis]) < 6.0
    assert np.linalg.norm(last - target, axis=-1).mean() < 12.0
    assert "torch" not in sys.modules
    if SHOTS and clip == MIXAMO and mode == "NATIVE":
        screenshot(obj, cf, tf, Path(SHOTS) / "blender_transition.png")


def test_the_exports_character():
    """An export made for this character (--character idle.bvh): the operator takes the runtime's character path
    (Runtime.character_transition, the export's retargeters), and its keys are that path's result on the file."""
    if not Path(CHARACTER).exists():
        pytest.skip(f"no character export at {CHARACTER}: run `make test-blender`")
    from rsmt.motion.bvh import read_bvh
    from rsmt.runtime import Runtime

    obj = imported(MIXAMO)
    cf, tf = 30, 60
    r = bpy.ops.rsmt.transition(context_frame=cf, target_frame=tf, style_path=str(ELDERLY), export_path=CHARACTER)
    assert r == {"FINISHED"}
    after = world_positions(obj, range(cf + 1, tf))
    rt = Runtime(CHARACTER, threads=1)
    own = read_bvh(MIXAMO).to_motion(root=rt.character.skeleton.names[0])
    want = rt.character_transition(own, cf - 1, own, tf - 1, tf - cf, rt.load_clip(ELDERLY, "style clip")[1])
    names = [pb.name for pb in obj.pose.bones]
    got = after[:, [names.index(n) for n in want.skeleton.names]]
    err = np.abs(got - want.positions()[10:10 + tf - cf - 1]).max()
    print(f"character path: largest difference from Runtime.character_transition {err:.2e} cm")
    assert err < BOUND_CM
    assert "torch" not in sys.modules


def test_a_scene_at_24_fps():
    """The importer without "Update Scene FPS": the file's frames played at Blender's default 24 fps. The add-on
    reads the action at the scene's rate (resampled to the model's 30 and back): a key on every frame between, the
    feet on the ground, and the pelvis moving on smoothly into the target (measured: 3.4 cm into the target, steps of
    0.5 to 3.5 cm between the generated frames)."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    bpy.context.scene.render.fps, bpy.context.scene.render.fps_base = 24, 1.0
    bpy.ops.import_anim.bvh(filepath=str(MIXAMO))
    obj = bpy.context.active_object
    assert bpy.context.scene.render.fps == 24
    before = world_positions(obj, range(1, 70))
    assert bpy.ops.rsmt.transition(context_frame=30, target_frame=54, style_path=str(ELDERLY)) == {"FINISHED"}
    from rsmt_blender.operator import _bone_path, _fcurves

    path = _bone_path("mixamorig:Hips", "rotation_euler")
    curve = next(fc for fc in _fcurves(obj.animation_data.action, obj) if fc.data_path == path)
    assert sorted(k.co[0] for k in curve.keyframe_points if 30 < k.co[0] < 54) == list(range(31, 54))
    after = world_positions(obj, range(1, 70))
    ground = before[:30, :, 1].min()
    lowest = after[30:53, :, 1].min(axis=1)
    assert np.all(lowest > ground - 2.0) and np.all(lowest < ground + 3.0), (ground, lowest)
    hips = [pb.name for pb in obj.pose.bones].index("mixamorig:Hips")
    steps = np.linalg.norm(np.diff(after[29:54, hips], axis=0), axis=-1)  # frames 30 (context) .. 54 (target)
    assert steps.max() < 6.0, steps


def test_too_few_context_frames():
    obj = imported(MIXAMO)
    with pytest.raises(RuntimeError, match="too few context frames: the model needs 10"):
        bpy.ops.rsmt.transition(context_frame=5, target_frame=40, style_path=str(ELDERLY))
    assert len(obj.animation_data.action.frame_range) == 2


def test_bad_style_clip(tmp_path):
    obj = imported(MIXAMO)
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT Hips\n{\n")
    with pytest.raises(RuntimeError, match="bad.bvh"):
        bpy.ops.rsmt.transition(context_frame=30, target_frame=60, style_path=str(bad))
    with pytest.raises(RuntimeError, match="no such file"):
        bpy.ops.rsmt.transition(context_frame=30, target_frame=60, style_path=str(tmp_path / "none.bvh"))
    # another action as the style clip: the Mixamo idle is 69 frames, the style needs 4 s
    with pytest.raises(RuntimeError, match="style clip has .* frames"):
        bpy.ops.rsmt.transition(context_frame=30, target_frame=60, style_action=obj.animation_data.action.name)


def test_joint_map(tmp_path):
    """A joint map file (as rsmt transition --map) gives roles by hand; a missing one is a one-line error."""
    obj = imported(MIXAMO)
    given = tmp_path / "map.json"
    given.write_text('{"source": {"hips": "mixamorig:Hips", "left_knee": "mixamorig:LeftLeg"}}')
    r = bpy.ops.rsmt.transition(context_frame=30, target_frame=60, style_path=str(ELDERLY), map_path=str(given))
    assert r == {"FINISHED"}
    with pytest.raises(RuntimeError, match="no such joint map file"):
        bpy.ops.rsmt.transition(context_frame=30, target_frame=60, style_path=str(ELDERLY),
                                map_path=str(tmp_path / "none.json"))
    assert obj.animation_data.action is not None


def test_non_humanoid_armature():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    bpy.ops.object.armature_add()
    obj = bpy.context.active_object
    bpy.ops.object.mode_set(mode="EDIT")
    tail = obj.data.edit_bones[0]
    for i in range(2):
        b = obj.data.edit_bones.new(f"link{i}")
        b.head, b.tail, b.parent = tail.tail, tail.tail + tail.vector, tail
        tail = b
    bpy.ops.object.mode_set(mode="OBJECT")
    for f in range(1, 41):
        obj.pose.bones[0].rotation_quaternion = (1.0, 0.0, 0.0, 0.01 * f)
        obj.pose.bones[0].keyframe_insert("rotation_quaternion", frame=f)
    with pytest.raises(RuntimeError, match="humanoid|pelvis|role"):
        bpy.ops.rsmt.transition(context_frame=20, target_frame=35, style_path=str(ELDERLY))


def screenshot(obj, cf, tf, out, poses=7):
    """A Workbench render of the armature's bones as sticks at frames from the context frame (grey) through the
    generated ones (orange) to the target (blue), side by side (docs/blender_transition.png)."""
    scene = bpy.context.scene
    frames = np.linspace(cf, tf, poses).round().astype(int)
    world = np.array(obj.matrix_world)
    height, low, high = 0.0, np.inf, -np.inf
    for k, f in enumerate(frames):
        scene.frame_set(int(f))
        curve = bpy.data.curves.new(f"pose{f}", "CURVE")
        curve.dimensions, curve.bevel_depth = "3D", 0.012
        heads = []
        for pb in obj.pose.bones:
            head = (world @ np.append(np.array(pb.head), 1.0))[:3]
            tail = (world @ np.append(np.array(pb.tail), 1.0))[:3]
            heads.append(head)
            spline = curve.splines.new("POLY")
            spline.points.add(1)
            for point, v in zip(spline.points, (head, tail)):
                point.co = (*v, 1.0)
        heads = np.array(heads)
        height = max(height, heads[:, 2].max() - heads[:, 2].min())
        low, high = min(low, heads[:, 2].min()), max(high, heads[:, 2].max())
        curve.bevel_depth = 0.012 * height
        shown = bpy.data.objects.new(f"pose{f}", curve)
        scene.collection.objects.link(shown)
        centre = heads.mean(axis=0)
        shown.location = (k * 0.45 * height - centre[0], -centre[1], 0.0)
        shown.color = (0.45, 0.45, 0.45, 1) if f == cf else (0.2, 0.45, 0.9, 1) if f == tf else (0.95, 0.5, 0.1, 1)
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    cam.data.type, cam.data.ortho_scale = "ORTHO", 0.48 * height * poses
    cam.data.clip_end = 100 * height
    cam.location = (0.45 * height * (poses - 1) / 2, -10 * height, (low + high) / 2)
    cam.rotation_euler = (np.pi / 2, 0.0, 0.0)
    scene.camera = cam
    obj.hide_render = True
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.color_type = "OBJECT"
    scene.world = bpy.data.worlds.new("background")
    scene.world.color = (0.9, 0.9, 0.9)
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 720, 250, 100
    scene.render.image_settings.color_mode = "RGB"
    scene.render.image_settings.compression = 100
    scene.render.filepath = str(out)
    bpy.ops.render.render(write_still=True)


ZIP_SCRIPT = """
import os, sys
import bpy
import addon_utils
bpy.ops.preferences.addon_install(filepath=sys.argv[1])
addon_utils.enable("rsmt_blender", default_set=True)
prefs = bpy.context.preferences.addons["rsmt_blender"].preferences
prefs.export_path = sys.argv[2]
import rsmt_blender
print("FROM", rsmt_blender.__file__)
addon_utils.enable("io_anim_bvh")
bpy.ops.import_anim.bvh(filepath=sys.argv[3], update_scene_fps=True)
print("RESULT", bpy.ops.rsmt.transition(context_frame=30, target_frame=60, style_path=sys.argv[4]))
"""


def test_the_zip_installs_and_reads_its_preferences(tmp_path):
    """dist/rsmt_blender.zip (make blender-addon) installed as a user would (Preferences > Add-ons > Install from
    Disk), in a fresh Blender whose user folders are temporary; the export comes from the add-on's preferences."""
    import subprocess

    zipped = ROOT / "dist" / "rsmt_blender.zip"
    if not zipped.exists():
        pytest.skip("no dist/rsmt_blender.zip: run `make blender-addon`")
    env = {**os.environ, "BLENDER_USER_SCRIPTS": str(tmp_path / "scripts"),
           "BLENDER_USER_CONFIG": str(tmp_path / "config")}
    env.pop("RSMT_EXPORT", None)
    run = subprocess.run([sys.executable, "-c", ZIP_SCRIPT, str(zipped), EXPORT, str(MIXAMO), str(ELDERLY)],
                         env=env, capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert f"FROM {tmp_path / 'scripts' / 'addons' / 'rsmt_blender'}" in run.stdout, run.stdout + run.stderr
    assert "RESULT {'FINISHED'}" in run.stdout, run.stdout + run.stderr
