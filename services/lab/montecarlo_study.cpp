#include "montecarlo_study.hpp"

#include "lab.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace upwash::lab {
namespace {

constexpr const char* kPartFormat = "upwash-lab montecarlo part 1";

/// FNV-1a, 64 bits, as 16 hex digits: a digest to tell inputs and files apart (not a defence against forgery).
std::string fnv1a64_hex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The checksum of a partial-result object (without its "checksum" key).
std::string checksum_of(const nlohmann::json& part) { return "fnv1a64:" + fnv1a64_hex(part.dump()); }

/// A double as JSON, exactly: a number (shortest round-trip form), or "inf", "-inf", "nan".
nlohmann::json exact(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}
double exact_double(const nlohmann::json& j) {
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    throw std::invalid_argument("'" + s + "' is not a number");
  }
  return j.get<double>();
}
nlohmann::json exact(const Eigen::Vector2d& v) { return {exact(v.x()), exact(v.y())}; }
Eigen::Vector2d exact_vector(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 2) throw std::invalid_argument("expected a pair of numbers");
  return {exact_double(j[0]), exact_double(j[1])};
}

nlohmann::json follower_record(const study::MonteCarloFollower& f, bool with_path) {
  nlohmann::json j = {{"id", f.id},
                      {"start_b", exact(f.start_b)},
                      {"converged", f.converged},
                      {"t_converge_s", exact(f.t_converge_s)},
                      {"final_error_b", exact(f.final_error_b)},
                      {"final_b", exact(f.final_b)},
                      {"drag_reduction_pct", exact(f.drag_reduction_pct)},
                      {"envelope_violation_ticks", f.envelope_violation_ticks},
                      {"worst_violation_m", exact(f.worst_violation_m)}};
  if (with_path) {
    nlohmann::json path = nlohmann::json::array();
    for (const Eigen::Vector2d& p : f.path_b) path.push_back(exact(p));
    j["path_b"] = std::move(path);
  }
  return j;
}

study::MonteCarloFollower follower_from(const nlohmann::json& j, bool with_path) {
  study::MonteCarloFollower f;
  f.id = j.at("id").get<std::string>();
  f.start_b = exact_vector(j.at("start_b"));
  f.converged = j.at("converged").get<bool>();
  f.t_converge_s = exact_double(j.at("t_converge_s"));
  f.final_error_b = exact_double(j.at("final_error_b"));
  f.final_b = exact_vector(j.at("final_b"));
  f.drag_reduction_pct = exact_double(j.at("drag_reduction_pct"));
  f.envelope_violation_ticks = j.at("envelope_violation_ticks").get<std::uint64_t>();
  f.worst_violation_m = exact_double(j.at("worst_violation_m"));
  if (with_path)
    for (const nlohmann::json& p : j.at("path_b")) f.path_b.push_back(exact_vector(p));
  return f;
}

nlohmann::json percentiles_json(const study::Percentiles& p) {
  return {{"p50", p.p50}, {"p90", p.p90}, {"max", p.max}};
}

/// montecarlo --json: the description with the summary's figures and the wall time.
nlohmann::json summary_json(const StudyRuns& study, const study::MonteCarloSummary& s) {
  nlohmann::json j = study.description;
  j["runs"] = s.runs;
  j["converged"] = s.converged;
  j["envelope_violations"] = s.envelope_violations;
  j["follower_runs"] = s.follower_runs;
  j["followers_converged"] = s.followers_converged;
  j["t_converge_s"] = percentiles_json(s.t_converge_s);
  j["final_error_b"] = percentiles_json(s.final_error_b);
  if (study.parts > 1) j["part"] = {study.part, study.parts};
  j["wall_s"] = study.wall_s;
  return j;
}

