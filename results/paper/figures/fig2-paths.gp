# fuzzy-adrc on paper: desired and actual paths
# Written by adrc (src/plot/gnuplot_figures.cc). Re-render from this directory with
#   gnuplot fig2-paths.gp
# which writes fig2-paths.png and fig2-paths.svg.
if (!exists('png_out')) png_out = 'fig2-paths.png'
if (!exists('svg_out')) svg_out = 'fig2-paths.svg'
set encoding utf8
set datafile separator ','
set linetype 1 lc rgb '#0072b2' lw 1.5 dt solid
set linetype 2 lc rgb '#d55e00' lw 1.5 dt solid
set linetype 3 lc rgb '#009e73' lw 1.5 dt solid
set linetype 4 lc rgb '#cc79a7' lw 1.5 dt solid
set linetype 5 lc rgb '#e69f00' lw 1.5 dt solid
set linetype 6 lc rgb '#56b4e9' lw 1.5 dt solid
set linetype 7 lc rgb '#000000' lw 1.5 dt solid
set linetype 8 lc rgb '#f0e442' lw 1.5 dt solid
set linetype cycle 8
set title 'fuzzy-adrc on paper: desired and actual paths'
set xlabel 'x [m]'
set ylabel 'y [m]'
set grid xtics ytics mxtics mytics lt 0 lw 1 lc rgb '#c0c0c0'
set mxtics
set mytics
set bmargin 6.9
set key at screen 0.5, screen 0.01 center bottom horizontal maxcols 2 box opaque samplen 3
set size ratio -1
set ytics 1

set terminal pngcairo size 1000,320 noenhanced font 'sans,11' background rgb 'white'
set output png_out
plot '../figure-data/fuzzy-adrc.csv' using (column('X_xa')):(column('X_ya')) with lines lt 1 lw 2 title 'end effector, actual (X_xa, X_ya)', \
     '../figure-data/fuzzy-adrc.csv' using (column('Xd_xa')):(column('Xd_ya')) with lines lt 7 lw 1.5 dt (6,4) title 'end effector, desired (Xd_xa, Xd_ya)', \
     '../figure-data/fuzzy-adrc.csv' using (column('X_xc')):(column('X_yc')) with lines lt 2 lw 2 title 'platform, actual (X_xc, X_yc)', \
     '../figure-data/fuzzy-adrc.csv' using (column('Xd_xc')):(column('Xd_yc')) with lines lt 3 lw 1.5 dt (6,4) title 'platform, desired (Xd_xc, Xd_yc)'
set terminal svg size 1000,320 dynamic noenhanced font 'sans,11' background rgb 'white'
set output svg_out
replot
unset output
