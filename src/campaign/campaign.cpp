#include "campaign/campaign.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include "campaign/shrink.h"
#include "io/atomic_file.h"
#include "io/case_io.h"
#include "judge/judge.h"

namespace wtcheck {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint64_t kChunk = kChunkSize;


double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// A failure candidate, ordered by where it occurs in the campaign.
struct Candidate {
  std::size_t generator;
  std::uint64_t index;
  bool operator<(const Candidate& o) const {
    return generator != o.generator ? generator < o.generator : index < o.index;
  }
};

// Keeps the `cap` smallest candidates.
void keep_smallest(std::vector<Candidate>& v, Candidate c, unsigned cap) {
  if (cap == 0 || (v.size() == cap && !(c < v.back()))) return;
  v.insert(std::upper_bound(v.begin(), v.end(), c), c);
  if (v.size() > cap) v.pop_back();
}

// What one chunk (of one generator) adds: counts per kernel, the generator's summary and
// timing, failure candidates. Chunks are committed in chunk order, so a run that stops
// (an interruption, a kernel that fails) has judged exactly a prefix of the chunk order.
struct ChunkTally {
  std::size_t generator = 0;
  std::vector<Counts> counts;       // [kernel]
  std::vector<double> kernel_time;  // [kernel]
  GeneratorSummary gen;
  GeneratorTiming timing;
  std::vector<std::vector<Candidate>> failures;  // [kernel * kFailureKinds + kind]
  double oracle_time = 0.0;
  oracle::Stats oracle_stats;

  void reset(std::size_t g, std::size_t kernels) {
    generator = g;
    counts.assign(kernels, {});
    kernel_time.assign(kernels, 0.0);
    gen = {};
    timing = {};
    failures.assign(kernels * kFailureKinds, {});
    oracle_time = 0.0;
    oracle_stats = {};
  }
};

// The whole campaign's counts, fed chunk by chunk in chunk order.
struct CampaignTally {
  std::size_t generators = 0;
  std::vector<Counts> counts;        // [kernel * generators + generator]
  std::vector<double> kernel_time;   // same index
  std::vector<GeneratorSummary> gen;
  std::vector<GeneratorTiming> timing;
  // [kernel * kFailureKinds + kind]: the verdicts, then the metamorphic relations.
  std::vector<std::vector<Candidate>> failures;
  double oracle_time = 0.0;
  oracle::Stats oracle_stats;

  CampaignTally(std::size_t kernels, std::size_t G)
      : generators(G), counts(kernels * G), kernel_time(kernels * G, 0.0), gen(G), timing(G),
        failures(kernels * kFailureKinds) {}

