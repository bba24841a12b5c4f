#!/usr/bin/env bash
# The main job: installs what is needed, builds ribfarm and runs it on the project's scenes.
# Until the thesis animation lands (Step 5) it checks every scene, converts it to binary RIB
# and back, splits the multi-frame scene into self-contained per-frame RIBs, and renders
# the scenes with ribrender, everything under out/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh" "$root/build"
ribtool=$root/build/client/ribtool/ribtool
out=$root/out
mkdir -p "$out/binary" "$out/frames"
for scene in "$root"/scenes/corpus/*.rib; do
  name=$(basename "$scene" .rib)
  "$ribtool" check "$scene"
  "$ribtool" cat --binary --gzip -o "$out/binary/$name.rib.gz" "$scene"
  "$ribtool" cat -o "$out/binary/$name.roundtrip.rib" "$out/binary/$name.rib.gz"
done
"$ribtool" frames "$root/scenes/corpus/multi_frame.rib"
"$ribtool" split "$root/scenes/corpus/multi_frame.rib" -o "$out/frames"
ribrender=$root/build/renderer/ribrender/ribrender
mkdir -p "$out/images"
for scene in "$root"/scenes/corpus/exporter_style.rib "$root"/scenes/corpus/multi_frame.rib; do
  "$ribrender" --progress -o "$out/images" "$scene"
done
echo "main job: done; results in $out"
