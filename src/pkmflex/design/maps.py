"""The workspace map: one machine over a grid of poses, as arrays with their units, and its
files.

A :class:`WorkspaceMap` holds 2-D arrays laid out as ``np.meshgrid(x, rows)``, shape
``(len(rows), len(x))``, where ``rows`` is ``y`` or ``alpha``: the reason code of every point,
the values wherever the model is defined and, on request, the extras (other force
distributions, the stiffness); :func:`pkmflex.design.workspace.workspace_map` computes it. It
writes itself as flat named columns (:meth:`WorkspaceMap.columns`), into a ``.npz`` file or a
Parquet table, with its :meth:`WorkspaceMap.metadata` (machine, plane, limits, motion,
parameters and :data:`UNITS`).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from ..engine import optional, poses
from ..model.machine import JOINTS, N_JOINTS
from ..model.results import summary_repr
from ..model.study import STUDY

#: Units of every array of a :class:`WorkspaceMap` (also written into its files).
UNITS = {
    "x": "m",
    "y": "m",
    "alpha": "rad",
    "valid": "-",
    "model_valid": "-",
    "reason": "-",
    "cond": "-",
    "d_alpha": "rad",
    "max_payload": "N",
    "binding": "-",
    "max_payload_minus_x": "N",
    "binding_minus_x": "-",
    "tau": "N",
    "q": "m",
    "peak_tau": "N",
    # the extras (distributions=, stiffness=)
    **{f"d_alpha_{k}": "rad" for k in ("weighted", "min_deformation", "min_max_force")},
    **{f"tau_{k}": "N" for k in ("weighted", "min_deformation", "min_max_force")},
    "force_ratio": "-",
    "infeasible": "-",
    "k_principal": "N/m",
    "k_min": "N/m",
    "k_x": "N/m",
    "k_y": "N/m",
    "k_alpha": "N m/rad",
    "hz": "Hz",
    "lowest_hz": "Hz",
}

#: The model's own failures: where these codes stand, the map has no values (NaN).
MODEL_FAILURES = (
    poses.NONFINITE,
    poses.ALPHA_RANGE,
    poses.UNREACHABLE,
    poses.ZERO_STRUT,
    poses.SINGULAR,
    poses.BAD_RESULT,
)


@dataclass(frozen=True)
class WorkspaceMap:
    """One machine over a grid of poses; every 2-D array has shape ``(len(rows), len(x))``.

    Attributes
    ----------
    x : (nx,) float
        Grid of x (m), the columns.
    rows : (nr,) float
        Grid of the second coordinate, the rows: y (m) for ``plane == "xy"``, alpha (rad) for
        ``plane == "x-alpha"``.
    plane : {"xy", "x-alpha"}
    fixed : float
        The coordinate held fixed: alpha (rad) in the plane xy, y (m) in the plane x-alpha.
    valid : (nr, nx) bool
        Every check passes (the feasible workspace).
    reason : (nr, nx) int8
        Reason code of every point (:data:`pkmflex.REASONS`; 0 = valid), with every check on.
    model_valid : (nr, nx) bool
        The model is defined: reachable, no zero-length strut, ``cond(J_a) <= cond_max``, finite.
        Values are given here, NaN elsewhere.
    cond : (nr, nx) float
        2-norm condition number of the active Jacobian ``J_a``.
    d_alpha : (nr, nx) float
        Angular deformation (rad) under the minimum-norm forces, for the given motion and load.
    tau : (5, nr, nx) float
        Minimum-norm actuator forces (N), joint order, 0 for an inactive actuator.
    q : (5, nr, nx) float
        Joint coordinates q1, q2, l1, l2, l3 (m).
    peak_tau : (nr, nx) float
        Largest |tau_j| over the active actuators (N).
    max_payload, max_payload_minus_x : (nr, nx) float
        Largest additional force Fx >= 0 at A along +X (along -X) within ``|d_alpha| <=
        d_alpha_allow`` and ``|tau_j| <= tau_max_j`` (N); 0 where a limit is already exceeded,
        inf where no limit depends on the force (MODEL.md, maximum payload).
    binding, binding_minus_x : (nr, nx) str
        The limit that binds: ``"d_alpha"``, an actuator name, ``"none"``, or ``""`` where the
        model is not defined.
    actuators : tuple of str
    params : Parameters
    d_alpha_allow : float
        Allowable |d_alpha| (rad).
    tau_max : (n_joints,) float
        Force limits (N), joint order.
    motion : dict
        ``{"pdot": (3,), "pddot": (3,), "f_ext": (3,)}`` when the motion is uniform over the
        grid, else the per-point arrays (N, 3).
    extra : dict of str to array
        The fields asked for with ``distributions=`` and ``stiffness=`` (see
        :func:`~pkmflex.design.workspace.workspace_map`), NaN where the model is not defined;
        each is also an attribute (``m.d_alpha_min_deformation``). Units in :data:`UNITS`.
    settings : dict
        How the extras were computed (the distributions, weights, the stiffness model's
        ``k_slider``, ``k_link``, length scale and rigid chains); written into the metadata.
    """

    __repr__ = summary_repr

    x: np.ndarray
    rows: np.ndarray
    plane: str
    fixed: float
    valid: np.ndarray
    reason: np.ndarray
    model_valid: np.ndarray
    cond: np.ndarray
    d_alpha: np.ndarray
    tau: np.ndarray
    q: np.ndarray
    peak_tau: np.ndarray
    max_payload: np.ndarray
    binding: np.ndarray
    max_payload_minus_x: np.ndarray
    binding_minus_x: np.ndarray
    actuators: tuple
    params: object = field(repr=False)
    d_alpha_allow: float = STUDY.d_alpha_allow
    tau_max: np.ndarray = field(default_factory=lambda: np.full(N_JOINTS, STUDY.tau_max))
    motion: dict = field(default_factory=dict, repr=False)
    extra: dict = field(default_factory=dict, repr=False)
    settings: dict = field(default_factory=dict, repr=False)
    joints: tuple = JOINTS

    def __getattr__(self, name):
        # only reached when the normal lookup fails: the extras as attributes
        if not name.startswith("_"):
            extra = self.__dict__.get("extra", {})
            if name in extra:
                return extra[name]
        raise AttributeError(
            f"{type(self).__name__!r} has no attribute {name!r}"
            + ("" if name.startswith("_") else "; extras of this map: " + str(list(self.extra)))
        )

    @property
    def shape(self) -> tuple:
        return self.valid.shape

    @property
    def row_name(self) -> str:
        """``"y"`` or ``"alpha"``."""
        return "y" if self.plane == "xy" else "alpha"

    @property
    def y(self):
        """y (m): the rows (plane xy) or the fixed value (plane x-alpha)."""
        return self.rows if self.plane == "xy" else self.fixed

    @property
    def alpha(self):
        """alpha (rad): the fixed value (plane xy) or the rows (plane x-alpha)."""
        return self.fixed if self.plane == "xy" else self.rows

    @property
    def reasons(self) -> np.ndarray:
        """(nr, nx) str: the reason name of every point."""
        return np.asarray(poses.REASONS)[self.reason]

    @property
    def counts(self) -> dict:
        """Number of points per reason, for the reasons that occur (``"valid"`` included)."""
        hist = np.bincount(self.reason.ravel(), minlength=len(poses.REASONS))
        return {poses.REASONS[r]: int(hist[r]) for r in range(len(hist)) if hist[r]}

    @property
    def reachable(self) -> np.ndarray:
        """(nr, nx) bool: both links reach A (the reachable workspace)."""
        return ~np.isin(self.reason, (poses.UNREACHABLE, poses.NONFINITE, poses.ALPHA_RANGE))

    def columns(self) -> dict:
        """The map as flat named columns, one entry per grid point (row-major), with units."""
        X, R = np.meshgrid(self.x, self.rows)
        other = np.full(X.size, self.fixed)
        cols = {"x [m]": X.ravel()}
        if self.plane == "xy":
            cols["y [m]"], cols["alpha [rad]"] = R.ravel(), other
        else:
            cols["y [m]"], cols["alpha [rad]"] = other, R.ravel()
        cols["valid"] = self.valid.ravel()
        cols["model_valid"] = self.model_valid.ravel()
        cols["reason"] = self.reasons.ravel()
        cols["cond [-]"] = self.cond.ravel()
        cols["d_alpha [rad]"] = self.d_alpha.ravel()
        for j, name in enumerate(self.joints):
            cols[f"tau_{name} [N]"] = self.tau[j].ravel()
        for j, name in enumerate(self.joints):
            cols[f"{name} [m]"] = self.q[j].ravel()
        cols["peak_tau [N]"] = self.peak_tau.ravel()
        cols["max_payload [N]"] = self.max_payload.ravel()
        cols["binding"] = self.binding.ravel()
        cols["max_payload_minus_x [N]"] = self.max_payload_minus_x.ravel()
        cols["binding_minus_x"] = self.binding_minus_x.ravel()
        for name, v in self.extra.items():
            unit = UNITS[name]
            suffix = "" if unit == "-" else f" [{unit}]"
            if v.ndim == 2:
                cols[name + suffix] = v.ravel()
            else:  # per joint (tau_*) or per principal direction (k_principal)
                labels = (
                    self.joints
                    if v.shape[0] == len(self.joints)
                    else tuple(str(i + 1) for i in range(v.shape[0]))
                )
                for j, label in enumerate(labels):
                    cols[f"{name}_{label}{suffix}"] = v[j].ravel()
        return cols

    def metadata(self) -> dict:
        """What the map is of: machine, plane, limits, motion, parameters and units."""
        motion = {
            k: np.asarray(v).tolist() if np.asarray(v).size <= 3 else "per point"
            for k, v in self.motion.items()
        }
        return {
            "actuators": list(self.actuators),
            "plane": self.plane,
            "fixed": {"alpha [rad]" if self.plane == "xy" else "y [m]": self.fixed},
            "d_alpha_allow [rad]": self.d_alpha_allow,
            "tau_max [N]": np.asarray(self.tau_max).tolist(),
            "motion": motion,
            **({"extras": dict(self.settings)} if self.settings else {}),
            "reasons": list(poses.REASONS),
            "units": UNITS,
            "parameters": self.params.as_dict(),
        }

    def to_npz(self, path) -> None:
        """Write every array and ``metadata`` (JSON, with the units) to a ``.npz`` file."""
        arrays = {
            name: getattr(self, name)
            for name in (
                "x",
                "rows",
                "valid",
                "reason",
                "model_valid",
                "cond",
                "d_alpha",
                "tau",
                "q",
                "peak_tau",
                "max_payload",
                "max_payload_minus_x",
            )
        }
        arrays.update(self.extra)
        arrays["binding"] = self.binding.astype(str)
        arrays["binding_minus_x"] = self.binding_minus_x.astype(str)
        arrays["metadata"] = np.array(json.dumps(self.metadata()))
        np.savez_compressed(path, **arrays)

    def to_parquet(self, path) -> None:
        """Write :meth:`columns` as a Parquet table (units in the names and in the schema
        metadata). Needs pandas and pyarrow: ``pip install pkmflex[sweep]``."""
        pa = optional.require("pyarrow", "Parquet output", extra="sweep")
        pq = optional.require("pyarrow.parquet", "Parquet output", extra="sweep")
        table = pa.table(self.columns())
        meta = dict(table.schema.metadata or {})
        meta[b"pkmflex"] = json.dumps(self.metadata()).encode()
        pq.write_table(table.replace_schema_metadata(meta), path)
