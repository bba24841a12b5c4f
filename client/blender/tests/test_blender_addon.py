"""The Blender add-on, headless (blender -b --factory-startup): the test scene (blender_scene.py)
exported and streamed to a farm on loopback, its four frames checked against where Blender's
camera puts things: the cube and the sphere at their centres' pixels, the sun's shadow of
the cube on the plane, the sphere's pixels moving as the camera's projection says; and the
scene with motion blur written as RIB that the project's reader reads, its motion blocks in
it."""
import json
import math
import os
import re
import shutil
import subprocess
import sys

import pytest

from farm_support import pixels, program

HERE = os.path.dirname(__file__)
BLENDER_SECONDS = 300


def blender():
    path = os.environ.get("RIBFARM_BLENDER") or shutil.which("blender")
    if not path:
        pytest.skip("blender is not installed (Debian: blender)")
    return path


def run_blender(tmp_path, settings):
    zip_path = str(tmp_path / "ribfarm_blender.zip")
    subprocess.run([sys.executable, os.path.join(HERE, "..", "build_addon.py"), zip_path], check=True)
    settings.update(addon=zip_path, expect=str(tmp_path / "expect.json"))
    (tmp_path / "settings.json").write_text(json.dumps(settings))
    # The add-on is installed where this test says, not into the user's Blender.
    env = dict(os.environ, BLENDER_USER_SCRIPTS=str(tmp_path / "blender-scripts"),
               BLENDER_USER_CONFIG=str(tmp_path / "blender-config"))
    run = subprocess.run([blender(), "-b", "--factory-startup", "--python-exit-code", "1",
                          "--python", os.path.join(HERE, "blender_scene.py"), "--", str(tmp_path / "settings.json")],
                         capture_output=True, text=True, timeout=BLENDER_SECONDS, env=env, cwd=str(tmp_path))
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-4000:]
    return json.loads((tmp_path / "expect.json").read_text()), run.stdout


def at(image, point):
    width, height, channels, p = image
    x, y = int(point[0]), int(point[1])
    assert 0 <= x < width and 0 <= y < height, f"{point} is outside the frame"
    return p[(y * width + x) * channels:(y * width + x + 1) * channels]


def red_centroid(image):
    width, height, channels, p = image
    xs, ys = [], []
    for y in range(height):
        for x in range(width):
            r, g, b = p[(y * width + x) * channels:(y * width + x) * channels + 3]
            if r > 0.02 and r > 3 * g and r > 3 * b:
                xs.append(x + 0.5)
                ys.append(y + 0.5)
    assert xs, "no red pixels: the sphere is not in the frame"
    return sum(xs) / len(xs), sum(ys) / len(ys)


def luminance(rgba):
    return 0.2126 * rgba[0] + 0.7152 * rgba[1] + 0.0722 * rgba[2]


def test_the_streamed_scene_renders_where_the_camera_says(farm, tmp_path):
    expect, log = run_blender(tmp_path, {
        "mode": "stream", "image": "{scene}.{frame}.tif", "rib_port": farm.rib_port, "coordinator": farm.endpoint,
        "coordinator_key": farm.coordinator_pub, "key": farm.client_key})
    assert expect["result"] == ["FINISHED"], expect["status"]
    assert re.fullmatch(r"job \d+ done: 4/4 frames, (\d+)/\1 tasks", expect["status"]), expect["status"]
    assert expect["progress"] == 100.0
    assert "ribfarm: job" in log  # followed it while it ran
    centroids = []
    for frame in ("1", "2", "3", "4"):
        image = pixels(os.path.join(farm.root, f"Scene.{int(frame):04d}.tif"))
        assert image[:2] == (160, 120)
        e = expect["frames"][frame]
        cube, sphere = at(image, e["cube"]), at(image, e["sphere"])
        assert cube[3] == 1.0 and cube[2] > cube[0], f"frame {frame}: not the blue cube at {e['cube']}: {cube}"
        assert sphere[3] == 1.0 and sphere[0] > 3 * sphere[2], f"frame {frame}: not the red sphere: {sphere}"
        shadowed, lit = at(image, e["shadowed"]), at(image, e["open"])
        assert shadowed[3] == lit[3] == 1.0  # both on the plane
        assert luminance(shadowed) < 0.5 * luminance(lit), f"frame {frame}: no shadow: {shadowed} vs {lit}"
        centroids.append((red_centroid(image), e["sphere"]))
    for (found, projected) in centroids:
        assert abs(found[0] - projected[0]) < 3 and abs(found[1] - projected[1]) < 3, centroids
    # The camera moves: the sphere's pixels move from frame 1 as its projection does.
    (found0, projected0) = centroids[0]
    for found1, projected1 in centroids[1:]:
        projected = (projected1[0] - projected0[0], projected1[1] - projected0[1])
        found = (found1[0] - found0[0], found1[1] - found0[1])
        assert math.hypot(*projected) > 5, centroids
        assert math.hypot(found[0] - projected[0], found[1] - projected[1]) < 2, centroids


def test_the_written_scene_has_motion_blocks_the_reader_reads(tmp_path):
    rib = tmp_path / "scene.rib"
    expect, _ = run_blender(tmp_path, {"mode": "write", "image": "blur.{frame}.tif", "rib_path": str(rib)})
    assert expect["result"] == ["FINISHED"], expect["status"]
    text = rib.read_text()
    assert text.count("FrameBegin") == 4 and "Shutter 0 0.5" in text
    check = subprocess.run([program("ribtool"), "check", str(rib)], capture_output=True, text=True)
    assert check.returncode == 0, check.stdout + check.stderr
    blocks = re.findall(r"MotionBegin \[0 0.5\]\n\s*(\w+)", text)
    assert "ConcatTransform" in blocks  # the camera and the turning sphere
    assert "PointsPolygons" in blocks  # the plane under its wave
    assert "SubdivisionMesh" in text  # the sphere's subdivision surface, left to the renderer
    # The cube's metal face and its five blue ones, each with their own face corners' data.
    assert re.search(r'Surface "metal".*\n\s*PointsPolygons \[4\] \[\d+ \d+ \d+ \d+\] "P" \[[^]]*\] '
                     r'"facevarying normal N" \[(\S+ ){11}\S+\]', text)
    assert re.search(r'PointsPolygons \[4 4 4 4 4\] ', text)
    for written in ('"pointlight"', '"spotlight"', '"distantlight"', 'AreaLightSource "arealight"', "DepthOfField 2.8",
                    '"facevarying float[2] st"', '"facevarying color Cs"', '"facevarying normal N"',
                    'Surface "plastic"', 'Surface "matte"', 'Surface "metal"'):
        assert written in text, written
