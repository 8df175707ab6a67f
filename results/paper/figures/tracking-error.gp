# tracking-error
# Written by adrc (src/plot/gnuplot_figures.cc). Re-render from this directory with
#   gnuplot tracking-error.gp
# which writes tracking-error.png and tracking-error.svg.
if (!exists('png_out')) png_out = 'tracking-error.png'
if (!exists('svg_out')) svg_out = 'tracking-error.svg'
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
set multiplot layout 2,2 title 'Along- and cross-track error, seed 1 (paper)' margins 0.08,0.97,0.18,0.9 spacing 0.08,0.12
set title 'end effector: along-track error'
set ylabel 'e · t̂ [mm] (> 0: behind)'
set autoscale y
unset logscale y
plot 'tracking-error.data.csv' using (column('t_1')):(column('along_a_1')) with lines lt 1 title 'fuzzy-adrc', \
     'tracking-error.data.csv' using (column('t_2')):(column('along_a_2')) with lines lt 2 title 'adrc', \
     'tracking-error.data.csv' using (column('t_3')):(column('along_a_3')) with lines lt 3 title 'ladrc', \
     'tracking-error.data.csv' using (column('t_4')):(column('along_a_4')) with lines lt 4 title 'ctc-pd'
set title 'end effector: cross-track error'
set ylabel 'e · n̂ [mm] (> 0: right of the path)'
set autoscale y
unset logscale y
plot 'tracking-error.data.csv' using (column('t_1')):(column('cross_a_1')) with lines lt 1 notitle, \
     'tracking-error.data.csv' using (column('t_2')):(column('cross_a_2')) with lines lt 2 notitle, \
     'tracking-error.data.csv' using (column('t_3')):(column('cross_a_3')) with lines lt 3 notitle, \
     'tracking-error.data.csv' using (column('t_4')):(column('cross_a_4')) with lines lt 4 notitle
set title 'platform: along-track error'
set ylabel 'e · t̂ [mm] (> 0: behind)'
set autoscale y
unset logscale y
plot 'tracking-error.data.csv' using (column('t_1')):(column('along_c_1')) with lines lt 1 notitle, \
     'tracking-error.data.csv' using (column('t_2')):(column('along_c_2')) with lines lt 2 notitle, \
     'tracking-error.data.csv' using (column('t_3')):(column('along_c_3')) with lines lt 3 notitle, \
     'tracking-error.data.csv' using (column('t_4')):(column('along_c_4')) with lines lt 4 notitle
set title 'platform: cross-track error'
set ylabel 'e · n̂ [mm] (> 0: right of the path)'
set autoscale y
unset logscale y
plot 'tracking-error.data.csv' using (column('t_1')):(column('cross_c_1')) with lines lt 1 notitle, \
     'tracking-error.data.csv' using (column('t_2')):(column('cross_c_2')) with lines lt 2 notitle, \
     'tracking-error.data.csv' using (column('t_3')):(column('cross_c_3')) with lines lt 3 notitle, \
     'tracking-error.data.csv' using (column('t_4')):(column('cross_c_4')) with lines lt 4 notitle
unset multiplot
set terminal svg size 1000,800 dynamic noenhanced font 'sans,11' background rgb 'white'
set output svg_out
set multiplot layout 2,2 title 'Along- and cross-track error, seed 1 (paper)' margins 0.08,0.97,0.18,0.9 spacing 0.08,0.12
set title 'end effector: along-track error'
set ylabel 'e · t̂ [mm] (> 0: behind)'
set autoscale y
unset logscale y
plot 'tracking-error.data.csv' using (column('t_1')):(column('along_a_1')) with lines lt 1 title 'fuzzy-adrc', \
     'tracking-error.data.csv' using (column('t_2')):(column('along_a_2')) with lines lt 2 title 'adrc', \
     'tracking-error.data.csv' using (column('t_3')):(column('along_a_3')) with lines lt 3 title 'ladrc', \
     'tracking-error.data.csv' using (column('t_4')):(column('along_a_4')) with lines lt 4 title 'ctc-pd'
set title 'end effector: cross-track error'
set ylabel 'e · n̂ [mm] (> 0: right of the path)'
set autoscale y
unset logscale y
plot 'tracking-error.data.csv' using (column('t_1')):(column('cross_a_1')) with lines lt 1 notitle, \
     'tracking-error.data.csv' using (column('t_2')):(column('cross_a_2')) with lines lt 2 notitle, \
     'tracking-error.data.csv' using (column('t_3')):(column('cross_a_3')) with lines lt 3 notitle, \
     'tracking-error.data.csv' using (column('t_4')):(column('cross_a_4')) with lines lt 4 notitle
set title 'platform: along-track error'
set ylabel 'e · t̂ [mm] (> 0: behind)'
set autoscale y
unset logscale y
plot 'tracking-error.data.csv' using (column('t_1')):(column('along_c_1')) with lines lt 1 notitle, \
     'tracking-error.data.csv' using (column('t_2')):(column('along_c_2')) with lines lt 2 notitle, \
     'tracking-error.data.csv' using (column('t_3')):(column('along_c_3')) with lines lt 3 notitle, \
     'tracking-error.data.csv' using (column('t_4')):(column('along_c_4')) with lines lt 4 notitle
set title 'platform: cross-track error'
set ylabel 'e · n̂ [mm] (> 0: right of the path)'
set autoscale y
unset logscale y
plot 'tracking-error.data.csv' using (column('t_1')):(column('cross_c_1')) with lines lt 1 notitle, \
     'tracking-error.data.csv' using (column('t_2')):(column('cross_c_2')) with lines lt 2 notitle, \
     'tracking-error.data.csv' using (column('t_3')):(column('cross_c_3')) with lines lt 3 notitle, \
     'tracking-error.data.csv' using (column('t_4')):(column('cross_c_4')) with lines lt 4 notitle
unset multiplot
unset output
