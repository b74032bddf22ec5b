#include "upwash/optim/pigeon_inspired.hpp"

#include "random_stream.hpp"
#include "search_run.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace upwash::optim {

namespace {

void validate_flock(const PigeonFlockParams& p) {
  if (p.landmark_iterations < 0) throw std::invalid_argument("pio: landmark_iterations must be >= 0");
  if (p.min_landmark_flock < 1) throw std::invalid_argument("pio: min_landmark_flock must be >= 1");
  if (!(p.initial_velocity_fraction >= 0.0)) throw std::invalid_argument("pio: initial_velocity_fraction must be >= 0");
}

// What distinguishes IPIO from PIO in the map-and-compass phase.
struct MapCompassRule {
  bool improved = false;         // false: PIO (constant lambda, eq. (26b)); true: IPIO (eqs. (28), (29))
  double constant_lambda = 0.4;  // PIO
  IpioParams ipio;               // IPIO
};

Result run_pigeons(const std::string& name, const Problem& problem, const RunSettings& settings,
                   const PigeonFlockParams& flock, const MapCompassRule& rule) {
  detail::SearchRun run(name, problem, settings);
  const Bounds& box = run.bounds();
  const std::size_t dims = run.dimensions();
  const int landmark_iterations = std::min(flock.landmark_iterations, settings.iterations);
  const int map_compass_iterations = settings.iterations - landmark_iterations;

  Point centre(dims), half_range(dims);
  for (std::size_t d = 0; d < dims; ++d) {
    centre[d] = 0.5 * (box.lower[d] + box.upper[d]);
    half_range[d] = 0.5 * (box.upper[d] - box.lower[d]);
  }

  // Step 2 of section 4.4: random positions and velocities.
  std::vector<Point> x = detail::uniform_population(box, settings.seed, 0, settings.population);
  std::vector<Point> v(x.size(), Point(dims));
  for (std::size_t i = 0; i < x.size(); ++i) {
    detail::RandomStream rng(settings.seed, 0, i, detail::Stream::Update);
    for (std::size_t d = 0; d < dims; ++d) {
      const double vmax = flock.initial_velocity_fraction * (box.upper[d] - box.lower[d]);
      v[i][d] = rng.uniform(-vmax, vmax);
    }
  }
  std::vector<double> fitness = run.evaluate_generation(0, "initial", x);

  const std::vector<double> lambdas =
      rule.improved ? sine_chaos_map_compass_factors(rule.ipio.lambda0, rule.ipio.tau_min, rule.ipio.tau_max,
                                                     map_compass_iterations)
                    : std::vector<double>(static_cast<std::size_t>(map_compass_iterations), rule.constant_lambda);

  // Map-and-compass operator, iterations 1..t1.
  for (int t = 1; t <= map_compass_iterations; ++t) {
    const Point gbest = run.best_x();
    const double lambda = lambdas[static_cast<std::size_t>(t - 1)];
    const double decay = std::exp(-lambda * t);  // eq. (26a): e^{-lambda t}

    // Eq. (29)'s weights use the flock's fitness at t - 1 relative to its mean.
    std::vector<double> omega;
    if (rule.improved) {
      const std::vector<double> positive = positive_fitness(fitness);
      double sum = 0.0, worst = 0.0;
      int finite = 0;
      for (double f : positive)
        if (std::isfinite(f)) {
          sum += f;
          worst = std::max(worst, f);
          ++finite;
        }
      const double mean = finite > 0 ? sum / finite : 1.0;
      omega.resize(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) {
        // A pigeon with non-finite fitness is weighted like the worst finite one.
        const double f = std::isfinite(positive[i]) ? positive[i] : (finite > 0 ? worst : 1.0);
        omega[i] = eq29_weight(rule.ipio.weight, f / mean, t);
      }
    }

    for (std::size_t i = 0; i < x.size(); ++i) {
      detail::RandomStream rng(settings.seed, static_cast<std::uint64_t>(t), i, detail::Stream::Update);
      for (std::size_t d = 0; d < dims; ++d) {
        // Eq. (26a), rand drawn per dimension.
        v[i][d] = v[i][d] * decay + rng.uniform() * (gbest[d] - x[i][d]);
      }
      if (!rule.improved) {
        for (std::size_t d = 0; d < dims; ++d) x[i][d] += v[i][d];  // eq. (26b)
        continue;
      }
      // Eq. (29): X(t) = w X(t-1) + (1 - w) V(t) + rand sigma X_gbest, sigma = w, in the chosen
      // frame (see Eq29Frame); rand per dimension.
      const double w = omega[i];
      for (std::size_t d = 0; d < dims; ++d) {
        const double r = rng.uniform();
        switch (rule.ipio.frame) {
          case Eq29Frame::Raw:
            x[i][d] = w * x[i][d] + (1.0 - w) * v[i][d] + r * w * gbest[d];
            break;
          case Eq29Frame::OwnPosition:
            x[i][d] = x[i][d] + (1.0 - w) * v[i][d] + r * w * (gbest[d] - x[i][d]);
            break;
          case Eq29Frame::GlobalBest:
            x[i][d] = gbest[d] + w * (x[i][d] - gbest[d]) + (1.0 - w) * v[i][d];
            break;
          case Eq29Frame::BoxCentre: {
            if (half_range[d] == 0.0) {
              x[i][d] = centre[d];
              break;
            }
            const double zx = (x[i][d] - centre[d]) / half_range[d];
            const double zv = v[i][d] / half_range[d];
            const double zg = (gbest[d] - centre[d]) / half_range[d];
            x[i][d] = centre[d] + half_range[d] * (w * zx + (1.0 - w) * zv + r * w * zg);
            break;
          }
        }
      }
    }
    fitness = run.evaluate_generation(t, "map_compass", x);
  }

  // Landmark operator (eq. (27)), iterations t1+1..t1+t2: keep the better half, fly towards the centre.
  for (int t = map_compass_iterations + 1; t <= settings.iterations; ++t) {
    const int keep = landmark_flock_size(static_cast<int>(x.size()), flock.min_landmark_flock);
    const std::vector<std::size_t> ranked = detail::rank_by_fitness(fitness);
    std::vector<Point> kept_x;
    std::vector<double> kept_f;
    for (int k = 0; k < keep; ++k) {
      kept_x.push_back(std::move(x[ranked[static_cast<std::size_t>(k)]]));
      kept_f.push_back(fitness[ranked[static_cast<std::size_t>(k)]]);
    }
    const Point xc = landmark_centre(kept_x, kept_f);
    for (std::size_t i = 0; i < kept_x.size(); ++i) {
      detail::RandomStream rng(settings.seed, static_cast<std::uint64_t>(t), i, detail::Stream::Update);
      for (std::size_t d = 0; d < dims; ++d) kept_x[i][d] += rng.uniform() * (xc[d] - kept_x[i][d]);  // eq. (27b)
    }
    x = std::move(kept_x);
    fitness = run.evaluate_generation(t, "landmark", x);
  }
  return run.finish();
}

}  // namespace

