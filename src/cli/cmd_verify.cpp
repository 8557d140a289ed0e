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
#include "oracle/oracle.h"
#include "reports/claims_report.h"
#include "verify/exhaustive.h"
#include "verify/gappa_runner.h"
#include "verify/pair_claims.h"
#include "verify/rounding_claims.h"
#include "verify/scene_claims.h"
#include "verify/user_kernel_claims.h"

namespace wtcheck::cli {
namespace {

struct VerifyOptions {
  std::string cases = "5000", seed = "1", out = "wtcheck-verify-out", threads, rays = "20000", leak_rays = "1000000",
              exhaustive = "reduced";
};

Claim* find(std::vector<Claim>& claims, const std::string& id) {
  for (Claim& c : claims)
    if (c.id == id) return &c;
  return nullptr;
}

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
  {
    Claim c;
    c.id = "exhaustive_low_precision";
    c.section = "3.1-3.2";
    c.claim = "The watertight test's structural argument holds at any precision: with P-bit floats and a fallback of "
              "2P + 1 bits, shared edges and closed fans have no crack, and claims 1-3 hold.";
    std::uint64_t configs = 0, rays = 0, cracks = 0, violations = 0;
    std::string per;
    for (const PrecisionResult& p : ex.precisions) {
      configs += p.configurations;
      rays += p.rays;
      cracks += p.cracks;
      violations += p.claim1_violations + p.claim2_violations + p.claim2_final_sign_violations + p.claim3_violations;
      per += fmt::format("{}P = {}: {} patches, {} rays, {} cracks, claim 1/2/3 violations {}/{}/{}", per.empty() ? "" : "; ",
                         p.precision, p.configurations, p.rays, p.cracks, p.claim1_violations,
                         p.claim2_violations + p.claim2_final_sign_violations, p.claim3_violations);
      c.data[fmt::format("P{}", p.precision)] = {{"configurations", p.configurations}, {"rays", p.rays},
                                                   {"cracks", p.cracks}, {"claim1_violations", p.claim1_violations},
                                                   {"claim2_violations", p.claim2_violations},
                                                   {"claim3_violations", p.claim3_violations}};
    }
    c.method = "bounded exhaustive search (" + std::string(o.exhaustive) + " grid): " + ex.grid_description +
               "; exact judgement in integer arithmetic, cross-checked with GMP rationals";
    c.status = ex.ok() ? ClaimStatus::holds : ClaimStatus::refuted;
    c.result = per;
    c.evidence = {"exhaustive.txt"};
    c.kernel_depends = true;
    ledger.claims.push_back(c);
  }

  // Interval arithmetic the oracle rests on.
  const oracle::IntervalSelfCheck iv = oracle::interval_self_check();
  Claim ic;
  ic.id = "interval_enclosure";
  ic.section = "(oracle)";
  ic.claim = "The oracle's interval arithmetic (CGAL Interval_nt under upward rounding) encloses the true value "
             "under this build's flags.";
  ic.method = fmt::format("exact check of {} known values against rationals", iv.checked);
  ic.status = iv.contained == iv.checked ? ClaimStatus::holds : ClaimStatus::refuted;
  ic.result = fmt::format("{} of {} enclosures contain the true value{}", iv.contained, iv.checked,
                          iv.detail.empty() ? "" : ": " + iv.detail);
  ic.kernel_depends = false;
  ledger.claims.push_back(ic);

