"""Quasi-static elastic multi-segment catenary with sea-bed contact (our own solver).

Each suspended piece of a segment follows the closed-form elastic catenary (Irvine 1981, *Cable
Structures*, eqs. 2.21-2.22): with horizontal tension H (constant along the suspended line), submerged
weight w per unstretched length, axial stiffness EA and vertical tension V_a at the lower end and
V_b = V_a + w l at the upper end of a piece of unstretched length l,

    dx = H l / EA + (H / w) [asinh(V_b / H) - asinh(V_a / H)]
    dz = (V_b^2 - V_a^2) / (2 w EA) + (1 / w) [sqrt(H^2 + V_b^2) - sqrt(H^2 + V_a^2)].

Segments are numbered from the anchor. The part of the line on the flat sea bed carries no vertical
tension; along it the axial tension drops from H at the touchdown point by the Coulomb friction
mu w per unit length (never below zero), and the laid line stretches by int T/EA ds (the usual
sea-bed model, e.g. Jonkman 2007, NREL/TP-500-41958, eq. 2-1 to 2-3, extended to several segments).
Touchdown may fall on any segment; segment junctions may lie on or off the sea bed.

The forward map (H, V_F) -> (X, Z) from the fairlead tensions to the fairlead position relative to
the anchor (X horizontal, Z height above the anchor on the sea bed) is evaluated together with its
exact Jacobian (forward-mode differentiation of the closed forms). Newton's method on it gives the
tensions for a fairlead position; the inverse Jacobian is the analytic in-plane line stiffness.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from offload.errors import InputError
from offload.mooring.line import MooringLine

#: relative tolerance of the fairlead position in the Newton iteration
_TOL = 1e-12


@dataclass(frozen=True)
class CatenarySolution:
    """A solved line in its vertical plane; x from the anchor towards the fairlead, z above the sea bed.

    Tensions in N, lengths in m. ``stiffness`` is the analytic 2x2 in-plane stiffness
    [[dH/dX, dH/dZ], [dV/dX, dV/dZ]] [N/m] of the fairlead force (H, V_fairlead) with respect to the
    fairlead position (X, Z) relative to the anchor.
    """

    line: MooringLine
    span: float  #: horizontal distance anchor -> fairlead X [m]
    height: float  #: fairlead height above the anchor (sea bed) Z [m]
    H: float  #: horizontal tension at the fairlead [N]
    V_fairlead: float  #: vertical tension at the fairlead [N]
    anchor_H: float  #: horizontal tension at the anchor [N] (reduced by sea-bed friction)
    anchor_V: float  #: vertical tension at the anchor [N], > 0 means the line pulls the anchor up
    laid_length: float  #: unstretched length lying on the sea bed [m]
    touchdown_x: float  #: horizontal distance anchor -> touchdown point [m] (0 if none on the bed)
    touchdown_segment: int | None  #: 1-based segment holding the touchdown point, None if fully suspended
    stiffness: np.ndarray

    @property
    def fairlead_tension(self) -> float:
        """Magnitude of the tension at the fairlead [N]."""
        return float(np.hypot(self.H, self.V_fairlead))

    @property
    def anchor_tension(self) -> float:
        """Magnitude of the tension at the anchor [N]."""
        return float(np.hypot(self.anchor_H, self.anchor_V))

    def shape(self, points_per_segment: int = 50) -> tuple[np.ndarray, np.ndarray]:
        """Return the line shape (x, z) [m] from the anchor to the fairlead, ``points_per_segment`` per segment."""
        return line_shape(self.line, self.H, self.V_fairlead, points_per_segment)


def _suspended_piece(H: float, Va: float, Vb: float, w: float, EA: float
                     ) -> tuple[float, float, float, float, float, float, float, float]:
    """(dx, dz) of a suspended piece and their gradients w.r.t. (H, Va, Vb) (Irvine's closed forms).

    Returns dx, dz, d dx/dH, d dx/dVa, d dx/dVb, d dz/dH, d dz/dVa, d dz/dVb on Python floats (a
    numpy array per gradient cost more than the formulas themselves).
    """
    sa, sb = math.hypot(H, Va), math.hypot(H, Vb)
    wEA = w * EA
    da = math.asinh(Vb / H) - math.asinh(Va / H)
    dx = H * (Vb - Va) / wEA + (H / w) * da
    dz = (Vb**2 - Va**2) / (2 * wEA) + (sb - sa) / w
    return (dx, dz,
            (Vb - Va) / wEA + da / w - (Vb / sb - Va / sa) / w, -H / wEA - H / (w * sa), H / wEA + H / (w * sb),
            (H / w) * (1.0 / sb - 1.0 / sa), -Va / wEA - Va / (w * sa), Vb / wEA + Vb / (w * sb))


@dataclass(frozen=True)
class _Forward:
    X: float
    Z: float
    jac: np.ndarray  # d(X, Z)/d(H, V_F)
    anchor_H: float
    anchor_V: float
    laid_length: float
    touchdown_x: float
    touchdown_segment: int | None


def _forward_terms(line: MooringLine, H: float, V_fairlead: float) -> tuple:
    """Evaluate the forward map and its Jacobian on Python floats.

    Returns (X, Z, dX/dH, dX/dV, dZ/dH, dZ/dV, anchor_H, anchor_V, laid length, touchdown x,
    touchdown segment); :func:`forward_map` gives their meaning. Plain floats: on numpy arrays of two
    or three elements the call overhead cost more than the formulas (issue 24).
    """
    segments = line.segment_constants
    mu = line.seabed_friction
    H, V_fairlead = float(H), float(V_fairlead)
    X = Z = XH = XV = ZH = ZV = 0.0
    td_seg: int | None = None
    # (length, d length/dV_F, w, EA) near touchdown first; d length/dH is zero for every laid piece
    laid: list[tuple[float, float, float, float]] = []
    above = 0.0  # weight of the segments above segment i, summed from the fairlead down
    V_top = V_bot = V_fairlead
    for i in range(len(segments) - 1, -1, -1):
        L, w, EA = segments[i]
        V_top = V_fairlead - above
        V_bot = V_top - w * L
        above += w * L
        if V_top <= 0.0:  # fully on the sea bed
            laid.append((L, 0.0, w, EA))
            continue
        if V_bot >= 0.0:  # fully suspended
            Va, dVa = V_bot, 1.0
        else:  # touchdown on this segment: suspended length V_top/w from the top, the rest laid
            td_seg = i + 1
            Va, dVa = 0.0, 0.0
            laid.append((L - V_top / w, -1.0 / w, w, EA))
        dx, dz, dx_H, dx_Va, dx_Vb, dz_H, dz_Va, dz_Vb = _suspended_piece(H, Va, V_top, w, EA)
        X += dx
        Z += dz
        XH += dx_H
        XV += dx_Va * dVa + dx_Vb
        ZH += dz_H
        ZV += dz_Va * dVa + dz_Vb
    # sea-bed part, marching from the touchdown point towards the anchor
    T, TH, TV = H, 1.0, 0.0
    laid_length = laid_x = 0.0
    for length, glen, wi, EAi in laid:
        laid_length += length
        c = mu * wi
        if c == 0.0 or T - c * length >= 0.0:
            T_end = T - c * length
            stretch = (T * length - 0.5 * c * length**2) / EAi
            sH, sV = TH * length / EAi, (TV * length + T_end * glen) / EAi
            TH_end, TV_end = TH, TV - c * glen
        else:  # friction takes up the whole tension before the end of this piece
            T_end = 0.0
            stretch = T**2 / (2.0 * c * EAi)
            sH, sV = T * TH / (c * EAi), T * TV / (c * EAi)
            TH_end = TV_end = 0.0
        laid_x += length + stretch
        XH += sH
        XV = XV + glen + sV  # the order of the array form: round-off identical
        T, TH, TV = T_end, TH_end, TV_end
    X += laid_x
    # V_top, V_bot now hold the bottom segment's values
    anchor_V = max(V_bot, 0.0) if td_seg is None and V_top > 0.0 else 0.0
    anchor_H = T if laid else H
    return X, Z, XH, XV, ZH, ZV, anchor_H, anchor_V, laid_length, laid_x if laid else 0.0, td_seg


def forward_map(line: MooringLine, H: float, V_fairlead: float) -> _Forward:
    """Return the fairlead position (X, Z) relative to the anchor for fairlead tensions (H, V_F) [N].

    Parameters
    ----------
    line : MooringLine
        The mooring line.
    H : float
        Horizontal tension [N], > 0.
    V_fairlead : float
        Vertical tension at the fairlead V_F [N], > 0.

    Returns
    -------
    _Forward
        (X, Z) [m] with the exact Jacobian d(X, Z)/d(H, V_F), anchor tensions [N] and
        sea-bed contact.
    """
    X, Z, XH, XV, ZH, ZV, anchor_H, anchor_V, laid_length, touchdown_x, td_seg = _forward_terms(line, H, V_fairlead)
    return _Forward(X=X, Z=Z, jac=np.array([[XH, XV], [ZH, ZV]]), anchor_H=anchor_H, anchor_V=anchor_V,
                    laid_length=laid_length, touchdown_x=touchdown_x, touchdown_segment=td_seg)


def line_shape(line: MooringLine, H: float, V_fairlead: float, points_per_segment: int = 50
               ) -> tuple[np.ndarray, np.ndarray]:
    """Return the points (x, z) [m] of the line from the anchor to the fairlead for tensions (H, V_F) [N].

    Closed forms on the suspended part, exact piecewise-linear tension on the sea bed (T = max(H
    - mu * weight between the point and the touchdown, 0)).

    Parameters
    ----------
    line : MooringLine
        The mooring line.
    H : float
        Horizontal tension [N].
    V_fairlead : float
        Vertical tension at the fairlead V_F [N].
    points_per_segment : int, optional
        Points per segment.

    Returns
    -------
    x : np.ndarray
        Horizontal distance from the anchor (0, 0) [m].
    z : np.ndarray
        Height above the sea bed [m].
    """
    L, w, EA = line.lengths, line.weights, line.stiffnesses
    mu = line.seabed_friction
    fw = forward_map(line, H, V_fairlead)
    s_td = fw.laid_length  # unstretched arc length from the anchor to the touchdown
    S = np.concatenate([[0.0], np.cumsum(L)])  # arc length of the segment ends
    cumw = np.concatenate([[0.0], np.cumsum(w * L)])

    def weight_to(sg: np.ndarray) -> np.ndarray:  # weight of the line between the anchor and sg
        i = np.clip(np.searchsorted(S, sg, side="right") - 1, 0, len(L) - 1)
        return cumw[i] + w[i] * (sg - S[i])

    def bed_tension(sg: np.ndarray) -> np.ndarray:
        return np.maximum(H - mu * (weight_to(np.array([s_td]))[0] - weight_to(sg)), 0.0)

    V_bot = V_fairlead - (cumw[-1] - cumw[:-1])  # vertical tension at each segment's lower end (< 0: laid)
    xs, zs = [0.0], [0.0]
    x = z = 0.0
    for i in range(len(L)):
        s = np.linspace(S[i], S[i + 1], points_per_segment + 1)[1:]
        on_bed = s <= s_td
        xi = np.empty_like(s)
        zi = np.zeros_like(s)
        top_bed = min(S[i + 1], s_td)
        if top_bed > S[i]:
            # nodes at the bed points plus the kink where the tension reaches zero: the integrand
            # 1 + T/EA is linear between kinks, so the trapezoidal rule is exact
            nodes = [S[i], top_bed, *s[on_bed]]
            if mu > 0:
                s0 = top_bed - (H / mu - (weight_to(np.array([s_td]))[0] - weight_to(np.array([top_bed]))[0])) / w[i]
                if S[i] < s0 < top_bed:
                    nodes.append(s0)
            nodes = np.unique(nodes)
            f = 1.0 + bed_tension(nodes) / EA[i]
            xn = x + np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(nodes))])
            xi[on_bed] = np.interp(s[on_bed], nodes, xn)
            x_td = xn[-1]
        else:
            x_td = x
        up = ~on_bed
        if np.any(up):
            Va = max(V_bot[i], 0.0)
            sl = s[up] - max(top_bed, S[i])
            Vs = Va + w[i] * sl
            xi[up] = x_td + H * sl / EA[i] + (H / w[i]) * (np.arcsinh(Vs / H) - np.arcsinh(Va / H))
            zi[up] = z + (Vs**2 - Va**2) / (2 * w[i] * EA[i]) + (np.hypot(H, Vs) - np.hypot(H, Va)) / w[i]
        xs.extend(xi)
        zs.extend(zi)
        x, z = xi[-1], zi[-1]
    return np.array(xs), np.array(zs)


def _initial_guess(line: MooringLine, X: float, Z: float) -> tuple[float, float]:
    """Return the starting (H, V_F) from the single-segment inextensible catenary with the mean weight.

    Peyrot & Goulois 1979, as used by Jonkman 2007 eq. 2-8.
    """
    Lt = line.total_length
    wbar = line.total_weight / Lt
    if X <= 0.0:
        lam = 1e6
    elif Lt**2 <= X**2 + Z**2:
        lam = 0.2
    else:
        lam = np.sqrt(3.0 * ((Lt**2 - Z**2) / X**2 - 1.0))
    H0 = max(abs(wbar * X / (2.0 * lam)), 1e-3 * wbar * Lt)
    V0 = 0.5 * wbar * (Z / np.tanh(lam) + Lt)
    return H0, min(V0, 0.999 * line.total_weight + 0.5 * wbar * Z) if V0 > 0 else 0.5 * wbar * Z


def _check_geometry(line: MooringLine, span: float, height: float, max_strain: float) -> None:
    if not math.isfinite(span) or span < 0.0:
        raise InputError("span", f"horizontal anchor-fairlead distance must be >= 0 m, got {span!r}")
    if not math.isfinite(height) or height <= 0.0:
        raise InputError("height", f"fairlead height above the anchor must be > 0 m, got {height!r}")
    reach = line.total_length * (1.0 + max_strain)
    dist = math.hypot(span, height)
    if dist >= reach:
        raise InputError("length", f"line too short to reach the anchor: anchor-fairlead distance {dist:.2f} m "
                                   f">= unstretched length {line.total_length:.2f} m x (1 + max_strain "
                                   f"{max_strain:g})")


def _newton_step(a: float, b: float, c: float, d: float, r0: float, r1: float) -> tuple[float, float] | None:
    """Return -J^-1 r for J = [[a, b], [c, d]] by elimination with partial pivoting; None if J is singular."""
    if abs(c) > abs(a):
        a, b, r0, c, d, r1 = c, d, r1, a, b, r0
    if a == 0.0:
        return None
    m = c / a
    u = d - m * b
    if u == 0.0:
        return None
    s1 = (r1 - m * r0) / u
    return -(r0 - b * s1) / a, -s1


def _newton(line: MooringLine, span: float, height: float, H: float, V: float, scale: float) -> tuple:
    """Newton's method on the forward map from (H, V) [N], damped by back-tracking on |r|.

    Stops at a fairlead-position residual of ``_TOL * scale`` [m]. Returns (H, V, the forward
    map's terms there, the residual's two components [m]).
    """
    W = line.total_weight
    f = _forward_terms(line, H, V)
    rx, rz = f[0] - span, f[1] - height
    for _ in range(200):
        if max(abs(rx), abs(rz)) <= _TOL * scale:
            break
        step = _newton_step(f[2], f[3], f[4], f[5], rx, rz)
        sH, sV = step if step is not None else (-rx * W / scale, -rz * W / scale)
        r2 = rx * rx + rz * rz
        t = 1.0
        for _ in range(60):
            tH, tV = H + t * sH, V + t * sV
            if tH > 0.0 and tV > 0.0:
                f_t = _forward_terms(line, tH, tV)
                rx_t, rz_t = f_t[0] - span, f_t[1] - height
                if rx_t * rx_t + rz_t * rz_t < r2 or t < 1e-6:
                    break
            t *= 0.5
        else:
            break
        H, V, f, rx, rz = tH, tV, f_t, rx_t, rz_t
    return H, V, f, rx, rz


def solve_catenary(line: MooringLine, span: float, height: float, *, max_strain: float = 0.05,
                   drag_anchor: bool = False, initial: tuple[float, float] | None = None
                   ) -> CatenarySolution:
    """Solve the line for a fairlead at distance ``span`` and height ``height`` [m] from the anchor.

    Newton's method on the closed-form map (H, V_F) -> (X, Z) with its exact Jacobian, damped by
    back-tracking. The anchor is on the sea bed, z = 0.

    Parameters
    ----------
    line : MooringLine
        The mooring line.
    span : float
        Horizontal anchor-fairlead distance [m], >= 0.
    height : float
        Fairlead height above the anchor [m], > 0.
    max_strain : float, optional
        Largest elastic strain of the line.
    drag_anchor : bool, optional
        The anchor must not be lifted (vertical anchor force <= 0).
    initial : tuple[float, float] | None, optional
        Starting (H, V_F) [N], e.g. a nearby solution's (a warm start; on the MPLS20 turret a
        fairlead 1 cm away takes 2 Newton steps, 0.5 m away 4, the default start about 6); default
        the inextensible catenary's.

    Returns
    -------
    CatenarySolution
        Tensions [N], shape, sea-bed contact and the analytic in-plane stiffness [N/m].

    Raises
    ------
    InputError
        If the line cannot reach (distance beyond the unstretched length times 1 +
        ``max_strain``), the span or height is out of range, or, with ``drag_anchor``, the
        line lifts the anchor (vertical anchor force > 0).
    """
    span, height = float(span), float(height)
    _check_geometry(line, span, height, max_strain)
    scale = max(span, height, 1.0)
    H, V = initial if initial is not None else _initial_guess(line, span, height)
    H, V, terms, rx, rz = _newton(line, span, height, max(float(H), 1e-6 * line.total_weight),
                                  max(float(V), 1e-6 * line.total_weight), scale)
    if max(abs(rx), abs(rz)) > 1e-8 * scale:
        # robust fallback: a general root finder on the same closed forms
        sol = optimize.root(lambda q: np.array([forward_map(line, *np.abs(q)).X - span,
                                                forward_map(line, *np.abs(q)).Z - height]),
                            [H, V], jac=lambda q: forward_map(line, *np.abs(q)).jac, method="hybr", tol=1e-14)
        H, V = (float(v) for v in np.abs(sol.x))
        terms = _forward_terms(line, H, V)
        rx, rz = terms[0] - span, terms[1] - height
        if max(abs(rx), abs(rz)) > 1e-6 * scale:
            raise RuntimeError(f"catenary did not converge for span {span} m, height {height} m "
                               f"(residual {np.array([rx, rz])} m)")
    X, Z, XH, XV, ZH, ZV = terms[:6]
    fw = _Forward(X, Z, np.array([[XH, XV], [ZH, ZV]]), *terms[6:])
    det = XH * ZV - XV * ZH
    if det == 0.0:
        raise RuntimeError(f"catenary stiffness singular at span {span} m, height {height} m")
    if drag_anchor and fw.anchor_V > 1e-9 * line.total_weight:
        raise InputError("span", f"the line lifts the drag anchor (vertical anchor force {fw.anchor_V:.4g} N > 0) "
                                 f"at span {span:.2f} m: shorten the span or lengthen the line")
    return CatenarySolution(line=line, span=span, height=height, H=H, V_fairlead=V, anchor_H=fw.anchor_H,
                            anchor_V=fw.anchor_V, laid_length=fw.laid_length, touchdown_x=fw.touchdown_x,
                            touchdown_segment=fw.touchdown_segment,
                            stiffness=np.array([[ZV, -XV], [-ZH, XH]]) / det)  # the inverse Jacobian


def solve_for_pretension(line: MooringLine, height: float, tension: float, *, kind: str = "fairlead",
                         max_strain: float = 0.05) -> CatenarySolution:
    """Solve the line whose fairlead sits ``height`` [m] above the anchor for a given pretension [N].

    The span (anchor radius) follows. The anchor is a drag anchor.

    Parameters
    ----------
    line : MooringLine
        The mooring line.
    height : float
        Fairlead height above the anchor [m], > 0.
    tension : float
        The pretension [N], > 0.
    kind : str, optional
        ``"fairlead"``: the magnitude of the fairlead tension; ``"horizontal"``: the
        horizontal tension H.
    max_strain : float, optional
        Largest elastic strain of the line.

    Returns
    -------
    CatenarySolution
        The solved line, its span the anchor radius [m].

    Raises
    ------
    InputError
        Naming ``pretension`` if it would lift the anchor (V_F > line weight) or is too low
        to hold the line, or if ``kind`` or ``height`` is invalid.
    """
    height, tension = float(height), float(tension)
    if kind not in ("fairlead", "horizontal"):
        raise InputError("kind", f"must be 'fairlead' or 'horizontal', got {kind!r}")
    if not np.isfinite(height) or height <= 0.0:
        raise InputError("height", f"fairlead height above the anchor must be > 0 m, got {height!r}")
    if not np.isfinite(tension) or tension <= 0.0:
        raise InputError("pretension", f"must be > 0 N, got {tension!r}")
    W = line.total_weight

    def z_of(H: float, V: float) -> float:
        return forward_map(line, H, V).Z - height

    if kind == "horizontal":
        H = tension
        if z_of(H, W) < 0.0:
            raise InputError("pretension", f"horizontal pretension {tension:.4g} N lifts the drag anchor "
                                           f"(vertical anchor force > 0) to hold the fairlead {height:g} m "
                                           f"above the sea bed (line weight {W:.4g} N): increase it or "
                                           "lengthen the line")
        V = optimize.brentq(lambda v: z_of(H, v), 1e-12 * W, W, xtol=1e-13 * W, rtol=1e-15)
    else:
        # parametrise by the fairlead angle: H = T cos(phi), V = T sin(phi); Z grows with phi, and
        # V <= W keeps the anchor on the sea bed
        phi_max = np.arcsin(W / tension) if tension > W else 0.5 * np.pi * (1.0 - 1e-9)
        if z_of(tension * np.cos(phi_max), tension * np.sin(phi_max)) < 0.0:
            if tension > W:
                raise InputError("pretension", f"fairlead pretension {tension:.4g} N lifts the drag anchor "
                                               f"(vertical anchor force > 0) for a fairlead {height:g} m above "
                                               f"the sea bed; line weight {W:.4g} N")
            raise InputError("pretension", f"fairlead pretension {tension:.4g} N is too low to hold the "
                                           f"fairlead {height:g} m above the sea bed")
        phi = optimize.brentq(lambda p: z_of(tension * np.cos(p), tension * np.sin(p)), 1e-9, phi_max,
                              xtol=1e-15, rtol=1e-15)
        H, V = tension * np.cos(phi), tension * np.sin(phi)
    fw = forward_map(line, H, V)
    _check_geometry(line, fw.X, height, max_strain)
    return solve_catenary(line, fw.X, height, max_strain=max_strain, drag_anchor=True, initial=(H, V))


def finite_difference_stiffness(line: MooringLine, span: float, height: float, step: float = 1e-3,
                                **kwargs) -> np.ndarray:
    """Return the in-plane stiffness [N/m] by central differences of solved lines.

    For checking the analytic :attr:`CatenarySolution.stiffness`.

    Parameters
    ----------
    line : MooringLine
        The mooring line.
    span : float
        Horizontal anchor-fairlead distance [m].
    height : float
        Fairlead height above the anchor [m].
    step : float, optional
        Fairlead displacement of the differences [m].
    **kwargs
        Go to :func:`solve_catenary`.

    Returns
    -------
    np.ndarray
        [[dH/dX, dH/dZ], [dV/dX, dV/dZ]] [N/m].
    """
    K = np.zeros((2, 2))
    for j, (dx, dz) in enumerate(((step, 0.0), (0.0, step))):
        p = solve_catenary(line, span + dx, height + dz, **kwargs)
        m = solve_catenary(line, span - dx, height - dz, **kwargs)
        K[0, j] = (p.H - m.H) / (2 * step)
        K[1, j] = (p.V_fairlead - m.V_fairlead) / (2 * step)
    return K


def stiffness_3d(sol: CatenarySolution) -> np.ndarray:
    """Return the 3x3 translational stiffness [N/m] of the fairlead force in local axes.

    Local axes: u along the horizontal anchor -> fairlead direction, v horizontal normal to it,
    z up. The transverse term H/X is the geometric stiffness of turning the line's vertical
    plane about the anchor.

    Parameters
    ----------
    sol : CatenarySolution
        A solved line.

    Returns
    -------
    np.ndarray
        Stiffness (3, 3) [N/m] in (u, v, z).
    """
    K2 = sol.stiffness
    K = np.zeros((3, 3))
    K[0, 0], K[0, 2], K[2, 0], K[2, 2] = K2[0, 0], K2[0, 1], K2[1, 0], K2[1, 1]
    K[1, 1] = sol.H / sol.span if sol.span > 0 else 0.0
    return K
