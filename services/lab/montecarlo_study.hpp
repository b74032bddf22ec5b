// A Monte Carlo study as `upwash-lab montecarlo` and `upwash-lab merge` see it: its description
// (what identifies the study), its partial-result files (one per `montecarlo --part I/N`), and its
// report (the text or JSON summary and the --out files). One call and the merge of its parts
// report through the same code, so they print and write the same (wall time aside).
//
// A partial-result file is one JSON object:
//   format     "upwash-lab montecarlo part 1"
//   part       [I, N]
//   study      the description (study_description)
//   has_paths  whether each follower record carries its path (the part ran with --out)
//   runs       [{run, followers: [{id, start_b, converged, t_converge_s, final_error_b, final_b,
//               drag_reduction_pct, envelope_violation_ticks, worst_violation_m[, path_b]}]}], in run order;
//               numbers exact (shortest round-trip form; non-finite ones as "inf", "-inf", "nan")
//   wall_s     the part's wall time
//   checksum   "fnv1a64:HEX" of the object's compact dump without this key (catches a damaged file)
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/study/montecarlo.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace upwash::lab {

/// Keep one path point every this many ticks in --out (0.1 s at 1 kHz): enough for Fig. 12.
constexpr int kPathEveryTicks = 100;

/// The description of the study that `settings` runs on `scenario` (with the --tuned file at
/// `tuned_path` applied; empty: none) and whose followers' optima are `optima`: every input the runs
/// depend on, and what the report shows besides the runs. Keys: scenario (its name),
/// scenario_digest (of config::to_yaml(scenario)), tuned_digest (of the tuned file's bytes; null
/// without one), dt_s, runs (of the whole study), seed, region_b, cost_model, followers (id, x_b,
/// optimum_b). Parts belong to one study exactly when their descriptions are equal.
nlohmann::json study_description(const config::Scenario& scenario, const std::string& tuned_path,
                                 const study::MonteCarloSettings& settings, const std::vector<sim::Optimum>& optima);

/// A study's runs, or one slice of them, with the description of the study they belong to.
struct StudyRuns {
  nlohmann::json description;
  int part = 1, parts = 1;                 ///< slice `part` of `parts` (1 of 1: the whole study)
  std::vector<study::MonteCarloRun> runs;  ///< in run order
  bool has_paths = false;                  ///< the runs carry their paths (every kPathEveryTicks ticks)
  double wall_s = 0.0;                     ///< for a merge: the sum of the parts' wall times
};

/// The partial-result file `montecarlo --part I/N` writes when not told where.
std::string default_part_file(int part, int parts);
/// Writes `part` as a partial-result file at `path` (whole or not at all: written beside, then
/// renamed). Throws std::runtime_error if it cannot be written.
void save_part(const std::string& path, const StudyRuns& part);
/// Reads a partial-result file. Throws std::runtime_error "PATH: REASON" (one line) for a file that
/// cannot be read, is not a partial result, or is damaged.
StudyRuns load_part(const std::string& path);

/// How to report a study.
struct ReportOptions {
  bool json = false;     ///< one JSON object on stdout instead of the text summary
  std::string out_dir;   ///< when set: write runs.csv, paths.csv, montecarlo.json (and fig12.png) here
  bool no_plot = false;  ///< with out_dir: skip fig12.png
};

/// Summarises `study` (study::summarise, the one place the figures are computed), prints it and
/// writes the --out files.
void report(const StudyRuns& study, const ReportOptions& options);

}  // namespace upwash::lab
