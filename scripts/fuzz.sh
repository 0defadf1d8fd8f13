#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang, ASan and UBSan in build-fuzz, and runs each
# for a bounded time, with its dictionary fuzz/<name>.dict, on a copy of its seed corpus
# (fuzz/corpus/<name>), so the repository is never written to. Fails (exit 1) if any fuzzer
# finds a crash, a sanitizer report, an escaped exception, a timeout or an out-of-memory input,
# and prints the path of the reproducer.
#
# Usage: scripts/fuzz.sh [SECONDS] [FUZZER...]
#   SECONDS  per fuzzer, default 30
#   FUZZER   gltf, pts, options (default: all three, one after the other)
# Environment: JOBS (build parallelism, default nproc), FUZZ_WORK (where corpora copies, logs
# and artifacts go; default build-fuzz/run-<time>), FUZZ_CMAKE_ARGS (extra configure arguments),
# FUZZ_SEED (libFuzzer's -seed; default a new one each run). CI gives a fixed seed so that what it
# explores is what a developer's run with the same seed explored (up to where time stops it), and
# a new finding shows up on a developer's machine rather than as a CI failure nobody can repeat.
#
# Needs clang and libFuzzer: apt-get install -y clang libclang-rt-14-dev on Debian 12.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-30}
shift || true
if [ $# -gt 0 ]; then fuzzers=("$@"); else fuzzers=(gltf pts options); fi
case $seconds in '' | *[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, not '$seconds'" >&2; exit 2 ;; esac
build=$root/build-fuzz
jobs=${JOBS:-$(nproc)}

if ! command -v clang++ > /dev/null; then
  echo "fuzz.sh: clang++ not found (apt-get install -y clang libclang-rt-14-dev)" >&2
  exit 2
fi
mkdir -p "$build"
# shellcheck disable=SC2086
CC=clang CXX=clang++ cmake -S . -B "$build" -DDAYFLUX_FUZZ=ON -DDAYFLUX_SANITIZE=ON \
  -DDAYFLUX_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo ${FUZZ_CMAKE_ARGS:-} > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; echo "fuzz.sh: configuring $build failed" >&2; exit 2; }
cmake --build "$build" -j"$jobs" --target "${fuzzers[@]/#/fuzz_}"

work=${FUZZ_WORK:-$build/run-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$work"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:check_initialization_order=1:strict_init_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

failed=()
for name in "${fuzzers[@]}"; do
  exe=
  for candidate in "$build/fuzz/fuzz_$name" "$build/fuzz_$name"; do
    if [ -x "$candidate" ]; then exe=$candidate; break; fi
  done
  if [ -z "$exe" ]; then echo "fuzz.sh: fuzz_$name was not built" >&2; exit 2; fi
  if [ ! -d "fuzz/corpus/$name" ]; then echo "fuzz.sh: no corpus fuzz/corpus/$name" >&2; exit 2; fi
  corpus=$work/corpus-$name
  artifacts=$work/artifacts-$name
  log=$work/fuzz_$name.log
  rm -rf "$corpus" "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  cp -R "fuzz/corpus/$name/." "$corpus/"
  echo "fuzz.sh: fuzz_$name for $seconds s (log $log)"
  dict=()
  if [ -f "fuzz/$name.dict" ]; then dict=(-dict="$root/fuzz/$name.dict"); fi
  status=0
  seed=()
  if [ -n "${FUZZ_SEED:-}" ]; then seed=(-seed="$FUZZ_SEED"); fi
  "$exe" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    "${seed[@]}" "${dict[@]}" -artifact_prefix="$artifacts/" "$corpus" > "$log" 2>&1 || status=$?
  final_stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -1; }
  echo "fuzz.sh: fuzz_$name: exit $status, $(final_stat number_of_executed_units) runs," \
       "$(final_stat average_exec_per_sec) exec/s, $(final_stat new_units_added) new inputs," \
       "peak RSS $(final_stat peak_rss_mb) MB"
  reproducers=$(find "$artifacts" -type f ! -name 'slow-unit-*' | sort)
  if [ "$status" -ne 0 ] || [ -n "$reproducers" ]; then
    failed+=("$name")
    echo "fuzz.sh: fuzz_$name FAILED; the end of its log:" >&2
    tail -n 60 "$log" >&2
    for r in $reproducers; do
      echo "fuzz.sh: reproducer: $r" >&2
      echo "  reproduce: $exe $r" >&2
      echo "  minimise:  $exe -minimize_crash=1 -max_total_time=120 -exact_artifact_path=$r.min $r" >&2
    done
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: failed: ${failed[*]} (everything is under $work)" >&2
  exit 1
fi
echo "fuzz.sh: no crashes (${fuzzers[*]}, $seconds s each)"
