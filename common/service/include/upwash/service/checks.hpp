// Is a sample's every number finite? (docs/PROTOCOL.md, "Invalid data")
//
// finite(msg) is generated from idl/upwash.idl for every message (every double
// and every array element finite): see "upwash/dds/finite.hpp".
#pragma once

#include "upwash/dds/finite.hpp"

namespace upwash::service {

using dds::finite;

}  // namespace upwash::service
