#!/usr/bin/env bash
# The wave-flume acceptance runs of issue #4 (long: ~10-20 min each on 1 thread at dx = 0.02):
#
#   cases/wave_flume/run.sh [OUT_ROOT]     (default out/wave_flume)
#
# Runs the piston flume and the relaxation-inlet flume to their case files' ends, then
# analyse_gauges.py on each (height and period at 2-3 wavelengths, reflection coefficient).
# Environment: ISPHBS (default build/coupling/isphbs), THREADS (1), PYTHON (/usr/bin/python3).
set -u
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(dirname "$(dirname "$HERE")")
OUT_ROOT=${1:-$REPO/out/wave_flume}
ISPHBS=${ISPHBS:-$REPO/build/coupling/isphbs}
THREADS=${THREADS:-1}
PYTHON=${PYTHON:-/usr/bin/python3}
status=0
for c in wave_flume wave_flume_relaxation; do
    "$ISPHBS" run "$HERE/$c.yaml" --out "$OUT_ROOT/$c" --threads "$THREADS" --quiet
    echo "== $c: isphbs exit $?"
    "$PYTHON" "$HERE/analyse_gauges.py" "$OUT_ROOT/$c" --json "$OUT_ROOT/$c/flume.json" || status=1
done
exit $status
