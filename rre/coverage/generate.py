#!/usr/bin/python3
"""Sequences with known limits for the rre coverage benchmark (rre/coverage/README.md).

Every sequence is computed here with mpmath at 90 significant digits, independently of the C++
code under test, and written as a levels file with the number of digits its entry names: h, the
value on each level and the exact limit (a constant column `exact`). Quadrature rules, finite
differences and ODE steppers are evaluated directly from their definitions; the limits are closed
forms, or mpmath quadrature checked against a second quadrature method. Noise, where a sequence
has it, comes from a hash of the sequence name and the level (SHA-256, Box-Muller), so that every
run writes the same bytes.

Usage: generate.py OUTDIR   (writes OUTDIR/NAME.txt for every sequence and OUTDIR/sequences.txt)
Run with Debian's /usr/bin/python3 (python3-mpmath).
"""
import hashlib
import os
import sys

import mpmath
from mpmath import mp, mpf

mp.dps = 90
WORK_DIGITS = 90


# ---- number text ---------------------------------------------------------------------------

def sci(x, digits):
    """x in scientific notation with `digits` significant digits, rounded half to even on the
    exact binary value mpmath holds: "d.ddd...e+XX"."""
    x = mpf(x)
    if x == 0:
        return "0." + "0" * (digits - 1) + "e+00"
    sign = "-" if x < 0 else ""
    a = abs(x)
    e = int(mp.floor(mp.log10(a)))
    with mp.workdps(WORK_DIGITS + 20):
        scaled = a / mpf(10) ** (e - digits + 1)
        n = int(mp.nint(scaled))
        if n >= 10 ** digits:
            e += 1
            n = int(mp.nint(a / mpf(10) ** (e - digits + 1)))
    s = str(n)
    assert len(s) == digits, (x, digits, s)
    return "%s%s.%se%s%02d" % (sign, s[0], s[1:], "-" if e < 0 else "+", abs(e))


def rounded(x, digits):
    """x rounded to `digits` significant digits (what a solver holding that many would store)."""
    return mpf(sci(x, digits))


def gaussian(name, level, which=0):
    """A standard normal deviate determined by (name, level): SHA-256 -> two uniforms -> Box-Muller."""
    digest = hashlib.sha256(("%s:%d:%d" % (name, level, which)).encode()).digest()
    u1 = (int.from_bytes(digest[0:8], "big") + mpf(1) / 2) / mpf(2) ** 64
    u2 = (int.from_bytes(digest[8:16], "big") + mpf(1) / 2) / mpf(2) ** 64
    return mp.sqrt(-2 * mp.log(u1)) * mp.cos(2 * mp.pi * u2)


# ---- the discretizations -------------------------------------------------------------------

def trapezoid(f, a, b, n):
    h = (mpf(b) - a) / n
    return h * (f(mpf(a)) / 2 + mp.fsum(f(a + i * h) for i in range(1, n)) + f(mpf(b)) / 2)


def midpoint(f, a, b, n):
    h = (mpf(b) - a) / n
    return h * mp.fsum(f(a + (i + mpf(1) / 2) * h) for i in range(n))


def simpson(f, a, b, n):
    assert n % 2 == 0
    h = (mpf(b) - a) / n
    inner = mp.fsum((4 if i % 2 else 2) * f(a + i * h) for i in range(1, n))
    return h / 3 * (f(mpf(a)) + inner + f(mpf(b)))


def integral(f, a, b, *, singular_substitution=None):
    """The exact integral by tanh-sinh quadrature, checked against Gauss-Legendre (on a smooth
    substitution when the integrand is singular): both must agree to 70 digits."""
    first = mp.quad(f, [a, b], method="tanh-sinh")
    if singular_substitution is None:
        second = mp.quad(f, [a, b], method="gauss-legendre")
    else:
        g, c, d = singular_substitution
        second = mp.quad(g, [c, d], method="gauss-legendre")
    assert abs(first - second) <= mpf(10) ** -70 * abs(first), (first, second)
    return first


