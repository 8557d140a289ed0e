# The oracle's filter for the sign of a 3x3 determinant (oracle/exact_det.h,
# det3_filtered): with rows a, b, c it computes in double, for i = 0, 1, 2 and
# j = i + 1, k = i + 2 (mod 3),
#   p_i = b_j (x) c_k,  q_i = b_k (x) c_j,  value = sum_i a_i (x) (p_i (-) q_i),
#   magnitude = sum_i |a_i| (x) (|p_i| (+) |q_i|),
# both sums from 0 left to right (0 + x is exact), and answers sign(value) when
# |value| > 2^-48 magnitude (2^-48 magnitude is exact: a power of two, no underflow).
# Exact value: Det = sum_i a_i (b_j c_k - b_k c_j), in real arithmetic.
#
# Proved: (value - Det) / magnitude in [-2^-48, 2^-48], so an answer is the sign of Det.
# Gappa's bound is 28u (u = 2^-53; 2^-48 = 32u): it treats the six weights
# |a_i| |b_j c_k| / N below as independent, which a first-order count (5u) does not.
# Under these hypotheses (stated in the formula):
#   H1  every input is a double of magnitude at most 2^200 (exact_det's range), so nothing
#       comes near overflow and Gappa's overflow-free format is exact here.
#   H2  NO UNDERFLOW: every rounded operation has relative error at most 2^-53. For the
#       products this is the rest of the range: every input is 0 or at least 2^-200 in
#       magnitude, so b_j c_k is 0 or at least 2^-400; p_i - q_i is 0 or at least 2^-452
#       (both are multiples of 2^-452), so a_i (p_i - q_i) is 0 or at least 2^-652; and
#       |a_i| (|p_i| + |q_i|) is 0 or at least 2^-600: all normal doubles. A sum of two
#       doubles is exact where its result is subnormal and otherwise rounded with relative
#       error at most u, so the sums need no hypothesis beyond the format; they are stated
#       for Gappa. |fl(x)| = fl(|x|) (round to nearest even is symmetric), so the code's
#       |p_i| is ap_i = rnd(|P_i|) here, with the same relative error as p_i.
#       Without H2 the bound is false: a = (1, 0, 0), b = (0, 2^-538, 0),
#       c = (0, 0, 32769 2^-537) (inputs below the range) give b1 c2 = 32769 2^-1075, a tie
#       between two subnormals that rounds to 2^-1060, so value = magnitude = 2^-1060 and
#       Det = 32769 2^-1075: the ratio is -2^-15 (checked in double arithmetic too).
#   H3  N >= 2^-1070: inside the range N is 0 or at least 2^-600; when N = 0 every
#       product is 0, value is 0 and the filter answers nothing. (With N below the double
#       range Gappa cannot keep the computed magnitude away from 0.) The example above
#       meets H3.
#   sP*, sQ* are sign witnesses (a_i b_j c_k = s |a_i| |b_j c_k| with s in {-1, 0, 1}):
#   they always exist, so they restrict nothing.
#
# The hints only say how to decompose the errors; each is a field identity that Gappa
# checks. The weights W / N are bounded by [0, 1] through "the other five are
# non-negative and the six sum to 1".

@rnd = float<ieee_64, ne>;

a0 = rnd(a0_); a1 = rnd(a1_); a2 = rnd(a2_);
b0 = rnd(b0_); b1 = rnd(b1_); b2 = rnd(b2_);
c0 = rnd(c0_); c1 = rnd(c1_); c2 = rnd(c2_);

P0 = b1 * c2; Q0 = b2 * c1;
P1 = b2 * c0; Q1 = b0 * c2;
P2 = b0 * c1; Q2 = b1 * c0;
p0 = rnd(P0); q0 = rnd(Q0); p1 = rnd(P1); q1 = rnd(Q1); p2 = rnd(P2); q2 = rnd(Q2);
D0 = p0 - q0; D1 = p1 - q1; D2 = p2 - q2;
d0 = rnd(D0); d1 = rnd(D1); d2 = rnd(D2);
X0 = a0 * d0; X1 = a1 * d1; X2 = a2 * d2;
x0 = rnd(X0); x1 = rnd(X1); x2 = rnd(X2);
S1 = x0 + x1; s1 = rnd(S1);
S2 = s1 + x2; v = rnd(S2);

# |fl(x)| = fl(|x|) (round to nearest even is symmetric): the code's |p| is rnd(|P|).
ap0 = rnd(|P0|); aq0 = rnd(|Q0|); ap1 = rnd(|P1|); aq1 = rnd(|Q1|); ap2 = rnd(|P2|); aq2 = rnd(|Q2|);
G0 = ap0 + aq0; G1 = ap1 + aq1; G2 = ap2 + aq2;
g0 = rnd(G0); g1 = rnd(G1); g2 = rnd(G2);
Y0 = |a0| * g0; Y1 = |a1| * g1; Y2 = |a2| * g2;
y0 = rnd(Y0); y1 = rnd(Y1); y2 = rnd(Y2);
T1 = y0 + y1; t1 = rnd(T1);
T2 = t1 + y2; m = rnd(T2);

