"""An independent NumPy model of any machine of the family, written from MODEL.md's geometry only.

The family generalizes the paper's machine: the two sliders, the two links A-D_i and the platform
of MODEL.md, and 1 to 6 struts. Strut j runs from its lower joint on the platform,
``B_j = A + R(alpha) (bx_j, by_j)``, to its upper joint ``E_j``, which rides on slider i
(``E_j = (c_i + ax_j, q_i + ay_j)``) or is fixed on the base (``E_j = (ax_j, ay_j)``). Its length
is ``l_j = |E_j - B_j|``, its direction ``s_j = (E_j - B_j) / l_j = (-sin phi_j, cos phi_j)``; its
upper part (centre ``E_j - (l_upper/2) s_j``, inertia ``I_upper`` about ``E_j``) and lower part
(centre ``B_j + (l_lower/2) s_j``, inertia ``I_lower`` about ``B_j``) both rotate with ``phi_j``.
Joint coordinates ``q = (q1, q2, l1, ..., ln)``; an actuator name is one of them. A strut that is
not actuated is absent (no bodies, no deformation).

The machine is a plain description, so that the model shares nothing with the code under test::

    machine = {
        "common": {"l0": ..., "L1": ..., "L2": ..., "h": ..., "H": ..., "d": ..., "I21": ...,
                   "I22": ..., "IN": ..., "m11": ..., "m12": ..., "m21": ..., "m22": ...,
                   "mN": ..., "E0": ..., "SA": ..., "k": ..., "g": ...},
        "struts": [{"anchor": "slider1" | "slider2" | "base", "at": (ax, ay),
                    "platform": (bx, by), "l_upper": ..., "l_lower": ..., "m_upper": ...,
                    "m_lower": ..., "I_upper": ..., "I_lower": ...}, ...],
    }

Everything is derived numerically from the body positions: the Jacobian and the compatibility
``U`` by central differences of the joint coordinates, the body velocities by sixth-order central
differences of the body positions along ``p + t pdot``, the mass matrix by polarization of the
kinetic energy over unit rates, the generalized force by Lagrange's equations with sixth-order
central differences (Richardson-extrapolated central differences) of ``M``, ``T`` and ``V``, the
accelerations of the strut parts by sixth-order differences along ``p + t pdot + t^2/2 pddot``
at two steps, Richardson-extrapolated once more.
Every function takes poses ``p`` of shape (..., 3) (typically (N, 3)) and broadcasts the rates
against them. NumPy only; nothing of pkmflex is imported.
"""

import numpy as np

COMMON = (
    "l0",
    "L1",
    "L2",
    "h",
    "H",
    "d",
    "I21",
    "I22",
    "IN",
    "m11",
    "m12",
    "m21",
    "m22",
    "mN",
    "E0",
    "SA",
    "k",
    "g",
)
STRUT_KEYS = (
    "anchor",
    "at",
    "platform",
    "l_upper",
    "l_lower",
    "m_upper",
    "m_lower",
    "I_upper",
    "I_lower",
)
ANCHORS = ("slider1", "slider2", "base")
MAX_STRUTS = 6

# central difference stencils (offsets, weights); the first-derivative ones omit the centre
_FIRST = {
    2: (np.array([-1.0, 1.0]), np.array([-0.5, 0.5])),
    4: (np.array([-2.0, -1.0, 1.0, 2.0]), np.array([1.0, -8.0, 8.0, -1.0]) / 12.0),
    6: (
        np.array([-3.0, -2.0, -1.0, 1.0, 2.0, 3.0]),
        np.array([-1.0, 9.0, -45.0, 45.0, -9.0, 1.0]) / 60.0,
    ),
}
_SECOND = (
    np.arange(-3.0, 4.0),
    np.array([2.0, -27.0, 270.0, -490.0, 270.0, -27.0, 2.0]) / 180.0,
)

