// Tests of the case generators: every registered family is deterministic, makes
// valid finite cases, builds the patch topology it declares (shared edges, fans
// around one hub, closed and consistently oriented meshes), and the exact oracle
// confirms what each family's header claims about its rays.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "judge/patch_topology.h"
#include "generators/generator.h"
#include "generators/patch_builder.h"
#include "io/case_io.h"
#include "oracle/oracle.h"

namespace {

using namespace wtcheck;
using oracle::Category;

constexpr std::uint64_t kSeed = 0x5eed'2013'0001ull;
constexpr std::uint64_t kOtherSeed = 0x5eed'2013'0002ull;

const std::vector<std::string> kGeneratorNames = {
    "random",       "edge_aimed",  "needles",   "tiny_far",     "fans",         "shared_edges", "grazing",
    "huge_near",    "large_offset", "subnormal", "vertex_exact", "axis_ties",    "closed_small"};

const GeneratorInfo& gen_named(const std::string& name) {
  const GeneratorInfo* g = find_generator(name);
  if (!g) throw std::runtime_error("no generator " + name);
  return *g;
}

// ---- bitwise helpers ------------------------------------------------------------

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }
bool same_bits(const Vec3f& a, const Vec3f& b) {
  return same_bits(a[0], b[0]) && same_bits(a[1], b[1]) && same_bits(a[2], b[2]);
}
bool same_bits(const Triangle& a, const Triangle& b) {
  return same_bits(a[0], b[0]) && same_bits(a[1], b[1]) && same_bits(a[2], b[2]);
}

// Everything a case holds, compared bit for bit.
bool identical(const Case& a, const Case& b) {
  if (!same_bits(a.ray.org, b.ray.org) || !same_bits(a.ray.dir, b.ray.dir) || !same_bits(a.ray.tnear, b.ray.tnear) ||
      !same_bits(a.ray.tfar, b.ray.tfar))
    return false;
  if (a.topology != b.topology || a.generator != b.generator || a.seed != b.seed || a.index != b.index) return false;
  if (a.triangles.size() != b.triangles.size()) return false;
  for (std::size_t i = 0; i < a.triangles.size(); ++i)
    if (!same_bits(a.triangles[i], b.triangles[i])) return false;
  return true;
}

std::string describe(const Case& c) {
  std::ostringstream s;
  s << c.generator << " seed " << c.seed << " index " << c.index << ": " << case_to_json(c).dump();
  return s.str();
}

bool has_corner(const Triangle& t, const Vec3f& p) {
  return same_bits(t[0], p) || same_bits(t[1], p) || same_bits(t[2], p);
}
bool corners_distinct(const Triangle& t) {
  return !same_bits(t[0], t[1]) && !same_bits(t[1], t[2]) && !same_bits(t[0], t[2]);
}
// Distinct (bitwise) corner values of `a` that are also corners of `b`.
int shared_vertices(const Triangle& a, const Triangle& b) {
  int n = 0;
  for (int v = 0; v < 3; ++v) {
    bool repeated = false;
    for (int w = 0; w < v; ++w) repeated |= same_bits(a[v], a[w]);
    if (!repeated && has_corner(b, a[v])) ++n;
  }
  return n;
}
// Whether the edge shared by a and b (two common corners) runs in opposite
// directions in the two windings. Requires shared_vertices(a, b) == 2.
bool shared_edge_opposite(const Triangle& a, const Triangle& b) {
  for (int i = 0; i < 3; ++i) {
    const Vec3f& p = a[i];
    const Vec3f& q = a[(i + 1) % 3];
    if (!has_corner(b, p) || !has_corner(b, q)) continue;
    // a traverses p -> q; b must traverse q -> p.
    for (int j = 0; j < 3; ++j)
      if (same_bits(b[j], q) && same_bits(b[(j + 1) % 3], p)) return true;
    return false;
  }
  return false;
}

// ---- topology checks: "" when the case is what its topology says -------------------

