#!/usr/bin/env bash
# Command-line contract of `fvpm`: bad input gives a one-line error naming file, key and value,
# and a distinct non-zero exit code; nothing is written for a refused run. Checkpoint/restart,
# stopping on SIGINT/SIGTERM and --walltime, and SIGKILL at random moments never leaving a
# half-written file under its final name.
# Usage: cli_tests.sh FVPM_BINARY SOURCE_DIR
set -u
fvpm=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); src=$2; here=$src/verification/cli  # absolute: some tests change folder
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
check() {  # check NAME -- command...: passes when the command succeeds
  local name=$1; shift 2
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $name"; fi
}
scene=$src/verification/cases/laplace/laplace.toml
# The build names its solver sources (solver/build_id.cmake): 16 hex digits, never "unknown".
check source_hash -- bash -c "'$fvpm' info | grep -Eq '^source hash: +[0-9a-f]{16}\$'"
expect unknown_key 2 "unknown_key.toml:3: .*'fluid.viscosity'" -- "$fvpm" check "$here/bad_scenes/unknown_key.toml"
expect negative_sigma 2 "negative_sigma.toml:2: key 'fluid.sigma' = -1.*>= 0" -- "$fvpm" check "$here/bad_scenes/negative_sigma.toml"
expect wrong_type 2 "wrong_type.toml:2: key 'drop.L_over_dx'" -- "$fvpm" check "$here/bad_scenes/wrong_type.toml"
expect syntax 2 "syntax.toml:1" -- "$fvpm" check "$here/bad_scenes/syntax.toml"
expect theta_range 2 "theta_e.*180" -- "$fvpm" check "$here/bad_scenes/theta_out_of_range.toml"
expect non_ascii 2 "non_ascii.toml:2:1: byte 0xcc" -- "$fvpm" check "$here/bad_scenes/non_ascii.toml"
expect body_off_symmetry 2 "body_off_symmetry.toml: key 'body.centre_x' = 0.5: must equal symmetry.x = 0" -- "$fvpm" check "$here/bad_scenes/body_off_symmetry.toml"
expect body_in_wall 2 "body_in_wall.toml: key 'body.centre' = .0, 0.1.: the body .radius 0.2. reaches wall.0" -- "$fvpm" check "$here/bad_scenes/body_in_wall.toml"
# A quarter scene: an odd lattice puts a row on the line y = 0; gravity would point across it.
quarter="--set symmetry.enabled=true --set symmetry.horizontal=true"
expect quarter_odd_lattice 2 "laplace.toml: key 'drop.L_over_dx' = 25: a lattice row lies on the mirror line y = symmetry.y = 0.*even drop.L_over_dx" -- "$fvpm" check "$scene" $quarter
expect quarter_gravity 2 "laplace.toml: key 'gravity.g_y' = -1: must be 0 with the horizontal symmetry line" -- "$fvpm" check "$scene" $quarter --set gravity.g_y=-1
# Refused by `fvpm run` (the bad-input corpus, bad_scenes/): exit 2, one line naming the file, key
# and value, and the output folder never created.
bad=$here/bad_scenes
refused() {  # refused NAME REGEX -- command...: as expect, plus "no $tmp/refused_NAME afterwards"
  local name=$1 regex=$2; shift 3
  expect "$name" 2 "$regex" -- "$@" --set run.t_end=0.001 --out "$tmp/refused_$name" --quiet
  check "${name}_no_output" -- [ ! -e "$tmp/refused_$name" ]
}
refused zero_dx "zero_dx.toml:3: key 'drop.L' = 0.0: must be > 0" -- "$fvpm" run "$bad/zero_dx.toml"
refused unknown_probe "unknown_probe.toml:4: unknown probe '\\[probe.raleigh\\]' \\(known: rayleigh, .*did you mean 'rayleigh'" -- \
  "$fvpm" run "$bad/unknown_probe.toml"
