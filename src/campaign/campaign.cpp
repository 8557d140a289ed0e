#include "campaign/campaign.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include "campaign/failure_kinds.h"
#include "campaign/shrink.h"
#include "io/atomic_file.h"
#include "io/case_io.h"
#include "oracle/oracle.h"
#include "verify/sign_checks.h"
#include "wtcheck/build_info.h"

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

struct Accum {
  std::vector<Counts> counts;        // [kernel * G + generator]
  std::vector<double> kernel_time;   // same index
  std::vector<GeneratorSummary> gen;
  std::vector<GeneratorTiming> timing;
  // [kernel * kFailureKinds + kind]: the verdicts, then the metamorphic relations.
  std::vector<std::vector<Candidate>> failures;
  double oracle_time = 0.0;
  oracle::Stats oracle_stats;

  void add(const ChunkTally& t, unsigned max_failures) {
    const std::size_t G = gen.size(), g = t.generator;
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

}  // namespace

BuildMeta this_build() {
  return {build_info::compiler, build_info::flags, build_info::fp_flags, build_info::build_type,
          build_info::version};
}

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

  // One accumulator, fed in chunk order: chunks finished out of order wait in `pending`.
  std::vector<Accum> acc(1);
  for (Accum& a : acc) {
    a.counts.assign(NK * G, {});
    a.kernel_time.assign(NK * G, 0.0);
    a.gen.assign(G, {});
    a.timing.assign(G, {});
    a.failures.assign(NK * kFailureKinds, {});
  }
  std::mutex commit_mutex;
  std::map<std::uint64_t, ChunkTally> pending;
  std::uint64_t committed = first_chunk;  // chunks [first_chunk, committed) are in acc
  const auto commit = [&](std::uint64_t chunk, ChunkTally&& t) {
    std::lock_guard<std::mutex> lock(commit_mutex);
    pending.emplace(chunk, std::move(t));
    for (auto it = pending.begin(); it != pending.end() && it->first == committed; it = pending.erase(it), ++committed)
      acc[0].add(it->second, cfg.max_failures);
  };

