#pragma once
/// @file
/// Look-up tables over Eigen storage: 1-D, 2-D and 3-D, with the look-up
/// style (linear interpolation or nearest cell) as a compile-time policy and
/// the behaviour outside the axes as an explicit per-axis extrapolation
/// policy. Construction validates everything; look-ups never throw and
/// report whether they left the data.
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <hevsim/core/error.hpp>

namespace hevsim {

/// What a look-up does beyond the first or last axis point.
enum class extrapolation {
  clamp,   ///< hold the edge value
  linear,  ///< extend the slope of the edge interval
};

/// Look-up policy: (bi/tri)linear interpolation between grid points.
struct linear_interp {};
/// Look-up policy: value of the nearest grid point (ties go to the lower
/// point), no interpolation.
struct nearest_cell {};

template <class P>
concept LookupPolicy = std::same_as<P, linear_interp> || std::same_as<P, nearest_cell>;

/// A table value and whether the query lay outside the table's axes.
struct sample {
  double value;
  bool outside;
};

/// One strictly increasing, finite axis of at least two points.
class axis {
 public:
  /// Where a query falls: interval [i, i+1] and fraction t in it (t < 0 or
  /// t > 1 only under linear extrapolation).
  struct position {
    Eigen::Index i;
    double t;
    bool outside;
  };

  axis() = default;

  /// @throws data_error if fewer than two points, a point is not finite, or
  /// the points are not strictly increasing (never re-sorted).
  axis(std::string name, Eigen::VectorXd points, extrapolation ext = extrapolation::clamp)
      : name_(std::move(name)), x_(std::move(points)), ext_(ext) {
    if (x_.size() < 2)
      throw data_error(detail::concat("axis '", name_, "': needs at least 2 points, has ", x_.size()));
    for (Eigen::Index k = 0; k < x_.size(); ++k)
      if (!std::isfinite(x_[k]))
        throw data_error(detail::concat("axis '", name_, "': point ", k, " is not finite (", x_[k], ")"));
    for (Eigen::Index k = 0; k + 1 < x_.size(); ++k)
      if (!(x_[k] < x_[k + 1]))
        throw data_error(detail::concat("axis '", name_, "': not strictly increasing at index ", k + 1,
                                        " (", x_[k], " then ", x_[k + 1], ")"));
    intervals_per_unit_ = static_cast<double>(x_.size() - 1) / (back() - front());
  }

  [[nodiscard]] Eigen::Index size() const noexcept { return x_.size(); }
  [[nodiscard]] double front() const noexcept { return x_[0]; }
  [[nodiscard]] double back() const noexcept { return x_[x_.size() - 1]; }
  [[nodiscard]] double operator[](Eigen::Index k) const noexcept { return x_[k]; }
  [[nodiscard]] const Eigen::VectorXd& points() const noexcept { return x_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] extrapolation extrapolation_policy() const noexcept { return ext_; }

  /// Whether `o` has the same points and extrapolation, so that a position
  /// located on one serves the other.
  [[nodiscard]] bool same_grid(const axis& o) const noexcept {
    return ext_ == o.ext_ && x_.size() == o.x_.size() && x_ == o.x_;
  }

  /// Interval and fraction for linear interpolation.
  [[nodiscard]] position locate(double x) const noexcept {
    const Eigen::Index n = x_.size();
    const double* p = x_.data();
    if (!(x >= p[0])) {  // also catches NaN
      const double t = ext_ == extrapolation::linear && std::isfinite(x) ? (x - p[0]) / (p[1] - p[0]) : 0.0;
      return {0, t, true};
    }
    if (x > p[n - 1]) {
      const double t = ext_ == extrapolation::linear ? (x - p[n - 2]) / (p[n - 1] - p[n - 2]) : 1.0;
      return {n - 2, t, true};
    }
    const Eigen::Index lo = interval(x);
    return {lo, (x - p[lo]) / (p[lo + 1] - p[lo]), false};
  }

  /// The same as locate(x), found faster when x lies in interval `hint`
  /// (a trace that moves smoothly stays in the bracket of its last step):
  /// the hint is checked first, and any other answer falls back to the
  /// search, so a wrong or stale hint only costs time.
  [[nodiscard]] position locate_near(double x, Eigen::Index hint) const noexcept {
    const Eigen::Index last = x_.size() - 2;
    const double* p = x_.data();
    if (hint >= 0 && hint <= last && x >= p[hint] && (x < p[hint + 1] || (hint == last && x == p[last + 1])))
      return {hint, (x - p[hint]) / (p[hint + 1] - p[hint]), false};
    return locate(x);
  }

