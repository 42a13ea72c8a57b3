#!/usr/bin/env python3
"""Independent values for the evaporation unit tests (src/evaporation/*): IAPWS-IF97
region 4 (eqs. 30, 31), IAPWS R14-08 sublimation, the saturated vapour densities of the
specification's note, D(T, p) and the Stefan-Fuchs rate of a 1 mm particle at rest.
Written from the published equations, not from the Rust code. Run: python3 evaporation.py"""
import math

N = [0.11670521452767e4, -0.72421316703206e6, -0.17073846940092e2, 0.12020824702470e5,
     -0.32325550322333e7, 0.14915108613530e2, -0.48232657361591e4, 0.40511340542057e6,
     -0.23855557567849, 0.65017534844798e3]
R = 8.314462618
M_WATER = 0.01801528


def p_sat(t):
    """IF97 eq. 30 (Pa)."""
    th = t + N[8] / (t - N[9])
    a = th * th + N[0] * th + N[1]
    b = N[2] * th * th + N[3] * th + N[4]
    c = N[5] * th * th + N[6] * th + N[7]
    return (2 * c / (-b + math.sqrt(b * b - 4 * a * c))) ** 4 * 1e6


def t_sat(p):
    """IF97 eq. 31 (K)."""
    be = (p / 1e6) ** 0.25
    e = be * be + N[2] * be + N[5]
    f = N[0] * be * be + N[3] * be + N[6]
    g = N[1] * be * be + N[4] * be + N[7]
    d = 2 * g / (-f - math.sqrt(f * f - 4 * e * g))
    return (N[9] + d - math.sqrt((N[9] + d) ** 2 - 4 * (N[8] + N[9] * d))) / 2


def p_subl(t):
    """IAPWS R14-08 eq. 6 (Pa)."""
    th = t / 273.16
    a = (-0.212144006e2, 0.273203819e2, -0.610598130e1)
    b = (0.333333333e-2, 0.120666667e1, 0.170333333e1)
    return 611.657 * math.exp(sum(ai * th ** bi for ai, bi in zip(a, b)) / th)


def diffusion(t, p):
    return 2.381065 / p * (t / 273.15) ** 1.81


if __name__ == "__main__":
    for t in (300, 500, 600):
        print(f"p_sat({t} K) = {p_sat(t) / 1e6:.9e} MPa")
    for p in (0.1e6, 1e6, 10e6, 101325):
        print(f"T_sat({p} Pa) = {t_sat(p):.9f} K")
    print(f"p_subl(230 K) = {p_subl(230):.12f} Pa")
    for c in (0, 30, 60):
        t = 273.15 + c
        print(f"rho_sat({c} degC) = {M_WATER * p_sat(t) / (R * t):.6f} kg/m^3")
    print(f"D(273.15 K, 101325 Pa) = {diffusion(273.15, 101325):.8e} m^2/s")
    t, d = 303.15, 1e-3
    x = p_sat(t) / 101325
    rho = M_WATER * p_sat(t) / (R * t)
    mdot = rho * math.pi * d * d / 4 * 2 * diffusion(t, 101325) / d * math.log(1 / (1 - x))
    print(f"Gunn rate, 1 mm at rest, 303.15 K, dry air: {mdot:.6e} kg/s")
