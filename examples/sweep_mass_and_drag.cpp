// A parameter sweep on all cores: the default-variant 1996 VW Passat TDI
// (examples/vehicles/thesis_conventional.hpp) over a grid of test mass × drag
// coefficient, on the FTP (with its hot soak) and the HWFET, written as CSV,
// one row per vehicle × cycle. A progress bar goes to stderr when stderr is
// a terminal.
//
//   sweep_mass_and_drag [--out FILE] [--threads N] [--masses KG,KG,...] [--cds CD,CD,...] [--check]
//
// --out: the CSV file (default: stdout); --threads: 0 (default) = all cores.
//
// --check runs its own 3 × 3 grid (whatever --masses and --cds say) and
// verifies what physics demands of it: every run closes its energy balance;
// aerodynamic energy is proportional to Cd and independent of mass, rolling
// energy proportional to mass and independent of Cd (the trace is imposed);
// fuel rises with mass and with Cd on each cycle.
#include "vehicles/thesis_conventional.hpp"

#include <hevsim/core/sweep.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>


namespace {

using namespace hevsim;

/// One point of the grid.
struct body_variant {
  double mass_kg;
  double drag_coefficient;
};

/// "1,2.5,3" → {1, 2.5, 3}.
/// @throws data_error naming the option and the item that is not a positive number.
std::vector<double> parse_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty() || !(v > 0.0) || !std::isfinite(v))
      throw data_error(detail::concat(option, ": '", item, "' is not a positive number"));
    out.push_back(v);
  }
  if (out.empty()) throw data_error(detail::concat(option, ": empty list"));
  return out;
}

void write_csv(std::ostream& os, const std::vector<body_variant>& grid, const sweep_results& res) {
  os << "vehicle,cycle,mass_kg,drag_coefficient,distance_km,fuel_MJ,fuel_L,l_per_100km,mpg,aero_MJ,rolling_MJ,"
        "brakes_MJ,trace_missed_s,balance_residual\n";
  os.precision(10);
  for (std::size_t v = 0; v < grid.size(); ++v)
    for (std::size_t c = 0; c < res.cycle_count; ++c) {
      const run_result& r = res.at(v, c);
      os << r.vehicle << ',' << r.cycle << ',' << grid[v].mass_kg << ',' << grid[v].drag_coefficient << ','
         << r.distance_m / 1e3 << ',' << r.fuel_J / 1e6 << ',' << r.fuel_L << ',' << r.l_per_100km() << ','
         << r.mpge() << ',' << r.ledger.sinks.aero / 1e6 << ',' << r.ledger.sinks.rolling / 1e6 << ','
         << r.ledger.sinks.brakes / 1e6 << ',' << r.counters.trace_missed.seconds << ',' << r.balance_residual()
         << '\n';
    }
}

