#!/usr/bin/env bash
# Builds dayflux with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan (gcc is fine)
# and runs the whole ctest suite under them, leak checking included.
#
# Mesa (llvmpipe, softpipe), LLVM's JIT and glvnd run inside the GL test processes without
# sanitizer instrumentation; leaks allocated inside them are suppressed (scripts/lsan.supp). Any
# other report (ASan, LSan, UBSan) fails the test it happens in, and so this script.
#
# EGL: libEGL_mesa dlcloses the DRI driver (swrast_dri.so, Mesa's gallium megadriver) in
# eglTerminate, before LeakSanitizer looks at the heap at exit. What the driver still held then
# shows up as "indirect leaks" allocated from an unmapped "<unknown module>", which no
# suppression can name. The test processes therefore get the driver preloaded, so it stays
# mapped (and what it holds stays reachable from its globals). ASan wants to be first in the
# library list; verify_asan_link_order=0 lets the preload come before it, which is harmless here
# (the preloaded driver defines no allocator, so malloc still resolves to ASan's). Before the
# suite, three tiny programs built with the same flags check that a heap overflow, a leak and
# signed overflow in code of ours do fail under these settings (so that a suppression or option
# that hid everything would not pass unnoticed).
#
# Usage: scripts/sanitize.sh [extra ctest arguments, e.g. -R 'gltf|cli']
# Environment: JOBS (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=$root/build-asan
jobs=${JOBS:-$(nproc)}
start=$(date +%s)

# -O1 -g1: what ASan recommends, with line numbers in reports (the build took 345 s on the 2-core
# machine, against 567 s at -O2 -g; the tests ran as fast).
cmake -S . -B "$build" -DDAYFLUX_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1"
cmake --build "$build" -j"$jobs"
built=$(date +%s)

export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:check_initialization_order=1:strict_init_order=1
export LSAN_OPTIONS=suppressions=$root/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

preload=
for dri in /usr/lib/*/dri/swrast_dri.so; do
  if [ -f "$dri" ]; then preload=$dri; break; fi
done
if [ -n "$preload" ]; then
  echo "sanitize.sh: preloading $preload into the tests (see the comment at the top)"
  ASAN_OPTIONS=$ASAN_OPTIONS:verify_asan_link_order=0
fi
test_preload=${preload}${LD_PRELOAD:+:$LD_PRELOAD}

# The canaries, run exactly as the tests are: each must fail, with its report.
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
canary=$build/sanitizer-canary
mkdir -p "$canary"
cat > "$canary/canary.cpp" <<'CPP'
#include <cstdlib>
#include <cstring>
#include <climits>
int main(int argc, char** argv) {
  if (argc < 2) return 2;
  if (std::strcmp(argv[1], "overflow") == 0) {
    volatile int n = 8;
    int* p = new int[n];
    p[n] = 1;
    int r = p[0];
    delete[] p;
    return r;
  }
  if (std::strcmp(argv[1], "leak") == 0) {
    static void* volatile lost = nullptr;
    lost = std::malloc(64);
    lost = nullptr;
    return 0;
  }
  if (std::strcmp(argv[1], "ub") == 0) {
    volatile int big = INT_MAX;
    return big + argc > 0 ? 0 : 1;
  }
  return 2;
}
CPP
"$cxx" -g -O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined \
  "$canary/canary.cpp" -o "$canary/canary"
for kind in overflow leak ub; do
  if LD_PRELOAD=$test_preload "$canary/canary" "$kind" > "$canary/$kind.log" 2>&1; then
    echo "sanitize.sh: the $kind canary exited 0: the sanitizers would not catch this in our code" >&2
    cat "$canary/$kind.log" >&2
    exit 1
  fi
  if ! grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:' "$canary/$kind.log"; then
    echo "sanitize.sh: the $kind canary failed without a sanitizer report" >&2
    cat "$canary/$kind.log" >&2
    exit 1
  fi
done
echo "sanitize.sh: canaries caught (heap overflow, leak, signed overflow)"

status=0
LD_PRELOAD=$test_preload ctest --test-dir "$build" --output-on-failure -j"$jobs" "$@" || status=$?
end=$(date +%s)
echo "sanitize.sh: build $((built - start)) s, tests $((end - built)) s, ctest exit $status"
exit "$status"
