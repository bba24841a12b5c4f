"""ribfarm for Blender: exports the scene as RIB (through the ribfarm package's ri) and writes
it to a file or streams it, frame by frame as it is exported, to a coordinator's RIB port,
then follows the job's progress in the Render properties' ribfarm panel."""
import os
import sys

bl_info = {
    "name": "ribfarm",
    "description": "Export the scene as RenderMan RIB, or stream it to a ribfarm render farm",
    "author": "ribfarm",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Render > ribfarm",
    "category": "Render",
}

# The add-on's zip (build_addon.py) carries the ribfarm package next to this file.
_here = os.path.dirname(os.path.abspath(__file__))
if os.path.isdir(os.path.join(_here, "ribfarm")) and _here not in sys.path:
    sys.path.insert(0, _here)

import bpy  # noqa: E402

from . import job_follow, panel  # noqa: E402

_classes = (panel.RibfarmSettings, panel.RIBFARM_OT_export, panel.RIBFARM_PT_panel)


def register():
    for c in _classes:
        bpy.utils.register_class(c)
    bpy.types.Scene.ribfarm = bpy.props.PointerProperty(type=panel.RibfarmSettings)


def unregister():
    job_follow.stop()
    del bpy.types.Scene.ribfarm
    for c in reversed(_classes):
        bpy.utils.unregister_class(c)