std::string check_shared_edge(const Case& c) {
  if (c.triangles.size() != 2) return "shared_edge: " + std::to_string(c.triangles.size()) + " triangles, want 2";
  for (int i = 0; i < 2; ++i)
    if (!corners_distinct(c.triangles[i])) return "shared_edge: triangle " + std::to_string(i) + " has equal corners";
  const int s = shared_vertices(c.triangles[0], c.triangles[1]);
  if (s != 2) return "shared_edge: " + std::to_string(s) + " shared vertices, want 2";
  return "";
}

std::string check_fan(const Case& c) {
  const auto& t = c.triangles;
  const std::size_t n = t.size();
  if (n < 3 || n > 64) return "fan: " + std::to_string(n) + " triangles, want 3..64";
  for (std::size_t i = 0; i < n; ++i)
    if (!corners_distinct(t[i])) return "fan: triangle " + std::to_string(i) + " has equal corners";
  bool hub = false;
  for (int v = 0; v < 3 && !hub; ++v) {
    bool everywhere = true;
    for (const Triangle& x : t) everywhere &= has_corner(x, t[0][v]);
    hub = everywhere;
  }
  if (!hub) return "fan: no vertex common to all triangles";
  // Closed around the hub: i and i + 1 (cyclically) share the hub and a spoke.
  for (std::size_t i = 0; i < n; ++i) {
    const int s = shared_vertices(t[i], t[(i + 1) % n]);
    if (s != 2)
      return "fan: triangles " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " share " +
             std::to_string(s) + " vertices, want 2";
  }
  return "";
}

// Closed: every edge used by exactly two triangles, traversed in opposite directions.
std::string check_closed(const Case& c) {
  PatchTopology p;
  analyze_patch(c.triangles, {}, p);
  if (p.edge_use.empty()) return "closed: no edges";
  for (std::size_t e = 0; e < p.edge_use.size(); ++e)
    if (p.edge_use[e] != 2) return "closed: edge " + std::to_string(e) + " used " + std::to_string(p.edge_use[e]) + " times";
  for (std::size_t e = 0; e < p.edge_slots.size(); ++e) {
    int from[2], to[2];
    for (int s = 0; s < 2; ++s) {
      const int slot = p.edge_slots[e][s];
      if (slot < 0) return "closed: edge without two slots";
      const int t = slot / 3, k = slot % 3;
      // Edge k is opposite corner k: it runs from corner k+1 to corner k+2.
      from[s] = p.vertex_id[t][(k + 1) % 3];
      to[s] = p.vertex_id[t][(k + 2) % 3];
    }
    if (!(from[0] == to[1] && to[0] == from[1]))
      return "closed: edge " + std::to_string(e) + " traversed the same way by both triangles";
  }
  return "";
}

std::string check_declared_topology(const Case& c) {
  switch (c.topology) {
    case Topology::single: return c.triangles.size() == 1 ? "" : "single: more than one triangle";
    case Topology::shared_edge: return check_shared_edge(c);
    case Topology::fan: return check_fan(c);
    case Topology::closed: return check_closed(c);
    case Topology::mesh_patch: return "mesh_patch: generators do not emit cut-out mesh patches";
  }
  return "unknown topology";
}

// ---- oracle helpers ------------------------------------------------------------

struct CaseCategories {
  int count[oracle::kCategoryCount] = {};
  int pairs = 0;
  bool any(Category c) const { return count[int(c)] > 0; }
  int hits() const { return count[int(Category::interior)] + count[int(Category::edge)] + count[int(Category::vertex)]; }
};

CaseCategories classify_case(const Case& c) {
  CaseCategories out;
  oracle::Stats stats;
  for (const Triangle& t : c.triangles) {
    ++out.count[int(oracle::classify(c.ray, t, stats).category)];
    ++out.pairs;
  }
  return out;
}

std::string percent(int part, int whole) {
  std::ostringstream s;
  s << part << "/" << whole << " (" << (whole ? 100.0 * part / whole : 0.0) << "%)";
  return s.str();
}

// ---- the registry ------------------------------------------------------------------

