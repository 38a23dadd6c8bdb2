# verification/cases/laplace/figures.gp - figures of the laplace case: square drop relaxing to a circle
# (Moghimi & Quinlan 2018, section IV.A, Figs. 4-9; conventions: reports/common.gp).
# Data: verification/cases/laplace/laplace.cpp. Gates drawn (thresholds: the gate_<name> variables from
# verification/cases/laplace/gates.toml): eps_p_* at L/dx = 25 (quick tier: quick_eps_p_Oh0_0166 at
# L/dx = 10, the 1% bound scaled by first order, and quick_eps_p_finest at the finest sweep point),
# p_spread_*, order (quick_order), KE_star_* (quick_KE_star_Oh0_0166).
# Both tiers: figures whose data are absent (snapshots, ke_coarse in the quick tier) are skipped,
# and the number of blocks (Ohnesorge numbers, resolutions, snapshot times) is read from the files.
# laplace.toml has rho0 = sigma = L = 1, so the SI velocity file is already in capillary units:
# x [m] = x/L, |u| [m/s] = |u| / sqrt(sigma/(rho L)), and u* = |u| mu/sigma = Oh |u|.

# ---------------------------------------------------------------- helpers
file_ok(f) = system("test -f '".f."' && echo 1 || echo 0") eq "1"
# Names of the blocks of a write_blocks file ("# name" lines after the column header), blank-separated.
block_names(f) = system("awk 'NR > 1 && /^# / { sub(/^# /, \"\"); printf \"%s \", $0 }' '".f."'")
# The value after '=' in a block name: "Oh=0.0166" -> "0.0166".
name_value(s) = s[strstrt(s, '=') + 1:]
# '.' -> '_' (file tags as in laplace.cpp's oh_gate: Oh = 0.0166 -> final_Oh0_0166_...).
dot2us(s) = (strstrt(s, '.') > 0 ? s[1:strstrt(s, '.') - 1].'_'.dot2us(s[strstrt(s, '.') + 1:]) : s)
eps_file(v) = dat('final_Oh'.dot2us(v).'_eps_r.dat')
vel_file(v) = dat('final_Oh'.dot2us(v).'_velocity.dat')
# Colour and symbol per Ohnesorge number, fixed over tiers (quick has Oh = 0.0166 only).
OH_ALL = "0 0.00166 0.0166 0.166"
oh_lt(v) = (v eq word(OH_ALL, 1) ? 1 : v eq word(OH_ALL, 2) ? 2 : v eq word(OH_ALL, 3) ? 3 : v eq word(OH_ALL, 4) ? 4 : 5)
# Filled / open symbols per Ohnesorge number (circle, square, triangle, diamond, pentagon).
PT_FILLED = "7 5 9 13 15"
PT_OPEN = "6 4 8 12 14"
FS_RED = '#d00000'    # free-surface particles (the paper's red points)
INNER_C = '#6a9fcf'   # other particles
LDX_FULL = 25         # the full tier's (and the paper's) resolution L/dx, where the eps_p_* gates apply
GATE_EPS = gate_eps_p_Oh0_0166   # |eps_p| gate at L/dx = 25 (the same for every Oh: checked below)
if (gate_eps_p_Oh0 != GATE_EPS || gate_eps_p_Oh0_00166 != GATE_EPS || gate_eps_p_Oh0_166 != GATE_EPS) {
  print 'laplace figures: the eps_p gates differ between Ohnesorge numbers; the pages draw the Oh = 0.0166 one'
}
# A point size in a plot command is absolute; psz(x) is x as seen in the PNG, scaled for the PDF
# (begin_fig.gp sets a smaller default pointsize there).
psz(x) = x * (ext eq 'pdf' ? FIG_PDF_POINTSIZE : FIG_PNG_POINTSIZE) / FIG_PNG_POINTSIZE

