// Bad input, everywhere (docs/bad_input.md): every flag and every file format fed
// malformed, truncated, huge, NaN/Inf-laden or wrong-version input exits 2 with a message
// naming the file (or flag) and what is wrong, and leaves everything as it was: each row
// runs in a folder holding a sentinel output and its inputs, and the whole folder must be
// byte for byte the same afterwards (no output, no *.partial or temporary file). Rows about
// sizes (a mesh claiming a billion faces, --cases 1e18) run under `ulimit -v` of about 2 GB,
// so a regression that allocates what the input claims fails instead of swapping.
//
// The row names are the test names in docs/bad_input.md (BadInput.Rows/<name>).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "oracle/mesh_files.h"
#include "report_docs.h"

namespace wtcheck::testing {
namespace {

using nlohmann::json;

// Memory limit of the size rows, in KiB for `ulimit -v` (a normal run takes 100-300 MB).
// AddressSanitizer reserves terabytes of address space for its shadow memory, so under it
// the same bound is its own resident-memory limit instead (the process dies above it).
constexpr const char* kMemoryLimitKiB = "2000000";
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderAsan = true;
#else
constexpr bool kUnderAsan = false;
#endif
// Every row is refused at once; a regression that runs what the input asks for (10^18
// cases) is killed after this many seconds and fails, instead of hanging the suite.
constexpr const char* kRowTimeoutSeconds = "60";

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

// Every file under `dir` (recursively): its content, or for large (sparse) files its size.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (e.is_directory()) {
      files[rel + "/"] = "";
    } else if (e.is_regular_file()) {
      files[rel] = e.file_size() > (1u << 20) ? "size " + std::to_string(e.file_size()) : read_file(e.path());
    }
  }
  return files;
}

// What differs between two snapshots, one line per path ("" when nothing does).
std::string changes(const std::map<std::string, std::string>& before, const std::map<std::string, std::string>& after) {
  std::string out;
  for (const auto& [path, content] : after) {
    const auto it = before.find(path);
    if (it == before.end()) out.append("  added: ").append(path).append("\n");
    else if (it->second != content) out.append("  changed: ").append(path).append("\n");
  }
  for (const auto& [path, content] : before)
    if (!after.count(path)) out.append("  removed: ").append(path).append("\n");
  return out;
}

// A binary PLY body helper: little-endian values appended to a string.
template <class T>
void put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

const char* kCase = R"({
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

const char* kScene = R"({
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

const char* kTetVertices = "1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n";
const char* kTetFaces = "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";
const char* kPlyHeader3 =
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
enum class Out { folder, file, none };

struct Row {
  const char* name;
  // "@out" is replaced by the output path, "@in/" by the inputs' folder, "@fix/" by the
  // shared fixtures (fixtures()).
  std::vector<std::string> args;
  std::function<void(const fs::path& in)> setup;  // writes the inputs under in/
  std::vector<std::string> message;                                     // each must be in stderr
  Out out = Out::folder;
  bool memory_limited = false;
};

void PrintTo(const Row& r, std::ostream* os) { *os << r.name; }

// Shared by the rows that need them, made on first use: a real campaign report with saved
// failures (camp/) and a partial one (part/).
const fs::path& fixtures();

const auto no_setup = [](const fs::path&) {};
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

