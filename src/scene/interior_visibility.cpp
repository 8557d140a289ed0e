#include "scene/interior_visibility.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "generators/rng.h"

namespace wtcheck {
namespace {

constexpr std::uint64_t kChunk = 4096;

Vec3f direction(std::uint64_t seed, std::uint64_t i) {
  Rng r = case_rng(seed, "interior_visibility", i);
  for (;;) {
    const double x = r.uniform(-1, 1), y = r.uniform(-1, 1), z = r.uniform(-1, 1);
    const double l2 = x * x + y * y + z * z;
    if (l2 > 1e-4 && l2 <= 1.0) {
      const double l = std::sqrt(l2);
      return Vec3f(float(x / l), float(y / l), float(z / l));
    }
  }
}

}  // namespace

std::vector<SceneRow> run_interior_visibility(const VisibilityConfig& cfg) {
  using Clock = std::chrono::steady_clock;
  const std::size_t nc = cfg.tracers.size();
  const unsigned threads = std::max(1u, cfg.threads);
  std::vector<std::vector<SceneRow>> per_thread(threads, std::vector<SceneRow>(nc));
  std::atomic<std::uint64_t> next{0};
  auto worker = [&](unsigned tid) {
    std::vector<Ray> rays;
    for (;;) {
      const std::uint64_t first = next.fetch_add(kChunk);
      if (first >= cfg.rays) break;
      const std::uint64_t n = std::min(kChunk, cfg.rays - first);
      rays.resize(n);
      for (std::uint64_t i = 0; i < n; ++i) rays[i] = Ray{cfg.origin, direction(cfg.seed, first + i), 0.0f, INFINITY};
      // Every configuration traces the same rays, one after the other, timed alone.
      for (std::size_t c = 0; c < nc; ++c) {
        SceneRow& row = per_thread[tid][c];
        KernelStats ks;
        TraversalStats ts;
        const auto t0 = Clock::now();
        for (const Ray& ray : rays)
          if (!cfg.tracers[c]->trace(ray, ts, ks)) ++row.leaks;
        row.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
        row.rays += n;
        row.box_tests += ts.box_tests;
        row.triangle_tests += ts.triangle_tests;
        row.fallbacks += ks.fallbacks;
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  std::vector<SceneRow> rows(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    rows[c].kernel = cfg.tracers[c]->kernel();
    rows[c].traversal = cfg.tracers[c]->traversal();
    rows[c].counted = cfg.tracers[c]->counts_tests();
    rows[c].effect = "interior_visibility";
    for (const auto& pt : per_thread) {
      rows[c].rays += pt[c].rays;
      rows[c].leaks += pt[c].leaks;
      rows[c].box_tests += pt[c].box_tests;
      rows[c].triangle_tests += pt[c].triangle_tests;
      rows[c].fallbacks += pt[c].fallbacks;
      rows[c].seconds += pt[c].seconds;
    }
  }
  return rows;
}

}  // namespace wtcheck