TEST(GeneratorRegistry, HasExactlyTheThirteenFamiliesInOrder) {
  const auto gens = all_generators();
  ASSERT_EQ(gens.size(), kGeneratorNames.size());
  std::set<std::string> names;
  for (std::size_t i = 0; i < gens.size(); ++i) {
    EXPECT_EQ(std::string(gens[i].name), kGeneratorNames[i]);
    EXPECT_FALSE(gens[i].description.empty()) << gens[i].name;
    EXPECT_NE(gens[i].fill, nullptr) << gens[i].name;
    names.insert(std::string(gens[i].name));
  }
  EXPECT_EQ(names.size(), gens.size()) << "duplicate generator names";
}

TEST(GeneratorRegistry, FindGeneratorByName) {
  for (const std::string& n : kGeneratorNames) {
    const GeneratorInfo* g = find_generator(n);
    ASSERT_NE(g, nullptr) << n;
    EXPECT_EQ(std::string(g->name), n);
  }
  EXPECT_EQ(find_generator("no_such_generator"), nullptr);
  EXPECT_EQ(find_generator(""), nullptr);
  EXPECT_EQ(find_generator("Random"), nullptr);  // names are case-sensitive
  const std::string list = generator_names();
  for (const std::string& n : kGeneratorNames) EXPECT_NE(list.find(n), std::string::npos) << n;
}

// ---- properties every generator has -------------------------------------------------

class EveryGenerator : public ::testing::TestWithParam<std::string> {
 protected:
  const GeneratorInfo& gen() const { return gen_named(GetParam()); }
};

TEST_P(EveryGenerator, SameSeedAndIndexGiveBitIdenticalCases) {
  for (std::uint64_t i = 0; i < 100; ++i) {
    const Case a = gen().make(kSeed, i);
    const Case b = gen().make(kSeed, i);
    EXPECT_EQ(case_content_hash(a), case_content_hash(b)) << "index " << i;
    EXPECT_EQ(a.topology, b.topology) << "index " << i;
    EXPECT_TRUE(identical(a, b)) << describe(a) << "\nvs\n" << describe(b);
  }
}

TEST_P(EveryGenerator, RecordsItsProvenance) {
  for (std::uint64_t i : {0ull, 1ull, 17ull, 123456789ull}) {
    const Case c = gen().make(kSeed, i);
    EXPECT_EQ(c.generator, GetParam());
    EXPECT_EQ(c.seed, kSeed);
    EXPECT_EQ(c.index, i);
  }
}

// `fill` overwrites a used case (campaigns reuse one per thread): the result must not
// depend on what the case held before.
TEST_P(EveryGenerator, FillOverwritesAReusedCase) {
  Case reused = gen_named("closed_small").make(kSeed, 3);  // possibly many triangles
  reused.topology = Topology::closed;
  reused.ray.tnear = 5.0f;
  reused.ray.tfar = 6.0f;
  for (std::uint64_t i = 0; i < 50; ++i) {
    gen().fill(kSeed, i, reused);
    const Case fresh = gen().make(kSeed, i);
    ASSERT_TRUE(identical(reused, fresh)) << "index " << i << "\nreused: " << describe(reused) << "\nfresh: "
                                          << describe(fresh);
  }
}

TEST_P(EveryGenerator, DifferentSeedsGiveDifferentCases) {
  int same = 0;
  for (std::uint64_t i = 0; i < 100; ++i) {
    const Case a = gen().make(kSeed, i);
    const Case b = gen().make(kOtherSeed, i);
    if (case_content_hash(a) == case_content_hash(b)) ++same;
  }
  EXPECT_EQ(same, 0) << "cases equal under two seeds";
}

TEST_P(EveryGenerator, DifferentIndicesGiveDifferentCases) {
  std::set<std::string> hashes;
  for (std::uint64_t i = 0; i < 200; ++i) hashes.insert(case_content_hash(gen().make(kSeed, i)));
  EXPECT_GE(hashes.size(), 190u) << "only " << hashes.size() << " distinct cases in 200 indices";
}