def euler(f, y0, t_end, n):
    h = mpf(t_end) / n
    y, t = mpf(y0), mpf(0)
    for _ in range(n):
        y += h * f(t, y)
        t += h
    return y


def heun(f, y0, t_end, n):
    h = mpf(t_end) / n
    y, t = mpf(y0), mpf(0)
    for _ in range(n):
        k1 = f(t, y)
        k2 = f(t + h, y + h * k1)
        y += h * (k1 + k2) / 2
        t += h
    return y


def heun_double(f, y0, t_end, n):
    """Heun's method in IEEE double (Python floats): a solver's own round-off, level by level."""
    h = float(t_end) / n
    y, t = float(y0), 0.0
    for _ in range(n):
        k1 = f(t, y)
        k2 = f(t + h, y + h * k1)
        y += h * (k1 + k2) / 2
        t += h
    return mpf(y)


def rk4(f, y0, t_end, n):
    h = mpf(t_end) / n
    y, t = mpf(y0), mpf(0)
    for _ in range(n):
        k1 = f(t, y)
        k2 = f(t + h / 2, y + h / 2 * k1)
        k3 = f(t + h / 2, y + h / 2 * k2)
        k4 = f(t + h, y + h * k3)
        y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += h
    return y


# ---- the sequences -------------------------------------------------------------------------
#
# Each entry: name, kind, the orders rre is told (p0, dp: p_m = p0 + m dp), the digits written,
# a description, and a function returning (list of h, list of values, exact limit).
# Kinds: clean, absent-terms, singular, log-terms, noisy, wrong-orders, oscillating,
# few-levels, ratio-3, non-constant-ratio, pre-asymptotic, late-terms, constant, exponential
# (rre/coverage/README.md).

SEQUENCES = []


def sequence(name, kind, p0, dp, digits, description):
    def register(build):
        SEQUENCES.append(dict(name=name, kind=kind, p0=p0, dp=dp, digits=digits, description=description,
                              build=build))
        return build
    return register


def powers(base, first, last):
    return [base ** k for k in range(first, last + 1)]


@sequence("trapezoid_inverse_linear", "clean", 2, 2, 60,
          "composite trapezoid rule for the integral of 1/(2+x) over [0, 1] = ln(3/2)")
def _():
    ns = powers(2, 0, 11)
    f = lambda x: 1 / (2 + x)
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], mp.log(mpf(3) / 2)


@sequence("simpson_cosine", "clean", 4, 2, 60,
          "composite Simpson rule for the integral of cos(x) over [0, pi/2] = 1 (orders 4, 6, 8, ...)")
def _():
    ns = powers(2, 1, 11)
    return [mp.pi / 2 / n for n in ns], [simpson(mp.cos, 0, mp.pi / 2, n) for n in ns], mpf(1)


@sequence("central_difference_sine", "clean", 2, 2, 60,
          "central difference (sin(1+h) - sin(1-h))/(2h) of sin at 1 -> cos(1)")
def _():
    hs = [mpf(1) / 2 ** k for k in range(1, 13)]
    return hs, [(mp.sin(1 + h) - mp.sin(1 - h)) / (2 * h) for h in hs], mp.cos(1)


@sequence("forward_difference_exp", "clean", 1, 1, 60,
          "one-sided difference (e^h - 1)/h of e^x at 0 -> 1 (orders 1, 2, 3, ...)")
def _():
    hs = [mpf(1) / 2 ** k for k in range(1, 16)]
    return hs, [mp.expm1(h) / h for h in hs], mpf(1)


@sequence("second_difference_log", "clean", 2, 2, 60,
          "second difference (ln(2+h) - 2 ln 2 + ln(2-h))/h^2 of ln at 2 -> -1/4")
def _():
    hs = [mpf(1) / 2 ** k for k in range(1, 13)]
    return hs, [(mp.log(2 + h) - 2 * mp.log(2) + mp.log(2 - h)) / h ** 2 for h in hs], -mpf(1) / 4


@sequence("midpoint_inverse_linear", "clean", 2, 2, 60,
          "composite midpoint rule for the integral of 1/(1+x) over [0, 2] = ln 3")
