"""Turret spread: forces, stiffness (analytic vs finite differences vs an independent line-by-line sum),
the MPLS20 numbers beside thesis Table 3.3, and the CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner
from scipy import optimize

from offload.cli.main import cli
from offload.mooring.catenary import solve_catenary, solve_for_pretension
from offload.mooring.line import mpls20_line
from offload.mooring.study import pretension_study
from offload.mooring.turret import (excursion_curve, horizontal_stiffness, mpls20_turret, offset_for_force,
                                    stiffness_matrix, turret_state)

THESIS_KXX = (3.77e5, 3.99e5, 4.22e5)  # thesis Table 3.3, N/m
THESIS_MEAN_FORCE = 1.2535e5  # thesis: F_x0 in head seas, JONSWAP Hs 5.5 m, T0 10 s


def _brute_force_surge(turret, dx):
    """Total surge force from lines solved one by one on geometry written out here (not turret code)."""
    fx = 0.0
    for psi in turret.azimuths:
        # anchor at radius R from the undisplaced turret centre; fairlead moved by dx along x
        ax, ay = 192.5 + turret.anchor_radius * np.cos(psi), turret.anchor_radius * np.sin(psi)
        dxl, dyl = ax - (192.5 + dx), ay
        span = np.hypot(dxl, dyl)
        s = solve_catenary(turret.line, span, 121.0)
        fx += s.H * dxl / span
    return fx


def test_zero_offset_balance_and_pitch_moment():
    t = mpls20_turret(1.3e6)
    st = turret_state(t)
    V = st.lines[0].V_fairlead
    # symmetric spread: no horizontal force; the vertical line pulls act at the turret, 192.5 m forward
    assert np.allclose(st.load[:2], 0.0, atol=1e-6 * V)
    assert st.load[2] == pytest.approx(-12 * V, rel=1e-12)
    assert st.load[4] == pytest.approx(12 * V * 192.5, rel=1e-12)


def test_surge_stiffness_analytic_fd_and_independent_sum_agree():
    t = mpls20_turret(0.34e6, kind="horizontal")
    k_an = horizontal_stiffness(turret_state(t))[0, 0]
    K = stiffness_matrix(t)
    h = 0.02
    k_ind = -(_brute_force_surge(t, h) - _brute_force_surge(t, -h)) / (2 * h)
    # analytic vs central differences of 5 cm (FD truncation ~ (h/L)^2 k'' ~ 1e-6)
    assert K[0, 0] == pytest.approx(k_an, rel=1e-5)
    assert k_ind == pytest.approx(k_an, rel=1e-5)
    # groups on the diagonals: kxx = kyy; sway-yaw coupling through the 192.5 m lever arm
    assert K[1, 1] == pytest.approx(K[0, 0], rel=1e-6)
    assert K[1, 5] == pytest.approx(192.5 * K[1, 1], rel=1e-4)
    np.testing.assert_allclose(K, K.T, atol=1e-9 * np.abs(K).max())


def test_stiffness_at_an_offset_matches_excursion_curve_slope():
    t = mpls20_turret(1.72e6)
    c = excursion_curve(t, [7.9, 8.0, 8.1])
    slope = (c.restoring_force[2] - c.restoring_force[0]) / 0.2
    assert c.stiffness[1] == pytest.approx(slope, rel=1e-4)
    K = stiffness_matrix(t, displacement=(8.0, 0, 0, 0, 0, 0))
    assert K[0, 0] == pytest.approx(c.stiffness[1], rel=1e-4)


def test_offset_for_force_inverts_the_curve():
    t = mpls20_turret(0.87e6)
    x = offset_for_force(t, 2.0e6)
    assert -turret_state(t, [x, 0, 0, 0, 0, 0]).load[0] == pytest.approx(2.0e6, rel=1e-8)


def test_mpls20_stiffness_beside_thesis_table_3_3():
    """The thesis's k_xx (Table 3.3, 'pretension' 0.2/0.3/0.4 MN) are reproduced by horizontal
    pretensions of about 0.34-0.39 MN per line, not by 0.2-0.4 MN; its mean offsets 1.20/0.90/0.71 m
    are not F/k_xx of its own stiffnesses (0.33/0.31/0.30 m)."""
    line = mpls20_line()

    def kxx_for(H):
        return pretension_study([H], kind="horizontal", line=line, n_offsets=2, max_offset=1.0)[0].kxx

    H_for = [optimize.brentq(lambda H: kxx_for(H) - k, 2e5, 6e5, xtol=10.0) for k in THESIS_KXX]
    assert 0.33e6 < H_for[0] < H_for[1] < H_for[2] < 0.40e6
    res = pretension_study([0.34e6, 0.39e6], kind="horizontal", mean_force=THESIS_MEAN_FORCE)
    # 1 %: the thesis rounds its stiffnesses to 3 digits; ours 3.788e5 and 4.189e5
    assert res[0].kxx == pytest.approx(THESIS_KXX[0], rel=0.01)
    assert res[1].kxx == pytest.approx(THESIS_KXX[2], rel=0.01)
    # mean offsets: about F/k (the spread is nearly linear over 0.3 m)
    for r in res:
        assert r.mean_offset == pytest.approx(THESIS_MEAN_FORCE / r.kxx, rel=2e-3)
    assert [round(THESIS_MEAN_FORCE / k, 2) for k in THESIS_KXX] == [0.33, 0.31, 0.30]


def test_pretension_sweep_of_fig_3_43():
    # fairlead pretensions 0.87-2.96 MN: anchor radii a few metres apart, touchdown moving from the
    # second segment (1-2 junction on the bed) to the bottom segment
    sols = [solve_for_pretension(mpls20_line(), 121.0, T) for T in (0.87e6, 1.30e6, 1.72e6, 2.14e6, 2.55e6, 2.96e6)]
    assert [s.touchdown_segment for s in sols] == [2, 2, 1, 1, 1, 1]
    assert np.all(np.diff([s.span for s in sols]) > 0)
    assert np.all(np.diff([s.laid_length for s in sols]) < 0)


def test_cli_mooring_json_and_bad_input():
    runner = CliRunner()
    r = runner.invoke(cli, ["mooring", "--pretension", "0.87e6", "--pretension", "1.72e6", "--steps", "4", "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    rows = d["pretensions"]
    assert [row["fairlead_tension_N"] for row in rows] == pytest.approx([0.87e6, 1.72e6], rel=1e-9)
    ref = pretension_study([0.87e6], n_offsets=4)[0]
    assert rows[0]["kxx_N_per_m"] == pytest.approx(ref.kxx, rel=1e-12)
    assert rows[0]["excursion_m"] == pytest.approx(list(ref.curve.offset))
    assert rows[0]["restoring_force_N"] == pytest.approx(list(ref.curve.restoring_force), rel=1e-9)
    bad = runner.invoke(cli, ["mooring", "--pretension", "2e7"])
    assert bad.exit_code != 0 and "lifts the drag anchor" in str(bad.exception)


def test_figures_are_written(tmp_path):
    from offload.mooring.plots import plot_excursion_curves, plot_line_shapes
    sols = [solve_for_pretension(mpls20_line(), 121.0, T) for T in (0.87e6, 2.96e6)]
    assert plot_line_shapes(sols, tmp_path / "a.png").stat().st_size > 1000
    c = excursion_curve(mpls20_turret(0.87e6), [0.0, 1.0, 2.0])
    assert plot_excursion_curves([c], tmp_path / "b.png", ["x"]).stat().st_size > 1000


@pytest.mark.parametrize("offset", [(0.0, 0, 0, 0, 0, 0), (6.0, -3.0, 0.2, 0, 0, 0)])
def test_analytic_6x6_matches_finite_differences_and_kxx(offset):
    """The analytic 6x6 (each line's catenary stiffness as a point load at its fairlead) against the
    central differences of the solved spread, to 1e-4 of each entry (entries below 1e-9 of the
    largest are round-off zeros); its k_xx is issue 8's 1.03e6 N/m at 2.0 MN fairlead pretension."""
    from offload.mooring.turret import linear_stiffness_matrix

    t = mpls20_turret(2.0e6)
    for symmetric in (True, False):
        Ka = linear_stiffness_matrix(t, offset, symmetric=symmetric)
        Kf = stiffness_matrix(t, offset, symmetric=symmetric)
        np.testing.assert_allclose(Ka, Kf, rtol=1e-4, atol=1e-9 * np.abs(Kf).max())
    if offset[0] == 0.0:
        Ka = linear_stiffness_matrix(t)
        assert Ka[0, 0] == pytest.approx(horizontal_stiffness(turret_state(t))[0, 0], rel=1e-12)
        assert Ka[0, 0] == pytest.approx(1.03e6, rel=5e-3)


def test_cli_mooring_json_has_the_6x6():
    from offload.mooring.turret import linear_stiffness_matrix

    r = CliRunner().invoke(cli, ["mooring", "--pretension", "2.0e6", "--steps", "2", "--json"])
    assert r.exit_code == 0, r.output
    K = np.array(json.loads(r.output)["pretensions"][0]["stiffness_6x6"])
    assert K.shape == (6, 6)
    np.testing.assert_allclose(K, linear_stiffness_matrix(mpls20_turret(2.0e6)), rtol=1e-9)
    assert K[0, 0] == pytest.approx(1.03e6, rel=5e-3)


def test_turret_state_started_from_a_nearby_state_equals_the_cold_one():
    """Every line started from a nearby displacement's tensions (as the mean position's iteration
    does) gives the cold start's load to 1e-9 of its largest component (each line within |K| 2 _TOL
    scale, below 4e-10 of its tension: tests/mooring/test_mooring_catenary.py); from the state at
    the same displacement the load is the same numbers."""
    t = mpls20_turret(1.72e6)
    q = np.array([-3.0, 1.5, -0.2, 0.01, -0.004, 0.03])
    near = turret_state(t, q + [0.4, -0.3, 0.05, -0.002, 0.001, -0.01])
    cold = turret_state(t, q)
    warm = turret_state(t, q, initial=near)
    np.testing.assert_allclose(warm.load, cold.load, rtol=0, atol=1e-9 * np.abs(cold.load).max())
    assert np.array_equal(turret_state(t, q, initial=cold).load, cold.load)
