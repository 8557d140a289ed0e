// Mesh files (OBJ, PLY, OFF) through CGAL's polygon-soup reader, and the premise check
// every leak test needs: a closed, consistently oriented 2-manifold without degenerate
// faces. CGAL stays in oracle/; this header has none of it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "geometry/indexed_mesh.h"

namespace wtcheck {

struct MeshFileResult {
  std::optional<IndexedMesh> mesh;
  std::string error;  // why the file could not be used, naming what is wrong
};

// Reads the file, rounds every vertex to float once and merges vertices whose float
// coordinates are bitwise equal, and splits polygons into triangle fans. Refuses files
// with more than `max_faces` faces or non-finite coordinates.
MeshFileResult read_mesh_file(const std::filesystem::path& path, std::uint64_t max_faces = 100'000'000);

struct PremiseReport {
  bool ok = false;
  bool manifold_oriented = false;  // each edge in at most two faces, opposite directions; manifold vertices
  bool closed = false;             // no boundary edge
  std::uint64_t degenerate_faces = 0;
  std::string problem;  // empty when ok
};

PremiseReport check_closed_mesh(const IndexedMesh& mesh);

}  // namespace wtcheck
