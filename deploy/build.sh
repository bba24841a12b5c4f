#!/usr/bin/env bash
# Configures and builds ribfarm (release, clang, as the tests build) into build/: the programs,
# which are what the main job, the daemons and the Docker image run; --all adds the tests and
# the benchmarks. gcc 12 cannot build the shading runtime (lambdas as template arguments).
# A unity build (CMake's batches of 8 sources a target): the headers and the templates they
# instantiate are compiled once a batch instead of once a source, which cuts the main job's CPU
# to 0.64x (docs/render-performance.md, "The main job's build"); the pixels are the same.
# --main-job builds only the programs the main job runs: the scene generator, ribfarm and the
# coordinator and worker it starts.
#   deploy/build.sh [BUILD_DIR] [--all | --main-job]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build extras=OFF targets=()
for arg in "$@"; do
  case $arg in
    --all) extras=ON ;;
    --main-job) targets=(--target thesis-scene ribfarm ribfarm-coordinator ribfarm-worker) ;;
    -*) echo "build.sh: unknown option $arg" >&2; exit 2 ;;
    *) build=$arg ;;
  esac
done
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_UNITY_BUILD=ON -DRIBFARM_TESTS=$extras -DRIBFARM_BENCH=$extras
cmake --build "$build" --parallel "$(nproc)" "${targets[@]}"
