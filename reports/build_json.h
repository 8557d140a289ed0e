// How every JSON report records the build that wrote it: a "build" object (compiler,
// flags, fp_flags, build_type) and the top-level "version". One writer, one reader.
#pragma once

#include <nlohmann/json.hpp>

#include "io/build_meta.h"
#include "reports/json_fields.h"

namespace wtcheck {

inline nlohmann::json build_to_json(const BuildMeta& b) {
  return {{"compiler", b.compiler}, {"flags", b.flags}, {"fp_flags", b.fp_flags}, {"build_type", b.build_type}};
}

// From a whole report: its "build" object and its "version".
inline BuildMeta build_from_json(const JsonFields& r, const nlohmann::json& report) {
  const nlohmann::json& b = r.field(report, "build", "");
  return {r.text(b, "compiler", "build"), r.text(b, "flags", "build"), r.text(b, "fp_flags", "build"),
          r.text(b, "build_type", "build"), r.text(report, "version", "")};
}

}  // namespace wtcheck
