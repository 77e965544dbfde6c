"""Parametric MPLS20 hulls: Table 1.2 particulars, panel counts, watertightness, volumes, Mooring Bay."""

from __future__ import annotations

import dataclasses
import hashlib
import math

import capytaine as cpt
import numpy as np
import pytest

from offload.case.model import FIDELITY_LEVELS
from offload.errors import InputError
from offload.geometry.hulls import (
    FIDELITY_TARGET_PANELS,
    BoxHullParameters,
    FLNGHullParameters,
    LNGCHullParameters,
    box_hull,
    build_hull,
    exact_full_mesh,
    flng_hull,
    lngc_hull,
    mooring_bay_clearance,
)
from offload.geometry.mesh_quality import as_arrays, check_mesh, surface_integrals, warp

# Table 1.2 of the thesis (SPEC S1): length, breadth, draft, depth [m], displacement [m3]
TABLE_1_2 = {
    "lngc": dict(length=282.0, breadth=42.0, draft=12.0, depth=26.0, displacement=103921.0),
    "flng": dict(length=360.0, breadth=65.0, draft=12.0, depth=33.0, displacement=275087.0),
}
BUILDERS = {"lngc": lngc_hull, "flng": flng_hull}


@pytest.fixture(scope="module")
def hulls():
    """Every hull at every fidelity, built once (each build takes well under a second)."""
    return {(k, f): BUILDERS[k](f) for k in BUILDERS for f in FIDELITY_LEVELS}


def test_panel_targets_cover_exactly_the_case_fidelity_levels():
    """The levels are named once (case.model); the hull table gives each of them, and only them,
    a panel count for every hull kind."""
    assert tuple(FIDELITY_TARGET_PANELS) == FIDELITY_LEVELS
    assert all(set(t) == {"flng", "lngc", "box"} for t in FIDELITY_TARGET_PANELS.values())


@pytest.mark.parametrize("kind", ["lngc", "flng"])
@pytest.mark.parametrize("fidelity", FIDELITY_LEVELS)
def test_table_1_2_at_every_fidelity(hulls, kind, fidelity):
    hm = hulls[(kind, fidelity)]
    ref = TABLE_1_2[kind]
    p = hm.particulars
    v = hm.closed.vertices
    # dimensions are built exactly (1e-9 m: floating-point round-off only)
    assert p.breadth == pytest.approx(ref["breadth"], abs=1e-9)
    assert p.draft == pytest.approx(ref["draft"], abs=1e-9)
    assert p.depth == pytest.approx(ref["depth"], abs=1e-9)
    if kind == "lngc":
        assert p.length_overall == pytest.approx(ref["length"], abs=1e-9)
        assert v[:, 0].max() == pytest.approx(134.62, abs=1e-9)  # bow 134.62 m ahead of the origin
        assert v[:, 0].min() == pytest.approx(-147.38, abs=1e-9)
    else:
        # 360 m hull from x = -180 to +180 plus the 40 m Mooring Bay to x = -220
        assert v[:, 0].max() == pytest.approx(180.0, abs=1e-9)
        assert v[:, 0].min() == pytest.approx(-220.0, abs=1e-9)
        assert p.length_overall == pytest.approx(ref["length"] + 40.0, abs=1e-9)
    # displacement: the spec asks for 1 %; the tuning reaches 1e-6, independent of the fidelity
    assert p.displacement == pytest.approx(ref["displacement"], rel=1e-5)
    # independent check of the wetted volume with Capytaine's own hydrostatics (panel centres and
    # normals instead of the bilinear-patch integral): within 0.7 % (0.53 % measured on the warped
    # coarse panels of the LNGC's V-shaped ends, below 0.5 % otherwise)
    body = cpt.FloatingBody(mesh=hm.wetted)
    assert body.disp_volume == pytest.approx(ref["displacement"], rel=7e-3)
    assert body.waterplane_area == pytest.approx(p.waterplane_area, rel=5e-3)


