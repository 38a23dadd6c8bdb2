#!/usr/bin/env bash
# The .vtp snapshots and run.pvd of `fvpm run` read back with VTK's own XML reader
# (verification/vtk/read_back.py, python3-vtk9 from ci/install-deps): a drop on a wall (particles
# and walls) and the cylinder impact (particles, body, walls, on a symmetry line). Then the drop
# with a snapshot every step, rerun into its folder with fewer snapshots, which must leave none of
# the first run's behind, and damaged copies, which read_back.py must refuse. Exit 0 only if all
# pass.
# Usage: vtk_test.sh FVPM_BINARY SOURCE_DIR
set -u
fvpm=$1 src=$2
here=$src/verification/vtk
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# The python3 that has VTK: $FVPM_PYTHON, else the system's (python3-vtk9 installs there), else
# the first on PATH.
py=""
for cand in "${FVPM_PYTHON:-}" /usr/bin/python3 python3; do
  [ -n "$cand" ] && "$cand" -c 'import vtk' 2>/dev/null && { py=$cand; break; }
done
if [ -z "$py" ]; then
  echo "FAIL no python3 with 'import vtk': install python3-vtk9 (ci/install-deps), or set FVPM_PYTHON"
  exit 1
fi
pass=0 fail=0
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL $*"; }
run() {  # run NAME SCENE [--set ...]: fvpm run into $tmp/NAME
  local name=$1 scene=$2; shift 2
  if "$fvpm" run "$scene" "$@" --quiet --out "$tmp/$name" 2>"$tmp/$name.err"; then ok; else
    ko "fvpm run $name:"; sed 's/^/  /' "$tmp/$name.err"; fi
}
read_back() {  # read_back DIR: read_back.py passes
  if "$py" "$here/read_back.py" "$1" >"$tmp/rb.out" 2>&1; then ok; cat "$tmp/rb.out"; else
    ko "read_back $1:"; sed 's/^/  /' "$tmp/rb.out"; fi
}
refused() {  # refused WHAT DIR: read_back.py fails
  if "$py" "$here/read_back.py" "$2" >"$tmp/rb.out" 2>&1; then ko "read_back passed $1"; else ok; fi
}
short=(--set run.max_steps=40 --set output.snapshots=3)
run drop "$src/examples/drop_on_wall.toml" "${short[@]}"
read_back "$tmp/drop"
run impact "$src/examples/cylinder_impact.toml" "${short[@]}"
read_back "$tmp/impact"

# A snapshot every step (seven times, seven steps), then a rerun with one: only the rerun's files
# are left.
run rerun "$src/examples/drop_on_wall.toml" --set run.max_steps=6 --set output.snapshots=100000
[ -e "$tmp/rerun/snap_00006_walls.vtp" ] && ok || ko "rerun: the first run wrote no snap_00006_walls.vtp"
read_back "$tmp/rerun"
run rerun "$src/examples/drop_on_wall.toml" "${short[@]}"
read_back "$tmp/rerun"
[ ! -e "$tmp/rerun/snap_00006.vtp" ] && ok || ko "rerun: the first run's snap_00006.vtp is left"

# read_back.py itself: a stray snapshot, a missing part, a truncated file and a changed TIME fail.
damaged() {  # damaged NAME: a copy of the impact run to damage
  rm -rf "$tmp/$1"; cp -r "$tmp/impact" "$tmp/$1"; echo "$tmp/$1"
}
d=$(damaged stray); cp "$d/snap_00000.vtp" "$d/snap_00099.vtp"; refused "a stray snapshot" "$d"
d=$(damaged no_body); sed -i '/part="1"/d' "$d/run.pvd"; refused "a missing body part" "$d"
d=$(damaged truncated); head -c 2000 "$tmp/impact/snap_00000.vtp" >"$d/snap_00000.vtp"; refused "a truncated file" "$d"
d=$(damaged time); sed -i 's/timestep="0"/timestep="0.5"/' "$d/run.pvd"; refused "a TIME unlike the timestep" "$d"
echo "vtk: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
