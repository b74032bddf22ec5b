// libFuzzer: raw CDR through the built vendor's deserialiser (upwash/dds/serialized.hpp, the
// vendor's own code) into the project's validation (finite()). The first byte picks the message
// type (modulo their number); the rest is the payload as it travels: the encapsulation header,
// then CDR. Refused, or decoded and checked: anything else (a crash, an exception out of the
// vendor's code, a sanitizer report) is a finding. Seeds: fuzz_cdr_seeds DIR.
#include <cstddef>
#include <cstdint>
#include <span>

#include "samples.hpp"
#include "upwash/dds/finite.hpp"
#include "upwash/dds/serialized.hpp"
#include "upwash/dds/topics.hpp"

namespace {

volatile bool g_finite;  // the check's result, kept so that it is computed

template <class Msg>
void decode(std::span<const std::uint8_t> bytes) {
  if (const std::optional<Msg> m = upwash::dds::deserialize<Msg>(bytes)) g_finite = upwash::dds::finite(*m);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t which = data[0] % upwash::dds::kTopicCount;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  std::size_t i = 0;
  upwash::dds::testing::for_each_message([&]<class Msg>() {
    if (i++ == which) decode<Msg>(bytes);
  });
  return 0;
}
