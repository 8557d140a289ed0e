// `wtcheck shrink CASE.json --kernel K`: a minimal case that fails the same way.
#include <iostream>

#include <fmt/format.h>

#include "judge/judge.h"
#include "campaign/shrink.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "io/atomic_file.h"
#include "io/case_io.h"
#include "io/input_error.h"

namespace wtcheck::cli {
namespace {

struct ShrinkOptions {
  std::string file, kernel, out, verdict;
  bool out_given = false;  // --out "" is an error, not the default
};

int run(const ShrinkOptions& o) {
  const KernelInfo* k = find_kernel(o.kernel);
  if (!k) throw InputError("--kernel", "", "unknown name '" + o.kernel + "'; valid: " + kernel_names());
  std::optional<int> wanted;
  if (!o.verdict.empty()) {
    wanted = failure_kind_from_name(o.verdict);
    if (!wanted) throw InputError("--verdict", "", "unknown failure kind '" + o.verdict + "'");
  }
  // Default: beside the input, its ".json" suffix (if any) replaced by ".min.json".
  std::string out = o.out;
  if (!o.out_given) {
    const bool json_suffix = o.file.size() >= 5 && o.file.compare(o.file.size() - 5, 5, ".json") == 0;
    out = (json_suffix ? o.file.substr(0, o.file.size() - 5) : o.file) + ".min.json";
  }
  check_out_file("--out", out);  // before the work, not when it comes to write
  const Case c = load_case(o.file);
  const FailureMask failed = judge_case(*k, c).failures;
  int kind = -1;
  for (int i = 0; i < kFailureKinds && kind < 0; ++i)
    if (((failed >> i) & 1u) && (!wanted || *wanted == i)) kind = i;
  if (kind < 0)
    throw InputError(o.file, "", fmt::format("the case does not fail{} with kernel {}",
                                             wanted ? " as " + o.verdict : "", o.kernel));
  ShrinkStats st;
  Case small = shrink_case(c, *k, kind, st);
  small.generator = c.generator;
  small.seed = c.seed;
  small.index = c.index;
  write_file_atomic(out, case_to_json(small).dump(2) + "\n");
  fmt::print("{} on {}: {} triangle(s) -> {}, significant bits {} -> {}, {} evaluations\nwrote {}\n",
             failure_kind_name(kind), o.kernel, st.triangles_before, st.triangles_after, st.bits_before,
             st.bits_after, st.evaluations, out);
  return 0;
}

}  // namespace

void add_shrink_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ShrinkOptions>();
  auto* s = app.add_subcommand("shrink", "shrink a failing case to a minimal one that fails the same way");
  s->add_option("case", opts->file, "case file (wtcheck-case/1)")->required();
  s->add_option("--kernel", opts->kernel, "the kernel that fails")->required();
  auto* out = s->add_option("--out", opts->out, "output file (default: CASE.min.json)");
  s->add_option("--verdict", opts->verdict, "failure kind to keep (default: the first one the case shows)");
  s->callback([opts, out, &action] {
    opts->out_given = out->count() > 0;
    action = [opts] { return run(*opts); };
  });
}

}  // namespace wtcheck::cli
