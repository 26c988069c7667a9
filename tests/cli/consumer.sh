#!/usr/bin/env bash
# `cmake --install` into the build folder, then a separate CMake project finds it with
# find_package(ics), builds and runs: a MaxICS, the complete test, an exact MaxICS, a certified plan.
set -eu
build="$(cd "$1" && pwd)"; src="$(cd "$2" && pwd)"
prefix="$build/test-install"; work="$build/test-consumer"
rm -rf "$prefix" "$work"
cmake --install "$build" --prefix "$prefix" > /dev/null
test -f "$prefix/lib/cmake/ics/icsConfig.cmake"
test -f "$prefix/lib/cmake/ics/icsConfigVersion.cmake"
test -x "$prefix/bin/ics"
test -f "$prefix/include/ics/kernel/max_ics.hpp"
cmake -S "$src/tests/consumer" -B "$work" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > "$work.log" 2>&1 ||
  { cat "$work.log"; exit 1; }
cmake --build "$work" > "$work.build.log" 2>&1 || { cat "$work.build.log"; exit 1; }
"$work/consumer" "$src/data/rational-triangle.json" "$src/tests/cli/cases/plan-certified.json"
# The installed tool runs on its own.
"$prefix/bin/ics" --version