def test_panel_counts_grow_with_fidelity_and_hit_targets(hulls):
    for kind in BUILDERS:
        counts = [hulls[(kind, f)].particulars.wetted_panels for f in FIDELITY_LEVELS]
        assert counts == sorted(counts) and len(set(counts)) == 3, (kind, counts)

    def cells(kind, f):  # grid cells: the warped ones count once although split in two triangles
        p = hulls[(kind, f)].particulars
        return p.wetted_panels - p.split_cells

    lngc = {f: cells("lngc", f) for f in FIDELITY_LEVELS}
    flng = {f: cells("flng", f) for f in FIDELITY_LEVELS}
    # ranges of the brief: coarse 300-600 (full LNGC), standard 1,500-2,500, thesis close to the
    # thesis's 1,716 / 3,376 (10 %: the count comes from a panel size, not prescribed exactly)
    assert 300 <= lngc["coarse"] <= 600
    assert 1500 <= lngc["standard"] <= 2500 and 1500 <= flng["standard"] <= 2500
    assert lngc["thesis"] == pytest.approx(3376, rel=0.10)
    assert flng["thesis"] == pytest.approx(1716, rel=0.10)
    for kind in BUILDERS:
        p = hulls[(kind, "coarse")].particulars
        assert p.wetted_panels == 2 * p.wetted_panels_half == hulls[(kind, "coarse")].wetted.nb_faces


def _section_area(vertices, faces, x0):
    """Area of the cross-section x = x0 of a closed outward-oriented surface, from the intersection
    segments of its triangles, each oriented counter-clockwise (seen from +x) by the face normal."""
    tris = np.concatenate([faces[:, [0, 1, 2]], faces[:, [0, 2, 3]]])
    p = vertices[tris]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    d = p[:, :, 0] - x0
    area = 0.0
    for tri, dist, normal in zip(p, d, n):
        pts = []
        for i, j in ((0, 1), (1, 2), (2, 0)):
            if (dist[i] < 0) != (dist[j] < 0):
                t = dist[i] / (dist[i] - dist[j])
                pts.append(tri[i] + t * (tri[j] - tri[i]))
        if len(pts) != 2:
            continue
        a, b = pts[0][1:], pts[1][1:]
        seg = b - a
        if seg[1] * normal[1] - seg[0] * normal[2] < 0:  # outward normal must be on the right
            a, b = b, a
        area += 0.5 * (a[0] * b[1] - b[0] * a[1])
    return area


@pytest.mark.parametrize("kind", ["lngc", "flng"])
def test_closed_mesh_watertight_volume_matches_sections(hulls, kind):
    hm = hulls[(kind, "coarse")]
    r = check_mesh(hm.closed, free_surface=None)
    assert r.watertight and r.outward_normals and r.nonmanifold_edges == 0 and r.degenerate_faces == 0
    v, f = as_arrays(hm.closed)
    xs = np.linspace(v[:, 0].min(), v[:, 0].max(), 161)[1:-1]
    xs = xs + 1e-7  # keep the slices off the grid's station planes
    areas = np.array([_section_area(v, f, x) for x in xs])
    # trapezoidal integration of the section areas vs the divergence-theorem volume: 1 % covers the
    # trapezoid error at the ends and the triangulation vs bilinear-patch difference
    volume_sections = np.trapezoid(areas, xs)
    assert volume_sections == pytest.approx(r.volume, rel=1e-2)
    # parallel midbody: the midship section of the closed LNGC is B x D minus the two bilge corners
    if kind == "lngc":
        a_mid = _section_area(v, f, -6.0)
        rb = 2.5
        expected = 42.0 * 26.0 - 2 * (1 - math.pi / 4) * rb**2
        assert a_mid == pytest.approx(expected, rel=2e-3)  # inscribed polygon of the bilge arc


