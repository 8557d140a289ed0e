#include "judge/patch_topology.h"

#include <algorithm>
#include <array>
#include <bit>

namespace wtcheck {
namespace {

// A vertex key: the coordinates' bits.
struct Key {
  std::uint32_t x, y, z;
  bool operator==(const Key&) const = default;
};

Key key_of(const Vec3f& v) {
  return {std::bit_cast<std::uint32_t>(v[0]), std::bit_cast<std::uint32_t>(v[1]), std::bit_cast<std::uint32_t>(v[2])};
}

std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  return h;
}

// Assigns dense ids to keys in order of first appearance: a linear scan for the few keys
// of a small patch, an open-addressing table for large ones (fans, closed meshes).
template <class K, class Hash>
class IdTable {
 public:
  void reset(std::size_t expected) {
    keys_.clear();
    hashed_ = expected > kLinearLimit;
    if (!hashed_) return;
    std::size_t cap = 16;
    while (cap < 2 * expected) cap *= 2;
    slots_.assign(cap, -1);
    mask_ = cap - 1;
  }
  // The id of `k`, new or not.
  int find_or_add(const K& k, bool& added) {
    added = false;
    if (!hashed_) {
      for (std::size_t i = 0; i < keys_.size(); ++i)
        if (keys_[i] == k) return int(i);
    } else {
      for (std::size_t s = Hash{}(k) & mask_;; s = (s + 1) & mask_) {
        if (slots_[s] < 0) {
          slots_[s] = int(keys_.size());
          break;
        }
        if (keys_[std::size_t(slots_[s])] == k) return slots_[s];
      }
    }
    added = true;
    keys_.push_back(k);
    return int(keys_.size() - 1);
  }

