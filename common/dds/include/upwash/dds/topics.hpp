// The topics: one per message type, named and typed in one place.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "upwash/dds/messages.hpp"

namespace upwash::dds {

/// One enumerator per topic, named after its message type.
enum class Topic {
#define UPWASH_DDS_TOPIC_ENUMERATOR(Msg) Msg,
  UPWASH_DDS_FOR_EACH_MESSAGE(UPWASH_DDS_TOPIC_ENUMERATOR)
#undef UPWASH_DDS_TOPIC_ENUMERATOR
};

/// Number of topics.
inline constexpr std::size_t kTopicCount = 0
#define UPWASH_DDS_COUNT_TOPIC(Msg) +1
    UPWASH_DDS_FOR_EACH_MESSAGE(UPWASH_DDS_COUNT_TOPIC)
#undef UPWASH_DDS_COUNT_TOPIC
    ;

/// Every topic, in declaration order.
inline constexpr std::array<Topic, kTopicCount> kAllTopics = {
#define UPWASH_DDS_TOPIC_LIST(Msg) Topic::Msg,
    UPWASH_DDS_FOR_EACH_MESSAGE(UPWASH_DDS_TOPIC_LIST)
#undef UPWASH_DDS_TOPIC_LIST
};

/// The topic a message type travels on: topic_of<Pose> == Topic::Pose. Not
/// defined for types that are not messages.
template <class Msg>
struct TopicOf;
#define UPWASH_DDS_TOPIC_OF(Msg)               \
  template <>                                  \
  struct TopicOf<Msg> {                        \
    static constexpr Topic value = Topic::Msg; \
  };
UPWASH_DDS_FOR_EACH_MESSAGE(UPWASH_DDS_TOPIC_OF)
#undef UPWASH_DDS_TOPIC_OF
template <class Msg>
inline constexpr Topic topic_of = TopicOf<Msg>::value;

/// The DDS topic name, e.g. "upwash/Pose".
std::string_view topic_name(Topic topic) noexcept;

/// The registered (fully qualified IDL) type name, e.g. "upwash::msg::Pose".
std::string_view type_name(Topic topic) noexcept;

/// True when the topic's type has a @key (one instance per aircraft or participant).
bool topic_is_keyed(Topic topic) noexcept;

/// The partition a follower's DragReply travels in, so that the wake-field
/// service's reply reaches only that follower's reader (not every client).
/// A reader that wants every reply (the recorder) uses kAllReplyPartitions.
std::string reply_partition(std::string_view follower_id);

/// Partition pattern matching every follower's reply partition.
inline constexpr std::string_view kAllReplyPartitions = "upwash.reply.*";

}  // namespace upwash::dds
