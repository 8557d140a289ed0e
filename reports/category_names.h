// Oracle category names in the order of oracle::Category, for report writers
// (which depend on campaign results only, not on the oracle).
#pragma once

namespace wtcheck {

inline constexpr const char* kCategoryNames[7] = {"interior", "edge",       "vertex",      "outside",
                                                  "parallel", "degenerate", "out_of_range"};

}  // namespace wtcheck