PigeonInspired::PigeonInspired(PioParams params) : params_(params) {
  validate_flock(params_.flock);
  if (!(params_.map_compass_factor >= 0.0)) throw std::invalid_argument("pio: map_compass_factor must be >= 0");
}

Result PigeonInspired::minimise(const Problem& problem, const RunSettings& settings) const {
  MapCompassRule rule;
  rule.constant_lambda = params_.map_compass_factor;
  return run_pigeons("pio", problem, settings, params_.flock, rule);
}

ImprovedPigeonInspired::ImprovedPigeonInspired(IpioParams params) : params_(params) {
  validate_flock(params_.flock);
  if (!(params_.tau_min > 0.0 && params_.tau_min <= params_.tau_max && params_.tau_max < 1.0))
    throw std::invalid_argument("ipio: need 0 < tau_min <= tau_max < 1 (eq. (28))");
  if (!(params_.lambda0 > 0.0 && params_.lambda0 < 1.0)) throw std::invalid_argument("ipio: need 0 < lambda0 < 1");
}

Result ImprovedPigeonInspired::minimise(const Problem& problem, const RunSettings& settings) const {
  MapCompassRule rule;
  rule.improved = true;
  rule.ipio = params_;
  return run_pigeons("ipio", problem, settings, params_.flock, rule);
}

