// A test hook into the built vendor's converters (tests/unit/dds/test_schema.cpp).
#pragma once

namespace upwash::dds::detail {

/// `sample` converted to the vendor's generated wire type and back (the
/// generated to_wire and from_wire); throws Error where a write would (a string
/// longer than its IDL bound). Defined for every message type.
template <class Msg>
Msg through_wire(const Msg& sample);

}  // namespace upwash::dds::detail
