# Written by mtc; re-render with: gnuplot figure_eight_learning.gp (data: figure_eight_learning.csv)
set terminal pngcairo size 900,600 font 'Sans,12'
set output 'figure_eight_learning.png'
set datafile separator ','
set title 'figure_eight: deterministic evaluation during training' noenhanced
set xlabel 'env steps' noenhanced
set ylabel 'worst setting''s metric / all-HV''s' noenhanced
set grid
set key below
set style fill transparent solid 0.2 noborder
plot 'figure_eight_learning.csv' every ::1 using 3:($1==0 ? $5 : 1/0):6 with filledcurves lc rgb '#d62728' notitle, \
     'figure_eight_learning.csv' every ::1 using 3:($1==0 ? $4 : 1/0) with linespoints lw 2 pt 7 lc rgb '#d62728' title 'image (mean of 3 seeds, band min..max)' noenhanced, \
     'figure_eight_learning.csv' every ::1 using 3:($1==1 ? $5 : 1/0):6 with filledcurves lc rgb '#1f77b4' notitle, \
     'figure_eight_learning.csv' every ::1 using 3:($1==1 ? $4 : 1/0) with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'precise (mean of 3 seeds, band min..max)' noenhanced, \
     'figure_eight_learning.csv' every ::1 using 3:($1==2 ? $4 : 1/0) with lines lw 2 dt 2 lc rgb '#555555' title 'all-HV' noenhanced
