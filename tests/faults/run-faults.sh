#!/usr/bin/env bash
# The whole fault-injection suite and the 15-minute soak, then the report: one line per
# fault (recovery time, work redone, frames lost, duplicate completions) and the soak's.
# Needs root (network namespaces). Every case is bounded by its ctest TIMEOUT and cleans up
# after itself; namespaces or mounts of a run killed outright are swept by the next one.
#   tests/faults/run-faults.sh [BUILD_DIR] [ctest arguments...]   (default BUILD_DIR: build)
#   e.g. tests/faults/run-faults.sh build -E soak                 (the fault cases only)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
shift || true
report=$(mktemp /tmp/ribfarm-faults-report-XXXXXX)
trap 'rm -f "$report"' EXIT
cmake --build "$build" --target fault_tests faults_soak
status=0
RIBFARM_FAULTS_REPORT=$report ctest --test-dir "$build" -L faults --output-on-failure "$@" || status=$?
echo
echo "==== ribfarm fault report"
cat "$report"
exit "$status"
