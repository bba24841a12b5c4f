"""ribfarm.ri: a function for every request of Requests.ri, RIB the project's reader reads, and
the pixels of the scene it writes equal to those of the same scene written by hand."""
import os
import re
import subprocess
import sys

import pytest

from farm_support import SOURCE_DIR, pixels, program
from ribfarm import RiError, ri

sys.path.insert(0, os.path.join(SOURCE_DIR, "renderer", "rib"))
import generate_requests  # noqa: E402 (the description's own reader)

PACKAGE = os.path.join(os.path.dirname(__file__), "..", "ribfarm")


def test_every_request_of_the_description_has_a_function():
    requests = generate_requests.parse(os.path.join(SOURCE_DIR, "renderer", "rib", "Requests.ri"))
    assert len(requests) > 90
    missing = [r.name for r in requests if not callable(getattr(ri, r.name, None))]
    assert missing == []


def test_the_request_table_is_the_generators_output(tmp_path):
    out = tmp_path / "_requests.py"
    generate_requests.write_python(
        generate_requests.parse(os.path.join(SOURCE_DIR, "renderer", "rib", "Requests.ri")), out)
    committed = open(os.path.join(PACKAGE, "_requests.py")).read()
    assert committed == out.read_text(), ("client/python/ribfarm/_requests.py is stale: regenerate it with "
                                          "renderer/rib/generate_requests.py python renderer/rib/Requests.ri "
                                          "client/python/ribfarm/_requests.py")


def test_the_protocol_module_is_protocs_output(tmp_path):
    protoc = program("protoc")
    proto = os.path.join(SOURCE_DIR, "proto")
    subprocess.run([protoc, "-I", proto, "--python_out", str(tmp_path), os.path.join(proto, "ribfarm.proto")],
                   check=True)
    committed = open(os.path.join(PACKAGE, "ribfarm_pb2.py")).read()
    assert committed == (tmp_path / "ribfarm_pb2.py").read_text(), (
        "client/python/ribfarm/ribfarm_pb2.py is stale: regenerate it with "
        "protoc -I proto --python_out client/python/ribfarm proto/ribfarm.proto")


def test_the_tokens_are_the_c_apis():
    text = open(os.path.join(SOURCE_DIR, "client", "ri", "RiTokens.cpp")).read()
    tokens = re.findall(r'RtToken (RI_\w+) = "([^"]*)";', text)
    assert len(tokens) > 90
    assert [(name, getattr(ri, name, None)) for name, _ in tokens] == tokens


def scene(display):
    """A scene of quadrics, polygons, a subdivision mesh, motion and lights, through ri."""
    ri.Format(64, 48, 1)
    ri.PixelSamples(2, 2)
    ri.Display(display, ri.RI_FILE, ri.RI_RGBA)
    ri.Projection(ri.RI_PERSPECTIVE, {ri.RI_FOV: 40})
    ri.Translate(0, 0, 6)
    ri.WorldBegin()
    light = ri.LightSource(ri.RI_DISTANTLIGHT, {ri.RI_INTENSITY: 1.2, "from": [1, 1, -1], "to": [0, 0, 0]})
    ri.LightSource(ri.RI_AMBIENTLIGHT, "intensity", 0.1)
    ri.Illuminate(light, ri.RI_TRUE)
    ri.AttributeBegin()
    ri.Surface(ri.RI_PLASTIC, Kd=0.7, Ks=0.3, roughness=0.1)
    ri.Color([1, 0.2, 0.1])
    ri.Translate(-1.2, 0.4, 0)
    ri.Sphere(0.8, -0.8, 0.8, 360)
    ri.AttributeEnd()
    ri.AttributeBegin()
    ri.Surface(ri.RI_MATTE)
    ri.Translate(1.2, 0.3, 0)
    ri.Rotate(30, 1, 1, 0)
    ri.SubdivisionMesh(ri.RI_CATMULLCLARK, [4, 4, 4, 4, 4, 4],
                       [0, 1, 3, 2, 2, 3, 7, 6, 6, 7, 5, 4, 4, 5, 1, 0, 1, 5, 7, 3, 4, 0, 2, 6],
                       [ri.RI_INTERPOLATEBOUNDARY], [0, 0], [], [],
                       {ri.RI_P: [[x, y, z] for x in (-0.7, 0.7) for y in (-0.7, 0.7) for z in (-0.7, 0.7)],
                        "Cs": [0.2, 0.5, 1.0] * 8})
    ri.AttributeEnd()
    ri.AttributeBegin()
    ri.Color([0.8, 0.8, 0.8])
    ri.PointsPolygons([4], [0, 1, 2, 3], P=[-3, -1, -2, 3, -1, -2, 3, -1, 2, -3, -1, 2],
                      N=[0, 1, 0] * 4)
    ri.Polygon({"P": [-0.5, -0.9, -1, 0.5, -0.9, -1, 0, 0.1, -1], "uniform color Cs": [0.1, 0.9, 0.2]})
    ri.AttributeEnd()
    ri.WorldEnd()


