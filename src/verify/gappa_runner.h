// Runs the Gappa scripts kept in src/verify/gappa/ (embedded in the binary at build
// time) and reports which are proved.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wtcheck {

struct GappaRun {
  std::string script;  // file name, e.g. "shear_bound.g"
  bool ran = false;    // gappa was found and started
  bool proved = false; // gappa exited 0
  std::string log;     // file under the output folder
};

// The gappa program: $WTCHECK_GAPPA, else the one found at configure time, else "gappa".
std::string gappa_program();

// Writes each script to out/gappa/ and runs gappa on it there.
std::vector<GappaRun> run_gappa_scripts(const std::filesystem::path& out);

}  // namespace wtcheck
