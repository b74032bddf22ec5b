// Keyed topics hold many instances, and KEEP_LAST depth counts per instance.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "support.hpp"

namespace upwash::dds::testing {
namespace {

TEST(Instances, OneWriterServesMoreThanTenAircraft) {
  const std::int32_t domain = test_domain(13);
  Participant a(options(domain, "test/a"));
  Participant b(options(domain, "test/b"));
  Writer<Pose> writer(a);
  Reader<Pose> reader(b);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  constexpr int kAircraft = 64;  // Fast DDS's default limit is 10 instances
  for (int i = 0; i < kAircraft; ++i) {
    Pose pose = make_sample<Pose>(i + 1);
    ASSERT_NO_THROW(writer.write(pose)) << "instance " << i;
  }
  const std::vector<Pose> got = take_until(reader, kAircraft, 5s);
  std::set<std::string> ids;
  for (const Pose& p : got) ids.insert(p.id);
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kAircraft));
  EXPECT_EQ(reader.status().sample_lost_count, 0);
}

TEST(Instances, OneFollowersFloodDoesNotDisplaceAnothersRequest) {
  const std::int32_t domain = test_domain(13);
  Participant wake(options(domain, "test/wake"));
  Participant followers(options(domain, "test/followers"));
  Reader<DragRequest> requests(wake);
  Writer<DragRequest> writer(followers);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  const int depth = topic_qos(Topic::DragRequest, {}).history_depth;
  const int flood = depth + 24;

  writer.write({.follower_id = "quiet", .tick = 1, .request_id = 1});
  for (int i = 1; i <= flood; ++i) {
    writer.write(
        {.follower_id = "noisy", .tick = static_cast<std::uint64_t>(i), .request_id = static_cast<std::uint64_t>(i)});
  }
  // Let everything arrive before taking, so the reader's history overflows.
  // Fast DDS 2.9 sometimes never reports the acknowledgment once KEEP_LAST has
  // overwritten unacknowledged samples (3 runs in 100), though the data is
  // there: the wait is a pause here, not a check.
  writer.wait_for_acknowledgments(500ms);
  std::map<std::string, std::vector<std::uint64_t>> by_follower;
  for (const DragRequest& r : requests.take()) by_follower[r.follower_id].push_back(r.request_id);

  ASSERT_EQ(by_follower["quiet"].size(), 1U) << "the quiet follower's request was displaced";
  const std::vector<std::uint64_t>& noisy = by_follower["noisy"];
  ASSERT_EQ(noisy.size(), static_cast<std::size_t>(depth)) << "KEEP_LAST should keep `depth` per instance";
  EXPECT_EQ(noisy.back(), static_cast<std::uint64_t>(flood)) << "the newest request must survive";
  EXPECT_EQ(noisy.front(), static_cast<std::uint64_t>(flood - depth + 1));
}

}  // namespace
}  // namespace upwash::dds::testing
