#pragma once
// Data behind the validation report's figures: drive traces, road load,
// efficiency grids of the maps the vehicles use, thesis-pack curves and the
// cycle-statistics table. CSV files with a header row (the same form as the
// run traces) that the gnuplot scripts in scripts/figures/ read; the per-step operating points come from
// the traces that report::run_into writes (report::trace_dir()).
#include "common/report.hpp"

#include <hevsim/core/cycle_stats.hpp>

#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace figures {

using namespace hevsim;

/// Opens `dir/name` for writing, with a fixed number format so the files
/// (and the figures drawn from them) are the same on every run.
inline std::ofstream open(const std::string& dir, const std::string& name) {
  std::ofstream f(dir + "/" + name);
  if (!f) throw data_error(detail::concat("figures: cannot write '", dir, "/", name, "'"));
  f.precision(6);
  return f;
}

/// "NaN" is what gnuplot reads as a missing point (set datafile missing NaN).
inline void put(std::ostream& os, double v) {
  if (std::isfinite(v)) os << v;
  else os << "NaN";
}

/// The cycles of thesis figures 3.1.1.1–3.1.1.4 and Table 3.1.1.1, with the
/// thesis's names: FUDS/FTP is the UDDS, HWFET, US06, Japan 10-15.
inline std::vector<std::pair<std::string, drive_cycle>> statistics_cycles() {
  return {{"FTP (UDDS)", report::cycle("udds")},
          {"HWFET", report::cycle("hwfet")},
          {"US06", report::cycle("us06")},
          {"10-15", report::cycle("jp1015")}};
}

/// Speed traces: one file a cycle, time (s) and speed (mph).
inline void write_speed_traces(const std::string& dir) {
  for (const auto& [label, c] : statistics_cycles()) {
    auto f = open(dir, "trace_" + c.name + ".csv");
    f << "time_s,speed_mph\n";
    for (std::size_t k = 0; k < c.size(); ++k)
      f << c.dt_s * static_cast<double>(k) << ',' << c.speed_mps[k] / units::mph << '\n';
  }
}

/// Thesis figs 1.2.1 and 1.2.2: wheel power and acceleration of every second
/// of FTP, HWFET and US06 for the thesis's example car (2000 kg, Cd 0.30,
/// 2.05 m², μ 0.007). Columns: speed_mph,wheel_kW,accel_mph_per_s.
inline void write_road_load_scatter(const std::string& dir) {
  vehicle_body b;
  b.mass_kg = 2000.0;
  b.drag_coefficient = 0.30;
  b.frontal_area_m2 = 2.05;
  b.rolling_coefficient = 0.007;
  b.validate();
  for (const char* name : {"udds", "hwfet", "us06"}) {
    const drive_cycle c = report::cycle(name);
    auto f = open(dir, std::string("road_load_") + name + ".csv");
    f << "speed_mph,wheel_kW,accel_mph_per_s\n";
    for (std::size_t k = 0; k < c.size(); ++k) {
      const road_demand d = road_load<five_point_acceleration>(b, c, k);
      f << d.speed_mps / units::mph << ',' << d.wheel_W() / 1000.0 << ',' << d.accel_mps2 / units::mph << '\n';
    }
  }
}

/// Engine efficiency on a fine grid (bilinear on the map, as the default
/// variant sees it), NaN above the full-load curve; and the full-load curve.
/// Files: engine_<tag>.grid (rpm,Nm,efficiency; one block a speed, blank
/// line between, as gnuplot reads a grid) and engine_<tag>_wot.csv (rpm,max_Nm).
inline void write_engine_map(const std::string& dir, const std::string& tag, const engine_map_data& data) {
  const map_engine<linear_interp> e(data, {800.0 * units::rpm});
  const double w0 = data.speed_rad_s[0], w1 = e.max_speed();
  const double t1 = data.max_torque_Nm.maxCoeff() * 1.05;
  constexpr int n = 80;
  auto g = open(dir, "engine_" + tag + ".grid");
  g << "rpm,Nm,efficiency\n";
  for (int i = 0; i <= n; ++i) {
    const double w = w0 + (w1 - w0) * i / n;
    for (int j = 1; j <= n; ++j) {
      const double t = t1 * j / n;
      g << units::to_rpm(w) << ',' << t << ',';
      put(g, t <= e.max_torque(w) ? e.efficiency(w, t) : std::nan(""));
      g << '\n';
    }
    g << '\n';
  }
  auto wot = open(dir, "engine_" + tag + "_wot.csv");
  wot << "rpm,max_Nm\n";
  for (int i = 0; i <= 4 * n; ++i) {
    const double w = w0 + (w1 - w0) * i / (4 * n);
    wot << units::to_rpm(w) << ',' << e.max_torque(w) << '\n';
  }
}

