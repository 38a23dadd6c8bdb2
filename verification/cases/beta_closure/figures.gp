# verification/cases/beta_closure/figures.gp - figures of the beta_closure case (conventions: reports/common.gp).
# Gates drawn (thresholds: the gate_<name> variables from verification/cases/beta_closure/gates.toml):
# closure_residual (per particle) and gamma_err_smallest_eps (at the smallest kernel width).

# --- 1. the plotted cloud: supports, free-surface particles, exposed arcs, solids ---
stats dat('cloud_particles.dat') using ($1 - $3):($2 - $3) nooutput
x_lo = STATS_min_x; y_lo = STATS_min_y
stats dat('cloud_particles.dat') using ($1 + $3):($2 + $3) nooutput
x_hi = STATS_max_x; y_hi = STATS_max_y
stats dat('cloud_solids.dat') index 'wall' using 2 nooutput
y_wall = STATS_min
pad = 0.05 * (x_hi - x_lo)
fig = 'cloud'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title 'Jittered square-lattice disc, R = Δx = 0.01 m, with a wall and a solid disc'
  set xlabel 'x [m]'
  set ylabel 'y [m]'
  set size ratio -1
  set xrange [x_lo - pad : x_hi + 8 * pad]
  set yrange [y_wall - 2 * pad : y_hi + pad]
  set key inside right top vertical samplen 1.5 spacing 1.0 font ',10'
  set object 1 rect from graph 0, graph 0 to graph 1, first y_wall fc rgb '#bbbbbb' fs solid 0.5 noborder behind
  set arrow 1 from graph 0, first y_wall to graph 1, first y_wall nohead lc rgb '#000000' lw 2 front
  set style fill solid 0.5 noborder
  plot dat('cloud_solids.dat') index 'disc' using 1:2 with filledcurves lc rgb '#999999' title 'solids', \
       dat('cloud_particles.dat') using 1:2:3 with circles lc rgb '#6baed6' lw 0.5 fs empty title 'supports', \
       NaN with lines lc rgb '#000000' lw 2 title 'wall', \
       dat('cloud_arcs.dat') using 1:2 with lines lc rgb '#d00000' lw 3 title 'exposed arcs', \
       dat('cloud_particles.dat') using 1:($4 == 0 ? $2 : NaN) with points lt 1 pt 7 ps 0.6 title 'interior', \
       dat('cloud_particles.dat') using 1:($4 == 1 ? $2 : NaN) with points lc rgb '#d00000' pt 7 title 'free surface'
  load 'end_fig.gp'
}

# --- 2. closure residual per particle, every cloud ---
fig = 'closure'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title 'Closure residual |Σ_j β_{ij} + Σ_b β_{ib} + E_i| / R_i, every particle of every cloud'
  set xlabel 'particle (all clouds, concatenated) [-]'
  set ylabel 'residual / R_i [-]'
  set logscale y
  set format y '10^{%L}'
  set yrange [1e-19:(100 * gate_closure_residual > 1e-10 ? 100 * gate_closure_residual : 1e-10)]  # the gate inside
  set autoscale xfix
  set key top right
  plot dat('closure.dat') using 1:4 with points lt 1 pt 7 ps 0.35 title 'residual (exact zeros drawn at 10^{-18})', \
       gate_closure_residual with lines ls GATE title 'gate: '.pow10_txt(gate_closure_residual)
  load 'end_fig.gp'
}

# --- 3. gamma_ij: smoothed-kernel quadrature vs the exact arc formula ---
reset
stats dat('gamma_convergence.dat') using (log($1)):(log($5)) nooutput
order = STATS_slope
stats dat('gamma_convergence.dat') using 1:2 nooutput
eps_min = STATS_min_x
err_at_min = STATS_min_y
fig = 'gamma_convergence'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title 'γ_{ij}: GSL quadrature with a smoothed kernel of width ε vs exact arcs (7 discs)'
  set xlabel 'kernel smoothing width ε [m]'
  set ylabel 'max_{pairs} |γ_{ij}^{quad} - γ_{ij}^{arc}| [m]'
  set logscale xy
  set format x '10^{%L}'
  set format y '10^{%L}'
  set key top left
  set datafile missing 'nan'
  plot dat('gamma_convergence.dat') using 1:3 with linespoints lt 1 title 'free space', \
       dat('gamma_convergence.dat') using 1:4 with linespoints lt 2 title 'with a wall', \
       dat('gamma_convergence.dat') using 1:5 with lines lt 3 dt 4 title sprintf('least-squares fit, order %.3f', order), \
       dat('gamma_convergence.dat') using 1:(0.4 * err_at_min * $1 / eps_min) with lines ls REF title 'slope 1 (reference, offset)', \
       '+' using (eps_min):(gate_gamma_err_smallest_eps) every ::0::0 with points ls GATE pt 6 ps 2.5 \
           title 'gate: '.pow10_txt(gate_gamma_err_smallest_eps).' m at ε_{min}'
  load 'end_fig.gp'
}
