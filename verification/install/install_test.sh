#!/usr/bin/env bash
# What a CMake user of fvpm does: `cmake --install` the build into a prefix, then configure, build
# and run a separate project (downstream/) that finds it with find_package(fvpm) and links
# fvpm::fvpm_core; and configure fvpm itself with -DFVPM_TESTS=OFF while CMake is told that
# Catch2, Google Benchmark and GSL do not exist, so building only the solver needs none of them.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -u
build=$1 src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
check() {  # check NAME -- command...: passes when the command succeeds (its output in $tmp/NAME.log)
  local name=$1; shift 2
  if "$@" > "$tmp/$name.log" 2>&1; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $name"; tail -20 "$tmp/$name.log"; fi
}
prefix=$tmp/prefix
check install -- cmake --install "$build" --prefix "$prefix"
check installed_files -- test -x "$prefix/bin/fvpm" -a -f "$prefix/include/fvpm/scene.hpp" \
  -a -f "$prefix/lib/cmake/fvpm/fvpmConfig.cmake" -a -f "$prefix/lib/libfvpm_core.a"
check installed_fvpm_runs -- "$prefix/bin/fvpm" info
check downstream_configure -- cmake -S "$src/verification/install/downstream" -B "$tmp/downstream" -DCMAKE_PREFIX_PATH="$prefix"
check downstream_build -- cmake --build "$tmp/downstream" -j 2
check downstream_runs -- "$tmp/downstream/downstream" "$src/verification/cases/laplace/laplace.toml"
check downstream_output -- grep -q "^steps 20 particles 100$" "$tmp/downstream_runs.log"
check solver_only_configure -- cmake -S "$src" -B "$tmp/solver_only" -DFVPM_TESTS=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_Catch2=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON -DCMAKE_DISABLE_FIND_PACKAGE_GSL=ON
check solver_only_has_no_tests -- bash -c "! grep -q fvpm_unit '$tmp/solver_only/Makefile'"
echo "install_test: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
