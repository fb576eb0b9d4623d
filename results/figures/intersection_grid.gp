# Written by mtc; re-render with: gnuplot intersection_grid.gp (data: intersection_grid.csv)
set terminal pngcairo size 1150,600 font 'Sans,12'
set output 'intersection_grid.png'
set datafile separator ','
set title 'Intersection: mean speed over the episode' noenhanced
set ylabel 'mean speed (m/s)' noenhanced
set style data histogram
set style histogram errorbars gap 2 lw 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set grid ytics
set key outside right top
set yrange [0:*]
set xtics noenhanced
plot 'intersection_grid.csv' every ::1 using 2:3:xtic(1) lc rgb '#555555' title 'all-HV' noenhanced, \
     'intersection_grid.csv' every ::1 using 4:5 lc rgb '#d62728' title 'image (3 seeds)' noenhanced, \
     'intersection_grid.csv' every ::1 using 6:7 lc rgb '#1f77b4' title 'precise (3 seeds)' noenhanced, \
     'intersection_grid.csv' every ::1 using 8:9 lc rgb '#bbbbbb' title 'paper all-HV' noenhanced, \
     'intersection_grid.csv' every ::1 using 10:11 lc rgb '#f4a6a6' title 'paper image' noenhanced, \
     'intersection_grid.csv' every ::1 using 12:13 lc rgb '#a6c8e8' title 'paper precise' noenhanced
