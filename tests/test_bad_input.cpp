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
#include "mesh_files/mesh_files.h"
#include "report_docs.h"
#include "bad_input_rows.h"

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

std::vector<Row> rows() {
  std::vector<Row> all = command_rows();
  for (Row& r : file_rows()) all.push_back(std::move(r));
  return all;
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

}  // namespace wtcheck::testing
