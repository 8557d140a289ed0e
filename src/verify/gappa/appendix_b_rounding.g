# Appendix B of Woop, Benthin, Wald (JCGT 2013): rounding a float up or down by (at least)
# one ulp without switching the rounding mode, by multiplying with p = 1 + 2^-23 or
# m = 1 - 2^-23 in round to nearest even (binary32; Gappa's float<ieee_32,ne>, which has
# subnormals and no overflow):
#   Up(a) = a (x) p,  Dn(a) = a (x) m           "fast rounding for positive numbers"
#   up(a) = a > 0 ? a (x) p : a (x) m,  dn(a) = a > 0 ? a (x) m : a (x) p
#
# Proved:
#  (1) p and m are binary32 numbers (the constants are exact).
#  (2) For every binary32 a with 2^-127 < a <= 2^127 (this contains the whole normal range
#      [2^-126, 2^127]; the lower end written below is the float after 2^-127):
#        2^-24 <= (Up(a) - a) / a <= 2^-22   and   -2^-22 <= (Dn(a) - a) / a <= -2^-24.
#      So Up(a) > a and Dn(a) < a. Up(a) and Dn(a) are floats, so Up(a) is at least the
#      next float above a and Dn(a) at most the next one below: "one ulp" follows with no
#      further proof. (Gappa has no ulp function; the relative form is what it can state.
#      It proves the lower bound 2^-24 exactly, through the discreteness of the floats.)
#  (3) The same for negative b with -2^127 <= b < -2^-127: up(b) = b (x) m > b and
#      dn(b) = b (x) p < b, with the same relative margins.
#  (4) is in appendix_b_round_to_nearest.g: Dn(round(y)) <= y <= Up(round(y)) for reals y.
#
# Not proved, because false (counterexamples.g proves the values): for subnormal
# a <= 2^-127 the product rounds back to a, Up(a) = Dn(a) = a (e.g. a = 2^-127, where
# a * p lies exactly halfway and ties to the even a, and a = 2^-149). For a in
# (2^127, FLT_MAX], binary32 Up(a) overflows to +inf (still > a); Gappa's format has no
# overflow, so that range is left out.
#
# -Echange-threshold=0 keeps Gappa from discarding the small improvements (2^-24 - 2^-47 to
# 2^-24) that the discreteness argument brings.
#@-Echange-threshold=0

@rnd = float<ieee_32, ne>;

a = rnd(a_);                 # positive float
b = rnd(b_);                 # negative float
pp = rnd(1 + 1b-23);
mm = rnd(1 - 1b-23);

Ua = rnd(a * pp);  Da = rnd(a * mm);
ub = rnd(b * mm);  db = rnd(b * pp);

{ a in [4194305b-149, 1b127] /\ b in [-1b127, -4194305b-149]
  -> pp = 1 + 1b-23 /\ mm = 1 - 1b-23
  /\ (Ua - a) / a in [1b-24, 1b-22] /\ (Da - a) / a in [-1b-22, -1b-24]
  /\ (ub - b) / b in [-1b-22, -1b-24] /\ (db - b) / b in [1b-24, 1b-22] }

# Relative error of the product, then back to the difference (the discreteness argument
# runs through the difference, whose possible values are multiples of the ulp).
(Ua - a) / a -> ((Ua - a * pp) / (a * pp)) * pp + (pp - 1) { a <> 0 };
Ua - a -> ((Ua - a) / a) * a { a <> 0 };
(Da - a) / a -> ((Da - a * mm) / (a * mm)) * mm + (mm - 1) { a <> 0 };
Da - a -> ((Da - a) / a) * a { a <> 0 };
(ub - b) / b -> ((ub - b * mm) / (b * mm)) * mm + (mm - 1) { b <> 0 };
ub - b -> ((ub - b) / b) * b { b <> 0 };
(db - b) / b -> ((db - b * pp) / (b * pp)) * pp + (pp - 1) { b <> 0 };
db - b -> ((db - b) / b) * b { b <> 0 };
