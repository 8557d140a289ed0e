#include "scene/scene_merge.h"

#include <algorithm>

#include "io/input_error.h"

namespace wtcheck {
namespace {

void same(bool ok, const std::string& file, const char* field) {
  if (!ok) throw InputError(file, field, "differs from the first shard's; shards must come from one scene run");
}

}  // namespace

SceneResult merge_scene_shards(const std::vector<SceneResult>& shards, const std::vector<std::string>& files) {
  if (shards.empty()) throw InputError("merge", "", "no reports given");
  const SceneResult& first = shards.front();
  const std::uint64_t n = first.shard_count;
  std::vector<int> seen(n, -1);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const SceneResult& s = shards[i];
    same(s.seed == first.seed, files[i], "seed");
    same(s.scene == first.scene && s.scene_file == first.scene_file && s.triangles == first.triangles, files[i], "scene");
    same(s.shard_count == n, files[i], "shard.count");
    same(s.build.compiler == first.build.compiler && s.build.flags == first.build.flags &&
             s.build.version == first.build.version,
         files[i], "build");
    same(s.gate == first.gate, files[i], "gate.kernels");
    same(s.rows.size() == first.rows.size(), files[i], "results");
    for (std::size_t r = 0; r < s.rows.size(); ++r) {
      const SceneRow &a = s.rows[r], &b = first.rows[r];
      same(a.kernel == b.kernel && a.traversal == b.traversal && a.effect == b.effect && a.max_saved == b.max_saved &&
               a.policy == b.policy && a.direction == b.direction,
           files[i], "results");
    }
    if (s.shard_index >= n) throw InputError(files[i], "shard.index", "is not below shard.count");
    if (seen[s.shard_index] >= 0)
      throw InputError(files[i], "shard.index",
                       "shard " + std::to_string(s.shard_index) + " is also in " + files[std::size_t(seen[s.shard_index])]);
    seen[s.shard_index] = int(i);
  }
  for (std::uint64_t k = 0; k < n; ++k)
    if (seen[k] < 0)
      throw InputError(files.front(), "shard.count",
                       "shard " + std::to_string(k) + "/" + std::to_string(n) + " is missing from the reports given");

  SceneResult m = first;
  m.shard_index = 0;
  m.shard_count = 1;
  m.oracle_pairs = m.oracle_exact_path = 0;
  m.wall_seconds = m.build_seconds = 0;
  for (SceneRow& r : m.rows) {
    SceneRow blank;
    blank.kernel = r.kernel, blank.traversal = r.traversal, blank.scene = r.scene, blank.effect = r.effect;
    blank.judged_closest = r.judged_closest, blank.judged_grazing = r.judged_grazing, blank.counted = r.counted;
    blank.judged_parity = r.judged_parity, blank.judged_secondary = r.judged_secondary;
    blank.policy = r.policy, blank.direction = r.direction;
    blank.max_saved = r.max_saved;
    blank.library = r.library;
    r = blank;
  }
  for (const SceneResult& s : shards) {
    m.threads = std::max(m.threads, s.threads);
    m.wall_seconds = std::max(m.wall_seconds, s.wall_seconds);
    m.build_seconds = std::max(m.build_seconds, s.build_seconds);
    m.oracle_pairs += s.oracle_pairs;
    m.oracle_exact_path += s.oracle_exact_path;
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
      SceneRow& d = m.rows[i];
      const SceneRow& o = s.rows[i];
      d.add_counts(o);
      d.saved.insert(d.saved.end(), o.saved.begin(), o.saved.end());
    }
  }
  for (SceneRow& r : m.rows) {
    std::sort(r.saved.begin(), r.saved.end(), [](const SavedRay& a, const SavedRay& b) { return a.ray_index < b.ray_index; });
    if (r.saved.size() > r.max_saved) r.saved.resize(r.max_saved);
    r.saved_cases = r.saved.size();
  }
  m.gate_failed = failed_scene_gates(m);
  return m;
}

}  // namespace wtcheck