refused probe_without_wall "probe_without_wall.toml: key 'probe.contact_angle.enabled' = true: needs a drop on a wall" -- \
  "$fvpm" run "$bad/probe_without_wall.toml"
refused probe_set "--set: key 'probe.body_watch.sink_depth' = -1: must be >= 0 \\[m\\]" -- \
  "$fvpm" run "$scene" --set probe.body_watch.sink_depth=-1
refused zero_rho "zero_rho.toml:3: key 'fluid.rho0' = 0.0: must be > 0" -- "$fvpm" run "$bad/zero_rho.toml"
refused negative_rho "negative_rho.toml:3: key 'fluid.rho0' = -1.0: must be > 0" -- "$fvpm" run "$bad/negative_rho.toml"
refused support_too_small "support_too_small.toml:3: key 'kernel.R_over_dx' = 0.7: must be in \\[0.75, 3\\]" -- \
  "$fvpm" run "$bad/support_too_small.toml"
refused support_jitter "support_jitter.toml: key 'kernel.R_over_dx' = 1: must be >= 1.13.* when drop.jitter = 0.3" -- \
  "$fvpm" run "$bad/support_jitter.toml"
refused empty_fluid "empty_fluid.toml: key 'body.radius' = 2: .*the fluid is empty" -- "$fvpm" run "$bad/empty_fluid.toml"
refused empty_bath "empty_bath.toml: key 'drop.height' = 0.1: the bath has no lattice row" -- "$fvpm" run "$bad/empty_bath.toml"
refused lattice_in_wall "lattice_in_wall.toml: key 'drop.centre' = \\(0, 0\\): particle 0 at .* starts inside wall.0" -- \
  "$fvpm" run "$bad/lattice_in_wall.toml"
refused lattice_on_symmetry_line "lattice_on_symmetry_line.toml: key 'drop.L_over_dx' = 9: a lattice column lies on the mirror line x = symmetry.x = 0.5" -- \
  "$fvpm" run "$bad/lattice_on_symmetry_line.toml"
refused cloud_across_symmetry "cloud_across_symmetry.toml: key 'symmetry.x' = 0: particle 0 at .* is not on the modelled side x > 0" -- \
  env -C "$bad" "$fvpm" run cloud_across_symmetry.toml
refused contact_angle_off_mirror "contact_angle.toml: key 'drop.centre_x' = 0: must equal symmetry.x = 0.2 with \\[probe.contact_angle\\]" -- \
  "$fvpm" run "$src/verification/cases/contact_angle/contact_angle.toml" --set symmetry.enabled=true --set symmetry.x=0.2
# The cloud file's path is relative to the working folder: run from bad_scenes/.
refused initial_in_body "initial_in_body.toml: key 'initial.from' = 'initial_in_body.csv': particle 2 at \\(0.5, 0.5\\) starts inside the body" -- \
  env -C "$bad" "$fvpm" run initial_in_body.toml
expect missing_scene 3 "nonexistent.toml: cannot read scene file: No such file" -- "$fvpm" check "$tmp/nonexistent.toml"
# `fvpm check` ends the resolved scene with '#' lines, its hash and a cost estimate from the
# solver's own first step; its output is itself a scene, and checks to the same output.
check check_estimate -- bash -c "'$fvpm' check '$scene' | grep -Eq '^# estimate: 625 particles, dt = [0-9.e-]+ s \(acoustic\), [0-9,]+ steps to t_end = 10 s, ~[0-9.]+ (s|min) on 1 thread .*us per particle-step, reference/cost.md'"
check check_estimate_max_steps -- bash -c "'$fvpm' check '$scene' --set run.max_steps=30 | grep -Eq '^# estimate: .* 30 steps \(run.max_steps; t_end = 10 s needs [0-9,]+\)'"
check check_output_is_scene -- bash -c "'$fvpm' check '$scene' >'$tmp/resolved.toml' && '$fvpm' check '$tmp/resolved.toml' | cmp -s - <('$fvpm' check '$scene')"
# A start `fvpm run` refuses, `fvpm check` refuses too (it builds the initial state), printing nothing.
expect check_lattice_in_wall 2 "lattice_in_wall.toml: key 'drop.centre' = \\(0, 0\\): particle 0 at .* starts inside wall.0" -- \
  "$fvpm" check "$bad/lattice_in_wall.toml"
