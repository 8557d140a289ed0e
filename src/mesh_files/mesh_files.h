// Mesh files (OBJ, PLY, OFF) through CGAL's polygon-soup reader, and the premise check
// every leak test needs: a closed, consistently oriented 2-manifold without degenerate
// faces. CGAL stays in the .cpp files of this folder; this header has none of it.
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

// Reads the file (.obj, .ply or .off, by its extension), rounds every vertex to float
// once and merges vertices whose float coordinates are bitwise equal, and splits polygons
// into triangle fans. Refuses files with more than `max_faces` faces or triangles, more than
// 3 max_faces + 3 vertices, or non-finite coordinates; counts in the file (an OFF or PLY
// header, a face's or list's length) are checked against the limits and the file's size
// before anything is allocated for them (mesh_file_checks.h), so memory stays proportional
// to what the file holds.
MeshFileResult read_mesh_file(const std::filesystem::path& path, std::uint64_t max_faces = 16'000'000);

struct PremiseReport {
  bool ok = false;
  bool manifold_oriented = false;  // each edge in at most two faces, opposite directions; manifold vertices
  bool closed = false;             // no boundary edge
  std::uint64_t degenerate_faces = 0;
  std::string problem;  // empty when ok
};

PremiseReport check_closed_mesh(const IndexedMesh& mesh);

}  // namespace wtcheck
