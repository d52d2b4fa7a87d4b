#!/usr/bin/env bash
# Side by side with OpenFOAM (issue #5): the dam break of cases/dam_break/dam_break.yaml run by
# OpenFOAM v1912 interFoam (Debian package) and by isphbs on the same machine, in one run.
#
#   cases/dam_break/side_by_side/run.sh [OUT_DIR]      (default OUT_DIR: out/side_by_side)
#
# 1. Installs OpenFOAM from Debian if interFoam is missing (apt-get install -y openfoam).
# 2. Lane A (one core, nice): for each a/h in FOAM_RES, side_by_side.py writes an interFoam
#    case of the YAML's geometry (blockMeshDict, setFieldsDict, controlDict, fvSchemes,
#    fvSolution, transportProperties, turbulenceProperties, g, 0/ fields) to t = END, then
#    blockMesh, setFields, interFoam run serially; wall and CPU time of each are recorded.
#    Lane B (one core, nice, at the same time as lane A): isphbs --threads 1 for each a/dx in
#    SPH_RES (--set fluid.dx=a/N --set time.end=END), then the same with the case file's
#    time-step cap lifted (--set time.dt_max=DT_MAX; the case's 5e-4 s, not the CFL limit,
#    sets every step for t <= 0.12 s). Both lanes share the load alike while both run (lane A
#    is shorter: it ends during the isphbs a/80 run). Then
#    (back to back, alone): isphbs --threads 2 at the same resolutions, case file as is, with
#    OMP_WAIT_POLICY=passive: on a machine loaded beyond its cores libgomp's default
#    spin-waiting makes 2 threads 5-10x slower than 1 (measured here); one default-policy run
#    (a/dx in DEFAULT_POLICY_RES) shows it.
# 3. Front x(t) of each interFoam run from its alpha.water fields (written every 5 ms):
#    the alpha = 0.5 crossing along the bottom row of cells. Front error of both codes: rms
#    of the relative error against the case's `front` reference (converged interFoam,
#    cases/dam_break/reference/) over its window, the definition of
#    coupling/reference_error.cpp; isphbs's own value is read from summary.json.
# 4. Table (OUT_DIR/table.md, printed), wall-time ratio OpenFOAM/isphbs at equal front error,
#    plot (PNG, default docs/img/side_by_side_dam_break.png), the load average during the runs
#    (OUT_DIR/load.csv, sampled every 5 s).
#
# Environment: ISPHBS (default build/coupling/isphbs), FOAM_RES ("5 7 10 14 20 40": column
# width a over the cell size), SPH_RES ("20 40 80": a/dx), END (0.12 s, the front window),
# DT_MAX (0.002 s; empty: no lifted-cap runs), DEFAULT_POLICY_RES ("20"; empty: none),
# PNG (plot path), PYTHON (/usr/bin/python3), SPH_SET (space-separated KEY=VALUE overrides
# passed to every isphbs run as --set, e.g. "fluid.solver.preconditioner=ilu0"; default none:
# the case file as it is), WALLS (noSlip, the tutorial's walls, compared with the case's
# reference front_vs_interfoam; slip: free-slip walls for interFoam, compared with
# front_vs_interfoam_free_slip, docs/validation.md "The column at the left wall"). Not part
# of the tests or CI. About 7 min on
# the project's 2 cores at load 7-9 (mostly the isphbs a/80 runs).

set -u

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/../../.." && pwd)
CASE=$REPO/cases/dam_break/dam_break.yaml
OUT=${1:-$REPO/out/side_by_side}
mkdir -p "$OUT" || exit 1
OUT=$(cd "$OUT" && pwd)
PYTHON=${PYTHON:-/usr/bin/python3}
ISPHBS=${ISPHBS:-$REPO/build/coupling/isphbs}
FOAM_RES=${FOAM_RES:-"5 7 10 14 20 40"}
SPH_RES=${SPH_RES:-"20 40 80"}
END=${END:-0.12}
DT_MAX=${DT_MAX-0.002}
DEFAULT_POLICY_RES=${DEFAULT_POLICY_RES-"20"}
PNG=${PNG:-$REPO/docs/img/side_by_side_dam_break.png}
SPH_SET=${SPH_SET:-}
WALLS=${WALLS:-noSlip}
case $WALLS in
    noSlip) REFERENCE=front_vs_interfoam ;;
    slip) REFERENCE=front_vs_interfoam_free_slip ;;
    *) echo "run.sh: WALLS must be noSlip or slip, not '$WALLS'" >&2; exit 2 ;;
esac
SBS="$PYTHON $HERE/side_by_side.py"

if [ ! -x "$ISPHBS" ]; then
    echo "run.sh: no isphbs binary at '$ISPHBS' (build it, or set ISPHBS=...)" >&2
    exit 1
fi
mkdir -p "$OUT/bin" && cp "$ISPHBS" "$OUT/bin/isphbs" && ISPHBS=$OUT/bin/isphbs   # a rebuild during the run does not mix solvers

if ! command -v interFoam >/dev/null 2>&1 && [ ! -x /usr/bin/interFoam ]; then
    echo "== installing OpenFOAM (Debian package openfoam)"
    apt-get update && apt-get install -y openfoam || { echo "run.sh: apt-get install openfoam failed" >&2; exit 1; }
