"""Model B's mode solver: roots of the frequency equation, mode shapes, normalisation, cache."""

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import jn_zeros, jv, roots_legendre

from diskimpact.modal import modes

SIGMA = 1.0 / 3.0


@pytest.fixture(scope="module")
def table():
    return modes.build_table(SIGMA, 8, 12.0)


def _tractions(table, step=1e-5):
    """sigma_rr (cos n phi factor) and sigma_rphi (sin n phi factor) at r = R, Y = 1."""
    u_r, u_phi = table.shapes(np.array([1.0 - step, 1.0, 1.0 + step]))
    n = table.n
    du_r = (u_r[:, 2] - u_r[:, 0]) / (2 * step)
    du_phi = (u_phi[:, 2] - u_phi[:, 0]) / (2 * step)
    radial = (du_r + SIGMA * (u_r[:, 1] + n * u_phi[:, 1])) / (1 - SIGMA**2)
    shear = (-n * u_r[:, 1] + du_phi - u_phi[:, 1]) / (2 * (1 + SIGMA))
    return radial, shear


def _stress_scale(table):
    r = np.linspace(0.05, 1.0, 400)
    u_r, u_phi = table.shapes(r)
    return table.kr * np.sqrt(np.max(u_r**2 + u_phi**2, axis=1))


def test_boundary_tractions_of_modes_vanish(table):
    radial, shear = _tractions(table)
    scale = _stress_scale(table)
    assert np.max(np.abs(radial) / scale) < 1e-7
    assert np.max(np.abs(shear) / scale) < 1e-7


def test_modes_solve_navier_equation_with_plane_stress_speed(table):
    """mu lap u + (lambda' + mu) grad div u = -rho omega^2 u at interior points (Y = rho = 1)."""
    mu, bulk = 1 / (2 * (1 + SIGMA)), 1 / (2 * (1 - SIGMA))
    h = 3e-4
    points = np.array([[0.3, -0.2], [-0.1, 0.5], [0.45, 0.4]])
    for index in (0, 5, 12, 20):
        one = table.subset([index])

        def field(x, y):
            r, phi = np.hypot(x, y), np.arctan2(x, -y)  # phi from the downward vertical
            u_r, u_phi = one.shapes(np.atleast_1d(r))
            n = one.n[0]
            ur, up = u_r[0] * np.cos(n * phi), u_phi[0] * np.sin(n * phi)
            return np.array([ur * np.sin(phi) + up * np.cos(phi), -ur * np.cos(phi) + up * np.sin(phi)])

        for x, y in points:
            u = field(x, y)
            fxp, fxm, fyp, fym = field(x + h, y), field(x - h, y), field(x, y + h), field(x, y - h)
            lap = (fxp + fxm + fyp + fym - 4 * u) / h**2
            cross = (field(x + h, y + h) - field(x + h, y - h) - field(x - h, y + h)
                     + field(x - h, y - h)) / (4 * h * h)
            grad_div = np.array([(fxp[0] - 2 * u[0] + fxm[0]) / h**2 + cross[1],
                                 cross[0] + (fyp[1] - 2 * u[1] + fym[1]) / h**2])
            residual = mu * lap + bulk * grad_div + one.omega[0] ** 2 * u
            assert np.max(np.abs(residual)) < 1e-4 * one.omega[0] ** 2 * np.max(np.abs(u)) + 1e-9


def test_radial_roots_match_closed_form(table):
    """n = 0 symmetric modes: x J_0(x) = (1 - sigma) J_1(x)."""
    expected = []
    grid = np.arange(0.5, 12.0, 0.01)
    f = grid * jv(0, grid) - (1 - SIGMA) * jv(1, grid)
    for i in np.flatnonzero(np.sign(f[:-1]) != np.sign(f[1:])):
        expected.append(brentq(lambda x: x * jv(0, x) - (1 - SIGMA) * jv(1, x), grid[i], grid[i + 1]))
    np.testing.assert_allclose(table.kr[table.n == 0], expected, rtol=1e-12)


def test_full_determinant_at_n0_also_holds_torsional_roots():
    """det M at n = 0 is M11 M22: its second factor vanishes at J_2(k'R) = 0."""
    torsional = jn_zeros(2, 4) / modes.wavenumber_ratio(SIGMA)
    m11, m12, m21, m22, _, _ = modes.boundary_matrix(torsional, 0, SIGMA)
    assert np.all(np.abs(m22) < 1e-12 * (1 + torsional**2))
    assert np.all(m12 == 0) and np.all(m21 == 0)


def _seed_equation(x, n, sigma=SIGMA):
    """The frequency equation exactly as the seed prints it (column-scaled)."""
    s, xp = 1 - sigma, x * modes.wavenumber_ratio(sigma)
    a, b, ap, bp = jv(n - 1, x), jv(n, x), jv(n - 1, xp), jv(n, xp)
    return ((1 - sigma**2) * (1 - n * n) * x * xp**2 * a * ap
            + x * x * (x * x - 2 * n * (n + 1) * s) * b * bp
            + s * (x * x - s * (1 - n * n) * n) * (x * a * bp + xp * ap * b))


