# verification/cases/contact_angle/figures.gp - figures of the contact_angle case: square drop on a wall relaxing to
# its equilibrium contact angle (Moghimi & Quinlan 2018, section IV.C, Figs. 14-15; conventions:
# reports/common.gp). Data: verification/cases/contact_angle/contact_angle.cpp. Gates drawn (thresholds:
# the gate_<name> variables from verification/cases/contact_angle/gates.toml): disc_theta_err_* on the
# disc pages (quick tier: quick_disc_theta_err_L12_*), rest_KE_star_L25_* and rest_theta_err_L25_* on
# the rest pages, sweep_theta_err_* and extreme_theta_err_* on the sweep page.
# Blocks are named Ldx<N>_theta<deg> (shapes.dat, circles.dat, history.dat); the figure set adapts
# to the tier (quick: Ldx12_theta60 and Ldx12_theta120; full: L/dx = 50 and 25, plus the sweep).

file_ok(f) = system("test -f '".f."' && echo 1 || echo 0") eq "1"
block_names(f) = system("awk '/^# Ldx[0-9]+_theta/ { sub(/^# /, \"\"); printf \"%s \", $0 }' '".f."'")
# "Ldx50_theta80" -> 50 and 80
ldx_of(s) = int(s[4:strstrt(s, '_') - 1])
theta_of(s) = real(s[strstrt(s, 'theta') + 5:])
FS_RED = '#d00000'
INNER_C = '#6a9fcf'
WALL_C = '#b0b0b0'
psz(x) = x * (ext eq 'pdf' ? FIG_PDF_POINTSIZE : FIG_PNG_POINTSIZE) / FIG_PNG_POINTSIZE

names = block_names(dat('history.dat'))
n_runs = words(names)
# The finest resolution present: its runs are the Fig. 14 panels.
ldx_max = 0
do for [k = 1:n_runs] { if (ldx_of(word(names, k)) > ldx_max) { ldx_max = ldx_of(word(names, k)) } }
fine = ''
do for [k = 1:n_runs] { if (ldx_of(word(names, k)) == ldx_max) { fine = fine.word(names, k).' ' } }
# The gate of a drop on the disc at L/dx = n, theta_e = th (full tier: L/dx = 50 and 25; quick: 12).
GATE_DISC(n, th) = n == 50 ? (th == 80 ? gate_disc_theta_err_L50_80 : th == 110 ? gate_disc_theta_err_L50_110 : NaN) : \
                   n == 25 ? (th == 80 ? gate_disc_theta_err_L25_80 : th == 110 ? gate_disc_theta_err_L25_110 : NaN) : \
                   n == 12 ? (th == 60 ? gate_quick_disc_theta_err_L12_60 : th == 120 ? gate_quick_disc_theta_err_L12_120 : NaN) : NaN
# One line for several gates (checked): the KE* at rest of both angles, the sweep's bound at every
# angle, the extreme angles' bound.
GATE_SWEEP = gate_sweep_theta_err_90
GATE_EXTREME = gate_extreme_theta_err_15
if (gate_sweep_theta_err_30 != GATE_SWEEP || gate_sweep_theta_err_45 != GATE_SWEEP || gate_sweep_theta_err_60 != GATE_SWEEP || \
    gate_sweep_theta_err_120 != GATE_SWEEP || gate_sweep_theta_err_135 != GATE_SWEEP || gate_sweep_theta_err_150 != GATE_SWEEP) {
  print 'contact_angle figures: the sweep_theta_err gates differ between angles; the page draws the 90 deg one'
}
if (gate_extreme_theta_err_165 != GATE_EXTREME) { print 'contact_angle figures: the extreme_theta_err gates differ; the page draws the 15 deg one' }

# Measured angles per run, from summary.dat (columns: L_over_dx theta_e theta error ...).
meas(n, th) = real(system(sprintf("awk '!/^#/ && $1 == %d && $2 == %g { print $3 }' '%s'", n, th, dat('summary.dat'))))
hbm(n, th) = real(system(sprintf("awk '!/^#/ && $1 == %d && $2 == %g { print $5 }' '%s'", n, th, dat('summary.dat'))))
aream(n, th) = real(system(sprintf("awk '!/^#/ && $1 == %d && $2 == %g { print $6 }' '%s'", n, th, dat('summary.dat'))))

