// The parts of the oracle's work that depend on the ray alone or on one vertex (the
// per-ray precalculation apart from the per-triangle decision): the shear axes and
// constants, and each vertex's band enclosure and float sheared coordinates. Triangles of
// one case that share a vertex share its frame; the decision made from frames is the one
// `classify` makes from the pair. A vertex frame holds only what every pair reads (64
// bytes); what the rarer exact paths need is computed there from the pair.
#pragma once

#include <utility>

#include "geometry/ray.h"
#include "geometry/shear_axes.h"
#include "geometry/vec3.h"
#include "oracle/band.h"
#include "oracle/oracle.h"
#include "oracle/premise.h"

namespace wtcheck::oracle {

struct RayFrame {
  ShearAxes ax;
  BandRay band;
  PremiseRay premise;
};

struct VertexFrame {
  BandVertex band;
  PremiseVertex premise;
  bool offset_exact = false;  // the vertex minus the origin is exact in double, on each axis
};

// a - b in double, and whether that double is exact (the TwoSum error term is zero).
inline bool exact_difference(double a, double b, double& out) {
  const double s = a - b;
  const double bv = s - a;
  const double av = s - bv;
  out = s;
  return (a - av) + (-b - bv) == 0.0;
}

inline RayFrame make_ray_frame(const Ray& ray) {
  RayFrame f;
  f.ax = shear_axes(ray.dir);
  f.band = band_ray(ray, f.ax);
  f.premise = premise_ray(ray, f.ax);
  return f;
}

// Built as one prvalue, its parts initialised in place: the callers construct it where
// it is kept (no copy of a just-written frame, whose narrow stores a wide reload would
// stall on).
inline VertexFrame make_vertex_frame(const Ray& ray, const RayFrame& f, const Vec3f& p) {
  double offset;
  bool exact = true;
  for (int k = 0; k < 3; ++k) exact &= exact_difference(p[k], ray.org[k], offset);
  return VertexFrame{band_vertex(ray, f.ax, f.band, p), premise_vertex(ray, f.ax, f.premise, p), exact};
}

// The decision from the frames and the triangle's three edge enclosures, e[k] for the
// edge opposite vertex k (band_edge(v[k + 2], v[k + 1])); `edges_exact`: B - A and C - A
// are exact in double. Equal to `classify(ray, tri, frame, v, stats)`.
PairResult classify(const Ray& ray, const Triangle& tri, const RayFrame& frame, const VertexFrame* const v[3],
                    const Enc e[3], bool edges_exact, Stats& stats);
// The same without the shortcut for robust misses by opposite signs (oracle.cpp), which
// the tests hold it to.
PairResult classify_general(const Ray& ray, const Triangle& tri, const RayFrame& frame,
                            const VertexFrame* const v[3], const Enc e[3], bool edges_exact, Stats& stats);

// An enclosure of t = (a . n) / (d . n) in double under the default rounding mode, for a
// pair whose differences a = A - o, B - A and C - A are exact in double (docs/band.md,
// "The exact t"); [-1, 1] when d . n or a . n may be 0 or their bounds are too wide.
std::pair<double, double> t_enclosure(const Ray& ray, const Triangle& tri);

}  // namespace wtcheck::oracle
