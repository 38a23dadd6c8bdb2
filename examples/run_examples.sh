#!/usr/bin/env bash
# Every example scene is valid and runs: `fvpm check`, then 30 steps of `fvpm run`, which must
# write the run's files with a snapshot series ParaView opens (run.pvd listing .vtp files).
# Usage: run_examples.sh FVPM_BINARY SOURCE_DIR
set -u
fvpm=$1 src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
for scene in "$src"/examples/*.toml; do
  name=$(basename "$scene" .toml) out=$tmp/$name
  if "$fvpm" check "$scene" > /dev/null 2> "$tmp/$name.err" &&
     "$fvpm" run "$scene" --set run.max_steps=30 --quiet --out "$out" 2>> "$tmp/$name.err" &&
     [ -s "$out/summary.json" ] && [ -s "$out/final.csv" ] && grep -q 'file="snap_00000.vtp"' "$out/run.pvd" &&
     [ -s "$out/snap_00000.vtp" ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1)); echo "FAIL $name"; sed 's/^/  /' "$tmp/$name.err"
  fi
done
echo "examples: $pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
