"""Issue 21: a transfer study's connections built from the case (about the arranged geometry, or
about the static equilibrium under ``mean_loads_N``) and used by the coupled solve."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from offload.case import load_case
from offload.case.studies import ConnectionSpec
from offload.motions.connections import Attachment, Connection, connection_matrices
from offload.studies.seakeeping import loaded_condition, vessel_model
from offload.studies.connections import study_connections

SMALL = "tests/data/cases/small.toml"
#: the case entry (plain data) and the element the study builds from it, written out
SPEC = ConnectionSpec("hawser", "hawser", (("terminal", (-28.0, 0.0, 5.0)), ("carrier", (18.0, 0.0, 4.0))),
                      2.0e5, stiffness=1.5e5)
HAWSER = Connection("hawser", "hawser", (Attachment("terminal", (-28.0, 0.0, 5.0)), Attachment("carrier", (18.0, 0.0, 4.0))),
                    2.0e5, stiffness=1.5e5)


def _with(case, **changes):
    transfer = dict(case.transfer)
    transfer["tandem"] = dataclasses.replace(case.transfer["tandem"], **changes)
    return dataclasses.replace(case, transfer=transfer)


def _loaded(case):
    study = case.transfer["tandem"]
    models = {v: vessel_model(case, v) for v in study.conditions}
    return {v: [loaded_condition(case, models[v], c) for c in study.conditions[v]] for v in study.conditions}


def _holds(lin, load):
    """The hawser's force on the carrier in x balances its steady surge load ``load`` [N], its only one in
    x (1e-9: the equilibrium's residual)."""
    assert lin.state == "taut"
    assert -lin.force * lin.direction[0] == pytest.approx(-load, rel=1e-9)


def test_arranged_geometry_and_mean_loads():
    """Without mean loads: the element about the arranged geometry at its pretension; with a steady
    aft load on the carrier of 3e5 N (and the terminal held by a stiff earth spring), the hawser's
    tension is that load (the carrier's only horizontal load) and the summary names it."""
    case = _with(load_case(SMALL), connections=(SPEC,))
    positions = case.arrangements["tandem"].positions
    links = study_connections(case, "tandem", _loaded(case))
    K, B, _ = connection_matrices([HAWSER], list(positions), positions)
    np.testing.assert_array_equal(links.stiffness, K)
    assert links.names == ("hawser",) and "hawser: hawser, taut, axial force 2e+05 N" in links.summary
    tie = ConnectionSpec("tie", "spring", (("earth", (60.0, 0.0, 0.0)), ("terminal", (28.0, 0.0, 0.0))),
                         0.0, stiffness=1.0e7)
    held = _with(case, connections=(SPEC, tie), mean_loads={"carrier": (-3.0e5, 0, 0, 0, 0, 0)})
    links = study_connections(held, "tandem", _loaded(held))
    _holds(links.linearised["hawser"], -3.0e5)
    assert links.linearised["tie"].force == pytest.approx(3.0e5, rel=1e-6)  # the earth tie, tilted by the trim
    assert "mean offsets" in links.summary
    assert study_connections(load_case(SMALL), "tandem", _loaded(load_case(SMALL))) is None


def test_turret_in_a_study():
    """``turret_pretension_N``: the case's [mooring] turret on the terminal, about its reference
    point: k_xx that of the mooring study at that pretension (1e-9, the same lines), the sway-yaw
    coupling its arm (CoG x + turret_x_m) times k_yy (1e-4); with a hawser and steady loads the
    equilibrium holds the carrier's load in the hawser, the terminal on the turret."""
    from offload.mooring.study import pretension_study

    base = load_case(SMALL)
    cfg = base.sections["mooring"]
    case = _with(base, turret_pretension=0.6e6)
    loaded = _loaded(case)
    links = study_connections(case, "tandem", loaded)
    K = links.stiffness
    ref = pretension_study([0.6e6], kind=cfg["pretension_kind"], fairlead_height=cfg["fairlead_height_m"],
                           depth=base.environment.depth, turret_x=cfg["turret_x_m"], n_offsets=2, max_offset=1.0)[0]
    assert K[0, 0] == pytest.approx(ref.kxx, rel=1e-9)
    arm = loaded["terminal"][0].rigid_cog[0] + cfg["turret_x_m"]
    assert K[1, 5] == pytest.approx(arm * K[1, 1], rel=1e-4)
    assert np.all(K[6:, 6:] == 0) and links.names == ("turret",) and "turret: 12 catenary lines" in links.summary
    held = _with(case, connections=(SPEC,), mean_loads={"carrier": (-3.0e5, 0, 0, 0, 0, 0),
                                                          "terminal": (-1.0e5, 0, 0, 0, 0, 0)})
    links = study_connections(held, "tandem", _loaded(held))
    _holds(links.linearised["hawser"], -3.0e5)
    assert "turret" in links.names


@pytest.mark.slow
def test_transfer_study_with_a_hawser(tmp_path):
    """The coupled RAOs of the study with a hawser are those of the free study's exterior solved with
    the hawser's matrices added (1e-10), differ from the free ones, and the results name the hawser."""
    from offload.studies.transfer import transfer_study
    from offload.motions.multi_body import coupled_raos

    base = load_case(SMALL)
    case = _with(base, connections=(SPEC,))
    w, heading = base.omega[:2], base.wave_direction[2:3]
    out, rel = transfer_study(case, "tandem", progress=False, cache_dir=tmp_path, omega=w, headings=heading)
    free, rel_free = transfer_study(base, "tandem", progress=False, cache_dir=tmp_path, omega=w, headings=heading)
    assert out.attrs["connections"].startswith("hawser: hawser, taut") and "hawser" in rel.attrs["connections"]
    assert free.attrs["connections"].startswith("none")
    from offload.studies.transfer import _study

    st = _study(case, "tandem", progress=False, cache_dir=tmp_path, omega=w, headings=heading)
    mats = st.matrices(st.exterior["omega"].values)
    ref = coupled_raos(st.exterior, st.vessels, mats, st.sweep, connections=st.links)
    np.testing.assert_allclose(out["rao"].values, ref.values, rtol=1e-10, atol=1e-14)
    assert not np.allclose(out["rao"].values, free["rao"].values, rtol=1e-3)
    # the slack margin: the hawser's elongation RAO e . (u_carrier - u_terminal), written out here
    r = out["rao"]
    e = st.links.linearised["hawser"].direction

    def point(body, p):
        s = r.sel(body=body)
        rot = np.stack([s.sel(dof=d).values for d in ("Roll", "Pitch", "Yaw")], axis=-1)
        tr = np.stack([s.sel(dof=d).values for d in ("Surge", "Sway", "Heave")], axis=-1)
        return tr + np.cross(rot, np.asarray(p))

    elong = np.abs((point("carrier", HAWSER.ends[1].point) - point("terminal", HAWSER.ends[0].point)) @ e)
    top = float(elong.max())
    assert f"dynamic elongation up to {top:.3g} m per m" in out.attrs["connections_slack"]
    limit = st.links.linearised["hawser"].slack_amplitude / top
    assert f"slack in regular waves above {limit:.3g} m amplitude" in out.attrs["connections_slack"]


#: ISO 17357-1:2014 (P50) catalogue values of a 3.3 m x 6.5 m pneumatic fender at 60 % deflection
FENDER_REACTION_60_N, FENDER_ENERGY_60_J, FENDER_DIAMETER_M = 3015e3, 1814e3, 3.3


def test_bundled_side_by_side_with_fenders_and_lines():
    """The bundled moored side by side: its exterior is the free side by side's (the same
    arrangement, gap line and lid: one BEM solve for both), its coupling points and condition too; each fender's table ends at the
    catalogue reaction at 60 % deflection and its area to there is the catalogue energy (4 %: the
    shape between is representative); the linearisation states each element's side (fenders
    compressed, lines taut), the pushes balance the pulls in sway (1e-2 of the push: the lines'
    directions are rounded geometry), and a dynamic deflection beyond a fender's lift-off amplitude
    warns that it lifts off."""
    from scipy.integrate import quad

    from offload.errors import PhysicsWarning
    from offload.motions.connections import law_for
    from offload.studies.connections import check_connections, connection_elements

    case = load_case("mpls20")
    free, moored = case.transfer["side_by_side"], case.transfer["side_by_side_moored"]
    assert moored.arrangement == free.arrangement and moored.gap_lid_epsilon == free.gap_lid_epsilon
    np.testing.assert_array_equal(moored.gap_points, free.gap_points)
    assert moored.gap_lid_x_range == free.gap_lid_x_range and not free.connections
    assert moored.coupling_points == free.coupling_points and moored.conditions == free.conditions
    assert check_connections(case, "side_by_side_moored") == []
    elements = connection_elements(case, "side_by_side_moored")
    positions = case.arrangements[moored.arrangement].positions
    bodies = list(positions)
    _, _, lins = connection_matrices(elements, bodies, positions)
    states = {lin.name: (lin.kind, lin.state) for lin in lins}
    assert {s for k, s in states.values() if k == "fender"} == {"compressed"}
    assert {s for k, s in states.values() if k == "line"} == {"taut"}
    assert sum(k == "fender" for k, _ in states.values()) == 4 and sum(k == "line" for k, _ in states.values()) == 4
    fender = next(c for c in elements if c.kind == "fender")
    assert fender.table[-1, 0] == pytest.approx(0.6 * FENDER_DIAMETER_M)
    assert fender.table[-1, 1] == pytest.approx(FENDER_REACTION_60_N)
    law = law_for(fender, 10.0)
    energy = quad(lambda L: -float(law(np.array(L))[0]), law.free_length - 0.6 * FENDER_DIAMETER_M,
                  law.free_length, limit=200)[0]
    assert energy == pytest.approx(FENDER_ENERGY_60_J, rel=0.04)
    # sway on the carrier: the fenders push it off (-y), the lines pull it back
    push = sum(-lin.force * lin.direction[1] for lin in lins if lin.kind == "fender")
    pull = sum(-lin.force * lin.direction[1] for lin in lins if lin.kind == "line")
    assert push < 0 < pull and pull == pytest.approx(-push, rel=1e-2)
    lift = next(lin for lin in lins if lin.kind == "fender")
    assert lift.slack_amplitude == pytest.approx(-lift.force / lift.stiffness_axial, rel=1e-12)
    with pytest.warns(PhysicsWarning, match=f"{lift.name}.*would lift off"):
        connection_matrices(elements, bodies, positions, dynamic_amplitudes={lift.name: 1.01 * lift.slack_amplitude})


def _hawser_system(**turret):
    """The bundled tandem_hawser with the lng50 carrier (``turret_pretension=``: the study's turret, None
    none; not given: the case's): its bodies, loaded conditions, connections, dof names and a constant
    synthetic added mass (per vessel 6 % of the mass in surge, 80 % in sway, 100 % in heave, parts of
    the inertias)."""
    from offload.motions.multi_body import system_dofs

    case = load_case("mpls20")
    name = "tandem_hawser"
    transfer = dict(case.transfer)
    transfer[name] = dataclasses.replace(case.transfer[name], conditions={"flng": ["operating"], "lngc": ["lng50"]},
                                         **turret)
    case = dataclasses.replace(case, transfer=transfer)
    bodies = list(case.arrangements[case.transfer[name].arrangement].positions)
    loaded = {v: [loaded_condition(case, vessel_model(case, v), case.transfer[name].conditions[v][0])] for v in bodies}
    links = study_connections(case, name, loaded)
    A = np.zeros((12, 12))
    for j, v in enumerate(bodies):
        lc = loaded[v][0]
        m, inertia = lc.total_mass, np.diag(lc.mass_matrix())[3:]
        A[6 * j:6 * j + 6, 6 * j:6 * j + 6] = np.diag([0.06 * m, 0.8 * m, m, 0.2 * inertia[0], inertia[1],
                                                       0.5 * inertia[2]])
    return bodies, loaded, links, system_dofs(bodies), A


@pytest.mark.parametrize("turret", [None, 1.72e6])
def test_bundled_hawser_low_frequency_modes_where_the_mass_spring_estimate_puts_them(turret):
    """The bundled tandem_hawser (lng50), its hawser as the study linearises it, the loaded
    conditions' rigid and liquid masses, and a synthetic exterior with a constant surge added mass
    (6 % of each vessel's displacement; no BEM): the study's modes, searched below the BEM grid with
    connections, hold the relative-surge mode where the two-mass-and-spring estimate
    omega^2 = k_xx (1/M1 + 1/M2) puts it (M = mass + liquid + A11, k_xx the hawser's surge
    stiffness), and with the turret (k_T on the terminal) the two surge modes of the chain
    [[k_T + k, -k], [-k, k]] (measured 0.08 %, asserted 0.5 %: the inclined hawser's coupling
    with heave and pitch and the liquid's sloshing are left out of the estimate)."""
    import xarray as xr

    from offload.motions.condition_matrices import condition_matrices
    from offload.motions.tank_terms import tank_liquid_mass
    from offload.studies.seakeeping import system_modes

    bodies, loaded, links, names, A = _hawser_system(turret_pretension=turret)
    w = np.linspace(0.1, 1.6, 6)
    ext = xr.Dataset({"added_mass": (("omega", "influenced_dof", "radiating_dof"), np.repeat(A[None], w.size, 0)),
                      "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), np.zeros((w.size, 12, 12)))},
                     coords={"omega": w, "influenced_dof": names, "radiating_dof": names})
    mats = [condition_matrices(loaded[v][0], w, ext, body=v) for v in bodies]
    modes = system_modes(names, mats, [loaded[v][0].liquids for v in bodies], ext, links)
    surge = sorted(m.omega for m in modes if m.dominant_dof.endswith("Surge") and m.omega < w[0])
    M = np.diag([loaded[v][0].mass_matrix()[0, 0] + tank_liquid_mass(loaded[v][0])[0, 0] + A[6 * j, 6 * j]
                 for j, v in enumerate(bodies)])
    k = links.linearised["hawser"].stiffness[0, 0]
    kt = links.stiffness[0, 0] - k  # the turret's k_xx on the terminal (body 0)
    chain = np.array([[kt + k, -k], [-k, k]])
    estimate = np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(M, chain)).real))
    if turret is None:
        assert estimate[1] == pytest.approx(np.sqrt(k * (1 / M[0, 0] + 1 / M[1, 1])), rel=1e-9)
        estimate = estimate[1:]  # the common drift of the free pair: no restoring, no mode
    assert len(surge) == len(estimate)
    np.testing.assert_allclose(surge, estimate, rtol=5e-3)


