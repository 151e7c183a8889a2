#!/usr/bin/env bash
# The README's second command: set up, build, and run the whole test suite (what CI runs).
#   scripts/run-tests.sh              Release build in build/, all tests
#   scripts/run-tests.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer build in
#                                     build-asan/, all tests
#   scripts/run-tests.sh --fuzz       clang + libFuzzer build in build-fuzz/, each fuzz target for
#                                     60 s from its seed corpus (CI runs all three)
set -euo pipefail
cd "$(dirname "$0")/.."
# The cores to build and test on, counted before the exports below: GNU nproc follows
# OMP_NUM_THREADS, and with it set to 1 every build and ctest here ran one job at a time (CI from
# 2026-12-12 on: the builds took twice as long on its two cores).
jobs=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)
# ctest runs the tests side by side on every core: OpenBLAS's own threads (behind CHOLMOD) would
# oversubscribe them and spin (measured: a 45k factorisation 5.4 s instead of 1.1 s under load).
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}
# The same for the OpenMP bond kernel (from 32,768 bonds on): libgomp's spinning waits made two
# threads about 12x slower than one on the busy 2-core machine. The thread-count tests set their
# own thread numbers.
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
# Sanitizer builds at -O1 with line tables only: the reports keep function, file and line, and the
# build is about 40 % faster than at -O2 -g (measured: calibration.cpp 27 s against 45 s), which
# matters on CI's two cores (three builds and the suite twice in 90 minutes).
sanitizer_flags=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG")
if [ "${1:-}" = "--fuzz" ]; then
  bash scripts/install-deps.sh
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBC_FUZZ=ON \
    -DTBC_BUILD_TESTS=OFF -DTBC_BUILD_BENCH=OFF "${sanitizer_flags[@]}"
  cmake --build build-fuzz -j"$jobs" --target fuzz_scene fuzz_label_mask fuzz_mask_metadata fuzz_packing_reader fuzz_results_reader fuzz_packing_content fuzz_results_content
  cd build-fuzz
  # Each fuzzer is one process on one core: run them side by side.
  ctest --output-on-failure -L fuzz -j"$jobs"
elif [ "${1:-}" = "--sanitize" ]; then
  bash scripts/install-deps.sh
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBC_SANITIZE=ON -DTBC_BUILD_BENCH=OFF \
    "${sanitizer_flags[@]}"
  cmake --build build-asan -j"$jobs"
  cd build-asan
  # halt_on_error: a sanitizer report fails the test that caused it.
  export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
  # Two long accuracy runs are left out here: they go through no code that the shorter pipeline
  # and halo tests do not (reference_cell_small runs the same four tools and effects, the 1000-disc
  # halo test the same creep path), and under the sanitizers they took 195 s of the suite's 870 s.
  ctest --output-on-failure -j"$jobs" --timeout 1800 \
    -E '^(pipeline\.tbc\.physical_checks|effects\.NortonCreep\.HaloCellsExponentThreeWithinOnePercentAt4000Discs)$'
else
  bash scripts/build.sh
  cd build
  ctest --output-on-failure -j"$jobs" --timeout 900
fi
