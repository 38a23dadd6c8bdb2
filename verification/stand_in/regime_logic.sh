#!/usr/bin/env bash
# The regime tier's logic in seconds (`make regime` takes ~16 h and has never run in CI): fvpm_verify
# --tier regime --case vella_impact with the stand-in solver ./fvpm (FVPM_VERIFY_SOLVER), whose
# float/sink boundary F_syn(W, R, bath) is known. Checks that every bisection brackets F_syn within
# its width; that the side-by-side bisections never run more than two solver processes, nor a run
# twice; that every regime gate is reported; that --resume never reuses a stand-in run for the
# solver's; that run-status sees every run and shows the brackets the case wrote; that make-report
# makes the regime tier's pages; and that a tier seeded from an archive of its runs reports the
# same gates, and that run-archive keeps the furthest copy of an interrupted run.
# The gate values are the stand-in's and are not checked.
# Usage: regime_logic.sh FVPM_VERIFY_BINARY SOURCE_DIR
set -u
verify=$1 src=$2
stand_in=$src/verification/stand_in/fvpm
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
out=$tmp/regime
pass=0 fail=0
check() {  # check NAME -- command...: passes when the command succeeds
  local name=$1; shift 2
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $name"; fi
}

FVPM_VERIFY_SOLVER=$stand_in FVPM_STAND_IN_LOG=$tmp/events "$verify" --tier regime --case vella_impact --out "$out" \
  > "$tmp/log" 2>&1
rc=$?
# 0 or 1 (gates fail on the stand-in's numbers); anything else is a crash or a refused option.
check tier_completes -- test "$rc" -le 1
check stand_in_named -- grep -q "the runs use the stand-in $stand_in" "$tmp/log"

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
d=$out/vella_impact
check boundary_R0.03 -- brackets "$d/boundary_R0.03.dat" 3 4 0.02 '$1' 0.03 4
check boundary_R0.2 -- brackets "$d/boundary.dat" 3 4 0.02 '$1' 0.2 4
check small_R -- brackets "$d/small_R.dat" 3 4 0.02 '$2' '$1' 4
check bath_size -- brackets "$d/bath_size.dat" 3 4 0.01 0.6 0.2 '$1'
check four_weights -- test "$(awk '!/^#/ && NF' "$d/boundary_R0.03.dat" | wc -l)" -eq 4

# Side by side, never more than two at once; no run started twice.
check two_at_once -- test "$(sort -n "$tmp/events" | awk '{ n += ($2 == "start") ? 1 : -1; if (n > m) m = n } END { print m }')" -eq 2
check no_run_twice -- test -z "$(awk '$2 == "start" { print $3 }' "$tmp/events" | sort | uniq -d)"
check all_runs_ended -- test "$(grep -c ' start ' "$tmp/events")" -eq "$(grep -c ' end ' "$tmp/events")"

# Every regime gate is in results.json with a number.
gates=$(perl -MJSON::PP -e 'local $/; my $j = decode_json(<STDIN>); print join(" ", map { $_->{gate} } grep { defined $_->{value} } @$j)' < "$out/results.json")
for g in Fc_vs_model_R0.03_W0.2 Fc_vs_model_R0.03_W0.36 Fc_vs_model_R0.03_W0.6 Fc_vs_model_R0.03_W1 \
         boundary_decreasing_in_W bath_Fc_change_W0.6 model_excess_falls_with_R paper_floats_R0.03_res16 \
         paper_sinks_R0.03_res16 Fc_in_band_R0.03_W0.36_res16 sink_run_depth_resolution_R0.2 \
         sink_run_depth_grows_as_R_falls; do
  check "gate_$g" -- grep -qw -- "$g" <<< "$gates"
