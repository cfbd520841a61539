// Writing a new component policy: a speed-only shift schedule (shift up at
// a fixed vehicle speed per gear, as the EPA prescribes for manual cars on
// the dynamometer) plugged into the same conventional powertrain as the
// thesis Saturn. Prints the Saturn on FTP and HWFET with the default
// hysteresis schedule and with this one.
#include "vehicles/thesis_conventional.hpp"

#include <array>

namespace {

/// Up-shift at fixed vehicle speeds (1→2 at 15 mph, 2→3 at 25, 3→4 at 40,
/// 4→5 at 45), down-shift 3 mph below each; the engine never lugs below idle.
struct speed_schedule {
  std::array<double, 4> up_mph{15, 25, 40, 45};
  double down_margin_mph = 3.0;
  double wheel_radius_m = 0.33;

  template <hevsim::Gearbox G, class Engine>
  std::size_t select(const G& gb, const Engine& engine, const hevsim::shift_query& q) const noexcept {
    const double mph = q.wheel_speed * wheel_radius_m / hevsim::units::mph;
    std::size_t g = q.gear;
    if (g < G::gear_count && mph >= up_mph[g - 1]) ++g;
    else if (g > 1 && mph < up_mph[g - 2] - down_margin_mph) --g;
    while (g > 1 && gb.input_speed(g, q.wheel_speed) < engine.idle_speed()) --g;
    return g;
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace hevsim;
  return report::example_main(argc, argv, [] {
    const auto spec = vehicles::thesis_conventional_vehicles()[2];  // Saturn SL
    const engine_map_data map = io::load_engine_map(report::data(std::string("maps/") + spec.engine_map));
    const map_engine<linear_interp> engine(map, {800.0 * units::rpm});

    // The same composition of parts with two shift policies.
    const auto a = make_conventional_vehicle(
        conventional_vehicle_params<hysteresis_shift>{"saturn_sl_1996", spec.body, 500.0, {}, {}}, engine,
        thesis_manual_gearbox());
    const auto b = make_conventional_vehicle(
        conventional_vehicle_params<speed_schedule>{"saturn_sl_1996_speed_schedule", spec.body, 500.0, {}, {}}, engine,
        thesis_manual_gearbox());

    report::vehicle_report out{"saturn_sl_1996", "Saturn SL: hysteresis vs fixed-speed shift schedule", "mpge",
                               {{"ftp75", "FUDS (FTP + soak)", 28.0, 31.4}, {"hwfet", "HWFET", 37.0, 37.9}}};
    for (const auto& c : {report::ftp_with_soak(), report::cycle("hwfet")}) {
      report::run_into(out, a, c);
      report::run_into(out, b, c, "speed schedule");
    }
    return std::vector{out};
  });
}