def test_seed_frequency_equation_has_a_typo():
    """The seed's J_{n-1} J_{n-1} term is wrong: its roots leave a shear traction on the rim."""
    n = 2
    ours = modes.find_roots(n, 8.0, SIGMA)
    grid = np.arange(0.5, 8.0, 0.01)
    f = _seed_equation(grid, n)
    seed_roots = [brentq(_seed_equation, grid[i], grid[i + 1], args=(n,))
                  for i in np.flatnonzero(np.sign(f[:-1]) != np.sign(f[1:]))]
    assert abs(seed_roots[0] / ours[0] - 1) > 0.01
    # the seed's A/B condition (sigma_rr = 0) at the seed's root: sigma_rphi is then not zero
    m11, m12, m21, m22, e1, e2 = modes.boundary_matrix(np.array(seed_roots[0]), n, SIGMA)
    shear_residual = (m21 * -m12 + m22 * m11) / math.hypot(m11, m12)
    assert abs(shear_residual) > 1e-2 * (1 + seed_roots[0] ** 2)
    # ours: (s/2) det M equals the seed's expression with the first term corrected
    x = np.linspace(0.7, 9.0, 50)
    s, xp = 1 - SIGMA, x * modes.wavenumber_ratio(SIGMA)
    both = jv(n - 1, x) * jv(n - 1, xp)
    corrected = (_seed_equation(x, n) - (1 - SIGMA**2) * (1 - n * n) * x * xp**2 * both
                 + s * s * (1 - n * n) * x * xp * both)
    m11, m12, m21, m22, e1, e2 = modes.boundary_matrix(x, n, SIGMA)
    np.testing.assert_allclose(0.5 * s * (m11 * m22 - m12 * m21) * e1 * e2, corrected,
                               rtol=1e-9, atol=1e-12)


@pytest.mark.slow
def test_no_roots_lost_against_finer_grid():
    for n in range(0, 31):
        default = modes.find_roots(n, 30.0, SIGMA)
        fine = modes.find_roots(n, 30.0, SIGMA, step=modes.SCAN_STEP / 4)
        assert len(default) == len(fine), f"n = {n}"
        np.testing.assert_allclose(default, fine, rtol=1e-11)


def test_close_root_pair_found_between_grid_points():
    """n = 1 has two roots 0.08 apart near kR = 25.8: a 0.2 grid shows no sign change there."""
    n, step = 1, 0.2
    grid = np.arange(modes.scan_start(n), 30.0 + step, step)
    f = modes.frequency_function(grid, n, SIGMA)
    sign_changes = int(np.sum(np.sign(f[:-1]) * np.sign(f[1:]) < 0))
    exact = modes.find_roots(n, 30.0, SIGMA, step=0.0025)
    assert sign_changes == len(exact) - 2
    np.testing.assert_allclose(modes.find_roots(n, 30.0, SIGMA, step=step), exact, rtol=1e-11)


def test_scan_reaches_evanescent_high_orders_without_underflow():
    """Rayleigh-like modes at n > k'R: J_n(kR) is tiny there but the scan stays finite."""
    roots = modes.find_roots(90, 50.0, SIGMA)
    assert len(roots) >= 1
    assert np.all(roots * modes.wavenumber_ratio(SIGMA) < 90)


def test_mode_shapes_orthonormal(table):
    nodes, weights = roots_legendre(400)
    r, w = 0.5 * (nodes + 1), 0.5 * weights
    u_r, u_phi = table.shapes(r)
    gram = (u_r * (w * r)) @ u_r.T + (u_phi * (w * r)) @ u_phi.T
    same_order = table.n[:, None] == table.n[None, :]
    np.testing.assert_allclose(gram[same_order], np.eye(len(table))[same_order], atol=1e-10)


def test_modes_carry_no_centre_of_mass_motion(table):
    """n = 1: int u_y dA = -pi int r (u_r - u_phi) dr = 0; the rigid translation is y0."""
    nodes, weights = roots_legendre(400)
    r, w = 0.5 * (nodes + 1), 0.5 * weights
    u_r, u_phi = table.subset(table.n == 1).shapes(r)
    assert np.max(np.abs((u_r - u_phi) @ (w * r))) < 1e-12


def test_rigid_modes_excluded(table):
    assert table.kr.min() > 1.0
    assert np.sum(table.n == 0) == np.sum(table.kr[table.n == 0] <= 12.0)
    assert np.all(table.mass_factor[table.n == 0] == 2.0)
    assert np.all(table.mass_factor[table.n > 0] == 1.0)


def test_rim_amplitudes_match_shapes_at_rim(table):
    u_r, u_phi = table.shapes(np.array([1.0]))
    np.testing.assert_allclose(table.rim_radial, u_r[:, 0], rtol=1e-12)
    np.testing.assert_allclose(table.rim_tangential, u_phi[:, 0], rtol=1e-12, atol=1e-14)
    assert np.all(table.rim_radial >= 0)


