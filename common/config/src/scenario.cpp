#include "upwash/config/scenario.hpp"

#include "upwash/params/numbers.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <climits>
#include <cstdio>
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
  /// A section of the same file for `node`, found at `key_path` (a list item).
  Section item(const YAML::Node& node, const std::string& key_path) const { return Section(node, source_, key_path); }

  /// Refuse keys that were never read: a typo must not be silently ignored.
  void finish() const override {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      // A complex key (`? [a, b]`, `? {a: 1}`) is no word: yaml-cpp would throw on reading it as
      // one (the scenario fuzzer found that ending the program with an uncaught exception).
      if (!kv.first.IsScalar())
        fail("(line " + std::to_string(kv.first.Mark().line + 1) + ")", "a key must be a plain word");
      const std::string k = kv.first.Scalar();
      if (!seen_.count(k)) fail(k, "unknown key");
    }
  }

 private:
  YAML::Node node_;
  std::string source_, path_;
  std::set<std::string> seen_;
};

/// Ids name DDS topics' keys and process names.
// An id names partitions (upwash.aircraft.ID), journal and log files and CSV cells, so it is a
// plain word: a control character, a NUL, a comma, '/', '*' or a space would break one of those
// (the scenario fuzzer found an id with \x01 and a NUL that did not survive the resolved file).
std::string id_reason(const std::string& id) {
  if (id.empty() || id.size() > 31) return "must be 1 to 31 characters";
  for (const char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-')
      return "must be letters, digits, '_' or '-' only";
  return "";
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

const params::Table<RecoveryPolicy>& recovery_table() {
  using R = params::Rows<RecoveryPolicy>;
  using P = RecoveryPolicy;
  static const params::Table<P> table({
      R::word("restart", &P::restart, kRestartWords,
              "on-failure: upwash-launch restarts a process that died (a signal or exit 1), and it resumes; never"),
      R::integer("max_restarts", &P::max_restarts, 0, 100, "restarts allowed per process over the run"),
      R::number("restart_backoff_s", &P::restart_backoff_s, "s", Bound::NonNegative,
                "delay before a process's first restart; doubles with each further one"),
      R::number("missing_timeout_s", &P::missing_timeout_s, "s", Bound::Positive,
                "lockstep: a participant silent this long (dead or frozen) fails the run; until then the run pauses"),
      R::number("stall_timeout_s", &P::stall_timeout_s, "s", Bound::Positive,
                "lockstep: every participant alive but no tick done for this long fails the run, naming who holds it"),
      R::number("hold_after_s", &P::hold_after_s, "s", Bound::Positive,
                "wall clock: a follower without a fresh command or drag reply this long holds its last offset"),
      R::number("stand_off_after_s", &P::stand_off_after_s, "s", Bound::Positive,
                "wall clock: still nothing (or no Pose of the aircraft it follows) this long: it stands off"),
      R::number("stand_off_outboard_b", &P::stand_off_outboard_b, "b", Bound::NonNegative,
                "the stand-off station: this far outboard of where the follower is, same height, inside its envelope"),
      R::number("stand_off_rate_mps", &P::stand_off_rate_mps, "m/s", Bound::Positive,
                "how fast the commanded offset moves to the station and back (rejoin)"),
      R::number("max_age_s", &P::max_age_s, "s", Bound::Positive,
                "wall clock: the oldest input used, counted from the tick it belongs to: a drag reply or ESC command "
                "older on arrival is dropped (counted); the wake shard dead-reckons another aircraft from a Pose "
                "this old at most"),
  });
  return table;
}

const params::Table<LeaderSpec>& leader_table() {
  using R = params::Rows<LeaderSpec>;
  static const params::Table<LeaderSpec> table({
      R::text("id", &LeaderSpec::id, "the leader's id", id_reason),
      R::section("aircraft", &LeaderSpec::aircraft, aero::aircraft_table(), "the leader's aircraft"),
      R::word("path", &LeaderSpec::path, kPathWords, "straight and level, a lateral meander, or a constant-rate turn"),
      R::number("altitude_m", &LeaderSpec::altitude_m, "m", Bound::Any, "flight altitude"),
      R::length("lateral", &LeaderSpec::lateral_m, "world y of its path (formations abreast)"),
      R::length("along", &LeaderSpec::along_m, "world x at t = 0 (a formation ahead of another)"),
      R::length("meander_amplitude", &LeaderSpec::meander_amplitude_m, "lateral amplitude of the meander"),
      R::number("meander_period_s", &LeaderSpec::meander_period_s, "s", Bound::Positive, "period of the meander"),
      R::number("turn_rate_dps", &LeaderSpec::turn_rate_dps, "deg/s", Bound::Any,
                "path turn: constant yaw rate of the level turn (> 0 left); the wake trails straight along the "
                "current velocity, so it swings rigidly with the heading"),
      R::number("turn_start_s", &LeaderSpec::turn_start_s, "s", Bound::NonNegative, "path turn: when it begins"),
      R::number("turn_duration_s", &LeaderSpec::turn_duration_s, "s", Bound::NonNegative,
                "path turn: how long it lasts, then straight on the new heading"),
  });
  return table;
}

/// A follower's own keys; `follows`, `controller`, the controllers' sections and `envelope` are read by hand.
const params::Table<FollowerSpec>& follower_table() {
  using R = params::Rows<FollowerSpec>;
  static const params::Table<FollowerSpec> table({
      R::text("id", &FollowerSpec::id, "the follower's id (default follower1, follower2, ...)", id_reason),
      R::section("aircraft", &FollowerSpec::aircraft, aero::aircraft_table(), "the follower's aircraft"),
      R::text("follows", &FollowerSpec::follows, "the aircraft it flies behind: a leader or a follower (default: the first leader)", id_reason),
      R::vector("start", &FollowerSpec::start_m, Entries::Lengths, "m or b",
                "required: start offset [x, y, z] in the followed aircraft's body frame, x < 0"),
      R::word("autopilot", &FollowerSpec::autopilot, kAutopilotWords, "how the aircraft follows its commands"),
      R::section("second_order", &FollowerSpec::second_order, second_order_table(), "the second-order autopilot"),
      R::number("noise_std", &FollowerSpec::noise_std, "-", Bound::NonNegative,
                "standard deviation of the Delta C_D measurement noise per sample"),
      R::number("noise_fraction", &FollowerSpec::noise_fraction, "-", Bound::NonNegative,
                "the noise's standard deviation per sample (at dt_s) as a fraction of the follower's own induced "
                "drag C_L^2/(pi e0 AR), 0.01 = 1 %; instead of noise_std"),
      R::number("bias_drift_per_s", &FollowerSpec::bias_drift_per_s, "1/s", Bound::Any,
                "slow drift of the measurement's bias: fraction of the own induced drag per second, from 0 at t = 0"),
      R::number("reference_tau_s", &FollowerSpec::reference_tau_s, "s", Bound::NonNegative,
                "time constant of the low-pass of the followed aircraft's pose it flies relative to (0: none); "
                "1 lets a follower of a follower converge"),
  });
  return table;
}

FollowerSpec read_follower(Section s, const Scenario& sc, const std::string& default_id) {
  FollowerSpec f;
  f.id = default_id;
  f.follows = sc.leaders.front().id;
  const double span_m = sc.span_m();
  const params::Context spans{&span_m};
  const bool has_start = s.has("start");
  follower_table().read(f, s, spans);
  if (!has_start) s.fail("start", "required: [x, y, z] in the followed aircraft's body frame, e.g. [-3b, 2.4b, 0.6b]");
  if (!(f.start_m.x() < 0.0)) s.fail("start", "x must be behind the aircraft it follows (< 0)");
  if (f.noise_fraction > 0.0 && f.noise_std > 0.0)
    s.fail("noise_fraction", "give either noise_std (absolute) or noise_fraction (of the own induced drag)");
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
  f.envelope = default_envelope(f.start_m, span_m);
  Section envelope = s.child("envelope");
  esc::envelope_table().read(f.envelope, envelope, spans);
  if (!(f.envelope.y_min_m < f.envelope.y_max_m)) envelope.fail("y_min", "must be below y_max");
  if (!(f.envelope.z_min_m < f.envelope.z_max_m)) envelope.fail("z_min", "must be below z_max");
  envelope.finish();
  const esc::SafetyEnvelope box(f.envelope, 1.0);
  if (f.start_m.norm() < f.envelope.min_separation_m)
    s.fail("start", "inside the minimum separation of " + std::to_string(f.envelope.min_separation_m) + " m from '" +
                        f.follows + "', which it follows");
  if (!box.contains(Eigen::Vector2d(f.start_m.y(), f.start_m.z())))
    s.fail("start", "outside the follower's envelope box");
  s.finish();
  return f;
}

/// The followed aircraft of every follower exists and no chain closes on itself.
void check_follows(const Scenario& sc, const Section& top) {
  for (std::size_t i = 0; i < sc.followers.size(); ++i) {
    const std::string key = "followers[" + std::to_string(i) + "].follows";
    const int m = sc.find_member(sc.followers[i].follows);
    if (m < 0) top.fail_at(key, "unknown aircraft '" + sc.followers[i].follows + "'");
    if (m == static_cast<int>(sc.follower_member(i))) top.fail_at(key, "a follower cannot follow itself");
  }
  for (std::size_t i = 0; i < sc.followers.size(); ++i) {
    std::size_t m = sc.follower_member(i);
    std::string chain = sc.member_id(m);
    std::vector<bool> seen(sc.members(), false);
    seen[m] = true;
    while (m >= sc.leaders.size()) {
      m = sc.followed_member(m - sc.leaders.size());
      chain += " follows " + sc.member_id(m);
      if (seen[m])
        top.fail_at("followers[" + std::to_string(i) + "].follows",
                    "a cycle: " + chain + " (every chain must end at a leader)");
      seen[m] = true;
    }
  }
}

/// A distance for a message: "5.486 m".
std::string metres(double d_m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", d_m);
  return text;
}

/// Euclidean distance between two boxes (0 when they overlap).
double box_distance(const ReachBox& a, const ReachBox& b) {
  const Eigen::Vector3d gap = (a.lo_m - b.hi_m).cwiseMax(b.lo_m - a.hi_m).cwiseMax(0.0);
  return gap.norm();
}

/// Every pair of aircraft keeps the larger of their minimum separations, at the start and wherever
/// their envelopes let them go (the envelopes know the other aircraft).
void check_separation(const Scenario& sc, const Section& top) {
  const std::vector<ReachBox> reach = reach_boxes(sc);
  std::vector<Eigen::Vector3d> start(sc.members());
  for (std::size_t m = 0; m < sc.leaders.size(); ++m) {
    const LeaderSpec& l = sc.leaders[m];
    start[m] = Eigen::Vector3d(l.along_m, l.lateral_m, l.altitude_m);
  }
  for (std::size_t i = 0; i < sc.followers.size(); ++i) {  // chains resolve in any order: walk to the leader
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    std::size_t m = sc.follower_member(i);
    while (m >= sc.leaders.size()) {
      p += sc.followers[m - sc.leaders.size()].start_m;
      m = sc.followed_member(m - sc.leaders.size());
    }
    start[sc.follower_member(i)] = start[m] + p;
  }
  // A leader has no envelope: leaders keep the default minimum separation between them.
  const double leader_separation_m = default_envelope(Eigen::Vector3d::Zero(), sc.span_m()).min_separation_m;
  auto separation = [&](std::size_t m) {
    return m < sc.leaders.size() ? leader_separation_m : sc.followers[m - sc.leaders.size()].envelope.min_separation_m;
  };
  // The key that placed member m (b > a, so when b is a leader both are).
  auto key = [&](std::size_t m, bool at_start) {
    if (m < sc.leaders.size()) return "leaders[" + std::to_string(m) + "]." + (at_start ? "lateral" : "meander_amplitude");
    return "followers[" + std::to_string(m - sc.leaders.size()) + "]." + (at_start ? "start" : "envelope");
  };
  for (std::size_t a = 0; a < sc.members(); ++a)
    for (std::size_t b = a + 1; b < sc.members(); ++b) {
      const double need = std::max(separation(a), separation(b));
      const double at_start = (start[a] - start[b]).norm();
      if (at_start < need)
        top.fail_at(key(b, true), "starts " + metres(at_start) + " from '" + sc.member_id(a) +
                                           "', inside the minimum separation of " + metres(need));
      const double reach_gap = box_distance(reach[a], reach[b]);
      if (reach_gap < need)
        top.fail_at(key(b, false),
                    "its envelope lets it come within " + metres(reach_gap) + " of '" + sc.member_id(a) +
                        "' (minimum separation " + metres(need) + "): narrow the envelopes so they keep apart");
    }
}

/// A follower behind another follower must not dither at the same frequencies: its ESC would take
/// the dither of the aircraft ahead, felt through the wake, for the response to its own.
void check_dither(const Scenario& sc, const Section& top) {
  for (std::size_t i = 0; i < sc.followers.size(); ++i) {
    const std::size_t m = sc.followed_member(i);
    if (m < sc.leaders.size()) continue;
    const FollowerSpec& ahead = sc.followers[m - sc.leaders.size()];
    const std::optional<esc::Dither> mine = sc.followers[i].controller.dither(), theirs = ahead.controller.dither();
    if (mine && theirs && (mine->omega_y_rps == theirs->omega_y_rps || mine->omega_z_rps == theirs->omega_z_rps))
      top.fail_at("followers[" + std::to_string(i) + "]." + sc.followers[i].controller.chosen() + ".dither",
                  "the same dither frequency as '" + ahead.id +
                      "', which it follows: give it its own (omega_y_rps, omega_z_rps; the shipped chains alternate 30 and 44)");
  }
}

/// `leaders:` (a list) or, the one-leader short form, `leader:` (a mapping).
void read_leaders(Scenario& sc, Section& top) {
  if (top.has("leader") && top.has("leaders")) top.fail("leader", "give either `leader:` (one) or `leaders:` (a list)");
  auto read_one = [&](const YAML::Node& node, const std::string& path) {
    LeaderSpec l;
    Section s = top.item(node, path);
    leader_table().read(l, s, params::Context{&l.aircraft.span_m});
    s.finish();
    for (const LeaderSpec& other : sc.leaders)
      if (other.id == l.id) s.fail("id", "duplicate id '" + l.id + "'");
    sc.leaders.push_back(std::move(l));
  };
  if (!top.has("leaders")) {
    read_one(top.get("leader"), "leader");
    return;
  }
  const YAML::Node list = top.get("leaders");
  if (!list.IsSequence() || list.size() == 0) top.fail("leaders", "expected a list of at least one leader");
  for (std::size_t i = 0; i < list.size(); ++i) read_one(list[i], "leaders[" + std::to_string(i) + "]");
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

const std::string& Scenario::member_id(std::size_t m) const {
  return m < leaders.size() ? leaders[m].id : followers.at(m - leaders.size()).id;
}

const aero::AircraftParams& Scenario::member_aircraft(std::size_t m) const {
  return m < leaders.size() ? leaders[m].aircraft : followers.at(m - leaders.size()).aircraft;
}

int Scenario::find_member(std::string_view id) const noexcept {
  // A formation has a handful of aircraft: a linear scan beats hashing the id.
  for (std::size_t m = 0; m < members(); ++m)
    if (member_id(m) == id) return static_cast<int>(m);
  return -1;
}

std::size_t Scenario::followed_member(std::size_t follower) const {
  const int m = find_member(followers.at(follower).follows);
  if (m < 0) throw std::logic_error("followed_member: " + followers[follower].follows + " is not in the scenario");
  return static_cast<std::size_t>(m);
}

std::vector<ReachBox> reach_boxes(const Scenario& sc) {
  std::vector<ReachBox> boxes(sc.members());
  std::vector<bool> done(sc.members(), false);
  for (std::size_t m = 0; m < sc.leaders.size(); ++m) {
    const LeaderSpec& l = sc.leaders[m];
    const double swing = l.path == PathKind::Meander ? std::abs(l.meander_amplitude_m) : 0.0;
    boxes[m] = {Eigen::Vector3d(l.along_m, l.lateral_m - swing, l.altitude_m),
                Eigen::Vector3d(l.along_m, l.lateral_m + swing, l.altitude_m)};
    done[m] = true;
  }
  // Followers after the aircraft they follow: at most one pass per chain link (chains are acyclic).
  for (std::size_t pass = 0; pass < sc.followers.size(); ++pass)
    for (std::size_t i = 0; i < sc.followers.size(); ++i) {
      const std::size_t m = sc.follower_member(i), ahead = sc.followed_member(i);
      if (done[m] || !done[ahead]) continue;
      const esc::EnvelopeLimits& e = sc.followers[i].envelope;
      boxes[m] = {boxes[ahead].lo_m + Eigen::Vector3d(e.x_m, e.y_min_m, e.z_min_m),
                  boxes[ahead].hi_m + Eigen::Vector3d(e.x_m, e.y_max_m, e.z_max_m)};
      done[m] = true;
    }
  return boxes;
}

esc::EnvelopeLimits default_envelope(const Eigen::Vector3d& start_m, double span_m) {
  esc::EnvelopeLimits e;
  const double side = start_m.y() >= 0.0 ? 1.0 : -1.0;
  // Stay on the start side: crossing behind the leader means flying through its downwash.
  e.y_min_m = side > 0 ? 0.5 * span_m : -4.0 * span_m;
  e.y_max_m = side > 0 ? 4.0 * span_m : -0.5 * span_m;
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
  sc.leaders.emplace_back();
  const double b = sc.span_m();
  FollowerSpec f;
  f.id = "follower1";
  f.follows = sc.leaders.front().id;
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
  Section recovery = top.child("recovery");
  recovery_table().read(sc.recovery, recovery);
  if (!(sc.recovery.hold_after_s < sc.recovery.stand_off_after_s))
    recovery.fail("stand_off_after_s", "must be longer than hold_after_s");
  if (!(sc.recovery.max_age_s < sc.recovery.hold_after_s))
    recovery.fail("max_age_s", "must be shorter than hold_after_s");
  if (sc.recovery.max_age_s > static_cast<double>(kMaxAgeTicks) * sc.dt_s)
    recovery.fail("max_age_s", "must be at most " + std::to_string(kMaxAgeTicks) + " ticks (dt_s x " +
                                   std::to_string(kMaxAgeTicks) + ")");
  recovery.finish();

  read_leaders(sc, top);
  // reach_boxes (the load-time separation check) assumes every leader keeps its heading; a turn
  // swings each leader's followers about it, towards a neighbouring formation.
  for (std::size_t m = 0; m < sc.leaders.size() && sc.leaders.size() > 1; ++m)
    if (sc.leaders[m].path == PathKind::Turn)
      top.fail("leaders[" + std::to_string(m) + "].path", "a turn is allowed with one leader only");
  const YAML::Node followers = top.get("followers");
  if (!followers || !followers.IsSequence() || followers.size() == 0)
    top.fail("followers", "required: a list of at least one follower");
  std::set<std::string> ids;
  for (const LeaderSpec& l : sc.leaders) ids.insert(l.id);
  for (std::size_t i = 0; i < followers.size(); ++i) {
    const std::string path = "followers[" + std::to_string(i) + "]";
    FollowerSpec f = read_follower(top.item(followers[i], path), sc, "follower" + std::to_string(i + 1));
    if (!ids.insert(f.id).second) top.fail(path + ".id", "duplicate id '" + f.id + "'");
    sc.followers.push_back(std::move(f));
  }
  check_follows(sc, top);
  check_separation(sc, top);
  check_dither(sc, top);
  top.finish();
  // Tick k's time is k * dt_s and ticks() rounds duration_s / dt_s to a whole number: both are
  // exact only up to 2^53 ticks (and the rounding is undefined far beyond).
  if (!(sc.duration_s / sc.dt_s <= 9007199254740992.0))
    top.fail("duration_s", params::format_double(sc.duration_s) + " s is more than 2^53 ticks of dt_s " +
                               params::format_double(sc.dt_s) + " s, beyond which tick times are not exact");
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
  o += "recovery:\n" + block(recovery_table(), sc.recovery, "  ", true);
  o += "leaders:\n";
  for (const LeaderSpec& l : sc.leaders) o += "  - " + block(leader_table(), l, "    ", false).substr(4);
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
      {"recovery", "what a distributed run does when a process dies or hangs (docs/PROTOCOL.md, Faults)",
       recovery_table().describe(RecoveryPolicy{})},
      {"leaders[]", "each leader (or `leader:`, one mapping, for a single leader)", leader_table().describe(LeaderSpec{})},
      {"followers[]", "each follower; also `controller` and the sections below",
       follower_table().describe(FollowerSpec{})},
  };
  std::vector<std::string> words;
  for (const esc::ControllerType& type : esc::controller_types()) words.push_back(type.word);
  sets.back().rows.push_back({"controller", "", esc::controller_types().front().word, params::join(words, "|"),
                          "which controller flies; each has its section of parameters below"});
  for (const esc::ControllerType& type : esc::controller_types())
    sets.push_back({"followers[]." + type.word, type.title, type.describe()});
  sets.push_back({"followers[].envelope", "the safety envelope (defaults depend on the start side and the span)",
                  esc::envelope_table().describe(default_envelope(Eigen::Vector3d(-3.0, 1.0, 0.0), 9.144))});
  return sets;
}

std::string parameters_markdown() { return params::markdown(parameter_sets()); }

}  // namespace upwash::config