def _():
    ns = powers(2, 0, 11)
    f = lambda x: 1 / (1 + x)
    return [mpf(2) / n for n in ns], [midpoint(f, 0, 2, n) for n in ns], mp.log(3)


@sequence("euler_growth", "clean", 1, 1, 60,
          "explicit Euler for y' = y, y(0) = 1, at t = 1 (that is (1+h)^(1/h)) -> e")
def _():
    ns = powers(2, 0, 14)
    return [mpf(1) / n for n in ns], [(1 + mpf(1) / n) ** n for n in ns], mp.e


@sequence("heun_gaussian", "clean", 2, 1, 60,
          "Heun's method for y' = -2 t y, y(0) = 1, at t = 1 -> e^-1 (orders 2, 3, 4, ...)")
def _():
    ns = powers(2, 1, 11)
    f = lambda t, y: -2 * t * y
    return [mpf(1) / n for n in ns], [heun(f, 1, 1, n) for n in ns], mp.exp(-1)


@sequence("rk4_cosine_rate", "clean", 4, 1, 60,
          "classical Runge-Kutta for y' = cos(t) y, y(0) = 1, at t = 1 -> e^sin(1) (orders 4, 5, 6, ...)")
def _():
    ns = powers(2, 1, 9)
    f = lambda t, y: mp.cos(t) * y
    return [mpf(1) / n for n in ns], [rk4(f, 1, 1, n) for n in ns], mp.exp(mp.sin(1))


@sequence("midpoint_arctan", "absent-terms", 2, 2, 60,
          "composite midpoint rule for the integral of 1/(1+x^2) over [0, 1] = pi/4: "
          "no h^4, h^8, h^12 terms")
def _():
    ns = powers(2, 0, 11)
    f = lambda x: 1 / (1 + x * x)
    return [mpf(1) / n for n in ns], [midpoint(f, 0, 1, n) for n in ns], mp.pi / 4


@sequence("trapezoid_flat_ends", "absent-terms", 2, 2, 60,
          "composite trapezoid rule for the integral of x^2 (1-x)^2 e^x over [0, 1] = 14 e - 38: "
          "f'(0) = f'(1) = 0, no h^2 term")
def _():
    ns = powers(2, 0, 11)
    f = lambda x: x * x * (1 - x) ** 2 * mp.exp(x)
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], 14 * mp.e - 38


@sequence("trapezoid_sqrt_exp", "singular", mpf(3) / 2, mpf(1) / 2, 60,
          "composite trapezoid rule for the integral of sqrt(x) e^x over [0, 1]: "
          "orders 1.5, 2, 2.5, 3.5, 4, ... (Navot), told p_m = 1.5 + 0.5 m")
def _():
    ns = powers(2, 0, 13)
    f = lambda x: mp.sqrt(x) * mp.exp(x)
    exact = integral(f, 0, 1, singular_substitution=(lambda t: 2 * t * t * mp.exp(t * t), 0, 1))
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], exact


@sequence("midpoint_inverse_sqrt", "singular", mpf(1) / 2, mpf(1) / 2, 60,
          "composite midpoint rule for the integral of x^(-1/2) over [0, 1] = 2: "
          "orders 0.5, 2, 4, ..., told p_m = 0.5 + 0.5 m")
def _():
    ns = powers(2, 0, 13)
    f = lambda x: 1 / mp.sqrt(x)
    return [mpf(1) / n for n in ns], [midpoint(f, 0, 1, n) for n in ns], mpf(2)


@sequence("trapezoid_x_log_x", "log-terms", 2, 2, 60,
          "composite trapezoid rule for the integral of x ln x over [0, 1] = -1/4: "
          "an h^2 ln h term that no power series holds")
def _():
    ns = powers(2, 0, 12)
    f = lambda x: x * mp.log(x) if x > 0 else mpf(0)
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], -mpf(1) / 4


@sequence("midpoint_log", "log-terms", 1, 1, 60,
          "composite midpoint rule for the integral of ln x over [0, 1] = -1: "
          "a singular integrand with h ln h terms")
