"""The manipulator: a parameter set, a choice of actuators, and the compiled dynamics.

Arrays in and out: a pose ``p = (x, y, alpha)`` (m, m, rad) is ``(3,)`` for one sample or
``(N, 3)`` for a batch, and so are ``pdot`` (m/s, m/s, rad/s), ``pddot`` (m/s^2, m/s^2,
rad/s^2) and the external wrench ``f_ext = (Fx, Fy, Mz)`` at A (N, N, N m). Outputs follow
the batch shape of ``p``. Joint order is ``(q1, q2, l1, l2, l3)`` everywhere.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..engine import consistency, kernels, poses, quantities
from ..engine.batches import evaluate
from ..engine.kernels import family_theta as family_theta  # the family's theta, by name
from ..forces import chains, distributions
from ..model.errors import shown
from ..model.machine import JOINTS as JOINTS  # the paper's joint order, as before the family
from ..model.machine import N_SLIDERS, N_STRUTS
from ..model.machines import Machine, MachineParameters, load_machine
from ..model.parameters import PARAMETER_NAMES, Parameters
from ..model.results import (
    Deflection,
    Deformation,
    InverseKinematics,
    Modes,
    PrincipalStiffness,
)
from ..model.study import PAPER_CASES
from ..stiffness import springs as stiffness_model
from ..vibration import modes as vibration_modes
from . import forward_kinematics
from .family_table import family_table

#: The masses and inertias of each strut's two parts (Table 1 names), by joint index.
STRUT_FIELDS = {
    N_SLIDERS + i - 1: (f"m3{i}", f"m4{i}", f"I3{i}", f"I4{i}") for i in range(1, N_STRUTS + 1)
}


def kernel_theta(values, active) -> np.ndarray:
    """The kernels' parameter vector(s) for a choice of actuators.

    Parameters
    ----------
    values : (38,) or (D, 38) array_like
        Parameter values in :data:`~pkmflex.PARAMETER_NAMES` order (SI units).
    active : (n_joints,) array_like
        Activity weights, joint order (1.0 active, 0.0 inactive).

    Returns
    -------
    (38,) or (D, 38) float64 array, a copy with the masses and inertias of every absent
    (not actuated) strut set to 0: an absent strut carries no inertia or weight.
    """
    theta = np.array(values, dtype=np.float64)
    for j, fields in STRUT_FIELDS.items():
        if active[j] == 0.0:
            theta[..., [PARAMETER_NAMES.index(f) for f in fields]] = 0.0
    return theta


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
    check_struts : bool
        Also refuse poses where an active strut is outside its telescopic range
        ``[max(l_i1, l_i2), l_i1 + l_i2]`` (off by default: the paper's strut 3 is outside it
        along the paper's path).
    machine : Machine, optional
        A machine of the family (:mod:`pkmflex.model.machines`, MODEL.md "A family of
        machines") instead of ``params``: a machine of the paper's layout runs on the paper's
        kernels with its values as ``params``; any other on the family's kernels for its
        strut count (``actuators`` default: every actuator). :meth:`from_file` reads one.

    Notes
    -----
    Every method takes one sample or a batch of any size, run in chunks by
    :func:`pkmflex.engine.batches.evaluate` (``progress=True`` or a callable ``progress(done,
    total)``
    reports the chunks), and checks its inputs in one place (:mod:`pkmflex.engine.poses`): shapes
    and finiteness, reachability of both links, strut lengths > 0, optionally the sliders on their
    columns, and, where the active Jacobian is inverted (:meth:`actuator_forces`,
    :meth:`deformation`), its conditioning. The kinematic and dynamic quantities (``q``, ``J``,
    ``Q``, ``M``, ``C``, ``G``) are well defined at a singular ``J_a``, so those methods do not
    refuse it; :meth:`check_poses` reports every check. By default the first bad sample raises
    :class:`~pkmflex.InvalidSampleError`; with ``on_invalid="mask"`` a method returns a
    :class:`~pkmflex.engine.poses.Masked` result instead: the usual value with NaN at the bad
    samples, plus a :class:`~pkmflex.engine.poses.PoseReport` (``valid``, reason codes, counts).
    """

    def __init__(
        self,
        params: Parameters | None = None,
        actuators: str | tuple[str, ...] = PAPER_CASES["two"],
        cond_max: float = poses.COND_MAX,
        check_columns: bool = False,
        check_struts: bool = False,
        *,
        machine: Machine | None = None,
    ):
        kernels.require_current()
        family = None
        if machine is not None:
            if not isinstance(machine, Machine):
                raise TypeError(f"machine must be a Machine, got {type(machine).__name__}")
            if params is not None:
                raise ValueError(
                    f"give params or machine, not both: {machine.source} holds its own values"
                )
            if machine.is_paper_layout:
                params = machine.parameters()
            else:
                family = machine
        if family is None:
            params = Parameters.paper() if params is None else params
            if not isinstance(params, Parameters):
                raise TypeError(f"params must be a Parameters, got {type(params).__name__}")
            self._machine = machine
            self._kernels, self._table = kernels, quantities.QUANTITIES
        else:
            self._machine = family
            self._kernels = kernels.family(family.n_struts)
            self._table = family_table(self._kernels)
        joints = self._kernels.description.JOINTS
        if isinstance(actuators, str):
            actuators = (actuators,)
        if actuators is None or (family is not None and actuators is PAPER_CASES["two"]):
            actuators = joints
        acts = tuple(actuators)
        if family is not None:
            family.check_actuators(acts)
        unknown = [a for a in acts if a not in joints]
        if unknown:
            raise ValueError(f"unknown actuator(s) {unknown}; choose among {joints}")
        if len(set(acts)) != len(acts):
            raise ValueError(f"actuators listed twice: {acts}")
        if len(acts) < 3:
            raise ValueError(f"at least 3 actuators are needed for 3 DOF, got {acts}")
        try:
            cond_max = float(cond_max)
        except (TypeError, ValueError):
            raise TypeError(f"cond_max must be a number > 1, got {shown(cond_max)}") from None
        if not cond_max > 1:
            raise ValueError(f"cond_max must be a number > 1 (or inf), got {cond_max}")
        if not isinstance(check_columns, (bool, np.bool_)):
            raise TypeError(f"check_columns must be True or False, got {shown(check_columns)}")
        if not isinstance(check_struts, (bool, np.bool_)):
            raise TypeError(f"check_struts must be True or False, got {shown(check_struts)}")
        self._check_columns = bool(check_columns)
        self._check_struts = bool(check_struts)
        self._actuators = tuple(j for j in joints if j in acts)
        self._cond_max = cond_max
        self._active = np.array([1.0 if j in acts else 0.0 for j in joints])
        if family is None:
            self._params = params
            consistency.warn_findings(params)
            self._theta = kernel_theta(params.to_vector(), self._active)
        else:
            self._params = MachineParameters(family)
            self._theta = family_theta(family, self._kernels.description, self._active)

    @classmethod
    def from_file(cls, path, actuators=None, **kw) -> Manipulator:
        """The machine of the machine file ``path`` (TOML, :func:`pkmflex.load_machine`),
        with ``actuators`` (default: every actuator of the machine); ``kw`` as for the
        constructor (``cond_max``, ``check_columns``, ``check_struts``).

        Raises :class:`~pkmflex.MachineError` (a ``ValueError``), one line naming the file,
        the strut and the problem, for a file that describes no machine or an actuator the
        machine lacks."""
        machine = load_machine(path)
        if actuators is not None:
            machine.check_actuators(actuators)
        return cls(actuators=actuators, machine=machine, **kw)

    @classmethod
    def paper_case(cls, case: str, params: Parameters | None = None, **kw) -> Manipulator:
        """The paper's machines: ``"none"`` (q1, q2, l2), ``"one"`` (+ l1), ``"two"`` (+ l1, l3)."""
        if case not in PAPER_CASES:
            raise ValueError(f"unknown case {case!r}; choose among {tuple(PAPER_CASES)}")
        return cls(params, actuators=PAPER_CASES[case], **kw)

    def __repr__(self):
        if self._machine is not None and not self._machine.is_paper_layout:
            return f"Manipulator(machine={self._machine.name!r}, actuators={self._actuators})"
        return f"Manipulator(actuators={self._actuators})"

    # read-only: the kernels' parameter vector is built from these once, in __init__
    @property
    def params(self) -> Parameters | MachineParameters:
        """The parameter set (for a machine of the family not of the paper's layout, its
        values by name: :class:`~pkmflex.model.machines.MachineParameters`)."""
        return self._params

    @property
    def machine(self) -> Machine:
        """The machine (:class:`~pkmflex.model.machines.Machine`; for the paper's layout, the
        one of :attr:`params`)."""
        if self._machine is None:
            self._machine = Machine.from_parameters(self._params)
        return self._machine

    @property
    def description(self):
        """The emitted description of the machine's kernels
        (:class:`~pkmflex.model.machine.Description`)."""
        return self._kernels.description

    @property
    def joints(self) -> tuple:
        """The joint (actuator) names in order: ``q1, q2, l1 ... ln``."""
        return self._kernels.description.JOINTS

    @property
    def is_paper_layout(self) -> bool:
        """True where the machine runs on the paper's kernels (the paper's three struts)."""
        return self._kernels is kernels

    @property
    def actuators(self) -> tuple:
        """Active actuators, in joint order."""
        return self._actuators

    @property
    def active(self) -> np.ndarray:
        """Activity weights (n_joints,), 1.0 for an active actuator, joint order (a copy)."""
        return self._active.copy()

    @property
    def cond_max(self) -> float:
        return self._cond_max

    @property
    def check_columns(self) -> bool:
        return self._check_columns

    @property
    def check_struts(self) -> bool:
        return self._check_struts

    @property
    def theta(self) -> np.ndarray:
        """Parameter vector passed to the kernels, absent struts' inertia set to zero (38,)."""
        return self._theta.copy()

    def check_poses(
        self, p: ArrayLike, check_columns: bool | None = None, check_struts: bool | None = None
    ) -> poses.PoseReport:
        """Every pose check, singularity included, without raising.

        Parameters
        ----------
        p : (3,) or (N, 3) array_like
            Pose(s) (m, m, rad); NaN or inf samples are reported, not refused.
        check_columns : bool, optional
            Also check the sliders on their columns (default: the manipulator's setting).
        check_struts : bool, optional
            Also check the active struts' telescopic ranges (default: the manipulator's setting).

        Returns
        -------
        PoseReport
            ``valid`` (N,) bool, ``code`` (N,) reason codes, ``counts`` per reason and the
            message for the first invalid sample.
        """
        return evaluate(
            self, "check_poses", p, "mask", check_columns=check_columns, check_struts=check_struts
        ).report

    # -- kinematics -------------------------------------------------------------------------
    def inverse_kinematics(
        self, p: ArrayLike, on_invalid: str = "raise", progress=None
    ) -> InverseKinematics:
        """Joint coordinates and angles of pose(s) ``p`` (Eqs. 1-8).

        Returns ``InverseKinematics(q (..., n_joints) m, beta (..., 2) rad, phi (..., 3) rad)``;
        ``on_invalid="mask"`` returns ``Masked(InverseKinematics, PoseReport)`` instead.
        """
        return evaluate(self, "inverse_kinematics", p, on_invalid, progress)

    def forward_kinematics(self, q: ArrayLike, alpha0: float = 0.0) -> np.ndarray:
        """The pose(s) ``p`` (..., 3) (m, m, rad) of the active joint coordinates ``q`` (...,
        n_joints) in joint order (m; inactive entries ignored), the root nearest ``alpha0``
        (rad): closed-form start, Gauss-Newton steps on the kernels' inverse kinematics to
        round-off (:mod:`pkmflex.robot.forward_kinematics`). Needs both sliders actuated; a
        redundant set whose coordinates belong to no pose is refused, naming the sample."""
        return forward_kinematics.forward_kinematics(self, q, alpha0)

    def jacobian(self, p: ArrayLike, on_invalid: str = "raise", progress=None) -> np.ndarray:
        """Jacobian ``J`` (..., n_joints, 3) with qdot = J pdot, rows in joint order (Eq. 15)."""
        return evaluate(self, "jacobian", p, on_invalid, progress)

    # -- dynamics ---------------------------------------------------------------------------
    def generalized_forces(
        self,
        p: ArrayLike,
        pdot: ArrayLike,
        pddot: ArrayLike,
        on_invalid: str = "raise",
        progress=None,
        *,
        out=None,
    ) -> np.ndarray:
        """Generalized force ``Q`` (..., 3) (N, N, N m), with J_a^T tau_a = Q - Q_ext (Eq. 43).

        ``out``: a float64 C-contiguous array of Q's shape to write into and return instead of
        a new array (see :meth:`actuator_forces`).
        """
        return evaluate(
            self, "generalized_forces", p, on_invalid, progress, out=out, pdot=pdot, pddot=pddot
        )

    def mass_matrix(self, p: ArrayLike, on_invalid: str = "raise", progress=None) -> np.ndarray:
        """Mass matrix ``M(p)`` (..., 3, 3) of Q = M pddot + C + G (kg, kg m, kg m^2)."""
        return evaluate(self, "mass_matrix", p, on_invalid, progress)

    def bias_forces(
        self, p: ArrayLike, pdot: ArrayLike, on_invalid: str = "raise", progress=None
    ) -> np.ndarray:
        """Velocity-product forces ``C(p, pdot)`` (..., 3) (N, N, N m)."""
        return evaluate(self, "bias_forces", p, on_invalid, progress, pdot=pdot)

    def gravity_forces(self, p: ArrayLike, on_invalid: str = "raise", progress=None) -> np.ndarray:
        """Gravity forces ``G(p)`` (..., 3) (N, N, N m)."""
        return evaluate(self, "gravity_forces", p, on_invalid, progress)

    def actuator_forces(
        self,
        p,
        pdot,
        pddot,
        f_ext=None,
        on_invalid: str = "raise",
        progress=None,
        *,
        distribution: str = "min-norm",
        tau_max=distributions.TAU_MAX_DEFAULT,
        weights=None,
        out=None,
    ) -> np.ndarray:
        """Actuator forces ``tau`` (..., n_joints) (N) that balance the motion, 0 for inactive
        actuators.

        Solves J_a^T tau_a = Q - Q_ext; ``f_ext`` = (Fx, Fy, Mz) at A, ``(3,)`` or ``(N, 3)``.
        Among the balancing forces, ``distribution`` picks (:mod:`pkmflex.forces.distributions`):
        ``"min-norm"`` the least 2-norm (default), ``"weighted"`` the least
        ``tau^T W tau``, W = diag(``weights``) (default ``1 / tau_max^2``),
        ``"min-deformation"`` the least ``|d_alpha|`` with every ``|tau_j| <= tau_max_j``,
        ``"min-max-force"`` the least ``max_j |tau_j| / tau_max_j`` (both: ties by the least
        2-norm), ``"stiffness"`` the forces of the stiffness model (:meth:`stiffness_forces`,
        position-controlled, every element a spring). ``tau_max`` (N): one number, five (joint
        order) or a dict by actuator name; the first two strategies do not enforce it. A
        singular active Jacobian (cond(J_a) > ``cond_max``) is refused, and so is, under the
        two constrained strategies, a sample with no balancing force within ``tau_max``
        (``"infeasible"``). ``on_invalid="mask"`` returns ``Masked(tau, PoseReport)`` instead.

        ``out``: a float64 C-contiguous writable array of tau's shape, (N, n_joints) or
        (n_joints,), that is written and returned instead of a new array: calls over batches of
        one size that reuse it skip the cost of fresh memory (the README's Performance). It must
        not overlap an input; on an error it is left partly written. Without ``out``, a result
        of 1 MiB and more takes the memory of a dropped result of the same size
        (:mod:`pkmflex.engine.resultpool`).
        """
        if distribution == "stiffness":  # the stiffness model's forces (MODEL.md, "Stiffness")
            if weights is not None:
                raise ValueError("weights apply to distribution='weighted', not 'stiffness'")
            return self.stiffness_forces(p, pdot, pddot, f_ext, on_invalid, progress, out=out)
        name, consts = chains.row("actuator_forces", distribution, tau_max, weights, self.joints)
        return evaluate(
            self,
            name,
            p,
            on_invalid,
            progress,
            constants=consts,
            out=out,
            pdot=pdot,
            pddot=pddot,
            f_ext=f_ext,
        )

    def force_family(
        self,
        p: ArrayLike,
        pdot: ArrayLike,
        pddot: ArrayLike,
        f_ext: ArrayLike | None = None,
        on_invalid: str = "raise",
        progress=None,
    ):
        """Every balancing force distribution: :class:`~pkmflex.model.results.ForceFamily` with the
        minimum-norm forces, an orthonormal basis of null(J_a^T) and d_alpha affine in tau
        (Eq. 49), per sample (MODEL.md, "Force distributions"). ``on_invalid="mask"`` returns
        ``Masked(ForceFamily, PoseReport)`` instead."""
        o = evaluate(
            self, "redundancy", p, on_invalid, progress, pdot=pdot, pddot=pddot, f_ext=f_ext
        )
        if isinstance(o, poses.Masked):
            return poses.Masked(distributions.family(self, o.value), o.report)
        return distributions.family(self, o)

    def forward_dynamics(
        self, p, pdot, tau, f_ext=None, on_invalid: str = "raise", progress=None
    ) -> np.ndarray:
        """Platform acceleration ``pddot`` (..., 3) (m/s^2, m/s^2, rad/s^2) that the actuator
        forces ``tau`` produce: ``pddot = M^-1 (J_a^T tau_a + Q_ext - C - G)``.

        ``tau`` (n_joints,) or (N, n_joints) in joint order (N); an inactive actuator's entry
        must be 0.
        Only the part of ``tau_a`` outside the null space of ``J_a^T`` acts. ``f_ext`` =
        (Fx, Fy, Mz) at A. A pose with ``condF(M) > cond_max`` is refused as a singular mass
        matrix. ``on_invalid="mask"`` returns ``Masked(pddot, PoseReport)`` instead.
        """
        return evaluate(
            self, "forward_dynamics", p, on_invalid, progress, pdot=pdot, tau=tau, f_ext=f_ext
        )

    # -- deformation ------------------------------------------------------------------------
    def deformation(
        self,
        p,
        pdot,
        pddot,
        f_ext=None,
        on_invalid: str = "raise",
        progress=None,
        *,
        distribution: str = "min-norm",
        tau_max=distributions.TAU_MAX_DEFAULT,
        weights=None,
        out=None,
    ) -> Deformation:
        """Strut, joint and platform deformation under the actuator forces (Eqs. 44-49).

        The forces are those of :meth:`actuator_forces` with the same ``distribution``,
        ``tau_max`` and ``weights`` (default: the minimum-norm forces). Returns
        ``Deformation(d_alpha (...,) rad, u (..., 3) m, u_joint (..., 3) m,
        U (..., 3) m/rad, tau (..., n_joints) N)``, ``tau`` the forces used; ``on_invalid="mask"``
        returns ``Masked(Deformation, PoseReport)`` instead. ``out``: a ``Deformation`` of the
        same size (from an earlier call) whose arrays are overwritten, as in
        :meth:`actuator_forces`.
        """
        name, consts = chains.row("deformation", distribution, tau_max, weights, self.joints)
        return evaluate(
            self,
            name,
            p,
            on_invalid,
            progress,
            constants=consts,
            out=out,
            pdot=pdot,
            pddot=pddot,
            f_ext=f_ext,
        )

    # -- stiffness model (MODEL.md, "Stiffness") ------------------------------------------------
    def compliance(self, p, on_invalid: str = "raise", progress=None) -> np.ndarray:
        """Cartesian compliance ``C`` (..., 3, 3) at A in (x, y, alpha): ``dp = C w``.

        The position-controlled stiffness model: every element (strut chains, slider drives,
        links) is a spring, the sliders condensed out. ``w = (Fx, Fy, Mz)`` is a wrench the
        springs take up; units m/N, 1/N (= m/(N m) = rad/N), rad/(N m). Always finite and
        symmetric positive semidefinite: a rigid direction (an actuated slider whose drive and
        link are both rigid) has zero compliance. A pose where the chains leave the platform a
        free direction (cond(J_a) > ``cond_max``) is refused as ``"free direction"``.
        """
        return evaluate(self, "compliance", p, on_invalid, progress)

    def stiffness(self, p, on_invalid: str = "raise", progress=None) -> np.ndarray:
        """Cartesian stiffness ``K = C^-1`` (..., 3, 3) (N/m, N, N m/rad).

        Raises ``ValueError`` (whatever ``on_invalid``) if a chain is rigid (an actuated slider
        with ``k_slider = k_link = inf``, the paper's default): K is infinite there; use
        :meth:`compliance` or :meth:`principal_stiffness`. K is finite at every pose
        (singular where the platform has a free direction, which is not refused here).
        """
        return stiffness_model.stiffness(self, p, on_invalid, progress)

    def deflection(
        self, p, pdot=None, pddot=None, f_ext=None, on_invalid: str = "raise", progress=None
    ) -> Deflection:
        """Displacement of the platform under the load the springs take up, and the forces.

        ``dp = C (Q_ext - Q)`` with ``Q = Q(p, pdot, pddot)`` (omitted rates and accelerations
        are zero: statics under gravity); ``f_ext = (Fx, Fy, Mz)`` at A. Returns
        ``Deflection(dp (..., 3) m, m, rad; tau (..., n_joints) N; link_force (..., 2) N;
        slider_deviation (..., 2) m)``; ``on_invalid="mask"`` returns ``Masked(Deflection,
        PoseReport)``. A free direction is refused as for :meth:`compliance`.
        """
        return evaluate(
            self, "deflection", p, on_invalid, progress, pdot=pdot, pddot=pddot, f_ext=f_ext
        )

    def stiffness_forces(
        self, p, pdot, pddot, f_ext=None, on_invalid: str = "raise", progress=None, *, out=None
    ) -> np.ndarray:
        """Actuator forces ``tau`` (..., n_joints) (N) of the stiffness model, 0 for inactive ones.

        The forces the actuated elements carry when the platform takes up ``Q - Q_ext``
        (``J_a^T tau_a = Q - Q_ext``): the distribution minimizing the complementary energy
        ``tau_a^T C_a tau_a / 2`` of the joint-space compliance ``C_a`` (MODEL.md). For
        independent compliant chains, the weighted minimum-norm distribution with weights 1/k.
        ``out`` as in :meth:`actuator_forces`.
        """
        return evaluate(
            self,
            "stiffness_forces",
            p,
            on_invalid,
            progress,
            out=out,
            pdot=pdot,
            pddot=pddot,
            f_ext=f_ext,
        )

    def natural_frequencies(self, p, on_invalid: str = "raise", progress=None) -> Modes:
        """Natural frequencies (Hz) and mode shapes of the elastic model about pose(s) ``p``.

        The stiffness model's springs (drives ``k_slider``, links ``k_link``, each active
        strut in series with its joint ``k``) with the consistent mass of every moving body,
        linearized about ``p`` at rest with the actuators held, without the geometric
        stiffness of the gravity preload (MODEL.md, "Vibration").

        Parameters
        ----------
        p : (3,) or (N, 3) array_like
            Pose(s) (m, m, rad).
        on_invalid : {"raise", "mask"}
            As for :meth:`compliance`; a pose where the elastic model has a free direction (a
            natural frequency of 0 Hz) or the consistent mass is not positive definite is an
            invalid sample too.

        Returns
        -------
        Modes
            ``hz`` (k,) or (N, k) Hz ascending, ``modes`` (n, k) or (N, n, k) mass-normalized,
            rows named by ``coordinates`` (``dx``, ``dy``, ``d_alpha``, and ``s1``, ``s2``
            where no rigid drive holds the slider). ``k = 5`` minus the rigid drives of
            actuated sliders and the rigid links: with the default rigid drives and links one
            mode, the platform's turn about ``A``. ``on_invalid="mask"``: ``Masked(Modes,
            PoseReport)``.
        """
        return vibration_modes.natural_frequencies(self, p, on_invalid, progress)

    def principal_stiffness(
        self, p, length=None, on_invalid: str = "raise", progress=None
    ) -> PrincipalStiffness:
        """Principal stiffnesses (N/m) and directions of the finite part of the stiffness.

        In the coordinates ``(x, y, length alpha)`` (``length`` default ``params.l0``): the
        eigenvalues of the compliance there, inverted, rigid directions left out. Returns
        ``PrincipalStiffness(stiffness (..., m), directions (..., 3, m), length)``, ``m`` = 3
        minus the number of rigid chains (1 for the paper's rigid sliders and links: the
        rotation). ``on_invalid="mask"`` returns ``Masked(PrincipalStiffness, PoseReport)``.
        """
        return stiffness_model.principal_stiffness(self, p, length, on_invalid, progress)

    def weighted_deformation(
        self, p, pdot, pddot, f_ext=None, on_invalid: str = "raise", progress=None
    ) -> Deformation:
        """As :meth:`deformation`, with the least squares of Eq. 49 weighted by the strut chain
        stiffnesses ``k_i = 1 / (l_i/(E0 SA) + 1/k)``: the force-controlled counterpart of the
        stiffness model. ``d_alpha`` differs from the stiffness model's with rigid drives and
        links by ``sum_i k_i U_i (u_i + u^J_i + tau_i / k_i) / sum_i k_i U_i^2``: the struts'
        own inertia and weight (Eqs. 45, 48) and the joint, which Eq. 48 loads with those
        alone (MODEL.md)."""
        return evaluate(
            self,
            "weighted_deformation",
            p,
            on_invalid,
            progress,
            pdot=pdot,
            pddot=pddot,
            f_ext=f_ext,
        )