# Square panels on a grid (multiplot without `layout`, so that equal scaling leaves no panel
# misplaced): set g_rows, g_cols, the usable screen box g_left g_right g_bottom g_top and the gaps
# g_gx g_gy, then `eval GRID_INIT` once and `eval GRID_PANEL` before panel k (0-based, row-major).
# Equal x and y ranges in a square panel give equal scaling. ASPECT: page width/height (7 x 4.5 in,
# 1050 x 675 px).
ASPECT = 7.0 / 4.5
GRID_INIT = "g_wa = (g_right - g_left - (g_cols - 1) * g_gx) / g_cols; " . \
            "g_ha = (g_top - g_bottom - (g_rows - 1) * g_gy) / g_rows; " . \
            "g_w = (g_wa < g_ha / ASPECT) ? g_wa : g_ha / ASPECT; g_h = g_w * ASPECT; " . \
            "g_x0 = 0.5 * (g_left + g_right - g_cols * g_w - (g_cols - 1) * g_gx); " . \
            "g_y1 = 0.5 * (g_top + g_bottom + g_rows * g_h + (g_rows - 1) * g_gy)"
GRID_PANEL = "g_c = k % g_cols; g_r = k / g_cols; " . \
             "set lmargin at screen g_x0 + g_c * (g_w + g_gx); set rmargin at screen g_x0 + g_c * (g_w + g_gx) + g_w; " . \
             "set tmargin at screen g_y1 - g_r * (g_h + g_gy); set bmargin at screen g_y1 - g_r * (g_h + g_gy) - g_h"
# Axis labels and tick labels only on the outer panels of a grid of n panels (panel k).
GRID_LABELS = "if (g_c == 0) { set ylabel 'y/L [-]' offset 1.2, 0; set format y '%g' } else { unset ylabel; set format y '' }; " . \
              "if (k + g_cols >= n_panels) { set xlabel 'x/L [-]' offset 0, 0.4; set format x '%g' } else { unset xlabel; set format x '' }"

# Ohnesorge numbers of the run, in laplace.cpp's order (from ke_main.dat; else from the files).
if (file_ok(dat('ke_main.dat'))) {
  oh_vals = ''
  tmp_names = block_names(dat('ke_main.dat'))
  do for [k = 1:words(tmp_names)] { oh_vals = oh_vals.name_value(word(tmp_names, k)).' ' }
} else {
  oh_vals = ''
  do for [k = 1:words(OH_ALL)] { if (file_ok(eps_file(word(OH_ALL, k)))) { oh_vals = oh_vals.word(OH_ALL, k).' ' } }
}
n_oh = words(oh_vals)

# Main resolution L/dx (25 full tier, 10 quick) from the particle count N = (L/dx)^2 of a final state.
ldx_main = -1
do for [k = 1:n_oh] {
  if (ldx_main < 0 && file_ok(eps_file(word(oh_vals, k)))) {
    stats eps_file(word(oh_vals, k)) using 1 nooutput
    ldx_main = int(sqrt(STATS_records) + 0.5)
  }
}
# The tier: the quick tier's main resolution is coarser than L/dx = 25 (no final state: results.json's tier).
quick = ldx_main > 0 ? ldx_main != LDX_FULL : gates_tier eq 'quick'
# The |eps_p| gate of the tier at the main resolution (quick: the 1% bound scaled by first order).
GATE_MAIN = quick ? gate_quick_eps_p_Oh0_0166 : GATE_EPS
GATE_MAIN_TXT = quick ? sprintf('quick gate ±%.3g%% (%g%% × %d/(L/Δx))', 100 * GATE_MAIN, 100 * GATE_EPS, LDX_FULL) : \
    sprintf('gate ±%g%%', 100 * GATE_MAIN)

# stats honours the x/y ranges left by a previous figure: each section starts with `reset`.

