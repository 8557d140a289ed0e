// Library-level tests of the case file format "wtcheck-case/1" (src/io/case_io.*):
// bit-exact round trips, the content hash, and the rejection of bad input with
// an InputError that names the source and the offending field.
#include <gtest/gtest.h>

#include <unistd.h>

#include <bit>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "generators/generator.h"
#include "geometry/case.h"
#include "io/case_io.h"
#include "io/input_error.h"

#include "case_io_fixtures.h"

namespace wtcheck {
namespace {

namespace fs = std::filesystem;
using case_io_test::TempDir;
using case_io_test::valid_case_json;
using case_io_test::write_text;
using nlohmann::json;

constexpr float kInf = std::numeric_limits<float>::infinity();

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

// Every float of a case, in a fixed order, with a name for failure messages.
std::vector<std::pair<std::string, float*>> float_fields(Case& c) {
  std::vector<std::pair<std::string, float*>> out;
  for (int k = 0; k < 3; ++k) out.emplace_back("ray.org[" + std::to_string(k) + "]", &c.ray.org[k]);
  for (int k = 0; k < 3; ++k) out.emplace_back("ray.dir[" + std::to_string(k) + "]", &c.ray.dir[k]);
  out.emplace_back("ray.tnear", &c.ray.tnear);
  out.emplace_back("ray.tfar", &c.ray.tfar);
  for (std::size_t i = 0; i < c.triangles.size(); ++i)
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k)
        out.emplace_back("triangles[" + std::to_string(i) + "][" + std::to_string(v) + "][" +
                             std::to_string(k) + "]",
                         &c.triangles[i][v][k]);
  return out;
}

// Bit-identical floats (so -0.0 != +0.0), same topology and provenance.
void expect_identical(const Case& expected, const Case& actual, const std::string& what) {
  SCOPED_TRACE(what);
  Case e = expected, a = actual;
  ASSERT_EQ(e.triangles.size(), a.triangles.size());
  const auto fe = float_fields(e), fa = float_fields(a);
  ASSERT_EQ(fe.size(), fa.size());
  for (std::size_t i = 0; i < fe.size(); ++i)
    EXPECT_EQ(bits(*fe[i].second), bits(*fa[i].second))
        << fe[i].first << ": expected " << hex_float(*fe[i].second) << ", got " << hex_float(*fa[i].second);
  EXPECT_EQ(e.topology, a.topology);
  EXPECT_EQ(e.generator, a.generator);
  EXPECT_EQ(e.seed, a.seed);
  EXPECT_EQ(e.index, a.index);
}


// Hand-made cases full of awkward floats.
std::vector<Case> special_cases() {
  const float sub_min = 0x1p-149f;  // smallest subnormal
  const float sub_max = std::nextafter(FLT_MIN, 0.0f);
  const float one_up = std::nextafter(1.0f, 2.0f);
  std::vector<Case> out;

  Case a;
  a.ray.org = {sub_min, -sub_min, -0.0f};
  a.ray.dir = {FLT_MIN, -FLT_MAX, sub_max};
  a.ray.tnear = 0.0f;
  a.ray.tfar = kInf;
  a.triangles.push_back({{{FLT_MAX, -FLT_MAX, 0.0f}, {-0.0f, FLT_MIN, -FLT_MIN}, {one_up, 0x1.fffffep-1f, 3.0f}}});
  a.topology = Topology::single;
  a.generator = "hand";
  a.seed = std::numeric_limits<std::uint64_t>::max();
  a.index = std::numeric_limits<std::uint64_t>::max() - 1;
  out.push_back(a);

  Case b;
  b.ray.org = {0.1f, -0.2f, 1e-30f};
  b.ray.dir = {-0.0f, -0.0f, 0x1p-149f};
  b.ray.tnear = 0x1p-149f;
  b.ray.tfar = FLT_MAX;
  b.triangles.push_back({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}});
  b.triangles.push_back({{{1, 0, 0}, {0, 1, 0}, {1, 1, 0}}});
  b.topology = Topology::shared_edge;
  b.generator = "";
  b.seed = 0;
  b.index = 0;
  out.push_back(b);

