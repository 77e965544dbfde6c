"""Blocks with the far pairs by the series and the near ones by Capytaine (offload.bem.near_far)."""

from __future__ import annotations

import numpy as np
import pytest

from offload.bem.bodies import BEMBody, capytaine_body
from offload.bem.near_far import NEAR_MINIMUM, Panels, influence_block, near_pairs
from offload.bem.solve import green_function
from offload.geometry.hulls import lngc_hull

GF = dict(free_surface=0.0, water_depth=60.0, wavenumber=0.12)


@pytest.fixture(scope="module")
def meshes():
    """A small LNGC with its lid at the origin and the same hull 200 m ahead and 20 m aside."""
    h = lngc_hull(12.0)
    a = capytaine_body(BEMBody("a", h.wetted, (0.0, 0.0, 0.0), lid_mesh=h.lid), False).mesh_including_lid
    b = capytaine_body(BEMBody("b", h.wetted, (200.0, 20.0, 0.0), lid_mesh=h.lid), True).mesh_including_lid
    return a, b


@pytest.mark.parametrize("adjoint", [False, True])
@pytest.mark.parametrize("which", ["self", "cross"])
def test_near_pairs_are_capytaines_and_far_pairs_close(meshes, adjoint, which):
    """A hull with itself (the symmetric layout: full rows, half columns, with the double layer's
    diagonal term) and two hulls: the near entries, the diagonal term included, are Capytaine's
    bit for bit; the far ones within 2e-3 of the block's largest entry (Capytaine's own error there,
    tests/bem/test_green_series.py), and some pairs are far and some near."""
    a, b = meshes
    rows, cols, diagonal = (a.merged(), a.half, True) if which == "self" else (a.merged(), b, False)
    gf = green_function()
    params = dict(GF, adjoint_double_layer=adjoint)
    ref = gf.evaluate(rows, cols, **params, diagonal_term_in_double_layer=diagonal)
    got = influence_block(gf, rows, cols, params, diagonal=diagonal)
    near = near_pairs(Panels.of(rows), Panels.of(cols))
    assert 0 < near.mean() < 0.5
    for r, g in zip(ref, got):
        assert np.array_equal(g[near], r[near])
        assert 0 < np.max(np.abs(g - r)) <= 2e-3 * np.max(np.abs(r))


def test_near_pairs_cover_panels_within_reach(meshes):
    """Every pair closer than NEAR_MINIMUM, and every panel with itself, is near."""
    a, _ = meshes
    p = Panels.of(a)
    near = near_pairs(p, p)
    c = a.faces_centers
    d = np.hypot(c[:, None, 0] - c[None, :, 0], c[:, None, 1] - c[None, :, 1])
    assert np.all(near[d < NEAR_MINIMUM]) and np.all(np.diag(near))


def test_infinite_depth_is_capytaines(meshes):
    """Where the series does not apply (infinite depth) the block is Capytaine's evaluate."""
    a, b = meshes
    gf = green_function()
    params = dict(GF, water_depth=np.inf, adjoint_double_layer=False)
    ref = gf.evaluate(a, b, **params, diagonal_term_in_double_layer=False)
    got = influence_block(gf, a, b, params)
    for r, g in zip(ref, got):
        assert np.array_equal(g, r)


def test_gradient_near_pairs_are_capytaines_and_far_pairs_close(meshes):
    """The gradient at the collocation points (``early_dot_product=False``, the drift's flow): near
    entries, the diagonal term included, Capytaine's bit for bit; far ones within 2e-3 of its
    largest entry."""
    a, _ = meshes
    rows, cols = a.merged(), a.merged()
    gf = green_function()
    params = dict(GF, adjoint_double_layer=True)
    _, ref = gf.evaluate(rows, cols, **params, early_dot_product=False, diagonal_term_in_double_layer=True)
    _, got = influence_block(gf, rows, cols, params, diagonal=True, early_dot_product=False)
    near = near_pairs(Panels.of(rows), Panels.of(cols))
    assert got.shape == ref.shape == (3, rows.nb_faces, cols.nb_faces)
    assert np.array_equal(got[:, near], ref[:, near])
    assert 0 < np.max(np.abs(got - ref)) <= 2e-3 * np.max(np.abs(ref))
