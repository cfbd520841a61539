#pragma once
/// @file
/// The thesis's conventional powertrain, hand-written: engine → clutch →
/// stepped gearbox (or push-belt CVT) → final drive → wheels, with the
/// accessories on the engine shaft, stepped by a rule set.
/// `thesis_conventional_rules` reproduces the printed program (thesis §5.1,
/// thesis-model.md §4.1/§4.3/§5.1), defects included, so that its numbers
/// can be compared with the thesis's. The hevsim default is a composition
/// of parts, `conventional_vehicle` (powertrains/conventional.hpp).
#include <boost/hana/at.hpp>
#include <boost/hana/define_struct.hpp>
#include <boost/hana/tuple.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/cvt.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/thesis_lookup.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/powertrains/conventional.hpp>
#include <hevsim/thesis/events.hpp>

namespace hevsim {

/// The operating point of one conventional step (recorded signals).
struct conventional_point {
  BOOST_HANA_DEFINE_STRUCT(conventional_point,
    (double, accel_mps2),
    (double, wheel_W),          ///< road load at the wheels
    (double, gear),             ///< gear, or the CVT's belt ratio
    (double, gearbox_in_rad_s), ///< gearbox input-shaft speed
    (double, engine_rad_s),
    (double, engine_Nm),
    (double, engine_W),         ///< crankshaft power (negative when motored)
    (double, fuel_W),
    (double, engine_efficiency),
    (double, brakes_W)
  );
};

/// Everything one conventional step reports. `point` is left unset by
/// default construction: a rule set that sets every signal saves zeroing it
/// each step (the largest single cost of a step once inlined); one that does
/// not value-initializes the output, `conventional_output out{}`. The
/// engine's and the transmission's events are their books
/// (`TransmissionBook`: thesis_events::gearbox_book or cvt_book).
template <class TransmissionBook>
struct conventional_output {
  conventional_point point;
  energy_accounts flows{};  ///< W
  step_events events{};
  double fuel_converter_W = 0.0;
  boost::hana::tuple<thesis_events::engine_book, TransmissionBook> parts{};
  static constexpr std::array<const char*, 2> part_book_names() noexcept { return {"engine", TransmissionBook::name}; }
  [[nodiscard]] thesis_events::engine_book& engine_events() noexcept { return boost::hana::at_c<0>(parts); }
  [[nodiscard]] TransmissionBook& transmission_events() noexcept { return boost::hana::at_c<1>(parts); }
};

/// Persistent state of a conventional vehicle between steps.
struct conventional_state : gear_state {
  double engine_run_s = 0.0;     ///< engine running time since the start, s
  double previous_loss_W = 0.0;  ///< thesis rules: last step's transmission loss
  cvt_state cvt{};               ///< ratio and its history, when the transmission is a CVT
};

/// The thesis's conventional module, step by step as printed (§5.1).
/// Emulates thesis-model.md §9 items 1, 5, 7, 10 (1609 m mile), 11, 12, 13:
/// nearest-cell look-up with its index defect and fallbacks, transmission
/// loss as a fraction of output power with the engine torque lagging one
/// step, accessories added before the gearbox, a 3000 W fuel floor, the hot
/// soak and cold start by hard-coded step index (the cold start and zero
/// soak fuel on the cold-start trace, the FTP, only).
struct thesis_conventional_rules {
  static constexpr const char* name = "thesis";
  static constexpr reporting_units conventions{units::mile_thesis, units::gasoline_gallon_thesis_J};

  double idle_rpm = 800.0;
  double no_load_fuel_W = 3000.0;     ///< PNL floor
  std::size_t soak_first = 1357;      ///< 1-based step index where accessories go off
  std::size_t soak_last = 1990;
  double cold_start_steps = 240.0;    ///< cold-start factor (2 − i/240) for i < 240

