"""Workspace maps: validity, conditioning, deformation and payload over a grid of poses.

:func:`workspace_map` evaluates one machine at every point of a grid in the plane ``(x, y)`` at a
fixed ``alpha``, or in the plane ``(x, alpha)`` at a fixed ``y``, for a given motion (static by
default) and returns a :class:`WorkspaceMap`: 2-D arrays laid out as ``np.meshgrid(x, rows)``,
shape ``(len(rows), len(x))``, where ``rows`` is ``y`` or ``alpha``.

Every point gets a reason code (:data:`pkmflex.REASONS`) with every check on: reach, strut
lengths, the sliders on their columns, the active struts within their telescopic ranges and
the conditioning of ``J_a``. The values (``cond``, ``d_alpha``, ``tau``, the payload) are given
wherever the model itself is defined (``model_valid``: reachable, no zero strut, regular, finite),
so that a region the machine could only reach with longer struts or columns still shows its
numbers; ``valid`` is the feasible workspace, where every check passes. All values come from
one compiled kernel, ``design_chain`` (:mod:`pkmflex.engine.kernels`), through
:func:`pkmflex.engine.batches.evaluate`.

On request the map also carries (:attr:`WorkspaceMap.extra`, each also an attribute):

- ``distributions=``: for each other force distribution (:mod:`pkmflex.forces.distributions`) its
  ``d_alpha_<key>`` and ``tau_<key>`` (``<key>`` the strategy with ``_`` for ``-``, e.g.
  ``d_alpha_min_deformation``), with ``force_ratio``, the least ``max_j |tau_j| / tau_max_j``
  over every balancing distribution, and ``infeasible`` (``force_ratio > 1``: no distribution
  within ``tau_max``; the constrained strategies' values are NaN there). From the emitted
  redundancy kernel and the per-sample programs of :mod:`pkmflex.forces.exact`.
- ``stiffness=``: the principal stiffnesses ``k_principal`` of the position-controlled
  stiffness model (MODEL.md, "Stiffness"), the softest ``k_min``, and the stiffness along each
  coordinate, ``k_x``, ``k_y`` (N/m) and ``k_alpha`` (N m/rad): the load along that coordinate
  over the displacement it causes there, ``1 / C_ii``. A rigid chain (an actuated slider with
  ``k_slider = k_link = inf``, the paper's default) makes its directions infinitely stiff:
  they are ``inf`` in ``k_principal``, and ``k_min`` is the finite part's softest.

The map itself, its units and its files are :mod:`pkmflex.design.maps`'; here its computation,
the default grid, and the summary and files the command line writes (:func:`summary`,
:func:`write`).
"""

from __future__ import annotations

import math

import numpy as np

from ..engine import inputs, memory
from ..engine.batches import evaluate
from ..forces import distributions as force_distributions  # the keyword distributions= hides it
from ..model import errors
from ..model.errors import shown
from ..model.parameters import Parameters
from ..model.study import STUDY
from ..plots.design_figures import workspace_figures
from ..robot.manipulator import Manipulator
from ..stiffness.springs import rigid_chains
from ..vibration import modes as vibration_modes
from .fields import active_cond, distribution_fields, payload_limits, stiffness_fields
from .maps import WorkspaceMap

#: The force distributions a map can carry besides its own minimum-norm forces.
MAP_DISTRIBUTIONS = force_distributions.STRATEGIES[1:]


def _axis(name, value, unit):
    a = inputs.real_array(name, value)
    if a.ndim != 1:
        raise ValueError(f"{name} must be a number or a 1-D grid ({unit}), got shape {a.shape}")
    if a.size == 0:
        raise ValueError(f"the grid of {name} is empty")
    a = a.astype(np.float64)
    if not np.isfinite(a).all():
        i = int(np.argmax(~np.isfinite(a)))
        raise ValueError(f"the grid of {name} is not finite at index {i}: {a[i]}")
    return a


