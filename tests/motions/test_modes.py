"""Natural modes by the frequency-dependent eigenproblem (offload.motions.modes) against closed forms.

Tolerances: the closed-form systems are solved to round-off (1e-9 relative: the fixed point stops at
1e-10 and the eigensolver is backward stable); the tank against the analytic rectangular tank to the
finite-element model's own accuracy (measured 4e-9 on the body mode, 1.1e-6 on the sloshing mode; asserted 1e-5).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from offload.geometry.tanks import CuboidTank
from offload.motions.modes import ModalSystem, natural_modes, tank_modal
from offload.sloshing.analytic import rectangular_sway_added_mass
from offload.sloshing.hydrodynamics import solve_tank

G = 9.81


def _zero_exterior(n):
    z = np.zeros((n, n))
    return lambda omega: (z, z)


def test_one_dof_mass_spring_damper():
    m, k, zeta = 2.0e6, 8.0e6, 0.05
    c = 2 * zeta * np.sqrt(k * m)
    sys_ = ModalSystem(("Heave",), np.array([[m]]), np.array([[k]]), np.array([[c]]), _zero_exterior(1))
    (mode,) = natural_modes(sys_, (0.1, 5.0))
    assert mode.omega == pytest.approx(np.sqrt(k / m), rel=1e-9)
    assert mode.damping_ratio == pytest.approx(zeta, rel=1e-9)
    assert mode.damped_omega == pytest.approx(np.sqrt(k / m) * np.sqrt(1 - zeta**2), rel=1e-9)
    assert mode.period == pytest.approx(2 * np.pi / np.sqrt(k / m), rel=1e-9)
    assert mode.dominant_dof == "Heave" and mode.tank_mode is None


def test_two_dof_chain_with_proportional_damping():
    # ground -k1- m1 -k2- m2; C = a M + b K gives zeta_i = a/(2 w_i) + b w_i/2 (Rayleigh damping)
    m1, m2, k1, k2 = 3.0, 1.0, 40.0, 10.0
    M = np.diag([m1, m2])
    K = np.array([[k1 + k2, -k2], [-k2, k2]])
    a, b = 0.02, 0.003
    sys_ = ModalSystem(("Surge", "Sway"), M, K, a * M + b * K, _zero_exterior(2))
    # undamped: det(K - w^2 M) = 0, a quadratic in w^2
    p = m1 * m2
    q = -(m1 * k2 + m2 * (k1 + k2))
    r = (k1 + k2) * k2 - k2**2
    w2 = np.sort(np.roots([p, q, r]).real)
    modes = natural_modes(sys_, (0.1, 20.0))
    assert len(modes) == 2
    for mode, w in zip(modes, np.sqrt(w2)):
        assert mode.omega == pytest.approx(w, rel=1e-9)
        assert mode.damping_ratio == pytest.approx(a / (2 * w) + b * w / 2, rel=1e-9)
    # the lower mode moves both masses in phase, the upper in opposition
    s0, s1 = modes[0].shape, modes[1].shape
    assert (s0[0] / s0[1]).real > 0 > (s1[0] / s1[1]).real


def test_frequency_dependent_added_mass_is_taken_at_the_mode_frequency():
    # A(w) = a0 / (1 + w^2): the undamped mode solves k = w^2 (m + A(w)), found by root finding
    m, k, a0 = 1.0, 4.0, 2.0
    ext = lambda w: (np.array([[a0 / (1 + w**2)]]), np.zeros((1, 1)))  # noqa: E731
    sys_ = ModalSystem(("Pitch",), np.array([[m]]), np.array([[k]]), np.zeros((1, 1)), ext)
    (mode,) = natural_modes(sys_, (0.1, 5.0))
    w = brentq(lambda w: k - w**2 * (m + a0 / (1 + w**2)), 0.1, 5.0, xtol=1e-14)
    assert mode.omega == pytest.approx(w, rel=1e-9)
    assert abs(mode.damping_ratio) < 1e-12
    assert mode.iterations > 2  # it did iterate


def _tank_system(k_sway: float, mass: float, tank, fill: float, density: float, zeta: float = 0.0):
    """A 6-dof body with one tank at its origin, free in sway only (the other dofs stiff far above)."""
    hyd = solve_tank(tank, fill)
    model = tank_modal(hyd, density, (0.0, 0.0, 0.0), zeta, omega_cap=3.0, name="t")
    M = np.diag([mass, mass, mass, 1e9, 1e9, 1e9])
    K = np.diag([1e16, k_sway, 1e16, 1e20, 1e20, 1e20]) + hyd.restoring(density)
    return ModalSystem(tuple("Surge Sway Heave Roll Pitch Yaw".split()), M, K, np.zeros((6, 6)),
                       _zero_exterior(6), (model,)), hyd


def test_tank_modal_model_rebuilds_the_added_mass():
    tank = CuboidTank(40.0, 30.0, 20.0)
    hyd = solve_tank(tank, 8.0)
    pos, rho = (12.0, -3.0, -5.0), 500.0
    for zeta in (0.0, 0.02):
        model = tank_modal(hyd, rho, pos, zeta, omega_cap=1.2)
        for w in (0.3, 0.77, 1.5):
            exact = -(w**2) * hyd.added_mass([w], rho, pos, damping_ratio=zeta)[0]
            den = model.omega**2 - w**2 - 2j * zeta * model.omega * w
            rebuilt = (-(w**2) * (model.static_mass + model.folded(w)) + model.static_stiffness
                       - w**2 * rho * G * np.einsum("n,ni,nj->ij", 1 / den, model.coupling, model.coupling))
            assert np.allclose(rebuilt, exact, rtol=1e-10, atol=1e-10 * np.abs(exact).max())


def test_body_with_one_cuboid_tank_against_the_analytic_coupled_frequencies():
    # sway of a body of mass m on a spring k with a rectangular tank: k = w^2 (m + a_tank(w)), the
    # tank's sway added mass in closed form (Graham & Rodriguez 1952)
    tank, fill, rho = CuboidTank(40.0, 30.0, 20.0), 8.0, 1000.0
    m = 5.0e6
    k = m * 0.5**2
    sys_, hyd = _tank_system(k, m, tank, fill, rho)
    modes = natural_modes(sys_, (0.1, 2.0))
    f = lambda w: k - w**2 * (m + rectangular_sway_added_mass(w, 40.0, 30.0, fill, rho))  # noqa: E731
    # between the poles of the analytic added mass (the odd transverse modes)
    poles = np.sqrt(G * (np.arange(1, 8, 2) * np.pi / 30) * np.tanh(np.arange(1, 8, 2) * np.pi / 30 * fill))
    brackets = [(0.1, poles[0] - 1e-9)] + [(a + 1e-9, b - 1e-9) for a, b in zip(poles[:-1], poles[1:])]
    roots = [brentq(f, a, b, xtol=1e-14) for a, b in brackets if b < 2.0 and np.sign(f(a)) != np.sign(f(b))]
    sway = [md for md in modes if md.dominant_dof == "Sway" or md.tank_mode]
    assert len(roots) >= 2
    for r in roots:
        nearest = min(sway, key=lambda md: abs(md.omega - r))
        assert nearest.omega == pytest.approx(r, rel=1e-5)
    # the two lowest: the body's own (shifted down by the sloshing liquid's mass) and the sloshing one
    assert modes[0].omega < 0.5 and modes[0].dominant_dof == "Sway"
    assert modes[1].tank_mode is not None and "transverse 1" in modes[1].tank_mode


def test_tank_damping_ratio_damps_the_sloshing_mode():
    tank, fill, rho = CuboidTank(40.0, 30.0, 20.0), 8.0, 1000.0
    m = 5.0e6
    undamped, _ = _tank_system(m * 0.25, m, tank, fill, rho)
    damped, _ = _tank_system(m * 0.25, m, tank, fill, rho, zeta=0.02)
    slosh0 = [md for md in natural_modes(undamped, (0.1, 1.4)) if md.tank_mode][0]
    slosh1 = [md for md in natural_modes(damped, (0.1, 1.4)) if md.tank_mode][0]
    assert abs(slosh0.damping_ratio) < 1e-12
    # a sloshing-dominated mode carries most of the tank's 2 %, weighted by its tank share
    assert 0.5 * 0.02 * slosh1.tank_share < slosh1.damping_ratio < 0.02 * 1.01
    assert slosh1.omega == pytest.approx(slosh0.omega, rel=1e-2)


def test_a_tank_with_six_oscillator_modes():
    # six oscillators make the couplings' block 6 x 6, once taken for a tank's 6 x 6 matrix and placed
    # as one (a two-body case whose grid ended at 1.0 rad/s crashed); the modes do not depend on the
    # cap (the folded modes are exact at the trial frequency): equal to the iteration's tolerance.
    # Two bodies, the tank on the second: a stiff first body, the tank's body as in _tank_system
    tank, fill, rho = CuboidTank(40.0, 30.0, 20.0), 8.0, 1000.0
    m = 5.0e6
    one, hyd = _tank_system(m * 0.5**2, m, tank, fill, rho)
    size = np.abs(hyd.participation).max(axis=1)
    w_n = np.sort(np.sqrt(G * hyd.eigenvalues[(size > 1e-12 * size.max()) & (hyd.eigenvalues > 0)]))
    z6 = np.zeros((6, 6))

    def two_bodies(cap):
        tank_model = tank_modal(hyd, rho, (0.0, 0.0, 0.0), 0.0, omega_cap=cap, name="t", body=1)
        stiff = np.diag([1e16, 1e16, 1e16, 1e20, 1e20, 1e20])
        return ModalSystem(tuple(f"{b}__{d}" for b in "ab" for d in one.dofs), np.block([[one.mass, z6], [z6, one.mass]]),
                           np.block([[stiff, z6], [z6, one.stiffness]]), np.zeros((12, 12)), _zero_exterior(12),
                           (tank_model,)), tank_model

    six, model = two_bodies(0.5 * (w_n[5] + w_n[6]))
    assert model.omega.size == 6
    modes = natural_modes(six, (0.1, 2.0))
    ref = natural_modes(two_bodies(3.0)[0], (0.1, 2.0))
    assert len(modes) >= 2
    for a, b in zip(modes[:2], ref[:2]):
        assert a.omega == pytest.approx(b.omega, rel=1e-7)


def _two_tank_body():
    """A 6-dof body with two identical cuboid tanks placed port and starboard (equal shares by symmetry),
    frequency-dependent added mass and radiation damping (damping ratios from 1e-2 down to the sloshing
    modes' 1e-6 or so), free in all six dofs."""
    tank = CuboidTank(40.0, 30.0, 20.0)
    hyd = solve_tank(tank, 8.0)
    tanks = tuple(tank_modal(hyd, 500.0, (10.0, y, -4.0), 0.0, omega_cap=2.0, name=name)
                  for name, y in (("port", 20.0), ("starboard", -20.0)))
    m, inertia = 8.0e7, np.array([4e10, 5e12, 5e12])
    M = np.diag([m, m, m, *inertia])
    K = np.diag([2e5, 3e5, 3e8, 2e10, 8e11, 1e9])
    A0 = np.diag([0.1 * m, 0.8 * m, 1.2 * m, 0.3 * inertia[0], inertia[1], 0.5 * inertia[2]])
    A0[1, 3] = A0[3, 1] = 0.05 * np.sqrt(m * inertia[0])  # sway-roll coupling

    def exterior(w):
        return A0 / (1 + w**2), 0.2 * A0 * w**2 * np.exp(-(w**2))

    return ModalSystem(tuple("Surge Sway Heave Roll Pitch Yaw".split()), M, K, 1e-3 * K, exterior, tanks)


def test_structured_inverse_iteration_equals_the_dense_eigenproblem():
    # the default path follows each mode by structured inverse iteration; dense=True solves every
    # trial frequency's whole companion eigenproblem (the former way). Tolerances: the fixed point
    # stops at 1e-10, so the two stop a few 1e-13 apart in frequency (asserted 1e-11); damping ratios
    # to the eigensolvers' round-off, eps ||A|| ~ 1e-15 in -Re(lambda)/|lambda| (asserted 1e-13 absolute
    # and 1e-9 relative: a permutation of the companion matrix moves the dense values themselves by
    # that much); shares to 1e-9; shapes weighted by sqrt(rigid mass) (the energy measure's scaling,
    # so that metres and radians compare) to 1e-9 of their largest component (measured 3e-11: in
    # metres and radians a component zero by symmetry, 3e-15 m against 1e-16 m, is 7e-9 of the largest).
    system = _two_tank_body()
    weight = np.sqrt(np.diag(system.mass))
    dense = natural_modes(system, (0.05, 1.6), dense=True)
    fast = natural_modes(system, (0.05, 1.6))
    assert len(dense) == len(fast) >= 8
    assert sum(md.tank_mode is not None for md in dense) >= 3
    for d, f in zip(dense, fast):
        assert (f.dominant_dof, f.tank_mode) == (d.dominant_dof, d.tank_mode)
        assert f.omega == pytest.approx(d.omega, rel=1e-11)
        assert f.damped_omega == pytest.approx(d.damped_omega, rel=1e-11)
        assert f.damping_ratio == pytest.approx(d.damping_ratio, rel=1e-9, abs=1e-13)
        assert f.tank_share == pytest.approx(d.tank_share, abs=1e-9)
        x_f, x_d = f.shape * weight, d.shape * weight  # mass-weighted: metres and radians alike
        np.testing.assert_allclose(x_f, x_d, rtol=0, atol=1e-9 * np.abs(x_d).max())
    # identical tanks placed alike hold equal shares: the first tank names the mode, whatever the rounding
    assert all(md.tank_mode.startswith("port") for md in fast if md.tank_mode)
