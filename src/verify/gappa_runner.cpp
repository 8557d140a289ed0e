#include "verify/gappa_runner.h"

#include <cstdlib>
#include <utility>

#include "io/atomic_file.h"
#include "wtcheck/gappa_scripts.h"

namespace wtcheck {

std::string gappa_program() {
  if (const char* env = std::getenv("WTCHECK_GAPPA"); env && *env) return env;
  return kGappaProgram[0] ? kGappaProgram : "gappa";
}

std::vector<GappaRun> run_gappa_scripts(const std::filesystem::path& out) {
  std::vector<GappaRun> runs;
  const std::filesystem::path dir = out / "gappa";
  for (const auto& [name, text] : kGappaScripts) {
    if (!*name) continue;  // no scripts in the tree
    GappaRun r;
    r.script = name;
    r.log = "gappa/" + std::string(name) + ".log";
    write_file_atomic(dir / name, text);
    // The script's path and the log's are ours (no user text reaches the shell).
    const std::string cmd = "\"" + gappa_program() + "\" \"" + (dir / name).string() + "\" > \"" + (out / r.log).string() +
                            "\" 2>&1";
    const int rc = std::system(cmd.c_str());
    r.ran = rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) != 127;
    r.proved = r.ran && WEXITSTATUS(rc) == 0;
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace wtcheck