fi
# references.md section 9: the Debian package's environment (warns about missing bin/ helpers).
set +u   # the bashrc reads unset variables
source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1
set -u
export WM_PROJECT_DIR=/usr/share/openfoam

# A (column width) from the case file, the resolutions from it.
A=$($PYTHON -c "import yaml,sys; b=yaml.safe_load(open(sys.argv[1]))['fluid']['blocks'][0]['box']; print(b['max'][0]-b['min'][0])" "$CASE")

# timed NAME DIR CMD...: runs CMD in DIR (nice), appends "NAME wall cpu exit" to DIR/times.txt
# (wall and user + system CPU seconds of the process, from GNU time).
timed() {
    local name=$1 dir=$2; shift 2
    (cd "$dir" && /usr/bin/time -f "$name %e %U %S %x" -a -o "$dir/times.raw" nice "$@") > "$dir/log.$name" 2>&1
    tail -1 "$dir/times.raw" | awk '{ print $1, $2, $3 + $4, $5 }' >> "$dir/times.txt"
}

lane_openfoam() {
    for n in $FOAM_RES; do
        local h d
        h=$($PYTHON -c "print('%.8g' % ($A / $n))")
        d=$OUT/openfoam/a_$n
        rm -rf "$d"; mkdir -p "$d"
        $SBS foam-case "$CASE" "$d" "$h" "$END" --walls "$WALLS" > /dev/null || { echo "foam-case failed ($d)" >&2; continue; }
        timed blockMesh "$d" blockMesh
        timed setFields "$d" setFields
        timed interFoam "$d" interFoam
        echo "   OpenFOAM a/h = $n: $(awk '$1 == "interFoam" { printf "%.1f s wall, %.1f s CPU, exit %d", $2, $3, $4 }' "$d/times.txt")"
    done
}

# lane_isphbs THREADS DT_MAX POLICY RESOLUTIONS: isphbs runs; DT_MAX "" keeps the case file's
# time-step cap; POLICY "" keeps libgomp's default OMP_WAIT_POLICY, else it is set.
lane_isphbs() {
    local thr=$1 dtmax=$2 policy=$3 res=$4
    for n in $res; do
        local dx d extra=()
        dx=$($PYTHON -c "print('%.8g' % ($A / $n))")
        d=$OUT/isphbs/a_${n}_t$thr${dtmax:+_dtmax$dtmax}${policy:+_$policy}
        [ -n "$dtmax" ] && extra=(--set time.dt_max="$dtmax")
        for kv in $SPH_SET; do extra+=(--set "$kv"); done
        rm -rf "$d"; mkdir -p "$d"
        echo "{\"a_over_dx\": $n, \"threads\": $thr, \"dt_max\": \"${dtmax:-case}\", \"omp_wait_policy\": \"${policy:-default}\", \"set\": \"$SPH_SET\"}" > "$d/run.json"
        if [ -n "$policy" ]; then export OMP_WAIT_POLICY=$policy; else unset OMP_WAIT_POLICY; fi
        timed isphbs "$d" "$ISPHBS" run "$CASE" --out "$d" --quiet --threads "$thr" \
            --set fluid.dx="$dx" --set time.end="$END" "${extra[@]}"
        unset OMP_WAIT_POLICY
        echo "   isphbs a/dx = $n, $thr thread(s)${dtmax:+, dt_max $dtmax}${policy:+, OMP_WAIT_POLICY=$policy}: $(awk '$1 == "isphbs" { printf "%.1f s wall, %.1f s CPU, exit %d", $2, $3, $4 }' "$d/times.txt")"
    done
}

( while true; do echo "$(date +%s),$(cut -d' ' -f1-3 /proc/loadavg | tr ' ' ',')"; sleep 5; done ) > "$OUT/load.csv" &
LOAD_PID=$!
trap 'kill $LOAD_PID 2>/dev/null' EXIT

echo "== $(date '+%F %T') start; uptime: $(uptime)"
echo "   $("$ISPHBS" --version 2>&1 | head -1); OpenFOAM $(interFoam -help 2>/dev/null | grep -o 'OpenFOAM-[^ ]* ([0-9]*)' | head -1)"
date +%s > "$OUT/phase_start"
echo "== phase 1: interFoam (1 core) and isphbs --threads 1 side by side"
lane_openfoam &
PA=$!
( lane_isphbs 1 "" "" "$SPH_RES"; [ -n "$DT_MAX" ] && lane_isphbs 1 "$DT_MAX" "" "$SPH_RES" ) &
PB=$!
wait $PA $PB
date +%s > "$OUT/phase_two"
echo "== phase 2: isphbs --threads 2 (OMP_WAIT_POLICY=passive; default policy at a/dx = $DEFAULT_POLICY_RES), alone; uptime: $(uptime)"
lane_isphbs 2 "" passive "$SPH_RES"
[ -n "$DEFAULT_POLICY_RES" ] && lane_isphbs 2 "" "" "$DEFAULT_POLICY_RES"
date +%s > "$OUT/phase_end"
echo "== $(date '+%F %T') runs done; uptime: $(uptime)"
kill $LOAD_PID 2>/dev/null

for d in "$OUT"/openfoam/a_*; do
    postProcess -case "$d" -func writeCellCentres -time 0 > "$d/log.writeCellCentres" 2>&1 &&
        $SBS foam-front "$d" "$d/front.csv"
done
$SBS report "$OUT" "$CASE" "$PNG" "$REFERENCE"
