"""Tank added mass / restoring: analytic modal solution, SPEC S4 invariants, WAMIT test 22."""

import csv
from pathlib import Path

import numpy as np
import pytest

from offload.conventions import G_DEFAULT
from offload.errors import InputError
from offload.geometry.tanks import CuboidTank, PrismaticTank, SphericalTank
from offload.sloshing.analytic import (rectangular_natural_frequency, rectangular_sway_added_mass,
                                       rectangular_sway_elevation, rectangular_sway_roll_coupling)
from offload.sloshing.hydrodynamics import solve_tank

CUBOID = CuboidTank(38.3, 35.8, 26.1)
PRISM = PrismaticTank(38.3, 35.8, 26.1)
RHO, G = 998.2, 9.81
DATA = Path(__file__).resolve().parents[1] / "data" / "validation"  # copies of shared/data/validation


def _away_from_resonance(w, span, h, margin=0.03):
    sig = rectangular_natural_frequency(np.arange(1, 60, 2), span, h)
    return np.all(np.abs(w[:, None] / sig[None] - 1) >= margin, axis=1)


def _check_translation(hyd, h, wmax, tol):
    w = np.linspace(0.05, wmax, 300)
    A = hyd.added_mass(w, 1.0)
    for j, (L, B) in ((1, (38.3, 35.8)), (0, (35.8, 38.3))):
        ok = _away_from_resonance(w, B, h)
        an = rectangular_sway_added_mass(w[ok], L, B, h)
        # relative to max(|A|, liquid mass): A crosses zero above each resonance
        err = np.abs(A[ok, j, j] - an) / np.maximum(np.abs(an), CUBOID.volume(h))
        assert err.max() < tol, (j, err.max(), w[ok][err.argmax()])


@pytest.mark.parametrize("fraction", [0.1, 0.3, 0.5, 0.9])
def test_sway_surge_vs_analytic(fraction):
    # issue: within 1 % at >= 3 % from a resonance; standard mesh up to 2.5 rad/s (modes 1..7
    # at 10 %): measured <= 0.39 % (10 %), 0.11 % (30 %), 0.04 % (90 %)
    h = fraction * CUBOID.height
    _check_translation(solve_tank(CUBOID, h), h, 2.5, 1e-2)


def test_sway_surge_mesh_convergence():
    # the fine mesh shrinks the error by about 4x (Q2 elements): measured 1.1e-3 -> 3.0e-4 at 30 %
    h = 0.3 * CUBOID.height
    _check_translation(solve_tank(CUBOID, h, resolution="fine"), h, 2.5, 6e-4)


@pytest.mark.parametrize("fraction", [0.3, 0.7])
def test_sway_roll_coupling_vs_analytic(fraction):
    # checks the rotational generalised normals: A_42 from the analytic sway potential
    h = fraction * CUBOID.height
    w = np.linspace(0.05, 1.8, 200)
    w = w[_away_from_resonance(w, 35.8, h)]
    A = solve_tank(CUBOID, h).added_mass(w, 1.0)[:, 1, 3]
    an = rectangular_sway_roll_coupling(w, 38.3, 35.8, h)
    # 1 % of max(|A_42|, m z_g + I_xx) (the quasi-static value); measured <= 0.02 %
    scale = np.maximum(np.abs(an), abs(float(rectangular_sway_roll_coupling(1e-4, 38.3, 35.8, h))))
    assert np.max(np.abs(A - an) / scale) < 1e-2
    m_zg_ixx = CUBOID.volume(h) * h / 2 + CUBOID.free_surface_second_moments(h)[0]
    assert float(rectangular_sway_roll_coupling(1e-4, 38.3, 35.8, h)) == pytest.approx(-m_zg_ixx, rel=1e-6)


