#!/usr/bin/env bash
# Hostile input and a failing machine against `fvpm` and `fvpm_verify` (docs/outputs.md, "Exit
# codes"). Every case runs under a memory cap and a timeout and must end with its documented exit
# code and one line on stderr naming what was wrong: no crash, no hang, no internal error, no
# silent acceptance. A refused run must leave its output folder exactly as it was: each one points
# --out at a copy of a finished run's folder and compares every file afterwards.
# Usage: hostile.sh FVPM FVPM_VERIFY SOURCE_DIR
set -u
abs() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }
fvpm=$(abs "$1"); verify=$(abs "$2"); src=$(cd "$3" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
pass=0; fail=0
memory_kb=4000000  # a cap far above any case here, far below what an unbounded allocation reaches
seconds=60
scene=$src/verification/cases/laplace/laplace.toml
small=(--set drop.L_over_dx=8 --set run.max_steps=20 --quiet)

# A finished run's folder: what every refused run's --out starts as.
"$fvpm" run "$scene" "${small[@]}" --checkpoint-every 10 --out "$tmp/previous" 2>/dev/null ||
  { echo "hostile: the reference run failed"; exit 1; }
digest() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 sha256sum; find . | sort) 2>/dev/null | sha256sum; }
previous=$(digest "$tmp/previous")

# expect NAME CODE REGEX -- command... : run capped, with OUT replaced by a fresh copy of the
# finished run's folder; checks the exit code, one stderr line matching REGEX, and the folder.
expect() {
  local name=$1 code=$2 regex=$3; shift 4
  local out=$tmp/out_$name args=() a
  rm -rf "$out"; cp -a "$tmp/previous" "$out"
  for a in "$@"; do args+=("${a//OUT/$out}"); done
  (ulimit -v $memory_kb; exec timeout -k 5 $seconds "${args[@]}") >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$? why=""
  [ "$rc" -eq 124 ] && why="hung (timeout ${seconds} s)"
  [ -z "$why" ] && [ "$rc" -ne "$code" ] && why="exit $rc, want $code"
  [ -z "$why" ] && [ "$(wc -l <"$tmp/stderr")" -ne 1 ] && why="stderr is not one line"
  [ -z "$why" ] && ! grep -Eq -e "$regex" "$tmp/stderr" && why="stderr does not match /$regex/"
  [ -z "$why" ] && grep -q "internal error" "$tmp/stderr" && why="reported as an internal error"
  [ -z "$why" ] && [ "$code" -ne 4 ] && [ "$(digest "$out")" != "$previous" ] && why="changed its output folder"
  if [ -z "$why" ]; then pass=$((pass + 1)); else
    fail=$((fail + 1)); echo "FAIL $name: $why; stderr:"; sed 's/^/  /' "$tmp/stderr" | head -5
  fi
}

# --- files that are not what they claim ---
mkdir "$tmp/folder"; mkfifo "$tmp/fifo"
head -c 2000000 /dev/zero | tr '\0' '#' >"$tmp/huge.toml"
truncate -s 3G "$tmp/huge.csv"
truncate -s 100G "$tmp/huge.bin"
expect scene_folder 3 "folder: cannot read scene file: it is a folder" -- "$fvpm" run "$tmp/folder" --out OUT
expect scene_fifo 3 "fifo: cannot read scene file: not a regular file" -- "$fvpm" run "$tmp/fifo" --out OUT
expect scene_device 3 "/dev/zero: cannot read scene file: not a regular file" -- "$fvpm" check /dev/zero
expect scene_too_large 2 "huge.toml: 2000000 bytes, more than the scene file limit" -- "$fvpm" run "$tmp/huge.toml" --out OUT
expect scene_missing 3 "none.toml: cannot read scene file: No such file" -- "$fvpm" run "$tmp/none.toml" --out OUT
expect checkpoint_device 3 "/dev/zero: cannot read checkpoint: not a regular file" -- "$fvpm" checkpoint /dev/zero
expect checkpoint_folder 3 "folder: cannot read checkpoint: it is a folder" -- "$fvpm" checkpoint "$tmp/folder"
expect checkpoint_too_large 2 "huge.bin: [0-9]+ bytes, more than the checkpoint limit" -- "$fvpm" checkpoint "$tmp/huge.bin"
expect restart_fifo 3 "fifo: cannot read checkpoint: not a regular file" -- "$fvpm" run "$scene" "${small[@]}" --restart "$tmp/fifo" --out OUT
expect cloud_device 3 "/dev/zero: cannot read cloud file: not a regular file" -- "$fvpm" geometry /dev/zero --out OUT/g.csv
expect cloud_too_large 2 "huge.csv: [0-9]+ bytes, more than the cloud file limit" -- "$fvpm" geometry "$tmp/huge.csv" --out OUT/g.csv

