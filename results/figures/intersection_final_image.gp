# Network picture written by mtc; re-render with: gnuplot intersection_final_image.gp
set terminal pngcairo size 1400,1000 font 'Sans,11'
set output 'intersection_final_image.png'
set title 'Intersection, image policy, end of the episode (E/W vehicles stopped: 0)' noenhanced
set size ratio -1
set key off
set xlabel 'x (m)'
set ylabel 'y (m)'
set style fill solid 1.0 noborder
plot 'intersection_final_image.dat' index 0 with filledcurves closed fc rgb 'black', \
     '' index 1 with filledcurves closed fc rgb '#00ffff', \
     '' index 2 with filledcurves closed fc rgb '#ff0000'