AP0 = a0 * P0; AQ0 = a0 * Q0; AP1 = a1 * P1; AQ1 = a1 * Q1; AP2 = a2 * P2; AQ2 = a2 * Q2;
Det = (AP0 - AQ0) + (AP1 - AQ1) + (AP2 - AQ2);
WP0 = |a0| * |P0|; WQ0 = |a0| * |Q0|; WP1 = |a1| * |P1|; WQ1 = |a1| * |Q1|; WP2 = |a2| * |P2|; WQ2 = |a2| * |Q2|;
N = |a0| * (|P0| + |Q0|) + |a1| * (|P1| + |Q1|) + |a2| * (|P2| + |Q2|);

{ |a0| <= 1b200 /\ |a1| <= 1b200 /\ |a2| <= 1b200                                 # H1
  /\ |b0| <= 1b200 /\ |b1| <= 1b200 /\ |b2| <= 1b200
  /\ |c0| <= 1b200 /\ |c1| <= 1b200 /\ |c2| <= 1b200
  /\ p0 -/ P0 in [-1b-53, 1b-53] /\ ap0 -/ |P0| in [-1b-53, 1b-53]              # H2 no underflow in b1 c2
  /\ q0 -/ Q0 in [-1b-53, 1b-53]
  /\ p1 -/ P1 in [-1b-53, 1b-53] /\ q1 -/ Q1 in [-1b-53, 1b-53]
  /\ p2 -/ P2 in [-1b-53, 1b-53] /\ q2 -/ Q2 in [-1b-53, 1b-53]
  /\ d0 -/ D0 in [-1b-53, 1b-53] /\ d1 -/ D1 in [-1b-53, 1b-53] /\ d2 -/ D2 in [-1b-53, 1b-53]
  /\ x0 -/ X0 in [-1b-53, 1b-53] /\ x1 -/ X1 in [-1b-53, 1b-53] /\ x2 -/ X2 in [-1b-53, 1b-53]
  /\ s1 -/ S1 in [-1b-53, 1b-53] /\ v -/ S2 in [-1b-53, 1b-53]
  /\ aq0 -/ |Q0| in [-1b-53, 1b-53]
  /\ ap1 -/ |P1| in [-1b-53, 1b-53] /\ aq1 -/ |Q1| in [-1b-53, 1b-53]
  /\ ap2 -/ |P2| in [-1b-53, 1b-53] /\ aq2 -/ |Q2| in [-1b-53, 1b-53]
  /\ g0 -/ G0 in [-1b-53, 1b-53] /\ g1 -/ G1 in [-1b-53, 1b-53] /\ g2 -/ G2 in [-1b-53, 1b-53]
  /\ y0 -/ Y0 in [-1b-53, 1b-53] /\ y1 -/ Y1 in [-1b-53, 1b-53] /\ y2 -/ Y2 in [-1b-53, 1b-53]
  /\ t1 -/ T1 in [-1b-53, 1b-53] /\ m -/ T2 in [-1b-53, 1b-53]
  /\ N >= 1b-1070                                                              # H3
  /\ sP0 in [-1, 1] /\ @FIX(sP0, 0) /\ AP0 - sP0 * WP0 in [0, 0]
  /\ sQ0 in [-1, 1] /\ @FIX(sQ0, 0) /\ AQ0 - sQ0 * WQ0 in [0, 0]
  /\ sP1 in [-1, 1] /\ @FIX(sP1, 0) /\ AP1 - sP1 * WP1 in [0, 0]
  /\ sQ1 in [-1, 1] /\ @FIX(sQ1, 0) /\ AQ1 - sQ1 * WQ1 in [0, 0]
  /\ sP2 in [-1, 1] /\ @FIX(sP2, 0) /\ AP2 - sP2 * WP2 in [0, 0]
  /\ sQ2 in [-1, 1] /\ @FIX(sQ2, 0) /\ AQ2 - sQ2 * WQ2 in [0, 0]
  -> (v - Det) / m in [-1b-48, 1b-48] }

