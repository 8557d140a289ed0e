#include "verify/gappa_runner.h"

#include <cstdlib>
#include <utility>

#include "io/atomic_file.h"
#include "wtcheck/gappa_scripts.h"

namespace wtcheck {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q.append(c == '\'' ? "'\\''" : std::string(1, c));
  return q.append("'");
}

}  // namespace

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
    r.log = std::string("gappa/").append(name).append(".log");
    write_file_atomic(dir / name, text);
    // Every argument single-quoted for the shell (the output folder is the user's).
    // append(), not operator+: GCC 12 warns spuriously (-Wrestrict) on the chained form.
    std::string cmd = quoted(gappa_program());
    cmd.append(" ").append(quoted((dir / name).string())).append(" > ").append(quoted((out / r.log).string()));
    cmd.append(" 2>&1");
    const int rc = std::system(cmd.c_str());
    r.ran = rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) != 127;
    r.proved = r.ran && WEXITSTATUS(rc) == 0;
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace wtcheck
