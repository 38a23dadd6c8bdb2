# verification/cases/stability/figures.gp - figures of the stability case: the hard cases of the method
# (a long inviscid run, non-uniform particles, the time-step limit, a cylinder impact, L/dx = 100;
# conventions: reports/common.gp). Data: verification/cases/stability/stability.cpp. Gates drawn
# (thresholds: the gate_<name> variables from verification/cases/stability/gates.toml, quick_* in the
# quick tier): energy_rise, KE_star_late from t* = t_floor_star, jitter_/two_size_eps_p_ratio,
# cfl_margin_*, impact_min_solid_distance, impact_mass, hires_eps_p.
# Figures whose data are absent (impact: full tier; hires: regime tier) are skipped.
# Units: rho0 = sigma = L = 1 (laplace.toml), so energies per unit depth are in J/m = sigma L.

file_ok(f) = system("test -f '".f."' && echo 1 || echo 0") eq "1"
quick = gates_tier eq 'quick'   # the quick tier evaluates the quick_* gates
GATE_RISE = quick ? gate_quick_energy_rise : gate_energy_rise
GATE_KE = quick ? gate_quick_KE_star_late : gate_KE_star_late
T_FLOOR = ref_t_floor_star      # KE_star_late holds from this t* on
GATE_RATIO = quick ? gate_quick_jitter_eps_p_ratio : gate_jitter_eps_p_ratio
GATE_CFL = quick ? gate_quick_cfl_margin_free_drop : gate_cfl_margin_free_drop
GATE_HIRES = gate_hires_eps_p
# One line for several gates: the figures draw the ones above, so the others must be equal.
if ((quick ? gate_quick_two_size_eps_p_ratio : gate_two_size_eps_p_ratio) != GATE_RATIO) {
  print 'stability figures: the jitter and two-size eps_p ratio gates differ; the page draws the jitter one'
}
if ((quick ? gate_quick_cfl_margin_drop_on_wall : gate_cfl_margin_drop_on_wall) != GATE_CFL || (!quick && gate_cfl_margin_impact != GATE_CFL)) {
  print 'stability figures: the cfl_margin gates differ between scans; the page draws the free drop one'
}
NU_NAMES = "lattice jittered two-size"

# ---------------------------------------------------------------- energy of the long inviscid run
reset  # stats honours the ranges a previous figure left
stats dat('energy.dat') using 3 every ::0::0 nooutput
Es0 = STATS_max  # surface energy at t = 0
fig = 'energy'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set multiplot layout 1, 2 title "Inviscid square drop run long (Oh = 0)\n{/=11 E = KE + σ × (free-surface polygon length) + Tait elastic energy; E_s(0) = σ × polygon at t = 0}" font ',13'
  set title 'Energy change' font ',11'
  set xlabel 't^* = t/τ [-]'
  set ylabel 'change / E_s(0) [-]'
  set logscale x
  set xrange [0.1:*]
  set yrange [-0.14:0.07]
  set key below maxrows 3 font ',10' samplen 2
  plot dat('energy.dat') using 1:6 with lines lt 1 lw 3 title 'total E(t) − E(0)', \
       '' using 1:(($3 - Es0) / Es0) with lines lt 2 title 'surface', \
       '' using 1:($2 / Es0) with lines lt 3 title 'kinetic', \
       '' using 1:($4 / Es0) with lines lt 4 title 'elastic', \
       GATE_RISE with lines ls GATE lw 2.5 title 'gate: total ≤ +'.pow10_txt(GATE_RISE)
  set title 'Kinetic energy' font ',11'
  set ylabel 'KE^* = KE / (4 L σ) [-]'
  set yrange [1e-32:1]
  set logscale y
  set format y '10^{%L}'
  set key below maxrows 3 font ',10' samplen 2
  set arrow 1 from T_FLOOR, graph 0 to T_FLOOR, graph 1 nohead ls GUIDE
  plot dat('energy_ke.dat') using 1:2 with lines lt 1 title 'KE^*', \
       (x >= T_FLOOR ? GATE_KE : NaN) with lines ls GATE lw 2.5 title sprintf('gate: ≤ %s, t^* ≥ %g', pow10_txt(GATE_KE), T_FLOOR)
  unset arrow 1
  unset multiplot
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- non-uniform particles
reset
stats dat('nonuniform.dat') using 2 every ::0::0 nooutput
eps_lattice = abs(STATS_max)
fig = 'nonuniform'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set multiplot layout 1, 2 title "Square drop from non-uniform particles, Oh = 0.0166, R/Δx = 1.2\n{/=11 jittered: ±0.3 Δx per coordinate (seed 1); two-size: R/Δx = 1.0 and 1.4 in a checkerboard}" font ',13'
  set title 'Laplace pressure error' font ',11'
  set xlabel 't^* = t/τ [-]'
  set ylabel 'ε_p = (p_{mean} − σ/R) / (σ/R) [-]'
  set xrange [0:*]
  set yrange [-0.01:3 * eps_lattice]
  set key below maxrows 3 font ',10' samplen 2
  plot for [k = 0:2] dat('nonuniform_history.dat') index k using 1:3 with lines lt k + 1 title word(NU_NAMES, k + 1), \
       GATE_RATIO * eps_lattice with lines ls GATE lw 2.5 title sprintf('gate: %g |ε_p(lattice)|', GATE_RATIO), \
       0 with lines ls REF title 'analytic: p = σ/R'
  set title 'Kinetic energy' font ',11'
  set ylabel 'KE^* = KE / (4 L σ) [-]'
  set yrange [*:*]
  set logscale y
  set format y '10^{%L}'
  set key below maxrows 3 font ',10' samplen 2
  plot for [k = 0:2] dat('nonuniform_history.dat') index k using 1:2 with lines lt k + 1 title word(NU_NAMES, k + 1)
  unset multiplot
  load 'end_fig.gp'
}

