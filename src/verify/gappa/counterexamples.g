# Concrete inputs on which the paper's statements fail outside the hypotheses of the other
# scripts. Gappa computes the binary32 results exactly (every input is a single value) and
# proves the failure, so these are proofs too.
#
# (1) Section 3.3 without the no-underflow hypothesis (H3 of shear_bound.g):
#     x = Px = Pz = 0, z = 3 * 2^-149 (subnormal), Dx = 1, Dz = 2, so Sx = 1/2.
#     p = Sx (x) (z (-) Pz) = round(1.5 * 2^-149) = 2^-148 (a tie, to even): the product's
#     relative error is 1/3, not <= 2^-24. x' = -2^-148, X = -1.5 * 2^-149, so
#     |x' - X| = 2^-150 while 5 eps (|x - Px| + |z - Pz|) = 15 * 2^-173: the ratio
#     (x' - X) / (|x - Px| + |z - Pz|) is -1/6, against the claimed [-5 * 2^-24, 5 * 2^-24].
#     The error is exactly the 2^-150 that shear_bound_subnormal.g allows.
# (2) Appendix B's Up and Dn on subnormals: a = 2^-127 and a = 2^-149 round back to
#     themselves, Up(a) = Dn(a) = a (for 2^-127 the product lies halfway and ties to a).
# (3) Appendix B's per-ray term as written (appendix_b_error_term.g): Px = Pz = Kzmax = 0,
#     Kxmin = 0x1.d5509ap+0, Kzmin = -0x1.aaf964p+2, so max_z = lower[kz] and
#     upper[kz] = 0. Then Up(eps * err_near_x) falls short of
#     5 eps (|Kxmin - Px| + |Kzmin - Pz|) (about 2.5346e-06) by exactly 9 * 2^-47 (6.4e-14);
#     the goal states it with the margin 2^-45.

@rnd = float<ieee_32, ne>;

# (1)
x = rnd(x_); px = rnd(px_); z = rnd(z_); pz = rnd(pz_); dx = rnd(dx_); dz = rnd(dz_);
s = dx / dz;
S = rnd(s);
sa = x - px;  sb = z - pz;
d1 = rnd(sa); d2 = rnd(sb);
P = S * d2;
p = rnd(P);
xp = rnd(d1 - p);
X = sa - s * sb;
N = |sa| + |sb|;

# (2)
u = rnd(u_); v = rnd(v_);
pp = rnd(1 + 1b-23);
mm = rnd(1 - 1b-23);

# (3)
kpx = rnd(kpx_); kx = rnd(kx_); kpz = rnd(kpz_); k0 = rnd(k0_); k1 = rnd(k1_);
e5 = rnd(5b-24);
A = |kx - kpx|; Z0 = |k0 - kpz|; Z1 = |k1 - kpz|;
lx = rnd(rnd(A) * mm);
lz = rnd(rnd(Z0) * mm);
uz = rnd(rnd(Z1) * pp);
err = rnd(rnd(lx + lz) * pp);            # max_z = max(lower[kz], upper[kz]) = lower[kz], as upper[kz] = 0
G = rnd(rnd(e5 * err) * pp);

{ x_ in [0, 0] /\ px_ in [0, 0] /\ z_ in [3b-149, 3b-149] /\ pz_ in [0, 0] /\ dx_ in [1, 1] /\ dz_ in [2, 2]
  /\ u_ in [1b-127, 1b-127] /\ v_ in [1b-149, 1b-149]
  /\ kpx_ in [0, 0] /\ kpz_ in [0, 0] /\ k1_ in [0, 0]
  /\ kx_ in [0x1.d5509ap+0, 0x1.d5509ap+0] /\ k0_ in [-0x1.aaf964p+2, -0x1.aaf964p+2]
  -> S in [1b-1, 1b-1] /\ p in [1b-148, 1b-148] /\ (p - P) / P in [1b-2, 1b-1]
  /\ xp - X in [-1b-150, -1b-150] /\ N in [3b-149, 3b-149] /\ (xp - X) / N <= -1b-3
  /\ rnd(u * pp) - u in [0, 0] /\ rnd(u * mm) - u in [0, 0] /\ rnd(v * pp) - v in [0, 0] /\ rnd(v * mm) - v in [0, 0]
  /\ uz in [0, 0] /\ lz - uz >= 0 /\ G - 5b-24 * (A + Z0) <= -1b-45 }
