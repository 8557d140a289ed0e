// Embree 3 as a peer: Debian's libembree-dev. Its own BVH and traversal; its default
// triangle test (Moller-Trumbore in 3.13) or, with RTC_SCENE_FLAG_ROBUST, its Plucker
// test with a robust traversal.
#include <embree3/rtcore.h>

#include <cmath>
#include <stdexcept>

#include "scene/tracer.h"

namespace wtcheck {
namespace {

class EmbreeTracer final : public SceneTracer {
 public:
  EmbreeTracer(const std::string& name, const std::vector<Triangle>& tris, bool robust) : name_(name) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw std::runtime_error("embree: rtcNewDevice failed");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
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
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
  }
  ~EmbreeTracer() override {
    rtcReleaseScene(scene_);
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
    rtcIntersect1(scene_, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return TraceResult{rh.ray.tfar, rh.hit.primID};
  }

 private:
  std::string name_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace

std::unique_ptr<SceneTracer> make_scene_kernel(const std::string& name, const std::vector<Triangle>& tris) {
  if (name == "embree") return std::make_unique<EmbreeTracer>(name, tris, false);
  if (name == "embree_robust") return std::make_unique<EmbreeTracer>(name, tris, true);
  throw std::invalid_argument("unknown scene kernel " + name);
}

}  // namespace wtcheck
