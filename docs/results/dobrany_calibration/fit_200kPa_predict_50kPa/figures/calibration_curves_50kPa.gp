# regenerate with: gnuplot calibration_curves_50kPa.gp (writes calibration_curves_50kPa.svg and calibration_curves_50kPa.png)
set terminal svg size 640,480 enhanced font 'Sans,11' background '#ffffff'
set output '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.svg.tmp-13895'
calib_svg = GPVAL_OUTPUT
set terminal svg size 640,720 enhanced font 'Sans,11' background '#ffffff'
set output calib_svg
set multiplot layout 2,1
set grid
set xlabel 'axial strain {/Symbol e}_a (%)'
set key bottom right
set ylabel 'q/{/Symbol s}_3'
set title '50 kPa'
plot '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.dat' index 0 using ($1*100):2 with points pt 7 ps 0.5 lc rgb '#000000' title 'recorded', '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.dat' index 1 using ($1*100):2 with lines lw 2 title 'simulated, seed 1'
unset title
set key bottom left
set ylabel 'volumetric strain {/Symbol e}_v (%), contraction +'
plot '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.dat' index 0 using ($1*100):($3*100) with points pt 7 ps 0.5 lc rgb '#000000' title 'recorded', '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.dat' index 1 using ($1*100):($3*100) with lines lw 2 title 'simulated, seed 1'
unset multiplot
unset output
calib_at = strstrt(calib_svg, '.svg.tmp-')
calib_png = calib_at > 0 ? calib_svg[1:calib_at-1] . '.png.tmp-' . calib_svg[calib_at+9:] : '/dev/null'
if (strstrt(GPVAL_TERMINALS, ' pngcairo ') > 0) { set terminal pngcairo size 800,900 enhanced font 'Sans,10' } else { set terminal png size 800,900 enhanced font 'Sans,10' }
set output calib_png
set multiplot layout 2,1
set grid
set xlabel 'axial strain {/Symbol e}_a (%)'
set key bottom right
set ylabel 'q/{/Symbol s}_3'
set title '50 kPa'
plot '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.dat' index 0 using ($1*100):2 with points pt 7 ps 0.5 lc rgb '#000000' title 'recorded', '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.dat' index 1 using ($1*100):2 with lines lw 2 title 'simulated, seed 1'
unset title
set key bottom left
set ylabel 'volumetric strain {/Symbol e}_v (%), contraction +'
plot '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.dat' index 0 using ($1*100):($3*100) with points pt 7 ps 0.5 lc rgb '#000000' title 'recorded', '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.dat' index 1 using ($1*100):($3*100) with lines lw 2 title 'simulated, seed 1'
unset multiplot
unset output
if (calib_at > 0) exit
set terminal pngcairo size 800,600 enhanced font 'Sans,10'
set output '/work/runs/dobrany_fit200/figures/calibration_curves_50kPa.png.tmp-13895'
replot
unset output
