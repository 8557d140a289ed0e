// Checks of what a mesh file claims, run before CGAL's readers see it. CGAL sizes its
// buffers from counts in the file (an OFF header, a PLY element count or list length)
// before it reads what they count, and trusts a PLY header's property types, so a file that
// claims a billion faces, a list of four billion indices, or an integer where CGAL expects a
// float coordinate would exhaust memory or crash it. Each check reads the file once and
// returns "" when it may be handed to CGAL, else what is wrong (the caller names the file).
// No CGAL here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace wtcheck {

// OBJ: at most `max_vertices` "v" lines and `max_faces` "f" lines.
std::string check_obj_counts(const std::filesystem::path& path, std::uint64_t max_vertices, std::uint64_t max_faces);

// PLY (ASCII or binary): the header as CGAL reads it (properties before any element,
// coordinates that are not float or double, colours that are not uchar, elements without
// properties are refused), element counts within the limits, and the body walked item by
// item: every list length non-negative and no longer than the rest of the file can hold,
// and nothing truncated.
std::string check_ply_layout(const std::filesystem::path& path, std::uint64_t max_vertices, std::uint64_t max_faces);

// OFF (ASCII only; OFF, COFF, NOFF or CNOFF): the header on a line of its own, the counts
// within the limits, then every vertex and face line walked as CGAL's OFF scanner reads it
// (mesh_file_checks_off.cpp): only finite numbers, the right number of coordinates, faces
// of 3 or more vertices that exist, colours of 3 or 4 entries in range, nothing truncated.
std::string check_off_layout(const std::filesystem::path& path, std::uint64_t max_vertices, std::uint64_t max_faces);

}  // namespace wtcheck
