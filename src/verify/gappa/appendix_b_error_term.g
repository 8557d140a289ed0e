# Appendix B of Woop, Benthin, Wald (JCGT 2013): the per-ray error term of the conservative
# traversal, near side, x dimension (y is the same with ky for kx). The appendix computes
#   lower   = Dn(|org - box.lower|),  upper = Up(|org - box.upper|)      (per component)
#   max_z   = max(lower[kz], upper[kz])
#   err     = Up(lower[kx] (+) max_z)                                   err_near_x
#   shift   = Up(eps (x) err),  eps = 5 (x) 2^-24                         Up(eps*err_near_x)
# with Up(a) = a (x) (1 + 2^-23), Dn(a) = a (x) (1 - 2^-23) (appendix_b_rounding.g), and
# wants shift >= 5 eps (|Kxmin - Px| + max(|Kzmin - Pz|, |Kzmax - Pz|)), eps = 2^-24, the
# Section 3.3 extension.
#
# That inequality is FALSE as written: lower[] is rounded DOWN (Dn), so the computed term
# can fall short. counterexamples.g proves an instance (Px = Pz = Kzmax = 0,
# Kxmin = 0x1.d5509ap+0, Kzmin = -0x1.aaf964p+2) where shift is below 5 eps (...) by
# 9 * 2^-47, about 1.3 * 2^-24 relatively.
#
# Proved instead, with A = |Kxmin - Px|, Z0 = |Kzmin - Pz|, Z1 = |Kzmax - Pz|:
#   shift >= 5 eps (1 - 2^-21) (A + Z0)   and   shift >= 5 eps (1 - 2^-21) (A + Z1),
# hence shift >= 5 eps (1 - 2^-21) (A + max(Z0, Z1)). The shortfall is at most a relative
# 2^-21 (Gappa's proof gives 6 * 2^-24), so the term still covers the real shear error, which
# shear_bound_sharp.g bounds by 3.5625 eps (...) < 5 (1 - 2^-21) eps (...).
# Hypotheses:
#   - Px, Pz, Kxmin, Kzmin, Kzmax are binary32 numbers in [-2^100, 2^100].
#   - mz, the computed max_z, is a float >= lower[kz] and >= upper[kz] (true of the max).
#     Assuming only these two inequalities covers both branches of the max at once.
#   - A + Z0 >= 2^-149 and A + Z1 >= 2^-149 (not zero; they are multiples of 2^-149).
#   - NO UNDERFLOW: each of the seven roundings after the subtractions (the three Up/Dn of
#     the distances, the sum, Up of it, the product by eps and its Up) has relative error at
#     most 2^-24, i.e. its exact result is 0 or at least 2^-126 in magnitude. The
#     subtractions and |.| need no hypothesis (differences of floats).
#   - |round(p - k)| = round(|p - k|): round to nearest even is symmetric, so the absolute
#     value of the rounded difference is modelled as the rounded absolute difference.

@rnd = float<ieee_32, ne>;

px = rnd(px_); kx = rnd(kx_); pz = rnd(pz_); k0 = rnd(k0_); k1 = rnd(k1_);
mz = rnd(mz_);
pp = rnd(1 + 1b-23);
mm = rnd(1 - 1b-23);
e5 = rnd(5b-24);
A = |kx - px|; Z0 = |k0 - pz|; Z1 = |k1 - pz|;
ax = rnd(A); a0 = rnd(Z0); a1 = rnd(Z1);     # |org - box| per component, rounded
lxe = ax * mm; lx = rnd(lxe);                # lower[kx] = Dn(...)
lze = a0 * mm; lz = rnd(lze);                # lower[kz] = Dn(...)
uze = a1 * pp; uz = rnd(uze);                # upper[kz] = Up(...)
se = lx + mz; s = rnd(se);                   # lower[kx] + max_z
erre = s * pp; err = rnd(erre);              # err_near_x
qe = e5 * err; q = rnd(qe);                  # eps * err_near_x
Ge = q * pp; G = rnd(Ge);                    # Up(eps * err_near_x)
T = e5 * ((lx + mz) * pp) * pp;
N0 = A + Z0; N1 = A + Z1;
r0 = A / N0; r1 = A / N1;

{ px in [-1b100, 1b100] /\ kx in [-1b100, 1b100] /\ pz in [-1b100, 1b100] /\ k0 in [-1b100, 1b100] /\ k1 in [-1b100, 1b100]
  /\ mz in [0, 1b103] /\ mz - lz >= 0 /\ mz - uz >= 0
  /\ N0 >= 1b-149 /\ N1 >= 1b-149
  /\ lx -/ lxe in [-1b-24, 1b-24] /\ lz -/ lze in [-1b-24, 1b-24] /\ uz -/ uze in [-1b-24, 1b-24]   # no underflow
  /\ s -/ se in [-1b-24, 1b-24] /\ err -/ erre in [-1b-24, 1b-24]                                     # no underflow
  /\ q -/ qe in [-1b-24, 1b-24] /\ G -/ Ge in [-1b-24, 1b-24]                                         # no underflow
  -> e5 = 5b-24
  /\ G / N0 >= 10485755b-45 /\ G / N1 >= 10485755b-45 }   # 10485755b-45 = 5 * 2^-24 * (1 - 2^-21)

Z0 / N0 -> 1 - r0 { N0 <> 0 };
Z1 / N1 -> 1 - r1 { N1 <> 0 };
(A * mm) / N0 -> mm * r0 { N0 <> 0 };
(A * mm) / N1 -> mm * r1 { N1 <> 0 };
(Z0 * mm) / N0 -> mm * (1 - r0) { N0 <> 0 };
(Z1 * pp) / N1 -> pp * (1 - r1) { N1 <> 0 };
# lower[kx] + max_z >= Dn-ish(A) + Dn-ish(Z0), and >= Dn-ish(A) + Up-ish(Z1).
(lx + mz) / N0 -> mm + (lx - A * mm) / N0 + (mz - lz) / N0 + (lz - Z0 * mm) / N0 { N0 <> 0 };
(lx + mz) / N1 -> mm + (lx - A * mm) / N1 + (mz - uz) / N1 + (uz - Z1 * pp) / N1 + (pp - mm) * (1 - r1) { N1 <> 0 };
# The four roundings after the sum, as one relative error.
G / T -> 1 + (G - T) / T { T <> 0 };
G / N0 -> (G / T) * (e5 * pp * pp) * ((lx + mz) / N0) { N0 <> 0, T <> 0 };
G / N1 -> (G / T) * (e5 * pp * pp) * ((lx + mz) / N1) { N1 <> 0, T <> 0 };