void write_out(const std::filesystem::path& dir, const nlohmann::json& summary, const StudyRuns& study) {
  std::filesystem::create_directories(dir);
  std::FILE* runs = std::fopen((dir / "runs.csv").c_str(), "w");
  std::FILE* paths = std::fopen((dir / "paths.csv").c_str(), "w");
  if (!runs || !paths) throw std::runtime_error(dir.string() + ": cannot be written");
  std::fprintf(runs,
               "run,follower,start_y_b,start_z_b,converged,t_converge_s,final_y_b,final_z_b,final_error_b,"
               "drag_reduction_pct,envelope_violation_ticks\n");
  std::fprintf(paths, "run,follower,t_s,y_b,z_b\n");
  const double dt_s = study.description.at("dt_s").get<double>();
  nlohmann::json full = summary;
  full["per_run"] = nlohmann::json::array();
  for (const study::MonteCarloRun& run : study.runs)
    for (const study::MonteCarloFollower& f : run.followers) {
      std::fprintf(runs, "%d,%s,%.6f,%.6f,%d,%.4f,%.6f,%.6f,%.6f,%.3f,%llu\n", run.index, f.id.c_str(), f.start_b.x(),
                   f.start_b.y(), f.converged ? 1 : 0, f.t_converge_s, f.final_b.x(), f.final_b.y(), f.final_error_b,
                   f.drag_reduction_pct, static_cast<unsigned long long>(f.envelope_violation_ticks));
      for (std::size_t k = 0; k < f.path_b.size(); ++k)
        std::fprintf(paths, "%d,%s,%.3f,%.6f,%.6f\n", run.index, f.id.c_str(),
                     static_cast<double>(k * kPathEveryTicks) * dt_s, f.path_b[k].x(), f.path_b[k].y());
      full["per_run"].push_back({{"run", run.index},
                                 {"follower", f.id},
                                 {"start_b", {f.start_b.x(), f.start_b.y()}},
                                 {"converged", f.converged},
                                 {"t_converge_s", f.t_converge_s},
                                 {"final_error_b", f.final_error_b},
                                 {"envelope_violation_ticks", f.envelope_violation_ticks}});
    }
  std::fclose(runs);
  std::fclose(paths);
  std::FILE* jf = std::fopen((dir / "montecarlo.json").c_str(), "w");
  if (!jf) throw std::runtime_error(dir.string() + ": cannot be written");
  std::fprintf(jf, "%s\n", full.dump(2).c_str());
  std::fclose(jf);
}

void print_text(const StudyRuns& study, const study::MonteCarloSummary& m) {
  const nlohmann::json& d = study.description;
  std::printf("montecarlo %s: %d runs, seed %llu, cost model %s\n", d.at("scenario").get<std::string>().c_str(), m.runs,
              static_cast<unsigned long long>(d.at("seed").get<std::uint64_t>()),
              d.at("cost_model").get<std::string>().c_str());
  if (study.parts > 1)
    std::printf("  part %d/%d of a study of %d runs: runs %d to %d\n", study.part, study.parts, d.at("runs").get<int>(),
                study.runs.front().index, study.runs.back().index);
  const nlohmann::json& region = d.at("region_b");
  if (region.contains("around_start")) {
    std::printf("  starts: y and z uniform within +-%.2f b of each follower's nominal start, at its x\n",
                region.at("around_start").get<double>());
  } else {
    const std::vector<double> y = region.at("y_abs").get<std::vector<double>>();
    const std::vector<double> z = region.at("z").get<std::vector<double>>();
    std::printf(
        "  starts: |y| uniform in [%.2f, %.2f] b, z uniform in [%.2f, %.2f] b, on each follower's side, at its x\n",
        y[0], y[1], z[0], z[1]);
  }
  for (const nlohmann::json& f : d.at("followers"))
    std::printf("  %-12s x = %.2f b, optimum (%.4f b, %.4f b)\n", f.at("id").get<std::string>().c_str(),
                f.at("x_b").get<double>(), f.at("optimum_b")[0].get<double>(), f.at("optimum_b")[1].get<double>());
  std::printf("converged: %d of %d runs (%d of %d follower runs)\n", m.converged, m.runs, m.followers_converged,
              m.follower_runs);
  std::printf("t_converge [s]: p50 %.2f, p90 %.2f, max %.2f\n", m.t_converge_s.p50, m.t_converge_s.p90,
              m.t_converge_s.max);
  std::printf("final distance from the optimum [b]: p50 %.4f, p90 %.4f, max %.4f\n", m.final_error_b.p50,
              m.final_error_b.p90, m.final_error_b.max);
  std::printf("envelope violations: %d runs\n", m.envelope_violations);
  std::printf("wall %.1f s (%.1f runs / s)\n", study.wall_s, m.runs / study.wall_s);
}

}  // namespace

