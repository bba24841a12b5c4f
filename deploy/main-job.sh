#!/usr/bin/env bash
# The main job: installs what is needed, builds ribfarm, generates the thesis animation (an
# open-air city under a sky that follows the sun from sunrise to sunset), renders it on the
# embedded local farm (a coordinator and local workers started for the job) and assembles
# out/thesis.mp4 (H.264) and out/thesis.avi (MJPEG) from the frames.
#   deploy/main-job.sh [--frames N] [--workers N] [--sky thesis|trapezoid|corrected] [--no-clouds]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
began=$(date +%s)
frames=48 workers=2 sky=thesis clouds=()
while (($#)); do
  case $1 in
    --frames) frames=$2; shift 2 ;;
    --workers) workers=$2; shift 2 ;;
    --sky) sky=$2; shift 2 ;;
    --no-clouds) clouds=(--no-clouds); shift ;;
    *) echo "main-job.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

"$root/deploy/install-deps.sh"
"$root/deploy/build.sh" "$root/build" --main-job
bin=$root/build
out=$root/out
mkdir -p "$out/thesis"

# The scene: city.rib (static, read by every frame) and thesis.rib (the animation).
"$bin/scenes/thesis/thesis-scene" -o "$out/thesis" --frames "$frames" --sky "$sky" "${clouds[@]}"

# The farm renders the frames and appends each to the video as soon as the frames before it
# are done; the AVI is assembled from the same frames afterwards. A previous run's frames go
# first, so the videos hold exactly this run's.
rm -rf "$out/thesis_frames" "$out/thesis.mp4" "$out/thesis.avi"
start=$(date +%s%N)
"$bin/client/ribfarm/ribfarm" run "$out/thesis/thesis.rib" --workers "$workers" -o "$out/thesis.mp4"
end=$(date +%s%N)
"$bin/client/ribfarm/ribfarm" encode "$out"/thesis_frames/thesis.*.tif -o "$out/thesis.avi"
awk -v ns=$((end - start)) -v n="$frames" -v w="$workers" \
  'BEGIN { printf "main job: %d frames in %.1f s (%.2f s a frame) on %d local workers\n", n, ns / 1e9, ns / 1e9 / n, w }'
echo "main job: done; $out/thesis.mp4 and $out/thesis.avi, frames in $out/thesis_frames"
echo "main job: $(($(date +%s) - began)) s from the start of this command (installing and building included)"