@pytest.mark.parametrize("kind", ["lngc", "flng", "box"])
def test_wetted_mesh_closed_at_waterline_with_lid(kind):
    hm = {"lngc": lngc_hull, "flng": flng_hull, "box": box_hull}[kind]("coarse")
    assert isinstance(hm.wetted, cpt.ReflectionSymmetricMesh) and hm.wetted.plane == "xOz"
    assert hm.wetted.half.vertices[:, 1].min() >= 0.0  # the stored half is the port side
    r = check_mesh(hm.wetted)
    assert r.closed_at_waterline and r.outward_normals and r.waterline_loops == 1
    assert r.nonmanifold_edges == 0 and r.degenerate_faces == 0
    assert r.volume == pytest.approx(hm.particulars.displacement, rel=1e-12)
    assert np.any(np.abs(hm.wetted.half.vertices[:, 2]) == 0.0)  # a vertex row exactly at z = 0
    assert hm.wetted.generate_lid(z=0.0).nb_faces > 0  # Capytaine's own lid is not empty
    # the hull's own lid covers exactly the waterplane (same waterline vertices; flat panels)
    lid = hm.lid
    assert isinstance(lid, cpt.ReflectionSymmetricMesh)
    assert lid.faces_areas.sum() == pytest.approx(hm.particulars.waterplane_area, rel=1e-10)
    assert np.all(lid.faces_normals[:, 2] < -0.999) and np.all(lid.vertices[:, 2] == 0.0)
    # wetted hull + lid is a closed surface enclosing the displacement
    closed = check_mesh(hm.wetted.join_meshes(lid), free_surface=None)
    assert closed.watertight and closed.volume == pytest.approx(hm.particulars.displacement, rel=1e-10)


def test_box_hull_exact():
    prm = BoxHullParameters(length=100.0, breadth=20.0, draft=8.0, depth=14.0)
    hm = build_hull(prm, 3.0)
    p = hm.particulars
    # flat panels: the divergence theorem is exact up to round-off
    assert p.displacement == pytest.approx(100 * 20 * 8, rel=1e-10)
    assert p.waterplane_area == pytest.approx(100 * 20, rel=1e-10)
    assert p.keel_to_buoyancy == pytest.approx(4.0, rel=1e-10)
    assert p.center_of_buoyancy[0] == pytest.approx(0.0, abs=1e-9)
    assert p.block_coefficient == pytest.approx(1.0, rel=1e-10)
    assert check_mesh(hm.closed, free_surface=None).volume == pytest.approx(100 * 20 * 14, rel=1e-10)


def test_box_hull_with_bilge_radius():
    r = 3.0
    hm = build_hull(BoxHullParameters(length=100.0, breadth=20.0, draft=8.0, depth=14.0, bilge_radius=r), 2.0)
    v = hm.particulars.displacement
    circle = 100 * (20 * 8 - 2 * (1 - math.pi / 4) * r**2)  # exact quarter circles
    # the arc is a polygon inscribed in the circle with at least 4 segments per quarter: the volume
    # lies between that of the 4-segment polygon and that of the circle
    quarter_poly4 = 4 * 0.5 * r**2 * math.sin(math.pi / 8)
    poly4 = 100 * (20 * 8 - 2 * (r**2 - quarter_poly4))
    assert poly4 - 1e-9 <= v < circle


def test_lngc_fore_aft_asymmetry():
    hm = lngc_hull("standard")
    v, f = as_arrays(hm.wetted)
    wl = v[np.abs(v[:, 2]) < 1e-9]
    x_bow, x_stern = wl[:, 0].max(), wl[:, 0].min()

    def half_breadth_near(x0):
        sel = np.abs(wl[:, 0] - x0) < 4.0
        return wl[sel, 1].max()
    # 25 m from each end of the waterline: the fine entrance is narrower than the fuller run
    assert half_breadth_near(x_bow - 25.0) < half_breadth_near(x_stern + 25.0) - 1.0
    assert half_breadth_near(-6.0) == pytest.approx(21.0, abs=1e-9)  # parallel midbody
    # centre of flotation aft of midship of the waterline (fuller run)
    assert hm.particulars.center_of_flotation[0] < 0.5 * (x_bow + x_stern)
    assert 0.70 < hm.particulars.block_coefficient < 0.80  # LNG carriers: about 0.72-0.78


