#include "kernels/command_kernel.h"

#include <memory>
#include <new>

#include "io/input_error.h"
#include "io/peer_process.h"
#include "io/shared_object.h"

namespace wtcheck {
namespace {

PeerPair pair_of(const Ray& r, const Triangle& t) {
  PeerPair p{{r.org[0], r.org[1], r.org[2], r.dir[0], r.dir[1], r.dir[2], r.tnear, r.tfar}};
  for (int v = 0; v < 3; ++v)
    for (int k = 0; k < 3; ++k) p.v[8 + 3 * v + k] = t[v][k];
  return p;
}

std::optional<KernelHit> hit_of(const PeerHit& h) {
  if (h.index == 0) return std::nullopt;
  // The protocol's hit point is (1-u-v) a + u b + v c, as the plugin ABI's.
  return KernelHit{h.t, h.u, h.v, 1.0f - h.u - h.v};
}

class CommandKernel final : public Kernel {
 public:
  CommandKernel(std::string label, const std::string& command, double timeout)
      : peer_(std::move(label), command, PeerMode::pairs, timeout) {}
  const PeerProcess& peer() const { return peer_; }
  void intersect(const Ray& ray, std::span<const Triangle> tris, std::span<std::optional<KernelHit>> out,
                 KernelStats&) const override {
    thread_local std::vector<PeerPair> in;
    thread_local std::vector<PeerHit> hits;
    in.resize(tris.size());
    hits.resize(tris.size());
    for (std::size_t i = 0; i < tris.size(); ++i) in[i] = pair_of(ray, tris[i]);
    peer_.pairs(in.data(), in.size(), hits.data());
    for (std::size_t i = 0; i < tris.size(); ++i) out[i] = hit_of(hits[i]);
  }
  void prepare(const Ray& ray, PreparedRay& p) const override { new (p.bytes) Ray(ray); }
  std::optional<KernelHit> test(const PreparedRay& p, const Triangle& tri, KernelStats&) const override {
    const PeerPair in = pair_of(*std::launder(reinterpret_cast<const Ray*>(p.bytes)), tri);
    PeerHit h;
    peer_.pairs(&in, 1, &h);
    return hit_of(h);
  }
  void set_tfar(PreparedRay& p, float tfar) const override { std::launder(reinterpret_cast<Ray*>(p.bytes))->tfar = tfar; }

 private:
  mutable PeerProcess peer_;
};

const KernelInfo& register_as(const std::string& name, const std::string& label, const std::string& command,
                              double timeout_seconds) {
  if (find_kernel(name)) throw InputError(label, "", "kernel '" + name + "' is already registered");
  auto k = std::make_unique<CommandKernel>(label, command, timeout_seconds);
  const std::string library = k->peer().library();
  return register_external_kernel(name, "a program through the process protocol" + (library.empty() ? std::string() : ": " + library),
                                  label, std::move(k));
}

}  // namespace

const KernelInfo& register_command_kernel(const std::string& spec, double timeout_seconds) {
  const auto eq = spec.find('=');
  const std::string name = eq == std::string::npos ? "" : spec.substr(0, eq);
  if (eq == std::string::npos || !valid_user_name(name) || eq + 1 == spec.size())
    throw InputError("--kernel-cmd", "", std::string("expected NAME=COMMAND with NAME of ") + kUserNameRule + ", got " +
                                             quote_input(spec));
  return register_as("cmd:" + name, "--kernel-cmd " + name, spec.substr(eq + 1), timeout_seconds);
}

const KernelInfo& register_named_command_kernel(const std::string& name, const std::string& command,
                                                double timeout_seconds) {
  return register_as(name, "the " + name + " adapter (" + command + ")", command, timeout_seconds);
}

}  // namespace wtcheck
