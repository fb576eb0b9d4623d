# Time-space diagram written by mtc; re-render with: gnuplot time_space.gp
set terminal pngcairo size 1000,500 font 'Sans,11'
set output 'time_space.png'
set datafile separator ','
set title 'ring image policy: time-space diagram of rollout 0 (232 m loop)' noenhanced
set xlabel 'time (s)'
set ylabel 'position (m)'
set cblabel 'speed (m/s)'
set yrange [0:232.4]
set cbrange [0:8.0]
set palette defined (0 '#b2182b', 0.35 '#ef8a62', 0.6 '#fddb6d', 1 '#1a9850')
set key off
set arrow from 300.0, graph 0 to 300.0, graph 1 nohead dt 2 lw 2 lc rgb 'black'
set label 'end of warm-up' at 300.0, graph 0.96 left offset 0.5,0 front tc rgb 'black' boxed
set style textbox opaque noborder
plot 'time_space.csv' every ::1 using 1:2:3 with points pt 7 ps 0.35 lc palette
