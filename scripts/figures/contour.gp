# One efficiency contour with a torque limit and up to two sets of operating
# points. Set before `load "contour.gp"`:
#   grid    grid CSV (rpm,Nm,efficiency; NaN outside the machine's range)
#   bound   limit CSV (rpm,max_Nm[,min_Nm]);  has_min: 1 if it has min_Nm
#   levels  contour levels, comma-separated (a string)
#   png, ttl, yl     output file, title, torque-axis label
#   pts1, lab1, pts2, lab2  run-trace CSVs and their keys ("" for none)
#   xcol, ycol, oncol   trace columns of pts2: speed (rad/s), torque, and the
#                       column that must be > 0 for a step to be drawn
#   x1col, y1col, on1col  the same for pts1 (the default variants are
#                       compositions of parts: their columns are "<part>.<signal>")
# The CSV inputs are read into whitespace datablocks first, because the
# contour table gnuplot writes is whitespace-separated and one plot command
# reads every input with the same separator.
set datafile separator comma
set contour base
eval "set cntrparam levels discrete ".levels
unset surface
set view map
set table $contours
splot grid using "rpm":"Nm":"efficiency" with lines
unset table
unset contour
set surface
set table $limit
if (has_min) { plot bound using 1:2:3 with table } else { plot bound using 1:2 with table }
unset table
undefine $p1 $p2
if (strlen(pts1) > 0) {
  set table $p1
  plot pts1 using (column(x1col) * 30 / pi):(column(on1col) > 0 && (has_min || column(y1col) > 0) ? column(y1col) : NaN) with table
  unset table
}
if (strlen(pts2) > 0) {
  set table $p2
  plot pts2 using (column(xcol) * 30 / pi):(column(oncol) > 0 && (has_min || column(ycol) > 0) ? column(ycol) : NaN) with table
  unset table
}
set datafile separator whitespace

set output png
set title ttl
set xlabel "speed (rpm)"
set ylabel yl
set cblabel "efficiency"
set key bottom right box opaque
# Engines: brake torque >= 0 only (the map has no motoring region to contour).
if (has_min) { set yrange [*:*] } else { set yrange [0:*] }
cmd = 'plot $contours using 1:2:3 with lines lw 1.6 lc palette notitle, ' . \
      '$contours using 1:2:(sprintf("%.2f", $3)) every 50::25 with labels font ",8" tc rgb "#222222" notitle, ' . \
      '$limit using 1:2 with lines lw 2.5 lc rgb "black" title "torque limit"'
if (has_min) { cmd = cmd . ', $limit using 1:3 with lines lw 2.5 lc rgb "black" notitle' }
if (strlen(pts1) > 0) { cmd = cmd . ', $p1 using 1:2 with points pt 7 ps 0.45 lc rgb "#1a9641" title lab1' }
if (strlen(pts2) > 0) { cmd = cmd . ', $p2 using 1:2 with points pt 1 ps 0.7 lc rgb "#7b3294" title lab2' }
eval cmd
unset title
unset output
set yrange [*:*]