nlohmann::json study_description(const config::Scenario& sc, const std::string& tuned_path,
                                 const study::MonteCarloSettings& settings, const std::vector<sim::Optimum>& optima) {
  const double b = sc.span_m();
  nlohmann::json followers = nlohmann::json::array();
  for (std::size_t i = 0; i < sc.followers.size(); ++i)
    followers.push_back({{"id", sc.followers[i].id},
                         {"x_b", sc.followers[i].start_m.x() / b},
                         {"optimum_b", {optima[i].y_m / b, optima[i].z_m / b}}});
  const study::StartRegion& g = settings.region;
  return {{"scenario", sc.name},
          {"scenario_digest", fnv1a64_hex(config::to_yaml(sc))},
          {"tuned_digest",
           tuned_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(fnv1a64_hex(read_bytes(tuned_path)))},
          {"dt_s", sc.dt_s},
          {"runs", settings.runs},
          {"seed", settings.seed},
          {"region_b", g.around_start_b > 0.0
                           ? nlohmann::json{{"around_start", g.around_start_b}}
                           : nlohmann::json{{"y_abs", {g.y_abs_min_b, g.y_abs_max_b}}, {"z", {g.z_min_b, g.z_max_b}}}},
          {"cost_model", std::string(study::to_string(settings.source))},
          {"followers", followers}};
}

std::string default_part_file(int part, int parts) {
  return "montecarlo-part-" + std::to_string(part) + "-of-" + std::to_string(parts) + ".json";
}

void save_part(const std::string& path, const StudyRuns& part) {
  nlohmann::json runs = nlohmann::json::array();
  for (const study::MonteCarloRun& run : part.runs) {
    nlohmann::json followers = nlohmann::json::array();
    for (const study::MonteCarloFollower& f : run.followers) followers.push_back(follower_record(f, part.has_paths));
    runs.push_back({{"run", run.index}, {"followers", std::move(followers)}});
  }
  nlohmann::json j = {{"format", kPartFormat},       {"part", {part.part, part.parts}}, {"study", part.description},
                      {"has_paths", part.has_paths}, {"runs", std::move(runs)},         {"wall_s", part.wall_s}};
  j["checksum"] = checksum_of(j);
  // Written beside, then renamed: a task stopped halfway (a preempted cluster job) leaves no part file.
  const std::string partial_path = path + ".partial";
  {
    std::ofstream out(partial_path);
    out << j.dump() << "\n";
    if (!out) throw std::runtime_error(path + ": cannot be written");
  }
  std::filesystem::rename(partial_path, path);
}

StudyRuns load_part(const std::string& path) {
  const std::string text = read_bytes(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": damaged or not a montecarlo part file (not JSON: byte " +
                             std::to_string(e.byte) + ")");
  }
  if (!j.is_object() || j.value("format", nlohmann::json()) != kPartFormat)
    throw std::runtime_error(path + ": not a montecarlo part file (no \"format\": \"" + kPartFormat + "\")");
  const auto checksum = j.find("checksum");
  if (checksum == j.end() || !checksum->is_string()) throw std::runtime_error(path + ": damaged (no checksum)");
  const std::string expected = checksum->get<std::string>();
  j.erase("checksum");
  if (checksum_of(j) != expected) throw std::runtime_error(path + ": damaged (checksum does not match its content)");
  try {
    StudyRuns part;
    part.description = j.at("study");
    part.part = j.at("part").at(0).get<int>();
    part.parts = j.at("part").at(1).get<int>();
    part.has_paths = j.at("has_paths").get<bool>();
    part.wall_s = j.at("wall_s").get<double>();
    for (const nlohmann::json& r : j.at("runs")) {
      study::MonteCarloRun run;
      run.index = r.at("run").get<int>();
      for (const nlohmann::json& f : r.at("followers")) run.followers.push_back(follower_from(f, part.has_paths));
      part.runs.push_back(std::move(run));
    }
    return part;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": damaged (" + e.what() + ")");
  }
}

void report(const StudyRuns& study, const ReportOptions& o) {
  const study::MonteCarloSummary summary = study::summarise(study.runs);
  const nlohmann::json j = summary_json(study, summary);
  if (!o.out_dir.empty()) {
    write_out(o.out_dir, j, study);
    if (!o.no_plot) run_plot("plot_montecarlo.py", {o.out_dir});
  }
  if (o.json)
    std::printf("%s\n", j.dump().c_str());
  else
    print_text(study, summary);
}

}  // namespace upwash::lab
