"""The finite-depth Green function's eigenfunction series (offload.bem.green_series) against closed
forms, its own boundary conditions and derivatives, and Capytaine's Delhommeau function."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import special

import capytaine as cpt
from offload.bem.green_series import evanescent_wavenumbers, far_blocks, series
from offload.bem.solve import green_function
from offload.conventions import wavenumber

H, G = 100.0, 9.81


def _panel(x, y, z, a=0.005):
    v = np.array([[x - a, y - a, z], [x + a, y - a, z], [x + a, y + a, z], [x - a, y + a, z]])
    return cpt.Mesh(vertices=v, faces=np.array([[0, 1, 2, 3]]))


def _g(omega, rows, cols, adjoint=False, normals=None, depth=H):
    """The series' G (normalised 1/r at the source: -4 pi S / A) from far_blocks at points."""
    k0 = wavenumber(omega, depth, G)
    rows, cols = np.atleast_2d(rows), np.atleast_2d(cols)
    n_r = np.tile([0.0, 0.0, 1.0], (len(rows), 1)) if normals is None else normals[0]
    n_c = np.tile([0.0, 0.0, 1.0], (len(cols), 1)) if normals is None else normals[1]
    S, K = far_blocks(rows, n_r, cols, n_c, np.ones(len(cols)), nu=omega**2 / G, wavenumber=k0, depth=depth,
                      near=np.zeros((len(rows), len(cols)), bool), adjoint_double_layer=adjoint)
    return -4 * np.pi * S, -4 * np.pi * K


@pytest.mark.parametrize("nu", [0.001, 0.05, 0.3, 2.0])
def test_evanescent_wavenumbers_are_the_roots_in_their_brackets(nu):
    """k_n tan(k_n h) = -nu to 1e-10 relative, one root in each ((n - 1/2) pi / h, n pi / h)."""
    k = evanescent_wavenumbers(nu, H, 40)
    n = np.arange(1, 41)
    assert np.all(((n - 0.5) * np.pi / H < k) & (k < n * np.pi / H))
    assert np.max(np.abs(k * np.tan(k * H) + nu) / nu) < 1e-10


@pytest.mark.parametrize("omega", [0.2, 0.6, 1.4])
def test_modes_satisfy_the_free_surface_and_sea_bed_conditions(omega):
    """Every term of the series satisfies dZ/dz = nu Z at z = 0 and dZ/dz = 0 at z = -h, so the sum
    does: the boundary conditions of the finite-depth Green function, to round-off."""
    k0 = wavenumber(omega, H, G)
    s = series(omega**2 / G, k0, H, 10.0)
    z, dz = s.vertical(np.array([0.0, -H]))
    assert np.allclose(dz[:, 0], s.nu * z[:, 0], rtol=1e-10, atol=1e-14)
    assert np.allclose(dz[:, 1], 0.0, atol=1e-12)


def test_deep_water_limit_at_the_free_surface():
    """At 1,000 m depth and 1.5 rad/s (k h = 229) the finite-depth function is the deep-water one
    but for the sea bed's effect on the non-wave part, O(1 / (nu (2 h)^2)) ~ 1e-6 (at 100 m it is
    2e-5 of |G| at R = 20 m: physics, not error); at z = zeta = 0 the deep-water one has a closed form (Wehausen & Laitone 1960, eq. 13.17 with the principal value of
    int J0(kR) / (k - nu) dk = -(pi/2)[H0(nu R) + Y0(nu R)], Struve H0): G = 2/R - pi nu [H0 + Y0]
    + 2 pi i nu J0. The series' one-point value within 1e-5 of |G| (the table's interpolation and
    the series' truncation; Capytaine's Delhommeau function is off by 1.5 % of |G| at R = 168 m
    here, its tabulation near z + zeta = 0)."""
    omega = 1.5
    nu = omega**2 / G
    R = np.array([20.0, 55.0, 168.0, 420.0])
    got, _ = _g(omega, np.zeros((1, 3)), np.column_stack([R, np.zeros(4), np.zeros(4)]), depth=1000.0)
    x = nu * R
    exact = 2 / R - np.pi * nu * (special.struve(0, x) + special.y0(x)) + 2j * np.pi * nu * special.j0(x)
    assert np.max(np.abs(got[0] - exact) / np.abs(exact)) < 1e-5


@pytest.mark.parametrize("omega", [0.3, 0.9])
def test_series_kernel_equals_the_direct_sum(omega):
    """The kernel (tabulated radial functions, four-point interpolation, terms cut at exp(-k_n R)
    < 1e-10) against the series summed directly with scipy's Bessel functions at random points:
    1e-7 relative (interpolation error (dR k)^4 / 43 ~ 1e-9 at the finest radial scale)."""
    rng = np.random.default_rng(3)
    rows = np.column_stack([rng.uniform(-100, 100, 30), rng.uniform(-30, 30, 30), rng.uniform(-12, 0, 30)])
    cols = np.column_stack([rng.uniform(150, 400, 40), rng.uniform(-30, 30, 40), rng.uniform(-12, 0, 40)])
    got, _ = _g(omega, rows, cols)
    k0 = wavenumber(omega, H, G)
    s = series(omega**2 / G, k0, H, 10.0)
    R = np.hypot(rows[:, None, 0] - cols[None, :, 0], rows[:, None, 1] - cols[None, :, 1])
    zr, zc = s.vertical(rows[:, 2])[0], s.vertical(cols[:, 2])[0]
    ref = s.c[0] * np.outer(zr[0], zc[0]) * (special.y0(k0 * R) - 1j * special.j0(k0 * R))
    for n in range(1, len(s.k)):
        ref = ref + s.c[n] * np.outer(zr[n], zc[n]) * special.k0(s.k[n] * R)
    assert np.max(np.abs(got - ref) / np.abs(ref)) < 1e-7


