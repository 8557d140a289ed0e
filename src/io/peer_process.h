// A peer program that speaks wtcheck's process protocol (docs/tracer_protocol.md) on its
// standard input and output: a tracer or a kernel written in another language. The frames
// are little-endian binary; every reply is checked for its tag and count, and every read
// has a deadline, so a peer that crashes, hangs, exits early or writes garbage is an
// InputError naming it (exit 2), never a hang or a crash of the harness.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace wtcheck {

inline constexpr std::uint32_t kPeerProtocolVersion = 1;
enum class PeerMode : std::uint32_t { scene = 1, pairs = 2 };

// One ray as the protocol sends it: org xyz, dir xyz, tnear, tfar.
struct PeerRay {
  float v[8];
};
// A ray and a triangle (pairs mode): the ray, then a, b, c.
struct PeerPair {
  float v[17];
};
// A reply per ray or pair: a triangle index (scene mode; 0xFFFFFFFF for a miss) or 1/0
// (pairs mode), then t, u, v.
struct PeerHit {
  std::uint32_t index = 0;
  float t = 0, u = 0, v = 0;
};

class PeerProcess {
 public:
  // Starts `/bin/sh -c command` and exchanges the hello frames. `label` names the peer in
  // every error ("--tracer-cmd NAME").
  PeerProcess(std::string label, const std::string& command, PeerMode mode, double timeout_seconds);
  ~PeerProcess();
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  std::uint32_t flags() const { return flags_; }
  const std::string& name() const { return name_; }
  const std::string& library() const { return library_; }

  // Scene mode: the mesh once; then batches of rays. Pairs mode: batches of pairs. Calls
  // are serialised (one process answers one batch at a time).
  void send_mesh(const std::vector<float>& vertices, const std::vector<std::uint32_t>& indices);
  void closest(const PeerRay* rays, std::size_t n, PeerHit* hits);
  void pairs(const PeerPair* pairs, std::size_t n, PeerHit* hits);
  // Items answered so far (rays or pairs), for error messages.
  std::uint64_t answered() const { return answered_; }

 private:
  void write_all(const void* data, std::size_t n);
  // False when the peer has closed its input (EPIPE); other write errors fail.
  bool write_unless_closed(const void* data, std::size_t n);
  void read_all(void* data, std::size_t n, const char* what);
  std::uint32_t read_u32(const char* what);
  [[noreturn]] void fail(const std::string& what);
  // How the process ended ("crashed (signal 6)", "exited with status 0"), once it has.
  std::string ended_how();
  void batch(std::uint32_t tag, const void* items, std::size_t item_bytes, std::size_t n, PeerHit* hits);

  std::string label_;
  double timeout_ = 10.0;
  pid_t pid_ = -1;
  int to_peer_ = -1, from_peer_ = -1;
  std::uint32_t flags_ = 0;
  std::string name_, library_;
  std::uint64_t answered_ = 0;
  std::string ended_;  // how the process ended, once reaped
  std::mutex mutex_;
};

}  // namespace wtcheck
