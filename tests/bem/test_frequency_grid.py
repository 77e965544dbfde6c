"""Frequency-grid interpolation of the exterior database (issue 10, lever b).

Checks: the interpolated coefficients of a small body agree with direct BEM solves within the 1 %
issue 10 states at check frequencies between the solved ones (relative to each coefficient's max
over frequency, the definition of the tolerance); the incident-wave phase that is divided out is
exactly the one a translation of the body produces (an invariant of the BEM); a sharp resonance of
a fake solver (Lorentzian on a smooth function) is refined and flagged, and the smooth part stays
within the tolerance.
"""

from __future__ import annotations

import capytaine as cpt
import numpy as np
import pytest
import xarray as xr

from offload.bem.bodies import BEMBody
from offload.bem.frequency_grid import (coefficient_errors, incident_phase, interpolate_onto, refine,
                                        solve_interpolated)
from offload.bem.solve import solve_exterior
from offload.conventions import wavenumber
from offload.environment import Environment
from offload.errors import InputError

ENV = Environment(depth=30.0, rho=1025.0, g=9.81)
MESH = cpt.mesh_vertical_cylinder(length=4.0, radius=3.0, center=(0, 0, 0), resolution=(2, 16, 3),
                                  reflection_symmetry=True).immersed_part()


def test_phase_is_that_of_a_translated_body():
    # moving a body by (x, 0) multiplies its Froude-Krylov and diffraction forces by exactly the
    # incident-wave phase there (the BEM problem is the same, seen from a shifted origin); 1e-6
    # relative is far above round-off of the translated panel coordinates and far below any
    # mis-signed or mis-scaled phase (k x = 4-14 rad here). Both bodies off the origin: this
    # cylinder mesh is symmetric about x = 0 (yOz), which a shift along x breaks, and the
    # full-matrix solve differs from the symmetric one at the origin by ~5e-5.
    w, beta = np.array([0.9, 1.3]), np.array([0.25 * np.pi, np.pi])
    near = [BEMBody("c", MESH, (10.0, 0.0, 0.0), lid=False)]
    away = [BEMBody("c", MESH, (-80.0, 0.0, 0.0), lid=False)]
    f0 = solve_exterior(near, ENV, w, beta, use_cache=False, progress=False)
    f1 = solve_exterior(away, ENV, w, beta, use_cache=False, progress=False)
    dofs = list(f0["influenced_dof"].values)
    phase = incident_phase(w, beta, dofs, away, ENV) / incident_phase(w, beta, dofs, near, ENV)
    assert np.allclose(phase, np.exp(-90j * wavenumber(w, ENV.depth)[:, None, None] * np.cos(beta)[None, :, None]))
    assert np.all(incident_phase(w, beta, dofs, [BEMBody("c", MESH)], ENV) == 1.0)
    for name in ("Froude_Krylov_force", "diffraction_force"):
        a = f0[name].transpose("omega", "wave_direction", "influenced_dof").values
        b = f1[name].transpose("omega", "wave_direction", "influenced_dof").values
        assert np.abs(b - a * phase).max() <= 1e-6 * np.abs(a).max(), name


def test_phase_of_each_body_of_a_pair():
    bodies = [BEMBody("a", None, (10.0, 0.0, 0.0)), BEMBody("b", None, (0.0, -20.0, 0.0))]
    p = incident_phase(np.array([1.0]), np.array([0.5 * np.pi]), ["a__Heave", "b__Heave"], bodies, ENV)
    k = wavenumber(1.0, 30.0, 9.81)
    assert np.allclose(p[0, 0], [1.0, np.exp(-20j * k)], rtol=0, atol=1e-12)


@pytest.mark.slow
def test_interpolated_within_one_percent_of_direct_solves(tmp_path):
    # body 60 m from the origin in head and oblique seas: the excitation's phase turns by up to
    # k x = 25 rad over the grid, which the interpolation must not see
    bodies = [BEMBody("c", MESH, (60.0, 0.0, 0.0), lid=False)]
    grid = np.linspace(0.4, 2.0, 41)
    beta = [np.pi, 0.25 * np.pi]
    ds = solve_interpolated(bodies, ENV, grid, beta, cache_dir=tmp_path, progress=False)
    solved = ds["omega"].values[ds["solved"].values]
    assert solved.size < grid.size  # the lever saves solves
    assert ds.attrs["flagged_intervals"].size == 0  # a cylinder has no resonance here
    # check frequencies: unsolved output frequencies nearest the middle of each solved interval
    inside = [grid[(grid > lo) & (grid < hi)] for lo, hi in zip(solved[:-1], solved[1:])]
    check = np.array([x[np.argmin(np.abs(x - x.mean()))] for x in inside if x.size])
    assert check.size >= 5
    direct = solve_exterior(bodies, ENV, check, beta, use_cache=False, progress=False)
    err = coefficient_errors(direct, ds.sel(omega=check), scale=ds)
    worst = max(err["added_mass"], err["radiation_damping"], err["excitation_force"])
    assert worst < 0.01, err
    # the estimate (that of the coarser interpolant, at one point per interval) is not a bound but
    # of the error's size: measured 1.95e-3 against a largest estimate of 1.72e-3
    assert 0.0 < worst <= 3.0 * float(ds["interpolation_error"].max())
    # solved frequencies are the direct solves themselves (read back from the shared cache)
    again = solve_exterior(bodies, ENV, solved, beta, cache_dir=tmp_path, progress=False)
    assert np.array_equal(again["added_mass"].values, ds["added_mass"].sel(omega=solved).values)


