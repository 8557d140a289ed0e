// The case file format "wtcheck-case/1" refuses bad input: an InputError naming the source
// and the offending field, for every field broken every way, and for files that are not
// JSON, empty, missing, of another format version or overflowing double.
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

// ---------------------------------------------------------------------------
// Rejections

struct BadCase {
  std::string name;
  std::function<void(json&)> mutate;
  std::string field;  // expected in the message as "field 'FIELD'"; empty: no field
  std::string also;   // a further expected substring, optional
};

std::ostream& operator<<(std::ostream& os, const BadCase& b) { return os << b.name; }

class CaseRejection : public ::testing::TestWithParam<BadCase> {};

TEST_P(CaseRejection, ThrowsInputErrorNamingSourceAndField) {
  const BadCase& b = GetParam();
  json j = valid_case_json();
  b.mutate(j);
  try {
    case_from_json(j, "FILE.json");
    FAIL() << "accepted: " << j.dump();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("FILE.json: ", 0), 0u) << msg;
    if (!b.field.empty()) {
      EXPECT_NE(msg.find("field '" + b.field + "'"), std::string::npos) << msg;
    }
    if (!b.also.empty()) {
      EXPECT_NE(msg.find(b.also), std::string::npos) << msg;
    }
  }
}

// Sets the JSON value at a path of keys and indices.
std::function<void(json&)> set_at(json::json_pointer p, json v) {
  return [p, v](json& j) { j[p] = v; };
}
std::function<void(json&)> erase_key(std::string parent, std::string key) {
  return [parent, key](json& j) { j[json::json_pointer(parent)].erase(key); };
}
using jp = json::json_pointer;

INSTANTIATE_TEST_SUITE_P(
    All, CaseRejection,
    ::testing::Values(
        BadCase{"TopLevelArray", [](json& j) { j = json::array({1, 2}); }, "", "object"},
        BadCase{"FormatVersion2", set_at(jp("/format"), "wtcheck-case/2"), "format", "wtcheck-case/2"},
        BadCase{"FormatNotString", set_at(jp("/format"), 1), "format", ""},
        BadCase{"FormatMissing", erase_key("", "format"), "format", "missing"},
        BadCase{"RayMissing", erase_key("", "ray"), "ray", "missing"},
        BadCase{"RayNotObject", set_at(jp("/ray"), json::array()), "ray", ""},
        BadCase{"OrgMissing", erase_key("/ray", "org"), "ray.org", "missing"},
        BadCase{"DirMissing", erase_key("/ray", "dir"), "ray.dir", "missing"},
        BadCase{"TnearMissing", erase_key("/ray", "tnear"), "ray.tnear", "missing"},
        BadCase{"TfarMissing", erase_key("/ray", "tfar"), "ray.tfar", "missing"},
        BadCase{"OrgLength2", set_at(jp("/ray/org"), json::array({0, 0})), "ray.org", ""},
        BadCase{"OrgLength4", set_at(jp("/ray/org"), json::array({0, 0, 0, 0})), "ray.org", ""},
        BadCase{"OrgNotArray", set_at(jp("/ray/org"), "0"), "ray.org", ""},
        BadCase{"OrgNaN", set_at(jp("/ray/org/1"), "nan"), "ray.org[1]", "NaN"},
        BadCase{"OrgInf", set_at(jp("/ray/org/2"), "inf"), "ray.org[2]", ""},
        BadCase{"DirMinusInf", set_at(jp("/ray/dir/0"), "-inf"), "ray.dir[0]", ""},
        BadCase{"OrgOverflowString", set_at(jp("/ray/org/0"), "1e39"), "ray.org[0]", ""},
        BadCase{"OrgOverflowNumber", set_at(jp("/ray/org/0"), 1e39), "ray.org[0]", ""},
        BadCase{"VertexNotNumeric", set_at(jp("/triangles/0/2/1"), "abc"), "triangles[0][2][1]", "abc"},
        BadCase{"VertexEmptyString", set_at(jp("/triangles/1/0/0"), ""), "triangles[1][0][0]", ""},
        BadCase{"VertexTrailingGarbage", set_at(jp("/triangles/1/2/2"), "1.0x"), "triangles[1][2][2]", ""},
        BadCase{"VertexBool", set_at(jp("/triangles/0/1/0"), true), "triangles[0][1][0]", ""},
        BadCase{"VertexNull", set_at(jp("/triangles/0/1/1"), nullptr), "triangles[0][1][1]", ""},
        BadCase{"VertexNaN", set_at(jp("/triangles/1/1/2"), "NaN"), "triangles[1][1][2]", ""},
        BadCase{"TrianglesEmpty", set_at(jp("/triangles"), json::array()), "triangles", ""},
        BadCase{"TrianglesNotArray", set_at(jp("/triangles"), json::object()), "triangles", ""},
        BadCase{"TrianglesMissing", erase_key("", "triangles"), "triangles", "missing"},
        BadCase{"TriangleTwoVertices", [](json& j) { j["triangles"][0].erase(2); }, "triangles[0]", ""},
        BadCase{"SecondTriangleFourVertices",
                [](json& j) { j["triangles"][1].push_back(json::array({0, 0, 0})); }, "triangles[1]", ""},
        BadCase{"VertexTwoCoordinates", set_at(jp("/triangles/1/0"), json::array({1, 2})), "triangles[1][0]", ""},
        BadCase{"TopologyUnknown", set_at(jp("/topology"), "mesh"), "topology", ""},
        BadCase{"TopologyNotString", set_at(jp("/topology"), 1), "topology", ""},
        BadCase{"TopologyMissing", erase_key("", "topology"), "topology", "missing"},
        BadCase{"ZeroDirection", set_at(jp("/ray/dir"), json::array({0, "0", "0x0p+0"})), "ray.dir", ""},
        BadCase{"NegativeZeroDirection", set_at(jp("/ray/dir"), json::array({"-0", "-0x0p+0", -0.0})),
                "ray.dir", ""},
        BadCase{"TfarEqualsTnear",
                [](json& j) {
                  j["ray"]["tnear"] = "1";
                  j["ray"]["tfar"] = 1;
                },
                "ray.tfar", ""},
        BadCase{"TfarBelowTnear",
                [](json& j) {
                  j["ray"]["tnear"] = "2";
                  j["ray"]["tfar"] = "0x1p+0";
                },
                "ray.tfar", ""},
        BadCase{"TfarNegativeInf", set_at(jp("/ray/tfar"), "-inf"), "ray.tfar", ""},
        BadCase{"TfarNaN", set_at(jp("/ray/tfar"), "nan"), "ray.tfar", ""},
        BadCase{"TnearNegative", set_at(jp("/ray/tnear"), "-0x1p-149"), "ray.tnear", ""},
        BadCase{"TnearNegativeNumber", set_at(jp("/ray/tnear"), -1), "ray.tnear", ""},
        BadCase{"TnearInf", set_at(jp("/ray/tnear"), "inf"), "ray.tnear", ""},
        BadCase{"GeneratorNotString", set_at(jp("/generator"), 5), "generator", ""},
        BadCase{"SeedNegative", set_at(jp("/seed"), -1), "seed", ""},
        BadCase{"SeedFraction", set_at(jp("/seed"), 1.5), "seed", ""},
        BadCase{"IndexString", set_at(jp("/index"), "3"), "index", ""}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return info.param.name; });

