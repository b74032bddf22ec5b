// A scenario: who flies, where they start, which controller each follower runs, and the clock.
// Read from YAML (deploy/scenarios/*.yaml); every key is checked, and a bad file is refused with
// one line naming the file, the key and the reason.
#pragma once

#include "upwash/aero/wake_model.hpp"
#include "upwash/esc/controllers.hpp"
#include "upwash/flight/autopilot.hpp"
#include "upwash/params/table.hpp"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace upwash::config {

enum class ClockMode { Lockstep, Wall };
enum class AutopilotKind { Ideal, SecondOrder };
enum class PathKind { Straight, Meander, Turn };
enum class RestartPolicy { Never, OnFailure };

/// Each enum's words in scenario files (the controllers' words are their registration: esc/controllers.hpp).
inline constexpr std::array<params::Word<ClockMode>, 2> kClockWords{
    {{"lockstep", ClockMode::Lockstep}, {"wall", ClockMode::Wall}}};
inline constexpr std::array<params::Word<AutopilotKind>, 2> kAutopilotWords{
    {{"ideal", AutopilotKind::Ideal}, {"second-order", AutopilotKind::SecondOrder}}};
inline constexpr std::array<params::Word<PathKind>, 3> kPathWords{
    {{"straight", PathKind::Straight}, {"meander", PathKind::Meander}, {"turn", PathKind::Turn}}};
inline constexpr std::array<params::Word<RestartPolicy>, 2> kRestartWords{
    {{"never", RestartPolicy::Never}, {"on-failure", RestartPolicy::OnFailure}}};

/// What a distributed run does when one of its processes dies or hangs (docs/PROTOCOL.md, "Faults").
struct RecoveryPolicy {
  RestartPolicy restart = RestartPolicy::OnFailure;  ///< upwash-launch restarts a process that died
  int max_restarts = 3;                              ///< per process, over the run
  double restart_backoff_s = 0.5;                    ///< first restart's delay; doubles with each [s]
  double missing_timeout_s = 10.0;  ///< lockstep: a silent participant pauses the run this long, then fails it [s]
  double stall_timeout_s = 5.0;     ///< lockstep: everyone alive but no tick done for this long fails the run [s]
  // The followers' fail-safe (wall clock; flight::FailSafe).
  double hold_after_s = 0.2;         ///< no fresh command or drag reply this long: hold [s]
  double stand_off_after_s = 2.0;    ///< still nothing (or no Pose of the followed aircraft): stand off [s]
  double stand_off_outboard_b = 1.0;  ///< the station, outboard of where the follower is [b]
  double stand_off_rate_mps = 2.0;    ///< speed of the commanded offset in stand-off and rejoin [m/s]
  /// Wall clock: the oldest drag reply, ESC command or (at the wake shard) other aircraft's Pose
  /// used, counted from the tick it belongs to (docs/PROTOCOL.md, "Late data") [s].
  double max_age_s = 0.025;
};

/// recovery.max_age_s is at most this many ticks: the windows that hold late data (the follower's
/// outstanding requests, the recorder's stale window) are sized by it.
inline constexpr std::uint64_t kMaxAgeTicks = 256;

/// A leader: an aircraft that flies its own path.
struct LeaderSpec {
  std::string id = "leader";
  aero::AircraftParams aircraft;
  PathKind path = PathKind::Straight;
  double altitude_m = 1000.0;
  double lateral_m = 0.0;            ///< world y of its path's centre line (several formations abreast) [m]
  double along_m = 0.0;              ///< world x at t = 0 (a formation ahead of another) [m]
  double meander_amplitude_m = 0.0;  ///< lateral amplitude of the meander [m]
  double meander_period_s = 20.0;    ///< its period [s]
  /// `path: turn`: straight, then a level turn at this constant yaw rate (> 0: left), then straight.
  /// The wake model has no memory of the path: each tick it trails the leader's wake straight along
  /// its current velocity (wind axes), so in a turn the whole wake swings rigidly with the heading.
  /// The real wake follows the curved path: at 3 deg/s and 152 m/s (radius R = 2.9 km) it lies
  /// (3b)^2 / 2R = 0.13 m = 0.014 b towards the turn's centre from the straight legs at x = -3b
  /// (ignoring the wake's own descent and roll-up); that error is well inside the 0.05 b the
  /// studies ask for. A follower does feel the turn: the point it must hold rotates with the
  /// leader, so its autopilot lags it (docs/RESULTS.md, "Robustness"). One leader only (a check).
  double turn_rate_dps = 3.0;      ///< yaw rate of the turn [deg/s]
  double turn_start_s = 30.0;      ///< when the turn begins [s]
  double turn_duration_s = 30.0;   ///< how long it lasts [s] (3 deg/s for 30 s: a 90 deg turn)
};

