#include "upwash/config/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <climits>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace upwash::config {
namespace {

using params::Bound;
using params::Entries;

/// One YAML mapping as a parameter source: remembers which keys were read and refuses the rest.
/// Every error is one line: "SOURCE: KEY: REASON".
class Section : public params::Source {
 public:
  Section(const YAML::Node& node, std::string source, std::string path)
      : node_(node), source_(std::move(source)), path_(std::move(path)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail_at(path_, "expected a mapping");
  }

  [[noreturn]] void fail_at(const std::string& key_path, const std::string& reason) const {
    throw ScenarioError(source_ + ": " + (key_path.empty() ? std::string("(top level)") : key_path) + ": " + reason);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const override {
    fail_at(key_path(key), reason);
  }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  // Lookups go through a const node: yaml-cpp's non-const operator[] would insert the key.
  bool has(const std::string& key) const {
    const YAML::Node& n = node_;
    return n && n.IsMap() && n[key];
  }

  /// The node under `key`, or an undefined node (false in a test) when absent.
  YAML::Node get(const std::string& key) {
    seen_.insert(key);
    const YAML::Node& n = node_;
    if (has(key)) return n[key];
    static const YAML::Node empty_map(YAML::NodeType::Map);
    return empty_map["absent"];
  }

  std::optional<params::Value> take(const std::string& key) override {
    const YAML::Node n = get(key);
    if (!n) return std::nullopt;
    params::Value v;
    if (n.IsScalar()) {
      v.scalar = n.Scalar();
    } else if (n.IsSequence()) {
      v.shape = params::Value::Shape::List;
      for (const YAML::Node& item : n)
        v.items.push_back(item.IsScalar() ? std::optional<std::string>(item.Scalar()) : std::nullopt);
    } else {
      v.shape = params::Value::Shape::Other;
    }
    return v;
  }
  std::unique_ptr<params::Source> section(const std::string& key) override {
    return std::make_unique<Section>(get(key), source_, key_path(key));
  }
  Section child(const std::string& key) { return Section(get(key), source_, key_path(key)); }

  /// Refuse keys that were never read: a typo must not be silently ignored.
  void finish() const override {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!seen_.count(k)) fail(k, "unknown key");
    }
  }

 private:
  YAML::Node node_;
  std::string source_, path_;
  std::set<std::string> seen_;
};

/// Ids name DDS topics' keys and process names.
std::string id_reason(const std::string& id) {
  return id.empty() || id.size() > 31 ? "must be 1 to 31 characters" : "";
}

const params::Table<flight::SecondOrderParams>& second_order_table() {
  using R = params::Rows<flight::SecondOrderParams>;
  using P = flight::SecondOrderParams;
  static const params::Table<P> table({
      R::number("natural_freq_rps", &P::natural_freq_rps, "rad/s", Bound::Positive, "bandwidth of the position loop"),
      R::number("damping", &P::damping, "-", Bound::Positive, "damping ratio"),
      R::number("rate_limit_mps", &P::rate_limit_mps, "m/s", Bound::Positive, "largest speed relative to the target"),
      R::number("accel_limit_mps2", &P::accel_limit_mps2, "m/s^2", Bound::Positive,
                "largest acceleration relative to the target"),
  });
  return table;
}

/// The scenario's top-level scalars (`wake`, `leader` and `followers` are read by their own tables).
const params::Table<Scenario>& scenario_table() {
  using R = params::Rows<Scenario>;
  static const params::Table<Scenario> table({
      R::text("name", &Scenario::name, "the run's name"),
      R::word("clock", &Scenario::clock, kClockWords,
              "lockstep: ticks as fast as every process answers; wall: real time"),
      R::number("dt_s", &Scenario::dt_s, "s", Bound::Positive, "tick length"),
      R::number("duration_s", &Scenario::duration_s, "s", Bound::Positive, "run length"),
      R::integer("seed", &Scenario::seed, 0, 1000000000, "seed of every noise stream"),
      R::number("converge_radius_b", &Scenario::converge_radius_b, "b", Bound::Positive,
                "converged = within this many spans of the optimum, and stays"),
  });
  return table;
}

const params::Table<LeaderSpec>& leader_table() {
  using R = params::Rows<LeaderSpec>;
  static const params::Table<LeaderSpec> table({
      R::text("id", &LeaderSpec::id, "the leader's id", id_reason),
      R::section("aircraft", &LeaderSpec::aircraft, aero::aircraft_table(), "the leader's aircraft"),
      R::word("path", &LeaderSpec::path, kPathWords, "straight and level, or a lateral meander"),
      R::number("altitude_m", &LeaderSpec::altitude_m, "m", Bound::Any, "flight altitude"),
      R::length("meander_amplitude", &LeaderSpec::meander_amplitude_m, "lateral amplitude of the meander"),
      R::number("meander_period_s", &LeaderSpec::meander_period_s, "s", Bound::Positive, "period of the meander"),
  });
  return table;
}

