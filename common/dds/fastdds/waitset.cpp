// Fast DDS backend: WaitSet over the readers' ReadConditions plus a guard to wake it.
#include <algorithm>

#include "core.hpp"
#include "internal.hpp"

namespace upwash::dds::detail {

std::mutex& links_mutex() {
  static std::mutex mutex;
  return mutex;
}

WaitSetCore::WaitSetCore(const std::shared_ptr<ParticipantCore>& /*not needed: Fast DDS wait sets are free-standing*/) {
  waitset_.attach_condition(guard_);
}

WaitSetCore::~WaitSetCore() {
  std::lock_guard lock(links_mutex());
  for (ReaderCore* reader : readers_) {
    waitset_.detach_condition(reader->condition());
    reader->unlinked(this);
  }
  readers_.clear();
  waitset_.detach_condition(guard_);
}

void WaitSetCore::attach(ReaderCore& reader) {
  std::lock_guard lock(links_mutex());
  if (std::find(readers_.begin(), readers_.end(), &reader) != readers_.end()) return;
  waitset_.attach_condition(reader.condition());
  readers_.push_back(&reader);
  reader.linked(this);
}

void WaitSetCore::detach(ReaderCore& reader) {
  std::lock_guard lock(links_mutex());
  if (std::find(readers_.begin(), readers_.end(), &reader) == readers_.end()) return;
  forget(reader);
  reader.unlinked(this);
}

void WaitSetCore::forget(ReaderCore& reader) {
  waitset_.detach_condition(reader.condition());
  std::erase(readers_, &reader);
}

std::size_t WaitSetCore::wait(std::chrono::nanoseconds timeout) {
  fdds::ConditionSeq active;
  waitset_.wait(active, to_duration(timeout, false));  // RETCODE_TIMEOUT leaves `active` empty
  std::size_t ready = 0;
  for (const fdds::Condition* condition : active) {
    if (condition == &guard_) {
      guard_.set_trigger_value(false);
    } else {
      ++ready;
    }
  }
  return ready;
}

void WaitSetCore::wake() { guard_.set_trigger_value(true); }

}  // namespace upwash::dds::detail
