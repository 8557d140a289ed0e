// The peer table (`wtcheck peers`): every available tracer on the same rays of the same
// scenes, as peers.json ("format": "wtcheck-peers/1") and peers.md. docs/peers.md.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/results.h"
#include "scene/scene_results.h"

namespace wtcheck {

inline constexpr const char* kPeersFormat = "wtcheck-peers/1";

struct PeersResult {
  std::uint64_t seed = 1, rays = 0;
  unsigned threads = 1;
  std::vector<std::string> scenes;  // name: description
  std::vector<SceneRow> rows;       // row.scene is the scene's name
  BuildMeta build;
  double wall_seconds = 0.0;
  std::string interrupted;  // why the run stopped early (a tracer that failed); "" when it ran to the end
};

// "Embree 3.13.5 (...)" -> library "Embree", version "3.13.5": the version is the first
// word that starts with a digit; without one the whole text is the library.
void split_library(const std::string& text, std::string& library, std::string& version);

nlohmann::json peers_to_json(const PeersResult& r);
std::string peers_markdown(const PeersResult& r);

}  // namespace wtcheck
