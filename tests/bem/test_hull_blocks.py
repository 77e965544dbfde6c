"""Influence matrices assembled from per-hull blocks against Capytaine's engine on the whole system."""

from __future__ import annotations

import numpy as np
import pytest
from capytaine.tools.block_circulant_matrices import BlockCirculantMatrix

from offload.bem.bodies import BEMBody, capytaine_system
from offload.bem.hull_blocks import HullBlockEngine, HullBlocks, hull_system, system_matrices
from offload.bem.solve import bem_solver, frequency_problems, green_function
from offload.bem.batched import solve_batch
from offload.environment import Environment
from offload.geometry.hulls import BoxHullParameters, build_hull, lngc_hull

GF = dict(free_surface=0.0, water_depth=60.0, wavenumber=0.08)


@pytest.fixture(scope="module")
def hulls():
    """A small LNGC (30 m panels: warped cells split, triangles) and a box, both with their lids."""
    return lngc_hull(30.0), build_hull(BoxHullParameters(length=120.0, breadth=30.0, draft=8.0, depth=16.0), 15.0)


def _bodies(hulls, y):
    (a, b) = hulls
    if y is None:  # one hull, moved along x (keeps its symmetry)
        return [BEMBody("b", b.wetted, (-220.0, 0.0, 0.0), lid_mesh=b.lid)]
    return [BEMBody("a", a.wetted, (0.0, 0.0, 0.0), lid_mesh=a.lid), BEMBody("b", b.wetted, (-220.0, y, 0.0), lid_mesh=b.lid)]


def _dense(m):
    return np.asarray(m.blocks) if isinstance(m, BlockCirculantMatrix) else np.asarray(m)


@pytest.mark.parametrize("y", [0.0, 45.0, None])
@pytest.mark.parametrize("adjoint", [True, False])
def test_assembled_matrices_equal_capytaines(hulls, y, adjoint):
    """Same entries as Capytaine's engine on the joined system: block-circulant on the centreline,
    dense off it (exact full meshes); one hull alone (None) is its own self block. 1e-12 of the largest entry: the moved hull's self block is
    computed in its own axes, where the coordinates round differently (measured 1e-16). Blocks
    between hulls by Capytaine too (``far_series=False``); with the series: the next test."""
    bodies = _bodies(hulls, y)
    system = capytaine_system(bodies)
    mesh = system.mesh_including_lid
    ref = bem_solver().engine.build_matrices(mesh, mesh, **GF, adjoint_double_layer=adjoint)
    got = system_matrices(green_function(), hull_system(bodies, system), **GF, adjoint_double_layer=adjoint,
                          far_series=False)
    for r, g in zip(ref, got):
        assert type(r) is type(g)
        r, g = _dense(r), _dense(g)
        assert g.shape == r.shape
        assert np.max(np.abs(g - r)) <= 1e-12 * np.max(np.abs(r))


@pytest.mark.parametrize("y", [0.0, 45.0, None])
def test_far_series_matrices_close_to_capytaines(hulls, y):
    """With the far pairs by the series (the default; offload.bem.near_far, whose tests check the
    near pairs bit for bit): within 2e-3 of the largest entry of Capytaine's blocks (its own
    tabulation error on far pairs is about 1e-3 of an entry, tests/bem/test_green_series.py;
    measured here 5e-4 to 1.2e-3), and not equal (the series is in use)."""
    bodies = _bodies(hulls, y)
    h = hull_system(bodies, capytaine_system(bodies))
    for adjoint in (False, True):
        ref = system_matrices(green_function(), h, **GF, adjoint_double_layer=adjoint, far_series=False)
        got = system_matrices(green_function(), h, **GF, adjoint_double_layer=adjoint)
        for r, g in zip(ref, got):
            r, g = _dense(r), _dense(g)
            assert 0 < np.max(np.abs(g - r)) <= 2e-3 * np.max(np.abs(r))


