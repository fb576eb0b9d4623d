# Written by mtc; re-render with: gnuplot ring_grid.gp (data: ring_grid.csv)
set terminal pngcairo size 900,600 font 'Sans,12'
set output 'ring_grid.png'
set datafile separator ','
set title 'Ring: mean speed over the last 100 s vs density (Fig. 3 left)' noenhanced
set xlabel 'density (veh/km)' noenhanced
set ylabel 'mean speed (m/s)' noenhanced
set grid
set key top right
set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05
plot 'ring_grid.csv' every ::1 using 1:2:3 with yerrorlines lw 2 lc rgb '#555555' pt 5 dt 2 title 'all-HV' noenhanced, \
     'ring_grid.csv' every ::1 using 1:4:5 with yerrorlines lw 2 lc rgb '#d62728' pt 7 title 'image (3 seeds)' noenhanced, \
     'ring_grid.csv' every ::1 using 1:6:7 with yerrorlines lw 2 lc rgb '#1f77b4' pt 9 title 'precise (3 seeds)' noenhanced, \
     'ring_grid.csv' every ::1 using 1:8:9 with yerrorlines lw 2 lc rgb '#2ca02c' pt 11 title 'position (3 seeds)' noenhanced
