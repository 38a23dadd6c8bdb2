# studies/regime/figures.gp - figures of the regime study: the float/sink boundary of the cylinder
# impact (Moghimi & Quinlan 2018, section IV.D, Fig. 16; Vella & Metcalfe 2007) by bisection. Data:
# studies/regime/regime.cpp. Units: l_c = sqrt(sigma/(rho g)) = 1 m, sqrt(l_c/g) = 1 s. Gates drawn
# (thresholds: the gate_<name> variables from studies/regime/gates.toml, the paper's pair from its
# [reference] table): the lower bound of Fc_above_model_R0.03_*, bath_Fc_fall_R0.03_W0.6 and _W1.

file_ok(f) = system("test -f '".f."' && echo 1 || echo 0") eq "1"
psz(x) = x * (ext eq 'pdf' ? FIG_PDF_POINTSIZE : FIG_PNG_POINTSIZE) / FIG_PNG_POINTSIZE
params = system("awk '/^# R = / { sub(/^# /, \"\"); print; exit }' '".dat('runs.dat')."'")
paper_float = ref_paper_F_float   # the paper's floating and sinking runs (W = 0.36)
paper_sink = ref_paper_F_sink
# The one-sided bound of the R = 0.03 boundary, F_c >= GATE_LOWER x the model: one factor for the
# four weights (checked).
GATE_LOWER = gate_Fc_above_model_R0_03_W0_36
if (gate_Fc_above_model_R0_03_W0_2 != GATE_LOWER || gate_Fc_above_model_R0_03_W0_6 != GATE_LOWER || gate_Fc_above_model_R0_03_W1 != GATE_LOWER) {
  print 'regime figures: the Fc_above_model gates differ between weights; the pages draw the W = 0.36 bound'
}

# ---------------------------------------------------------------- 1. regime diagram at R = 0.2 (Fig. 16)
# Every run at R = 0.2 and the bisected bracket at W = 0.36.
fig = 'R0.2'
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

