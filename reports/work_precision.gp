# reports/work_precision.gp - what each verified number cost (conventions: reports/common.gp).
# Data: make-report collects every run's summary.json (wall time, phase timers) into
# <DATA_DIR>/work_precision/phases.dat; the errors come from the cases' own files next to it:
#   laplace/cost.dat                wall_seconds abs_eps_p KE_star_final L_over_dx ...
#   rayleigh/period_convergence.dat L_over_dx ... T_over_tau_minus_1 (col 3) ... wall_seconds (col 7)
#   contact_angle/summary.dat       L_over_dx theta_e theta error (col 4) ... wall_seconds (col 10)
# Timings are data, never gates. Cases run two solver runs side by side on the 2 cores (and the
# machine may be shared), so a wall time is indicative to a factor of about 2; instruction counts and
# the benchmarks (reports/bench.gp) are the careful measurements (reference/cost.md).

file_ok(f) = system("test -f '".f."' && echo 1 || echo 0") eq "1"
case_dat(c, f) = data_dir.'/../'.c.'/'.f
# Panel without data: a centred note in an empty frame (the constant 2 lies outside [0, 1]).
no_data(msg) = "unset logscale; unset key; set xrange [0:1]; set yrange [0:1]; set format y '%g'; ".\
    sprintf("set label 99 '%s' at graph 0.5, 0.5 center font ',11' tc rgb '#555555'; ", msg).\
    "plot 2 notitle; unset label 99"
# Start of a panel with data: log-log, ranges from the data.
panel = "set logscale xy; set autoscale xy; set key bottom right noopaque nobox"
psz(k) = k * (ext eq 'pdf' ? FIG_PDF_POINTSIZE : FIG_PNG_POINTSIZE)