/// A follower's own keys; `follows`, `controller`, the controllers' sections and `envelope` are read by hand.
const params::Table<FollowerSpec>& follower_table() {
  using R = params::Rows<FollowerSpec>;
  static const params::Table<FollowerSpec> table({
      R::text("id", &FollowerSpec::id, "the follower's id (default follower1, follower2, ...)", id_reason),
      R::section("aircraft", &FollowerSpec::aircraft, aero::aircraft_table(), "the follower's aircraft"),
      R::vector("start", &FollowerSpec::start_m, Entries::Lengths, "m or b",
                "required: start offset [x, y, z] in the leader's body frame, x < 0"),
      R::word("autopilot", &FollowerSpec::autopilot, kAutopilotWords, "how the aircraft follows its commands"),
      R::section("second_order", &FollowerSpec::second_order, second_order_table(), "the second-order autopilot"),
      R::number("noise_std", &FollowerSpec::noise_std, "-", Bound::NonNegative,
                "standard deviation of the Delta C_D measurement noise"),
  });
  return table;
}

FollowerSpec read_follower(Section s, const LeaderSpec& leader, const std::string& default_id) {
  FollowerSpec f;
  f.id = default_id;
  const params::Context spans{&leader.aircraft.span_m};
  const bool has_start = s.has("start");
  follower_table().read(f, s, spans);
  if (const std::optional<params::Value> follows = s.take("follows");
      follows && !(follows->shape == params::Value::Shape::Scalar && follows->scalar == leader.id))
    s.fail("follows", "only the leader '" + leader.id + "' can be followed (chains fly as offsets from it)");
  if (!has_start) s.fail("start", "required: [x, y, z] in the leader's body frame, e.g. [-3b, 2.4b, 0.6b]");
  if (!(f.start_m.x() < 0.0)) s.fail("start", "x must be behind the leader (< 0)");
  if (const std::optional<params::Value> word = s.take("controller")) {
    try {
      f.controller.choose(word->shape == params::Value::Shape::Scalar ? word->scalar : "");
    } catch (const std::invalid_argument& e) {
      s.fail("controller", e.what());
    }
  }
  for (std::size_t i = 0; i < esc::controller_types().size(); ++i) {
    const esc::ControllerType& type = esc::controller_types()[i];
    const std::unique_ptr<params::Source> section = s.section(type.word);
    type.read(f.controller.params_at(i), *section, spans);
    section->finish();
  }
  f.envelope = default_envelope(f.start_m, leader.aircraft.span_m);
  Section envelope = s.child("envelope");
  esc::envelope_table().read(f.envelope, envelope, spans);
  if (!(f.envelope.y_min_m < f.envelope.y_max_m)) envelope.fail("y_min", "must be below y_max");
  if (!(f.envelope.z_min_m < f.envelope.z_max_m)) envelope.fail("z_min", "must be below z_max");
  envelope.finish();
  const esc::SafetyEnvelope box(f.envelope, 1.0);
  if (f.start_m.norm() < f.envelope.min_separation_m)
    s.fail("start",
           "inside the minimum separation of " + std::to_string(f.envelope.min_separation_m) + " m from the leader");
  if (!box.contains(Eigen::Vector2d(f.start_m.y(), f.start_m.z())))
    s.fail("start", "outside the follower's envelope box");
  s.finish();
  return f;
}

/// "  key: value" lines of `table`'s rows (sections inline), each followed by "  # help" when asked.
template <class T>
std::string block(const params::Table<T>& table, const T& t, const std::string& indent, bool with_help) {
  std::string out;
  for (const auto& row : table.rows())
    out += indent + row.key + ": " + row.show(t) + (with_help ? "  # " + row.help : "") + "\n";
  return out;
}

}  // namespace

std::uint64_t Scenario::ticks() const { return static_cast<std::uint64_t>(std::llround(duration_s / dt_s)); }

