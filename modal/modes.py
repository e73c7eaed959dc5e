"""Free in-plane vibration modes of a traction-free elastic disk (plane stress).

Units: R = 1, c = sqrt(Y/rho) = 1, and we take rho = Y = 1, so the disk mass is M = pi.

Displacement potentials
-----------------------
With phi measured from the downward vertical (the contact point is phi = 0) the modes that
are symmetric about the vertical axis are

    u = grad Phi + curl(Psi z),   Phi = A J_n(k r) cos n phi,   Psi = B J_n(k' r) sin n phi,
    u_r(r)   = A k J_n'(k r) + n B J_n(k' r) / r          (times cos n phi)
    u_phi(r) = -n A J_n(k r) / r - B k' J_n'(k' r)        (times sin n phi)

Plane stress: lambda' + 2 mu = Y / (1 - sigma^2), mu = Y / (2 (1 + sigma)), so the
longitudinal and transverse speeds are c_L = c / sqrt(1 - sigma^2) and
c_T = c / sqrt(2 (1 + sigma)); omega = k c_L = k' c_T, hence k' = k sqrt(2 / (1 - sigma)).

Frequency equation (our derivation)
-----------------------------------
sigma_rr = sigma_rphi = 0 at r = R gives M(x) (A, B) = 0 with x = kR, x' = k'R,
s = 1 - sigma, a = J_{n-1}(x), b = J_n(x), a' = J_{n-1}(x'), b' = J_n(x'):

    M11 = s x a + (x^2 - s n (n+1)) b            M12 = -n s (x' a' - (n+1) b')
    M21 = 2 n ((n+1) b - x a)                    M22 = 2 x' a' + (x'^2 - 2 n (n+1)) b'

(row 1: -R^2 sigma_rr / (lambda' + 2 mu), row 2: R^2 sigma_rphi / mu). Expanding det M
and using x'^2 = 2 x^2 / s, (s/2) det M is

    s^2 (1 - n^2) x x' a a' + x^2 [x^2 - 2 n (n+1) s] b b'
      + s [x^2 - s (1 - n^2) n] (x a b' + x' a' b) = 0.

The seed (Hayakawa & Kuninaka, eq. after the mode shapes) prints the last two terms exactly
so, but its first term as (1 - sigma^2)(1 - n^2) kappa kappa'^2 J_{n-1} J_{n-1}: that is a
typo. For n = 0 the correct equation factorises into the known radial and torsional
equations, x J_0(x) = (1 - sigma) J_1(x) and J_2(x') = 0; the seed's does not, and its roots
leave a non-zero boundary traction (tests/test_modal_modes.py checks both). The seed's mode
shapes also swap k and k' in u_phi (it writes J_n(k' r) with A and J_n(k r) with B); its
sigma_rr = 0 condition for A/B is right.

Which modes take part
---------------------
n = 0: only the radial (breathing) modes; the torsional modes have u_phi ~ sin(0 phi) = 0 in
the symmetric family (they belong to the antisymmetric one, with the rigid rotation at
k' = 0). n = 1: the root x = 0 is the rigid translation along the vertical, which is the
separate coordinate y0, so it is dropped (the scan starts above 0). Every other mode is
orthogonal to it and carries no centre-of-mass motion.

Normalisation and modal mass
----------------------------
As in the seed, int_0^R r (u_r^2 + u_phi^2) dr = R^2. The kinetic energy of a mode is then
(rho/2) Qdot^2 int r dr int dphi (u_r^2 cos^2 n phi + u_phi^2 sin^2 n phi) = (M_m/2) Qdot^2
with M_m = rho pi R^2 = M for n >= 1 and M_m = 2 M for n = 0 (cos^2 0 integrates to 2 pi).

Mode counts against the paper (437 for n, kR <= 30; 1189 for n, kR <= 50)
-----------------------------------------------------------------------
Our convention (symmetric family, 0 <= n <= K, 0 < kR <= K, no rigid modes, no n = 0
torsional modes) gives 424 and 1166 modes. Bounding k'R instead gives 162 and 437, the
n = 0 torsional modes add 15 and 26 (439, 1192), the seed's misprinted equation gives 449
and 1211, kR <= K + 1/2 gives 438 and 1185. We tried 480 conventions (our or the seed's
equation; bounding kR, k'R, omega R/c or kR sqrt(1 - sigma^2) by K, K + 1/2 or K + 1; n from
0 or 1 to K - 1, K or K + 1; with or without the torsional and the rigid modes) and both
parities with bounds 0.6 K .. 1.1 K. Exactly one reproduces both numbers
(test_modal_counts.py): 1 <= n <= K (no n = 0 modes), roots kR found in the unit brackets
[j, j+1] for j = 0 .. K (so kR <= K + 1), and the rigid translation counted as a mode. We do
not use it: dropping the n = 0 breathing modes is wrong for a normal impact, and with 480
tries one exact hit may be chance. `paper_truncation` maps modes = 437 and 1189 to our
reading of the paper's box, (n <= 30, kR <= 30) and (n <= 50, kR <= 50); any other mode
count N means the N lowest-frequency symmetric modes, whatever their n.
"""