def _():
    ns = powers(2, 0, 12)
    return [mpf(1) / n for n in ns], [midpoint(mp.log, 0, 1, n) for n in ns], -mpf(1)


@sequence("trapezoid_exp_noise_1e-12", "noisy", 2, 2, 40,
          "composite trapezoid rule for the integral of e^x over [0, 1] = e - 1, "
          "each value times (1 + 1e-12 z), z standard normal, written with 40 digits")
def _():
    ns = powers(2, 0, 12)
    values = [trapezoid(mp.exp, 0, 1, n) * (1 + mpf(10) ** -12 * gaussian("trapezoid_exp_noise_1e-12", g))
              for g, n in enumerate(ns)]
    return [mpf(1) / n for n in ns], values, mp.e - 1


@sequence("central_difference_exp_noise_1e-8", "noisy", 2, 2, 17,
          "central difference (e^h - e^-h)/(2h) of e^x at 0 -> 1, each value times (1 + 1e-8 z), "
          "written with 17 digits")
def _():
    hs = [mpf(1) / 2 ** k for k in range(1, 12)]
    values = [mp.sinh(h) / h * (1 + mpf(10) ** -8 * gaussian("central_difference_exp_noise_1e-8", g))
              for g, h in enumerate(hs)]
    return hs, values, mpf(1)


@sequence("simpson_gaussian_noise_1e-20", "noisy", 4, 2, 36,
          "composite Simpson rule for the integral of e^(-x^2) over [0, 1] = (sqrt(pi)/2) erf(1), "
          "each value plus 1e-20 z, written with 36 digits")
def _():
    ns = powers(2, 1, 11)
    f = lambda x: mp.exp(-x * x)
    values = [simpson(f, 0, 1, n) + mpf(10) ** -20 * gaussian("simpson_gaussian_noise_1e-20", g)
              for g, n in enumerate(ns)]
    return [mpf(1) / n for n in ns], values, mp.sqrt(mp.pi) / 2 * mp.erf(1)


@sequence("midpoint_cubic_noise_1e-30", "noisy", 2, 2, 50,
          "composite midpoint rule for the integral of 1/(1+x^3) over [0, 1] = ln(2)/3 + pi/(3 sqrt 3), "
          "each value times (1 + 1e-30 z), written with 50 digits")
def _():
    ns = powers(2, 0, 12)
    f = lambda x: 1 / (1 + x ** 3)
    values = [midpoint(f, 0, 1, n) * (1 + mpf(10) ** -30 * gaussian("midpoint_cubic_noise_1e-30", g))
              for g, n in enumerate(ns)]
    return [mpf(1) / n for n in ns], values, mp.log(2) / 3 + mp.pi / (3 * mp.sqrt(3))


@sequence("second_difference_cosine_rounded_30", "noisy", 2, 2, 60,
          "second difference of cos at 1/2 from function values rounded to 30 digits: "
          "round-off that grows as 1/h^2 -> -cos(1/2)")
def _():
    hs = [mpf(1) / 2 ** k for k in range(1, 16)]
    x = mpf(1) / 2
    c = lambda t: rounded(mp.cos(t), 30)
    values = [(c(x + h) - 2 * c(x) + c(x - h)) / h ** 2 for h in hs]
    return hs, values, -mp.cos(x)


@sequence("heun_logistic_double", "noisy", 2, 1, 17,
          "Heun's method in IEEE double for y' = y (1 - y), y(0) = 1/4, at t = 2 -> 1/(1 + 3 e^-2): "
          "the stepper's own round-off")
def _():
    ns = powers(2, 2, 16)
    f = lambda t, y: y * (1 - y)
    return [mpf(2) / n for n in ns], [heun_double(f, 0.25, 2, n) for n in ns], 1 / (1 + 3 * mp.exp(-2))


@sequence("trapezoid_sqrt_wrong_orders", "wrong-orders", 2, 2, 40,
          "composite trapezoid rule for the integral of sqrt(x) over [0, 1] = 2/3, "
          "told orders 2, 4, 6 (true 1.5, 2, 4, ...)")
