#include "esc_node.hpp"

#include <memory>

#include "upwash/dds/dds.hpp"
#include "upwash/service/checks.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/runtime.hpp"
#include "upwash/service/wire_adapter.hpp"
#include "upwash/sim/factory.hpp"

namespace upwash::esc_service {
namespace {

using service::Invalid;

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
        samples_(rt_.participant(), dds::EndpointOptions{service::follower_partition(sc_.followers[follower].id)}) {
    rt_.require_matched(commands_, 2);  // our follower and the recorder
    rt_.require_matched(states_, 1);    // the recorder
    rt_.step_on(samples_);
    command_.follower_id = state_.follower_id = sc_.followers[follower].id;
  }

  /// Steps the controller for every valid sample of its follower until the run stops.
  int run() {
    if (!rt_.announce_ready()) return rt_.exit_code();
    rt_.run([this] {
      samples_.take_each([this](const dds::DragSample& s) { on_sample(s); });
      return true;
    });
    return rt_.exit_code();
  }

 private:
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
    commands_.write(command_);
    state_.tick = s.tick;
    service::to_message(seeker_->estimate(), state_);
    states_.write(state_);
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
  dds::EscCommand command_;
  dds::EscState state_;
  std::uint64_t next_ = 0;
};

}  // namespace

int run_esc(const service::ServiceContext& ctx, const std::string& id) {
  const int follower = service::AircraftIndex(ctx.scenario).find_follower(id);
  if (follower < 0) throw service::UsageError("--id " + id + ": no such follower in " + ctx.scenario_path);
  return EscNode(ctx, static_cast<std::size_t>(follower)).run();
}

}  // namespace upwash::esc_service