def test_real_symmetric_poles_at_modes():
    hyd = solve_tank(PRISM, 7.83)
    w = np.linspace(0.1, 2.0, 200)
    A = hyd.added_mass(w, RHO, position=(10.0, 2.0, 3.0))
    assert np.isrealobj(A)
    np.testing.assert_allclose(A, np.swapaxes(A, 1, 2), rtol=0, atol=1e-9 * np.abs(A).max())
    for direction, j in (("transverse", 1), ("longitudinal", 0)):
        wn = hyd.coupled_modes(direction, 1)[0].omega
        below, above = hyd.added_mass([wn * 0.999, wn * 1.001], RHO)[:, j, j]
        # a simple pole with positive residue: large positive below, large negative above
        m = RHO * PRISM.volume(7.83)
        assert below > 10 * m and above < -10 * m
    # zero damping: nothing else is returned; no pole for the even modes in sway
    even = [m for m in hyd.modes if m.direction == "transverse" and m.order == 2][0]
    a = hyd.added_mass([even.omega * 0.9999, even.omega * 1.0001], RHO)[:, 1, 1]
    assert abs(a[0] - a[1]) < 1e-3 * RHO * PRISM.volume(7.83)


def test_restoring_wamit_split_thesis_and_wamit_formula():
    hyd = solve_tank(PRISM, 7.83)
    p = (20.0, 1.5, -10.0)
    C = hyd.restoring(RHO, position=p, split="wamit")
    A = PRISM.free_surface_area(7.83)
    # thesis: -1.34e7 kg/s^2 per tank at 30 % fresh water (3 s.f.)
    assert C[2, 2] == pytest.approx(-RHO * G * A, rel=1e-12)
    assert C[2, 2] == pytest.approx(-1.34e7, rel=5e-3)
    ixx, iyy = PRISM.free_surface_second_moments(7.83)
    m = RHO * PRISM.volume(7.83)
    zg = PRISM.liquid_centroid(7.83)[2] + p[2]
    # exterior formula with inverted normals: second moments about the vessel axes, weight moment
    assert C[3, 3] == pytest.approx(-RHO * G * (ixx + A * p[1] ** 2) - m * G * zg, rel=1e-12)
    assert C[4, 4] == pytest.approx(-RHO * G * (iyy + A * p[0] ** 2) - m * G * zg, rel=1e-12)
    assert C[2, 4] == pytest.approx(RHO * G * A * p[0], rel=1e-12)
    assert C[2, 3] == pytest.approx(-RHO * G * A * p[1], rel=1e-12)


def test_splits_give_same_impedance():
    hyd = solve_tank(PRISM, 7.83)
    w = np.linspace(0.05, 2.0, 100)
    p = (-30.0, 4.0, -9.0)
    Zw = hyd.impedance(w, 435.0, p, split="wamit")
    Zp = hyd.impedance(w, 435.0, p, split="physics")
    # the wamit split's uniform mode is the numerical FE eigenvector, its restoring the analytic
    # geometry: they agree to round-off of the FE integrals (1e-9 of the largest entry)
    np.testing.assert_allclose(Zw, Zp, rtol=0, atol=1e-9 * np.abs(Zw).max())
    # the fictitious hydrostatic term, eq. 2.26: a33 = rho V + c33 / omega^2
    A = hyd.added_mass(w, 435.0, p, split="wamit")[:, 2, 2]
    c33 = hyd.restoring(435.0, p)[2, 2]
    np.testing.assert_allclose(A, 435.0 * PRISM.volume(7.83) + c33 / w**2, rtol=1e-9)