def _():
    ns = powers(2, 0, 13)
    return [mpf(1) / n for n in ns], [trapezoid(mp.sqrt, 0, 1, n) for n in ns], mpf(2) / 3


@sequence("forward_difference_sine_wrong_orders", "wrong-orders", 2, 2, 60,
          "one-sided difference (sin(1+h) - sin 1)/h -> cos(1), told orders 2, 4, 6 (true 1, 2, 3)")
def _():
    hs = [mpf(1) / 2 ** k for k in range(1, 14)]
    return hs, [(mp.sin(1 + h) - mp.sin(1)) / h for h in hs], mp.cos(1)


@sequence("trapezoid_sine_orders_too_high", "wrong-orders", 4, 2, 60,
          "composite trapezoid rule for the integral of sin(x) over [0, 1] = 1 - cos(1), "
          "told orders 4, 6, 8 (true 2, 4, 6)")
def _():
    ns = powers(2, 0, 11)
    return [mpf(1) / n for n in ns], [trapezoid(mp.sin, 0, 1, n) for n in ns], 1 - mp.cos(1)


@sequence("nearest_node_sample", "oscillating", 1, 1, 60,
          "e^x sampled at the grid node nearest to 0.3 on the grid of spacing h -> e^0.3: "
          "first order, the sign of the error jumps with the node")
def _():
    hs = [mpf(1) / 2 ** k for k in range(1, 14)]
    x0 = mpf(3) / 10
    return hs, [mp.exp(mp.nint(x0 / h) * h) for h in hs], mp.exp(x0)


@sequence("trapezoid_cos40", "oscillating", 2, 2, 60,
          "composite trapezoid rule for the integral of cos(40 x) over [0, 1] = sin(40)/40: "
          "the error changes sign until h resolves the wave")
def _():
    ns = powers(2, 0, 12)
    f = lambda x: mp.cos(40 * x)
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], mp.sin(40) / 40


@sequence("midpoint_step", "oscillating", 1, 1, 60,
          "composite midpoint rule for the integral of (1+x) H(x - 1/3) over [0, 1] = 10/9: "
          "a jump inside a cell, first order with a sign that depends on the cell")
def _():
    ns = powers(2, 0, 13)
    third = mpf(1) / 3
    f = lambda x: (1 + x) if x > third else mpf(0)
    return [mpf(1) / n for n in ns], [midpoint(f, 0, 1, n) for n in ns], mpf(10) / 9


@sequence("trapezoid_kink", "oscillating", 2, 2, 60,
          "composite trapezoid rule for the integral of |x - 1/3| over [0, 1] = 5/18: "
          "a kink inside a cell, second order with a coefficient that jumps with the cell")
def _():
    ns = powers(2, 0, 13)
    f = lambda x: abs(x - mpf(1) / 3)
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], mpf(5) / 18


@sequence("central_difference_arctan_3_levels", "few-levels", 2, 2, 60,
          "central difference of arctan at 1/2 on three levels h = 0.1, 0.05, 0.025 -> 4/5")
def _():
    hs = [mpf(1) / 10, mpf(1) / 20, mpf(1) / 40]
    x = mpf(1) / 2
    return hs, [(mp.atan(x + h) - mp.atan(x - h)) / (2 * h) for h in hs], mpf(4) / 5


@sequence("trapezoid_exp_decay_4_levels", "few-levels", 2, 2, 60,
          "composite trapezoid rule for the integral of e^-x over [0, 1] = 1 - 1/e on four levels, N = 8 .. 64")
def _():
    ns = powers(2, 3, 6)
    f = lambda x: mp.exp(-x)
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], 1 - mp.exp(-1)


@sequence("forward_difference_log_4_levels", "few-levels", 1, 1, 60,
          "one-sided difference (ln(1+h) - ln 1)/h of ln at 1 on four levels, h = 1/16 .. 1/128 -> 1")
def _():
    hs = [mpf(1) / 2 ** k for k in range(4, 8)]
    return hs, [mp.log1p(h) / h for h in hs], mpf(1)


@sequence("trapezoid_ratio_3", "ratio-3", 2, 2, 60,
          "composite trapezoid rule for the integral of x e^-x over [0, 1] = 1 - 2/e, N = 3^k")
