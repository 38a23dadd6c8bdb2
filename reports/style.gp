# reports/style.gp - the look shared by all figures (loaded by common.gp and begin_fig.gp).
# `set linetype` survives `reset`; everything else here is re-applied by begin_fig.gp.
set linetype 1 lc rgb '#0072B2' lw 2 pt 7  # blue
set linetype 2 lc rgb '#D55E00' lw 2 pt 5  # vermillion
set linetype 3 lc rgb '#009E73' lw 2 pt 9  # bluish green
set linetype 4 lc rgb '#CC79A7' lw 2 pt 13  # reddish purple
set linetype 5 lc rgb '#E69F00' lw 2 pt 11  # orange
set linetype 6 lc rgb '#56B4E9' lw 2 pt 6  # sky blue
set linetype 7 lc rgb '#000000' lw 2 pt 4  # black
set linetype 8 lc rgb '#999999' lw 2 pt 8  # grey
set linetype cycle 8
set style line REF  lc rgb '#000000' lw 1.5 dt 2          # analytic / published reference
set style line GATE lc rgb '#555555' lw 1.5 dt 3          # gate threshold (from gate_<name>)
set style line GUIDE lc rgb '#555555' lw 1.5 dt 3         # any other marked level: the look of GATE
# Sequential palette for maps (viridis-like, readable in grey-scale print).
set palette defined (0 '#440154', 0.25 '#3B528B', 0.5 '#21908C', 0.75 '#5DC963', 1 '#FDE725')
set grid xtics ytics mxtics mytics lt 1 lc rgb '#d4d4d4' lw 1, lt 1 lc rgb '#ececec' lw 1
set border 3 lw 1.2
set tics nomirror out scale 0.7
set mxtics
set mytics
set key top right opaque box lc rgb '#cccccc' samplen 2.5 spacing 1.1
set style data linespoints
set datafile commentschars '#'
set datafile missing 'nan'