def test_low_frequency_limit_frozen_liquid_plus_free_surface():
    h = 7.83
    hyd = solve_tank(CUBOID, h)
    p = (12.0, -3.0, -8.0)
    Ap = hyd.added_mass([1e-4], RHO, p, split="physics")[0]
    m = RHO * CUBOID.volume(h)
    # translations: the liquid moves as a frozen mass (physics-split tank added mass -> 0)
    assert np.abs(Ap[:3, :3]).max() < 1e-6 * m
    # the quasi-static free-surface shift: rolling by theta moves the liquid centroid by
    # I_xx theta / V across, pitching by I_yy theta / V along -> inertial couplings -/+ rho I_fs
    ixx, iyy = CUBOID.free_surface_second_moments(h)
    A0 = hyd.added_mass([1e-4], RHO, split="physics")[0]
    assert A0[1, 3] == pytest.approx(-RHO * ixx, rel=1e-6)
    assert A0[0, 4] == pytest.approx(RHO * iyy, rel=1e-6)
    # impedance at omega -> 0: weight terms and -rho g I_fs (the GM correction), both splits
    Z = hyd.impedance([1e-4], RHO, p, split="wamit")[0]
    zg = CUBOID.liquid_centroid(h)[2] + p[2]
    assert Z[3, 3] == pytest.approx(-m * G * zg - RHO * G * ixx, rel=1e-6)
    assert Z[4, 4] == pytest.approx(-m * G * zg - RHO * G * iyy, rel=1e-6)
    assert abs(Z[2, 2]) < 1e-6 * RHO * G * CUBOID.free_surface_area(h)


@pytest.mark.parametrize("tank", [CUBOID, SphericalTank(40.0)])
def test_full_tank_is_a_rigid_mass_in_translation(tank):
    hyd = solve_tank(tank, tank.height)
    p = (5.0, 2.0, 1.0)
    A = hyd.added_mass([0.3, 1.0, 3.0], RHO, p, split="wamit")
    M = hyd.liquid_mass_matrix(RHO, p)
    # no free surface: no frequency dependence, no sloshing modes, no free-surface restoring
    assert hyd.eigenvalues.size == 0 and not hyd.modes
    np.testing.assert_allclose(A[0], A[2], rtol=1e-12)
    # translation rows: exactly the rigid liquid (mass and the m r_g lever arms), 1e-9 = FE
    # round-off (the polyhedral cuboid is exact; the sphere's closed form is exact)
    np.testing.assert_allclose(A[0][:3, :], M[:3, :], rtol=0, atol=1e-9 * M.max())
    C = hyd.restoring(RHO, p)
    mg = RHO * tank.total_volume * G
    assert C[2, 2] == 0.0
    assert C[3, 3] == pytest.approx(-mg * (tank.height / 2 + p[2]), rel=1e-12)
    # the ideal liquid does not rotate rigidly: its rotational inertia is the irrotational one,
    # smaller than the frozen one (zero about the centre of a sphere)
    Ic = A[0][3:, 3:] - M[3:, 3:]
    assert np.all(np.linalg.eigvalsh(Ic) < 1e-9 * M.max())
    if isinstance(tank, SphericalTank):
        np.testing.assert_allclose(hyd.added_mass([1.0], RHO, (0, 0, -20.0))[0][3:, 3:], 0,
                                   atol=1e-6 * M.max())


def test_density_scaling_and_rigid_transformation():
    hyd = solve_tank(PRISM, 10.0)
    w = np.array([0.4, 0.9, 1.3])
    a1 = hyd.added_mass(w, 1.0)
    np.testing.assert_allclose(hyd.added_mass(w, 435.0), 435.0 * a1, rtol=1e-13)
    np.testing.assert_allclose(hyd.restoring(435.0), 435.0 * hyd.restoring(1.0), rtol=1e-13)
    p = np.array([30.0, -4.0, 2.5])
    ap = hyd.added_mass(w, 1.0, p)
    # forces do not depend on the reference point; moments gain p x F
    np.testing.assert_allclose(ap[:, :3, :3], a1[:, :3, :3], rtol=1e-12)
    # roll-sway: M_x' = M_x + p_y F_z - p_z F_y
    np.testing.assert_allclose(ap[:, 3, 1], a1[:, 3, 1] + p[1] * a1[:, 2, 1] - p[2] * a1[:, 1, 1],
                               rtol=1e-10, atol=1e-9 * np.abs(a1).max())