def _():
    ns = powers(3, 0, 8)
    f = lambda x: x * mp.exp(-x)
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], 1 - 2 * mp.exp(-1)


@sequence("central_difference_sinh_ratio_3", "ratio-3", 2, 2, 60,
          "central difference of sinh at 1/2 with h = 3^-k -> cosh(1/2)")
def _():
    hs = [mpf(1) / 3 ** k for k in range(1, 9)]
    x = mpf(1) / 2
    return hs, [(mp.sinh(x + h) - mp.sinh(x - h)) / (2 * h) for h in hs], mp.cosh(x)


@sequence("trapezoid_cosh_ratio_1.5", "non-constant-ratio", 2, 2, 60,
          "composite trapezoid rule for the integral of cosh(x) over [0, 1] = sinh(1), "
          "N = 4, 6, 9, 13, 19, 28, ... (ratios near 1.5, none equal)")
def _():
    ns = [4, 6, 9, 13, 19, 28, 42, 63, 94, 141, 211]
    return [mpf(1) / n for n in ns], [trapezoid(mp.cosh, 0, 1, n) for n in ns], mp.sinh(1)


@sequence("midpoint_reciprocal_ratio_sqrt2", "non-constant-ratio", 2, 2, 60,
          "composite midpoint rule for the integral of 1/x over [1, 2] = ln 2, "
          "N = 5, 7, 10, 14, 20, 28, 40, ... (ratios near sqrt 2)")
def _():
    ns = [5, 7, 10, 14, 20, 28, 40, 57, 80, 113, 160, 226]
    f = lambda x: 1 / x
    return [mpf(1) / n for n in ns], [midpoint(f, 1, 2, n) for n in ns], mp.log(2)


@sequence("central_difference_exp_sine_ratio_1.3", "non-constant-ratio", 2, 2, 60,
          "central difference of e^sin(x) at 0.7 with h = 1/N, N = 10, 13, 17, 22, 29, 38, ... "
          "-> cos(0.7) e^sin(0.7)")
def _():
    ns = [10, 13, 17, 22, 29, 38, 50, 65, 85, 111, 144]
    x = mpf(7) / 10
    f = lambda t: mp.exp(mp.sin(t))
    hs = [mpf(1) / n for n in ns]
    return hs, [(f(x + h) - f(x - h)) / (2 * h) for h in hs], mp.cos(x) * mp.exp(mp.sin(x))


@sequence("simpson_quartic_ratios_2_3", "non-constant-ratio", 4, 2, 60,
          "composite Simpson rule for the integral of 1/(1+x^4) over [0, 1], "
          "N = 2, 4, 12, 24, 72, 144, 432, 864 (ratios 2 and 3 alternating)")
def _():
    ns = [2, 4, 12, 24, 72, 144, 432, 864]
    f = lambda x: 1 / (1 + x ** 4)
    exact = (mp.pi + 2 * mp.log(1 + mp.sqrt(2))) / (4 * mp.sqrt(2))
    assert abs(exact - integral(f, 0, 1)) < mpf(10) ** -80
    return [mpf(1) / n for n in ns], [simpson(f, 0, 1, n) for n in ns], exact


@sequence("euler_fibonacci_noise_1e-20", "non-constant-ratio", 1, 1, 40,
          "explicit Euler for y' = -y, y(0) = 1, at t = 1 (that is (1-h)^(1/h)) -> 1/e, "
          "N = 3, 5, 8, 13, 21, ... (Fibonacci), each value times (1 + 1e-20 z)")
def _():
    ns = [3, 5, 8, 13, 21, 34, 55, 89, 144, 233, 377, 610, 987, 1597]
    values = [(1 - mpf(1) / n) ** n * (1 + mpf(10) ** -20 * gaussian("euler_fibonacci_noise_1e-20", g))
              for g, n in enumerate(ns)]
    return [mpf(1) / n for n in ns], values, mp.exp(-1)


