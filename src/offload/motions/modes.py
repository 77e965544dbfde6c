"""Natural modes of a floating system with sloshing tanks: the frequency-dependent eigenproblem.

The free motions of the equation of motion (thesis eq. 2.22, e^{-i omega t}) solve

    [-omega^2 (M + A(omega) + A_T(omega)) - i omega (B(omega) + B_v) + C] s = 0

with the exterior added mass and damping A, B of the BEM database and the tanks' added mass A_T.
The tank term is rational in omega and is taken exactly: with the modal sum of
:mod:`offload.sloshing.hydrodynamics`, a tank at position p (density rho) adds

    -omega^2 A_T = -omega^2 rho T D T^T                                  (static liquid)
                   + rho g sum_{lambda_n = 0} g_n g_n^T                  (the uniform mode)
                   - omega^2 rho g sum_n g_n g_n^T / (omega_n^2 - omega^2 - 2 i zeta omega_n omega)

(g_n = T G_n in vessel axes, omega_n^2 = g lambda_n). Each sloshing mode n up to ``cap`` x the
highest frequency of interest becomes an oscillator coordinate q_n of an augmented system,

    ship:  (C + lambda (B + B_v) + lambda^2 (M + A + rho T D T^T)) s + rho g sum_n g_n q_n = 0
    tank:  (omega_n^2 + 2 zeta omega_n lambda + lambda^2) q_n - lambda^2 g_n^T s = 0

(lambda = -i omega; eliminating q_n gives the modal sum back). The modes above ``cap`` are weakly
coupled and far above the range: their terms are evaluated exactly at the trial frequency, with
the exterior coefficients. The quadratic eigenproblem is linearised to first order (companion form)
and solved whole (:func:`numpy.linalg.eigvals`) at the anchor frequencies omega_e for A(omega_e),
B(omega_e); each mode is then iterated to its own frequency, omega_e <- Im lambda, until it no
longer moves (the frequency-dependent eigenproblem solved by fixed point, as e.g. for the wet modes
of Newman 1977, Marine Hydrodynamics, sect. 6.19: the coefficients are taken at the mode's
frequency). At each trial frequency of that iteration only the one eigenvalue is needed, the one
nearest the previous: it is found by structured inverse iteration (:func:`_nearest`: the companion
matrix never formed, the tank oscillators eliminated onto the ship's dofs), the dense eigensolver
only where that fails or ends on a mode the ships do not feel (``dense=True`` uses it throughout: the reference, equal to round-off,
tests/motions/test_modes.py, benchmarks/bench_modes.py).

Reported per mode: the undamped natural frequency |lambda| [rad/s] (for a mass-spring-damper
exactly sqrt(k/m)), the damping ratio -Re(lambda)/|lambda|, the damped frequency Im(lambda), the
shape (ship amplitudes), the dominant ship degree of freedom and, where the tank coordinates hold
most of the mode's kinetic-energy measure, the dominant tank mode (of identical tanks holding equal
shares, the first). The energy measure is |x|^2 of
the coordinates scaled to unit diagonal mass (ship: x_i = sqrt(M_ii) s_i; tank: p_n =
sqrt(rho g) q_n, whose oscillator mass is then 1).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import xarray as xr
from scipy.interpolate import CubicSpline

from offload.conventions import G_DEFAULT
from offload.errors import InputError
from offload.motions.multi_body import block_diagonal
from offload.sloshing.hydrodynamics import rigid_transform, solve_tank

#: Sloshing modes up to this multiple of the highest frequency of interest are oscillator
#: coordinates of the eigenproblem; higher ones are evaluated at the trial frequency (exact there).
DEFAULT_CAP = 1.2
#: A mode whose ship coordinates hold less than this share of its energy measure does not move
#: the ship (a tank-mode combination no ship motion excites): not reported.
UNCOUPLED_SHARE = 1e-6
#: A mode is labelled by a tank mode when the tank coordinates hold more than this share.
TANK_DOMINANT_SHARE = 0.5
#: Tank modes whose energy measures agree to this relative tolerance hold equal shares (identical
#: tanks placed alike: they differ by round-off only); the first of them, in the case's order of the
#: tanks, names the mode, so that the name does not depend on the eigensolver's rounding.
EQUAL_SHARE = 1e-6


@dataclass(frozen=True)
class TankModal:
    """One tank's modal model in the axes of the body it belongs to (density included).

    ``static_mass`` rho T D T^T (6x6); ``static_stiffness`` rho g sum g_0 g_0^T of the uniform
    modes (6x6); ``omega`` (n,) the oscillator modes' frequencies [rad/s]; ``coupling`` (n, 6) g_n;
    ``labels`` their names; ``folded`` a function omega -> (6, 6) complex added mass of the other
    modes; ``density`` [kg/m^3], ``damping_ratio`` of every mode; ``name`` of the tank.
    """

    name: str
    body: int
    density: float
    damping_ratio: float
    static_mass: np.ndarray
    static_stiffness: np.ndarray
    omega: np.ndarray
    coupling: np.ndarray
    labels: tuple[str, ...]
    folded: Callable[[float], np.ndarray] = field(repr=False)
    g: float = G_DEFAULT


def tank_modal(hydro, density: float, position, damping_ratio: float = 0.0, *, omega_cap: float,
               name: str = "tank", body: int = 0) -> TankModal:
    """Return the modal model of a solved tank at ``position`` [m] in its body's axes.

    Equal to the tank's WAMIT-split added mass: -omega^2 A_T(omega) is rebuilt from the parts
    (tested to round-off, tests/motions/test_modes.py).

    Parameters
    ----------
    hydro
        The solved tank (:func:`offload.sloshing.hydrodynamics.solve_tank`).
    density : float
        Liquid density [kg/m^3].
    position
        Tank-local origin in the body's axes [m].
    damping_ratio : float, optional
        Damping ratio of every sloshing mode (fraction of critical).
    omega_cap : float
        Sloshing modes up to this frequency [rad/s] become oscillators; the others are
        folded into a frequency-dependent added mass.
    name : str, optional
        Name of the tank (in the mode labels).
    body : int, optional
        Index of the body the tank belongs to.

    Returns
    -------
    TankModal
        The tank's modal model.
    """
    T = rigid_transform(np.asarray(position, float))
    g = hydro.g
    lam = hydro.eigenvalues
    G = hydro.participation @ T.T  # g_n = T G_n, rows
    rho = float(density)
    zero = lam == 0.0
    w_n = np.sqrt(g * np.maximum(lam, 0.0))
    ref = np.abs(G).max() if G.size else 1.0
    coupled = np.abs(G).max(axis=1) > 1e-12 * ref if G.size else np.zeros(0, bool)
    osc = (~zero) & coupled & (w_n <= omega_cap)
    rest = (~zero) & coupled & ~osc
    labels = tuple(f"{name} {m.direction} {m.order}" + (f" ({m.indices[0]},{m.indices[1]})"
                                                        if m.direction == "mixed" else "")
                   for m, keep in zip(hydro.modes, osc) if keep)
    lam_rest, w_rest = lam[rest], w_n[rest]
    outer = rho * np.einsum("ni,nj->nij", G[rest], G[rest]).reshape(-1, 36)  # rho g_n g_n^T, once

    def folded(omega: float) -> np.ndarray:
        den = lam_rest - omega**2 / g - 2j * damping_ratio * w_rest * omega / g
        inv = 1.0 / den
        return (inv.real @ outer + 1j * (inv.imag @ outer)).reshape(6, 6)  # two real products: no complex copy

    return TankModal(name=name, body=body, density=rho, damping_ratio=float(damping_ratio),
                     static_mass=rho * T @ hydro.static @ T.T,
                     static_stiffness=rho * g * G[zero].T @ G[zero],
                     omega=w_n[osc], coupling=G[osc], labels=labels, folded=folded, g=g)


@dataclass(frozen=True)
class ModalSystem:
    """A system of rigid bodies and tanks for :func:`natural_modes`.

    ``dofs``: the 6N degree-of-freedom names (``"Roll"`` or ``"lngc__Roll"``); ``mass``,
    ``stiffness``, ``damping`` (6N x 6N): rigid mass (liquid excluded: WAMIT split), restoring
    (hull and tanks, WAMIT split) and viscous damping [SI]; ``exterior``: omega -> (A, B) the
    exterior added mass and radiation damping (6N x 6N); ``tanks``: their modal models.
    """

    dofs: tuple[str, ...]
    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    exterior: Callable[[float], tuple[np.ndarray, np.ndarray]] = field(repr=False)
    tanks: tuple[TankModal, ...] = ()

    @cached_property
    def frequency_independent(self) -> dict:
        """The parts of the augmented system that do not depend on the trial frequency, made once.

        ``mass`` and ``stiffness`` (n x n): the rigid ones plus the tanks' static liquid mass and
        uniform-mode restoring; ``coupling`` (n x m) sqrt(rho g) g_n of every oscillator in the
        system's dofs, ``omega`` and ``damping_ratio`` (m,), ``labels`` (m).
        """
        n = len(self.dofs)
        mass, stiff = self.mass.astype(float), self.stiffness.astype(float)
        cols, w_n, zeta, labels = [], [], [], []
        for t in self.tanks:
            mass = mass + _placed(t, n, t.static_mass)
            stiff = stiff + _placed(t, n, t.static_stiffness)
            if t.omega.size:
                cols.append(np.sqrt(t.density * t.g) * _placed_rows(t, n, t.coupling.T))
                w_n.append(t.omega)
                zeta.append(np.full(t.omega.size, t.damping_ratio))
                labels.extend(t.labels)
        return dict(mass=mass, stiffness=stiff, coupling=np.hstack(cols) if cols else np.zeros((n, 0)),
                    omega=np.concatenate(w_n) if w_n else np.zeros(0),
                    damping_ratio=np.concatenate(zeta) if zeta else np.zeros(0), labels=labels)


@dataclass(frozen=True)
class NaturalMode:
    """A natural mode.

    ``omega`` the undamped natural frequency |lambda| [rad/s], ``damping_ratio``
    -Re(lambda)/|lambda|, ``damped_omega`` Im(lambda) [rad/s], ``shape`` the complex ship amplitudes
    (6N, m and rad, largest scaled component 1), ``dominant_dof``, ``tank_mode`` (None unless the
    tanks hold most of the mode), ``tank_share`` (0..1) and ``iterations`` of the fixed point.
    """

    omega: float
    damping_ratio: float
    damped_omega: float
    dominant_dof: str
    tank_mode: str | None
    tank_share: float
    shape: np.ndarray = field(repr=False)
    iterations: int = 0

    @property
    def period(self) -> float:
        """Natural period 2 pi / omega [s]."""
        return 2.0 * np.pi / self.omega

    def to_dict(self) -> dict:
        """Return the mode as JSON: omega_rad_s, damping_ratio, period_s, dominant_dof, tank_mode (and the rest)."""
        return {"omega_rad_s": self.omega, "damping_ratio": self.damping_ratio, "period_s": self.period,
                "dominant_dof": self.dominant_dof, "tank_mode": self.tank_mode,
                "damped_omega_rad_s": self.damped_omega, "tank_share": self.tank_share}


def exterior_interpolant(exterior: xr.Dataset, dofs: Sequence[str]) -> Callable[[float], tuple[np.ndarray, np.ndarray]]:
    """Return the interpolant omega -> (A, B) over ``dofs`` of a BEM database.

    A cubic spline of each coefficient over the solved frequencies (smooth away from gap
    resonances), held at the end values outside them.

    Parameters
    ----------
    exterior : xr.Dataset
        BEM database with ``added_mass`` and ``radiation_damping``.
    dofs : Sequence[str]
        The dofs kept, in this order.

    Returns
    -------
    Callable[[float], tuple[np.ndarray, np.ndarray]]
        A function of omega [rad/s] returning (A, B) [SI], each (n, n).
    """
    ext = exterior.sel(influenced_dof=list(dofs), radiating_dof=list(dofs))
    w = ext["omega"].values
    a = ext["added_mass"].transpose("omega", "influenced_dof", "radiating_dof").values
    b = ext["radiation_damping"].transpose("omega", "influenced_dof", "radiating_dof").values
    if w.size < 2:
        return lambda omega: (a[0], b[0])
    sa, sb = CubicSpline(w, a, axis=0), CubicSpline(w, b, axis=0)

    def at(omega: float) -> tuple[np.ndarray, np.ndarray]:
        x = float(np.clip(omega, w[0], w[-1]))
        return sa(x), sb(x)

    return at


def _placed(tank: TankModal, n: int, block: np.ndarray) -> np.ndarray:
    """Return a tank's 6x6 block placed at its body's rows and columns of an n-dof system."""
    i = 6 * tank.body
    out = np.zeros((n, n), dtype=block.dtype)
    out[i:i + 6, i:i + 6] = block
    return out


def _placed_rows(tank: TankModal, n: int, block: np.ndarray) -> np.ndarray:
    """Return a tank's 6 x k block (e.g. its modes' couplings) placed at its body's rows of an n-dof system.

    Kept apart from :func:`_placed`: with k = 6 oscillator modes the shape alone cannot tell the two.
    """
    i = 6 * tank.body
    out = np.zeros((n,) + block.shape[1:], dtype=block.dtype)
    out[i:i + 6] = block
    return out


@dataclass(frozen=True)
class _Quadratic:
    """The augmented system at one trial frequency, in coordinates scaled to unit diagonal mass.

    ship:  ks x + h p + lambda bs x + lambda^2 ms x = 0
    tank:  Omega^2 p + lambda 2 Z Omega p + lambda^2 (p - h^T x) = 0

    ``ks``, ``bs``, ``ms`` (n x n), ``h`` (n x m), ``w_n`` and ``zeta`` (m,) the oscillators'
    frequencies [rad/s] and damping ratios, ``scale`` (n,) the ship coordinates' scaling
    x = s / scale, ``labels`` the tank modes' names.
    """

    ks: np.ndarray
    bs: np.ndarray
    ms: np.ndarray
    h: np.ndarray
    w_n: np.ndarray
    zeta: np.ndarray
    scale: np.ndarray
    labels: list[str]

    @property
    def n(self) -> int:
        """Number of ship coordinates."""
        return self.ks.shape[0]


def _quadratic(system: ModalSystem, omega_e: float) -> _Quadratic:
    """Return the augmented system at the trial frequency ``omega_e`` [rad/s] (module docstring)."""
    const = system.frequency_independent
    a, b = system.exterior(omega_e)
    mass = const["mass"] + a
    damp = system.damping + b
    for t in system.tanks:
        folded = t.folded(omega_e)
        i = slice(6 * t.body, 6 * t.body + 6)
        mass[i, i] += folded.real
        damp[i, i] += omega_e * folded.imag  # -omega^2 i Im A = -i omega (omega Im A)
    d = np.sqrt(np.abs(np.diag(mass)))
    if np.any(d == 0):
        raise InputError("mass", "every degree of freedom needs a positive diagonal mass")
    scale = 1.0 / d
    return _Quadratic(ks=scale[:, None] * const["stiffness"] * scale[None, :],
                      bs=scale[:, None] * damp * scale[None, :], ms=scale[:, None] * mass * scale[None, :],
                      h=scale[:, None] * const["coupling"], w_n=const["omega"], zeta=const["damping_ratio"],
                      scale=scale, labels=const["labels"])


def _companion(q: _Quadratic) -> np.ndarray:
    """Return the first-order (companion) matrix of the augmented system, (2N x 2N), N = n + m."""
    n, m, h, w_n = q.n, q.w_n.size, q.h, q.w_n
    K = np.block([[q.ks, h], [np.zeros((m, n)), np.diag(w_n**2)]])
    C = np.block([[q.bs, np.zeros((n, m))], [np.zeros((m, n)), np.diag(2 * q.zeta * w_n)]])
    Minv_top = np.linalg.inv(q.ms)
    Minv = np.block([[Minv_top, np.zeros((n, m))], [h.T @ Minv_top, np.eye(m)]])
    N = n + m
    return np.block([[np.zeros((N, N)), np.eye(N)], [-Minv @ K, -Minv @ C]])


#: Structured inverse iteration (:func:`_nearest`): steps at the fixed shift, then at the updated one.
FIXED_SHIFT_STEPS = 40
UPDATED_SHIFT_STEPS = 4
#: Relative change of the estimate between two fixed-shift steps (it having shrunk tenfold, so the
#: nearest eigenvalue dominates) at which the shift starts to follow the estimate, and the change
#: of a Rayleigh-quotient step (quadratic convergence: the next would be round-off) that ends it.
SHIFT_UPDATE_BELOW = 1e-8
CONVERGED = 1e-13
#: Tank oscillators whose omega_n^2 + 2 zeta omega_n lambda + lambda^2 is below this share of
#: omega_n^2 at the shift are kept beside the ship coordinates, not eliminated (the elimination
#: would divide by a near-zero pivot: the solve is then unstable, e.g. at a tank-mode combination
#: the ship does not move, an eigenvalue on the pole).
NEAR_POLE = 1e-2
#: A shift this close (relative) to a tank oscillator's pole i omega_n (an undamped tank mode the
#: ship does not move, an exact eigenvalue) is moved off it by as much: the elimination divides by
#: omega_n^2 + lambda^2, and a shift this close converges at once all the same.
POLE_GAP = 1e-12


def _start(q: _Quadratic) -> np.ndarray:
    """Return the fixed pseudo-random unit start (N,) of the inverse iterations.

    It has a component along every eigenvector (ones has none along the antisymmetric combinations
    of identical tanks).
    """
    v = np.random.default_rng(0).standard_normal(q.n + q.w_n.size) + 0j
    return v / np.linalg.norm(v)


def _shifted_solve(q: _Quadratic, shift: complex, v1: np.ndarray, v2: np.ndarray):
    """Return (y1, y2, shift) with (A - shift I) [y1; y2] = [v1; v2], A the companion matrix (:func:`_nearest`).

    A shift on an undamped tank mode's pole (:data:`POLE_GAP`) is moved off it first (the shift
    used is returned). Raises numpy.linalg.LinAlgError if the system is singular.
    """
    n, h, hT, w2 = q.n, q.h, q.h.T, q.w_n**2
    c_tank = 2 * q.zeta * q.w_n
    d = w2 + shift * c_tank + shift**2
    if np.any(np.abs(d) <= POLE_GAP * w2):
        shift = shift + 1j * POLE_GAP * abs(shift)
        d = w2 + shift * c_tank + shift**2
    u = v2 + shift * v1  # rhs = -M u - C v1
    rhs_x = -(q.ms @ u[:n]) - q.bs @ v1[:n]
    rhs_p = hT @ u[:n] - u[n:] - c_tank * v1[n:]
    ship = q.ks + shift * q.bs + shift**2 * q.ms
    near = np.abs(d) < NEAR_POLE * w2  # kept beside the ship coordinates, not eliminated
    if near.any():
        far = ~near
        h_far, h_near = h[:, far], h[:, near]
        k = h_near.shape[1]
        block = np.zeros((n + k, n + k), complex)
        block[:n, :n] = ship + shift**2 * (h_far / d[far]) @ h_far.T
        block[:n, n:], block[n:, :n] = h_near, -shift**2 * h_near.T
        block[n:, n:][np.diag_indices(k)] = d[near]
        y = np.linalg.solve(block, np.concatenate([rhs_x - h_far @ (rhs_p[far] / d[far]), rhs_p[near]]))
        y1 = np.empty_like(v1)
        y1[:n], y1[n:][near] = y[:n], y[n:]
        y1[n:][far] = (rhs_p[far] + shift**2 * (h_far.T @ y[:n])) / d[far]
    else:
        y_x = np.linalg.solve(ship + shift**2 * (h / d) @ hT, rhs_x - h @ (rhs_p / d))
        y1 = np.concatenate([y_x, (rhs_p + shift**2 * (hT @ y_x)) / d])
    return y1, v1 + shift * y1, shift


def _nearest(q: _Quadratic, sigma: complex):
    """Return the eigenpair (lambda, z) of the augmented system nearest ``sigma``, or None if not found.

    Inverse iteration on the companion matrix A without forming it: with M = [[ms, 0], [-h^T, I]],
    C = diag(bs, 2 Z Omega) and K = [[ks, h], [0, Omega^2]], (A - sigma I) [y1; y2] = [r1; r2] is
    Q(sigma) y1 = -M (r2 + sigma r1) - C r1, y2 = r1 + sigma y1 with Q = K + sigma C + sigma^2 M,
    and the tank rows of Q(sigma) are diagonal: they are eliminated onto the n ship coordinates
    (the modal sum, d = Omega^2 + 2 sigma Z Omega + sigma^2):

        (ks + sigma bs + sigma^2 (ms + h D^-1 h^T)) y_x = rhs_x - h D^-1 rhs_p,
        y_p = D^-1 (rhs_p + sigma^2 h^T y_x),

    all but those near their pole (:data:`NEAR_POLE`), which are solved for with the ship's.

    The shift is held at ``sigma`` (converging to the eigenvalue nearest it, as the dense search
    picks) until the estimate settles (:data:`SHIFT_UPDATE_BELOW`), then follows it
    (Rayleigh-quotient steps, quadratic convergence) until a step changes it by less than
    :data:`CONVERGED`. It starts from a fixed
    pseudo-random vector, with a component along every eigenvector: the dominant one is then the
    eigenvalue nearest ``sigma``, as the dense search picks (a start at the mode's previous vector
    would follow the mode instead, past a nearer neighbour). Not ones, which is orthogonal to the
    antisymmetric combinations of identical tanks. None (the caller solves the dense problem) when it
    does not get there, or the eigenvalue reached has no positive damped frequency.
    """
    sq = lambda v: float(np.vdot(v, v).real)  # noqa: E731  (squared 2-norm)
    v1 = _start(q)
    v2, shift, updating = sigma * v1, sigma, 0
    previous, last_change = sigma, np.inf  # the shift is the first estimate
    for _ in range(FIXED_SHIFT_STEPS + UPDATED_SHIFT_STEPS):
        try:
            y1, y2, shift = _shifted_solve(q, shift, v1, v2)
        except np.linalg.LinAlgError:
            return None
        vy = np.vdot(v1, y1) + np.vdot(v2, y2)
        if vy == 0 or not np.isfinite(vy):
            return None
        lam = shift + (sq(v1) + sq(v2)) / vy  # (A - shift)^-1 v = v / (lambda - shift) at an eigenvector
        norm = np.sqrt(sq(y1) + sq(y2))
        v1, v2 = y1 / norm, y2 / norm
        change = abs(lam - previous)
        if updating:
            if change <= CONVERGED * abs(lam):
                return (lam, v1) if lam.imag > 0 else None
            if updating == UPDATED_SHIFT_STEPS:
                return None
            shift, updating = lam, updating + 1
        elif change <= 0.1 * last_change and change <= SHIFT_UPDATE_BELOW * abs(lam):
            # the nearest eigenvalue dominates (the error shrinks tenfold a step or more)
            if change <= CONVERGED * abs(lam):  # converged at the fixed shift already
                return (lam, v1) if lam.imag > 0 else None
            shift, updating = lam, 1  # follow it
        previous, last_change = lam, change
    return None


def _describe(system: ModalSystem, lam: complex, z: np.ndarray, scale: np.ndarray, labels: list[str],
              n: int, iterations: int) -> NaturalMode:
    x, p = z[:n], z[n:]
    ex, ep = np.abs(x) ** 2, np.abs(p) ** 2
    total = ex.sum() + ep.sum()
    share = float(ep.sum() / total) if total > 0 else 0.0
    k = int(np.argmax(ex))
    shape = x * scale  # physical amplitudes s = S^-1 x
    shape = shape / x[k] * np.abs(x[k]) / np.abs(x).max() if np.abs(x[k]) > 0 else shape
    tank = labels[int(np.argmax(ep >= (1.0 - EQUAL_SHARE) * ep.max()))] if ep.size and share > TANK_DOMINANT_SHARE else None
    r = abs(lam)
    return NaturalMode(omega=float(r), damping_ratio=float(-lam.real / r), damped_omega=float(lam.imag),
                       dominant_dof=system.dofs[k], tank_mode=tank, tank_share=share, shape=shape,
                       iterations=iterations)


def natural_modes(system: ModalSystem, omega_range: tuple[float, float], *, anchors: Sequence[float] | None = None,
                  rtol: float = 1e-10, max_iterations: int = 60, dense: bool = False) -> list[NaturalMode]:
    """Return the oscillatory natural modes with damped frequency in ``omega_range`` [rad/s], ascending.

    Every eigenvalue found near an anchor is iterated to its own frequency. Modes that move no
    ship coordinate (:data:`UNCOUPLED_SHARE`) and overdamped ones (real lambda) are left out.

    Parameters
    ----------
    system : ModalSystem
        Bodies and tanks (:func:`body_system`).
    omega_range : tuple[float, float]
        (low, high) [rad/s], 0 <= low < high.
    anchors : Sequence[float] | None, optional
        Trial frequencies [rad/s] at which the eigenproblem is first solved (default: 12
        spread over the range).
    rtol : float, optional
        Relative tolerance of each mode's frequency.
    max_iterations : int, optional
        Fixed-point iterations per mode.
    dense : bool, optional
        Solve the whole eigenproblem at every trial frequency (the reference, about 3x slower on
        the bundled case) instead of the structured inverse iteration that follows the one mode.

    Returns
    -------
    list[NaturalMode]
        The natural modes, ascending damped frequency.

    Raises
    ------
    InputError
        If ``omega_range`` is not 0 <= low < high, or a dof has no positive diagonal mass.
    """
    lo, hi = (float(v) for v in omega_range)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 <= lo < hi):
        raise InputError("omega_range", f"must be 0 <= low < high rad/s, got {omega_range}")
    grid = np.linspace(lo, hi, 12) if anchors is None else np.sort(np.asarray(anchors, float))
    grid = grid[(grid >= lo) & (grid <= hi)]
    if grid.size == 0:
        grid = np.array([0.5 * (lo + hi)])
    edges = np.concatenate([[lo], 0.5 * (grid[1:] + grid[:-1]), [hi]])
    found: list[tuple[complex, NaturalMode]] = []
    for a, c_lo, c_hi in zip(grid, edges[:-1], edges[1:]):
        q = _quadratic(system, max(a, 1e-6))
        lam, vectors = _anchor_eigenpairs(q, c_lo, c_hi, dense)
        for lam_j, vec in zip(lam, vectors):
            z = np.abs(vec) ** 2
            if z[:q.n].sum() < UNCOUPLED_SHARE * z.sum():  # a tank-mode combination the ship does not feel
                continue
            mode = _iterate(system, lam_j, rtol, max_iterations, dense)
            if not dense and not _kept(mode, lo, hi):
                # identical tanks make clusters of nearly equal eigenvalues, of which only one
                # combination moves the ships: the fast path's inverse iteration can settle on one
                # the ships do not feel (the MPLS20 tandem's tank mode at 0.907 rad/s was lost so);
                # the candidate again by the dense path, the reference
                mode = _iterate(system, lam_j, rtol, max_iterations, True)
            if _kept(mode, lo, hi) and not any(abs(mode[0] - l2) <= 1e-7 * abs(mode[0]) for l2, _ in found):
                found.append(mode)
    return sorted((m for _, m in found), key=lambda m: m.damped_omega)


def _kept(mode, low: float, high: float) -> bool:
    """Return True if ``mode`` (lambda, NaturalMode) is one to keep.

    Found, its damped frequency in [low, high] and felt by the ships (not a combination of tank
    modes alone).
    """
    return mode is not None and low <= mode[1].damped_omega <= high and 1.0 - mode[1].tank_share >= UNCOUPLED_SHARE


def _anchor_eigenpairs(q: _Quadratic, low: float, high: float, dense: bool):
    """Return the eigenvalues with damped frequency in [``low``, ``high``] (> 0) and their vectors z (N,).

    All eigenvalues of the companion matrix; the vectors of those in the window by one step of
    structured inverse iteration each (:func:`_shifted_solve`, shifted to the eigenvalue, which
    is exact to round-off: the other eigenvectors' components shrink by that round-off over their
    distance) or, with ``dense`` or where that is singular, from the dense eigendecomposition.
    """
    comp = _companion(q)
    if not dense:
        lam = np.linalg.eigvals(comp)
        keep = np.flatnonzero((lam.imag > 0) & (lam.imag >= low) & (lam.imag <= high))
        start = _start(q)
        try:
            vectors = [_shifted_solve(q, lam[j], start, lam[j] * start)[0] for j in keep]
            if all(np.isfinite(v).all() for v in vectors):
                return lam[keep], vectors
        except np.linalg.LinAlgError:
            pass
    lam, vec = np.linalg.eig(comp)
    keep = np.flatnonzero((lam.imag > 0) & (lam.imag >= low) & (lam.imag <= high))
    return lam[keep], [vec[: comp.shape[0] // 2, j] for j in keep]


def _iterate(system: ModalSystem, lam0: complex, rtol: float, max_iterations: int, dense: bool):
    """Return the fixed point omega_e = Im(lambda(omega_e)) for the eigenvalue that continues ``lam0``.

    By secant steps on f(omega_e) = Im(lambda(omega_e)) - omega_e once two iterates exist (the
    plain fixed point converges only linearly where the added mass varies fast, e.g. heave and
    pitch). At each trial frequency the eigenvalue nearest the previous one (``lam0`` first) is
    taken: by :func:`_nearest`, or with ``dense`` (or where that fails) from all eigenvalues of the
    companion matrix.
    """
    target = lam0
    x_prev = f_prev = None
    omega_e = lam0.imag
    for it in range(1, max_iterations + 1):
        q = _quadratic(system, omega_e)
        pair = None if dense else _nearest(q, target)
        if pair is None:
            comp = _companion(q)
            lam = np.linalg.eigvals(comp)
            cand = np.flatnonzero(lam.imag > 0)
            if cand.size == 0:
                return None
            target = lam[cand[int(np.argmin(np.abs(lam[cand] - target)))]]
        else:
            target, z = pair
        f = target.imag - omega_e
        if abs(f) <= rtol * abs(target):
            if pair is not None:
                return target, _describe(system, target, z, q.scale, q.labels, q.n, it)
            lam, vec = np.linalg.eig(comp)
            j = int(np.argmin(np.abs(lam - target)))
            return lam[j], _describe(system, lam[j], vec[: comp.shape[0] // 2, j], q.scale, q.labels, q.n, it)
        step = target.imag
        if f_prev is not None and f != f_prev:
            secant = omega_e - f * (omega_e - x_prev) / (f - f_prev)
            if secant > 0 and abs(secant - omega_e) < 2 * abs(f):  # a step no longer than the plain one's double
                step = secant
        x_prev, f_prev = omega_e, f
        omega_e = step
    return None


def body_system(dofs: Sequence[str], matrices: Sequence, exterior: xr.Dataset, tanks: Sequence[TankModal] = (),
                connections=None) -> ModalSystem:
    """Return a :class:`ModalSystem` of N bodies from their matrices and the system's BEM database.

    Parameters
    ----------
    dofs : Sequence[str]
        The system's 6N dof names (``"Roll"`` or ``"lngc__Roll"``).
    matrices : Sequence
        Per body its :class:`~offload.motions.single_body.BodyMatrices` (mass, restoring,
        viscous damping; WAMIT split).
    exterior : xr.Dataset
        The system's BEM database over ``dofs``.
    tanks : Sequence[TankModal], optional
        The tanks' modal models (:func:`tank_modal`).
    connections
        :class:`~offload.motions.connections.ConnectionMatrices` (6N x 6N), adding the
        stiffness and damping of the connections between the bodies; None: none.

    Returns
    -------
    ModalSystem
        The system for :func:`natural_modes`.

    Raises
    ------
    InputError
        If ``dofs`` does not hold 6 names per body.
    """
    n = len(matrices)
    if len(dofs) != 6 * n:
        raise InputError("dofs", f"need 6 names per body ({6 * n}), got {len(dofs)}")
    mass = block_diagonal([m.mass for m in matrices])
    stiff = block_diagonal([m.restoring for m in matrices])
    damp = block_diagonal([m.viscous_damping for m in matrices])
    if connections is not None:
        stiff = stiff + connections.stiffness
        damp = damp + connections.damping
    return ModalSystem(tuple(dofs), mass, stiff, damp, exterior_interpolant(exterior, dofs), tuple(tanks))


def liquid_modal_models(liquids, *, omega_cap: float, body: int = 0) -> list[TankModal]:
    """Return the modal models of a loaded condition's liquids (:class:`offload.motions.loading.Liquid`).

    Parameters
    ----------
    liquids
        The liquids of a loaded condition.
    omega_cap : float
        Sloshing modes up to this frequency [rad/s] become oscillators (:func:`tank_modal`).
    body : int, optional
        Index of the body they belong to.

    Returns
    -------
    list[TankModal]
        One modal model per liquid.
    """
    return [tank_modal(solve_tank(lq.tank, lq.fill_height), lq.density, lq.position, lq.damping_ratio,
                       omega_cap=omega_cap, name=lq.name, body=body) for lq in liquids]



def find_mode(modes: Sequence[dict], dofs: Sequence[str], tank: str | None = None) -> dict | None:
    """Return the lowest mode dominated by one of ``dofs`` that is a hull mode or holds tank mode ``tank``.

    Parameters
    ----------
    modes : Sequence[dict]
        Modes in JSON form (:meth:`NaturalMode.to_dict`).
    dofs : Sequence[str]
        Dof names, e.g. ("Roll",); a multi-body name "lngc__Roll" matches too.
    tank : str | None, optional
        None: a hull mode (no tank mode dominates); else a part of the tank mode's name
        (e.g. "transverse 1").

    Returns
    -------
    dict | None
        The mode, or None.
    """
    for m in sorted(modes, key=lambda m: m["omega_rad_s"]):
        dof = str(m["dominant_dof"]).split("__")[-1]
        if dof not in dofs:
            continue
        if (tank is None and m["tank_mode"] is None) or (tank is not None and tank in (m["tank_mode"] or "")):
            return m
    return None
