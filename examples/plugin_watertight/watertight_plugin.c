/* A user's own watertight kernel, written from Woop, Benthin and Wald, "Watertight
 * Ray/Triangle Intersection" (JCGT 2013), Section 3 and Appendix A, as a wtcheck plugin in
 * plain C. examples/consumer gates it with EXPECT_NO_CRACKS. */
#include "watertight_kernel.h"

static const wtcheck_kernel kernel = {WTCHECK_PLUGIN_ABI_VERSION, "my_watertight", watertight_intersect};

const wtcheck_kernel *wtcheck_kernel_v1(void) { return &kernel; }