std::vector<double> sine_chaos_map_compass_factors(double lambda0, double tau_min, double tau_max, int t_max) {
  std::vector<double> lambdas;
  if (t_max <= 0) return lambdas;
  lambdas.reserve(static_cast<std::size_t>(t_max));
  double lambda = lambda0;
  for (int t = 1; t <= t_max; ++t) {
    const double tau = tau_max - t * (tau_max - tau_min) / t_max;  // eq. (28), second line
    lambda = tau * std::sin(std::numbers::pi * lambda);            // eq. (28), first line
    lambdas.push_back(lambda);
  }
  return lambdas;
}

int landmark_flock_size(int previous, int min_flock) { return std::min(previous, std::max(min_flock, previous / 2)); }

std::vector<double> positive_fitness(const std::vector<double>& fitness) {
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -std::numeric_limits<double>::infinity();
  for (double f : fitness)
    if (std::isfinite(f)) {
      lowest = std::min(lowest, f);
      highest = std::max(highest, f);
    }
  std::vector<double> out(fitness.size(), std::numeric_limits<double>::infinity());
  if (!std::isfinite(lowest)) return out;
  // Shift only when needed: the paper's J is positive and then eq. (27)'s 1/fit is used as is.
  const bool shift = lowest <= 0.0;
  const double floor = 1e-9 * std::max(highest - lowest, std::abs(lowest)) + 1e-300;
  for (std::size_t i = 0; i < fitness.size(); ++i)
    if (std::isfinite(fitness[i])) out[i] = shift ? fitness[i] - lowest + floor : fitness[i];
  return out;
}

Point landmark_centre(const std::vector<Point>& positions, const std::vector<double>& fitness) {
  if (positions.empty()) throw std::invalid_argument("landmark_centre: no pigeons");
  const std::size_t dims = positions.front().size();
  const std::vector<double> positive = positive_fitness(fitness);
  Point centre(dims, 0.0);
  double total_weight = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!std::isfinite(positive[i])) continue;
    const double w = 1.0 / positive[i];  // eq. (27): fit -> 1 / fit, so the better pigeons pull harder
    total_weight += w;
    for (std::size_t d = 0; d < dims; ++d) centre[d] += w * positions[i][d];
  }
  if (total_weight > 0.0 && std::isinf(total_weight)) {
    // 1/fit overflowed (a fitness within ~1e-308 of zero): eq. (27)'s limit is that pigeon.
    std::size_t best = 0;
    for (std::size_t i = 1; i < positions.size(); ++i)
      if (positive[i] < positive[best]) best = i;
    return positions[best];
  }
  if (!(total_weight > 0.0)) {
    // No finite fitness at all: nothing to weight by, use the plain mean.
    for (const auto& p : positions)
      for (std::size_t d = 0; d < dims; ++d) centre[d] += p[d];
    for (double& c : centre) c /= static_cast<double>(positions.size());
    return centre;
  }
  for (double& c : centre) c /= total_weight;
  return centre;
}

double eq29_weight(Eq29Weight form, double relative_fitness, int t) {
  const double r = relative_fitness;
  switch (form) {
    case Eq29Weight::Logistic:
      return 1.0 / (1.0 + std::exp(-r));
    case Eq29Weight::IterationPower:
      // exp(r) overflows for r > ~709; far below that the pigeon is thrown onto the bounds anyway.
      return std::min(kMaxEq29Weight, std::exp(std::min(r, 50.0)) / std::pow(1.0 + std::exp(-r), t - 1));
  }
  return 0.5;
}

}  // namespace upwash::optim
