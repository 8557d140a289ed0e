// A saved scene case replayed on its whole scene: the mesh rebuilt from the case's
// recorded geometry (its fingerprint checked), the recorded tracer built over it (our
// kernel through our traversal, Embree, an adapter, or a --tracer / --tracer-cmd), the
// ray traced and judged by the scenes' own judge (judge_ray) over the exact oracle.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "geometry/case.h"

namespace wtcheck::cli {

struct RebuiltTrace {
  bool rebuilt = false;  // false: `why` says what is missing (no geometry, a tracer not loaded)
  std::string why;
  std::string kernel, traversal, library;
  bool hit = false, invalid = false;  // an invalid answer is judged as a miss, as in scenes
  std::uint32_t triangle = 0;         // the input triangle index the tracer reported
  float t = 0;
  std::optional<std::uint64_t> hits;  // hit_parity: how many valid hits the tracer listed
  std::string finding;  // "" when the answer is correct
  bool fails_as_recorded = false;
};

// `source` names the case file in errors (a geometry that does not rebuild, a mesh whose
// fingerprint differs from the recorded one: InputError, exit 2).
RebuiltTrace replay_on_whole_scene(const Case& c, const std::string& source);

nlohmann::json to_json(const RebuiltTrace& r);

}  // namespace wtcheck::cli