  /// Index of the point nearest to a located query, as nearest() gives it.
  [[nodiscard]] static std::pair<Eigen::Index, bool> nearest(const position& pos) noexcept {
    return {pos.t <= 0.5 ? pos.i : pos.i + 1, pos.outside};
  }

  /// Index of the nearest point, by the midpoints between points (a query
  /// on a midpoint goes to the lower point); edges clamp.
  [[nodiscard]] std::pair<Eigen::Index, bool> nearest(double x) const noexcept { return nearest(locate(x)); }

 private:
  /// The interval [lo, lo+1] with x[lo] <= x < x[lo+1] (x == back() lands in
  /// the last one), for x inside the axis. Map axes are nearly evenly spaced,
  /// so the interval is guessed from the mean spacing, then moved at most one
  /// interval either way; only a guess further off pays for the bisection.
  /// The answer is the same either way.
  [[nodiscard]] Eigen::Index interval(double x) const noexcept {
    const Eigen::Index last = x_.size() - 2;  // the last interval
    const double* p = x_.data();
    auto above = [&](Eigen::Index i) { return i < last && x >= p[i + 1]; };  // x beyond interval i
    const double from_spacing = (x - p[0]) * intervals_per_unit_;  // NaN or inf only on a degenerate axis
    const Eigen::Index guess = from_spacing < static_cast<double>(last) ? static_cast<Eigen::Index>(from_spacing) : last;
    if (x < p[guess]) {
      if (x >= p[guess - 1]) return guess - 1;  // guess > 0 here, as x >= p[0]
    } else if (!above(guess)) {
      return guess;
    } else if (!above(guess + 1)) {
      return guess + 1;
    }
    return std::min<Eigen::Index>(std::upper_bound(p, p + last + 2, x) - p, last + 1) - 1;
  }

  std::string name_;
  Eigen::VectorXd x_;
  extrapolation ext_ = extrapolation::clamp;
  double intervals_per_unit_ = 0.0;  ///< (size − 1) / (back − front), for the first guess
};

namespace detail {
inline void check_finite(const std::string& table, const double* v, Eigen::Index n) {
  for (Eigen::Index k = 0; k < n; ++k)
    if (!std::isfinite(v[k]))
      throw data_error(concat("table '", table, "': value at flat index ", k, " is not finite (", v[k], ")"));
}
inline double lerp(double a, double b, double t) noexcept { return a + t * (b - a); }
}  // namespace detail

/// y(x) over one axis.
template <LookupPolicy Lookup = linear_interp>
class table1d {
 public:
  table1d() = default;
  /// @throws data_error if the axis is invalid, sizes differ or a value is not finite.
  table1d(std::string name, axis x, Eigen::VectorXd values)
      : name_(std::move(name)), x_(std::move(x)), v_(std::move(values)) {
    if (v_.size() != x_.size())
      throw data_error(detail::concat("table '", name_, "': ", v_.size(), " values for ", x_.size(),
                                      " points of axis '", x_.name(), "'"));
    detail::check_finite(name_, v_.data(), v_.size());
  }

  [[nodiscard]] sample operator()(double x) const noexcept { return at(x_.locate(x)); }

  /// The value at a position located on this table's axis (or on an axis
  /// with the same points and extrapolation): find the position once,
  /// evaluate several tables at it.
  [[nodiscard]] sample at(const axis::position& p) const noexcept {
    if constexpr (std::same_as<Lookup, nearest_cell>) {
      const auto [k, out] = axis::nearest(p);
      return {v_[k], out};
    } else {
      return {detail::lerp(v_[p.i], v_[p.i + 1], p.t), p.outside};
    }
  }

