#include "upwash/optim/particle_swarm.hpp"

#include "random_stream.hpp"
#include "search_run.hpp"

#include <algorithm>
#include <stdexcept>

namespace upwash::optim {

ParticleSwarm::ParticleSwarm(ParticleSwarmParams params) : params_(params) {
  if (!(params_.max_velocity_fraction > 0.0)) throw std::invalid_argument("pso: max_velocity_fraction must be > 0");
}

Result ParticleSwarm::minimise(const Problem& problem, const RunSettings& settings) const {
  detail::SearchRun run("pso", problem, settings);
  const Bounds& box = run.bounds();
  const std::size_t dims = run.dimensions();
  const auto n = static_cast<std::size_t>(settings.population);

  Point vmax(dims);
  for (std::size_t d = 0; d < dims; ++d) vmax[d] = params_.max_velocity_fraction * (box.upper[d] - box.lower[d]);

  std::vector<Point> x = detail::uniform_population(box, settings.seed, 0, settings.population);
  std::vector<Point> v(n, Point(dims));
  for (std::size_t i = 0; i < n; ++i) {
    detail::RandomStream rng(settings.seed, 0, i, detail::Stream::Update);
    for (std::size_t d = 0; d < dims; ++d) v[i][d] = rng.uniform(-vmax[d], vmax[d]);
  }
  std::vector<double> fitness = run.evaluate_generation(0, "initial", x);
  std::vector<Point> pbest = x;
  std::vector<double> pbest_f = fitness;

  for (int t = 1; t <= settings.iterations; ++t) {
    const Point gbest = run.best_x();
    for (std::size_t i = 0; i < n; ++i) {
      detail::RandomStream rng(settings.seed, static_cast<std::uint64_t>(t), i, detail::Stream::Update);
      for (std::size_t d = 0; d < dims; ++d) {
        const double r1 = rng.uniform();
        const double r2 = rng.uniform();
        double vel = params_.inertia * v[i][d] + params_.cognitive * r1 * (pbest[i][d] - x[i][d]) +
                     params_.social * r2 * (gbest[d] - x[i][d]);
        vel = std::clamp(vel, -vmax[d], vmax[d]);
        double pos = x[i][d] + vel;
        if (pos < box.lower[d] || pos > box.upper[d]) {
          pos = std::clamp(pos, box.lower[d], box.upper[d]);
          vel = 0.0;  // absorbing wall
        }
        x[i][d] = pos;
        v[i][d] = vel;
      }
    }
    fitness = run.evaluate_generation(t, "generation", x);
    for (std::size_t i = 0; i < n; ++i) {
      if (better_fitness(fitness[i], pbest_f[i])) {
        pbest[i] = x[i];
        pbest_f[i] = fitness[i];
      }
    }
  }
  return run.finish();
}

}  // namespace upwash::optim
