#include "verify/filter_claims.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "generators/generator.h"
#include "oracle/exact_det.h"
#include "verify/rational_det.h"

namespace wtcheck {
namespace {

struct Tally {
  std::uint64_t determinants = 0, out_of_range = 0, answered = 0, wrong = 0, exact_zero = 0;
  // The negative control: the sign of the double value alone, with no bound.
  std::uint64_t control_wrong = 0;
  // The largest |value - det| over 2^-48 magnitude (1 would reach the threshold).
  double max_ratio = 0.0;
  std::string first_wrong;
  Tally& operator+=(const Tally& o) {
    determinants += o.determinants;
    out_of_range += o.out_of_range;
    answered += o.answered;
    wrong += o.wrong;
    exact_zero += o.exact_zero;
    control_wrong += o.control_wrong;
    max_ratio = std::max(max_ratio, o.max_ratio);
    if (first_wrong.empty()) first_wrong = o.first_wrong;
    return *this;
  }
};

void check_one(const double a[3], const double b[3], const double c[3], Tally& t) {
  ++t.determinants;
  if (!oracle::exact_det::det3_in_range(a, b, c)) {
    ++t.out_of_range;
    return;
  }
  const oracle::exact_det::FilterTerms f = oracle::exact_det::det3_filter_terms(a, b, c);
  const std::optional<int> answer = oracle::exact_det::det3_filtered(a, b, c);
  const Rational det = rational_det3(a, b, c);
  const int exact = rational_sign(det);
  t.exact_zero += exact == 0;
  const int value_sign = f.value > 0 ? 1 : f.value < 0 ? -1 : 0;
  t.control_wrong += value_sign != exact;
  if (f.magnitude > 0) {
    const Rational err = abs(Rational(f.value) - det) / (Rational(f.magnitude) * Rational(oracle::exact_det::kFilter));
    t.max_ratio = std::max(t.max_ratio, err.convert_to<double>());
  }
  if (!answer) return;
  ++t.answered;
  if (*answer != exact) {
    if (t.wrong == 0)
      t.first_wrong = fmt::format("a = ({:a}, {:a}, {:a}), b = ({:a}, {:a}, {:a}), c = ({:a}, {:a}, {:a})", a[0], a[1],
                                  a[2], b[0], b[1], b[2], c[0], c[1], c[2]);
    ++t.wrong;
  }
}

// The five determinants the oracle takes of a pair, with o the origin and d the direction:
// the three edge functions det[d, v_(k+2) - o, v_(k+1) - o], d . n = det[d, B - A, C - A]
// and a . n = det[A - o, B - A, C - A].
void check_pair(const Ray& ray, const Triangle& tri, Tally& t) {
  double d[3], v[3][3], e1[3], e2[3];
  for (int k = 0; k < 3; ++k) {
    d[k] = ray.dir[k];
    for (int i = 0; i < 3; ++i) v[i][k] = double(tri[i][k]) - double(ray.org[k]);
    e1[k] = double(tri[1][k]) - double(tri[0][k]);
    e2[k] = double(tri[2][k]) - double(tri[0][k]);
  }
  for (int i = 0; i < 3; ++i) check_one(d, v[(i + 2) % 3], v[(i + 1) % 3], t);
  check_one(d, e1, e2, t);
  check_one(v[0], e1, e2, t);
}

}  // namespace

Claim check_sign_filter_claim(std::uint64_t cases, std::uint64_t seed) {
  Tally t;
  nlohmann::json per_generator = nlohmann::json::object();
  Case c;
  for (const GeneratorInfo& g : all_generators()) {
    Tally mine;
    std::uint64_t pairs = 0;
    for (std::uint64_t i = 0; i < cases && pairs < kFilterPairsPerGenerator; ++i) {
      g.fill(seed, i, c);
      for (const Triangle& tri : c.triangles) {
        if (pairs == kFilterPairsPerGenerator) break;
        check_pair(c.ray, tri, mine);
        ++pairs;
      }
    }
    per_generator[std::string(g.name)] = {{"determinants", mine.determinants}, {"answered", mine.answered},
                                          {"wrong", mine.wrong}, {"control_wrong", mine.control_wrong},
                                          {"max_ratio", mine.max_ratio}};
    t += mine;
  }
  Claim cl;
  cl.id = "exact_sign_filter";
  cl.section = "(oracle)";
  cl.claim = "The oracle's double filter for the sign of a 3x3 determinant answers only with the exact sign: its double "
             "value differs from the exact determinant by at most 2^-48 times its computed magnitude, for inputs that "
             "are 0 or in [2^-200, 2^200] in magnitude.";
  cl.method = fmt::format(
      "the five determinants the oracle takes of each pair (three edge functions, d . n, a . n) on up to {} pairs of "
      "every generator: the filter's answer against the exact sign in GMP rationals; negative control: the sign of "
      "the double value alone",
      kFilterPairsPerGenerator);
  cl.result = fmt::format(
      "{} determinants ({} out of range, {} exactly 0): the filter answered {}, {} wrong; the largest error is {:.3g} "
      "of the threshold; the control's sign was wrong {} times",
      t.determinants, t.out_of_range, t.exact_zero, t.answered, t.wrong, t.max_ratio, t.control_wrong);
  // Holds only where the control shows the comparison can fail.
  cl.status = t.wrong > 0 ? ClaimStatus::refuted : t.control_wrong > 0 ? ClaimStatus::holds : ClaimStatus::measured;
  cl.data = {{"determinants", t.determinants}, {"out_of_range", t.out_of_range}, {"exact_zero", t.exact_zero},
             {"answered", t.answered}, {"wrong", t.wrong}, {"control_wrong", t.control_wrong},
             {"max_ratio", t.max_ratio}, {"per_generator", per_generator}};
  if (t.wrong > 0) cl.data["first_wrong"] = t.first_wrong;
  cl.kernel_depends = false;
  return cl;
}

}  // namespace wtcheck
