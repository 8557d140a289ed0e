// The second translation unit with CGAL: reading mesh files and checking the closed-mesh
// premise with Polygon Mesh Processing.
#include "mesh_files/mesh_files.h"

#include "mesh_files/mesh_file_checks.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <map>
#include <vector>

namespace wtcheck {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
namespace PMP = CGAL::Polygon_mesh_processing;

}  // namespace

MeshFileResult read_mesh_file(const std::filesystem::path& path, std::uint64_t max_faces) {
  MeshFileResult res;
  std::vector<P3> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    res.error = "is a folder, not a mesh file";
    return res;
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    res.error = "cannot open file";
    return res;
  }
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".obj" && ext != ".ply" && ext != ".off") {
    res.error = "unsupported extension '" + path.extension().string().substr(0, 16) + "' (expected .obj, .ply or .off)";
    return res;
  }
  // A soup of F triangles uses at most 3 F vertices (a closed mesh about F / 2).
  const std::uint64_t max_vertices = 3 * max_faces + 3;
  res.error = ext == ".ply"   ? check_ply_layout(path, max_vertices, max_faces)
              : ext == ".off" ? check_off_layout(path, max_vertices, max_faces)
                              : check_obj_counts(path, max_vertices, max_faces);
  if (!res.error.empty()) return res;
  if (!CGAL::IO::read_polygon_soup(path.string(), points, polygons)) {
    res.error = "not a readable OBJ, PLY or OFF polygon soup";
    return res;
  }
  if (polygons.size() > max_faces) {
    res.error = "too many faces (" + std::to_string(polygons.size()) + ", at most " + std::to_string(max_faces) + ")";
    return res;
  }
  std::uint64_t triangles = 0;
  for (const auto& poly : polygons) triangles += poly.size() < 3 ? 0 : poly.size() - 2;
  if (triangles > max_faces) {
    res.error = "too many triangles once polygons are split (" + std::to_string(triangles) + ", at most " +
                std::to_string(max_faces) + ")";
    return res;
  }
  IndexedMesh m;
  std::vector<std::uint32_t> remap(points.size());
  std::map<std::array<std::uint32_t, 3>, std::uint32_t> ids;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3f v(float(points[i].x()), float(points[i].y()), float(points[i].z()));
    if (!all_finite(v)) {
      res.error = "vertex " + std::to_string(i) + " is not finite in float";
      return res;
    }
    const std::array<std::uint32_t, 3> key{std::bit_cast<std::uint32_t>(v[0]), std::bit_cast<std::uint32_t>(v[1]),
                                           std::bit_cast<std::uint32_t>(v[2])};
    const auto [it, fresh] = ids.emplace(key, std::uint32_t(m.vertices.size()));
    if (fresh) m.vertices.push_back(v);
    remap[i] = it->second;
  }
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& poly = polygons[f];
    if (poly.size() < 3) {
      res.error = "face " + std::to_string(f) + " has fewer than 3 vertices";
      return res;
    }
    for (std::size_t idx : poly)
      if (idx >= points.size()) {
        res.error = "face " + std::to_string(f) + " refers to a missing vertex";
        return res;
      }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      m.faces.push_back({remap[poly[0]], remap[poly[k]], remap[poly[k + 1]]});
  }
  res.mesh = std::move(m);
  return res;
}

PremiseReport check_closed_mesh(const IndexedMesh& mesh) {
  PremiseReport r;
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) polygons.push_back({f[0], f[1], f[2]});
  r.manifold_oriented = PMP::is_polygon_soup_a_polygon_mesh(polygons);
  if (!r.manifold_oriented) {
    r.problem = "not a consistently oriented 2-manifold (an edge in more than two faces, an edge traversed twice "
                "the same way, a repeated vertex in a face, or a non-manifold vertex)";
    return r;
  }
  std::vector<P3> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3f& v : mesh.vertices) points.emplace_back(v[0], v[1], v[2]);
  CGAL::Surface_mesh<P3> sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  r.closed = CGAL::is_closed(sm);
  for (auto f : faces(sm)) r.degenerate_faces += PMP::is_degenerate_triangle_face(f, sm);
  if (!r.closed)
    r.problem = "not closed (boundary edges, e.g. holes or T-vertices)";
  else if (r.degenerate_faces > 0)
    r.problem = std::to_string(r.degenerate_faces) + " degenerate faces";
  r.ok = r.problem.empty();
  return r;
}

}  // namespace wtcheck
