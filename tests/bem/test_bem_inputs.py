"""Checks made by the exterior solver before it solves anything."""

from __future__ import annotations

import capytaine as cpt
import numpy as np
import pytest

from offload.bem.bodies import BEMBody
from offload.bem.solve import check_frequencies, check_headings, solve_exterior
from offload.environment import Environment
from offload.errors import InputError, PhysicsWarning


def test_too_coarse_mesh_warns_with_the_panel_size_needed():
    mesh = cpt.mesh_sphere(radius=5.0, resolution=(6, 12)).immersed_part()
    env = Environment(depth=np.inf, rho=1025.0, g=9.81)
    with pytest.warns(PhysicsWarning, match=r"a panel size of at most [0-9.]+ m is needed"):
        solve_exterior([BEMBody("s", mesh, lid=False)], env, [4.0], [0.0], use_cache=False, progress=False)


def test_frequency_and_heading_errors():
    env = Environment(depth=100.0)
    with pytest.raises(InputError, match="must exceed 0.03"):
        check_frequencies([0.02, 0.5], env)  # k h <= 0.1 at 100 m: the finite-depth Green function fails
    with pytest.raises(InputError, match="empty"):
        check_frequencies([], env)
    with pytest.raises(InputError, match="distinct"):
        check_headings([0.0, 2 * np.pi])


def test_memory_estimate_refuses_a_run_that_would_not_fit():
    from offload.bem.solve import check_memory

    mesh = cpt.mesh_sphere(radius=5.0, resolution=(10, 20)).immersed_part()
    bodies = [BEMBody("s", mesh, lid=False)]
    need = check_memory(bodies)
    assert need == 48 * mesh.nb_faces**2
    with pytest.raises(InputError, match="GiB per frequency"):
        check_memory(bodies, available=need)  # 80 % of exactly the need is not enough
    # a pair also keeps each hull's self blocks (offload.bem.hull_blocks): + 48 n_i^2 per hull
    n = mesh.nb_faces
    pair = [BEMBody("s", mesh, lid=False), BEMBody("t", mesh, (30.0, 0.0, 0.0), lid=False)]
    assert check_memory(pair) == 48 * ((2 * n) ** 2 + 2 * n**2)
