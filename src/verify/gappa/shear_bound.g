# Section 3.3 of Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection" (JCGT 2013):
# the error of the translated and sheared x coordinate is at most 5 eps (|x - Px| + |z - Pz|).
#
# Kernel arithmetic (binary32, round to nearest even, no FMA; Gappa's float<ieee_32,ne>
# has gradual underflow and no overflow):
#   S  = round(Dx / Dz)                 the shear constant Sx
#   d1 = x (-) Px,  d2 = z (-) Pz       the translation
#   p  = S (x) d2
#   x' = d1 (-) p
# Exact value: X = (x - Px) - (Dx/Dz) (z - Pz), in real arithmetic.
#
# Proved: (x' - X) / (|x - Px| + |z - Pz|) in [-5 eps, 5 eps], eps = 2^-24, i.e.
#   |x' - X| <= 5 eps (|x - Px| + |z - Pz|),
# under these hypotheses (all stated in the formula below):
#   H1  x, Px, z, Pz, Dx, Dz are binary32 numbers, |x|, |Px|, |z|, |Pz| <= 2^100.
#       Every intermediate then stays below 2^103 (proved as well), far from binary32
#       overflow (2^128), so Gappa's overflow-free format is exact here.
#   H2  |Dx / Dz| <= 1 (kz is the dominant axis, so |Dx| <= |Dz|, Dz != 0). Only |Sx| <= 1
#       is used; the paper's "|Sx| in [1/2, 1]" is wrong (Sx = 0 for Dx = 0) and not needed.
#   H3  NO UNDERFLOW in the product: p = (S * d2) (1 + e) with |e| <= 2^-24. This holds
#       whenever the exact product S * d2 is 0 or at least 2^-126 in magnitude (binary32's
#       normal range), e.g. when |Dx/Dz| >= 2^-24 and |z - Pz| >= 2^-100, or Dx = 0 or
#       z = Pz. It is the only place where underflow matters: d1, d2 and x' are
#       differences of binary32 numbers, which Gappa proves are rounded with relative error
#       2^-24 even when subnormal (a subnormal difference of two floats is exact), and the
#       rounding of S enters only through the absolute error |S - Dx/Dz| <= 2^-25.
#       Without H3 the bound is false: counterexamples.g has x = Px = Pz = 0,
#       z = 3 * 2^-149, Dx = 1, Dz = 2, where |x' - X| = 2^-150 and the bound is ~2^-169.
#       shear_bound_subnormal.g proves the bound with an added 2^-150 instead of H3.
#   H4  |x - Px| + |z - Pz| >= 2^-149, i.e. not both differences zero (they are multiples
#       of 2^-149). When both are zero, d1 = d2 = p = x' = X = 0 and there is nothing to bound.
#   sa, sb are sign witnesses, not restrictions: for every real a there is sa in {-1, 0, 1}
#   with a = sa |a| (take sa = sign(a)); likewise sb for b. They let Gappa replace a / N by
#   sa * |a| / N.
#
# The proof is Gappa's: the hints below only say how to decompose the error; each rewriting
# is a field identity that Gappa checks (it warns "not trivially equal" otherwise; the test
# treats that as a failure). The same decomposition proves the sharper constant 3.5625 eps
# (shear_bound_sharp.g); 3.5 eps + O(eps^2) is what the analysis gives, so 5 eps has about
# 1.4 eps of slack.

@rnd = float<ieee_32, ne>;

x = rnd(x_); px = rnd(px_); z = rnd(z_); pz = rnd(pz_); dx = rnd(dx_); dz = rnd(dz_);
s = dx / dz;                 # exact shear constant
S = rnd(s);                  # Sx as the kernel stores it
a = x - px;  b = z - pz;     # exact translations
d1 = rnd(a); d2 = rnd(b);    # computed translations
P = S * d2;
p = rnd(P);
xp = rnd(d1 - p);            # x'
X = a - s * b;               # exact sheared coordinate
N = |a| + |b|;
F = d1 - p - X;              # error before the last subtraction is rounded
r = |a| / N;

{ x in [-1b100, 1b100] /\ px in [-1b100, 1b100] /\ z in [-1b100, 1b100] /\ pz in [-1b100, 1b100]   # H1
  /\ s in [-1, 1]                                                                                    # H2
  /\ p -/ P in [-1b-24, 1b-24]                                                                        # H3 no-underflow hypothesis
  /\ N >= 1b-149                                                                                      # H4
  /\ sa in [-1, 1] /\ @FIX(sa, 0) /\ a - sa * |a| in [0, 0]                                           # sign witness of a
  /\ sb in [-1, 1] /\ @FIX(sb, 0) /\ b - sb * |b| in [0, 0]                                           # sign witness of b
  -> (xp - X) / N in [-5b-24, 5b-24]
  /\ |p| <= 1b102 /\ |xp| <= 1b103 }

# |a| / N + |b| / N = 1: the correlation the bound needs.
|b| / N -> 1 - r { N <> 0 };
a / N -> (a - sa * |a|) / N + sa * r { N <> 0 };
b / N -> (b - sb * |b|) / N + sb * (|b| / N) { N <> 0 };
# x' - X = (rounding of the last subtraction) + F, and F splits into the four other roundings.
(xp - X) / N -> (xp - (d1 - p)) / N + F / N { N <> 0 };
F / N -> (d1 - a) / N - (p - P) / N - (S - s) * (d2 / N) - s * ((d2 - b) / N) { N <> 0 };
(d1 - p) / N -> F / N + X / N { N <> 0 };
X / N -> a / N - s * (b / N) { N <> 0 };
d2 / N -> (d2 - b) / N + b / N { N <> 0 };
P / N -> S * (d2 / N) { N <> 0 };
# Split |a| / N into 16 pieces and the signs into their three values (signs last: Gappa
# handles this order best).
$ r in 16, sa in (-0.5, 0.5), sb in (-0.5, 0.5);
