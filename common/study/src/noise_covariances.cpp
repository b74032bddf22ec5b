#include "upwash/study/noise_covariances.hpp"

#include <yaml-cpp/yaml.h>

#include "upwash/params/numbers.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace upwash::study {
namespace {

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::vector<double> read_positive_list(const YAML::Node& node, const std::string& source, const std::string& key) {
  const auto fail = [&](const std::string& reason) -> std::vector<double> {
    throw TunedFileError(source + ": " + key + ": " + reason);
  };
  if (!node) fail("missing");
  if (!node.IsSequence() || node.size() == 0) fail("expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string where = key + "[" + std::to_string(i) + "]";
    if (!node[i].IsScalar()) throw TunedFileError(source + ": " + where + ": expected a number");
    double v = 0.0;
    try {
      v = params::parse_double(node[i].Scalar());
    } catch (const std::invalid_argument& e) {
      throw TunedFileError(source + ": " + where + ": " + e.what());
    }
    if (!(v > 0.0)) throw TunedFileError(source + ": " + where + ": must be > 0, got '" + node[i].Scalar() + "'");
    out.push_back(v);
  }
  return out;
}

}  // namespace

std::string to_tuned_yaml(const NoiseCovariances& c, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << "q_diag: [";
  for (int i = 0; i < 4; ++i) out << (i ? ", " : "") << number_text(c.q_diag[i]);
  out << "]\nr_diag: [";
  for (std::size_t i = 0; i < c.r_diag.size(); ++i) out << (i ? ", " : "") << number_text(c.r_diag[i]);
  out << "]\n";
  return out.str();
}

NoiseCovariances parse_tuned_yaml(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw TunedFileError(source + ": (top level): not YAML: " + e.msg);
  }
  if (!root.IsMap()) throw TunedFileError(source + ": (top level): expected a mapping with q_diag and r_diag");
  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) throw TunedFileError(source + ": (top level): a key that is not a name");
    const std::string key = kv.first.Scalar();
    if (key != "q_diag" && key != "r_diag")
      throw TunedFileError(source + ": " + key + ": unknown key (a tuned file holds q_diag and r_diag only)");
  }
  NoiseCovariances c;
  const std::vector<double> q = read_positive_list(root["q_diag"], source, "q_diag");
  if (q.size() != 4) throw TunedFileError(source + ": q_diag: expected a list of 4 numbers");
  for (int i = 0; i < 4; ++i) c.q_diag[i] = q[i];
  c.r_diag = read_positive_list(root["r_diag"], source, "r_diag");
  return c;
}

void save_tuned_file(const std::string& path, const NoiseCovariances& c, const std::string& comment) {
  std::ofstream out(path);
  out << to_tuned_yaml(c, comment);
  if (!out) throw std::runtime_error(path + ": cannot be written");
}

NoiseCovariances load_tuned_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TunedFileError(path + ": (top level): cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_tuned_yaml(text.str(), path);
}

int apply_to_newton_raphson_followers(config::Scenario& scenario, const NoiseCovariances& c) {
  int changed = 0;
  for (config::FollowerSpec& f : scenario.followers) {
    if (!f.controller.chosen_is<esc::NewtonRaphsonParams>()) continue;
    esc::NewtonRaphsonFilter::Config& filter = f.controller.params<esc::NewtonRaphsonParams>().filter;
    if (c.r_diag.size() != 1 && c.r_diag.size() != static_cast<std::size_t>(filter.differences))
      throw std::invalid_argument("r_diag: has " + std::to_string(c.r_diag.size()) + " entries; follower " + f.id +
                                  " needs 1 or " + std::to_string(filter.differences) + " (nr.differences)");
    filter.q_diag = c.q_diag;
    filter.r_diag = c.r_diag;
    ++changed;
  }
  return changed;
}

}  // namespace upwash::study
