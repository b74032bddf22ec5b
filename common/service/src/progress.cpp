#include "upwash/service/progress.hpp"

namespace upwash::service {

ProgressReporter::ProgressReporter(const dds::Participant& participant, std::string name, bool repeats_only)
    : writer_(participant), repeats_only_(repeats_only) {
  latest_.participant = std::move(name);
}

void ProgressReporter::write(SteadyClock::time_point now) {
  writer_.write(latest_);
  published_value_ = latest_.tick_done;
  published_ = true;
  held_back_ = false;
  last_ = now;
}

void ProgressReporter::publish(std::uint64_t tick_done) {
  latest_.tick_done = tick_done;
  write(SteadyClock::now());
}

void ProgressReporter::advance(std::uint64_t tick_done, SteadyClock::time_point now) {
  latest_.tick_done = tick_done;
  if (repeats_only_) return;
  if (!published_ || tick_done >= published_value_ + kProgressStride || tick_done < published_value_) {
    write(now);
  } else if (tick_done != published_value_ && !held_back_) {
    held_back_ = true;
    held_since_ = now;
  }
}

void ProgressReporter::publish_due(SteadyClock::time_point now) {
  if (!published_) return;
  if (held_back_ && now >= held_since_ + kProgressFlush) {
    write(now);
  } else if (now >= last_ + kProgressRepeat) {
    latest_.waiting_for = wait_reason_ ? wait_reason_() : std::string();
    if (latest_.waiting_for.size() > dds::kMaxWaitReasonLength) latest_.waiting_for.resize(dds::kMaxWaitReasonLength);
    write(now);
    latest_.waiting_for.clear();
  }
}

SteadyClock::time_point ProgressReporter::next_due() const noexcept {
  if (!published_) return SteadyClock::time_point::max();
  const auto repeat = last_ + kProgressRepeat;
  return held_back_ ? std::min(repeat, held_since_ + kProgressFlush) : repeat;
}

}  // namespace upwash::service