@sequence("trapezoid_log1p_uneven", "non-constant-ratio", 2, 2, 45,
          "composite trapezoid rule for the integral of ln(1+x) over [0, 1] = 2 ln 2 - 1, "
          "N = 4, 5, 6, 8, 10, 13, 16 (ratios 1.2 to 1.33, uneven)")
def _():
    ns = [4, 5, 6, 8, 10, 13, 16]
    return [mpf(1) / n for n in ns], [trapezoid(mp.log1p, 0, 1, n) for n in ns], 2 * mp.log(2) - 1


@sequence("central_difference_cos_uneven", "non-constant-ratio", 2, 2, 45,
          "central difference of cos at 1/3 with h = 1/N, N = 10, 12, 20, 24, 40, 48, 80 "
          "(ratios 1.2 and 1.67 alternating) -> -sin(1/3)")
def _():
    ns = [10, 12, 20, 24, 40, 48, 80]
    x = mpf(1) / 3
    hs = [mpf(1) / n for n in ns]
    return hs, [(mp.cos(x + h) - mp.cos(x - h)) / (2 * h) for h in hs], -mp.sin(x)


@sequence("central_difference_exp_3_levels_uneven", "few-levels", 2, 2, 60,
          "central difference (e^h - e^-h)/(2h) of e^x at 0 on three levels h = 1/10, 1/12, 1/20 -> 1")
def _():
    hs = [mpf(1) / 10, mpf(1) / 12, mpf(1) / 20]
    return hs, [mp.sinh(h) / h for h in hs], mpf(1)


@sequence("midpoint_atan_4_levels_uneven", "few-levels", 2, 2, 60,
          "composite midpoint rule for the integral of 1/(1+x^2) over [0, 2] = atan(2) on four levels, "
          "N = 6, 9, 14, 20")
def _():
    ns = [6, 9, 14, 20]
    f = lambda x: 1 / (1 + x * x)
    return [mpf(2) / n for n in ns], [midpoint(f, 0, 2, n) for n in ns], mp.atan(2)


@sequence("trapezoid_runge", "pre-asymptotic", 2, 2, 60,
          "composite trapezoid rule for the integral of 1/(1+25 x^2) over [0, 1] = atan(5)/5, N = 2 .. 4096: "
          "the high-order columns stay pre-asymptotic until h resolves the width 1/5")
def _():
    ns = powers(2, 1, 12)
    f = lambda x: 1 / (1 + 25 * x * x)
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], mp.atan(5) / 5


@sequence("simpson_narrow_gaussian", "pre-asymptotic", 4, 2, 60,
          "composite Simpson rule for the integral of e^(-30 x^2) over [0, 1] = sqrt(pi/30) erf(sqrt 30)/2, "
          "N = 2 .. 2048 (orders 4, 6, 8, ..., reached late)")
def _():
    ns = powers(2, 1, 11)
    f = lambda x: mp.exp(-30 * x * x)
    exact = mp.sqrt(mp.pi / 30) * mp.erf(mp.sqrt(30)) / 2
    return [mpf(1) / n for n in ns], [simpson(f, 0, 1, n) for n in ns], exact


@sequence("trapezoid_exp_late_sqrt", "late-terms", 2, 2, 60,
          "composite trapezoid rule for the integral of e^x + x^(1/2)/1000 over [0, 1] = e - 1 + 1/1500: "
          "an h^1.5 term (the sqrt at 0) that the coarse levels do not show")
def _():
    ns = powers(2, 0, 13)
    f = lambda x: mp.exp(x) + mp.sqrt(x) / 1000
    return [mpf(1) / n for n in ns], [trapezoid(f, 0, 1, n) for n in ns], mp.e - 1 + mpf(1) / 1500


@sequence("midpoint_cos_late_inverse_sqrt", "late-terms", 2, 2, 60,
          "composite midpoint rule for the integral of cos(x) + x^(-1/2)/10000 over [0, 1] = sin(1) + 1/5000: "
          "an h^0.5 term that the coarse levels do not show")
def _():
    ns = powers(2, 0, 13)
    f = lambda x: mp.cos(x) + 1 / (10000 * mp.sqrt(x))
    return [mpf(1) / n for n in ns], [midpoint(f, 0, 1, n) for n in ns], mp.sin(1) + mpf(1) / 5000


