// Bullet as a game-engine user writes a scene query: the mesh in a btTriangleIndexVertexArray
// (float vertices, int indices, shared vertices shared), a btBvhTriangleMeshShape over it
// (quantized BVH), one static btCollisionObject in a btCollisionWorld, and
// `rayTest(from, to, callback)` with a closest-hit callback that records the triangle index
// (and, for all hits, a callback that records every hit and its triangle).
//
// Bullet's ray is a segment: `from = o + tnear dir` and `to = o + L dir` are computed in
// btVector3 float arithmetic, as its users do, with L the ray's tfar when finite and
// otherwise twice the distance from the origin to the farthest corner of the mesh's bounding
// box over |dir| (every point of the mesh lies within it). The hit's t is tnear plus Bullet's
// hit fraction times (L - tnear), in float; a hit counts when tnear < t < tfar. Bullet tests both faces of a triangle (no
// kF_FilterBackfaces). btCollisionWorld::rayTest walks a broadphase whose ray-test stack is
// a member of the world: calls are serialised with a mutex.
#include "adapters/bullet.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

namespace wtcheck {
namespace {

class BulletTracer final : public SceneTracer {
 public:
  explicit BulletTracer(const IndexedMesh& mesh) {
    for (const Vec3f& v : mesh.vertices)
      for (int k = 0; k < 3; ++k) vertices_.push_back(v[k]);
    for (const auto& f : mesh.faces)
      for (std::uint32_t i : f) indices_.push_back(int(i));
    array_ = std::make_unique<btTriangleIndexVertexArray>(int(mesh.faces.size()), indices_.data(), 3 * int(sizeof(int)),
                                                          int(mesh.vertices.size()), vertices_.data(),
                                                          3 * int(sizeof(btScalar)));
    shape_ = std::make_unique<btBvhTriangleMeshShape>(array_.get(), true);
    object_.setCollisionShape(shape_.get());
    world_ = std::make_unique<btCollisionWorld>(&dispatcher_, &broadphase_, &config_);
    world_->addCollisionObject(&object_);
    world_->updateAabbs();
    lo_ = hi_ = mesh.vertices.empty() ? Vec3f() : mesh.vertices[0];
    for (const Vec3f& v : mesh.vertices)
      for (int k = 0; k < 3; ++k) lo_[k] = std::min(lo_[k], v[k]), hi_[k] = std::max(hi_[k], v[k]);
  }
  std::string kernel() const override { return "bullet"; }
  std::string traversal() const override { return kNativeTraversal; }
  bool counts_tests() const override { return false; }
  std::string library() const override {
    return "Bullet " + std::to_string(btGetVersion() / 100) + "." + std::to_string(btGetVersion() % 100) +
           " btBvhTriangleMeshShape, btCollisionWorld::rayTest (single precision)";
  }
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats&, KernelStats&) const override {
    const btVector3 org(ray.org[0], ray.org[1], ray.org[2]), dir(ray.dir[0], ray.dir[1], ray.dir[2]);
    const btScalar length = std::isfinite(ray.tfar) ? btScalar(ray.tfar) : reach(ray);
    // The segment from o + tnear d, so that a surface behind tnear does not hide what lies
    // beyond it (from = o when tnear is 0).
    const btScalar near = ray.tnear;
    const btVector3 from = org + dir * near, to = org + dir * length;
    Closest cb(from, to);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      world_->rayTest(from, to, cb);
    }
    if (!cb.hasHit() || cb.triangle < 0) return std::nullopt;
    const float t = float(near + cb.m_closestHitFraction * (length - near));
    if (!(t > ray.tnear && t < ray.tfar)) return std::nullopt;
    return TraceResult{t, std::uint32_t(cb.triangle)};
  }
  // Every hit of the same segment, through a callback that records each and never shrinks
  // the segment (as btCollisionWorld::AllHitsRayResultCallback does, with the triangle).
  bool all_hits(const Ray& ray, std::vector<TraceResult>& out) const override {
    out.clear();
    const btVector3 org(ray.org[0], ray.org[1], ray.org[2]), dir(ray.dir[0], ray.dir[1], ray.dir[2]);
    const btScalar length = std::isfinite(ray.tfar) ? btScalar(ray.tfar) : reach(ray);
    // The segment from o + tnear d, so that a surface behind tnear does not hide what lies
    // beyond it (from = o when tnear is 0).
    const btScalar near = ray.tnear;
    const btVector3 from = org + dir * near, to = org + dir * length;
    All cb;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      world_->rayTest(from, to, cb);
    }
    for (const auto& [triangle, fraction] : cb.hits) {
      const float t = float(near + fraction * (length - near));
      if (triangle >= 0 && t > ray.tnear && t < ray.tfar) out.push_back(TraceResult{t, std::uint32_t(triangle)});
    }
    return true;
  }

 private:
  // The closest hit, with the triangle's index (Bullet reports it with every hit).
  struct Closest : btCollisionWorld::ClosestRayResultCallback {
    using ClosestRayResultCallback::ClosestRayResultCallback;
    int triangle = -1;
    btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool normal_in_world) override {
      triangle = r.m_localShapeInfo ? r.m_localShapeInfo->m_triangleIndex : -1;
      return ClosestRayResultCallback::addSingleResult(r, normal_in_world);
    }
  };
  struct All : btCollisionWorld::RayResultCallback {
    std::vector<std::pair<int, btScalar>> hits;  // triangle, hit fraction
    btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool) override {
      m_collisionObject = r.m_collisionObject;
      hits.emplace_back(r.m_localShapeInfo ? r.m_localShapeInfo->m_triangleIndex : -1, r.m_hitFraction);
      return m_closestHitFraction;
    }
  };
  // Twice the distance from the origin to the farthest box corner, over |dir|, in float.
  btScalar reach(const Ray& ray) const {
    float d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const float e = std::max(std::fabs(lo_[k] - ray.org[k]), std::fabs(hi_[k] - ray.org[k]));
      d2 += e * e;
    }
    const float dl = std::sqrt(ray.dir[0] * ray.dir[0] + ray.dir[1] * ray.dir[1] + ray.dir[2] * ray.dir[2]);
    return 2 * std::sqrt(d2) / dl;
  }

  std::vector<btScalar> vertices_;
  std::vector<int> indices_;
  std::unique_ptr<btTriangleIndexVertexArray> array_;
  std::unique_ptr<btBvhTriangleMeshShape> shape_;
  btCollisionObject object_;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  std::unique_ptr<btCollisionWorld> world_;
  Vec3f lo_, hi_;
  mutable std::mutex mutex_;
};

}  // namespace

std::unique_ptr<SceneTracer> make_bullet_tracer(const IndexedMesh& mesh) { return std::make_unique<BulletTracer>(mesh); }

}  // namespace wtcheck
