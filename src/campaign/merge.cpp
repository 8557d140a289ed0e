#include "campaign/merge.h"

#include <algorithm>
#include <map>

#include "campaign/campaign.h"
#include "judge/failure_kinds.h"
#include "io/input_error.h"

namespace wtcheck {
namespace {

std::vector<std::string> kernel_names_of(const CampaignResult& r) {
  std::vector<std::string> v;
  for (const KernelMeta& k : r.kernels) v.push_back(k.name);
  return v;
}

std::vector<std::string> generator_names_of(const CampaignResult& r) {
  std::vector<std::string> v;
  for (const GeneratorSummary& g : r.generators) v.push_back(g.generator);
  return v;
}

// The shards must be slices of one campaign: everything that decides the counts agrees.
void check_compatible(const CampaignResult& a, const CampaignResult& b, const std::string& file) {
  const auto differs = [&](const char* field, bool bad) {
    if (bad) throw InputError(file, field, "differs from the first shard's; shards must come from one campaign");
  };
  differs("seed", a.seed != b.seed);
  differs("cases_per_generator", a.cases_per_generator != b.cases_per_generator);
  differs("shard.count", a.shard.count != b.shard.count);
  differs("max_failures", a.max_failures != b.max_failures);
  differs("kernels", kernel_names_of(a) != kernel_names_of(b));
  differs("generators", generator_names_of(a) != generator_names_of(b));
  differs("build", a.build.compiler != b.build.compiler || a.build.flags != b.build.flags ||
                       a.build.version != b.build.version);
  differs("gate.kernels", a.gate_kernels != b.gate_kernels);
  differs("gate.premise", a.gate_premise != b.gate_premise);
  differs("gate.double_hits", a.gate_double_hits != b.gate_double_hits);
  differs("results", a.rows.size() != b.rows.size());
}

}  // namespace

CampaignResult combine_results(const std::vector<CampaignResult>& parts) {
  const CampaignResult& first = parts.front();
  CampaignResult m;
  m.seed = first.seed;
  m.cases_per_generator = first.cases_per_generator;
  m.max_failures = first.max_failures;
  m.shard = first.shard;
  m.progress = first.progress;
  m.build = first.build;
  m.kernels = first.kernels;
  m.gate_kernels = first.gate_kernels;
  m.gate_premise = first.gate_premise;
  m.gate_double_hits = first.gate_double_hits;
  m.generators = first.generators;
  m.generator_timing = first.generator_timing;
  m.rows = first.rows;
  for (GeneratorSummary& g : m.generators) g = {g.generator, 0, 0, {}, 0, 0};
  for (GeneratorTiming& t : m.generator_timing) t = {};
  for (ResultRow& r : m.rows) r = {r.kernel, r.generator, {}, 0.0};
  for (const CampaignResult& s : parts) {
    m.progress.begin = std::min(m.progress.begin, s.progress.begin);
    m.progress.end = std::max(m.progress.end, s.progress.end);
    m.threads = std::max(m.threads, s.threads);
    m.wall_seconds = std::max(m.wall_seconds, s.wall_seconds);  // the shards ran side by side
    m.oracle_seconds += s.oracle_seconds;
    m.oracle_pairs += s.oracle_pairs;
    m.oracle_exact_path += s.oracle_exact_path;
    m.oracle_exact_t += s.oracle_exact_t;
    for (std::size_t g = 0; g < m.generators.size(); ++g) {
      GeneratorSummary& d = m.generators[g];
      const GeneratorSummary& o = s.generators[g];
      d.cases += o.cases;
      d.pairs += o.pairs;
      d.in_band += o.in_band;
      d.outside_premise += o.outside_premise;
      for (std::size_t c = 0; c < d.categories.size(); ++c) d.categories[c] += o.categories[c];
      if (g < s.generator_timing.size()) {
        m.generator_timing[g].generation_seconds += s.generator_timing[g].generation_seconds;
        m.generator_timing[g].oracle_seconds += s.generator_timing[g].oracle_seconds;
        m.generator_timing[g].total_seconds += s.generator_timing[g].total_seconds;
      }
    }
    for (std::size_t r = 0; r < m.rows.size(); ++r) {
      m.rows[r].counts += s.rows[r].counts;
      m.rows[r].kernel_seconds += s.rows[r].kernel_seconds;
    }
  }

  // Failures: per kernel and kind, the lowest (generator, index) of the union, in the
  // order an unsharded campaign lists them; only the first of each keeps its shrunk case.
  std::map<std::string, std::size_t> gen_order;
  for (std::size_t g = 0; g < m.generators.size(); ++g) gen_order[m.generators[g].generator] = g;
  for (const KernelMeta& k : m.kernels) {
    for (int v = 0; v < kFailureKinds; ++v) {
      const std::string kind = failure_kind_name(v);
      std::vector<FailureRecord> all;
      for (const CampaignResult& s : parts)
        for (const FailureRecord& f : s.failures)
          if (f.kernel == k.name && f.verdict == kind) all.push_back(f);
      std::sort(all.begin(), all.end(), [&](const FailureRecord& a, const FailureRecord& b) {
        const std::size_t ga = gen_order.at(a.generator), gb = gen_order.at(b.generator);
        return ga != gb ? ga < gb : a.index < b.index;
      });
      if (all.size() > m.max_failures) all.resize(m.max_failures);
      for (std::size_t i = 1; i < all.size(); ++i) all[i].shrunk_file.clear();
      for (FailureRecord& f : all) m.failures.push_back(std::move(f));
    }
  }
  m.gate_failed = failed_gates(m);
  return m;
}

CampaignResult merge_shards(const std::vector<CampaignResult>& shards, const std::vector<std::string>& files) {
  if (shards.empty()) throw InputError("merge", "", "no reports given");
  const CampaignResult& first = shards.front();
  const std::uint64_t n = first.shard.count;
  std::vector<int> seen(n, -1);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const CampaignResult& s = shards[i];
    check_compatible(first, s, files[i]);
    if (s.shard.index >= n) throw InputError(files[i], "shard.index", "is not below shard.count");
    if (s.progress.partial())
      throw InputError(files[i], "partial", "the shard was interrupted; finish it with `wtcheck campaign --resume` first");
    const CaseRange want = shard_range(s.cases_per_generator, s.shard.index, n);
    if (s.shard.case_begin != want.begin || s.shard.case_end != want.end)
      throw InputError(files[i], "shard", "case range does not match shard " + std::to_string(s.shard.index) + "/" +
                                               std::to_string(n));
    if (seen[s.shard.index] >= 0)
      throw InputError(files[i], "shard.index",
                       "shard " + std::to_string(s.shard.index) + " is also in " + files[std::size_t(seen[s.shard.index])]);
    seen[s.shard.index] = int(i);
    for (std::size_t f = 0; f < s.failures.size(); ++f) {
      const FailureRecord& rec = s.failures[f];
      const std::vector<std::string> gens = generator_names_of(first), kerns = kernel_names_of(first);
      if (std::find(gens.begin(), gens.end(), rec.generator) == gens.end() ||
          std::find(kerns.begin(), kerns.end(), rec.kernel) == kerns.end() || !failure_kind_from_name(rec.verdict))
        throw InputError(files[i], "failures[" + std::to_string(f) + "]", "names an unknown kernel, generator or verdict");
    }
    for (std::size_t r = 0; r < s.rows.size(); ++r)
      if (s.rows[r].kernel != first.rows[r].kernel || s.rows[r].generator != first.rows[r].generator)
        throw InputError(files[i], "results[" + std::to_string(r) + "]", "rows are not in the first shard's order");
  }
  for (std::uint64_t k = 0; k < n; ++k)
    if (seen[k] < 0)
      throw InputError(files.front(), "shard.count",
                       "shard " + std::to_string(k) + "/" + std::to_string(n) + " is missing from the reports given");

  CampaignResult m = combine_results(shards);
  m.shard = {0, 1, 0, first.cases_per_generator};
  const std::uint64_t chunks = m.generators.size() * ((first.cases_per_generator + kChunkSize - 1) / kChunkSize);
  m.progress = {kChunkSize, 0, chunks, chunks};
  return m;
}

}  // namespace wtcheck
