#include "esc_node.hpp"

#include <array>
#include <cstdio>
#include <memory>

#include "upwash/dds/dds.hpp"
#include "upwash/service/checks.hpp"
#include "upwash/service/journal.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/runtime.hpp"
#include "upwash/service/wire_adapter.hpp"
#include "upwash/sim/factory.hpp"

namespace upwash::esc_service {
namespace {

using service::Invalid;

/// One journal record: a sample the controller stepped on (the tick and the step's input).
struct StepRecord {
  std::uint64_t tick;
  double t_s, rel_y_m, rel_z_m, cost;
};

/// On DragSample(ID, k): one controller step, then EscCommand(ID, k + 1) and EscState(ID, k).
class EscNode {
 public:
  EscNode(const service::ServiceContext& ctx, std::size_t follower)
      : sc_(ctx.scenario),
        follower_(static_cast<int>(follower)),
        index_(sc_),
        wall_(sc_.clock == config::ClockMode::Wall),
        seeker_(sim::make_seeker(sc_.followers[follower], sc_.dt_s)),
        rt_(ctx, service::esc_name(sc_.followers[follower].id)),
        commands_(rt_.participant(), dds::EndpointOptions{service::follower_partition(sc_.followers[follower].id)}),
        states_(rt_.participant()),
        samples_(rt_.participant(), dds::EndpointOptions{service::follower_partition(sc_.followers[follower].id)}),
        journal_(ctx, rt_.name()) {
    rt_.require_matched(commands_, 2);  // our follower and the recorder
    rt_.require_matched(states_, 1);    // the recorder
    rt_.step_on(samples_);
    command_.follower_id = state_.follower_id = sc_.followers[follower].id;
    resume();
    rt_.progress().describe_wait([this] {
      return next_ < sc_.ticks() ? "DragSample(" + command_.follower_id + ", tick " + std::to_string(next_) + ")" : "";
    });
  }

  /// Steps the controller for every valid sample of its follower until the run stops.
  int run() {
    if (!rt_.announce_ready()) return rt_.exit_code();
    // Resumed: our history died with us, so a reader that died with us too (our follower, the
    // recorder) would never get the recent commands and states: published again (readers drop
    // the repeats); and again whenever the run waits (ServiceRuntime::repeat_while_waiting).
    publish_recent();
    rt_.repeat_while_waiting([this] { publish_recent(); });
    rt_.run([this] {
      samples_.take_each([this](const dds::DragSample& s) { on_sample(s); });
      return true;
    });
    return rt_.exit_code();
  }

 private:
  /// The last kTickHistoryDepth steps' commands and states, again.
  void publish_recent() {
    for (std::uint64_t k = next_ - std::min<std::uint64_t>(next_, recent_.size()); k < next_; ++k) {
      const Republished& r = recent_[k % recent_.size()];
      if (r.state.tick != k || r.command.follower_id.empty()) continue;  // wall clock: a tick without a sample
      commands_.write(r.command);
      states_.write(r.state);
    }
  }

  /// A restart: steps the controller through every journalled sample again (the outputs were
  /// published then), so that estimate, covariance, counters, dither phase and last command are
  /// exactly as they were; the next sample comes from the follower's history.
  void resume() {
    for (const StepRecord& r : journal_.replay()) {
      Republished& out = recent_[r.tick % recent_.size()];
      out.command = command_;
      out.command.tick = r.tick + 1;
      service::to_message(seeker_->step({r.t_s, Eigen::Vector2d(r.rel_y_m, r.rel_z_m), r.cost}), out.command);
      out.state = state_;
      out.state.tick = r.tick;
      service::to_message(seeker_->estimate(), out.state);
      next_ = r.tick + 1;
    }
    journal_.release_replay();
    rt_.progress().set(next_);
    if (next_ > 0) std::fprintf(stderr, "%s: resumed at tick %llu\n", rt_.who().c_str(), static_cast<unsigned long long>(next_));
  }

  void on_sample(const dds::DragSample& s) {
    const int f = index_.find_follower(s.follower_id);
    const auto detail = [&] { return s.follower_id + " tick " + std::to_string(s.tick); };
    service::InvalidData& invalid = rt_.invalid();
    if (f < 0) return invalid.drop(Invalid::unknown_id, dds::Topic::DragSample, detail);
    // In our follower's partition, but from another follower.
    if (f != follower_) return invalid.drop(Invalid::mismatch, dds::Topic::DragSample, detail);
    // Lockstep: exactly the next tick. Wall clock: any later tick (samples of late ticks are missing).
    if (!service::finite(s)) return invalid.drop(Invalid::non_finite, dds::Topic::DragSample, detail);
    if (s.tick < next_) return invalid.drop(Invalid::past_tick, dds::Topic::DragSample, detail);
    if (s.tick >= sc_.ticks() || (!wall_ && s.tick > next_))
      return invalid.drop(Invalid::future_tick, dds::Topic::DragSample, detail);

    esc::Sample sample = service::from_message(s);
    sample.t_s = static_cast<double>(s.tick) * sc_.dt_s;  // as run_scenario computes it
    command_.tick = s.tick + 1;
    service::to_message(seeker_->step(sample), command_);
    state_.tick = s.tick;
    service::to_message(seeker_->estimate(), state_);
    // Journalled before publishing (docs/PROTOCOL.md, Faults): a kill in between leaves a step
    // no reader got, which the restart publishes again with the recent ones.
    journal_.append({s.tick, sample.t_s, sample.position_m.x(), sample.position_m.y(), sample.cost});
    commands_.write(command_);
    states_.write(state_);
    recent_[s.tick % recent_.size()] = {command_, state_};
    next_ = s.tick + 1;
    rt_.progress().set(next_);  // not in the clock's barrier: carried by the repeats only
  }

  const config::Scenario& sc_;
  int follower_;
  service::AircraftIndex index_;
  bool wall_;
  std::unique_ptr<esc::ExtremumSeeker> seeker_;
  service::ServiceRuntime rt_;
  dds::Writer<dds::EscCommand> commands_;
  dds::Writer<dds::EscState> states_;
  dds::Reader<dds::DragSample> samples_;
  service::JournalOf<StepRecord> journal_;
  dds::EscCommand command_;
  dds::EscState state_;
  struct Republished {
    dds::EscCommand command;
    dds::EscState state;
  };
  std::array<Republished, dds::kTickHistoryDepth> recent_{};  ///< the last steps' outputs, by tick
  std::uint64_t next_ = 0;
};

}  // namespace

int run_esc(const service::ServiceContext& ctx, const std::string& id) {
  const int follower = service::AircraftIndex(ctx.scenario).find_follower(id);
  if (follower < 0) throw service::UsageError("--id " + id + ": no such follower in " + ctx.scenario_path);
  return EscNode(ctx, static_cast<std::size_t>(follower)).run();
}

}  // namespace upwash::esc_service
