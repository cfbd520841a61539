#pragma once
/// @file
/// The events of the thesis's hand-written layouts, declared as the parts of
/// a composition declare theirs (core/part_ledger.hpp): each layout's step
/// output holds these books in `parts`, named by `part_book_names()`, so its
/// engine's, motor's and transmission's counters reach the results as
/// `engine.on`, `motor.map_edge`, `gearbox.shifts`, ... .
#include <boost/hana/define_struct.hpp>
#include <boost/hana/tuple.hpp>

#include <array>

#include <hevsim/control/shift.hpp>
#include <hevsim/core/part_ledger.hpp>

namespace hevsim::thesis_events {

/// The engine of a thesis layout.
struct engine_book {
  BOOST_HANA_DEFINE_STRUCT(engine_book,
    (part_edge, map_edge),  ///< look-up outside the map's speed or torque axes
    (part_count, on)        ///< fuelled
  );
};

/// A stepped gearbox.
struct gearbox_book {
  static constexpr const char* name = "gearbox";
  BOOST_HANA_DEFINE_STRUCT(gearbox_book,
    (part_count, shifts),          ///< gear changes
    (part_count, shift_reversals)  ///< changes that undo one made within 3 s
  );
  [[nodiscard]] shift_events events() noexcept { return {shifts, shift_reversals}; }
};

/// A CVT with its measured loss map.
struct cvt_book {
  static constexpr const char* name = "cvt";
  BOOST_HANA_DEFINE_STRUCT(cvt_book,
    (part_edge, map_edge)  ///< the loss look-up held at the map's edge
  );
};

/// The traction motor (the power split's MG2).
struct motor_book {
  BOOST_HANA_DEFINE_STRUCT(motor_book,
    (part_edge, map_edge),             ///< efficiency look-up outside the map (or a thesis fallback)
    (part_count, efficiency_clipped)   ///< the thesis's clip of the efficiency to [0.78, 0.95]
  );
};

/// The power split's planetary node: speed limits and the step's mode.
struct split_book {
  BOOST_HANA_DEFINE_STRUCT(split_book,
    (part_limit, engine_speed),         ///< the engine above its top speed
    (part_limit, mg1_speed),            ///< MG1 (the sun) beyond its speed limit
    (part_limit, mg2_speed),            ///< MG2 (the ring) beyond its top speed
    (part_count, mode_zev),             ///< the engine off
    (part_count, mode_battery_assist),  ///< the engine on, the pack discharging
    (part_count, mode_load_levelling)   ///< the engine on, the pack charging or idle
  );
};

}  // namespace hevsim::thesis_events