def _motion(name, value, npts, shape):
    """(3,) or per point (npts, 3) from None, (3,), (npts, 3) or (*shape, 3)."""
    if value is None:
        return np.zeros(3)
    a = inputs.real_array(name, value).astype(np.float64)
    if a.shape == (3,):
        out = a
    elif a.shape in ((npts, 3), tuple(shape) + (3,)):
        out = a.reshape(npts, 3)
    else:
        raise ValueError(
            f"{name} must have shape (3,), ({npts}, 3) or {tuple(shape) + (3,)}, got {a.shape}"
        )
    if not np.isfinite(out).all():
        raise ValueError(f"{name} is not finite")
    return out


def grid_points(x, y, alpha=0.0):
    """The poses (N, 3) of a grid, its plane, fixed value, rows and shape.

    Exactly one of ``y`` and ``alpha`` may be a vector; a scalar ``y`` with a vector ``alpha``
    gives the plane (x, alpha). Returns ``(P (N, 3), plane, fixed, x, rows)``, points in the
    order of ``np.meshgrid(x, rows)`` flattened row by row.
    """
    x = _axis("x", x, "m")
    y_vec, a_vec = np.ndim(y) > 0, np.ndim(alpha) > 0
    if y_vec and a_vec:
        raise ValueError(
            "give either y or alpha as a grid (vector), not both: the map is over "
            "(x, y) at a fixed alpha or over (x, alpha) at a fixed y"
        )
    if not y_vec and not a_vec:
        raise ValueError(
            "y (or alpha) must be a grid (vector): the map is over (x, y) or (x, alpha)"
        )
    if y_vec:
        rows, plane, fixed = _axis("y", y, "m"), "xy", _axis("alpha", [alpha], "rad")[0]
    else:
        rows, plane, fixed = _axis("alpha", alpha, "rad"), "x-alpha", _axis("y", [y], "m")[0]
    memory.require(
        x.size * rows.size,
        memory.WORKSPACE_BYTES,
        f"a workspace map ({x.size} x {rows.size} poses)",
        advice="use a coarser grid, or map the workspace in tiles (ranges of x and y) "
        "and join them",
    )
    X, R = np.meshgrid(x, rows)
    F = np.full(X.size, fixed)
    if plane == "xy":
        P = np.column_stack([X.ravel(), R.ravel(), F])
    else:
        P = np.column_stack([X.ravel(), F, R.ravel()])
    return P, plane, float(fixed), x, rows


def _extras(robot, P, idx, motion, n, limits, strategies, weights, stiff, length):
    """The extra fields (flat, (n,) or (k, n)) and their settings for :func:`workspace_map`."""
    extra, settings = {}, {}
    sel = {k: (v if v.ndim == 1 else v[idx]) for k, v in motion.items()}
    Pi = P[idx]
    if strategies:
        ratio = None
        for s in strategies:
            tau, d_alpha, r = distribution_fields(
                robot, Pi, sel["pdot"], sel["pddot"], sel["f_ext"], s, limits, weights
            )
            if s in force_distributions.CONSTRAINED:
                if s == "min-max-force":  # its ratio is the least one; min-deformation's
                    ratio = r  # is that of its own forces (above 1 only where infeasible)
                bad = r > 1.0
                tau[bad], d_alpha[bad] = np.nan, np.nan
            key = s.replace("-", "_")
            extra[f"d_alpha_{key}"] = np.full(n, np.nan)
            extra[f"d_alpha_{key}"][idx] = d_alpha
            extra[f"tau_{key}"] = np.full((len(robot.joints), n), np.nan)
            extra[f"tau_{key}"][:, idx] = tau.T
        if ratio is None:  # the least ratio from the min-max program
            ratio = distribution_fields(
                robot, Pi, sel["pdot"], sel["pddot"], sel["f_ext"], "min-max-force", limits
            )[2]
        extra["force_ratio"] = np.full(n, np.nan)
        extra["force_ratio"][idx] = ratio
        extra["infeasible"] = np.zeros(n, dtype=bool)
        extra["infeasible"][idx] = ratio > 1.0
        settings["distributions"] = list(strategies)
        if "weighted" in strategies:
            w = 1.0 / limits**2 if weights is None else weights
            settings["weights [1/N^2]"] = np.asarray(w).tolist()
    if stiff is not None:
        fields = stiffness_fields(stiff, Pi, length)
        for name, v in fields.items():
            full = np.full((v.shape[0], n) if v.ndim == 2 else n, np.nan)
            full[..., idx] = v
            extra[name] = full
        par = stiff.params
        settings["stiffness"] = {
            "k_slider [N/m]": par.k_slider,
            "k_link [N/m]": par.k_link,
            "k [N/m]": par.k,
            "length [m]": par.l0 if length is None else float(length),
            "rigid chains": list(rigid_chains(stiff)),
        }
    return extra, settings


