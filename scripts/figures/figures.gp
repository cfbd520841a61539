# Every figure of docs/validation.md. Run as
#   gnuplot -e "data='DIR'; out='docs/figures'" scripts/figures/figures.gp
# where DIR holds what `validation_report --figure-data DIR` wrote.
here = "scripts/figures/"
set terminal pngcairo size 960,600 font "DejaVu Sans,11" noenhanced
set datafile missing "NaN"
set grid lc rgb "#dddddd"
set palette defined (0 "#2c7bb6", 0.5 "#fdae61", 1 "#d7191c")
d(name) = data . "/" . name
o(name) = out . "/" . name

# --- Drive cycles: wheel power and acceleration against speed (figs 1.2.1, 1.2.2)
set datafile separator comma
set key top left Left reverse box opaque
set output o("fig_1_2_1_wheel_power.png")
set title "Wheel power against speed (2000 kg, Cd 0.30, 2.05 m², μ 0.007)"
set xlabel "speed (mph)"; set ylabel "power at the wheels (kW)"
plot d("road_load_udds.csv") using "speed_mph":"wheel_kW" with points pt 7 ps 0.4 lc rgb "#1f77b4" title "FTP (UDDS)", \
     d("road_load_hwfet.csv") using "speed_mph":"wheel_kW" with points pt 5 ps 0.4 lc rgb "#ff7f0e" title "HWFET", \
     d("road_load_us06.csv") using "speed_mph":"wheel_kW" with points pt 9 ps 0.5 lc rgb "#2ca02c" title "US06"
set output o("fig_1_2_2_acceleration.png")
set title "Acceleration against speed (five-point difference)"
set ylabel "acceleration (mph/s)"
plot d("road_load_udds.csv") using "speed_mph":"accel_mph_per_s" with points pt 7 ps 0.4 lc rgb "#1f77b4" title "FTP (UDDS)", \
     d("road_load_hwfet.csv") using "speed_mph":"accel_mph_per_s" with points pt 5 ps 0.4 lc rgb "#ff7f0e" title "HWFET", \
     d("road_load_us06.csv") using "speed_mph":"accel_mph_per_s" with points pt 9 ps 0.5 lc rgb "#2ca02c" title "US06"

# --- Speed traces (figs 3.1.1.1-3.1.1.4)
unset key
set xlabel "time (s)"; set ylabel "speed (mph)"
trace(name, num, ttl) = sprintf('set output o("fig_%s_%s.png"); set title "%s speed trace"; plot d("trace_%s.csv") using "time_s":"speed_mph" with lines lw 1.5 lc rgb "#1f77b4"', num, name, ttl, name)
eval trace("udds", "3_1_1_1", "FUDS (UDDS)")
eval trace("hwfet", "3_1_1_2", "HWFET")
eval trace("us06", "3_1_1_3", "US06")
eval trace("jp1015", "3_1_1_4", "Japanese 10-15 mode")

# --- Map efficiency contours (figs 3.3.1.1-3.3.1.3, 3.3.2.1)
engine_levels = "0.05,0.1,0.15,0.2,0.25,0.28,0.3,0.32,0.34,0.36,0.38,0.4"
motor_levels = "0.6,0.7,0.75,0.8,0.85,0.88,0.9,0.92,0.94"
yl = "engine torque (N·m)"
has_min = 0
pts1 = ""; pts2 = ""; lab1 = ""; lab2 = ""
xcol = "engine_rad_s"; ycol = "engine_Nm"; oncol = "fuel_W"
engine(tag, num, ttl) = sprintf('grid = d("engine_%s.grid"); bound = d("engine_%s_wot.csv"); levels = engine_levels; png = o("fig_%s.png"); ttl = "%s"; load here."contour.gp"', tag, tag, num, ttl)
eval engine("si_1p6", "3_3_1_1_engine_si_1p6", "Spark ignition: Saturn 1.9 L DOHC map scaled to 1.6 L, efficiency")
eval engine("ci_1p9", "3_3_1_2_engine_ci_1p9", "Compression ignition: VW 1.9 L TDI, efficiency")
eval engine("prius_1p5", "3_3_1_3_engine_prius_1p5", "Atkinson cycle: Prius (Japan) 1.5 L, efficiency")

