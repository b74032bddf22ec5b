// upwash-lab tune: the paper's section 5.2 / Table 1 experiment. Tunes the Newton-Raphson ESC's EKF
// noise covariances Q and R with GA, PSO, PIO or IPIO on the fitness J of eq. (30) from both starts
// (search space, fitness and penalty: common/study/include/upwash/study/ekf_tuning.hpp).
#include "lab.hpp"

#include "upwash/config/scenario.hpp"
#include "upwash/params/numbers.hpp"
#include "upwash/study/ekf_tuning.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace upwash::lab {
namespace {

const std::vector<std::string> kCompareOrder{"ga", "pso", "pio", "ipio"};

struct Options {
  std::string algorithm = "ipio";
  bool compare = false;
  int repeats = 10;
  std::uint64_t seed = 1;
  std::string scenario_path;  // empty: the built-in paper-single scenario
  int threads = 0;
  int population = 32;
  int iterations = 15;
  std::vector<std::string> starts;  // "Y,Z" in spans; empty: the paper's two
  std::string cost_model = "table";
  bool json = false;
  std::string out_file;
  std::string data_dir;
  bool no_plot = false;
  bool no_check = false;          // skip the full-wake-model re-run of the tuned result
  double sensitivity_step = 0.0;  // decades; 0: no sensitivity
  double q_decades = 5.0;         // full width of the box per Q entry (the paper's 5 decades)
  double r_decades = 3.0;         // full width per R entry (the paper's 3 decades)
};

Eigen::Vector2d parse_start(const std::string& text) {
  const auto comma = text.find(',');
  try {
    if (comma == std::string::npos) throw std::invalid_argument("");
    const double y = params::parse_double(text.substr(0, comma)), z = params::parse_double(text.substr(comma + 1));
    if (y <= 0.0) throw std::invalid_argument("");
    return {y, z};
  } catch (const std::exception&) {
    throw std::invalid_argument("--start " + text + ": expected Y,Z in spans with Y > 0 (e.g. 2.4,0.6)");
  }
}

nlohmann::json covariances_json(const study::NoiseCovariances& c) {
  return {{"q_diag", {c.q_diag[0], c.q_diag[1], c.q_diag[2], c.q_diag[3]}}, {"r_diag", c.r_diag}};
}

nlohmann::json evaluation_json(const study::TuningEvaluation& e) {
  nlohmann::json starts = nlohmann::json::array();
  for (const study::StartOutcome& s : e.starts)
    starts.push_back({{"start_b", {s.start_b.x(), s.start_b.y()}},
                      {"j", s.j},
                      {"converged", s.converged},
                      {"t_converge_s", s.t_converge_s},
                      {"final_error_b", s.final_error_b}});
  return {{"fitness", e.fitness}, {"j_sum", e.j_sum}, {"penalised_starts", e.penalised_starts}, {"starts", starts}};
}

std::string format_list(const std::vector<double>& values, const char* format) {
  std::string out;
  char buf[32];
  for (double v : values) {
    std::snprintf(buf, sizeof buf, format, v);
    out += (out.empty() ? "" : " ") + std::string(buf);
  }
  return out;
}

/// Everything the output needs about one algorithm's study.
struct AlgorithmReport {
  study::TuningStudy study;
  study::NoiseCovariances tuned;
  study::TuningEvaluation best_run;    // the tuned point, re-run on the study's cost model
  study::TuningEvaluation wake_check;  // the same on the full wake model (if checked)
  bool have_wake_check = false;
  std::vector<int> at_bounds;
  study::Sensitivity sensitivity;
  bool have_sensitivity = false;
};

/// J at the box's lower corner (every Q and R at its smallest): J of eq. (30) falls with the level of
/// Q and R, so this is the point a tuned result has to beat to be more than a corner.
struct CornerCheck {
  study::TuningEvaluation lower;
};

nlohmann::json report_json(const study::TuningProblem& problem, const AlgorithmReport& r, const CornerCheck& corner) {
  const study::Spread spread = study::spread_of(r.study.final_fitness());
  nlohmann::json repeats = nlohmann::json::array();
  for (const study::TuningRepeat& rep : r.study.repeats)
    repeats.push_back({{"seed", rep.seed},
                       {"best_j", rep.result.best_f},
                       {"best_j_per_iteration", rep.result.best_f_history},
                       {"evaluations", rep.result.evaluations},
                       {"wall_s", rep.wall_s}});
  const std::vector<std::string> names = problem.space().dimension_names();
  nlohmann::json bounds = nlohmann::json::array();
  for (std::size_t d = 0; d < r.at_bounds.size(); ++d)
    if (r.at_bounds[d] != 0) bounds.push_back(names[d] + (r.at_bounds[d] < 0 ? ":lower" : ":upper"));
  nlohmann::json j{
      {"algorithm", r.study.algorithm},
      {"best_j", spread.best},
      {"median_j", spread.median},
      {"p25_j", spread.p25},
      {"p75_j", spread.p75},
      {"iqr_j", spread.iqr()},
      {"worst_j", spread.worst},
      {"final_j_per_repeat", r.study.final_fitness()},
      {"evaluations", r.study.evaluations()},
      {"wall_s", r.study.wall_s},
      {"evaluations_per_s", static_cast<double>(r.study.evaluations()) / r.study.wall_s},
      {"repeats", repeats},
      {"tuned", covariances_json(r.tuned)},
      {"tuned_log10", r.study.best().result.best_x},
      {"at_bounds", bounds},
      {"best_run", evaluation_json(r.best_run)},
      {"penalty_per_start", problem.penalty()},
      {"box_log10",
       {{"names", names}, {"lower", problem.space().bounds().lower}, {"upper", problem.space().bounds().upper}}},
      {"cost_model", std::string(study::to_string(problem.context().source()))}};
  j["lower_corner"] = evaluation_json(corner.lower);
  if (r.have_wake_check) j["wake_model_check"] = evaluation_json(r.wake_check);
  if (r.have_sensitivity) {
    nlohmann::json s = nlohmann::json::object();
    for (std::size_t d = 0; d < names.size(); ++d) s[names[d]] = {r.sensitivity.minus[d], r.sensitivity.plus[d]};
    j["sensitivity"] = {{"centre", r.sensitivity.centre}, {"minus_plus", s}};
  }
  return j;
}

void write_data(const std::filesystem::path& dir, const std::vector<AlgorithmReport>& reports) {
  std::filesystem::create_directories(dir);
  std::FILE* h = std::fopen((dir / "history.csv").c_str(), "w");
  std::FILE* f = std::fopen((dir / "flock.csv").c_str(), "w");
  if (!h || !f) throw std::runtime_error(dir.string() + ": cannot be written");
  std::fprintf(h, "algorithm,repeat,seed,iteration,best_j\n");
  std::fprintf(f, "algorithm,repeat,iteration,phase,individual,j,evaluated\n");
  for (const AlgorithmReport& r : reports)
    for (std::size_t k = 0; k < r.study.repeats.size(); ++k) {
      const study::TuningRepeat& rep = r.study.repeats[k];
      for (std::size_t t = 0; t < rep.result.best_f_history.size(); ++t)
        std::fprintf(h, "%s,%zu,%llu,%zu,%.10g\n", r.study.algorithm.c_str(), k + 1,
                     static_cast<unsigned long long>(rep.seed), t, rep.result.best_f_history[t]);
      for (const optim::GenerationRecord& g : rep.result.generations)
        for (std::size_t i = 0; i < g.fitness.size(); ++i)
          std::fprintf(f, "%s,%zu,%d,%s,%zu,%.10g,%d\n", r.study.algorithm.c_str(), k + 1, g.iteration, g.phase.c_str(),
                       i, g.fitness[i], g.evaluated.empty() || g.evaluated[i] ? 1 : 0);
    }
  std::fclose(h);
  std::fclose(f);
}

std::string describe_evaluation(const study::TuningEvaluation& e) {
  std::string out;
  char line[200];
  for (const study::StartOutcome& s : e.starts) {
    if (s.converged)
      std::snprintf(line, sizeof line, "    start (%.2f b, %.2f b): J %.5g, converged in %.2f s\n", s.start_b.x(),
                    s.start_b.y(), s.j, s.t_converge_s);
    else
      std::snprintf(line, sizeof line, "    start (%.2f b, %.2f b): J %.5g, NOT converged (%.3f b from the optimum)\n",
                    s.start_b.x(), s.start_b.y(), s.j, s.final_error_b);
    out += line;
  }
  return out;
}

std::string tuned_text(const study::TuningProblem& problem, const AlgorithmReport& r, const CornerCheck& corner) {
  std::ostringstream out;
  char line[256];
  const study::TuningRepeat& best = r.study.best();
  out << "tuned by " << r.study.algorithm << " (repeat seed " << best.seed << "):\n";
  std::snprintf(line, sizeof line, "  Q = diag(%.4g, %.4g, %.4g, %.4g)\n", r.tuned.q_diag[0], r.tuned.q_diag[1],
                r.tuned.q_diag[2], r.tuned.q_diag[3]);
  out << line << "  R = diag(" << format_list(r.tuned.r_diag, "%.4g") << ")\n";
  const std::vector<std::string> names = problem.space().dimension_names();
  std::string lower, upper;
  for (std::size_t d = 0; d < r.at_bounds.size(); ++d) {
    if (r.at_bounds[d] < 0) lower += " " + names[d];
    if (r.at_bounds[d] > 0) upper += " " + names[d];
  }
  int contacts = 0;
  for (int c : r.at_bounds) contacts += c != 0 ? 1 : 0;
  std::snprintf(line, sizeof line, "  %d of %zu coordinates on a bound of the box (within 1 %% of its width)%s\n",
                contacts, r.at_bounds.size(), contacts == static_cast<int>(r.at_bounds.size()) ? ": a CORNER" : "");
  out << line;
  if (!lower.empty()) out << "    at the lower bound:" << lower << "\n";
  if (!upper.empty()) out << "    at the upper bound:" << upper << "\n";
  std::snprintf(
      line, sizeof line,
      "  the box's lower corner (every Q and R at its smallest) has fitness %.5g: the tuned result is %+.2f %% %s\n",
      corner.lower.fitness, 100.0 * (r.best_run.fitness / corner.lower.fitness - 1.0),
      r.best_run.fitness < corner.lower.fitness ? "below it (better than the corner)"
                                                : "above it (the corner is at least as good)");
  out << line;
  out << "  " << study::to_string(problem.context().source()) << " cost model:\n" << describe_evaluation(r.best_run);
  if (r.have_wake_check) {
    std::snprintf(line, sizeof line, "  full wake model (check): J sum %.5g (%+.2f %% vs the table)\n",
                  r.wake_check.j_sum, 100.0 * (r.wake_check.j_sum / r.best_run.j_sum - 1.0));
    out << line << describe_evaluation(r.wake_check);
  }
  if (r.have_sensitivity) {
    out << "  sensitivity (fitness with one coordinate moved by -/+ step, relative to the tuned fitness):\n";
    for (std::size_t d = 0; d < names.size(); ++d) {
      std::snprintf(line, sizeof line, "    %-6s %+9.3f %% %+9.3f %%\n", names[d].c_str(),
                    100.0 * (r.sensitivity.minus[d] / r.sensitivity.centre - 1.0),
                    100.0 * (r.sensitivity.plus[d] / r.sensitivity.centre - 1.0));
      out << line;
    }
  }
  return out.str();
}

/// What the study tunes, decided from the options before any work: the scenario, the starts, the
/// cost model, the search box, and the problem on it (plus the full-wake-model problem that checks
/// the result, unless --no-check). Refuses bad options with std::invalid_argument.
struct StudySetup {
  config::Scenario scenario;
  std::vector<std::string> algorithms;
  study::TuningFitnessSettings fitness;
  study::CostSource source = study::CostSource::WakeModel;
  study::TuningSpace space;
  std::unique_ptr<study::TuningProblem> problem;
  std::unique_ptr<study::TuningProblem> wake_problem;
};

StudySetup set_up(const Options& o) {
  StudySetup u;
  u.scenario = o.scenario_path.empty() ? config::paper_single_scenario() : config::load_scenario(o.scenario_path);
  if (o.repeats < 1) throw std::invalid_argument("--repeats must be >= 1");
  if (o.population < 2) throw std::invalid_argument("--population must be >= 2");
  if (o.iterations < 1) throw std::invalid_argument("--iterations must be >= 1");
  u.algorithms = o.compare ? kCompareOrder : std::vector<std::string>{o.algorithm};
  for (const std::string& a : u.algorithms) (void)optim::parse_algorithm(a);  // refuse a bad name before any work
  if (!o.starts.empty()) {
    u.fitness.starts_b.clear();
    for (const std::string& s : o.starts) u.fitness.starts_b.push_back(parse_start(s));
  }
  u.source = study::parse_cost_source(o.cost_model);
  if (!(o.q_decades > 0.0) || !(o.r_decades > 0.0))
    throw std::invalid_argument("--q-decades and --r-decades must be > 0");
  u.space = study::TuningSpace::centred_on(u.scenario.followers.at(0).controller.params<esc::NewtonRaphsonParams>());
  u.space.q_half_width_decades = 0.5 * o.q_decades;
  u.space.r_half_width_decades = 0.5 * o.r_decades;
  u.problem = std::make_unique<study::TuningProblem>(u.scenario, u.source, u.space, u.fitness);
  if (!o.no_check && u.source != study::CostSource::WakeModel)
    u.wake_problem =
        std::make_unique<study::TuningProblem>(u.scenario, study::CostSource::WakeModel, u.space, u.fitness);
  return u;
}

/// One algorithm's repeats, its tuned point re-run, and the checks asked for.
AlgorithmReport tune_with(const Options& o, const StudySetup& u, const std::string& name) {
  const study::TuningProblem& problem = *u.problem;
  const study::TuningProblem* wake_problem = u.wake_problem.get();
  study::TuningRunSettings s;
  s.algorithm = optim::parse_algorithm(name);
  s.repeats = o.repeats;
  s.seed = o.seed;
  s.threads = o.threads;
  s.population = o.population;
  s.iterations = o.iterations;
  s.record_population = !o.data_dir.empty();
  Progress progress("tune " + name);
  s.progress = [&](int done, int total) { progress.update(static_cast<double>(done) / total); };
  AlgorithmReport r;
  r.study = study::run_tuning(problem, s);
  const optim::Point& x = r.study.best().result.best_x;
  r.tuned = problem.space().decode(x);
  r.best_run = problem.evaluate(r.tuned);
  r.at_bounds = study::bound_contacts(problem.space().bounds(), x);
  if (wake_problem) {
    r.wake_check = wake_problem->evaluate(r.tuned);
    r.have_wake_check = true;
  }
  if (o.sensitivity_step > 0.0) {
    r.sensitivity = study::sensitivity(problem, x, o.sensitivity_step, o.threads);
    r.have_sensitivity = true;
  }
  return r;
}

/// The index of the report with the best fitness.
std::size_t best_report(const std::vector<AlgorithmReport>& reports) {
  std::size_t overall = 0;
  for (std::size_t i = 1; i < reports.size(); ++i)
    if (optim::better_fitness(reports[i].study.best().result.best_f, reports[overall].study.best().result.best_f))
      overall = i;
  return overall;
}

/// --out (the tuned Q and R of the best report) and --data (CSV, tune.json, figures).
void write_files(const Options& o, const StudySetup& u, const std::vector<AlgorithmReport>& reports,
                 std::size_t overall, const nlohmann::json& by_algorithm) {
  const study::TuningFitnessSettings& fitness = u.fitness;
  const config::Scenario& sc = u.scenario;
  if (!o.out_file.empty()) {
    const AlgorithmReport& r = reports[overall];
    std::ostringstream comment;
    comment << "upwash-lab tune: " << r.study.algorithm << ", best of " << o.repeats << " repeats (seed "
            << r.study.best().seed << "), population " << o.population << ", " << o.iterations << " iterations\n"
            << "fitness " << r.study.best().result.best_f << " (J of eq. (30) over " << fitness.starts_b.size()
            << " starts + penalties), scenario " << sc.name << "\n"
            << "paste under a follower's `nr:` key, or pass with `upwash-lab sim|compare --tuned FILE`";
    study::save_tuned_file(o.out_file, r.tuned, comment.str());
  }
  if (!o.data_dir.empty()) {
    write_data(o.data_dir, reports);
    std::FILE* jf = std::fopen((std::filesystem::path(o.data_dir) / "tune.json").c_str(), "w");
    if (jf) {
      nlohmann::json starts = nlohmann::json::array();
      for (const Eigen::Vector2d& s : fitness.starts_b) starts.push_back({s.x(), s.y()});
      std::fprintf(jf, "%s\n",
                   nlohmann::json{{"starts_b", starts},
                                  {"population", o.population},
                                  {"iterations", o.iterations},
                                  {"repeats", o.repeats},
                                  {"algorithms", by_algorithm}}
                       .dump(1)
                       .c_str());
      std::fclose(jf);
    }
    if (!o.no_plot) run_plot("plot_tuning.py", {"data", o.data_dir});
  }
}

/// The human-readable tables: the setup, then per algorithm (--compare) or per repeat.
void print_tables(const Options& o, const StudySetup& u, const std::vector<AlgorithmReport>& reports) {
  const study::TuningFitnessSettings& fitness = u.fitness;
  const study::TuningProblem& problem = *u.problem;
  const study::TuningSpace& space = u.space;
  const study::CostSource source = u.source;
  char line[512];
  std::string starts_text;
  for (const Eigen::Vector2d& s : fitness.starts_b) {
    std::snprintf(line, sizeof line, "%s(%.2f b, %.2f b)", starts_text.empty() ? "" : ", ", s.x(), s.y());
    starts_text += line;
  }
  std::printf(
      "fitness: J of eq. (30), weights (100, 100, 1, 1), summed over the starts %s;\n"
      "         + %.4g per start that does not converge; cost model: %s\n"
      "box: %zu log10 exponents, Q entries %.3g decades wide, R entries %.3g, centred on Q = diag(%.3g, %.3g, "
      "%.3g, %.3g), R = %.3g\n",
      starts_text.c_str(), problem.penalty(), std::string(study::to_string(source)).c_str(),
      problem.space().dimensions(), o.q_decades, o.r_decades, std::pow(10.0, space.q_centre_log10[0]),
      std::pow(10.0, space.q_centre_log10[1]), std::pow(10.0, space.q_centre_log10[2]),
      std::pow(10.0, space.q_centre_log10[3]), std::pow(10.0, space.r_centre_log10));
  std::printf("protocol: population %d, %d iterations, %d repeat(s) (seeds %llu..%llu)\n\n", o.population, o.iterations,
              o.repeats, static_cast<unsigned long long>(o.seed),
              static_cast<unsigned long long>(o.seed + static_cast<std::uint64_t>(o.repeats) - 1));
  if (o.compare) {
    std::printf("%-9s %12s %12s %12s %12s %12s %8s %9s\n", "algorithm", "best J", "median J", "p25 J", "p75 J",
                "worst J", "evals", "wall [s]");
    for (const AlgorithmReport& r : reports) {
      const study::Spread s = study::spread_of(r.study.final_fitness());
      std::printf("%-9s %12.5g %12.5g %12.5g %12.5g %12.5g %8ld %9.1f\n", r.study.algorithm.c_str(), s.best, s.median,
                  s.p25, s.p75, s.worst, r.study.evaluations(), r.study.wall_s);
    }
    std::printf("\nmedian over repeats of the best J after each iteration:\n");
    for (const AlgorithmReport& r : reports) {
      std::vector<double> medians;
      for (std::size_t t = 0; t < r.study.repeats.front().result.best_f_history.size(); ++t) {
        std::vector<double> at_t;
        for (const study::TuningRepeat& rep : r.study.repeats) at_t.push_back(rep.result.best_f_history[t]);
        medians.push_back(study::quantile(at_t, 0.5));
      }
      std::printf("  %-5s %s\n", r.study.algorithm.c_str(), format_list(medians, "%.4g").c_str());
    }
    std::printf("\n");
  } else {
    const AlgorithmReport& r = reports.front();
    std::printf("%-6s %-6s %12s %6s %8s  best J after each iteration (0 = initial population)\n", "repeat", "seed",
                "best J", "evals", "wall[s]");
    for (std::size_t k = 0; k < r.study.repeats.size(); ++k) {
      const study::TuningRepeat& rep = r.study.repeats[k];
      std::printf("%-6zu %-6llu %12.5g %6ld %8.2f  %s\n", k + 1, static_cast<unsigned long long>(rep.seed),
                  rep.result.best_f, rep.result.evaluations, rep.wall_s,
                  format_list(rep.result.best_f_history, "%.4g").c_str());
    }
    const study::Spread s = study::spread_of(r.study.final_fitness());
    std::printf("\nbest J %.5g, median %.5g, p25 %.5g, p75 %.5g, worst %.5g; %ld evaluations in %.1f s (%.0f / s)\n\n",
                s.best, s.median, s.p25, s.p75, s.worst, r.study.evaluations(), r.study.wall_s,
                static_cast<double>(r.study.evaluations()) / r.study.wall_s);
  }
}

int run(const Options& o) {
  const StudySetup u = set_up(o);
  const study::TuningProblem& problem = *u.problem;
  const CornerCheck corner{problem.evaluate(problem.space().decode(problem.space().bounds().lower))};
  std::vector<AlgorithmReport> reports;
  for (const std::string& name : u.algorithms) reports.push_back(tune_with(o, u, name));
  const std::size_t overall = best_report(reports);

  nlohmann::json by_algorithm = nlohmann::json::object();
  for (const AlgorithmReport& r : reports) by_algorithm[r.study.algorithm] = report_json(problem, r, corner);
  write_files(o, u, reports, overall, by_algorithm);
  if (o.json) {
    // --compare: one key per algorithm (the documented format); one algorithm: its report itself.
    std::printf("%s\n", (o.compare ? by_algorithm : by_algorithm[reports.front().study.algorithm]).dump().c_str());
    return 0;
  }
  print_tables(o, u, reports);
  std::printf("%s", tuned_text(problem, reports[overall], corner).c_str());
  if (!o.out_file.empty()) std::printf("written: %s\n", o.out_file.c_str());
  return 0;
}

}  // namespace

