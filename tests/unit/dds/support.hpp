// Helpers for the DDS tests.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "upwash/dds/dds.hpp"

namespace upwash::dds::testing {

using namespace std::chrono_literals;

/// Generous bound for anything discovery-related (it takes 5-100 ms normally).
inline constexpr std::chrono::seconds kDiscoveryTimeout{10};

/// The test's own domain id: `base`, shifted by UPWASH_DDS_TEST_DOMAIN_OFFSET
/// so that the same test run again (e.g. with a vendor profile) gets another one.
inline std::int32_t test_domain(std::int32_t base) {
  const char* offset = std::getenv("UPWASH_DDS_TEST_DOMAIN_OFFSET");
  return base + (offset != nullptr ? std::atoi(offset) : 0);
}

/// Options for a participant of a test.
inline ParticipantOptions options(std::int32_t domain, std::string name, QosOptions qos = {}) {
  return {.domain_id = domain, .name = std::move(name), .qos = qos};
}

/// Polls `done()` every millisecond until it is true or `timeout` passes; its last value.
template <class Done>
bool eventually(std::chrono::nanoseconds timeout, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return done();
    std::this_thread::sleep_for(std::chrono::milliseconds{1});
  }
  return true;
}

/// Takes from `reader` until `count` samples are collected or `timeout` passes.
template <class Msg>
std::vector<Msg> take_until(Reader<Msg>& reader, std::size_t count, std::chrono::nanoseconds timeout) {
  std::vector<Msg> got;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    reader.wait(10ms);
    reader.take(got);
  }
  return got;
}

/// True when `a` and `b` hold the same samples, in any order.
template <class Msg>
bool same_samples(std::vector<Msg> a, const std::vector<Msg>& b) {
  if (a.size() != b.size()) return false;
  for (const Msg& m : b) {
    auto it = std::find(a.begin(), a.end(), m);
    if (it == a.end()) return false;
    a.erase(it);
  }
  return true;
}

}  // namespace upwash::dds::testing

#include <memory>
#include <string_view>

#include "samples.hpp"

namespace upwash::dds::testing {

/// One message type's way from a writer to a reader, for tests over every type.
class Lane {
 public:
  virtual ~Lane() = default;
  /// True once the writer and the reader have both matched a peer.
  virtual bool wait_matched(std::chrono::nanoseconds timeout) = 0;
  /// Writes make_sample<Msg>(seed).
  virtual void send(int seed) = 0;
  /// Waits for one sample; "" when it is make_sample<Msg>(seed), else what went wrong.
  virtual std::string expect(int seed, std::chrono::nanoseconds timeout) = 0;
};

template <class Msg>
class LaneOf final : public Lane {
 public:
  LaneOf(const Participant& sender, const Participant& receiver, const EndpointOptions& out, const EndpointOptions& in)
      : writer_(sender, out), reader_(receiver, in) {}
  bool wait_matched(std::chrono::nanoseconds timeout) override {
    return writer_.wait_for_matched(1, timeout) && reader_.wait_for_matched(1, timeout);
  }
  void send(int seed) override { writer_.write(make_sample<Msg>(seed)); }
  std::string expect(int seed, std::chrono::nanoseconds timeout) override {
    const std::vector<Msg> got = take_until(reader_, 1, timeout);
    const std::string topic(reader_.topic_name());
    if (got.size() != 1) return topic + ": received " + std::to_string(got.size()) + " samples, expected 1";
    if (!(got.front() == make_sample<Msg>(seed))) return topic + ": the sample changed on the way";
    return "";
  }

 private:
  Writer<Msg> writer_;
  Reader<Msg> reader_;
};

/// A lane for every message type, writing on `sender` into partition `out`,
/// reading on `receiver` from partition `in`.
inline std::vector<std::unique_ptr<Lane>> lanes_for_every_type(const Participant& sender, const Participant& receiver,
                                                               const EndpointOptions& out = {},
                                                               const EndpointOptions& in = {}) {
  std::vector<std::unique_ptr<Lane>> lanes;
  for_each_message([&]<class Msg>() { lanes.push_back(std::make_unique<LaneOf<Msg>>(sender, receiver, out, in)); });
  return lanes;
}

/// Sends one sample of every type per round (seeds 0 .. rounds-1) and checks
/// each arrives unchanged; returns the problems found (empty: all good).
inline std::vector<std::string> exchange_every_type(std::vector<std::unique_ptr<Lane>>& lanes, int rounds) {
  std::vector<std::string> problems;
  for (auto& lane : lanes) {
    if (!lane->wait_matched(kDiscoveryTimeout)) problems.push_back("a lane did not match");
  }
  if (!problems.empty()) return problems;
  for (int seed = 0; seed < rounds; ++seed) {
    for (auto& lane : lanes) lane->send(seed);
    for (auto& lane : lanes) {
      if (std::string problem = lane->expect(seed, 5s); !problem.empty()) problems.push_back(problem);
    }
  }
  return problems;
}

/// The helper process (tests/unit/dds/dds_peer.cpp).
inline std::string peer_program() { return UPWASH_DDS_PEER; }

}  // namespace upwash::dds::testing