/// The physical checks of --check on a grid that is masses × cds, mass-major.
bool check_grid(const std::vector<double>& masses, const std::vector<double>& cds, const sweep_results& res,
                std::ostream& err) {
  bool ok = true;
  auto fail = [&](const run_result& r, const std::string& what) {
    err << r.cycle << ": " << what << "\n";
    ok = false;
  };
  auto at = [&](std::size_t m, std::size_t d, std::size_t c) -> const run_result& {
    return res.at(m * cds.size() + d, c);
  };
  for (std::size_t c = 0; c < res.cycle_count; ++c) {
    const run_result& base = at(0, 0, c);
    for (std::size_t m = 0; m < masses.size(); ++m)
      for (std::size_t d = 0; d < cds.size(); ++d) {
        const run_result& r = at(m, d, c);
        const std::string where = detail::concat("mass ", masses[m], " kg, Cd ", cds[d]);
        if (!(r.balance_residual() < 1e-9) || !std::isfinite(r.fuel_J) || !(r.distance_m > 0.0))
          fail(r, where + ": balance residual " + std::to_string(r.balance_residual()));
        // ½ρ·Cd·A·V³ and μ·m·g·V summed over the same imposed trace.
        const double aero_expected = base.ledger.sinks.aero * cds[d] / cds[0];
        const double rolling_expected = base.ledger.sinks.rolling * masses[m] / masses[0];
        if (std::abs(r.ledger.sinks.aero - aero_expected) > 1e-9 * aero_expected)
          fail(r, where + ": aerodynamic energy not proportional to Cd");
        if (std::abs(r.ledger.sinks.rolling - rolling_expected) > 1e-9 * rolling_expected)
          fail(r, where + ": rolling energy not proportional to mass");
        if (m > 0 && !(r.fuel_J > at(m - 1, d, c).fuel_J)) fail(r, where + ": fuel does not rise with mass");
        if (d > 0 && !(r.fuel_J > at(m, d - 1, c).fuel_J)) fail(r, where + ": fuel does not rise with Cd");
      }
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  bool check_only = false;
  std::string out_path;
  unsigned threads = 0;
  std::vector<double> masses{1100, 1200, 1300, 1400, 1500, 1600, 1700, 1800, 1900};
  std::vector<double> cds{0.24, 0.26, 0.28, 0.30, 0.32, 0.34, 0.36, 0.38, 0.40};
  try {
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      const bool has_value = a + 1 < argc;
      if (arg == "--check") {
        check_only = true;
      } else if (arg == "--out" && has_value) {
        out_path = argv[++a];
      } else if (arg == "--threads" && has_value) {
        const std::string n = argv[++a];
        if (n.empty() || n.size() > 4 || n.find_first_not_of("0123456789") != std::string::npos)
          throw data_error("--threads: '" + n + "' is not a thread count (0 = all cores)");
        threads = static_cast<unsigned>(std::stoul(n));
      } else if (arg == "--masses" && has_value) {
        masses = parse_list("--masses", argv[++a]);
      } else if (arg == "--cds" && has_value) {
        cds = parse_list("--cds", argv[++a]);
      } else {
        std::cerr << "usage: " << argv[0]
                  << " [--out FILE] [--threads N] [--masses KG,KG,...] [--cds CD,CD,...] [--check]\n";
        return 2;
      }
    }
    if (check_only) {
      masses = {1200, 1474, 1750};
      cds = {0.28, 0.34, 0.40};
    }

    // The default Passat as vehicles::run_conventional builds it; only the body changes per variant.
    const auto spec = vehicles::thesis_conventional_vehicles()[0];
    const engine_map_data map = scale_displacement(
        io::load_engine_map(report::data(std::string("maps/") + spec.engine_map)), spec.displacement_L);
    const map_engine<linear_interp> engine(map, {800.0 * units::rpm});
    const double tmax = map.torque_Nm.maxCoeff();
    const manual_gearbox_5 gearbox = thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8);
    conventional_vehicle_params<hysteresis_shift> base{spec.id, spec.body, 500.0, {}, {}};
    base.shift.overspeed_rpm = units::to_rpm(map.speed_rad_s[map.speed_rad_s.size() - 1]);

    std::vector<body_variant> grid;
    for (double m : masses)
      for (double cd : cds) grid.push_back({m, cd});
    const std::vector<drive_cycle> cycles{report::ftp_with_soak(), report::cycle("hwfet")};

    sweep_options opt;
    opt.threads = threads;
    opt.progress = hevsim::io::terminal_progress("runs");
    const sweep_results res = sweep(
        grid, cycles,
        [&](const body_variant& v) {
          auto p = base;
          p.body.mass_kg = v.mass_kg;
          p.body.drag_coefficient = v.drag_coefficient;
          return make_conventional_vehicle(p, engine, gearbox);
        },
        opt);

    if (out_path.empty()) {
      write_csv(std::cout, grid, res);
    } else {
      std::ofstream f(out_path);
      if (!f) throw data_error("cannot write '" + out_path + "'");
      write_csv(f, grid, res);
      std::cerr << "wrote " << res.runs.size() << " runs to " << out_path << "\n";
    }
    if (check_only && !check_grid(masses, cds, res, std::cerr)) {
      std::cerr << "check failed\n";
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
