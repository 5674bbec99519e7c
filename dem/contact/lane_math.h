#pragma once
// The contact core's equations are written over the lane types of numerics/simd_lanes.h (generic,
// no physics) and call sqrt, abs and where unqualified, so that they read as the formulas. A
// GCC vector type has no namespace of its own, so argument-dependent lookup cannot find
// numerics::sqrt for it: the one using-directive below makes numerics' names visible in
// tribo::contact (also as contact::Lanes4 etc. to the engine's lane blocks), rather than a
// `numerics::` before every operation of every equation.
#include "numerics/simd_lanes.h"

namespace tribo::contact {
using namespace tribo::numerics;
}  // namespace tribo::contact
