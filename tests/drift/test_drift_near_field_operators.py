"""The near field's flow operators (offload.drift.near_field.flow_operators): built once per body and
frequency with rows on the hull panels only, they must give what the full build on hull and lid,
masked to the hull afterwards, gives, and the drift computed with one shared build per frequency
must equal the drift computed result by result and the drift from operators built the former way.

Body: the y = 0 symmetric box barge with its exact lid, as the FLNG is meshed: the joined mesh of
hull and lid interleaves their halves (hull half, lid half, hull half, lid half), the columns of
the hull-row build must be reordered (Capytaine adds the self-influence term on the leading
diagonal), and the second half's rows come from the first half's by the reflection; and the same
barge on plain (merged) meshes, hull faces first, every hull row built. Then the coarse FLNG and
the 30 m LNGC with their lids, whose warped cells are split into triangles: the half-row build
against the same build with every hull row (the reflection refused), fixed and moving.

Both paths evaluate the Green function with Capytaine here (``capytaine_gradient``, autouse): the
operators' far pairs by the series (offload.bem.near_far) are checked against Capytaine's in
tests/bem/test_near_far.py; these tests check what the rows and the reflection do.

Tolerance 1e-10 relative: both paths evaluate the same Green-function integrals panel by panel;
only the order of the sums in the products differs (measured: velocities 1.6e-15 relative on both
barges, waterline potentials 2.0e-15 on the symmetric one, by the reflection, and 0 on the plain
one).
"""

from __future__ import annotations

import logging
import weakref

import capytaine as cpt
import numpy as np
import pytest
import xarray as xr
from capytaine.bem.problems_and_results import DiffractionResult, RadiationResult

from benchmarks.bench_drift import full_mesh_operators
from benchmarks.bench_drift_database import remeshed
from offload.bem import flow as bem_flow
from offload.bem.bodies import BEMBody
from offload.bem.solve import solve_with_details
from offload.drift import near_field
from offload.drift.mean_drift import mean_drift_from_results
from offload.drift.near_field import flow_operators, near_field_mean_drift
from offload.environment import Environment
from offload.errors import InputError
from offload.geometry.hulls import BoxHullParameters, build_hull, flng_hull, lngc_hull

logging.getLogger("capytaine").setLevel(logging.ERROR)
ENV = Environment(depth=30.0, rho=1025.0, g=9.81)
OMEGAS, HEADINGS = (0.7, 1.1), (np.pi, 2.0)
RTOL = 1e-10


@pytest.fixture(autouse=True)
def capytaine_gradient(monkeypatch):
    """flow_operators with Capytaine's evaluation of every pair (module docstring)."""
    def evaluate(gf, rows, cols, params, diagonal=False, early_dot_product=True):
        return gf.evaluate(rows, cols, **params, diagonal_term_in_double_layer=diagonal,
                           early_dot_product=early_dot_product)
    monkeypatch.setattr(bem_flow, "influence_block", evaluate)


@pytest.fixture(scope="module", params=["symmetric", "plain"])
def barge_results(request):
    hull = build_hull(BoxHullParameters(length=40.0, breadth=12.0, draft=4.0, depth=8.0), 4.0)
    wetted, lid = hull.wetted, hull.lid
    if request.param == "plain":
        wetted, lid = wetted.merged(), lid.merged()
    solver, results = solve_with_details([BEMBody("barge", wetted, lid_mesh=lid)], ENV, OMEGAS, HEADINGS,
                                         progress=False)
    body = results[0].problem.body
    mask = np.asarray(body.hull_mask)
    symmetric = isinstance(body.mesh_including_lid, cpt.ReflectionSymmetricMesh)
    assert symmetric == (request.param == "symmetric")
    # symmetric: hull faces not all first (the columns must be reordered); plain: hull first
    assert mask[:mask.sum()].all() != symmetric
    return solver, results


def _synthetic_rao(results) -> xr.DataArray:
    """Arbitrary complex motion amplitudes (the equality of the two paths does not need physical ones)."""
    dofs = sorted({r.radiating_dof for r in results if isinstance(r, RadiationResult)})
    rng = np.random.default_rng(7)
    shape = (len(OMEGAS), len(HEADINGS), len(dofs))
    values = 0.3 * (rng.standard_normal(shape) + 1j * rng.standard_normal(shape))
    return xr.DataArray(values, dims=("omega", "wave_direction", "radiating_dof"),
                        coords={"omega": list(OMEGAS), "wave_direction": list(HEADINGS), "radiating_dof": dofs})


def _rel(a, b) -> float:
    return float(np.abs(np.asarray(a) - np.asarray(b)).max() / np.abs(np.asarray(b)).max())


