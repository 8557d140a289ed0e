// The build a result came from (compiler, flags, build type, version): recorded in every
// report so that a count can be traced to the arithmetic that produced it.
#pragma once

#include <string>

namespace wtcheck {

struct BuildMeta {
  std::string compiler, flags, fp_flags, build_type, version;
};

// This binary's build.
BuildMeta this_build();

}  // namespace wtcheck
