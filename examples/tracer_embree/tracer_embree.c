/* Embree 3 behind the wtcheck tracer ABI (include/wtcheck/tracer.h), as a user would wrap
 * it: one robust scene (RTC_SCENE_FLAG_ROBUST) over the indexed mesh, rtcIntersect1 per
 * ray. Its counts must equal wtcheck's built-in embree_robust on the same rays. */
#include <embree3/rtcore.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wtcheck/tracer.h"

typedef struct {
  RTCDevice device;
  RTCScene scene;
} scene;

static void *build(const wtcheck_mesh *mesh, const char **error) {
  scene *s = calloc(1, sizeof *s);
  if (!s) {
    *error = "out of memory";
    return NULL;
  }
  s->device = rtcNewDevice(NULL);
  if (!s->device) {
    free(s);
    *error = "rtcNewDevice failed";
    return NULL;
  }
  s->scene = rtcNewScene(s->device);
  rtcSetSceneFlags(s->scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry g = rtcNewGeometry(s->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  float *vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                      mesh->vertex_count);
  unsigned *ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                         mesh->triangle_count);
  memcpy(vb, mesh->vertices, 3 * sizeof(float) * mesh->vertex_count);
  memcpy(ib, mesh->indices, 3 * sizeof(unsigned) * mesh->triangle_count);
  rtcCommitGeometry(g);
  rtcAttachGeometry(s->scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(s->scene);
  return s;
}

static void closest(const void *opaque, const wtcheck_ray *rays, size_t count, wtcheck_trace_hit *hits) {
  const scene *s = opaque;
  for (size_t i = 0; i < count; ++i) {
    struct RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    struct RTCRayHit rh;
    rh.ray.org_x = rays[i].org[0];
    rh.ray.org_y = rays[i].org[1];
    rh.ray.org_z = rays[i].org[2];
    rh.ray.dir_x = rays[i].dir[0];
    rh.ray.dir_y = rays[i].dir[1];
    rh.ray.dir_z = rays[i].dir[2];
    rh.ray.tnear = rays[i].tnear;
    rh.ray.tfar = rays[i].tfar;
    rh.ray.time = 0.0f;
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(s->scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
      hits[i].triangle = WTCHECK_TRACE_MISS;
      continue;
    }
    hits[i].triangle = rh.hit.primID;
    hits[i].t = rh.ray.tfar;
    hits[i].u = rh.hit.u;
    hits[i].v = rh.hit.v;
  }
}

static void destroy(void *opaque) {
  scene *s = opaque;
  rtcReleaseScene(s->scene);
  rtcReleaseDevice(s->device);
  free(s);
}

static char library[64];

const wtcheck_tracer *wtcheck_tracer_v1(void) {
  static wtcheck_tracer tracer = {WTCHECK_TRACER_ABI_VERSION, "embree_robust_example", NULL, 0u, build, closest, NULL,
                                  destroy};
  snprintf(library, sizeof library, "Embree %d.%d.%d (RTC_SCENE_FLAG_ROBUST)", RTC_VERSION_MAJOR, RTC_VERSION_MINOR,
           RTC_VERSION_PATCH);
  tracer.library = library;
  return &tracer;
}