std::vector<Row> rows() {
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

      // --- mesh files (through `scene --mesh FILE`)
      {"MeshOffBillionFacesTruncated", mesh_args("m.off"),
       file("m.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
       {"m.off", "too many faces", "1000000000"}, Out::folder, true},
      {"MeshOffBillionVertices", mesh_args("m.off"), file("m.off", "OFF\n1000000000 1 0\n0 0 0\n"),
       {"m.off", "too many vertices", "1000000000"}, Out::folder, true},
      {"MeshOffHeaderBeyondFileSize", mesh_args("m.off"), file("m.off", "OFF\n4000000 4000000 0\n0 0 0\n"),
       {"m.off", "truncated", "4000000 vertices"}, Out::folder, true},
      {"MeshOffFaceCountHuge", mesh_args("m.off"),
       file("m.off", "OFF\n4 1 0\n" + std::string(kTetVertices) + "4000000000 0 1 2\n"),
       {"m.off", "face 0", "its size"}, Out::folder, true},
      {"MeshOffFaceCountNegative", mesh_args("m.off"), file("m.off", "OFF\n4 1 0\n" + std::string(kTetVertices) + "-1 0 1 2\n"),
       {"m.off", "face 0"}, Out::folder, true},
      {"MeshOffBinaryFaceCountHuge", mesh_args("m.off"),
       file("m.off", [] {
         std::string s = "OFF BINARY\n";
         const auto be = [&s](std::uint32_t v) {
           for (int k = 3; k >= 0; --k) s.push_back(char((v >> (8 * k)) & 0xffu));
         };
         be(3), be(1), be(0);
         for (int i = 0; i < 9; ++i) be(0);
         be(2000000000u);
         be(0);
         return s;
       }()),
       {"m.off", "BINARY", "binary OFF is not read"}, Out::folder, true},
      {"MeshOffTruncatedVertices", mesh_args("m.off"), file("m.off", "OFF\n4 1 0\n1 1 1\n1 -1 -1\n"),
       {"m.off", "truncated", "2 of the 4 vertices"}},
      {"MeshOffNaNVertex", mesh_args("m.off"), file("m.off", "OFF\n4 4 0\nnan 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n" + std::string(kTetFaces)),
       {"m.off", "vertex 0"}},
      {"MeshOffWrongMagic", mesh_args("m.off"), file("m.off", "FFO\n4 4 0\n"), {"m.off", "the header 'FFO'"}},
      // What crashed CGAL 5.5's OFF reader (tests/fuzz/regressions/mesh_file/): a comment right
      // after the keyword (its header reader takes the comment's digits as 624,748,347
      // vertices and allocates for them), a signed count, a COFF vertex line that is not
      // numbers (a heap overflow in scan_color), a negative face size or index (cast from
      // double to size_t), a colour index and an out-of-range colour.
      {"MeshCoffVertexNotNumbers", mesh_args("m.off"), file("m.off", "COFF\n1 0 0\nx\n"),
       {"m.off", "vertex 0", "'x' is not a finite number"}},
      {"MeshOffCommentOnHeaderLine", mesh_args("m.off"), file("m.off", "OFF#624748347\n-00 0 0\n90 "),
       {"m.off", "line 1", "a comment on the header line"}},
      {"MeshOffSignedCount", mesh_args("m.off"), file("m.off", "OFF\n-0 0 0\n"), {"m.off", "line 2", "digits only"}},
      {"MeshOffNegativeIndex", mesh_args("m.off"), file("m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
       {"m.off", "face 0", "index 1 is not a vertex"}},
      {"MeshCoffColourIndex", mesh_args("m.off"), file("m.off", "COFF\n4 4 0\n1 1 1 7\n1 -1 -1\n-1 1 -1\n-1 -1 1\n" + std::string(kTetFaces)),
       {"m.off", "vertex 0", "1 colour entries"}},
      {"MeshCoffColourOutOfRange", mesh_args("m.off"),
       file("m.off", "COFF\n4 4 0\n1 1 1 0.5 2.5 0\n1 -1 -1\n-1 1 -1\n-1 -1 1\n" + std::string(kTetFaces)),
       {"m.off", "vertex 0", "outside [0, 1]"}},
      {"MeshPlyBillionFaces", mesh_args("m.ply"),
       file("m.ply", std::string(kPlyHeader3) + "element face 1000000000\nproperty list uchar int vertex_indices\nend_header\n"
                                                "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
       {"m.ply", "too many faces", "1000000000"}, Out::folder, true},
      {"MeshPlyVertexElementWithoutProperties", mesh_args("m.ply"),
       file("m.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000\nend_header\n"),
       {"m.ply", "element vertex has no property x"}, Out::folder, true},
      {"MeshPlyListLengthHugeAscii", mesh_args("m.ply"),
       file("m.ply", std::string(kPlyHeader3) + "element face 1\nproperty list uint int vertex_indices\nend_header\n"
                                                "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"),
       {"m.ply", "vertex_indices", "a list of 4000000000 entries"}, Out::folder, true},
      {"MeshPlyListLengthHugeBinary", mesh_args("m.ply"), file("m.ply", binary_ply("uint", 4000000000u)),
       {"m.ply", "vertex_indices", "a list of 4000000000 entries"}, Out::folder, true},
      {"MeshPlyListLengthNegativeBinary", mesh_args("m.ply"), file("m.ply", binary_ply("char", 0xffu)),
       {"m.ply", "vertex_indices", "negative length"}, Out::folder, true},
      {"MeshPlyListLengthOverflowsItsType", mesh_args("m.ply"),
       file("m.ply", std::string(kPlyHeader3) + "element face 1\nproperty list char int vertex_indices\nend_header\n"
                                                "0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n"),
       {"m.ply", "list length '200'"}, Out::folder, true},
      {"MeshPlyTokensMisaligned", mesh_args("m.ply"),
       file("m.ply", std::string(kPlyHeader3) + "element face 1\nproperty list uint int vertex_indices\nend_header\n"
                                                "0 0 0\n1 0 0\n0 1-4000000000\n3 0 1 2\n"),
       {"m.ply", "'1-4000000000' is not a decimal number"}, Out::folder, true},
      {"MeshPlyIntegerCoordinates", mesh_args("m.ply"),
       file("m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty int x\nproperty float y\nproperty float z\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
       {"m.ply", "property x must be float or double"}},
      {"MeshPlyColourNotUchar", mesh_args("m.ply"),
       file("m.ply", std::string(kPlyHeader3) + "property uchar red\nproperty float green\nproperty uchar g\n"
                                                "property uchar blue\nelement face 0\nend_header\n"),
       {"m.ply", "property green must be uchar"}},
      {"MeshPlyPropertyBeforeElement", mesh_args("m.ply"), file("m.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
       {"m.ply", "a property before any element"}},
      {"MeshPlyTruncatedBody", mesh_args("m.ply"),
       file("m.ply", std::string(kPlyHeader3) + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0"),
       {"m.ply", "truncated"}},
      {"MeshPlyNoEndHeader", mesh_args("m.ply"), file("m.ply", std::string(kPlyHeader3)), {"m.ply", "no end_header"}},
      {"MeshPlyWrongFormat", mesh_args("m.ply"), file("m.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"),
       {"m.ply", "unknown format"}},
      {"MeshObjNonFiniteVertex", mesh_args("m.obj"),
       file("m.obj", "v 1e39 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n"),
       {"m.obj", "vertex 0 is not finite in float"}},
      {"MeshObjMissingVertex", mesh_args("m.obj"), file("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
       {"m.obj", "not a readable"}},
      {"MeshNotClosed", mesh_args("m.off"), file("m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
       {"m.off", "fails the closed-mesh premise", "not closed"}},
      {"MeshIsAFolder", mesh_args("m.obj"), [](const fs::path& in) { fs::create_directories(in / "m.obj"); },
       {"m.obj", "is a folder, not a mesh file"}},
      {"MeshUnsupportedExtension", mesh_args("m.stl"), file("m.stl", "solid x\nendsolid x\n"),
       {"m.stl", "unsupported extension"}},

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

      // --- report (campaign and scene reports, paper-table.json, claims.json)
      {"ReportCountAbove2p53", {"report", "@in/r"},
       report_dir("report.json", [] {
         json j = campaign_doc({"watertight"}, {"fans"}, {"watertight"}, [](const std::string&, const std::string&) {
           return RowCounts{};
         });
         j["results"][0]["false_negatives"] = 18446744073709551615ull;
         j["results"][0]["cracks"] = 1;
         return j.dump();
       }()),
       {"r/report.json", "'results[0].false_negatives'", "too large"}, Out::none},
      {"ReportPremiseUnknown", {"report", "@in/r"},
       report_dir("report.json", [] {
         json j = campaign_doc({"watertight"}, {"fans"}, {"watertight"}, [](const std::string&, const std::string&) {
           return RowCounts{};
         });
         j["gate"]["premise"] = "float";
         return j.dump();
       }()),
       {"r/report.json", "'gate.premise'", "\"paper\""}, Out::none},
      {"ReportOutsidePremiseAboveTotal", {"report", "@in/r"},
       report_dir("report.json", [] {
         json j = campaign_doc({"watertight"}, {"fans"}, {"watertight"}, [](const std::string&, const std::string&) {
           return RowCounts{};
         });
         j["results"][0]["false_negatives_outside_premise"] = 1;  // of 0 false negatives
         return j.dump();
       }()),
       {"r/report.json", "'results[0].false_negatives_outside_premise'", "larger than false_negatives"}, Out::none},
      {"ReportJsonIsAFolder", {"report", "@in/r"},
       [](const fs::path& in) { fs::create_directories(in / "r" / "report.json"); },
       {"r/report.json", "is a folder, not a file"}, Out::none},
      {"ReportJsonHugeSparse", {"report", "@in/r"},
       [](const fs::path& in) {
         write(in / "r" / "report.json", "{");
         fs::resize_file(in / "r" / "report.json", 1ull << 32);
       },
       {"r/report.json", "more than the 268435456"}, Out::none, true},
      {"ReportNaNLiteral", {"report", "@in/r"},
       report_dir("report.json", "{\"format\": \"wtcheck-report/1\", \"wall_seconds\": NaN}"), {"r/report.json", "not valid JSON"},
       Out::none},
      {"ReportNumberOverflowingDouble", {"report", "@in/r"},
       report_dir("report.json", "{\"format\": \"wtcheck-report/1\", \"wall_seconds\": 1e400}"), {"r/report.json", "not valid JSON"},
       Out::none},
      {"ReportDeeplyNestedFormat", {"report", "@in/r"},
       report_dir("report.json", "{\"format\": " + std::string(100000, '[') + std::string(100000, ']') + "}"),
       {"r/report.json", "'format'", "got an array"}, Out::none, true},
      {"ReportSceneReportWrongVersion", {"report", "@in/r"},
       report_dir("report.json", [] {
         json j = scene_doc("s", {{"watertight", "standard"}}, {});
         j["format"] = "wtcheck-scene-report/2";
         return j.dump();
       }()),
       {"r/report.json", "'format'", "wtcheck-scene-report/2"}, Out::none},
      {"ReportPaperTableTruncated", {"report", "@in/r"}, report_dir("paper-table.json", "{\"format\": \"wtcheck-paper-table/1\","),
       {"r/paper-table.json", "not valid JSON"}, Out::none},
      {"ReportPaperTableWrongVersion", {"report", "@in/r"},
       report_dir("paper-table.json", "{\"format\": \"wtcheck-paper-table/2\", \"rays_per_cell\": 1, \"seed\": 1, \"cells\": []}"),
       {"r/paper-table.json", "'format'", "wtcheck-paper-table/2"}, Out::none},
      {"ReportPaperTableNegativeLeaks", {"report", "@in/r"},
       report_dir("paper-table.json",
                  "{\"format\": \"wtcheck-paper-table/1\", \"rays_per_cell\": 1, \"seed\": 1, \"cells\": [{\"cell\": \"c\", "
                  "\"triangles\": 1, \"shift\": 0, \"rows\": [{\"kernel\": \"k\", \"traversal\": \"t\", \"rays\": 1, "
                  "\"leaks\": -1, \"rays_per_second\": 1}]}]}"),
       {"r/paper-table.json", "'cells[0].rows[0].leaks'", "non-negative integer"}, Out::none},
      {"ReportClaimsWrongVersion", {"report", "@in/r"},
       report_dir("claims.json", [] {
         json j = claims_doc({{"a", "holds"}}, true);
         j["format"] = "wtcheck-claims/0";
         return j.dump();
       }()),
       {"r/claims.json", "'format'", "wtcheck-claims/0"}, Out::none},
      {"ReportClaimsWrongType", {"report", "@in/r"},
       report_dir("claims.json", [] {
         json j = claims_doc({{"a", "holds"}}, true);
         j["claims"][0]["kernel_depends"] = "yes";
         return j.dump();
       }()),
       {"r/claims.json", "'claims[0].kernel_depends'", "true or false"}, Out::none},
      {"ReportOutEmpty", {"report", "@in/r", "--out", ""},
       report_dir("claims.json", claims_doc({{"a", "holds"}}, true).dump()), {"--out", "must not be empty"}, Out::none},
      {"ReportOutUnderAFile", {"report", "@in/r", "--out", "@out/sub"},
       report_dir("claims.json", claims_doc({{"a", "holds"}}, true).dump()), {"--out", "is not a folder"}, Out::file},

      // --- merge
      {"MergeCaseFileOutsideTheReport", {"merge", "@in/s/report.json", "--out", "@out"},
       edited_report("s", "camp", [](json& j) { j["failures"][0]["file"] = "../../outside.json"; }),
       {"s/report.json", "'failures[0].file'", "not a relative path inside"}},
      {"MergeAbsoluteCaseFile", {"merge", "@in/s/report.json", "--out", "@out"},
       edited_report("s", "camp", [](json& j) { j["failures"][0]["shrunk_file"] = "/etc/passwd"; }),
       {"s/report.json", "'failures[0].shrunk_file'", "not a relative path inside"}},
      {"MergeMaxFailuresAboveLimit", {"merge", "@in/s/report.json", "--out", "@out"},
       edited_report("s", "camp", [](json& j) { j["max_failures"] = 4294967297ull; }),
       {"s/report.json", "'max_failures'", "at most 100000"}},
      {"MergeCountAbove2p53", {"merge", "@in/s/report.json", "--out", "@out"},
       edited_report("s", "camp", [](json& j) { j["results"][0]["cracks"] = 18446744073709551615ull; }),
       {"s/report.json", "'results[0].cracks'", "too large"}},
      {"MergeCasesAboveLimit", {"merge", "@in/s/report.json", "--out", "@out"},
       edited_report("s", "camp", [](json& j) { j["cases_per_generator"] = 1000000000000000000ull; }),
       {"s/report.json", "'cases_per_generator'", "too large"}},
      {"MergeShardIndexNotBelowCount", {"merge", "@in/s/report.json", "--out", "@out"},
       edited_report("s", "camp", [](json& j) { j["shard"]["index"] = 3; }), {"s/report.json", "'shard'"}},
      {"MergeFormatNotAString", {"merge", "@in/s/report.json", "--out", "@out"},
       file("s/report.json", "{\"format\": 7}"), {"s/report.json", "'format'", "expected a string"}},
      {"MergeWrongVersion", {"merge", "@in/s/report.json", "--out", "@out"},
       edited_report("s", "camp", [](json& j) { j["format"] = "wtcheck-report/2"; }), {"s/report.json", "'format'", "wtcheck-report/2"}},
      {"MergeInputIsAFolder", {"merge", "@in/s", "--out", "@out"},
       [](const fs::path& in) { fs::create_directories(in / "s"); }, {"s", "is a folder, not a file"}},
      {"MergeInputHugeSparse", {"merge", "@in/s.json", "--out", "@out"},
       [](const fs::path& in) {
         write(in / "s.json", "{");
         fs::resize_file(in / "s.json", 1ull << 33);
       },
       {"s.json", "more than the 268435456"}, Out::folder, true},
      {"MergeOutIsTheRoot", {"merge", "@fix/camp/report.json", "--out", "/"}, no_setup, {"--out", "folder of its own"}, Out::none},
      {"MergeOutIsDotDot", {"merge", "@fix/camp/report.json", "--out", ".."}, no_setup, {"--out", "folder of its own"}, Out::none},
      {"MergeOutIsAnotherCommandsFolder", {"merge", "@fix/camp/report.json", "--out", "@in/v"},
       file("v/claims.json", "{}\n"), {"--out", "no report.json", "replaced as a whole"}, Out::none},
      {"MergeOutIsAFile", {"merge", "@fix/camp/report.json", "--out", "@out"}, no_setup, {"--out", "exists and is not a folder"},
       Out::file},

      // --- plugins
      {"PluginIsAFolder", {"kernels", "--plugin", "@in/p.so"},
       [](const fs::path& in) { fs::create_directories(in / "p.so"); }, {"p.so", "is a folder"}, Out::none},
      {"PluginIsADevice", {"kernels", "--plugin", "/dev/zero"}, no_setup, {"/dev/zero", "not a regular file"}, Out::none},
      {"PluginEmptyFile", {"campaign", "--plugin", "@in/p.so", "--cases", "1", "--out", "@out"}, file("p.so", ""),
       {"p.so", "cannot load the plugin"}},
      {"PluginTruncatedElf", {"campaign", "--plugin", "@in/p.so", "--cases", "1", "--out", "@out"},
       [](const fs::path& in) { write(in / "p.so", read_file("/bin/sh").substr(0, 200)); },
       {"p.so", "cannot load the plugin"}},
  };
}

fs::path g_fixtures;  // made by fixtures(), removed with the suite

// The binary in `dir`, under a time limit and optionally `ulimit -v`; `env` prefixes it.
RunResult run_bin(const fs::path& dir, const std::vector<std::string>& args, bool limited, const std::string& env = "") {
  std::string shell = "exec \"$0\" \"$@\"";
  if (limited && kUnderAsan)
    shell = std::string("export ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=")
                .append(std::to_string(std::stoul(kMemoryLimitKiB) / 1000))
                .append("\" && ")
                .append(shell);
  else if (limited)
    shell = std::string("ulimit -v ").append(kMemoryLimitKiB).append(" && ").append(shell);
  std::string cmd = "cd ";
  cmd.append(shell_quote(dir.string())).append(" && ").append(env).append(" timeout -k 5 ").append(kRowTimeoutSeconds);
  cmd.append(" sh -c ").append(shell_quote(shell)).append(" ").append(shell_quote(WTCHECK_BIN));
  for (const std::string& a : args) cmd.append(" ").append(shell_quote(a));
  // Outside `dir`: the rows compare the whole folder before and after.
  const std::string base = (fs::temp_directory_path() / ("wtcheck_bad_input_" + std::to_string(::getpid()))).string();
  cmd.append(" </dev/null >").append(shell_quote(base + ".out")).append(" 2>").append(shell_quote(base + ".err"));
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(base + ".out");
  r.err = read_file(base + ".err");
  fs::remove(base + ".out");
  fs::remove(base + ".err");
  return r;
}

const fs::path& fixtures() {
  if (g_fixtures.empty()) {
    const fs::path dir = fs::temp_directory_path() / ("wtcheck_bad_input_fixtures_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const RunResult c = run_bin(dir, {"campaign", "--kernels", "moller_trumbore", "--generators", "fans", "--cases", "200",
                                      "--threads", "1", "--out", "camp"},
                                false);
    EXPECT_EQ(c.code, 0) << c.err;
    const RunResult p = run_bin(dir, {"campaign", "--kernels", "watertight", "--generators", "random", "--cases", "1000",
                                      "--threads", "1", "--gate", "watertight", "--out", "part"},
                                false, "WTCHECK_TEST_INTERRUPT_AFTER_CHUNKS=1");
    EXPECT_EQ(p.code, 130) << p.err;
    g_fixtures = dir;
  }
  return g_fixtures;
}

class BadInput : public CliFixture, public ::testing::WithParamInterface<Row> {
 public:
  static void TearDownTestSuite() {
    std::error_code ec;
    if (!g_fixtures.empty()) fs::remove_all(g_fixtures, ec);
  }

 protected:
  RunResult run_row(const std::vector<std::string>& args, bool limited) { return run_bin(dir(), args, limited); }
};

TEST_P(BadInput, Rows) {
  const Row& row = GetParam();
  const fs::path in = dir() / "in", out = dir() / "out";
  fs::create_directories(in);
  row.setup(in);
  switch (row.out) {
    case Out::folder:  // what an earlier run left
      write(out / "report.json", "{\"sentinel\": \"report\"}\n");
      write(out / "report.md", "sentinel markdown\n");
      write(out / "claims.json", "{\"sentinel\": \"claims\"}\n");
      write(out / "failures" / "k" / "v" / "case.json", "{\"sentinel\": \"case\"}\n");
      break;
    case Out::file:
      write(out, "sentinel file\n");
      break;
    case Out::none:
      break;
  }
  std::vector<std::string> args;
  for (std::string a : row.args) {
    if (a.rfind("@out", 0) == 0) a = out.string() + a.substr(4);
    else if (a.rfind("@in", 0) == 0) a = in.string() + a.substr(3);
    else if (a.rfind("@fix", 0) == 0) a = fixtures().string() + a.substr(4);
    args.push_back(a);
  }
  const auto before = snapshot(dir());
  const RunResult r = run_row(args, row.memory_limited);
  std::string cmd = "wtcheck";
  for (const std::string& a : args) cmd.append(" ").append(a.size() > 200 ? a.substr(0, 200) + "..." : a);
  const std::string what = cmd + "\nexit " + std::to_string(r.code) + "\n--- stderr:\n" + r.err.substr(0, 2000);
  EXPECT_EQ(r.code, 2) << what;
  for (const std::string& m : row.message) EXPECT_TRUE(contains(r.err, m)) << "'" << m << "' not in\n" << what;
  // A designed message, not an exception's text: "wtcheck: FILE: field 'F': what".
  EXPECT_EQ(r.err.rfind("wtcheck: ", 0), 0u) << what;
  EXPECT_FALSE(contains(r.err, "wtcheck: error:")) << what;
  EXPECT_LT(r.err.size(), 2000u) << "the message should be short\n" << what;
  // Earlier output, the inputs and everything else in the folder: exactly as before.
  const std::string changed = changes(before, snapshot(dir()));
  EXPECT_TRUE(changed.empty()) << "the folder changed:\n" << changed << what;
}

INSTANTIATE_TEST_SUITE_P(All, BadInput, ::testing::ValuesIn(rows()),
                         [](const ::testing::TestParamInfo<Row>& i) { return std::string(i.param.name); });

// ---------------------------------------------------------------------------------------
// Bounded, not refused: the largest counts the flags allow run in bounded memory (they
// cost time, not memory). Run under the same memory limit, stopped early.

class BadInputBounds : public CliFixture {
 protected:
  RunResult limited(const std::vector<std::string>& args, const std::string& env = "") {
    return run_bin(dir(), args, true, env);
  }
};

TEST_F(BadInputBounds, CampaignAtTheCaseLimitRunsInBoundedMemory) {
  // 10^12 cases per generator: chunks of 128, so memory does not grow with it. Stopped by
  // the test hook after the first chunk, with a partial report.
  const RunResult r = limited({"campaign", "--cases", "1000000000000", "--kernels", "watertight", "--generators", "random",
                               "--threads", "1", "--out", "c"},
                              "WTCHECK_TEST_INTERRUPT_AFTER_CHUNKS=1");
  ASSERT_EQ(r.code, 130) << r.err;
  const json rep = json::parse(read_file(dir() / "c" / "report.json"));
  EXPECT_EQ(rep["cases_per_generator"], 1000000000000ull);
  EXPECT_EQ(rep["partial"], true);
  const std::uint64_t done = rep["generators"][0]["cases"];
  EXPECT_GE(done, 128u);  // a chunk or two, of 128 cases each
  EXPECT_EQ(done % 128, 0u);
}

TEST_F(BadInputBounds, SceneAtTheRayLimitRunsInBoundedMemory) {
  // 10^10 rays per effect, of which this shard traces 10^4: nothing is sized by the total.
  const RunResult r = limited({"scene", "--mesh", "sphere:200", "--rays", "10000000000", "--shard", "0/1000000",
                               "--kernels", "watertight", "--traversals", "standard", "--threads", "1", "--out", "s"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json rep = json::parse(read_file(dir() / "s" / "report.json"));
  ASSERT_EQ(rep["results"].size(), 1u);
  EXPECT_EQ(rep["results"][0]["rays"], 10000);
}

// ---------------------------------------------------------------------------------------
// An output folder this process may not write in is refused before any work. (Root may
// write anywhere: then only the file-in-the-way half applies, covered by the rows above.)

TEST_F(BadInputBounds, UnwritableOutFolderIsRefusedBeforeAnyWork) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permissions do not stop root";
  const fs::path ro = dir() / "ro";
  fs::create_directories(ro);
  ::chmod(ro.c_str(), 0555);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"campaign", "--cases", "10", "--out", (ro / "c").string()},
        std::vector<std::string>{"scene", "--mesh", "sphere:100", "--rays", "10", "--out", (ro / "s").string()},
        std::vector<std::string>{"verify", "--cases", "1", "--out", (ro / "v").string()},
        std::vector<std::string>{"paper-table", "--rays", "1", "--out", (ro / "p").string()},
        std::vector<std::string>{"bench", "--out", (ro / "b").string()}}) {
    const RunResult r = run(args);
    EXPECT_EQ(r.code, 2) << args[0] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "--out") && contains(r.err, "cannot write in")) << r.err;
  }
  ::chmod(ro.c_str(), 0755);
  EXPECT_TRUE(fs::is_empty(ro));
}

// ---------------------------------------------------------------------------------------
// The checks in front of CGAL's readers refuse only what is wrong: valid ASCII OFF (comments,
// no final newline, colours, normals), PLY (ASCII, both binary byte orders) and OBJ
// files read as before.

TEST(MeshFileChecks, ValidFilesStillRead) {
  const fs::path d = fs::temp_directory_path() / ("wtcheck_mesh_checks_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const auto expect = [&](const std::string& name, const std::string& text, std::size_t vertices, std::size_t faces) {
    write(d / name, text);
    const MeshFileResult r = read_mesh_file(d / name);
    ASSERT_TRUE(r.mesh.has_value()) << name << ": " << r.error;
    EXPECT_EQ(r.mesh->vertices.size(), vertices) << name;
    EXPECT_EQ(r.mesh->faces.size(), faces) << name;
  };
  expect("plain.off", "OFF\n4 4 6\n" + std::string(kTetVertices) + kTetFaces, 4, 4);
  expect("comments.off", "# made by hand\nOFF\n# counts\n4 4 0\n1 1 1 # a vertex\n1 -1 -1\n\n-1 1 -1\n-1 -1 1\n"
                         "3 0 1 2\n3 0 3 1\n# last two\n3 0 2 3\n3 1 3 2",  // no final newline
         4, 4);
  expect("colours.off", "COFF\n4 4 0\n1 1 1 255 0 0 255\n1 -1 -1 0 255 0 255\n-1 1 -1 0 0 255 255\n-1 -1 1 9 9 9 255\n"
                        "3 0 1 2 1 0 0\n3 0 3 1\n3 0 2 3\n3 1 3 2\n",
         4, 4);
  expect("normals.off", "NOFF\n4 3 0\n1 1 1 0 0 1\n1 -1 -1 0 0 1\n-1 1 -1 0 0 1\n-1 -1 1 0 0 1\n4 0 1 2 3\n3 0 3 1\n3 0 2 3\n",
         4, 4);
  const std::string ply_faces = "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  expect("ascii.ply",
         "ply\nformat ascii 1.0\ncomment hand made\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n" +
             ply_faces + "1 1 1 255 0 0\n1 -1 -1 0 255 0\n-1 1 -1 0 0 255\n-1 -1 1 1 1 1\n" + kTetFaces,
         4, 4);
  for (const bool big : {false, true}) {
    std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                    "element face 4\nproperty list uchar uint vertex_indices\nelement extra 2\nproperty short s\n"
                    "end_header\n";
    const auto raw = [&s, big](const void* p, std::size_t n) {
      const char* c = static_cast<const char*>(p);
      for (std::size_t k = 0; k < n; ++k) s.push_back(c[big ? n - 1 - k : k]);
    };
    for (double x : {1., 1., 1., 1., -1., -1., -1., 1., -1., -1., -1., 1.}) raw(&x, 8);
    for (const auto& f : {std::array<std::uint32_t, 3>{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}) {
      const std::uint8_t n = 3;
      raw(&n, 1);
      for (std::uint32_t i : f) raw(&i, 4);
    }
    for (std::int16_t e : {std::int16_t(-7), std::int16_t(7)}) raw(&e, 2);
    expect(big ? "big.ply" : "little.ply", s, 4, 4);
  }
  expect("quads.obj", "# a cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n",
         8, 12);
  // The limit applies to the header's claim, before reading.
  write(d / "capped.off", "OFF\n4 4 0\n" + std::string(kTetVertices) + kTetFaces);
  const MeshFileResult capped = read_mesh_file(d / "capped.off", 3);
  EXPECT_FALSE(capped.mesh.has_value());
  EXPECT_TRUE(contains(capped.error, "too many faces")) << capped.error;
  fs::remove_all(d);
}

}  // namespace
}  // namespace wtcheck::testing
