#include "io/peer_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "io/input_error.h"

namespace wtcheck {
namespace {

constexpr std::uint32_t kHello = 0x4B435457u;  // "WTCK" read as a little-endian u32
constexpr std::uint32_t kEnd = 0, kMesh = 1, kRays = 2, kPairs = 3;
constexpr std::uint32_t kMaxText = 4096;       // longest name, library or message a peer may send

// The protocol is little-endian; so is every machine this builds on (checked here once).
static_assert(std::endian::native == std::endian::little, "the process protocol needs a little-endian host");

struct Frame {
  std::uint32_t tag, count;
};

}  // namespace

PeerProcess::PeerProcess(std::string label, const std::string& command, PeerMode mode, double timeout_seconds)
    : label_(std::move(label)), timeout_(timeout_seconds) {
  // A peer that exits early must not kill the harness with SIGPIPE: writes then fail with EPIPE.
  ::signal(SIGPIPE, SIG_IGN);
  int in[2], out[2];
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) fail(std::string("cannot create pipes: ") + std::strerror(errno));
  pid_ = ::fork();
  if (pid_ < 0) fail(std::string("cannot fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::dup2(in[0], 0);
    ::dup2(out[1], 1);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  to_peer_ = in[1];
  from_peer_ = out[0];
  const std::uint32_t hello[3] = {kHello, kPeerProtocolVersion, std::uint32_t(mode)};
  // A program that is no peer may print and exit before the hello is written: what it
  // printed still decides the message, so a closed pipe here is judged after the reads.
  const bool hello_sent = write_unless_closed(hello, sizeof hello);
  if (read_u32("the hello frame") != kHello) fail("did not answer the hello frame with \"WTCK\" (not a wtcheck peer?)");
  const std::uint32_t version = read_u32("the hello frame");
  if (version != kPeerProtocolVersion)
    fail("speaks protocol version " + std::to_string(version) + ", this wtcheck version " + std::to_string(kPeerProtocolVersion));
  flags_ = read_u32("the hello frame");
  for (std::string* s : {&name_, &library_}) {
    const std::uint32_t n = read_u32("the hello frame");
    if (n > kMaxText) fail("sent a name or library of " + std::to_string(n) + " bytes (at most 4096)");
    s->resize(n);
    read_all(s->data(), n, "the hello frame");
  }
  if (!hello_sent) fail(ended_how() + " before it read the hello frame");
}

PeerProcess::~PeerProcess() {
  if (to_peer_ >= 0) {
    const std::uint32_t end[2] = {kEnd, 0};
    [[maybe_unused]] const ssize_t w = ::write(to_peer_, end, sizeof end);
    ::close(to_peer_);
  }
  if (from_peer_ >= 0) ::close(from_peer_);
  if (pid_ > 0) {
    // A well-behaved peer exits on END (or on end of input); give it a moment, then kill it.
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      ::usleep(10000);
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void PeerProcess::fail(const std::string& what) {
  throw InputError(label_, "", what + " (after " + std::to_string(answered_) + " answered)");
}

std::string PeerProcess::ended_how() {
  if (!ended_.empty()) return ended_;
  int status = 0;
  // A pipe breaks a moment before the process can be reaped: wait up to a second.
  bool reaped = false;
  for (int i = 0; i < 100 && !reaped && pid_ > 0; ++i) {
    reaped = ::waitpid(pid_, &status, WNOHANG) == pid_;
    if (!reaped) ::usleep(10000);
  }
  if (!reaped) return "closed its end of the pipes";
  pid_ = -1;
  // Through `sh -c` a signal that kills the program shows as the shell's status 128 + N.
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 0;
  ended_ = WIFSIGNALED(status) ? "crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
           : code > 128 && code < 128 + 65 ? "crashed (signal " + std::to_string(code - 128) + ")"
                                           : "exited with status " + std::to_string(code);
  return ended_;
}

bool PeerProcess::write_unless_closed(const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(to_peer_, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno == EPIPE) return false;
    if (w <= 0) fail(std::string("write failed: ") + std::strerror(errno));
    p += w;
    n -= std::size_t(w);
  }
  return true;
}

void PeerProcess::write_all(const void* data, std::size_t n) {
  if (!write_unless_closed(data, n)) fail(ended_how() + " before it read all it was sent");
}

void PeerProcess::read_all(void* data, std::size_t n, const char* what) {
  char* p = static_cast<char*>(data);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
  while (n > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) fail(std::string("sent no complete answer to ") + what + " within " + std::to_string(int(timeout_)) + " s (hung?)");
    pollfd fd{from_peer_, POLLIN, 0};
    const int r = ::poll(&fd, 1, int(left.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) continue;
    const ssize_t got = ::read(from_peer_, p, n);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      fail(ended_how() + " before it answered " + what);
    }
    p += got;
    n -= std::size_t(got);
  }
}

std::uint32_t PeerProcess::read_u32(const char* what) {
  std::uint32_t v = 0;
  read_all(&v, sizeof v, what);
  return v;
}

void PeerProcess::send_mesh(const std::vector<float>& vertices, const std::vector<std::uint32_t>& indices) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint32_t head[3] = {kMesh, std::uint32_t(indices.size() / 3), std::uint32_t(vertices.size() / 3)};
  write_all(head, sizeof head);
  write_all(vertices.data(), vertices.size() * sizeof(float));
  write_all(indices.data(), indices.size() * sizeof(std::uint32_t));
  Frame f{read_u32("the mesh"), read_u32("the mesh")};
  if (f.tag != kMesh) fail("answered the mesh with frame tag " + std::to_string(f.tag) + " (garbage?)");
  if (f.count != 0) {
    const std::uint32_t n = read_u32("the mesh's error message");
    if (n > kMaxText) fail("refused the mesh with a message of " + std::to_string(n) + " bytes");
    std::string msg(n, '\0');
    read_all(msg.data(), n, "the mesh's error message");
    throw InputError(label_, "mesh", "the peer could not build the scene: " + msg);
  }
}

void PeerProcess::batch(std::uint32_t tag, const void* items, std::size_t item_bytes, std::size_t n, PeerHit* hits) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint32_t head[2] = {tag, std::uint32_t(n)};
  write_all(head, sizeof head);
  write_all(items, n * item_bytes);
  const char* what = tag == kRays ? "a batch of rays" : "a batch of pairs";
  Frame f{read_u32(what), read_u32(what)};
  if (f.tag != tag || f.count != n)
    fail("answered " + std::to_string(n) + " items with frame tag " + std::to_string(f.tag) + " and count " +
         std::to_string(f.count) + " (garbage?)");
  static_assert(sizeof(PeerHit) == 16);
  read_all(hits, n * sizeof(PeerHit), what);
  answered_ += n;
}

void PeerProcess::closest(const PeerRay* rays, std::size_t n, PeerHit* hits) { batch(kRays, rays, sizeof(PeerRay), n, hits); }

void PeerProcess::pairs(const PeerPair* pairs, std::size_t n, PeerHit* hits) {
  batch(kPairs, pairs, sizeof(PeerPair), n, hits);
}

}  // namespace wtcheck