  const auto start = Clock::now();
  // A kernel behind a process (cmd:NAME) can fail with an InputError in any worker: the first
  // error stops every worker and is rethrown on the calling thread.
  std::mutex error_mutex;
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto work = [&](unsigned) {
    ChunkTally a;
    std::vector<Case> cases;
    std::vector<std::vector<oracle::PairResult>> verdicts;
    std::vector<std::vector<std::optional<KernelHit>>> hits;
    std::vector<CaseContext> contexts;
    MetamorphicChecker metamorphic;
    std::vector<EdgeSample> samples;
    for (;;) {
      if ((cfg.stop && cfg.stop->load()) || failed.load()) break;
      const std::uint64_t chunk = next_chunk.fetch_add(1);
      if (chunk >= total_chunks) break;
      const std::size_t g = std::size_t(chunk / chunks_per_gen);
      const std::uint64_t first = range.begin + (chunk % chunks_per_gen) * kChunk;
      const std::uint64_t n = std::min(kChunk, range.end - first);
      a.reset(g, NK);
      cases.resize(n);
      verdicts.resize(n);
      hits.resize(n);
      const auto g0 = Clock::now();
      for (std::uint64_t i = 0; i < n; ++i) cfg.generators[g]->fill(cfg.seed, first + i, cases[i]);

      // The oracle, once per pair, shared by all kernels.
      const auto t0 = Clock::now();
      a.timing.generation_seconds += seconds(t0 - g0);
      for (std::uint64_t i = 0; i < n; ++i) {
        verdicts[i].resize(cases[i].triangles.size());
        for (std::size_t t = 0; t < cases[i].triangles.size(); ++t)
          verdicts[i][t] = oracle::classify(cases[i].ray, cases[i].triangles[t], a.oracle_stats);
      }
      const double oracle_s = seconds(Clock::now() - t0);
      a.oracle_time += oracle_s;
      a.timing.oracle_seconds += oracle_s;

      if (contexts.size() < n) contexts.resize(n);
      GeneratorSummary& gs = a.gen;
      for (std::uint64_t i = 0; i < n; ++i) {
        make_case_context(cases[i].triangles, verdicts[i], contexts[i]);
        ++gs.cases;
        for (const oracle::PairResult& r : verdicts[i]) {
          ++gs.pairs;
          ++gs.categories[int(r.category)];
          gs.in_band += r.in_band;
          gs.outside_premise += !r.premise.holds();
        }
      }

      for (std::size_t k = 0; k < NK; ++k) {
        const KernelInfo& kern = *cfg.kernels[k];
        KernelStats stats;
        // Time the kernel alone, over the whole chunk.
        for (std::uint64_t i = 0; i < n; ++i) hits[i].resize(cases[i].triangles.size());
        const auto k0 = Clock::now();
        for (std::uint64_t i = 0; i < n; ++i)
          kern.impl->intersect(cases[i].ray, cases[i].triangles, hits[i], stats);
        a.kernel_time[k] += seconds(Clock::now() - k0);
        Counts& cnt = a.counts[k];
        cnt.fallbacks += stats.fallbacks;
        for (std::uint64_t i = 0; i < n; ++i) {
          const KernelOutcome o = find_failures(kern, cases[i], contexts[i], hits[i], metamorphic);
          cnt += o.verdicts.counts;
          cnt.metamorphic_outside_band += o.metamorphic.outside_band != 0;
          cnt.metamorphic_violations += o.metamorphic.violated != 0;
          for (int rel = 0; rel < kRelationCount; ++rel) cnt.metamorphic_by_relation[rel] += (o.metamorphic.violated >> rel) & 1u;
          for (int kind = 0; kind < kFailureKinds; ++kind)
            if ((o.failures >> kind) & 1u)
              keep_smallest(a.failures[k * kFailureKinds + kind], {g, first + i}, cfg.max_failures);
        }
        // Claims 1-3 on the instrumented 2D stage, on every pair of the chunk.
        if (kern.edges) {
          for (std::uint64_t i = 0; i < n; ++i) {
            samples.resize(cases[i].triangles.size());
            SignViolations sv;
            for (std::size_t t = 0; t < cases[i].triangles.size(); ++t) {
              samples[t] = kern.edges(cases[i].ray, cases[i].triangles[t]);
              check_edge_signs(samples[t], sv);
            }
            // Claim 2 on the edges the patch topology found shared (vertices equal bit for bit).
            const PatchTopology& topo = contexts[i].all;
            for (const auto& slots : topo.edge_slots) {
              if (slots[1] < 0) continue;
              const int ta = slots[0] / 3, ka = slots[0] % 3, tb = slots[1] / 3, kb = slots[1] % 3;
              if (ta == tb || topo.vertex_id[ta][(ka + 1) % 3] == topo.vertex_id[ta][(ka + 2) % 3]) continue;
              const bool opposite = topo.vertex_id[ta][(ka + 1) % 3] == topo.vertex_id[tb][(kb + 2) % 3];
              check_shared_edge(samples[ta], ka, samples[tb], kb, opposite, sv);
            }
            cnt.sign_checked_pairs += cases[i].triangles.size();
            cnt.sign += sv;
          }
        }
      }
      a.timing.total_seconds += seconds(Clock::now() - g0);
      commit(chunk, std::move(a));
      const std::uint64_t d = done_cases.fetch_add(n) + n;
      if (cfg.progress) cfg.progress(d, slice * G);
    }
  };
  auto worker = [&](unsigned tid) {
    try {
      work(tid);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (std::thread& t : pool) t.join();
  if (error && !error_out) std::rethrow_exception(error);
  if (error_out) *error_out = error;

  // The accumulator holds chunks [first_chunk, committed), merged in chunk order.
  CampaignResult res;
  res.seed = cfg.seed;
  res.threads = threads;
  res.cases_per_generator = cfg.cases;
  res.shard = {cfg.shard_index, std::max<std::uint64_t>(1, cfg.shard_count), range.begin, range.end};
  res.max_failures = cfg.max_failures;
  res.progress = {kChunk, first_chunk, committed, total_chunks};
  res.build = this_build();
  for (const KernelInfo* k : cfg.kernels) res.kernels.push_back({std::string(k->name), k->culls_backfaces, std::string(k->flags), std::string(k->source)});
  for (std::size_t g = 0; g < G; ++g) {
    GeneratorSummary s;
    s.generator = std::string(cfg.generators[g]->name);
    for (const Accum& a : acc) {
      s.cases += a.gen[g].cases;
      s.pairs += a.gen[g].pairs;
      s.in_band += a.gen[g].in_band;
      s.outside_premise += a.gen[g].outside_premise;
      for (int c = 0; c < oracle::kCategoryCount; ++c) s.categories[c] += a.gen[g].categories[c];
    }
    res.generators.push_back(s);
    GeneratorTiming tm;
    for (const Accum& a : acc) {
      tm.generation_seconds += a.timing[g].generation_seconds;
      tm.oracle_seconds += a.timing[g].oracle_seconds;
      tm.total_seconds += a.timing[g].total_seconds;
    }
    res.generator_timing.push_back(tm);
  }
  oracle::Stats os;
  for (const Accum& a : acc) {
    os += a.oracle_stats;
    res.oracle_seconds += a.oracle_time;
  }
  res.oracle_pairs = os.pairs;
  res.oracle_exact_path = os.exact_path;
  res.oracle_exact_t = os.exact_t;
  for (std::size_t k = 0; k < NK; ++k) {
    for (std::size_t g = 0; g < G; ++g) {
      ResultRow row{std::string(cfg.kernels[k]->name), std::string(cfg.generators[g]->name), {}, 0.0};
      for (const Accum& a : acc) {
        row.counts += a.counts[k * G + g];
        row.kernel_seconds += a.kernel_time[k * G + g];
      }
      res.rows.push_back(row);
    }
    for (int v = 0; v < kFailureKinds; ++v) {
      std::vector<Candidate> all;
      for (const Accum& a : acc)
        for (const Candidate& c : a.failures[k * kFailureKinds + v]) keep_smallest(all, c, cfg.max_failures);
      for (const Candidate& c : all) {
        FailureRecord f{std::string(cfg.kernels[k]->name), failure_kind_name(v),
                        std::string(cfg.generators[c.generator]->name), c.index, "", ""};
        if (!out_dir.empty()) {
          const Case cs = cfg.generators[c.generator]->make(cfg.seed, c.index);
          const std::filesystem::path dir = std::filesystem::path("failures") / f.kernel / f.verdict;
          const std::filesystem::path rel = dir / (case_content_hash(cs) + ".json");
          write_file_atomic(out_dir / rel, case_to_json(cs).dump(2) + "\n");
          f.file = rel.generic_string();
          // The first failure of each kernel and kind is also saved shrunk.
          // (Not after a kernel failed: shrinking would call it again.)
          // A kernel that fails while shrinking stops the shrinking, not the report.
          if (&c == &all.front() && cfg.shrink && !error) {
            try {
              ShrinkStats st;
              Case small = shrink_case(cs, *cfg.kernels[k], v, st, cfg.shrink_evaluations);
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
        res.failures.push_back(f);
      }
    }
  }
  for (const KernelInfo* k : cfg.gate) res.gate_kernels.emplace_back(k->name);
  res.gate_premise = cfg.gate_premise;
  res.gate_failed = failed_gates(res);
  res.wall_seconds = seconds(Clock::now() - start);
  return res;
}

}  // namespace wtcheck
