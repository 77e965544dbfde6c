"""The near field's flow operators (offload.drift.near_field.flow_operators): built once per body and
frequency with rows on the hull panels only, they must give what the full build on hull and lid,
masked to the hull afterwards, gives, and the drift computed with one shared build per frequency
must equal the drift computed result by result and the drift from operators built the former way.

Body: the y = 0 symmetric box barge with its exact lid, as the FLNG is meshed: the joined mesh of
hull and lid interleaves their halves (hull half, lid half, hull half, lid half), and the columns
of the hull-row build must be reordered (Capytaine adds the self-influence term on the leading
diagonal); and the same barge on plain (merged) meshes, hull faces first.

Tolerance 1e-10 relative: both paths evaluate the same Green-function integrals panel by panel;
only the order of the sums in the products differs (measured: velocities 1.6e-15 relative on both
barges, waterline potentials 1.1e-15 on the symmetric one and 0 on the plain one).
"""

from __future__ import annotations

import logging

import capytaine as cpt
import numpy as np
import pytest
import xarray as xr
from capytaine.bem.problems_and_results import DiffractionResult, RadiationResult

from benchmarks.bench_drift import full_mesh_operators
from offload.bem.bodies import BEMBody
from offload.bem.solve import solve_with_details
from offload.drift.mean_drift import mean_drift_from_results
from offload.drift.near_field import flow_operators, near_field_mean_drift
from offload.environment import Environment
from offload.errors import InputError
from offload.geometry.hulls import BoxHullParameters, build_hull

logging.getLogger("capytaine").setLevel(logging.ERROR)
ENV = Environment(depth=30.0, rho=1025.0, g=9.81)
OMEGAS, HEADINGS = (0.7, 1.1), (np.pi, 2.0)
RTOL = 1e-10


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
    full = body.mesh_including_lid.merged()
    mask = np.asarray(body.hull_mask)
    gf = dict(free_surface=0.0, water_depth=ENV.depth, wavenumber=at_first[0].encounter_wavenumber)
    grad_full = solver.engine.build_fullK_matrix(full, full, **gf)
    S_full = solver.engine.build_S_matrix(ops.waterline_points, full, **gf)
    assert ops.gradient.shape == (3 * mask.sum(), full.nb_faces)  # rows on the hull panels only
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
