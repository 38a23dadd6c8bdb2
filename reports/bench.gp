# reports/bench.gp - benchmark figures from `make bench` (build/bench/bench.json, medians of
# repeated runs; make-report extracts geometry.dat and step.dat). Timings are machine-dependent.

# A data file with at least one row (a bench.json need not hold every benchmark family).
file_ok(f) = system("awk '!/^#/ && NF { n++ } END { print (n > 0) }' '".f."' 2>/dev/null") eq "1"

# --- 1. geometry sweep: time per particle against N (O(N) means a flat line) ---
if (file_ok(dat('geometry.dat'))) {
  fig = 'geometry_scaling'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title 'Exact geometry: time per particle (medians)'
    set xlabel 'particles N [-]'
    set ylabel 'time per particle [ns]'
    set logscale xy
    set format x '10^{%L}'
    set key outside right top vertical font ',8' samplen 2
    plot for [f in 'Only WithNeighbours'] for [t=1:2] for [r in '1.0 1.5'] \
         dat('geometry.dat') using ((strcol(1) eq f && $4 == t && abs($3 - real(r)) < 1e-9) ? $2 : NaN):5 \
         with linespoints lw 2 pt (t == 1 ? 7 : 5) dt 1 + (f eq 'Only' ? 0 : 1) \
         title sprintf('%s, R/Δx = %s, %d thread%s', f eq 'Only' ? 'geometry' : 'geometry + neighbours', r, t, t > 1 ? 's' : ''), \
         1000 with lines ls GUIDE title 'goal: 1 µs per particle (1 thread)'
    load 'end_fig.gp'
  }
}

# --- 2. whole steps: particle-steps per second against N, threads, viscosity ---
if (file_ok(dat('step.dat'))) {
  fig = 'step_throughput'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title 'Whole SSP-RK2 steps of the square drop, R/Δx = 1 (medians of 5)'
    set xlabel 'particles N [-]'
    set ylabel 'particle-steps per second [1/s]'
    set logscale xy
    set format x '10^{%L}'
    set format y '10^{%L}'
    set yrange [1e5:3e6]
    set key inside bottom right opaque box font ',9'
    plot for [t=1:2] for [v=0:1] dat('step.dat') using (($2 == t && $3 == v && $6 == 1.0) ? $1 : NaN):4 \
         with linespoints lw 2 pt (t == 1 ? 7 : 5) dt 1 + v \
         title sprintf('%d thread%s, %s', t, t > 1 ? 's' : '', v ? 'viscous (Oh = 0.0166)' : 'inviscid'), \
         1.3e6 with lines ls GUIDE title 'goal: 1.3·10^6 at 2 threads'
    load 'end_fig.gp'
  }
}