  template <class PT>
  typename PT::output_type step(const PT& pt, conventional_state& s, const drive_cycle& c, std::size_t k) const noexcept {
    typename PT::output_type out{};  // the first sample returns before most signals are set
    const road_demand d = road_load<typename PT::acceleration>(pt.body(), c, k);
    out.point.accel_mps2 = d.accel_mps2;
    out.point.wheel_W = d.wheel_W();
    if (k == 0) return out;  // the printed loop starts at its second sample
    const std::size_t i = k + 1;  // the thesis's 1-based step index
    const bool in_soak = i >= soak_first && i <= soak_last;
    const double acc = in_soak ? 0.0 : pt.accessory_W();

    // 1. Accessories ride on the wheel demand; brakes take what is negative.
    double p_t = d.wheel_W() + acc;
    const double brakes = p_t < 0.0 ? -p_t : 0.0;
    p_t = std::max(p_t, 0.0);

    // 2. Gear (or ratio) and transmission loss.
    const auto& gb = pt.gearbox();
    double w_in = 0.0, loss = 0.0, loss_fd = 0.0;
    std::size_t gear = 1;
    double shown_ratio = 1.0;
    if constexpr (Gearbox<typename PT::gearbox_type>) {
      // Stepped: a fraction of the output power, (1 − η_gear·η_diff).
      if (d.wheel_speed >= 0.01) {
        gear = pt.shift().select(gb, pt.engine(), shift_query{s.gear, d.wheel_speed, p_t, 0.0, s.since_shift_s, k});
        w_in = gb.input_speed(gear, d.wheel_speed);
        const double eta_gear = gb.gear_efficiency(gear, w_in), eta_fd = gb.final_drive_efficiency;
        loss = p_t * (1.0 - eta_gear * eta_fd);
        loss_fd = p_t * (1.0 - eta_fd);
      }  // at rest: first gear, no input speed, no loss
      note_gear(s, gear, c.dt_s, out.transmission_events().events());
      shown_ratio = static_cast<double>(gear);
    } else {
      // CVT (§4.4): loss from the map, 3 iterations from 150 W at the old
      // ratio, the ratio rules, 3 more iterations continuing at the old ratio.
      loss = 150.0;  // also the loss at rest, where the history does not advance
      if (d.wheel_speed >= 0.01) {
        auto& cs = s.cvt;
        const bool rules_run = cs.moving_steps + 1 > pt.shift().hold_steps;
        if (!rules_run) cs.ratio = gb.parameters().ratio_max;
        const double r_old = cs.ratio;
        const double w_old = gb.input_speed(r_old, d.wheel_speed);
        auto iterate3 = [&] {
          for (int it = 0; it < 3; ++it) {
            const double t_in = (loss + p_t) / w_old;
            out.transmission_events().map_edge.raise_if(gb.efficiency(r_old, t_in, w_old).outside);
            loss = gb.loss_W(r_old, t_in, w_old);
          }
        };
        if (rules_run) iterate3();
        const double r_new = pt.shift().select(gb, cs, d.wheel_speed, (p_t + loss) / w_old);
        iterate3();
        cs.ratio = r_new;
        w_in = gb.input_speed(r_new, d.wheel_speed);
      }
      shown_ratio = s.cvt.ratio;
    }

    // 3.–5. Idle floor, torque with last step's loss, nearest-cell efficiency.
    const double w_e = std::max(w_in, units::from_rpm(idle_rpm));
    const double torque = (p_t + s.previous_loss_W) / w_e;
    thesis_lookup_result look = pt.engine().thesis_efficiency(w_e, torque);
    if (look.efficiency == 0.0) {
      look.efficiency = 0.28;
      out.events.thesis_fallback = true;
    }
    out.events.thesis_fallback = out.events.thesis_fallback || look.flag != thesis_lookup_flag::none;
    const auto& map = pt.engine().data();
    out.engine_events().map_edge.raise_if(torque > map.torque_Nm[map.torque_Nm.size() - 1] ||
                                          w_e > map.speed_rad_s[map.speed_rad_s.size() - 1] ||
                                          w_e < map.speed_rad_s[0]);
    const double p_e = p_t + loss;
    double p_f = p_e / look.efficiency;

    // 6. No-load floor; zero fuel in the hard-coded soak of the cold-start trace.
    if (p_f < no_load_fuel_W) p_f = (c.cold_start && i > soak_first && i < soak_last) ? 0.0 : no_load_fuel_W;
    // 7. Cold start by step index.
    if (c.cold_start && static_cast<double>(i) < cold_start_steps) p_f *= 2.0 - static_cast<double>(i) / cold_start_steps;
    s.previous_loss_W = loss;

    out.events.fuel_free_output = p_f == 0.0 && p_e > 0.0;
    out.engine_events().on.raise_if(p_f > 0.0);
    out.fuel_converter_W = p_e;
    out.point.gear = shown_ratio;
    out.point.gearbox_in_rad_s = w_in;
    out.point.engine_rad_s = w_e;
    out.point.engine_Nm = torque;
    out.point.engine_W = p_e;
    out.point.fuel_W = p_f;
    out.point.engine_efficiency = look.efficiency;
    out.point.brakes_W = brakes;

    auto& f = out.flows;
    f.sources.fuel = p_f;
    book_road_load(f, d);
    f.sinks.brakes = brakes;
    f.sinks.fuel_converter_loss = p_f - p_e;
    f.sinks.final_drive = loss_fd;  // the CVT map includes its final drive
    f.sinks.gearbox = loss - loss_fd;
    f.sinks.accessories = acc;
    return out;
  }
};

/// A conventional vehicle as a type: engine model, transmission (stepped
/// gearbox or CVT), shift schedule or ratio policy,
/// rule set, cold-start model and acceleration scheme are all policies.
template <class Engine, ConventionalTransmission G, class Shift, class Rules,
          ColdStartModel ColdStart = linear_cold_start, AccelerationScheme Accel = five_point_acceleration>
class conventional {
 public:
  using engine_type = Engine;
  using gearbox_type = G;
  using state_type = conventional_state;
  using output_type =
      conventional_output<std::conditional_t<Gearbox<G>, thesis_events::gearbox_book, thesis_events::cvt_book>>;
  using acceleration = Accel;