from dataclasses import dataclass
import math

import numpy as np

# SciPy (scipy.special, scipy.optimize: ~0.5 s to import, paid by every workflow job) is
# imported inside the functions that solve for the modes: a table read from the cache, an
# impact's usual path, needs none of it.

SCAN_STEP = 0.01            # kR grid step of the root scan; closest roots found lie 0.07 apart
SMALLEST_BESSEL = 1e-280    # the scan starts where J_n(kR) is still above this (no underflow)
RADIAL_POINTS = 256         # Gauss-Legendre points for the normalisation integral
MAX_MODES = 4000            # larger tables are not supported (their cost grows ~ N^1.5)
TABLE_VERSION = 2           # part of a table's cache key (mode_tables), as are this file's source and SciPy's version


def wavenumber_ratio(sigma):
    """k'/k = c_L/c_T = sqrt(2 / (1 - sigma)) in plane stress."""
    return math.sqrt(2.0 / (1.0 - sigma))


def longitudinal_speed(sigma):
    """c_L / c = 1 / sqrt(1 - sigma^2) in plane stress."""
    return 1.0 / math.sqrt(1.0 - sigma * sigma)


def boundary_matrix(x, n, sigma):
    """The traction matrix M(x) of the module docstring, columns scaled to O(1).

    Column 1 (the A column) is divided by hypot(J_{n-1}(x), J_n(x)) and column 2 by the same
    at x' = x k'/k: positive factors, so the sign of the determinant and the null vector's
    direction are unchanged, and neither underflows where J_n is tiny.
    Returns (M11, M12, M21, M22, e1, e2), e1 and e2 the column scales.
    """
    from scipy.special import jv

    x = np.asarray(x, dtype=float)
    s = 1.0 - sigma
    xp = x * wavenumber_ratio(sigma)
    a, b = jv(n - 1, x), jv(n, x)
    ap, bp = jv(n - 1, xp), jv(n, xp)
    e1, e2 = np.hypot(a, b), np.hypot(ap, bp)
    a, b, ap, bp = a / e1, b / e1, ap / e2, bp / e2
    m11 = s * x * a + (x * x - s * n * (n + 1)) * b
    m12 = -n * s * (xp * ap - (n + 1) * bp)
    m21 = 2.0 * n * ((n + 1) * b - x * a)
    m22 = 2.0 * xp * ap + (xp * xp - 2.0 * n * (n + 1)) * bp
    return m11, m12, m21, m22, e1, e2


def frequency_function(x, n, sigma):
    """A well-scaled function whose zeros in x = kR are the symmetric modes of order n.

    n >= 1: det M / (x^2 + n^2 + 1)^2; n = 0: M11 / (x^2 + 1), the radial factor only.
    """
    m11, m12, m21, m22, _, _ = boundary_matrix(x, n, sigma)
    if n == 0:
        return m11 / (x * x + 1.0)
    return (m11 * m22 - m12 * m21) / (x * x + n * n + 1.0) ** 2


def scan_start(n):
    """Smallest kR scanned for order n: J_n(x) >= SMALLEST_BESSEL there.

    Below it J_n(x) ~ (x/2)^n / n! with x << sqrt(n), where the determinant has a single
    leading term of fixed sign, so no root is lost. n = 0 and 1 start at 1e-4 (the n = 1
    rigid translation sits at x = 0).
    """
    from scipy.special import gammaln

    if n < 2:
        return 1e-4
    return max(1e-4, 2.0 * math.exp((math.log(SMALLEST_BESSEL) + gammaln(n + 1)) / n))


