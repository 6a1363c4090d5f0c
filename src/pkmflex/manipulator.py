"""The manipulator: a parameter set, a choice of actuators, and the compiled dynamics.

Arrays in and out: a pose ``p = (x, y, alpha)`` (m, m, rad) is ``(3,)`` for one sample or
``(N, 3)`` for a batch, and so are ``pdot`` (m/s, m/s, rad/s), ``pddot`` (m/s^2, m/s^2,
rad/s^2) and the external wrench ``f_ext = (Fx, Fy, Mz)`` at A (N, N, N m). Outputs follow
the batch shape of ``p``. Joint order is ``(q1, q2, l1, l2, l3)`` everywhere.
"""
from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from . import kernels, validation
from .parameters import Parameters

JOINTS = ("q1", "q2", "l1", "l2", "l3")

#: The paper's cases (MODEL.md): non-redundant, one and two additional branches.
PAPER_CASES = {
    "none": ("q1", "q2", "l2"),
    "one": ("q1", "q2", "l1", "l2"),
    "two": ("q1", "q2", "l1", "l2", "l3"),
}

_STRUT_FIELDS = {i: (f"m3{i}", f"m4{i}", f"I3{i}", f"I4{i}") for i in (1, 2, 3)}


@dataclass(frozen=True)
class InverseKinematics:
    """Inverse kinematics of a pose (Eqs. 1-8).

    q : (..., 5) joint coordinates (q1, q2, l1, l2, l3) (m)
    beta : (..., 2) link angles beta_1, beta_2 from the vertical (rad)
    phi : (..., 3) strut angles phi_1..phi_3 from the vertical (rad)
    """
    q: np.ndarray
    beta: np.ndarray
    phi: np.ndarray


@dataclass(frozen=True)
class Deformation:
    """Flexible deformation along a batch (Eqs. 44-49).

    d_alpha : (...,) angular deformation of the platform about A (rad)
    u : (..., 3) axial deformations of struts 1-3 (m; 0 for an absent strut)
    u_joint : (..., 3) deformations of the slider-strut joints (m)
    U : (..., 3) compatibility, d l_i / d alpha at fixed A (m/rad)
    tau : (..., 5) actuator forces used (N)
    """
    d_alpha: np.ndarray
    u: np.ndarray
    u_joint: np.ndarray
    U: np.ndarray
    tau: np.ndarray


