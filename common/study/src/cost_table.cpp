#include "upwash/study/cost_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace upwash::study {

CostTable::CostTable(const aero::WakeModel& model, const aero::AircraftParams& leader,
                     const aero::AircraftParams& follower, const CostTableSpec& spec)
    : spec_(spec) {
  if (!(spec.step_m > 0.0) || !(spec.y_max_m > spec.y_min_m) || !(spec.z_max_m > spec.z_min_m))
    throw std::invalid_argument("CostTable: empty region or non-positive step");
  ny_ = static_cast<int>(std::ceil((spec.y_max_m - spec.y_min_m) / spec.step_m)) + 1;
  nz_ = static_cast<int>(std::ceil((spec.z_max_m - spec.z_min_m) / spec.step_m)) + 1;
  spec_.y_max_m = spec.y_min_m + (ny_ - 1) * spec.step_m;
  spec_.z_max_m = spec.z_min_m + (nz_ - 1) * spec.step_m;
  auto f = [&](double y, double z) {
    return model.follower_coefficients(leader, follower, Eigen::Vector3d(spec.x_m, y, z)).delta_cd;
  };
  // Derivative step: small against the node spacing (truncation ~ e^2), large against rounding.
  const double e = 1e-3 * spec.step_m;
  nodes_.resize(static_cast<std::size_t>(ny_) * nz_);
  for (int i = 0; i < ny_; ++i)
    for (int j = 0; j < nz_; ++j) {
      const double y = spec.y_min_m + i * spec.step_m, z = spec.z_min_m + j * spec.step_m;
      const double fpp = f(y + e, z + e), fpm = f(y + e, z - e), fmp = f(y - e, z + e), fmm = f(y - e, z - e);
      nodes_[static_cast<std::size_t>(i) * nz_ + j] = {f(y, z), (f(y + e, z) - f(y - e, z)) / (2 * e),
                                                       (f(y, z + e) - f(y, z - e)) / (2 * e),
                                                       (fpp - fpm - fmp + fmm) / (4 * e * e)};
    }
}

double CostTable::delta_cd(double y_m, double z_m) const {
  const double h = spec_.step_m;
  const double u = (y_m - spec_.y_min_m) / h, v = (z_m - spec_.z_min_m) / h;
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, ny_ - 2);
  const int j = std::clamp(static_cast<int>(std::floor(v)), 0, nz_ - 2);
  const double s = u - i, t = v - j;
  // Cubic Hermite basis on [0, 1]: value weights h00, h01, slope weights h10, h11 (times h).
  auto basis = [](double x, double out[4]) {
    const double x2 = x * x, x3 = x2 * x;
    out[0] = 2 * x3 - 3 * x2 + 1;  // h00
    out[1] = -2 * x3 + 3 * x2;     // h01
    out[2] = x3 - 2 * x2 + x;      // h10
    out[3] = x3 - x2;              // h11
  };
  double bs[4], bt[4];
  basis(s, bs);
  basis(t, bt);
  double sum = 0.0;
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      const Node& n = node(i + a, j + c);
      const double wy = bs[a], wz = bt[c], dy = bs[2 + a] * h, dz = bt[2 + c] * h;
      sum += n.f * wy * wz + n.fy * dy * wz + n.fz * wy * dz + n.fyz * dy * dz;
    }
  return sum;
}

}  // namespace upwash::study
