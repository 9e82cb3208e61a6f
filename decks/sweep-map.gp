# sweep-map.gp - a heat map of one figure of `evsim sweep --csv` over motor x battery.
#
#   evsim sweep --motor-kw 4:30:0.5 --battery-kg 200:700:10 --repeat until-empty \
#       --csv sweep.csv
#   gnuplot -e "file='sweep.csv'; key='range_km'; out='range.png'" sweep-map.gp
#
# file: the CSV (default sweep.csv); key: a column of it (default
# endurance_min); out: a PNG to write (default: the terminal gnuplot has).
# Rows that did not run (status failed) and empty figures are left blank.
if (!exists("file")) file = 'sweep.csv'
if (!exists("key")) key = 'endurance_min'

set datafile separator ','
set datafile missing ''
set key off
set xlabel 'motor\_kw (rated motor power, kW)'
set ylabel 'battery\_kg (pack mass, kg)'
set cblabel key noenhanced
set title sprintf('%s over motor x battery (%s)', key, file) noenhanced
set palette defined (0 '#0000ff', 0.35 '#00ffff', 0.5 '#00ff00', 0.75 '#ffff00', 1 '#ff0000')
set view map
set autoscale fix
if (exists("out")) { set terminal pngcairo size 900,700; set output out }

# The status column says whether a design ran; its figures are blank if not.
ok(v) = strcol('status') eq 'ok' ? v : NaN
plot file using 'motor_kw':'battery_kg':(ok(column(key))) with image