def test_implied_loads_hold_the_arrangement_and_a_drift_load_adds_to_them():
    """With extra steady loads and no ``mean_loads_N``, the mean position is solved under the loads
    that hold the arranged geometry at the stated forces (``implied_loads``) plus the extra ones:
    with no extra load every element keeps its stated force (1e-9); with 480 kN of aft drift on
    the turret-moored terminal only, the elements' net horizontal force on the carrier (its only
    horizontal loads) still balances its implied load (1e-6 of the pretension scale), the pair moving
    together."""
    from offload.studies.connections import connection_elements, implied_loads

    case = load_case("mpls20")
    name = "side_by_side_moored"
    study = case.transfer[name]
    positions = case.arrangements[study.arrangement].positions
    bodies = list(positions)
    loaded = {v: [loaded_condition(case, vessel_model(case, v), study.conditions[v][0])] for v in bodies}
    elements = connection_elements(case, name)
    implied = implied_loads(elements, bodies, positions)
    still = study_connections(case, name, loaded, {"flng": np.zeros(6)})
    for c in elements:
        assert still.linearised[c.name].force == pytest.approx(c.mean_force, rel=1e-9)
    pushed = study_connections(case, name, loaded, {"flng": np.array([-4.8e5, 0, 0, 0, 0, 0])})
    net = sum(-lin.force * lin.direction for lin in pushed.linearised.values())  # each element's B end is the carrier
    assert all(c.ends[1].body == "lngc" for c in elements)
    np.testing.assert_allclose(net[:2], -implied["lngc"][:2], atol=1e-6 * 1.5e5)


