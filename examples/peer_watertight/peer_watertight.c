/* A ray caster in a separate process, speaking wtcheck's process protocol
 * (docs/tracer_protocol.md) on stdin/stdout: the example watertight kernel, over every
 * triangle of the mesh in scene mode (`wtcheck scene --tracer-cmd NAME=PROGRAM`) and
 * pair by pair in pairs mode (`wtcheck campaign --kernel-cmd NAME=PROGRAM`).
 *
 * Options for the harness's own tests and benchmarks:
 *   --trivial        answer every ray with a miss, at once (the protocol's own cost)
 *   --crash-after N  abort() once N rays or pairs are answered
 *   --hang-after N   stop answering once N are answered
 *   --garbage-after N  answer with a wrong frame once N are answered
 *   --exit-after N   exit(0) once N are answered */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../plugin_watertight/watertight_kernel.h"

#define HELLO 0x4B435457u
enum { END = 0, MESH = 1, RAYS = 2, PAIRS = 3 };

static void read_exact(void *p, size_t n) {
  if (n && fread(p, 1, n, stdin) != n) exit(0); /* the harness went away */
}
static void write_exact(const void *p, size_t n) {
  if (n && fwrite(p, 1, n, stdout) != n) exit(1);
}
static uint32_t read_u32(void) {
  uint32_t v;
  read_exact(&v, 4);
  return v;
}
static void write_u32(uint32_t v) { write_exact(&v, 4); }

static float *vertices;
static uint32_t *indices;
static uint32_t triangle_count;

typedef struct { uint32_t index; float t, u, v; } answer;

static void ray_of(const float *f, wtcheck_ray *r) {
  memcpy(r->org, f, 3 * sizeof(float));
  memcpy(r->dir, f + 3, 3 * sizeof(float));
  r->tnear = f[6];
  r->tfar = f[7];
}

int main(int argc, char **argv) {
  int trivial = 0;
  long crash = -1, hang = -1, garbage = -1, quit = -1;
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--trivial")) trivial = 1;
    else if (!strcmp(argv[i], "--crash-after") && i + 1 < argc) crash = atol(argv[++i]);
    else if (!strcmp(argv[i], "--hang-after") && i + 1 < argc) hang = atol(argv[++i]);
    else if (!strcmp(argv[i], "--garbage-after") && i + 1 < argc) garbage = atol(argv[++i]);
    else if (!strcmp(argv[i], "--exit-after") && i + 1 < argc) quit = atol(argv[++i]);
  }
  if (read_u32() != HELLO || read_u32() != 1) return 2;
  const uint32_t mode = read_u32();
  (void)mode;
  write_u32(HELLO);
  write_u32(1);
  write_u32(0); /* flags: two-sided, float */
  const char *name = "peer_watertight", *library = "examples/peer_watertight (the example watertight kernel, no BVH)";
  write_u32((uint32_t)strlen(name));
  write_exact(name, strlen(name));
  write_u32((uint32_t)strlen(library));
  write_exact(library, strlen(library));
  fflush(stdout);
  long answered = 0;
  answer *out = NULL;
  float *in = NULL;
  size_t cap = 0;
  for (;;) {
    const uint32_t tag = read_u32(), count = read_u32();
    if (tag == END) return 0;
    if (tag == MESH) {
      const uint32_t nv = read_u32();
      triangle_count = count;
      vertices = malloc(sizeof(float) * 3 * (size_t)nv + 1);
      indices = malloc(sizeof(uint32_t) * 3 * (size_t)count + 1);
      read_exact(vertices, sizeof(float) * 3 * (size_t)nv);
      read_exact(indices, sizeof(uint32_t) * 3 * (size_t)count);
      write_u32(MESH);
      write_u32(0);
      fflush(stdout);
      continue;
    }
    const size_t floats = tag == RAYS ? 8 : 17;
    if (count > cap) {
      cap = count;
      in = realloc(in, sizeof(float) * floats * cap + 1);
      out = realloc(out, sizeof(answer) * cap + 1);
    }
    read_exact(in, sizeof(float) * floats * count);
    if (crash >= 0 && answered + (long)count > crash) abort();
    if (hang >= 0 && answered + (long)count > hang) pause();
    if (quit >= 0 && answered + (long)count > quit) exit(0);
    for (uint32_t i = 0; i < count; ++i) {
      const float *f = in + floats * i;
      wtcheck_ray r;
      ray_of(f, &r);
      wtcheck_hit h;
      out[i].index = tag == RAYS ? 0xFFFFFFFFu : 0;
      out[i].t = out[i].u = out[i].v = 0;
      if (trivial) continue;
      if (tag == PAIRS) {
        if (watertight_intersect(&r, f + 8, f + 11, f + 14, &h))
          out[i].index = 1, out[i].t = h.t, out[i].u = h.u, out[i].v = h.v;
        continue;
      }
      for (uint32_t t = 0; t < triangle_count; ++t) {
        const uint32_t *ix = indices + 3 * (size_t)t;
        if (!watertight_intersect(&r, vertices + 3 * ix[0], vertices + 3 * ix[1], vertices + 3 * ix[2], &h)) continue;
        r.tfar = h.t; /* nearer hits only from now on */
        out[i].index = t, out[i].t = h.t, out[i].u = h.u, out[i].v = h.v;
      }
    }
    write_u32(garbage >= 0 && answered + (long)count > garbage ? 0xDEADBEEFu : tag);
    write_u32(count);
    write_exact(out, sizeof(answer) * count);
    fflush(stdout);
    answered += (long)count;
  }
}
