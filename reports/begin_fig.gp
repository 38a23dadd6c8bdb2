# reports/begin_fig.gp - open <out_dir>/<case_name>_<fig>.<ext> (ext from FIG_FORMATS). See common.gp.
if (!exists("fig") || !exists("ext")) { print "begin_fig.gp: set fig and loop ext over FIG_FORMATS"; exit error "begin_fig.gp" }
load 'style.gp'
if (ext eq 'pdf') {
  eval "set terminal pdfcairo enhanced color font '".FIG_FONT."' ".FIG_PDF
} else {
  eval "set terminal pngcairo enhanced color font '".FIG_FONT."' ".FIG_PNG
}
fig_file = out_dir.'/'.case_name.'_'.fig.'.'.ext
set output fig_file
set pointsize (ext eq 'pdf' ? FIG_PDF_POINTSIZE : FIG_PNG_POINTSIZE)