yl = "motor torque (N·m)"
has_min = 1
grid = d("motor_sr218n.grid"); bound = d("motor_sr218n_envelope.csv"); levels = motor_levels
png = o("fig_3_3_2_1_motor_sr218n.png"); ttl = "UQM SR218N motor and controller, efficiency"
load here."contour.gp"

# --- Operating points over the contours (figs 4.1.1, 4.1.2, 4.2.2, 4.2.3, 4.3.2, 4.4.1)
has_min = 0
yl = "engine torque (N·m)"
xcol = "engine_rad_s"; ycol = "engine_Nm"; oncol = "fuel_W"
x1col = "engine.speed_rad_s"; y1col = "engine.torque_Nm"; on1col = "engine.fuel_W"
lab1 = "hevsim default"; lab2 = "hevsim thesis"
ops(tag, num, vehicle, ttl) = sprintf('grid = d("engine_%s.grid"); bound = d("engine_%s_wot.csv"); levels = engine_levels; pts1 = d("%s_hwfet_default.csv"); pts2 = d("%s_hwfet_thesis.csv"); png = o("fig_%s.png"); ttl = "%s"; load here."contour.gp"', tag, tag, vehicle, vehicle, num, ttl)
eval ops("ci_1p9", "4_1_1_passat_hwfet_engine", "vw_passat_1996", "1996 VW Passat TDI, HWFET: engine operating points")
eval ops("si_3p4", "4_1_2_lumina_hwfet_engine", "chevrolet_lumina_1996", "1996 Chevrolet Lumina 3.4 L, HWFET: engine operating points")
x1col = "genset.engine_rad_s"; y1col = "genset.engine_Nm"; on1col = "genset.fuel_W"
eval ops("si_1p6", "4_2_2_futurecar97_hwfet_engine", "wvu_futurecar_1997", "1997 WVU FutureCar (series), HWFET: engine operating points")
xcol = "shaft_rad_s"  # the parallel car's engine turns with the clutch shaft
x1col = "engine.engine_rad_s"; y1col = "engine.engine_Nm"; on1col = "engine.fuel_W"
eval ops("si_1p6", "4_3_2_futurecar98_hwfet_engine", "wvu_futurecar_1998", "1998 WVU FutureCar (parallel), HWFET: engine operating points")
xcol = "engine_rad_s"
x1col = xcol; y1col = ycol; on1col = oncol
grid = d("engine_si_1p5.grid"); bound = d("engine_si_1p5_wot.csv"); levels = engine_levels
pts1 = d("toyota_prius_1997_hwfet_thesis.csv"); lab1 = "hevsim thesis"; pts2 = ""
x1col = xcol; y1col = ycol; on1col = oncol
png = o("fig_4_4_1_prius_hwfet_engine.png"); ttl = "Toyota Prius, thesis configuration (Saturn map at 1.5 L), HWFET: engine operating points"
load here."contour.gp"
grid = d("engine_prius_1p5.grid"); bound = d("engine_prius_1p5_wot.csv")
pts1 = d("toyota_prius_1997_measured_hwfet_default.csv"); lab1 = "hevsim default"
x1col = "split.engine_rad_s"; y1col = "split.engine_Nm"; on1col = "split.fuel_W"
png = o("fig_4_4_1b_prius_measured_hwfet_engine.png"); ttl = "Toyota Prius, measured parts, HWFET: engine operating points"
load here."contour.gp"

yl = "motor torque (N·m)"
has_min = 1
xcol = "motor_rad_s"; ycol = "motor_Nm"; oncol = "speed_mps"
x1col = "motor.speed_rad_s"; y1col = "motor.torque_Nm"; on1col = "speed_mps"
grid = d("motor_sr218n.grid"); bound = d("motor_sr218n_envelope.csv"); levels = motor_levels
pts1 = d("wvu_futurecar_1997_hwfet_default.csv"); lab1 = "hevsim default"
pts2 = d("wvu_futurecar_1997_hwfet_thesis.csv"); lab2 = "hevsim thesis"
png = o("fig_4_2_3_futurecar97_hwfet_motor.png"); ttl = "1997 WVU FutureCar, HWFET: motor operating points"
load here."contour.gp"

