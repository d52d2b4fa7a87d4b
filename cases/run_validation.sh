#!/usr/bin/env bash
# Resolution sweep of the validation cases, their plots and a summary table.
#
#   cases/run_validation.sh [OUT_ROOT]          (default OUT_ROOT: out/validation)
#
# Runs every case below at three particle spacings, coarse ones first and the finest last,
# each with `isphbs run CASE --quiet --threads $THREADS --set fluid.dx=DX --set time.end=END`
# into OUT_ROOT/<case>/dx_<DX>, a log beside it in OUT_ROOT/logs/. Then draws the PNGs with
# docs/plots/plot_cases.py into $IMG_DIR and writes the markdown table
# OUT_ROOT/validation_table.md (also printed): case, dx, particles, steps, simulated time,
# wall time, us/particle-step, mean PPE iterations, status and every reference error.
#
# A run that stops with a non-ok status ("blow-up ...") or a non-zero exit code is reported
# in the table as such; a run that exceeds RUN_TIMEOUT seconds is killed and reported as a
# timeout. The script never stops on a failed run.
#
# Sweep (dx; time.end). The case files' own ends are 3 s (still water), 0.4 s (dam break),
# 3.6 s (standing wave); shorter ends keep the whole sweep to ~30-40 min on 2 threads
# (about 10-25 us per particle-step here):
#   still_water, still_water_slope, still_water_step: dx 0.02, 0.01, 0.005 m, all to 1.0 s
#       (the tank starts hydrostatic; 1 s is 5 crossings of the 1 m tank at sqrt(g d)).
#   dam_break (a = 0.1461 m): dx = a/20, a/40, a/80 to 0.4, 0.4, 0.2 s; the a/80 run stops at
#       0.2 s (it covers the whole front reference window t <= 0.12 s, half of the column
#       window t <= 0.4 s). Only dx changes: the column box, tank and obstacle are the
#       case file's. Snapshots every 0.01 s (case file: 0.02 s) for the front/column curves.
#   standing_wave: dx 0.05, 0.025, 0.0125 m to 3.6, 3.6, 2.4 s (3.2, 3.2, 2.1 periods).
#
# Environment: ISPHBS (solver; default build/coupling/isphbs, else isphbs on PATH, else
# /tmp/b/coupling/isphbs), PYTHON (/usr/bin/python3), THREADS (2), RUN_TIMEOUT (900 s),
# IMG_DIR (docs/img), REUSE=1 keeps a run that already has a summary.json.

set -u

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(dirname "$HERE")
OUT_ROOT=${1:-$REPO/out/validation}
mkdir -p "$OUT_ROOT/logs" || exit 1
OUT_ROOT=$(cd "$OUT_ROOT" && pwd)
PYTHON=${PYTHON:-/usr/bin/python3}
THREADS=${THREADS:-2}
RUN_TIMEOUT=${RUN_TIMEOUT:-900}
IMG_DIR=${IMG_DIR:-$REPO/docs/img}
REUSE=${REUSE:-0}

if [ -z "${ISPHBS:-}" ]; then
    if [ -x "$REPO/build/coupling/isphbs" ]; then ISPHBS=$REPO/build/coupling/isphbs
    elif command -v isphbs >/dev/null 2>&1; then ISPHBS=$(command -v isphbs)
    else ISPHBS=/tmp/b/coupling/isphbs
    fi
fi
if [ ! -x "$ISPHBS" ]; then
    echo "run_validation.sh: no isphbs binary at '$ISPHBS' (set ISPHBS=...)" >&2
    exit 1
fi
# Run a private copy, so that a rebuild during the sweep does not mix two solvers.
cp "$ISPHBS" "$OUT_ROOT/isphbs" || exit 1
BUILT=$(date -r "$ISPHBS" '+%Y-%m-%d %H:%M')
SOURCE_BIN=$ISPHBS
ISPHBS=$OUT_ROOT/isphbs
VERSION=$("$ISPHBS" --version 2>&1 | head -1)

# One line per run: case, case file, dx, time.end, extra --set arguments. Order matters:
# every case at its coarsest spacing, then the middle ones, then the finest.
RUNS=(
    "still_water      still_water/still_water.yaml              0.02       1.0"
    "still_water_slope still_water_slope/still_water_slope.yaml 0.02       1.0"
    "still_water_step still_water_step/still_water_step.yaml    0.02       1.0"
    "dam_break        dam_break/dam_break.yaml                  0.007305   0.4  time.output_interval=0.01"
    "standing_wave    standing_wave/standing_wave.yaml          0.05       3.6"
    "still_water      still_water/still_water.yaml              0.01       1.0"
    "still_water_slope still_water_slope/still_water_slope.yaml 0.01       1.0"
    "still_water_step still_water_step/still_water_step.yaml    0.01       1.0"
    "dam_break        dam_break/dam_break.yaml                  0.0036525  0.4  time.output_interval=0.01"
    "standing_wave    standing_wave/standing_wave.yaml          0.025      3.6"
    "still_water      still_water/still_water.yaml              0.005      1.0"
    "still_water_slope still_water_slope/still_water_slope.yaml 0.005      1.0"
    "still_water_step still_water_step/still_water_step.yaml    0.005      1.0"
    "standing_wave    standing_wave/standing_wave.yaml          0.0125     2.4"
    "dam_break        dam_break/dam_break.yaml                  0.00182625 0.2  time.output_interval=0.01"
)

