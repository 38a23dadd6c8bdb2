# verification/cases/rayleigh/figures.gp - figures of the rayleigh case: elliptical drop oscillation (Moghimi & Quinlan
# 2018, section IV.B, Figs. 10-13; conventions: reports/common.gp). Data: verification/cases/rayleigh/rayleigh.cpp.
# Gates drawn (thresholds: the gate_<name> variables from verification/cases/rayleigh/gates.toml):
# T_inviscid_Ldx25 (quick tier: quick_T_over_tau_max at L/dx = 12), damping_* of lambda(Oh) - lambda(0)
# against the linear theory (quick: quick_damping_OhB), eps_p_decayed and p_spread_decayed (full tier).
# t* = t/tau with tau = 2 pi sqrt(rho R^3 / (6 sigma)) of the relaxed drop (rho = M / (pi R^2)).

file_ok(f) = system("test -f '".f."' && echo 1 || echo 0") eq "1"
full = file_ok(dat('amplitude.dat'))
n_main = full ? 25 : 12
tag_inv = sprintf('inv_Ldx%d', n_main)
tag_A = 'viscA_Ldx25'
tag_B = sprintf('viscB_Ldx%d', n_main)
hist(t) = dat('hist_'.t.'.dat')
# A run's history file, or an empty one when this tier did not run it (gnuplot skips it; make-report
# counts the warning).
hist_or_none(t) = file_ok(hist(t)) ? hist(t) : '/dev/null'
GATE_T = gate_T_inviscid_Ldx25                # |T/tau - 1| at L/dx = 25
GATE_T_QUICK = gate_quick_T_over_tau_max - 1   # quick: T/tau - 1 at L/dx = 12 (upper bound)
GATE_DAMP_FULL = gate_damping_Oh0_0166         # both viscous runs of the full tier (checked)
if (gate_damping_Oh0_0664 != GATE_DAMP_FULL) { print 'rayleigh figures: the damping gates differ; the pages draw damping_Oh0_0166' }
GATE_DAMP = full ? GATE_DAMP_FULL : gate_quick_damping_OhB
GATE_EPS_DEC = gate_eps_p_decayed               # |eps_p| after the decay
FS_RED = '#d00000'

# Fitted period and damping of a run, from the "D fit" comment line of its history file.
fit_info(t) = system("awk '/^# D fit/ { for (i = 1; i <= NF; ++i) { if ($i == \"T/tau\") T = $(i + 2); if ($i == \"lambda\") l = $(i + 2) } } END { printf \"T/τ = %s, λ = %s s^{-1}\", T, l }' '".hist(t)."'")
fitK_info(t) = system("awk '/^# K\\* fit/ { for (i = 1; i <= NF; ++i) if ($i == \"2T/tau\") T = $(i + 2) } END { printf \"2T_{K}/τ = %s\", T }' '".hist(t)."'")
t_end(t) = real(system("awk '!/^#/ && NF { x = $1 } END { print x }' '".hist(t)."'"))

