// upwash-uav: one aircraft of the formation (docs/PROTOCOL.md). Parses flags; uav_node does the rest.
#include "uav_node.hpp"

int main(int argc, char** argv) {
  upwash::service::ServiceCli cli("upwash-uav",
                                  "one aircraft of the formation: the leader flies its path, a follower flies "
                                  "its ESC's commands and measures its drag from the wake-field service");
  std::string id, fault;
  cli.app().add_option("--id", id, "aircraft id from the scenario (the leader's or a follower's)")->required();
  cli.app().add_option("--fault", fault,
                       "test-only fault injection: 'garbage' = also publish invalid samples every tick (a NaN "
                       "Pose under our id, a DragRequest from an unknown id, a DragSample with a NaN cost, an "
                       "EscCommand for another follower with a past tick); 'crash-at=TICK' = abort at that tick; "
                       "'stall-at=TICK' = from that tick on publish no Pose, alive (a stalled run)");
  return cli.run(argc, argv, [&](const upwash::service::ServiceContext& ctx) {
    return upwash::uav::run_uav(ctx, id, upwash::uav::parse_fault(fault));
  });
}