  Case c = b;
  c.ray.tnear = -0.0f;  // not negative: -0 >= 0
  c.ray.tfar = std::nextafter(0.0f, 1.0f) * 2.0f;
  c.triangles.push_back({{{sub_min, sub_max, FLT_MIN}, {-sub_min, -sub_max, -FLT_MIN}, {7.0f, -7.0f, 0.5f}}});
  c.topology = Topology::fan;
  out.push_back(c);

  Case d = a;
  d.topology = Topology::closed;
  d.ray.tfar = 123456.789f;
  d.ray.tnear = 1e-45f;
  out.push_back(d);
  return out;
}


// ---------------------------------------------------------------------------
// hex_float and single-field parsing

TEST(HexFloat, WritesC99HexFloats) {
  EXPECT_EQ(hex_float(1.0f), "0x1p+0");
  EXPECT_EQ(hex_float(3.0f), "0x1.8p+1");
  EXPECT_EQ(hex_float(-0.5f), "-0x1p-1");
  EXPECT_EQ(hex_float(0.0f), "0x0p+0");
  EXPECT_EQ(hex_float(-0.0f), "-0x0p+0");
  EXPECT_EQ(hex_float(0x1p-149f), "0x1p-149");
  EXPECT_EQ(hex_float(FLT_MAX), "0x1.fffffep+127");
  EXPECT_EQ(hex_float(kInf), "inf");
}

TEST(HexFloat, EveryFloatClassRoundTripsThroughTheFieldParser) {
  // Subnormals, normals of every exponent and both signs: bit-exact.
  std::mt19937 rng(12345);
  std::vector<std::uint32_t> patterns = {0x00000000u, 0x80000000u, 0x00000001u, 0x80000001u,
                                         0x007fffffu, 0x00800000u, 0x7f7fffffu, 0xff7fffffu,
                                         0x3f800000u, 0x3f800001u, 0x3f7fffffu};
  for (int i = 0; i < 200000; ++i) patterns.push_back(rng());
  for (std::uint32_t e = 0; e < 255; ++e) patterns.push_back(e << 23 | (rng() & 0x7fffffu));
  int checked = 0;
  for (std::uint32_t p : patterns) {
    const float f = std::bit_cast<float>(p);
    if (!std::isfinite(f)) continue;
    const std::string s = hex_float(f);
    const float back = parse_float_field(json(s), "src", "x");
    ASSERT_EQ(bits(f), bits(back)) << s;
    ++checked;
  }
  EXPECT_GT(checked, 190000);
}

TEST(ParseFloatField, AcceptsDecimalStringsAndJsonNumbers) {
  // Decimal strings go through strtof: correctly rounded to float.
  EXPECT_EQ(bits(parse_float_field(json("0.1"), "s", "f")), bits(0.1f));
  EXPECT_EQ(bits(parse_float_field(json("-2.5e-3"), "s", "f")), bits(-2.5e-3f));
  EXPECT_EQ(bits(parse_float_field(json("1"), "s", "f")), bits(1.0f));
  EXPECT_EQ(bits(parse_float_field(json("1e-45"), "s", "f")), bits(0x1p-149f));
  EXPECT_EQ(bits(parse_float_field(json("0x1.8p+1"), "s", "f")), bits(3.0f));
  EXPECT_EQ(bits(parse_float_field(json("-0"), "s", "f")), bits(-0.0f));
  // JSON numbers, integer and floating.
  EXPECT_EQ(bits(parse_float_field(json(0.25), "s", "f")), bits(0.25f));
  EXPECT_EQ(bits(parse_float_field(json(-3), "s", "f")), bits(-3.0f));
  EXPECT_EQ(bits(parse_float_field(json(7u), "s", "f")), bits(7.0f));
  EXPECT_EQ(bits(parse_float_field(json::parse("0.1"), "s", "f")), bits(0.1f));
}

TEST(ParseFloatField, InfinityOnlyWhenAllowed) {
  EXPECT_EQ(parse_float_field(json("inf"), "s", "f", true), kInf);
  EXPECT_EQ(parse_float_field(json("-inf"), "s", "f", true), -kInf);
  EXPECT_THROW(parse_float_field(json("inf"), "s", "f"), InputError);
  EXPECT_THROW(parse_float_field(json("nan"), "s", "f", true), InputError);
  EXPECT_THROW(parse_float_field(json("1e39"), "s", "f"), InputError);
  EXPECT_THROW(parse_float_field(json(1e39), "s", "f"), InputError);
}