# ---------------------------------------------------------------- 1. phase breakdown per run
f_ph = dat('phases.dat')
# Its header is written even when no run reported phase timers.
has_rows(f) = file_ok(f) && system("awk '!/^#/ && NF { n++ } END { print n + 0 }' '".f."'") + 0 > 0
if (has_rows(f_ph)) {
  stats f_ph using 6 nooutput
  n_runs = STATS_records
  stats f_ph using 14 nooutput
  us_max = STATS_max
  us_step = 10**floor(log10(STATS_max / 2))  # about 2-5 tics on the cost axis
  us_step = STATS_max / us_step > 10 ? 5 * us_step : STATS_max / us_step > 4 ? 2 * us_step : us_step
  # Case groups, "case first last" (row numbers from 0): a dashed line between cases and the case's
  # name over its runs, so the run labels need no case prefix (with it the longest would run off the page).
  groups = system("awk '!/^#/ && NF { if ($1 != c) { if (c != \"\") print c, a, n - 1; c = $1; a = n + 0 } n++ } ".\
                  "END { if (c != \"\") print c, a, n - 1 }' '".f_ph."'")
  n_groups = words(groups) / 3
  # The run labels stand rotated under the lower panel: its bottom margin follows the longest
  # (0.0115 of the page per character at font 7), and the two panels share what is left, 2 : 3.
  label_max = system("awk '!/^#/ && NF { if (length($2) > m) m = length($2) } END { print m + 0 }' '".f_ph."'") + 0
  ph_bottom = 0.03 + 0.0115 * label_max
  ph_bottom = ph_bottom < 0.12 ? 0.12 : ph_bottom > 0.45 ? 0.45 : ph_bottom
  ph_split = 0.83 - 0.4 * (0.81 - ph_bottom)  # bottom of the share panel
  fig = 'phases'
  do for [ext in FIG_FORMATS] {
    reset
    load 'begin_fig.gp'
    set multiplot title sprintf("Where the wall time goes: %d solver runs of this verification", n_runs) font ',13'
    set lmargin at screen 0.11
    set rmargin at screen 0.97
    set style data histograms
    set style histogram rowstacked
    set style fill solid 0.85 border rgb '#333333'
    set boxwidth 0.8
    set grid noxtics ytics
    unset mxtics
    # top: share of each phase
    set tmargin at screen 0.83
    set bmargin at screen ph_split
    # y labels as screen labels: the automatic ylabel position differs between the pdf and png fonts
    set label 97 'share [-]' at screen 0.035, screen 0.5 * (0.83 + ph_split) center rotate by 90 font ',10'
    set yrange [0:1]
    set ytics 0, 0.5, 1
    set mytics 5
    set format x ''
    set xtics scale 0
    set key at screen 0.5, screen 0.94 center top horizontal maxcols 4 samplen 1.2 width -1 font ',9' noopaque nobox
    set xrange [-0.6:n_runs - 0.4]
    do for [g = 2:n_groups] {
      x_sep = word(groups, 3 * g - 1) - 0.5
      set arrow 100 + g from x_sep, graph 0 to x_sep, graph 1 nohead front lc rgb '#555555' dt 2 lw 1.5
    }
    plot f_ph using ($7/$6) title 'neighbours' lt 1, \
         '' using ($8/$6) title 'geometry' lt 2, \
         '' using ($9/$6) title 'fluxes' lt 3, \
         '' using ($10/$6) title 'surface tension' lt 4, \
         '' using ($11/$6) title 'integration' lt 5, \
         '' using ($12/$6) title 'output' lt 6, \
         '' using ($13/$6) title 'other' lt 8
    # bottom: cost per particle and step
    set tmargin at screen ph_split - 0.02
    set bmargin at screen ph_bottom
    unset key
    set style histogram clustered gap 1
    unset label 97
    set label 98 'wall/(N steps) [µs]' at screen 0.035, screen 0.5 * (ph_split - 0.02 + ph_bottom) center rotate by 90 font ',10'
    set ytics 0, us_step, us_max
    set mytics 2
    set yrange [0:1.25 * us_max]  # room for the case names above the bars
    do for [g = 1:n_groups] {
      x_mid = 0.5 * (word(groups, 3 * g - 1) + word(groups, 3 * g))
      set label 100 + g word(groups, 3 * g - 2) at x_mid, graph 0.9 center font ',8' noenhanced
    }
    set format x '%g'
    set xtics rotate by 90 right font ',7' noenhanced
    plot f_ph using 14:xtic(strcol(2)) lt 1 notitle
    unset multiplot
    load 'end_fig.gp'
  }
}

# ---------------------------------------------------------------- 2. error against wall time
# One page per case (in a 2 x 2 multiplot the point labels are too small to read).
f_lap = case_dat('laplace', 'cost.dat')
f_ray = case_dat('rayleigh', 'period_convergence.dat')
f_ca = case_dat('contact_angle', 'summary.dat')
# period_convergence.dat has its wall-time column (7) since the work-precision page.
ray_ok = file_ok(f_ray) && system("awk '!/^#/ && NF >= 7 { n++ } END { print n + 0 }' '".f_ray."'") + 0 > 0
# Two lines: on one, the pages with the key outside the frame clip it at the canvas's left edge.
wp_share = "{/=10 two runs share the 2 cores, so a wall time is indicative to a factor of about 2}"
wp_subtitle = "{/=10 point labels: L/Δx}\n".wp_share
wp_start = "reset; load 'begin_fig.gp'; eval panel; set xlabel 'wall time of the run [s]'; ".\
    "set format x '10^{%L}'; set offsets graph 0.05, graph 0.2, graph 0.1, graph 0.1"
# The baseline: the same runs made by the solver and scenes that the speed levers of reference/cost.md
# section 9 start from (reference/work_precision_baseline/README.md): grey markers, when the file is there.
baseline_dat(f) = reports_dir.'/../reference/work_precision_baseline/'.f
baseline_title = 'the same runs on the baseline revision 619ca48'
# ", 'FILE' using COLS with points ..." for a plot command, or "" without the file.
baseline_series(f, cols, pt) = file_ok(baseline_dat(f)) ? \
    sprintf(", '%s' using %s with points lc rgb '#888888' pt %d ps psz(1.3) title '%s'", baseline_dat(f), cols, pt, baseline_title) : ""