class Manipulator:
    """The planar 3-DOF manipulator with a chosen set of actuators.

    Parameters
    ----------
    params : Parameters
        Geometry, inertia and stiffness (default: :meth:`Parameters.paper`).
    actuators : sequence of str
        Active actuators among ``("q1", "q2", "l1", "l2", "l3")``; the active Jacobian must have
        rank 3. Sliders and links are always present (an unactuated slider is passive); a strut
        that is not actuated is absent from the model.
    cond_max : float
        Threshold on cond(J_a) above which a pose is refused as singular (default 1e8);
        ``np.inf`` turns the check off.
    check_columns : bool
        Also refuse poses that drive a slider off its column (``q_i`` outside ``[0, H - h]``).

    Notes
    -----
    Every method checks its inputs in one place (:mod:`pkmflex.validation`): shapes and
    finiteness, reachability of both links, strut lengths > 0, optionally the sliders on their
    columns, and, where the active Jacobian is inverted (:meth:`actuator_forces`,
    :meth:`deformation`), its conditioning. The kinematic and dynamic quantities (``q``, ``J``,
    ``Q``, ``M``, ``C``, ``G``) are well defined at a singular ``J_a``, so those methods do not
    refuse it; :meth:`check_poses` reports every check. By default the first bad sample raises
    :class:`~pkmflex.InvalidSampleError`; with ``on_invalid="mask"`` a method returns a
    :class:`~pkmflex.validation.Masked` result instead: the usual value with NaN at the bad
    samples, plus a :class:`~pkmflex.validation.PoseReport` (``valid``, reason codes, counts).
    """

    def __init__(self, params: Parameters | None = None, actuators=PAPER_CASES["two"],
                 cond_max: float = validation.COND_MAX, check_columns: bool = False):
        kernels.require_current()
        params = Parameters.paper() if params is None else params
        if not isinstance(params, Parameters):
            raise TypeError(f"params must be a Parameters, got {type(params).__name__}")
        if isinstance(actuators, str):
            actuators = (actuators,)
        acts = tuple(actuators)
        unknown = [a for a in acts if a not in JOINTS]
        if unknown:
            raise ValueError(f"unknown actuator(s) {unknown}; choose among {JOINTS}")
        if len(set(acts)) != len(acts):
            raise ValueError(f"actuators listed twice: {acts}")
        if len(acts) < 3:
            raise ValueError(f"at least 3 actuators are needed for 3 DOF, got {acts}")
        try:
            cond_max = float(cond_max)
        except (TypeError, ValueError):
            raise TypeError(f"cond_max must be a number > 1, got {cond_max!r}") from None
        if not cond_max > 1:
            raise ValueError(f"cond_max must be a number > 1 (or inf), got {cond_max}")
        if not isinstance(check_columns, (bool, np.bool_)):
            raise TypeError(f"check_columns must be True or False, got {check_columns!r}")
        self._check_columns = bool(check_columns)
        self._params = params
        params.warn_findings()
        self._actuators = tuple(j for j in JOINTS if j in acts)
        self._cond_max = cond_max
        self._active = np.array([1.0 if j in acts else 0.0 for j in JOINTS])
        present = dict(params.as_dict())
        for i in (1, 2, 3):
            if self._active[1 + i] == 0.0:
                for f in _STRUT_FIELDS[i]:
                    present[f] = 0.0        # an absent strut carries no inertia or weight
        self._theta = np.array([present[n] for n in params.as_dict()], dtype=np.float64)

    @classmethod
    def paper_case(cls, case: str, params: Parameters | None = None, **kw) -> "Manipulator":
        """The paper's machines: ``"none"`` (q1, q2, l2), ``"one"`` (+ l1), ``"two"`` (+ l1, l3)."""
        if case not in PAPER_CASES:
            raise ValueError(f"unknown case {case!r}; choose among {tuple(PAPER_CASES)}")
        return cls(params, actuators=PAPER_CASES[case], **kw)

    def __repr__(self):
        return f"Manipulator(actuators={self._actuators})"

    # read-only: the kernels' parameter vector is built from these once, in __init__
    @property
    def params(self) -> Parameters:
        """The parameter set."""
        return self._params

    @property
    def actuators(self) -> tuple:
        """Active actuators, in joint order."""
        return self._actuators

    @property
    def active(self) -> np.ndarray:
        """Activity weights (5,), 1.0 for an active actuator, joint order (a copy)."""
        return self._active.copy()

    @property
    def cond_max(self) -> float:
        return self._cond_max

    @property
    def check_columns(self) -> bool:
        return self._check_columns

    @property
    def theta(self) -> np.ndarray:
        """Parameter vector passed to the kernels, absent struts' inertia set to zero (36,)."""
        return self._theta.copy()

    # -- checks -----------------------------------------------------------------------------
    def _prepare(self, on_invalid, p, **rates):
        """Parse the inputs, run the inverse kinematics and the pre-kernel checks."""
        mask = validation.on_invalid_mode(on_invalid)
        P, single = validation.as_batch("p", p, finite=False)
        n = P.shape[1]
        R = {}
        for name, value in rates.items():
            if value is None and name == "f_ext":     # omitted: no external wrench
                R[name] = np.zeros((3, n))
                continue
            a, _ = validation.as_batch(name, value, finite=False)
            R[name] = validation.match_batch(name, a, n)
        code = validation.nonfinite_codes(P, *R.values())
        validation.reach_codes(self._params, P, code)
        q = np.empty((5, n))
        bsc = np.empty((4, n))
        psc = np.empty((6, n))
        kernels.inverse_kinematics(P, self._theta, q, bsc, psc)
        validation.joint_codes(self._params, q, code, self._check_columns, bsc)
        return _Batch(P, single, R, q, bsc, psc, code, mask)

    def _jacobian_at(self, P, idx):
        J = np.empty((15, idx.size))
        kernels.jacobian(np.ascontiguousarray(P[:, idx]), self._theta, J)
        return J

    def _finish(self, b, what, *outputs, conds=None):
        """Check the outputs; raise for the first bad sample, or NaN-fill and report (mask)."""
        validation.result_codes(b.code, *outputs)
        i = validation.first_invalid(b.code)
        message = None
        if i is not None:
            if b.code[i] == validation.NONFINITE:
                inputs = {"p": b.P, **b.R}
                name = next(k for k, a in inputs.items() if not np.isfinite(a[:, i]).all())
                reason = "non-finite input"
                message = f"{name} is not finite at sample {i}: {inputs[name][:, i].tolist()}"
            else:
                reason = validation.describe(self._params, b.P, i, b.code, b.q, conds,
                                             self._cond_max, what)
                message = validation.invalid_message(b.P, i, reason)
            if not b.mask:
                raise validation.InvalidSampleError(message, index=i, reason=reason)
            validation.mask_columns(b.code, *outputs)
        return validation.report(b.code, message) if b.mask else None

    @staticmethod
    def _wrap(value, rep):
        return value if rep is None else validation.Masked(value, rep)

    def check_poses(self, p, check_columns: bool | None = None) -> validation.PoseReport:
        """Every pose check, singularity included, without raising.

        Parameters
        ----------
        p : (3,) or (N, 3) array_like
            Pose(s) (m, m, rad); NaN or inf samples are reported, not refused.
        check_columns : bool, optional
            Also check the sliders on their columns (default: the manipulator's setting).

        Returns
        -------
        PoseReport
            ``valid`` (N,) bool, ``code`` (N,) reason codes, ``counts`` per reason and the
            message for the first invalid sample.
        """
        P, _ = validation.as_batch("p", p, finite=False)
        n = P.shape[1]
        code = validation.nonfinite_codes(P)
        validation.reach_codes(self._params, P, code)
        q, bsc, psc = np.empty((5, n)), np.empty((4, n)), np.empty((6, n))
        kernels.inverse_kinematics(P, self._theta, q, bsc, psc)
        columns = self._check_columns if check_columns is None else bool(check_columns)
        validation.joint_codes(self._params, q, code, columns, bsc)
        J = np.empty((15, n))
        kernels.jacobian(P, self._theta, J)
        with np.errstate(all="ignore"):
            est = validation.active_cond_estimate(J, self._active)
        _, conds = validation.singular_codes(est, lambda idx: J[:, idx], self._active,
                                             self._cond_max, code)
        validation.result_codes(code, q, J)
        i = validation.first_invalid(code)
        message = None
        if i is not None:
            reason = validation.describe(self._params, P, i, code, q, conds, self._cond_max, "J")
            message = validation.invalid_message(P, i, reason)
        return validation.report(code, message)

    @staticmethod
    def _out(a, single, shape):
        """(k, N) kernel output -> (N, *shape) or (*shape,) for a single sample."""
        r = np.ascontiguousarray(a.T).reshape((a.shape[1],) + shape)
        return r[0] if single else r

    # -- kinematics -------------------------------------------------------------------------
    def _inverse_kinematics(self, p, on_invalid: str = "raise") -> InverseKinematics:
        """One chunk of :meth:`inverse_kinematics`."""
        b = self._prepare(on_invalid, p)
        rep = self._finish(b, "q", b.q, b.bsc, b.psc)
        with np.errstate(invalid="ignore"):
            beta = np.arctan2(b.bsc[0::2], b.bsc[1::2])
            phi = np.arctan2(b.psc[0::2], b.psc[1::2])
        ik = InverseKinematics(self._out(b.q, b.single, (5,)), self._out(beta, b.single, (2,)),
                               self._out(phi, b.single, (3,)))
        return self._wrap(ik, rep)

    def _jacobian(self, p, on_invalid: str = "raise") -> np.ndarray:
        """One chunk of :meth:`jacobian`."""
        b = self._prepare(on_invalid, p)
        J = np.empty((15, b.n))
        kernels.jacobian(b.P, self._theta, J)
        rep = self._finish(b, "J", J)
        return self._wrap(self._out(J, b.single, (5, 3)), rep)

    # -- dynamics ---------------------------------------------------------------------------
    def _generalized_forces(self, p, pdot, pddot, on_invalid: str = "raise") -> np.ndarray:
        """One chunk of :meth:`generalized_forces`."""
        b = self._prepare(on_invalid, p, pdot=pdot, pddot=pddot)
        Q = np.empty((3, b.n))
        kernels.generalized_forces(b.P, b.R["pdot"], b.R["pddot"], self._theta, Q)
        rep = self._finish(b, "Q", Q)
        return self._wrap(self._out(Q, b.single, (3,)), rep)

    def _mass_matrix(self, p, on_invalid: str = "raise") -> np.ndarray:
        """One chunk of :meth:`mass_matrix`."""
        b = self._prepare(on_invalid, p)
        M = np.empty((9, b.n))
        kernels.mass_matrix(b.P, self._theta, M)
        rep = self._finish(b, "M", M)
        return self._wrap(self._out(M, b.single, (3, 3)), rep)

    def _bias_forces(self, p, pdot, on_invalid: str = "raise") -> np.ndarray:
        """One chunk of :meth:`bias_forces`."""
        b = self._prepare(on_invalid, p, pdot=pdot)
        C = np.empty((3, b.n))
        kernels.bias_forces(b.P, b.R["pdot"], self._theta, C)
        rep = self._finish(b, "C", C)
        return self._wrap(self._out(C, b.single, (3,)), rep)

    def _gravity_forces(self, p, on_invalid: str = "raise") -> np.ndarray:
        """One chunk of :meth:`gravity_forces`."""
        b = self._prepare(on_invalid, p)
        G = np.empty((3, b.n))
        kernels.gravity_forces(b.P, self._theta, G)
        rep = self._finish(b, "G", G)
        return self._wrap(self._out(G, b.single, (3,)), rep)

    def _chain(self, on_invalid, p, pdot, pddot, f_ext, deformation=False):
        """Min-norm forces and d_alpha (and with ``deformation`` u, u_joint, U) for a batch in
        one kernel pass, the singularity check, and the batch context."""
        b = self._prepare(on_invalid, p, pdot=pdot, pddot=pddot, f_ext=f_ext)
        out = {"tau": np.empty((5, b.n))}
        if deformation:
            out.update(u=np.empty((3, b.n)), u_joint=np.empty((3, b.n)), U=np.empty((3, b.n)))
        out.update(d_alpha=np.empty((1, b.n)), cond=np.empty((1, b.n)))
        kernel = kernels.deformation_chain if deformation else kernels.full_chain
        kernel(b.P, b.R["pdot"], b.R["pddot"], b.R["f_ext"], self._theta, self._active,
               *out.values())
        # the kernel writes condF(J_a^T J_a) >= cond2(J_a)^2, so its square root bounds
        # cond2(J_a) from above: only the samples it flags are confirmed exactly
        with np.errstate(invalid="ignore"):
            est = np.sqrt(out.pop("cond")[0])
        _, conds = validation.singular_codes(est, lambda idx: self._jacobian_at(b.P, idx),
                                             self._active, self._cond_max, b.code)
        out["tau"] += 0.0                   # inactive actuators: -0.0 -> 0.0
        return b, out, conds

    def _actuator_forces(self, p, pdot, pddot, f_ext=None, on_invalid: str = "raise") -> np.ndarray:
        """One chunk of :meth:`actuator_forces`."""
        b, out, conds = self._chain(on_invalid, p, pdot, pddot, f_ext)
        rep = self._finish(b, "tau", *out.values(), conds=conds)
        return self._wrap(self._out(out["tau"], b.single, (5,)), rep)

    # -- deformation ------------------------------------------------------------------------
    def _deformation(self, p, pdot, pddot, f_ext=None, on_invalid: str = "raise") -> Deformation:
        """One chunk of :meth:`deformation`."""
        b, out, conds = self._chain(on_invalid, p, pdot, pddot, f_ext, deformation=True)
        rep = self._finish(b, "deformation", *out.values(), conds=conds)
        d = Deformation(self._out(out["d_alpha"], b.single, ()),
                        self._out(out["u"], b.single, (3,)),
                        self._out(out["u_joint"], b.single, (3,)),
                        self._out(out["U"], b.single, (3,)),
                        self._out(out["tau"], b.single, (5,)))
        return self._wrap(d, rep)


    # -- public methods: the implementations above, over chunks of CHUNK samples ---------------
    def inverse_kinematics(self, p, on_invalid: str = "raise") -> InverseKinematics:
        """Joint coordinates and angles of pose(s) ``p`` (Eqs. 1-8).

        Returns ``InverseKinematics(q (..., 5) m, beta (..., 2) rad, phi (..., 3) rad)``;
        ``on_invalid="mask"`` returns ``Masked(InverseKinematics, PoseReport)`` instead.
        """
        return self._chunked(self._inverse_kinematics, on_invalid, p)

    def jacobian(self, p, on_invalid: str = "raise") -> np.ndarray:
        """Jacobian ``J`` (..., 5, 3) with qdot = J pdot, rows (q1, q2, l1, l2, l3) (Eq. 15)."""
        return self._chunked(self._jacobian, on_invalid, p)

    def generalized_forces(self, p, pdot, pddot, on_invalid: str = "raise") -> np.ndarray:
        """Generalized force ``Q`` (..., 3) (N, N, N m), with J_a^T tau_a = Q - Q_ext (Eq. 43)."""
        return self._chunked(self._generalized_forces, on_invalid, p, pdot, pddot)

    def mass_matrix(self, p, on_invalid: str = "raise") -> np.ndarray:
        """Mass matrix ``M(p)`` (..., 3, 3) of Q = M pddot + C + G (kg, kg m, kg m^2)."""
        return self._chunked(self._mass_matrix, on_invalid, p)

    def bias_forces(self, p, pdot, on_invalid: str = "raise") -> np.ndarray:
        """Velocity-product forces ``C(p, pdot)`` (..., 3) (N, N, N m)."""
        return self._chunked(self._bias_forces, on_invalid, p, pdot)

    def gravity_forces(self, p, on_invalid: str = "raise") -> np.ndarray:
        """Gravity forces ``G(p)`` (..., 3) (N, N, N m)."""
        return self._chunked(self._gravity_forces, on_invalid, p)

    def actuator_forces(self, p, pdot, pddot, f_ext=None, on_invalid: str = "raise") -> np.ndarray:
        """Minimum-norm actuator forces ``tau`` (..., 5) (N), 0 for inactive actuators.

        Solves J_a^T tau_a = Q - Q_ext with the least 2-norm tau_a; ``f_ext`` = (Fx, Fy, Mz)
        at A, ``(3,)`` or ``(N, 3)``. A singular active Jacobian (cond(J_a) > ``cond_max``)
        is refused. ``on_invalid="mask"`` returns ``Masked(tau, PoseReport)`` instead.
        """
        return self._chunked(self._actuator_forces, on_invalid, p, pdot, pddot, f_ext)

    def deformation(self, p, pdot, pddot, f_ext=None, on_invalid: str = "raise") -> Deformation:
        """Strut, joint and platform deformation under the minimum-norm forces (Eqs. 44-49).

        Returns ``Deformation(d_alpha (...,) rad, u (..., 3) m, u_joint (..., 3) m,
        U (..., 3) m/rad, tau (..., 5) N)``; ``on_invalid="mask"`` returns
        ``Masked(Deformation, PoseReport)`` instead.
        """
        return self._chunked(self._deformation, on_invalid, p, pdot, pddot, f_ext)

    def _chunked(self, impl, on_invalid, p, *others):
        """Run ``impl`` over chunks of at most :data:`CHUNK` samples and join the results.

        Keeps the working memory bounded (the outputs aside) for any batch size; an error
        names the sample's index in the whole batch.
        """
        validation.on_invalid_mode(on_invalid)
        names = _RATE_NAMES[:len(others)]
        try:
            pa = np.asarray(p)
        except Exception:            # not an array: the implementation says why
            pa = None
        if pa is None or pa.ndim != 2 or pa.shape[0] <= CHUNK:
            return impl(p, *others, on_invalid=on_invalid)
        n = pa.shape[0]
        for name, o in zip(names, others):
            if o is not None and np.ndim(o) == 2 and np.shape(o)[0] not in (1, n):
                raise ValueError(f"{name} has {np.shape(o)[0]} samples, p has {n}")
        sliced = [o is not None and np.ndim(o) == 2 and np.shape(o)[0] == n for o in others]
        others = [np.asarray(o) if cut else o for o, cut in zip(others, sliced)]
        result = None
        for start in range(0, n, CHUNK):
            stop = min(n, start + CHUNK)
            args = [o[start:stop] if cut else o for o, cut in zip(others, sliced)]
            try:
                part = impl(pa[start:stop], *args, on_invalid=on_invalid)
            except validation.InvalidSampleError as err:
                raise err.shifted(start) from None
            if result is None:
                result = _Joined(part, n)
            result.put(part, start)
        return result.value()


