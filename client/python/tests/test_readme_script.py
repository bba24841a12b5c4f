"""The package README's script, as a user runs it: in a fresh virtual environment, the package
pip-installed from client/python (pyzmq and protobuf from PyPI), submitting the thesis scene
(a few small frames) to a farm on loopback over CURVE and printing its progress to the end."""
import os
import re
import shutil
import subprocess
import sys

from farm_support import SOURCE_DIR, pixels, program

FRAMES = 3


def readme_script():
    text = open(os.path.join(SOURCE_DIR, "client", "python", "README.md")).read()
    return re.search(r"```python\n(.*?)```", text, re.S).group(1)


def test_the_script_is_ten_lines():
    assert len(readme_script().strip().splitlines()) <= 11


def test_the_readme_script_renders_the_thesis_scene(farm, tmp_path):
    scene = tmp_path / "thesis"
    subprocess.run([program("thesis-scene"), "-o", str(scene), "--frames", str(FRAMES), "--resolution", "120", "80"],
                   check=True, capture_output=True, timeout=120)
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=120)
    # A copy: pip builds in the folder it installs from, and the tree stays clean.
    package = tmp_path / "package"
    shutil.copytree(os.path.join(SOURCE_DIR, "client", "python"), package, ignore=shutil.ignore_patterns("tests"))
    pip = subprocess.run([str(venv / "bin" / "pip"), "install", "--quiet", "--disable-pip-version-check", str(package)],
                         capture_output=True, text=True, timeout=300)
    assert pip.returncode == 0, "pip install ./client/python: " + pip.stdout + pip.stderr
    (tmp_path / "submit.py").write_text(readme_script())
    out = os.path.join(farm.root, "frames")
    run = subprocess.run([str(venv / "bin" / "python"), str(tmp_path / "submit.py"), farm.endpoint,
                          str(scene / "thesis.rib"), out, farm.coordinator_pub, farm.client_key],
                         capture_output=True, text=True, timeout=400, cwd=str(tmp_path))
    assert run.returncode == 0, run.stdout + run.stderr + farm.log_text()
    lines = run.stdout.splitlines()
    progress = [line for line in lines if line.startswith("job ")]
    assert re.search(rf"done: {FRAMES}/{FRAMES} frames, (\d+)/\1 tasks$", progress[-1]), progress
    files = [line for line in lines if not line.startswith("job ")]
    assert len(files) == FRAMES
    for f in files:
        width, height, _, p = pixels(f)
        assert (width, height) == (120, 80)
        assert max(p) > 0.1  # the city under its sky, not an empty frame
