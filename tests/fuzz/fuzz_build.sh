#!/usr/bin/env bash
# tests/fuzz/fuzz_build.sh SOURCE_DIR FUZZ_BUILD_DIR — configures FUZZ_BUILD_DIR
# with clang 14 and SHOAL_FUZZ=ON (ccache when present) and builds only the
# fuzz targets, -j2: make test and make fuzz build Shoal with g++, libFuzzer
# needs clang, so the targets live in a build directory of their own.
set -euo pipefail
src="$1"
dir="$2"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [[ ! -f "$dir/CMakeCache.txt" ]]; then
  CC=clang-14 CXX=clang++-14 cmake -S "$src" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSHOAL_FUZZ=ON -DSHOAL_BUILD_TESTS=OFF -DSHOAL_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
fi
cmake --build "$dir" -j2 --target fuzz_scenario fuzz_wire fuzz_report
