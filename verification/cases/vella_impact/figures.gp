# verification/cases/vella_impact/figures.gp - figures of the vella_impact case: a horizontal cylinder released onto a
# liquid bath floats or sinks (Moghimi & Quinlan 2018, section IV.D, Figs. 16-17; Vella & Metcalfe
# 2007). Data: verification/cases/vella_impact/vella_impact.cpp. Units: l_c = sqrt(sigma/(rho g)) = 1 m,
# sqrt(l_c/g) = 1 s. Gates drawn (thresholds: the gate_<name> variables from
# verification/cases/vella_impact/gates.toml, the paper's pair from its [reference] table):
# bath_at_rest (quick tier: quick_bath_at_rest), static_Fmax_vs_Wmax, static_push_vs_level_rise_R0.03.

FS_RED = '#d00000'
INNER_C = '#6a9fcf'
BODY_C = '#404040'
file_ok(f) = system("test -f '".f."' && echo 1 || echo 0") eq "1"
psz(x) = x * (ext eq 'pdf' ? FIG_PDF_POINTSIZE : FIG_PNG_POINTSIZE) / FIG_PNG_POINTSIZE
params = system("awk '/^# R = / { sub(/^# /, \"\"); print; exit }' '".dat('runs.dat')."'")
paper_float = ref_paper_F_float   # the paper's floating and sinking runs (W = 0.36)
paper_sink = ref_paper_F_sink