check check_refused_prints_nothing -- [ ! -s "$tmp/out" ]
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
ls "$tmp/ok" | grep -q '\.tmp\(\.\|$\)' && { fail=$((fail + 1)); echo "FAIL temporary files left"; } || pass=$((pass + 1))
# --- checkpoint and restart ---
small=(--set drop.L_over_dx=8 --set run.max_steps=40 --quiet)
ck=$tmp/ck
expect checkpoint_run 0 "" -- "$fvpm" run "$scene" "${small[@]}" --checkpoint-every 15 --out "$ck"
expect checkpoint_valid 0 "" -- "$fvpm" checkpoint "$ck/checkpoint.bin"
grep -q "step 30," "$tmp/out" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL checkpoint not at step 30"; }
head -c 1000 "$ck/checkpoint.bin" >"$tmp/trunc.bin"
cp "$ck/checkpoint.bin" "$tmp/flip.bin"
printf '\x55' | dd of="$tmp/flip.bin" bs=1 seek=600 conv=notrunc 2>/dev/null
expect restart_truncated 2 "trunc.bin: truncated checkpoint: 1000 of" -- \
  "$fvpm" run "$scene" "${small[@]}" --restart "$tmp/trunc.bin" --out "$tmp/r2"
head -c $(($(stat -c %s "$ck/checkpoint.bin") - 1)) "$ck/checkpoint.bin" >"$tmp/short1.bin"
: >"$tmp/empty.bin"
expect restart_one_byte_short 2 "short1.bin: truncated checkpoint: [0-9]+ of [0-9]+ bytes" -- \
  "$fvpm" run "$scene" "${small[@]}" --restart "$tmp/short1.bin" --out "$tmp/r2"
expect restart_empty 2 "empty.bin: not an fvpm checkpoint" -- \
  "$fvpm" run "$scene" "${small[@]}" --restart "$tmp/empty.bin" --out "$tmp/r2"
expect restart_flipped 2 "flip.bin: checkpoint checksum mismatch" -- \
  "$fvpm" run "$scene" "${small[@]}" --restart "$tmp/flip.bin" --out "$tmp/r2"
expect restart_other_scene 2 "checkpoint.bin: checkpoint of scene [0-9a-f]{16}, not of this scene" -- \
  "$fvpm" run "$scene" "${small[@]}" --set fluid.mu=0.02 --restart "$ck/checkpoint.bin" --out "$tmp/r2"
expect restart_not_checkpoint 2 "laplace.toml: not an fvpm checkpoint" -- \
  "$fvpm" run "$scene" "${small[@]}" --restart "$scene" --out "$tmp/r2"
expect restart_missing 3 "none.bin: cannot read checkpoint: No such file" -- \
  "$fvpm" run "$scene" "${small[@]}" --restart "$tmp/none.bin" --out "$tmp/r2"
check refused_restart_writes_nothing -- [ ! -e "$tmp/r2" ]
cp "$ck/final.csv" "$tmp/final_whole.csv"
expect restart_ok 0 "" -- "$fvpm" run "$scene" "${small[@]}" --restart "$ck/checkpoint.bin" --out "$ck"
check restart_same_final -- cmp -s "$ck/final.csv" "$tmp/final_whole.csv"
expect walltime 5 "stopped \(walltime\) at step [0-9]+.*--restart .*checkpoint.bin" -- \
  "$fvpm" run "$scene" --set drop.L_over_dx=16 --walltime 0.3 --out "$tmp/wt" --quiet
