#include "judge/patch_topology.h"

#include <algorithm>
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

// Assigns dense vertex ids to keys in order of first appearance: a linear scan for the
// few keys of a small patch, an open-addressing table (keys kept in the slots, grown at
// half load) for large ones (fans, closed meshes).
class VertexIds {
 public:
  void reset(std::size_t corners) {
    count_ = 0;
    keys_.clear();
    hashed_ = corners > kLinearLimit;
    if (!hashed_) return;
    slots_.assign(kFirstCapacity, Slot{});
    mask_ = kFirstCapacity - 1;
  }
  // The id of `k`, new or not.
  int find_or_add(const Key& k, bool& added) {
    added = false;
    if (!hashed_) {
      for (std::size_t i = 0; i < keys_.size(); ++i)
        if (keys_[i] == k) return int(i);
      added = true;
      keys_.push_back(k);
      return int(keys_.size() - 1);
    }
    std::size_t s = hash(k) & mask_;
    for (; slots_[s].id >= 0; s = (s + 1) & mask_)
      if (slots_[s].key == k) return slots_[s].id;
    added = true;
    slots_[s] = {k, count_};
    if (2 * std::size_t(++count_) > slots_.size()) resize(2 * slots_.size());
    return count_ - 1;
  }

 private:
  struct Slot {
    Key key{};
    int id = -1;
  };
  static std::size_t hash(const Key& k) {
    return std::size_t(mix((std::uint64_t(k.x) << 32 | k.y) ^ mix(k.z + 0x9e3779b97f4a7c15ull)));
  }
  void resize(std::size_t capacity) {
    old_.swap(slots_);
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    for (const Slot& o : old_) {
      if (o.id < 0) continue;
      std::size_t s = hash(o.key) & mask_;
      while (slots_[s].id >= 0) s = (s + 1) & mask_;
      slots_[s] = o;
    }
    old_.clear();
  }
  static constexpr std::size_t kLinearLimit = 24;
  static constexpr std::size_t kFirstCapacity = 256;
  std::vector<Key> keys_;          // the linear scan's keys
  std::vector<Slot> slots_, old_;  // the table's (old_: while it grows)
  std::size_t mask_ = 0;
  int count_ = 0;
  bool hashed_ = false;
};

// Scratch space reused across calls on the same thread.
struct Scratch {
  VertexIds vertices;
  std::vector<int> bucket_start, bucket_slots, first_slot, edge_of_first, seen, first_by_hi;
  std::vector<int> uses;  // the slots of one edge used three or more times
};
thread_local Scratch scratch;

// Edge ids for the included slots of `p`, whose vertex ids are given: slots with equal
// (lower id, higher id) vertex pairs share an id, numbered in order of first use. The
// slots are bucketed by their lower vertex (a counting sort that keeps slot order); in a
// bucket, a short scan finds the earlier slot with the same higher vertex.
void assign_edge_ids(PatchTopology& p, std::size_t vertices) {
  const std::size_t slots = 3 * p.vertex_id.size();
  auto included = [&](std::size_t slot) { return p.vertex_id[slot / 3][0] >= 0; };
  auto ends = [&](std::size_t slot) {
    const auto& ids = p.vertex_id[slot / 3];
    const int a = ids[(slot % 3 + 1) % 3], b = ids[(slot % 3 + 2) % 3];
    return std::pair{std::size_t(std::min(a, b)), std::max(a, b)};
  };
  std::vector<int>& start = scratch.bucket_start;
  std::vector<int>& bucket = scratch.bucket_slots;
  std::vector<int>& first = scratch.first_slot;  // per slot: the first slot of its edge
  start.assign(vertices + 1, 0);
  first.assign(slots, -1);
  for (std::size_t slot = 0; slot < slots; ++slot)
    if (included(slot)) ++start[ends(slot).first + 1];
  for (std::size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  bucket.resize(std::size_t(start[vertices]));
  for (std::size_t slot = 0; slot < slots; ++slot)
    if (included(slot)) bucket[std::size_t(start[ends(slot).first]++)] = int(slot);
  // start[v] is now the end of bucket v and the beginning of bucket v + 1. In bucket v,
  // seen[hi] == v marks a higher vertex already met, first_by_hi[hi] its first slot.
  std::vector<int>& seen = scratch.seen;
  std::vector<int>& first_by_hi = scratch.first_by_hi;
  seen.assign(vertices, -1);
  first_by_hi.resize(vertices);
  for (std::size_t v = 0, b0 = 0; v < vertices; b0 = std::size_t(start[v]), ++v) {
    for (std::size_t i = b0; i < std::size_t(start[v]); ++i) {
      const std::size_t slot = std::size_t(bucket[i]);
      const int hi = ends(slot).second;
      if (seen[std::size_t(hi)] != int(v)) {
        seen[std::size_t(hi)] = int(v);
        first_by_hi[std::size_t(hi)] = int(slot);
      }
      first[slot] = first_by_hi[std::size_t(hi)];
    }
  }
  // Ids in slot order: a slot that is its edge's first use opens a new edge.
  std::vector<int>& edge_of_first = scratch.edge_of_first;
  edge_of_first.assign(slots, -1);
  for (std::size_t slot = 0; slot < slots; ++slot) {
    const int f = first[slot];
    if (f < 0) continue;
    if (f == int(slot)) {
      edge_of_first[slot] = int(p.edge_use.size());
      p.edge_use.push_back(0);
      p.edge_slots.push_back({-1, -1});
    }
    const int e = edge_of_first[std::size_t(f)];
    p.edge_id[slot / 3][slot % 3] = e;
    int& use = p.edge_use[std::size_t(e)];
    if (use < 2) p.edge_slots[std::size_t(e)][std::size_t(use)] = int(slot);
    ++use;
  }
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

}  // namespace

void analyze_patch(std::span<const Triangle> tris, std::span<const char> include, PatchTopology& p) {
  const std::size_t n = tris.size();
  auto included = [&](std::size_t t) { return include.empty() || include[t]; };
  p.vertex_id.assign(n, {-1, -1, -1});
  p.edge_id.assign(n, {-1, -1, -1});
  p.edge_use.clear();
  p.vertex_use.clear();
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
      if (added) p.vertex_use.push_back(0);
      p.vertex_id[t][c] = id;
      ++p.vertex_use[std::size_t(id)];
    }
  }
  assign_edge_ids(p, p.vertex_use.size());
  match_shared_edges(p);
}

void restrict_patch(const PatchTopology& all, std::span<const char> include, PatchTopology& p) {
  const std::size_t n = all.vertex_id.size();
  p.vertex_id.assign(n, {-1, -1, -1});
  p.edge_id.assign(n, {-1, -1, -1});
  p.vertex_use.assign(all.vertex_use.size(), 0);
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
