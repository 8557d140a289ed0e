// Embree 3 as a peer: Debian's libembree-dev. Its own BVH and traversal; its default
// triangle test (Moller-Trumbore in 3.13) or, with RTC_SCENE_FLAG_ROBUST, its Plucker
// test with a robust traversal.
#include <embree3/rtcore.h>

#include <cmath>
#include <mutex>
#include <stdexcept>

#include "scene/tracer.h"

namespace wtcheck {
namespace {

class EmbreeTracer final : public SceneTracer {
 public:
  EmbreeTracer(const std::string& name, const std::vector<Triangle>& tris, bool robust)
      : name_(name), tris_(tris), robust_(robust) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw std::runtime_error("embree: rtcNewDevice failed");
    scene_ = build(nullptr);
  }
  ~EmbreeTracer() override {
    rtcReleaseScene(scene_);
    if (all_scene_) rtcReleaseScene(all_scene_);
    rtcReleaseDevice(device_);
  }
  std::string kernel() const override { return name_; }
  std::string traversal() const override { return name_; }
  bool counts_tests() const override { return false; }
  std::string library() const override {
    return "Embree " + std::to_string(RTC_VERSION_MAJOR) + "." + std::to_string(RTC_VERSION_MINOR) + "." +
           std::to_string(RTC_VERSION_PATCH);
  }
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats&, KernelStats&) const override {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh = ray_hit(ray);
    rtcIntersect1(scene_, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return TraceResult{rh.ray.tfar, rh.hit.primID};
  }
  // Every hit, through an intersection filter that records the hit and rejects it, so the
  // traversal goes on to the end of the ray. The filter lives on a second scene over the
  // same triangles with the same flags, built on first use: closest-hit queries never see it.
  bool all_hits(const Ray& ray, std::vector<TraceResult>& out) const override {
    std::call_once(all_once_, [&] { all_scene_ = build(&EmbreeTracer::record); });
    out.clear();
    Collect ctx;
    rtcInitIntersectContext(&ctx.base);
    ctx.out = &out;
    RTCRayHit rh = ray_hit(ray);
    rtcIntersect1(all_scene_, &ctx.base, &rh);
    return true;
  }

 private:
  // The context the filter reads its output from (Embree passes the context through).
  struct Collect {
    RTCIntersectContext base;
    std::vector<TraceResult>* out;
  };
  static void record(const RTCFilterFunctionNArguments* args) {
    auto* ctx = reinterpret_cast<Collect*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
      if (args->valid[i] != -1) continue;
      ctx->out->push_back(TraceResult{RTCRayN_tfar(args->ray, args->N, i), RTCHitN_primID(args->hit, args->N, i)});
      args->valid[i] = 0;  // rejected: the ray goes on
    }
  }
  static RTCRayHit ray_hit(const Ray& ray) {
    RTCRayHit rh;
    rh.ray.org_x = ray.org[0];
    rh.ray.org_y = ray.org[1];
    rh.ray.org_z = ray.org[2];
    rh.ray.dir_x = ray.dir[0];
    rh.ray.dir_y = ray.dir[1];
    rh.ray.dir_z = ray.dir[2];
    rh.ray.tnear = ray.tnear;
    rh.ray.tfar = ray.tfar;
    rh.ray.time = 0.0f;
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
  }
  RTCScene build(RTCFilterFunctionN filter) const {
    const std::vector<Triangle>& tris = tris_;
    RTCScene scene = rtcNewScene(device_);
    rtcSetSceneFlags(scene, robust_ ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * tris.size()));
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), tris.size()));
    for (std::size_t i = 0; i < tris.size(); ++i)
      for (int v = 0; v < 3; ++v) {
        for (int k = 0; k < 3; ++k) vb[9 * i + 3 * v + k] = tris[i][v][k];
        ib[3 * i + v] = unsigned(3 * i + v);
      }
    if (filter) rtcSetGeometryIntersectFilterFunction(g, filter);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
    return scene;
  }

  std::string name_;
  std::vector<Triangle> tris_;  // kept for the all-hits scene
  bool robust_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  mutable RTCScene all_scene_ = nullptr;
  mutable std::once_flag all_once_;
};

}  // namespace

std::unique_ptr<SceneTracer> make_scene_kernel(const std::string& name, const std::vector<Triangle>& tris) {
  if (name == "embree") return std::make_unique<EmbreeTracer>(name, tris, false);
  if (name == "embree_robust") return std::make_unique<EmbreeTracer>(name, tris, true);
  throw std::invalid_argument("unknown scene kernel " + name);
}

}  // namespace wtcheck
