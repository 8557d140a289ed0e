// The bad-input rows about mesh files, reports (campaign, scene, paper-table, claims),
// merge and plugins.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bad_input_rows.h"
#include "cli_fixture.h"
#include "report_docs.h"

namespace wtcheck::testing {

using nlohmann::json;

std::vector<Row> file_rows() {
  return {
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

}  // namespace wtcheck::testing
