/* Tracers that misbehave on purpose, one per WTCHECK_TRACER_KIND, for tests/test_tracer.cpp:
 *  1 a culling tracer that never hits (declares WTCHECK_TRACER_CULLS_BACKFACES)
 *  2 invalid answers: ray i gets an index out of range, a NaN t, a t beyond tfar, a t at
 *    tnear, in turn
 *  3 build fails with a message
 *  4 wrong abi_version            5 closest is NULL
 *  6 a name with a space          7 wtcheck_tracer_v1 returns NULL
 *  8 flags with an undefined bit */
#include <math.h>
#include <stddef.h>

#include "wtcheck/tracer.h"

static int token __attribute__((unused));

static void *build(const wtcheck_mesh *mesh, const char **error) {
  (void)mesh;
#if WTCHECK_TRACER_KIND == 3
  *error = "this tracer refuses every mesh";
  return NULL;
#else
  (void)error;
  return &token;
#endif
}

__attribute__((unused)) static void closest(const void *scene, const wtcheck_ray *rays, size_t count, wtcheck_trace_hit *hits) {
  (void)scene;
  for (size_t i = 0; i < count; ++i) {
    hits[i].triangle = WTCHECK_TRACE_MISS;
    hits[i].t = hits[i].u = hits[i].v = 0.0f;
#if WTCHECK_TRACER_KIND == 2
    /* Which ray this is cannot be known from the batch alone; the direction's bits pick. */
    switch ((unsigned)(fabsf(rays[i].dir[0]) * 1024.0f) % 4u) {
      case 0: hits[i].triangle = 0x7fffffffu, hits[i].t = 1.0f; break;
      case 1: hits[i].triangle = 0, hits[i].t = NAN; break;
      case 2: hits[i].triangle = 0, hits[i].t = INFINITY; break;
      default: hits[i].triangle = 0, hits[i].t = rays[i].tnear; break;
    }
#else
    (void)rays;
#endif
  }
}

static void destroy(void *scene) { (void)scene; }

#if WTCHECK_TRACER_KIND == 1
#define FLAGS WTCHECK_TRACER_CULLS_BACKFACES
#elif WTCHECK_TRACER_KIND == 8
#define FLAGS 0x100u
#else
#define FLAGS 0u
#endif
#if WTCHECK_TRACER_KIND == 4
#define VERSION 2
#else
#define VERSION WTCHECK_TRACER_ABI_VERSION
#endif
#if WTCHECK_TRACER_KIND == 6
#define NAME "bad name"
#else
#define NAME "test_tracer_" WTCHECK_TRACER_KIND_NAME
#endif
#if WTCHECK_TRACER_KIND == 5
#define CLOSEST NULL
#else
#define CLOSEST closest
#endif

__attribute__((unused)) static const wtcheck_tracer tracer = {VERSION, NAME, "tests/plugins/test_tracers.c", FLAGS, build, CLOSEST, NULL, destroy};

const wtcheck_tracer *wtcheck_tracer_v1(void) {
#if WTCHECK_TRACER_KIND == 7
  return NULL;
#else
  return &tracer;
#endif
}
