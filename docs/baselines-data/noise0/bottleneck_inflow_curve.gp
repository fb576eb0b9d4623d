# Outflow vs inflow of the all-HV bottleneck; re-render: gnuplot bottleneck_inflow_curve.gp
set terminal pngcairo size 800,500 font 'Sans,11'
set output 'bottleneck_inflow_curve.png'
set datafile separator ','
set title 'Bottleneck, all HVs: outflow over the last 500 s' noenhanced
set xlabel 'inflow (veh/h)'
set ylabel 'outflow (veh/h)'
set key top left
set grid
plot 'bottleneck_inflow_curve.csv' every ::1 using 1:2:3 with yerrorlines lw 2 pt 7 title 'mtc (mean ± std over seeds)', x with lines dt 2 lc 'gray' title 'outflow = inflow'