def test_sphere_heave_exact():
    s = SphericalTank(40.0)
    hyd = solve_tank(s, 14.31)
    w = np.array([0.3, 0.7, 1.2])
    a33 = hyd.added_mass(w, 1.0)[:, 2, 2]
    # heave moves the liquid rigidly (phi = z - h + g/omega^2): a33 = V - g A_fs / omega^2;
    # 1e-3 V = chord approximation of the sphere by the meridian mesh (measured 4.4e-4 V)
    np.testing.assert_allclose(a33, s.volume(14.31) - G * s.free_surface_area(14.31) / w**2,
                               rtol=0, atol=1e-3 * s.volume(14.31))
    # translation at low frequency = frozen liquid mass (m = 1 problem), same 1e-3
    assert hyd.added_mass([1e-3], 1.0)[0, 0, 0] == pytest.approx(s.volume(14.31), rel=1e-3)
    assert hyd.added_mass([1e-3], 1.0)[0, 1, 1] == pytest.approx(s.volume(14.31), rel=1e-3)


def test_elevation_vs_analytic_sway_and_quasi_static_roll():
    h = 7.83
    hyd = solve_tank(CUBOID, h)
    names, pts = hyd.standard_gauges()
    assert names[:5] == ["T1", "T2", "T3", "T4", "T5"] and len(pts) == 10
    assert pts[4, 1] == pytest.approx(35.8 / 2) and pts[9, 0] == pytest.approx(38.3 / 2)
    for w in (0.5, 0.9):
        eta = hyd.elevation(w, [0, 1.0, 0, 0, 0, 0], pts[:5])[0]
        an = rectangular_sway_elevation(w, pts[:5, 1], 35.8, h)
        # 1 % of the wall value: the FE surface field is as accurate as the added mass
        np.testing.assert_allclose(eta.real, an, rtol=0, atol=1e-2 * np.abs(an).max())
        assert np.abs(eta.imag).max() == 0.0
    # slow roll about the tank: the surface stays horizontal (earth elevation ~ 0), a gauge on the
    # tank reads -theta y
    theta = 0.01
    eta = hyd.elevation(1e-3, [0, 0, 0, theta, 0, 0], pts[:5])[0]
    rel = hyd.elevation(1e-3, [0, 0, 0, theta, 0, 0], pts[:5], relative=True)[0]
    assert np.abs(eta).max() < 1e-5 * theta * 17.9
    np.testing.assert_allclose(rel.real, -theta * pts[:5, 1], rtol=1e-5, atol=1e-9)
    # heave: the whole surface rises with the tank (1e-6: the probes sit 1e-9 h below the surface)
    np.testing.assert_allclose(hyd.elevation(0.7, [0, 0, 1.0, 0, 0, 0], hyd.surface_grid(5))[0], 1.0,
                               rtol=1e-6)
    with pytest.raises(InputError, match="points"):
        hyd.elevation(0.5, np.zeros(6), [[0.0, 30.0]])


def _wamit22():
    rows = [r for r in csv.reader(l for l in (DATA / "wamit_test22_added_mass_damping.csv").open()
                                  if not l.startswith("#"))]
    head = rows[0]
    return {(float(r[0]), int(r[2]), int(r[3])): float(r[4]) for r in rows[1:]} if head else {}


