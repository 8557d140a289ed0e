/* wtcheck plugin ABI, version 1: a user's own ray/triangle kernel in a shared object.
 *
 * Build a shared object that exports `wtcheck_kernel_v1` and run it with
 * `wtcheck campaign --plugin PATH.so --kernels plugin:NAME --gate plugin:NAME`.
 * The harness calls `intersect` once per ray/triangle pair, from several threads at
 * once: it must be reentrant. See docs/plugins.md. */
#ifndef WTCHECK_PLUGIN_H
#define WTCHECK_PLUGIN_H

#include "wtcheck/ray.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WTCHECK_PLUGIN_ABI_VERSION 1

/* A hit at distance t; the hit point is (1-u-v) a + u b + v c. */
typedef struct { float t; float u; float v; } wtcheck_hit;

/* Returns 1 on a hit (and fills `hit`), 0 on a miss. */
typedef int (*wtcheck_intersect_fn)(const wtcheck_ray *ray, const float a[3], const float b[3], const float c[3],
                                    wtcheck_hit *hit);

typedef struct { int abi_version; const char *name; wtcheck_intersect_fn intersect; } wtcheck_kernel;

/* The one symbol a plugin exports; abi_version must be WTCHECK_PLUGIN_ABI_VERSION. */
const wtcheck_kernel *wtcheck_kernel_v1(void);

#ifdef __cplusplus
}
#endif

#endif /* WTCHECK_PLUGIN_H */
