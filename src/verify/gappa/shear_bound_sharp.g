# The Section 3.3 shear bound with a sharper constant: the same computation and the same
# hypotheses H1-H4 as shear_bound.g (read the comments there), and
#   |x' - X| <= 3.5625 eps (|x - Px| + |z - Pz|),   eps = 2^-24.
# Only the constant (57 * 2^-28 = 3.5625 * 2^-24) and the number of pieces that
# |x - Px| / (|x - Px| + |z - Pz|) is split into (64) change.
# First-order analysis gives 3.5 eps: 2 eps |x - Px| from the two roundings that touch
# x - Px, and 3.5 eps |z - Pz| from |Sx - Dx/Dz| <= 2^-25 (Sx lies in [-1, 1]), the roundings
# of z - Pz and of the product, and the last subtraction. Gappa approaches 3.5 eps + O(eps^2)
# as the split gets finer (3.547 eps with 64 pieces); 3.5 eps itself is not provable this
# way. So the paper's 5 eps holds with about 1.4 eps to spare.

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
F = d1 - p - X;
r = |a| / N;

{ x in [-1b100, 1b100] /\ px in [-1b100, 1b100] /\ z in [-1b100, 1b100] /\ pz in [-1b100, 1b100]   # H1
  /\ s in [-1, 1]                                                                                    # H2
  /\ p -/ P in [-1b-24, 1b-24]                                                                        # H3 no underflow
  /\ N >= 1b-149                                                                                      # H4
  /\ sa in [-1, 1] /\ @FIX(sa, 0) /\ a - sa * |a| in [0, 0]
  /\ sb in [-1, 1] /\ @FIX(sb, 0) /\ b - sb * |b| in [0, 0]
  -> (xp - X) / N in [-57b-28, 57b-28] }

|b| / N -> 1 - r { N <> 0 };
a / N -> (a - sa * |a|) / N + sa * r { N <> 0 };
b / N -> (b - sb * |b|) / N + sb * (|b| / N) { N <> 0 };
(xp - X) / N -> (xp - (d1 - p)) / N + F / N { N <> 0 };
F / N -> (d1 - a) / N - (p - P) / N - (S - s) * (d2 / N) - s * ((d2 - b) / N) { N <> 0 };
(d1 - p) / N -> F / N + X / N { N <> 0 };
X / N -> a / N - s * (b / N) { N <> 0 };
d2 / N -> (d2 - b) / N + b / N { N <> 0 };
P / N -> S * (d2 / N) { N <> 0 };
$ r in 64, sa in (-0.5, 0.5), sb in (-0.5, 0.5);