# --- 3. O(N): time per particle-step against N, 1 thread; the goal band is +-15% of N = 1e4 ---
f_thr = dat('step_threads.dat')
if (file_ok(f_thr)) {
  reset  # stats honours the ranges the last figure left
  stats f_thr using (($1 == 10000 && $2 == 0 && $3 == 1.0) ? $4 : NaN) nooutput
  us_1e4 = STATS_max
  fig = 'step_cost_per_particle'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title 'Cost per particle-step against N (1 thread, medians of 5)'
    set xlabel 'particles N [-]'
    set ylabel 'wall time per particle-step [µs]'
    set logscale x
    set format x '10^{%L}'
    set yrange [0:*]
    set key inside bottom right opaque box font ',9'
    plot for [c in '0:1.0 0:1.5 1:1.0'] f_thr using (($2 == int(c[1:1]) && abs($3 - real(c[3:])) < 1e-9) ? $1 : NaN):4 \
         with linespoints lw 2 lt (int(c[1:1]) + 1) pt (c[3:] eq '1.0' ? 7 : 5) dt 1 + (c[3:] eq '1.0' ? 0 : 1) \
         title sprintf('%s, R/Δx = %s', int(c[1:1]) ? 'viscous (Oh = 0.0166)' : 'inviscid', c[3:]), \
         (x >= 1e4 ? 1.15 * us_1e4 : NaN) with lines ls GUIDE title 'goal: within ±15% of N = 10^4 (inviscid)', \
         (x >= 1e4 ? 0.85 * us_1e4 : NaN) with lines ls GUIDE notitle
    load 'end_fig.gp'
  }

  # --- 4. thread speed-up: 1-thread time over 2-thread time ---
  fig = 'thread_speedup'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title 'Two threads against one: speed-up of whole steps (medians of 5)'
    set xlabel 'particles N [-]'
    set ylabel 'speed-up t_1 / t_2 [-]'
    set logscale x
    set format x '10^{%L}'
    set yrange [0.8:2.1]
    set key inside bottom right opaque box font ',9'
    plot for [c in '0:1.0 0:1.5 1:1.0'] f_thr using (($2 == int(c[1:1]) && abs($3 - real(c[3:])) < 1e-9) ? $1 : NaN):6 \
         with linespoints lw 2 lt (int(c[1:1]) + 1) pt (c[3:] eq '1.0' ? 7 : 5) dt 1 + (c[3:] eq '1.0' ? 0 : 1) \
         title sprintf('%s, R/Δx = %s', int(c[1:1]) ? 'viscous (Oh = 0.0166)' : 'inviscid', c[3:]), \
         (x >= 1e4 ? 1.8 : NaN) with lines ls GUIDE title 'goal: 1.8 at N ≥ 10^4', \
         2 with lines ls REF title 'ideal: 2'
    load 'end_fig.gp'
  }
}

# --- 5. what each optional term costs: N = 1e4, 1 thread ---
f_terms = dat('terms.dat')
if (file_ok(f_terms)) {
  fig = 'term_cost'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title "Cost of each optional physics term (N = 10^4, R/Δx = 1, 1 thread, medians of 5)\n{/=10 bare step: pressure fluxes, geometry, neighbours, RK2; a term the scene does not enable is never called}"
    set ylabel 'wall time per particle-step [µs]'
    set style data histograms
    set style fill solid 0.85 border rgb '#333333'
    set boxwidth 0.7
    set grid noxtics ytics
    unset mxtics
    set xtics scale 0
    set yrange [0:*]
    unset key
    plot f_terms using 3:xtic(strcol(1) eq 'bare' ? 'bare step' : strcol(1) eq 'all' ? 'all three' : '+ '.strcol(1)) lt 1, \
         '' using 0:($3 * 1.04):(sprintf('%.2f', $3)) with labels center font ',10' notitle
    load 'end_fig.gp'
  }
}

# --- 6. the square drop to rest: wall seconds until KE* stays below 1e-10 and 1e-12, 1 core ---
f_rest = dat('drop_rest.dat')
if (file_ok(f_rest)) {
  fig = 'drop_to_rest'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set title "The square drop to rest (Oh = 0.0166, 1 thread, medians of 3)\n{/=10 wall time until KE* stays below the floor for good, from the history every 20 steps}"
    set ylabel 'wall time [s]'
    set style data histograms
    set style histogram clustered gap 1.5
    set style fill solid 0.85 border rgb '#333333'
    set boxwidth 0.9
    set grid noxtics ytics
    set xtics scale 0 font ',9'
    set yrange [0:*]
    set key inside top right opaque box font ',9'
    label(L, c, m, cfl) = sprintf("%s\nL/Δx = %d\nc_0 = %g m/s\nCFL %g", m == 2 ? 'quarter' : 'whole drop', L, c, cfl)
    set xrange [-0.6:*]
    set bmargin 6
    plot f_rest using 5:xtic(label($1, $2, $3, $9)) lt 1 title 'KE* ≤ 10^{-10}', \
         '' using 6 lt 2 title 'KE* ≤ 10^{-12}', \
         5.5 with lines ls GUIDE title 'goal: 5.5 s to 10^{-10}', \
         10 with lines ls REF title 'goal: 10 s to 10^{-12}'
    load 'end_fig.gp'
  }
}
