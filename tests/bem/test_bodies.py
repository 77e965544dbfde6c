"""Bodies off the centreline: the exact full mesh solves as the symmetric one (translation invariance)."""

from __future__ import annotations

import numpy as np

from offload.bem.bodies import BEMBody
from offload.bem.solve import solve_exterior
from offload.conventions import wavenumber
from offload.environment import Environment
from offload.geometry.hulls import lngc_hull


def test_body_moved_off_the_centreline_keeps_its_coefficients():
    """A hull moved sideways by 40 m loses its y = 0 symmetry (solved as the full mesh, not as two
    halves); at constant depth its added mass and damping about its own reference point are
    invariant under the translation and its excitation changes by the incident wave's phase there,
    exp(i k y sin beta) (e^{-i omega t}, docs/conventions.md). 1e-8 relative: round-off of the two
    solves (Capytaine's merged mesh, another discretisation, differs by 1e-4-1e-3 here)."""
    hm = lngc_hull("coarse")
    env = Environment(depth=100.0)
    omega, headings = [0.5, 0.9], np.radians([30.0, 120.0])
    ds = [solve_exterior([BEMBody("lngc", hm.wetted, position=(0.0, y, 0.0), lid_mesh=hm.lid)], env, omega,
                         headings, use_cache=False, progress=False) for y in (0.0, 40.0)]
    for var in ("added_mass", "radiation_damping"):
        a, b = ds[0][var].values, ds[1][var].values
        assert np.max(np.abs(a - b)) <= 1e-8 * np.max(np.abs(a))
    k = wavenumber(np.array(omega), env.depth, env.g)
    phase = np.exp(1j * k[:, None, None] * 40.0 * np.sin(headings)[None, :, None])
    a, b = ds[0]["excitation_force"].values, ds[1]["excitation_force"].values
    assert np.max(np.abs(a * phase - b)) <= 1e-8 * np.max(np.abs(a))