/// Motor-and-controller efficiency over both quadrants, NaN outside the
/// torque envelope; and the envelope. Files: motor_<tag>.grid
/// (rpm,Nm,efficiency) and motor_<tag>_envelope.csv (rpm,max_Nm,min_Nm).
inline void write_motor_map(const std::string& dir, const std::string& tag, const map_motor& m) {
  const double w1 = m.max_speed();
  const double t1 = m.data().max_torque_Nm.maxCoeff() * m.data().overtorque_factor * 1.05;
  constexpr int n = 80;
  auto g = open(dir, "motor_" + tag + ".grid");
  g << "rpm,Nm,efficiency\n";
  for (int i = 1; i <= n; ++i) {
    const double w = w1 * i / n;
    for (int j = -n; j <= n; ++j) {
      if (j == 0) continue;
      const double t = t1 * j / n;
      const bool inside = t <= m.max_torque(w) && t >= m.min_torque(w);
      g << units::to_rpm(w) << ',' << t << ',';
      put(g, inside ? m.run(w, t).efficiency : std::nan(""));
      g << '\n';
    }
    g << '\n';
  }
  auto env = open(dir, "motor_" + tag + "_envelope.csv");
  env << "rpm,max_Nm,min_Nm\n";
  for (int i = 0; i <= 4 * n; ++i) {
    const double w = w1 * i / (4 * n);
    env << units::to_rpm(w) << ',' << m.max_torque(w) << ',' << m.min_torque(w) << '\n';
  }
}

/// Thesis figs 3.3.4.4–3.3.4.6: the thesis pack (324 V, 13 Ah, 0.52 Ω) at
/// 20, 60 and 100 % SoC over terminal power out, −100 to +100 kW, for one
/// 1-s step from that SoC. Power beyond what the pack can deliver or accept
/// (Vc²/4R when discharging) is left out. Files battery_soc<NN>.csv:
/// power_out_kW,efficiency_pct,current_A,terminal_V.
inline void write_battery_curves(const std::string& dir) {
  const thesis_battery pack({324.0, 13.0, 0.52});
  for (int soc_pct : {20, 60, 100}) {
    auto f = open(dir, "battery_soc" + std::to_string(soc_pct) + ".csv");
    f << "power_out_kW,efficiency_pct,current_A,terminal_V\n";
    for (int p = -100; p <= 100; ++p) {
      if (p == 0) continue;
      battery_state s{soc_pct / 100.0};
      const battery_output o = pack.step(s, p * 1000.0, 1.0);
      if (o.power_limited || o.soc_limited) continue;  // outside what the pack can do at this SoC
      // Discharging: terminal out / chemical drawn; charging: chemical stored / terminal in.
      const double eff = p > 0 ? o.terminal_W / o.chemical_W : o.chemical_W / o.terminal_W;
      f << p << ',' << 100.0 * eff << ',' << o.current_A << ',' << o.terminal_V << '\n';
    }
  }
}