# --- output files that are not regular files: refused, and left as they are ---
cloud=$src/verification/cli/bad_cloud_nan.csv
printf 'x,y,R\n0,0,0.6\n1,0,0.6\n' >"$tmp/pair.csv"
echo kept >"$tmp/target.txt"; ln -s "$tmp/target.txt" "$tmp/link.csv"; mkfifo "$tmp/fifo.csv"
expect out_file_link 3 "cannot write '.*link.csv': it exists and is not a regular file" -- "$fvpm" geometry pair.csv --out "$tmp/link.csv"
expect out_file_fifo 3 "cannot write '.*fifo.csv': it exists and is not a regular file" -- "$fvpm" geometry pair.csv --out "$tmp/fifo.csv"
expect out_file_folder 3 "cannot write '.*folder': it exists and is not a regular file" -- "$fvpm" geometry pair.csv --out "$tmp/folder"
if [ "$(id -u)" = 0 ]; then  # a private null device: as root a rename over it would replace it
  mknod "$tmp/null.csv" c 1 3
  expect out_file_device 3 "cannot write '.*null.csv': it exists and is not a regular file" -- "$fvpm" geometry pair.csv --out "$tmp/null.csv"
  [ -c "$tmp/null.csv" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL out_file_device: the device was replaced"; }
fi
[ -L "$tmp/link.csv" ] && [ -p "$tmp/fifo.csv" ] && [ "$(cat "$tmp/target.txt")" = kept ] && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL out_file: a link, its target or a FIFO was changed"; }

# --- scenes whose consequences are absurd: refused before anything is allocated or written ---
expect bath_height 2 "key 'drop.height' = 10000000: the lattice has 25 x 2.5e\\+08 cells" -- \
  "$fvpm" run "$scene" --set drop.shape=rectangle --set drop.height=1e7 --out OUT
expect bath_memory 2 "key 'drop.height' = 5: 2e\\+07 particles need ~[0-9.]+ GB .*more than this machine" -- \
  "$fvpm" run "$scene" --set drop.shape=rectangle --set drop.height=5 --set drop.L_over_dx=2000 --out OUT
expect sound_speed 2 "key 'fluid.c0' = 1e\\+308: the first time step is .* \\(acoustic limit\\)" -- \
  "$fvpm" run "$scene" --set fluid.c0=1e308 --out OUT
expect viscosity 2 "key 'fluid.mu' = 1e\\+308: the first time step is .* \\(viscous limit\\)" -- \
  "$fvpm" run "$scene" --set fluid.mu=1e308 --out OUT
expect steps 2 "key 'fluid.c0' = 10: .* steps to run.t_end = 1000000 s; refused .* above 1e\\+09 steps" -- \
  "$fvpm" run "$scene" --set run.t_end=1e6 --set run.max_steps=100000000000 --out OUT
expect check_steps 2 "above 1e\\+09 steps" -- "$fvpm" check "$scene" --set run.t_end=1e6 --set run.max_steps=100000000000
expect name_newline 2 "key 'run.name' = \"a\\\\nb\": must be" -- "$fvpm" run "$scene" --set 'run.name="a
b"' --out OUT
expect name_comma 2 "key 'run.name' = \"a,b\": must be" -- "$fvpm" run "$scene" --set 'run.name="a,b"' --out OUT

# --- initial.from clouds: the scene, the key and the CSV line are named ---
printf 'x,y,u,v,m,R\n0,0,0,0,1,0.1\nnot-a-number,0,0,0,1,0.1\n' >"$tmp/malformed.csv"
printf 'x,y,R\n0,0,0.1\n' >"$tmp/columns.csv"
printf 'x,y,u,v,m,R\n0.1,0.1,0,0,1,0.1\n0.1,0.1,0,0,1,0.1\n' >"$tmp/coincident.csv"
for c in malformed columns coincident missing; do printf '[initial]\nfrom = "%s.csv"\n' $c >"$tmp/from_$c.toml"; done
printf '[initial]\nfrom = "/dev/zero"\n' >"$tmp/from_device.toml"
printf '[initial]\nfrom = "folder"\n' >"$tmp/from_folder.toml"
expect from_malformed 2 "from_malformed.toml: key 'initial.from' = 'malformed.csv': malformed.csv:3: column 'x' = 'not-a-number': not a number" -- \
  "$fvpm" run from_malformed.toml --out OUT
expect from_columns 2 "from_columns.toml: key 'initial.from' = 'columns.csv': columns.csv:1: missing column 'u'" -- \
  "$fvpm" run from_columns.toml --out OUT
expect from_coincident 2 "from_coincident.toml: key 'initial.from' = 'coincident.csv': particles 0 and 1 have the same centre" -- \
  "$fvpm" run from_coincident.toml --out OUT
expect from_missing 3 "from_missing.toml: key 'initial.from' = 'missing.csv': missing.csv: cannot read CSV file: No such file" -- \
  "$fvpm" run from_missing.toml --out OUT
expect from_device 3 "key 'initial.from' = '/dev/zero': /dev/zero: cannot read CSV file: not a regular file" -- \
  "$fvpm" run from_device.toml --out OUT
expect from_folder 3 "key 'initial.from' = 'folder': folder: cannot read CSV file: it is a folder" -- \
  "$fvpm" check from_folder.toml

# --- clouds for `fvpm geometry` whose lengths overflow the arithmetic ---
printf 'x,y,R\n-1e308,0,0.1\n1e308,0,0.1\n' >"$tmp/wide.csv"
printf 'x,y,R\n0,0,1e300\n1,0,1e300\n' >"$tmp/huge_radius.csv"
printf 'x,y,R\n' >"$tmp/empty.csv"
expect cloud_wide 2 "wide.csv:2: column 'x' = -1e308: must be finite and within" -- "$fvpm" geometry wide.csv --out OUT/g.csv
expect cloud_radius 2 "huge_radius.csv:2: column 'R' = 1e300: must be finite and within" -- "$fvpm" geometry huge_radius.csv --out OUT/g.csv
expect cloud_empty 2 "empty.csv: no particles after the header" -- "$fvpm" geometry empty.csv --out OUT/g.csv

# --- checkpoints: a valid checksum over an impossible state ---
# Layout (solver/include/fvpm/checkpoint.hpp): magic 8, version 4, size 8, then the RUN block (tag
# 4, length 8, scene hash 8, step 8, t 8, ...); the last 8 bytes are FNV-1a 64 of the rest.
reseal() {  # reseal IN OUT OFFSET: writes IN with a NaN double at OFFSET and its checksum made right
  python3 - "$@" <<'EOF'
import struct, sys
b = bytearray(open(sys.argv[1], 'rb').read())
b[int(sys.argv[3]):int(sys.argv[3]) + 8] = struct.pack('<d', float('nan'))
h = 14695981039346656037
for c in b[:-8]:
    h = ((h ^ c) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
b[-8:] = struct.pack('<Q', h)
open(sys.argv[2], 'wb').write(bytes(b))
EOF
}
reseal "$tmp/previous/checkpoint.bin" "$tmp/nan_t.bin" 48
expect checkpoint_nan_t 2 "nan_t.bin: t = nan: must be finite" -- "$fvpm" checkpoint "$tmp/nan_t.bin"
expect restart_nan_t 2 "nan_t.bin: t = nan: must be finite" -- "$fvpm" run "$scene" "${small[@]}" --restart "$tmp/nan_t.bin" --out OUT

# --- command-line values ---
expect walltime_nan 2 "--walltime nan: must be a finite number" -- "$fvpm" run "$scene" "${small[@]}" --walltime nan --out OUT
expect restart_empty 2 "--restart is empty" -- "$fvpm" run "$scene" "${small[@]}" --restart "" --out OUT
expect out_empty 2 "--out is empty" -- "$fvpm" run "$scene" "${small[@]}" --out ""
expect geometry_wall 2 "--wall '1,2,0,0': normal must be non-zero" -- "$fvpm" geometry "$cloud" --wall 1,2,0,0 --out OUT/g.csv
expect verify_out_proc 3 "fvpm_verify: --out '/proc/fvpm_x': cannot create" -- "$verify" --tier quick --case laplace --out /proc/fvpm_x
expect verify_out_device 3 "fvpm_verify: --out '/dev/null' exists and is not a folder" -- "$verify" --tier quick --case laplace --out /dev/null
expect verify_cases_missing 2 "fvpm_verify: --cases '/missing': not a folder" -- "$verify" --tier quick --cases /missing --out OUT

# --- a run that goes unstable: exit 4 with the step, time, particle and quantity ---
expect unstable 4 "unstable at step [0-9]+, t = [0-9.e-]+ s: particle [0-9]+ at \\(.*\\): (density|volume|velocity|position)" -- \
  "$fvpm" run "$scene" --set drop.L_over_dx=10 --set fluid.c0=0.5 --set run.cfl=1 --out OUT --quiet

# --- a failing machine ---
# A full disk: every write past 64 KB fails (RLIMIT_FSIZE with SIGXFSZ ignored gives EFBIG). The
# run stops with exit 3 naming the file, and leaves no temporary and no partial file behind.
full=$tmp/full
(trap '' XFSZ; ulimit -f 64; exec "$fvpm" run "$scene" --set drop.L_over_dx=40 --set run.max_steps=30 --quiet --out "$full") \
  2>"$tmp/stderr"; rc=$?
if [ $rc -eq 3 ] && [ "$(wc -l <"$tmp/stderr")" -eq 1 ] && grep -q "cannot write '$full/" "$tmp/stderr" &&
   ! ls -A "$full" | grep -q '\.tmp'; then pass=$((pass + 1)); else
  fail=$((fail + 1)); echo "FAIL full_disk: exit $rc (want 3), stderr:"; sed 's/^/  /' "$tmp/stderr"; ls -la "$full"
fi
# No memory: a run whose particles the process cannot hold stops with exit 3 and one line.
(ulimit -v 200000; exec "$fvpm" run "$scene" --set drop.L_over_dx=400 --set run.threads=1 --set run.max_steps=2 --quiet \
  --out "$tmp/no_memory") 2>"$tmp/stderr"; rc=$?
if [ $rc -eq 3 ] && [ "$(wc -l <"$tmp/stderr")" -eq 1 ] && grep -q "out of memory" "$tmp/stderr" &&
   [ ! -e "$tmp/no_memory" ]; then pass=$((pass + 1)); else
  fail=$((fail + 1)); echo "FAIL no_memory: exit $rc (want 3), stderr:"; sed 's/^/  /' "$tmp/stderr"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
