"""Mesh quality checks: each defect is built on purpose and must be caught, a good mesh must pass."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from offload.errors import InputError, PhysicsWarning
from offload.geometry.hulls import BoxHullParameters, build_hull, lngc_hull
from offload.geometry.mesh_quality import (
    PANELS_PER_WAVELENGTH,
    as_arrays,
    check_mesh,
    check_panel_size,
    require_valid_mesh,
    surface_integrals,
)


@pytest.fixture(scope="module")
def box():
    """A 100 x 20 x 8 m box (14 m deep), 4 m panels: flat panels, known volume."""
    return build_hull(BoxHullParameters(length=100.0, breadth=20.0, draft=8.0, depth=14.0), 4.0)


def _unit_cube():
    v = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    idx = {tuple(p): i for i, p in enumerate(v.astype(int))}
    q = lambda *pts: [idx[p] for p in pts]  # noqa: E731
    faces = np.array([
        q((0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)),  # bottom, normal -z
        q((0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)),  # top, +z
        q((0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)),  # y = 0, -y
        q((0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)),  # y = 1, +y
        q((0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)),  # x = 0, -x
        q((1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)),  # x = 1, +x
    ])
    return v, faces


def test_surface_integrals_unit_cube():
    v, f = _unit_cube()
    s = surface_integrals(v, f)
    # analytic: volume 1, centroid (1/2, 1/2, 1/2), area 6; a closed surface has no net waterplane
    assert s.volume == pytest.approx(1.0, rel=1e-14)
    assert np.allclose(s.volume_centroid, 0.5, rtol=1e-14)
    assert s.area == pytest.approx(6.0, rel=1e-14)
    assert s.waterplane_area == pytest.approx(0.0, abs=1e-14)
    r = check_mesh((v, f), free_surface=None)
    assert r.watertight and r.outward_normals and r.max_aspect_ratio == pytest.approx(1.0)


def test_good_meshes_pass(box):
    r = require_valid_mesh(box.wetted)
    assert r.closed_at_waterline and r.outward_normals
    assert r.volume == pytest.approx(100 * 20 * 8, rel=1e-12)
    assert require_valid_mesh(box.closed, free_surface=None).watertight
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # any warning would fail the test
        r = require_valid_mesh(lngc_hull("coarse").wetted, warn_aspect=False)
    assert r.closed_at_waterline and r.elongated_faces > 0  # elongated stem panels are not fatal


def _wetted_arrays(box):
    return as_arrays(box.wetted)


def test_hole_is_caught(box):
    v, f = _wetted_arrays(box)
    centres = v[f].mean(axis=1)
    bottom = np.flatnonzero((np.abs(centres[:, 2] + 8.0) < 1e-9) & (np.abs(centres[:, 1]) > 3.0))
    holed = (v, np.delete(f, bottom[len(bottom) // 2], axis=0))  # one bottom panel removed
    r = check_mesh(holed)
    assert r.hole_loops == 1 and r.waterline_loops == 1 and not r.closed_at_waterline
    with pytest.raises(InputError, match="hole"):
        require_valid_mesh(holed, field="vessels.lngc.mesh")


def test_flipped_panel_is_caught(box):
    v, f = _wetted_arrays(box)
    f = f.copy()
    f[10] = f[10, ::-1]
    r = check_mesh((v, f))
    assert r.inconsistent_edges == 4  # the four edges of the flipped quad
    with pytest.raises(InputError, match="consistently oriented"):
        require_valid_mesh((v, f))


def test_inward_mesh_is_caught(box):
    v, f = _wetted_arrays(box)
    r = check_mesh((v, f[:, ::-1]))
    assert r.inconsistent_edges == 0 and r.volume == pytest.approx(-100 * 20 * 8, rel=1e-12)
    with pytest.raises(InputError, match="into the body") as info:
        require_valid_mesh((v, f[:, ::-1]), field="vessels.flng.mesh")
    assert info.value.field == "vessels.flng.mesh"


def test_mesh_not_closed_at_waterline_is_caught(box):
    v, f = _wetted_arrays(box)
    top = v[f][:, :, 2].max(axis=1)
    below = f[top < -1e-6]  # the top row of side panels removed: boundary at z < 0
    r = check_mesh((v, below))
    assert r.waterline_loops == 0 and r.hole_loops == 1
    with pytest.raises(InputError, match="hole"):
        require_valid_mesh((v, below))
    # a hull up to the deck passed as a wetted surface: panels above the free surface
    with pytest.raises(InputError, match="above"):
        require_valid_mesh(box.closed)
    # a closed surface below the water (wetted hull + lid, lid normals turned up) has no waterline
    lv, lf = as_arrays(box.lid)
    joined = (np.concatenate([v, lv]), np.concatenate([f, lf[:, ::-1] + len(v)]))
    assert check_mesh(joined, free_surface=None).watertight
    with pytest.raises(InputError, match="not closed at the waterline"):
        require_valid_mesh(joined)


def test_nonmanifold_and_degenerate_are_caught(box):
    v, f = _wetted_arrays(box)
    # a fin: a panel hanging from an existing edge of the bottom
    a, b = f[0, 0], f[0, 1]
    fin_v = np.concatenate([v, [v[b] + [0, 0, -3.0], v[a] + [0, 0, -3.0]]])
    fin = np.concatenate([f, [[a, b, len(v), len(v) + 1]]])
    assert check_mesh((fin_v, fin)).nonmanifold_edges == 1
    with pytest.raises(InputError, match="non-manifold"):
        require_valid_mesh((fin_v, fin))
    # a zero-area sliver
    sliver = np.concatenate([f, [[f[0, 0], f[0, 1], f[0, 1], f[0, 0]]]])
    assert check_mesh((v, sliver)).degenerate_faces == 1
    with pytest.raises(InputError, match="degenerate"):
        require_valid_mesh((v, sliver))


def test_elongated_panels_warn():
    long_box = build_hull(BoxHullParameters(length=200.0, breadth=4.0, draft=2.0, depth=4.0), 50.0)
    r = check_mesh(long_box.wetted)
    assert r.max_aspect_ratio > 10  # 50 m long panels, 2 m wide
    with pytest.warns(PhysicsWarning, match="aspect ratio"):
        require_valid_mesh(long_box.wetted)


def test_panel_size_vs_shortest_wave(box):
    # deep water, omega = 2 rad/s: k = omega^2 / g, wavelength 2 pi g / omega^2 = 15.41 m
    wavelength = 2 * math.pi * 9.81 / 2.0**2
    needed = wavelength / PANELS_PER_WAVELENGTH
    with pytest.warns(PhysicsWarning) as rec:
        allowed = check_panel_size(box.wetted, [0.5, 1.0, 2.0], np.inf)
    assert allowed == pytest.approx(needed, rel=1e-12)
    assert f"{needed:.3g} m is needed" in str(rec[0].message)  # "2.57 m is needed"
    # at 100 m depth the wave is shorter for the same frequency only in shallow water; at 0.3 rad/s
    # (wavelength ~ 430 m at 100 m) the 4 m panels are fine: no warning
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert check_panel_size(box.wetted, [0.1, 0.3], 100.0) > 60.0
    with pytest.raises(InputError) as info:
        check_panel_size(box.wetted, [0.0, 1.0], 100.0)
    assert info.value.field == "omega"


def test_split_non_planar_gives_flat_triangles_of_the_same_surface():
    # a saddle quad (one corner lifted by 0.3 m on a 1 m square) next to a flat one
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0.3], [0, 1, 0], [2, 0, 0], [2, 1, 0]], float)
    f = np.array([[0, 1, 2, 3], [1, 4, 5, 5]])  # the triangle (last vertex repeated) stays as it is
    from offload.geometry.mesh_quality import split_non_planar, warp
    assert warp(v, f)[0] > 0.2 and warp(v, f)[1] == 0.0
    v2, f2 = split_non_planar(v, f)
    assert len(f2) == 3 and np.all(warp(v2, f2) == 0.0)
    # the two triangles are one of the quad's diagonal splits: same corners, same orientation
    # (normals on the quad's side), area of that split
    tri = v2[f2[1:, :3]]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(n[:, 2] > 0)
    assert set(f2[1:, :3].ravel()) == {0, 1, 2, 3}
    split_area = 0.5 * np.linalg.norm(n, axis=1).sum()
    assert surface_integrals(v2, f2[1:]).area == pytest.approx(split_area, rel=1e-14)