def test_wamit_test22_tank_behaviour():
    data = _wamit22()
    T = np.array([2.0, 2.5, 3.0])
    w = 2 * np.pi / T
    tank = CuboidTank(2.0, 4.2, 2.0)  # x 2 m, y 4.2 m, liquid depth 1.1 m (validation README 6a)
    hyd = solve_tank(tank, 1.1, g=9.80665)
    a = (hyd.added_mass(w, 1.0, (1.0, 0.0, -0.1)) + hyd.added_mass(w, 1.0, (-1.0, 0.0, -1.1)))
    wamit = np.array([data[(t, 2, 2)] for t in T])
    # first transverse period 2.82 s: the tanks' A22 is negative just above resonance (T = 2.5 s)
    # and positive below (T = 3.0 s), as WAMIT's total A22 (-20.8 -> +152.2)
    assert a[1, 1, 1] < 0 < a[2, 1, 1] and wamit[1] < 0 < wamit[2]
    assert 2 * np.pi / hyd.coupled_modes("transverse", 1)[0].omega == pytest.approx(2.820, abs=2e-3)
    # the hull's own sway added mass (WAMIT total minus both tanks) must be positive, as for any
    # body in deep water: 6.1, 18.0, 40.1 here
    assert np.all(wamit - a[:, 1, 1] > 0)
    # WAMIT's tank hydrostatics: -C33 = 8.40 (free-surface area, rho = 1, per g), C35 = +/- 8.40
    c1 = hyd.restoring(1.0, (1.0, 0.0, -0.1)) / 9.80665
    c2 = hyd.restoring(1.0, (-1.0, 0.0, -1.1)) / 9.80665
    assert c1[2, 2] == pytest.approx(-8.40, abs=5e-3) and c1[2, 4] == pytest.approx(8.40, abs=5e-3)
    assert c2[2, 4] == pytest.approx(-8.40, abs=5e-3)


def test_bad_input():
    with pytest.raises(InputError, match="fill_height"):
        solve_tank(PRISM, 0.0)
    with pytest.raises(InputError, match="fill_height"):
        solve_tank(PRISM, 26.2)
    hyd = solve_tank(PRISM, 7.83, resolution="coarse")
    with pytest.raises(InputError, match="omega"):
        hyd.added_mass([0.0], RHO)
    with pytest.raises(InputError, match="density"):
        hyd.added_mass([0.5], -1.0)
    with pytest.raises(InputError, match="split"):
        hyd.restoring(RHO, split="other")
    with pytest.raises(InputError, match="resolution"):
        solve_tank(PRISM, 7.83, resolution="ultra")


@pytest.mark.parametrize("zeta", [0.0, 0.01, 0.6])
@pytest.mark.parametrize("tank", [PRISM, SphericalTank(19.0)], ids=["prism", "sphere"])
def test_modal_sum_series_equals_the_plain_sum(tank, zeta):
    # modal_sum sums the modes above 2 x the highest frequency by a power series; against the
    # plain sum over every mode: round-off (measured <= 1.1e-15 on the mpls20 tank), hence 1e-13
    from offload.sloshing.hydrodynamics import FAR_FACTOR, modal_sum

    hyd = solve_tank(tank, 0.4 * tank.height, resolution="coarse")
    lam, G = hyd.eigenvalues, hyd.participation
    w = np.concatenate([[0.0], np.linspace(0.05, 1.6, 997), [hyd.modes[1].omega * 1.001]])
    assert (np.sqrt(G_DEFAULT * lam) > FAR_FACTOR * w.max()).sum() > 60  # more than its terms: the series path is taken
    den = lam[None] - (w**2 / G_DEFAULT)[:, None] - 2j * zeta * np.sqrt(lam / G_DEFAULT)[None] * w[:, None]
    keep = lam > 0  # the uniform rise is infinite at omega = 0
    plain = (1.0 / den[:, keep]) @ np.einsum("ni,nj->nij", G[keep], G[keep]).reshape(-1, 36)
    fast = modal_sum(w, lam[keep], G[keep], zeta)
    assert np.abs(fast - plain).max() < 1e-13 * np.abs(plain).max()
    assert np.isrealobj(fast) == (zeta == 0.0)
    # the public path: local_added_mass in both splits
    for split in ("wamit", "physics"):
        ww = w[1:] if split == "wamit" else w
        ref = hyd.static[None] + (hyd.modal_weights(ww, zeta)[:, keep | (split == "wamit")]
                                  @ np.einsum("ni,nj->nij", *(2 * [G[keep | (split == "wamit")]])).reshape(-1, 36)
                                  ).reshape(-1, 6, 6)
        assert np.abs(hyd.local_added_mass(ww, split, zeta) - ref).max() < 1e-13 * np.abs(ref).max()
