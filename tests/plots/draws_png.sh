#!/usr/bin/env bash
# Runs a benchmark plot's script on a CSV into a fresh folder and checks what comes out: a
# PNG of 1200x800 pixels in which the first series' colour (the palette's first, #0072B2)
# is drawn. Exits 77, ctest's "skipped", where PYTHON has no matplotlib.
#   draws_png.sh PYTHON SCRIPT CSV
set -uo pipefail
python=$1 script=$2 csv=$3
if ! "$python" -c 'import matplotlib' 2>/dev/null; then
  echo "skipped: $python has no matplotlib (Debian: python3-matplotlib, deploy/install-deps.sh)"
  exit 77
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
png=$dir/plot.png
"$python" "$script" "$csv" "$png" || { echo "FAIL: $script $csv exited $?"; exit 1; }
"$python" - "$png" <<'PY'
import sys

import numpy
from matplotlib import image

png = sys.argv[1]
with open(png, "rb") as f:
    if f.read(8) != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"FAIL: {png} is not a PNG")
pixels = image.imread(png)
if pixels.shape[:2] != (800, 1200):
    sys.exit(f"FAIL: {png} is {pixels.shape[1]}x{pixels.shape[0]}, not 1200x800")
first = numpy.array([0x00, 0x72, 0xB2]) / 255
drawn = int((numpy.abs(pixels[:, :, :3] - first) < 0.02).all(axis=2).sum())
if drawn < 20:
    sys.exit(f"FAIL: {png}: the first series' colour is in {drawn} pixels")
print(f"{png}: 1200x800, the first series in {drawn} pixels")
PY