fig = 'nonuniform_particles'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set multiplot layout 1, 3 title "Final particles (t^* = 5)\n{/=11 red: free-surface particles; blue: R = R_{min}, green: R = R_{max} of the drop}" font ',13'
  set size ratio -1
  set xlabel 'x/L [-]'
  set ylabel 'y/L [-]'
  set xrange [-0.7:0.7]
  set yrange [-0.7:0.7]
  set xtics 0.5
  set ytics 0.5
  unset key
  do for [k = 0:2] {
    stats dat('nonuniform_final.dat') index k using 3 nooutput
    R_mid = 0.5 * (STATS_min + STATS_max) * (1 + 1e-9)
    set title sprintf("%s\n{/=10 R/L = %.3g to %.3g}", word(NU_NAMES, k + 1), STATS_min, STATS_max) font ',11'
    plot dat('nonuniform_final.dat') index k using 1:($4 == 0 && $3 <= R_mid ? $2 : NaN) with points pt 7 ps 0.6 lc rgb '#0072B2', \
         '' index k using 1:($4 == 0 && $3 > R_mid ? $2 : NaN) with points pt 7 ps 0.8 lc rgb '#009E73', \
         '' index k using 1:($4 == 1 ? $2 : NaN) with points pt 7 ps 0.7 lc rgb '#d00000'
  }
  unset multiplot
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- CFL limit
# One block of cfl_scan.dat per scan: free drop, drop on a wall and (full and regime tiers) the
# cylinder impact; cfl_margin.dat has one row per block (its column 4: L/dx or 2r/dx). An impact
# probe that stayed stable but ended with another float/sink outcome than the default CFL's
# (column 7 = 0) is drawn apart.
reset
stats dat('cfl_margin.dat') using 1 every ::0::0 nooutput
cfl_default = STATS_max
stats dat('cfl_margin.dat') using 4 nooutput
n_scans = int(STATS_records)
stats dat('cfl_margin.dat') using 4 every ::0::0 nooutput
cfl_ldx = int(STATS_max)
impact_note = ''
if (n_scans > 2) {
  stats dat('cfl_scan.dat') index 2 using 1 nooutput
  impact_note = STATS_records <= 2 ? sprintf("\n{/=11 (full tier: the impact at the default and %g × default only)}", ref_cfl_margin) : ''
}
# the impact's stable probes with another outcome than the default's (none without the impact);
# a macro, so defined before the loop (gnuplot expands macros of a block when it reads the block)
OTHER_OUTCOME = n_scans > 2 ? "dat('cfl_scan.dat') index 2 using 2:($3 == 1 && $7 == 0 ? 2 : NaN) with points pt 6 ps 2.0 lw 3 lc rgb '#0072B2' title 'stable, floats instead'," : ""
fig = 'cfl'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  if (n_scans > 2) {
    set title sprintf("Time-step limit (default CFL %.2g)\n{/=11 stable: reached t_{end}; unstable: stopped by the instability check}\n{/=11 drops (L/Δx = %d, to t^* = 2): free Oh = 0; on a wall θ_e = 80°, Oh = 0.05}\n{/=11 impact W = 0.36, F = 10 (bath 4 × 2.5 l_c, 2r/Δx = 8, run until decided)}%s", cfl_default, cfl_ldx, impact_note) font ',13'
    set ytics ('free drop' 0, 'drop on a wall' 1, 'cylinder impact' 2)
  } else {
    set title sprintf("Time-step limit (default CFL %.2g, L/Δx = %d, runs to t^* = 2)\n{/=11 stable: reached t_{end}; unstable: stopped by the instability check}\n{/=11 free drop: Oh = 0; drop on a wall: θ_e = 80°, Oh = 0.05}", cfl_default, cfl_ldx) font ',13'
    set ytics ('free drop' 0, 'drop on a wall' 1)
  }
  set xlabel 'CFL / default CFL [-]'
  set ylabel ''
  set xrange [0.8:2.7]
  # the key in a band of its own above the top scan, where it hides no probe (the impact's probes
  # lie on the top row) and clears the axis label
  set yrange [-0.5:n_scans + 0.2]
  unset mytics
  set key inside top center horizontal maxrows 1 font ',10' samplen 1 width 1 opaque box
  # the two reference lines are named where they are drawn, so the key holds the outcomes only
  set label 11 'default' at 1, graph 0 right offset -0.3,0.8 font ',10'
  set label 12 sprintf('gate: %.1f ×', GATE_CFL) at GATE_CFL, graph 0 left offset 0.3,0.8 font ',10' tc rgb '#555555'
  set arrow 1 from 1, graph 0 to 1, graph 1 nohead ls REF
  set arrow 2 from GATE_CFL, graph 0 to GATE_CFL, graph 1 nohead ls GATE lw 2.5
  plot for [k = 0:n_scans - 1] dat('cfl_scan.dat') index k using 2:($3 == 1 && $7 != 0 ? k : NaN) with points pt 7 ps 1.8 lc rgb '#009E73' title (k == 0 ? 'stable' : ''), \
       @OTHER_OUTCOME \
       for [k = 0:n_scans - 1] dat('cfl_scan.dat') index k using 2:($3 == 0 ? k : NaN) with points pt 2 ps 2.2 lw 3 lc rgb '#D55E00' title (k == 0 ? 'unstable' : '')
  unset arrow 1
  unset arrow 2
  unset label 11
  unset label 12
  load 'end_fig.gp'
}