# (a) laplace: Laplace pressure error and the KE floor of the resolution sweep, on two y axes
if (file_ok(f_lap)) {
  fig = 'laplace'
  do for [ext in FIG_FORMATS] {
    eval wp_start
    set title "laplace: square drop, Oh = 0.0166, error against cost\n".wp_subtitle
    set ylabel '|ε_p| (Laplace pressure error) [-]'
    set y2label 'KE^* at the end of the run [-]'
    set logscale y2
    set format y '10^{%L}'
    set format y2 '10^{%L}'
    set y2tics
    set ytics nomirror
    set y2range [1e-22:1e-6]  # the KE* floors of the sweep
    unset my2tics             # sixteen decades: minor tics would only blur the axis
    set key below horizontal  # under the axes: the KE* points may sit anywhere in the frame
    eval "plot f_lap using 1:2 with linespoints lt 1 pt 7 ps psz(1.2) title '|ε_p| (left axis)', ".\
         "'' using 1:2:(sprintf('%d', int($4))) with labels left offset char 0.6, 0.6 font ',9' tc lt 1 notitle, ".\
         "'' using 1:3 axes x1y2 with linespoints lt 2 pt 5 ps psz(1.2) title 'KE^* at the end (right axis)'".\
         baseline_series('laplace_cost.dat', '1:2', 6)
    load 'end_fig.gp'
  }
}

# (b) rayleigh: period error of the inviscid oscillation (relaxation + release)
if (ray_ok) {
  fig = 'rayleigh'
  do for [ext in FIG_FORMATS] {
    eval wp_start
    set title "rayleigh: inviscid period error, e = 0.55, against cost\n".wp_subtitle
    set ylabel '|T/τ - 1| [-]'
    set format y '10^{%L}'
    set key top right opaque box
    eval "plot f_ray using 7:(abs($3)) with linespoints lt 3 pt 9 ps psz(1.2) title '|T/τ - 1|', ".\
         "'' using 7:(abs($3)):(sprintf('%d', int($1))) with labels left offset char 0.6, 0.6 font ',9' notitle".\
         baseline_series('rayleigh_period_convergence.dat', '7:(abs($3))', 8)
    load 'end_fig.gp'
  }
}

# (c) contact_angle: angle error of the drops on a wall
if (file_ok(f_ca)) {
  fig = 'contact_angle'
  do for [ext in FIG_FORMATS] {
    eval wp_start
    set title "contact\\_angle: drop on a wall, angle error against cost\n{/=10 point labels: L/Δx / θ_e}\n".wp_share
    set ylabel '|θ - θ_e| [deg]'
    set format y '10^{%L}'
    set key below vertical  # under the axes: a key beside them squeezes the frame
    eval "plot f_ca using ($2 < 90 ? $10 : NaN):(abs($4)) with points lt 4 pt 13 ps psz(1.5) title 'θ_e < 90°', ".\
         "'' using ($2 >= 90 ? $10 : NaN):(abs($4)) with points lt 5 pt 11 ps psz(1.5) title 'θ_e ≥ 90°', ".\
         "'' using ($2 < 90 ? $10 : NaN):(abs($4)):(sprintf('%d/%d°', int($1), int($2))) with labels left offset char 0.6, 0.6 font ',8' notitle, ".\
         "'' using ($2 >= 90 ? $10 : NaN):(abs($4)):(sprintf('%d/%d°', int($1), int($2))) with labels right offset char -0.8, 0 font ',8' notitle".\
         baseline_series('contact_angle_summary.dat', '10:(abs($4))', 12)
    load 'end_fig.gp'
  }
}