  void add(const ChunkTally& t, unsigned max_failures) {
    const std::size_t G = generators, g = t.generator;
    for (std::size_t k = 0; k < t.counts.size(); ++k) {
      counts[k * G + g] += t.counts[k];
      kernel_time[k * G + g] += t.kernel_time[k];
    }
    GeneratorSummary& s = gen[g];
    s.cases += t.gen.cases;
    s.pairs += t.gen.pairs;
    s.in_band += t.gen.in_band;
    s.outside_premise += t.gen.outside_premise;
    for (int c = 0; c < oracle::kCategoryCount; ++c) s.categories[c] += t.gen.categories[c];
    timing[g].generation_seconds += t.timing.generation_seconds;
    timing[g].oracle_seconds += t.timing.oracle_seconds;
    timing[g].total_seconds += t.timing.total_seconds;
    for (std::size_t f = 0; f < t.failures.size(); ++f)
      for (const Candidate& c : t.failures[f]) keep_smallest(failures[f], c, max_failures);
    oracle_time += t.oracle_time;
    oracle_stats += t.oracle_stats;
  }
};

// One worker's storage, reused from chunk to chunk.
struct ChunkScratch {
  std::vector<Case> cases;
  std::vector<CaseFacts> facts{kChunk};  // never resized: a CaseFacts does not move
  std::vector<std::vector<std::vector<std::optional<KernelHit>>>> hits;  // [kernel][case]
  Judge judge;
};

// Judges cases [b0, b1) of the chunk that starts at case `first` (generated into `w`).
void judge_batch(const CampaignConfig& cfg, std::size_t g, std::uint64_t first, std::uint64_t b0, std::uint64_t b1,
                 ChunkScratch& w, ChunkTally& a) {
  const std::size_t NK = cfg.kernels.size();
  for (std::uint64_t i = b0; i < b1; ++i) w.facts[i].identify_vertices(w.cases[i]);
  const auto t0 = Clock::now();
  for (std::uint64_t i = b0; i < b1; ++i) w.facts[i].classify(w.cases[i], a.oracle_stats);
  const double oracle_s = seconds(Clock::now() - t0);
  a.oracle_time += oracle_s;
  a.timing.oracle_seconds += oracle_s;
  for (std::uint64_t i = b0; i < b1; ++i) w.facts[i].build_context(w.cases[i]);
  for (std::uint64_t i = b0; i < b1; ++i) {
    ++a.gen.cases;
    for (const oracle::PairResult& r : w.facts[i].oracle()) {
      ++a.gen.pairs;
      ++a.gen.categories[int(r.category)];
      a.gen.in_band += r.in_band;
      a.gen.outside_premise += !r.premise.holds();
    }
  }
  for (std::size_t k = 0; k < NK; ++k) {
    const KernelInfo& kern = *cfg.kernels[k];
    std::vector<std::vector<std::optional<KernelHit>>>& hits = w.hits[k];
    hits.resize(w.cases.size());
    KernelStats stats;
    for (std::uint64_t i = b0; i < b1; ++i) hits[i].resize(w.cases[i].triangles.size());
    const auto k0 = Clock::now();
    for (std::uint64_t i = b0; i < b1; ++i)
      kern.impl->intersect_batch(w.cases[i].ray, {w.cases[i].triangles, &w.facts[i].columns()}, hits[i], stats);
    a.kernel_time[k] += seconds(Clock::now() - k0);
    a.counts[k].fallbacks += stats.fallbacks;
  }
  for (std::uint64_t i = b0; i < b1; ++i) {
    w.judge.start(w.cases[i], w.facts[i]);
    for (std::size_t k = 0; k < NK; ++k) {
      const FailureMask failures = w.judge.judge(*cfg.kernels[k], w.hits[k][i], a.counts[k]);
      for (int kind = 0; kind < kFailureKinds; ++kind)
        if ((failures >> kind) & 1u) keep_smallest(a.failures[k * kFailureKinds + kind], {g, first + i}, cfg.max_failures);
    }
  }
}

// Cases are judged in batches of about this many pairs (whole cases), so that what one
// batch's oracle and kernels write is still in cache when the judge reads it.
constexpr std::size_t kBatchPairs = 1024;

// Judges cases [first, first + n) of generator g with every kernel into `a`, batch by
// batch: the oracle once per case, each kernel timed alone over the batch, then the judge,
// case by case (what the kernels share of a case is made once).
void judge_chunk(const CampaignConfig& cfg, std::size_t g, std::uint64_t first, std::uint64_t n, ChunkScratch& w,
                 ChunkTally& a) {
  const std::size_t NK = cfg.kernels.size();
  a.reset(g, NK);
  w.cases.resize(n);
  w.hits.resize(NK);
  const auto g0 = Clock::now();
  for (std::uint64_t i = 0; i < n; ++i) cfg.generators[g]->fill(cfg.seed, first + i, w.cases[i]);
  a.timing.generation_seconds += seconds(Clock::now() - g0);
  for (std::uint64_t b0 = 0, b1 = 0; b0 < n; b0 = b1) {
    // The batch [b0, b1): whole cases until they hold kBatchPairs pairs or more.
    for (std::size_t pairs = 0; b1 < n && pairs < kBatchPairs; ++b1) pairs += w.cases[b1].triangles.size();
    judge_batch(cfg, g, first, b0, b1, w, a);
  }
  a.timing.total_seconds += seconds(Clock::now() - g0);
}

// The campaign's result from its tally (no failure files yet).
CampaignResult assemble(const CampaignConfig& cfg, const CampaignTally& acc, CaseRange range, unsigned threads,
                        ChunkProgress progress) {
  const std::size_t G = cfg.generators.size(), NK = cfg.kernels.size();
  CampaignResult res;
  res.seed = cfg.seed;
  res.threads = threads;
  res.cases_per_generator = cfg.cases;
  res.shard = {cfg.shard_index, std::max<std::uint64_t>(1, cfg.shard_count), range.begin, range.end};
  res.max_failures = cfg.max_failures;
  res.progress = progress;
  res.build = this_build();
  for (const KernelInfo* k : cfg.kernels) res.kernels.push_back({std::string(k->name), k->culls_backfaces, std::string(k->flags), std::string(k->source)});
  for (std::size_t g = 0; g < G; ++g) {
    GeneratorSummary s = acc.gen[g];
    s.generator = std::string(cfg.generators[g]->name);
    res.generators.push_back(s);
    res.generator_timing.push_back(acc.timing[g]);
  }
  res.oracle_seconds = acc.oracle_time;
  res.oracle_pairs = acc.oracle_stats.pairs;
  res.oracle_exact_path = acc.oracle_stats.exact_path;
  res.oracle_exact_t = acc.oracle_stats.exact_t;
  for (std::size_t k = 0; k < NK; ++k) {
    for (std::size_t g = 0; g < G; ++g)
      res.rows.push_back({std::string(cfg.kernels[k]->name), std::string(cfg.generators[g]->name), acc.counts[k * G + g],
                          acc.kernel_time[k * G + g]});
    for (int v = 0; v < kFailureKinds; ++v)
      for (const Candidate& c : acc.failures[k * kFailureKinds + v])
        res.failures.push_back({std::string(cfg.kernels[k]->name), failure_kind_name(v),
                                std::string(cfg.generators[c.generator]->name), c.index, "", ""});
  }
  for (const KernelInfo* k : cfg.gate) res.gate_kernels.emplace_back(k->name);
  res.gate_premise = cfg.gate_premise;
  res.gate_double_hits = cfg.gate_double_hits;
  res.gate_failed = failed_gates(res);
  return res;
}

// Saves every failure's case under out_dir/failures/KERNEL/KIND/, and the first of each
// kernel and kind shrunk too (not after a kernel failed: shrinking would call it again).
// A kernel that fails while shrinking stops the shrinking, not the report.
void save_failures(const CampaignConfig& cfg, const std::filesystem::path& out_dir, CampaignResult& res,
                   std::exception_ptr& error, std::exception_ptr* error_out) {
  std::string last_kernel, last_kind;
  for (FailureRecord& f : res.failures) {
    const bool first = f.kernel != last_kernel || f.verdict != last_kind;
    last_kernel = f.kernel;
    last_kind = f.verdict;
    const GeneratorInfo& gen = **std::find_if(cfg.generators.begin(), cfg.generators.end(),
                                              [&](const GeneratorInfo* g) { return g->name == f.generator; });
    const Case cs = gen.make(cfg.seed, f.index);
    const std::filesystem::path dir = std::filesystem::path("failures") / f.kernel / f.verdict;
    const std::filesystem::path rel = dir / (case_content_hash(cs) + ".json");
    write_file_atomic(out_dir / rel, case_to_json(cs).dump(2) + "\n");
    f.file = rel.generic_string();
    if (!first || !cfg.shrink || error) continue;
    const KernelInfo& kernel = **std::find_if(cfg.kernels.begin(), cfg.kernels.end(),
                                              [&](const KernelInfo* k) { return k->name == f.kernel; });
    try {
      ShrinkStats st;
      Case small = shrink_case(cs, kernel, *failure_kind_from_name(f.verdict), st, cfg.shrink_evaluations);
      const std::filesystem::path srel = dir / (case_content_hash(small) + ".min.json");
      write_file_atomic(out_dir / srel, case_to_json(small).dump(2) + "\n");
      f.shrunk_file = srel.generic_string();
    } catch (...) {
      if (!error_out) throw;
      error = std::current_exception();
      *error_out = error;
    }
  }
}

}  // namespace