MANIFEST=$OUT_ROOT/runs.tsv
printf 'case\tdx\tdir\texit\tend\tseconds\n' > "$MANIFEST"
DIRS=()
echo "isphbs: $SOURCE_BIN ($VERSION, built $BUILT); output: $OUT_ROOT; timeout ${RUN_TIMEOUT} s per run, $THREADS threads"
for line in "${RUNS[@]}"; do
    read -r name file dx end extra <<< "$line"
    dir=$OUT_ROOT/$name/dx_$dx
    log=$OUT_ROOT/logs/${name}_dx_$dx.log
    DIRS+=("$dir")
    if [ "$REUSE" = 1 ] && [ -f "$dir/summary.json" ]; then
        echo "[$(date +%H:%M:%S)] $name dx=$dx: kept (REUSE=1)"
        printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$dx" "$dir" 0 "$end" "" >> "$MANIFEST"
        continue
    fi
    rm -rf "$dir"
    mkdir -p "$(dirname "$dir")"
    sets=(--set "fluid.dx=$dx" --set "time.end=$end")
    for kv in ${extra:-}; do sets+=(--set "$kv"); done
    echo "[$(date +%H:%M:%S)] $name dx=$dx end=$end s ..."
    start=$SECONDS
    timeout --kill-after=30 "$RUN_TIMEOUT" "$ISPHBS" run "$HERE/$file" --out "$dir" \
        "${sets[@]}" --quiet --threads "$THREADS" > "$log" 2>&1
    rc=$?
    took=$((SECONDS - start))
    status=$("$PYTHON" -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' \
             "$dir/summary.json" 2>/dev/null || echo "no summary.json")
    [ "$rc" = 124 ] || [ "$rc" = 137 ] && status="killed after ${RUN_TIMEOUT} s timeout"
    echo "    exit $rc after ${took} s: $status"
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$dx" "$dir" "$rc" "$end" "$took" >> "$MANIFEST"
done

echo "plots -> $IMG_DIR"
existing=()
for d in "${DIRS[@]}"; do [ -d "$d" ] && existing+=("$d"); done
if [ "${#existing[@]}" -gt 0 ]; then
    "$PYTHON" "$REPO/docs/plots/plot_cases.py" "${existing[@]}" --out "$IMG_DIR" \
        || echo "run_validation.sh: plot_cases.py failed (exit $?)" >&2
fi

TABLE=$OUT_ROOT/validation_table.md
{
echo "Validation sweep $(date '+%Y-%m-%d %H:%M'), $VERSION (binary built $BUILT),"
echo "$THREADS threads, timeout $RUN_TIMEOUT s per run. Errors are relative, as in summary.json."
echo
"$PYTHON" - "$MANIFEST" "$RUN_TIMEOUT" <<'EOF'
import csv, json, os, sys

try:
    import h5py
except ImportError:
    h5py = None

manifest, timeout = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(manifest), delimiter="\t"))


def last_snapshot_time(run_dir):
    """Time of the last snapshot a killed run left, or None."""
    try:
        with h5py.File(os.path.join(run_dir, "particles.h5"), "r", locking=False) as f:
            return max(float(g.attrs["time"]) for g in f["snapshots"].values())
    except Exception:
        return None


def cell(x):
    return str(x).replace("|", "\\|").replace("\n", " ")


print("| case | dx (m) | particles fluid / total | steps | t reached / end (s) | wall time (s) "
      "| µs/particle-step | PPE it. mean | status | reference errors (tolerance) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    path = os.path.join(r["dir"], "summary.json")
    s = json.load(open(path)) if os.path.exists(path) else None
    rc = r["exit"]
    if s is None:
        status = (f"killed after {timeout} s timeout" if rc in ("124", "137")
                  else f"exit code {rc}, no summary.json")
        t_last = last_snapshot_time(r["dir"]) if h5py else None
        reached = f"≥ {t_last:.3g} (last snapshot)" if t_last is not None else "–"
        cells = [r["case"], r["dx"], "–", "–", f"{reached} / {r['end']}",
                 r["seconds"] or "–", "–", "–", status, "–"]
    else:
        p = s.get("particles", {})
        total = sum(v for v in p.values() if isinstance(v, (int, float)))
        refs = []
        for ref in s.get("references", []):
            err, tol = ref.get("error"), ref.get("tolerance")
            verdict = "pass" if ref.get("pass") else "FAIL"
            e = f"{err:.3g}" if isinstance(err, (int, float)) else f"n/a ({ref.get('note', '')})"
            refs.append(f"{ref['name']}: {e} ({tol:g}, {verdict})" if tol is not None
                        else f"{ref['name']}: {e}")
        status = s.get("status", "?")
        if rc in ("124", "137"):
            status += f" (killed after {timeout} s timeout)"
        elif rc not in ("0", ""):
            status += f" (exit code {rc})"
        cells = [r["case"], r["dx"], f"{p.get('fluid', '?')} / {total}", s.get("steps", "–"),
                 f"{s.get('simulated_time', float('nan')):.4g} / {r['end']}",
                 f"{s.get('wall_time_s', float('nan')):.1f}",
                 f"{s.get('us_per_particle_step', float('nan')):.1f}",
                 f"{s.get('ppe_iterations_mean', float('nan')):.1f}", status,
                 "; ".join(refs) or "–"]
    print("| " + " | ".join(cell(c) for c in cells) + " |")
EOF
} > "$TABLE"
echo
cat "$TABLE"
echo
echo "table: $TABLE"