def find_roots(n, kr_max, sigma, step=SCAN_STEP):
    """All roots 0 < kR <= kr_max of the order-n frequency function, ascending.

    A grid scan with `step` brackets every sign change for brentq. A pair of roots closer
    than the grid would show as a local minimum of |f| without a sign change: each such
    minimum is searched with a bounded minimisation, and a crossing found there gives two
    more brackets.
    """
    from scipy.optimize import brentq

    x = np.arange(scan_start(n), kr_max + step, step)
    f = frequency_function(x, n, sigma)
    if not np.all(np.isfinite(f)):
        raise FloatingPointError(f"frequency function not finite for n = {n}")
    brackets = [(x[i], x[i + 1]) for i in np.flatnonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)]
    brackets += _hidden_pairs(x, f, n, sigma)
    roots = [brentq(frequency_function, lo, hi, args=(n, sigma), xtol=1e-14, rtol=1e-15)
             for lo, hi in brackets]
    roots = np.sort(np.asarray(roots, dtype=float))
    return roots[roots <= kr_max]


def _hidden_pairs(x, f, n, sigma):
    from scipy.optimize import minimize_scalar

    magnitude = np.abs(f)
    inner = np.arange(1, len(x) - 1)
    local_minimum = (magnitude[inner] < magnitude[inner - 1]) & (magnitude[inner] < magnitude[inner + 1])
    one_sign = (np.sign(f[inner - 1]) == np.sign(f[inner])) & (np.sign(f[inner]) == np.sign(f[inner + 1]))
    minima = inner[local_minimum & one_sign]
    brackets = []
    for i in minima:
        sign = np.sign(f[i])
        best = minimize_scalar(lambda t: sign * frequency_function(t, n, sigma),
                               bounds=(x[i - 1], x[i + 1]), method="bounded",
                               options={"xatol": 1e-14})
        if best.fun < 0:
            brackets += [(x[i - 1], best.x), (best.x, x[i + 1])]
    return brackets


@dataclass(frozen=True)
class ModeTable:
    """Symmetric modes, one entry per mode, sorted by (n, kR).

    n, l        angular order and radial index (0-based within n)
    kr          k R (longitudinal wavenumber)
    omega       angular frequency, c/R
    amp_a, amp_b  A and B of the module docstring (normalised)
    rim_radial, rim_tangential   C = u_r(R), S = u_phi(R)
    mass_factor  modal mass / M: 2 for n = 0, 1 otherwise
    """

    sigma: float
    n_max: int
    kr_max: float
    n: np.ndarray
    l: np.ndarray
    kr: np.ndarray
    omega: np.ndarray
    amp_a: np.ndarray
    amp_b: np.ndarray
    rim_radial: np.ndarray
    rim_tangential: np.ndarray
    mass_factor: np.ndarray

    def __len__(self):
        return len(self.n)

    def subset(self, index):
        """The modes at `index` (an index or boolean array), re-sorted by (n, kR)."""
        index = np.asarray(index)
        if index.dtype == bool:
            index = np.flatnonzero(index)
        index = index[np.lexsort((self.kr[index], self.n[index]))]
        fields = {name: getattr(self, name)[index] for name in _ARRAY_FIELDS}
        return ModeTable(self.sigma, int(fields["n"].max()) if len(index) else 0,
                         float(fields["kr"].max()) if len(index) else 0.0, **fields)

    def shapes(self, r):
        """u_r and u_phi of every mode at radii r (array, in R): two arrays (modes, len(r))."""
        return mode_shapes(self.n, self.kr, self.amp_a, self.amp_b, np.asarray(r, float), self.sigma)


_ARRAY_FIELDS = ("n", "l", "kr", "omega", "amp_a", "amp_b", "rim_radial", "rim_tangential",
                 "mass_factor")