HAND_WRITTEN = """Format 64 48 1
PixelSamples 2 2
Display "{display}" "file" "rgba"
Projection "perspective" "fov" 40
Translate 0 0 6
WorldBegin
LightSource "distantlight" 1 "intensity" 1.2 "from" [1 1 -1] "to" [0 0 0]
LightSource "ambientlight" 2 "intensity" 0.1
Illuminate 1 1
AttributeBegin
Surface "plastic" "Kd" 0.7 "Ks" 0.3 "roughness" 0.1
Color [1 0.2 0.1]
Translate -1.2 0.4 0
Sphere 0.8 -0.8 0.8 360
AttributeEnd
AttributeBegin
Surface "matte"
Translate 1.2 0.3 0
Rotate 30 1 1 0
SubdivisionMesh "catmull-clark" [4 4 4 4 4 4] [0 1 3 2 2 3 7 6 6 7 5 4 4 5 1 0 1 5 7 3 4 0 2 6]
  ["interpolateboundary"] [0 0] [] []
  "P" [-0.7 -0.7 -0.7 -0.7 -0.7 0.7 -0.7 0.7 -0.7 -0.7 0.7 0.7 0.7 -0.7 -0.7 0.7 -0.7 0.7 0.7 0.7 -0.7 0.7 0.7 0.7]
  "Cs" [0.2 0.5 1 0.2 0.5 1 0.2 0.5 1 0.2 0.5 1 0.2 0.5 1 0.2 0.5 1 0.2 0.5 1 0.2 0.5 1]
AttributeEnd
AttributeBegin
Color [0.8 0.8 0.8]
PointsPolygons [4] [0 1 2 3] "P" [-3 -1 -2 3 -1 -2 3 -1 2 -3 -1 2] "N" [0 1 0 0 1 0 0 1 0 0 1 0]
Polygon "P" [-0.5 -0.9 -1 0.5 -0.9 -1 0 0.1 -1] "uniform color Cs" [0.1 0.9 0.2]
AttributeEnd
WorldEnd
"""


def write_scene(path, display, encoding):
    ri.Option("rib", {"format": encoding})
    try:
        ri.Begin(str(path))
        scene(display)
        ri.End()
    finally:
        ri.Option("rib", {"format": "ascii"})


@pytest.mark.parametrize("encoding", ["ascii", "binary"])
def test_the_rib_reads_back_and_renders_as_the_hand_written_scene(tmp_path, encoding):
    ribtool, ribrender = program("ribtool"), program("ribrender")
    write_scene(tmp_path / "ri.rib", "ri.tif", encoding)
    (tmp_path / "hand.rib").write_text(HAND_WRITTEN.format(display="hand.tif"))
    if encoding == "binary":
        assert b"\xcc" in (tmp_path / "ri.rib").read_bytes()[:64]  # a binary request, not text
    check = subprocess.run([ribtool, "check", str(tmp_path / "ri.rib")], capture_output=True, text=True)
    assert check.returncode == 0, check.stdout + check.stderr
    for name in ("ri.rib", "hand.rib"):
        run = subprocess.run([ribrender, str(tmp_path / name), "-o", str(tmp_path)], capture_output=True, text=True)
        assert run.returncode == 0, run.stdout + run.stderr
    width, height, channels, ours = pixels(str(tmp_path / "ri.tif"))
    assert (width, height, channels) == (64, 48, 4)
    assert pixels(str(tmp_path / "hand.tif"))[3] == ours
    # Something was drawn: the sphere's red at its centre's pixel, the background elsewhere.
    x, y = 15, 19
    red = ours[(y * width + x) * 4: (y * width + x) * 4 + 4]
    assert red[0] > 2 * red[1] and red[3] == 1.0
    assert ours[0:4] == [0.0, 0.0, 0.0, 0.0]


def test_gzip_by_the_file_name(tmp_path):
    ribtool = program("ribtool")
    write_scene(tmp_path / "scene.rib.gz", "x.tif", "ascii")
    assert (tmp_path / "scene.rib.gz").read_bytes()[:2] == b"\x1f\x8b"
    check = subprocess.run([ribtool, "check", str(tmp_path / "scene.rib.gz")], capture_output=True, text=True)
    assert check.returncode == 0, check.stdout + check.stderr


def test_calls_that_do_not_fit_their_request_name_it(tmp_path):
    with pytest.raises(RiError, match="Sphere: called outside RiBegin/RiEnd"):
        ri.Sphere(1, -1, 1, 360)
    ri.Begin(str(tmp_path / "bad.rib"))
    try:
        with pytest.raises(RiError, match=r"Sphere: takes 4 arguments \(radius, zmin, zmax, thetamax\), got 2"):
            ri.Sphere(1, -1)
        with pytest.raises(RiError, match="Translate: dy is 'up', not a number"):
            ri.Translate(0, "up", 0)
        with pytest.raises(RiError, match="Format: xresolution is 1.5, not an integer"):
            ri.Format(1.5, 2, 1)
        with pytest.raises(RiError, match="ConcatTransform: transform needs 16 numbers, not 3"):
            ri.ConcatTransform([1, 2, 3])
        with pytest.raises(RiError, match="WorldBegin: takes 0 arguments"):
            ri.WorldBegin({"a": 1})
        with pytest.raises(RiError, match='Surface: parameter "Kd" mixes strings and numbers'):
            ri.Surface("plastic", Kd=[1, "x"])
    finally:
        ri.End()
    assert (tmp_path / "bad.rib").read_text() == ""