WP0 / N -> 1 - (WQ0 + WP1 + WQ1 + WP2 + WQ2) / N { N <> 0 };
WQ0 / N -> 1 - (WP0 + WP1 + WQ1 + WP2 + WQ2) / N { N <> 0 };
WP1 / N -> 1 - (WP0 + WQ0 + WQ1 + WP2 + WQ2) / N { N <> 0 };
WQ1 / N -> 1 - (WP0 + WQ0 + WP1 + WP2 + WQ2) / N { N <> 0 };
WP2 / N -> 1 - (WP0 + WQ0 + WP1 + WQ1 + WQ2) / N { N <> 0 };
WQ2 / N -> 1 - (WP0 + WQ0 + WP1 + WQ1 + WP2) / N { N <> 0 };
AP0 / N -> (AP0 - sP0 * WP0) / N + sP0 * (WP0 / N) { N <> 0 };
AQ0 / N -> (AQ0 - sQ0 * WQ0) / N + sQ0 * (WQ0 / N) { N <> 0 };
AP1 / N -> (AP1 - sP1 * WP1) / N + sP1 * (WP1 / N) { N <> 0 };
AQ1 / N -> (AQ1 - sQ1 * WQ1) / N + sQ1 * (WQ1 / N) { N <> 0 };
AP2 / N -> (AP2 - sP2 * WP2) / N + sP2 * (WP2 / N) { N <> 0 };
AQ2 / N -> (AQ2 - sQ2 * WQ2) / N + sQ2 * (WQ2 / N) { N <> 0 };

(v - Det) / m -> ((v - Det) / N) / (m / N) { N <> 0, m <> 0 };
m -> N * (m / N) { N <> 0 };

(v - Det) / N -> (v - S2) / N + (s1 - S1) / N + (x0 - X0) / N + (x1 - X1) / N + (x2 - X2) / N
  + (a0 * d0 - a0 * D0) / N + (a1 * d1 - a1 * D1) / N + (a2 * d2 - a2 * D2) / N
  + (a0 * p0 - AP0) / N - (a0 * q0 - AQ0) / N + (a1 * p1 - AP1) / N - (a1 * q1 - AQ1) / N
  + (a2 * p2 - AP2) / N - (a2 * q2 - AQ2) / N { N <> 0 };
S2 / N -> (s1 - S1) / N + x0 / N + x1 / N + x2 / N { N <> 0 };
S1 / N -> x0 / N + x1 / N { N <> 0 };
x0 / N -> (x0 - X0) / N + X0 / N { N <> 0 };
x1 / N -> (x1 - X1) / N + X1 / N { N <> 0 };
x2 / N -> (x2 - X2) / N + X2 / N { N <> 0 };
X0 / N -> (a0 * d0 - a0 * D0) / N + (a0 * D0) / N { N <> 0 };
X1 / N -> (a1 * d1 - a1 * D1) / N + (a1 * D1) / N { N <> 0 };
X2 / N -> (a2 * d2 - a2 * D2) / N + (a2 * D2) / N { N <> 0 };
(a0 * D0) / N -> (a0 * p0 - AP0) / N - (a0 * q0 - AQ0) / N + AP0 / N - AQ0 / N { N <> 0 };
(a1 * D1) / N -> (a1 * p1 - AP1) / N - (a1 * q1 - AQ1) / N + AP1 / N - AQ1 / N { N <> 0 };
(a2 * D2) / N -> (a2 * p2 - AP2) / N - (a2 * q2 - AQ2) / N + AP2 / N - AQ2 / N { N <> 0 };

m / N -> 1 + (m - N) / N { N <> 0 };
(m - N) / N -> (m - T2) / N + (t1 - T1) / N + (y0 - Y0) / N + (y1 - Y1) / N + (y2 - Y2) / N
  + (|a0| * g0 - |a0| * G0) / N + (|a1| * g1 - |a1| * G1) / N + (|a2| * g2 - |a2| * G2) / N
  + (|a0| * ap0 - WP0) / N + (|a0| * aq0 - WQ0) / N + (|a1| * ap1 - WP1) / N + (|a1| * aq1 - WQ1) / N
  + (|a2| * ap2 - WP2) / N + (|a2| * aq2 - WQ2) / N { N <> 0 };
T2 / N -> (t1 - T1) / N + y0 / N + y1 / N + y2 / N { N <> 0 };
T1 / N -> y0 / N + y1 / N { N <> 0 };
y0 / N -> (y0 - Y0) / N + Y0 / N { N <> 0 };
y1 / N -> (y1 - Y1) / N + Y1 / N { N <> 0 };
y2 / N -> (y2 - Y2) / N + Y2 / N { N <> 0 };
Y0 / N -> (|a0| * g0 - |a0| * G0) / N + (|a0| * G0) / N { N <> 0 };
Y1 / N -> (|a1| * g1 - |a1| * G1) / N + (|a1| * G1) / N { N <> 0 };
Y2 / N -> (|a2| * g2 - |a2| * G2) / N + (|a2| * G2) / N { N <> 0 };
(|a0| * G0) / N -> (|a0| * ap0 - WP0) / N + (|a0| * aq0 - WQ0) / N + WP0 / N + WQ0 / N { N <> 0 };
(|a1| * G1) / N -> (|a1| * ap1 - WP1) / N + (|a1| * aq1 - WQ1) / N + WP1 / N + WQ1 / N { N <> 0 };
(|a2| * G2) / N -> (|a2| * ap2 - WP2) / N + (|a2| * aq2 - WQ2) / N + WP2 / N + WQ2 / N { N <> 0 };