# --- Thesis pack against power out (figs 3.3.4.4-3.3.4.6)
set datafile separator comma
set key top right Left reverse box opaque
set xlabel "power out of the pack (kW; < 0 charging)"
pack(col, yl, num, ttl) = sprintf('set output o("fig_%s.png"); set title "%s"; set ylabel "%s"; plot d("battery_soc100.csv") using "power_out_kW":"%s" with lines lw 2 title "100 %% SoC", d("battery_soc60.csv") using "power_out_kW":"%s" with lines lw 2 title "60 %% SoC", d("battery_soc20.csv") using "power_out_kW":"%s" with lines lw 2 title "20 %% SoC"', num, ttl, yl, col, col, col)
eval pack("efficiency_pct", "efficiency (%)", "3_3_4_4_battery_efficiency", "Thesis pack (324 V, 13 Ah, 0.52 Ω): efficiency")
set key bottom right
eval pack("current_A", "current out of the pack (A)", "3_3_4_5_battery_current", "Thesis pack: current")
set key top right
eval pack("terminal_V", "terminal voltage (V)", "3_3_4_6_battery_voltage", "Thesis pack: terminal voltage")

# --- Net battery energy, SoC and engine power against time (figs 4.2.1, 4.3.1)
# Net energy out of the pack: the running sum of battery_W · 1 s, in kWh.
set key top left Left reverse box opaque
set xlabel "time (s)"
set ylabel "net energy out of the pack (kWh); engine power / 100 kW"
set y2label "state of charge (%)"
set y2tics
set ytics nomirror
# The default trace's columns: pack power, engine power and SoC (named by part in a composition).
energy(vehicle, num, ttl, bcol, ecol, scol) = sprintf('set output o("fig_%s.png"); set title "%s"; e = 0; plot d("%s_hwfet_default.csv") using "time_s":(e = e + column("%s") / 3.6e6) with lines lw 2 title "net pack energy (default)", "" using "time_s":(column("%s") / 1e5) with lines lc rgb "#999999" title "engine power (default)", "" using "time_s":(100 * column("%s")) axes x1y2 with lines lw 2 dt 2 title "SoC (default)", d("%s_hwfet_thesis.csv") using "time_s":(100 * column("soc")) axes x1y2 with lines lw 2 dt 3 title "SoC (thesis)"', num, ttl, vehicle, bcol, ecol, scol, vehicle)
eval energy("wvu_futurecar_1997", "4_2_1_futurecar97_hwfet_energy", "1997 WVU FutureCar (series), HWFET", "battery.terminal_W", "genset.engine_W", "battery.soc")
eval energy("wvu_futurecar_1998", "4_3_1_futurecar98_hwfet_energy", "1998 WVU FutureCar (parallel), HWFET", "battery.terminal_W", "engine.engine_W", "battery.soc")

# --- Prius component power and speed against time (figs 4.4.2, 4.4.3)
prius = d("toyota_prius_1997_hwfet_thesis.csv")
set output o("fig_4_4_2_prius_hwfet_power.png")
set title "Toyota Prius, thesis configuration, HWFET: component power"
set ylabel "power (kW; motor and alternator: electrical, > 0 drawn from the bus)"
set y2label "speed (mph)"
plot prius using "time_s":(column("engine_W") / 1000) with lines lw 1.5 title "engine", \
     "" using "time_s":(column("mg2_elec_W") / 1000) with lines lw 1.5 title "motor (MG2)", \
     "" using "time_s":(column("mg1_elec_W") / 1000) with lines lw 1.5 title "alternator (MG1)", \
     "" using "time_s":(column("speed_mps") / 0.44704) axes x1y2 with lines lw 1.5 lc rgb "black" dt 2 title "vehicle speed"
