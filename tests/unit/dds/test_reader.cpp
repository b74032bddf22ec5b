// Reader::take_each: every sample handed over once, oldest first, also when the callback takes
// from another reader on the same thread through the same instantiation (whose buffer it reuses).
#include <gtest/gtest.h>

#include <functional>

#include "samples.hpp"
#include "support.hpp"

namespace upwash::dds::testing {
namespace {

TEST(Reader, TakeEachHandsOverEverySampleOnceEvenWhenNested) {
  const std::int32_t domain = test_domain(23);
  Participant aircraft(options(domain, "test/aircraft"));
  Participant service(options(domain, "test/service"));
  Writer<Pose> to_outer(aircraft, {.partition = "outer"});
  Writer<Pose> to_inner(aircraft, {.partition = "inner"});
  Reader<Pose> outer(service, {.partition = "outer"});
  Reader<Pose> inner(service, {.partition = "inner"});
  ASSERT_TRUE(to_outer.wait_for_matched(1, kDiscoveryTimeout));
  ASSERT_TRUE(to_inner.wait_for_matched(1, kDiscoveryTimeout));
  for (std::uint64_t k = 1; k <= 3; ++k) {
    Pose p = make_sample<Pose>(1);
    p.tick = k;
    to_outer.write(p);
    p.tick = 10 + k;
    to_inner.write(p);
  }
  ASSERT_TRUE(outer.wait(5s));
  ASSERT_TRUE(inner.wait(5s));
  std::this_thread::sleep_for(200ms);  // the rest of the samples too, so that the first batches hold all

  // One callback type for both, so that both calls share take_each's per-thread buffer.
  using Callback = std::function<void(const Pose&)>;
  std::vector<std::uint64_t> outer_ticks, inner_ticks;
  const Callback to_inner_ticks = [&](const Pose& q) { inner_ticks.push_back(q.tick); };
  const Callback to_outer_ticks = [&](const Pose& p) {
    outer_ticks.push_back(p.tick);
    inner.take_each(to_inner_ticks);  // must not disturb the batch being handed over
  };
  EXPECT_TRUE(eventually(5s, [&] {
    outer.take_each(to_outer_ticks);
    inner.take_each(to_inner_ticks);
    return outer_ticks.size() >= 3 && inner_ticks.size() >= 3;
  }));
  EXPECT_EQ(outer_ticks, (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(inner_ticks, (std::vector<std::uint64_t>{11, 12, 13}));
  EXPECT_EQ(outer.take_each([](const Pose&) {}), 0U) << "a sample is handed over once";
}

}  // namespace
}  // namespace upwash::dds::testing