def test_mooring_bay_clearance():
    flng = flng_hull("coarse")
    lngc = lngc_hull("standard")
    # chosen layout: 40 m notch, wings 12.5 m wide; the LNGC bow (30 m inside the bay at a 10 m gap)
    # stays at least 5 m from each wing, keel to deck
    c = mooring_bay_clearance(flng, lngc, gap=10.0)
    assert 5.0 <= c < 20.0
    # a 20 m notch would not take the LNGC's bow: the check can fail (wider wings displace more, so
    # the target displacement is raised to keep the FLNG buildable)
    narrow = flng_hull("coarse", notch_width=20.0, displacement=283000.0)
    assert mooring_bay_clearance(narrow, lngc, gap=10.0) < 0.0
    # with a larger gap less of the bow is in the bay: more clearance
    assert mooring_bay_clearance(flng, lngc, gap=25.0) > c
    # the bay really is open between the wings: no FLNG vertex with |y| < notch/2 aft of the stern
    vf = flng.closed.vertices
    aft = vf[:, 0] < -180.0 - 1e-6
    assert np.all(np.abs(vf[aft, 1]) >= 20.0 - 1e-9)


def test_explicit_panel_size_and_normals():
    hm = build_hull(LNGCHullParameters(), 6.0)
    assert hm.panel_size == 6.0
    r = check_mesh(hm.wetted)
    # panels on the flat of side/bottom are h x h; the largest diameter is about the diagonal
    assert r.max_panel_size < 6.0 * math.sqrt(2) * 1.5
    half = hm.wetted.half
    centre = half.faces_centers
    mid = (np.abs(centre[:, 0] + 6.0) < 20.0) & (centre[:, 2] > -9.0)  # midbody side panels
    assert np.all(half.faces_normals[mid, 1] > 0.99)  # pointing to port, into the water


def test_integrals_independent_of_mirror_order():
    hm = flng_hull("coarse")
    merged = hm.wetted.merged()  # Capytaine's mirror reverses the vertex order of the other half
    assert surface_integrals(*as_arrays(merged)).volume == pytest.approx(hm.particulars.displacement, rel=1e-12)


@pytest.mark.parametrize("cls,field,value", [
    (LNGCHullParameters, "length", -1.0),
    (LNGCHullParameters, "breadth", 0.0),
    (FLNGHullParameters, "draft", -12.0),
    (BoxHullParameters, "depth", 5.0),  # below the 12 m draft
    (LNGCHullParameters, "bilge_radius", 13.0),
    (FLNGHullParameters, "notch_width", 70.0),
    (LNGCHullParameters, "entrance_length", 250.0),
    (LNGCHullParameters, "transom_height", 20.0),
    (FLNGHullParameters, "stem_profile", 0.5),
    (FLNGHullParameters, "entrance_sharpness", 1.5),
    (FLNGHullParameters, "keel_fineness", -1.0),
    (FLNGHullParameters, "flare", -0.1),
])
def test_bad_parameters_name_the_field(cls, field, value):
    with pytest.raises(InputError) as info:
        cls(**{field: value})
    assert info.value.field == field


def test_unreachable_displacement_and_bad_fidelity():
    with pytest.raises(InputError) as info:
        build_hull(LNGCHullParameters(displacement=140000.0), "coarse")  # Cb 0.99 impossible
    assert info.value.field == "displacement"
    with pytest.raises(InputError) as info:
        build_hull(LNGCHullParameters(), "ultra")
    assert info.value.field == "fidelity"
    with pytest.raises(InputError) as info:
        build_hull(LNGCHullParameters(), -2.0)
    assert info.value.field == "panel_size"


