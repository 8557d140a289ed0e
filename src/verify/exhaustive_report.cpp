// The plain-text report of the bounded exhaustive search (verify/exhaustive.h).
#include <sstream>

#include "verify/exhaustive.h"

namespace wtcheck {

std::string format_exhaustive_report(const ExhaustiveResult& res) {
  std::ostringstream os;
  os << "exhaustive verification, variant " << to_string(res.variant) << ", " << res.threads << " thread(s), "
     << res.wall_seconds << " s wall\n"
     << res.grid_description;
  for (const PrecisionResult& r : res.precisions) {
    os << "\nP = " << r.precision << " bits, fallback " << r.fallback_precision << " bits: "
       << (r.ok() ? "OK" : "FAILED") << " (" << r.thread_seconds << " s in threads)\n";
    os << "  patches " << r.configurations << " (" << r.shared_edge_configurations << " shared-edge pairs, "
       << r.fan_configurations << " fans), rays " << r.rays << ", triangle tests " << r.triangle_tests
       << ", fallbacks " << r.fallbacks << ", skipped (not exact in P bits) " << r.unrepresentable_skipped << "\n";
    os << "  rays with an exact transform: " << r.exact_transform_rays << "\n";
    os << "  transformed geometry: rays expected to hit " << r.expected_hits << ", cracks " << r.cracks
       << ", hits outside every transformed triangle " << r.false_hits_transformed << "\n";
    os << "  geometric rule (exact line vs original patch): misses with exact transform (cracks) "
       << r.geometric_misses_exact_transform << ", with rounded transform " << r.geometric_misses_rounded_transform
       << " (of which interior / shared edge / centre " << r.geometric_inner_misses_rounded_transform << ")\n";
    for (int l = 0; l < kPatchLocations - 1; ++l) {
      const LocationCounts& c = r.location[l];
      os << "    " << to_string(PatchLocation(l)) << ": rays " << c.rays << " (exact transform "
         << c.exact_transform_rays << "), misses exact " << c.misses_exact_transform << ", misses rounded "
         << c.misses_rounded_transform << "\n";
    }
    os << "  claim 1 (sign conservative): checked " << r.claim1_checked << ", violations " << r.claim1_violations
       << "\n";
    os << "  claim 2 (anti-commutative): checked " << r.claim2_checked << ", violations " << r.claim2_violations
       << ", both zero " << r.claim2_both_zero << ", final signs not opposite " << r.claim2_final_sign_violations
       << "\n";
    os << "  claim 3 (fallback exact): checked " << r.claim3_checked << ", violations " << r.claim3_violations
       << "\n";
    os << "  single hit (shared edge or centre reported exactly once" << (r.single_hit_claimed ? "" : ", not claimed")
       << "): checked " << r.single_hit_checked << ", violations with an exact transform " << r.single_hit_violations
       << ", differences with a rounded transform " << r.single_hit_differences_rounded_transform << "\n";
    os << "  arithmetic: subtractions of the 2D stage redone " << r.subtractions_checked
       << ", rounded differently from IEEE by Boost (boostorg/multiprecision#251) " << r.subtractions_misrounded
       << " (shear " << r.misrounded_in_shear << ", edge functions " << r.misrounded_in_edges << ", fallback "
       << r.misrounded_in_fallback << ")\n";
    os << "  self-checks: kernel hit vs its edge values mismatches " << r.decision_mismatches << ", 2D/3D classification mismatches "
       << r.classification_mismatches << ", GMP re-judged " << r.crosscheck_rays << " with mismatches "
       << r.crosscheck_mismatches << "\n";
    const std::pair<const char*, const Counterexample*> cxs[] = {
        {"first crack", &r.first_crack},
        {"first hit outside", &r.first_false_hit},
        {"first geometric miss, exact transform", &r.first_geometric_miss_exact},
        {"first geometric miss, rounded transform", &r.first_geometric_miss_rounded},
        {"first geometric miss at a shared edge, the centre or an interior, rounded transform",
         &r.first_geometric_inner_miss_rounded},
        {"first claim 1 violation", &r.first_claim1},
        {"first claim 2 violation", &r.first_claim2},
        {"first claim 3 violation", &r.first_claim3},
        {"first decision mismatch", &r.first_decision_mismatch},
        {"first classification mismatch", &r.first_classification_mismatch},
        {"first GMP mismatch", &r.first_crosscheck_mismatch},
        {"first single-hit violation", &r.first_single_hit_violation},
    };
    for (const auto& [name, cx] : cxs)
      if (cx->found) os << "  " << name << " (case " << cx->example.index << "): " << cx->detail;
  }
  return os.str();
}

}  // namespace wtcheck