# ---------------------------------------------------------------- 1. D against t* (paper Fig. 10, first-order measure)
reset
fig = 'D_t'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set multiplot title sprintf("Released ellipse: D = (I_{xx} - I_{yy}) / (I_{xx} + I_{yy}), e = 0.55, L/Δx = %d\n{/=10 points: FVPM (every 4th sample); dashed: damped-sinusoid fit; grey: t^* = 1, 2, 3}", n_main) font ',12'
  set lmargin at screen 0.10
  set rmargin at screen 0.97
  set xrange [0:(full ? 3.25 : 2.5)]
  set yrange [-0.17:0.26]
  set ylabel 'D [-]'
  set xtics 0.5
  set key top right font ',10' spacing 1.0 samplen 2
  do for [k = 1:3] { set arrow k from first k, graph 0 to first k, graph 1 nohead ls GUIDE lw 1 back }
  # (a) viscous
  set tmargin at screen 0.86
  set bmargin at screen 0.52
  set format x ''
  unset xlabel
  set label 1 '(a) viscous' at graph 0.02, graph 0.92 font ',11'
  plot hist_or_none(tag_A) every 4 using 1:2 with points lt 2 pt 7 ps 0.5 title (full ? 'Oh = 0.0166: '.fit_info(tag_A) : ''), \
       hist(tag_B) every 4 using 1:2 with points lt 3 pt 5 ps 0.5 title 'Oh = 0.0664: '.fit_info(tag_B), \
       hist_or_none(tag_A) using 1:3 with lines ls REF lw 1.5 notitle, \
       hist(tag_B) using 1:3 with lines ls REF lw 1.5 title 'fits'
  # (b) inviscid
  set tmargin at screen 0.48
  set bmargin at screen 0.12
  set format x '%g'
  set xlabel 't^* = t / τ [-]' offset 0, 0.3
  set label 1 '(b) inviscid' at graph 0.02, graph 0.92 font ',11'
  plot hist(tag_inv) every 4 using 1:2 with points lt 1 pt 7 ps 0.5 title 'Oh = 0: '.fit_info(tag_inv), \
       hist(tag_inv) using 1:3 with lines ls REF lw 1.5 title 'fit'
  unset multiplot
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 2. K* against t* (paper Fig. 10)
reset
fig = 'Kstar_t'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set multiplot title sprintf("Released ellipse: K^* = mean |x_{FS} - x̄| / R (period τ/2), e = 0.55, L/Δx = %d\n{/=10 dashed: fit c + e^{-λt}(A cos(ωt + φ) + B) on t^* ≥ 0.25 (K^* is second order: it decays at 2λ)}", n_main) font ',12'
  set lmargin at screen 0.15
  set rmargin at screen 0.97
  set xrange [0:(full ? 3.25 : 2.5)]
  set ylabel 'K^* [-]'
  set xtics 0.5
  set format y '%.4f'
  set key top right font ',10' spacing 1.0 samplen 2
  do for [k = 1:6] { set arrow k from first 0.5 * k, graph 0 to first 0.5 * k, graph 1 nohead ls GUIDE lw 1 back }
  set tmargin at screen 0.86
  set bmargin at screen 0.52
  set format x ''
  unset xlabel
  set label 1 '(a) viscous' at graph 0.6, graph 0.5 font ',11'
  plot hist_or_none(tag_A) using 1:4 with lines lt 2 title (full ? 'Oh = 0.0166: '.fitK_info(tag_A) : ''), \
       hist_or_none(tag_A) using 1:5 with lines ls REF lw 1.5 title (full ? 'fit' : ''), \
       hist(tag_B) using 1:4 with lines lt 3 title 'Oh = 0.0664 (τ/2 part gone within a cycle: not fitted)'
  set tmargin at screen 0.48
  set bmargin at screen 0.12
  set format x '%g'
  set xlabel 't^* = t / τ [-]' offset 0, 0.3
  set label 1 '(b) inviscid' at graph 0.6, graph 0.5 font ',11'
  plot hist(tag_inv) using 1:4 with lines lt 1 title 'Oh = 0: '.fitK_info(tag_inv), \
       hist(tag_inv) using 1:5 with lines ls REF lw 1.5 title 'fit'
  unset multiplot
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 3. three inviscid cycles (paper Fig. 11)
reset
stats hist(tag_inv) every ::0::0 using 2 nooutput
D0 = STATS_max
fig = 'three_cycles'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set multiplot title sprintf("Inviscid drop, L/Δx = %d: %s of D and K^* against t^* (grey: t^* = k/2)", n_main, full ? 'three cycles' : '2.5 cycles (quick tier)') font ',12'
  set lmargin at screen 0.15
  set rmargin at screen 0.97
  set xrange [0:(full ? 3.25 : 2.5)]
  set xtics 0.5
  set key top right font ',10' samplen 2
  do for [k = 1:6] { set arrow k from first 0.5 * k, graph 0 to first 0.5 * k, graph 1 nohead ls GUIDE lw 1 back }
  set tmargin at screen 0.90
  set bmargin at screen 0.53
  set format x ''
  set ylabel 'D [-]'
  set yrange [-0.17:0.42]  # room for the key above the largest D (0.155), clear of the undamped curve's peaks
  set ytics 0.1
  plot hist(tag_inv) using 1:2 with lines lt 1 lw 3 title 'D (period τ)', \
       hist(tag_inv) using 1:3 with lines ls REF lw 1.5 title fit_info(tag_inv), \
       D0 * cos(2 * pi * x) with lines lt 8 lw 1 title 'Rayleigh: D(0) cos(2π t^*), undamped'
  set tmargin at screen 0.49
  set bmargin at screen 0.12
  set format x '%g'
  set format y '%.4f'
  set xlabel 't^* = t / τ [-]' offset 0, 0.3
  set ylabel 'K^* [-]'
  set autoscale y
  set ytics autofreq
  plot hist(tag_inv) using 1:4 with lines lt 2 lw 3 title 'K^* (period τ/2)', \
       hist(tag_inv) using 1:5 with lines ls REF lw 1.5 title fitK_info(tag_inv)
  unset multiplot
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 4. kinetic energy (paper Fig. 12)
reset
fig = 'KE'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title sprintf('Kinetic energy of the released drops (paper Fig. 12), e = 0.55, L/Δx = %d', n_main)
  set xlabel 't^* = t / τ [-]'
  set ylabel 'KE^* = KE / (2π R σ) [-]'
  set logscale y
  set format y '10^{%L}'
  set yrange [*:0.1]
  set key bottom left font ',10'
  plot hist(tag_inv) using 1:($6 > 0 ? $6 : NaN) with lines lt 1 title 'inviscid', \
       hist_or_none(tag_A) using 1:($6 > 0 ? $6 : NaN) with lines lt 2 title (full ? 'Oh = 0.0166' : ''), \
       hist(tag_B) using 1:($6 > 0 ? $6 : NaN) with lines lt 3 title 'Oh = 0.0664'
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 5. eps_p against r* after the decay (paper Fig. 13)
reset
f_eps = dat('final_eps_r.dat')
stats f_eps using 2 nooutput
eps_mean = STATS_mean
stats f_eps using (abs($2 - eps_mean)) nooutput
eps_dev = STATS_max
t_dec = t_end(tag_B)
fig = 'eps_r'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title sprintf("Final pressure error per particle, t^* = %.1f, Oh = 0.0664, L/Δx = %d\n{/=10 %smean ε_p = %.4f, max |ε_{p,i} - mean| = %.2g}", \
                    t_dec, n_main, full ? 'decayed (p_spread gate '.pow10_txt(gate_p_spread_decayed).'); ' : 'quick tier, not decayed, not gated: ', \
                    eps_mean, eps_dev) font ',12'
  set xlabel 'r^* = |x_i - x̄| / R [-]'
  set ylabel 'ε_{p,i} = (p_i - σ/R) / (σ/R) [-]'
  set xrange [0:1.05]
  eps_lim = abs(eps_mean) + eps_dev
  eps_lim = 1.3 * (eps_lim > 1.15 * GATE_EPS_DEC ? eps_lim : 1.15 * GATE_EPS_DEC)
  set yrange [-eps_lim:eps_lim]
  set format y '%.3f'
  set key bottom left font ',10'
  plot 0 with lines ls REF title 'analytic: p = σ/R', \
       GATE_EPS_DEC with lines ls GATE lw 2.5 title sprintf('gate |ε_p| ≤ %g%%', 100 * GATE_EPS_DEC), \
       -GATE_EPS_DEC with lines ls GATE lw 2.5 notitle, \
       f_eps using 1:($3 == 0 ? $2 : NaN) with points lt 1 pt 7 title 'interior particles', \
       f_eps using 1:($3 == 1 ? $2 : NaN) with points lc rgb FS_RED pt 6 lw 1.5 title 'free-surface particles'
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 6. period error against resolution
reset
f_conv = dat('period_convergence.dat')
stats f_conv using 5 nooutput
offset_c = STATS_mean
amp_shift = 0
guide_25 = 0
if (full) {
  stats dat('amplitude_fit.dat') using 2 nooutput
  amp_slope = STATS_max
  stats dat('amplitude.dat') using ($1 == 25 && $2 == 0.55 ? $4 : NaN) nooutput
  amp_shift = amp_slope * STATS_max
  stats f_conv using ($1 == 25 ? $3 : NaN) nooutput
  guide_25 = STATS_max - offset_c - amp_shift
}
fig = 'period_convergence'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title "Inviscid period error, e = 0.55 (D fits; error bars < symbols)\n{/=10 continuum offset: compressibility (c_0 = 10) + amplitude}"
  set xlabel 'L/Δx [-]'
  set ylabel 'T/τ - 1 [-]'
  set logscale xy
  set xrange [10:45]
  set yrange [1e-3:0.08]
  set xtics (10, 12, 16, 20, 25, 35, 45)
  set ytics (0.001, 0.002, 0.005, 0.01, 0.02, 0.05)
  set format y '%g'
  set rmargin at screen 0.64
  set key at screen 0.65, graph 1 left top Left reverse font ',9' spacing 1.1 samplen 2.5 nobox
  plot f_conv using 1:3:4 with yerrorlines lt 1 pt 7 ps 1.5 title 'FVPM: T/τ - 1', \
       f_conv using 1:(full ? $3 - offset_c - amp_shift : NaN) with linespoints lt 2 pt 5 ps 1.3 \
           title (full ? 'FVPM minus the continuum offset' : ''), \
       offset_c with lines ls REF title sprintf('continuum, A → 0: %.2f%%', 100 * offset_c), \
       (full ? offset_c + amp_shift : NaN) with lines ls REF dt 4 \
           title (full ? sprintf('continuum, A_D = 0.156: %.2f%%', 100 * (offset_c + amp_shift)) : ''), \
       '+' using (25):(GATE_T) every ::0::0 with points ls GATE pt 8 ps 3 lw 2 title sprintf('gate: %g%% at L/Δx = 25', 100 * GATE_T), \
       '+' using (12):(full ? NaN : GATE_T_QUICK) every ::0::0 with points ls GATE pt 10 ps 3 lw 2 \
           title (full ? '' : sprintf('quick gate: %.2f%% at L/Δx = 12', 100 * GATE_T_QUICK)), \
       (full ? guide_25 * (25.0 / x)**1.5 : NaN) with lines lt 8 dt 3 title (full ? 'slope -1.5 (guide)' : '')
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- 7. amplitude effect (full tier)
reset
if (full) {
  stats dat('amplitude_fit.dat') using 1 nooutput
  a_icpt = STATS_max
  stats dat('amplitude_fit.dat') using 2 nooutput
  a_slope = STATS_max
  stats dat('amplitude.dat') using ($1 == 16 ? $4 : NaN):($1 == 16 ? $5 : NaN) nooutput
  a16_slope = STATS_slope
  a16_icpt = STATS_intercept
  fig = 'amplitude'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title "Amplitude effect on the inviscid period (A_D: fitted amplitude of D)"
    set xlabel 'A_D^2 [-]'
    set ylabel 'T/τ [-]'
    set xrange [0:0.11]
    set yrange [1.0:1.03]
    set format y '%.3f'
    set key bottom right font ',10'
    set label 1 'e = 0.525' at first 0.0061, first 1.0105 center font ',9'
    set label 2 'e = 0.55' at first 0.0245, first 1.0105 center font ',9'
    set label 3 'e = 0.6' at first 0.0967, first 1.0185 center font ',9'
    plot dat('amplitude.dat') using ($1 == 25 ? $4 : NaN):5:6 with yerrorbars lt 1 pt 7 ps 1.5 title 'L/Δx = 25', \
         dat('amplitude.dat') using ($1 == 16 ? $4 : NaN):5:6 with yerrorbars lt 2 pt 5 ps 1.5 title 'L/Δx = 16', \
         a_icpt + a_slope * x with lines lt 1 dt 2 title sprintf('fit (L/Δx = 25): T/τ = %.4f + %.4f A_D^2', a_icpt, a_slope), \
         a16_icpt + a16_slope * x with lines lt 2 dt 2 title sprintf('line through L/Δx = 16: slope %.4f', a16_slope), \
         1 + offset_c with lines ls REF title 'continuum compressible limit (A → 0, Δx → 0)'
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 8. damping against theory
reset
f_d = dat('damping.dat')
fig = 'damping'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set multiplot title "Viscous damping of the n = 2 mode (D fits)\n{/=10 λ(Oh) - λ(0): the inviscid drop's (numerical) rate at the same L/Δx subtracted}" font ',12'
  set bmargin at screen 0.13
  set tmargin at screen 0.83
  set lmargin at screen 0.12
  set rmargin at screen 0.47
  set title 'rate against Oh_R = μ / (ρ σ R)^{1/2}' font ',11' offset 0, -0.5
  set xlabel 'Oh_R [-]' offset 0, 0.3
  set ylabel 'λ t_c [-],  t_c = (ρ R^3 / σ)^{1/2}'
  set xrange [0:0.11]
  set yrange [0:0.75]
  set key top left Left reverse font ',9' spacing 1.0 samplen 2
  plot dat('damping_theory.dat') using 1:($2 * (1 + GATE_DAMP_FULL)):($2 * (1 - GATE_DAMP_FULL)) with filledcurves lc rgb '#e0e0e0' \
           title sprintf('linear theory ± %g%% (full-tier gate)', 100 * GATE_DAMP_FULL), \
       dat('damping_theory.dat') using 1:2 with lines ls REF title 'exact linear theory', \
       dat('damping_theory.dat') using 1:3 with lines lt 8 dt 2 title 'irrotational 4ν/R^2', \
       f_d using 3:($4 * $15):($5 * $15) with yerrorbars lt 2 pt 6 ps 1.2 title 'fitted λ (raw)', \
       f_d using 3:($7 * $15):($8 * $15) with yerrorbars lt 1 pt 7 ps 1.2 title 'λ(Oh) - λ(0)'
  set lmargin at screen 0.63
  set rmargin at screen 0.97
  set title 'ratio to the linear theory' font ',11' offset 0, -0.5
  set xlabel 'L/Δx [-]' offset 0, 0.3
  set ylabel '(λ(Oh) - λ(0)) / λ_{lin} [-]'
  set xrange [10:40]
  set yrange [0.6:1.3]
  set key bottom right font ',9'
  plot 1 with lines ls REF title 'linear theory', \
       1 - GATE_DAMP with lines ls GATE lw 2.5 title sprintf('gate ±%d%%', int(100 * GATE_DAMP + 0.5)), 1 + GATE_DAMP with lines ls GATE lw 2.5 notitle, \
       f_d using ($2 > 0.05 ? $1 : NaN):($7 / $9) with linespoints lt 3 pt 5 ps 1.3 title 'Oh = 0.0664', \
       f_d using ($2 < 0.05 ? $1 : NaN):($7 / $9) with linespoints lt 2 pt 7 ps 1.3 title 'Oh = 0.0166'
  unset multiplot
  load 'end_fig.gp'
}
