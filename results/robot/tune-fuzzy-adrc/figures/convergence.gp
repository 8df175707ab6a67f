# Convergence: fuzzy-adrc on robot
# Written by adrc (src/plot/gnuplot_figures.cc). Re-render from this directory with
#   gnuplot convergence.gp
# which writes convergence.png and convergence.svg.
if (!exists('png_out')) png_out = 'convergence.png'
if (!exists('svg_out')) svg_out = 'convergence.svg'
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
set title 'Convergence: fuzzy-adrc on robot'
set xlabel 'evaluation'
set ylabel 'training objective (mean) [m·s²]'
set grid xtics ytics mxtics mytics lt 0 lw 1 lc rgb '#c0c0c0'
set mxtics
set mytics
set bmargin 5.7
set key at screen 0.5, screen 0.01 center bottom horizontal maxcols 2 box opaque samplen 3
set logscale y

set terminal pngcairo size 1000,600 noenhanced font 'sans,11' background rgb 'white'
set output png_out
plot '../history.csv' using (column('evaluation')):(column('best_so_far')) with lines title 'best objective so far', \
     '../history.csv' using (column('evaluation')):(column('objective')) with points pt 7 ps 0.3 title 'objective of each evaluation'
set terminal svg size 1000,600 dynamic noenhanced font 'sans,11' background rgb 'white'
set output svg_out
replot
unset output