CaseRange shard_range(std::uint64_t cases, std::uint64_t index, std::uint64_t count) {
  using Wide = unsigned __int128;
  const auto at = [&](std::uint64_t i) { return std::uint64_t(Wide(cases) * i / count); };
  return {at(index), at(index + 1)};
}

CampaignResult run_campaign(const CampaignConfig& cfg, const std::filesystem::path& out_dir,
                            std::exception_ptr* error_out) {
  const std::size_t G = cfg.generators.size(), NK = cfg.kernels.size();
  const CaseRange range = shard_range(cfg.cases, cfg.shard_index, std::max<std::uint64_t>(1, cfg.shard_count));
  const std::uint64_t slice = range.end - range.begin;
  const std::uint64_t chunks_per_gen = (slice + kChunk - 1) / kChunk;
  const std::uint64_t total_chunks = chunks_per_gen * G;
  const unsigned threads = std::max(1u, cfg.threads);
  const std::uint64_t first_chunk = std::min(cfg.first_chunk, total_chunks);
  std::atomic<std::uint64_t> next_chunk{first_chunk}, done_cases{0};

  // One tally, fed in chunk order: chunks finished out of order wait in `pending`.
  CampaignTally acc(NK, G);
  std::mutex commit_mutex;
  std::map<std::uint64_t, ChunkTally> pending;
  std::uint64_t committed = first_chunk;  // chunks [first_chunk, committed) are in acc
  const auto commit = [&](std::uint64_t chunk, ChunkTally&& t) {
    std::lock_guard<std::mutex> lock(commit_mutex);
    pending.emplace(chunk, std::move(t));
    for (auto it = pending.begin(); it != pending.end() && it->first == committed; it = pending.erase(it), ++committed)
      acc.add(it->second, cfg.max_failures);
  };

  const auto start = Clock::now();
  // A kernel behind a process (cmd:NAME) can fail with an InputError in any worker: the first
  // error stops every worker and is rethrown on the calling thread.
  std::mutex error_mutex;
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto work = [&] {
    ChunkScratch scratch;
    ChunkTally tally;
    for (;;) {
      if ((cfg.stop && cfg.stop->load()) || failed.load()) break;
      const std::uint64_t chunk = next_chunk.fetch_add(1);
      if (chunk >= total_chunks) break;
      const std::size_t g = std::size_t(chunk / chunks_per_gen);
      const std::uint64_t first = range.begin + (chunk % chunks_per_gen) * kChunk;
      const std::uint64_t n = std::min(kChunk, range.end - first);
      judge_chunk(cfg, g, first, n, scratch, tally);
      commit(chunk, std::move(tally));
      const std::uint64_t d = done_cases.fetch_add(n) + n;
      if (cfg.progress) cfg.progress(d, slice * G);
    }
  };
  auto worker = [&] {
    try {
      work();
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error && !error_out) std::rethrow_exception(error);
  if (error_out) *error_out = error;

  // The tally holds chunks [first_chunk, committed), merged in chunk order.
  CampaignResult res = assemble(cfg, acc, range, threads, {kChunk, first_chunk, committed, total_chunks});
  if (!out_dir.empty()) save_failures(cfg, out_dir, res, error, error_out);
  res.wall_seconds = seconds(Clock::now() - start);
  return res;
}

}  // namespace wtcheck
