// `wtcheck verify [--cases N] [--seed S] [--out DIR]`: the paper's claims, one by one,
// in a ledger (claims.json, claims.md; docs/claims.md).
#include <filesystem>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "campaign/campaign.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "reports/claims_report.h"
#include "verify/exhaustive.h"
#include "verify/filter_claims.h"
#include "verify/gappa_runner.h"
#include "verify/ledger_notes.h"
#include "verify/pair_claims.h"
#include "verify/rounding_claims.h"
#include "verify/scene_claims.h"
#include "verify/hit_point_claims.h"
#include "verify/single_hit_claims.h"
#include "verify/user_kernel_claims.h"

namespace wtcheck::cli {
namespace {

struct VerifyOptions {
  std::string cases = "5000", seed = "1", out = "wtcheck-verify-out", threads, rays = "20000", leak_rays = "1000000",
              exhaustive = "reduced";
};

int run(const VerifyOptions& o) {
  const std::uint64_t cases = parse_count("--cases", o.cases, 100'000'000);
  const std::uint64_t seed = parse_count("--seed", o.seed, UINT64_MAX, true);
  const std::uint64_t rays = parse_count("--rays", o.rays, 100'000'000);
  const std::uint64_t leak_rays = parse_count("--leak-rays", o.leak_rays, 10'000'000'000ull);
  if (o.exhaustive != "reduced" && o.exhaustive != "full")
    throw InputError("--exhaustive", "", "expected reduced or full, got '" + o.exhaustive + "'");
  const unsigned threads = o.threads.empty() ? std::max(1u, std::thread::hardware_concurrency())
                                             : unsigned(parse_count("--threads", o.threads, 256));
  // Everything is computed into a staging folder and moved into place at the end, so an
  // interrupted run leaves no half-written ledger.
  const std::filesystem::path out = check_replaced_folder("--out", o.out, "claims.json");
  const std::filesystem::path stage = out.string() + ".partial";
  std::filesystem::remove_all(stage);
  std::filesystem::create_directories(stage);

  Ledger ledger;
  ledger.cases = cases;
  ledger.seed = seed;
  ledger.build = this_build();
  std::cerr << "verify: pair claims on every generator...\n";
  PairClaimsConfig pc;
  pc.cases = cases;
  pc.seed = seed;
  pc.threads = threads;
  pc.out = stage;
  pc.progress = terminal_progress("verify: pair claims");
  for (Claim& c : check_pair_claims(pc)) ledger.claims.push_back(std::move(c));
  for (const KernelInfo* k : default_kernels()) {
    if (k->source.empty()) continue;
    std::cerr << "verify: " << k->name << " on every generator...\n";
    ledger.claims.push_back(check_user_kernel(*k, cases, seed, threads, stage));
  }
  std::cerr << "verify: rounding workaround, every float...\n";
  ledger.claims.push_back(check_rounding_claim(threads));
  std::cerr << "verify: scenes and traversals...\n";
  SceneClaimsConfig sc;
  sc.rays = rays;
  sc.leak_rays = leak_rays;
  sc.seed = seed;
  sc.threads = threads;
  sc.out = stage;
  for (Claim& c : check_scene_claims(sc)) ledger.claims.push_back(std::move(c));

  // Claims 1-3 and watertightness by bounded exhaustive search at reduced precision.
  std::cerr << "verify: bounded exhaustive search at 6, 8 and 11 bits...\n";
  ExhaustiveOptions eo;
  eo.grid = o.exhaustive == "full" ? ExhaustiveGrid::full : ExhaustiveGrid::reduced;
  eo.threads = threads;
  const ExhaustiveResult ex = run_exhaustive(eo);
  write_file_atomic(stage / "exhaustive.txt", format_exhaustive_report(ex));
  ledger.claims.push_back(exhaustive_claim(ex, o.exhaustive));
  std::cerr << "verify: exactly one hit (watertight_single), campaign and exhaustive search...\n";
  ledger.claims.push_back(check_single_hit_claim(ex, o.exhaustive, cases, seed, threads, stage));
  std::cerr << "verify: hit-point error bounds, exact hit points...\n";
  for (Claim& c : check_hit_point_claims(cases, rays, seed, threads, stage)) ledger.claims.push_back(std::move(c));
  ledger.claims.push_back(interval_claim());
  ledger.claims.push_back(check_sign_filter_claim(cases, seed));

  // Gappa: a claim is proved only when its script is proved and no counterexample stands.
  std::cerr << "verify: Gappa proofs...\n";
  const GappaAttachment gappa = attach_gappa_runs(ledger.claims, run_gappa_scripts(stage));
  for (const std::string& script : gappa.unmapped) std::cerr << "verify: Gappa script " << script << " is not mapped to a claim\n";
  ledger.disagreements = paper_disagreements(ledger.claims, gappa.error_term_short);
  const nlohmann::json ledger_json = ledger_to_json(ledger);
  write_file_atomic(stage / "claims.json", ledger_json.dump(2) + "\n");
  const std::string md = ledger_markdown(ledger);
  write_file_atomic(stage / "claims.md", md);
  std::filesystem::remove_all(out);
  std::filesystem::rename(stage, out);
  // The summary table, then the verdict.
  std::cout << md.substr(0, md.find("\n## "));
  const std::vector<std::string> broken = broken_guarantees(ledger);
  std::cout << fmt::format("\nledger: {}\n", (out / "claims.md").string());
  if (!broken.empty()) {
    std::cerr << fmt::format("wtcheck: refuted in the form the watertight kernel's guarantee needs: {}\n",
                             fmt::join(broken, ", "));
    return 1;
  }
  return 0;
}

}  // namespace

void add_verify_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<VerifyOptions>();
  auto* v = app.add_subcommand("verify", "check the paper's claims one by one and write a claims ledger");
  v->add_option("--cases", opts->cases, "cases per generator for the pair claims")->capture_default_str();
  v->add_option("--seed", opts->seed, "seed")->capture_default_str();
  v->add_option("--rays", opts->rays, "rays per scene and ray kind for the traversal claim")->capture_default_str();
  v->add_option("--leak-rays", opts->leak_rays, "rays per sphere for the Table 2 claim")->capture_default_str();
  v->add_option("--threads", opts->threads, "worker threads (default: all cores)");
  v->add_option("--exhaustive", opts->exhaustive, "grid of the low-precision search: reduced or full")->capture_default_str();
  v->add_option("--out", opts->out, "output folder")->capture_default_str();
  v->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace wtcheck::cli