def test_hull_parameters_from_a_case_table():
    from offload.geometry.hulls import hull_parameters
    p = hull_parameters("flng", {"notch_width": 38.0})
    assert isinstance(p, FLNGHullParameters) and p.notch_width == 38.0 and p.breadth == 65.0
    with pytest.raises(InputError) as info:
        hull_parameters("lngc", {"lenght": 280.0}, prefix="vessels.lngc.hull.")
    assert info.value.field == "vessels.lngc.hull.lenght"
    with pytest.raises(InputError) as info:
        hull_parameters("lngc", {"breadth": -3.0}, prefix="vessels.lngc.hull.")
    assert info.value.field == "vessels.lngc.hull.breadth" and "must be in" in str(info.value)
    with pytest.raises(InputError) as info:
        hull_parameters("tanker", {})
    assert info.value.field == "kind"


def test_symmetric_and_full_mesh_solves_agree_on_a_split_hull():
    """The coarse LNGC's V-shaped ends are warped by the end map (up to 0.32 of a panel's size): with
    those cells split, Capytaine's y = 0 symmetric solve and its solve of the merged mesh (mirrored
    by face reversal, i.e. along the other diagonal) are one discretisation: 1e-10, round-off of
    the two solves (it was 5e-3 of the excitation with warped quads, docs/geometry.md), with the
    solver the exterior sweeps use. Capytaine's merged mesh is not this exact mirror: it reverses
    each face, which moves the vertex that a panel's radius is measured from."""
    from offload.bem.solve import bem_solver
    hm = lngc_hull("coarse")
    assert hm.particulars.split_cells > 0
    assert np.all(warp(*as_arrays(hm.wetted)) <= 1e-6)
    env = dict(water_depth=100.0, omega=1.0)
    out = []
    for mesh, lid in ((hm.wetted, hm.lid), (exact_full_mesh(hm.wetted), exact_full_mesh(hm.lid))):
        body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)))
        solver = bem_solver()
        res = [solver.solve(cpt.RadiationProblem(body=body, radiating_dof="Heave", **env)),
               solver.solve(cpt.DiffractionProblem(body=body, wave_direction=np.pi / 4, **env))]
        out.append(np.array([list(res[0].added_masses.values()), list(res[1].forces.values())]))
    assert np.max(np.abs(out[0] - out[1])) <= 1e-10 * np.max(np.abs(out[1]), axis=1, keepdims=True).max()


# --------------------------------------------------------------------------------------------------
# the FLNG's bow form (issue 20 item 4): new parameters whose defaults keep the bundled case's hull
# --------------------------------------------------------------------------------------------------

def _mesh_digest(hm) -> str:
    d = hashlib.sha256()
    for a in (hm.wetted.half.vertices, hm.wetted.half.faces, hm.closed.vertices, hm.closed.faces, hm.lid.half.vertices):
        d.update(np.ascontiguousarray(a).tobytes())
    return d.hexdigest()


def test_flng_default_bow_is_the_mesh_of_before_the_bow_parameters():
    """The digest and fullness were recorded from the hull code before the bow-form parameters
    existed (main at cba33cf): their defaults must leave the bundled case's FLNG mesh bit for bit
    as it was (its BEM results are cached by the mesh's content)."""
    hm = flng_hull("coarse")
    assert hm.particulars.fullness == 2.3908158501537122
    assert _mesh_digest(hm) == "f9a9dfe7d8b411e3ebd2e35284f0ae8844b6099b89d3838bb52dd235d86ecfab"