def _frequencies(robot, P, idx, n) -> dict:
    """``hz`` (k, n) and ``lowest_hz`` (n,) of the elastic model at the poses ``idx`` where
    the model is defined (NaN elsewhere and where the elastic model is singular)."""
    k = 5 - int(vibration_modes.rigid_elements(robot).sum())
    full = np.full((k, n), np.nan)
    if idx.size:
        res = robot.natural_frequencies(P[idx], on_invalid="mask")
        full[:, idx] = np.asarray(res.value.hz).reshape(idx.size, k).T
    return {"hz": full, "lowest_hz": full[0].copy()}


def _strategies(requested) -> tuple:
    if requested is None:
        return ()
    names = (requested,) if isinstance(requested, str) else tuple(requested)
    for s in names:
        if s == "min-norm":
            raise ValueError(
                "the minimum-norm distribution is the map's own d_alpha and tau; "
                f"distributions= takes the others, among {MAP_DISTRIBUTIONS}"
            )
        force_distributions.check_strategy(s, MAP_DISTRIBUTIONS)
    return tuple(dict.fromkeys(names))


#: The parameters the stiffness model may change against the machine's (the rest must agree).
STIFFNESS_PARAMETERS = ("k_slider", "k_link", "k", "E0", "SA")


def _stiffness_robot(robot, stiffness):
    """The machine whose stiffness the map shows: None (not asked), ``robot`` (True) or
    ``robot`` with a given parameter set that differs in :data:`STIFFNESS_PARAMETERS` only."""
    if stiffness is None or stiffness is False:
        return None
    if stiffness is True:
        return robot
    if not isinstance(stiffness, Parameters):
        raise TypeError(
            "stiffness must be True, False or a Parameters (the machine's with other "
            f"k_slider, k_link), got {type(stiffness).__name__}"
        )
    a, b = robot.params.as_dict(), stiffness.as_dict()
    other = [k for k in a if k not in STIFFNESS_PARAMETERS and a[k] != b[k]]
    if other:
        raise ValueError(
            "the stiffness parameters may differ from the machine's only in "
            f"{STIFFNESS_PARAMETERS}; they differ in {other}"
        )
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", errors.PkmflexWarning)
        return Manipulator(stiffness, robot.actuators, cond_max=robot.cond_max)