// ---------------------------------------------------------------------------
// Round trips

TEST(CaseRoundTrip, GeneratedCasesAreBitIdentical) {
  ASSERT_FALSE(all_generators().empty());
  int n = 0;
  for (const GeneratorInfo& g : all_generators()) {
    for (std::uint64_t seed : {std::uint64_t(1), std::uint64_t(0x9e3779b97f4a7c15ull)}) {
      for (std::uint64_t index = 0; index < 300; ++index) {
        const Case c = g.make(seed, index);
        const std::string what = std::string(g.name) + " seed " + std::to_string(seed) + " index " +
                                 std::to_string(index);
        const json j = case_to_json(c);
        ASSERT_EQ(j.at("format"), kCaseFormat);
        expect_identical(c, case_from_json(j, "mem"), what + " (json)");
        // Through the text form as well, which is what a file holds.
        expect_identical(c, case_from_json(json::parse(j.dump()), "text"), what + " (text)");
        if (::testing::Test::HasFailure()) return;
        ++n;
      }
    }
  }
  EXPECT_EQ(n, int(all_generators().size()) * 2 * 300);
}

TEST(CaseRoundTrip, SpecialFloatsAreBitIdentical) {
  int i = 0;
  for (const Case& c : special_cases()) {
    const std::string what = "special case " + std::to_string(i++);
    const json j = case_to_json(c);
    expect_identical(c, case_from_json(j, "mem"), what);
    expect_identical(c, case_from_json(json::parse(j.dump(2)), "text"), what + " (text)");
  }
}

TEST(CaseRoundTrip, WritesTheDocumentedLayout) {
  const Case c = special_cases()[1];
  const json j = case_to_json(c);
  EXPECT_EQ(j.at("format"), "wtcheck-case/1");
  EXPECT_EQ(j.at("topology"), "shared_edge");
  EXPECT_EQ(j.at("generator"), "");
  EXPECT_EQ(j.at("seed"), 0);
  EXPECT_EQ(j.at("index"), 0);
  const json& ray = j.at("ray");
  ASSERT_EQ(ray.at("org").size(), 3u);
  ASSERT_EQ(ray.at("dir").size(), 3u);
  EXPECT_EQ(ray.at("org")[0], hex_float(0.1f));
  EXPECT_EQ(ray.at("dir")[0], "-0x0p+0");
  EXPECT_EQ(ray.at("dir")[2], "0x1p-149");
  EXPECT_EQ(ray.at("tnear"), "0x1p-149");
  EXPECT_EQ(ray.at("tfar"), "0x1.fffffep+127");
  ASSERT_EQ(j.at("triangles").size(), 2u);
  for (const json& t : j.at("triangles")) {
    ASSERT_EQ(t.size(), 3u);
    for (const json& v : t) {
      ASSERT_EQ(v.size(), 3u);
      for (const json& x : v) EXPECT_TRUE(x.is_string()) << x;
    }
  }
  EXPECT_EQ(j.at("triangles")[1][2][0], "0x1p+0");
  Case inf = c;
  inf.ray.tfar = kInf;
  EXPECT_EQ(case_to_json(inf).at("ray").at("tfar"), "inf");
}

TEST(CaseRoundTrip, EveryTopologyRoundTrips) {
  for (Topology t : {Topology::single, Topology::shared_edge, Topology::fan, Topology::closed}) {
    Case c = special_cases()[1];
    c.topology = t;
    EXPECT_EQ(case_from_json(case_to_json(c), "mem").topology, t) << to_string(t);
  }
}

TEST(CaseRoundTrip, ThroughAFile) {
  TempDir dir;
  std::vector<Case> cases = special_cases();
  for (const GeneratorInfo& g : all_generators())
    for (std::uint64_t index = 0; index < 20; ++index) cases.push_back(g.make(3, index));
  int i = 0;
  for (const Case& c : cases) {
    const fs::path p = dir.path() / ("case_" + std::to_string(i++) + ".json");
    write_text(p, case_to_json(c).dump(2) + "\n");
    expect_identical(c, load_case(p), p.string());
    EXPECT_EQ(case_content_hash(load_case(p)), case_content_hash(c));
  }
}

