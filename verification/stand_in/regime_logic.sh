#!/usr/bin/env bash
# The regime tier's logic in seconds (`make regime` takes ~12 h on 2 cores): fvpm_verify --tier
# regime --case regime (the regime study) with the stand-in solver ./fvpm (FVPM_VERIFY_SOLVER), whose float/sink
# boundary F_syn(W, R, bath) is known, through one executor:
#   local  this machine, --jobs 2;
#   slurm  a single-node Slurm cluster that the test starts on localhost (verification/slurm/
#          local-cluster) and stops again, exactly its own daemons.
# Both check that every bisection brackets F_syn within its width; that never more runs are in
# flight than --jobs allows, and no run starts twice; that no bisection waits for the runs it does
# not need; that a run stopped by a signal the harness did not send (a preemption; under Slurm an
# scancel) continues from its checkpoint; that a SIGTERM to fvpm_verify stops every run in flight
# at its checkpoint and leaves nothing running, and the same command then continues them to the
# same gates; and that two fvpm_verify started at once on one folder run every run once and agree.
# local also checks the gates reported, run-status, the report pages and a failing bisection.
# The gate values are the stand-in's and are not checked.
# Usage: regime_logic.sh FVPM_VERIFY_BINARY SOURCE_DIR [local|slurm]
# Exit 0 all checks pass, 1 one fails, 77 (slurm, outside CI) no local cluster can start here.
set -u
verify=$1 src=$2 mode=${3:-local}
stand_in=$src/verification/stand_in/fvpm
tmp=$(mktemp -d)
cluster=""
cleanup() {
  [ -n "$cluster" ] && bash "$src/verification/slurm/local-cluster" stop "$cluster" >/dev/null 2>&1
  rm -rf "$tmp"
}
trap cleanup EXIT
pass=0 fail=0
check() {  # check NAME -- command...: passes when the command succeeds
  local name=$1; shift 2
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $name"; fi
}
executor=(--jobs 2)
if [ "$mode" = slurm ]; then
  if ! bash "$src/verification/slurm/local-cluster" check; then
    # Skipped (ctest's SKIP_RETURN_CODE) where a developer lacks root or Slurm; never in CI.
    echo "regime_logic: slurm: the local cluster cannot start here (see above)"
    [ -n "${CI:-}" ] && exit 1
    exit 77
  fi
  chmod 755 "$tmp"  # munged wants every folder above its socket searchable
  cluster=$tmp/cluster
  eval "$(bash "$src/verification/slurm/local-cluster" start "$cluster")" || { echo "regime_logic: slurm: no cluster"; exit 1; }
  # srun returns as its task ends; the default launcher (sbatch --wait) polls every few seconds.
  # The duplicate submission below goes through the default.
  executor=(--executor slurm --jobs 2 --launcher 'srun --quiet -n1 -c{threads} {cmd}')
fi
# tier OUT EVENTS [fvpm_verify options]: the regime study on the stand-in. It
# becomes fvpm_verify, so run it in the background (`tier ... &`: $! is then fvpm_verify's pid) or
# in a subshell.
tier() {
  local out=$1 events=$2
  shift 2
  FVPM_VERIFY_SOLVER=$stand_in FVPM_STAND_IN_LOG=$events exec "$verify" --tier regime --case regime --out "$out" \
    "${executor[@]}" "$@"
}
gate_values() {  # gate_values RESULTS_JSON: "gate value" lines
  perl -MJSON::PP -e 'local $/; my $j = decode_json(<STDIN>); printf "%s %s\n", $_->{gate}, $_->{value} // "null" for @$j' < "$1"
}
most_at_once() {  # most_at_once EVENTS: the largest number of runs in flight at one time
  sort -n "$1" | awk '$2 == "start" || $2 == "restart" { n++ } $2 == "end" || $2 == "stop" { n-- } n > m { m = n } END { print m + 0 }'
}
wait_for_event() {  # wait_for_event EVENTS REGEX SECONDS: until a line matches
  local k
  for ((k = 0; k < $3 * 20; k++)); do grep -Eq -- "$2" "$1" 2>/dev/null && return 0; sleep 0.05; done
  return 1
}

