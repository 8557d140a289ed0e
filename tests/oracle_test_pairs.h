// What the oracle's tests share: comparing two results field by field (bits for the
// floats), two ways of deciding a pair, and the pairs they are compared on (every
// generator's, and pairs of special magnitudes).
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <random>
#include <string>

#include "generators/generator.h"
#include "oracle/oracle.h"

namespace wtcheck {

// Two results, field by field, the floats by their bits.
inline void expect_same(const oracle::PairResult& a, const oracle::PairResult& b, const std::string& where) {
  EXPECT_EQ(a.category, b.category) << where;
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a.edge_sign[k], b.edge_sign[k]) << where;
    EXPECT_EQ(a.edge_robust[k], b.edge_robust[k]) << where;
  }
  EXPECT_EQ(a.facing, b.facing) << where;
  EXPECT_EQ(a.facing_robust, b.facing_robust) << where;
  EXPECT_EQ(a.range_robust, b.range_robust) << where;
  EXPECT_EQ(a.premise, b.premise) << where;
  EXPECT_EQ(a.in_band, b.in_band) << where;
  EXPECT_EQ(a.in_band_cull, b.in_band_cull) << where;
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.t), std::bit_cast<std::uint32_t>(b.t)) << where;
  EXPECT_EQ(a.t_bounded, b.t_bounded) << where;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.t_lo), std::bit_cast<std::uint64_t>(b.t_lo)) << where;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.t_hi), std::bit_cast<std::uint64_t>(b.t_hi)) << where;
}

// Two ways of deciding one pair (`a(stats)`, `b(stats)`): the same result, the same stats.
template <class A, class B>
inline void expect_same_decision(const A& a, const B& b, const std::string& where) {
  oracle::Stats s1, s2;
  expect_same(a(s1), b(s2), where);
  EXPECT_EQ(s1.pairs, s2.pairs) << where;
  EXPECT_EQ(s1.exact_path, s2.exact_path) << where;
  EXPECT_EQ(s1.exact_t, s2.exact_t) << where;
}

// Every pair of the first 300 cases of every generator with `seed`: `fn(ray, triangle, where)`.
template <class Fn>
inline void for_each_generator_pair(std::uint64_t seed, const Fn& fn) {
  for (const GeneratorInfo& g : all_generators())
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Case c = g.make(seed, i);
      for (const Triangle& t : c.triangles) fn(c.ray, t, std::string(g.name) + " case " + std::to_string(i));
    }
}

// Pairs of special magnitudes, `fn(ray, triangle, n)` for the n-th of `count`.
template <class Fn>
inline void for_each_special_pair(int count, const Fn& fn) {
  // For a ray close to an axis the sheared x and y are about the world offsets and z' the
  // offset over the major component, so offsets at the ends of
  // [2^-16, 2^16] and [2^-15, 2^15] (z scaled by the major component) meet the ends of the
  // moderate boxes; the minor components are 0, subnormal, near 2^-100 or moderate, the
  // major one from 2^-149 to past 2^126, which leaves quotients and products tiny (a minor
  // one of 2^-100 over a major one of 2^30 is a tiny shear constant) or 1 / Dz infinite.
  std::mt19937_64 rng(23);
  const float magnitudes[] = {0.0f,           0x1p-17f,        0x1.fffffep-17f, 0x1p-16f, 0x1.000002p-16f,
                              0x1p-15f,       0x1.000002p-15f, 0.75f,           1.0f,     0x1.fffffep14f,
                              0x1p15f,        0x1.000002p15f,  0x1.fffffep15f,  0x1p16f,  0x1p17f,
                              0x1p-140f,      0x1p60f,         0x1p100f};
  const float minor[] = {0.0f, 0x1p-149f, 0x1p-126f, 0x1p-101f, 0x1p-100f, 0x1.000002p-100f, 0x1p-60f, 0.25f, 1.0f};
  const float major[] = {1.0f,    0x1p-149f, 0x1p-130f, 0x1p-101f, 0x1p-60f,   0x1p-20f,
                         0x1p20f, 0x1p30f,   0x1p50f,   0x1p60f,   0x1.8p126f, 0x1p127f};
  // Mostly well inside the range, so that whole pairs of moderate boxes are common.
  const float inside[] = {0.75f, 1.0f, 1.5f, 0x1p-14f, 0x1p14f};
  std::uniform_int_distribution<std::size_t> pm(0, std::size(magnitudes) - 1), pi(0, std::size(inside) - 1),
      pd(0, std::size(minor) - 1), pj(0, std::size(major) - 1);
  std::uniform_int_distribution<int> coin(0, 1), axis(0, 2), quarter(0, 3);
  auto sgn = [&] { return coin(rng) ? -1.0f : 1.0f; };
  for (int n = 0; n < count; ++n) {
    const int kz = axis(rng);
    Vec3f dir;
    for (int k = 0; k < 3; ++k) dir[k] = sgn() * (k == kz ? major[pj(rng)] : minor[pd(rng)]);
    Vec3f org;
    for (int k = 0; k < 3; ++k) org[k] = coin(rng) ? 0.0f : sgn() * magnitudes[pm(rng)];
    Triangle t;
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) {
        const float m = quarter(rng) == 0 ? magnitudes[pm(rng)] : inside[pi(rng)];
        const float offset = k == kz ? float(double(m) * std::fabs(double(dir[kz]))) : m;
        t[v][k] = org[k] + sgn() * (std::isfinite(offset) ? offset : 1.0f);
      }
    fn(Ray{org, dir, 0.0f, INFINITY}, t, n);
  }
}

}  // namespace wtcheck
