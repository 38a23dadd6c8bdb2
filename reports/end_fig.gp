# reports/end_fig.gp - close the current figure; record each PDF (in order) for report.pdf.
unset output
if (ext eq 'pdf' && exists("fig_manifest")) {
  set print fig_manifest append
  print fig_file
  set print
}