@pytest.mark.slow
def test_hawser_system_modes_equal_the_dense_eigenproblem():
    """The bundled tandem_hawser (lng50) with a synthetic frequency-dependent exterior (added mass
    A0 / (1 + w^2), damping 0.05 A0 w^2 exp(-w^2); no BEM): its modes by the default structured
    inverse iteration equal those of the whole eigenproblem at every trial frequency (dense=True):
    the same count and names (there the nearest eigenvalue, not the one continuing the mode's vector,
    is taken: two close lngc modes near 0.86 rad/s), frequencies to 1e-11 (measured 5e-12: the fixed
    point stops at 1e-10), damping ratios to 1e-12 absolute and 1e-9 relative (measured 1e-13 and 1e-8
    on a mode of zeta = 2e-8, whose dense value itself moves by 3e-9 under a permutation of the companion
    matrix), shapes to 1e-9 of their largest amplitude (measured 6e-11)."""
    import functools
    from unittest import mock

    import xarray as xr

    from offload.motions.condition_matrices import condition_matrices
    from offload.motions.modes import natural_modes
    from offload.studies.seakeeping import system_modes

    bodies, loaded, links, names, A = _hawser_system()
    w = np.linspace(0.1, 1.6, 16)
    dims = ("omega", "influenced_dof", "radiating_dof")
    ext = xr.Dataset({"added_mass": (dims, np.array([A / (1 + x**2) for x in w])),
                      "radiation_damping": (dims, np.array([0.05 * A * x**2 * np.exp(-(x**2)) for x in w]))},
                     coords={"omega": w, "influenced_dof": names, "radiating_dof": names})
    mats = [condition_matrices(loaded[v][0], w, ext, body=v) for v in bodies]
    liquids = [loaded[v][0].liquids for v in bodies]
    fast = system_modes(names, mats, liquids, ext, links)
    with mock.patch("offload.studies.seakeeping.natural_modes", functools.partial(natural_modes, dense=True)):
        dense = system_modes(names, mats, liquids, ext, links)
    assert len(fast) == len(dense) >= 12
    for d, f in zip(dense, fast):
        assert (f.dominant_dof, f.tank_mode) == (d.dominant_dof, d.tank_mode)
        assert f.omega == pytest.approx(d.omega, rel=1e-11)
        assert f.damping_ratio == pytest.approx(d.damping_ratio, rel=1e-9, abs=1e-12)
        np.testing.assert_allclose(f.shape, d.shape, rtol=0, atol=1e-9 * np.abs(d.shape).max())