done
# The 2r/dx = 16 band gate is 1 exactly when the run at the band's upper edge sinks, i.e. when
# F_syn lies below that edge (the floating paper run, 3.075, is below F_syn at R = 0.03).
band_run=$(cd "$out/vella_impact/runs" && ls -d band_R0.03_res16_F* 2>/dev/null | head -1)
band_F=${band_run##*_F}
band_expected=$(awk -v F="${band_F:-nan}" -v Fs="$("$stand_in" synthetic-Fc 0.36 0.03 4)" 'BEGIN { print (Fs < F) ? 1 : 0 }')
check band_gate_value -- test -n "$band_run" -a "$(perl -MJSON::PP -e 'local $/; my $j = decode_json(<STDIN>);
  for (@$j) { print $_->{value} if $_->{gate} eq "Fc_in_band_R0.03_W0.36_res16" }' < "$out/results.json")" = "$band_expected"

# A stand-in run's key names the stand-in, so fvpm_verify --resume with the solver runs it again.
check key_names_stand_in -- grep -q "^stand_in_solver: $stand_in\$" "$d/runs/paper_sink_R0.03_res16/resume.key"

# run-status: every run of the tier finished (the run list ends at the first blank line); and the
# brackets it shows from the finished bisection runs are the ones the case wrote.
bash "$src/verification/run-status" "$out" "$stand_in" > "$tmp/status"
awk 'NR > 1 && !NF { exit } NR > 1' "$tmp/status" > "$tmp/status_runs"
check status_all_finished -- test "$(awk '$2 != "finished"' "$tmp/status_runs" | wc -l)" -eq 0 -a \
  "$(wc -l < "$tmp/status_runs")" -eq "$(ls -d "$out"/vella_impact/runs/*/ | wc -l)"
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

# The regime tier's report pages.
bash "$src/reports/make-report" "$out" "$tmp/report" > "$tmp/report.log" 2>&1
check report_ok -- test $? -eq 0
for page in vella_impact_regime vella_impact_regime_R0.03 vella_impact_bath_size vella_impact_small_R \
            vella_impact_radius_study work_precision_vella_impact; do
  check "page_$page" -- test -s "$tmp/report/$page.pdf" -a -s "$tmp/report/$page.png"
done

# The archive that carries the tier between machines (verification/run-archive, fvpm_verify --seed):
# archived, then run again into an empty folder from the archive, the tier starts no run, has the
# snapshots the report's pages read, and reports the same gate values.
bash "$src/verification/run-archive" "$out" "$tmp/archive" "$stand_in" > "$tmp/archive.log" 2>&1
check archive_ok -- test $? -eq 0
check archive_runs -- test "$(ls "$tmp/archive/vella_impact/runs" | wc -l)" -eq "$(ls -d "$d"/runs/*/ | wc -l)"
check archive_no_checkpoint_of_finished -- test -z "$(find "$tmp/archive" -name checkpoint.bin)"
FVPM_VERIFY_SOLVER=$stand_in FVPM_STAND_IN_LOG=$tmp/events_seeded "$verify" --tier regime --case vella_impact \
  --resume --seed "$tmp/archive" --out "$tmp/seeded" > "$tmp/log_seeded" 2>&1
check seeded_tier_completes -- test $? -le 1
check seeded_runs_none -- test ! -s "$tmp/events_seeded"
check seeded_says_archive -- grep -q "reused from the archive" "$tmp/log_seeded"
check seeded_snapshots -- diff -rq "$d/runs/margin_F2" "$tmp/seeded/vella_impact/runs/margin_F2" --exclude=log.txt
gate_values() {  # gate_values RESULTS_JSON: "gate value" lines
  perl -MJSON::PP -e 'local $/; my $j = decode_json(<STDIN>); printf "%s %s\n", $_->{gate}, $_->{value} // "null" for @$j' < "$1"
}
check seeded_same_gates -- test "$(gate_values "$out/results.json")" = "$(gate_values "$tmp/seeded/results.json")"

# run-archive with interrupted runs, on real checkpoints of a tiny drop (steps 2 and 4): it keeps an
# interrupted run's checkpoint, never replaces an archived copy by a folder less far along, and
# keeps only the summary and history of a finished run.
fvpm=$(dirname "$verify")/fvpm
for n in 3 5; do
  "$fvpm" run "$src/verification/cases/laplace.toml" --set drop.L_over_dx=10 --set run.max_steps=$n --quiet \
    --checkpoint-every 2 --out "$tmp/drop$n" > /dev/null 2>&1
done
ck=$tmp/ckdata/case/runs/r
mkdir -p "$ck"
printf 'a key\n' > "$ck/resume.key"
cp "$tmp/drop5/checkpoint.bin" "$ck/"
archived_step() { "$fvpm" checkpoint "$tmp/ckarch/case/runs/r/checkpoint.bin" | sed -n 's/.* step \([0-9]*\),.*/\1/p'; }
bash "$src/verification/run-archive" "$tmp/ckdata" "$tmp/ckarch" "$fvpm" > /dev/null
check archive_interrupted -- test "$(archived_step)" = 4
cp "$tmp/drop3/checkpoint.bin" "$ck/"
bash "$src/verification/run-archive" "$tmp/ckdata" "$tmp/ckarch" "$fvpm" > /dev/null
check archive_keeps_further_along -- test "$(archived_step)" = 4
echo 0 > "$ck/exit_status"
cp "$tmp/drop5/summary.json" "$tmp/drop5/history.csv" "$ck/"
bash "$src/verification/run-archive" "$tmp/ckdata" "$tmp/ckarch" "$fvpm" > /dev/null
check archive_finished -- test -f "$tmp/ckarch/case/runs/r/history.csv" -a ! -f "$tmp/ckarch/case/runs/r/checkpoint.bin"

# A bisection whose runs fail (the W = 1 one here) costs that gate only: the tier still completes,
# the gate fails with no value, the monotonicity gate counts the gap, the other brackets stand,
# and the pages are still made.
bad=$tmp/regime_failing
FVPM_VERIFY_SOLVER=$stand_in FVPM_STAND_IN_FAIL=bisect_R0.03_W1_ "$verify" --tier regime --case vella_impact \
  --out "$bad" > "$tmp/log_failing" 2>&1
check failing_run_tier_completes -- test $? -eq 1
gate_of() {  # gate_of NAME: "value pass" of a gate in $bad/results.json (value "null" when it has none)
  perl -MJSON::PP -e 'local $/; my $j = decode_json(<STDIN>);
    for (@$j) { print((defined $_->{value} ? $_->{value} : "null"), " ", ($_->{pass} ? 1 : 0), "\n") if $_->{gate} eq $ARGV[0] }' "$1" \
    < "$bad/results.json"
}
check failing_run_gate_fails -- test "$(gate_of Fc_vs_model_R0.03_W1)" = "null 0"
check failing_run_counted -- test "$(gate_of boundary_decreasing_in_W)" = "1 0"
awk '!/^#/ && NF && $3 != "nan"' "$bad/vella_impact/boundary_R0.03.dat" > "$tmp/found.dat"
check failing_run_others_stand -- test "$(wc -l < "$tmp/found.dat")" -eq 3
check failing_run_others_bracket -- brackets "$tmp/found.dat" 3 4 0.02 '$1' 0.03 4
check status_shows_failed -- test "$(bash "$src/verification/run-status" "$bad" "$stand_in" |
  awk '$1 ~ /^bisect_R0.03_W1_/ && $2 == "failed" { n++ } END { print n + 0 }')" -eq 2
bash "$src/reports/make-report" "$bad" "$tmp/report_failing" > "$tmp/report_failing.log" 2>&1
check failing_run_report_ok -- test $? -eq 0 -a -s "$tmp/report_failing/vella_impact_regime_R0.03.png"

echo "regime_logic: $pass passed, $fail failed"
[ "$fail" -eq 0 ] || { echo "--- fvpm_verify:"; tail -40 "$tmp/log"; echo "--- make-report:"; cat "$tmp/report.log"; }
[ "$fail" -eq 0 ]
