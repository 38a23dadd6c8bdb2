#!/usr/bin/env bash
# Command-line contract of `fvpm`: bad input gives a one-line error naming file, key and value,
# and a distinct non-zero exit code; nothing is written for a refused run.
# Usage: cli_tests.sh FVPM_BINARY SOURCE_DIR
set -u
fvpm=$1; src=$2; here=$src/verification/cli
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
expect() {  # expect NAME EXIT_CODE REGEX -- command...
  local name=$1 code=$2 regex=$3; shift 4
  "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  local lines; lines=$(wc -l <"$tmp/err")
  if [ "$rc" -eq "$code" ] && { [ -z "$regex" ] || grep -Eq -e "$regex" "$tmp/err"; } &&
     { [ "$code" -eq 0 ] || [ "$lines" -eq 1 ]; }; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1)); echo "FAIL $name: exit $rc (want $code), stderr:"; sed 's/^/  /' "$tmp/err"
  fi
}
scene=$src/verification/cases/laplace.toml
expect unknown_key 2 "unknown_key.toml:3: .*'fluid.viscosity'" -- "$fvpm" check "$here/bad_scenes/unknown_key.toml"
expect negative_sigma 2 "negative_sigma.toml:2: key 'fluid.sigma' = -1.*>= 0" -- "$fvpm" check "$here/bad_scenes/negative_sigma.toml"
expect wrong_type 2 "wrong_type.toml:2: key 'drop.L_over_dx'" -- "$fvpm" check "$here/bad_scenes/wrong_type.toml"
expect syntax 2 "syntax.toml:1" -- "$fvpm" check "$here/bad_scenes/syntax.toml"
expect theta_range 2 "theta_e.*180" -- "$fvpm" check "$here/bad_scenes/theta_out_of_range.toml"
expect non_ascii 2 "non_ascii.toml:2:1: byte 0xcc" -- "$fvpm" check "$here/bad_scenes/non_ascii.toml"
expect missing_scene 2 "nonexistent.toml" -- "$fvpm" check "$tmp/nonexistent.toml"
expect bad_set 2 "--set: key 'fluid.mu' = -2" -- "$fvpm" run "$scene" --set fluid.mu=-2 --out "$tmp/r1"
# /proc refuses new files even to root, so this folder is unwritable on every machine.
expect unwritable_out 3 "/proc/fvpm_out" -- "$fvpm" run "$scene" --set run.t_end=0.01 --out /proc/fvpm_out --quiet
expect cloud_missing_column 2 "bad_cloud_missing_column.csv:1: missing column 'R'" -- "$fvpm" geometry "$here/bad_cloud_missing_column.csv" --out "$tmp/g.csv"
expect cloud_nan 2 "bad_cloud_nan.csv:3: column 'x'" -- "$fvpm" geometry "$here/bad_cloud_nan.csv" --out "$tmp/g.csv"
[ ! -e "$tmp/r1" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL refused run left $tmp/r1"; }
expect good_run 0 "" -- "$fvpm" run "$scene" --set run.t_end=0.01 --set drop.L_over_dx=8 --out "$tmp/ok" --quiet
for f in scene.toml history.csv final.csv summary.json run.pvd; do
  [ -s "$tmp/ok/$f" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL good run lacks $f"; }
done
ls "$tmp/ok" | grep -q '\.tmp$' && { fail=$((fail + 1)); echo "FAIL temporary files left"; } || pass=$((pass + 1))
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
