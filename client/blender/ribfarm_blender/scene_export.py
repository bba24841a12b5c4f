"""A Blender scene as RIB through ribfarm.ri, one frame at a time: the camera (perspective or
orthographic, depth of field), point, sun, spot and area lights, meshes with their modifiers
applied (PointsPolygons, or SubdivisionMesh where a Subdivision Surface modifier comes last)
with normals, UVs and vertex colours, materials mapped to the standard shaders, and, when
motion blur is on, object and deforming-mesh motion as motion blocks over the shutter.

Blender's space is right-handed with Z up and its camera looks down its -Z; RenderMan's
camera looks down +Z, so the camera transform flips Z (Scale 1 1 -1) before the inverse of
the camera's world matrix. Blender's matrices act on column vectors, RIB's on rows: a
matrix goes to RIB transposed."""
import math
import os
import shutil

import bpy
from mathutils import Vector

from ribfarm import ri

IMAGE_EXTENSIONS = (".tif", ".tiff", ".png", ".jpg", ".jpeg", ".exr", ".tx", ".tex")


def rib_matrix(m):
    return [m[row][col] for col in range(4) for row in range(4)]


class ExportSettings:
    """What an export writes: `image` is the Display name of a frame ("{frame}" in it becomes
    the frame number, 4 digits); `texture_dir` where image textures are copied (None: not at
    all, as a stream cannot carry files)."""

    def __init__(self, image="frame.{frame}.tif", texture_dir=None, pixel_samples=4, shading_rate=1.0):
        self.image = image
        self.texture_dir = texture_dir
        self.pixel_samples = pixel_samples
        self.shading_rate = shading_rate


def shutter(scene):
    return scene.render.motion_blur_shutter if scene.render.use_motion_blur else 0.0


def at_time(scene, frame, offset):
    """Sets the scene to `frame` + `offset` (a fraction of a frame at most a few frames)."""
    whole = math.floor(offset)
    scene.frame_set(frame + whole, subframe=offset - whole)


# ---- the camera --------------------------------------------------------------------------------

def write_camera(scene, frame, settings, camera_matrices):
    cam = scene.camera
    data = cam.data
    render = scene.render
    width = int(render.resolution_x * render.resolution_percentage / 100)
    height = int(render.resolution_y * render.resolution_percentage / 100)
    aspect = width * render.pixel_aspect_x / (height * render.pixel_aspect_y)
    ri.Format(width, height, render.pixel_aspect_x / render.pixel_aspect_y)
    ri.PixelSamples(settings.pixel_samples, settings.pixel_samples)
    ri.ShadingRate(settings.shading_rate)
    ri.Display(settings.image.replace("{frame}", "%04d" % frame), ri.RI_FILE, ri.RI_RGBA)
    # Blender's sensor fit: the angle spans the wider side (AUTO) or the side it names.
    horizontal = data.sensor_fit == "HORIZONTAL" or (data.sensor_fit == "AUTO" and aspect >= 1)
    if data.type == "ORTHO":
        half = data.ortho_scale / 2
        ri.Projection(ri.RI_ORTHOGRAPHIC)
        w, h = (half, half / aspect) if horizontal else (half * aspect, half)
        ri.ScreenWindow(-w, w, -h, h)
    else:
        tan_half = math.tan(data.angle / 2)
        # RIB's fov spans the shorter side of the image.
        if horizontal:
            tan_short = tan_half / aspect if aspect >= 1 else tan_half
            w, h = (tan_half, tan_half / aspect)
        else:
            tan_short = tan_half * aspect if aspect < 1 else tan_half
            w, h = (tan_half * aspect, tan_half)
        ri.Projection(ri.RI_PERSPECTIVE, fov=math.degrees(2 * math.atan(tan_short)))
        short = min(w, h)
        ri.ScreenWindow(-w / short, w / short, -h / short, h / short)
    ri.Clipping(data.clip_start, data.clip_end)
    if data.dof.use_dof and data.type != "ORTHO":
        focus = data.dof.focus_distance
        if data.dof.focus_object:
            focus = (cam.matrix_world.inverted() @ data.dof.focus_object.matrix_world.translation).length
        unit = scene.unit_settings.scale_length or 1.0
        ri.DepthOfField(data.dof.aperture_fstop, data.lens / 1000.0 / unit, max(focus, 1e-4))
    blur = shutter(scene)
    if blur > 0:
        ri.Shutter(0, blur)
    ri.Scale(1, 1, -1)
    write_transforms([m.inverted() for m in camera_matrices], blur)


