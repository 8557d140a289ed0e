// What a scene campaign computed: plain data for the report writers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "campaign/results.h"

namespace wtcheck {

struct SceneRow {
  std::string kernel, traversal, scene, effect;
  std::uint64_t rays = 0;
  std::uint64_t leaks = 0;  // interior_visibility: rays that hit nothing
  std::uint64_t box_tests = 0, triangle_tests = 0, fallbacks = 0;
  double seconds = 0.0;  // time in traversal and kernel, summed over threads
  bool counted = true;   // box_tests and triangle_tests are measured
  double rays_per_second() const { return seconds > 0 ? double(rays) / seconds : 0.0; }
};

struct SceneResult {
  std::string scene;  // a description: mesh, triangle count, shift
  std::uint64_t triangles = 0;
  std::uint64_t seed = 0;
  unsigned threads = 1;
  double build_seconds = 0.0, wall_seconds = 0.0;
  std::vector<SceneRow> rows;
  std::vector<std::string> gate, gate_failed;  // "kernel+traversal"
  BuildMeta build;
};

}  // namespace wtcheck