#: steps of the differences (pose units: m, rad; the rates are normalized to unit length first)
H_VELOCITY = 1e-3  # body velocities, inside T
H_OUTER = 1e-3  # dM/dt, dT/dp, dV/dp of Lagrange's equations
H_ACCELERATION = 5e-3  # accelerations of the strut parts (and half of it), normalized time
H_COMPATIBILITY = 1e-4  # U = d l / d alpha, fourth order
H_JACOBIAN_FORCES = 5e-4  # the Jacobian of the force distribution, sixth order


# -- the description -----------------------------------------------------------------------------
def _parse(machine):
    """(common: dict of floats, struts: list of dicts with float tuples) of a description."""
    common = machine["common"]
    missing = [k for k in COMMON if k not in common]
    if missing:
        raise ValueError(f"machine['common'] lacks {missing}")
    c = {k: float(common[k]) for k in COMMON}
    struts = list(machine["struts"])
    if not 1 <= len(struts) <= MAX_STRUTS:
        raise ValueError(f"a machine has 1 to {MAX_STRUTS} struts, not {len(struts)}")
    out = []
    for j, s in enumerate(struts, start=1):
        missing = [k for k in STRUT_KEYS if k not in s]
        if missing:
            raise ValueError(f"strut {j} lacks {missing}")
        if s["anchor"] not in ANCHORS:
            raise ValueError(f"strut {j}: anchor {s['anchor']!r} is none of {ANCHORS}")
        t = {k: float(s[k]) for k in STRUT_KEYS[3:]}
        t["anchor"] = s["anchor"]
        t["at"] = tuple(float(v) for v in s["at"])
        t["platform"] = tuple(float(v) for v in s["platform"])
        if len(t["at"]) != 2 or len(t["platform"]) != 2:
            raise ValueError(f"strut {j}: 'at' and 'platform' are two coordinates each")
        out.append(t)
    return c, out


def joint_names(machine):
    """The joint coordinates in order: ('q1', 'q2', 'l1', ..., 'ln')."""
    return ("q1", "q2") + tuple(f"l{j}" for j in range(1, len(machine["struts"]) + 1))


def _rows(machine, active):
    names = joint_names(machine)
    active = tuple(active)
    unknown = [a for a in active if a not in names]
    if unknown or len(set(active)) != len(active):
        raise ValueError(f"actuators {active} are not distinct names among {names}")
    return [names.index(a) for a in active]


def _present(machine, active):
    """Indices (0-based) of the struts present: the actuated ones."""
    return [r - 2 for r in _rows(machine, active) if r >= 2]


def paper_machine_dict(par):
    """The paper's machine (three struts) as a description, from any object with the attributes
    of Table 1 (e.g. ``pkmflex.Parameters.paper()``)."""
    common = {k: float(getattr(par, k)) for k in COMMON}
    anchors = (("slider1", (0.0, par.h)), ("slider2", (0.0, par.h)), ("base", (0.0, par.H)))
    struts = []
    for i, (anchor, at) in enumerate(anchors, start=1):
        struts.append(
            {
                "anchor": anchor,
                "at": (float(at[0]), float(at[1])),
                "platform": (0.0, float(par.l0)),
                "l_upper": float(getattr(par, f"l{i}1")),
                "l_lower": float(getattr(par, f"l{i}2")),
                "m_upper": float(getattr(par, f"m3{i}")),
                "m_lower": float(getattr(par, f"m4{i}")),
                "I_upper": float(getattr(par, f"I3{i}")),
                "I_lower": float(getattr(par, f"I4{i}")),
            }
        )
    return {"common": common, "struts": struts}


# -- geometry ------------------------------------------------------------------------------------
def _pose(p):
    p = np.asarray(p, dtype=float)
    if p.shape[-1] != 3:
        raise ValueError(f"poses have 3 coordinates (x, y, alpha), not shape {p.shape}")
    return p