@pytest.mark.parametrize("adjoint", [False, True])
def test_double_layer_is_the_derivative_of_the_single_layer(adjoint):
    """K along the source's normal (direct method) or the collocation point's (adjoint) against a
    centred finite difference of the series' G with the point moved along that normal (oblique
    normals, 1e-3 m steps): 1e-6 of |K| (the difference's truncation error)."""
    rng = np.random.default_rng(5)
    rows = np.column_stack([rng.uniform(-50, 50, 6), rng.uniform(-20, 20, 6), rng.uniform(-12, -1, 6)])
    cols = np.column_stack([rng.uniform(80, 200, 5), rng.uniform(-20, 20, 5), rng.uniform(-12, -1, 5)])
    n_r, n_c = rng.normal(size=(6, 3)), rng.normal(size=(5, 3))
    n_r, n_c = n_r / np.linalg.norm(n_r, axis=1)[:, None], n_c / np.linalg.norm(n_c, axis=1)[:, None]
    _, K = _g(0.7, rows, cols, adjoint, (n_r, n_c))
    d = 1e-3
    if adjoint:
        fd = np.array([[(_g(0.7, rows[i] + d * n_r[i], cols[j])[0] - _g(0.7, rows[i] - d * n_r[i], cols[j])[0])[0, 0]
                        / (2 * d) for j in range(5)] for i in range(6)])
    else:
        fd = np.array([[(_g(0.7, rows[i], cols[j] + d * n_c[j])[0] - _g(0.7, rows[i], cols[j] - d * n_c[j])[0])[0, 0]
                        / (2 * d) for j in range(5)] for i in range(6)])
    assert np.max(np.abs(K - fd)) < 1e-6 * np.max(np.abs(K))


def test_reciprocity():
    """G(x, xi) = G(xi, x): the blocks of two point sets and of the swapped sets are transposes."""
    rng = np.random.default_rng(7)
    a = np.column_stack([rng.uniform(-50, 50, 7), rng.uniform(-20, 20, 7), rng.uniform(-12, 0, 7)])
    b = np.column_stack([rng.uniform(100, 300, 9), rng.uniform(-20, 20, 9), rng.uniform(-12, 0, 9)])
    ab, _ = _g(0.5, a, b)
    ba, _ = _g(0.5, b, a)
    assert np.max(np.abs(ab - ba.T)) < 1e-12 * np.max(np.abs(ab))


@pytest.mark.parametrize("omega", [0.3, 0.9, 1.5])
def test_against_capytaine_on_small_panels(omega):
    """Against Capytaine's finite-depth Delhommeau function (Fortran Prony decomposition) on 1 cm
    panels, whose one-point value is the function itself: within 5e-3 of |G| (measured up to
    2.7e-3: Capytaine's tabulation and Prony fit; the series is exact to 1e-7, above)."""
    gf = green_function()
    k0 = wavenumber(omega, H, G)
    for R, z, zeta in [(50, -5, -5), (150, -2, -8), (300, -1, -10), (600, -6, -3), (37.3, -11, -0.5)]:
        s, _ = gf.evaluate(_panel(0, 0, z), _panel(R, 0, zeta), free_surface=0.0, water_depth=H, wavenumber=k0,
                           adjoint_double_layer=False)
        capy = -4 * np.pi * s[0, 0] / _panel(R, 0, zeta).faces_areas[0]
        ours, _ = _g(omega, np.array([[0.0, 0.0, z]]), np.array([[R, 0.0, zeta]]))
        assert abs(ours[0, 0] - capy) < 5e-3 * abs(ours[0, 0])


def test_gradient_is_the_derivative_of_the_single_layer():
    """The full gradient at the collocation point against centred differences of G along x, y, z:
    1e-6 of its largest component."""
    rng = np.random.default_rng(9)
    rows = np.column_stack([rng.uniform(-50, 50, 4), rng.uniform(-20, 20, 4), rng.uniform(-12, -1, 4)])
    cols = np.column_stack([rng.uniform(80, 200, 3), rng.uniform(-20, 20, 3), rng.uniform(-12, -1, 3)])
    k0 = wavenumber(0.7, H, G)
    S, grad = far_blocks(rows, np.zeros((4, 3)), cols, np.zeros((3, 3)), np.ones(3), nu=0.49 / G, wavenumber=k0,
                         depth=H, near=np.zeros((4, 3), bool), adjoint_double_layer=True, early_dot_product=False)
    d = 1e-3
    fd = np.zeros_like(grad)
    for c in range(3):
        e = np.zeros(3)
        e[c] = d
        fd[c] = (_g(0.7, rows + e, cols)[0] - _g(0.7, rows - e, cols)[0]) / (2 * d) / (-4 * np.pi)
    assert np.max(np.abs(grad - fd)) < 1e-6 * np.max(np.abs(grad))
