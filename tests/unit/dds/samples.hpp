// Test data shared by the DDS tests and their helper process: a distinct,
// reproducible sample of every message type, and a way to visit every type.
#pragma once

#include <cstdint>
#include <string>

#include "upwash/dds/messages.hpp"

namespace upwash::dds::testing {

/// Calls f.template operator()<Msg>() for every message type.
template <class F>
void for_each_message(F&& f) {
#define UPWASH_TEST_VISIT(Msg) f.template operator()<Msg>();
  UPWASH_DDS_FOR_EACH_MESSAGE(UPWASH_TEST_VISIT)
#undef UPWASH_TEST_VISIT
}

/// A value unique to (seed, field), with a fractional part that survives only an exact copy.
inline double value(int seed, int field) { return seed * 1000.0 + field + 0.1234567890123; }

/// An id; seed 0 gives one of the full wire length (31 characters).
inline std::string id(int seed, const char* prefix = "uav") {
  std::string text = std::string(prefix) + "-" + std::to_string(seed);
  if (seed == 0) text.resize(kMaxAircraftIdLength, 'x');
  return text;
}

inline std::uint64_t tick(int seed) { return 1'000'000'007ULL * static_cast<std::uint64_t>(seed + 1); }

/// A sample of Msg, different for each seed.
template <class Msg>
Msg make_sample(int seed);

template <>
inline AircraftInfo make_sample<AircraftInfo>(int s) {
  return {id(s),
          s % 2 == 0 ? AircraftRole::leader : AircraftRole::follower,
          s % 2 == 0 ? "" : id(s - 1),
          value(s, 1),
          value(s, 2),
          value(s, 3),
          value(s, 4),
          value(s, 5),
          value(s, 6)};
}
template <>
inline Pose make_sample<Pose>(int s) {
  return {id(s),       tick(s),     value(s, 1), value(s, 2), -value(s, 3),
          value(s, 4), value(s, 5), value(s, 6), value(s, 7), -value(s, 8)};
}
template <>
inline DragRequest make_sample<DragRequest>(int s) {
  return {id(s, "f"), tick(s), tick(s) + 3, value(s, 1), value(s, 2), value(s, 3), value(s, 4)};
}
template <>
inline DragReply make_sample<DragReply>(int s) {
  return {id(s, "f"), tick(s), tick(s) + 3, value(s, 1), -value(s, 2), s == 0 ? 0 : -s, s * 7};
}
template <>
inline DragSample make_sample<DragSample>(int s) {
  return {id(s, "f"),  tick(s),     value(s, 1), -value(s, 2), value(s, 3),
          value(s, 4), value(s, 5), value(s, 6), value(s, 7)};
}
template <>
inline EscCommand make_sample<EscCommand>(int s) {
  return {id(s, "f"), tick(s), value(s, 1), value(s, 2)};
}
template <>
inline EscState make_sample<EscState>(int s) {
  return {id(s, "f"),
          tick(s),
          value(s, 1),
          value(s, 2),
          {value(s, 3), value(s, 4), value(s, 5), value(s, 6)},
          {value(s, 7), value(s, 8), value(s, 9), value(s, 10)}};
}
template <>
inline ClockTick make_sample<ClockTick>(int s) {
  return {tick(s), value(s, 1), tick(s) * 2};
}
template <>
inline Progress make_sample<Progress>(int s) {
  std::string name = "esc/" + id(s);
  if (s == 0) name.resize(kMaxParticipantNameLength, 'p');
  std::string waiting_for = "EscCommand(" + id(s) + ", tick 1)";
  if (s == 0) waiting_for.resize(kMaxWaitReasonLength, 'w');
  return {name, tick(s), waiting_for};
}
template <>
inline FollowerStatus make_sample<FollowerStatus>(int s) {
  return {id(s), tick(s), value(s, 1), s % 4, value(s, 2), value(s, 3)};
}
template <>
inline RunControl make_sample<RunControl>(int s) {
  return {s % 2 == 0 ? run_command::start : run_command::stop, tick(s)};
}

}  // namespace upwash::dds::testing
