# Appendix B of Woop, Benthin, Wald (JCGT 2013), continued from appendix_b_rounding.g
# (read the comments there for Up, Dn, p = 1 + 2^-23, m = 1 - 2^-23).
#
# What the appendix needs from Up and Dn is not only Up(a) > a for a float a, but that a
# value computed with round to nearest, then pushed by Up (Dn), bounds the exact value:
# Proved, for every real y with 2^-126 <= y <= 2^127 (its rounding c = round(y) is normal):
#   Dn(c) <= y <= Up(c),
# and, on the way, 2^-24 <= (Up(c) - c) / c <= 2^-22, -2^-22 <= (Dn(c) - c) / c <= -2^-24.
# The naive relative-error argument gives only Up(c) >= y (1 - 2^-46): it needs the
# discreteness of the floats (Up(c) is at least the next float above c, while y is within
# half an ulp of c), which Gappa finds through the hints below.
#@-Echange-threshold=0

@rnd = float<ieee_32, ne>;

c = rnd(y);
pp = rnd(1 + 1b-23);
mm = rnd(1 - 1b-23);
Uc = rnd(c * pp);
Dc = rnd(c * mm);

{ y in [1b-126, 1b127]
  -> (Uc - c) / c in [1b-24, 1b-22] /\ (Dc - c) / c in [-1b-22, -1b-24]
  /\ Uc - y >= 0 /\ Dc - y <= 0 }

(Uc - c) / c -> ((Uc - c * pp) / (c * pp)) * pp + (pp - 1) { c <> 0 };
Uc - c -> ((Uc - c) / c) * c { c <> 0 };
(Dc - c) / c -> ((Dc - c * mm) / (c * mm)) * mm + (mm - 1) { c <> 0 };
Dc - c -> ((Dc - c) / c) * c { c <> 0 };
# Up(c) - y = c ((Up(c) - c)/c - 2^-24) + y (((c - y)/y)(1 + 2^-24) + 2^-24): the first term is
# >= 0 by the bound above, the second because |c - y| <= 2^-24 y. Likewise for Dn.
Uc - y -> c * ((Uc - c) / c - 1b-24) + y * (((c - y) / y) * (1 + 1b-24) + 1b-24) { c <> 0, y <> 0 };
Dc - y -> c * ((Dc - c) / c + 1b-24) + y * (((c - y) / y) * (1 - 1b-24) - 1b-24) { c <> 0, y <> 0 };
