// A progress line on a terminal: "\rLABEL: done/total cases (P%)", at most four times a
// second and once at the end; nothing when standard error is not a terminal.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace wtcheck::cli {

// Safe to call from several threads at once.
std::function<void(std::uint64_t done, std::uint64_t total)> terminal_progress(std::string label);

}  // namespace wtcheck::cli
