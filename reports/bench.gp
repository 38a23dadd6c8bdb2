# reports/bench.gp - benchmark figures from `make bench` (build/bench/bench.json, medians of
# repeated runs; make-report extracts geometry.dat and step.dat). Timings are machine-dependent.

# --- 1. geometry sweep: time per particle against N (O(N) means a flat line) ---
fig = 'geometry_scaling'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title 'Exact geometry: time per particle (medians)'
  set xlabel 'particles N [-]'
  set ylabel 'time per particle [ns]'
  set logscale xy
  set format x '10^{%L}'
  set key below horizontal maxcols 2 font ',9' height 1
  plot for [f in 'Only WithNeighbours'] for [t=1:2] for [r in '1.0 1.5'] \
       dat('geometry.dat') using ((strcol(1) eq f && $4 == t && abs($3 - real(r)) < 1e-9) ? $2 : NaN):5 \
       with linespoints lw 2 pt (t == 1 ? 7 : 5) dt 1 + (f eq 'Only' ? 0 : 1) \
       title sprintf('%s, R/Δx = %s, %d thread%s', f eq 'Only' ? 'geometry' : 'geometry + neighbours', r, t, t > 1 ? 's' : ''), \
       1000 with lines ls GATE title 'goal: 1 µs per particle (1 thread)'
  load 'end_fig.gp'
}

# --- 2. whole steps: particle-steps per second against N, threads, viscosity ---
fig = 'step_throughput'
do for [ext in FIG_FORMATS] {
  reset
  load 'begin_fig.gp'
  set title 'Whole SSP-RK2 steps of the square drop (medians)'
  set xlabel 'particles N [-]'
  set ylabel 'particle-steps per second [1/s]'
  set logscale xy
  set format x '10^{%L}'
  set format y '10^{%L}'
  set yrange [1e5:3e6]
  set key below horizontal maxcols 2 font ',9' height 1
  plot for [t=1:2] for [v=0:1] dat('step.dat') using (($2 == t && $3 == v) ? $1 : NaN):4 \
       with linespoints lw 2 pt (t == 1 ? 7 : 5) dt 1 + v \
       title sprintf('%d thread%s, %s', t, t > 1 ? 's' : '', v ? 'viscous (Oh = 0.0166)' : 'inviscid'), \
       1e6 with lines ls GATE title 'goal: 10^6 at 2 threads'
  load 'end_fig.gp'
}
