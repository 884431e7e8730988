# regenerate with: gnuplot calibration_convergence.gp (writes calibration_convergence.svg and calibration_convergence.png)
set terminal svg size 640,480 enhanced font 'Sans,11' background '#ffffff'
set output '/work/runs/dobrany_fit200/figures/calibration_convergence.svg.tmp-13895'
set grid
set key top right
set xlabel 'evaluation'
set ylabel 'misfit'
set logscale y
set offsets graph 0.02, graph 0.02, 0, 0
plot '/work/runs/dobrany_fit200/figures/calibration_convergence.dat' index 0 using 1:2 with points pt 7 ps 0.9 title 'stored', '/work/runs/dobrany_fit200/figures/calibration_convergence.dat' index 1 using 1:2 with points pt 7 ps 0.9 title 'surrogate', '/work/runs/dobrany_fit200/figures/calibration_convergence.dat' index 2 using 1:2 with steps lw 2 lc rgb '#000000' title 'best so far'
set terminal pngcairo size 800,600 enhanced font 'Sans,10'
set output '/work/runs/dobrany_fit200/figures/calibration_convergence.png.tmp-13895'
replot
unset output
