// The oracle over a patch: one ray frame, one frame per distinct vertex.
#include <bit>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include "oracle/frame.h"
#include "oracle/oracle.h"
#include "oracle/patch_lanes.h"

namespace wtcheck::oracle {
namespace {

struct VertexBits {
  std::uint32_t b[3];
  bool operator==(const VertexBits&) const = default;
};

VertexBits bits_of(const Vec3f& p) {
  return {{std::bit_cast<std::uint32_t>(p[0]), std::bit_cast<std::uint32_t>(p[1]), std::bit_cast<std::uint32_t>(p[2])}};
}

std::uint64_t hash_of(const VertexBits& k) {
  std::uint64_t h = k.b[0] * 0x9E3779B97F4A7C15ull;
  h = (h ^ (h >> 29) ^ k.b[1]) * 0xBF58476D1CE4E5B9ull;
  h = (h ^ (h >> 31) ^ k.b[2]) * 0x94D049BB133111EBull;
  return h ^ (h >> 32);
}

// Frames and results are constructed where they are kept, from the prvalues that make
// them (guaranteed copy elision): a copy right after the callee's stores would reload
// them wider than they were written, which stalls store forwarding.
static_assert(std::is_trivially_destructible_v<VertexFrame> && std::is_trivially_destructible_v<PairResult>);

// The smallest patch the screen is run over (a cost measured, not a result: the results
// are the same either way).
constexpr std::size_t kScreenedPatch = 8;

// The patches this thread has screened in lanes (lane_patches_screened).
thread_local std::uint64_t lane_patches = 0;

// Vertex frames made at their first use, over the thread's storage: `of` gives a
// triangle's three, made where they are not yet. One at a time per thread (its flags are
// the thread's): classify_each makes one and calls nothing that makes another.
class FramesAtFirstUse {
 public:
  FramesAtFirstUse(const Ray& ray, const RayFrame& frame, VertexFrame* frames, std::size_t vertices)
      : ray_(ray), frame_(frame), frames_(frames) {
    thread_local std::vector<char> made_vertex;
    made_vertex.assign(vertices, 0);
    made_ = made_vertex.data();
  }
  void of(const Triangle& tri, const std::array<int, 3>& vid, const VertexFrame* pv[3]) {
    for (int i = 0; i < 3; ++i) {
      const std::size_t id = std::size_t(vid[std::size_t(i)]);
      if (!made_[id]) {
        ::new (static_cast<void*>(&frames_[id])) VertexFrame(make_vertex_frame(ray_, frame_, tri[i]));
        made_[id] = 1;
      }
      pv[i] = &frames_[id];
    }
  }

 private:
  const Ray& ray_;
  const RayFrame& frame_;
  VertexFrame* frames_;
  char* made_;
};

}  // namespace

PairResult classify_unscreened(const Ray& ray, const Triangle& tri, const RayFrame& frame,
                               const VertexFrame* const v[3], bool edges_exact, Stats& stats, EdgeSignMemo* memo) {
  const Enc e[3] = {band_edge(v[2]->band, v[1]->band), band_edge(v[0]->band, v[2]->band),
                    band_edge(v[1]->band, v[0]->band)};
  return classify(ray, tri, frame, v, e, edges_exact, stats, memo);
}

void classify_each(const Ray& ray, std::span<const Triangle> tris, std::span<PairResult> out, Stats& stats) {
  const RayFrame frame = make_ray_frame(ray);
  if (tris.size() == 1) {
    const VertexFrame v[3] = {make_vertex_frame(ray, frame, tris[0][0]), make_vertex_frame(ray, frame, tris[0][1]),
                              make_vertex_frame(ray, frame, tris[0][2])};
    const VertexFrame* const pv[3] = {&v[0], &v[1], &v[2]};
    ::new (static_cast<void*>(&out[0])) PairResult(classify(ray, tris[0], frame, pv, stats));
    return;
  }
  // Open addressing over the distinct vertices, at most 3n of them, load at most 1/2.
  std::size_t slots = 8;
  while (slots < 6 * tris.size()) slots *= 2;
  std::vector<std::int32_t> table(slots, -1);
  std::vector<VertexBits> keys;
  keys.reserve(3 * tris.size());
  // Storage for the frames (an array whose elements have not begun their lifetime), each
  // constructed once in place.
  const std::size_t capacity = 3 * tris.size();
  const auto release = [capacity](VertexFrame* p) { std::allocator<VertexFrame>().deallocate(p, capacity); };
  const std::unique_ptr<VertexFrame, decltype(release)> storage(std::allocator<VertexFrame>().allocate(capacity), release);
  VertexFrame* const frames = storage.get();
  std::vector<std::int32_t> index(3 * tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const VertexBits k = bits_of(tris[t][i]);
      std::size_t s = hash_of(k) & (slots - 1);
      while (table[s] >= 0 && !(keys[std::size_t(table[s])] == k)) s = (s + 1) & (slots - 1);
      if (table[s] < 0) {
        table[s] = std::int32_t(keys.size());
        ::new (static_cast<void*>(&frames[keys.size()])) VertexFrame(make_vertex_frame(ray, frame, tris[t][i]));
        keys.push_back(k);
      }
      index[3 * t + std::size_t(i)] = table[s];
    }
  EdgeSignMemo memo;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const VertexFrame* const pv[3] = {&frames[std::size_t(index[3 * t])], &frames[std::size_t(index[3 * t + 1])],
                                      &frames[std::size_t(index[3 * t + 2])]};
    ::new (static_cast<void*>(&out[t]))
        PairResult(classify_unscreened(ray, tris[t], frame, pv, edges_exact(tris[t], pv), stats, &memo));
  }
}