def _geometry(machine, p):
    """Every point of the machine at poses p (..., 3): a dict of arrays."""
    c, struts = _parse(machine)
    p = _pose(p)
    x, y, a = p[..., 0], p[..., 1], p[..., 2]
    ca, sa = np.cos(a), np.sin(a)
    cols = (-c["d"] / 2, c["d"] / 2)
    lengths = (c["L1"], c["L2"])
    q, beta = [], []
    for ci, Li in zip(cols, lengths):
        sb = (x - ci) / Li
        with np.errstate(invalid="ignore"):
            q.append(y + Li * np.sqrt(1.0 - sb * sb))  # D_i above A
            beta.append(np.arcsin(sb))
    E, B = [], []
    for s in struts:
        ax, ay = s["at"]
        if s["anchor"] == "base":
            E.append(np.stack(np.broadcast_arrays(ax, ay + 0.0 * x), axis=-1))
        else:
            i = ANCHORS.index(s["anchor"])
            E.append(np.stack([cols[i] + ax + 0.0 * x, q[i] + ay], axis=-1))
        bx, by = s["platform"]
        B.append(np.stack([x + ca * bx - sa * by, y + sa * bx + ca * by], axis=-1))
    E, B = np.stack(E, axis=-2), np.stack(B, axis=-2)  # (..., n, 2)
    d = E - B
    length = np.hypot(d[..., 0], d[..., 1])
    unit = d / length[..., None]
    return {
        "A": np.stack([x, y], axis=-1),
        "tip": np.stack([x - c["l0"] * sa, y + c["l0"] * ca], axis=-1),  # A + R (0, l0)
        "q": np.stack(q, axis=-1),
        "D": np.stack([np.stack([ci + 0.0 * x, qi], axis=-1) for ci, qi in zip(cols, q)], -2),
        "beta": np.stack(beta, axis=-1),
        "E": E,
        "B": B,
        "l": length,
        "s": unit,
        "phi": np.arctan2(-unit[..., 0], unit[..., 1]),
        "upper": E - np.array([s["l_upper"] for s in struts])[:, None] / 2 * unit,
        "lower": B + np.array([s["l_lower"] for s in struts])[:, None] / 2 * unit,
    }


def joints(machine, p):
    """Joint coordinates q (..., 2 + n) = (q1, q2, l1, ..., ln) and the angles beta (..., 2) of
    the links and phi (..., n) of the struts (rad, from the vertical)."""
    g = _geometry(machine, p)
    return np.concatenate([g["q"], g["l"]], axis=-1), g["beta"], g["phi"]


def _central(f, p, k, h, order):
    """d f / d p_k at p by central differences of the given order."""
    offsets, weights = _FIRST[order]
    e = np.zeros(3)
    e[k] = 1.0
    return sum(w * f(p + o * h * e) for o, w in zip(offsets, weights)) / h


def jacobian(machine, p, h=1e-6, order=2):
    """J (..., 2 + n, 3) = dq/dp by central differences of :func:`joints` (step h, order 2, 4
    or 6)."""
    p = _pose(p)

    def q(x):
        return joints(machine, x)[0]

    return np.stack([_central(q, p, k, h, order) for k in range(3)], axis=-1)


