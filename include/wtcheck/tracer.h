/* wtcheck tracer ABI, version 1: a user's whole ray caster (an acceleration structure and
 * a kernel behind one call) in a shared object.
 *
 * Build a shared object that exports `wtcheck_tracer_v1` and run it with
 * `wtcheck scene --tracer PATH.so --kernels tracer:NAME ...`; its rows are named
 * tracer:NAME+native. The harness builds the scene once, then calls `closest` (and
 * `all_hits`) on the built scene from several threads at once: both must be safe to call
 * concurrently on one scene (read-only after `build`). `build` and `destroy` are called
 * from one thread, once each. See docs/tracers.md. */
#ifndef WTCHECK_TRACER_H
#define WTCHECK_TRACER_H

#include <stddef.h>
#include <stdint.h>

#include "wtcheck/ray.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WTCHECK_TRACER_ABI_VERSION 1

/* An indexed triangle mesh: vertex i is (vertices[3i], vertices[3i+1], vertices[3i+2]),
 * triangle j is (indices[3j], indices[3j+1], indices[3j+2]), wound counter-clockwise seen
 * from outside (its front face). The arrays stay valid until `destroy`. */
typedef struct {
  const float *vertices;
  uint32_t vertex_count;
  const uint32_t *indices;
  uint32_t triangle_count;
} wtcheck_mesh;

/* `triangle` indexes the mesh's triangles; WTCHECK_TRACE_MISS for no hit. The hit point is
 * (1-u-v) a + u b + v c at org + t dir. */
#define WTCHECK_TRACE_MISS 0xFFFFFFFFu
typedef struct { uint32_t triangle; float t; float u; float v; } wtcheck_trace_hit;

/* What the tracer promises. */
#define WTCHECK_TRACER_CULLS_BACKFACES 1u /* hits front faces only */
#define WTCHECK_TRACER_DOUBLE 2u          /* computes in double (informational) */

typedef struct wtcheck_tracer {
  int abi_version;     /* WTCHECK_TRACER_ABI_VERSION */
  const char *name;    /* letters, digits, '_', '-', '.'; the tracer is tracer:NAME */
  const char *library; /* what it wraps and its version, e.g. "Embree 3.13.5"; may be NULL */
  unsigned flags;      /* WTCHECK_TRACER_* */
  /* Builds the scene; NULL on failure, with *error set to a message (static storage). */
  void *(*build)(const wtcheck_mesh *mesh, const char **error);
  /* The closest hit of each of `count` rays in (tnear, tfar). */
  void (*closest)(const void *scene, const wtcheck_ray *rays, size_t count, wtcheck_trace_hit *hits);
  /* Every hit in (tnear, tfar), in any order: writes at most `capacity` of them and returns
   * how many there are. May be NULL when the tracer cannot. */
  size_t (*all_hits)(const void *scene, const wtcheck_ray *ray, wtcheck_trace_hit *hits, size_t capacity);
  void (*destroy)(void *scene);
} wtcheck_tracer;

/* The one symbol a tracer exports; abi_version must be WTCHECK_TRACER_ABI_VERSION. */
const wtcheck_tracer *wtcheck_tracer_v1(void);

#ifdef __cplusplus
}
#endif

#endif /* WTCHECK_TRACER_H */