TEST_P(EveryGenerator, CasesAreValidAndFinite) {
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const Case c = gen().make(kSeed, i);
    ASSERT_FALSE(c.triangles.empty()) << describe(c);
    EXPECT_TRUE(all_finite(c.ray.org)) << describe(c);
    EXPECT_TRUE(all_finite(c.ray.dir)) << describe(c);
    EXPECT_FALSE(c.ray.dir[0] == 0.0f && c.ray.dir[1] == 0.0f && c.ray.dir[2] == 0.0f) << describe(c);
    EXPECT_TRUE(std::isfinite(c.ray.tnear)) << describe(c);
    EXPECT_GE(c.ray.tnear, 0.0f) << describe(c);
    EXPECT_TRUE(c.ray.tnear < c.ray.tfar) << describe(c);  // false for NaN too
    EXPECT_FALSE(std::isnan(c.ray.tfar)) << describe(c);
    for (const Triangle& t : c.triangles)
      for (int v = 0; v < 3; ++v) ASSERT_TRUE(all_finite(t[v])) << describe(c);
  }
}

// A generated case survives the case file format bit for bit (subnormals and -0 included).
TEST_P(EveryGenerator, CasesRoundTripThroughJson) {
  for (std::uint64_t i = 0; i < 50; ++i) {
    const Case c = gen().make(kSeed, i);
    const Case back = case_from_json(nlohmann::json::parse(case_to_json(c).dump()), "test");
    EXPECT_EQ(case_content_hash(back), case_content_hash(c)) << describe(c);
    EXPECT_TRUE(identical(back, c)) << describe(c) << "\nvs\n" << describe(back);
  }
}

TEST_P(EveryGenerator, DeclaresTheTopologyOfItsFamily) {
  const std::string& n = GetParam();
  std::set<Topology> allowed;
  if (n == "random" || n == "grazing" || n == "huge_near") allowed = {Topology::single};
  else if (n == "fans") allowed = {Topology::fan};
  else if (n == "closed_small") allowed = {Topology::closed};
  else if (n == "large_offset" || n == "subnormal" || n == "vertex_exact") allowed = {Topology::fan, Topology::shared_edge};
  else allowed = {Topology::shared_edge};
  std::set<Topology> seen;
  for (std::uint64_t i = 0; i < 200; ++i) {
    const Case c = gen().make(kSeed, i);
    EXPECT_TRUE(allowed.count(c.topology)) << describe(c);
    seen.insert(c.topology);
  }
  EXPECT_EQ(seen, allowed) << "a declared topology never occurs in 200 cases";
}

INSTANTIATE_TEST_SUITE_P(All, EveryGenerator, ::testing::ValuesIn(kGeneratorNames),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ---- topology as documented -------------------------------------------------------

// Families whose every case must be exactly the patch its topology says. tiny_far is
// left out: see DISABLED_TinyFarTrianglesSurviveRoundingToFloat below. large_offset is
// checked separately (a few fans at 1e7 collapse).
class ExactTopology : public ::testing::TestWithParam<std::string> {};

TEST_P(ExactTopology, EveryCaseIsThePatchItsTopologySays) {
  const GeneratorInfo& g = gen_named(GetParam());
  int bad = 0;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const Case c = g.make(kSeed, i);
    const std::string err = check_declared_topology(c);
    if (!err.empty() && ++bad <= 3) ADD_FAILURE() << err << "\n" << describe(c);
  }
  EXPECT_EQ(bad, 0);
}

