// `wtcheck campaign`: run kernels against generators, write the report, gate.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <optional>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "campaign/campaign.h"
#include "cli/campaign_resume.h"
#include "cli/commands.h"
#include "cli/interrupt.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "reports/report_files.h"
#include "reports/report_json.h"
#include "reports/report_markdown.h"

namespace wtcheck::cli {
namespace {

// The default budget: all kernels on all generators in about a minute on 2 cores.
constexpr const char* kDefaultCases = "250000";

struct CampaignOptions {
  std::string kernels = "all", generators = "all", cases = kDefaultCases, seed = "1";
  std::string threads, gate, premise = "all", max_failures = "5", out = "wtcheck-out", shard = "0/1", resume;
  bool full_table = false;
  bool gate_double_hits = false;  // single-hit violations fail the gate too  // print the kernel x generator table instead of the per-kernel summary
  // Settings that --resume takes from the partial report instead (set when given).
  std::vector<const CLI::Option*> recorded;
};

int run(const CampaignOptions& o) {
  // Validate everything before touching the output folder.
  std::optional<ResumeState> resume;
  if (!o.resume.empty()) {
    for (const CLI::Option* opt : o.recorded)
      if (opt->count() > 0)
        throw InputError(opt->get_name(), "", "is taken from the partial report with --resume; leave it out");
    resume = load_resume(o.resume);
  }
  CampaignConfig cfg;
  cfg.kernels = parse_kernels("--kernels", o.kernels);
  cfg.generators = parse_generators("--generators", o.generators);
  cfg.cases = parse_count("--cases", o.cases, kMaxCasesPerGenerator);
  cfg.seed = parse_count("--seed", o.seed, UINT64_MAX, true);
  cfg.threads = o.threads.empty() ? std::max(1u, std::thread::hardware_concurrency())
                                  : unsigned(parse_count("--threads", o.threads, 256));
  const Shard shard = parse_shard("--shard", o.shard);
  cfg.shard_index = shard.index;
  cfg.shard_count = shard.count;
  cfg.max_failures = unsigned(parse_count("--max-failures", o.max_failures, kMaxSavedFailures, true));
  if (!o.gate.empty()) {
    cfg.gate = o.gate == "all" ? cfg.kernels : parse_kernels("--gate", o.gate);
    for (const KernelInfo* g : cfg.gate)
      if (std::find(cfg.kernels.begin(), cfg.kernels.end(), g) == cfg.kernels.end())
        throw InputError("--gate", "", "kernel '" + std::string(g->name) + "' is not in --kernels");
  }
  cfg.gate_premise = parse_gate_premise("--premise", o.premise);
  cfg.gate_double_hits = o.gate_double_hits;
  if (cfg.gate_double_hits && cfg.gate.empty())
    throw InputError("--gate-double-hits", "", "needs --gate (the kernels it applies to)");
  if (resume) {
    const unsigned threads = cfg.threads;
    cfg = resume->cfg;
    cfg.threads = threads;
  }
  const std::filesystem::path out = resume ? check_out_folder("--resume", o.resume) : check_out_folder("--out", o.out);

  {
    auto chunks = std::make_shared<std::atomic<std::uint64_t>>(0);
    cfg.progress = [chunks, line = terminal_progress("campaign")](std::uint64_t done, std::uint64_t total) {
      maybe_self_interrupt(chunks->fetch_add(1) + 1);
      line(done, total);
    };
  }
  // Old failure examples would mix with this run's (a resumed run keeps its own).
  if (!resume) std::filesystem::remove_all(out / "failures");
  const InterruptGuard interrupt;
  cfg.stop = interrupt.flag();
  std::exception_ptr kernel_error;  // a kernel that failed (a cmd:NAME peer): reported after the partial report
  const CampaignResult part = run_campaign(cfg, out, &kernel_error);
  const CampaignResult res = resume ? finish_resume(*resume, part, out) : part;
  // report.md, report.html and junit.xml come from the JSON report, as in `wtcheck report`.
  const nlohmann::json report = report_to_json(res);
  ReportInputs inputs;
  add_report_json(inputs, report, (out / "report.json").string());
  const auto files = render_report_files(inputs);
  write_file_atomic(out / "report.json", report.dump(2) + "\n");
  write_file_atomic(out / "report-full.md", report_markdown(res));
  write_report_files(out, files);
  // What a newcomer needs first: the per-kernel summary of report.md (or, with
  // --full-table, every kernel x generator row), then where everything else is.
  if (o.full_table) {
    std::cout << summary_table(res);
  } else {
    for (const auto& [name, text] : files)
      if (name == "report.md") std::cout << text;
  }
  std::cout << "\nfull table (kernel x generator): " << (out / "report-full.md").string() << "\n"
            << "charts and claims: " << (out / "report.html").string() << "\n";
  if (!res.failures.empty())
    std::cout << fmt::format("saved failing cases: {} ({} files; replay one with `wtcheck replay FILE`)\n",
                             (out / "failures").string(), res.failures.size());
  std::cout << "report: " << (out / "report.json").string() << "\n";
  if (kernel_error) {
    try {
      std::rethrow_exception(kernel_error);
    } catch (const InputError& e) {
      std::cerr << "wtcheck: " << e.what() << "\n"
                << (res.progress.partial()
                        ? fmt::format("wtcheck: stopped after {} of {} chunks; the report in {} holds what was judged "
                                      "before (marked partial)\n",
                                      res.progress.end, res.progress.total, out.string())
                        : fmt::format("wtcheck: every case was judged (the report in {} is whole); the kernel failed "
                                      "while its first failure was being shrunk\n",
                                      out.string()));
      return 2;
    }
  }
  if (res.progress.partial()) {
    std::cerr << fmt::format("wtcheck: interrupted after {} of {} chunks; the report is marked partial. Continue with: "
                             "wtcheck campaign --resume {}\n",
                             res.progress.end, res.progress.total, out.string());
    return 128 + (interrupt.signal() ? interrupt.signal() : SIGINT);
  }
  if (!res.gate_passed()) {
    std::cerr << "wtcheck: gate failed: false negatives or cracks"
              << (res.gate_premise == GatePremise::paper ? " inside the paper's premise" : "")
              << (res.gate_double_hits ? ", or single-hit violations," : "") << " in "
              << fmt::format("{}", fmt::join(res.gate_failed, ", ")) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_campaign_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<CampaignOptions>();
  auto* c = app.add_subcommand("campaign", "run kernels on generated cases against the exact oracle");
  c->add_option("--kernels", opts->kernels, "comma-separated kernel names, or all")->capture_default_str();
  c->add_option("--generators", opts->generators, "comma-separated generator names, or all")
      ->capture_default_str();
  c->add_option("--cases", opts->cases, "cases per generator")->capture_default_str();
  c->add_option("--seed", opts->seed, "campaign seed")->capture_default_str();
  c->add_option("--threads", opts->threads, "worker threads (default: all cores)");
  c->add_option("--out", opts->out, "output folder")->capture_default_str();
  c->add_flag("--full-table", opts->full_table, "print every kernel x generator row instead of the per-kernel summary");
  c->add_option("--shard", opts->shard, "run the I-th of N disjoint slices of the case indices (I/N, from 0); merge with `wtcheck merge`")
      ->capture_default_str();
  c->add_option("--resume", opts->resume,
                "continue the interrupted campaign in DIR (its settings come from DIR/report.json)");
  c->add_option("--gate", opts->gate,
                "kernels (or all) that must have zero false negatives and cracks; exit 1 otherwise");
  c->add_option("--premise", opts->premise,
                "which failures the gate counts: all, or paper (only pairs whose float computation neither "
                "underflows nor overflows, the paper's premise)")
      ->capture_default_str();
  c->add_flag("--gate-double-hits", opts->gate_double_hits,
              "the gated kernels also fail on single-hit violations (a ray exactly through an inner edge or vertex "
              "not reported exactly once)");
  c->add_option("--max-failures", opts->max_failures, "saved failure cases per kernel and verdict")
      ->capture_default_str();
  for (const char* name : {"--kernels", "--generators", "--cases", "--seed", "--gate", "--premise", "--gate-double-hits",
                           "--shard", "--max-failures", "--out"})
    opts->recorded.push_back(c->get_option(name));
  c->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace wtcheck::cli
