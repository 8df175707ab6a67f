# ITAE histogram (robot, 200 runs)
# Written by adrc (src/plot/gnuplot_figures.cc). Re-render from this directory with
#   gnuplot itae-histogram.gp
# which writes itae-histogram.png and itae-histogram.svg.
if (!exists('png_out')) png_out = 'itae-histogram.png'
if (!exists('svg_out')) svg_out = 'itae-histogram.svg'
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
set title 'ITAE histogram (robot, 200 runs)'
set xlabel 'log10(ITAE sum [m·s²])'
set ylabel 'count'
set grid xtics ytics mxtics mytics lt 0 lw 1 lc rgb '#c0c0c0'
set mxtics
set mytics
set bmargin 5.7
set key at screen 0.5, screen 0.01 center bottom horizontal maxcols 2 box opaque samplen 3
set style fill transparent solid 0.35 border
set yrange [0:*]
set xrange [0.1225669094:0.4300049465]

set terminal pngcairo size 1000,600 noenhanced font 'sans,11' background rgb 'white'
set output png_out
plot 'itae-histogram.data.csv' using (column('bin_mid')):(column('count_1')):(column('bin_hi')-column('bin_lo')) with boxes lt 1 title 'fuzzy-adrc (n = 200)', \
     'itae-histogram.data.csv' using (column('bin_mid')):(column('count_2')):(column('bin_hi')-column('bin_lo')) with boxes lt 2 title 'adrc (n = 200)'
set terminal svg size 1000,600 dynamic noenhanced font 'sans,11' background rgb 'white'
set output svg_out
replot
unset output
