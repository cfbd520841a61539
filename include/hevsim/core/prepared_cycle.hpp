#pragma once
/// @file
/// A drive cycle with the work that does not depend on the powertrain done
/// once: the road-load demand of every sample (speed, acceleration, wheel
/// speed, inertia, drag, rolling and grade power) for one vehicle body and
/// acceleration scheme. Every run of a vehicle with that body (repeated
/// runs, a sweep's powertrain variants, the two runs of an SoC correction)
/// shares it; `simulate(pt, prepared)` gives the same result, bit for bit,
/// as `simulate(pt, prepared.cycle())`.
#include <cstddef>
#include <utility>
#include <vector>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/road_load.hpp>

namespace hevsim {

template <AccelerationScheme Accel = five_point_acceleration>
class prepared_cycle {
 public:
  using acceleration = Accel;

  /// @throws data_error if the cycle or the body is invalid.
  prepared_cycle(drive_cycle c, const vehicle_body& body) : c_(std::move(c)), body_(body) {
    c_.validate();
    body_.validate();
    road_.reserve(c_.size());
    for (std::size_t k = 0; k < c_.size(); ++k) road_.push_back(road_load<Accel>(body_, c_, k));
  }

  /// The cycle, as given (held by value: it cannot change under the prepared demand).
  [[nodiscard]] const drive_cycle& cycle() const noexcept { return c_; }
  /// The body the demand was computed for.
  [[nodiscard]] const vehicle_body& body() const noexcept { return body_; }
  /// The road-load demand at sample k (k < cycle().size()).
  [[nodiscard]] const road_demand& road(std::size_t k) const noexcept { return road_[k]; }

 private:
  drive_cycle c_;
  vehicle_body body_;
  std::vector<road_demand> road_;
};

}  // namespace hevsim
