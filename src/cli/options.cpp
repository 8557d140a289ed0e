#include "cli/options.h"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cstring>

#include <unistd.h>

#include "adapters/threejs.h"
#include "io/input_error.h"
#include "kernels/command_kernel.h"

namespace wtcheck::cli {
std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : text) {
    if (ch == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

namespace {

template <class Info, class Find, class All>
std::vector<const Info*> parse_names(const std::string& flag, const std::string& text, Find find,
                                     All all, const std::string& valid) {
  std::vector<const Info*> out;
  if (text == "all") {
    for (const Info& i : all()) out.push_back(&i);
    return out;
  }
  for (const std::string& name : split_list(text)) {
    const Info* i = find(name);
    if (!i) throw InputError(flag, "", "unknown name " + quote_input(name) + "; valid: all, " + valid);
    if (std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  }
  return out;
}

}  // namespace

std::uint64_t parse_count(const std::string& flag, const std::string& text, std::uint64_t max,
                          bool allow_zero) {
  std::uint64_t v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec == std::errc::invalid_argument || ptr != e || text[0] == '-' ||
      text[0] == '+')
    throw InputError(flag, "", quote_input(text) + " is not a non-negative integer");
  if (ec == std::errc::result_out_of_range || v > max)
    throw InputError(flag, "", quote_input(text) + " is too large (at most " + std::to_string(max) + ")");
  if (v == 0 && !allow_zero) throw InputError(flag, "", "must be at least 1");
  return v;
}

std::vector<const KernelInfo*> parse_kernels(const std::string& flag, const std::string& text) {
  // "all" is the built-ins and the loaded plugins; "all@TAG" the built-ins under flag set TAG;
  // either may be mixed with names ("all,all@fma").
  std::vector<const KernelInfo*> out;
  const auto add = [&out](const KernelInfo* k) {
    if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  };
  for (const std::string& name : split_list(text)) {
    if (name == "all") {
      for (const KernelInfo* k : default_kernels()) add(k);
    } else if (name.starts_with("all@")) {
      const auto v = variant_kernels(std::string_view(name).substr(4));
      if (v.empty()) {
        std::string tags;
        for (const FlagVariant& f : flag_variants()) tags += (tags.empty() ? "all@" : ", all@") + std::string(f.tag);
        throw InputError(flag, "", "unknown flag set in " + quote_input(name) + "; valid: " + tags);
      }
      for (const KernelInfo* k : v) add(k);
    } else if (const KernelInfo* k = find_kernel(name)) {
      add(k);
#ifdef WTCHECK_HAVE_THREEJS_ADAPTER
    } else if (name == kThreejsRayKernel) {
      // three.js pair by pair: its program starts when a command first names it.
      add(&register_named_command_kernel(name, *threejs_command(), 30));
#endif
    } else {
      throw InputError(flag, "", "unknown name " + quote_input(name) + "; valid: all, all@fma, all@fastmath, " + kernel_names());
    }
  }
  return out;
}

std::vector<const GeneratorInfo*> parse_generators(const std::string& flag, const std::string& text) {
  return parse_names<GeneratorInfo>(flag, text, find_generator, all_generators, generator_names());
}

namespace {

namespace fs = std::filesystem;

// The nearest part of `p` (p itself or an ancestor) that exists, checked to be a folder
// this process may create entries in.
void check_writable_ancestor(const std::string& flag, const fs::path& p) {
  fs::path a = fs::absolute(p).lexically_normal();
  std::error_code ec;
  while (!fs::exists(fs::symlink_status(a, ec)) && a.has_relative_path()) a = a.parent_path();
  if (!fs::is_directory(a, ec)) throw InputError(flag, "", quote_input(a.string()) + " is not a folder");
  if (::access(a.c_str(), W_OK | X_OK) != 0)
    throw InputError(flag, "", "cannot write in " + quote_input(a.string()) + ": " + std::strerror(errno));
}

}  // namespace

fs::path check_out_folder(const std::string& flag, const std::string& value) {
  if (value.empty()) throw InputError(flag, "", "must not be empty");
  const fs::path p(value);
  std::error_code ec;
  if (fs::exists(p, ec) && !fs::is_directory(p, ec))
    throw InputError(flag, "", quote_input(value) + " exists and is not a folder");
  check_writable_ancestor(flag, p);
  return p;
}

fs::path check_replaced_folder(const std::string& flag, const std::string& value, const char* marker) {
  if (value.empty()) throw InputError(flag, "", "must not be empty");
  fs::path p = fs::path(value).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "DIR/" names DIR
  if (p.empty() || p == "." || p.filename() == ".." || p == p.root_path())
    throw InputError(flag, "", quote_input(value) + " must name a folder of its own (it is replaced as a whole)");
  check_out_folder(flag, value);
  std::error_code ec;
  if (fs::is_directory(p, ec) && !fs::is_empty(p, ec) && !fs::exists(p / marker, ec))
    throw InputError(flag, "", quote_input(value) + " is a folder with other files and no " + marker +
                                   ": it is replaced as a whole, so name a new or empty folder");
  return p;
}

void check_out_file(const std::string& flag, const std::string& value) {
  if (value.empty()) throw InputError(flag, "", "must not be empty");
  std::error_code ec;
  if (fs::is_directory(value, ec)) throw InputError(flag, "", quote_input(value) + " is a folder, not a file");
  const fs::path parent = fs::path(value).parent_path();
  check_writable_ancestor(flag, parent.empty() ? fs::path(".") : parent);
}

Shard parse_shard(const std::string& flag, const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw InputError(flag, "", "expected I/N (for example 0/4), got " + quote_input(text));
  Shard s;
  s.count = parse_count(flag, text.substr(slash + 1), 1'000'000);
  s.index = parse_count(flag, text.substr(0, slash), UINT64_MAX, true);
  if (s.index >= s.count)
    throw InputError(flag, "", "shard index " + std::to_string(s.index) + " is not below the count " + std::to_string(s.count) +
                                   " (shards are numbered from 0)");
  return s;
}

GatePremise parse_gate_premise(const std::string& flag, const std::string& text) {
  const std::optional<GatePremise> p = gate_premise_from(text);
  if (!p) throw InputError(flag, "", "expected all or paper, got " + quote_input(text));
  return *p;
}

}  // namespace wtcheck::cli