TEST(LoadCase, RejectsAFileThatIsNotJson) {
  TempDir dir;
  const fs::path p = dir.path() / "garbage.json";
  write_text(p, "this is {not json\n");
  try {
    load_case(p);
    FAIL() << "accepted garbage";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("JSON"), std::string::npos) << msg;
  }
}

TEST(LoadCase, RejectsAnEmptyFile) {
  TempDir dir;
  const fs::path p = dir.path() / "empty.json";
  write_text(p, "");
  EXPECT_THROW(load_case(p), InputError);
}

TEST(LoadCase, RejectsAMissingFile) {
  TempDir dir;
  const fs::path p = dir.path() / "nosuch.json";
  try {
    load_case(p);
    FAIL() << "loaded a missing file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

TEST(LoadCase, FieldErrorsNameTheFile) {
  TempDir dir;
  const fs::path p = dir.path() / "bad_field.json";
  json j = valid_case_json();
  j["triangles"][0][2][1] = "abc";
  write_text(p, j.dump(2));
  try {
    load_case(p);
    FAIL() << "accepted a non-numeric coordinate";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("field 'triangles[0][2][1]'"), std::string::npos) << msg;
  }
}

TEST(LoadCase, WrongFormatVersionInAFile) {
  TempDir dir;
  const fs::path p = dir.path() / "v2.json";
  json j = valid_case_json();
  j["format"] = "wtcheck-case/2";
  write_text(p, j.dump());
  try {
    load_case(p);
    FAIL() << "accepted wtcheck-case/2";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("field 'format'"), std::string::npos) << msg;
  }
}

// A JSON number too large for a double (1e400) makes the JSON parser throw
// json::out_of_range rather than json::parse_error; it must still become an
// InputError naming the file.
TEST(LoadCase, NumberOverflowingDoubleIsAnInputError) {
  TempDir dir;
  const fs::path p = dir.path() / "huge.json";
  std::string text = valid_case_json().dump();
  const std::string needle = "\"0.25\"";
  text.replace(text.find(needle), needle.size(), "1e400");
  write_text(p, text);
  try {
    load_case(p);
    FAIL() << "accepted 1e400";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    FAIL() << "not an InputError: " << e.what();
  }
}

}  // namespace
}  // namespace wtcheck

namespace wtcheck {
namespace {

// Documents built in memory hold small integers as signed values: they are counts too,
// but a negative one is not.
TEST(CaseJson, SignedCountsBuiltInMemoryAreAcceptedNegativeOnesAreNot) {
  Case c = find_generator("random")->make(1, 0);
  nlohmann::json j = case_to_json(c);
  j["seed"] = std::int64_t(7);
  EXPECT_EQ(case_from_json(j, "mem").seed, 7u);
  j["seed"] = std::int64_t(-1);
  try {
    case_from_json(j, "mem");
    FAIL() << "a negative seed was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wtcheck
