// A consumer of the installed package: the README's composition example,
// run on the installed data, must give a finite result with a closed balance.
#include <hevsim/hevsim.hpp>

#include <cmath>
#include <cstdio>
#include <string>

int main() {
  using namespace hevsim;
  using saturn = conventional_vehicle<map_engine<linear_interp>, manual_gearbox_5, hysteresis_shift>;
  const std::string data = HEVSIM_CONSUMER_DATA;
  vehicle_body body{.mass_kg = 1300, .drag_coefficient = 0.29, .frontal_area_m2 = 1.9, .rolling_coefficient = 0.0075};
  const saturn car = make_conventional_vehicle(
      conventional_vehicle_params<hysteresis_shift>{"saturn", body, 500.0 /* W accessories */, {}, {}},
      map_engine<linear_interp>(io::load_engine_map(data + "/maps/advisor_fc_si95_saturn_1p9_dohc.json"),
                                {800.0 * units::rpm /* idle */}),
      thesis_manual_gearbox());
  const run_result r = simulate(car, io::load_cycle(data + "/cycles/hwfet.csv"));
  std::printf("hevsim %s: consumer HWFET %.2f mpge, balance residual %.1e\n", version_string(), r.mpge(),
              r.balance_residual());
  return std::isfinite(r.mpge()) && r.balance_residual() < 1e-9 ? 0 : 1;
}
