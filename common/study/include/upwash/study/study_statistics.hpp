// Order statistics for study summaries (tuning repeats, Monte Carlo runs).
#pragma once

#include <vector>

namespace upwash::study {

/// The q-quantile (q in [0, 1]) of `values` with linear interpolation between order statistics
/// (numpy's default, "type 7"); NaN for an empty list. Non-finite values sort as usual (+inf last).
double quantile(std::vector<double> values, double q);

/// Best (smallest), quartiles, median and worst (largest) of a list of costs.
struct Spread {
  double best = 0.0, p25 = 0.0, median = 0.0, p75 = 0.0, worst = 0.0;
  /// p75 - p25.
  [[nodiscard]] double iqr() const { return p75 - p25; }
};

/// The Spread of `values` (NaN everywhere when empty).
Spread spread_of(const std::vector<double>& values);

}  // namespace upwash::study