def mode_shapes(n, kr, amp_a, amp_b, r, sigma):
    """u_r^{n,l}(r), u_phi^{n,l}(r) for arrays of modes (rows) at radii r (columns), R = 1."""
    from scipy.special import jv

    n = np.asarray(n)[:, None].astype(float)
    k = np.asarray(kr)[:, None]
    kp = k * wavenumber_ratio(sigma)
    a = np.asarray(amp_a)[:, None]
    b = np.asarray(amp_b)[:, None]
    r = r[None, :]
    zl, zt = k * r, kp * r
    jl, jt = jv(n, zl), jv(n, zt)
    # J_n'(z) = J_{n-1}(z) - n J_n(z) / z (all radii here are > 0)
    dl = jv(n - 1, zl) - n * jl / zl
    dt = jv(n - 1, zt) - n * jt / zt
    u_r = a * k * dl + n * b * jt / r
    u_phi = -n * a * jl / r - b * kp * dt
    return u_r, u_phi


def _amplitudes(n, x, sigma):
    """Unnormalised (A, B) of the mode at root x, from the better-conditioned row of M."""
    m11, m12, m21, m22, e1, e2 = boundary_matrix(x, n, sigma)
    if math.hypot(m11, m12) >= math.hypot(m21, m22):
        alpha, beta = -m12, m11
    else:
        alpha, beta = m22, -m21
    if n == 0:
        beta = 0.0
    return alpha / e1, beta / e2


def build_table(sigma, n_max, kr_max, step=SCAN_STEP):
    """Every symmetric mode with n <= n_max and 0 < kR <= kr_max, normalised (no cache)."""
    ns, roots = [], []
    for n in range(n_max + 1):
        found = find_roots(n, kr_max, sigma, step)
        ns += [n] * len(found)
        roots += list(found)
    n = np.asarray(ns, dtype=np.int64)
    kr = np.asarray(roots, dtype=float)
    l = np.zeros_like(n)
    for order in np.unique(n):
        l[n == order] = np.arange(np.sum(n == order))
    amps = np.array([_amplitudes(int(m), x, sigma) for m, x in zip(n, kr)]).reshape(-1, 2)
    amp_a, amp_b = _normalise(n, kr, amps[:, 0], amps[:, 1], sigma)
    rim_r, rim_t = mode_shapes(n, kr, amp_a, amp_b, np.array([1.0]), sigma)
    rim_r, rim_t = rim_r[:, 0], rim_t[:, 0]
    # fix each mode's sign: C > 0 (S > 0 where C vanishes)
    sign = np.where(np.abs(rim_r) > 1e-12 * (np.abs(rim_t) + 1e-300), np.sign(rim_r), np.sign(rim_t))
    sign[sign == 0] = 1.0
    return ModeTable(
        sigma=float(sigma), n_max=int(n_max), kr_max=float(kr_max), n=n, l=l, kr=kr,
        omega=kr * longitudinal_speed(sigma), amp_a=amp_a * sign, amp_b=amp_b * sign,
        rim_radial=rim_r * sign, rim_tangential=rim_t * sign,
        mass_factor=np.where(n == 0, 2.0, 1.0))


def _normalise(n, kr, amp_a, amp_b, sigma):
    from scipy.special import roots_legendre

    nodes, weights = roots_legendre(RADIAL_POINTS)
    r, w = 0.5 * (nodes + 1.0), 0.5 * weights
    u_r, u_phi = mode_shapes(n, kr, amp_a, amp_b, r, sigma)
    norm = np.sqrt((u_r**2 + u_phi**2) @ (w * r))
    return amp_a / norm, amp_b / norm


def count_modes(table, n_min, n_max, kr_max, rigid=False, torsional=False):
    """How many modes a truncation convention keeps: for comparing with the paper's counts.

    table: a ModeTable wide enough to hold the box; n_min..n_max, kR <= kr_max;
    rigid: count the n = 1 rigid translation; torsional: add the n = 0 torsional modes
    (roots of J_2(k'R) = 0, antisymmetric family) with kR <= kr_max.
    """
    keep = (table.n >= n_min) & (table.n <= n_max) & (table.kr <= kr_max)
    count = int(np.sum(keep)) + int(bool(rigid))
    if torsional and n_min <= 0:
        count += int(np.sum(torsional_roots(table.sigma, kr_max) <= kr_max))
    return count


def torsional_roots(sigma, kr_max):
    """kR of the n = 0 torsional modes (J_2(k'R) = 0), an antisymmetric family: not used."""
    from scipy.special import jn_zeros

    ratio = wavenumber_ratio(sigma)
    count = int(kr_max * ratio / math.pi) + 3
    roots = jn_zeros(2, count) / ratio
    return roots[roots <= kr_max]