esc::EnvelopeLimits default_envelope(const Eigen::Vector3d& start_m, double span_m) {
  esc::EnvelopeLimits e;
  const double side = start_m.y() >= 0.0 ? 1.0 : -1.0;
  // Stay on the start side: crossing behind the leader means flying through its downwash.
  e.y_min_m = side > 0 ? 0.25 * span_m : -4.0 * span_m;
  e.y_max_m = side > 0 ? 4.0 * span_m : -0.25 * span_m;
  e.z_min_m = -1.0 * span_m;
  e.z_max_m = 1.5 * span_m;
  e.x_m = start_m.x();
  e.min_separation_m = 1.0 * span_m;
  e.max_rate_mps = 5.0;
  return e;
}

Scenario paper_single_scenario() {
  Scenario sc;
  sc.name = "paper-single";
  const double b = sc.leader.aircraft.span_m;
  FollowerSpec f;
  f.id = "follower1";
  f.start_m = Eigen::Vector3d(-3.0 * b, 2.4 * b, 0.6 * b);
  f.envelope = default_envelope(f.start_m, b);
  sc.followers.push_back(f);
  return sc;
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": (yaml): " + e.msg + " at line " + std::to_string(e.mark.line + 1));
  }
  Section top(root, source, "");
  Scenario sc;
  scenario_table().read(sc, top);
  if (const std::optional<params::Value> d = top.take("description"); d && d->shape != params::Value::Shape::Scalar)
    top.fail("description", "expected a string");
  Section wake = top.child("wake");
  aero::wake_options_table().read(sc.wake, wake);
  wake.finish();

  Section leader = top.child("leader");
  leader_table().read(sc.leader, leader, params::Context{&sc.leader.aircraft.span_m});
  leader.finish();

  const YAML::Node followers = top.get("followers");
  if (!followers || !followers.IsSequence() || followers.size() == 0)
    top.fail("followers", "required: a list of at least one follower");
  std::set<std::string> ids{sc.leader.id};
  for (std::size_t i = 0; i < followers.size(); ++i) {
    const std::string path = "followers[" + std::to_string(i) + "]";
    FollowerSpec f = read_follower(Section(followers[i], source, path), sc.leader, "follower" + std::to_string(i + 1));
    if (!ids.insert(f.id).second) top.fail(path + ".id", "duplicate id '" + f.id + "'");
    sc.followers.push_back(std::move(f));
  }
  top.finish();
  if (sc.ticks() < 1) top.fail("duration_s", "shorter than one tick");
  return sc;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": (file): cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path);
}

std::string to_yaml(const Scenario& sc) {
  std::string o = "# resolved by upwash: every default filled in; lengths in metres\n";
  o += block(scenario_table(), sc, "", false);
  o += "wake:\n" + block(aero::wake_options_table(), sc.wake, "  ", true);
  o += "leader:\n" + block(leader_table(), sc.leader, "  ", false);
  o += "followers:\n";
  for (const FollowerSpec& f : sc.followers) {
    const std::string first = block(follower_table(), f, "    ", false);
    o += "  - " + first.substr(4);
    o += "    controller: " + f.controller.chosen() + "\n";
    for (std::size_t i = 0; i < esc::controller_types().size(); ++i) {
      const esc::ControllerType& type = esc::controller_types()[i];
      o += "    " + type.word + ": " + type.inline_yaml(f.controller.params_at(i)) + "\n";
    }
    o += "    envelope: " + esc::envelope_table().inline_yaml(f.envelope) + "\n";
  }
  return o;
}

std::vector<params::ParameterSet> parameter_sets() {
  std::vector<params::ParameterSet> sets{
      {"(top level)", "the run; also `description` (free text, ignored)", scenario_table().describe(Scenario{})},
      {"wake", "the wake model (also `--set` of `upwash-lab wake` and `map`)",
       aero::wake_options_table().describe(aero::WakeOptions{})},
      {"leader", "the formation's leader", leader_table().describe(LeaderSpec{})},
      {"followers[]", "each follower; also `follows` (the leader's id), `controller` and the sections below",
       follower_table().describe(FollowerSpec{})},
  };
  std::vector<std::string> words;
  for (const esc::ControllerType& type : esc::controller_types()) words.push_back(type.word);
  sets[3].rows.push_back({"controller", "", esc::controller_types().front().word, params::join(words, "|"),
                          "which controller flies; each has its section of parameters below"});
  for (const esc::ControllerType& type : esc::controller_types())
    sets.push_back({"followers[]." + type.word, type.title, type.describe()});
  sets.push_back({"followers[].envelope", "the safety envelope (defaults depend on the start side and the span)",
                  esc::envelope_table().describe(default_envelope(Eigen::Vector3d(-3.0, 1.0, 0.0), 9.144))});
  return sets;
}

std::string parameters_markdown() { return params::markdown(parameter_sets()); }

}  // namespace upwash::config