def workspace_map(
    robot: Manipulator,
    x,
    y,
    alpha=0.0,
    pdot=None,
    pddot=None,
    f_ext=None,
    d_alpha_allow: float = STUDY.d_alpha_allow,
    tau_max=None,
    check_columns: bool = True,
    check_struts: bool = True,
    progress=None,
    *,
    distributions=(),
    weights=None,
    stiffness=False,
    stiffness_length=None,
    frequencies=False,
) -> WorkspaceMap:
    """Evaluate ``robot`` over a grid of poses.

    Parameters
    ----------
    robot : Manipulator
        The machine (its actuators, parameters and ``cond_max``).
    x : (nx,) array_like
        Grid of x (m).
    y, alpha : float or (n,) array_like
        A vector ``y`` (m) with a scalar ``alpha`` (rad, default 0) maps the plane (x, y); a
        scalar ``y`` with a vector ``alpha`` maps the plane (x, alpha).
    pdot, pddot : None, (3,) or per point (nr, nx, 3) / (N, 3) array_like
        Rate (m/s, m/s, rad/s) and acceleration (m/s^2, m/s^2, rad/s^2); None: at rest (static).
    f_ext : None, (3,) or per point array_like
        External wrench (Fx, Fy, Mz) at A (N, N, N m) on top of which the payload is computed.
    d_alpha_allow : float
        Allowable |d_alpha| for the payload (rad), default 1e-4.
    tau_max : float, (n_joints,) array_like, dict or None
        Actuator force limits (N), default 10 kN each (as :meth:`SimulationResult.max_payload`).
    check_columns, check_struts : bool
        Count a slider off its column, an active strut outside its telescopic range, as invalid
        (default on; the values are computed there all the same).
    progress : None, True or callable(done, total)
        Progress of the evaluation, see :func:`pkmflex.engine.batches.evaluate`.
    distributions : str or sequence of str, optional
        Other force distributions to map, among ``"weighted"``, ``"min-deformation"``,
        ``"min-max-force"`` (:mod:`pkmflex.forces.distributions`, limits ``tau_max``). Each adds
        ``d_alpha_<key>`` (nr, nx) rad and ``tau_<key>`` (n_joints, nr, nx) N, ``<key>`` the name
        with ``_`` for ``-``; any adds ``force_ratio`` (nr, nx), the least
        ``max_j |tau_j| / tau_max_j`` of the balancing forces, and ``infeasible`` (nr, nx) bool,
        ``force_ratio > 1``, where the constrained strategies' values are NaN. ``valid`` and
        ``reason`` are unchanged. Default none.
    weights : None, float, (n_joints,) array_like or dict
        Weights of ``"weighted"`` (1/N^2), default ``1 / tau_max^2``.
    stiffness : bool or Parameters
        True: add the principal stiffnesses of ``robot``'s stiffness model, ``k_principal``
        (3, nr, nx) N/m ascending, ``k_min`` (nr, nx) N/m, and ``k_x``, ``k_y`` (nr, nx) N/m,
        ``k_alpha`` (nr, nx) N m/rad (:func:`stiffness_fields`). A Parameters: the same with
        that parameter set (the paper's layout only), which may differ from ``robot.params`` in
        :data:`STIFFNESS_PARAMETERS` only (e.g. ``pkmflex.stiffness.realistic_parameters``:
        ball-screw drives, 1.01e8 N/m, and links of the struts' section). With the default
        rigid drives and links (inf) the actuated sliders' directions are infinitely stiff:
        ``inf`` in ``k_principal``; ``k_min`` is then the rotation's. Default False.
    stiffness_length : float, optional
        Length scale of alpha of the principal stiffnesses (m), default ``params.l0``.
    frequencies : bool
        True: add the natural frequencies of ``robot``'s elastic model
        (:meth:`~pkmflex.Manipulator.natural_frequencies`: its ``k_slider``, ``k_link``, the
        struts' springs and the consistent mass), ``hz`` (k, nr, nx) Hz ascending and
        ``lowest_hz`` (nr, nx), NaN where the elastic model is singular. Default False.

    Returns
    -------
    WorkspaceMap
        The extras in :attr:`WorkspaceMap.extra`, how they were computed in ``settings``.
    """
    if not isinstance(robot, Manipulator):
        raise TypeError(f"robot must be a Manipulator, got {type(robot).__name__}")
    allow = float(d_alpha_allow)
    if not (math.isfinite(allow) and allow > 0.0):
        raise ValueError(
            f"d_alpha_allow must be a positive finite angle (rad), got {shown(d_alpha_allow)}"
        )
    joints = robot.joints
    limits = force_distributions.tau_limits(tau_max, joints)
    strategies = _strategies(distributions)
    if not robot.is_paper_layout and isinstance(stiffness, Parameters):
        raise ValueError(
            f"stiffness= takes True for machine {robot.machine.name!r} (its own springs); "
            "a Parameters set describes the paper's layout: give the machine file's "
            "k_slider, k_link instead"
        )
    if weights is not None:
        if "weighted" not in strategies:
            raise ValueError("weights apply to distributions=('weighted', ...)")
        weights = force_distributions.per_joint("weights", weights, joints=joints)
    stiff = _stiffness_robot(robot, stiffness)
    if stiffness_length is not None and stiff is None:
        raise ValueError("stiffness_length applies to stiffness=True (or a Parameters)")
    if not isinstance(frequencies, (bool, np.bool_)):
        raise TypeError(f"frequencies must be True or False, got {shown(frequencies)}")
    P, plane, fixed, xs, rows = grid_points(x, y, alpha)
    shape = (rows.size, xs.size)
    n = P.shape[0]
    motion = {
        k: _motion(k, v, n, shape) for k, v in (("pdot", pdot), ("pddot", pddot), ("f_ext", f_ext))
    }
    model = evaluate(
        robot, "design", P, "mask", progress, check_columns=False, check_struts=False, **motion
    )
    checked = evaluate(
        robot, "design", P, "mask", check_columns=check_columns, check_struts=check_struts, **motion
    )
    values, ok = model.value, model.valid
    cond = np.full(n, np.nan)
    idx = np.flatnonzero(ok)
    if idx.size:
        cond[idx] = active_cond(robot, P[idx], values["cond"][idx])
    active = robot._active > 0
    a = np.column_stack([values["d_alpha"], values["tau"]])
    b = np.column_stack([values["d_alpha_fx"], values["tau_fx"]])
    pay, bind = np.full(n, np.nan), np.full(n, "", dtype="<U7")
    pay_m, bind_m = np.full(n, np.nan), np.full(n, "", dtype="<U7")
    if idx.size:
        pay[idx], bind[idx] = payload_limits(a[idx], b[idx], active, allow, limits, +1, joints)
        pay_m[idx], bind_m[idx] = payload_limits(a[idx], b[idx], active, allow, limits, -1, joints)
    tau = values["tau"]
    with np.errstate(invalid="ignore"):
        peak = np.where(ok, np.max(np.abs(tau[:, active]), axis=1), np.nan)

    extra, settings = {}, {}
    if strategies or stiff is not None:
        extra, settings = _extras(
            robot, P, idx, motion, n, limits, strategies, weights, stiff, stiffness_length
        )
    if frequencies:
        extra.update(_frequencies(robot, P, idx, n))
        settings["frequencies"] = {
            "k_slider [N/m]": robot.params.k_slider,
            "k_link [N/m]": robot.params.k_link,
            "coordinates": list(vibration_modes.coordinates(robot)),
        }
    if extra:
        extra = {k: v.reshape(v.shape[:-1] + shape) for k, v in extra.items()}

    def grid(v):
        return np.asarray(v).reshape(shape)

    def per_joint(v):
        return np.ascontiguousarray(np.asarray(v).T.reshape((len(joints),) + shape))

    return WorkspaceMap(
        x=xs,
        rows=rows,
        plane=plane,
        fixed=fixed,
        valid=grid(checked.valid),
        reason=grid(checked.report.code),
        model_valid=grid(ok),
        cond=grid(cond),
        d_alpha=grid(values["d_alpha"]),
        tau=per_joint(tau),
        q=per_joint(values["q"]),
        peak_tau=grid(peak),
        max_payload=grid(pay),
        binding=grid(bind),
        max_payload_minus_x=grid(pay_m),
        binding_minus_x=grid(bind_m),
        actuators=robot.actuators,
        params=robot.params,
        d_alpha_allow=allow,
        tau_max=limits,
        motion=motion,
        extra=extra,
        settings=settings,
        joints=joints,
    )


