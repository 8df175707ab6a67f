# ITAE distribution: empirical CDF (robot, 200 runs)
# Written by adrc (src/plot/gnuplot_figures.cc). Re-render from this directory with
#   gnuplot itae-distribution.gp
# which writes itae-distribution.png and itae-distribution.svg.
if (!exists('png_out')) png_out = 'itae-distribution.png'
if (!exists('svg_out')) svg_out = 'itae-distribution.svg'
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
set title 'ITAE distribution: empirical CDF (robot, 200 runs)'
set xlabel 'ITAE sum [m·s²] (log scale)'
set ylabel 'fraction of completed runs with ITAE ≤ x'
set grid xtics ytics mxtics mytics lt 0 lw 1 lc rgb '#c0c0c0'
set mxtics
set mytics
set key inside bottom right box opaque samplen 3
set logscale x
set yrange [0:1]

set terminal pngcairo size 1000,600 noenhanced font 'sans,11' background rgb 'white'
set output png_out
plot 'itae-ecdf-fuzzy-adrc.csv' using (column('itae')):(column('fraction')) with steps lt 1 title 'fuzzy-adrc (n = 200)', \
     'itae-ecdf-adrc.csv' using (column('itae')):(column('fraction')) with steps lt 2 title 'adrc (n = 200)'
set terminal svg size 1000,600 dynamic noenhanced font 'sans,11' background rgb 'white'
set output svg_out
replot
unset output