expect walltime_checkpoint 0 "" -- "$fvpm" checkpoint "$tmp/wt/checkpoint.bin"
check walltime_summary -- grep -q '"stop_reason": "walltime"' "$tmp/wt/summary.json"

# --- SIGINT, SIGTERM: finish the step, checkpoint, write the outputs so far, exit 128 + signal ---
# set -m: the run gets its own process group, so the shell does not make it ignore SIGINT.
sigrun=(run "$scene" --set drop.L_over_dx=16 --set run.t_end=0.2 --checkpoint-every 10 --quiet)
for sig in INT TERM; do
  d=$tmp/sig$sig
  set -m; "$fvpm" "${sigrun[@]}" --out "$d" 2>"$tmp/err" & pid=$!; set +m
  for _ in $(seq 250); do [ -e "$d/checkpoint.bin" ] && break; sleep 0.02; done  # the loop is running
  kill -$sig $pid; wait $pid; rc=$?
  want=$([ $sig = INT ] && echo 130 || echo 143)
  check "sig$sig exit $rc (want $want)" -- [ $rc -eq $want ]
  check "sig$sig summary" -- grep -q "\"stop_reason\": \"signal SIG$sig\"" "$d/summary.json"
  for f in history.csv final.csv; do check "sig$sig $f" -- [ -s "$d/$f" ]; done
  expect "sig${sig}_restart" 0 "" -- "$fvpm" "${sigrun[@]}" --restart "$d/checkpoint.bin" --out "$d"
  check "sig$sig restart summary" -- grep -q '"stop_reason": "t_end"' "$d/summary.json"
done