 private:
  static constexpr std::size_t kLinearLimit = 24;
  std::vector<K> keys_;
  std::vector<int> slots_;
  std::size_t mask_ = 0;
  bool hashed_ = false;
};

struct HashKey {
  std::size_t operator()(const Key& k) const {
    return std::size_t(mix((std::uint64_t(k.x) << 32 | k.y) ^ mix(k.z + 0x9e3779b97f4a7c15ull)));
  }
};
struct HashEdge {
  std::size_t operator()(std::uint64_t e) const { return std::size_t(mix(e)); }
};

// The analyses of the last whole patches on a thread, the last one of each size, for up
// to 64 sizes. A campaign's generators place the same few meshes and fans case after
// case: a patch whose vertex ids are those of one of them is taken from it instead of
// analysed again (`has_vertex_ids`).
constexpr std::size_t kRecent = 64;
// The smallest patch worth it (measured): below, the linear scan costs no more than the check.
constexpr std::size_t kRecentMinTriangles = 8;
struct Recent {
  std::array<PatchTopology, kRecent> topo;
  std::array<std::size_t, kRecent> triangles{};  // each slot's patch size; 0: empty
  std::size_t next = 0;  // the slot the next new size replaces
  std::uint64_t reused = 0;
};

// Scratch space reused across calls on the same thread.
struct Scratch {
  IdTable<Key, HashKey> vertices;
  IdTable<std::uint64_t, HashEdge> edges;
  std::vector<int> uses;  // the slots of one edge used three or more times
  std::vector<Key> first;  // each vertex id's key, at its first use
  Recent recent;
};
thread_local Scratch scratch;

// Whether the whole-patch analysis of `tris` gives `p`'s vertex ids, which a whole
// patch's analysis `p` holds: corners of one id have equal bits, ids come in order of
// first use, and different ids have different bits. Then the rest of the analysis
// (edges, uses, the matching) follows from the ids alone and is `p`'s too.
bool has_vertex_ids(std::span<const Triangle> tris, const PatchTopology& p) {
  const std::size_t n = tris.size(), vertices = p.vertex_use.size();
  if (p.vertex_id.size() != n) return false;
  std::vector<Key>& first = scratch.first;
  first.resize(vertices);
  // One pass without a branch on the data: a mesh's first uses come in no order a
  // predictor learns.
  std::size_t seen = 0;
  bool same = true;
  for (std::size_t t = 0; t < n; ++t)
    for (int c = 0; c < 3; ++c) {
      const std::size_t id = std::size_t(p.vertex_id[t][std::size_t(c)]);
      if (id >= vertices || id > seen) return false;
      const Key k = key_of(tris[t][c]);
      const bool is_first = id == seen;
      const Key before = first[id];
      same &= is_first | (before == k);
      first[id] = is_first ? k : before;
      seen += is_first;
    }
  if (!same || seen != vertices) return false;
  scratch.vertices.reset(vertices);
  for (const Key& k : first) {
    bool added = false;
    scratch.vertices.find_or_add(k, added);
    if (!added) return false;
  }
  return true;
}

// The shared-edge matching: every pair of uses of a proper edge by two triangles. A
// manifold edge's two uses are its edge_slots; the rare edge used three or more times
// has its uses collected in slot order.
void match_shared_edges(PatchTopology& p) {
  p.shared_pairs.clear();
  std::vector<int>& uses = scratch.uses;
  for (std::size_t e = 0; e < p.edge_use.size(); ++e) {
    const int use = p.edge_use[e];
    if (use < 2 || !p.proper(p.edge_slots[e][0])) continue;
    if (use == 2) {
      const auto [a, b] = p.edge_slots[e];
      if (a / 3 != b / 3) p.shared_pairs.push_back({a, b});
      continue;
    }
    uses.clear();
    for (std::size_t t = 0; t < p.edge_id.size(); ++t)
      for (int k = 0; k < 3; ++k)
        if (p.edge_id[t][k] == int(e)) uses.push_back(int(3 * t + std::size_t(k)));
    for (std::size_t i = 0; i < uses.size(); ++i)
      for (std::size_t j = i + 1; j < uses.size(); ++j)
        if (uses[i] / 3 != uses[j] / 3) p.shared_pairs.push_back({uses[i], uses[j]});
  }
}

// The analysis itself.
void analyze(std::span<const Triangle> tris, std::span<const char> include, PatchTopology& p) {
  const std::size_t n = tris.size();
  auto included = [&](std::size_t t) { return include.empty() || include[t]; };
  p.vertex_id.assign(n, {-1, -1, -1});
  p.edge_id.assign(n, {-1, -1, -1});
  p.edge_use.clear();
  p.vertex_use.clear();
  p.vertex_corner.clear();
  p.edge_slots.clear();
  std::size_t corners = 0;
  for (std::size_t t = 0; t < n; ++t) corners += included(t) ? 3 : 0;
  // Vertex ids: equal coordinate bits share an id.
  scratch.vertices.reset(corners);
  for (std::size_t t = 0; t < n; ++t) {
    if (!included(t)) continue;
    for (int c = 0; c < 3; ++c) {
      bool added = false;
      const int id = scratch.vertices.find_or_add(key_of(tris[t][c]), added);
      if (added) {
        p.vertex_use.push_back(0);
        p.vertex_corner.push_back(int(3 * t + std::size_t(c)));
      }
      p.vertex_id[t][c] = id;
      ++p.vertex_use[std::size_t(id)];
    }
  }
  // Edge ids: equal (lower id, higher id) pairs share an id; slots are visited in order.
  scratch.edges.reset(corners);
  for (std::size_t t = 0; t < n; ++t) {
    if (!included(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = p.vertex_id[t][(k + 1) % 3], b = p.vertex_id[t][(k + 2) % 3];
      const std::uint64_t key = std::uint64_t(std::uint32_t(std::min(a, b))) << 32 | std::uint32_t(std::max(a, b));
      bool added = false;
      const int e = scratch.edges.find_or_add(key, added);
      if (added) {
        p.edge_use.push_back(0);
        p.edge_slots.push_back({-1, -1});
      }
      p.edge_id[t][k] = e;
      int& use = p.edge_use[std::size_t(e)];
      if (use < 2) p.edge_slots[std::size_t(e)][std::size_t(use)] = int(3 * t + std::size_t(k));
      ++use;
    }
  }
  match_shared_edges(p);
}

}  // namespace

void analyze_patch(std::span<const Triangle> tris, std::span<const char> include, PatchTopology& p) {
  if (!include.empty() || tris.size() < kRecentMinTriangles) {
    analyze(tris, include, p);
    return;
  }
  Recent& recent = scratch.recent;
  const std::size_t n = tris.size();
  std::size_t slot = kRecent;
  for (std::size_t i = 0; i < kRecent; ++i)
    if (recent.triangles[i] == n) slot = i;
  if (slot < kRecent && has_vertex_ids(tris, recent.topo[slot])) {
    p = recent.topo[slot];
    ++recent.reused;
    return;
  }
  analyze(tris, include, p);
  if (slot == kRecent) {
    slot = recent.next;
    recent.next = (recent.next + 1) % kRecent;
  }
  // Marked empty while it is written: a copy that throws leaves no half-made entry.
  recent.triangles[slot] = 0;
  recent.topo[slot] = p;
  recent.triangles[slot] = n;
}

std::uint64_t patch_analyses_reused() { return scratch.recent.reused; }

void restrict_patch(const PatchTopology& all, std::span<const char> include, PatchTopology& p) {
  const std::size_t n = all.vertex_id.size();
  p.vertex_id.assign(n, {-1, -1, -1});
  p.edge_id.assign(n, {-1, -1, -1});
  p.vertex_use.assign(all.vertex_use.size(), 0);
  // A vertex's corner holds its bits whether or not its triangle is included.
  p.vertex_corner = all.vertex_corner;
  p.edge_use.assign(all.edge_use.size(), 0);
  p.edge_slots.assign(all.edge_slots.size(), {-1, -1});
  for (std::size_t t = 0; t < n; ++t) {
    if (!include[t] || all.vertex_id[t][0] < 0) continue;
    p.vertex_id[t] = all.vertex_id[t];
    p.edge_id[t] = all.edge_id[t];
    for (int c = 0; c < 3; ++c) ++p.vertex_use[std::size_t(p.vertex_id[t][c])];
    for (int k = 0; k < 3; ++k) {
      const std::size_t e = std::size_t(p.edge_id[t][k]);
      if (p.edge_use[e] < 2) p.edge_slots[e][std::size_t(p.edge_use[e])] = int(3 * t + std::size_t(k));
      ++p.edge_use[e];
    }
  }
  match_shared_edges(p);
}

}  // namespace wtcheck