void add_tune_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "Tune the NR-ESC's EKF Q and R (paper section 5.2, Table 1) with GA, PSO, PIO or IPIO on J of eq. (30)");
  cmd->add_option("--algo", o->algorithm, "ga, pso, pio or ipio")->capture_default_str();
  cmd->add_flag("--compare", o->compare, "run all four algorithms with the same protocol and print one table");
  cmd->add_option("--repeats", o->repeats, "independent runs per algorithm (seeds SEED, SEED+1, ...)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the first repeat")->capture_default_str();
  cmd->add_option("--scenario", o->scenario_path,
                  "scenario YAML whose first follower is tuned (default: paper-single)");
  cmd->add_option("--threads", o->threads, "fitness-evaluation threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--population", o->population, "individuals per generation (Table 1: 32)")->capture_default_str();
  cmd->add_option("--iterations", o->iterations, "iterations after the initial population (Table 1: 15)")
      ->capture_default_str();
  cmd->add_option("--q-decades", o->q_decades, "width of the box per Q entry, decades, centred on the scenario's Q")
      ->capture_default_str();
  cmd->add_option("--r-decades", o->r_decades, "width of the box per R entry, decades, centred on the scenario's R")
      ->capture_default_str();
  cmd->add_option("--start", o->starts, "start Y,Z in spans, repeatable (default: 2.4,0.6 and 2.6,0.7)");
  cmd->add_option("--model", o->cost_model, "Delta C_D source of the runs: table (fast) or wake (full model)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object instead of the tables");
  cmd->add_option("--out", o->out_file,
                  "write the tuned Q and R (YAML: q_diag, r_diag) for --tuned or a scenario's nr:");
  cmd->add_option("--data", o->data_dir, "write history.csv, flock.csv, tune.json and figures to this folder");
  cmd->add_flag("--no-plot", o->no_plot, "with --data: skip the figures");
  cmd->add_flag("--no-check", o->no_check, "skip re-running the tuned Q and R on the full wake model");
  cmd->add_option("--sensitivity", o->sensitivity_step,
                  "also print the fitness with each log10 coordinate moved by -/+ this many decades");
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace upwash::lab