  struct params {
    std::string vehicle_id;          ///< e.g. "vw_passat_1996"
    vehicle_body body;
    double accessory_W = 500.0;      ///< constant accessory load on the engine shaft, W; >= 0
    Shift shift{};
    Rules rules{};
    ColdStart cold_start{};
  };

  /// @throws data_error if the body, gearbox or accessory load is out of range.
  conventional(params p, Engine engine, G gearbox)
      : p_(std::move(p)), engine_(std::move(engine)), gearbox_(gearbox) {
    p_.body.validate();
    if constexpr (Gearbox<G>) gearbox_.validate(units::to_rpm(engine_.max_speed()));
    if (!(p_.accessory_W >= 0.0) || !std::isfinite(p_.accessory_W))
      throw data_error(detail::concat("conventional '", p_.vehicle_id, "': accessory_W must be >= 0, is ",
                                      p_.accessory_W));
  }

  [[nodiscard]] state_type initial_state(const drive_cycle&) const noexcept { return {}; }

  [[nodiscard]] output_type step(state_type& s, const drive_cycle& c, std::size_t k) const noexcept {
    return p_.rules.step(*this, s, c, k);
  }

  [[nodiscard]] reporting_units conventions() const noexcept { return Rules::conventions; }
  [[nodiscard]] const std::string& vehicle_id() const noexcept { return p_.vehicle_id; }
  [[nodiscard]] std::string variant_name() const { return Rules::name; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return engine_.fuel_J_per_L(); }

  [[nodiscard]] const vehicle_body& body() const noexcept { return p_.body; }
  [[nodiscard]] const Engine& engine() const noexcept { return engine_; }
  [[nodiscard]] const G& gearbox() const noexcept { return gearbox_; }
  [[nodiscard]] const Shift& shift() const noexcept { return p_.shift; }
  [[nodiscard]] const ColdStart& cold_start() const noexcept { return p_.cold_start; }
  [[nodiscard]] double accessory_W() const noexcept { return p_.accessory_W; }
  [[nodiscard]] const params& parameters() const noexcept { return p_; }

 private:
  params p_;
  Engine engine_;
  G gearbox_;
};

}  // namespace hevsim
