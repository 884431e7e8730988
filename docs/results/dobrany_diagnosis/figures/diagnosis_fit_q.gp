# regenerate in this folder with: gnuplot diagnosis_fit_q.gp
set terminal svg size 640,480 enhanced font 'Sans,11' background '#ffffff'
set output 'diagnosis_fit_q.svg'
reset
set grid
set xrange [0:*]
set key noenhanced font ',9'
set xlabel 'axial strain {/Symbol e}_a (%)'
set key bottom right
set ylabel 'q / {/Symbol s}_3'
plot 'diagnosis_fit_q.dat' index 0 using 1:2 with points pt 7 ps 0.5 lc rgb '#1f77b4' title '50 kPa, recorded', \
     'diagnosis_fit_q.dat' index 1 using 1:2 with lines lw 2 dt 2 lc rgb '#1f77b4' title '50 kPa, before', \
     'diagnosis_fit_q.dat' index 2 using 1:2 with lines lw 2 dt 1 lc rgb '#1f77b4' title '50 kPa, best partial: cohesion', \
     'diagnosis_fit_q.dat' index 3 using 1:2 with points pt 7 ps 0.5 lc rgb '#d62728' title '200 kPa, recorded', \
     'diagnosis_fit_q.dat' index 4 using 1:2 with lines lw 2 dt 2 lc rgb '#d62728' title '200 kPa, before', \
     'diagnosis_fit_q.dat' index 5 using 1:2 with lines lw 2 dt 1 lc rgb '#d62728' title '200 kPa, best partial: cohesion'
unset output
set terminal pngcairo size 800,600 enhanced font 'Sans,10'
set output 'diagnosis_fit_q.png'
reset
set grid
set xrange [0:*]
set key noenhanced font ',9'
set xlabel 'axial strain {/Symbol e}_a (%)'
set key bottom right
set ylabel 'q / {/Symbol s}_3'
plot 'diagnosis_fit_q.dat' index 0 using 1:2 with points pt 7 ps 0.5 lc rgb '#1f77b4' title '50 kPa, recorded', \
     'diagnosis_fit_q.dat' index 1 using 1:2 with lines lw 2 dt 2 lc rgb '#1f77b4' title '50 kPa, before', \
     'diagnosis_fit_q.dat' index 2 using 1:2 with lines lw 2 dt 1 lc rgb '#1f77b4' title '50 kPa, best partial: cohesion', \
     'diagnosis_fit_q.dat' index 3 using 1:2 with points pt 7 ps 0.5 lc rgb '#d62728' title '200 kPa, recorded', \
     'diagnosis_fit_q.dat' index 4 using 1:2 with lines lw 2 dt 2 lc rgb '#d62728' title '200 kPa, before', \
     'diagnosis_fit_q.dat' index 5 using 1:2 with lines lw 2 dt 1 lc rgb '#d62728' title '200 kPa, best partial: cohesion'
unset output
set terminal pdfcairo size 3.40in,2.55in enhanced font 'Sans,8' linewidth 1
set output 'diagnosis_fit_q.pdf'
reset
set grid
set xrange [0:*]
set key noenhanced font ',9'
set xlabel 'axial strain {/Symbol e}_a (%)'
set key bottom right
set ylabel 'q / {/Symbol s}_3'
plot 'diagnosis_fit_q.dat' index 0 using 1:2 with points pt 7 ps 0.5 lc rgb '#1f77b4' title '50 kPa, recorded', \
     'diagnosis_fit_q.dat' index 1 using 1:2 with lines lw 2 dt 2 lc rgb '#1f77b4' title '50 kPa, before', \
     'diagnosis_fit_q.dat' index 2 using 1:2 with lines lw 2 dt 1 lc rgb '#1f77b4' title '50 kPa, best partial: cohesion', \
     'diagnosis_fit_q.dat' index 3 using 1:2 with points pt 7 ps 0.5 lc rgb '#d62728' title '200 kPa, recorded', \
     'diagnosis_fit_q.dat' index 4 using 1:2 with lines lw 2 dt 2 lc rgb '#d62728' title '200 kPa, before', \
     'diagnosis_fit_q.dat' index 5 using 1:2 with lines lw 2 dt 1 lc rgb '#d62728' title '200 kPa, best partial: cohesion'
unset output
