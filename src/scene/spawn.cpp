#include "scene/spawn.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "io/input_error.h"

namespace wtcheck {
namespace {

constexpr std::string_view kValid = "none, tmin:X, tmin_scaled:X, normal_bound or ulps:N";

double parse_offset(std::string_view s, const std::string& source, const std::string& field, std::string_view text) {
  const std::string str(s);
  char* end = nullptr;
  const double v = str.empty() ? NAN : std::strtod(str.c_str(), &end);
  if (str.empty() || end != str.c_str() + str.size())
    throw InputError(source, field, "the offset of " + quote_input(std::string(text)) + " is not a number");
  if (!std::isfinite(v) || v < 0)
    throw InputError(source, field, "the offset of " + quote_input(std::string(text)) + " must be finite and >= 0");
  return v;
}

// The side of the plane the ray leaves into: +1 when dir . n >= 0 (n as given).
float leave_sign(const SpawnInput& in) {
  const double dn = double(in.dir[0]) * in.normal[0] + double(in.dir[1]) * in.normal[1] + double(in.dir[2]) * in.normal[2];
  return dn < 0 ? -1.0f : 1.0f;
}

}  // namespace

SpawnPolicy parse_spawn_policy(std::string_view text, const std::string& source, const std::string& field) {
  SpawnPolicy p;
  p.text = std::string(text);
  const std::size_t colon = text.find(':');
  const std::string_view head = text.substr(0, colon);
  const std::string_view arg = colon == std::string_view::npos ? std::string_view() : text.substr(colon + 1);
  const bool has_arg = colon != std::string_view::npos;
  if (head == "none" || head == "normal_bound") {
    if (has_arg) throw InputError(source, field, quote_input(std::string(head)) + " takes no argument");
    p.kind = head == "none" ? SpawnPolicy::Kind::none : SpawnPolicy::Kind::normal_bound;
    return p;
  }
  if (head == "tmin" || head == "tmin_scaled") {
    if (!has_arg) throw InputError(source, field, quote_input(std::string(head)) + " needs an offset: " + std::string(head) + ":X");
    p.kind = head == "tmin" ? SpawnPolicy::Kind::tmin : SpawnPolicy::Kind::tmin_scaled;
    p.x = parse_offset(arg, source, field, text);
    return p;
  }
  if (head == "ulps") {
    std::uint32_t n = 0;
    const auto [ptr, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), n);
    if (!has_arg || arg.empty() || ec != std::errc() || ptr != arg.data() + arg.size() || n > (1u << 20))
      throw InputError(source, field, "ulps:N needs a whole number N from 0 to 1048576, got " + quote_input(std::string(text)));
    p.kind = SpawnPolicy::Kind::ulps;
    p.n = n;
    return p;
  }
  throw InputError(source, field, "unknown spawn policy " + quote_input(std::string(text)) + "; valid: " + std::string(kValid));
}

std::optional<Ray> spawn_ray(const SpawnPolicy& policy, const SpawnInput& in) {
  Ray r{in.p, in.dir, 0.0f, INFINITY};
  switch (policy.kind) {
    case SpawnPolicy::Kind::none:
      return r;
    case SpawnPolicy::Kind::tmin:
      r.tnear = float(policy.x);
      return std::isfinite(r.tnear) ? std::optional(r) : std::nullopt;
    case SpawnPolicy::Kind::tmin_scaled: {
      const float m = std::fmax(std::fabs(in.p[0]), std::fmax(std::fabs(in.p[1]), std::fabs(in.p[2])));
      r.tnear = float(policy.x * (1.0 + double(m)));
      return std::isfinite(r.tnear) ? std::optional(r) : std::nullopt;
    }
    case SpawnPolicy::Kind::normal_bound: {
      if (!in.bound) return std::nullopt;
      const float s = leave_sign(in);
      const float d = std::fabs(in.normal[0]) * float((*in.bound)[0]) + std::fabs(in.normal[1]) * float((*in.bound)[1]) +
                      std::fabs(in.normal[2]) * float((*in.bound)[2]);
      if (!std::isfinite(d)) return std::nullopt;
      for (int k = 0; k < 3; ++k) {
        const float off = s * d * in.normal[k];
        float q = in.p[k] + off;
        if (off > 0) q = std::nextafter(q, INFINITY);
        else if (off < 0) q = std::nextafter(q, -INFINITY);
        r.org[k] = q;
      }
      return r;
    }
    case SpawnPolicy::Kind::ulps: {
      const float s = leave_sign(in);
      for (int k = 0; k < 3; ++k) {
        const float n = s * in.normal[k];
        const std::int32_t of = std::int32_t(float(policy.n) * n);
        const std::int32_t bits = std::bit_cast<std::int32_t>(in.p[k]);
        const float moved = std::bit_cast<float>(bits + (in.p[k] < 0 ? -of : of));
        r.org[k] = std::fabs(in.p[k]) < 1.0f / 32.0f ? in.p[k] + (1.0f / 65536.0f) * n : moved;
      }
      return r;
    }
  }
  return std::nullopt;
}

}  // namespace wtcheck
