#include "upwash/service/invalid_data.hpp"

namespace upwash::service {

std::string_view describe(Invalid reason) noexcept {
  switch (reason) {
    case Invalid::non_finite:
      return "non-finite value";
    case Invalid::unknown_id:
      return "id not in the scenario";
    case Invalid::unsolicited:
      return "reply to a request never sent";
    case Invalid::past_tick:
      return "tick from the past";
    case Invalid::future_tick:
      return "tick too far ahead";
    case Invalid::mismatch:
      return "disagrees with the scenario";
    case Invalid::refused:
      return "error status";
    case Invalid::late:
      return "too late";
  }
  return "invalid";
}

InvalidData::InvalidData(std::string who, std::FILE* log) : who_(std::move(who)), log_(log) {}

bool InvalidData::count_and_is_first(Invalid reason, dds::Topic topic) noexcept {
  ++total_;
  return ++counts_[static_cast<std::size_t>(reason)][static_cast<std::size_t>(topic)] == 1;
}

void InvalidData::log_first(Invalid reason, dds::Topic topic, const std::string& detail) const {
  const std::string_view topic_text = dds::topic_name(topic), reason_text = describe(reason);
  std::fprintf(log_, "%s: dropped %.*s sample (%.*s): %s; further ones are only counted\n", who_.c_str(),
               static_cast<int>(topic_text.size()), topic_text.data(), static_cast<int>(reason_text.size()),
               reason_text.data(), detail.c_str());
  std::fflush(log_);
}

std::uint64_t InvalidData::count(Invalid reason, dds::Topic topic) const noexcept {
  return counts_[static_cast<std::size_t>(reason)][static_cast<std::size_t>(topic)];
}

void InvalidData::report() const {
  for (std::size_t r = 0; r < kInvalidKinds; ++r) {
    for (std::size_t t = 0; t < dds::kTopicCount; ++t) {
      if (counts_[r][t] == 0) continue;
      const std::string_view topic_text = dds::topic_name(static_cast<dds::Topic>(t));
      const std::string_view reason_text = describe(static_cast<Invalid>(r));
      std::fprintf(log_, "%s: dropped %llu %.*s samples (%.*s)\n", who_.c_str(),
                   static_cast<unsigned long long>(counts_[r][t]), static_cast<int>(topic_text.size()),
                   topic_text.data(), static_cast<int>(reason_text.size()), reason_text.data());
    }
  }
  std::fflush(log_);
}

}  // namespace upwash::service
