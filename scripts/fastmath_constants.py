#!/usr/bin/env python3
"""Prints the constants of src/fastmath.rs, computed with mpmath at 60 digits.

    python3 scripts/fastmath_constants.py

- the Cody-Waite split of pi/2 into P1 + P2 + P3 (P1 and P2 with 33 significant
  bits, so k*P1 and k*P2 are exact for |k| < 2**20; P3 rounded to 53 bits);
- for atan: the breakpoints c_j = f64(tan(j*pi/12)), j = 0..3, with atan(c_j)
  of the exact f64 c_j as a double-double (hi, lo), and the switch points
  tan((2j+1)*pi/24);
- pi/2 and pi as double-doubles.
"""
from mpmath import mp, mpf, pi, atan, tan

mp.dps = 60


def round_bits(x, bits):
    m, e = mp.frexp(x)
    return mp.ldexp(mp.nint(m * mpf(2) ** bits), e - bits)


def dd(x):
    hi = float(x)
    return hi, float(x - mpf(hi))


half_pi = pi / 2
p1 = round_bits(half_pi, 33)
p2 = round_bits(half_pi - p1, 33)
p3 = round_bits(half_pi - p1 - p2, 53)
print(f"P1 = {float(p1)!r}\nP2 = {float(p2)!r}\nP3 = {float(p3)!r}")
print(f"left out of pi/2: {mp.nstr(half_pi - p1 - p2 - p3, 3)}")
print(f"2/pi = {float(2 / pi)!r}")
for j in range(4):
    c = float(tan(j * pi / 12))
    hi, lo = dd(atan(mpf(c)))
    print(f"c[{j}] = {c!r}  atan hi = {hi!r}  lo = {lo!r}")
for j in (1, 3, 5):
    print(f"tan({j} pi/24) = {float(tan(j * pi / 24))!r}")
print(f"pi/2 = {dd(pi / 2)}\npi = {dd(pi)}")