def write_transforms(matrices, blur):
    if len(matrices) > 1 and any(rib_matrix(m) != rib_matrix(matrices[0]) for m in matrices[1:]):
        ri.MotionBegin([0, blur])
        for m in matrices:
            ri.ConcatTransform(rib_matrix(m))
        ri.MotionEnd()
    else:
        ri.ConcatTransform(rib_matrix(matrices[0]))


# ---- lights -------------------------------------------------------------------------------------

def write_light(obj):
    light = obj.data
    m = obj.matrix_world
    position = list(m.translation)
    direction = list((m.to_3x3() @ Vector((0, 0, -1))).normalized())
    colour = list(light.color)
    # Blender's watts over the sphere, as RenderMan's intensity a unit from the light.
    spread = light.energy / (4 * math.pi)
    ri.Attribute("light", {"string shadows": "on" if light.use_shadow else "off"})
    if light.type == "SUN":
        return ri.LightSource(ri.RI_DISTANTLIGHT, {"intensity": light.energy, "lightcolor": colour,
                                                   "point from": [0, 0, 0], "point to": direction})
    if light.type == "POINT":
        return ri.LightSource(ri.RI_POINTLIGHT, {"intensity": spread, "lightcolor": colour, "point from": position})
    if light.type == "SPOT":
        cone = light.spot_size / 2
        to = [p + d for p, d in zip(position, direction)]
        return ri.LightSource(ri.RI_SPOTLIGHT, {"intensity": spread, "lightcolor": colour, "point from": position,
                                                "point to": to, "coneangle": cone,
                                                "conedeltaangle": cone * light.spot_blend})
    if light.type == "AREA":
        sx = light.size / 2
        sy = (light.size_y if light.shape in ("RECTANGLE", "ELLIPSE") else light.size) / 2
        ri.AttributeBegin()
        ri.ConcatTransform(rib_matrix(m))
        handle = ri.AreaLightSource("arealight", {"intensity": light.energy / (4 * sx * sy), "lightcolor": colour})
        ri.Attribute("render", {"string casts_shadows": "none"})
        ri.Polygon({"P": [-sx, -sy, 0, sx, -sy, 0, sx, sy, 0, -sx, sy, 0]})
        ri.AttributeEnd()
        ri.Illuminate(handle, 1)
        return handle
    return None


# ---- materials ---------------------------------------------------------------------------------

def _input(node, name, default):
    socket = node.inputs.get(name)
    return default if socket is None else socket.default_value


def _image_of(node, name):
    socket = node.inputs.get(name)
    if socket is None or not socket.is_linked:
        return None
    source = socket.links[0].from_node
    if source.type == "TEX_IMAGE" and source.image is not None:
        return source.image
    return None


def texture_name(image, settings):
    """The image's name in the RIB once copied under the texture folder, or None."""
    if settings.texture_dir is None:
        return None
    path = bpy.path.abspath(image.filepath)
    if not os.path.isfile(path) or not path.lower().endswith(IMAGE_EXTENSIONS):
        return None
    os.makedirs(settings.texture_dir, exist_ok=True)
    target = os.path.join(settings.texture_dir, os.path.basename(path))
    if not os.path.exists(target):
        shutil.copyfile(path, target)
    return os.path.join(os.path.basename(settings.texture_dir), os.path.basename(path))


