# Written by mtc; re-render with: gnuplot merge_grid.gp (data: merge_grid.csv)
set terminal pngcairo size 1150,600 font 'Sans,12'
set output 'merge_grid.png'
set datafile separator ','
set title 'Merge: mean speed over the rollout per inflow pair (Fig. 4 right)' noenhanced
set ylabel 'mean speed (m/s)' noenhanced
set style data histogram
set style histogram errorbars gap 2 lw 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set grid ytics
set key outside right top
set yrange [0:*]
set xtics noenhanced
plot 'merge_grid.csv' every ::1 using 2:3:xtic(1) lc rgb '#555555' title 'all-HV' noenhanced, \
     'merge_grid.csv' every ::1 using 4:5 lc rgb '#d62728' title 'image (3 seeds)' noenhanced, \
     'merge_grid.csv' every ::1 using 6:7 lc rgb '#1f77b4' title 'precise (3 seeds)' noenhanced
