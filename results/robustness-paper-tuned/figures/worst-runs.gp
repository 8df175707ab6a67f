# Worst run per controller (paper, 500 runs)
# Written by adrc (src/plot/gnuplot_figures.cc). Re-render from this directory with
#   gnuplot worst-runs.gp
# which writes worst-runs.png and worst-runs.svg.
if (!exists('png_out')) png_out = 'worst-runs.png'
if (!exists('svg_out')) svg_out = 'worst-runs.svg'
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
set linetype 1 lc rgb '#0072b2' lw 3.5 dt solid
set linetype 2 lc rgb '#d55e00' lw 2 dt (8,5)
set linetype cycle 8
set title 'Worst run per controller (paper, 500 runs)'
set xlabel 't [s]'
set ylabel 'end-effector error ‖e_a‖ [mm] (log scale)'
set grid xtics ytics mxtics mytics lt 0 lw 1 lc rgb '#c0c0c0'
set mxtics
set mytics
set bmargin 5.7
set key at screen 0.5, screen 0.01 center bottom horizontal maxcols 2 box opaque samplen 3
set logscale y
set format y '%g'
set yrange [1e-05:*]

set terminal pngcairo size 1000,600 noenhanced font 'sans,11' background rgb 'white'
set output png_out
plot 'worst-fuzzy-adrc.csv' using (column('t')):(column('e_a_mm')) with lines lt 1 title 'fuzzy-adrc, run 293', \
     'worst-adrc.csv' using (column('t')):(column('e_a_mm')) with lines lt 2 title 'adrc, run 116'
set terminal svg size 1000,600 dynamic noenhanced font 'sans,11' background rgb 'white'
set output svg_out
replot
unset output
