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

static void vertex(const wtcheck_mesh *m, uint32_t tri, int k, float out[3]) {
  const float *p = m->vertices + 3 * (size_t)m->indices[3 * (size_t)tri + k];
  out[0] = p[0], out[1] = p[1], out[2] = p[2];
}

static void closest(const void *opaque, const wtcheck_ray *rays, size_t count, wtcheck_trace_hit *hits) {
  const wtcheck_mesh *m = ((const scene *)opaque)->mesh;
  for (size_t i = 0; i < count; ++i) {
    wtcheck_ray r = rays[i];
    hits[i].triangle = WTCHECK_TRACE_MISS;
    for (uint32_t t = 0; t < m->triangle_count; ++t) {
      float a[3], b[3], c[3];
      vertex(m, t, 0, a);
      vertex(m, t, 1, b);
      vertex(m, t, 2, c);
      wtcheck_hit h;
      if (!watertight_intersect(&r, a, b, c, &h)) continue;
      /* Nearer hits only from now on. */
      r.tfar = h.t;
      hits[i].triangle = t;
      hits[i].t = h.t;
      hits[i].u = h.u;
      hits[i].v = h.v;
    }
  }
}

static size_t all_hits(const void *opaque, const wtcheck_ray *ray, wtcheck_trace_hit *hits, size_t capacity) {
  const wtcheck_mesh *m = ((const scene *)opaque)->mesh;
  size_t n = 0;
  for (uint32_t t = 0; t < m->triangle_count; ++t) {
    float a[3], b[3], c[3];
    vertex(m, t, 0, a);
    vertex(m, t, 1, b);
    vertex(m, t, 2, c);
    wtcheck_hit h;
    if (!watertight_intersect(ray, a, b, c, &h)) continue;
    if (n < capacity) {
      hits[n].triangle = t;
      hits[n].t = h.t;
      hits[n].u = h.u;
      hits[n].v = h.v;
    }
    ++n;
  }
  return n;
}

static void destroy(void *s) { free(s); }

static const wtcheck_tracer tracer = {WTCHECK_TRACER_ABI_VERSION, "bruteforce_watertight",
                                      "examples/tracer_bruteforce (the example watertight kernel, no BVH)", 0u,
                                      build, closest, all_hits, destroy};

const wtcheck_tracer *wtcheck_tracer_v1(void) { return &tracer; }
