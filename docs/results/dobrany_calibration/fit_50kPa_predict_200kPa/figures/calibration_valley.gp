# regenerate with: gnuplot calibration_valley.gp (writes calibration_valley.svg and calibration_valley.png)
set terminal svg size 640,480 enhanced font 'Sans,11' background '#ffffff'
set output '/work/runs/dobrany_fit50/figures/calibration_valley.svg.tmp-8968'
calib_svg = GPVAL_OUTPUT
set terminal svg size 680,680 enhanced font 'Sans,11' background '#ffffff'
set output calib_svg
set multiplot
set grid
set origin 0,0.5
set size 0.5,0.5
set xlabel 'rolling\_friction'
unset logscale x
set xrange [0:0.5]
set ylabel 'sliding\_friction'
set logscale y
set yrange [0.1:0.5]
set key outside top center horizontal
plot '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 0 using 1:2 with points pt 7 ps 0.4 lc rgb '#4060a0' title 'valley', '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 1 using 1:2 with points pt 2 ps 2.5 lw 3 lc rgb '#c00000' title 'answer'
set origin 0,0
set size 0.5,0.5
set xlabel 'rolling\_friction'
unset logscale x
set xrange [0:0.5]
set ylabel 'young\_modulus\_MPa'
set logscale y
set yrange [1000:95000]
unset key
plot '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 0 using 1:3 with points pt 7 ps 0.4 lc rgb '#4060a0' title 'valley', '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 1 using 1:3 with points pt 2 ps 2.5 lw 3 lc rgb '#c00000' title 'answer'
set origin 0.5,0
set size 0.5,0.5
set xlabel 'sliding\_friction'
set logscale x
set xrange [0.1:0.5]
set ylabel 'young\_modulus\_MPa'
set logscale y
set yrange [1000:95000]
unset key
plot '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 0 using 2:3 with points pt 7 ps 0.4 lc rgb '#4060a0' title 'valley', '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 1 using 2:3 with points pt 2 ps 2.5 lw 3 lc rgb '#c00000' title 'answer'
unset multiplot
unset output
calib_at = strstrt(calib_svg, '.svg.tmp-')
calib_png = calib_at > 0 ? calib_svg[1:calib_at-1] . '.png.tmp-' . calib_svg[calib_at+9:] : '/dev/null'
if (strstrt(GPVAL_TERMINALS, ' pngcairo ') > 0) { set terminal pngcairo size 850,850 enhanced font 'Sans,10' } else { set terminal png size 850,850 enhanced font 'Sans,10' }
set output calib_png
set multiplot
set grid
set origin 0,0.5
set size 0.5,0.5
set xlabel 'rolling\_friction'
unset logscale x
set xrange [0:0.5]
set ylabel 'sliding\_friction'
set logscale y
set yrange [0.1:0.5]
set key outside top center horizontal
plot '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 0 using 1:2 with points pt 7 ps 0.4 lc rgb '#4060a0' title 'valley', '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 1 using 1:2 with points pt 2 ps 2.5 lw 3 lc rgb '#c00000' title 'answer'
set origin 0,0
set size 0.5,0.5
set xlabel 'rolling\_friction'
unset logscale x
set xrange [0:0.5]
set ylabel 'young\_modulus\_MPa'
set logscale y
set yrange [1000:95000]
unset key
plot '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 0 using 1:3 with points pt 7 ps 0.4 lc rgb '#4060a0' title 'valley', '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 1 using 1:3 with points pt 2 ps 2.5 lw 3 lc rgb '#c00000' title 'answer'
set origin 0.5,0
set size 0.5,0.5
set xlabel 'sliding\_friction'
set logscale x
set xrange [0.1:0.5]
set ylabel 'young\_modulus\_MPa'
set logscale y
set yrange [1000:95000]
unset key
plot '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 0 using 2:3 with points pt 7 ps 0.4 lc rgb '#4060a0' title 'valley', '/work/runs/dobrany_fit50/figures/calibration_valley.dat' index 1 using 2:3 with points pt 2 ps 2.5 lw 3 lc rgb '#c00000' title 'answer'
unset multiplot
unset output
if (calib_at > 0) exit
set terminal pngcairo size 800,600 enhanced font 'Sans,10'
set output '/work/runs/dobrany_fit50/figures/calibration_valley.png.tmp-8968'
replot
unset output