  [[nodiscard]] const axis& x() const noexcept { return x_; }
  [[nodiscard]] const Eigen::VectorXd& values() const noexcept { return v_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
  axis x_;
  Eigen::VectorXd v_;
};

/// v(r, c) with v(i, j) at (rows[i], cols[j]).
template <LookupPolicy Lookup = linear_interp>
class table2d {
 public:
  table2d() = default;
  /// @throws data_error if an axis is invalid, the shape does not match the
  /// axes, or a value is not finite.
  table2d(std::string name, axis rows, axis cols, Eigen::MatrixXd values)
      : name_(std::move(name)), r_(std::move(rows)), c_(std::move(cols)), v_(std::move(values)) {
    if (v_.rows() != r_.size() || v_.cols() != c_.size())
      throw data_error(detail::concat("table '", name_, "': shape ", v_.rows(), "x", v_.cols(),
                                      " does not match axes '", r_.name(), "' (", r_.size(), ") and '",
                                      c_.name(), "' (", c_.size(), ")"));
    detail::check_finite(name_, v_.data(), v_.size());
  }

  [[nodiscard]] sample operator()(double r, double c) const noexcept { return at(r_.locate(r), c_.locate(c)); }

  /// The value at positions located on the row and column axes (see table1d::at).
  [[nodiscard]] sample at(const axis::position& pr, const axis::position& pc) const noexcept {
    if constexpr (std::same_as<Lookup, nearest_cell>) {
      const auto [i, oi] = axis::nearest(pr);
      const auto [j, oj] = axis::nearest(pc);
      return {v_(i, j), oi || oj};
    } else {
      const double lo = detail::lerp(v_(pr.i, pc.i), v_(pr.i, pc.i + 1), pc.t);
      const double hi = detail::lerp(v_(pr.i + 1, pc.i), v_(pr.i + 1, pc.i + 1), pc.t);
      return {detail::lerp(lo, hi, pr.t), pr.outside || pc.outside};
    }
  }

  [[nodiscard]] const axis& rows() const noexcept { return r_; }
  [[nodiscard]] const axis& cols() const noexcept { return c_; }
  [[nodiscard]] const Eigen::MatrixXd& values() const noexcept { return v_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
  axis r_, c_;
  Eigen::MatrixXd v_;
};

/// v(a, b, c) with v[(i·nb + j)·nc + k] at (a[i], b[j], c[k]).
template <LookupPolicy Lookup = linear_interp>
class table3d {
 public:
  table3d() = default;
  /// @throws data_error if an axis is invalid, the value count does not
  /// match the axes, or a value is not finite.
  table3d(std::string name, axis a, axis b, axis c, Eigen::VectorXd flat_values)
      : name_(std::move(name)), a_(std::move(a)), b_(std::move(b)), c_(std::move(c)), v_(std::move(flat_values)) {
    if (v_.size() != a_.size() * b_.size() * c_.size())
      throw data_error(detail::concat("table '", name_, "': ", v_.size(), " values for axes of ", a_.size(), "x",
                                      b_.size(), "x", c_.size()));
    detail::check_finite(name_, v_.data(), v_.size());
  }

  [[nodiscard]] double at(Eigen::Index i, Eigen::Index j, Eigen::Index k) const noexcept {
    return v_[(i * b_.size() + j) * c_.size() + k];
  }

  [[nodiscard]] sample operator()(double a, double b, double c) const noexcept {
    return at(a_.locate(a), b_.locate(b), c_.locate(c));
  }

  /// The value at positions located on the three axes (see table1d::at).
  [[nodiscard]] sample at(const axis::position& pa, const axis::position& pb, const axis::position& pc) const noexcept {
    if constexpr (std::same_as<Lookup, nearest_cell>) {
      const auto [i, oi] = axis::nearest(pa);
      const auto [j, oj] = axis::nearest(pb);
      const auto [k, ok] = axis::nearest(pc);
      return {at(i, j, k), oi || oj || ok};
    } else {
      auto plane = [&](Eigen::Index i) {
        const double lo = detail::lerp(at(i, pb.i, pc.i), at(i, pb.i, pc.i + 1), pc.t);
        const double hi = detail::lerp(at(i, pb.i + 1, pc.i), at(i, pb.i + 1, pc.i + 1), pc.t);
        return detail::lerp(lo, hi, pb.t);
      };
      return {detail::lerp(plane(pa.i), plane(pa.i + 1), pa.t), pa.outside || pb.outside || pc.outside};
    }
  }

  [[nodiscard]] const axis& axis0() const noexcept { return a_; }
  [[nodiscard]] const axis& axis1() const noexcept { return b_; }
  [[nodiscard]] const axis& axis2() const noexcept { return c_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
  axis a_, b_, c_;
  Eigen::VectorXd v_;
};

}  // namespace hevsim
