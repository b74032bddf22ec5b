// upwash-clock: the run's clock (docs/PROTOCOL.md). Parses flags; clock_node does the rest.
#include "clock_node.hpp"

int main(int argc, char** argv) {
  upwash::service::ServiceCli cli("upwash-clock",
                                  "the run's clock: waits for every process, publishes the ticks (lockstep: "
                                  "within a window of the slowest; wall: every dt), then stops the run. "
                                  "Prints 'progress DONE/TICKS' at most every 0.5 s and 'done' on stdout");
  int shards = 1, window = 4;
  cli.app().add_option("--shards", shards, "number of wake-field shards in the run")->capture_default_str();
  cli.app()
      .add_option("--window", window,
                  "lockstep window W: tick k is published once the recorder has done k + 1 - W "
                  "(1.." +
                      std::to_string(upwash::clock::kMaxWindow) + "); results do not depend on it")
      ->capture_default_str();
  return cli.run(argc, argv, [&](const upwash::service::ServiceContext& ctx) {
    return upwash::clock::run_clock(ctx, shards, window);
  });
}
