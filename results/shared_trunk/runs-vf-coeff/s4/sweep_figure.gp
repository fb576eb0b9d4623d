# Written by mtc; re-render with: gnuplot sweep_figure.gp (data: sweep_figure.csv)
set terminal pngcairo size 900,600 font 'Sans,12'
set output 'sweep_figure.png'
set datafile separator ','
set title 'Ring: mean speed over the last 100 s vs density (Fig. 3 left)' noenhanced
set xlabel 'density (veh/km)' noenhanced
set ylabel 'mean speed (m/s)' noenhanced
set grid
set key top right
set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05
plot 'sweep_figure.csv' every ::1 using 1:2:3 with yerrorlines lw 2 lc rgb '#555555' pt 5 dt 2 title 'all-HV' noenhanced, \
     'sweep_figure.csv' every ::1 using 1:4:5 with yerrorlines lw 2 lc rgb '#d62728' pt 7 title 'image' noenhanced