# ---- one whole tier, with a preemption: the run margin_F2 takes 3 s and is stopped once with
# SIGTERM (local: to the solver process; Slurm: scancel of its job), as a preemption would ----
out=$tmp/regime
FVPM_STAND_IN_SLOW=margin_F2 FVPM_STAND_IN_SECONDS=3 tier "$out" "$tmp/events" > "$tmp/log" 2>&1 &
tier_pid=$!
if wait_for_event "$tmp/events" ' start .*/margin_F2 ' 60; then
  sleep 0.3
  read -r _ _ _ pid job < <(grep ' start .*/margin_F2 ' "$tmp/events" | head -1)
  if [ "$mode" = slurm ]; then scancel "$job"; else kill -TERM "$pid"; fi
fi
wait "$tier_pid"
rc=$?
# 0 or 1 (gates fail on the stand-in's numbers); anything else is a crash or a refused option.
check tier_completes -- test "$rc" -le 1
check stand_in_named -- grep -q "the runs use the stand-in $stand_in" "$tmp/log"
check preempted_run_stopped -- grep -q ' stop .*/margin_F2 ' "$tmp/events"
check preempted_run_continued -- grep -q ' restart .*/margin_F2 ' "$tmp/events"
check preempted_run_says_so -- grep -q 'margin_F2: .*continued after exit 143' "$tmp/log"