namespace {

// Each vertex id's position in `tris` into `where`: from the ids' corners where there is
// one per id (fewer than the triangles' corners: a closed mesh has about half as many
// vertices as triangles), else from the last corner of each id.
void vertex_positions(std::span<const Triangle> tris, const PatchIds& ids, const Vec3f** where) {
  if (ids.corner.size() == std::size_t(ids.vertices)) {
    // In 32 bits (a corner is an int): the division by 3 is then one multiplication.
    for (std::size_t id = 0; id < std::size_t(ids.vertices); ++id) {
      const std::uint32_t c = std::uint32_t(ids.corner[id]), t = c / 3u;
      where[id] = &tris[t][int(c - 3u * t)];
    }
    return;
  }
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int i = 0; i < 3; ++i) where[ids.vertex[t][std::size_t(i)]] = &tris[t][i];
}

// A patch of kScreenedPatch triangles or more, one value at a time: the frames in one
// straight pass over the ids, each from any of its uses (equal bits share an id; made at
// first use, a mesh's vertex order makes the flag unpredictable), with what the screen
// reads of each and the patch's range of float scales (where it is narrow, no triangle's
// B - A and C - A are checked one by one). Then the screen over every triangle, a loop
// without a branch that lets the pairs' long chains of products overlap; then each
// result, the screen's or the band's.
void classify_patch_scalar(const Ray& ray, const RayFrame& frame, std::span<const Triangle> tris, const PatchIds& ids,
                           VertexFrame* const frames, std::span<PairResult> out, Stats& stats) {
  const std::size_t nv = std::size_t(ids.vertices);
  thread_local std::vector<const Vec3f*> position;
  thread_local std::vector<ScreenVertex> screen_vertices;
  thread_local std::vector<ScreenedMiss> screened;
  if (position.size() < nv) position.resize(nv);
  if (screen_vertices.size() < nv) screen_vertices.resize(nv);
  if (screened.size() < tris.size()) screened.resize(tris.size());
  const Vec3f** const where = position.data();
  ScreenVertex* const sv = screen_vertices.data();
  ScreenedMiss* const screen = screened.data();
  vertex_positions(tris, ids, where);
  ScaleRange scales;
  for (std::size_t id = 0; id < nv; ++id) {
    ::new (static_cast<void*>(&frames[id])) VertexFrame(make_vertex_frame(ray, frame, *where[id]));
    sv[id] = screen_vertex(frames[id]);
    scales.add(frames[id]);
  }
  const bool all_edges_exact = scales.edges_exact();
  const auto vertices_of = [&](std::size_t t, const VertexFrame* pv[3]) {
    const std::array<int, 3>& vid = ids.vertex[t];
    for (int i = 0; i < 3; ++i) pv[i] = &frames[std::size_t(vid[std::size_t(i)])];
  };
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const VertexFrame* pv[3];
    vertices_of(t, pv);
    const std::array<int, 3>& vid = ids.vertex[t];
    const ScreenVertex* const psv[3] = {&sv[vid[0]], &sv[vid[1]], &sv[vid[2]]};
    screen[t] = screen_opposite_miss(frame, pv, psv, all_edges_exact || edges_exact(tris[t], pv));
  }
  EdgeSignMemo memo;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (screen[t].applies) {
      ++stats.pairs;
      ::new (static_cast<void*>(&out[t])) PairResult(opposite_miss_result(screen[t].s, screen[t].det));
      continue;
    }
    const VertexFrame* pv[3];
    vertices_of(t, pv);
    ::new (static_cast<void*>(&out[t]))
        PairResult(classify_unscreened(ray, tris[t], frame, pv, screen[t].edges_exact, stats, &memo));
  }
}

