"""The deep-water switch of the exterior BEM (issue 10, lever a): at finite depth, frequencies with
k h >= threshold are solved with the infinite-depth Green function and incident wave.

Checks: above the threshold the results equal the finite-depth ones within 2e-3 of each
coefficient's max over the frequencies for a body small against the depth (a 3 m cylinder in 30 m
of water at k h = 6 and 8). The measured difference is 8.6e-4 (added mass), not the exp(-2 k h)
< 1e-5 of the wave terms: it does not fall with k h (k h = 12: 1e-3 in damping) but with the depth
at fixed k h (60 m: 4e-4, 120 m: 3e-4), i.e. it is the finite-depth Green function's approximation
and the sea bed's effect on the body's near field, both independent of the switch's wave-number
question; 2e-3 leaves a factor 2 over it. Above the threshold the result is the deep-water solve
itself (bit-identical), so the Green function and incident wave match. Below the threshold nothing
changes (bit-identical to the switch off); the switch is part of the cache key and listed in the
attrs; a threshold out of range is refused.
"""

from __future__ import annotations

import capytaine as cpt
import numpy as np
import pytest

from offload.bem.bodies import BEMBody
from offload.bem.frequency_grid import coefficient_errors
from offload.bem.solve import exterior_key, solve_exterior, uses_deep_water
from offload.environment import Environment
from offload.errors import InputError

ENV = Environment(depth=30.0, rho=1025.0, g=9.81)
MESH = cpt.mesh_vertical_cylinder(length=4.0, radius=3.0, center=(0, 0, 0), resolution=(2, 16, 3),
                                  reflection_symmetry=True).immersed_part()
BODIES = [BEMBody("c", MESH, (40.0, 0.0, 0.0), lid=False)]
HEADINGS = [np.pi, 0.25 * np.pi]


def _omega_at_kh(kh):
    k = np.asarray(kh, float) / ENV.depth
    return np.sqrt(ENV.g * k * np.tanh(k * ENV.depth))


def test_above_the_threshold_equal_to_finite_depth():
    w = _omega_at_kh([6.0, 8.0])
    off = solve_exterior(BODIES, ENV, w, HEADINGS, use_cache=False, progress=False)
    on = solve_exterior(BODIES, ENV, w, HEADINGS, use_cache=False, progress=False, deep_water_kh=5.0)
    assert np.allclose(on.attrs["deep_water_omegas"], w)
    err = coefficient_errors(off, on)
    assert max(err["added_mass"], err["radiation_damping"], err["excitation_force"]) < 2e-3, err
    assert err["excitation_phase_rad"] < 1e-3
    # and it did solve another problem: the deep-water one
    deep = solve_exterior(BODIES, Environment(depth=np.inf, rho=ENV.rho, g=ENV.g), w, HEADINGS, use_cache=False,
                          progress=False)
    assert np.array_equal(on["excitation_force"].values, deep["excitation_force"].values)


def test_below_the_threshold_nothing_changes(tmp_path):
    w = _omega_at_kh([1.0, 2.5])
    off = solve_exterior(BODIES, ENV, w, HEADINGS, use_cache=False, progress=False)
    on = solve_exterior(BODIES, ENV, w, HEADINGS, cache_dir=tmp_path, progress=False, deep_water_kh=6.0)
    for name in ("added_mass", "radiation_damping", "excitation_force"):
        assert np.array_equal(on[name].values, off[name].values), name
    assert on.attrs["deep_water_omegas"].size == 0 and on.attrs["deep_water_kh"] == 6.0
    assert off.attrs["deep_water_kh"] == -1.0


def test_switch_in_the_cache_key_and_mask():
    b = np.asarray(HEADINGS)
    k_off = exterior_key(BODIES, ENV, b, None, "indirect")
    assert exterior_key(BODIES, ENV, b, None, "indirect", None) == k_off  # off: the key of old caches
    assert exterior_key(BODIES, ENV, b, None, "indirect", 6.0) != k_off
    assert exterior_key(BODIES, ENV, b, None, "indirect", 6.0) != exterior_key(BODIES, ENV, b, None, "indirect", 8.0)
    deep = Environment(depth=np.inf)
    assert exterior_key(BODIES, deep, b, None, "indirect", 6.0) == exterior_key(BODIES, deep, b, None, "indirect")
    w = _omega_at_kh([2.0, 5.999, 6.0, 9.0])
    assert uses_deep_water(w, ENV, 6.0).tolist() == [False, False, True, True]
    assert not uses_deep_water(w, ENV, None).any() and not uses_deep_water(w, deep, 6.0).any()


@pytest.mark.parametrize("bad", [1.0, 25.0, float("nan")])
def test_threshold_out_of_range_is_refused(bad):
    with pytest.raises(InputError, match="deep_water_kh"):
        solve_exterior(BODIES, ENV, [1.0], [0.0], use_cache=False, progress=False, deep_water_kh=bad)