# ---------------------------------------------------------------- 1. equilibrium shapes (Fig. 14)
# Common ranges for both panels (equal scaling, same axes): the supports' extent plus a margin.
nf = words(fine)
x_lo = 0; x_hi = 0; y_hi = 0
do for [k = 1:nf] {
  stats dat('shapes.dat') index word(fine, k) using ($1 - $4):($2 + $4) nooutput
  x_lo = (STATS_min_x < x_lo ? STATS_min_x : x_lo); y_hi = (STATS_max_y > y_hi ? STATS_max_y : y_hi)
  stats dat('shapes.dat') index word(fine, k) using ($1 + $4) nooutput
  x_hi = (STATS_max > x_hi ? STATS_max : x_hi)
}
x_pad = 0.05 * (x_hi - x_lo)
x_lo = x_lo - x_pad; x_hi = x_hi + x_pad
y_lo = -0.08 * (x_hi - x_lo); y_hi = y_hi + x_pad
ASPECT = 7.0 / 4.5
p_w = 0.41
p_h = p_w * (y_hi - y_lo) / (x_hi - x_lo) * ASPECT
if (p_h > 0.56) { p_w = p_w * 0.56 / p_h; p_h = 0.56 }
p_b = 0.19 + 0.5 * (0.56 - p_h)
fig = 'shapes'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set multiplot title sprintf("Drops on a wall at the end of the run, L/Δx = %d, Oh = 0.1\n(thin red: supports of the free-surface particles; the circle is fitted to their outer boundary)", ldx_max) font ',11'
  do for [k = 1:nf] {
    b = word(fine, k)
    th = theta_of(b)
    x0 = 0.1 + (k - 1) * 0.46
    set lmargin at screen x0
    set rmargin at screen x0 + p_w
    set bmargin at screen p_b
    set tmargin at screen p_b + p_h
    set title sprintf("θ_e = %g°: circle fit θ = %.2f°\n(height/base %.2f°, area %.2f°)", th, meas(ldx_max, th), hbm(ldx_max, th), aream(ldx_max, th)) font ',11'
    set xlabel 'x/L [-]'
    if (k == 1) { set ylabel 'y/L [-]' offset 1.5, 0 } else { unset ylabel }
    set xrange [x_lo:x_hi]
    set yrange [y_lo:y_hi]
    set xtics 0.4
    set ytics 0.2
    if (k == 1) { set key at screen 0.5, 0.01 center bottom horizontal maxcols 4 font ',10' samplen 1.5 noopaque nobox } else { unset key }
    set object 1 rect from graph 0, graph 0 to graph 1, first 0 fc rgb WALL_C fs solid 0.6 noborder behind
    set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#000000' lw 2 front
    plot dat('shapes.dat') index b using 1:($3 == 1 ? $2 : NaN):4 with circles lc rgb FS_RED lw 0.5 fs empty notitle, \
         '' index b using 1:($3 == 0 ? $2 : NaN) with points pt 7 ps psz(0.3) lc rgb INNER_C title 'interior particles', \
         '' index b using 1:($3 == 1 ? $2 : NaN) with points pt 7 ps psz(0.45) lc rgb FS_RED title 'free-surface particles', \
         dat('circles.dat') index b using 1:2 with lines lc rgb '#000000' lw 1.5 dt 2 title 'fitted circle', \
         NaN with lines lc rgb '#000000' lw 2 title 'wall y = 0 (solid below)'
    unset object 1
    unset arrow 1
  }
  unset multiplot
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 1b. drops on a disc (the curved wall)
# Blocks disc_Ldx<N>_theta<deg> of disc_shapes.dat / disc_circles.dat; measured angles from disc.dat.
if (file_ok(dat('disc_shapes.dat'))) {
  disc_names = system("awk '/^# disc_Ldx[0-9]+_theta/ { sub(/^# /, \"\"); printf \"%s \", $0 }' '".dat('disc_shapes.dat')."'")
  disc_ldx(s) = int(s[9:strstrt(s, '_theta') - 1])
  dmax = 0
  do for [k = 1:words(disc_names)] { if (disc_ldx(word(disc_names, k)) > dmax) { dmax = disc_ldx(word(disc_names, k)) } }
  disc_fine = ''
  do for [k = 1:words(disc_names)] { if (disc_ldx(word(disc_names, k)) == dmax) { disc_fine = disc_fine.word(disc_names, k).' ' } }
  disc_meas(n, th) = real(system(sprintf("awk '!/^#/ && $1 == %d && $2 == %g { print $3 }' '%s'", n, th, dat('disc.dat'))))
  fig = 'disc'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot title sprintf("Drops on a fixed disc of radius L at the end of the run, L/Δx = %d, Oh = 0.1, no gravity\n(thin red: supports of the free-surface particles; circle fitted to their outer boundary)", dmax) font ',11'
    do for [k = 1:words(disc_fine)] {
      b = word(disc_fine, k)
      th = real(b[strstrt(b, 'theta') + 5:])
      x0 = 0.1 + (k - 1) * 0.46
      set lmargin at screen x0
      set rmargin at screen x0 + 0.39
      set bmargin at screen 0.24
      set tmargin at screen 0.82
      set title sprintf("θ_e = %g°: θ = %.2f°\n(from the two circles; gate: within %g°)", th, disc_meas(dmax, th), GATE_DISC(dmax, th)) font ',11'
      set xlabel 'x/L [-]'
      if (k == 1) { set ylabel 'y/L [-]' offset 1.5, 0 } else { unset ylabel }
      set size ratio -1
      set xrange [-1.0:1.0]
      set yrange [-0.6:1.1]
      set xtics 0.5
      set ytics 0.5
      if (k == 1) { set key at screen 0.5, 0.0 center bottom horizontal maxrows 2 width 2 font ',10' samplen 1.5 noopaque nobox } else { unset key }
      set object 1 circle at first 0, first -1 size first 1 fc rgb WALL_C fs solid 0.6 noborder behind
      plot dat('disc_shapes.dat') index b using 1:($3 == 1 ? $2 : NaN):4 with circles lc rgb FS_RED lw 0.5 fs empty notitle, \
           '' index b using 1:($3 == 0 ? $2 : NaN) with points pt 7 ps psz(0.3) lc rgb INNER_C title 'interior particles', \
           '' index b using 1:($3 == 1 ? $2 : NaN) with points pt 7 ps psz(0.45) lc rgb FS_RED title 'free-surface particles', \
           dat('disc_circles.dat') index b using 1:2 with lines lc rgb '#000000' lw 1.5 dt 2 title 'fitted circle', \
           NaN with filledcurves lc rgb WALL_C title 'disc (solid)'
      unset object 1
    }
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 2. kinetic energy (Fig. 15)
fig = 'kinetic_energy'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title 'Kinetic energy KE* = KE / (3 L σ) of the drop on the wall (Oh = 0.1)'
  set xlabel 't* = t / τ, τ = 2π (ρ R^3/(6σ))^{1/2}, R = L/π^{1/2} (free drop of area L^2) [-]'
  set ylabel 'KE* [-]'
  set logscale y
  set format y '10^{%L}'
  set yrange [1e-20:1]
  set key top right font ',10'
  plot for [k = 1:n_runs] dat('history.dat') index word(names, k) using 1:2 with lines lt k \
         title sprintf('L/Δx = %d, θ_e = %g°', ldx_of(word(names, k)), theta_of(word(names, k)))
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 3. angle against time
fig = 'angle_history'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title 'Contact angle by circle fit, first 10 t* (dashed: prescribed θ_e)'
  set xlabel 't* [-]'
  set xrange [0:10]
  set ylabel 'θ [deg]'
  set yrange [40:160]
  set key bottom right font ',10'
  plot for [k = 1:n_runs] dat('history.dat') index word(names, k) using 1:3 with lines lt k \
         title sprintf('L/Δx = %d, θ_e = %g°', ldx_of(word(names, k)), theta_of(word(names, k))), \
       for [k = 1:n_runs] theta_of(word(names, k)) with lines ls REF notitle
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 3b. runs to rest (full tier)
if (file_ok(dat('rest_history.dat'))) {
  rest_names = system("awk '/^# rest_theta/ { sub(/^# /, \"\"); printf \"%s \", $0 }' '".dat('rest_history.dat')."'")
  n_rest = words(rest_names)
  rest_theta(s) = real(s[11:])
  GATE_REST_KE = gate_rest_KE_star_L25_80
  GATE_REST_TH = gate_rest_theta_err_L25_80
  if (gate_rest_KE_star_L25_110 != GATE_REST_KE) { print 'contact_angle figures: the rest_KE_star gates differ; the page draws the 80 deg one' }
  if (gate_rest_theta_err_L25_60 != GATE_REST_TH || gate_rest_theta_err_L25_110 != GATE_REST_TH || \
      gate_rest_theta_err_L25_135 != GATE_REST_TH) { print 'contact_angle figures: the rest_theta_err gates differ; the page draws the 80 deg one' }
  fig = 'rest_kinetic_energy'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title 'Runs to rest: KE* of the drop on the wall (L/Δx = 25, Oh = 0.1, Lagrangian)'
    set xlabel 't* [-]'
    set ylabel 'KE* [-]'
    set logscale y
    set format y '10^{%L}'
    set yrange [1e-16:1e-2]
    set key bottom left font ',10'
    plot for [k = 1:n_rest] dat('rest_history.dat') index word(rest_names, k) using 1:2 with lines lt k \
           title sprintf('θ_e = %g°', rest_theta(word(rest_names, k))), \
         GATE_REST_KE with lines ls GATE title sprintf('gate at 80° and 110°: %s, ends the run once held for one t*', pow10_txt(GATE_REST_KE))
    load 'end_fig.gp'
  }
  fig = 'rest_angle'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title 'Runs to rest: angle error θ - θ_e by circle fit (gated over the last 10 t*)'
    set xlabel 't* [-]'
    set ylabel 'θ - θ_e [deg]'
    set yrange [-4:4]
    set key top right font ',10'
    plot for [k = 1:n_rest] dat('rest_history.dat') index word(rest_names, k) using 1:3 with lines lt k \
           title sprintf('θ_e = %g°', rest_theta(word(rest_names, k))), \
         GATE_REST_TH with lines ls GATE title sprintf('gate: ±%g°', GATE_REST_TH), \
         -GATE_REST_TH with lines ls GATE notitle
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 4. sweep: measured vs prescribed
if (file_ok(dat('sweep.dat'))) {
  fig = 'sweep'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    # The plot sits left of the key, so the title goes on the page centre, not over the plot.
    set label 10 'Measured vs prescribed angle (L/Δx = 20, t* = 11.5, particle shifting)' \
        at screen 0.5, screen 0.95 center font ',11'
    set xlabel 'prescribed θ_e [deg]'
    set ylabel 'measured θ [deg]'
    set xrange [0:180]
    set yrange [0:180]
    set xtics 0, 30, 180
    set ytics 0, 30, 180
    set size ratio -1
    set lmargin at screen 0.15
    set rmargin at screen 0.52
    set bmargin at screen 0.17
    set tmargin at screen 0.88
    set key at screen 0.56, 0.6 left top Left reverse font ',10' spacing 1.2 noopaque nobox
    plot x with lines ls REF title 'θ = θ_e', \
         x - GATE_SWEEP with lines ls GATE title sprintf('gate ±%g°', GATE_SWEEP), x + GATE_SWEEP with lines ls GATE notitle, \
         dat('sweep.dat') using 1:2 with points lt 1 pt 7 ps psz(1.4) title 'circle fit (gated)', \
         '' using 1:4 with points lt 2 pt 4 ps psz(1.2) title 'height/base, 2 atan(2h/b)', \
         '' using 1:5 with points lt 3 pt 8 ps psz(1.2) title 'area, A = R_c^2(θ - sinθ cosθ)', \
         '' using 1:6 with points lt 8 pt 1 ps psz(1.2) title 'paper-like θ_d at the contact particles', \
         (file_ok(dat('extreme.dat')) ? dat('extreme.dat') : dat('sweep.dat')) \
             using 1:(file_ok(dat('extreme.dat')) ? $2 : NaN) with points lt 4 pt 15 ps psz(1.5) \
             title sprintf("15°, 165° (gate ±%g°; 165° at L/dx 40)", GATE_EXTREME)
    load 'end_fig.gp'
  }
}
