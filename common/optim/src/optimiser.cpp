#include "upwash/optim/optimiser.hpp"

#include "upwash/optim/genetic_algorithm.hpp"
#include "upwash/optim/particle_swarm.hpp"
#include "upwash/optim/pigeon_inspired.hpp"
#include "upwash/optim/random_search.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

namespace upwash::optim {

bool Bounds::contains(const Point& x) const {
  if (x.size() != lower.size()) return false;
  for (std::size_t d = 0; d < x.size(); ++d)
    if (!(x[d] >= lower[d] && x[d] <= upper[d])) return false;  // also false for NaN
  return true;
}

Point Bounds::clamped(Point x) const {
  for (std::size_t d = 0; d < x.size(); ++d) {
    // A NaN coordinate (only possible from a broken update) goes to the lower bound.
    if (std::isnan(x[d])) x[d] = lower[d];
    x[d] = std::clamp(x[d], lower[d], upper[d]);
  }
  return x;
}

void Bounds::validate() const {
  if (lower.empty()) throw std::invalid_argument("optim: bounds have no dimensions");
  if (lower.size() != upper.size()) throw std::invalid_argument("optim: lower and upper bounds differ in size");
  for (std::size_t d = 0; d < lower.size(); ++d) {
    if (!std::isfinite(lower[d]) || !std::isfinite(upper[d]))
      throw std::invalid_argument("optim: bound " + std::to_string(d) + " is not finite");
    if (lower[d] > upper[d]) throw std::invalid_argument("optim: lower > upper in dimension " + std::to_string(d));
  }
}

bool better_fitness(double a, double b) {
  const bool fa = std::isfinite(a);
  const bool fb = std::isfinite(b);
  if (fa != fb) return fa;
  return fa && a < b;
}

std::unique_ptr<Optimiser> make_optimiser(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::GA:
      return std::make_unique<GeneticAlgorithm>();
    case Algorithm::PSO:
      return std::make_unique<ParticleSwarm>();
    case Algorithm::PIO:
      return std::make_unique<PigeonInspired>();
    case Algorithm::IPIO:
      return std::make_unique<ImprovedPigeonInspired>();
    case Algorithm::Random:
      return std::make_unique<RandomSearch>();
  }
  throw std::invalid_argument("optim: unknown algorithm");
}

std::string_view to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::GA:
      return "ga";
    case Algorithm::PSO:
      return "pso";
    case Algorithm::PIO:
      return "pio";
    case Algorithm::IPIO:
      return "ipio";
    case Algorithm::Random:
      return "random";
  }
  return "unknown";
}

Algorithm parse_algorithm(std::string_view name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (Algorithm a : {Algorithm::GA, Algorithm::PSO, Algorithm::PIO, Algorithm::IPIO, Algorithm::Random})
    if (lower == to_string(a)) return a;
  throw std::invalid_argument("optim: unknown algorithm '" + std::string(name) +
                              "' (expected ga, pso, pio, ipio or random)");
}

}  // namespace upwash::optim
