#!/bin/sh
# Runs the case-parser fuzz target for SECONDS on the shipped cases as seeds.
#   tests/fuzz/run_fuzzer.sh FUZZ_CASE_BINARY SECONDS WORK_DIR [libFuzzer options...]
# WORK_DIR gets corpus/ (seeds plus what the fuzzer keeps), artifacts/ (crashing,
# timing-out or leaking inputs: re-run one with `FUZZ_CASE_BINARY artifacts/FILE`) and
# fuzz.log. Exit status non-zero when the fuzzer found something.
set -eu
binary=$(realpath "$1"); seconds=$2; work=$3; shift 3
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$work/corpus" "$work/artifacts"
for case_file in "$source_dir"/cases/*/*.yaml; do
  cp "$case_file" "$work/corpus/seed_$(basename "$case_file")"
done
# The bodies' Bullet world and OpenMP threads are not what is fuzzed: one thread.
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
cd "$work"
"$binary" corpus -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
  -dict="$source_dir/tests/fuzz/case.dict" -artifact_prefix=artifacts/ -print_final_stats=1 "$@" 2>&1 | tee fuzz.log | grep -v '^#[0-9]*.*\(NEW\|REDUCE\|pulse\)' || true
# libFuzzer's own exit status is lost in the pipe: the artifacts say whether it found anything.
if [ -n "$(ls artifacts)" ]; then
  echo "run_fuzzer.sh: findings in $work/artifacts:" >&2
  ls -l artifacts >&2
  exit 1
fi