# brackets FILE LO HI WIDTH W R BATH: every row's [lo, hi] contains F_syn (to 1e-4: a scene's
# half-width is a lattice row short of half the bath) and is at most WIDTH of its midpoint wide.
# LO and HI are column numbers; W, R and BATH (the bath's width) a column "$k" or a number.
brackets() {
  local file=$1 width=$4 n=0 W R half lo hi Fs
  [ -s "$file" ] || { echo "  $file: missing or empty"; return 1; }
  while read -r W R half lo hi; do
    n=$((n + 1))
    Fs=$("$stand_in" synthetic-Fc "$W" "$R" "$half")
    awk -v F="$Fs" -v lo="$lo" -v hi="$hi" -v w="$width" \
      'BEGIN { exit !(lo <= F * (1 + 1e-4) && hi >= F * (1 - 1e-4) && hi - lo <= w * (lo + hi) / 2) }' ||
      { echo "  $file: bracket [$lo, $hi] at W = $W, R = $R misses F_syn = $Fs or is wider than $width"; return 1; }
  done < <(awk -v cl="$2" -v ch="$3" -v cw="$5" -v cr="$6" -v cb="$7" '
    function val(spec) { return spec ~ /^\$/ ? $(substr(spec, 2)) : spec }
    !/^#/ && NF { printf "%.17g %.17g %.17g %.17g %.17g\n", val(cw), val(cr), val(cb) / 2, $cl, $ch }' "$file")
  [ "$n" -gt 0 ]
}
d=$out/regime
check boundary_R0.03 -- brackets "$d/boundary_R0.03.dat" 3 4 0.02 '$1' 0.03 '$11'
check boundary_R0.2 -- brackets "$d/boundary.dat" 3 4 0.02 '$1' 0.2 4
check small_R -- brackets "$d/small_R.dat" 3 4 0.02 '$2' '$1' 4
# The bath-size checks bisect only the base bath (bath_size.dat: per weight, the base row, then
# the enlarged bath's). The enlarged bath runs at the base bracket's ends, upper first, so its
# bracket holds F_syn there and starts at one of them, open above when the body floats at the
# upper end.
for W in 0.6 1; do
  awk -v W=$W '!/^#/ && NF && $1 == W' "$d/bath_size.dat" > "$tmp/bath_$W.dat"
  head -1 "$tmp/bath_$W.dat" > "$tmp/bath_base_$W.dat"
  check "bath_size_base_W$W" -- brackets "$tmp/bath_base_$W.dat" 4 5 0.02 "$W" 0.03 '$2'
  check "bath_size_enlarged_W$W" -- awk -v Fs="$("$stand_in" synthetic-Fc "$W" 0.03 3)" '{ n++; lo[n] = $4; hi[n] = $5 }
    END { exit !(n == 2 && (lo[2] == lo[1] || lo[2] == hi[1]) && lo[2] <= Fs * (1 + 1e-4) &&
                 (hi[2] == "inf" || hi[2] >= Fs * (1 - 1e-4))) }' "$tmp/bath_$W.dat"
done
check four_weights -- test "$(awk '!/^#/ && NF' "$d/boundary_R0.03.dat" | wc -l)" -eq 4

# Never more than --jobs in flight (local: exactly that many at the busiest; Slurm may hold fewer);
# no run started afresh twice; every start or restart ended or stopped.
most=$(most_at_once "$tmp/events")
if [ "$mode" = local ]; then check two_at_once -- test "$most" -eq 2; else check at_most_two -- test "$most" -ge 1 -a "$most" -le 2; fi
check no_run_twice -- test -z "$(awk '$2 == "start" { print $3 }' "$tmp/events" | sort | uniq -d)"
check all_runs_ended -- test "$(grep -cE ' (start|restart) ' "$tmp/events")" -eq "$(grep -cE ' (end|stop) ' "$tmp/events")"
# No barrier: a bisection's first run starts before the last of the runs it does not need ends.
first_bisection=$(awk '$2 == "start" && $3 ~ /\/bisect_/ { print $1 }' "$tmp/events" | sort -g | head -1)
last_other=$(awk '$2 == "end" && $3 ~ /\/(margin|pair|study|band|paper_(float|sink)($| |_R0.03_res))/ { print $1 }' \
  "$tmp/events" | sort -g | tail -1)
check no_barrier -- awk -v a="${first_bisection:-inf}" -v b="${last_other:-0}" 'BEGIN { exit !(a < b) }'

# A stand-in run's key names the stand-in, so a tier with the solver runs it again.
check key_names_stand_in -- grep -q "^stand_in_solver: $stand_in\$" "$d/runs/paper_sink_R0.03_res16/resume.key"

# The same command again: every run is read back from its folder, none starts, same gates.
(tier "$out" "$tmp/events_again") > "$tmp/log_again" 2>&1
check rerun_completes -- test $? -le 1
check rerun_starts_nothing -- test ! -s "$tmp/events_again"
check rerun_same_gates -- test "$(gate_values "$out/results.json")" = "$(gate_values "$tmp/regime/results.json")"
cp "$out/results.json" "$tmp/reference_results.json"

# ---- a clean stop: SIGTERM to fvpm_verify while two 3-second runs are in flight ----
stopped=$tmp/stopped
FVPM_STAND_IN_SECONDS=3 tier "$stopped" "$tmp/events_stop" > "$tmp/log_stop" 2>&1 &
tier_pid=$!
for ((k = 0; k < 600; k++)); do [ "$(cat "$tmp/events_stop" 2>/dev/null | grep -c ' start ')" -ge 2 ] && break; sleep 0.05; done
sleep 0.3
t0=$(date +%s.%N)
kill -TERM "$tier_pid"
wait "$tier_pid"
rc=$?
t1=$(date +%s.%N)
check stop_exit_143 -- test "$rc" -eq 143
check stop_within_10s -- awk -v a="$t0" -v b="$t1" 'BEGIN { exit !(b - a < 10) }'
in_flight=$(awk '$2 == "start" { s[$3] = 1 } $2 == "end" { delete s[$3] } END { for (r in s) print r }' "$tmp/events_stop")
check stop_had_runs_in_flight -- test -n "$in_flight"
all_checkpointed=1
for r in $in_flight; do [ -f "$r/checkpoint.bin" ] || all_checkpointed=0; done
check stop_checkpoints -- test "$all_checkpointed" = 1
check stop_said_so -- grep -q "stopping .* run(s) in flight at their checkpoints" "$tmp/log_stop"
if [ "$mode" = slurm ]; then
  check stop_leaves_no_job -- test -z "$(squeue -h -o %i)"
else
  check stop_leaves_no_process -- test -z "$(for r in $in_flight; do
    p=$(awk -v r="$r" '$3 == r && $2 == "start" { print $4 }' "$tmp/events_stop"); kill -0 "$p" 2>/dev/null && echo "$p"; done)"
fi
(tier "$stopped" "$tmp/events_stop") > "$tmp/log_continue" 2>&1
check continue_completes -- test $? -le 1
for r in $in_flight; do
  check "continues_$(basename "$r")" -- grep -q " restart $r " "$tmp/events_stop"
