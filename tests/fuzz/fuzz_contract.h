// What the differential fuzz target holds a kernel to: the kernels' contract. Outside it a
// failure says nothing about watertightness, so such cases are skipped, not judged:
//  - a valid case (what a case file may hold: finite coordinates, a non-zero direction,
//    0 <= tnear < tfar, tfar possibly infinite);
//  - no float overflow inside a watertight-family kernel. docs/band.md: the band does not
//    cover overflow (products of sheared coordinates above about 2^64), and neither does
//    the paper's argument. The bound is a priori, from the inputs alone: with M the largest
//    |vertex - origin| coordinate and D the largest |direction| coordinate, the sheared
//    coordinates are below 4M, the edge functions below 32 M^2, the scaled depth T below
//    192 M^3 / D and 1/D is the shear's scale; each must stay below 2^120.
// Underflow is inside the contract: the case is judged, and a failure on a pair whose float
// computation underflows lies outside the paper's premise (oracle/premise.h), which the
// target does not hold the kernels to.
#pragma once

#include "geometry/case.h"

namespace wtcheck::fuzz {

// Why `c` is outside the contract, or nullptr when it is inside.
const char* outside_contract(const Case& c);

}  // namespace wtcheck::fuzz
