// upwash/dds/serialized.hpp: every message serialized and deserialised by the built vendor's own
// code comes back equal; every bytes cut short is refused, never read past its end (ASan would
// say so in the fuzz build); an empty buffer is refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <vector>

#include "samples.hpp"
#include "upwash/dds/serialized.hpp"
#include "upwash/dds/topics.hpp"

namespace upwash::dds::testing {
namespace {

TEST(Serialized, EveryMessageComesBackEqual) {
  for_each_message([]<class Msg>() {
    const Msg sample = make_sample<Msg>(3);
    const std::vector<std::uint8_t> bytes = serialize(sample);
    ASSERT_GT(bytes.size(), 4u);
    const std::optional<Msg> back = deserialize<Msg>(bytes);
    ASSERT_TRUE(back.has_value()) << topic_name(topic_of<Msg>);
    EXPECT_TRUE(*back == sample) << topic_name(topic_of<Msg>);
  });
}

TEST(Serialized, EveryCutIsRefused) {
  for_each_message([]<class Msg>() {
    const std::vector<std::uint8_t> bytes = serialize(make_sample<Msg>(5));
    // The CDR of a struct of fixed-size members ends with its last member: any shorter buffer
    // lacks part of it. (Alignment padding after the last member does not exist in CDR.)
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
      EXPECT_FALSE(deserialize<Msg>(cut).has_value()) << topic_name(topic_of<Msg>) << " cut to " << n << " of "
                                                      << bytes.size() << " bytes";
    }
  });
}

}  // namespace
}  // namespace upwash::dds::testing
