"""RSMT transitions in Blender: pick the last context frame, the target frame and a style clip (a BVH file or another
action), press "Generate Transition", and the frames in between become the generated transition, keyed on the
armature's own bones. It runs the graphs ``rsmt export-onnx`` writes with onnxruntime through ``rsmt.runtime`` (numpy
and onnxruntime; no torch). Install and use: docs/blender.md."""

bl_info = {
    "name": "RSMT transitions",
    "author": "rsmt contributors",
    "version": (0, 1, 0),
    "blender": (4, 2, 0),
    "location": "View3D > Sidebar > RSMT",
    "description": "Real-time stylized motion transitions between two frames of an armature's action",
    "category": "Animation",
}

import bpy  # noqa: E402

from . import operator  # noqa: E402


class RsmtPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    export_path: bpy.props.StringProperty(
        name="Export", subtype="FILE_PATH",
        description="The step graph `rsmt export-onnx --out DIR/rsmt.onnx` wrote (or its folder)")
    python_path: bpy.props.StringProperty(
        name="Python path", subtype="DIR_PATH",
        description="A folder with the rsmt package, numpy and onnxruntime (pip install --target); empty when "
                    "Blender's Python has them")

    def draw(self, context):
        self.layout.prop(self, "export_path")
        self.layout.prop(self, "python_path")


def register():
    bpy.utils.register_class(RsmtPreferences)
    for cls in operator.CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.rsmt = bpy.props.PointerProperty(type=operator.RsmtSettings)


def unregister():
    del bpy.types.Scene.rsmt
    for cls in reversed(operator.CLASSES):
        bpy.utils.unregister_class(cls)
    bpy.utils.unregister_class(RsmtPreferences)
