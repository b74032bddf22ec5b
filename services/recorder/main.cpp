// upwash-recorder: the run's recorder (docs/PROTOCOL.md). Parses flags; recorder_node does the rest.
#include "recorder_node.hpp"

int main(int argc, char** argv) {
  upwash::service::ServiceCli cli("upwash-recorder",
                                  "records every topic of a run and writes the run folder (scenario.yaml, "
                                  "poses.csv, drag_samples.csv, esc_commands.csv, esc_state.csv, "
                                  "drag_replies.csv, aircraft.csv, summary.json) as the run goes");
  std::string out;
  cli.app()
      .add_option("--out", out, "run folder to write (created; with --resume, reopened and appended to)")
      ->required();
  return cli.run(argc, argv,
                 [&](const upwash::service::ServiceContext& ctx) { return upwash::recorder::run_recorder(ctx, out); });
}