#: Bow variants of the drift study (docs/mooring.md "The bow and the head-sea drift").
BOW_VARIANTS = {
    "raked": dict(stem_profile=1.0, forefoot_fraction=0.6),
    "vertical": dict(stem_profile=4.0),
    "fine": dict(bow_length=120.0, forefoot_fraction=0.9, entrance_sharpness=1.0, keel_fineness=-0.8,
                 stem_profile=4.0),
    "flared": dict(flare=3.0, keel_fineness=-0.5),
}


@pytest.mark.parametrize("name", sorted(BOW_VARIANTS))
def test_flng_bow_variants_reach_the_displacement_with_valid_meshes(name):
    hm = flng_hull("coarse", **BOW_VARIANTS[name])
    assert hm.particulars.displacement == pytest.approx(275087.0, rel=1e-6)  # the root find's tolerance
    closed = check_mesh(hm.closed, free_surface=None)
    assert closed.watertight and closed.outward_normals and closed.nonmanifold_edges == 0
    assert closed.degenerate_faces == 0
    wet = check_mesh(hm.wetted)
    assert wet.closed_at_waterline and wet.outward_normals and wet.waterline_loops == 1
    assert hm.lid.faces_areas.sum() == pytest.approx(hm.particulars.waterplane_area, rel=1e-10)
    assert np.all(warp(*as_arrays(hm.wetted)) <= 1e-6)  # flat panels


def _bow_waterline(hm):
    """Waterline vertices (x, y >= 0) of the bow, from its start to the stem."""
    p = hm.parameters
    v = hm.wetted.half.vertices
    wl = v[(np.abs(v[:, 2]) < 1e-12) & (v[:, 0] > 0.5 * p.length - p.bow_length + 1e-9)]
    return wl[np.argsort(wl[:, 0])]


@pytest.mark.parametrize("sharpness", [0.0, 0.5, 1.0])
def test_flng_waterline_follows_the_documented_entrance(sharpness):
    """Every bow waterline vertex on y = B/2 (1 - u^p)^(q/p), q = 1 + e (p - 1), p the tuned fullness
    (the exponent's z factor is 1 at z = 0); with e = 1 the waterline meets the centreline at the
    half-angle atan(p B / (2 L_tip)), with e = 0 square (the last segment's slope grows without bound)."""
    hm = flng_hull(6.0, entrance_sharpness=sharpness)
    prm, p = hm.parameters, hm.particulars.fullness
    wl = _bow_waterline(hm)
    x_b = 0.5 * prm.length - prm.bow_length
    eta = (prm.depth - prm.draft) / prm.depth
    tip = prm.bow_length * (prm.forefoot_fraction + (1 - prm.forefoot_fraction) * math.sqrt(1 - eta**2))
    u = (wl[:, 0] - x_b) / tip
    q = 1 + sharpness * (p - 1)
    assert wl[:, 1] == pytest.approx(32.5 * np.clip(1 - u**p, 0, 1) ** (q / p), abs=1e-9)
    assert wl[-1, 0] == pytest.approx(x_b + tip, abs=1e-9) and wl[-1, 1] == pytest.approx(0.0, abs=1e-9)
    slope = (wl[-2, 1] - wl[-1, 1]) / (wl[-1, 0] - wl[-2, 0])  # last waterline segment, dy/dx
    if sharpness == 1.0:
        # the chord's slope, within the curvature's share over the last station
        assert slope == pytest.approx(p * 32.5 / tip, rel=0.1)
    if sharpness == 0.0:
        assert slope > 3.0 * p * 32.5 / tip


