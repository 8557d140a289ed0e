#include "cli/campaign_resume.h"

#include <algorithm>
#include <set>

#include "campaign/merge.h"
#include "io/input_error.h"
#include "io/json_file.h"
#include "reports/report_parse.h"

namespace wtcheck::cli {

ResumeState load_resume(const std::filesystem::path& dir) {
  const std::string file = (dir / "report.json").string();
  if (!std::filesystem::exists(file)) throw InputError("--resume", "", "no report.json in '" + dir.string() + "'");
  ResumeState s;
  s.done = report_from_json(read_json_file(file), file);
  const CampaignResult& d = s.done;
  if (!d.progress.partial()) throw InputError(file, "partial", "the campaign is complete; nothing to resume");
  if (d.progress.begin != 0) throw InputError(file, "progress.chunks_begin", "a partial report starts at chunk 0");
  if (d.progress.size != kChunkSize) throw InputError(file, "progress.chunk_size", "differs from this build's");
  const BuildMeta b = this_build();
  if (d.build.compiler != b.compiler || d.build.flags != b.flags || d.build.version != b.version)
    throw InputError(file, "build", "was written by another build (" + d.build.compiler + " " + d.build.flags +
                                        "); resume with the binary that started it");
  CampaignConfig& cfg = s.cfg;
  for (std::size_t i = 0; i < d.kernels.size(); ++i) {
    const KernelInfo* k = find_kernel(d.kernels[i].name);
    if (!k)
      throw InputError(file, "kernels[" + std::to_string(i) + "]",
                       "kernel '" + d.kernels[i].name + "' is not registered (a plugin needs --plugin)");
    cfg.kernels.push_back(k);
  }
  for (std::size_t i = 0; i < d.generators.size(); ++i) {
    const GeneratorInfo* g = find_generator(d.generators[i].generator);
    if (!g) throw InputError(file, "generators[" + std::to_string(i) + "]", "unknown generator");
    cfg.generators.push_back(g);
  }
  for (std::size_t i = 0; i < d.gate_kernels.size(); ++i) {
    const KernelInfo* k = find_kernel(d.gate_kernels[i]);
    if (!k || std::find(cfg.kernels.begin(), cfg.kernels.end(), k) == cfg.kernels.end())
      throw InputError(file, "gate.kernels[" + std::to_string(i) + "]",
                       "kernel " + quote_input(d.gate_kernels[i]) + " is not among the report's kernels");
    cfg.gate.push_back(k);
  }
  cfg.gate_premise = d.gate_premise;
  cfg.gate_double_hits = d.gate_double_hits;
  cfg.cases = d.cases_per_generator;
  cfg.seed = d.seed;
  cfg.max_failures = d.max_failures;
  cfg.shard_index = d.shard.index;
  cfg.shard_count = d.shard.count;
  cfg.first_chunk = d.progress.end;
  const CaseRange want = shard_range(cfg.cases, cfg.shard_index, std::max<std::uint64_t>(1, cfg.shard_count));
  const std::uint64_t total = cfg.generators.size() * ((want.end - want.begin + kChunkSize - 1) / kChunkSize);
  if (d.progress.total != total) throw InputError(file, "progress.chunks_total", "does not match the recorded settings");
  return s;
}

CampaignResult finish_resume(const ResumeState& s, const CampaignResult& rest, const std::filesystem::path& dir) {
  CampaignResult all = combine_results({s.done, rest});
  all.progress = {kChunkSize, 0, rest.progress.end, rest.progress.total};
  all.wall_seconds = s.done.wall_seconds + rest.wall_seconds;
  // The files of failures that are no longer among the lowest-indexed ones.
  std::set<std::filesystem::path> keep;
  for (const FailureRecord& f : all.failures) {
    keep.insert(dir / f.file);
    if (!f.shrunk_file.empty()) keep.insert(dir / f.shrunk_file);
  }
  const std::filesystem::path failures = dir / "failures";
  if (std::filesystem::exists(failures)) {
    std::vector<std::filesystem::path> stale;
    for (const auto& e : std::filesystem::recursive_directory_iterator(failures))
      if (e.is_regular_file() && !keep.count(e.path())) stale.push_back(e.path());
    for (const auto& p : stale) std::filesystem::remove(p);
  }
  return all;
}

}  // namespace wtcheck::cli
