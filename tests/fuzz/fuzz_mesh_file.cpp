// Parser target: mesh files through CGAL's polygon-soup readers (src/mesh_files/mesh_files.h).
// The reader takes a path, so the input is written to a file of this process, named by
// what the input looks like (.ply for "ply...", .off when "OFF" is in its first line, else
// .obj). Reading must return a mesh or an error message and never crash or throw; a mesh
// read is then premise-checked (CGAL PMP), which must not crash or throw either.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "fuzz_finding.h"
#include "mesh_files/mesh_files.h"

namespace {

namespace fs = std::filesystem;

const char* extension_for(std::string_view text) {
  if (text.substr(0, 3) == "ply") return ".ply";
  if (text.substr(0, text.find('\n')).find("OFF") != std::string_view::npos) return ".off";
  return ".obj";
}

// A folder of this process, removed at exit.
const fs::path& scratch_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("wtcheck-fuzz-mesh-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(scratch_dir(), ec);
    });
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wtcheck;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const fs::path file = scratch_dir() / (std::string("input") + extension_for(text));
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(text.data(), std::streamsize(text.size()));
  fuzz::expect_only_input_errors("mesh_file", [&] {
    const MeshFileResult r = read_mesh_file(file, 100'000);
    if (r.mesh) (void)check_closed_mesh(*r.mesh);
  });
  fs::remove(file);
  return 0;
}