# ---------------------------------------------------------------- 2. regime diagram at R = 0.03 (the gated boundary)
# The paper's pair at R = 0.03 and the bisections at four weights, gated above GATE_LOWER x the
# model at this R (Fc_above_model_R0.03_*); shaded up to the full-pull bound (docs/method.md 10.3).
if (file_ok(dat('runs_R0.03.dat'))) {
  # the scene note is longer than the page: the bath and each weight's own bath on lines of their own
  params_small = system("awk '/^# R = / { sub(/^# /, \"\"); sub(/, bath /, \"\\nbath \"); print; exit }' '".dat('runs_R0.03.dat')."'")
  dyn = file_ok(dat('model_dynamic.dat')) ? dat('model_dynamic.dat') : '/dev/null'
  fig = 'R0.03'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title "Floating and sinking at R = 0.03: impact Froude number against weight\n".params_small noenhanced font ',9'
    set xlabel 'W = π r^2 ρ_s g / σ [-]'
    set ylabel 'F = U / (g l_c)^{1/2} [-]'
    set xrange [0:1.2]
    set yrange [0:8]
    set key top right font ',8' spacing 0.85 samplen 2.5
    set style fill transparent solid 0.18 noborder
    # The paper's pair again at 2r/dx = 16 (pair_resolution.dat), drawn at W - 0.03.
    res16 = file_ok(dat('pair_resolution.dat')) ? dat('pair_resolution.dat') : '/dev/null'
    # The paper's points first, so that FVPM's markers at the same W are drawn over them.
    plot dat('model.dat') using 1:(GATE_LOWER * $7):6 with filledcurves lc rgb '#0072B2' \
           title sprintf('gate: F_c ≥ %g × the model; shaded up to the full-pull bound', GATE_LOWER), \
         dat('model.dat') using 1:6 with lines lt 2 lw 1.5 dt 2 title 'full-pull bound (docs/method.md 10.3)', \
         dat('model.dat') using 1:7 with lines lt 1 title 'quasi-static model, R = 0.03, θ = 100° (docs/method.md 10.4)', \
         dat('model.dat') using 1:3 with lines ls REF title 'point-load limit (docs/method.md 10.3)', \
         dyn using 1:2 with linespoints lt 1 lw 1.5 dt 3 pt 1 ps psz(0.8) lc rgb '#CC79A7' \
           title (dyn eq '/dev/null' ? '' : 'linear dynamic point load, informative (docs/method.md 10.8)'), \
         '+' using (0.36):(paper_float) every ::0::0 with points pt 4 ps psz(2.4) lc rgb '#000000' title sprintf('paper FVPM: floats (F = %g)', paper_float), \
         '+' using (0.36):(paper_sink) every ::0::0 with points pt 5 ps psz(2.4) lc rgb '#000000' title sprintf('paper FVPM: sinks (F = %g)', paper_sink), \
         dat('runs_R0.03.dat') using 1:($3 > 0 ? $2 : 1/0) with points pt 7 ps psz(1.3) lc rgb '#56B4E9' title 'FVPM run: floats', \
         dat('runs_R0.03.dat') using 1:($4 > 0 ? $2 : 1/0) with points pt 9 ps psz(1.3) lc rgb '#D55E00' title 'FVPM run: sinks', \
         dat('runs_R0.03.dat') using 1:($3 + $4 == 0 ? $2 : 1/0) with points pt 2 ps psz(1.6) lc rgb '#000000' title 'FVPM run: undecided / error', \
         dat('boundary_R0.03.dat') using ($1 + 0.03):2:3:4 with yerrorbars pt 7 ps psz(1.0) lc rgb '#009E73' lw 2 \
           title 'FVPM boundary (bisected bracket, drawn at W + 0.03)', \
         res16 using (0.33):($1 == 16 && $3 > 0 ? $2 : 1/0) with points pt 6 ps psz(1.5) lw 2 lc rgb '#56B4E9' \
           title (res16 eq '/dev/null' ? '' : 'FVPM 2r/dx = 16: floats (drawn at W - 0.03)'), \
         res16 using (0.33):($1 == 16 && $4 > 0 ? $2 : 1/0) with points pt 8 ps psz(1.5) lw 2 lc rgb '#D55E00' \
           title (res16 eq '/dev/null' ? '' : 'FVPM 2r/dx = 16: sinks (drawn at W - 0.03)')
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 2b. the boundary over each model (reported)
# boundary_R0.03.dat: 1 W, 2 F_c, 3 lo, 4 hi, 5 fixed angle, 6 point load, 9 full-pull bound,
# 10 linear dynamic point load. Expected: above the quasi-static models, below the bound.
if (file_ok(dat('boundary_R0.03.dat'))) {
  fig = 'R0.03_over_models'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title "The boundary at R = 0.03 over each model (reported, not gated; bars: the bracket)\n".\
              "expected above 1 for the quasi-static models, below 1 for the full-pull bound" noenhanced font ',9'
    set xlabel 'W = π r^2 ρ_s g / σ [-]'
    set ylabel 'F_c / F_c of the model [-]'
    set xrange [0:1.2]
    set yrange [0:2.5]
    set key top left font ',8' spacing 0.85 samplen 2.5
    set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead lt 0 lw 1.5
    f = dat('boundary_R0.03.dat')
    plot f using ($1 - 0.015):($2 / $5):($3 / $5):($4 / $5) with yerrorbars pt 7 ps psz(1.0) lw 2 lc rgb '#0072B2' \
           title 'quasi-static fixed angle, R = 0.03 (docs/method.md 10.4): gated ≥ 0.98', \
         f using ($1 - 0.005):($2 / $6):($3 / $6):($4 / $6) with yerrorbars pt 5 ps psz(1.0) lw 2 lc rgb '#000000' \
           title 'point-load limit (docs/method.md 10.3)', \
         f using ($1 + 0.005):($2 / $9):($3 / $9):($4 / $9) with yerrorbars pt 9 ps psz(1.0) lw 2 lc rgb '#D55E00' \
           title 'full-pull bound (docs/method.md 10.3)', \
         f using ($1 + 0.015):($2 / $10):($3 / $10):($4 / $10) with yerrorbars pt 13 ps psz(1.0) lw 2 lc rgb '#CC79A7' \
           title 'linear dynamic point load, informative (docs/method.md 10.8)'
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 3. bath-size sensitivity
# One page per checked weight (W = 0.6 and 1) that has its brackets: every run at that weight by bath, the base bracket, the gate's edge.
if (file_ok(dat('bath_size.dat')) && file_ok(dat('bath_runs.dat'))) {
  # the scene note is longer than the page: one line per clause
  bath_note = system("awk '/^# symmetry line/ { sub(/^# /, \"\"); gsub(/; /, \"\\n\"); sub(/, bath /, \"\\nbase bath \"); print; exit }' '".dat('bath_size.dat')."'")
  bath_weights = system("awk '!/^#/ && NF { printf \"%g\\n\", $1 }' '".dat('bath_size.dat')."' | sort -u")
  do for [Wb in bath_weights] {
    fig = 'bath_size_W'.Wb
    do for [ext in FIG_FORMATS] {
      reset
      load 'begin_fig.gp'
      GATE_BATH_FALL = Wb eq '1' ? gate_bath_Fc_fall_R0_03_W1 : gate_bath_Fc_fall_R0_03_W0_6
      Wn = real(Wb)
      set title sprintf("Critical Froude number against bath size, R = 0.03, W = %s (gate: it falls < %g%%)\n", Wb, 100 * GATE_BATH_FALL).bath_note noenhanced font ',10'  # not a gate: W is the body's weight
      set xlabel 'bath width / l_c [-] (depths 2.5, 3.5, 4.9 l_c)'
      set ylabel 'impact F = U / (g l_c)^{1/2} [-]'
      set xrange [3:10]
      set key outside below center vertical maxrows 3 font ',9'
      hi_base = real(system("awk -v W=".Wb." '!/^#/ && NF && $1 == W { print $5; exit }' '".dat('bath_size.dat')."'"))
      Fc_base = real(system("awk -v W=".Wb." '!/^#/ && NF && $1 == W { print $6; exit }' '".dat('bath_size.dat')."'"))
      set yrange [0.93 * Fc_base : 1.1 * Fc_base]  # the runs near the boundary; a bisection's first, far ends fall outside
      w_big = real(system("awk -v W=".Wb." '!/^#/ && NF && $1 == W { n++; if (n == 2) { print $2; exit } }' '".dat('bath_size.dat')."'"))
      edge = hi_base * (1 - GATE_BATH_FALL)
      edge_line(x) = abs(x - w_big) < 0.6 ? edge : 1/0  # drawn across the enlarged bath only
      plot dat('bath_runs.dat') using ($1 == Wn && $8 == 1 && $5 > 0 ? $2 - 0.12 : 1/0):4 with points pt 6 ps psz(1.4) lc rgb '#0072B2' title 'stored runs: floats', \
           dat('bath_runs.dat') using ($1 == Wn && $8 == 1 && $6 > 0 ? $2 - 0.12 : 1/0):4 with points pt 9 ps psz(1.4) lc rgb '#D55E00' title 'stored runs: sinks', \
           dat('bath_size.dat') using ($1 == Wn && $6 == $6 ? $2 + 0.3 : 1/0):6:4:5 with yerrorbars pt 7 ps psz(1.0) lw 2 lc rgb '#009E73' title "this tier's base bracket of F_c", \
           dat('bath_runs.dat') using ($1 == Wn && $8 == 0 && $5 > 0 ? $2 + 0.12 : 1/0):4 with points pt 6 ps psz(1.4) lw 3 lc rgb '#56B4E9' title "this tier's runs: floats", \
           dat('bath_runs.dat') using ($1 == Wn && $8 == 0 && $6 > 0 ? $2 + 0.12 : 1/0):4 with points pt 9 ps psz(1.4) lc rgb '#E69F00' title "this tier's runs: sinks", \
           edge_line(x) with lines ls GATE title sprintf("gate: F_c there >= %g x base hi", 1 - GATE_BATH_FALL)
      load 'end_fig.gp'
    }
  }
}

# ---------------------------------------------------------------- 4. the paper's sinking run against R and 2r/dx
if (file_ok(dat('radius_study.dat'))) {
  study_note = system("awk '/^# W = / { sub(/^# /, \"\"); print; exit }' '".dat('radius_study.dat')."'")
  F_study = real(system("awk '/^# W = / { for (k = 1; k <= NF; ++k) if ($k == \"F\") { v = $(k + 2); sub(/,$/, \"\", v); print v; exit } }' '".dat('radius_study.dat')."'"))
  fig = 'radius_study'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot layout 1,2 title "The paper's sinking run against cylinder radius and resolution\n".study_note noenhanced font ',10'
    set tmargin 6
    # left: deepest point as a fraction of the sink depth
    set xlabel 'R = r / l_c [-]'
    set ylabel 'deepest centre depth / sink depth [-]'
    set xrange [0:0.22]
    set yrange [0:1.1]
    set xtics 0.05
    set link x2 via (pi * x * F_study**2 / 2) inverse (2 * x / (pi * F_study**2))
    set x2tics 0.5 nomirror
    set x2label 'slamming / largest capillary pull ≈ π R F^2/2 [-]' font ',9' offset 0,-0.3
    set xtics nomirror
    set key bottom left font ',9'
    set label 1 'sinks (top 2 l_c sin(θ/2) below the surface)' at graph 0.03, first 1.03 font ',9' tc rgb '#555555'
    plot 1 with lines ls GUIDE notitle, \
         dat('radius_study.dat') using ($2 == 4 ? $1 : 1/0):6 with points pt 6 ps psz(1.8) lw 2 lc rgb '#0072B2' title '2r/dx = 4', \
         dat('radius_study.dat') using ($2 == 8 ? $1 : 1/0):6 with points pt 7 ps psz(1.6) lc rgb '#0072B2' title '2r/dx = 8', \
         dat('radius_study.dat') using ($2 == 16 ? $1 : 1/0):6 with points pt 9 ps psz(1.8) lc rgb '#D55E00' title '2r/dx = 16'
    unset label 1
    unset link x2
    unset x2tics
    unset x2label
    # right: centre depth against time, one line per run
    set xlabel 't (g/l_c)^{1/2} [-]'
    set ylabel 'centre depth / l_c [-]'
    set xrange [0:*]
    set yrange [-0.3:3.1]  # room for the key above the sink depths
    set xtics 0.2
    set ytics 0.5
    set key top left font ',8' spacing 0.9
    set title "2r/dx = 4 thin, 8 medium, 16 wide pale;\ndotted: each R's sink depth" font ',9' noenhanced
    n_runs = int(system("awk '!/^#/ && NF { n++ } END { print n + 0 }' '".dat('radius_study.dat')."'"))
    run_R(k) = real(system(sprintf("awk '!/^#/ && NF { if (++n == %d) { print $1; exit } }' '%s'", k, dat('radius_study.dat'))))
    run_res(k) = int(system(sprintf("awk '!/^#/ && NF { if (++n == %d) { print $2; exit } }' '%s'", k, dat('radius_study.dat'))))
    run_sink(k) = real(system(sprintf("awk '!/^#/ && NF { if (++n == %d) { print $5; exit } }' '%s'", k, dat('radius_study.dat'))))
    run_graded(k) = int(system(sprintf("awk '!/^#/ && NF { if (++n == %d) { print ($12 > 0); exit } }' '%s'", k, dat('radius_study.dat'))))
    R_col(R) = R > 0.15 ? '#D55E00' : (R > 0.075 ? '#0072B2' : '#009E73')
    plot for [k = 1:n_runs] dat('radius_trajectories.dat') index sprintf('R%g_res%d', run_R(k), run_res(k)) using 1:2 \
           with lines lw (run_res(k) == 4 ? 1 : (run_res(k) == 16 ? 6 : 2)) \
           lc rgb (run_res(k) == 16 ? '#a0'.R_col(run_R(k))[2:7] : R_col(run_R(k))) \
           title sprintf('R = %g, 2r/dx = %d%s', run_R(k), run_res(k), run_graded(k) ? ', graded' : ''), \
         for [k = 1:n_runs] run_sink(k) with lines dt 3 lw 1.2 lc rgb (R_col(run_R(k))) notitle
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 5. F_c over the model against R
if (file_ok(dat('small_R.dat'))) {
  small_note = system("awk '/^# W = / { sub(/^# /, \"\"); gsub(/; /, \"\\n\"); print; exit }' '".dat('small_R.dat')."'")
  fig = 'small_R'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title "Critical Froude number of FVPM over the quasi-static model's, same R\n".small_note noenhanced font ',9'
    set xlabel 'R = r / l_c [-]'
    set ylabel 'F_c (FVPM) / F_c (quasi-static model) [-]'
    set logscale x  # R = 0.03 and 0.05 apart enough for their labels
    set xrange [0.02:0.3]
    set yrange [0.8:2.8]
    set xtics (0.02, 0.03, 0.05, 0.1, 0.2, 0.3)
    set key top left font ',9'
    set label 1 sprintf('gate at R = 0.03: F_c ≥ %g × the model (dotted)', GATE_LOWER) at graph 0.03, first 0.93 font ',9' tc rgb '#555555'
    plot 1 with lines ls REF title 'quasi-static model (docs/method.md 10.4)', \
         GATE_LOWER with lines ls GATE notitle, \
         dat('small_R.dat') using 1:($5 / $6):($3 / $6):($4 / $6) with yerrorbars pt 7 ps psz(1.4) lw 2 \
           lc rgb '#009E73' title 'FVPM: bisected bracket / model', \
         dat('small_R.dat') using 1:($4 / $6):(sprintf('%.2f-%.2f x', $3 / $6, $4 / $6)) with labels offset 0,1.2 font ',9' notitle
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 6. the bisections' cost
# The F_c bracket at R = 0.03 against the wall time spent bisecting (bisection.dat): what each
# round of runs bought. Timings are data, never gates.
if (file_ok(dat('bisection.dat'))) {
  fig = 'bisection_cost'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set logscale xy
    set autoscale xy
    set offsets graph 0.05, graph 0.2, graph 0.1, graph 0.1
    set title "The F_c bracket against bisection cost (R = 0.03)\n".\
        "{/=10 wall time: each round costs its longest run; the bisections share the cores}"
    set xlabel 'cumulative wall time of the bisection [s]'
    set format x '10^{%L}'
    set ylabel '(F_{hi} - F_{lo}) / F_c [-]'
    set format y '10^{%L}'
    set key top right opaque box
    w_names = system("awk '/^# bisection_W/ { printf \"%s \", $2 }' '".dat('bisection.dat')."'")
    # the bisections' target width, 2% of F_c (studies/regime/regime.cpp), across the whole frame (a
    # plotted constant would span only the data's x range)
    set arrow 1 from graph 0, first 0.02 to graph 1, first 0.02 nohead ls GUIDE
    plot for [k = 1:words(w_names)] dat('bisection.dat') index word(w_names, k) using 1:(($3 - $2) / (0.5 * ($2 + $3))) \
         with linespoints lt k ps psz(1.2 * FIG_PNG_POINTSIZE) title 'W = '.word(w_names, k)[12:], \
         NaN with lines ls GUIDE title 'bisection target: 2% of F_c'
    load 'end_fig.gp'
  }
}