def default_axes(params, plane: str = "xy", shape=(401, 401)):
    """Default grid axes for a parameter set: x over the reach of both links
    ``[c2 - L2, c1 + L1]`` (m), y over the column ``[0, H - h]`` (m), alpha over
    ``[-pi/4, pi/4]`` (rad). ``shape`` is ``(n_x, n_rows)``. Returns ``(x, rows)``."""
    nx, nr = shape
    x = np.linspace(params.d / 2 - params.L2, params.L1 - params.d / 2, int(nx))
    if plane == "xy":
        return x, np.linspace(0.0, params.H - params.h, int(nr))
    if plane == "x-alpha":
        return x, np.linspace(-math.pi / 4, math.pi / 4, int(nr))
    raise ValueError(f"plane must be 'xy' or 'x-alpha', got {shown(plane)}")


def summary(m: WorkspaceMap) -> list:
    """A few lines describing a map in numbers (for the command line)."""
    valid, ok = m.valid, m.model_valid
    lines = [
        f"machine {','.join(m.actuators)}; plane {m.plane} at "
        + (f"alpha = {m.fixed:g} rad" if m.plane == "xy" else f"y = {m.fixed:g} m")
        + f"; grid {m.x.size} x {m.rows.size} = {m.valid.size} points",
        "points: " + ", ".join(f"{k} {v}" for k, v in m.counts.items()),
    ]
    for name, where in (("feasible (every check)", valid), ("model defined", ok)):
        if not where.any():
            lines.append(f"{name}: no point")
            continue
        pay = m.max_payload[where]
        lines.append(
            f"{name}: cond(J_a) {np.nanmin(m.cond[where]):.4g} to {np.nanmax(m.cond[where]):.4g}; "
            f"|d_alpha| up to {np.nanmax(np.abs(m.d_alpha[where])) * 1e6:.4g} urad; peak |tau| "
            f"up to {np.nanmax(m.peak_tau[where]):.6g} N; max payload +X "
            f"{np.nanmin(pay):.6g} to {np.nanmax(pay):.6g} N"
        )
    ex = m.extra
    if valid.any():
        for s in m.settings.get("distributions", ()):
            key = f"d_alpha_{s.replace('-', '_')}"
            v = np.abs(ex[key][valid])
            lines.append(
                f"feasible, {s} forces: |d_alpha| up to {np.nanmax(v) * 1e6:.4g} urad"
                if np.isfinite(v).any()
                else f"feasible, {s} forces: no point within tau_max"
            )
        if "force_ratio" in ex:
            r = ex["force_ratio"][valid]
            lines.append(
                f"feasible: least max |tau_j| / tau_max_j {np.nanmin(r):.4g} to "
                f"{np.nanmax(r):.4g}; {int(ex['infeasible'][valid].sum())} points with no "
                "distribution within tau_max"
            )
        if "lowest_hz" in ex:
            f = ex["lowest_hz"][valid]
            lines.append(
                f"feasible: lowest natural frequency {np.nanmin(f):.4g} to {np.nanmax(f):.4g} "
                f"Hz ({ex['hz'].shape[0]} mode(s))"
            )
        if "k_min" in ex:
            st = m.settings["stiffness"]
            rigid = st["rigid chains"]
            lines.append(
                f"feasible: softest principal stiffness {np.nanmin(ex['k_min'][valid]):.4g} to "
                f"{np.nanmax(ex['k_min'][valid]):.4g} N/m, rotational "
                f"{np.nanmin(ex['k_alpha'][valid]):.4g} to {np.nanmax(ex['k_alpha'][valid]):.4g}"
                f" N m/rad (k_slider {st['k_slider [N/m]']:.3g}, k_link {st['k_link [N/m]']:.3g}"
                " N/m"
                + (f"; rigid chains {','.join(rigid)}: infinitely stiff" if rigid else "")
                + ")"
            )
    return lines


def write(
    m: WorkspaceMap, out_dir, formats=("npz",), figures: bool = True, prefix: str = "ws"
) -> list:
    """Write a map into ``out_dir``: ``<prefix>.npz`` and/or ``<prefix>.parquet``, and the
    heatmaps ``<prefix>_<map>.png`` (:func:`pkmflex.plots.design_figures.workspace_figures`);
    returns the paths written."""
    from pathlib import Path

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for fmt in formats:
        if fmt == "npz":
            m.to_npz(out / f"{prefix}.npz")
            written.append(out / f"{prefix}.npz")
        elif fmt == "parquet":
            m.to_parquet(out / f"{prefix}.parquet")
            written.append(out / f"{prefix}.parquet")
        else:
            raise ValueError(f"format must be 'npz' or 'parquet', got {shown(fmt)}")
    if figures:
        written += workspace_figures(m, out, prefix)
    return written
