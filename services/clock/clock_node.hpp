// upwash-clock: starts the run, paces its ticks, stops it (docs/PROTOCOL.md steps 2 and 8, wall clock).
#pragma once

#include <cstdio>

#include "upwash/dds/qos.hpp"
#include "upwash/service/cli.hpp"

namespace upwash::clock {

/// Largest lockstep window: the ticks the Tick topic keeps per reader.
inline constexpr int kMaxWindow = dds::kTickHistoryDepth;

/// Runs the clock of a run with `shards` wake-field shards and lockstep window `window` until
/// the run ends; prints "progress DONE/TICKS" lines (at most every 0.5 s) and "done" to `out`.
/// Returns the exit code; throws service::UsageError on a bad --shards or --window.
int run_clock(const service::ServiceContext& context, int shards, int window, std::FILE* out = stdout);

}  // namespace upwash::clock
