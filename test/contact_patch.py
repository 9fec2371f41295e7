"""Independent numerical integration of the contact-patch physics (not the closed form).

Elliptical pressure p(xi) = p0*sqrt(1 - ((2 xi - a)/a)^2) over a patch of length a and
width b, Fz = p0 a b pi/4; elements of stiffness k = 8 C/(pi b a^2) per unit area stretch
linearly with the theoretical slip, d = (kappa, tan(alpha))/(1 - kappa) per unit length
from the leading edge, until the Coulomb break point (anisotropic: |tau/(mu_p p)| = 1),
found by bisection; beyond it the elements slide at mu_s p in the direction of eq 48.
Integrals by Gauss-Legendre quadrature in theta, xi = a (1 - cos theta)/2, which makes
the pressure integrand smooth. Forces in SAE axes, as the model's.
"""

import math

import numpy as np

A, B = 0.2, 0.15  # patch length and width [m]; the forces do not depend on them
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(200)


def _pressure(xi, p0):
    return p0 * np.sqrt(np.clip(1.0 - ((2.0 * xi - A) / A) ** 2, 0.0, None))


def _integrate(f, t0, t1):
    """Integral of f(xi) dxi for xi = A (1 - cos t)/2, t in [t0, t1]."""
    t = 0.5 * (t1 - t0) * _NODES + 0.5 * (t1 + t0)
    xi = 0.5 * A * (1.0 - np.cos(t))
    dxi = 0.5 * A * np.sin(t)
    return 0.5 * (t1 - t0) * np.sum(_WEIGHTS * f(xi) * dxi, axis=-1)


def patch_forces(kappa, alpha, fz, c_kappa, c_alpha, mu_px, mu_py, mu_sx, mu_sy, c_kappa_s):
    """(Fx, Fy0) from integrating element stresses over the patch."""
    p0 = 4.0 * fz / (math.pi * A * B)
    kx = 8.0 * c_kappa / (math.pi * B * A**2)
    ky = 8.0 * c_alpha / (math.pi * B * A**2)
    dx = kappa / (1.0 - kappa)
    dy = math.tan(alpha) / (1.0 - kappa)
    # break point: K xi = p(xi) with K = |(kx dx/mu_px, ky dy/mu_py)|; g < 0 in adhesion
    kk = math.hypot(kx * dx / mu_px, ky * dy / mu_py)

    def g(xi):
        return kk * xi - _pressure(xi, p0)

    lo, hi = 0.0, A
    if kk == 0.0:
        xs = A
    else:
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if g(mid) < 0.0:
                lo = mid
            else:
                hi = mid
        xs = 0.5 * (lo + hi)
    ts = math.acos(1.0 - 2.0 * xs / A)
    fxa = _integrate(lambda xi: -kx * dx * xi * B, 0.0, ts)
    fya = _integrate(lambda xi: -ky * dy * xi * B, 0.0, ts)
    sx, sy = c_kappa_s * dx, c_alpha * dy
    if mu_sx == 0.0 or mu_sy == 0.0:
        # Degenerate friction ellipse: eq 48's direction tends to the zero-friction axis,
        # where the stress is zero, unless the slip has no component along that axis.
        if (mu_sx == 0.0 and sx != 0.0) or (mu_sy == 0.0 and sy != 0.0):
            return fxa, fya
        sx, sy = (0.0, sy) if mu_sx == 0.0 else (sx, 0.0)
        mu_sx, mu_sy = max(mu_sx, 1.0), max(mu_sy, 1.0)
    ux, uy = sx / mu_sx, sy / mu_sy
    norm = math.hypot(ux, uy)
    if norm == 0.0:
        return fxa, fya
    load_s = _integrate(lambda xi: _pressure(xi, p0) * B, ts, math.pi)
    return fxa - load_s * mu_sx * ux / norm, fya - load_s * mu_sy * uy / norm
