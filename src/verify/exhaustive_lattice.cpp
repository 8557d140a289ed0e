#include "verify/exhaustive_lattice.h"

#include <algorithm>
#include <bit>
#include <sstream>

namespace wtcheck::lattice {

// The 8 lattice directions of the square ring, counter-clockwise.
constexpr int kRing[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

GridSpec make_grid(ExhaustiveGrid g) {
  GridSpec s;
  if (g == ExhaustiveGrid::full) {
    // Axis-aligned (both signs), diagonal (ties between axes: the first wins), shears
    // exactly representable with components that are not powers of two, and shears
    // that round in P bits.
    s.dirs = {
        {{0, 0, 1}},  {{-1, 0, 0}}, {{0, -1, 0}}, {{1, 1, 1}},  {{-1, 1, -1}}, {{1, -1, 0}},
        {{3, -5, 8}}, {{7, 5, -8}}, {{1, 3, 5}},  {{-3, 5, 7}}, {{2, -1, 3}},  {{5, 4, 3}},
    };
    s.pair_b = 2;
    s.pair_cd = 1;
    s.pair_targets = {kMid, kVertexA};
    s.fan_sizes = {4, 5, 6};
    s.fan_heights = {-1, 0, 1};
    s.fan_planes = 1;
    s.fan_spoke_sizes = {4};
  } else {
    s.dirs = {{{0, 0, 1}}, {{1, 1, 1}}, {{3, -5, 8}}, {{1, 3, 5}}};
    s.pair_b = 1;
    s.pair_b_half = true;
    s.pair_cd = 1;
    s.pair_targets = {kMid, kVertexA};
    s.fan_sizes = {4};
    s.fan_heights = {-1, 0, 1};
    s.fan_planes = 1;
    s.fan_spoke_sizes = {4};
  }
  return s;
}


std::vector<PatchKey> enumerate_patches(const GridSpec& s, bool pairs, bool fans) {
  std::vector<PatchKey> keys;
  if (pairs) {
    const int rb = s.pair_b, rc = s.pair_cd;
    auto cross_zero = [](const int* u, const int* v) {
      return u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 && u[0] * v[1] - u[1] * v[0] == 0;
    };
    int b[3], c[3], d[3];
    for (b[0] = -rb; b[0] <= rb; ++b[0])
      for (b[1] = -rb; b[1] <= rb; ++b[1])
        for (b[2] = -rb; b[2] <= rb; ++b[2]) {
          if (b[0] == 0 && b[1] == 0 && b[2] == 0) continue;
          if (s.pair_b_half && (b[0] < 0 || (b[0] == 0 && (b[1] < 0 || (b[1] == 0 && b[2] < 0))))) continue;
          for (c[0] = -rc; c[0] <= rc; ++c[0])
            for (c[1] = -rc; c[1] <= rc; ++c[1])
              for (c[2] = -rc; c[2] <= rc; ++c[2]) {
                if (cross_zero(b, c)) continue;  // (a, b, c) degenerate
                for (d[0] = -rc; d[0] <= rc; ++d[0])
                  for (d[1] = -rc; d[1] <= rc; ++d[1])
                    for (d[2] = -rc; d[2] <= rc; ++d[2]) {
                      if (cross_zero(b, d)) continue;
                      if (c[0] == d[0] && c[1] == d[1] && c[2] == d[2]) continue;
                      PatchKey k;
                      k.kind = 0;
                      for (int i = 0; i < 3; ++i) {
                        k.b[i] = std::int8_t(b[i]);
                        k.c[i] = std::int8_t(c[i]);
                        k.d[i] = std::int8_t(d[i]);
                      }
                      keys.push_back(k);
                    }
              }
        }
  }
  if (fans) {
    for (int plane = 0; plane < s.fan_planes; ++plane)
      for (int n : s.fan_sizes)
        for (unsigned mask = 0; mask < 256; ++mask) {
          if (std::popcount(mask) != n) continue;
          std::int8_t ring[kMaxTris];
          int m = 0;
          for (int i = 0; i < 8; ++i)
            if (mask & (1u << i)) ring[m++] = std::int8_t(i);
          // Closed around the centre: consecutive rim directions less than 180 degrees apart.
          bool closed = true;
          for (int i = 0; i < n; ++i) {
            const int gap = (ring[(i + 1) % n] - ring[i] + 8) % 8;
            if (gap > 3) closed = false;
          }
          if (!closed) continue;
          const int nh = int(s.fan_heights.size());
          int combos = 1;
          for (int i = 0; i < n; ++i) combos *= nh;
          for (int h = 0; h < combos; ++h) {
            PatchKey k;
            k.kind = 1;
            k.plane = std::int8_t(plane);
            k.n = std::int8_t(n);
            int rest = h;
            for (int i = 0; i < n; ++i) {
              k.ring[i] = ring[i];
              k.height[i] = std::int8_t(s.fan_heights[rest % nh]);
              rest /= nh;
            }
            keys.push_back(k);
          }
        }
  }
  return keys;
}


Patch build_patch(const GridSpec& s, const PatchKey& key) {
  Patch p;
  if (key.kind == 0) {
    p.topology = Topology::shared_edge;
    const IVec a{{0, 0, 0}}, b{{key.b[0], key.b[1], key.b[2]}}, c{{key.c[0], key.c[1], key.c[2]}},
        d{{key.d[0], key.d[1], key.d[2]}};
    p.nverts = 4;
    p.verts[0] = kQ * a;
    p.verts[1] = kQ * b;
    p.verts[2] = kQ * c;
    p.verts[3] = kQ * d;
    p.ntris = 2;
    p.faces[0] = {0, 1, 2};
    p.faces[1] = {1, 0, 3};
    p.nshared = 1;
    p.shared[0] = {0, 2, 1, 2};  // a -> b is W in both
    for (int t : s.pair_targets) {
      IVec q;  // times kQ = 4
      switch (t) {
        case kQuarter: q = b; break;
        case kMid: q = 2 * b; break;
        case kThreeQuarter: q = 3 * b; break;
        case kVertexA: q = a; break;
        case kVertexB: q = 4 * b; break;
        case kInsideFirst: q = b + 2 * c; break;
        case kInsideSecond: q = b + 2 * d; break;
        default: continue;
      }
      p.targets[p.ntargets++] = q;
    }
  } else {
    p.topology = Topology::fan;
    const int n = key.n;
    const int u = key.plane, v = (key.plane + 1) % 3, w = (key.plane + 2) % 3;
    p.nverts = n + 1;
    p.verts[0] = IVec{};
    p.center = 0;
    IVec rim[kMaxTris];
    for (int i = 0; i < n; ++i) {
      IVec r;
      r.v[u] = kRing[key.ring[i]][0];
      r.v[v] = kRing[key.ring[i]][1];
      r.v[w] = key.height[i];
      rim[i] = r;
      p.verts[1 + i] = kQ * r;
    }
    p.ntris = n;
    for (int i = 0; i < n; ++i) p.faces[i] = {0, 1 + i, 1 + (i + 1) % n};
    // Spoke centre -> rim i: W (A -> B) of face i, V (C -> A) of face i - 1.
    p.nshared = n;
    for (int i = 0; i < n; ++i) p.shared[i] = {i, 2, (i + n - 1) % n, 1};
    p.targets[p.ntargets++] = IVec{};
    if (std::find(s.fan_spoke_sizes.begin(), s.fan_spoke_sizes.end(), n) != s.fan_spoke_sizes.end())
      for (int i = 0; i < n; ++i) p.targets[p.ntargets++] = 2 * rim[i];
    if (s.fan_insides)
      for (int i = 0; i < n; ++i) p.targets[p.ntargets++] = rim[i] + rim[(i + 1) % n];
  }
  return p;
}


IVec ray_origin(const Patch& p, const IVec& target, const IVec& dir) {
  const int kz = dominant_axis(dir);
  const I64 s = dir[kz] > 0 ? 1 : -1;
  I64 m = 0;
  for (int i = 0; i < p.nverts; ++i) m = std::max(m, (target[kz] - p.verts[i][kz]) * s);
  const I64 step = kQ * std::llabs(dir[kz]);
  const I64 k = m / step + 1;
  return target - (k * kQ) * dir;
}


// Containment of the origin in a closed triangle from its three edge signs.
// Returns -1 outside, else the number of zero edge values (0 interior, 1 edge, 2 vertex).
int containment(const int s[3]) {
  const bool pos = s[0] > 0 || s[1] > 0 || s[2] > 0;
  const bool neg = s[0] < 0 || s[1] < 0 || s[2] < 0;
  if (pos && neg) return -1;
  if (!pos && !neg) return -1;  // all zero: parallel (or degenerate)
  return (s[0] == 0) + (s[1] == 0) + (s[2] == 0);
}


LineContact classify_line(const Patch& p, const IVec& origin, const IVec& dir) {
  LineContact g;
  IVec rel[kMaxVerts];
  for (int i = 0; i < p.nverts; ++i) rel[i] = p.verts[i] - origin;
  for (int f = 0; f < p.ntris; ++f) {
    I64 sum = 0;
    for (int k = 0; k < 3; ++k) {
      // The sign of x_p y_q - y_p x_q in the sheared frame is that of det[p - o, q - o, d].
      const I64 e = det3(rel[p.faces[f][slot_p(k)]], rel[p.faces[f][slot_q(k)]], dir);
      g.side[f][k] = sgn(e);
      sum += e;
    }
    g.orient[f] = sgn(sum);
  }
  int where[kMaxTris];
  for (int f = 0; f < p.ntris; ++f) where[f] = containment(g.side[f]);
  for (int f = 0; f < p.ntris; ++f)
    if (where[f] == 0) return g.loc = PatchLocation::interior, g;
  for (int e = 0; e < p.nshared; ++e) {
    const auto [i, si, j, sj] = p.shared[e];
    for (const auto& [f, sf] : {std::pair{i, si}, std::pair{j, sj}})
      if (where[f] == 1 && g.side[f][sf] == 0) {
        const bool same = where[i] == 1 && where[j] == 1 && g.orient[i] == g.orient[j];
        return g.loc = same ? PatchLocation::shared_edge : PatchLocation::folded_edge, g;
      }
  }
  if (p.center >= 0) {
    bool at_center = false;
    for (int f = 0; f < p.ntris; ++f)
      if (where[f] == 2) {
        const int k3 = g.side[f][0] != 0 ? 0 : (g.side[f][1] != 0 ? 1 : 2);
        if (p.faces[f][k3] == p.center) at_center = true;
      }
    if (at_center) {
      bool same = true;
      for (int f = 0; f < p.ntris; ++f) same = same && g.orient[f] != 0 && g.orient[f] == g.orient[0];
      return g.loc = same ? PatchLocation::center_vertex : PatchLocation::folded_vertex, g;
    }
  }
  for (int f = 0; f < p.ntris; ++f)
    if (where[f] >= 0) return g.loc = PatchLocation::outer_boundary, g;
  return g;
}

// How many times the exact line crosses the patch, when it meets a shared edge or the
// fan's centre and nothing where the count is not one per crossing: every shared edge
// it meets has both triangles facing the same way, the centre (if met) has every
// triangle facing one way, and it meets no outer edge or vertex. A triangle interior
// is one crossing, a shared edge one, the centre one. False when there is no such claim.
bool inner_crossings(const Patch& p, const LineContact& line, int& crossings) {
  int where[kMaxTris];
  for (int f = 0; f < p.ntris; ++f) where[f] = containment(line.side[f]);
  crossings = 0;
  bool shared_feature = false, center = false;
  for (int f = 0; f < p.ntris; ++f) {
    if (where[f] < 0) continue;
    if (where[f] == 0) {
      ++crossings;
      continue;
    }
    if (where[f] == 2) {
      const int k3 = line.side[f][0] != 0 ? 0 : (line.side[f][1] != 0 ? 1 : 2);
      if (p.faces[f][k3] != p.center) return false;  // an outer vertex
      center = true;
      continue;
    }
    const int k = line.side[f][0] == 0 ? 0 : (line.side[f][1] == 0 ? 1 : 2);
    bool found = false;
    for (int e = 0; e < p.nshared; ++e) {
      const auto [i, si, j, sj] = p.shared[e];
      if (!((i == f && si == k) || (j == f && sj == k))) continue;
      found = true;
      const int g = i == f ? j : i;
      if (where[g] != 1 || line.orient[g] != line.orient[f]) return false;  // a fold
      if (i == f) ++crossings;  // the pair once
      shared_feature = true;
    }
    if (!found) return false;  // an outer edge
  }
  if (center) {
    for (int f = 0; f < p.ntris; ++f)
      if (line.orient[f] == 0 || line.orient[f] != line.orient[0]) return false;  // a folded centre
    ++crossings;
    shared_feature = true;
  }
  return shared_feature;
}

Triangle patch_triangle(const Patch& p, int f) {
  return Triangle{{to_float(p.verts[p.faces[f][0]]), to_float(p.verts[p.faces[f][1]]), to_float(p.verts[p.faces[f][2]])}};
}

GridCounts count_grid(const GridSpec& s, const std::vector<PatchKey>& keys) {
  GridCounts c;
  for (const PatchKey& k : keys) {
    (k.kind == 0 ? c.pairs : c.fans) += 1;
    c.rays += std::uint64_t(build_patch(s, k).ntargets) * s.dirs.size();
  }
  return c;
}

std::string vec_str(const IVec& v) {
  std::string s = "(";
  s += std::to_string(v[0]) + "," + std::to_string(v[1]) + "," + std::to_string(v[2]) + ")";
  return s;
}

std::string describe_grid(ExhaustiveGrid g, const GridSpec& s, const GridCounts& c) {
  std::ostringstream os;
  os << (g == ExhaustiveGrid::full ? "full" : "reduced") << " grid\n";
  os << "  shared-edge pairs: triangles (a,b,c) and (b,a,d) (edge a-b traversed in opposite directions), a = "
        "(0,0,0), b in {-"
     << s.pair_b << ".." << s.pair_b << "}^3 \\ {0}" << (s.pair_b_half ? " with first nonzero component > 0" : "")
     << ", c, d in {-" << s.pair_cd << ".." << s.pair_cd
     << "}^3, c != d, neither on the line ab: " << c.pairs << " pairs; aimed at";
  for (int t : s.pair_targets) os << " " << kPairTargetNames[t];
  os << "\n  closed fans: centre (0,0,0), n in {";
  for (std::size_t i = 0; i < s.fan_sizes.size(); ++i) os << (i ? "," : "") << s.fan_sizes[i];
  os << "} rim vertices on the 8 directions of the unit square ring (consecutive ones less than 180 degrees "
        "apart), each at a height in {";
  for (std::size_t i = 0; i < s.fan_heights.size(); ++i) os << (i ? "," : "") << s.fan_heights[i];
  os << "} along the axis, ring in " << (s.fan_planes == 3 ? "the xy, yz and zx planes" : "the xy plane")
     << ", triangles (centre, r_i, r_i+1): " << c.fans << " fans; aimed at the centre";
  if (!s.fan_spoke_sizes.empty()) {
    os << " and, for n in {";
    for (std::size_t i = 0; i < s.fan_spoke_sizes.size(); ++i) os << (i ? "," : "") << s.fan_spoke_sizes[i];
    os << "}, at every spoke's midpoint";
  }
  os << (s.fan_insides ? ", inside every triangle" : "")
     << "\n  directions (" << s.dirs.size() << "):";
  for (const IVec& d : s.dirs) os << " " << vec_str(d);
  os << "\n  origin = target - k dir, k >= 1 the least integer putting every vertex strictly ahead of the origin "
        "along the dominant axis; tnear = 0, tfar = inf\n"
        "  every coordinate is a multiple of 1/4 below 16 in magnitude (exact in 6 bits), every vertex - origin "
        "difference too, so fixing a (or the centre) at 0 loses nothing: translating patch and ray by a lattice "
        "vector gives bit-identical kernel arithmetic\n";
  os << "  " << (c.pairs + c.fans) << " patches, " << c.rays << " (patch, ray) cases per precision\n";
  return os.str();
}

}  // namespace wtcheck::lattice
