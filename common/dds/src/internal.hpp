// Helpers shared by the vendor backends (private to common/dds).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

#include "upwash/dds/error.hpp"
#include "upwash/dds/participant.hpp"
#include "upwash/dds/reader.hpp"

namespace upwash::dds::detail {

/// Throws Error unless the options can be used (domain id range, durations >= 0).
void validate(const ParticipantOptions& options);

/// Throws Error when `value` is longer than the IDL bound `max_length` of `field`.
void require_bounded(std::string_view value, std::size_t max_length, std::string_view field);

/// The string in a fixed char array of `capacity` bytes, up to the first NUL.
std::string from_char_array(const char* chars, std::size_t capacity);

/// "<what> on <topic>: <reason>", the house style of Error messages.
std::string describe(std::string_view what, Topic topic, std::string_view reason);

/// Calls `done()` every millisecond until it is true or `timeout` passes;
/// returns its last value.
template <class Done>
bool poll_until(std::chrono::nanoseconds timeout, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return done();
    std::this_thread::sleep_for(std::chrono::milliseconds{1});
  }
  return true;
}

/// A reader's data-available callback, as both backends keep it: set() and clear() wait for a
/// call in progress, so once clear() returns the callback's owner may go away.
class DataCallback {
 public:
  /// Installs `callback` (empty: none).
  void set(std::function<void()> callback) {
    std::lock_guard lock(mutex_);
    callback_ = std::move(callback);
  }
  /// Calls the callback, if any (on the vendor's thread that delivered the data).
  void operator()() {
    std::lock_guard lock(mutex_);
    if (callback_) callback_();
  }

 private:
  std::mutex mutex_;
  std::function<void()> callback_;
};

}  // namespace upwash::dds::detail
