// The helpers the bad-input rows share, and the rows about command-line flags and about
// case, scene, verify, paper-table and bench input.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bad_input_rows.h"
#include "cli_fixture.h"
#include "report_docs.h"

namespace wtcheck::testing {

using nlohmann::json;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}


// A binary PLY body helper: little-endian values appended to a string.
template <class T>
void put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

const char* const kCase = R"({
  "format": "wtcheck-case/1",
  "ray": {"org": ["0x1p-2", "0x1p-2", "-0x1p+0"], "dir": ["0x0p+0", "0x0p+0", "0x1p+0"], "tnear": "0x0p+0", "tfar": "inf"},
  "triangles": [[["0x0p+0", "0x0p+0", "0x0p+0"], ["0x1p+0", "0x0p+0", "0x0p+0"], ["0x0p+0", "0x1p+0", "0x0p+0"]]],
  "topology": "single"
})";

// The case with one value replaced (a JSON pointer and the value's JSON text).
std::string case_with(const std::string& pointer, const std::string& value) {
  json j = json::parse(kCase);
  j[json::json_pointer(pointer)] = json::parse(value);
  return j.dump(1);
}

const char* const kScene = R"({
  "format": "wtcheck-scene/1",
  "geometry": {"mesh": "uv_sphere", "triangles": 200},
  "kernels": ["watertight"], "traversals": ["standard"],
  "effects": [{"effect": "interior_visibility", "rays": 10}]
})";

std::string scene_with(const std::string& pointer, const std::string& value) {
  json j = json::parse(kScene);
  j[json::json_pointer(pointer)] = json::parse(value);
  return j.dump(1);
}

// A scene file reading the mesh file beside it.
std::string scene_of_mesh(const std::string& file) {
  json j = json::parse(kScene);
  j["geometry"] = {{"mesh", "file"}, {"path", file}};
  j["effects"][0]["origin"] = {0.1, 0.1, 0.1};
  return j.dump(1);
}

const char* const kTetVertices = "1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n";
const char* const kTetFaces = "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";
const char* const kPlyHeader3 =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";

std::string binary_ply(const std::string& count_type, std::uint32_t count) {
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list ";
  s.append(count_type).append(" int vertex_indices\nend_header\n");
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(s, f);
  if (count_type == "uint") put(s, count);
  else put(s, std::int8_t(count));
  for (std::int32_t i : {0, 1, 2}) put(s, i);
  return s;
}

// What the output argument is, before the run: a folder holding a sentinel report (as an
// earlier run would have left it), a file, or nothing given.
const std::function<void(const fs::path&)> no_setup = [](const fs::path&) {};
// Writes one input file under in/.
std::function<void(const fs::path&)> file(const std::string& name, const std::string& text) {
  return [name, text](const fs::path& in) { write(in / name, text); };
}
// A copy of the suite's campaign report, edited, as in/NAME/report.json with its failures.
std::function<void(const fs::path&)> edited_report(const std::string& name, const std::string& source,
                                                   std::function<void(json&)> edit) {
  return [name, source, edit](const fs::path& in) {
    fs::create_directories(in / name);
    fs::copy(fixtures() / source, in / name, fs::copy_options::recursive);
    json j = json::parse(read_file(in / name / "report.json"));
    edit(j);
    write(in / name / "report.json", j.dump(1));
  };
}
// A folder for `wtcheck report` holding one JSON document under its file name.
std::function<void(const fs::path&)> report_dir(const std::string& file, const std::string& text) {
  return [file, text](const fs::path& in) { write(in / "r" / file, text); };
}

const std::vector<std::string> kScene1 = {"--kernels", "watertight", "--traversals", "standard", "--threads", "1",
                                          "--rays", "10", "--out", "@out"};
std::vector<std::string> scene_args(std::vector<std::string> head) {
  head.insert(head.end(), kScene1.begin(), kScene1.end());
  return head;
}
std::vector<std::string> mesh_args(const std::string& file) {
  return scene_args({"scene", "--mesh", "@in/" + file, "--interior", "0.1,0.1,0.1"});
}
const std::vector<std::string> kVerify = {"verify", "--out", "@out"};
std::vector<std::string> verify_args(std::vector<std::string> extra) {
  std::vector<std::string> a = kVerify;
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}


