// upwash-esc: one follower's extremum seeking controller (docs/PROTOCOL.md). Parses flags; esc_node does the rest.
#include "esc_node.hpp"

int main(int argc, char** argv) {
  upwash::service::ServiceCli cli("upwash-esc",
                                  "one follower's extremum seeking controller: turns its DragSamples into "
                                  "EscCommands (and EscState for the record)");
  std::string id;
  cli.app().add_option("--id", id, "follower id from the scenario")->required();
  return cli.run(argc, argv,
                 [&](const upwash::service::ServiceContext& ctx) { return upwash::esc_service::run_esc(ctx, id); });
}