done
check continue_same_gates -- test "$(gate_values "$stopped/results.json")" = "$(gate_values "$tmp/reference_results.json")"

# ---- a duplicate submission: two fvpm_verify on one folder at once (Slurm: the default launcher) ----
[ "$mode" = slurm ] && executor=(--executor slurm --jobs 2)
dup=$tmp/duplicate
tier "$dup" "$tmp/events_dup" > "$tmp/log_dup1" 2>&1 &
first=$!
(tier "$dup" "$tmp/events_dup") > "$tmp/log_dup2" 2>&1
rc2=$?
wait "$first"
rc1=$?
check duplicate_both_complete -- test "$rc1" -le 1 -a "$rc2" -le 1
check duplicate_no_run_twice -- test -z "$(awk '$2 == "start" { print $3 }' "$tmp/events_dup" | sort | uniq -d)"
check duplicate_one_waited -- grep -qh "waiting: .*run.lock is held by pid" "$tmp/log_dup1" "$tmp/log_dup2"
check duplicate_same_gates -- test "$(gate_values "$dup/results.json")" = "$(gate_values "$tmp/reference_results.json")"

if [ "$mode" = slurm ]; then
  echo "regime_logic (slurm): $pass passed, $fail failed"
  [ "$fail" -eq 0 ] || { echo "--- fvpm_verify:"; tail -30 "$tmp/log"; }
  [ "$fail" -eq 0 ]
  exit
fi

# ---- local only: the study's tier, gates, run-status, report pages, a failing bisection ----
# The study runs in the regime tier only: --list says so, and naming it in another tier is refused.
check study_listed_tier_only -- grep -q '^regime .*\[regime tier only\]' <("$verify" --list)
"$verify" --tier full --case regime --out "$tmp/wrong_tier" > "$tmp/log_wrong_tier" 2>&1
check study_refused_outside_tier -- test $? -eq 2
# Every regime gate is in results.json with a number.
gates=$(perl -MJSON::PP -e 'local $/; my $j = decode_json(<STDIN>); print join(" ", map { $_->{gate} } grep { defined $_->{value} } @$j)' < "$out/results.json")
for g in Fc_above_model_R0.03_W0.2 Fc_above_model_R0.03_W0.36 Fc_above_model_R0.03_W0.6 Fc_above_model_R0.03_W1 \
         boundary_decreasing_in_W bath_Fc_fall_R0.03_W0.6 bath_Fc_fall_R0.03_W1 model_excess_falls_with_R paper_floats_R0.03_res16 \
         paper_sinks_R0.03_res16 sink_run_depth_resolution_R0.2 \
         sink_run_depth_grows_as_R_falls Fc_vs_reference; do
  check "gate_$g" -- grep -qw -- "$g" <<< "$gates"
done
# The resolution gate has a value only when the three 2r/dx = 16 runs bracket F_c; on the stand-in's
# boundary they all float (no bracket), so it is there without one, and fails.
all_gates=$(perl -MJSON::PP -e 'local $/; my $j = decode_json(<STDIN>); print join(" ", map { $_->{gate} } @$j)' < "$out/results.json")
check gate_Fc_resolution_change_R0.03_W0.36 -- grep -qw Fc_resolution_change_R0.03_W0.36 <<< "$all_gates"
# The 2r/dx = 16 probe sits at 1.15 x the model's F_c, between the paper's pair.
band_run=$(cd "$d/runs" && ls -d band_R0.03_res16_F* 2>/dev/null | head -1)
check res16_probe_run -- test "${band_run##*_F}" = 3.2823

# run-status: every run of the tier finished (the run list ends at the first blank line); and the
# brackets it shows from the finished bisection runs are the ones the case wrote.
bash "$src/verification/run-status" "$out" "$stand_in" > "$tmp/status"
awk 'NR > 1 && !NF { exit } NR > 1' "$tmp/status" > "$tmp/status_runs"
check status_all_finished -- test "$(awk '$2 != "finished"' "$tmp/status_runs" | wc -l)" -eq 0 -a \
  "$(wc -l < "$tmp/status_runs")" -eq "$(ls -d "$d"/runs/*/ | wc -l)"
