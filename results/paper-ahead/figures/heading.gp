# heading
# Written by adrc (src/plot/gnuplot_figures.cc). Re-render from this directory with
#   gnuplot heading.gp
# which writes heading.png and heading.svg.
if (!exists('png_out')) png_out = 'heading.png'
if (!exists('svg_out')) svg_out = 'heading.svg'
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
set linetype 3 lc rgb '#009e73' lw 1.5 dt (12,4,3,4)
set linetype 4 lc rgb '#cc79a7' lw 1.5 dt (2,3)
set linetype cycle 8
set xlabel 't [s]'
set grid xtics ytics mxtics mytics lt 0 lw 1 lc rgb '#c0c0c0'
set mxtics
set mytics
set bmargin 6.9
set key at screen 0.5, screen 0.01 center bottom horizontal maxcols 2 box opaque samplen 3

set terminal pngcairo size 1000,800 noenhanced font 'sans,11' background rgb 'white'
set output png_out
set multiplot layout 2,1 title 'Platform heading, seed 1 (paper-ahead)' margins 0.08,0.97,0.18,0.9 spacing 0.08,0.12
set title 'platform heading'
set ylabel 'φ [deg]'
set autoscale y
unset logscale y
plot 'heading.data.csv' using (column('t_1')):(column('phi_deg_1')) with lines lt 1 title 'fuzzy-adrc', \
     'heading.data.csv' using (column('t_2')):(column('phi_deg_2')) with lines lt 2 title 'adrc', \
     'heading.data.csv' using (column('t_3')):(column('phi_deg_3')) with lines lt 3 title 'ladrc', \
     'heading.data.csv' using (column('t_4')):(column('phi_deg_4')) with lines lt 4 title 'ctc-pd'
set title 'heading rate'
set ylabel 'dφ/dt [deg/s]'
set autoscale y
unset logscale y
plot 'heading.data.csv' using (column('t_1')):(column('phi_rate_1')) with lines lt 1 notitle, \
     'heading.data.csv' using (column('t_2')):(column('phi_rate_2')) with lines lt 2 notitle, \
     'heading.data.csv' using (column('t_3')):(column('phi_rate_3')) with lines lt 3 notitle, \
     'heading.data.csv' using (column('t_4')):(column('phi_rate_4')) with lines lt 4 notitle
unset multiplot
set terminal svg size 1000,800 dynamic noenhanced font 'sans,11' background rgb 'white'
set output svg_out
set multiplot layout 2,1 title 'Platform heading, seed 1 (paper-ahead)' margins 0.08,0.97,0.18,0.9 spacing 0.08,0.12
set title 'platform heading'
set ylabel 'φ [deg]'
set autoscale y
unset logscale y
plot 'heading.data.csv' using (column('t_1')):(column('phi_deg_1')) with lines lt 1 title 'fuzzy-adrc', \
     'heading.data.csv' using (column('t_2')):(column('phi_deg_2')) with lines lt 2 title 'adrc', \
     'heading.data.csv' using (column('t_3')):(column('phi_deg_3')) with lines lt 3 title 'ladrc', \
     'heading.data.csv' using (column('t_4')):(column('phi_deg_4')) with lines lt 4 title 'ctc-pd'
set title 'heading rate'
set ylabel 'dφ/dt [deg/s]'
set autoscale y
unset logscale y
plot 'heading.data.csv' using (column('t_1')):(column('phi_rate_1')) with lines lt 1 notitle, \
     'heading.data.csv' using (column('t_2')):(column('phi_rate_2')) with lines lt 2 notitle, \
     'heading.data.csv' using (column('t_3')):(column('phi_rate_3')) with lines lt 3 notitle, \
     'heading.data.csv' using (column('t_4')):(column('phi_rate_4')) with lines lt 4 notitle
unset multiplot
unset output
