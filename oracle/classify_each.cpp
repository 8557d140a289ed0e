// The oracle over a patch: one ray frame, one frame per distinct vertex.
#include <bit>
#include <cstdint>
#include <vector>

#include "oracle/frame.h"
#include "oracle/oracle.h"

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

}  // namespace

void classify_each(const Ray& ray, std::span<const Triangle> tris, std::span<PairResult> out, Stats& stats) {
  const RayFrame frame = make_ray_frame(ray);
  if (tris.size() == 1) {
    VertexFrame v[3];
    for (int i = 0; i < 3; ++i) v[i] = make_vertex_frame(ray, frame, tris[0][i]);
    const VertexFrame* const pv[3] = {&v[0], &v[1], &v[2]};
    out[0] = classify(ray, tris[0], frame, pv, stats);
    return;
  }
  // Open addressing over the distinct vertices, at most 3n of them, load at most 1/2.
  std::size_t slots = 8;
  while (slots < 6 * tris.size()) slots *= 2;
  std::vector<std::int32_t> table(slots, -1);
  std::vector<VertexBits> keys;
  std::vector<VertexFrame> frames;
  keys.reserve(3 * tris.size());
  frames.reserve(3 * tris.size());
  std::vector<std::int32_t> index(3 * tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const VertexBits k = bits_of(tris[t][i]);
      std::size_t s = hash_of(k) & (slots - 1);
      while (table[s] >= 0 && !(keys[std::size_t(table[s])] == k)) s = (s + 1) & (slots - 1);
      if (table[s] < 0) {
        table[s] = std::int32_t(keys.size());
        keys.push_back(k);
        frames.push_back(make_vertex_frame(ray, frame, tris[t][i]));
      }
      index[3 * t + std::size_t(i)] = table[s];
    }
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const VertexFrame* const pv[3] = {&frames[std::size_t(index[3 * t])], &frames[std::size_t(index[3 * t + 1])],
                                      &frames[std::size_t(index[3 * t + 2])]};
    out[t] = classify(ray, tris[t], frame, pv, stats);
  }
}

}  // namespace wtcheck::oracle