// The same screen in lanes (oracle/patch_lanes.h), for a CPU with AVX2: four vertices at
// a time, what the screen reads of each; then four triangles at a time; each triangle
// it leaves is decided from whole frames, made at their first use.
[[gnu::target("avx2")]] void classify_patch_avx2(const Ray& ray, const RayFrame& frame, std::span<const Triangle> tris,
                                                 const PatchIds& ids, VertexFrame* const frames,
                                                 std::span<PairResult> out, Stats& stats) {
  using namespace patch_lanes;
  // A ray whose range or shear constants are not plain (plain_pair's part of the ray)
  // leaves no pair to the screen.
  if (!plain_pair(frame, true, true)) {
    classify_patch_scalar(ray, frame, tris, ids, frames, out, stats);
    return;
  }
  const std::size_t nv = std::size_t(ids.vertices), n = tris.size();
  const std::size_t nv4 = (nv + 3) & ~std::size_t(3);
  thread_local std::vector<const Vec3f*> position;
  thread_local std::vector<ScreenPoint> screen_points_of;
  if (position.size() < nv4) position.resize(nv4);
  if (screen_points_of.size() < nv4) screen_points_of.resize(nv4);
  const Vec3f** const where = position.data();
  ScreenPoint* const points = screen_points_of.data();
  vertex_positions(tris, ids, where);
  // The last group's spare lanes repeat the last vertex (its scales change no range).
  for (std::size_t id = nv; id < nv4; ++id) where[id] = where[nv - 1];
  const int axis[3] = {frame.ax.kx, frame.ax.ky, frame.ax.kz};
  const RayConstants c = ray_constants(ray, frame);
  ScaleLanes range;
  for (std::size_t i = 0; i < nv4; i += 4) screen_points(c, axis, where + i, points + i, range);
  if (!patch_lanes::edges_exact(range)) {
    // A scale range too wide to vouch for every B - A and C - A: each triangle's own check,
    // on the scalar path.
    classify_patch_scalar(ray, frame, tris, ids, frames, out, stats);
    return;
  }
  ++lane_patches;
  FramesAtFirstUse lazy(ray, frame, frames, nv);
  EdgeSignMemo memo;
  for (std::size_t t0 = 0; t0 < n; t0 += 4) {
    const ScreenPoint* v[3][4];
    for (std::size_t l = 0; l < 4; ++l) {
      const std::array<int, 3>& vid = ids.vertex[std::min(t0 + l, n - 1)];
      for (int i = 0; i < 3; ++i) v[i][l] = &points[std::size_t(vid[std::size_t(i)])];
    }
    const Decision d = screen_triangles(v);
    if (d.applies == 0xfu && t0 + 4 <= n) {
      // Four decided triangles, the common case: their results without a branch each.
      stats.pairs += 4;
      for (unsigned l = 0; l < 4; ++l)
        store_opposite_miss(&out[t0 + l], d.sign_pattern(l));
      continue;
    }
    for (std::size_t l = 0; l < 4 && t0 + l < n; ++l) {
      const std::size_t t = t0 + l;
      if ((d.applies >> l) & 1u) {
        ++stats.pairs;
        store_opposite_miss(&out[t], d.sign_pattern(unsigned(l)));
        continue;
      }
      const VertexFrame* pv[3];
      lazy.of(tris[t], ids.vertex[t], pv);
      // Every B - A and C - A of the patch is exact (the scale ranges).
      ::new (static_cast<void*>(&out[t]))
          PairResult(classify_unscreened(ray, tris[t], frame, pv, true, stats, &memo));
    }
  }
}

}  // namespace

void classify_each(const Ray& ray, std::span<const Triangle> tris, const PatchIds& ids, OracleBuild build,
                   std::span<PairResult> out, Stats& stats) {
  // A lone triangle has nothing to share.
  if (tris.size() == 1) {
    ::new (static_cast<void*>(&out[0])) PairResult(classify_lone(ray, tris[0], build, stats));
    return;
  }
  const RayFrame frame = make_ray_frame(ray);
  // One frame per vertex id. The storage is the thread's, kept from case to case (frames
  // are trivially destructible and are constructed over the previous case's); the loops
  // reach it through plain pointers, not the thread's address of the vectors. Edge
  // enclosures are made per triangle: sharing them between the two triangles of an edge
  // was measured slower than computing them again.
  thread_local std::vector<VertexFrame> vertices;
  const std::size_t nv = std::size_t(ids.vertices);
  if (vertices.size() < nv) vertices.resize(nv);
  VertexFrame* const frames = vertices.data();
  if (tris.size() < kScreenedPatch) {
    // A small patch, pair by pair, each frame made at its first use: its pairs are mostly
    // near the ray, where the screen would seldom decide.
    FramesAtFirstUse lazy(ray, frame, frames, nv);
    EdgeSignMemo memo;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const VertexFrame* pv[3];
      lazy.of(tris[t], ids.vertex[t], pv);
      ::new (static_cast<void*>(&out[t]))
          PairResult(classify_unscreened(ray, tris[t], frame, pv, edges_exact(tris[t], pv), stats, &memo));
    }
    return;
  }
  if (build == OracleBuild::lanes && oracle_lanes_available())
    classify_patch_avx2(ray, frame, tris, ids, frames, out, stats);
  else
    classify_patch_scalar(ray, frame, tris, ids, frames, out, stats);
}

void classify_each(const Ray& ray, std::span<const Triangle> tris, const PatchIds& ids, std::span<PairResult> out,
                   Stats& stats) {
  classify_each(ray, tris, ids, OracleBuild::lanes, out, stats);
}

std::uint64_t lane_patches_screened() { return lane_patches; }

}  // namespace wtcheck::oracle