/// Every data file the figure scripts read, except the run traces.
inline void write_figure_data(const std::string& dir) {
  write_speed_traces(dir);
  write_road_load_scatter(dir);
  const auto saturn = io::load_engine_map(report::data("maps/advisor_fc_si95_saturn_1p9_dohc.json"));
  write_engine_map(dir, "si_1p6", scale_displacement(saturn, 1.6));
  write_engine_map(dir, "si_3p4", scale_displacement(saturn, 3.4));
  write_engine_map(dir, "si_1p5", scale_displacement(saturn, 1.5));
  write_engine_map(dir, "ci_1p9", io::load_engine_map(report::data("maps/advisor_fc_ci67_vw_1p9_tdi.json")));
  write_engine_map(dir, "prius_1p5", io::load_engine_map(report::data("maps/advisor_fc_prius_jpn_1p5.json")));
  write_motor_map(dir, "sr218n", map_motor(io::load_motor_map(report::data("maps/advisor_mc_pm32ev_uqm_sr218n.json"))));
  write_motor_map(dir, "prius_mg2", map_motor(io::load_motor_map(report::data("maps/advisor_mc_prius_jpn_mg2.json"))));
  write_battery_curves(dir);
}

/// Thesis Table 3.1.1.1 next to the same statistics of the cycles in data/.
inline void print_cycle_statistics(std::ostream& os) {
  struct published_row {
    const char* label;
    double cycle_stats::*field;
    double scale;  // to the table's unit
    double thesis[4];
  };
  const published_row rows[] = {
      {"idling time %", &cycle_stats::idle, 100.0, {15.4, 0.39, 5.49, 17.3}},
      {"accelerating %", &cycle_stats::accelerating, 100.0, {38.2, 32.2, 39.4, 11.7}},
      {"decelerating %", &cycle_stats::decelerating, 100.0, {31.9, 25.3, 36.9, 9.80}},
      {"cruising %", &cycle_stats::cruising, 100.0, {14.5, 42.0, 18.1, 61.1}},
      {"average speed m/s", &cycle_stats::mean_speed_mps, 1.0, {8.98, 21.6, 21.3, 11.89}},
      {"max accel m/s²", &cycle_stats::max_accel_mps2, 1.0, {1.71, 1.48, 3.50, 1.80}},
      {"max decel m/s²", &cycle_stats::max_decel_mps2, 1.0, {1.60, 1.53, 2.94, 1.80}},
      {"max speed m/s", &cycle_stats::max_speed_mps, 1.0, {25.3, 26.8, 35.7, 19.4}},
  };
  const cycle_stats_thresholds t;
  std::vector<std::pair<std::string, cycle_stats>> s;
  for (const auto& [label, c] : statistics_cycles()) s.emplace_back(label, statistics(c, t));
  os << "## Drive cycles (thesis Table 3.1.1.1)\n\n"
     << "Computed from the traces in `data/cycles/` (1 Hz): a sample is *idling* when V < " << t.idle_speed_mps
     << " m/s; otherwise *accelerating* when the backward difference a = (V[k] − V[k−1])/1 s exceeds "
     << t.accel_mps2 << " m/s², *decelerating* when it is below −" << t.accel_mps2
     << " m/s², and *cruising* else. Shares are of all samples; the average speed is over all samples, idle "
        "included. The thesis does not state its definitions or thresholds, so its shares are not expected to "
        "match ours. The maximum speeds agree on all four cycles, and the average speeds and extremes of "
        "acceleration on the FTP, HWFET and US06 within 15 %. The thesis's 10-15 column does not describe "
        "the 10-15 mode: the published cycle averages 22.7 km/h (6.3 m/s) and accelerates at no more than "
        "0.8 m/s², against the thesis's 11.89 m/s and 1.80 m/s², so that column was probably computed from "
        "another trace or with another definition.\n\n"
     << "| | " << s[0].first << " thesis | hevsim | " << s[1].first << " thesis | hevsim | " << s[2].first
     << " thesis | hevsim | " << s[3].first << " thesis | hevsim |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    os << "| " << r.label;
    for (std::size_t k = 0; k < s.size(); ++k)
      os << " | " << report::fmt(r.thesis[k], 2) << " | " << report::fmt(s[k].second.*(r.field) * r.scale, 2);
    os << " |\n";
  }
  os << "| average running speed m/s (idle excluded)";
  for (const auto& [label, st] : s) os << " | – | " << report::fmt(st.mean_running_speed_mps, 2);
  os << " |\n| samples";
  for (const auto& [label, st] : s) os << " | – | " << st.samples;
  os << " |\n\n";
}