set output o("fig_4_4_3_prius_hwfet_speed.png")
set title "Toyota Prius, thesis configuration, HWFET: component speeds"
set ylabel "speed (rpm)"
plot prius using "time_s":(column("engine_rad_s") * 30 / pi) with lines lw 1.5 title "engine (carrier)", \
     "" using "time_s":(column("mg2_rad_s") * 30 / pi) with lines lw 1.5 title "motor (MG2, ring)", \
     "" using "time_s":(column("mg1_rad_s") * 30 / pi) with lines lw 1.5 title "alternator (MG1, sun)", \
     "" using "time_s":(column("speed_mps") / 0.44704) axes x1y2 with lines lw 1.5 lc rgb "black" dt 2 title "vehicle speed"

# --- Optimal energy management: the measured Prius on the HWFET under its rule, ECMS and DP (figs 16.1, 16.2)
unset y2label; unset y2tics; set ytics mirror
set key top right Left reverse box opaque
set output o("fig_16_1_prius_hwfet_soc.png")
set title "Toyota Prius, measured parts, HWFET: state of charge under each manager"
set xlabel "time (s)"; set ylabel "state of charge"
mp = "toyota_prius_1997_measured_hwfet_default"
plot d(mp.".csv") using "time_s":"battery.soc" with lines lw 1.5 title "rule (best-efficiency line)", \
     d(mp."_ECMS.csv") using "time_s":"battery.soc" with lines lw 1.5 title "ECMS", \
     d(mp."_DP.csv") using "time_s":"battery.soc" with lines lw 2 title "dynamic programming"
has_min = 0
yl = "engine torque (N·m)"
grid = d("engine_prius_1p5.grid"); bound = d("engine_prius_1p5_wot.csv"); levels = engine_levels
pts1 = d(mp."_ECMS.csv"); lab1 = "ECMS"
x1col = "split.engine_rad_s"; y1col = "split.engine_Nm"; on1col = "split.fuel_W"
pts2 = d(mp."_DP.csv"); lab2 = "dynamic programming"
xcol = "split.engine_rad_s"; ycol = "split.engine_Nm"; oncol = "split.fuel_W"
png = o("fig_16_2_prius_hwfet_engine_ecms_dp.png"); ttl = "Toyota Prius, measured parts, HWFET: engine operating points under ECMS and DP"
load here."contour.gp"
set datafile separator comma
set ytics nomirror

# --- EPA test car list: predicted against measured, and the errors by group (figs 14.1, 14.2)
cars = d("test_cars.csv")
unset y2label; unset y2tics
set key top left Left reverse box opaque
set output o("fig_14_1_test_cars_predicted.png")
set title "EPA test car list 2022: predicted against measured fuel economy"
set xlabel "measured (mpg, unadjusted)"; set ylabel "predicted (mpg)"
set xrange [0:80]; set yrange [0:80]
plot cars using "measured_ftp":"predicted_ftp" with points pt 7 ps 0.5 lc rgb "#1f77b4" title "FTP-75", \
     cars using "measured_hwy":"predicted_hwy" with points pt 5 ps 0.5 lc rgb "#ff7f0e" title "HWFET", \
     x with lines lc rgb "black" dt 2 title "predicted = measured"
set autoscale x; set autoscale y
set output o("fig_14_2_test_cars_errors.png")
set multiplot layout 1,2 title "EPA test car list 2022: prediction error by group (2 % bins)"
bin(e) = 2.0 * floor(e / 2.0) + 1.0
set xrange [-40:40]; set yrange [0:*]
set xlabel "error (%)"; set ylabel "configurations"
set style fill transparent solid 0.5 noborder
ng = 3
grp(i) = i == 1 ? "diesel" : (i == 2 ? "gasoline (boosted)" : "gasoline (naturally aspirated)")
set title "FTP-75"
plot for [i=1:ng] cars using (strcol("group") eq grp(i) ? bin(column("error_ftp_pct")) : NaN):(1.0) \
     smooth frequency with boxes title grp(i)
set title "HWFET"
plot for [i=1:ng] cars using (strcol("group") eq grp(i) ? bin(column("error_hwy_pct")) : NaN):(1.0) \
     smooth frequency with boxes title grp(i)
unset multiplot
unset output