TEST(CaseRoundTrip, HandWrittenDecimalCase) {
  const Case c = case_from_json(valid_case_json(), "hand.json");
  EXPECT_EQ(bits(c.ray.org[0]), bits(0.25f));
  EXPECT_EQ(bits(c.ray.org[1]), bits(0.25f));
  EXPECT_EQ(bits(c.ray.org[2]), bits(-1.0f));
  EXPECT_EQ(bits(c.ray.dir[2]), bits(1.0f));
  EXPECT_EQ(bits(c.ray.tnear), bits(0.0f));
  EXPECT_EQ(c.ray.tfar, kInf);
  ASSERT_EQ(c.triangles.size(), 2u);
  EXPECT_EQ(c.triangles[0][1], Vec3f(1, 0, 0));
  EXPECT_EQ(c.triangles[0][2], Vec3f(0, 1, 0));
  EXPECT_EQ(c.topology, Topology::shared_edge);
  EXPECT_EQ(c.generator, "hand");
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.index, 3u);
}

TEST(CaseRoundTrip, ProvenanceIsOptional) {
  json j = valid_case_json();
  j.erase("generator");
  j.erase("seed");
  j.erase("index");
  const Case c = case_from_json(j, "hand.json");
  EXPECT_EQ(c.generator, "");
  EXPECT_EQ(c.seed, 0u);
  EXPECT_EQ(c.index, 0u);
}

TEST(CaseRoundTrip, UnknownKeysAreIgnored) {
  // The regression corpus stores `expected` and `note` beside the case (docs/formats.md).
  json j = valid_case_json();
  j["expected"] = {{"watertight", "hit"}};
  j["note"] = "found by edge_aimed";
  j["ray"]["comment"] = 1;
  expect_identical(case_from_json(valid_case_json(), "a.json"), case_from_json(j, "b.json"), "extra keys");
}

TEST(CaseRoundTrip, InfIsAcceptedForTfar) {
  for (const json& tfar : {json("inf"), json("+inf")}) {
    json j = valid_case_json();
    j["ray"]["tfar"] = tfar;
    const Case c = case_from_json(j, "hand.json");
    EXPECT_TRUE(std::isinf(c.ray.tfar) && c.ray.tfar > 0) << tfar;
  }
}

// ---------------------------------------------------------------------------
// Content hash

TEST(CaseContentHash, SixteenHexDigitsAndStable) {
  const Case c = all_generators()[0].make(1, 0);
  const std::string h = case_content_hash(c);
  ASSERT_EQ(h.size(), 16u);
  for (char ch : h) EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(ch)) && !std::isupper(ch)) << h;
  EXPECT_EQ(case_content_hash(c), h);
  Case copy = c;
  EXPECT_EQ(case_content_hash(copy), h);
  // Provenance is not geometry.
  copy.generator = "other";
  copy.seed = 99;
  copy.index = 12345;
  EXPECT_EQ(case_content_hash(copy), h);
  EXPECT_EQ(case_content_hash(case_from_json(case_to_json(c), "mem")), h);
}

TEST(CaseContentHash, DistinguishesGeneratedCases) {
  std::set<std::string> seen;
  int n = 0;
  for (const GeneratorInfo& g : all_generators())
    for (std::uint64_t index = 0; index < 200; ++index, ++n) seen.insert(case_content_hash(g.make(1, index)));
  EXPECT_EQ(int(seen.size()), n);
}

TEST(CaseContentHash, OneUlpInAnyCoordinateChangesIt) {
  for (const Case& base : {special_cases()[1], all_generators()[0].make(1, 5), all_generators().back().make(1, 5)}) {
    const std::string h = case_content_hash(base);
    Case c = base;
    for (auto& [name, f] : float_fields(c)) {
      const float old = *f;
      for (float toward : {kInf, -kInf}) {
        const float next = std::nextafter(old, toward);
        if (bits(next) == bits(old) || (!std::isfinite(next) && std::isfinite(old))) continue;
        *f = next;
        EXPECT_NE(case_content_hash(c), h) << name << " " << hex_float(old) << " -> " << hex_float(next);
        *f = old;
      }
    }
    EXPECT_EQ(case_content_hash(c), h);
  }
  // Also the sign of zero, which compares equal but is a different input.
  Case z = special_cases()[1];
  z.triangles[0][0][0] = -0.0f;
  EXPECT_NE(case_content_hash(z), case_content_hash(special_cases()[1]));
}

}  // namespace
}  // namespace wtcheck