def _fake(omega0: float, width: float, strength: float):
    """A fake solver: smooth coefficients (one dof, one heading) plus a Lorentzian at omega0 in the
    added mass; the excitation carries a body's incident-wave phase at x = 160 m."""
    body = BEMBody("b", None, (160.0, 0.0, 0.0))
    calls = []

    def exact(w):
        a = 1.0 + 0.5 * np.sin(w) + strength * width**2 / ((w - omega0) ** 2 + width**2)
        b = w**2 * np.exp(-w)
        f = (1.0 + 0.3 * w + 0.2j * w**2) * incident_phase(w, np.array([0.0]), ["Heave"], [body], ENV)[:, 0, 0]
        return xr.Dataset(
            {"added_mass": (("omega", "influenced_dof", "radiating_dof"), a[:, None, None]),
             "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), b[:, None, None]),
             "Froude_Krylov_force": (("omega", "wave_direction", "influenced_dof"), f[:, None, None]),
             "diffraction_force": (("omega", "wave_direction", "influenced_dof"), 0.1 * f[:, None, None])},
            coords={"omega": w, "wave_direction": [0.0], "influenced_dof": ["Heave"], "radiating_dof": ["Heave"]})

    def solve(w):
        calls.append(np.asarray(w).size)
        ds = exact(np.asarray(w, float))
        ds["excitation_force"] = ds["Froude_Krylov_force"] + ds["diffraction_force"]
        return ds

    return body, solve, exact, calls


def test_sharp_resonance_is_flagged_and_smooth_part_within_tolerance():
    grid = np.linspace(0.2, 2.0, 400)
    body, solve, exact, calls = _fake(omega0=1.1037, width=0.004, strength=2.0)
    solved, estimate, flagged = refine(grid, solve, [body], ENV, tolerance=0.005)
    assert len(flagged) >= 1 and any(lo < 1.1037 < hi for lo, hi in flagged)
    # only around the resonance: its tails 2 (0.004 / d)^2 exceed the tolerance out to d ~ 0.08
    assert all(abs(lo - 1.1037) < 0.1 and abs(hi - 1.1037) < 0.1 for lo, hi in flagged)
    # inside flagged intervals every output frequency is solved
    inside = grid[np.any([(grid > lo) & (grid < hi) for lo, hi in flagged], axis=0)]
    assert np.all(np.isin(inside, solved["omega"].values))
    # the smooth function elsewhere: the interpolant within the tolerance of the exact function
    out = interpolate_onto(solved, grid, [body], ENV)
    ref = exact(grid)
    ref["excitation_force"] = ref["Froude_Krylov_force"] + ref["diffraction_force"]
    err = coefficient_errors(ref, out)
    assert max(err["added_mass"], err["radiation_damping"], err["excitation_force"]) < 0.005
    assert solved.sizes["omega"] < 0.35 * grid.size
    assert np.all(estimate[np.isin(grid, solved["omega"].values)] == 0)


def test_without_the_phase_removal_the_grid_needs_more_solves():
    # the same smooth fake without resonance: with a body 160 m away the phase exp(i k x) turns by
    # ~65 rad over 0.2-2 rad/s; dividing it out is what keeps the number of solves small
    grid = np.linspace(0.2, 2.0, 400)
    body, solve, _, _ = _fake(omega0=1.0, width=1.0, strength=0.0)
    near, _, _ = refine(grid, solve, [body], ENV, tolerance=0.005)
    wrong = BEMBody("b", None, (0.0, 0.0, 0.0))  # phase not removed: the body "is" at the origin
    far, _, _ = refine(grid, solve, [wrong], ENV, tolerance=0.005)
    assert near.sizes["omega"] < 0.5 * far.sizes["omega"]


def test_bad_settings_are_refused_before_any_solve():
    bodies = [BEMBody("c", MESH, lid=False)]
    for kw, field in ((dict(tolerance=0.0), "tolerance"), (dict(initial_count=1), "initial_count"),
                      (dict(max_refinements=11), "max_refinements")):
        with pytest.raises(InputError, match=field):
            solve_interpolated(bodies, ENV, [0.5, 1.0], [0.0], progress=False, use_cache=False, **kw)


def test_phase_follows_the_wave_number_each_frequency_is_solved_with():
    """With the deep-water switch on, frequencies at k h >= the threshold are solved with the deep-water
    incident wave (k = omega^2/g), so their phase must be divided out with it: otherwise the
    interpolated curve jumps at the switch (k_fin (1 - tanh k h) x, 0.05 rad at kh = 3 for 325 m)."""
    mesh = cpt.mesh_vertical_cylinder(radius=2.0, length=4.0, center=(0, 0, -2.0), resolution=(2, 8, 4))
    body = BEMBody("b", mesh, position=(325.0, 0.0, 0.0))
    w = np.array([0.2, 0.5, 1.0, 1.5])  # k h = 0.12 ... 6.9 at 30 m
    kfin = wavenumber(w, ENV.depth, ENV.g)
    deep = kfin * ENV.depth >= 3.0
    assert deep.any() and not deep.all()
    got = incident_phase(w, np.array([0.0]), ["Surge"], [body], ENV, deep_water_kh=3.0)[:, 0, 0]
    k = np.where(deep, w**2 / ENV.g, kfin)
    np.testing.assert_allclose(got, np.exp(1j * k * 325.0), rtol=0, atol=1e-12)
    off = incident_phase(w, np.array([0.0]), ["Surge"], [body], ENV)[:, 0, 0]
    np.testing.assert_allclose(off, np.exp(1j * kfin * 325.0), rtol=0, atol=1e-12)