  // Gappa: a claim is proved only when its script is proved and no counterexample stands.
  std::cerr << "verify: Gappa proofs...\n";
  const auto runs = run_gappa_scripts(stage);
  // Which claim each script speaks to, and what its proof adds.
  struct Role {
    const char* script;
    const char* claim;
    const char* adds;  // appended to the claim's result when proved
    bool proves_claim;
  };
  const Role roles[] = {
      {"shear_bound.g", "shear_bound", "Gappa proves the 5 eps bound without underflow", true},
      {"shear_bound_sharp.g", "shear_bound", "Gappa also proves the sharper 3.5625 eps", false},
      {"shear_bound_subnormal.g", "shear_bound_underflow",
       "Gappa proves the bound with an added absolute 2^-150, subnormals included", false},
      {"counterexamples.g", "shear_bound_underflow",
       "Gappa computes exact counterexamples to the bound without its 2^-150 term and to Appendix B's error term as "
       "written", false},
      {"appendix_b_rounding.g", "rounding_workaround",
       "Gappa proves Up/Dn (and up/dn) move every float a with 2^-127 < |a| <= 2^127 by a relative 2^-24 to 2^-22", false},
      {"appendix_b_round_to_nearest.g", "rounding_workaround",
       "Gappa proves Dn(round(y)) <= y <= Up(round(y)) for every real y in [2^-126, 2^127]", false},
      {"appendix_b_error_term.g", "conservative_traversal",
       "Gappa: Appendix B's per-ray error term as written (distances rounded down by Dn) can fall short of "
       "5 eps (|Kxmin - Px| + max |Kz - Pz|); it proves 5 eps (1 - 2^-21) (...), which still covers the sharp "
       "3.5625 eps shear error", false},
  };
  bool error_term_short = false;
  for (const GappaRun& g : runs) {
    const Role* role = nullptr;
    for (const Role& r : roles)
      if (g.script == r.script) role = &r;
    Claim* c = role ? find(ledger.claims, role->claim) : nullptr;
    if (!c) {
      std::cerr << "verify: Gappa script " << g.script << " is not mapped to a claim\n";
      continue;
    }
    c->evidence.push_back("gappa/" + g.script);
    c->evidence.push_back(g.log);
    c->method += fmt::format("; Gappa script {} ({})", g.script, !g.ran ? "gappa not run" : g.proved ? "proved" : "NOT proved");
    if (g.proved) {
      c->result += std::string("; ") + role->adds;
      if (role->proves_claim && c->status == ClaimStatus::holds) c->status = ClaimStatus::proved;
      if (g.script == "appendix_b_error_term.g") error_term_short = true;
    }
  }
  if (error_term_short)
    ledger.disagreements.push_back("Appendix B computes the per-ray error term from distances rounded down "
                                   "(Dn(|org - box.lower|)), so it can fall short of Section 3.3's "
                                   "5 eps (|Kxmin - Px| + max |Kz - Pz|) (by 9 * 2^-47 in Gappa's counterexample); "
                                   "the true shear error is at most 3.5625 eps (...), which the computed term covers.");
  for (const Claim& c : ledger.claims) {
    if (c.id == "shear_range" && c.status == ClaimStatus::refuted)
      ledger.disagreements.push_back("Section 3.3 states |Sx|, |Sy| in [1/2, 1]; they lie in [0, 1] (" + c.result + ").");
    if (c.id == "shear_bound_underflow" && c.status == ClaimStatus::refuted)
      ledger.disagreements.push_back("Section 3.3's bound 5 eps (|x - Px| + |z - Pz|) uses a relative-error model that "
                                     "fails when an intermediate is subnormal (" + c.result + ").");
    if (c.id == "rounding_workaround" && c.status == ClaimStatus::refuted)
      ledger.disagreements.push_back("Appendix B's multiply-by-(1 +/- 2^-23) rounding does not move subnormal numbers or "
                                     "zero (" + c.result + ").");
    if (c.id == "det_zero_parallel" && c.status == ClaimStatus::refuted)
      ledger.disagreements.push_back("Section 3.1: det = U + V + W can be 0 in float for a ray that is not parallel (" +
                                     c.result + ").");
    if (c.id == "fallback_cast" && c.status == ClaimStatus::refuted)
      ledger.disagreements.push_back("Appendix A casts the fallback's exact double back to float: a nonzero value below "
                                     "2^-150 becomes 0 and counts as inside, so the fallback is exact in double but not "
                                     "as used (" + c.result + ").");
    if (c.id == "anticommutativity")
      ledger.disagreements.push_back("Section 3.1's anti-commutativity holds as numbers, not bit for bit: an exactly "
                                     "zero edge is +0 from both triangles.");
  }
  const nlohmann::json ledger_json = ledger_to_json(ledger);
  write_file_atomic(stage / "claims.json", ledger_json.dump(2) + "\n");
  const std::string md = ledger_markdown(ledger);
  write_file_atomic(stage / "claims.md", md);
  std::filesystem::remove_all(out);
  std::filesystem::rename(stage, out);
  // The summary table, then the verdict.
  std::cout << md.substr(0, md.find("\n## "));
  const std::vector<std::string> broken = broken_guarantees(ledger_json);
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
