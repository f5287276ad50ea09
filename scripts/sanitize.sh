#!/usr/bin/env bash
# `make test-sanitize`: the test suite under sanitizers, in build directories of their own.
#   build-asan: AddressSanitizer + UndefinedBehaviorSanitizer, every ctest test except the labels
#               fuzz and sanitize (the fuzzers and `make test`'s sanitizer subset build their own
#               instrumented copies of glint).
#   build-tsan: ThreadSanitizer, the unit and robustness tests with GLINT_THREADS=4 so the tile
#               rasterizer and the parallel front end run on several workers (robustness.gl.threads
#               also runs several contexts on several threads).
# Both builds use clang (scripts/setup.sh installs it for the fuzzers): GCC 12 with
# -fsanitize=address,undefined spent more than 6 CPU-minutes and 1 GB on src/texture/sampler.cpp
# alone without finishing, clang builds it in 9 CPU-seconds.
# Any sanitizer report fails the test it happens in (halt_on_error / abort_on_error). Both builds
# run even when the first fails; the script ends with one line per build and exits 1 if any failed.
# Usage: scripts/sanitize.sh [asan|tsan]...   Environment: JOBS (default: number of cores).
set -uo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh || { echo "sanitize.sh: scripts/setup.sh failed" >&2; exit 1; }
jobs=${JOBS:-$(nproc)}
which=("$@")
[ ${#which[@]} -eq 0 ] && which=(asan tsan)
for kind in "${which[@]}"; do
  case "$kind" in
    asan | tsan) ;;
    *) echo "sanitize.sh: unknown build '$kind' (asan or tsan)" >&2; exit 2 ;;
  esac
done

compiler=()
if command -v clang++ >/dev/null && command -v clang >/dev/null; then
  compiler=(-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)
else
  echo "sanitize.sh: clang not found, using the default compiler (slow with sanitizers)" >&2
fi
if command -v ccache >/dev/null; then
  compiler+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

# build DIR SANITIZERS: configures and builds everything in DIR; returns non-zero with a message.
build() {
  local log="$1/sanitize-build.log"
  mkdir -p "$1"
  echo "sanitize.sh: building $1 (-fsanitize=$2), log in $log"
  if ! cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLINT_SANITIZE="$2" -DGLINT_BUILD_BENCHMARKS=OFF \
      "${compiler[@]}" >"$log" 2>&1 || ! cmake --build "$1" -j "$jobs" >>"$log" 2>&1; then
    echo "sanitize.sh: building $1 failed; the end of $log:" >&2
    tail -n 30 "$log" >&2
    return 1
  fi
}

# Mesa (the oracle's reference, loaded into the instrumented oracle programs) keeps allocations
# alive at exit; only glint's own leaks count.
lsan_suppressions="$PWD/scripts/lsan_mesa.supp"

declare -A result
status=0
for kind in "${which[@]}"; do
  case "$kind" in
    asan)
      if build build-asan address,undefined; then
        # The viewer test (viewer_xvfb) runs SDL, X11 and D-Bus, whose libraries keep allocations
        # at exit, some from modules unloaded by then (no stack to suppress them by): it runs
        # with memory errors checked and leaks not.
        (cd build-asan &&
          export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 &&
          ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
          LSAN_OPTIONS="suppressions=$lsan_suppressions:print_suppressions=0" \
          ctest --output-on-failure -j "$jobs" -LE 'fuzz|sanitize' -E '^viewer_xvfb$' &&
          ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1 \
          ctest --output-on-failure -j "$jobs" -R '^viewer_xvfb$')
        rc=$?
        result[asan]=$([ $rc -eq 0 ] && echo passed || echo "FAILED (see build-asan/Testing/Temporary/LastTest.log)")
      else
        rc=1
        result[asan]="FAILED to build (see build-asan/sanitize-build.log)"
      fi ;;
    tsan)
      if build build-tsan thread; then
        (cd build-tsan &&
          GLINT_THREADS=4 TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
          ctest --output-on-failure -j "$jobs" -L 'unit|robustness')
        rc=$?
        result[tsan]=$([ $rc -eq 0 ] && echo passed || echo "FAILED (see build-tsan/Testing/Temporary/LastTest.log)")
      else
        rc=1
        result[tsan]="FAILED to build (see build-tsan/sanitize-build.log)"
      fi ;;
  esac
  [ $rc -eq 0 ] || status=1
done
for kind in "${which[@]}"; do echo "sanitize.sh: $kind ${result[$kind]}"; done
exit $status
