// A process's journal: what it took, tick by tick, so that a restart can replay it and resume in
// exactly the state it had (docs/PROTOCOL.md, "Faults").
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include "upwash/service/cli.hpp"

namespace upwash::service {

/// A resume that cannot be done (a journal of another record size, unreadable): the process exits
/// kExitFatal, which the launcher does not restart.
class ResumeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Fixed-size records appended to STATE_DIR/NAME.journal ('/' in NAME becomes '_'), one write(2)
/// each and no user-space buffer: a record the process has appended survives its kill -9 (the
/// kernel holds it; a host crash is not covered: no fsync, which would cost a disk flush a tick).
/// Why replay rather than a snapshot of the state: every process's computation is a deterministic
/// function of what it took, tick by tick (that is what makes a distributed run equal the
/// in-process one), so replaying the inputs restores every bit of the state, the controllers'
/// internals and random streams included, with no serialiser per controller to keep in step.
///
/// Without a state dir the journal is off: append() does nothing and a resume is refused.
class Journal {
 public:
  /// Opens the journal of participant `name` for records of `record_bytes`: with
  /// `context.resume` reads back every whole record (a torn last one, from a kill during its
  /// write, is cut off), else starts it empty. Throws ResumeError, UsageError (--resume without
  /// --state-dir).
  Journal(const ServiceContext& context, const std::string& name, std::size_t record_bytes);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// The records read back on a resume, in order (empty on a fresh start).
  [[nodiscard]] std::size_t size() const noexcept { return replay_.size() / record_bytes_; }
  [[nodiscard]] const std::byte* record(std::size_t i) const noexcept { return replay_.data() + i * record_bytes_; }
  /// Appends one record. Throws std::runtime_error on a write error (a full disk).
  void append(const void* record);
  /// The read-back records are no longer needed.
  void release_replay() { std::vector<std::byte>().swap(replay_); }

 private:
  std::size_t record_bytes_;
  int fd_ = -1;
  std::filesystem::path path_;
  std::vector<std::byte> replay_;
};

/// A Journal of one trivially copyable record type.
template <class Record>
class JournalOf {
  static_assert(std::is_trivially_copyable_v<Record>, "journal records are written as bytes");

 public:
  JournalOf(const ServiceContext& context, const std::string& name) : journal_(context, name, sizeof(Record)) {}
  /// The records to replay (a resume), in order.
  [[nodiscard]] std::vector<Record> replay() const {
    std::vector<Record> out(journal_.size());
    for (std::size_t i = 0; i < out.size(); ++i) std::memcpy(&out[i], journal_.record(i), sizeof(Record));
    return out;
  }
  void release_replay() { journal_.release_replay(); }
  void append(const Record& r) { journal_.append(&r); }

 private:
  Journal journal_;
};

}  // namespace upwash::service
