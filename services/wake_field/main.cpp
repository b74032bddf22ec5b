// upwash-wake: the wake-field service (docs/PROTOCOL.md). Parses flags; wake_node does the rest.
#include "wake_node.hpp"

int main(int argc, char** argv) {
  upwash::service::ServiceCli cli("upwash-wake",
                                  "the wake-field service: answers each follower's DragRequest with the "
                                  "superposed wakes of every aircraft it flies behind");
  int shard = 0, shards = 1;
  cli.app().add_option("--shard", shard, "this instance's shard number I, 0 <= I < N")->capture_default_str();
  cli.app()
      .add_option("--shards", shards,
                  "number of shards N; follower j (0-based, scenario order) is served by shard j % N")
      ->capture_default_str();
  return cli.run(argc, argv, [&](const upwash::service::ServiceContext& ctx) {
    return upwash::wake::run_wake(ctx, shard, shards);
  });
}