# -- bodies --------------------------------------------------------------------------------------
def _bodies(machine, p, active):
    """names, frames X (..., nb, 3) = (cx, cy, angle), masses (nb,), central inertias (nb,)."""
    c, struts = _parse(machine)
    g = _geometry(machine, p)
    x = g["A"][..., 0]
    zero = 0.0 * x
    names, frames, masses, inertias = [], [], [], []

    def add(name, cx, cy, angle, m, Ic):
        names.append(name)
        frames.append(np.stack([cx, cy, angle], axis=-1))
        masses.append(m)
        inertias.append(Ic)

    mid = (g["A"] + g["tip"]) / 2
    add(
        "platform",
        mid[..., 0],
        mid[..., 1],
        _pose(p)[..., 2],
        c["mN"],
        c["IN"] - c["mN"] * (c["l0"] / 2) ** 2,
    )
    for i in (1, 2):
        D = g["D"][..., i - 1, :]
        add(f"slider{i}", D[..., 0], D[..., 1], zero, c[f"m1{i}"], 0.0)
    for i in (1, 2):
        mid = (g["A"] + g["D"][..., i - 1, :]) / 2
        m, L = c[f"m2{i}"], c[f"L{i}"]
        add(
            f"link{i}",
            mid[..., 0],
            mid[..., 1],
            g["beta"][..., i - 1],
            m,
            c[f"I2{i}"] - m * (L / 2) ** 2,
        )
    for j in _present(machine, active):
        s = struts[j]
        phi = g["phi"][..., j]
        up, lo = g["upper"][..., j, :], g["lower"][..., j, :]
        mu, ml = s["m_upper"], s["m_lower"]
        add(
            f"upper{j + 1}",
            up[..., 0],
            up[..., 1],
            phi,
            mu,
            s["I_upper"] - mu * (s["l_upper"] / 2) ** 2,
        )
        add(
            f"lower{j + 1}",
            lo[..., 0],
            lo[..., 1],
            phi,
            ml,
            s["I_lower"] - ml * (s["l_lower"] / 2) ** 2,
        )
    return names, np.stack(frames, axis=-2), np.array(masses), np.array(inertias)


def body_frames(machine, p, active):
    """Centre x, centre y, angle (each (...)), mass and central inertia of every body present
    (the platform, both sliders and links, the two parts of every actuated strut), by name
    ('platform', 'slider1', 'slider2', 'link1', 'link2', 'upper<j>', 'lower<j>')."""
    names, X, m, Ic = _bodies(machine, p, active)
    return {
        name: (X[..., b, 0], X[..., b, 1], X[..., b, 2], float(m[b]), float(Ic[b]))
        for b, name in enumerate(names)
    }


def _lead(v, ndim):
    """A 1-d array v as a leading axis in front of ndim more."""
    return np.reshape(v, (-1,) + (1,) * ndim)


def _unit(v):
    """v / |v| along the last axis (0 where v = 0) and |v|."""
    n = np.linalg.norm(v, axis=-1)
    return v / np.where(n > 0, n, 1.0)[..., None], n


def _increments(Xk, X0):
    """Xk - X0 with the angle (last coordinate 2) taken the short way round."""
    D = Xk - X0
    ang = D[..., 2]
    D[..., 2] = np.where(np.abs(ang) > np.pi, (ang + np.pi) % (2 * np.pi) - np.pi, ang)
    return D


def _body_velocities(machine, active, p, pdot, h=None):
    """(vx, vy, omega) (..., nb, 3) of every body present, by sixth-order central differences of
    the body frames along p + t pdot; masses and central inertias."""
    h = H_VELOCITY if h is None else h
    p, pdot = np.broadcast_arrays(_pose(p), _pose(pdot))
    u, n = _unit(pdot)
    offsets, weights = _FIRST[6]
    P = p + _lead(offsets * h, p.ndim) * u
    _, X0, m, Ic = _bodies(machine, p, active)
    _, Xk, _, _ = _bodies(machine, P, active)
    V = np.tensordot(weights, _increments(Xk, X0), axes=1) / h
    return V * n[..., None, None], m, Ic


def kinetic_energy(machine, active, p, pdot):
    """T (...) (J) of the bodies present, from their velocities (differences of positions)."""
    V, m, Ic = _body_velocities(machine, active, p, pdot)
    return 0.5 * (m * (V[..., 0] ** 2 + V[..., 1] ** 2) + Ic * V[..., 2] ** 2).sum(axis=-1)


def potential_energy(machine, active, p):
    """V (...) (J) of the bodies present: sum of m g y_centre."""
    c, _ = _parse(machine)
    _, X, m, _ = _bodies(machine, p, active)
    return c["g"] * (m * X[..., 1]).sum(axis=-1)


