"""Catenary solver vs an independent oracle, its limits and its input checks.

The oracle integrates the differential equations of an elastic cable numerically (scipy DOP853 in the
unstretched arc length, from the fairlead down; sea-bed part integrated with its own friction ODE) and
shoots on the fairlead tensions with a general root finder: no closed form of the solver is reused.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import integrate, optimize

from offload.errors import InputError
from offload.mooring.catenary import (_TOL, _newton_step, finite_difference_stiffness, forward_map, solve_catenary,
                                      solve_for_pretension)
from offload.mooring.line import MooringLine, Segment, mpls20_line


def _oracle_end(line: MooringLine, H: float, VF: float) -> np.ndarray:
    """Fairlead position relative to the anchor for fairlead tensions (H, VF), by ODE integration."""
    L, w, EA = line.lengths, line.weights, line.stiffnesses
    x = z = 0.0
    V = VF
    laid: list[int] = []
    laid_first = None
    for i in range(len(L) - 1, -1, -1):
        if V <= 0.0:
            laid.append(i)
            continue

        def rhs(s, y, i=i):
            Vs = y[2]
            T = np.hypot(H, Vs)
            return [H / T + H / EA[i], Vs / T + Vs / EA[i], -w[i]]

        def touch(s, y):
            return y[2]
        touch.terminal = True
        sol = integrate.solve_ivp(rhs, (0.0, L[i]), [0.0, 0.0, V], method="DOP853", rtol=1e-13, atol=1e-10,
                                  events=touch)
        x += sol.y[0, -1]
        z += sol.y[1, -1]
        if sol.status == 1:  # touched down after length s_td from the top of the segment
            laid_first = (i, L[i] - sol.t[-1])
            V = 0.0
        else:
            V = sol.y[2, -1]
    # bed part from the touchdown towards the anchor: dT/ds = -mu w, T >= 0, dx/ds = 1 + T/EA
    T = H
    pieces = ([laid_first] if laid_first else []) + [(i, L[i]) for i in laid]
    for i, length in pieces:
        c = line.seabed_friction * w[i]
        sol = integrate.solve_ivp(lambda s, y: [1.0 + max(y[1], 0.0) / EA[i], -c if y[1] > 0 else 0.0],
                                  (0.0, length), [0.0, T], method="DOP853", rtol=1e-13, atol=1e-9,
                                  max_step=length / 50)
        x += sol.y[0, -1]
        T = max(sol.y[1, -1], 0.0)
    return np.array([x, z])


def _oracle_solve(line: MooringLine, X: float, Z: float, guess) -> np.ndarray:
    sol = optimize.root(lambda q: _oracle_end(line, *q) - [X, Z], guess, method="hybr", tol=1e-13)
    assert sol.success
    return sol.x


def _oracle_stiffness_xx(line, X, Z, guess, h=0.05):
    p = _oracle_solve(line, X + h, Z, guess)
    m = _oracle_solve(line, X - h, Z, guess)
    return (p[0] - m[0]) / (2 * h)


@pytest.mark.parametrize("pretension, friction, td_segment", [
    (2.14e6, 0.0, 1),   # touchdown on the bottom segment
    (0.87e6, 0.0, 2),   # touchdown on the second segment: the 1-2 junction lies on the sea bed
    (1.72e6, 0.6, 1),   # with sea-bed friction
])
def test_catenary_matches_ode_oracle(pretension, friction, td_segment):
    line = mpls20_line(friction)
    sol = solve_for_pretension(line, 121.0, pretension)
    assert sol.touchdown_segment == td_segment
    H, V = _oracle_solve(line, sol.span, 121.0, [0.9 * sol.H, 1.1 * sol.V_fairlead])
    # the brief's acceptance is 0.1 %; both sides are converged to ~1e-10, so a tighter bound would
    # also pass, but 0.1 % is the stated requirement
    assert sol.H == pytest.approx(H, rel=1e-3)
    assert sol.fairlead_tension == pytest.approx(np.hypot(H, V), rel=1e-3)
    assert sol.fairlead_tension == pytest.approx(pretension, rel=1e-9)
    kxx = _oracle_stiffness_xx(line, sol.span, 121.0, [H, V])
    assert sol.stiffness[0, 0] == pytest.approx(kxx, rel=1e-3)


def test_analytic_stiffness_equals_finite_differences_with_junction_on_bed():
    # MoorPy 1.3.0's analytic stiffness was 1-8 % soft in this configuration (issue 8); ours must equal
    # the finite differences of the solver itself to ~1e-6 (FD truncation error at 1 mm steps)
    for friction in (0.0, 0.6):
        line = mpls20_line(friction)
        sol = solve_for_pretension(line, 121.0, 0.87e6)
        K_fd = finite_difference_stiffness(line, sol.span, sol.height, step=1e-3)
        np.testing.assert_allclose(sol.stiffness, K_fd, rtol=1e-6, atol=1e-6 * abs(sol.stiffness).max())


def test_inextensible_limit_is_the_classical_catenary():
    # classical catenary from the touchdown point: z = a (cosh(x/a) - 1), suspended length a sinh(x/a)
    w, a, xs, laid = 1000.0, 400.0, 300.0, 250.0
    Z = a * (np.cosh(xs / a) - 1)
    ls = a * np.sinh(xs / a)
    line = MooringLine((Segment(length=ls + laid, weight=w, EA=1e16),))
    sol = solve_catenary(line, xs + laid, Z)
    # EA = 1e16 N stretches the line by ~T/EA ~ 1e-10: relative agreement to 1e-8 is expected
    assert sol.H == pytest.approx(w * a, rel=1e-8)
    assert sol.V_fairlead == pytest.approx(w * ls, rel=1e-8)
    assert sol.laid_length == pytest.approx(laid, rel=1e-8)
    assert sol.touchdown_x == pytest.approx(laid, rel=1e-8)


def test_taut_weightless_line_is_an_elastic_bar():
    # nearly weightless line shorter than the anchor-fairlead distance: T = EA (D - L) / L
    EA, L, X, Z = 1e6, 99.9, 60.0, 80.0
    line = MooringLine((Segment(length=L, weight=1e-4, EA=EA),))
    sol = solve_catenary(line, X, Z)
    T = EA * (100.0 - L) / L
    # the weight 1e-2 N over the line changes the tension by ~w L / 2 = 5e-3 N of 1000 N
    assert sol.fairlead_tension == pytest.approx(T, rel=1e-5)
    assert sol.H / sol.fairlead_tension == pytest.approx(X / 100.0, rel=1e-5)
    assert sol.touchdown_segment is None and sol.anchor_V > 0


def test_friction_reduces_anchor_tension_by_bed_weight():
    line = mpls20_line(0.3)
    sol = solve_for_pretension(line, 121.0, 2.55e6)
    w1 = line.weights[0]
    # touchdown on segment 1, all laid line has weight w1: T_anchor = H - mu w1 L_laid (if positive)
    assert sol.anchor_H == pytest.approx(max(sol.H - 0.3 * w1 * sol.laid_length, 0.0), rel=1e-12)
    heavy = solve_for_pretension(mpls20_line(5.0), 121.0, 2.55e6)
    assert heavy.anchor_H == 0.0


def test_shape_ends_at_the_fairlead_and_lies_on_the_bed_to_touchdown():
    for friction in (0.0, 0.5):
        sol = solve_for_pretension(mpls20_line(friction), 121.0, 1.3e6)
        x, z = sol.shape(200)
        assert (x[0], z[0]) == (0.0, 0.0)
        assert x[-1] == pytest.approx(sol.span, rel=1e-10)
        assert z[-1] == pytest.approx(121.0, rel=1e-10)
        assert np.all(np.diff(x) > 0) and np.all(z >= 0)
        on_bed = z == 0.0
        assert x[on_bed].max() <= sol.touchdown_x * (1 + 1e-12)
        assert x[~on_bed].min() >= sol.touchdown_x * (1 - 1e-12)


def test_forward_map_jacobian_matches_differences_when_fully_suspended():
    line = MooringLine((Segment(200.0, 500.0, 1e8), Segment(100.0, 100.0, 5e7)))
    H, V = 2e5, 1.4e5 + 5e4  # V_F above the line weight 1.1e5: fully suspended, anchor pulled up
    fw = forward_map(line, H, V)
    assert fw.touchdown_segment is None and fw.anchor_V == pytest.approx(V - line.total_weight)
    for j, h in enumerate((1.0, 1.0)):
        d = np.zeros(2)
        d[j] = h
        p, m = forward_map(line, *(np.array([H, V]) + d)), forward_map(line, *(np.array([H, V]) - d))
        np.testing.assert_allclose(fw.jac[:, j], [(p.X - m.X) / 2 / h, (p.Z - m.Z) / 2 / h], rtol=1e-7)


def test_bad_inputs_name_the_field():
    with pytest.raises(InputError, match="length"):
        solve_catenary(mpls20_line(), 1300.0, 121.0)
    with pytest.raises(InputError, match="EA_N"):
        MooringLine((Segment(100.0, 100.0, -1e6),))
    with pytest.raises(InputError, match="submerged_weight_N_m"):
        MooringLine((Segment(100.0, -5.0, 1e6),))
    with pytest.raises(InputError, match="seabed_friction"):
        MooringLine((Segment(100.0, 5.0, 1e6),), seabed_friction=-1)
    with pytest.raises(InputError, match="pretension.*lifts the drag anchor"):
        solve_for_pretension(mpls20_line(), 121.0, 2.0e7)
    with pytest.raises(InputError, match="pretension.*lifts the drag anchor"):
        solve_for_pretension(mpls20_line(), 121.0, 2.0e7, kind="horizontal")
    with pytest.raises(InputError, match="pretension.*too low"):
        solve_for_pretension(mpls20_line(), 121.0, 5.0e4)
    with pytest.raises(InputError, match="height"):
        solve_catenary(mpls20_line(), 1000.0, -3.0)


@pytest.mark.parametrize("friction, pretension, regime", [
    (0.0, 2.14e6, "touchdown on segment 1"),
    (0.0, 0.87e6, "touchdown on segment 2, the 1-2 junction on the bed"),
    (0.3, 1.72e6, "friction, tension left at the anchor"),
    (0.1, 0.87e6, "friction on two laid segments"),
    (5.0, 0.87e6, "friction taking up the whole tension on the bed"),
])
def test_forward_map_jacobian_matches_differences_in_every_regime(friction, pretension, regime):
    """The closed-form Jacobian d(X, Z)/d(H, V_F) against central differences of the map itself, on
    the MPLS20 line in each sea-bed regime (the Newton steps and the stiffness rest on it). Steps of
    1e-5 of the tension stay inside the regime (no touchdown segment or friction branch crossed);
    their truncation error (h^2 f'''/6) is below 1e-9 of the column, so 1e-7 is the bound."""
    line = mpls20_line(friction)
    sol = solve_for_pretension(line, 121.0, pretension)
    x = np.array([sol.H, sol.V_fairlead])
    fw = forward_map(line, *x)
    if friction == 5.0:
        assert fw.anchor_H == 0.0  # the branch where friction exhausts the tension
    elif friction > 0.0:
        assert 0.0 < fw.anchor_H < sol.H
    for j in range(2):
        h = np.zeros(2)
        h[j] = 1e-5 * x[j]
        p, m = forward_map(line, *(x + h)), forward_map(line, *(x - h))
        assert p.touchdown_segment == m.touchdown_segment == fw.touchdown_segment
        fd = np.array([p.X - m.X, p.Z - m.Z]) / (2 * h[j])
        np.testing.assert_allclose(fw.jac[:, j], fd, rtol=0, atol=1e-7 * np.abs(fd).max(), err_msg=regime)


@pytest.mark.parametrize("pretension", [0.87e6, 1.72e6, 2.96e6])
@pytest.mark.parametrize("moved", [(0.5, 0.0), (-3.0, 0.2), (10.0, -1.0)])
def test_warm_started_solve_equals_the_cold_one(pretension, moved):
    """A line started from the tensions of a nearby fairlead position (the turret's and the mean
    position's warm start) lands on the cold start's solution: both stop within _TOL * scale of the
    fairlead position, so their tensions differ by at most |K| 2 _TOL scale (K the line's stiffness),
    here below 4e-10 of H (the bound is asserted too: it is what lets the warm start keep the results
    within 1e-8); started at the solution itself it returns the same numbers."""
    line = mpls20_line()
    ref = solve_for_pretension(line, 121.0, pretension)
    near = solve_catenary(line, ref.span + moved[0], 121.0 + moved[1])
    cold = solve_catenary(line, ref.span, 121.0)
    warm = solve_catenary(line, ref.span, 121.0, initial=(near.H, near.V_fairlead))
    bound = 2 * _TOL * max(ref.span, 121.0) * np.abs(cold.stiffness).max()
    assert bound < 4e-10 * cold.H
    assert abs(warm.H - cold.H) <= bound and abs(warm.V_fairlead - cold.V_fairlead) <= bound
    np.testing.assert_allclose(warm.stiffness, cold.stiffness, rtol=1e-8)
    same = solve_catenary(line, ref.span, 121.0, initial=(cold.H, cold.V_fairlead))
    assert (same.H, same.V_fairlead) == (cold.H, cold.V_fairlead)


def test_newton_step_is_the_linear_solve():
    """The 2x2 elimination with partial pivoting of the Newton step against numpy's LU solve (both
    backward stable on these well-conditioned matrices: 1e-12), rows swapped or not; a singular
    Jacobian gives None (the solver then takes a gradient step)."""
    rng = np.random.default_rng(7)
    for _ in range(200):
        J = rng.normal(size=(2, 2)) * [[1e-4, 1e-5], [1e-5, 1e-4]]
        r = rng.normal(size=2)
        np.testing.assert_allclose(_newton_step(*J.ravel(), *r), -np.linalg.solve(J, r), rtol=1e-12 * np.linalg.cond(J))
    assert _newton_step(1.0, 2.0, 2.0, 4.0, 1.0, 1.0) is None
    assert _newton_step(0.0, 1.0, 0.0, 3.0, 1.0, 1.0) is None