@pytest.mark.parametrize("method", ["direct", "indirect"])
def test_far_series_solve_close_to_capytaine(hulls, method):
    """Forces of the pair solved with the series between the hulls against all-Capytaine blocks:
    within 5e-3 of the largest force of each problem (the entries' difference, above, carried
    through the solve; measured 2.4e-3 (indirect) on these 30 m and 15 m panels at 60 m depth)."""
    import capytaine as cpt
    bodies = _bodies(hulls, 0.0)
    system = capytaine_system(bodies)
    problems = frequency_problems(system, Environment(depth=60.0), 0.7, np.radians([0.0, 60.0]))
    res = [solve_batch(cpt.BEMSolver(engine=HullBlockEngine(bodies, system, green_function=green_function(),
                                                            far_series=far), method=method), problems)
           for far in (False, True)]
    for r, g in zip(*res):
        f_r, f_g = np.array(list(r.forces.values())), np.array(list(g.forces.values()))
        assert np.max(np.abs(f_g - f_r)) <= 5e-3 * np.max(np.abs(f_r))


def test_a_store_shares_self_blocks_and_changes_nothing(hulls):
    """Three arrangements at one frequency with one store: each hull's self block is computed once
    and reused; every matrix is bit for bit the one computed with a store of its own, so results do
    not depend on which arrangements were solved together or in which order."""
    store = HullBlocks()
    arrangements = [_bodies(hulls, 0.0), _bodies(hulls, 0.0)[:1] + [BEMBody("b", hulls[1].wetted, (-300.0, 0.0, 0.0),
                                                                             lid_mesh=hulls[1].lid)],
                    _bodies(hulls, 45.0)]
    hulls = [hull_system(bodies, capytaine_system(bodies)) for bodies in arrangements]
    for h in hulls:
        shared = system_matrices(green_function(), h, store, **GF, adjoint_double_layer=False)
        alone = system_matrices(green_function(), h, **GF, adjoint_double_layer=False)
        for s, a in zip(shared, alone):
            assert np.array_equal(_dense(s), _dense(a))
    assert (store.computed, store.reused) == (2, 4)
    system_matrices(green_function(), hulls[0], store, **{**GF, "wavenumber": 0.1}, adjoint_double_layer=False)
    assert store.computed == 4 and len(store.blocks) == 2  # another frequency: the store starts again


@pytest.mark.parametrize("method", ["direct", "indirect"])
def test_engine_solves_as_capytaine_does(hulls, method):
    """Forces and potentials of the batched solve with the block engine (blocks between hulls by
    Capytaine) against Capytaine's engine: 1e-10 relative (round-off of two factorisations)."""
    bodies = _bodies(hulls, 0.0)
    env = Environment(depth=60.0)
    system = capytaine_system(bodies)
    problems = frequency_problems(system, env, 0.7, np.radians([0.0, 60.0]))
    ref = solve_batch(bem_solver(method), problems, keep_details=True)
    import capytaine as cpt
    solver = cpt.BEMSolver(engine=HullBlockEngine(bodies, system, green_function=green_function(), far_series=False),
                           method=method)
    got = solve_batch(solver, problems, keep_details=True)
    for r, g in zip(ref, got):
        f_r, f_g = np.array(list(r.forces.values())), np.array(list(g.forces.values()))
        assert np.max(np.abs(f_g - f_r)) <= 1e-10 * np.max(np.abs(f_r))
        assert np.max(np.abs(g.potential - r.potential)) <= 1e-10 * np.max(np.abs(r.potential))


def test_blocks_are_placed_as_fancy_indexing_would():
    """The slice-by-run placement equals ``matrix[..., ix_(rows, cols)] = block`` for indices in
    runs of any order and length (a hull's half, lid half, mirror, lid mirror), with a leading
    symmetry axis or without; no index leaves nothing to place."""
    from offload.bem.hull_blocks import _place

    rng = np.random.default_rng(0)
    rows, cols = np.array([3, 4, 5, 9, 10, 2]), np.array([0, 1, 7, 11])
    for lead in ((), (2,)):
        block = rng.normal(size=lead + (rows.size, cols.size))
        got, ref = np.zeros(lead + (12, 12)), np.zeros(lead + (12, 12))
        _place(got, rows, cols, block)
        ref[(Ellipsis, *np.ix_(rows, cols))] = block
        assert np.array_equal(got, ref)
    empty = np.zeros((4, 4))
    _place(empty, np.array([], int), np.array([1, 2]), np.zeros((0, 2)))
    assert not empty.any()
