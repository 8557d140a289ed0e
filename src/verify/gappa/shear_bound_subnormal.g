# The Section 3.3 shear bound without the no-underflow hypothesis: subnormal intermediates
# cost at most one absolute term, half the smallest subnormal.
#
# Same computation as shear_bound.g (read the comments there):
#   x' = (x (-) Px) (-) (round(Dx/Dz) (x) (z (-) Pz)),  X = (x - Px) - (Dx/Dz)(z - Pz).
# Proved:
#   |x' - X| <= 5 eps (|x - Px| + |z - Pz|) + 2^-150,   eps = 2^-24,
# written as (x' - X) / M in [-eps, eps] with M = 5 (|x - Px| + |z - Pz|) + 2^-126
# (eps * M is the right-hand side), under H1, H2 and H4 of shear_bound.g only: no hypothesis
# on underflow.
#
# Why 2^-150: the only rounding whose relative error can exceed 2^-24 is the product
# p = Sx (x) (z (-) Pz); when it is subnormal its absolute error is at most 2^-150 (half of
# 2^-149). The other roundings are differences of floats (exact when subnormal) or Sx, whose
# error is bounded absolutely anyway. The term cannot be dropped, and 2^-150 is essentially
# the least that works: in counterexamples.g, x = Px = Pz = 0, z = 3 * 2^-149, Dx = 1,
# Dz = 2 give |x' - X| = 2^-150 exactly while 5 eps (|x - Px| + |z - Pz|) is about 2^-169.
#
# Hints: as in shear_bound.g, plus t = N / M (the share of the relative part) and a split of
# the product at +-2^-125: below it Gappa uses the absolute error 2^-150 of the product,
# above it the relative error 2^-24.

@rnd = float<ieee_32, ne>;

x = rnd(x_); px = rnd(px_); z = rnd(z_); pz = rnd(pz_); dx = rnd(dx_); dz = rnd(dz_);
s = dx / dz;
S = rnd(s);
a = x - px;  b = z - pz;
d1 = rnd(a); d2 = rnd(b);
P = S * d2;
p = rnd(P);
xp = rnd(d1 - p);
X = a - s * b;
N = |a| + |b|;
c = 1b-126;                                   # the absolute term, scaled: eps * c = 2^-150
M = 5 * N + c;
H = (d1 - a) - (S - s) * d2 - s * (d2 - b);   # the roundings other than the product and the last one
G = d1 - p - X;
r = |a| / N;
t = N / M;

{ x in [-1b100, 1b100] /\ px in [-1b100, 1b100] /\ z in [-1b100, 1b100] /\ pz in [-1b100, 1b100]   # H1
  /\ s in [-1, 1]                                                                                    # H2
  /\ N >= 1b-149                                                                                      # H4
  /\ sa in [-1, 1] /\ @FIX(sa, 0) /\ a - sa * |a| in [0, 0]                                           # sign witness of a
  /\ sb in [-1, 1] /\ @FIX(sb, 0) /\ b - sb * |b| in [0, 0]                                           # sign witness of b
  -> (xp - X) / M in [-1b-24, 1b-24] }

|b| / N -> 1 - r { N <> 0 };
a / N -> (a - sa * |a|) / N + sa * r { N <> 0 };
b / N -> (b - sb * |b|) / N + sb * (|b| / N) { N <> 0 };
(xp - X) / M -> (xp - (d1 - p)) / M + H / M - (p - P) / M { M <> 0 };
H / M -> (H / N) * t { N <> 0, M <> 0 };
H / N -> (d1 - a) / N - (S - s) * (d2 / N) - s * ((d2 - b) / N) { N <> 0 };
(d1 - p) / M -> G / M + (X / N) * t { N <> 0, M <> 0 };
G / M -> H / M - (p - P) / M { M <> 0 };
X / N -> a / N - s * (b / N) { N <> 0 };
d2 / N -> (d2 - b) / N + b / N { N <> 0 };
P / M -> S * (d2 / N) * t { N <> 0, M <> 0 };
t -> 1 / (5 + c / N) { N <> 0, M <> 0 };
# c / M = 1 - 5 t: the absolute part of the product's error, scaled.
(p - P) / M -> ((p - P) / c) * (1 - 5 * t) { M <> 0 };
$ P in (-1b-125, 1b-125), t in 8, r in 4, sa in (-0.5, 0.5), sb in (-0.5, 0.5);
