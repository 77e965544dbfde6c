"""The per-frequency Capytaine fallback for user tank meshes agrees with the FE solution."""

import numpy as np
import pytest

from offload.errors import InputError
from offload.geometry.tanks import CuboidTank, PrismaticTank
from offload.sloshing.bem_tank import bem_added_mass, mesh_restoring, wetted_tank_body
from offload.sloshing.hydrodynamics import solve_tank

PRISM = PrismaticTank(38.3, 35.8, 26.1)


def test_bem_matches_fe_for_prismatic_tank():
    h = 7.83
    mesh = PRISM.closed_mesh(2.5)
    w = np.array([0.5, 1.0])
    A_bem = bem_added_mass(mesh, h, w, density=435.0)
    A_fe = solve_tank(PRISM, h).added_mass(w, 435.0)
    scale = 435.0 * PRISM.volume(h)
    # translations: the BEM on ~600 panels is within ~1 % of the liquid mass (DESIGN.md reports
    # 0.2-0.6 % on 1,300 panels; measured here <= 1.0 %); the FE is 100x more accurate
    for j in (0, 1, 2):
        assert np.abs(A_bem[:, j, j] - A_fe[:, j, j]).max() < 0.02 * max(scale, np.abs(A_fe[:, j, j]).max())
    # sway-roll coupling, same band relative to mass x breadth
    assert np.abs(A_bem[:, 1, 3] - A_fe[:, 1, 3]).max() < 0.02 * scale * 35.8
    C_mesh = mesh_restoring(mesh, h, 435.0, position=(10.0, 2.0, 3.0))
    C_fe = solve_tank(PRISM, h).restoring(435.0, position=(10.0, 2.0, 3.0))
    # one quadrature point per 2.5 m panel for the free-surface second moments: error of order
    # (panel/breadth)^2 / 12 ~ 4e-4 per moment (measured 1.5e-3 of the largest entry) -> 5e-3
    np.testing.assert_allclose(C_mesh, C_fe, rtol=0, atol=5e-3 * np.abs(C_fe).max())


def test_bem_needs_a_free_surface():
    with pytest.raises(InputError, match="fill_height"):
        bem_added_mass(PRISM.closed_mesh(6.0), 26.1, [0.5])


def test_symmetric_bem_equals_full_mesh_bem():
    # 20 x 16 m box at 2 m panels: 10 x 8 panels, none crosses x = 0 or y = 0, so the quarter
    # mirrored by Capytaine is the same panel set as the full mesh and the same linear system,
    # solved by block-circulant factorisation: equal to the full solve up to round-off (1e-9 of
    # the largest entry, far below the mesh's ~1e-2 discretisation error)
    box = CuboidTank(20.0, 16.0, 10.0)
    mesh, h, w = box.closed_mesh(2.0), 4.0, np.array([0.7, 1.4])
    full = bem_added_mass(mesh, h, w)
    sym = bem_added_mass(mesh, h, w, symmetric=True)
    assert wetted_tank_body(mesh, h, symmetric=True).mesh.nb_faces == wetted_tank_body(mesh, h).mesh.nb_faces
    np.testing.assert_allclose(sym, full, rtol=0, atol=1e-9 * np.abs(full).max())


def test_symmetric_bem_refuses_an_asymmetric_tank():
    off_centre = CuboidTank(20.0, 16.0, 10.0).closed_mesh(2.0).translated_x(3.0)
    with pytest.raises(InputError, match="symmetric"):
        bem_added_mass(off_centre, 4.0, [0.7], symmetric=True)