def write_material(material, settings):
    """Color, Opacity and a standard surface shader for a material (its Principled BSDF's
    base colour, metallic, roughness, specular and base colour texture; else its viewport
    colour): metal where metallic, matte where rough without specular, plastic otherwise,
    paintedplastic with a texture."""
    if material is None:
        ri.Surface(ri.RI_PLASTIC)
        return
    colour, metallic, roughness, specular, alpha, image = list(material.diffuse_color)[:3], material.metallic, \
        material.roughness, material.specular_intensity, 1.0, None
    if material.use_nodes and material.node_tree:
        bsdf = next((n for n in material.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
        if bsdf is not None:
            colour = list(_input(bsdf, "Base Color", (0.8, 0.8, 0.8, 1)))[:3]
            metallic = _input(bsdf, "Metallic", 0.0)
            roughness = _input(bsdf, "Roughness", 0.5)
            specular = _input(bsdf, "Specular", 0.5)
            alpha = _input(bsdf, "Alpha", 1.0)
            image = _image_of(bsdf, "Base Color")
    ri.Color(colour)
    if alpha < 1:
        ri.Opacity([alpha] * 3)
    rough = max(0.01, roughness * roughness)
    texture = texture_name(image, settings) if image is not None else None
    if texture:
        ri.Surface(ri.RI_PAINTEDPLASTIC, {"Kd": 0.8, "Ks": specular, "roughness": rough, "string texturename": texture})
    elif metallic >= 0.5:
        ri.Surface(ri.RI_METAL, {"Ks": 1.0, "roughness": rough})
    elif specular <= 0.05 or roughness >= 0.95:
        ri.Surface(ri.RI_MATTE, {"Kd": 1.0})
    else:
        ri.Surface(ri.RI_PLASTIC, {"Kd": 0.8, "Ks": specular, "roughness": rough})


# ---- meshes ------------------------------------------------------------------------------------

def last_subsurf(obj):
    mods = [m for m in obj.modifiers if m.show_render]
    return mods[-1] if mods and mods[-1].type == "SUBSURF" else None


class MeshSample:
    """A mesh at one time: its faces (and each face's material slot), its vertex data, and its
    data per face corner ("facevarying", in face order)."""

    def __init__(self, obj, depsgraph, subdivide):
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        try:
            self.nvertices = [len(p.vertices) for p in mesh.polygons]
            self.vertices = [v for p in mesh.polygons for v in p.vertices]
            self.materials = [p.material_index for p in mesh.polygons]
            self.P = [c for v in mesh.vertices for c in v.co]
            self.vertex = {"P": self.P}
            self.corner = {}  # token: (values a corner, values)
            loops = [i for p in mesh.polygons for i in p.loop_indices]
            if not subdivide:
                if hasattr(mesh, "calc_normals_split"):
                    mesh.calc_normals_split()
                self.corner["facevarying normal N"] = (3, [c for i in loops for c in mesh.loops[i].normal])
            uv = mesh.uv_layers.active
            if uv is not None:
                self.corner["facevarying float[2] st"] = (2, [c for i in loops
                                                              for c in (uv.data[i].uv[0], 1 - uv.data[i].uv[1])])
            colours = getattr(mesh, "color_attributes", None)
            active = colours.active_color if colours is not None else None
            if active is not None and active.domain in ("CORNER", "POINT"):
                values = [list(d.color)[:3] for d in active.data]
                if active.domain == "CORNER":
                    self.corner["facevarying color Cs"] = (3, [c for i in loops for c in values[i]])
                else:
                    self.vertex["vertex color Cs"] = [c for v in values for c in v]
        finally:
            evaluated.to_mesh_clear()

    def same_topology(self, other):
        return self.nvertices == other.nvertices and self.vertices == other.vertices

    def part(self, material=None):
        """(nvertices, vertices, parameter list) of the faces of one material slot (None: all),
        with the vertices those faces use, numbered anew (a reader counts vertices by the
        highest index)."""
        if material is None:
            params = dict(self.vertex)
            params.update({token: values for token, (_, values) in self.corner.items()})
            return self.nvertices, self.vertices, params
        nvertices, vertices, corners = [], [], []
        start = 0
        for n, m in zip(self.nvertices, self.materials):
            if m == material:
                nvertices.append(n)
                vertices += self.vertices[start:start + n]
                corners += range(start, start + n)
            start += n
        used = sorted(set(vertices))
        number = {v: k for k, v in enumerate(used)}
        vertices = [number[v] for v in vertices]
        count = len(self.P) // 3
        params = {}
        for token, values in self.vertex.items():
            width = len(values) // count
            params[token] = [values[v * width + c] for v in used for c in range(width)]
        for token, (width, values) in self.corner.items():
            params[token] = [values[k * width + c] for k in corners for c in range(width)]
        return nvertices, vertices, params


def write_mesh(samples, subdivide, blur, material=None):
    def one(sample):
        nvertices, vertices, params = sample.part(material)
        if subdivide:
            ri.SubdivisionMesh(ri.RI_CATMULLCLARK, nvertices, vertices, [ri.RI_INTERPOLATEBOUNDARY], [0, 0], [], [],
                               params)
        else:
            ri.PointsPolygons(nvertices, vertices, params)

    if len(samples) > 1 and samples[1].P != samples[0].P and samples[0].same_topology(samples[1]):
        ri.MotionBegin([0, blur])
        for s in samples:
            one(s)
        ri.MotionEnd()
    else:
        one(samples[0])


def write_object_geometry(obj, samples, subdivide, blur, settings):
    """The mesh with its materials: one mesh per material slot its faces use, each in its own
    attribute block; a subdivision surface keeps its first material, as splitting it would
    open seams."""
    slots = [s.material for s in obj.material_slots] or [None]
    used = sorted(set(samples[0].materials)) if not subdivide else []
    if len(used) <= 1:
        write_material(slots[min(used[0], len(slots) - 1)] if used else slots[0], settings)
        write_mesh(samples, subdivide, blur)
        return
    for index in used:
        ri.AttributeBegin()
        write_material(slots[min(index, len(slots) - 1)], settings)
        write_mesh(samples, subdivide, blur, index)
        ri.AttributeEnd()


def mesh_objects(scene):
    return [o for o in scene.objects if o.type in ("MESH", "CURVE", "SURFACE", "META", "FONT")
            and o.visible_get() and not o.hide_render]


# ---- a frame -----------------------------------------------------------------------------------

def sample_objects(scene, frame, objects):
    """Each object's world matrices (and the camera's) at the shutter's open and close."""
    blur = shutter(scene)
    times = [0.0, blur] if blur > 0 else [0.0]
    matrices = {o.name: [] for o in objects}
    camera = []
    for t in times:
        at_time(scene, frame, t)
        camera.append(scene.camera.matrix_world.copy())
        for o in objects:
            matrices[o.name].append(o.matrix_world.copy())
    return times, matrices, camera


def sample_geometry(scene, frame, times, objects):
    """Each object's MeshSamples at the shutter times. A Subdivision Surface modifier that
    comes last is left to the renderer: it is off while the cage is read, which becomes a
    SubdivisionMesh. Returns the samples and the names of the subdivided objects."""
    subsurfs = {o.name: last_subsurf(o) for o in objects if last_subsurf(o) is not None}
    for m in subsurfs.values():
        m.show_render = m.show_viewport = False
    samples = {o.name: [] for o in objects}
    try:
        for t in times:
            at_time(scene, frame, t)
            depsgraph = bpy.context.evaluated_depsgraph_get()
            for o in objects:
                samples[o.name].append(MeshSample(o, depsgraph, o.name in subsurfs))
    finally:
        for m in subsurfs.values():
            m.show_render = m.show_viewport = True
    return samples, set(subsurfs)


def write_frame(scene, frame, settings):
    objects = mesh_objects(scene)
    lights = [o for o in scene.objects if o.type == "LIGHT" and o.visible_get() and not o.hide_render]
    blur = shutter(scene)
    times, matrices, camera = sample_objects(scene, frame, objects)
    geometry, subdivided = sample_geometry(scene, frame, times, objects)
    at_time(scene, frame, 0.0)

    ri.FrameBegin(frame)
    write_camera(scene, frame, settings, camera)
    ri.WorldBegin()
    if scene.world is not None and any(c > 0 for c in scene.world.color):
        ri.LightSource(ri.RI_AMBIENTLIGHT, {"intensity": 1.0, "lightcolor": list(scene.world.color)})
    for light in lights:
        write_light(light)
    for o in objects:
        ri.AttributeBegin()
        ri.Attribute("identifier", {"string name": o.name})
        write_transforms(matrices[o.name], blur)
        write_object_geometry(o, geometry[o.name], o.name in subdivided, blur, settings)
        ri.AttributeEnd()
    ri.WorldEnd()
    ri.FrameEnd()


def frames(scene):
    return range(scene.frame_start, scene.frame_end + 1, scene.frame_step)


def export(scene, target, settings, token=None, on_frame=None):
    """Writes every frame of the scene to `target` (a file, or "ribfarm://HOST:PORT");
    on_frame(frame) after each. Returns ri.End()'s answer (a stream's "job N submitted")."""
    current = scene.frame_current
    ri.Begin(target, token=token)
    try:
        ri.ArchiveRecord(ri.RI_STRUCTURE, "Frames %d" % len(frames(scene)))
        for frame in frames(scene):
            write_frame(scene, frame, settings)
            if on_frame:
                on_frame(frame)
    except BaseException:
        try:
            ri.End()  # closes the file or stream; its answer says less than the error itself
        except Exception:
            pass
        raise
    finally:
        scene.frame_set(current)
    return ri.End()