def test_mode_table_cache_round_trip(tmp_path, monkeypatch):
    monkeypatch.setenv("DISKIMPACT_CACHE", str(tmp_path))
    first = modes.mode_table(SIGMA, 4, 6.0)
    files = list(tmp_path.glob("modes-*.npz"))
    assert len(files) == 1
    again = modes.mode_table(SIGMA, 4, 6.0)
    np.testing.assert_array_equal(first.kr, again.kr)
    np.testing.assert_array_equal(first.amp_b, again.amp_b)
    other = modes.mode_table(0.25, 4, 6.0)
    assert len(list(tmp_path.glob("modes-*.npz"))) == 2
    assert not np.allclose(other.kr[:3], first.kr[:3])


def test_modal_mass_matches_field_integral(table):
    """rho/2 int |u|^2 dA over the disk = sum M_m Q_m^2 / 2 (M_m = 2M for n = 0, M else)."""
    q = np.random.default_rng(2).normal(size=len(table))
    nodes, weights = roots_legendre(300)
    r, w = 0.5 * (nodes + 1), 0.5 * weights
    phi = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    u_r, u_phi = table.shapes(r)
    field_r = np.einsum("m,mr,mp->rp", q, u_r, np.cos(np.outer(table.n, phi)))
    field_phi = np.einsum("m,mr,mp->rp", q, u_phi, np.sin(np.outer(table.n, phi)))
    integral = np.sum((field_r**2 + field_phi**2) * (w * r)[:, None]) * (2 * np.pi / len(phi))
    mass = math.pi  # rho = 1, R = 1
    assert integral == pytest.approx(np.sum(mass * table.mass_factor * q**2), rel=1e-10)


def _fresh_cache(monkeypatch, folder):
    monkeypatch.setenv("DISKIMPACT_CACHE", str(folder))
    return modes.cache_path(SIGMA, 4, 6.0)


@pytest.mark.parametrize("damage", ["garbage", "truncated", "flipped_value", "other_key"])
def test_stale_or_corrupt_cache_entry_is_rebuilt_not_trusted(tmp_path, monkeypatch, damage):
    path = _fresh_cache(monkeypatch, tmp_path)
    good = modes.mode_table(SIGMA, 4, 6.0)
    stored = dict(np.load(path))
    if damage == "garbage":
        path.write_bytes(b"not a table")
    elif damage == "truncated":
        path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    else:
        if damage == "flipped_value":
            stored["kr"] = stored["kr"] * (1 + 1e-12)  # a plausible table, not the one stored
        else:
            stored["key"] = np.array(str(stored["key"]).replace(f"v{modes.TABLE_VERSION}-", "v0-"))
        np.savez(path, **stored)
    again = modes.mode_table(SIGMA, 4, 6.0)
    np.testing.assert_array_equal(again.kr, good.kr)
    np.testing.assert_array_equal(again.amp_a, good.amp_a)
    with np.load(path) as rewritten:  # replaced by a sound entry, no scratch file left
        np.testing.assert_array_equal(rewritten["kr"], good.kr)
        assert str(rewritten["key"]) == modes.cache_key(SIGMA, 4, 6.0)
    assert [p.name for p in tmp_path.iterdir()] == [path.name]


def test_cache_key_holds_every_input_and_the_code_version(tmp_path, monkeypatch):
    _fresh_cache(monkeypatch, tmp_path)
    key = modes.cache_key(SIGMA, 4, 6.0)
    assert modes.code_version() in key and f"v{modes.TABLE_VERSION}-src" in key
    variants = {modes.cache_path(SIGMA, 4, 6.0), modes.cache_path(0.25, 4, 6.0),
                modes.cache_path(SIGMA, 5, 6.0), modes.cache_path(SIGMA, 4, 6.5),
                modes.cache_path(SIGMA, 4, 6.0, step=0.02)}
    assert len(variants) == 5
    monkeypatch.setattr(modes, "TABLE_VERSION", modes.TABLE_VERSION + 1)
    modes.code_version.cache_clear()
    try:
        assert modes.cache_key(SIGMA, 4, 6.0) != key
    finally:
        monkeypatch.undo()
        modes.code_version.cache_clear()


def test_cache_folder_from_environment(tmp_path, monkeypatch):
    monkeypatch.delenv("DISKIMPACT_CACHE", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert modes.cache_dir() == tmp_path / "xdg" / "diskimpact"
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert modes.cache_dir() == Path.home() / ".cache" / "diskimpact"
    monkeypatch.setenv("DISKIMPACT_CACHE", str(tmp_path / "mine"))
    assert modes.cache_dir() == tmp_path / "mine"


def test_selected_table_is_kept_read_only_for_the_process():
    first, again = modes.select_modes(40, SIGMA), modes.select_modes(40, SIGMA)
    assert first is again
    with pytest.raises(ValueError):
        first.kr[0] = 0.0
    fresh = modes.select_modes(40, SIGMA, use_cache=False)
    np.testing.assert_array_equal(fresh.kr, first.kr)