# ---------------------------------------------------------------- impact (full tier)
if (file_ok(dat('impact_F10.dat'))) {
  fig = 'impact'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot layout 1, 2 title "Cylinder impact W = 0.36, F = 10: sinks cleanly\n{/=11 4 × 2.5 l_c bath (the half x > 0 on the symmetry line), 2r/Δx = 8}" font ',13'
    set title 'Body and nearest particle' font ',11'
    set xlabel 't / sqrt(l_c/g) [-]'
    set xtics 0.1
    set ylabel 'body centre height y_c / l_c [-]'
    set y2label 'smallest centre-to-solid distance / Δx [-]'
    set y2tics
    set y2range [0:0.6]
    set key below maxrows 3 font ',10' samplen 2
    plot dat('impact_F10.dat') using 1:(-$2) with lines lt 1 title 'y_c (left)', \
         '' using 1:4 axes x1y2 with lines lt 2 title 'distance (right)', \
         gate_impact_min_solid_distance axes x1y2 with lines ls GATE lw 2.5 \
           title sprintf('gate: distance > %g', gate_impact_min_solid_distance)
    unset y2tics
    unset y2label
    set title 'Mass conservation' font ',11'
    set ylabel '|M(t)/M(0) − 1| [-]'
    set yrange [1e-17:1e-12]
    set logscale y
    set format y '10^{%L}'
    set key below maxrows 3 font ',10' samplen 2
    plot dat('impact_F10.dat') using 1:($5 > 0 ? $5 : 1e-17) with lines lt 3 title 'mass drift', \
         gate_impact_mass with lines ls GATE lw 2.5 title 'gate: '.pow10_txt(gate_impact_mass)
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- L/dx = 100 (regime tier)
if (file_ok(dat('hires.dat'))) {
  fig = 'hires'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot layout 1, 2 title "Square drop at L/Δx = 100 (10,000 particles), Oh = 0.0166" font ',13'
    set title 'Laplace pressure error' font ',11'
    set xlabel 't^* = t/τ [-]'
    set ylabel 'ε_p [-]'
    set yrange [-0.02:0.02]
    set xtics 0.5
    set key below maxrows 3 font ',10' samplen 2
    plot dat('hires.dat') using 1:3 with lines lt 1 title 'ε_p', \
         GATE_HIRES with lines ls GATE lw 2.5 title sprintf('gate at the end: |ε_p| ≤ %g%%', 100 * GATE_HIRES), \
         -GATE_HIRES with lines ls GATE lw 2.5 notitle, \
         0 with lines ls REF title 'analytic: p = σ/R'
    set title 'Kinetic energy' font ',11'
    set ylabel 'KE^* [-]'
    set yrange [*:*]
    set logscale y
    set format y '10^{%L}'
    set key below font ',10' samplen 2
    plot dat('hires.dat') using 1:2 with lines lt 2 title 'KE^*'
    unset multiplot
    load 'end_fig.gp'
  }
}
