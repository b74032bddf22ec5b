// A tabulated Delta C_D(y, z) at one x: the fast stand-in for the wake model in studies that run
// tens of thousands of closed-loop runs (tuning, Monte Carlo). Bicubic Hermite patches on nodes
// that hold the exact value and its derivatives, so the surface is C1 and the ESC's finite
// differences see the model's gradient; its error against the model is measured, not assumed.
#pragma once

#include "upwash/aero/wake_model.hpp"

#include <vector>

namespace upwash::study {

/// The region and resolution of a table.
struct CostTableSpec {
  double x_m = 0.0;  ///< longitudinal offset in the leader's body frame
  double y_min_m = 0.0, y_max_m = 0.0;
  double z_min_m = 0.0, z_max_m = 0.0;
  double step_m = 0.0;  ///< node spacing
};

/// Delta C_D of one follower behind one leader on a (y, z) rectangle.
class CostTable {
 public:
  /// Evaluates the model at every node (value and derivatives by central differences).
  CostTable(const aero::WakeModel& model, const aero::AircraftParams& leader, const aero::AircraftParams& follower,
            const CostTableSpec& spec);
  /// Interpolated Delta C_D at (y, z); outside the rectangle the nearest edge patch is extended.
  double delta_cd(double y_m, double z_m) const;
  const CostTableSpec& spec() const { return spec_; }

 private:
  struct Node {
    double f, fy, fz, fyz;
  };
  const Node& node(int i, int j) const { return nodes_[static_cast<std::size_t>(i) * nz_ + j]; }
  CostTableSpec spec_;
  int ny_ = 0, nz_ = 0;
  std::vector<Node> nodes_;
};

}  // namespace upwash::study
