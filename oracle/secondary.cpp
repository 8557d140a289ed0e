#include "oracle/secondary.h"

#include <cmath>
#include <limits>

#include "oracle/exact_q.h"

namespace wtcheck::oracle {
namespace {

struct ExactTriangle {
  V3Q a, b, c, n;  // vertices and n = (b - a) x (c - a)
  bool degenerate = false;
};

ExactTriangle exact(const Triangle& t) {
  ExactTriangle e{to_q(t[0]), to_q(t[1]), to_q(t[2]), {}, false};
  e.n = crs(sub(e.b, e.a), sub(e.c, e.a));
  e.degenerate = CGAL::is_zero(e.n[0]) && CGAL::is_zero(e.n[1]) && CGAL::is_zero(e.n[2]);
  return e;
}

// q on the triangle's plane lies in the closed triangle: no edge has it strictly outside.
bool in_closed(const ExactTriangle& t, const V3Q& q) {
  return sgn(dt(crs(sub(t.b, t.a), sub(q, t.a)), t.n)) >= 0 && sgn(dt(crs(sub(t.c, t.b), sub(q, t.b)), t.n)) >= 0 &&
         sgn(dt(crs(sub(t.a, t.c), sub(q, t.c)), t.n)) >= 0;
}

// p* = o + t* d with t* = ((A - o) . n) / (d . n); nullopt when parallel or degenerate.
std::optional<V3Q> hit_point(const Ray& ray, const ExactTriangle& t) {
  if (t.degenerate) return std::nullopt;
  const V3Q o = to_q(ray.org), d = to_q(ray.dir);
  const Q dn = dt(d, t.n);
  if (CGAL::is_zero(dn)) return std::nullopt;
  const Q ts = dt(sub(t.a, o), t.n) / dn;
  return add(o, scale(ts, d));
}

// The closed segment [p, q] meets the closed triangle (a segment in the triangle's plane
// counts when an end lies in the triangle).
bool segment_meets(const ExactTriangle& t, const V3Q& p, const V3Q& q) {
  if (t.degenerate) return false;
  const Q pn = dt(sub(p, t.a), t.n), qn = dt(sub(q, t.a), t.n);
  const int sp = sgn(pn), sq = sgn(qn);
  if (sp == 0 && sq == 0) return in_closed(t, p) || in_closed(t, q);
  if (sp * sq > 0) return false;
  // x = p + (q - p) lambda on the plane: lambda = -pn / (qn - pn).
  const Q lambda = -pn / (qn - pn);
  return in_closed(t, add(p, scale(lambda, sub(q, p))));
}

}  // namespace

bool meets_start_path(const Ray& primary, const Triangle& hit_tri, const Triangle& tri, const Ray& spawned) {
  const std::optional<V3Q> p = hit_point(primary, exact(hit_tri));
  if (!p) return false;
  const ExactTriangle t = exact(tri);
  const V3Q o = to_q(spawned.org);
  const V3Q end = add(o, scale(Q(double(spawned.tnear)), to_q(spawned.dir)));
  return segment_meets(t, *p, o) || (spawned.tnear > 0 && segment_meets(t, o, end));
}

SecondaryTruth secondary_truth(const Ray& primary, const Triangle& hit_tri, const Vec3f& w,
                               std::span<const Triangle> candidates) {
  SecondaryTruth r;
  const ExactTriangle h = exact(hit_tri);
  const std::optional<V3Q> p = hit_point(primary, h);
  if (!p || !in_closed(h, *p)) return r;
  r.on_triangle = true;
  const V3Q wq = to_q(w);
  r.leave_side = sgn(dt(wq, h.n));
  const std::size_t n = candidates.size();
  r.at_point.assign(n, 0);
  r.meets.assign(n, 0);
  r.first.assign(n, 0);
  std::vector<Q> s_of(n);
  std::optional<Q> least;
  for (std::size_t i = 0; i < n; ++i) {
    const ExactTriangle t = exact(candidates[i]);
    if (t.degenerate) continue;
    const Q wn = dt(wq, t.n);
    const Q pn = dt(sub(t.a, *p), t.n);  // (A - p*) . n: zero when p* is on the plane
    if (CGAL::is_zero(pn)) {
      // p* on the plane: the surface at the spawn point when the closed triangle holds it.
      r.at_point[i] = in_closed(t, *p);
      continue;
    }
    // E parallel to a plane it is not on meets nothing of it.
    if (CGAL::is_zero(wn)) continue;
    const Q s = pn / wn;
    if (CGAL::sign(s) <= 0) continue;
    if (!in_closed(t, add(*p, scale(s, wq)))) continue;
    r.meets[i] = 1;
    s_of[i] = s;
    if (!least || s < *least) least = s;
  }
  if (least) {
    r.any_first = true;
    for (std::size_t i = 0; i < n; ++i) r.first[i] = r.meets[i] && s_of[i] == *least;
  }
  return r;
}

int plane_side(const Triangle& tri, const Vec3f& p) {
  const ExactTriangle t = exact(tri);
  return sgn(dt(sub(to_q(p), t.a), t.n));
}

std::optional<Vec3d> exact_hit_point_estimate(const Ray& primary, const Triangle& tri) {
  const std::optional<V3Q> p = hit_point(primary, exact(tri));
  if (!p) return std::nullopt;
  return Vec3d(CGAL::to_double((*p)[0]), CGAL::to_double((*p)[1]), CGAL::to_double((*p)[2]));
}

std::optional<HitPointCheck> check_hit_point(const Ray& primary, const Triangle& tri, const Vec3f& p_hat,
                                             const Vec3d& delta) {
  const std::optional<V3Q> p = hit_point(primary, exact(tri));
  if (!p) return std::nullopt;
  HitPointCheck c;
  c.inside = true;
  const V3Q ph = to_q(p_hat);
  for (int k = 0; k < 3; ++k) {
    const Q err = CGAL::abs(ph[std::size_t(k)] - (*p)[std::size_t(k)]);
    c.inside = c.inside && err <= Q(delta[k]);
    const double e = CGAL::to_double(err);
    const double ratio = delta[k] > 0 ? e / delta[k] : e > 0 ? std::numeric_limits<double>::infinity() : 0.0;
    c.ratio = std::max(c.ratio, ratio);
  }
  return c;
}

}  // namespace wtcheck::oracle
