#!/usr/bin/env bash
# Robustness census of the dam break (issue #2): the shipped case run to 0.4 s under 18
# settings that change only its step sequence (CFL, output interval, preconditioner), its
# shifting coefficient or its spacing by ±4 %, each on one thread, two at a time.
#
#   cases/dam_break/robustness.sh [OUT_DIR]        (default OUT_DIR: out/dam_break_robustness)
#
# A violent flow that is stable should complete under all of them; one that is on the edge
# stops with a blow-up diagnosis under some (docs/validation.md, "Dam break robustness").
# Prints one line per run (status, reference errors, particles lost) and "N of 18 completed".
# Exit status 0 whatever the runs did; 2 when the solver is missing.
#
# Environment: ISPHBS (solver; default build/coupling/isphbs, else isphbs on PATH),
# PYTHON (/usr/bin/python3), JOBS (2).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="${1:-out/dam_break_robustness}"
python="${PYTHON:-/usr/bin/python3}"
jobs_at_once="${JOBS:-2}"
isphbs="${ISPHBS:-}"
if [ -z "$isphbs" ]; then
  if [ -x "$root/build/coupling/isphbs" ]; then isphbs="$root/build/coupling/isphbs"
  else isphbs="$(command -v isphbs || true)"; fi
fi
[ -x "$isphbs" ] || { echo "robustness.sh: no isphbs binary (set ISPHBS)" >&2; exit 2; }
mkdir -p "$out"

settings=(
  "cfl_0.15 time.cfl=0.15" "cfl_0.18 time.cfl=0.18" "cfl_0.20 time.cfl=0.2" "cfl_0.22 time.cfl=0.22"
  "cfl_0.25 time.cfl=0.25" "cfl_0.30 time.cfl=0.3"
  "output_0.005 time.output_interval=0.005" "output_0.010 time.output_interval=0.01"
  "output_0.015 time.output_interval=0.015" "output_0.025 time.output_interval=0.025"
  "output_0.040 time.output_interval=0.04" "ilu0 fluid.solver.preconditioner=ilu0"
  "shifting_1.5 fluid.shifting=1.5" "shifting_1.8 fluid.shifting=1.8" "shifting_2.2 fluid.shifting=2.2"
  "shifting_2.5 fluid.shifting=2.5" "dx_0.0035 fluid.dx=0.0035" "dx_0.0038 fluid.dx=0.0038"
)

for entry in "${settings[@]}"; do
  read -r name set <<< "$entry"
  OMP_WAIT_POLICY=passive "$isphbs" run "$here/dam_break.yaml" --out "$out/$name" --threads 1 --quiet \
    --set "$set" > "$out/$name.log" 2>&1 &
  while [ "$(jobs -r | wc -l)" -ge "$jobs_at_once" ]; do sleep 1; done
done
wait

"$python" - "$out" "${settings[@]}" <<'EOF'
import json, sys
out, entries = sys.argv[1], sys.argv[2:]
done = 0
for entry in entries:
    name, setting = entry.split(' ', 1)
    try:
        s = json.load(open(f'{out}/{name}/summary.json'))
    except (OSError, ValueError):
        print(f'{name:14s} {setting:38s} no summary.json (see {out}/{name}.log)')
        continue
    ok = s['status'] == 'ok'
    done += ok
    errors = ', '.join(f"{r['name']} {100 * r['error']:.2f} %" for r in s['references'] if r.get('error') is not None)
    status = 'ok' if ok else s['status'][:70]
    print(f"{name:14s} {setting:38s} t = {s['simulated_time']:.3f} s  {s['wall_time_s']:6.1f} s  "
          f"lost {s['particles_lost']:3d}  {errors}  {status}")
print(f'{done} of {len(entries)} completed')
EOF