INSTANTIATE_TEST_SUITE_P(Families, ExactTopology,
                         ::testing::Values("edge_aimed", "needles", "shared_edges", "axis_ties", "fans",
                                           "closed_small", "subnormal", "vertex_exact", "random", "grazing",
                                           "huge_near"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(Topology, ClosedSmallCoversEveryMeshSize) {
  // Tetrahedron 4, octahedron 8, icospheres 80, 320, 1280.
  std::set<std::size_t> sizes;
  for (std::uint64_t i = 0; i < 200; ++i) sizes.insert(gen_named("closed_small").make(kSeed, i).triangles.size());
  EXPECT_EQ(sizes, (std::set<std::size_t>{4, 8, 80, 320, 1280}));
}

TEST(Topology, FansCoverThreeToSixtyFourTriangles) {
  std::set<std::size_t> sizes;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const Case c = gen_named("fans").make(kSeed, i);
    ASSERT_GE(c.triangles.size(), 3u);
    ASSERT_LE(c.triangles.size(), 64u);
    // The hub is corner 0 of every triangle, bitwise.
    for (const Triangle& t : c.triangles) ASSERT_TRUE(same_bits(t[0], c.triangles[0][0])) << describe(c);
    sizes.insert(c.triangles.size());
  }
  EXPECT_TRUE(sizes.count(3));
  EXPECT_TRUE(sizes.count(64));
  EXPECT_EQ(sizes.size(), 62u);
}

// Fans and closed meshes are wound consistently: each shared edge runs both ways.
TEST(Topology, FansAreConsistentlyOriented) {
  for (std::uint64_t i = 0; i < 500; ++i) {
    const Case c = gen_named("fans").make(kSeed, i);
    const std::size_t n = c.triangles.size();
    for (std::size_t t = 0; t < n; ++t)
      ASSERT_TRUE(shared_edge_opposite(c.triangles[t], c.triangles[(t + 1) % n])) << "triangle " << t << "\n"
                                                                                   << describe(c);
  }
}

// "consistent winding" is documented for edge_aimed; needles, tiny_far and axis_ties
// build (a, b, c), (b, a, d) too.
TEST(Topology, EdgePairsAreConsistentlyWound) {
  for (const char* name : {"edge_aimed", "needles", "tiny_far", "axis_ties"}) {
    for (std::uint64_t i = 0; i < 500; ++i) {
      const Case c = gen_named(name).make(kSeed, i);
      ASSERT_EQ(c.triangles.size(), 2u) << describe(c);
      if (shared_vertices(c.triangles[0], c.triangles[1]) != 2) continue;  // tiny_far collapses (see below)
      ASSERT_TRUE(shared_edge_opposite(c.triangles[0], c.triangles[1])) << describe(c);
    }
  }
}

// shared_edges documents "both windings".
TEST(Topology, SharedEdgesUsesBothWindings) {
  int opposite = 0, n = 1000;
  for (int i = 0; i < n; ++i) {
    const Case c = gen_named("shared_edges").make(kSeed, std::uint64_t(i));
    if (shared_edge_opposite(c.triangles[0], c.triangles[1])) ++opposite;
  }
  EXPECT_GT(opposite, n / 4) << percent(opposite, n);
  EXPECT_LT(opposite, 3 * n / 4) << percent(opposite, n);
}

// large_offset: unit-size patches shifted up to 1e7, where float spacing reaches 1, so a
// spoke can round onto the hub or onto its neighbour; nearly all cases must be intact.
TEST(Topology, LargeOffsetPatchesAreAlmostAlwaysIntact) {
  int bad = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i)
    if (!check_declared_topology(gen_named("large_offset").make(kSeed, std::uint64_t(i))).empty()) ++bad;
  EXPECT_LE(bad, n / 100) << percent(bad, n);
}

// The part of the shared-edge claim tiny_far does keep: the pair is emitted from the
// same rounded vertices, so the edge corners are bitwise the same in both triangles.
TEST(Topology, TinyFarPairIsBuiltOnOneEdge) {
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const Case c = gen_named("tiny_far").make(kSeed, i);
    ASSERT_EQ(c.topology, Topology::shared_edge);
    ASSERT_EQ(c.triangles.size(), 2u);
    EXPECT_TRUE(same_bits(c.triangles[0][0], c.triangles[1][1])) << describe(c);
    EXPECT_TRUE(same_bits(c.triangles[0][1], c.triangles[1][0])) << describe(c);
  }
}

// FINDING: tiny_far triangles of size 1e-6..1e-2 placed 1e2..1e7 away are rounded to
// float once per vertex; whenever size < ~1e-7 * distance the vertices collapse onto the
// same float (the shared edge becomes a point, both triangles degenerate). The ratio
// distance/size is 1e4..1e13, so this happens in about two thirds of all cases
// (measured 1360 of 2000 with equal corners, 7 more sharing all three vertices), and
// the oracle classifies those pairs as `degenerate`.
TEST(Topology, TinyFarTrianglesSurviveRoundingToFloat) {
  int bad = 0;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const Case c = gen_named("tiny_far").make(kSeed, std::uint64_t(i));
    const std::string err = check_shared_edge(c);
    if (!err.empty() && ++bad <= 3) ADD_FAILURE() << err << "\n" << describe(c);
  }
  EXPECT_EQ(bad, 0) << percent(bad, n) << " tiny_far cases are not a proper shared-edge pair";
}