@sequence("simpson_cubic_exact", "constant", 4, 2, 40,
          "composite Simpson rule for the integral of x^3 - x + 1 over [0, 2] = 4: exact on every grid, "
          "written with 40 digits")
def _():
    ns = powers(2, 1, 8)
    f = lambda x: x ** 3 - x + 1
    return [mpf(2) / n for n in ns], [simpson(f, 0, 2, n) for n in ns], mpf(4)


@sequence("trapezoid_periodic_trig_exact", "constant", 2, 2, 50,
          "composite trapezoid rule for the mean of cos(x)^2 + sin(2 x) over a period = 1/2: exact for N >= 3, "
          "N = 3, 6, 12, ..., 384, written with 50 digits")
def _():
    ns = [3 * 2 ** k for k in range(0, 8)]
    f = lambda x: mp.cos(x) ** 2 + mp.sin(2 * x)
    return ([2 * mp.pi / n for n in ns], [trapezoid(f, 0, 2 * mp.pi, n) / (2 * mp.pi) for n in ns], mpf(1) / 2)


@sequence("trapezoid_periodic", "exponential", 2, 2, 60,
          "composite trapezoid rule for the mean of e^cos(x) over a period = I0(1): "
          "the error falls faster than any power of h")
def _():
    ns = [2, 4, 8, 16, 32]
    f = lambda x: mp.exp(mp.cos(x))
    return ([2 * mp.pi / n for n in ns], [trapezoid(f, 0, 2 * mp.pi, n) / (2 * mp.pi) for n in ns],
            mp.besseli(0, 1))


# ---- output --------------------------------------------------------------------------------

def number(x):
    """A plain number for the manifest: integers as such, 1.5 and 0.5 as decimals."""
    x = mpf(x)
    if x == int(x):
        return str(int(x))
    return mp.nstr(x, 6)


def quoted(text):
    return '"' + text.replace('"', '""') + '"'


def write_atomically(path, text):
    temporary = path + ".tmp"
    with open(temporary, "w", encoding="utf-8", newline="\n") as out:
        out.write(text)
    os.replace(temporary, path)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: generate.py OUTDIR\n")
        return 2
    outdir = argv[1]
    os.makedirs(outdir, exist_ok=True)
    names = [s["name"] for s in SEQUENCES]
    assert len(set(names)) == len(names), "sequence names must be unique"
    manifest = ["# rre/coverage/generate.py; mpmath %s at %d digits" % (mpmath.__version__, WORK_DIGITS),
                "# one row per sequence: its levels file is NAME.txt beside this file; rre is told",
                "# p_m = p0 + m dp; the kinds are described in rre/coverage/README.md",
                "sequence kind p0 dp levels digits description"]
    for s in SEQUENCES:
        hs, values, exact = s["build"]()
        assert len(hs) == len(values) and len(hs) >= 3
        assert all(hs[i] > hs[i + 1] for i in range(len(hs) - 1)), s["name"]
        digits = s["digits"]
        lines = ["# rre/coverage/generate.py %s; mpmath %s at %d digits; written with %d significant digits"
                 % (s["name"], mpmath.__version__, WORK_DIGITS, digits),
                 "# " + s["description"],
                 "# kind %s; rre is told p_m = %s + %s m; the limit is the column exact (60 digits at least)"
                 % (s["kind"], number(s["p0"]), number(s["dp"])),
                 "level h value exact"]
        for g, (h, v) in enumerate(zip(hs, values)):
            lines.append("%d %s %s %s" % (g + 1, sci(h, digits), sci(v, digits), sci(exact, max(digits, 60))))
        write_atomically(os.path.join(outdir, s["name"] + ".txt"), "\n".join(lines) + "\n")
        manifest.append("%s %s %s %s %d %d %s" % (s["name"], s["kind"], number(s["p0"]), number(s["dp"]), len(hs),
                                                  digits, quoted(s["description"])))
    write_atomically(os.path.join(outdir, "sequences.txt"), "\n".join(manifest) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