def mass_matrix(machine, active, p):
    """M (..., 3, 3) with T = pdot^T M pdot / 2, by polarization of :func:`kinetic_energy` over
    unit rates: M_ii = 2 T(e_i), M_ij = T(e_i + e_j) - T(e_i) - T(e_j)."""
    p = _pose(p)
    pairs = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]
    rates = np.zeros((len(pairs),) + p.shape)
    for r, (i, j) in enumerate(pairs):
        rates[r, ..., i] = 1.0
        rates[r, ..., j] = 1.0  # e_i on the diagonal, e_i + e_j off it
    T = kinetic_energy(machine, active, p[None], rates)  # (6, ...)
    M = np.empty(p.shape[:-1] + (3, 3))
    for i in range(3):
        M[..., i, i] = 2 * T[i]
    for r, (i, j) in enumerate(pairs[3:], start=3):
        M[..., i, j] = M[..., j, i] = T[r] - T[i] - T[j]
    return M


def _gradient(f, p, h=None):
    """df/dp (..., 3) of a scalar function of poses, sixth-order central differences, all the
    shifted poses evaluated in one call."""
    h = H_OUTER if h is None else h
    p = _pose(p)
    offsets, weights = _FIRST[6]
    shifts = np.einsum("k,cd->ckd", offsets * h, np.eye(3))  # (3, K, 3)
    P = p + shifts.reshape(shifts.shape[:2] + (1,) * (p.ndim - 1) + (3,))
    F = f(P)  # (3, K, ...)
    return np.moveaxis(np.tensordot(weights, F, axes=([0], [1])) / h, 0, -1)


def generalized_force(machine, active, p, pdot, pddot):
    """Q (..., 3) = d/dt(dT/dpdot) - dT/dp + dV/dp (Lagrange's equations) of the bodies present.

    With T = pdot^T M(p) pdot / 2: d/dt(dT/dpdot) = M pddot + (dM/dt) pdot, dM/dt the derivative
    of :func:`mass_matrix` along p + t pdot; dT/dp and dV/dp are differences of
    :func:`kinetic_energy` and :func:`potential_energy`. All sixth-order central differences.
    """
    p, pdot, pddot = np.broadcast_arrays(_pose(p), _pose(pdot), _pose(pddot))
    M = mass_matrix(machine, active, p)
    u, n = _unit(pdot)
    offsets, weights = _FIRST[6]
    Mk = mass_matrix(machine, active, p + _lead(offsets * H_OUTER, p.ndim) * u)
    Mdot = np.tensordot(weights, Mk, axes=1) / H_OUTER * n[..., None, None]
    dTdp = _gradient(lambda P: kinetic_energy(machine, active, P, pdot), p)
    dVdp = _gradient(lambda P: potential_energy(machine, active, P), p)
    inertial = np.einsum("...ij,...j->...i", M, pddot) + np.einsum("...ij,...j->...i", Mdot, pdot)
    return inertial - dTdp + dVdp


# -- deformation and forces ----------------------------------------------------------------------
def _part_accelerations(machine, p, pdot, pddot, h=None):
    """Accelerations (..., n, 2) of the centres of the upper and lower parts of every strut, by
    sixth-order central differences along p(t) = p + t pdot + t^2/2 pddot (time normalized by
    the motion's own scale) at steps h and h/2, Richardson-extrapolated to eighth order."""
    h = H_ACCELERATION if h is None else h
    p, pdot, pddot = np.broadcast_arrays(_pose(p), _pose(pdot), _pose(pddot))
    scale = np.maximum(np.linalg.norm(pdot, axis=-1), np.sqrt(np.linalg.norm(pddot, axis=-1)))
    tau = 1.0 / np.where(scale > 0, scale, 1.0)  # a unit of normalized time, per state
    offsets, weights = _SECOND
    steps = (h, h / 2)
    t = _lead(np.concatenate([offsets * k for k in steps]), p.ndim - 1) * tau  # (2K, ...)
    P = p + t[..., None] * pdot + (t * t / 2)[..., None] * pddot
    g = _geometry(machine, P)
    acc = []
    for part in ("upper", "lower"):
        X = g[part].reshape((2, len(offsets)) + g[part].shape[1:])
        coarse, fine = (np.tensordot(weights, X[i], axes=1) / k**2 for i, k in enumerate(steps))
        acc.append((64 * fine - coarse) / 63 / (tau * tau)[..., None, None])
    return acc[0], acc[1]


