"""Tank hydrodynamics solved once per (shape, filling), evaluated at any frequency (SPEC S4).

The density-free coefficients of a tank are held as a modal sum (see :mod:`offload.sloshing.fem`):

    a_ij(omega) = D_ij + sum_n G_ni G_nj / (lambda_n - omega^2/g)        [m^3 .. m^5]

with the interior ("static") part D, the sloshing eigenvalues lambda_n = omega_n^2/g and the modal
participations G of the six rigid motions about the tank's bottom centre. The mode lambda_0 = 0
(uniform rise of the free surface) carries the "fictitious hydrostatic" terms, e.g.
-g A_fs / omega^2 in heave (thesis eq. 2.26). A tank at ``position`` is referred to the vessel's
reference point by the rigid transformation A' = T A T^T, T = [[I, 0], [skew(p), I]], which is how
identical tanks share one solution. Density is a factor.

Damping: linear potential flow in the tank has none (the thesis's model, the default). A linear
damping ratio zeta per sloshing mode (each mode a damped oscillator, the usual modal sloshing model,
Faltinsen & Timokha 2009, Sloshing, ch. 6) turns lambda_n - omega^2/g into
lambda_n - omega^2/g - 2 i zeta sqrt(lambda_n/g) omega, i.e. (omega_n^2 - omega^2 - 2 i zeta omega_n omega)/g
(e^{-i omega t}); the added mass becomes complex, its imaginary part times omega a damping.

Two splits of the same impedance Z = -omega^2 (M + A) + C (SPEC S4):
- ``"wamit"``: the liquid is not in M; C_T is the exterior hydrostatic formula with rho_T and
  inverted normals (c33 = -rho g A_fs, c34 = -rho g A_fs y_f, c35 = rho g A_fs x_f,
  c44 = -rho g int y^2 dA - m g z_g, c45 = rho g int xy dA, c55 = -rho g int x^2 dA - m g z_g,
  c46 = m g x_g, c56 = m g y_g, areas about the vessel axes); A_T is the full modal sum.
- ``"physics"``: the frozen liquid's mass matrix goes into M (:meth:`TankHydrodynamics.liquid_mass_matrix`),
  C_T holds its weight terms and the quasi-static free-surface moments -rho g I_fs about the free
  surface's own centroid (the GM correction of SPEC S9); A_T is the sloshing part only:
  the modal sum without the lambda_0 mode, minus the frozen liquid mass matrix.

At omega -> 0 the physics-split A_T tends to 0 in the translations (the liquid moves as a frozen
mass) and to J_irrot - J_frozen in the rotations: an ideal liquid cannot rotate rigidly, its
low-frequency rotational inertia is the irrotational (Stokes-Joukowski) one (Lamb, Hydrodynamics,
sect. 72). For a tank filled to the roof the same holds at every frequency (no free surface, no
sloshing): translational mass exactly the liquid mass, rotational inertia the irrotational one.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from offload.conventions import DOFS as DOF_NAMES, G_DEFAULT
from offload.errors import InputError, require_range
from offload.geometry.tanks import CuboidTank, PrismaticTank, SphericalTank
from offload.sloshing import fem

#: element counts per resolution: extruded tanks (n_x, n_across, n_z) Q2 hexahedra,
#: spheres (n_u, n_v) Q2 quadrilaterals in the meridian plane (accuracy: docs/sloshing.md)
RESOLUTIONS: dict[str, dict[str, tuple[int, ...]]] = {
    "coarse": {"extruded": (12, 12, 6), "sphere": (12, 12)},
    "standard": {"extruded": (20, 20, 10), "sphere": (24, 24)},
    "fine": {"extruded": (28, 28, 14), "sphere": (40, 40)},
}
SPLITS = ("wamit", "physics")


@dataclass(frozen=True)
class SloshingMode:
    """One natural sloshing mode of a tank.

    ``direction`` is "transverse" (across, y), "longitudinal" (along, x), "mixed" (both indices
    nonzero, e.g. the yaw-coupled (1,1) mode), "axisymmetric" (sphere, m = 0) or "uniform" (the
    lambda = 0 rise of the whole surface). ``order`` is the number of half waves in that direction
    (for spheres the rank among the m = 1 modes); ``indices`` = (transverse, longitudinal) half-wave
    counts; ``coupled`` is True for the odd modes excited by the rigid motions listed in ``dofs``.
    ``omega`` [rad/s]; ``index`` is the row in :attr:`TankHydrodynamics.eigenvalues`.
    """

    direction: str
    order: int
    omega: float
    coupled: bool
    dofs: tuple[str, ...]
    indices: tuple[int, int]
    index: int


@dataclass(frozen=True, eq=False)
class TankHydrodynamics:
    """Density-free hydrodynamics of one tank at one filling (tank-local frame, bottom centre).

    ``eigenvalues`` (n,) lambda_n = omega_n^2/g [1/m]; ``participation`` (n, 6) G_nj; ``static``
    (6, 6) D. Build with :func:`solve_tank`.
    """

    tank: CuboidTank | PrismaticTank | SphericalTank
    fill_height: float
    resolution: str
    eigenvalues: np.ndarray
    participation: np.ndarray
    static: np.ndarray
    _shape_at: Callable[[np.ndarray], np.ndarray] = field(repr=False)
    _labels: tuple = field(repr=False)
    g: float = G_DEFAULT

    # ------------------------------------------------------------------ geometry of the liquid
    @property
    def full(self) -> bool:
        """True if the tank is filled to the roof (no free surface)."""
        return self.fill_height >= self.tank.height

    def _liquid_integrals(self, position) -> dict[str, np.ndarray | float]:
        """Volume, centroid, second volume moments and free-surface moments in vessel axes."""
        p = _position(position)
        t, h = self.tank, self.fill_height
        V = t.volume(h)
        c = t.liquid_centroid(h)
        loc = t.liquid_inertia_integrals(h)
        cg = c + p
        # int X_i X_j dV about the vessel origin: local integrals (products vanish by symmetry)
        # shifted by the tank position
        S = np.diag([loc["xx"], loc["yy"], loc["zz"]])
        S = S + V * (np.outer(c, p) + np.outer(p, c) + np.outer(p, p))
        A = t.free_surface_area(h)
        Ixx, Iyy = t.free_surface_second_moments(h)
        return {"V": V, "cg": cg, "S": S, "A": A, "Ixx_c": Ixx, "Iyy_c": Iyy,
                "xf": p[0], "yf": p[1]}

    def liquid_mass_matrix(self, density: float, position=(0.0, 0.0, 0.0)) -> np.ndarray:
        """Return the 6x6 rigid-body mass matrix [kg, kg m, kg m^2] of the frozen liquid about the vessel origin.

        Parameters
        ----------
        density : float
            Liquid density [kg/m^3], > 0.
        position
            Tank-local origin in the vessel axes [m].

        Returns
        -------
        np.ndarray
            Mass matrix (6, 6) [kg, kg m, kg m^2].
        """
        rho = _density(density)
        L = self._liquid_integrals(position)
        m = rho * L["V"]
        S = rho * L["S"]
        M = np.zeros((6, 6))
        M[:3, :3] = m * np.eye(3)
        sk = _skew(L["cg"])
        M[:3, 3:] = -m * sk
        M[3:, :3] = m * sk
        M[3:, 3:] = np.trace(S) * np.eye(3) - S
        return M

    def restoring(self, density: float, position=(0.0, 0.0, 0.0), split: str = "wamit") -> np.ndarray:
        """Return the 6x6 tank restoring matrix [N/m, N, N m] about the vessel origin in the given split.

        See the module docstring for the formulas (SPEC S4; thesis eq. 2.24 applied to the
        tank).

        Parameters
        ----------
        density : float
            Liquid density [kg/m^3], > 0.
        position
            Tank-local origin in the vessel axes [m].
        split : str, optional
            ``"wamit"`` (c33 = -rho_T g A_fs) or ``"physics"``.

        Returns
        -------
        np.ndarray
            Restoring matrix (6, 6) [N/m, N, N m].

        Raises
        ------
        InputError
            If ``density`` is not > 0, ``position`` not three finite coordinates or
            ``split`` unknown.
        """
        rho = _density(density)
        _split(split)
        L = self._liquid_integrals(position)
        return liquid_restoring(rho * L["V"], L["cg"], L["A"], (L["xf"], L["yf"]),
                                (L["Ixx_c"], L["Iyy_c"], 0.0), rho, split, self.g)

    # ------------------------------------------------------------------ coefficients
    def _zero_mode(self) -> np.ndarray:
        return self.eigenvalues == 0.0

    def modal_weights(self, omega, damping_ratio: float = 0.0) -> np.ndarray:
        """Return the modal weights 1 / (lambda_n - omega^2/g - 2 i zeta sqrt(lambda_n/g) omega) [m].

        Parameters
        ----------
        omega
            Frequencies [rad/s].
        damping_ratio : float, optional
            Modal damping zeta (fraction of critical, the same for every mode), in [0,
            1).

        Returns
        -------
        np.ndarray
            Weights (n_omega, n_modes) [m]: real (zeta = 0, the default: linear
            potential flow) or complex; infinite at an undamped mode's frequency.

        Raises
        ------
        InputError
            If ``damping_ratio`` is outside [0, 1).
        """
        zeta = require_range("damping_ratio", damping_ratio, 0.0, 1.0, high_inclusive=False)
        w = np.asarray(omega, dtype=float)
        den = self.eigenvalues[None, :] - (w**2 / self.g)[:, None]
        if zeta > 0.0:
            den = den - 2j * zeta * np.sqrt(np.maximum(self.eigenvalues, 0.0) / self.g)[None, :] * w[:, None]
        with np.errstate(divide="ignore"):
            return 1.0 / den

    def added_mass(self, omega, density: float, position=(0.0, 0.0, 0.0),
                   split: str = "wamit", damping_ratio: float = 0.0) -> np.ndarray:
        """Return the tank added mass A_T(omega), shape (n_omega, 6, 6) [kg, kg m, kg m^2], about the vessel origin.

        Symmetric; real with zero damping (default), infinite exactly at a coupled sloshing
        frequency; complex with a modal ``damping_ratio`` (see :meth:`modal_weights`: the
        tank's damping is omega Im A_T).

        Parameters
        ----------
        omega
            Frequencies [rad/s]: > 0 ("wamit": the fictitious hydrostatic terms grow as
            1/omega^2) or >= 0 ("physics").
        density : float
            Liquid density [kg/m^3], > 0.
        position
            Tank-local origin in the vessel axes [m].
        split : str, optional
            ``"wamit"`` or ``"physics"``.
        damping_ratio : float, optional
            Modal damping ratio in [0, 1).

        Returns
        -------
        np.ndarray
            A_T (n_omega, 6, 6) [kg, kg m, kg m^2].

        Raises
        ------
        InputError
            If a frequency, the density, the position, the split or the damping ratio is
            out of range.
        """
        return self.placed_added_mass(omega, self.local_added_mass(omega, split, damping_ratio), density,
                                      position, split)

    def local_added_mass(self, omega, split: str = "wamit", damping_ratio: float = 0.0) -> np.ndarray:
        """Return the density-free added mass in the tank's own frame, (n_omega, 6, 6) [m^3 .. m^5].

        D + sum_n w_n G_n G_n^T: shared by identical tanks at one filling
        (:meth:`placed_added_mass` places it).

        Parameters
        ----------
        omega
            Frequencies [rad/s] (> 0 for "wamit", >= 0 for "physics").
        split : str, optional
            ``"wamit"`` or ``"physics"``.
        damping_ratio : float, optional
            Modal damping ratio in [0, 1).

        Returns
        -------
        np.ndarray
            Density-free added mass (n_omega, 6, 6) [m^3 .. m^5].
        """
        _split(split)
        w = _omega(omega, allow_zero=(split == "physics"))
        zeta = require_range("damping_ratio", damping_ratio, 0.0, 1.0, high_inclusive=False)
        keep = ~self._zero_mode() if split == "physics" else np.ones(self.eigenvalues.size, bool)
        return self.static[None] + modal_sum(w, self.eigenvalues[keep], self.participation[keep], zeta,
                                             self.g).reshape(w.size, 6, 6)

    def placed_added_mass(self, omega, local: np.ndarray, density: float, position=(0.0, 0.0, 0.0),
                          split: str = "wamit") -> np.ndarray:
        """Return :meth:`added_mass` from its :meth:`local_added_mass`.

        Times the density, about the vessel origin (A' = T A T^T), the frozen liquid's mass
        taken out in the "physics" split.

        Parameters
        ----------
        omega
            The frequencies ``local`` was computed at [rad/s].
        local : np.ndarray
            :meth:`local_added_mass` (n_omega, 6, 6) [m^3 .. m^5].
        density : float
            Liquid density [kg/m^3], > 0.
        position
            Tank-local origin in the vessel axes [m].
        split : str, optional
            The split ``local`` was computed in.

        Returns
        -------
        np.ndarray
            A_T (n_omega, 6, 6) [kg, kg m, kg m^2] about the vessel origin.
        """
        rho = _density(density)
        T = rigid_transform(_position(position))
        a = rho * np.einsum("ik,wkl,jl->wij", T, local, T)
        if split == "physics":
            a = a - self.liquid_mass_matrix(rho, position)[None]
        return 0.5 * (a + np.swapaxes(a, 1, 2))

    def impedance(self, omega, density: float, position=(0.0, 0.0, 0.0),
                  split: str = "wamit", damping_ratio: float = 0.0) -> np.ndarray:
        """Return the tank's contribution to Z(omega) = -omega^2 (M + A) + C, (n_omega, 6, 6); equal in both splits.

        Parameters
        ----------
        omega
            Frequencies [rad/s].
        density : float
            Liquid density [kg/m^3], > 0.
        position
            Tank-local origin in the vessel axes [m].
        split : str, optional
            ``"wamit"`` or ``"physics"``.
        damping_ratio : float, optional
            Modal damping ratio in [0, 1).

        Returns
        -------
        np.ndarray
            Z_T (n_omega, 6, 6) [N/m, N, N m].
        """
        w = _omega(omega, allow_zero=(split == "physics"))
        A = self.added_mass(w, density, position, split, damping_ratio)
        if split == "physics":
            A = A + self.liquid_mass_matrix(density, position)[None]
        return -(w**2)[:, None, None] * A + self.restoring(density, position, split)[None]

    # ------------------------------------------------------------------ modes
    @functools.cached_property
    def modes(self) -> list[SloshingMode]:
        """Return all free-surface modes, ascending frequency (the lowest are physical; see ``coupled``)."""
        out = []
        for i, (lam, lab) in enumerate(zip(self.eigenvalues, self._labels)):
            direction, order, idx, dofs = lab
            out.append(SloshingMode(direction, order, float(np.sqrt(self.g * max(lam, 0.0))),
                                    bool(dofs), dofs, idx, i))
        return out

    def coupled_modes(self, direction: str, n: int = 3) -> list[SloshingMode]:
        """Return the first ``n`` coupled modes sloshing in ``direction`` ("transverse"/"longitudinal").

        Parameters
        ----------
        direction : str
            ``"transverse"`` or ``"longitudinal"``.
        n : int, optional
            Number of modes.

        Returns
        -------
        list[SloshingMode]
            The modes, ascending frequency.
        """
        sel = [m for m in self.modes if m.direction == direction and m.coupled]
        return sel[:n]

    def mode_shape(self, mode: SloshingMode | int, points) -> np.ndarray:
        """Return the free-surface shape [m^-1] of a mode at local points (n_points, 2).

        Parameters
        ----------
        mode : SloshingMode | int
            The mode or its index in :attr:`eigenvalues`.
        points
            Tank-local (x, y) [m] on the free surface, (n_points, 2).

        Returns
        -------
        np.ndarray
            Shape [m^-1] at the points, normalised so that int_F shape^2 dA = 1 (the
            sign is arbitrary).

        Raises
        ------
        InputError
            If the index is out of range or a point lies outside the free surface.
        """
        i = mode.index if isinstance(mode, SloshingMode) else int(mode)
        if not 0 <= i < self.eigenvalues.size:
            raise InputError("mode", f"must be an index in [0, {self.eigenvalues.size - 1}]")
        return self._shape_at(self._check_points(points))[:, i]

    # ------------------------------------------------------------------ internal elevation
    def potential_on_surface(self, omega, points, damping_ratio: float = 0.0) -> np.ndarray:
        """Return the density-free unit-velocity potentials phi_j [m^2/s per m/s] at local free-surface points.

        Parameters
        ----------
        omega
            Frequencies [rad/s], > 0.
        points
            Tank-local (x, y) [m], (n_points, 2).
        damping_ratio : float, optional
            As in :meth:`modal_weights`.

        Returns
        -------
        np.ndarray
            phi_j (n_omega, n_points, 6) [m^2/s per m/s].

        Raises
        ------
        InputError
            If the tank is full (no free surface), or a frequency or point is invalid.
        """
        if self.full:
            raise InputError("fill_height", "the tank is full: there is no free surface")
        w = _omega(omega, allow_zero=False)
        pts = self._check_points(points)
        psi = self._shape_at(pts)  # (n_points, n_modes)
        wgt = self.modal_weights(w, damping_ratio)
        return np.einsum("pn,wn,nj->wpj", psi, wgt, self.participation)

    def elevation(self, omega, motion, points, position=(0.0, 0.0, 0.0),
                  relative: bool = False, damping_ratio: float = 0.0) -> np.ndarray:
        """Return the complex free-surface elevation eta_T = (i omega/g) phi_T [m] at local points (SPEC S4).

        Parameters
        ----------
        omega
            Frequencies [rad/s], > 0.
        motion
            Complex rigid-body amplitudes about the vessel reference point (m, rad),
            e^{-i omega t}, shape (6,), (n_omega, 6) or (..., n_omega, 6) with any
            leading dims (e.g. headings, sharing one evaluation of the mode shapes).
        points
            Tank-local (x, y) [m], (n_points, 2).
        position
            Tank-local origin in the vessel axes [m].
        relative : bool, optional
            True subtracts the tank's own vertical displacement at the point (what a
            gauge fixed to the tank reads); earth-fixed otherwise.
        damping_ratio : float, optional
            As in :meth:`modal_weights`.

        Returns
        -------
        np.ndarray
            eta_T (..., n_omega, n_points) [m].

        Raises
        ------
        InputError
            If ``motion`` has another shape, or a frequency or point is invalid.
        """
        w = _omega(omega, allow_zero=False)
        s = np.asarray(motion, dtype=complex)
        if s.shape[-1:] != (6,) or (s.ndim >= 2 and s.shape[-2] not in (1, w.size)):
            raise InputError("motion", f"must have shape (6,), (n_omega, 6) or (..., n_omega, 6) "
                                       f"with n_omega = {w.size}, got {s.shape}")
        s = np.broadcast_to(s if s.ndim >= 2 else s[None], s.shape[:-2] + (w.size, 6))
        T = rigid_transform(_position(position))
        s_loc = s @ T  # local amplitudes s_loc = T^T s
        pts = self._check_points(points)
        phi = self.potential_on_surface(w, pts, damping_ratio)
        # phi_T = sum_j (-i omega s_j) phi_j, eta = (i omega / g) phi_T = (omega^2/g) sum_j s_j phi_j
        eta = (w**2 / self.g)[:, None] * np.einsum("wpj,...wj->...wp", phi, s_loc)
        if relative:
            x, y = pts[:, 0], pts[:, 1]
            eta = eta - (s_loc[..., 2:3] + s_loc[..., 3:4] * y - s_loc[..., 4:5] * x)
        return eta

    def surface_half_widths(self) -> tuple[float, float]:
        """Return (half length, half breadth) [m] of the free surface (sphere: radius twice)."""
        t, h = self.tank, self.fill_height
        if isinstance(t, SphericalTank):
            a = float(t.section_radius(h))
            return a, a
        return t.length / 2.0, float(t.width(np.array(h))) / 2.0

    def standard_gauges(self, n: int = 5) -> tuple[list[str], np.ndarray]:
        """Return the model-test wave gauges.

        Equally spaced from the centreline to the wall across (T1..Tn at x = 0) and along
        (L1..Ln at y = 0) the tank (SPEC S4).

        Parameters
        ----------
        n : int, optional
            Gauges per direction.

        Returns
        -------
        names : list[str]
            Gauge names T1..Tn, L1..Ln.
        points : np.ndarray
            (2n, 2) local (x, y) points [m].
        """
        ax, ay = self.surface_half_widths()
        f = np.linspace(0.0, 1.0, n)
        pts = np.vstack([np.column_stack([0 * f, f * ay]), np.column_stack([f * ax, 0 * f])])
        names = [f"T{i + 1}" for i in range(n)] + [f"L{i + 1}" for i in range(n)]
        return names, pts

    def surface_grid(self, n: int = 21) -> np.ndarray:
        """Return the points (n*n, 2) covering the free surface (for snapshots, thesis Figs 3.20-3.21)."""
        ax, ay = self.surface_half_widths()
        u = np.linspace(-1.0, 1.0, n)
        U, V = np.meshgrid(u, u, indexing="ij")
        if isinstance(self.tank, SphericalTank):
            # square -> disk map keeping a structured grid
            X = ax * U * np.sqrt(1 - V**2 / 2)
            Y = ay * V * np.sqrt(1 - U**2 / 2)
        else:
            X, Y = ax * U, ay * V
        return np.column_stack([X.ravel(), Y.ravel()])

    def _check_points(self, points) -> np.ndarray:
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        if pts.shape[-1] != 2:
            raise InputError("points", "must be (n, 2) local (x, y) coordinates in m")
        ax, ay = self.surface_half_widths()
        tol = 1e-6 * max(ax, ay)
        if isinstance(self.tank, SphericalTank):
            bad = np.hypot(pts[:, 0], pts[:, 1]) > ax + tol
        else:
            bad = (np.abs(pts[:, 0]) > ax + tol) | (np.abs(pts[:, 1]) > ay + tol)
        if np.any(bad):
            raise InputError("points", f"lie outside the free surface (|x| <= {ax:g}, |y| <= {ay:g})")
        return pts


def liquid_restoring(mass: float, cg, fs_area: float, fs_centroid, fs_moments, density: float,
                     split: str = "wamit", g: float = G_DEFAULT) -> np.ndarray:
    """Return the 6x6 restoring [N/m, N, N m] of a tank's liquid about the vessel origin (SPEC S4).

    "physics": weight terms and -rho g I_fs (quasi-static free surface); "wamit": in addition
    minus rho g q q^T / A_fs, q = (0, 0, A, A y_f, -A x_f, 0), which makes it the exterior
    formula with inverted normals (c33 = -rho g A_fs, c44 = -rho g int y^2 dA - m g z_g, ...).

    Parameters
    ----------
    mass : float
        Liquid mass [kg].
    cg
        Liquid centroid in the vessel axes [m].
    fs_area : float
        Free-surface area A_fs [m^2].
    fs_centroid
        Free-surface centroid (x_f, y_f) [m].
    fs_moments
        Centroidal second moments (I_xx = int (y - y_f)^2, I_yy = int (x - x_f)^2, I_xy)
        [m^4].
    density : float
        Liquid density rho [kg/m^3].
    split : str, optional
        ``"wamit"`` or ``"physics"``.
    g : float, optional
        Gravity [m/s^2].

    Returns
    -------
    np.ndarray
        Restoring matrix (6, 6) [N/m, N, N m].
    """
    _split(split)
    xg, yg, zg = np.asarray(cg, dtype=float)
    ixx, iyy, ixy = fs_moments
    C = np.zeros((6, 6))
    C[3, 3] = -mass * g * zg - density * g * ixx
    C[4, 4] = -mass * g * zg - density * g * iyy
    C[3, 4] = C[4, 3] = density * g * ixy
    C[3, 5] = mass * g * xg
    C[4, 5] = mass * g * yg
    if split == "wamit" and fs_area > 0:
        A = fs_area
        q = np.array([0.0, 0.0, A, A * fs_centroid[1], -A * fs_centroid[0], 0.0])
        C -= density * g * np.outer(q, q) / A
    return C


def solve_tank(tank: CuboidTank | PrismaticTank | SphericalTank, fill_height: float, *,
               resolution: str = "standard", g: float = G_DEFAULT) -> TankHydrodynamics:
    """Solve the tank's sloshing problem once (FE, :mod:`offload.sloshing.fem`).

    Cached per (shape, filling, resolution) so identical tanks share one solution. Density-free.

    Parameters
    ----------
    tank : CuboidTank | PrismaticTank | SphericalTank
        Cuboid, prismatic or spherical tank (:mod:`offload.geometry.tanks`).
    fill_height : float
        Liquid depth [m], from 0 to the tank's height.
    resolution : str, optional
        FE resolution, a key of ``RESOLUTIONS``.
    g : float, optional
        Gravity [m/s^2], > 0.

    Returns
    -------
    TankHydrodynamics
        The tank's modes and coefficients in its own frame.

    Raises
    ------
    InputError
        If the filling is out of range, ``resolution`` unknown, ``g`` not > 0 or the tank of
        an unsupported type.
    """
    h = tank.check_fill_height(fill_height)
    if resolution not in RESOLUTIONS:
        raise InputError("resolution", f"must be one of {sorted(RESOLUTIONS)}, got {resolution!r}")
    require_range("g", g, 0.0, None, low_inclusive=False)
    return _solve_cached(tank, h, resolution, float(g))


@functools.lru_cache(maxsize=64)
def _solve_cached(tank, h: float, resolution: str, g: float) -> TankHydrodynamics:
    if isinstance(tank, SphericalTank):
        return _solve_sphere(tank, h, resolution, g)
    if isinstance(tank, (CuboidTank, PrismaticTank)):
        return _solve_extruded(tank, h, resolution, g)
    raise InputError("tank", f"unsupported tank type {type(tank).__name__}")


def _solve_extruded(tank, h, resolution, g) -> TankHydrodynamics:
    nx, ne, nz = RESOLUTIONS[resolution]["extruded"]
    classes = fem.extruded_problems(tank.length, tank.width, tank._knees(), tank.height, h,
                                    nx, ne, nz)
    D = np.zeros((6, 6))
    lams, Gs, labels = [], [], []
    for cl in classes:
        idx = list(cl.dofs)
        # quarter -> whole tank: integrals x4; an eigenvector normalised on the quarter surface
        # is 2x the whole-surface normalised one, so participations are x2
        D[np.ix_(idx, idx)] = 4.0 * cl.static
        n = cl.lam.size
        G = np.zeros((n, 6))
        G[:, idx] = 2.0 * cl.modal_loads
        lam = cl.lam.copy()
        ref = np.abs(G).max(axis=0) if n else np.ones(6)
        for k in range(n):
            i, j = (int(v) for v in cl.halfwaves[k])
            cd = tuple(d for c, d in enumerate(DOF_NAMES)
                       if c in idx and abs(G[k, c]) > 1e-6 * max(ref[c], 1e-300))
            if i == 0 and j == 0:
                lam[k] = 0.0  # the uniform mode (numerically round-off)
                labels.append(("uniform", 0, (0, 0), cd))
            elif j == 0:
                labels.append(("transverse", i, (i, j), cd))
            elif i == 0:
                labels.append(("longitudinal", j, (i, j), cd))
            else:
                labels.append(("mixed", max(i, j), (i, j), cd))
        lams.append(lam)
        Gs.append(G)
    lam = np.concatenate(lams)
    G = np.vstack(Gs)
    order = np.argsort(lam, kind="stable")
    labels = tuple(labels[i] for i in order)
    wh = float(tank.width(np.array(h))) / 2

    def shape_at(points: np.ndarray) -> np.ndarray:
        x, y = points[:, 0], points[:, 1]
        ax, ay = tank.length / 2 * (1 - 1e-9), wh * (1 - 1e-9)
        q = np.column_stack([np.minimum(np.abs(x), ax), np.minimum(np.abs(y), ay)])
        cols = []
        for cl in classes:
            sx = np.where(x < 0, -1.0, 1.0) if cl.parity[0] < 0 else np.ones_like(x)
            sy = np.where(y < 0, -1.0, 1.0) if cl.parity[1] < 0 else np.ones_like(y)
            cols.append(0.5 * (sx * sy)[:, None] * cl.shape_at(q))
        return np.hstack(cols)[:, order]

    return TankHydrodynamics(tank, h, resolution, lam[order], G[order], D, shape_at, labels, g)


def _solve_sphere(tank: SphericalTank, h, resolution, g) -> TankHydrodynamics:
    R = tank.radius
    if h >= tank.height:
        # closed sphere: translation potentials are x, y, z exactly; rotation about the centre
        # moves no liquid (r x n = 0), so D is the translational liquid mass moved to the bottom
        D_c = np.zeros((6, 6))
        D_c[:3, :3] = tank.total_volume * np.eye(3)
        T = rigid_transform(np.array([0.0, 0.0, R]))
        D = T @ D_c @ T.T
        return TankHydrodynamics(tank, h, resolution, np.zeros(0), np.zeros((0, 6)), D,
                                 lambda pts: np.zeros((len(pts), 0)), (), g)
    nu, nv = RESOLUTIONS[resolution]["sphere"]
    P0 = fem.axisymmetric_problem(R, h, 0, nu, nv)
    P1 = fem.axisymmetric_problem(R, h, 1, nu, nv)
    c0, c1 = 2 * np.pi, np.pi  # azimuthal integrals of 1 and cos^2
    n0, n1 = P0.lam.size, P1.lam.size
    lam = np.concatenate([P0.lam, P1.lam, P1.lam])
    lam[0] = 0.0  # the uniform m = 0 mode
    G = np.zeros((n0 + 2 * n1, 6))
    G[:n0, 2] = np.sqrt(c0) * P0.modal_loads[:, 0]
    G[n0:n0 + n1, 0] = np.sqrt(c1) * P1.modal_loads[:, 0]       # cos: surge
    G[n0:n0 + n1, 4] = np.sqrt(c1) * P1.modal_loads[:, 1]       # cos: pitch
    G[n0 + n1:, 1] = np.sqrt(c1) * P1.modal_loads[:, 0]         # sin: sway
    G[n0 + n1:, 3] = -np.sqrt(c1) * P1.modal_loads[:, 1]        # sin: roll = -pitch load
    D = np.zeros((6, 6))
    D[2, 2] = c0 * P0.static[0, 0]
    for a, b in ((0, 4), (1, 3)):
        sgn = 1.0 if a == 0 else -1.0
        D[a, a] = c1 * P1.static[0, 0]
        D[b, b] = c1 * P1.static[1, 1]
        D[a, b] = D[b, a] = sgn * c1 * P1.static[0, 1]
    order = np.argsort(lam, kind="stable")
    lam, G = lam[order], G[order]
    labels_unsorted = ([("uniform", 0, (0, 0), ("Heave",))]
                       + [("axisymmetric", k, (0, 0), ()) for k in range(1, n0)]
                       + [("longitudinal", k + 1, (0, k + 1), ("Surge", "Pitch")) for k in range(n1)]
                       + [("transverse", k + 1, (k + 1, 0), ("Sway", "Roll")) for k in range(n1)])
    labels = tuple(labels_unsorted[i] for i in order)
    V0, V1 = P0.shapes, P1.shapes

    def shape_at(points: np.ndarray) -> np.ndarray:
        r = np.hypot(points[:, 0], points[:, 1])
        th = np.arctan2(points[:, 1], points[:, 0])
        s0 = np.asarray(P0.probe(r) @ V0) / np.sqrt(c0)
        s1 = np.asarray(P1.probe(r) @ V1) / np.sqrt(c1)
        out = np.hstack([s0, s1 * np.cos(th)[:, None], s1 * np.sin(th)[:, None]])
        return out[:, order]

    return TankHydrodynamics(tank, h, resolution, lam, G, D, shape_at, labels, g)


def _skew(p: np.ndarray) -> np.ndarray:
    x, y, z = p
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def rigid_transform(p: np.ndarray) -> np.ndarray:
    """Return T with n'_vessel = T n_local: rotations about the vessel origin get p x n added.

    Parameters
    ----------
    p : np.ndarray
        Position of the tank-local origin in the vessel axes [m].

    Returns
    -------
    np.ndarray
        T (6, 6).
    """
    T = np.eye(6)
    T[3:, :3] = _skew(p)
    return T


def _position(position) -> np.ndarray:
    p = np.asarray(position, dtype=float)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise InputError("position", "must be three finite coordinates (x, y, z) in m")
    return p


def _density(density: float) -> float:
    return require_range("density", density, 0.0, None, low_inclusive=False)


#: A mode whose largest participation is below this fraction of the tank's largest is uncoupled (an
#: even mode, nonzero by round-off only: its G G^T is 1e-32 of the sum's).
UNCOUPLED = 1e-12
#: Modes above this multiple of the highest frequency asked for are summed by a power series (modal_sum).
FAR_FACTOR = 2.0


def modal_sum(omega: np.ndarray, eigenvalues: np.ndarray, participation: np.ndarray, damping_ratio: float = 0.0,
              g: float = G_DEFAULT) -> np.ndarray:
    """Return sum_n G_ni G_nj / (lambda_n - omega^2/g - 2 i zeta sqrt(lambda_n/g) omega), (n_omega, 36) [m^3 .. m^5].

    The modal sum of the tank added mass (module docstring; Faltinsen & Timokha 2009, ch. 6, for
    the damping), to round-off, at a cost that does not grow with the thousands of high modes a
    finite-element tank carries. Modes with omega_n = sqrt(g lambda_n) up to ``FAR_FACTOR`` times
    the highest frequency are summed term by term. For the others, with t = omega / omega_n
    <= 1 / FAR_FACTOR, each weight is (1 / lambda_n) / (1 - 2 i zeta t - t^2) = (1 / lambda_n) sum_p c_p t^p,
    where c_0 = 1, c_1 = 2 i zeta, c_p = 2 i zeta c_{p-1} + c_{p-2} (the generating function of
    1 / (1 - 2 i zeta t - t^2), whose poles lie on |t| = 1 for zeta < 1, so |c_p| <= 1 / sqrt(1 - zeta^2));
    the series is cut where its remainder is below 1e-17 of the term, so those modes enter through the
    frequency-independent sums S_p = sum_n G_n G_n^T / lambda_n (omega_c / omega_n)^p. Uncoupled modes
    (largest participation below ``UNCOUPLED`` of the largest) are left out. An undamped mode at
    exactly its frequency gives an infinite entry, as the plain sum.

    Parameters
    ----------
    omega : np.ndarray
        Frequencies [rad/s], >= 0.
    eigenvalues : np.ndarray
        lambda_n = omega_n^2 / g [1/m], >= 0 (0: the uniform rise, summed exactly).
    participation : np.ndarray
        G (n_modes, 6) [m^2 .. m^3].
    damping_ratio : float, optional
        Modal damping ratio zeta in [0, 1).
    g : float, optional
        Gravity [m/s^2].

    Returns
    -------
    np.ndarray
        (n_omega, 36): the 6 x 6 sums, row-major; real for zeta = 0, else complex.
    """
    w = np.asarray(omega, dtype=float)
    lam = np.asarray(eigenvalues, dtype=float)
    G = np.asarray(participation, dtype=float)
    zeta = float(damping_ratio)
    size = np.abs(G).max(axis=1) if G.size else np.zeros(0)
    coupled = size > UNCOUPLED * (size.max() if size.size else 0.0)
    lam, G = lam[coupled], G[coupled]
    gg = np.einsum("ni,nj->nij", G, G).reshape(len(G), 36)
    w_n = np.sqrt(g * lam)
    w_c = FAR_FACTOR * (w.max() if w.size else 0.0)
    # the series' remainder t^(P+1) |c_p| / (1 - t) <= 2^-(P+1) 2 / sqrt(1 - zeta^2) (t <= 1/2)
    terms = int(np.ceil(np.log2(2e17 / np.sqrt(1.0 - zeta**2)) - 1))
    far = w_n > w_c if w_c > 0.0 else np.zeros(lam.size, bool)
    if far.sum() <= terms:  # fewer modes than terms: nothing to gain
        far[:] = False
    near = ~far
    den = lam[near][None, :] - (w**2 / g)[:, None]
    if zeta > 0.0:
        den = den - 2j * zeta * (w_n[near] / g)[None, :] * w[:, None]
    with np.errstate(divide="ignore"):
        out = (1.0 / den) @ gg[near]
    if far.any():
        c = np.zeros(terms + 1, complex if zeta > 0.0 else float)
        c[0] = 1.0
        c[1] = 2j * zeta if zeta > 0.0 else 0.0
        for p in range(2, terms + 1):
            c[p] = (2j * zeta * c[p - 1] if zeta > 0.0 else 0.0) + c[p - 2]
        ratio = w_c / w_n[far]  # < 1
        s_p = (ratio[None, :] ** np.arange(terms + 1)[:, None] / lam[far][None, :]) @ gg[far]  # (P + 1, 36)
        t = w / w_c
        out = out + (c[None, :] * t[:, None] ** np.arange(terms + 1)[None, :]) @ s_p
    return out


def _split(split: str) -> str:
    if split not in SPLITS:
        raise InputError("split", f"must be one of {SPLITS}, got {split!r}")
    return split


def _omega(omega, allow_zero: bool) -> np.ndarray:
    w = np.atleast_1d(np.asarray(omega, dtype=float)).ravel()
    if w.size == 0 or not np.all(np.isfinite(w)):
        raise InputError("omega", "must be finite frequencies in rad/s")
    if np.any(w < 0) or (not allow_zero and np.any(w == 0)):
        rng = "[0, inf)" if allow_zero else "(0, inf)"
        raise InputError("omega", f"must be in {rng} rad/s, got min {w.min():g}")
    return w