@pytest.mark.parametrize("n", [1.0, 2.0, 4.0])
def test_flng_stem_follows_the_profile(n):
    """The stem line (the bow's centreline vertices) at x_b + L [k0 + (1 - k0) (1 - eta^n)^(1/n)]: for
    n = 1 a straight stem raked atan((1 - k0) L / D) from the vertical."""
    # a straight stem from the default forefoot cuts too much volume: a longer nose for n = 1
    hm = flng_hull(6.0, stem_profile=n, forefoot_fraction=0.6 if n == 1.0 else 0.4)
    prm = hm.parameters
    v = hm.closed.vertices
    bow = v[(np.abs(v[:, 1]) < 1e-9) & (v[:, 0] > 0.5 * prm.length - prm.bow_length + 1e-6)]
    # the stem: the foremost centreline vertex at each height
    heights = np.unique(np.round(bow[:, 2], 9))
    stem = np.array([[bow[np.isclose(bow[:, 2], z, atol=1e-9), 0].max(), z] for z in heights])
    eta = np.clip((prm.depth - prm.draft - stem[:, 1]) / prm.depth, 0, 1)
    k0 = prm.forefoot_fraction
    x_b = 0.5 * prm.length - prm.bow_length
    expected = x_b + prm.bow_length * (k0 + (1 - k0) * (1 - eta**n) ** (1 / n))
    above_bilge = stem[:, 1] > -prm.draft + prm.bilge_radius + 1e-9  # the bilge rounding moves the keel row
    assert stem[above_bilge, 0] == pytest.approx(expected[above_bilge], abs=1e-9)
    if n == 1.0:
        rake = np.degrees(np.arctan2(np.diff(stem[above_bilge, 0]), np.diff(stem[above_bilge, 1])))
        assert rake == pytest.approx(np.degrees(np.arctan((1 - k0) * prm.bow_length / prm.depth)), abs=1e-6)


def _bow_row(hm, z0):
    """Outer half-breadths y / (B/2) of the bow's grid stations on the vertex row z = z0, aft to
    forward: the stations are the same fractions u of the bow on every row (the map moves them along
    x with the stem profile), so the rows can be compared station by station."""
    prm = hm.parameters
    v = hm.closed.vertices
    row = v[np.isclose(v[:, 2], z0, atol=1e-9) & (v[:, 0] > 0.5 * prm.length - prm.bow_length + 1e-9)]
    xs = np.unique(row[:, 0])
    return np.array([row[row[:, 0] == x, 1].max() for x in xs]) / (0.5 * prm.breadth)


def test_flng_keel_fineness_and_flare_shape_the_bow_sections():
    """keel_fineness < 0: the bow's waterlines fuller towards the keel than at z = 0 (sections flared
    in, bulb-like), > 0 finer (V-shaped); flare only shapes the hull above the waterline: the wetted
    mesh, and so every linear-BEM result, does not see it, and the deck is wider in the bow."""
    z_low = -9.0  # a grid row above the 3 m bilge at the 6 m panel size
    for c, fuller_below in ((-0.8, True), (0.8, False)):
        hm = flng_hull(6.0, keel_fineness=c)
        low, wl = _bow_row(hm, z_low), _bow_row(hm, 0.0)
        assert len(low) == len(wl)
        inner = (wl > 1e-6) & (wl < 1 - 1e-6)
        assert np.all((low[inner] > wl[inner]) == fuller_below)
    plain, flared = flng_hull("coarse", flare=0.0), flng_hull("coarse", flare=3.0)
    assert np.array_equal(plain.wetted.half.vertices, flared.wetted.half.vertices)
    assert plain.particulars.fullness == flared.particulars.fullness
    deck = 21.0
    assert np.all(_bow_row(flared, deck)[1:-1] > _bow_row(plain, deck)[1:-1])


def test_build_hull_is_kept_per_parameters_and_fidelity():
    # one mesh per (parameters, fidelity, name): the stages of a run share it
    p = BoxHullParameters(length=100.0, breadth=20.0, draft=5.0, depth=10.0)
    a = build_hull(p, "coarse", name="box")
    assert build_hull(BoxHullParameters(length=100.0, breadth=20.0, draft=5.0, depth=10.0), "coarse", name="box") is a
    assert build_hull(p, "standard", name="box") is not a
    assert build_hull(dataclasses.replace(p, draft=6.0), "coarse", name="box").wetted.nb_faces > 0