def compatibility(machine, p, h=None):
    """U (..., n) = d l_j / d alpha at fixed A, fourth-order differences of :func:`joints`."""
    h = H_COMPATIBILITY if h is None else h
    p = _pose(p)
    return _central(lambda x: joints(machine, x)[0][..., 2:], p, 2, h, 4)


def deformation(machine, active, p, pdot, pddot, tau):
    """(d_alpha (...), u (..., n), u_joint (..., n), U (..., n)) of Eqs. 44-49 read as in
    MODEL.md, for the strut forces in tau (..., 2 + n) (joint order):

    u_j = -tau_l_j l_j/EA - m_up s_j.(g - a_up) l_up/(2 EA) + m_lo s_j.(g - a_lo) l_lo/(2 EA),
    u^J_j = -(m_up s_j.(g - a_up) + m_lo s_j.(g - a_lo)) / k,  g = (0, -g), EA = E0 SA,

    zero for an absent strut; d_alpha the unweighted least squares of u_j + u^J_j = U_j d_alpha
    over the active struts. U is given for every strut."""
    c, struts = _parse(machine)
    p, pdot, pddot = np.broadcast_arrays(_pose(p), _pose(pdot), _pose(pddot))
    n = len(struts)
    tau = np.asarray(tau, dtype=float)
    if tau.shape[-1] != 2 + n:
        raise ValueError(f"tau has {2 + n} entries in joint order, not shape {tau.shape}")
    geo = _geometry(machine, p)
    a_up, a_lo = _part_accelerations(machine, p, pdot, pddot)
    U = compatibility(machine, p)
    EA = c["E0"] * c["SA"]
    gvec = np.array([0.0, -c["g"]])
    u = np.zeros(p.shape[:-1] + (n,))
    uj = np.zeros_like(u)
    present = _present(machine, active)
    for j in present:
        s = struts[j]
        sj = geo["s"][..., j, :]
        f_up = s["m_upper"] * np.einsum("...k,...k->...", sj, gvec - a_up[..., j, :])
        f_lo = s["m_lower"] * np.einsum("...k,...k->...", sj, gvec - a_lo[..., j, :])
        u[..., j] = (
            -tau[..., 2 + j] * geo["l"][..., j] / EA
            - f_up * s["l_upper"] / (2 * EA)
            + f_lo * s["l_lower"] / (2 * EA)
        )
        uj[..., j] = -(f_up + f_lo) / c["k"]
    w = np.zeros(n)
    w[present] = 1.0
    with np.errstate(invalid="ignore", divide="ignore"):
        d_alpha = (w * U * (u + uj)).sum(axis=-1) / (w * U * U).sum(axis=-1)
    return d_alpha, u, uj, U


def minimum_norm_forces(machine, active, p, pdot, pddot, f_ext=None):
    """tau (..., 2 + n): the least 2-norm tau_a with J_a^T tau_a = Q - f_ext, by the
    pseudo-inverse (``numpy.linalg.pinv``), zero for the inactive actuators. f_ext = (Fx, Fy, Mz)
    at A, (3,) or (..., 3)."""
    p, pdot, pddot = np.broadcast_arrays(_pose(p), _pose(pdot), _pose(pddot))
    rows = _rows(machine, active)
    f_ext = np.zeros(3) if f_ext is None else np.asarray(f_ext, dtype=float)
    r = generalized_force(machine, active, p, pdot, pddot) - f_ext
    J = jacobian(machine, p, h=H_JACOBIAN_FORCES, order=6)
    Ja = J[..., rows, :]
    tau_a = np.einsum("...ij,...j->...i", np.linalg.pinv(np.swapaxes(Ja, -1, -2)), r)
    tau = np.zeros(p.shape[:-1] + (len(joint_names(machine)),))
    tau[..., rows] = tau_a
    return tau