# ---------------------------------------------------------------- 1. regime diagram (Fig. 16)
fig = 'regime'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title "Floating and sinking: impact Froude number against weight\n".params noenhanced
  set xlabel 'W = π r^2 ρ_s g / σ [-]'
  set ylabel 'F = U / (g l_c)^{1/2} [-]'
  set xrange [0:1.2]
  set yrange [0:15]  # the W = 0.2 pair reaches 3 x 4.78
  set key top right font ',8' spacing 0.85 samplen 2.5
  # The paper's points before FVPM's, so that FVPM's markers at the same W are drawn over them.
  plot dat('model.dat') using 1:2 with lines lt 1 title 'quasi-static model, same R, θ (docs/method.md 10.4)', \
       dat('model.dat') using 1:3 with lines ls REF title 'point-load limit (docs/method.md 10.3)', \
       dat('model.dat') using 1:($6 > 0 ? $6 : 1/0) with lines lt 1 dt 4 lw 1.5 lc rgb '#777777' \
           title 'R → 0 bound: pull 2σ from first touch', \
       '+' using (0.36):(paper_float) every ::0::0 with points pt 4 ps psz(2.2) lc rgb '#000000' title sprintf('paper FVPM: floats (F = %g)', paper_float), \
       '+' using (0.36):(paper_sink) every ::0::0 with points pt 5 ps psz(2.2) lc rgb '#000000' title sprintf('paper FVPM: sinks (F = %g)', paper_sink), \
       dat('runs.dat') using 1:($3 > 0 ? $2 : 1/0) with points pt 6 ps psz(1.6) lc rgb '#0072B2' title 'FVPM run: floats', \
       dat('runs.dat') using 1:($4 > 0 ? $2 : 1/0) with points pt 9 ps psz(1.6) lc rgb '#D55E00' title 'FVPM run: sinks', \
       dat('runs.dat') using 1:($3 + $4 == 0 ? $2 : 1/0) with points pt 2 ps psz(1.6) lc rgb '#000000' title 'FVPM run: undecided / error', \
       dat('boundary.dat') using 1:2:3:4 with yerrorbars pt 7 ps psz(1.2) lc rgb '#009E73' lw 2 title 'FVPM boundary (bisected bracket)'
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 1b. regime diagram at R = 0.03
# Full tier: the paper's pair at R = 0.03 against the model at this R.
if (file_ok(dat('runs_R0.03.dat'))) {
  params_small = system("awk '/^# R = / { sub(/^# /, \"\"); print; exit }' '".dat('runs_R0.03.dat')."'")
  dyn = file_ok(dat('model_dynamic.dat')) ? dat('model_dynamic.dat') : '/dev/null'
  fig = 'regime_R0.03'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title "Floating and sinking at R = 0.03: impact Froude number against weight\n".params_small noenhanced font ',9'
    set xlabel 'W = π r^2 ρ_s g / σ [-]'
    set ylabel 'F = U / (g l_c)^{1/2} [-]'
    set xrange [0:1.2]
    set yrange [0:8]
    set key top right font ',8' spacing 0.85 samplen 2.5
    # The paper's points first, so that FVPM's markers at the same W are drawn over them.
    plot dat('model.dat') using 1:7 with lines lt 1 title 'quasi-static model, R = 0.03, θ = 100° (docs/method.md 10.4)', \
         dat('model.dat') using 1:3 with lines ls REF title 'point-load limit (docs/method.md 10.3)', \
         dyn using 1:2 with linespoints lt 1 lw 1.5 dt 3 pt 1 ps psz(0.8) lc rgb '#CC79A7' \
           title (dyn eq '/dev/null' ? '' : 'linear dynamic point load, informative (docs/method.md 10.8)'), \
         '+' using (0.36):(paper_float) every ::0::0 with points pt 4 ps psz(2.4) lc rgb '#000000' title sprintf('paper FVPM: floats (F = %g)', paper_float), \
         '+' using (0.36):(paper_sink) every ::0::0 with points pt 5 ps psz(2.4) lc rgb '#000000' title sprintf('paper FVPM: sinks (F = %g)', paper_sink), \
         dat('runs_R0.03.dat') using 1:($3 > 0 ? $2 : 1/0) with points pt 7 ps psz(1.3) lc rgb '#56B4E9' title 'FVPM run: floats', \
         dat('runs_R0.03.dat') using 1:($4 > 0 ? $2 : 1/0) with points pt 9 ps psz(1.3) lc rgb '#D55E00' title 'FVPM run: sinks', \
         dat('runs_R0.03.dat') using 1:($3 + $4 == 0 ? $2 : 1/0) with points pt 2 ps psz(1.6) lc rgb '#000000' title 'FVPM run: undecided / error', \
         dat('boundary_R0.03.dat') using ($1 + 0.03):2:3:4 with yerrorbars pt 7 ps psz(1.0) lc rgb '#009E73' lw 2 \
           title 'FVPM boundary (bisected bracket, drawn at W + 0.03)'
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 2. depth and velocity vs time
sink_depth = real(system("awk '/sink_depth/ { print $3; exit }' '".data_dir."/runs/margin_F2/scene.toml'"))
fig = 'trajectories'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  # One time axis for both panels: labelled under the lower one only.
  set multiplot layout 2,1 margins 0.12,0.97,0.14,0.86 spacing 0,0.05 \
      title "Cylinder centre after impact at W = 0.36: F = 2 (floats) and F = 10 (sinks)\n".params noenhanced
  set format x ''
  set ylabel 'depth / l_c [-]'
  set ytics 0.5
  set mytics 5
  set yrange [-0.5:2.5]
  set key top left horizontal
  set label 1 sprintf('sinks: top %.3g below the surface', sink_depth) at graph 0.98, first sink_depth + 0.2 right offset 0,0.6 font ',10' tc rgb '#555555'
  plot dat('trajectories.dat') index 'slow_float_run' using 1:2 with lines lt 1 title 'F = 2', \
       dat('trajectories.dat') index 'fast_sink_run' using 1:2 with lines lt 2 title 'F = 10', \
       (sink_depth + 0.2) with lines ls GUIDE notitle
  set ylabel 'velocity / (g l_c)^{1/2} [-]'
  set xlabel 't (g/l_c)^{1/2} [-]'
  set format x '%g'
  unset label 1
  set label 2 'velocity: positive downward' at graph 0.98, graph 0.9 right font ',10' tc rgb '#555555'
  set ytics 2
  set mytics 2
  set autoscale y
  unset key
  plot dat('trajectories.dat') index 'slow_float_run' using 1:3 with lines lt 1 notitle, \
       dat('trajectories.dat') index 'fast_sink_run' using 1:3 with lines lt 2 notitle, \
       0 with lines ls REF notitle
  unset multiplot
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 2b. the paper's pair at two radii (full tier)
if (file_ok(dat('paper_pairs.dat'))) {
  pair_note = system("awk '/^# W = / { sub(/^# /, \"\"); print; exit }' '".dat('paper_pairs.dat')."'")
  n_pairs = int(system("awk '!/^#/ && NF { n++ } END { print n + 0 }' '".dat('paper_pairs.dat')."'"))
  pair_col(k, c) = real(system(sprintf("awk '!/^#/ && NF { if (++n == %d) print $%d }' '%s'", k, c, dat('paper_pairs.dat'))))
  # Each run's title: radius, F, outcome (the gate's value), particles (graded or not).
  pair_title(k) = system(sprintf("awk '!/^#/ && NF { if (++n == %d) printf \"R = %%g, F = %%.3f: %%s (%%d particles%%s)\", $1, $2, ($3 > 0 ? \"floats\" : ($4 > 0 ? \"sinks\" : \"undecided\")), $9, ($12 > 0 ? \", graded\" : \"\") }' '%s'", k, dat('paper_pairs.dat')))
  pair_block(k) = sprintf('R%g_F%g', pair_col(k, 1), pair_col(k, 2))
  pair_lc(k) = pair_col(k, 1) > 0.1 ? '#D55E00' : '#0072B2'
  pair_dt(k) = pair_col(k, 2) < 3.2 ? 1 : 2
  fig = 'paper_pairs'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot layout 1,2 title sprintf("The paper's pair (W = 0.36; in the paper F = %g floats, F = %g sinks) at two cylinder radii\n", paper_float, paper_sink).pair_note noenhanced font ',10'
    set tmargin 7
    set xlabel 't (g/l_c)^{1/2} [-]'
    set xtics 0.2
    set ylabel 'centre depth / sink depth [-]'
    set yrange [-0.2:1.1]
    set ytics 0.2
    set key at screen 0.5, screen 0.85 center top maxrows 2 reverse Left font ',8' spacing 1.0 samplen 3 width -8
    set label 1 "dotted: top 2 l_c sin(θ/2) below the surface;\na run also sinks when its menisci close over it" at graph 0.03, first 0.95 font ',8' tc rgb '#555555'
    plot for [k = 1:n_pairs] dat('paper_pair_trajectories.dat') index pair_block(k) using 1:3 \
           with lines lw 2 dt pair_dt(k) lc rgb pair_lc(k) title pair_title(k), \
         1 with lines ls GUIDE notitle
    unset label 1
    set ylabel 'downward velocity / impact speed U [-]'
    set yrange [-0.2:1.1]
    plot for [k = 1:n_pairs] dat('paper_pair_trajectories.dat') index pair_block(k) using 1:4 \
           with lines lw 2 dt pair_dt(k) lc rgb pair_lc(k) notitle, \
         0 with lines ls REF notitle
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 2c. where the impact energy goes (full tier)
# The force on the body and the net work G = int (F - W) dZ_c against its centre depth, FVPM against
# the fixed-angle model at each radius: a body reaches a depth only while 1/2 W F^2 > G there.
if (file_ok(dat('paper_pair_model.dat'))) {
  fig = 'energy'
  W_pair = 0.36
  model_R(k) = k == 1 ? pair_col(1, 1) : pair_col(n_pairs, 1)
  model_lc(k) = pair_lc(k == 1 ? 1 : n_pairs)
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot layout 1,2 title "Where the impact energy goes: the paper's pair (W = 0.36) against the quasi-static fixed-angle model\nat the same R (dash-dot; infinite bath, sinks where its curve ends: menisci meet over the body)" noenhanced font ',10'
    set tmargin 7
    set xlabel 'centre depth Z_c / l_c [-]'
    set xrange [-0.25:1.7]
    set xtics 0.5
    set ylabel 'force on the body F / σ [-]'
    set yrange [-1.5:4.5]
    set ytics 1
    set key at screen 0.5, screen 0.87 center top maxrows 3 reverse Left font ',8' spacing 1.0 samplen 3 width -8
    set label 1 "dashed: 2σ, the largest pull of two contact lines\ndotted: weight W\nFVPM: mean over 0.02 (l_c/g)^{1/2}" at first -0.2, first -0.45 font ',8' tc rgb '#555555'
    plot for [k = 1:n_pairs] dat('paper_pair_trajectories.dat') index pair_block(k) using 2:8 \
           with lines lw 1.5 dt pair_dt(k) lc rgb pair_lc(k) title pair_title(k), \
         for [k = 1:2] dat('paper_pair_model.dat') index sprintf('R%g', model_R(k)) using 1:2 \
           with lines lw 1.5 dt 4 lc rgb model_lc(k) title sprintf('model, R = %g', model_R(k)), \
         2 with lines ls REF notitle, W_pair with lines ls GUIDE notitle
    unset label 1
    set ylabel 'net work of the liquid G / (σ l_c) [-]'
    set yrange [-0.5:3]
    set ytics 0.5
    set label 2 sprintf('dashed / dotted: ½ W F^2 at F = %g / %g', paper_sink, paper_float) at first -0.2, first 2.8 font ',8' tc rgb '#555555'
    set label 3 "G = ∫ (F - W) dZ_c from the start;\na run reaches a depth only while ½ W F^2 > G" at first -0.2, first 2.55 font ',8' tc rgb '#555555'
    plot for [k = 1:n_pairs] dat('paper_pair_trajectories.dat') index pair_block(k) using 2:6 \
           with lines lw 1.5 dt pair_dt(k) lc rgb pair_lc(k) notitle, \
         for [k = 1:2] dat('paper_pair_model.dat') index sprintf('R%g', model_R(k)) using 1:3 \
           with lines lw 1.5 dt 4 lc rgb model_lc(k) notitle, \
         0.5 * W_pair * paper_sink**2 with lines ls REF notitle, 0.5 * W_pair * paper_float**2 with lines ls GUIDE notitle
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 3. snapshots (Fig. 17)
# Three CSV snapshots of each run: the first, the middle and the last before the outcome.
snaps(run) = system("ls '".data_dir."/runs/".run."/' 2>/dev/null | grep '^snap_.*\\.csv$' | sort | tr '\\n' ' '")
snap_t(f) = real(system("awk '/^# t = / { print $4; exit }' '".f."'"))
body_x(f) = real(system("awk '/^# body 0 centre/ { print $5; exit }' '".f."'"))
body_y(f) = real(system("awk '/^# body 0 centre/ { print $6; exit }' '".f."'"))
body_r(f) = real(system("awk '/^# body 0 centre/ { print $8; exit }' '".f."'"))
# One snapshot file f: inner and free-surface particles (column 10), the modelled half x > 0 filled
# and its mirror image open; point sizes ps_in and ps_fs.
snap_plot = "f every ::1 using 1:($10 == 0 ? $2 : 1/0) with points pt 7 ps psz(ps_in) lc rgb INNER_C, " . \
            "f every ::1 using 1:($10 > 0 ? $2 : 1/0) with points pt 7 ps psz(ps_fs) lc rgb FS_RED, " . \
            "f every ::1 using (-$1):($10 == 0 ? $2 : 1/0) with points pt 6 ps psz(ps_in) lc rgb INNER_C, " . \
            "f every ::1 using (-$1):($10 > 0 ? $2 : 1/0) with points pt 6 ps psz(ps_fs) lc rgb FS_RED"
# A run that failed has no snapshots: its page is left out, the rest of the report is still made.
margin_runs = "margin_F2 margin_F10"
if (words(snaps(word(margin_runs, 1))) > 0 && words(snaps(word(margin_runs, 2))) > 0) {
fig = 'snapshots'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  # Panels as large as the page allows; axis labels on the outer panels only.
  set multiplot layout 2,3 margins 0.1,0.97,0.13,0.81 spacing 0.02,0.11 \
      title "Snapshots at W = 0.36 (top: F = 2, floats; bottom: F = 10, sinks); red: free-surface particles\nthe run models x > 0 (symmetry line x = 0); x < 0 is its mirror image, open symbols" font ',11'
  set datafile separator ','
  set size ratio -1
  set xrange [-1.0:1.0]
  set yrange [0.6:2.8]
  unset key
  set xtics 0.5
  set ytics 0.5
  set mxtics 5
  set mytics 5
  ps_in = 0.25
  ps_fs = 0.35
  do for [run in margin_runs] {
    list = snaps(run)
    n = words(list)
    do for [k in "1 2 3"] {
      idx = (k eq "1" ? 1 : k eq "2" ? (n + 1) / 2 : n)
      f = data_dir.'/runs/'.run.'/'.word(list, idx)
      if (k eq "1") { set ylabel 'y / l_c [-]' offset 1,0; set format y '%g' } else { unset ylabel; set format y '' }
      if (run eq word(margin_runs, 2)) { set xlabel 'x / l_c [-]' offset 0,0.5; set format x '%g' } else { unset xlabel; set format x '' }
      set title sprintf('t = %.2f', snap_t(f)) font ',10'
      set object 1 circle at body_x(f), body_y(f) size body_r(f) fc rgb BODY_C fs solid 0.8 noborder front
      eval "plot ".snap_plot
      unset object 1
    }
  }
  unset multiplot
  load 'end_fig.gp'
}
} else {
  print 'vella_impact.gp: no snapshots of margin_F2 or margin_F10 (a failed run?): snapshots page left out'
}

# ---------------------------------------------------------------- 3b. the paper's pair at R = 0.03 (Fig. 17)
# Full tier: snapshots every 0.05 sqrt(l_c/g) of the runs that reproduce the paper's pair; four of
# each, from the start to the last before the outcome. Zoomed on the cavity: the body is 0.06 l_c
# across, and the cavity is ~1.1 l_c deep when the menisci close.
pair_runs = "paper_float_R0.03 paper_sink_R0.03"
if (words(snaps(word(pair_runs, 1))) > 3 && words(snaps(word(pair_runs, 2))) > 3) {
  fig = 'snapshots_paper_R0.03'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot layout 2,4 margins 0.08,0.99,0.12,0.80 spacing 0.015,0.1 \
        title sprintf("The paper's pair at R = 0.03, like its Fig. 17 (W = 0.36, Re = 220, 2r/dx = 8, θ = 100°)\ntop: F = %g floats; bottom: F = %g sinks; last panels: the last snapshot before the outcome\nred: free-surface particles; x < 0 is the mirror image of the modelled half (open symbols)", paper_float, paper_sink) font ',10'
    set datafile separator ','
    set size ratio -1
    set xrange [-0.5:0.5]
    set yrange [1.3:2.6]
    unset key
    set xtics 0.5
    set ytics 0.5
    set mxtics 5
    set mytics 5
    ps_in = 0.12
    ps_fs = 0.22
    do for [run in pair_runs] {
      list = snaps(run)
      n = words(list)
      do for [k in "1 2 3 4"] {
        idx = (k eq "1" ? 1 : k eq "2" ? (n + 2) / 3 : k eq "3" ? (2 * n + 1) / 3 : n)
        f = data_dir.'/runs/'.run.'/'.word(list, idx)
        # axis labels on the outer panels only: the panels are narrow
        if (k eq "1") { set ylabel 'y / l_c [-]' offset 1,0; set format y '%g' } else { unset ylabel; set format y '' }
        if (run eq word(pair_runs, 2)) { set xlabel 'x / l_c [-]' offset 0,0.5; set format x '%g' } else { unset xlabel; set format x '' }
        set title sprintf('t = %.2f', snap_t(f)) font ',10'
        set object 1 circle at body_x(f), body_y(f) size body_r(f) fc rgb BODY_C fs solid 0.8 noborder front
        eval "plot ".snap_plot
        unset object 1
      }
    }
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 4. the quiescent bath
bath_note = system("awk '/^# bath/ { sub(/^# /, \"\"); print; exit }' '".dat('bath_at_rest.dat')."'")
GATE_BATH = gates_tier eq 'quick' ? gate_quick_bath_at_rest : gate_bath_at_rest
fig = 'bath_at_rest'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title "Quiescent bath under gravity (well-balanced about the Tait hydrostatic state)\n".bath_note noenhanced
  set xlabel 't (g/l_c)^{1/2} [-]'
  set ylabel 'max particle speed / (g l_c)^{1/2} [-]'
  set logscale y
  set format y '10^{%L}'
  set yrange [1e-16:1e-2]
  set key top right
  plot dat('bath_at_rest.dat') using 1:($2 > 0 ? $2 : 1e-16) with lines lt 1 title 'FVPM', \
       GATE_BATH with lines ls GATE title 'gate: '.pow10_txt(GATE_BATH)
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 5. static floating: force against depth
# (full tier: the quick tier has no static push)
if (file_ok(dat('static_push.dat'))) {
  push_note = system("awk '/^# push/ { sub(/^# /, \"\"); gsub(/; /, \"\\n\"); print; exit }' '".dat('static_push.dat')."'")
  W_max = real(system("awk '/^# push/ { for (k = 1; k <= NF; ++k) if ($k == \"W_max\") { v = $(k + 1); sub(/;$/, \"\", v); print v }; exit }' '".dat('static_push.dat')."'"))
  fig = 'static_push'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title "Static floating: upward force on a cylinder pushed slowly into the bath (R = 0.2, θ = 100°)\n".push_note noenhanced font ',9'
    set xlabel 'centre depth below the initial surface / l_c [-]'
    set ylabel 'upward force / σ [-]'
    set xrange [-0.4:1.8]
    set yrange [-0.5:4]
    set key top left font ',9'
    GATE_STATIC = gate_static_Fmax_vs_Wmax
    set object 1 rectangle from graph 0, first (1 - GATE_STATIC) * W_max to graph 1, first (1 + GATE_STATIC) * W_max \
        fc rgb '#e8e8e8' fs solid 1.0 noborder behind
    plot dat('static_push.dat') index 'pushed_run' using 2:4 with lines lt 8 lw 1 title 'FVPM, every history row', \
         dat('static_push_mean.dat') using 2:3 with lines lt 1 lw 2.5 title 'FVPM, mean over 1 (l_c/g)^{1/2}', \
         dat('static_model.dat') using 2:3 with lines ls REF title 'fixed-angle model, infinite bath (docs/method.md 10.5)', \
         dat('static_model.dat') using 4:3 with lines lt 3 lw 2 dt 2 title 'fixed-angle model, level rising by F / 4 l_c (docs/method.md 10.4)', \
         W_max with lines lt 2 lw 1.5 title sprintf('W_{max} = %.3f (model); shaded: gate ±%g%%', W_max, 100 * GATE_STATIC)
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 5a. pushes at the small radius (full tier)
# Left: the slow push at R = 0.03 against the level-rise model, gated from Z_c = 0.5 to the model's
# force maximum. Right: the pushes at U = 0.3 and 1 against the line load, gated over Z_c 0.1-0.2.
slow_small = dat('static_push_R0.03.dat')
dyn_push = dat('dynamic_push_R0.03.dat')
if (file_ok(slow_small) && file_ok(dyn_push)) {
  mu_of(f) = system("awk '/^# / { for (k = 1; k <= NF; ++k) if ($k == \"mu\") { v = $(k + 2); sub(/,$/, \"\", v); print v; exit } }' '".f."'")
  fig = 'pushes_R0.03'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot layout 1, 2 title "Prescribed-speed pushes of the R = 0.03 cylinder (θ = 100°, 2r/Δx = 4, graded bath 4 × 2.5 l_c, c_0 = 12)\nshaded: the gated centre depths" font ',10'
    set xlabel 'centre depth below the initial surface / l_c [-]' font ',9'
    set ylabel 'upward force / σ [-]' font ',9'
    set key font ',7' spacing 0.8 samplen 2
    # the slow push
    set title sprintf("U = 0.1 (g l_c)^{1/2}, μ = %s: against the static force", mu_of(slow_small)) font ',9'
    set key top left
    set xrange [-0.1:1.2]
    set yrange [-0.2:2.8]
    GATE_SLOW = gate_static_push_vs_level_rise_R0_03
    set object 1 rectangle from first 0.5, graph 0 to first 0.9, graph 1 fc rgb '#e8e8e8' fs solid 1.0 noborder behind
    plot slow_small index 'pushed_run' using 2:4 with lines lt 8 lw 1 title 'FVPM, every history row', \
         dat('static_push_mean_R0.03.dat') using 2:3 with lines lt 1 lw 2.5 title 'FVPM, mean over 1 (l_c/g)^{1/2}', \
         dat('static_model_R0.03.dat') using 4:3 with lines lt 3 lw 2 dt 2 title 'fixed angle, level rising by F / 4 l_c (10.4)', \
         dat('static_model_R0.03.dat') using 4:($3 * (1 + GATE_SLOW)) with lines lt 3 lw 1 dt 3 title sprintf('the same ±%g%% (gate)', 100 * GATE_SLOW), \
         dat('static_model_R0.03.dat') using 4:($3 * (1 - GATE_SLOW)) with lines lt 3 lw 1 dt 3 notitle, \
         dat('static_model_R0.03.dat') using 2:3 with lines ls REF title 'fixed angle, infinite bath'
    unset object 1
    # the dynamic pushes
    set title sprintf("U = 0.3 and 1, μ = %s: against the line load", mu_of(dyn_push)) font ",9"
    set key bottom right
    set xrange [-0.05:0.25]
    set yrange [-0.2:2.0]
    set object 2 rectangle from first 0.1, graph 0 to first 0.2, graph 1 fc rgb '#e8e8e8' fs solid 1.0 noborder behind
    plot dyn_push index 'U1' using 2:3 with lines lt 1 lw 1 lc rgb '#D55E00' title 'FVPM, U = 1', \
         dyn_push index 'U1' using 2:4 with lines lw 2.5 dt 2 lc rgb '#D55E00' title 'line load, U = 1', \
         dyn_push index 'U0.3' using 2:3 with lines lt 1 lw 1 lc rgb '#0072B2' title 'FVPM, U = 0.3', \
         dyn_push index 'U0.3' using 2:4 with lines lw 2.5 dt 2 lc rgb '#0072B2' title 'line load, U = 0.3', \
         dyn_push index 'U1' using 2:5 with lines ls REF title 'static fixed angle, infinite bath'
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 5b. static floating: placed at rest
if (file_ok(dat('static_release.dat'))) {
rel_note = system("awk '/^# at rest/ { sub(/^# /, \"\"); gsub(/; /, \"\\n\"); print; exit }' '".dat('static_release.dat')."'")
rel_col(row, col) = real(system(sprintf("awk '!/^#/ && NF { if (++n == %d) print $%d }' '%s'", row, col, dat('static_release.dat'))))
rel_push_depth = rel_col(1, 9)
rel_sink_depth = rel_col(1, 10)
# Each run's title: its weight and outcome, from the table's rows (in block order).
rel_title(k) = system(sprintf("awk '!/^#/ && NF { if (++n == %d) printf \"W = %%.2f W_{max} = %%.3f: %%s at t = %%.2f\", $1, $2, ($3 > 0 ? \"floats\" : ($4 > 0 ? \"sinks\" : \"undecided\")), $6 }' '%s'", k, dat('static_release.dat')))
fig = 'static_release'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set multiplot layout 2,1 title "Static floating: cylinders of 0.9 and 1.1 W_max placed at rest on the surface (R = 0.2, θ = 100°)\n".rel_note noenhanced font ',9'
  set lmargin 12
  set xlabel 't (g/l_c)^{1/2} [-]'
  set ylabel 'centre depth / l_c [-]'
  set yrange [-0.4:1.9]
  set key bottom right font ',9'
  set label 1 'force maximum of the slow push' at graph 0.02, first rel_push_depth left offset 0,0.6 font ',9' tc rgb '#555555'
  set label 2 'sink depth (classifier)' at graph 0.02, first rel_sink_depth left offset 0,0.6 font ',9' tc rgb '#555555'
  plot dat('static_release_trajectories.dat') index 0 using 1:2 with lines lt 1 lw 2 title rel_title(1), \
       dat('static_release_trajectories.dat') index 1 using 1:2 with lines lt 2 lw 2 title rel_title(2), \
       rel_push_depth with lines ls REF notitle, rel_sink_depth with lines ls GUIDE notitle
  unset label 1
  unset label 2
  set ylabel 'upward force / σ [-]'
  set yrange [-0.5:4]
  set ytics 1
  set key bottom right font ',9' maxrows 2
  W1 = rel_col(1, 2)
  W2 = rel_col(2, 2)
  plot dat('static_release_trajectories.dat') index 0 using 1:4 with lines lt 1 lw 1 title 'force, 0.9 W_{max} run', \
       dat('static_release_trajectories.dat') index 1 using 1:4 with lines lt 2 lw 1 title 'force, 1.1 W_{max} run', \
       W1 with lines lt 1 dt 2 lw 1.5 title 'weight 0.9 W_{max}', W2 with lines lt 2 dt 2 lw 1.5 title 'weight 1.1 W_{max}'
  unset multiplot
  load 'end_fig.gp'
}
}