// ---- the oracle confirms the generators' claims --------------------------------------

constexpr int kOracleCases = 3000;

TEST(OracleConfirms, VertexExactRaysMostlyMeetAVertex) {
  int with_vertex = 0, through = 0;
  for (int i = 0; i < kOracleCases; ++i) {
    const Case c = gen_named("vertex_exact").make(kSeed, std::uint64_t(i));
    const CaseCategories cc = classify_case(c);
    with_vertex += cc.any(Category::vertex);
    bool exact = false;
    for (const Triangle& t : c.triangles)
      for (int v = 0; v < 3; ++v) exact |= gen::passes_exactly(c.ray.org, c.ray.dir, t[v]);
    if (exact) {
      ++through;
      EXPECT_TRUE(cc.any(Category::vertex)) << "the ray passes exactly through a vertex\n" << describe(c);
    }
  }
  EXPECT_GT(with_vertex, kOracleCases * 8 / 10) << percent(with_vertex, kOracleCases);
  EXPECT_GT(through, kOracleCases * 8 / 10) << percent(through, kOracleCases);
}

// FINDING: vertex_exact claims "rays that pass exactly through a float vertex of a fan
// or a shared-edge pair". For fans the loop `for (i = 0; i <= k; ++i)` makes k + 1
// spokes but the faces use only spokes 1..k, and the aimed vertex is drawn from all of
// v (`r.integer(0, v.size() - 1)`, generators/vertex_exact.cpp:26; the rim comes from
// hub_patch in patch_builder.h since commit 66e5a21), so about 3% of all
// cases aim at the unused spoke v[k + 1], which is not a vertex of the patch: the oracle
// sees no vertex pair (mostly all `outside`).
TEST(OracleConfirms, VertexExactEveryRayPassesThroughAPatchVertex) {
  int bad = 0;
  for (int i = 0; i < kOracleCases; ++i) {
    const Case c = gen_named("vertex_exact").make(kSeed, std::uint64_t(i));
    bool exact = false;
    for (const Triangle& t : c.triangles)
      for (int v = 0; v < 3; ++v) exact |= gen::passes_exactly(c.ray.org, c.ray.dir, t[v]);
    if ((!exact || !classify_case(c).any(Category::vertex)) && ++bad <= 3) ADD_FAILURE() << describe(c);
  }
  EXPECT_EQ(bad, 0) << percent(bad, kOracleCases);
}

void expect_edge_share(const char* name) {
  int with_edge = 0;
  for (int i = 0; i < kOracleCases; ++i)
    with_edge += classify_case(gen_named(name).make(kSeed, std::uint64_t(i))).any(Category::edge);
  // Half the cases aim exactly at a point of the shared edge.
  EXPECT_GT(with_edge, kOracleCases / 4) << name << ": " << percent(with_edge, kOracleCases);
}

TEST(OracleConfirms, EdgeAimedRaysOftenMeetAnEdge) { expect_edge_share("edge_aimed"); }
TEST(OracleConfirms, SharedEdgesRaysOftenMeetAnEdge) { expect_edge_share("shared_edges"); }

TEST(OracleConfirms, ClosedSmallRaysFromInsideAlwaysHit) {
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const Case c = gen_named("closed_small").make(kSeed, std::uint64_t(i));
    const CaseCategories cc = classify_case(c);
    ASSERT_GE(cc.hits(), 1) << "a ray from inside leaks: " << c.triangles.size() << " triangles, seed " << c.seed
                            << " index " << c.index;
  }
}

