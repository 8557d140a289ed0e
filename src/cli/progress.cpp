#include "cli/progress.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <memory>

#include <fmt/format.h>

namespace wtcheck::cli {

std::function<void(std::uint64_t, std::uint64_t)> terminal_progress(std::string label) {
  if (!::isatty(STDERR_FILENO)) return [](std::uint64_t, std::uint64_t) {};
  auto last = std::make_shared<std::atomic<long long>>(0);
  return [last, label = std::move(label)](std::uint64_t done, std::uint64_t total) {
    const long long now =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
    long long prev = last->load();
    if (done < total && (now - prev < 250 || !last->compare_exchange_strong(prev, now))) return;
    std::cerr << fmt::format("\r{}: {}/{} cases ({:.0f}%)", label, done, total, 100.0 * double(done) / double(total))
              << (done == total ? "\n" : "") << std::flush;
  };
}

}  // namespace wtcheck::cli
