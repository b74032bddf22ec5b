// upwash-lab montecarlo: the paper's Fig. 12 study. Closed-loop NR-ESC runs of a formation from
// random initial positions of its followers (region and checks: common/study/include/upwash/study/montecarlo.hpp).
#include "lab.hpp"
#include "montecarlo_study.hpp"
#include "tuned_option.hpp"

#include "upwash/config/scenario.hpp"
#include "upwash/program/paths.hpp"
#include "upwash/study/montecarlo.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <tuple>
#include <utility>

namespace upwash::lab {
namespace {

/// The half-width of the start region around each nominal slot, for formations that are not
/// behind one leader [spans].
constexpr double kAroundStartDefault_b = 0.3;

struct Options {
  std::string scenario_path = (program::data_dir() / "scenarios" / "paper-3uav.yaml").string();
  int runs = 100;
  std::uint64_t seed = 1;
  int threads = 0;
  std::vector<double> y_range_b{1.5, 3.0};
  std::vector<double> z_range_b{-0.2, 0.9};
  std::string cost_model = "auto";
  double around_b = -1.0;  ///< < 0: auto (study::behind_one_leader: the box; else 0.3 b)
  std::string tuned_path;
  bool json = false;
  std::string out_dir;
  bool no_plot = false;
  std::string part;       ///< "I/N", or empty: the whole study
  std::string part_file;  ///< where a part's result goes (default: default_part_file)
};

/// I and N of `--part I/N` (1 <= I <= N). Throws std::invalid_argument.
std::pair<int, int> parse_part(const std::string& text) {
  int part = 0, parts = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &part, &parts, &tail) != 2 || part < 1 || part > parts)
    throw std::invalid_argument("--part: expected I/N with 1 <= I <= N (e.g. 3/7), not '" + text + "'");
  return {part, parts};
}

int run(const Options& o) {
  config::Scenario sc = config::load_scenario(o.scenario_path);
  apply_tuned_file(sc, o.tuned_path);
  if (o.runs < 1) throw std::invalid_argument("--runs must be >= 1");
  if (o.y_range_b.size() != 2 || o.z_range_b.size() != 2)
    throw std::invalid_argument("--y-range and --z-range take two numbers (spans)");
  study::MonteCarloSettings s;
  s.runs = o.runs;
  s.seed = o.seed;
  s.threads = o.threads;
  const bool simple = study::behind_one_leader(sc);
  s.region = {o.y_range_b[0], o.y_range_b[1], o.z_range_b[0], o.z_range_b[1],
              o.around_b >= 0.0 ? o.around_b : (simple ? 0.0 : kAroundStartDefault_b)};
  s.source = o.cost_model == "auto" ? (simple ? study::CostSource::Table : study::CostSource::WakeModel)
                                    : study::parse_cost_source(o.cost_model);
  if (!o.part.empty()) std::tie(s.part, s.parts) = parse_part(o.part);
  if (!o.part_file.empty() && o.part.empty()) throw std::invalid_argument("--part-file needs --part I/N");
  const std::string part_path = o.part_file.empty() ? default_part_file(s.part, s.parts) : o.part_file;
  const std::filesystem::path part_dir = std::filesystem::absolute(part_path).parent_path();
  if (!o.part.empty() && !std::filesystem::is_directory(part_dir))
    throw std::invalid_argument(part_path + ": cannot be written (no folder " + part_dir.string() + ")");
  s.path_every_ticks = o.out_dir.empty() ? 0 : kPathEveryTicks;
  const double b = sc.span_m();
  // Every start the region can draw must be a legal start: inside each follower's envelope box.
  for (const config::FollowerSpec& f : sc.followers) {
    if (s.region.around_start_b > 0.0) break;  // run_monte_carlo checks every drawn start
    const esc::SafetyEnvelope env(f.envelope, sc.dt_s);
    const double side = f.start_m.y() >= 0.0 ? 1.0 : -1.0;
    for (double y : o.y_range_b)
      for (double z : o.z_range_b)
        if (!env.contains(Eigen::Vector2d(side * y * b, z * b)))
          throw std::invalid_argument("start region corner (" + std::to_string(side * y) + " b, " + std::to_string(z) +
                                      " b) lies outside the envelope of " + f.id);
  }
  Progress progress("montecarlo");
  s.progress = [&](int done, int total) { progress.update(static_cast<double>(done) / total); };
  const study::MonteCarloResult result = study::run_monte_carlo(sc, s);
  StudyRuns runs{study_description(sc, o.tuned_path, s, result.optima),
                 s.part,
                 s.parts,
                 result.runs,
                 s.path_every_ticks > 0,
                 result.wall_s};
  if (!o.part.empty()) {
    save_part(part_path, runs);
    std::fprintf(stderr, "montecarlo: part %d/%d written to %s\n", s.part, s.parts, part_path.c_str());
  }
  report(runs, {o.json, o.out_dir, o.no_plot});
  return 0;
}

}  // namespace

void add_montecarlo_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "montecarlo",
      "Fig. 12: closed-loop NR-ESC runs of a formation from random follower starts; convergence and envelope");
  cmd->add_option("--scenario", o->scenario_path, "formation scenario YAML")->capture_default_str();
  cmd->add_option("--runs", o->runs, "number of runs")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the random starts")->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--y-range", o->y_range_b, "|y| range of the starts [spans], on each follower's side")
      ->expected(2)
      ->capture_default_str();
  cmd->add_option("--z-range", o->z_range_b, "z range of the starts [spans]")->expected(2)->capture_default_str();
  cmd->add_option("--around", o->around_b,
                  "draw y and z within +-B spans of each follower's nominal start (relative to the aircraft it "
                  "follows) instead of --y-range/--z-range; default: 0 (the box) when every follower flies behind the "
                  "one leader, else 0.3")
      ->type_name("B");
  cmd->add_option("--model", o->cost_model,
                  "Delta C_D source of the runs: table (fast; only behind one leader), wake (full model) or auto "
                  "(table when every follower flies behind the one leader, else wake)")
      ->capture_default_str();
  add_tuned_option(*cmd, o->tuned_path);
  cmd->add_flag("--json", o->json, "print one JSON object instead of the summary");
  cmd->add_option("--out", o->out_dir, "write runs.csv, paths.csv, montecarlo.json and fig12.png here");
  cmd->add_flag("--no-plot", o->no_plot, "with --out: skip the figure");
  cmd->add_option("--part", o->part,
                  "run only slice I of N (1-based, a contiguous block of runs) and write its partial result for "
                  "`upwash-lab merge`");
  cmd->add_option("--part-file", o->part_file,
                  "with --part: the partial result's file (default "
                  "montecarlo-part-I-of-N.json)");
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
