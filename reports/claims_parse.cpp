#include "reports/claims_parse.h"

#include <algorithm>

#include "io/input_error.h"
#include "reports/build_json.h"
#include "reports/json_fields.h"

namespace wtcheck {
namespace {

using nlohmann::json;

// A status among `allowed`, named in the message when it is not.
ClaimStatus status_of(const JsonFields& r, const json& obj, const std::string& w,
                      std::initializer_list<ClaimStatus> allowed) {
  const std::string text = r.text(obj, "status", w);
  const std::optional<ClaimStatus> s = claim_status_from(text);
  if (!s || std::find(allowed.begin(), allowed.end(), *s) == allowed.end()) {
    std::string names;
    for (ClaimStatus a : allowed) names += (names.empty() ? "" : ", ") + std::string(to_string(a));
    throw InputError(r.file(), JsonFields::path(w, "status"), "expected one of " + names + ", got " + quote_input(text));
  }
  return *s;
}

// A case file's name, or null where there is none.
std::string optional_text(const JsonFields& r, const json& obj, const char* key, const std::string& w) {
  return r.field(obj, key, w).is_null() ? std::string() : r.text(obj, key, w);
}

}  // namespace

Ledger ledger_from_json(const json& j, const std::string& file) {
  const JsonFields r(file);
  r.expect_format(j, kClaimsFormat);
  Ledger l;
  l.seed = r.count(j, "seed", "", UINT64_MAX);
  l.cases = r.count(j, "cases_per_generator", "");
  l.build = build_from_json(r, j);
  const json& claims = r.array(j, "claims", "");
  for (std::size_t i = 0; i < claims.size(); ++i) {
    const std::string w = "claims[" + std::to_string(i) + "]";
    const json& x = claims[i];
    Claim c;
    c.id = r.text(x, "id", w);
    c.section = r.text(x, "section", w);
    c.claim = r.text(x, "claim", w);
    c.method = r.text(x, "method", w);
    c.status = status_of(r, x, w, {ClaimStatus::proved, ClaimStatus::holds, ClaimStatus::refuted, ClaimStatus::measured});
    c.result = r.text(x, "result", w);
    // One evidence file is written as a string, several as an array.
    const json& ev = r.field(x, "evidence", w);
    if (ev.is_string()) c.evidence = {ev.get<std::string>()};
    else c.evidence = r.names(x, "evidence", w);
    c.counterexample = optional_text(r, x, "counterexample", w);
    // Ledgers written before the guarantee form existed have no "guarantee" key.
    if (const auto g = x.find("guarantee"); g != x.end() && !g->is_null()) {
      const std::string wg = w + ".guarantee";
      if (!g->is_object()) throw InputError(file, wg, "expected an object or null");
      c.guarantee = Claim::Guarantee{r.text(*g, "claim", wg),
                                     status_of(r, *g, wg, {ClaimStatus::proved, ClaimStatus::holds, ClaimStatus::refuted}),
                                     r.text(*g, "result", wg), optional_text(r, *g, "counterexample", wg)};
    }
    c.kernel_depends = r.flag(x, "kernel_depends", w);
    c.data = r.field(x, "data", w);
    if (!c.data.is_object()) throw InputError(file, w + ".data", "expected an object");
    l.claims.push_back(std::move(c));
  }
  l.disagreements = r.names(j, "disagreements", "");
  return l;
}

}  // namespace wtcheck