#: Names of the arguments after ``p``, in the order the methods take them.
_RATE_NAMES = ("pdot", "pddot", "f_ext")

#: Samples per chunk of the public methods: about 20 MB of working memory, small enough that
#: the allocator reuses its blocks instead of mapping fresh pages for every chunk (about 30 %
#: faster than 2^18 samples).
CHUNK = 1 << 16


class _Joined:
    """The result of a whole batch, filled chunk by chunk (each chunk result is then freed).

    Holds arrays, result dataclasses of arrays, or ``Masked(value, report)``.
    """

    def __init__(self, part, n):
        self.masked = isinstance(part, validation.Masked)
        value = part.value if self.masked else part
        self.kind = type(value)
        if isinstance(value, np.ndarray):
            self.arrays = {None: np.empty((n,) + value.shape[1:], dtype=value.dtype)}
        else:
            self.arrays = {f.name: np.empty((n,) + getattr(value, f.name).shape[1:])
                           for f in fields(value)}
        self.code = np.empty(n, dtype=np.int8) if self.masked else None
        self.first = None

    def put(self, part, start):
        value = part.value if self.masked else part
        for name, out in self.arrays.items():
            piece = value if name is None else getattr(value, name)
            out[start:start + piece.shape[0]] = piece
        if self.masked:
            code = part.report.code
            self.code[start:start + code.size] = code
            if self.first is None and part.report.first is not None:
                i = int(np.flatnonzero(code != validation.VALID)[0])
                self.first = validation.renumbered(part.report.first, i, start)

    def value(self):
        if None in self.arrays:
            value = self.arrays[None]
        else:
            value = self.kind(**self.arrays)
        if self.masked:
            return validation.Masked(value, validation.report(self.code, self.first))
        return value


@dataclass
class _Batch:
    """A parsed batch: poses (3, N), rates by name, inverse kinematics and reason codes."""
    P: np.ndarray
    single: bool
    R: dict
    q: np.ndarray
    bsc: np.ndarray
    psc: np.ndarray
    code: np.ndarray
    mask: bool

    @property
    def n(self) -> int:
        return self.P.shape[1]