/// One figure of the report: its file under docs/figures/ and its caption.
struct figure {
  const char* file;
  const char* caption;
};

/// The figures scripts/figures/figures.gp draws, in report order.
inline const std::vector<figure>& figure_list() {
  static const std::vector<figure> list{
      {"fig_1_2_1_wheel_power.png",
       "Wheel power against speed, every second of FTP (UDDS), HWFET and US06, for the thesis's example "
       "car (2000 kg, Cd 0.30, 2.05 m², μ 0.007; thesis fig. 1.2.1). As in the thesis: the FTP fills the "
       "low-speed fan bounded by its ±1.5 m/s² extremes, the HWFET sits at 40–60 mph within about ±30 "
       "kW, and US06 reaches 70–100 kW; every negative point is braking energy a hybrid could recover."},
      {"fig_1_2_2_acceleration.png",
       "Acceleration against speed, same car and cycles (thesis fig. 1.2.2). As in the thesis, US06 "
       "reaches about 8 mph/s while the FTP stays within ±3.3 mph/s (its plateau is the UDDS's "
       "constant-acceleration segments)."},
      {"fig_3_1_1_1_udds.png",
       "FUDS / UDDS speed trace (thesis fig. 3.1.1.1); the same shape as the thesis's, 1369 s, peak 56.7 "
       "mph."},
      {"fig_3_1_1_2_hwfet.png",
       "HWFET speed trace (thesis fig. 3.1.1.2), 765 s, peak 59.9 mph, as in the thesis."},
      {"fig_3_1_1_3_us06.png",
       "US06 speed trace (thesis fig. 3.1.1.3), 600 s, peak 80.3 mph, as in the thesis."},
      {"fig_3_1_1_4_jp1015.png",
       "Japanese 10-15 mode speed trace (thesis fig. 3.1.1.4): three 10-mode segments and the 15-mode, "
       "peak 70 km/h (43.5 mph), as in the thesis."},
      {"fig_3_3_1_1_engine_si_1p6.png",
       "Efficiency of the spark-ignition map (Saturn 1.9 L DOHC scaled to 1.6 L at constant BMEP, the "
       "FutureCars' engine; thesis fig. 3.3.1.1). Like the thesis's 1.6 L map, the best island lies at "
       "mid speed and high load and efficiency falls towards low torque; but the thesis's contours top "
       "out at 0.29 and this map's at 0.34, one reason the default variant of the FutureCars burns less "
       "than the thesis says."},
      {"fig_3_3_1_2_engine_ci_1p9.png",
       "Efficiency of the compression-ignition map (VW 1.9 L TDI, the Passat's engine; thesis fig. "
       "3.3.1.2). As in the thesis, the diesel reaches 0.40 near full load at 2000–2500 rpm and keeps "
       "0.30 down to about a third of full load."},
      {"fig_3_3_1_3_engine_prius_1p5.png",
       "Efficiency of the Prius (Japan) 1.5 L Atkinson-cycle map. The thesis's fig. 3.3.1.3 is a "
       "natural-gas engine derived from its gasoline map; no public map of it exists, so the measured "
       "Prius engine stands in its place: 0.36–0.38 over a wide band near full load, 1000–4000 rpm."},
      {"fig_3_3_2_1_motor_sr218n.png",
       "Motor and controller efficiency of the UQM SR218N (motoring above zero torque, generating below; "
       "thesis fig. 3.3.2.1 shows the SR218H motoring quadrant). As in the thesis's figure the "
       "efficiency is above 0.90 over most of the mid-speed range and falls steeply below 1000 rpm and "
       "towards zero torque; the band along zero torque is where the fixed losses dominate."},
      {"fig_3_3_4_4_battery_efficiency.png",
       "Thesis pack (324 V, 13 Ah, 0.52 Ω, charge resistance ×2, ×3 above 80 % SoC): efficiency against "
       "power out at 20, 60 and 100 % SoC (thesis fig. 3.3.4.4). The shape is the thesis's: near 100 % "
       "at zero power and falling faster when discharging at low SoC. Unlike the thesis's figure, each "
       "curve ends where the pack reaches its power limit (Vc²/4R, about 45–59 kW here), and at 100 % "
       "SoC the pack accepts no charge, so that curve has no charging half."},
      {"fig_3_3_4_5_battery_current.png",
       "Thesis pack: current against power out (thesis fig. 3.3.4.5): rising faster than linearly "
       "towards Vc/2R (290–340 A, depending on SoC) at the power limit, and about −190 A at 100 kW in, "
       "as in the thesis."},
      {"fig_3_3_4_6_battery_voltage.png",
       "Thesis pack: terminal voltage against power out (thesis fig. 3.3.4.6): above the open-circuit "
       "voltage when charging and falling to half of it at the discharge limit, as in the thesis."},
      {"fig_4_1_1_passat_hwfet_engine.png",
       "1996 Passat TDI on the HWFET: engine operating points (hevsim thesis and default variants) over "
       "the efficiency contour (thesis fig. 4.1.1). As in the thesis, most points lie at 2000–2800 rpm "
       "and below half load, at 0.20–0.36 efficiency, well below the 0.40 island; the thesis variant "
       "also shows the few points above the full-load curve that the thesis describes (the shift logic "
       "corrects one step late), which the default's shift schedule does not produce."},
      {"fig_4_1_2_lumina_hwfet_engine.png",
       "1996 Lumina on the HWFET: engine operating points over the efficiency contour of the map scaled "
       "to 3.4 L (thesis fig. 4.1.2). As in the thesis, the large V6 runs at low torque (mostly under "
       "100 N·m of about 290) and low efficiency (0.15–0.28): the operation the thesis points to as the "
       "case for hybridisation."},
      {"fig_4_2_1_futurecar97_hwfet_energy.png",
       "1997 FutureCar (series) on the HWFET: net energy out of the pack, SoC and engine power against "
       "time (thesis fig. 4.2.1). As in the thesis, the pack supplies the car until the SoC falls to 60 "
       "%, when the engine starts at its 16 kW set point and the pack recharges for the rest of the "
       "cycle."},
      {"fig_4_2_2_futurecar97_hwfet_engine.png",
       "1997 FutureCar on the HWFET: engine operating points over the efficiency contour (thesis fig. "
       "4.2.2). As in the thesis, the points form a short slanted line of constant power (16 kW): the "
       "engine speed follows the bus voltage through the alternator's speed–voltage line. Both variants "
       "run the same set point, so the default's points lie under the thesis variant's."},
      {"fig_4_2_3_futurecar97_hwfet_motor.png",
       "1997 FutureCar on the HWFET: motor operating points over the SR218N efficiency contour (thesis "
       "fig. 4.2.3). As in the thesis, the motor runs at light load between about 2500 and 4500 rpm in "
       "the 0.88–0.92 region, where the contour is flat; the default's least-power gear choice moves the "
       "points to higher speed than the thesis's shift rule."},
      {"fig_4_3_1_futurecar98_hwfet_energy.png",
       "1998 FutureCar (parallel) on the HWFET: net energy out of the pack, SoC and engine power against "
       "time (thesis fig. 4.3.1). The car starts electric from 70 % SoC; the engine starts when the SoC "
       "reaches 60 % (about 180 s) and, load-following, recharges the pack to about 80 % by the end, so "
       "the net energy out of the pack ends negative."},
      {"fig_4_3_2_futurecar98_hwfet_engine.png",
       "1998 FutureCar on the HWFET: engine operating points over the efficiency contour (thesis fig. "
       "4.3.2). The semi-load-following control keeps the engine at 1500–2200 rpm and 30–100 N·m, most "
       "points at 0.25–0.34, far above the conventional cars' (figs 4.1.1, 4.1.2), which is the thesis's "
       "point for this figure."},
      {"fig_4_4_1_prius_hwfet_engine.png",
       "Prius on the HWFET: engine operating points, thesis configuration on the Saturn map scaled to "
       "1.5 L (thesis fig. 4.4.1). The PARSER control sets the engine speed through MG1, so the points "
       "form one curve from idle to about 1700 rpm and 75 N·m, at 0.15–0.32. The thesis describes its "
       "figure only as showing the complete control MG1 gives over the engine's operation; its points "
       "cannot be compared in more detail."},
      {"fig_4_4_1b_prius_measured_hwfet_engine.png",
       "Prius with measured parts on the HWFET: engine operating points on its own map. The default "
       "controller holds the engine on its best-efficiency line (0.36–0.38) above 1200 rpm and, at "
       "lighter loads, at that 1200 rpm minimum (0.28–0.36); no thesis counterpart."},
      {"fig_4_4_2_prius_hwfet_power.png",
       "Prius (thesis configuration) on the HWFET: engine, motor (MG2) and alternator (MG1) electrical "
       "power against time, with the speed trace (thesis fig. 4.4.2). As in the thesis: the engine "
       "carries 3–13 kW, the motor swings between about −25 and +22 kW around it, and the alternator "
       "absorbs a few kW while it sets the engine speed ('relatively small power absorption')."},
      {"fig_4_4_3_prius_hwfet_speed.png",
       "Prius (thesis configuration) on the HWFET: engine, motor and alternator speeds against time "
       "(thesis fig. 4.4.3). As in the thesis, engine and motor speeds follow the trace at 1000–1700 rpm "
       "while the alternator (sun) makes the large transients that keep the engine at its chosen speed."},
      {"fig_16_1_prius_hwfet_soc.png",
       "Prius with measured parts on the HWFET: state of charge under its rule (the engine on its "
       "best-efficiency line), ECMS and the dynamic-programming optimum (section \"Optimal energy "
       "management\"), each ending within 0.001 of its start. The rule keeps the pack within 0.555–0.595; "
       "ECMS swings it within 0.56–0.60, and the optimum uses far more of it (0.53–0.615), charging while "
       "the engine runs near its best and driving on the pack between; no thesis counterpart."},
      {"fig_16_2_prius_hwfet_engine_ecms_dp.png",
       "The same runs' engine operating points under ECMS and DP on the Prius map: both run the engine "
       "only at the top of its best-efficiency line (1200–2500 rpm, 80–93 N·m, efficiency 0.37–0.38) and "
       "stop it otherwise, where the rule also runs it at lighter loads (0.28–0.38, fig. 4.4.1b); the "
       "points are the candidates' discrete powers on the line, and the two managers' mostly coincide."},
      {"fig_14_1_test_cars_predicted.png",
       "EPA test car list (model year 2022): fuel economy predicted from the spec columns against the "
       "measured, unadjusted dynamometer figure, FTP-75 and HWFET, every predicted configuration "
       "(section \"Today's cars\"). The line is predicted = measured; points above it are predicted too "
       "economical. The city points lie mostly above the line and the highway points on it or a little "
       "below: the "
       "predicted FTP/HWFET ratio is high (the table's ratio column)."},
      {"fig_14_2_test_cars_errors.png",
       "EPA test car list: distribution of the prediction error (predicted / measured − 1, 2 % bins) by "
       "group, FTP-75 and HWFET; the groups' means are in the section's table."},
  };
  return list;
}

/// The report's figure section: every figure with its caption.
inline void print_figures(std::ostream& os) {
  os << "## Figures\n\n"
     << "Drawn by `scripts/figures/figures.gp` (gnuplot) from the data this program writes with "
        "`--figure-data` and from the HWFET run traces; `scripts/report` regenerates them with this file. "
        "Each caption says how the figure compares with the thesis's.\n\n";
  for (const auto& f : figure_list()) os << "![" << f.file << "](figures/" << f.file << ")\n\n*" << f.caption << "*\n\n";
}

}  // namespace figures
