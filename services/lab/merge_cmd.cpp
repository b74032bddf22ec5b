// upwash-lab merge: the parts of a Monte Carlo study (`montecarlo --part I/N`, each on any machine)
// into the result one `montecarlo` call with the same settings gives: the same summary and JSON
// (wall time aside: here the sum of the parts'), and with --out the same files.
#include "lab.hpp"
#include "montecarlo_study.hpp"

#include <optional>
#include <stdexcept>

namespace upwash::lab {
namespace {

struct Options {
  std::vector<std::string> part_files;
  bool json = false;
  std::string out_dir;
  bool no_plot = false;
};

/// `text`, cut to a readable length for a one-line message.
std::string shorten(const std::string& text) { return text.size() <= 60 ? text : text.substr(0, 57) + "..."; }

/// Where description `b` differs from `a`: "KEY B_VALUE, not A_VALUE" for the first such key.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (auto it = a.begin(); it != a.end(); ++it) {
    const auto other = b.find(it.key());
    if (other == b.end()) return it.key() + " missing";
    if (*other != it.value()) return it.key() + " " + shorten(other->dump()) + ", not " + shorten(it->dump());
  }
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) return it.key() + " not expected";
  return "no difference";
}

/// The whole study from the part files at `paths`: each part of one study exactly once. Throws
/// std::runtime_error naming the file (or the missing part) otherwise.
StudyRuns merge(const std::vector<std::string>& paths, bool need_paths) {
  Progress progress("merge");
  StudyRuns whole;
  std::vector<std::optional<std::vector<study::MonteCarloRun>>> runs_of_part;  // [part - 1]
  std::vector<std::string> file_of_part;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    StudyRuns part = load_part(paths[i]);
    const std::string& path = paths[i];
    const std::string name = std::to_string(part.part) + "/" + std::to_string(part.parts);
    if (i == 0) {
      whole.description = part.description;
      whole.parts = part.parts;
      whole.has_paths = true;
      runs_of_part.resize(static_cast<std::size_t>(part.parts));
      file_of_part.resize(static_cast<std::size_t>(part.parts));
    } else if (part.description != whole.description) {
      throw std::runtime_error(path + ": part of another study than " + paths[0] + " (" +
                               first_difference(whole.description, part.description) + ")");
    } else if (part.parts != whole.parts) {
      throw std::runtime_error(path + ": part " + name + ", but " + paths[0] + " is a part of " +
                               std::to_string(whole.parts) + ": one study split two ways");
    }
    if (part.part < 1 || part.part > whole.parts) throw std::runtime_error(path + ": damaged (part " + name + ")");
    const auto slot = static_cast<std::size_t>(part.part - 1);
    if (runs_of_part[slot])
      throw std::runtime_error(path + ": part " + name + " again (also " + file_of_part[slot] + ")");
    const study::RunRange range = study::slice_runs(whole.description.at("runs").get<int>(), part.part, part.parts);
    bool in_range = static_cast<int>(part.runs.size()) == range.size();
    for (std::size_t k = 0; in_range && k < part.runs.size(); ++k)
      in_range = part.runs[k].index == range.first + static_cast<int>(k);
    if (!in_range) throw std::runtime_error(path + ": damaged (its runs are not those of part " + name + ")");
    if (need_paths && !part.has_paths)
      throw std::runtime_error(path + ": carries no paths (its part ran without --out), which merge --out writes");
    whole.has_paths = whole.has_paths && part.has_paths;
    whole.wall_s += part.wall_s;
    runs_of_part[slot] = std::move(part.runs);
    file_of_part[slot] = path;
    progress.update(static_cast<double>(i + 1) / static_cast<double>(paths.size()));
  }
  for (std::size_t k = 0; k < runs_of_part.size(); ++k) {
    if (!runs_of_part[k]) {
      const int part = static_cast<int>(k) + 1;
      throw std::runtime_error("part " + std::to_string(part) + "/" + std::to_string(whole.parts) +
                               " is missing: no file given holds it (montecarlo --part writes it to " +
                               default_part_file(part, whole.parts) + ")");
    }
    whole.runs.insert(whole.runs.end(), std::make_move_iterator(runs_of_part[k]->begin()),
                      std::make_move_iterator(runs_of_part[k]->end()));
  }
  whole.part = whole.parts = 1;
  return whole;
}

}  // namespace

void add_merge_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Combine the parts of a Monte Carlo study (montecarlo --part I/N) into the result of one montecarlo call");
  cmd->add_option("parts", o->part_files, "the partial-result files, every part of one study once, any order")
      ->required();
  cmd->add_flag("--json", o->json, "print one JSON object instead of the summary (as montecarlo --json)");
  cmd->add_option(
      "--out", o->out_dir,
      "write runs.csv, paths.csv, montecarlo.json and fig12.png here (every part must have run with --out)");
  cmd->add_flag("--no-plot", o->no_plot, "with --out: skip the figure");
  cmd->callback([o, &exit_code] {
    report(merge(o->part_files, !o->out_dir.empty()), {o->json, o->out_dir, o->no_plot});
    exit_code = 0;
  });
}

}  // namespace upwash::lab
