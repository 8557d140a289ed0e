#include "io/build_meta.h"

#include "wtcheck/build_info.h"

namespace wtcheck {

BuildMeta this_build() {
  return {build_info::compiler, build_info::flags, build_info::fp_flags, build_info::build_type,
          build_info::version};
}

}  // namespace wtcheck
