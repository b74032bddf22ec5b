// The points file of `upwash-lab wake --points`: a header x,y,z, then one point per line (metres,
// leader body frame). Its own unit so that a fuzzer (tests/fuzz) reads it as the command does.
#pragma once

#include <Eigen/Core>
#include <istream>
#include <string>
#include <vector>

namespace upwash::lab {

/// The largest |x|, |y|, |z| a point may have [m]: 1,000 km, far beyond any formation, and far
/// below where the wake model's squared distances overflow (x = 1e308 gave NaN velocities).
inline constexpr double kMaxPointCoordinate_m = 1e6;

/// Reads every point of `in` (named `source` in errors). Throws std::runtime_error
/// "SOURCE:LINE: REASON" at the first bad line, so nothing is computed from a bad file.
std::vector<Eigen::Vector3d> parse_points_csv(std::istream& in, const std::string& source);

}  // namespace upwash::lab
