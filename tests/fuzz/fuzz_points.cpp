// libFuzzer: the points file of `upwash-lab wake --points` (lab::parse_points_csv). Any text is
// either refused with a std::runtime_error or accepted; at every accepted point (the first 16)
// the wake model gives finite velocities and coefficients. Anything else is a finding.
#include "points_csv.hpp"

#include "upwash/aero/wake_model.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<Eigen::Vector3d> points;
  try {
    points = upwash::lab::parse_points_csv(in, "fuzz.csv");
  } catch (const std::runtime_error&) {
    return 0;
  }
  static const upwash::aero::WakeModel model(upwash::aero::WakeOptions{});
  static const upwash::aero::AircraftParams aircraft{};
  for (std::size_t i = 0; i < points.size() && i < 16; ++i) {
    const Eigen::Vector3d v = model.velocity_body(aircraft, points[i]);
    const upwash::aero::InducedCoefficients c = model.follower_coefficients(aircraft, aircraft, points[i]);
    if (!v.allFinite() || !std::isfinite(c.delta_cl) || !std::isfinite(c.delta_cd)) {
      std::fprintf(stderr, "accepted point (%g, %g, %g) gives a non-finite wake\n", points[i].x(), points[i].y(),
                   points[i].z());
      std::abort();
    }
  }
  return 0;
}
