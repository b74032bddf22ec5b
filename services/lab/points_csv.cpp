#include "points_csv.hpp"

#include "upwash/params/numbers.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace upwash::lab {

std::vector<Eigen::Vector3d> parse_points_csv(std::istream& in, const std::string& source) {
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(source + ": empty file (expected header x,y,z)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "x,y,z") throw std::runtime_error(source + ":1: expected header 'x,y,z', got '" + line + "'");
  std::vector<Eigen::Vector3d> points;
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(number) + ": ";
    std::stringstream row(line);
    Eigen::Vector3d p;
    std::string cell;
    int n = 0;
    for (; n < 3 && std::getline(row, cell, ','); ++n) {
      try {
        p[n] = params::parse_double(cell);  // refuses trailing characters and non-finite values
      } catch (const std::invalid_argument&) {
        throw std::runtime_error(where + "'" + cell + "' is not a number");
      }
    }
    if (n != 3 || std::getline(row, cell, ',')) throw std::runtime_error(where + "expected 3 values x,y,z");
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(p[axis]) > kMaxPointCoordinate_m)
        throw std::runtime_error(where + "xyz"[axis] + " = " + params::format_double(p[axis]) +
                                 " m is outside the wake model's domain (|x|, |y|, |z| <= 1e6 m)");
    points.push_back(p);
  }
  return points;
}

}  // namespace upwash::lab
