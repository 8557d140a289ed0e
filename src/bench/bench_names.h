// The names of `wtcheck bench`'s benchmarks, as they appear in bench.json (`run_name`)
// and as cost.md looks them up.
#pragma once

#include <string>
#include <string_view>

namespace wtcheck::bench {

// Time per pair of one kernel on one generator's cases.
inline std::string kernel_bench_name(std::string_view kernel, std::string_view generator) {
  std::string s = "kernel/";
  s.append(kernel).append("/").append(generator);
  return s;
}
// The same through the batch path the campaign times (Kernel::intersect_batch with the
// cases' columns: the lane screens, then the per-triangle test where they do not reject).
inline std::string kernel_batch_bench_name(std::string_view kernel, std::string_view generator) {
  std::string s = "kernel_batch/";
  s.append(kernel).append("/").append(generator);
  return s;
}
// The exact oracle (oracle::classify) and the CGAL baseline on the same pairs.
inline std::string oracle_bench_name(std::string_view generator) {
  std::string s = "oracle/";
  s.append(generator);
  return s;
}
inline std::string cgal_bench_name(std::string_view generator) {
  std::string s = "cgal_do_intersect/";
  s.append(generator);
  return s;
}
// Rays per second of one tracer ("<kernel>+<traversal>") on one sphere.
inline std::string trace_bench_name(std::string_view tracer, std::string_view sphere) {
  std::string s = "trace/";
  s.append(tracer).append("/").append(sphere);
  return s;
}

}  // namespace wtcheck::bench