TEST(OracleConfirms, FansHubRaysMeetTheHubVertex) {
  int with_vertex = 0, hub_rays = 0;
  for (int i = 0; i < kOracleCases; ++i) {
    const Case c = gen_named("fans").make(kSeed, std::uint64_t(i));
    const CaseCategories cc = classify_case(c);
    with_vertex += cc.any(Category::vertex);
    if (gen::passes_exactly(c.ray.org, c.ray.dir, c.triangles[0][0])) {
      ++hub_rays;
      // The line passes through the hub, a corner of every triangle, at t = 1.
      EXPECT_EQ(cc.count[int(Category::vertex)], cc.pairs) << describe(c);
    }
  }
  EXPECT_GT(with_vertex, 0);
  // One ray mode in three aims exactly at the hub.
  EXPECT_GT(hub_rays, kOracleCases / 5) << percent(hub_rays, kOracleCases);
  EXPECT_GE(with_vertex, hub_rays);
}

// Sine of the angle between the (float) ray and the triangle's plane.
double grazing_sine(const Case& c) {
  const Triangle& t = c.triangles[0];
  const Vec3d n = cross(Vec3d(t[1]) - Vec3d(t[0]), Vec3d(t[2]) - Vec3d(t[0]));
  const Vec3d d(c.ray.dir);
  return std::fabs(dot(n, d)) / std::sqrt(dot(n, n) * dot(d, d));
}

TEST(OracleConfirms, GrazingPairsAreMostlyInterior) {
  int interior = 0, pairs = 0;
  for (int i = 0; i < kOracleCases; ++i) {
    const Case c = gen_named("grazing").make(kSeed, std::uint64_t(i));
    const CaseCategories cc = classify_case(c);
    interior += cc.count[int(Category::interior)];
    pairs += cc.pairs;
    // Away from the float limit the rays do hit well inside, as claimed.
    if (grazing_sine(c) >= 1e-6) {
      EXPECT_EQ(cc.count[int(Category::interior)], 1) << describe(c);
    }
  }
  EXPECT_GT(interior, pairs / 2) << percent(interior, pairs);
}

// FINDING: grazing claims its rays "hit well inside (barycentrics at least 0.15)" at
// 1e-8..1e-2 rad. The origin lies about one triangle size from the target, and it and
// the direction are rounded to float (generators/grazing.cpp:29-30): a rounding error
// of ~6e-8 across the plane moves the crossing point by ~6e-8 / angle, i.e. by whole
// triangle sizes below ~1e-7 rad. Measured: about 14% of all grazing rays miss the
// triangle; every case with float sine >= 1e-6 hits, below 1e-8 almost none does.
TEST(OracleConfirms, GrazingRaysAllHit) {
  int misses = 0;
  for (int i = 0; i < kOracleCases; ++i) {
    const Case c = gen_named("grazing").make(kSeed, std::uint64_t(i));
    if (classify_case(c).hits() == 0 && ++misses <= 3)
      ADD_FAILURE() << "sine " << grazing_sine(c) << "\n" << describe(c);
  }
  EXPECT_EQ(misses, 0) << percent(misses, kOracleCases);
}

TEST(OracleConfirms, TinyFarHasHitAndNonHitPairs) {
  int hits = 0, pairs = 0;
  for (int i = 0; i < kOracleCases; ++i) {
    const CaseCategories cc = classify_case(gen_named("tiny_far").make(kSeed, std::uint64_t(i)));
    hits += cc.hits();
    pairs += cc.pairs;
  }
  EXPECT_GT(hits, pairs / 100) << percent(hits, pairs);
  EXPECT_GT(pairs - hits, pairs / 100) << percent(pairs - hits, pairs);
}

TEST(OracleConfirms, HugeNearRaysHitFarInside) {
  for (int i = 0; i < kOracleCases; ++i) {
    const Case c = gen_named("huge_near").make(kSeed, std::uint64_t(i));
    EXPECT_EQ(classify_case(c).count[int(Category::interior)], 1) << describe(c);
  }
}

// random is "the baseline": a fair share of its rays meet the triangle.
TEST(OracleConfirms, RandomRaysSometimesHit) {
  int hits = 0;
  for (int i = 0; i < kOracleCases; ++i) hits += classify_case(gen_named("random").make(kSeed, std::uint64_t(i))).hits();
  EXPECT_GT(hits, kOracleCases / 50) << percent(hits, kOracleCases);
  EXPECT_LT(hits, kOracleCases / 2) << percent(hits, kOracleCases);
}

}  // namespace
