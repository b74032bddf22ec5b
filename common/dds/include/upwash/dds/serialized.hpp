// One sample as it travels, outside any participant: serialized and deserialised by the built
// vendor's own code, the code its writers and readers run. For the CDR fuzzer of tests/fuzz and
// its seeds, and for tests; a service never needs these.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace upwash::dds {

/// `sample` as its writer sends it: the 4-byte encapsulation header, then the CDR the vendor
/// writes. Throws Error where a write would (a string longer than its IDL bound). Defined for
/// every message type.
template <class Msg>
std::vector<std::uint8_t> serialize(const Msg& sample);

/// `bytes` (encapsulation header, then CDR) deserialised as a `Msg` by the vendor's deserialiser
/// and converted as a reader converts what it takes; nullopt when the vendor refuses them. Adds no
/// check or catch of its own: whatever the vendor's code does with bad bytes (refuse, crash,
/// assert, throw) is what the caller sees, which is what a fuzzer looks for. Defined for every
/// message type.
template <class Msg>
std::optional<Msg> deserialize(std::span<const std::uint8_t> bytes);

}  // namespace upwash::dds
