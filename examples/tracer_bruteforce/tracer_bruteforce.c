/* A user's ray caster through the wtcheck tracer ABI (include/wtcheck/tracer.h): no
 * acceleration structure, every triangle tested with the example watertight kernel, the
 * nearest hit kept. Slow (linear in the triangle count) and watertight: on a closed mesh
 * no ray from inside can pass between two triangles. */
#include <stdlib.h>

#include "../plugin_watertight/watertight_kernel.h"
#include "wtcheck/tracer.h"

typedef struct {
  const wtcheck_mesh *mesh;
} scene;

static void *build(const wtcheck_mesh *mesh, const char **error) {
  scene *s = malloc(sizeof *s);
  if (!s) {
    *error = "out of memory";
    return NULL;
  }
  s->mesh = mesh; /* valid until destroy */
  return s;
}

/* The example kernel on triangle `tri` of the mesh; fills `out` on a hit. */
static int test(const wtcheck_mesh *m, const wtcheck_ray *r, uint32_t tri, wtcheck_trace_hit *out) {
  const uint32_t *ix = m->indices + 3 * (size_t)tri;
  wtcheck_hit h;
  if (!watertight_intersect(r, m->vertices + 3 * (size_t)ix[0], m->vertices + 3 * (size_t)ix[1],
                            m->vertices + 3 * (size_t)ix[2], &h))
    return 0;
  out->triangle = tri;
  out->t = h.t;
  out->u = h.u;
  out->v = h.v;
  return 1;
}

static void closest(const void *opaque, const wtcheck_ray *rays, size_t count, wtcheck_trace_hit *hits) {
  const wtcheck_mesh *m = ((const scene *)opaque)->mesh;
  for (size_t i = 0; i < count; ++i) {
    wtcheck_ray r = rays[i];
    hits[i].triangle = WTCHECK_TRACE_MISS;
    for (uint32_t t = 0; t < m->triangle_count; ++t)
      if (test(m, &r, t, &hits[i])) r.tfar = hits[i].t; /* nearer hits only from now on */
  }
}

static size_t all_hits(const void *opaque, const wtcheck_ray *ray, wtcheck_trace_hit *hits, size_t capacity) {
  const wtcheck_mesh *m = ((const scene *)opaque)->mesh;
  size_t n = 0;
  wtcheck_trace_hit h;
  for (uint32_t t = 0; t < m->triangle_count; ++t)
    if (test(m, ray, t, &h)) {
      if (n < capacity) hits[n] = h;
      ++n;
    }
  return n;
}

static void destroy(void *s) { free(s); }

static const wtcheck_tracer tracer = {WTCHECK_TRACER_ABI_VERSION, "bruteforce_watertight",
                                      "examples/tracer_bruteforce (the example watertight kernel, no BVH)", 0u,
                                      build, closest, all_hits, destroy};

const wtcheck_tracer *wtcheck_tracer_v1(void) { return &tracer; }
