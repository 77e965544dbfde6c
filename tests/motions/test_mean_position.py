"""Static equilibrium of connected bodies: springs in series (closed form), a hawser holding the
carrier to a turret-moored terminal (the hawser's tension is the carrier's steady load; the
terminal's offset is the turret's own 1-D offset for the total load), slack elements."""

from __future__ import annotations

import numpy as np
import pytest

from offload.errors import InputError
from offload.motions.connections import Attachment, Connection
from offload.motions.mean_position import TurretOn, static_equilibrium
from offload.mooring.turret import linear_stiffness_matrix, mpls20_turret, offset_for_force

BODIES = ("a", "b")
POS = {"a": (0.0, 0.0, 0.0), "b": (-100.0, 0.0, 0.0)}
HULL = np.diag([0.0, 0.0, 1e8, 1e10, 1e12, 0.0])


def test_springs_in_series():
    """a tied to the earth by k1 along x, b to a by k2; F on b: x_a = -F/k1, x_b = x_a - F/k2
    (F towards -x), the k2 element's force F. Linear springs along the x axis: exact."""
    k1, k2, F = 2.0e6, 5.0e5, 3.0e5
    c1 = Connection("k1", "spring", (Attachment("earth", (50.0, 0.0, 0.0)), Attachment("a", (10.0, 0.0, 0.0))), 0.0,
                    stiffness=k1)
    c2 = Connection("k2", "spring", (Attachment("a", (-10.0, 0.0, 0.0)), Attachment("b", (10.0, 0.0, 0.0))), 0.0,
                    stiffness=k2)
    eq = static_equilibrium(BODIES, POS, {"a": HULL, "b": HULL}, [c1, c2], {"b": [-F, 0, 0, 0, 0, 0]})
    assert eq.offsets[0] == pytest.approx(-F / k1, rel=1e-9)
    assert eq.offsets[6] == pytest.approx(-F / k1 - F / k2, rel=1e-9)
    assert eq.forces["k2"] == pytest.approx(F, rel=1e-9)
    assert eq.forces["k1"] == pytest.approx(F, rel=1e-9)  # the earth spring is stretched too
    np.testing.assert_allclose(np.delete(eq.offsets, [0, 6]), 0.0, atol=1e-12)


def test_hawser_to_a_turret_moored_terminal():
    """The carrier's steady load F_b (aft) is held by the hawser: its tension is F_b (the only
    horizontal load on b), the carrier moves aft by the hawser's stretch (F_b - T0)/k relative to
    the terminal, and the terminal's surge offset under F_a + F_b is the turret's
    translation-only offset (:func:`offset_for_force`) within 1e-4 (measured 1.3e-5: its heave and
    pitch, free here, move little); the equilibrium's stiffness holds the turret's 6x6 at that offset."""
    turret = mpls20_turret(2.0e6)
    T0, k = 1.0e6, 4.0e5
    Fa, Fb = 4.0e5, 6.0e5
    h = Connection("hawser", "hawser", (Attachment("a", (-180.0, 0.0, 10.0)), Attachment("b", (60.0, 0.0, 10.0))),
                   T0, stiffness=k)
    flng = np.diag([0.0, 0.0, 2.4e8, 4.0e10, 3.0e13, 0.0])
    lngc = np.diag([0.0, 0.0, 1.1e8, 1.0e10, 6.0e12, 0.0])
    pos = {"a": (0.0, 0.0, 0.0), "b": (-300.0, 0.0, 0.0)}
    eq = static_equilibrium(BODIES, pos, {"a": flng, "b": lngc}, [h],
                            {"a": [-Fa, 0, 0, 0, 0, 0], "b": [-Fb, 0, 0, 0, 0, 0]}, turret=TurretOn("a", turret))
    assert eq.forces["hawser"] == pytest.approx(Fb, rel=1e-8)
    x1d = offset_for_force(turret, Fa + Fb, direction=np.pi)
    assert eq.offsets[0] == pytest.approx(-x1d, rel=1e-4), (eq.offsets[0], x1d)
    assert eq.linearised[0].length - 60.0 == pytest.approx((Fb - T0) / k, rel=1e-9)
    # the reference points move by the stretch up to the terminal's small pitch at the 10 m high chock
    assert eq.offsets[6] - eq.offsets[0] == pytest.approx(-(Fb - T0) / k, rel=1e-4)
    Kt = linear_stiffness_matrix(turret, eq.offsets[:6])
    np.testing.assert_allclose(eq.stiffness[:6, :6] - eq.linearised[0].stiffness[:6, :6], Kt, rtol=1e-12,
                               atol=1e-12 * np.abs(Kt).max())


def test_a_load_that_slackens_the_hawser_is_refused():
    """A steady load pushing the carrier towards the terminal slackens the hawser: nothing holds
    the carrier in surge, no equilibrium."""
    h = Connection("hawser", "hawser", (Attachment("a", (-40.0, 0.0, 0.0)), Attachment("b", (40.0, 0.0, 0.0))),
                   1.0e5, stiffness=4.0e5)
    tie = Connection("tie", "spring", (Attachment("earth", (40.0, 0.0, 0.0)), Attachment("a", (30.0, 0.0, 0.0))),
                     0.0, stiffness=1e6)
    with pytest.raises(InputError, match="no static equilibrium"):
        static_equilibrium(BODIES, POS, {"a": HULL, "b": HULL}, [h, tie], {"b": [5.0e5, 0, 0, 0, 0, 0]})


def test_warm_started_equilibrium_balances_the_cold_loads():
    """The Newton iteration starts each turret evaluation from the previous one's tensions; the mean
    position it returns balances the loads evaluated afresh (every catenary started cold, the
    hawser's law, the hulls' restoring) to the iteration's own tolerance: 1e-9 of the largest load,
    plus 1e-9 for the warm and cold solves' difference (at most 4e-10 of a line's tension,
    tests/mooring/test_mooring_catenary.py)."""
    from offload.motions.connections import arranged_length, element_loads, law_for
    from offload.mooring.turret import turret_state

    turret = mpls20_turret(1.72e6)
    h = Connection("hawser", "hawser", (Attachment("a", (-180.0, 0.0, 10.0)), Attachment("b", (60.0, 0.0, 10.0))),
                   7.0e5, stiffness=2.0e5)
    hulls = {"a": np.diag([0.0, 0.0, 2.4e8, 4.0e10, 3.0e13, 0.0]), "b": np.diag([0.0, 0.0, 1.1e8, 1.0e10, 6.0e12, 0.0])}
    pos = {"a": (0.0, 0.0, 0.0), "b": (-300.0, 0.0, 0.0)}
    loads = {"a": [-4.0e5, 3.0e4, 0, 0, 0, 2.0e6], "b": [-2.0e5, -1.0e4, 0, 0, 0, 0]}
    eq = static_equilibrium(BODIES, pos, hulls, [h], loads, turret=TurretOn("a", turret))
    assert eq.iterations > 1 and abs(eq.offsets[1]) > 1e-3  # the fairleads moved in the iteration
    q = eq.offsets
    r = np.concatenate([loads["a"], loads["b"]]) - np.concatenate([hulls["a"] @ q[:6], hulls["b"] @ q[6:]])
    r += element_loads(h, law_for(h, arranged_length(h, pos)), BODIES, pos, q)[0]
    r[:6] += turret_state(turret, q[:6]).load - turret_state(turret).load
    scale = max(np.abs(np.concatenate([loads["a"], loads["b"]])).max(), h.mean_force)
    assert np.abs(r).max() <= 2e-9 * scale
