"""Run inside Blender (blender -b --factory-startup --python blender_scene.py -- SETTINGS.json):
installs the add-on from its zip, builds the test scene (a plane, a cube on it, a subdivided
sphere, a low sun, a camera moving over 4 frames), exports it with the add-on's operator as
SETTINGS says ("stream" to a RIB port and follow the job, or "write" with motion blur and
deforming, rotating objects), and writes where Blender's own camera projects the points the
test looks at, each frame, to SETTINGS' "expect" file."""
import json
import math
import sys

import bpy
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

WIDTH, HEIGHT = 160, 120
SUN_DIRECTION = Vector((1, 0, -0.5)).normalized()  # where the sun's light travels
CUBE_CENTRE = Vector((0, 0, 1))
SPHERE_CENTRE = Vector((0.5, -3.5, 1))  # in front of the cube, not behind it
# On the plane: behind the cube from the sun (the ray to the sun passes the cube's centre),
# and a point as far from the cube that the sun sees.
SHADOWED = CUBE_CENTRE + SUN_DIRECTION * (-CUBE_CENTRE.z / SUN_DIRECTION.z)
OPEN = SHADOWED + Vector((0, -1.8, 0))


def material(name, colour, metallic=0.0, roughness=0.5):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*colour, 1)
    bsdf.inputs["Metallic"].default_value = metallic
    bsdf.inputs["Roughness"].default_value = roughness
    return m


def build_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = WIDTH, HEIGHT, 100
    scene.frame_start, scene.frame_end = 1, 4
    world = bpy.data.worlds.new("World")
    world.color = (0.15, 0.15, 0.15)
    scene.world = world

    bpy.ops.mesh.primitive_plane_add(size=10, location=(0, 0, 0))
    bpy.context.object.data.materials.append(material("floor", (0.8, 0.8, 0.8), roughness=1.0))
    bpy.context.object.name = "plane"
    bpy.ops.mesh.primitive_cube_add(size=2, location=CUBE_CENTRE)
    bpy.context.object.data.materials.append(material("blue", (0.1, 0.2, 0.9)))
    bpy.context.object.name = "cube"
    bpy.ops.mesh.primitive_uv_sphere_add(radius=1, location=SPHERE_CENTRE)
    sphere = bpy.context.object
    sphere.name = "sphere"
    sphere.data.materials.append(material("red", (0.9, 0.1, 0.05), metallic=0.0, roughness=0.3))
    bpy.ops.object.shade_smooth()
    sphere.modifiers.new("subdivision", "SUBSURF")

    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    sun.data.energy = 1.0
    sun.rotation_euler = SUN_DIRECTION.to_track_quat("-Z", "Y").to_euler()
    scene.collection.objects.link(sun)

    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    scene.camera = camera
    target = bpy.data.objects.new("target", None)
    target.location = (0.5, -1.5, 0.5)
    scene.collection.objects.link(target)
    track = camera.constraints.new("TRACK_TO")
    track.target, track.track_axis, track.up_axis = target, "TRACK_NEGATIVE_Z", "UP_Y"
    for frame, location in ((1, (7, -9, 6)), (4, (11, -3, 6))):
        camera.location = location
        camera.keyframe_insert("location", frame=frame)
    for fcurve in camera.animation_data.action.fcurves:
        for point in fcurve.keyframe_points:
            point.interpolation = "LINEAR"
    return scene


def add_the_rest(scene):
    """What the written scene has besides: motion blur with object motion (the sphere turns)
    and a deforming mesh (a wave runs over the plane), depth of field, point, spot and area
    lights, and vertex colours and a second material on the cube (which has UVs)."""
    scene.render.use_motion_blur = True
    scene.render.motion_blur_shutter = 0.5
    sphere = scene.objects["sphere"]
    for frame, angle in ((1, 0), (4, math.pi)):
        sphere.rotation_euler = (0, 0, angle)
        sphere.keyframe_insert("rotation_euler", frame=frame)
    plane = scene.objects["plane"]
    bpy.context.view_layer.objects.active = plane
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.subdivide(number_cuts=8)
    bpy.ops.object.mode_set(mode="OBJECT")
    wave = plane.modifiers.new("wave", "WAVE")
    wave.height, wave.width, wave.speed = 0.1, 1.0, 0.5
    camera = scene.camera.data
    camera.dof.use_dof, camera.dof.aperture_fstop, camera.dof.focus_object = True, 2.8, scene.objects["cube"]
    for kind, location in (("POINT", (-2, -2, 3)), ("SPOT", (3, -3, 4)), ("AREA", (0, 3, 4))):
        light = bpy.data.objects.new(kind.lower(), bpy.data.lights.new(kind.lower(), kind))
        light.data.energy = 50
        light.location = location
        light.rotation_euler = (Vector((0, 0, 0)) - Vector(location)).to_track_quat("-Z", "Y").to_euler()
        scene.collection.objects.link(light)
    cube = scene.objects["cube"].data
    cube.materials.append(material("gold", (0.9, 0.7, 0.2), metallic=1.0))
    cube.polygons[0].material_index = 1  # one face of another material
    colours = cube.color_attributes.new("paint", "FLOAT_COLOR", "CORNER")
    for k, value in enumerate(colours.data):
        value.color = (k % 2, 0.5, 1 - k % 2, 1)
    cube.color_attributes.active_color = colours


def pixel(scene, point):
    v = world_to_camera_view(scene, scene.camera, Vector(point))
    return [v.x * WIDTH, (1 - v.y) * HEIGHT]


def expectations(scene):
    out = {}
    for frame in range(scene.frame_start, scene.frame_end + 1):
        scene.frame_set(frame)
        out[frame] = {"cube": pixel(scene, CUBE_CENTRE), "sphere": pixel(scene, SPHERE_CENTRE),
                      "shadowed": pixel(scene, SHADOWED), "open": pixel(scene, OPEN)}
    return out


def main():
    global WIDTH, HEIGHT
    settings = json.load(open(sys.argv[sys.argv.index("--") + 1]))
    WIDTH, HEIGHT = settings.get("resolution", (WIDTH, HEIGHT))
    scene = build_scene()  # factory settings first: they turn add-ons off
    bpy.ops.preferences.addon_install(filepath=settings["addon"])
    bpy.ops.preferences.addon_enable(module="ribfarm_blender")
    if settings["mode"] == "write":
        add_the_rest(scene)
    ribfarm = scene.ribfarm
    ribfarm.mode = settings["mode"].upper()
    ribfarm.image = settings["image"]
    ribfarm.pixel_samples = settings.get("pixel_samples", 2)
    for key in ("rib_path", "rib_port", "coordinator", "coordinator_key", "key"):
        if key in settings:
            setattr(ribfarm, key, settings[key])
    result = bpy.ops.ribfarm.export()
    json.dump({"result": sorted(result), "status": ribfarm.status, "job": ribfarm.job,
               "progress": ribfarm.progress, "frames": expectations(scene)}, open(settings["expect"], "w"))


try:
    main()
except Exception:
    import traceback

    traceback.print_exc()
    sys.exit(1)
