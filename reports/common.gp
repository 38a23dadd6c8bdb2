# reports/common.gp - shared style for every report figure. Loaded by reports/make-report before
# verification/cases/<case>/figures.gp (or studies/<study>/figures.gp), with these variables already set:
#   data_dir   = '<DATA_DIR>/<case>'  (what the case wrote with write_table / write_blocks)
#   out_dir    = '<OUT_DIR>'          (figures go here as <case>_<fig>.pdf and .png)
#   case_name  = '<case>'
#   reports_dir = this folder (on the load path, so `load 'begin_fig.gp'` works from anywhere)
#   gates_file = '<OUT_DIR>/.gates_<case>.gp' (a case with a gates.toml), loaded below; it defines
#     gate_<name> = the threshold of every gate of verification/cases/<case>/gates.toml (every tier;
#                   characters of the name other than [A-Za-z0-9_] become '_': gate "floats_W0.2_0.8Fmodel"
#                   is gate_floats_W0_2_0_8Fmodel),
#     ref_<key>   = every number of its [reference] table,
#     gates_tier  = the tier of the case's entries in results.json ('quick', 'full', 'regime'; '' without any).
#   (written by `reports/check-thresholds --gnuplot-vars`, which also warns when results.json holds other
#   thresholds than gates.toml: data of another revision).
#
# GATE THRESHOLDS: a figure never copies a threshold; it reads gate_<name> (a figure's own GATE_* names
# are derived from them: GATE_EPS = gate_eps_p_Oh0_0166), and a label prints the value (sprintf, or
# pow10_txt below). The names gate_* and ref_* are the loaded ones: a figure does not assign them.
# `ls GATE` draws a gate's threshold and nothing else; other marked levels (a goal, a depth, a time)
# use `ls GUIDE`, which looks the same. reports/check-thresholds (a ctest) fails on a copied threshold.
#
# HOW TO WRITE verification/cases/<case>/figures.gp
# One figure = one `do for [ext in FIG_FORMATS]` loop around ordinary gnuplot commands; the body
# runs once with pdfcairo and once with pngcairo, so one plot command yields both files
# (multiplot works too, which `replot` would not). Name the figure in `fig` before the loop.
#
#   fig = 'convergence'
#   do for [ext in FIG_FORMATS] {
#     load 'begin_fig.gp'                        # terminal + output <case>_<fig>.<ext>
#     set title 'Closure residual vs resolution'
#     set xlabel 'L/Δx [-]'; set ylabel 'max |Σ_j β_{ij} + E_i| [m]'
#     set logscale xy; set format y '10^{%L}'
#     plot dat('convergence.dat') using 1:2 with linespoints title 'FVPM', \
#          gate_closure_residual with lines ls GATE title 'gate: '.pow10_txt(gate_closure_residual)
#     load 'end_fig.gp'                          # closes the file, lists the PDF for report.pdf
#   }
#
# Conventions:
#   * dat('file.dat') is the path of a data file of this case.
#   * Line types 1..8 are a colour-blind-safe palette (Okabe-Ito); use them for computed curves.
#     ls REF (black dashed) is the analytic / published reference, ls GATE (grey dotted) a gate
#     threshold, ls GUIDE (the same look) any other marked level. Every axis label carries its unit
#     in brackets ([-] for non-dimensional).
#   * Settings made in a figure's loop persist into the next figure: start a figure with `reset`
#     (begin_fig.gp re-applies this style after a reset, so that is always safe) when in doubt.
#   * Text is enhanced (x_i, x^2, {/Symbol}); use `noenhanced` for file names with underscores.
#   * Figures appear in report.pdf in the order the script produces them, cases sorted by name.

if (!exists("data_dir")) data_dir = '.'
if (!exists("out_dir")) out_dir = '.'
if (!exists("case_name")) case_name = 'figure'
if (exists("reports_dir")) set loadpath reports_dir
if (exists("gates_file")) load gates_file
if (!exists("gates_tier")) gates_tier = ''

set encoding utf8
FIG_FORMATS = "pdf png"
# PDF 7 x 4.5 in; the PNG is the same page at 150 dpi, fonts scaled to match, so both look alike.
FIG_FONT = "DejaVu Sans,12"
FIG_PDF = "size 7in,4.5in linewidth 1.3"
FIG_PNG = "size 1050,675 fontscale 1.5 linewidth 1.6"
FIG_PDF_POINTSIZE = 0.6   # cairo PDF points are larger relative to the page than PNG points
FIG_PNG_POINTSIZE = 1.2
REF = 100
GATE = 101
GUIDE = 102

dat(f) = data_dir.'/'.f
# A threshold as label text: 1e-4 -> '10^{-4}', 6e-3 -> '6·10^{-3}', 0 -> '0' (enhanced text).
pow10_e(x) = floor(log10(abs(x)) + 1e-9)
pow10_m(x) = x / 10.0**pow10_e(x)
pow10_txt(x) = x == 0 ? '0' : abs(pow10_m(x) - 1) < 1e-9 ? sprintf('10^{%d}', pow10_e(x)) : \
    abs(pow10_m(x) + 1) < 1e-9 ? sprintf('-10^{%d}', pow10_e(x)) : sprintf('%g·10^{%d}', pow10_m(x), pow10_e(x))

# The style itself lives in style.gp so begin_fig.gp can re-apply it after a script's `reset`.
load 'style.gp'