def test_hull_rows_equal_the_full_build_masked(barge_results):
    solver, results = barge_results
    at_first = [r for r in results if r.omega == OMEGAS[0]]
    ops = flow_operators(solver, at_first[-1])
    body = at_first[0].problem.body
    full = near_field._plain_mesh(body.mesh_including_lid)
    mask = np.asarray(body.hull_mask)
    gf = dict(free_surface=0.0, water_depth=ENV.depth, wavenumber=at_first[0].encounter_wavenumber)
    grad_full = solver.engine.build_fullK_matrix(full, full, **gf)
    S_full = solver.engine.build_S_matrix(ops.waterline_points, full, **gf)
    # rows on the hull panels only, and of the first half of the symmetric barge (its exact full
    # mesh's mirrored faces are the first half's mirror images)
    symmetric = isinstance(body.mesh_including_lid, cpt.ReflectionSymmetricMesh)
    assert (ops.reflection is not None) == symmetric
    assert ops.gradient.shape == (3 * mask.sum() // (2 if symmetric else 1), full.nb_faces)
    for r in at_first:  # 6 radiation results and 2 diffraction results
        vel, phi, phi_wl = ops.flow(r)
        ref = np.stack([grad_full[k] @ r.sources for k in range(3)], axis=-1)[mask]
        # the whole velocity, self-influence (normal) term included, though the drift keeps only
        # its tangential part: the reordered columns must carry that term on the right panels
        assert _rel(vel, ref) < RTOL, r
        assert _rel(phi_wl, S_full @ r.sources) < RTOL, r
        np.testing.assert_array_equal(phi, np.asarray(r.potential)[mask])


@pytest.mark.parametrize("moving", [False, True])
def test_shared_operators_equal_result_by_result(barge_results, moving):
    # mean_drift_from_results builds the operators once per frequency for both headings; calling
    # near_field_mean_drift per diffraction result without them builds them per call; and with
    # the operators built the former way (every row of hull and lid, then the hull rows taken)
    solver, results = barge_results
    rao = _synthetic_rao(results) if moving else None
    shared = mean_drift_from_results(solver, results, rao)
    for d in (r for r in results if isinstance(r, DiffractionResult)):
        rads = [r for r in results if isinstance(r, RadiationResult) and r.omega == d.omega]
        motion = None
        if moving:
            x = rao.sel(omega=d.omega, wave_direction=d.wave_direction)
            motion = {str(k): complex(x.sel(radiating_dof=k)) for k in x["radiating_dof"].values}
        one = near_field_mean_drift(solver, d, rads if moving else (), motion)
        former = near_field_mean_drift(solver, d, rads if moving else (), motion,
                                       operators=full_mesh_operators(solver, d))
        got = np.array([float(shared[f"near_field_{c}"].sel(omega=d.omega, wave_direction=d.wave_direction))
                        for c in ("surge", "sway", "yaw")])
        # relative to the force |F| (the yaw moment to |F| times the barge's length, 40 m)
        force = np.hypot(*one[:2])
        assert force > 0
        for ref in (one, former):
            err = np.abs(got - ref) / (force * np.array([1.0, 1.0, 40.0]))
            assert np.all(err < RTOL), (d.omega, d.wave_direction, err)


def test_geometry_built_once_changes_nothing(barge_results):
    # each body's plain mesh and flow geometry kept (the memos) and the waterline potential by the
    # Green function's evaluate, against both rebuilt for every result as before (the benchmark's
    # `remeshed`): the same numbers in the same order, so equal to the last bit
    solver, results = barge_results
    rao = _synthetic_rao(results)
    kept = mean_drift_from_results(solver, results, rao)
    with remeshed():
        rebuilt = mean_drift_from_results(solver, results, rao)
    xr.testing.assert_identical(kept, rebuilt)


def test_one_build_per_frequency(barge_results, monkeypatch):
    # 2 frequencies x 2 headings, results in solve order (a frequency's together) and with the
    # frequencies alternating (by heading, then frequency)
    import offload.drift.mean_drift as mean_drift

    solver, results = barge_results
    dif = [r for r in results if isinstance(r, DiffractionResult)]
    alternating = sorted(dif, key=lambda r: (r.wave_direction, r.omega)) + [r for r in results if r not in dif]
    assert [r.omega for r in alternating[:4]] == [OMEGAS[0], OMEGAS[1]] * 2
    builds = []
    monkeypatch.setattr(mean_drift, "flow_operators", lambda s, r: builds.append(r.omega) or flow_operators(s, r))
    for order in (results, alternating):
        builds.clear()
        mean_drift_from_results(solver, order, None)
        assert sorted(builds) == sorted(OMEGAS)


def test_operators_of_another_frequency_are_refused(barge_results):
    solver, results = barge_results
    d0, d1 = [r for r in results if isinstance(r, DiffractionResult) and r.wave_direction == HEADINGS[0]]
    with pytest.raises(InputError, match="operators"):
        near_field_mean_drift(solver, d1, operators=flow_operators(solver, d0))


# --------------------------------------------------------------------------------------------------
# rows on the first half of a y = 0 symmetric hull with triangles (warped cells split), against
# every hull row built
# --------------------------------------------------------------------------------------------------

@pytest.fixture(scope="module", params=["flng_coarse", "lngc_30m"])
def hull_with_triangles(request):
    # the coarse FLNG (43 of its 238 half-hull panels triangles) and the 30 m LNGC (72 of 95), both
    # with their lids; one frequency, two headings
    hull = flng_hull("coarse") if request.param == "flng_coarse" else lngc_hull(30.0)
    half_faces = np.asarray(hull.wetted.half.faces)
    assert np.count_nonzero(half_faces[:, 2] == half_faces[:, 3]) > 40
    solver, results = solve_with_details([BEMBody("hull", hull.wetted, lid_mesh=hull.lid)], ENV, (0.6,), HEADINGS,
                                         progress=False)
    return solver, results


def _every_row(monkeypatch, solver, result):
    """The operators with every hull row built (the reflection refused)."""
    with monkeypatch.context() as m:
        m.setattr(near_field, "_reflection", lambda *args: None)
        m.setattr(near_field, "_GEOMETRY", weakref.WeakKeyDictionary())  # not the memo of the reflected rows
        return flow_operators(solver, result)


def test_half_rows_equal_every_row_with_triangles(hull_with_triangles, monkeypatch):
    # the exact full mesh's mirrored triangles keep their repeated vertex in the last slot: the
    # reflection identity holds to round-off (measured: velocities 1e-14 relative on the FLNG,
    # 5e-13 on the LNGC, whose centreline panels are close to their mirror images; waterline
    # potentials 3e-15), so 1e-10
    solver, results = hull_with_triangles
    ops = flow_operators(solver, results[0])
    every = _every_row(monkeypatch, solver, results[0])
    body = results[0].problem.body
    n_hull = int(np.count_nonzero(body.hull_mask))
    assert ops.reflection is not None and every.reflection is None
    assert ops.gradient.shape[0] == 3 * n_hull // 2 and every.gradient.shape[0] == 3 * n_hull
    # the same waterline Simpson points, in another order (the drift sums over them)
    a, b = np.lexsort(ops.waterline_points.T), np.lexsort(every.waterline_points.T)
    np.testing.assert_array_equal(ops.waterline_points[a], every.waterline_points[b])
    for r in results:
        vel, phi, phi_wl = ops.flow(r)
        vel_ref, phi_ref, phi_wl_ref = every.flow(r)
        assert _rel(vel, vel_ref) < RTOL, r
        assert _rel(phi_wl[a], phi_wl_ref[b]) < RTOL, r
        np.testing.assert_array_equal(phi, phi_ref)


@pytest.mark.parametrize("moving", [False, True])
def test_half_row_drift_equals_every_row_drift(hull_with_triangles, monkeypatch, moving):
    solver, results = hull_with_triangles
    rads = [r for r in results if isinstance(r, RadiationResult)]
    rng = np.random.default_rng(3)
    motion = ({r.radiating_dof: complex(*(0.3 * rng.standard_normal(2))) for r in rads} if moving else None)
    body = results[0].problem.body
    length = float(np.ptp(body.mesh.merged().vertices[:, 0]))
    for d in (r for r in results if isinstance(r, DiffractionResult)):
        half = near_field_mean_drift(solver, d, rads if moving else (), motion)
        every = near_field_mean_drift(solver, d, rads if moving else (), motion,
                                      operators=_every_row(monkeypatch, solver, d))
        force = np.hypot(*every[:2])
        assert force > 0
        err = np.abs(half - every) / (force * np.array([1.0, 1.0, length]))
        assert np.all(err < RTOL), (d.wave_direction, err)


def test_the_plain_mesh_is_the_exact_mirror_the_reflection_needs(hull_with_triangles):
    # the reflection's rows are exact only if the second half's panels are the first half's mirror
    # images, centres and vertex slots alike (Capytaine's merged() moves a triangle's repeated
    # vertex to another slot: its centres agree, its integrals do not)
    solver, results = hull_with_triangles
    body = results[0].problem.body
    mesh, mask = body.mesh_including_lid, np.asarray(body.hull_mask)
    assert near_field._reflection(mesh, mask) is not None
    full = near_field._plain_mesh(mesh)
    half = full.nb_faces // 2
    r = np.array([1.0, -1.0, 1.0])
    V, F = np.asarray(full.vertices), np.asarray(full.faces)
    slots = np.where((F[:half, 2] == F[:half, 3])[:, None], [0, 2, 1, 1], [0, 3, 2, 1])
    mirrored = (V[F[:half]] * r)[np.arange(half)[:, None], slots]
    assert np.allclose(V[F[half:]], mirrored, rtol=0.0, atol=1e-12 * np.abs(V).max())
    assert np.allclose(full.faces_centers[half:], full.faces_centers[:half] * r, rtol=0.0,
                       atol=1e-12 * np.abs(V).max())
