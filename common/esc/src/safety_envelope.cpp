#include "upwash/esc/safety_envelope.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace upwash::esc {
namespace {

using Vec2 = Eigen::Vector2d;

bool finite(double v) { return std::isfinite(v); }

// Radius of the circle the separation sphere cuts out of the y-z plane at x = limits.x_m.
double keep_out_radius_m(const EnvelopeLimits& l) {
  const double r2 = l.min_separation_m * l.min_separation_m - l.x_m * l.x_m;
  return r2 > 0.0 ? std::sqrt(r2) : 0.0;
}

bool in_box(const EnvelopeLimits& l, const Vec2& p, double tol) {
  return p.x() >= l.y_min_m - tol && p.x() <= l.y_max_m + tol && p.y() >= l.z_min_m - tol && p.y() <= l.z_max_m + tol;
}

Vec2 clamp_box(const EnvelopeLimits& l, const Vec2& p) {
  return {std::clamp(p.x(), l.y_min_m, l.y_max_m), std::clamp(p.y(), l.z_min_m, l.z_max_m)};
}

// Moves p by at most max_step towards `to`.
Vec2 rate_limited(const Vec2& from, const Vec2& to, double max_step) {
  const Vec2 step = to - from;
  const double n = step.norm();
  return n > max_step ? Vec2(from + step * (max_step / n)) : to;
}

}  // namespace

SafetyEnvelope::SafetyEnvelope(const EnvelopeLimits& limits, double dt_s) : limits_(limits), dt_s_(dt_s) {
  const auto bad = [](const std::string& what) { throw std::invalid_argument("SafetyEnvelope: " + what); };
  const EnvelopeLimits& l = limits_;
  for (double v : {l.y_min_m, l.y_max_m, l.z_min_m, l.z_max_m, l.x_m, l.min_separation_m, l.max_rate_mps})
    if (!finite(v)) bad("limits must be finite");
  if (!(l.y_min_m < l.y_max_m)) bad("y_min_m must be < y_max_m");
  if (!(l.z_min_m < l.z_max_m)) bad("z_min_m must be < z_max_m");
  if (l.min_separation_m < 0.0) bad("min_separation_m must be >= 0");
  if (!(l.max_rate_mps > 0.0)) bad("max_rate_mps must be > 0");
  if (!(dt_s > 0.0) || !finite(dt_s)) bad("dt_s must be finite and > 0");
  // The box is convex, so it lies inside the keep-out disc iff all its corners do.
  const double r = keep_out_radius_m(l);
  const std::array<Vec2, 4> corners{Vec2(l.y_min_m, l.z_min_m), Vec2(l.y_max_m, l.z_min_m), Vec2(l.y_min_m, l.z_max_m),
                                    Vec2(l.y_max_m, l.z_max_m)};
  if (std::all_of(corners.begin(), corners.end(), [&](const Vec2& c) { return c.norm() < r; }))
    bad("the box lies inside the separation sphere: no position is allowed");
}

void SafetyEnvelope::reset(const Eigen::Vector2d& last_command_m) {
  have_last_ = last_command_m.allFinite();
  if (have_last_) last_ = clamp_static(last_command_m);
}

bool SafetyEnvelope::contains(const Eigen::Vector2d& p_m, double tol_m) const {
  if (!p_m.allFinite() || !in_box(limits_, p_m, tol_m)) return false;
  return p_m.norm() >= keep_out_radius_m(limits_) - tol_m;
}

Eigen::Vector2d SafetyEnvelope::clamp_static(const Eigen::Vector2d& p_in) const {
  const EnvelopeLimits& l = limits_;
  Vec2 p = p_in;
  if (std::isnan(p.x())) p.x() = 0.5 * (l.y_min_m + l.y_max_m);
  if (std::isnan(p.y())) p.y() = 0.5 * (l.z_min_m + l.z_max_m);
  const Vec2 boxed = clamp_box(l, p);
  const double r = keep_out_radius_m(l);
  if (boxed.norm() >= r) return boxed;  // the box clamp is the nearest point of the box: done
  p = boxed;                            // p is finite from here on

  // p lies in the box and inside the keep-out disc. The nearest allowed point lies on the
  // boundary of (box minus disc): the radial projection onto the circle (the brief's rule), or,
  // when that leaves the box, a circle/edge intersection, an edge projection or a corner.
  const double rho = p.norm();
  const Vec2 radial = rho > 0.0 ? Vec2(p * (r / rho)) : Vec2(r, 0.0);  // on the axis: push along +y
  if (in_box(l, radial, 0.0)) return radial;

  Vec2 best = p;
  double best_d = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec2& c) {
    if (!in_box(l, c, 1e-12) || c.norm() < r * (1.0 - 1e-12)) return;
    const double d = (c - p).norm();
    if (d < best_d) best_d = d, best = clamp_box(l, c);
  };
  for (double y : {l.y_min_m, l.y_max_m}) {  // vertical edges y = const
    consider({y, p.y()});
    if (std::abs(y) <= r) {
      const double h = std::sqrt(r * r - y * y);
      consider({y, h});
      consider({y, -h});
    }
    consider({y, l.z_min_m});
    consider({y, l.z_max_m});
  }
  for (double z : {l.z_min_m, l.z_max_m}) {  // horizontal edges z = const
    consider({p.x(), z});
    if (std::abs(z) <= r) {
      const double w = std::sqrt(r * r - z * z);
      consider({w, z});
      consider({-w, z});
    }
  }
  // A tiny outward nudge so rounding never leaves the result a hair inside the sphere.
  if (best.norm() < r) best *= r / best.norm();
  return clamp_box(l, best);
}

Eigen::Vector2d SafetyEnvelope::apply(const Eigen::Vector2d& requested_m) {
  if (!requested_m.allFinite()) {
    ++rejected_;
    if (!have_last_) {  // nothing to hold: the middle of the box, made safe
      last_ = clamp_static(Vec2(std::nan(""), std::nan("")));
      have_last_ = true;
    }
    return last_;
  }
  Vec2 out = clamp_static(requested_m);
  if (have_last_) {
    const double max_step = max_step_m();
    // The straight step towards the request may cut through the sphere; projecting back out can
    // lengthen it. Alternate the two projections a few times, then, if still too long, keep the
    // farthest allowed point found by bisection on the capped segment from the last command
    // (which is allowed, so the result always is).
    for (int i = 0; i < 8 && (out - last_).norm() > max_step; ++i)
      out = clamp_static(rate_limited(last_, out, max_step));
    if ((out - last_).norm() > max_step) {
      const Vec2 target = rate_limited(last_, out, max_step);
      double lo = 0.0, hi = 1.0;
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (contains(last_ + mid * (target - last_), 0.0) ? lo : hi) = mid;
      }
      out = last_ + lo * (target - last_);
    }
  }
  if ((out - requested_m).norm() > 1e-12) ++clamped_;
  last_ = out;
  have_last_ = true;
  return out;
}

}  // namespace upwash::esc