std::vector<Row> command_rows() {
  return {
      // --- campaign flags
      {"CampaignCases1e18", {"campaign", "--cases", "1000000000000000000", "--out", "@out"}, no_setup,
       {"--cases", "too large", "1000000000000"}, Out::folder, true},
      {"CampaignCasesOverflowingUint64", {"campaign", "--cases", "99999999999999999999999", "--out", "@out"}, no_setup,
       {"--cases", "too large"}, Out::folder, true},
      {"CampaignThreadsMillion", {"campaign", "--threads", "1000000", "--out", "@out"}, no_setup,
       {"--threads", "at most 256"}, Out::folder, true},
      {"CampaignMaxFailuresHuge", {"campaign", "--max-failures", "1000000000", "--out", "@out"}, no_setup,
       {"--max-failures", "at most 100000"}, Out::folder, true},
      {"CampaignPremiseUnknown", {"campaign", "--premise", "float", "--out", "@out"}, no_setup,
       {"--premise", "expected all or paper", "'float'"}},
      {"CampaignResumePremiseUnknown",
       {"campaign", "--resume", "@in/p"},
       edited_report("p", "part", [](json& j) { j["gate"]["premise"] = "none"; }),
       {"p/report.json", "'gate.premise'"}, Out::none},
      {"CampaignSeedOverflow", {"campaign", "--seed", "18446744073709551616", "--out", "@out"}, no_setup,
       {"--seed", "too large"}},
      {"CampaignEmptyKernelName", {"campaign", "--kernels", "watertight,", "--out", "@out"}, no_setup,
       {"--kernels", "unknown name ''"}},
      {"CampaignCasesWithSpaces", {"campaign", "--cases", " 5", "--out", "@out"}, no_setup,
       {"--cases", "not a non-negative integer"}},
      {"CampaignLongBadValueIsCutShort", {"campaign", "--cases", std::string(5000, '7') + "x", "--out", "@out"}, no_setup,
       {"--cases", "...'"}},
      {"CampaignOutEmpty", {"campaign", "--cases", "10", "--out", ""}, no_setup, {"--out", "must not be empty"}, Out::none},
      {"CampaignOutUnderAFile", {"campaign", "--cases", "10", "--out", "@out/sub"}, no_setup, {"--out", "is not a folder"},
       Out::file},
      {"CampaignResumeCases1e18",
       {"campaign", "--resume", "@in/p"},
       edited_report("p", "part",
                     [](json& j) {
                       j["cases_per_generator"] = 1000000000000000000ull;
                       j["shard"]["case_end"] = 1000000000000000000ull;
                       j["progress"]["chunks_total"] = 7812500000000000ull;
                     }),
       {"p/report.json", "'cases_per_generator'", "too large"}, Out::none, true},
      {"CampaignResumeGateKernelNotRun",
       {"campaign", "--resume", "@in/p"},
       edited_report("p", "part", [](json& j) { j["gate"]["kernels"] = {"plucker"}; }),
       {"p/report.json", "'gate.kernels[0]'", "plucker"}, Out::none},
      {"CampaignResumeMaxFailuresHuge",
       {"campaign", "--resume", "@in/p"},
       edited_report("p", "part", [](json& j) { j["max_failures"] = 4294967297ull; }),
       {"p/report.json", "'max_failures'", "too large"}, Out::none},
      {"CampaignResumeFolderWithoutReport", {"campaign", "--resume", "@in"}, no_setup, {"--resume", "no report.json"},
       Out::none},

      // --- case files (replay, shrink)
      {"CaseIsAFolder", {"replay", "@in/c"}, [](const fs::path& in) { fs::create_directories(in / "c"); },
       {"c", "is a folder, not a file"}, Out::none},
      {"CaseFromDevZero", {"replay", "/dev/zero"}, no_setup, {"/dev/zero", "more than the 268435456 bytes"}, Out::none, true},
      {"CaseHugeSparseFile", {"replay", "@in/huge.json"},
       [](const fs::path& in) {
         write(in / "huge.json", "{\"format\": \"wtcheck-case/1\", \"triangles\": [");
         fs::resize_file(in / "huge.json", 5ull << 30);  // 5 GiB, sparse
       },
       {"huge.json", "5368709120 bytes", "more than the 268435456"}, Out::none, true},
      {"CaseTruncated", {"replay", "@in/c.json"}, file("c.json", std::string(kCase).substr(0, 120)),
       {"c.json", "not valid JSON"}, Out::none},
      {"CaseEmpty", {"replay", "@in/c.json"}, file("c.json", ""), {"c.json", "not valid JSON"}, Out::none},
      {"CaseDeeplyNestedFormat", {"replay", "@in/c.json"},
       file("c.json", "{\"format\": " + std::string(200000, '[') + std::string(200000, ']') + "}"),
       {"c.json", "'format'", "got an array"}, Out::none, true},
      {"CaseLongFormatIsCutShort", {"replay", "@in/c.json"},
       file("c.json", "{\"format\": \"" + std::string(100000, 'x') + "\"}"), {"c.json", "'format'", "xxx...'"}, Out::none},
      {"CaseInfCoordinate", {"replay", "@in/c.json"}, file("c.json", case_with("/ray/org/0", "\"inf\"")),
       {"c.json", "'ray.org[0]'", "infinity is not allowed"}, Out::none},
      {"CaseNegativeInfVertex", {"replay", "@in/c.json"}, file("c.json", case_with("/triangles/0/2/1", "\"-inf\"")),
       {"c.json", "'triangles[0][2][1]'", "infinity"}, Out::none},
      {"CaseHexOverflow", {"replay", "@in/c.json"}, file("c.json", case_with("/triangles/0/1/0", "\"0x1p+128\"")),
       {"c.json", "'triangles[0][1][0]'", "overflows float"}, Out::none},
      {"CaseTfarOverflowIsNotInf", {"replay", "@in/c.json"}, file("c.json", case_with("/ray/tfar", "\"0x1p+1000\"")),
       {"c.json", "'ray.tfar'", "overflows float"}, Out::none},
      {"CaseTfarNumberOverflow", {"replay", "@in/c.json"}, file("c.json", case_with("/ray/tfar", "1e39")),
       {"c.json", "'ray.tfar'", "overflows float"}, Out::none},
      {"CaseMalformedHex", {"replay", "@in/c.json"}, file("c.json", case_with("/ray/dir/2", "\"0x1p\"")),
       {"c.json", "'ray.dir[2]'", "not a number"}, Out::none},
      {"CaseNanPayload", {"replay", "@in/c.json"}, file("c.json", case_with("/ray/org/2", "\"nan(0x7)\"")),
       {"c.json", "'ray.org[2]'", "NaN"}, Out::none},
      {"CaseNaNLiteralIsNotJson", {"replay", "@in/c.json"},
       file("c.json", [] {
         std::string t = kCase;
         t.replace(t.find("\"0x1p-2\""), 8, "NaN");
         return t;
       }()),
       {"c.json", "not valid JSON"}, Out::none},
      {"CaseWrongType", {"replay", "@in/c.json"}, file("c.json", case_with("/triangles", "{\"a\": 1}")),
       {"c.json", "'triangles'", "non-empty array"}, Out::none},
      {"CaseSeedOutOfRange", {"replay", "@in/c.json"}, file("c.json", case_with("/seed", "18446744073709551616")),
       {"c.json", "'seed'", "non-negative integer"}, Out::none},
      {"ShrinkOutIsAFolder", {"shrink", "@in/c.json", "--kernel", "moller_trumbore", "--out", "@in/d"},
       [](const fs::path& in) {
         write(in / "c.json", kCase);
         fs::create_directories(in / "d");
       },
       {"--out", "is a folder, not a file"}, Out::none},
      {"ShrinkOutEmpty", {"shrink", "@in/c.json", "--kernel", "moller_trumbore", "--out", ""}, file("c.json", kCase),
       {"--out", "must not be empty"}, Out::none},
      {"ShrinkOutUnderAFile", {"shrink", "@in/c.json", "--kernel", "moller_trumbore", "--out", "@out/x.json"},
       file("c.json", kCase), {"--out", "is not a folder"}, Out::file},

      // --- scene flags
      {"SceneMeshTrianglesBillion", scene_args({"scene", "--mesh", "sphere:1000000000"}), no_setup,
       {"--mesh", "at most 16000000"}, Out::folder, true},
      {"SceneMeshTrianglesAboveLimit", scene_args({"scene", "--mesh", "icosphere:16000001"}), no_setup,
       {"--mesh", "at most 16000000"}, Out::folder, true},
      {"SceneRaysHuge", {"scene", "--mesh", "sphere:100", "--rays", "10000000001", "--out", "@out"}, no_setup,
       {"--rays", "at most 10000000000"}, Out::folder, true},
      {"SceneThreadsMillion", {"scene", "--mesh", "sphere:100", "--threads", "1000000", "--out", "@out"}, no_setup,
       {"--threads", "at most 256"}},
      {"SceneMaxSavedHuge", {"scene", "--mesh", "sphere:100", "--max-saved", "100000000", "--out", "@out"}, no_setup,
       {"--max-saved", "at most 10000"}},
      {"SceneShardOutOfRange", {"scene", "--mesh", "sphere:100", "--shard", "5/2", "--out", "@out"}, no_setup,
       {"--shard", "not below the count"}},
      {"SceneShiftOverflowsFloat", scene_args({"scene", "--mesh", "sphere:100", "--shift", "1e39,0,0"}), no_setup,
       {"--shift", "outside the float range"}},
      {"SceneShiftInf", scene_args({"scene", "--mesh", "sphere:100", "--shift", "0,inf,0"}), no_setup,
       {"--shift", "'inf' is not a finite number"}},
      {"SceneRadiusNaN", scene_args({"scene", "--mesh", "sphere:100", "--radius", "nan"}), no_setup,
       {"--radius", "'nan' is not a finite number"}},
      {"SceneRadiusOverflowsFloat", scene_args({"scene", "--mesh", "sphere:100", "--radius", "1e39"}), no_setup,
       {"--radius", "outside the float range"}},
      {"SceneInteriorOverflowsFloat", scene_args({"scene", "--mesh", "sphere:100", "--interior", "1e39,0,0"}), no_setup,
       {"--interior", "outside the float range"}},
      {"SceneOutIsAFile", scene_args({"scene", "--mesh", "sphere:100"}), no_setup, {"--out", "exists and is not a folder"},
       Out::file},
      {"SceneOutUnderAFile", {"scene", "--mesh", "sphere:100", "--out", "@out/sub"}, no_setup, {"--out", "is not a folder"},
       Out::file},
      {"SceneOutEmpty", {"scene", "--mesh", "sphere:100", "--out", ""}, no_setup, {"--out", "must not be empty"}, Out::none},
      {"SceneSeedNegative", {"scene", "--mesh", "sphere:100", "--seed", "-1", "--out", "@out"}, no_setup,
       {"--seed", "not a non-negative integer"}},
      {"SceneUnknownKernelFlag", {"scene", "--mesh", "sphere:100", "--kernels", "watertight,nosuch", "--out", "@out"}, no_setup,
       {"--kernels", "unknown name 'nosuch'"}},
      {"SceneMeshUnknownKind", scene_args({"scene", "--mesh", "cube:10"}), no_setup, {"--interior", "required for a mesh file"}},
      {"SceneMeshZeroTriangles", scene_args({"scene", "--mesh", "sphere:0"}), no_setup, {"--mesh", "at least 1"}},
      {"SceneShiftTwoNumbers", scene_args({"scene", "--mesh", "sphere:100", "--shift", "1,2"}), no_setup,
       {"--shift", "expected three numbers"}},
      {"SceneUnknownTraversal", {"scene", "--mesh", "sphere:100", "--traversals", "fast", "--out", "@out"}, no_setup,
       {"--traversals", "unknown traversal 'fast'"}},
      {"SceneGateNotInRun", {"scene", "--mesh", "sphere:100", "--kernels", "watertight", "--gate", "watertight+nosuch", "--out",
                             "@out"},
       no_setup, {"--gate", "'watertight+nosuch' is not a kernel+traversal of this run"}},

      // --- scene files
      {"SceneFileMissing", scene_args({"scene", "@in/nosuch.json"}), no_setup, {"nosuch.json", "cannot open file"}},
      {"SceneFileIsAFolder", scene_args({"scene", "@in/s"}),
       [](const fs::path& in) { fs::create_directories(in / "s"); }, {"s", "is a folder, not a file"}},
      {"SceneFileTruncated", scene_args({"scene", "@in/s.json"}), file("s.json", std::string(kScene).substr(0, 60)),
       {"s.json", "not valid JSON"}},
      {"SceneFileHugeSparse", scene_args({"scene", "@in/s.json"}),
       [](const fs::path& in) {
         write(in / "s.json", "{");
         fs::resize_file(in / "s.json", 3ull << 30);
       },
       {"s.json", "more than the 268435456"}, Out::folder, true},
      {"SceneFileTrianglesBillion", scene_args({"scene", "@in/s.json"}),
       file("s.json", scene_with("/geometry/triangles", "1000000000")),
       {"s.json", "'geometry.triangles'", "at most 16000000"}, Out::folder, true},
      {"SceneFileRaysHuge", scene_args({"scene", "@in/s.json"}),
       file("s.json", scene_with("/effects/0/rays", "1e300")), {"s.json", "'effects[0].rays'", "non-negative integer"}},
      {"SceneFileRaysAboveLimit", {"scene", "@in/s.json", "--out", "@out"},
       file("s.json", scene_with("/effects/0/rays", "10000000001")), {"s.json", "'effects[0].rays'", "at most 10000000000"},
       Out::folder, true},
      {"SceneFileRandomOriginsHuge", scene_args({"scene", "@in/s.json"}),
       file("s.json", scene_with("/effects/0/origin", "{\"random\": 1000000000}")),
       {"s.json", "'effects[0].origin.random'", "at most 4096"}},
      {"SceneFileRadiusNaNString", scene_args({"scene", "@in/s.json"}), file("s.json", scene_with("/geometry/radius", "\"nan\"")),
       {"s.json", "'geometry.radius'", "finite"}},
      {"SceneFileShiftOverflowsFloat", scene_args({"scene", "@in/s.json"}),
       file("s.json", scene_with("/geometry/shift", "[\"0x1p+200\", 0, 0]")),
       {"s.json", "'geometry.shift'", "outside the float range"}},
      {"SceneFileScaleOverflowsFloat", scene_args({"scene", "@in/s.json"}),
       file("s.json", scene_with("/geometry/scale", "1e300")), {"s.json", "'geometry.scale'", "outside the float range"}},
      {"SceneFileCenterOverflowsFloat", scene_args({"scene", "@in/s.json"}),
       file("s.json", scene_with("/geometry/center", "[1e39, 0, 0]")), {"s.json", "'geometry.center'", "outside the float range"}},
      {"SceneFileOriginOverflowsFloat", scene_args({"scene", "@in/s.json"}),
       file("s.json", scene_with("/effects/0/origin", "[1e39, 0, 0]")), {"s.json", "'effects[0].origin'", "outside the float range"}},
      {"SceneFileKernelsWrongType", scene_args({"scene", "@in/s.json"}), file("s.json", scene_with("/kernels", "7")),
       {"s.json", "'kernels'", "expected \"all\""}},
      {"SceneFileMeshIsAFolder", scene_args({"scene", "@in/s.json"}),
       [](const fs::path& in) {
         write(in / "s.json", scene_of_mesh("m.off"));
         fs::create_directories(in / "m.off");
       },
       {"s.json", "'geometry.path'", "is a folder, not a mesh file"}},
      {"SceneFileMeshUnsupportedExtension", scene_args({"scene", "@in/s.json"}),
       [](const fs::path& in) {
         write(in / "s.json", scene_of_mesh("m.stl"));
         write(in / "m.stl", "solid x\nendsolid x\n");
       },
       {"s.json", "'geometry.path'", "unsupported extension '.stl'"}},

      // --- verify
      {"VerifyCases1e18", verify_args({"--cases", "1000000000000000000"}), no_setup, {"--cases", "at most 100000000"},
       Out::folder, true},
      {"VerifyRaysHuge", verify_args({"--rays", "1000000000000"}), no_setup, {"--rays", "at most 100000000"}, Out::folder, true},
      {"VerifyLeakRaysHuge", verify_args({"--leak-rays", "100000000000"}), no_setup, {"--leak-rays", "at most 10000000000"},
       Out::folder, true},
      {"VerifySeedOverflow", verify_args({"--seed", "18446744073709551616"}), no_setup, {"--seed", "too large"}},
      {"VerifyThreadsMillion", verify_args({"--threads", "1000000"}), no_setup, {"--threads", "at most 256"}},
      {"VerifyExhaustiveUnknown", verify_args({"--exhaustive", "huge"}), no_setup, {"--exhaustive", "'huge'"}},
      {"VerifyOutIsAFile", {"verify", "--cases", "1", "--out", "@out"}, no_setup, {"--out", "exists and is not a folder"},
       Out::file},
      {"VerifyOutIsAnotherCommandsFolder", {"verify", "--cases", "1", "--out", "@in/campaign"},
       file("campaign/report.json", "{\"keep\": true}\n"), {"--out", "no claims.json", "replaced as a whole"}, Out::none},
      {"VerifyOutIsTheRoot", {"verify", "--cases", "1", "--out", "/"}, no_setup, {"--out", "folder of its own"}, Out::none},

      // --- paper-table
      {"PaperTableRaysHuge", {"paper-table", "--rays", "10000000001", "--out", "@out"}, no_setup,
       {"--rays", "at most 10000000000"}, Out::folder, true},
      {"PaperTableRaysZero", {"paper-table", "--rays", "0", "--out", "@out"}, no_setup, {"--rays", "at least 1"}},
      {"PaperTableSeedFraction", {"paper-table", "--seed", "1.5", "--out", "@out"}, no_setup, {"--seed", "'1.5'"}},
      {"PaperTableThreadsMillion", {"paper-table", "--threads", "1000000", "--out", "@out"}, no_setup, {"--threads", "at most 256"}},
      {"PaperTableOutIsAFile", {"paper-table", "--rays", "1", "--out", "@out"}, no_setup, {"--out", "exists and is not a folder"},
       Out::file},
      {"PaperTableOutEmpty", {"paper-table", "--rays", "1", "--out", ""}, no_setup, {"--out", "must not be empty"}, Out::none},

      // --- bench
      {"BenchCasesHuge", {"bench", "--cases", "10000000", "--out", "@out"}, no_setup, {"--cases", "at most 100000"}, Out::folder, true},
      {"BenchRaysHuge", {"bench", "--rays", "100000000", "--out", "@out"}, no_setup, {"--rays", "at most 10000000"}, Out::folder, true},
      {"BenchRepetitionsHuge", {"bench", "--repetitions", "1000000", "--out", "@out"}, no_setup, {"--repetitions", "at most 1000"}},
      {"BenchMinTimeInf", {"bench", "--min-time", "inf", "--out", "@out"}, no_setup, {"--min-time", "'inf'"}},
      {"BenchOutUnderAFile", {"bench", "--out", "@out/sub"}, no_setup, {"--out", "is not a folder"}, Out::file},

  };
}

}  // namespace wtcheck::testing
