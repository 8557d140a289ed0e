// Strict parsing of command-line values; each failure throws InputError naming the flag.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "campaign/results.h"
#include "generators/generator.h"
#include "kernels/registry.h"

namespace wtcheck::cli {

// "a,b,c" -> {"a", "b", "c"} (empty items kept, so that they are reported as unknown).
std::vector<std::string> split_list(const std::string& text);

// A positive (or, with allow_zero, non-negative) decimal integer no larger than `max`.
std::uint64_t parse_count(const std::string& flag, const std::string& text, std::uint64_t max,
                          bool allow_zero = false);
// A comma-separated list of registered names, "all" (built-ins and plugins) or "all@TAG"
// (the built-ins under a flag set).
std::vector<const KernelInfo*> parse_kernels(const std::string& flag, const std::string& text);
// "I/N" with 0 <= I < N <= 1,000,000: the I-th of N disjoint slices (`--shard`).
struct Shard {
  std::uint64_t index = 0, count = 1;
};
Shard parse_shard(const std::string& flag, const std::string& text);
// `all` or `paper` (`--premise`): which failures a gate counts.
GatePremise parse_gate_premise(const std::string& flag, const std::string& text);
std::vector<const GeneratorInfo*> parse_generators(const std::string& flag, const std::string& text);

// An output folder, checked before any work so that a run cannot fail only when it comes
// to write: not empty, no existing file where a folder must be, and the folder (or the
// nearest ancestor that exists) one this process may write in. Creates nothing.
std::filesystem::path check_out_folder(const std::string& flag, const std::string& value);
// The same for a folder the command replaces as a whole (verify, merge): it must also name
// a folder of its own (not ".", "..", "/"), and an existing one must be empty or hold
// `marker` (the file the command writes there), so that no one else's folder is replaced.
std::filesystem::path check_replaced_folder(const std::string& flag, const std::string& value, const char* marker);
// An output file (shrink --out): not empty, not an existing folder, its folder writable.
void check_out_file(const std::string& flag, const std::string& value);

}  // namespace wtcheck::cli