# --- SIGKILL at random moments of a run that writes all the time ---
ends_in_newline() { [ -s "$1" ] && [ -z "$(tail -c 1 "$1")" ]; }
csv_whole() {  # csv_whole FILE [ROWS]: every row as wide as the header, ends in a newline
  ends_in_newline "$1" && awk -F, -v rows="${2:-}" '/^#/ {next} !n {n = NF; next} NF != n {exit 1}
    {r++} END {exit (rows != "" && r != rows)}' "$1"
}
whole() {  # whole FILE: a final-name output file is complete; temporaries (*.tmp) may be anything
  case ${1##*/} in
    *.tmp | *.tmp.*) ;;
    .fvpm.lock) ;;  # the output folder's lock: a host and a pid, whatever the moment
    scene.toml) "$fvpm" check "$1" >/dev/null 2>&1 ;;
    checkpoint.bin) "$fvpm" checkpoint "$1" >/dev/null 2>&1 ;;
    summary.json) ends_in_newline "$1" && [ "$(tail -n 1 "$1")" = "}" ] ;;
    history.csv) csv_whole "$1" ;;
    final.csv) csv_whole "$1" 100 ;;
    run.pvd | snap_*.vtp) ends_in_newline "$1" && [ "$(tail -n 1 "$1")" = "</VTKFile>" ] ;;
    *) false ;;
  esac
}
all_whole() {  # all_whole DIR: names the first incomplete or unexpected file
  local f
  for f in "$1"/* "$1"/.[!.]*; do
    [ -e "$f" ] || continue
    case $f in *.tmp | *.tmp.*) temporaries=$((temporaries + 1)) ;; esac
    whole "$f" || { echo "FAIL after SIGKILL: $f is not whole"; return 1; }
  done
}
# The output folder: one run's alone, a folder or absent, never a link, a FIFO or a device. Four
# runs started at once into one folder: three refused at once (exit 3, naming the holder), one
# finishes with every file whole.
shared=$tmp/shared
for k in 1 2 3 4; do
  "$fvpm" run "$scene" --set drop.L_over_dx=10 --set run.t_end=0.3 --quiet --out "$shared" 2> "$tmp/shared_$k.err" &
  pids[$k]=$!
done
codes=""
for k in 1 2 3 4; do wait "${pids[$k]}"; codes+="$? "; done
check four_into_one_folder -- test "$(tr ' ' '\n' <<< "$codes" | sort | tr '\n' ' ')" = " 0 3 3 3 "
check four_refused_say_holder -- test "$(cat "$tmp"/shared_*.err | grep -c "is in use: .*fvpm.lock is held by pid")" -eq 3
check four_one_intact -- all_whole "$shared"
mkdir -p "$tmp/real" && ln -s "$tmp/real" "$tmp/link" && mkfifo "$tmp/fifo"
expect out_symlink 3 "output folder '.*/link' is a symbolic link" -- "$fvpm" run "$scene" --set run.max_steps=2 --quiet --out "$tmp/link"
check out_symlink_untouched -- test -z "$(ls -A "$tmp/real")"
expect out_fifo 3 "output folder '.*/fifo' exists but is not a folder" -- "$fvpm" run "$scene" --set run.max_steps=2 --quiet --out "$tmp/fifo"
check out_fifo_untouched -- test -p "$tmp/fifo"
if [ "$(id -u)" = 0 ]; then
  mknod "$tmp/null" c 1 3
  expect out_device 3 "output folder '.*/null' exists but is not a folder" -- "$fvpm" run "$scene" --set run.max_steps=2 --quiet --out "$tmp/null"
  check out_device_untouched -- test -c "$tmp/null"
fi
expect out_empty 2 "--out is empty" -- "$fvpm" run "$scene" --set run.max_steps=2 --quiet --out ""

# A prescribed body faster than the fluid's signal speed sets the time step itself (dt_limiter 5):
# it crosses at most cfl x h per step instead of passing through the fluid between two stages.
expect fast_body 0 "" -- "$fvpm" run "$src/examples/cylinder_impact.toml" --set body.density=0 --set body.velocity_y=-3000 \
  --set probe.body_watch.enabled=false --set run.max_steps=5 --out "$tmp/fast_body" --quiet
check fast_body_limits_dt -- test "$(awk -F, '/^#/ {next} !n++ {for (k = 1; k <= NF; ++k) if ($k == "dt_limiter") c = k; next}
  n == 2 {print $c}' "$tmp/fast_body/history.csv")" = 5

# A run that stays past the weakly compressible bound is warned, once, even with --quiet; one
# within it is not (verification/cli/mach_2mm_drop.toml).
expect mach_warning 0 "^warning: Mach number [0-9.]+ at t = .* raise fluid\.c0 from 1 to at least [0-9.]+ m/s" -- \
  "$fvpm" run "$here/mach_2mm_drop.toml" --out "$tmp/mach" --quiet
check mach_warns_once -- test "$(grep -c Mach "$tmp/err")" -eq 1
expect mach_below_bound 0 "" -- "$fvpm" run "$here/mach_2mm_drop.toml" --set fluid.c0=5 --out "$tmp/mach5" --quiet
check mach_no_warning -- test ! -s "$tmp/err"

# Every step writes a checkpoint holding every history row so far: much of the time is output.
killrun=(run "$scene" --set drop.L_over_dx=10 --set run.t_end=0.3 --set output.snapshots=200
         --set output.history_every=1 --checkpoint-every 1 --quiet)
killed=0; temporaries=0
for k in $(seq 20); do
  d=$tmp/kill$k
  "$fvpm" "${killrun[@]}" --out "$d" 2>/dev/null & pid=$!
  sleep "$(printf '0.%03d' $((RANDOM % 250)))"
  kill -KILL $pid 2>/dev/null
  wait $pid 2>/dev/null; [ $? -eq 137 ] && killed=$((killed + 1))
  check "kill $k" -- all_whole "$d"
done
echo "kill test: $killed of 20 runs killed before their end, $temporaries temporaries left"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