status_bracket() {  # status_bracket PREFIX: "lo hi" as run-status shows them
  awk -v p="$1" '$1 == p { print $3, $4 }' "$tmp/status"
}
file_bracket() {  # file_bracket FILE WCOL W LOCOL HICOL: "lo hi" of the row whose column WCOL is W, to 4 decimals
  awk -v wc="$2" -v w="$3" -v l="$4" -v h="$5" '!/^#/ && NF && $wc + 0 == w + 0 { printf "%.4f %.4f\n", $l, $h }' "$1"
}
for W in 0.2 0.6 1; do
  check "status_bracket_R0.03_W$W" -- test "$(status_bracket "bisect_R0.03_W$W")" = \
    "$(file_bracket "$d/boundary_R0.03.dat" 1 "$W" 3 4)"
done
check status_bracket_R0.05 -- test "$(status_bracket bisect_R0.05_W0.36)" = "$(file_bracket "$d/small_R.dat" 1 0.05 3 4)"
# A folder a caller holds shows as running, with the holder.
held=$d/runs/margin_F10
flock -o "$held/run.lock" sleep 60 &
holder=$!
sleep 0.3
check status_finished_while_held -- test "$(bash "$src/verification/run-status" "$out" "$stand_in" | awk '$1 == "margin_F10" { print $2 }')" = finished
rm "$held/exit_status"
check status_held -- test "$(bash "$src/verification/run-status" "$out" "$stand_in" | awk '$1 == "margin_F10" { print $2 }')" = running
kill "$holder"
wait "$holder" 2>/dev/null
echo 0 > "$held/exit_status"

# The study's report pages.
bash "$src/reports/make-report" "$out" "$tmp/report" > "$tmp/report.log" 2>&1
check report_ok -- test $? -eq 0
for page in regime_R0.2 regime_R0.03 regime_R0.03_over_models regime_bath_size_W0.6 regime_bath_size_W1 regime_small_R regime_radius_study regime_bisection_cost; do
  check "page_$page" -- test -s "$tmp/report/$page.pdf" -a -s "$tmp/report/$page.png"
done

# A bisection whose runs fail (the W = 1 one here) costs that gate only: the tier still completes,
# the gate fails with no value, the monotonicity gate counts the gap, the other brackets stand,
# and the pages are still made.
bad=$tmp/regime_failing
FVPM_VERIFY_SOLVER=$stand_in FVPM_STAND_IN_FAIL=bisect_R0.03_W1_ "$verify" --tier regime --case regime \
  --jobs 2 --out "$bad" > "$tmp/log_failing" 2>&1
check failing_run_tier_completes -- test $? -eq 1
gate_of() {  # gate_of NAME: "value pass" of a gate in $bad/results.json (value "null" when it has none)
  perl -MJSON::PP -e 'local $/; my $j = decode_json(<STDIN>);
    for (@$j) { print((defined $_->{value} ? $_->{value} : "null"), " ", ($_->{pass} ? 1 : 0), "\n") if $_->{gate} eq $ARGV[0] }' "$1" \
    < "$bad/results.json"
}
check failing_run_gate_fails -- test "$(gate_of Fc_above_model_R0.03_W1)" = "null 0"
check failing_run_counted -- test "$(gate_of boundary_decreasing_in_W)" = "1 0"
awk '!/^#/ && NF && $3 != "nan"' "$bad/regime/boundary_R0.03.dat" > "$tmp/found.dat"
check failing_run_others_stand -- test "$(wc -l < "$tmp/found.dat")" -eq 3
check failing_run_others_bracket -- brackets "$tmp/found.dat" 3 4 0.02 '$1' 0.03 4
check status_shows_failed -- test "$(bash "$src/verification/run-status" "$bad" "$stand_in" |
  awk '$1 ~ /^bisect_R0.03_W1_/ && $2 == "failed" { n++ } END { print n + 0 }')" -eq 2
bash "$src/reports/make-report" "$bad" "$tmp/report_failing" > "$tmp/report_failing.log" 2>&1
check failing_run_report_ok -- test $? -eq 0 -a -s "$tmp/report_failing/regime_R0.03.png"

echo "regime_logic (local): $pass passed, $fail failed"
[ "$fail" -eq 0 ] || { echo "--- fvpm_verify:"; tail -40 "$tmp/log"; echo "--- make-report:"; cat "$tmp/report.log"; }
[ "$fail" -eq 0 ]
