"""The ribfarm panel of the Render properties: where the RIB goes (a file, or a coordinator's
RIB port and the key files to follow the job with), the export button, and the job's
progress."""
import os

import bpy

from . import job_follow, scene_export


class RibfarmSettings(bpy.types.PropertyGroup):
    mode: bpy.props.EnumProperty(
        name="Send", items=[("WRITE", "Write RIB", "write the RIB to a file"),
                            ("STREAM", "Stream to farm", "stream the RIB to a coordinator's RIB port as it is exported")],
        default="STREAM")
    rib_path: bpy.props.StringProperty(name="RIB file", subtype="FILE_PATH", default="//scene.rib")
    rib_host: bpy.props.StringProperty(name="RIB host", default="127.0.0.1",
                                       description="the coordinator's host (ribfarm-coordinator --rib-port)")
    rib_port: bpy.props.IntProperty(name="RIB port", default=7371, min=1, max=65535)
    token_file: bpy.props.StringProperty(name="Token file", subtype="FILE_PATH",
                                         description="the RIB port's token (--rib-token-file), from outside its networks")
    coordinator: bpy.props.StringProperty(name="Coordinator", default="tcp://127.0.0.1:7370",
                                          description="the coordinator's endpoint (--listen), to follow the job")
    coordinator_key: bpy.props.StringProperty(name="Coordinator key", subtype="FILE_PATH",
                                              description="the coordinator's CURVE public key file (coordinator.pub)")
    key: bpy.props.StringProperty(name="Key", subtype="FILE_PATH",
                                  description="this client's CURVE secret key file (ribfarm keygen)")
    image: bpy.props.StringProperty(name="Frames", default="{scene}.{frame}.tif",
                                    description="the frames' names ({scene}: the scene's, {frame}: its number)")
    pixel_samples: bpy.props.IntProperty(name="Pixel samples", default=4, min=1, max=64)
    progress: bpy.props.FloatProperty(name="Progress", subtype="PERCENTAGE", min=0, max=100, default=0)
    status: bpy.props.StringProperty(name="Status", default="")
    job: bpy.props.IntProperty(name="Job", default=0)


def export_settings(scene, settings):
    image = settings.image.replace("{scene}", bpy.path.clean_name(scene.name))
    texture_dir = None
    if settings.mode == "WRITE":
        texture_dir = os.path.join(os.path.dirname(bpy.path.abspath(settings.rib_path)), "textures")
    return scene_export.ExportSettings(image=image, texture_dir=texture_dir, pixel_samples=settings.pixel_samples)


def read_token(settings):
    if not settings.token_file:
        return None
    with open(bpy.path.abspath(settings.token_file)) as f:
        return f.readline().strip()


class RIBFARM_OT_export(bpy.types.Operator):
    """Export the scene's frames as RIB: write them, or stream them to the farm and follow the job"""

    bl_idname = "ribfarm.export"
    bl_label = "Export to ribfarm"

    def execute(self, context):
        from ribfarm import RibFarmError
        from ribfarm.rib_output import job_of_answer

        scene = context.scene
        settings = scene.ribfarm
        frames = scene_export.frames(scene)
        wm = context.window_manager
        wm.progress_begin(0, len(frames))

        def on_frame(frame):
            done = frame - frames.start + 1
            wm.progress_update(done)
            settings.progress = 100.0 * done / len(frames)
            settings.status = f"exported frame {frame} ({done}/{len(frames)})"

        try:
            if settings.mode == "WRITE":
                target = bpy.path.abspath(settings.rib_path)
            else:
                target = f"ribfarm://{settings.rib_host}:{settings.rib_port}"
            answer = scene_export.export(scene, target, export_settings(scene, settings), token=read_token(settings),
                                         on_frame=on_frame)
        except (RibFarmError, OSError) as e:
            settings.status = str(e)
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        finally:
            wm.progress_end()
        if settings.mode == "WRITE":
            settings.status = f"wrote {target}"
            self.report({"INFO"}, settings.status)
            return {"FINISHED"}
        settings.status = answer
        try:
            final = job_follow.follow(scene, job_of_answer(answer))
        except RibFarmError as e:
            settings.status = f"{answer}; following it: {e}"
            self.report({"WARNING"}, settings.status)
            return {"FINISHED"}
        if final is not None and final.state != "done":
            self.report({"ERROR"}, settings.status)
            return {"CANCELLED"}
        return {"FINISHED"}


class RIBFARM_PT_panel(bpy.types.Panel):
    bl_label = "ribfarm"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"

    def draw(self, context):
        settings = context.scene.ribfarm
        layout = self.layout
        layout.prop(settings, "mode", expand=True)
        if settings.mode == "WRITE":
            layout.prop(settings, "rib_path")
        else:
            row = layout.row()
            row.prop(settings, "rib_host")
            row.prop(settings, "rib_port")
            layout.prop(settings, "token_file")
            layout.prop(settings, "coordinator")
            layout.prop(settings, "coordinator_key")
            layout.prop(settings, "key")
        layout.prop(settings, "image")
        layout.prop(settings, "pixel_samples")
        layout.operator(RIBFARM_OT_export.bl_idname, icon="RENDER_ANIMATION")
        row = layout.row()
        row.enabled = False
        row.prop(settings, "progress", slider=True, text=settings.status or "Progress")
