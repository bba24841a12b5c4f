#!/usr/bin/env bash
# tools/check_layers.py must reject a copy of the tree that breaks its layers: with an include
# planted in renderer/core that runs up to renderer/render (planted_violation), or with a
# baseline entry whose include does not occur (stale_baseline, as when a fixed include's
# entry stays). The copy passes before the change, so the failure is the change's.
#   check_layers_rejects.sh planted_violation|stale_baseline SOURCE_DIR PYTHON
set -euo pipefail
case=$1 source=$2 python=$3
copy=$(mktemp -d)
trap 'rm -rf "$copy"' EXIT
for folder in renderer shaders proto farm video server worker client scenes bench tests tools; do
  cp -r "$source/$folder" "$copy/"
done
check() { "$python" "$copy/tools/check_layers.py" --root "$copy"; }

check >/dev/null || { echo "FAIL: the unchanged copy does not pass"; check; exit 1; }

case $case in
  planted_violation)
    file=renderer/core/Color.h
    echo '#include "FrameRenderer.h"' >>"$copy/$file"
    expected="$file:$(wc -l <"$copy/$file"): #include \"FrameRenderer.h\" runs up: renderer/core may not include renderer/render"
    ;;
  stale_baseline)
    file=renderer/core/Color.h
    echo "$file FrameRenderer.h  # planted" >>"$copy/tools/layers-baseline.txt"
    expected="$file FrameRenderer.h no longer occurs: remove it from the baseline"
    ;;
  *) echo "unknown case $case"; exit 2 ;;
esac

if output=$(check); then
  echo "FAIL: the check passes on the $case copy"; echo "$output"; exit 1
fi
grep -qF -- "$expected" <<<"$output" || { echo "FAIL: the check does not say: $expected"; echo "$output"; exit 1; }
echo "ok: $expected"
