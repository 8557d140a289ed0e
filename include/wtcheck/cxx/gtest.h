// GoogleTest assertions over wtcheck's campaign (include/wtcheck/cxx/gate.h):
//   EXPECT_NO_CRACKS(my_kernel_v1(), "shared_edges", 20000);
// fails, with the counts and the folder of saved failing cases, when the kernel has a
// false negative or a crack against the exact oracle. Replay a saved case with
// `wtcheck replay --plugin my_kernel.so FILE.json`.
#pragma once

#include <gtest/gtest.h>

#include "wtcheck/cxx/gate.h"

namespace wtcheck::testing {

inline ::testing::AssertionResult no_cracks(const char* kernel_expr, const char* generator_expr, const char*,
                                            const wtcheck_kernel* kernel, const std::string& generator,
                                            std::uint64_t cases) {
  const GateResult r = run_gate(kernel, generator, cases);
  if (r.passed()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << kernel_expr << " on " << generator_expr << ": " << r.message;
}

}  // namespace wtcheck::testing

#define EXPECT_NO_CRACKS(kernel, generator, cases) \
  EXPECT_PRED_FORMAT3(::wtcheck::testing::no_cracks, kernel, generator, cases)
#define ASSERT_NO_CRACKS(kernel, generator, cases) \
  ASSERT_PRED_FORMAT3(::wtcheck::testing::no_cracks, kernel, generator, cases)