/// One follower and its controller.
struct FollowerSpec {
  std::string id;
  std::string follows;  ///< the aircraft it flies behind (a leader or another follower)
  aero::AircraftParams aircraft;
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();  ///< start offset in the followed aircraft's body frame [m]
  esc::ControllerSettings controller;                 ///< which controller flies, and every controller's parameters
  esc::EnvelopeLimits envelope;
  AutopilotKind autopilot = AutopilotKind::Ideal;
  flight::SecondOrderParams second_order;
  double noise_std = 0.0;  ///< standard deviation of the Delta C_D measurement noise, per sample [-]
  /// The same as a fraction of the follower's own induced drag C_L^2 / (pi e0 AR), per sample at the
  /// scenario's dt (0.01: 1 %); used when > 0 (noise_std must then be 0). effective_noise_std() resolves.
  double noise_fraction = 0.0;
  /// Slow bias drift of the drag measurement: the bias grows by this fraction of the own induced
  /// drag per second from 0 at t = 0 [1/s].
  double bias_drift_per_s = 0.0;
  /// The measurement noise's standard deviation per sample [-]: noise_std, or noise_fraction times
  /// the own induced drag.
  double effective_noise_std() const {
    return noise_fraction > 0.0 ? noise_fraction * aircraft.own_induced_drag() : noise_std;
  }
  double reference_tau_s = 0.0;  ///< low-pass of the followed aircraft's pose it flies relative to [s]
};

/// A whole run.
struct Scenario {
  std::string name = "scenario";
  ClockMode clock = ClockMode::Lockstep;
  double dt_s = 1e-3;
  double duration_s = 20.0;
  std::uint64_t seed = 1;
  double converge_radius_b = 0.02;  ///< "converged" = within this many spans of the optimum, and stays
  aero::WakeOptions wake;
  RecoveryPolicy recovery;
  std::vector<LeaderSpec> leaders;  ///< at least one
  std::vector<FollowerSpec> followers;

  /// Number of ticks the run lasts (t = k dt, k = 0 .. ticks()-1).
  std::uint64_t ticks() const;
  /// The scenario's length unit b: the first leader's span [m] (results are reported in it).
  double span_m() const { return leaders.front().aircraft.span_m; }
  /// Number of aircraft. Members are numbered leaders first, then followers, both in file order:
  /// the order in which every run superposes their wakes.
  std::size_t members() const { return leaders.size() + followers.size(); }
  /// The id of member `member`.
  const std::string& member_id(std::size_t member) const;
  /// The aircraft of member `member`.
  const aero::AircraftParams& member_aircraft(std::size_t member) const;
  /// The member index of `id`, or -1.
  int find_member(std::string_view id) const noexcept;
  /// The member index of follower `follower`.
  std::size_t follower_member(std::size_t follower) const { return leaders.size() + follower; }
  /// The member index of the aircraft follower `follower` flies behind.
  std::size_t followed_member(std::size_t follower) const;
};

/// A refused scenario: what() is "FILE: KEY: REASON".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Read and validate a scenario file. Throws ScenarioError.
Scenario load_scenario(const std::string& path);
/// Parse scenario YAML text; `source` names it in error messages. Throws ScenarioError.
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);
/// The scenario as resolved (every default filled in), as YAML that parse_scenario accepts.
std::string to_yaml(const Scenario& scenario);

/// Lengths in config files: a number is metres, "2.4b" is spans of `span_m`. Throws std::invalid_argument.
using params::parse_length;

/// Every parameter set of a scenario file with its keys, units, defaults, ranges and help, in file order.
std::vector<params::ParameterSet> parameter_sets();
/// parameter_sets() as Markdown: docs/PARAMETERS.md's key list (`upwash-lab params --markdown`; a test checks).
std::string parameters_markdown();

/// Default envelope of a follower on the side of `start_m` (y > 0 left, y < 0 right), in the
/// followed aircraft's body frame: its own side from 0.5 b out, so that two followers mirrored
/// behind one aircraft always keep 1 b (the default minimum separation) between them.
esc::EnvelopeLimits default_envelope(const Eigen::Vector3d& start_m, double span_m);

/// Where every member can be, as a box in the world frame of the formation's nominal heading
/// (+x), assuming each leader keeps to its path and each follower's command to its envelope box
/// relative to the aircraft it follows (chains add up). The load-time separation check uses it.
struct ReachBox {
  Eigen::Vector3d lo_m, hi_m;
};
std::vector<ReachBox> reach_boxes(const Scenario& scenario);

/// The paper's single-follower setup (section 5.3): one leader, one NR-ESC follower starting at
/// (-3b, 2.4b, 0.6b), 20 s at 1 kHz. deploy/scenarios/paper-single.yaml says the same (a test checks).
Scenario paper_single_scenario();

/// The paper's two start points of section 5.2 at x = -3b, (y, z) in spans.
inline const std::vector<Eigen::Vector2d>& paper_starts_b() {
  static const std::vector<Eigen::Vector2d> starts{{2.4, 0.6}, {2.6, 0.7}};
  return starts;
}

}  // namespace upwash::config