# ---------------------------------------------------------------- 1. snapshots (paper Fig. 4)
reset
if (file_ok(dat('snapshots.dat'))) {
  f_snap = dat('snapshots.dat')
  snap_names = block_names(f_snap)
  stats f_snap using 1 nooutput
  n_snap = STATS_blocks < 6 ? STATS_blocks : 6
  stats f_snap index 0 using 1 nooutput
  ldx_snap = int(sqrt(STATS_records) + 0.5)
  fig = 'snapshots'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot title sprintf("Square drop relaxing to a circle, Oh = 0.0166, L/Δx = %d\n{/=11 red: free-surface particles, blue: others; t^* = t/τ, τ: Rayleigh period}", ldx_snap) font ',13'
    n_panels = n_snap
    g_rows = 2; g_cols = 3; g_left = 0.115; g_right = 0.98; g_bottom = 0.12; g_top = 0.82; g_gx = 0.02; g_gy = 0.07
    eval GRID_INIT
    set xrange [-0.65:0.65]
    set yrange [-0.65:0.65]
    set xtics 0.5
    set ytics 0.5
    set mxtics 5
    set mytics 5
    unset key
    set style fill solid 1.0 noborder
    do for [k = 0:n_snap - 1] {
      eval GRID_PANEL
      eval GRID_LABELS
      set title sprintf('t^* = %s', name_value(word(snap_names, k + 1))) offset 0, -0.8
      plot f_snap index k using 1:($3 == 0 ? $2 : NaN):(0.45 / ldx_snap) with circles lc rgb INNER_C notitle, \
           f_snap index k using 1:($3 == 1 ? $2 : NaN):(0.45 / ldx_snap) with circles lc rgb FS_RED notitle
    }
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 2. eps_p against r* (paper Fig. 5)
reset
eps_vals = ''
do for [k = 1:n_oh] { if (file_ok(eps_file(word(oh_vals, k)))) { eps_vals = eps_vals.word(oh_vals, k).' ' } }
n_eps = words(eps_vals)
GATE_SPREAD = quick ? gate_quick_p_spread_Oh0_0166 : gate_p_spread_Oh0_0166   # max |p_i - p_mean| / p_AN
if (n_eps > 0) {
  array EPS_MEAN[n_eps]
  array EPS_SPREAD[n_eps]
  dev_max = 0
  dev_min = 1e300
  do for [k = 1:n_eps] {
    stats eps_file(word(eps_vals, k)) using 2 nooutput
    EPS_MEAN[k] = STATS_mean
    undefine STATS_*
    stats eps_file(word(eps_vals, k)) using (abs($2 - EPS_MEAN[k]) > 0 ? abs($2 - EPS_MEAN[k]) : NaN) nooutput
    if (exists("STATS_max")) {
      EPS_SPREAD[k] = STATS_max
      dev_max = STATS_max > dev_max ? STATS_max : dev_max
      dev_min = STATS_min < dev_min ? STATS_min : dev_min
    }
  }
  # Exact zeros are not drawn on the log axis; at most 8 decades below the largest deviation.
  dev_min = dev_min > dev_max * 1e-8 ? dev_min : dev_max * 1e-8
  dev_lo = dev_max > 0 ? 10**floor(log10(dev_min) - 0.3) : 1e-16
  dev_hi = 10**ceil(log10(GATE_SPREAD > dev_max ? GATE_SPREAD : dev_max) + 1.5)
  fig = 'eps_r'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot title sprintf('Final pressure error of every particle, L/Δx = %d', ldx_main) font ',13'
    # left: eps_p,i against r*, the analytic 0 and the |eps_p| gate
    set lmargin at screen 0.11
    set rmargin at screen 0.55
    set bmargin at screen 0.38
    set tmargin at screen 0.85
    set title 'ε_{p,i} on the scale of the gate' font ',11' offset 0, -0.5
    set xlabel 'r^* = |x_i - x̄| / R [-]' offset 0, 0.4
    set ylabel 'ε_{p,i} = (p_i - σ/R) / (σ/R) [-]'
    set xrange [0:1.05]
    set yrange [-1.5 * GATE_MAIN : 1.5 * GATE_MAIN]
    set format y '%.3g'
    unset key
    plot 0 with lines ls REF, GATE_MAIN with lines ls GATE lw 2.5, -GATE_MAIN with lines ls GATE lw 2.5, \
         for [k = 1:n_eps] eps_file(word(eps_vals, k)) using 1:($3 == 0 ? $2 : NaN) with points \
             lt oh_lt(word(eps_vals, k)) pt int(word(PT_FILLED, oh_lt(word(eps_vals, k)))), \
         for [k = 1:n_eps] eps_file(word(eps_vals, k)) using 1:($3 == 1 ? $2 : NaN) with points \
             lt oh_lt(word(eps_vals, k)) pt int(word(PT_OPEN, oh_lt(word(eps_vals, k)))) lw 1 ps psz(1.5)
    # right: deviation from the drop mean (uniform pressure, paper Fig. 5), log scale
    set lmargin at screen 0.71
    set rmargin at screen 0.98
    set title 'deviation from the mean' font ',11' offset 0, -0.5
    set ylabel '|ε_{p,i} - mean ε_p| [-]' offset 0.5, 0
    set logscale y
    set yrange [dev_lo:dev_hi]
    set format y '10^{%L}'
    set ytics 100
    plot GATE_SPREAD with lines ls GATE lw 2.5 dt 4, \
         for [k = 1:n_eps] eps_file(word(eps_vals, k)) using 1:($3 == 0 && $2 != EPS_MEAN[k] ? abs($2 - EPS_MEAN[k]) : NaN) \
             with points lt oh_lt(word(eps_vals, k)) pt int(word(PT_FILLED, oh_lt(word(eps_vals, k)))), \
         for [k = 1:n_eps] eps_file(word(eps_vals, k)) using 1:($3 == 1 && $2 != EPS_MEAN[k] ? abs($2 - EPS_MEAN[k]) : NaN) \
             with points lt oh_lt(word(eps_vals, k)) pt int(word(PT_OPEN, oh_lt(word(eps_vals, k)))) lw 1 ps psz(1.5)
    # legend of both panels: an empty plot across the bottom of the page
    unset title
    unset logscale
    unset border
    unset tics
    unset grid
    unset xlabel
    unset ylabel
    set lmargin at screen 0.04
    set rmargin at screen 0.98
    set bmargin at screen 0.005
    set tmargin at screen 0.22
    set xrange [0:1]
    set yrange [0:1]
    set key inside center center vertical maxrows 5 Left reverse font ',10' spacing 1.05 samplen 4 nobox
    plot NaN with lines ls REF title 'analytic: p = σ/R (ε_p = 0)', \
         NaN with lines ls GATE lw 2.5 title GATE_MAIN_TXT, \
         NaN with lines ls GATE lw 2.5 dt 4 title 'gate: |p_i - p_{mean}| ≤ '.pow10_txt(GATE_SPREAD).' σ/R', \
         NaN with points lc rgb '#000000' pt 7 title 'filled: interior particles', \
         NaN with points lc rgb '#000000' pt 6 lw 1 ps psz(1.5) title 'open: free-surface particles', \
         for [k = 1:n_eps] NaN with points lt oh_lt(word(eps_vals, k)) pt int(word(PT_FILLED, oh_lt(word(eps_vals, k)))) \
             title sprintf('Oh = %s: mean ε_p = %.4f', word(eps_vals, k), EPS_MEAN[k])
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 3. final shapes of the sweep (paper Fig. 6)
reset
if (file_ok(dat('shapes.dat'))) {
  f_shape = dat('shapes.dat')
  shape_names = block_names(f_shape)
  stats f_shape using 1 nooutput
  n_shape = STATS_blocks
  shape_cols = n_shape < 3 ? n_shape : 3
  shape_rows = (n_shape + shape_cols - 1) / shape_cols
  R_circle = 1 / sqrt(pi)   # radius of the final circle, area L^2
  fig = 'shapes'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot title "Final states of the resolution sweep, Oh = 0.0166\n{/=11 red: free-surface particles, blue: others; dashed: circle of area L^2 (R = L/√π)}" font ',13'
    n_panels = n_shape
    g_rows = shape_rows; g_cols = shape_cols; g_left = 0.115; g_right = 0.98; g_bottom = 0.12; g_top = 0.82; g_gx = 0.02; g_gy = 0.07
    eval GRID_INIT
    set xrange [-0.65:0.65]
    set yrange [-0.65:0.65]
    set xtics 0.5
    set ytics 0.5
    set mxtics 5
    set mytics 5
    unset key
    set style fill solid 1.0 noborder
    set parametric
    set trange [0:2 * pi]
    set samples 200
    do for [k = 0:n_shape - 1] {
      ldx_k = int(name_value(word(shape_names, k + 1)))
      eval GRID_PANEL
      eval GRID_LABELS
      set title sprintf('L/Δx = %d', ldx_k) offset 0, -0.8
      plot f_shape index k using 1:($3 == 0 ? $2 : NaN):(0.45 / ldx_k) with circles lc rgb INNER_C notitle, \
           f_shape index k using 1:($3 == 1 ? $2 : NaN):(0.45 / ldx_k) with circles lc rgb FS_RED notitle, \
           R_circle * cos(t), R_circle * sin(t) with lines ls REF lw 1 notitle
    }
    unset parametric
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 4. convergence of eps_p (paper Fig. 7)
reset
if (file_ok(dat('convergence.dat'))) {
  f_conv = dat('convergence.dat')
  stats f_conv using 1:2 nooutput
  h_min = STATS_min_x
  h_max = STATS_max_x
  e_min = STATS_min_y
  e_max = STATS_max_y
  n_conv = STATS_records
  stats f_conv using ($1 == h_min ? $2 : NaN) nooutput
  e_fine = STATS_max
  stats f_conv using 3 nooutput
  any_negative = STATS_min < 0
  has_fit = file_ok(dat('fit.dat'))
  fit_slope = 1; fit_icpt = 0; fit_err = 0
  if (has_fit) {
    stats dat('fit.dat') using 1 nooutput
    fit_slope = STATS_max
    stats dat('fit.dat') using 2 nooutput
    fit_icpt = STATS_max
    stats dat('fit.dat') using 3 nooutput
    fit_err = STATS_max
  }
  # Quick tier: the sweep's finest point has its own gate (the 1% bound scaled by first order); in
  # the full tier GATE_FINE is that scaling too, only to size the axis.
  ldx_fine = int(1.0 / h_min + 0.5)
  quick_sweep = ldx_fine < LDX_FULL
  GATE_FINE = quick_sweep ? gate_quick_eps_p_finest : GATE_EPS * LDX_FULL * h_min
  GATE_ORDER = quick ? gate_quick_order : gate_order
  x_lo = (h_min < 1.0 / LDX_FULL ? h_min : 1.0 / LDX_FULL) / 1.4
  x_hi = h_max * 1.4
  y_lo = (e_min < GATE_EPS ? e_min : GATE_EPS) / 2
  y_hi = (e_max > GATE_FINE ? e_max : GATE_FINE) * 8
  fig = 'convergence'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title 'Convergence of the Laplace pressure, Oh = 0.0166 (point labels: L/Δx)'
    set xlabel 'Δx/L [-]'
    set ylabel '|ε_p| = |p - σ/R| / (σ/R) [-]'
    set logscale xy
    set xrange [x_lo:x_hi]
    set yrange [y_lo:y_hi]
    set xtics (0.01, 0.02, 0.03, 0.04, 0.05, 0.07, 0.1, 0.15, 0.2)
    set mxtics default
    set ytics (1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1)
    set format y '%g'
    set key top left Left reverse font ',11'
    set samples 50
    fit_line(h) = exp(fit_icpt) * h**fit_slope
    plot (has_fit ? fit_line(x) : NaN) with lines lt 2 \
             title (has_fit ? sprintf('fit: |ε_p| = %.3g (Δx/L)^{%.3f ± %.1g}', exp(fit_icpt), fit_slope, fit_err) : ''), \
         e_fine * (x / h_min)**GATE_ORDER with lines ls GATE lw 2 \
             title sprintf('gate: fitted slope ≥ %g (slope-%g line, finest point)', GATE_ORDER, GATE_ORDER), \
         e_fine * x / h_min with lines ls REF title 'slope 1 (reference, through the finest point)', \
         f_conv using 1:($3 >= 0 ? $2 : NaN) with points lt 1 pt 7 ps psz(1.8) title 'FVPM, ε_p > 0', \
         f_conv using 1:($3 < 0 ? $2 : NaN) with points lt 1 pt 6 ps psz(1.8) title (any_negative ? 'FVPM, ε_p < 0' : ''), \
         f_conv using 1:2:(sprintf('%d', int(1.0 / $1 + 0.5))) with labels right offset char -1, 0.6 font ',10' notitle, \
         '+' using (1.0 / LDX_FULL):(GATE_EPS) every ::0::0 with points ls GATE pt 12 ps psz(3.5) lw 2 \
             title sprintf('gate: |ε_p| ≤ %g%% at Δx/L = %g', 100 * GATE_EPS, 1.0 / LDX_FULL), \
         '+' using (h_min):(quick_sweep ? GATE_FINE : NaN) every ::0::0 with points ls GATE pt 8 ps psz(3.5) lw 2 \
             title (quick_sweep ? sprintf('quick gate: |ε_p| ≤ %.4g%% at L/Δx = %d', 100 * GATE_FINE, ldx_fine) : '')
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 5. kinetic energy decay (paper Fig. 8)
# One line per pair of gates of equal threshold (checked): Oh = 0 and 0.00166, Oh = 0.0166 and 0.166.
GATE_KE10 = gate_KE_star_Oh0
GATE_KE14 = quick ? gate_quick_KE_star_Oh0_0166 : gate_KE_star_Oh0_0166
if (gate_KE_star_Oh0_00166 != GATE_KE10 || (!quick && gate_KE_star_Oh0_166 != GATE_KE14)) {
  print 'laplace figures: the KE_star gates of one line differ; the page draws those of Oh = 0 and 0.0166'
}
do for [ke in "ke_main ke_coarse"] {
  f_ke = dat(ke.'.dat')
  reset
  if (file_ok(f_ke)) {
    ke_names = block_names(f_ke)
    stats f_ke using 1 nooutput
    n_ke = STATS_blocks
    t_last = STATS_max
    stats f_ke using 1:4 nooutput
    mach_max = STATS_max_y
    mach_t = STATS_pos_max_y
    # The first steps of the square carry a start-up transient; the paper's M_max is the settled one.
    stats f_ke using ($1 > 1 ? $4 : NaN) nooutput
    mach_late = STATS_max
    # Which KE gates apply: one level for Oh = 0 and 0.00166, a lower one for Oh = 0.0166 and 0.166.
    gate10 = strstrt(' '.ke_names.' ', ' Oh=0 ') > 0 || strstrt(' '.ke_names.' ', ' Oh=0.00166 ') > 0
    gate14 = strstrt(' '.ke_names.' ', ' Oh=0.0166 ') > 0 || strstrt(' '.ke_names.' ', ' Oh=0.166 ') > 0
    ldx_ke = (ke eq 'ke_coarse') ? 10 : ldx_main
    # The KE gates apply at the main resolution; at L/dx = 10 the same levels are drawn for comparison.
    ke_word = (ke eq 'ke_coarse') ? 'level' : 'gate'
    fig = ke
    do for [ext in FIG_FORMATS] {
      reset
      load 'begin_fig.gp'
      set title sprintf("Kinetic-energy decay, L/Δx = %d\n{/=10 M_{max} = %.3f at t^* = %.2g (start-up), %.3f after t^* = 1}", ldx_ke, mach_max, mach_t, mach_late)
      set xlabel 't^* = t/τ [-]'
      set ylabel 'KE^* = KE / (4 L σ) [-]'
      set logscale y
      set format y '10^{%L}'
      set xrange [0:t_last]
      set yrange [*:1]
      set ytics 100
      set mytics 10
      set rmargin at screen 0.665
      set key at screen 0.675, graph 1 left top Left reverse font ',10' samplen 2.5 nobox
      if (ke eq 'ke_coarse') { set label 1 '{/=10 (levels of the L/Δx = 25 gates)}' at screen 0.69, graph 0.64 left }
      plot for [k = 0:n_ke - 1] f_ke index k using 1:($2 > 0 ? $2 : NaN) with lines \
               lt oh_lt(name_value(word(ke_names, k + 1))) title sprintf('Oh = %s', name_value(word(ke_names, k + 1))), \
           (gate10 ? GATE_KE10 : NaN) with lines ls GATE lw 2.5 title (gate10 ? ke_word.' '.pow10_txt(GATE_KE10).', Oh ≤ 0.00166' : ''), \
           (gate14 ? GATE_KE14 : NaN) with lines ls GATE lw 2.5 dt 4 title (gate14 ? ke_word.' '.pow10_txt(GATE_KE14).', Oh ≥ 0.0166' : '')
      load 'end_fig.gp'
    }
  }
}

# ---------------------------------------------------------------- 6. steady velocity field (paper Fig. 9)
reset
vel_vals = ''
do for [v in "0.00166 0.0166"] { if (strstrt(' '.oh_vals, ' '.v.' ') > 0 && file_ok(vel_file(v))) { vel_vals = vel_vals.v.' ' } }
n_vel = words(vel_vals)
if (n_vel > 0) {
  array VEL_MAX[n_vel]
  array VEL_H[n_vel]
  do for [k = 1:n_vel] {
    stats vel_file(word(vel_vals, k)) using 5 nooutput
    VEL_MAX[k] = STATS_max
    VEL_H[k] = 1.0 / sqrt(STATS_records)   # particle spacing / L
  }
  fig = 'velocity'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot title sprintf("Steady velocity field at the end, L/Δx = %d\n{/=10 arrows centred on the particles, longest = 1.2 Δx per panel; |u| in units of √(σ/ρL); u^* = |u| μ/σ}", ldx_main) font ',13'
    n_panels = n_vel
    g_rows = 1; g_cols = n_vel; g_left = 0.115; g_right = 0.98; g_bottom = 0.12; g_top = 0.74; g_gx = 0.10; g_gy = 0
    eval GRID_INIT
    set xrange [-0.65:0.65]
    set yrange [-0.65:0.65]
    set xtics 0.25
    set ytics 0.25
    unset key
    do for [k = 0:n_vel - 1] {
      eval GRID_PANEL
      set xlabel 'x/L [-]' offset 0, 0.4
      set ylabel 'y/L [-]' offset 1.2, 0
      v = word(vel_vals, k + 1)
      s = 1.2 * VEL_H[k + 1] / VEL_MAX[k + 1]
      # u* = |u| mu / sigma = Oh |u| with rho = sigma = L = 1 (laplace.toml).
      set title sprintf("Oh = %s\n|u|_{max} = %.2e,  u^*_{max} = %.2e", v, VEL_MAX[k + 1], VEL_MAX[k + 1] * v) font ',11' offset 0, -0.5
      plot vel_file(v) using 1:2 with points pt 7 ps psz(0.4) lc rgb '#999999' notitle, \
           vel_file(v) using ($1 - 0.5 * $3 * s):($2 - 0.5 * $4 * s):($3 * s):($4 * s) with vectors head filled size screen 0.006, 22 lw 1 lt 1 notitle
    }
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 7. work-precision (cost of accuracy)
reset
if (file_ok(dat('cost.dat'))) {
  f_cost = dat('cost.dat')
  stats f_cost using 1:2 nooutput
  w_lo = STATS_min_x / 2; w_hi = STATS_max_x * 3
  e_lo = STATS_min_y / 1.6; e_hi = STATS_max_y * 1.6
  stats f_cost using 3 nooutput
  k_lo = STATS_min / 10; k_hi = STATS_max * 10
  stats f_cost using 4 nooutput
  cost_lo = int(STATS_min); cost_hi = int(STATS_max)
  # In the full tier the sweep reuses the Oh = 0.0166 run at the main resolution, which ran longer.
  stats f_cost using ($4 == ldx_main ? 1 : 0) nooutput
  cost_note = (STATS_sum > 0 && file_ok(dat('ke_main.dat')) && ldx_main != cost_lo && ldx_main != cost_hi) ? \
      sprintf('; L/Δx = %d is the longer run of the Oh sweep', ldx_main) : ''
  fig = 'speed_error'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot title sprintf("Work-precision of the resolution sweep L/Δx = %d…%d, Oh = 0.0166\n{/=10 point labels: L/Δx%s}", cost_lo, cost_hi, cost_note) font ',13'
    set logscale xy
    set xlabel 'wall time [s]' offset 0, 0.4
    set xrange [w_lo:w_hi]
    set format x '%g'
    # Less than two decades of wall time: 1-2-5 tics, else one per decade.
    if (w_hi / w_lo < 100) { set xtics (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 1e4, 2e4, 5e4) }
    unset key
    set bmargin at screen 0.13
    set tmargin at screen 0.80
    set lmargin at screen 0.13
    set rmargin at screen 0.49
    set title '|ε_p| at the end' font ',11' offset 0, -0.5
    set ylabel '|ε_p| = |p - σ/R| / (σ/R) [-]'
    set yrange [e_lo:e_hi]
    set ytics (1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1)
    set format y '%g'
    plot f_cost using 1:2 with linespoints lt 1 pt 7 ps psz(1.5), \
         f_cost using 1:2:(sprintf('%d', int($4))) with labels left offset char 0.8, 0.6 font ',10'
    set lmargin at screen 0.63
    set rmargin at screen 0.98
    set title 'KE^* at the end' font ',11' offset 0, -0.5
    set ylabel 'KE^* = KE / (4 L σ) [-]'
    set yrange [k_lo:k_hi]
    set ytics auto
    set format y '10^{%L}'
    plot f_cost using 1:3 with linespoints lt 2 pt 5 ps psz(1.5), \
         f_cost using 1:3:(sprintf('%d', int($4))) with labels left offset char 0.8, 0.6 font ',10'
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 8. irregular starts: angular momentum and KE
# irregular_history.dat: the lattice start and the irregular starts (jittered lattice, seeds; the
# two-size cloud in the full tier) at the main resolution, Oh = 0.0166. Left: |L_z| / (M U L) with
# the irregular_angular_momentum gate; right: KE* with the lattice's KE_star_Oh0_0166 level, which
# the irregular starts are not gated on (README.md, "Irregular starts").
reset
f_irr = dat('irregular_history.dat')
if (file_ok(f_irr)) {
  irr_names = block_names(f_irr)
  stats f_irr using 1 nooutput
  n_irr = STATS_blocks
  t_irr = STATS_max
  GATE_L = quick ? gate_quick_irregular_angular_momentum : gate_irregular_angular_momentum
  GATE_KE_LAT = quick ? gate_quick_KE_star_Oh0_0166 : gate_KE_star_Oh0_0166
  irr_title(s) = name_value(s) eq 'lattice' ? 'lattice' : \
      strstrt(s, 'two-size') > 0 ? 'two-size, jitter 0.2 Δx' : sprintf('jitter 0.2 Δx, seed %s', s[strstrt(s, 'seed') + 4:])
  irr_lt(k) = k == 0 ? 8 : k
  fig = 'irregular'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot title sprintf("Lattice and irregular starts, L/Δx = %d, Oh = 0.0166\n{/=10 the irregular starts' residual KE^* is not a rotation (README.md, Irregular starts); U = √(σ/ρL)}", ldx_main) font ',13'
    set xlabel 't^* = t/τ [-]' offset 0, 0.4
    set xrange [0:t_irr]
    set logscale y
    set format y '10^{%L}'
    set bmargin at screen 0.13
    set tmargin at screen 0.83
    set lmargin at screen 0.10
    set rmargin at screen 0.46
    unset key
    set title 'angular momentum' font ',11' offset 0, -0.5
    set ylabel '|L_z| / (M U L) [-]'
    set yrange [1e-20:1e-10]
    set ytics 100
    set mytics 10
    set label 1 'gate '.pow10_txt(GATE_L) at graph 0.97, first GATE_L * 3 right font ',10'
    # The scheme without the correction of docs/method.md 2.6, measured (README.md, Irregular starts).
    set label 3 'irregular starts without it: 4·10^{-5} … 9·10^{-5} (off scale)' at graph 0.03, graph 0.94 left font ',9'
    set label 4 '(the scheme before docs/method.md 2.6)' at graph 0.03, graph 0.88 left font ',9'
    plot for [k = 0:n_irr - 1] f_irr index k using 1:($3 > 0 ? $3 : NaN) with lines lt irr_lt(k) lw 1.5, \
         GATE_L with lines ls GATE lw 2.5
    unset label 1
    unset label 3
    unset label 4
    set lmargin at screen 0.60
    set rmargin at screen 0.96
    set title 'kinetic energy' font ',11' offset 0, -0.5
    set ylabel 'KE^* = KE / (4 L σ) [-]'
    set yrange [1e-22:1]
    set ytics 1e-20, 1e4
    set label 2 'lattice gate '.pow10_txt(GATE_KE_LAT).' (not applied to irregular starts)' at graph 0.97, first GATE_KE_LAT * 8 right font ',9'
    set key at graph 0.98, graph 0.98 right top vertical Left reverse font ',9' samplen 2 spacing 1.1 opaque box lc rgb '#ffffff'
    plot for [k = 0:n_irr - 1] f_irr index k using 1:($2 > 0 ? $2 : NaN) with lines lt irr_lt(k) lw 1.5 \
             title irr_title(word(irr_names, k + 1)), \
         GATE_KE_LAT with lines ls GUIDE lw 2.5 dt 4 notitle
    unset multiplot
    load 'end_fig.gp'
  }
}
