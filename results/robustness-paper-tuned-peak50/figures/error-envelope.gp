# End-effector error, median and 5–95 % envelope (paper, 500 runs)
# Written by adrc (src/plot/gnuplot_figures.cc). Re-render from this directory with
#   gnuplot error-envelope.gp
# which writes error-envelope.png and error-envelope.svg.
if (!exists('png_out')) png_out = 'error-envelope.png'
if (!exists('svg_out')) svg_out = 'error-envelope.svg'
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
set title 'End-effector error, median and 5–95 % envelope (paper, 500 runs)'
set xlabel 't [s]'
set ylabel 'end-effector error ‖e_a‖ [mm] (log scale)'
set grid xtics ytics mxtics mytics lt 0 lw 1 lc rgb '#c0c0c0'
set mxtics
set mytics
set bmargin 6.9
set key at screen 0.5, screen 0.01 center bottom horizontal maxcols 2 box opaque samplen 3
set logscale y
set format y '%g'
set yrange [1e-05:*]

set terminal pngcairo size 1000,600 noenhanced font 'sans,11' background rgb 'white'
set output png_out
plot 'error-envelope.data.csv' using (column('t')):(column('p5_1')):(column('p95_1')) with filledcurves fs transparent solid 0.25 noborder lt 1 title 'fuzzy-adrc (100 runs) 5–95 %', \
     'error-envelope.data.csv' using (column('t')):(column('p5_2')):(column('p95_2')) with filledcurves fs transparent solid 0.25 noborder lt 2 title 'adrc (100 runs) 5–95 %', \
     'error-envelope.data.csv' using (column('t')):(column('p50_1')) with lines lt 1 lw 2 title 'fuzzy-adrc (100 runs) median', \
     'error-envelope.data.csv' using (column('t')):(column('p50_2')) with lines lt 2 lw 2 title 'adrc (100 runs) median'
set terminal svg size 1000,600 dynamic noenhanced font 'sans,11' background rgb 'white'
set output svg_out
replot
unset output
