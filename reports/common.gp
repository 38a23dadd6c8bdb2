# reports/common.gp - shared style for every report figure. Loaded by reports/make-report before
# verification/cases/<case>/figures.gp, with these variables already set:
#   data_dir   = '<DATA_DIR>/<case>'  (what the case wrote with write_table / write_blocks)
#   out_dir    = '<OUT_DIR>'          (figures go here as <case>_<fig>.pdf and .png)
#   case_name  = '<case>'
#   reports_dir = this folder (on the load path, so `load 'begin_fig.gp'` works from anywhere)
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
#          '' using 1:(1e-14) with lines ls REF title 'gate: 1e-14'
#     load 'end_fig.gp'                          # closes the file, lists the PDF for report.pdf
#   }
#
# Conventions:
#   * dat('file.dat') is the path of a data file of this case.
#   * Line types 1..8 are a colour-blind-safe palette (Okabe-Ito); use them for computed curves.
#     ls REF (black dashed) is the analytic / published reference, ls GATE (grey dotted) a gate
#     threshold. Every axis label carries its unit in brackets ([-] for non-dimensional).
#   * Settings made in a figure's loop persist into the next figure: start a figure with `reset`
#     (begin_fig.gp re-applies this style after a reset, so that is always safe) when in doubt.
#   * Text is enhanced (x_i, x^2, {/Symbol}); use `noenhanced` for file names with underscores.
#   * Figures appear in report.pdf in the order the script produces them, cases sorted by name.

if (!exists("data_dir")) data_dir = '.'
if (!exists("out_dir")) out_dir = '.'
if (!exists("case_name")) case_name = 'figure'
if (exists("reports_dir")) set loadpath reports_dir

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

dat(f) = data_dir.'/'.f

# The style itself lives in style.gp so begin_fig.gp can re-apply it after a script's `reset`.
load 'style.gp'
