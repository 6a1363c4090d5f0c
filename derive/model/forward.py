"""Forward dynamics: the accelerations that given actuator forces produce (Eq. 43 solved for
pddot, with the external wrench of Eq. 50).

The inverse dynamics reads J_a^T tau_a = Q - Q_ext with Q = M(p) pddot + C(p, pdot) + G(p)
(MODEL.md). With the activity weights w_j in {0, 1} (joint order) the actuators' generalized
force is J^T W tau = sum_j w_j tau_j J_j^T, so

    pddot = M^-1 (J^T W tau + Q_ext - h),    h = C + G = Q(p, pdot, pddot = 0).

M and h are the generalized force itself at special states (the mass matrix's columns are Q at
pdot = 0, pddot = e_c, g = 0; h is Q at pddot = 0), so the forward dynamics uses the very
definitions the inverse dynamics does. The 3x3 solve is written out with the adjugate, so the
emitted loop has no branch. The Frobenius condition number of M, |M|_F |M^-1|_F >= cond2(M),
flags a singular mass matrix.
"""

import sympy as sp

from .symbols import ACCEL, ACTIVE, TAU, WRENCH

#: Equation tag of the definitions added here.
EQ = "Eqs. 43, 50 for pddot"


def forward_dynamics(prog, M, h, J, tau=TAU, wrench=WRENCH, w=ACTIVE):
    """Add pddot = M^-1 (J^T W tau + Q_ext - h) to ``prog``.

    Parameters
    ----------
    prog : Program
        Knows every symbol of ``M``, ``h`` and ``J`` (as inputs or definitions).
    M : 3x3 sympy Matrix
        Mass matrix (kg, kg m, kg m^2), rows and columns (x, y, alpha).
    h : sequence of 3 expressions
        Bias and gravity forces C + G (N, N, N m).
    J : 5x3 sympy Matrix
        Jacobian, qdot = J pdot, rows (q1, q2, l1, l2, l3).
    tau, wrench, w : symbols
        Actuator forces (N), external wrench at A (N, N, N m), activity weights.

    Returns
    -------
    (pddot, cond) : list of 3 symbols (m/s^2, m/s^2, rad/s^2), condF(M) symbol.
    """
    axes = ("x", "y", "alpha")
    units = ("N", "N", "N m")
    Qa = [
        prog.define(
            f"Qa_{c}",
            sp.Add(*[w[j] * tau[j] * J[j, k] for j in range(len(tau))]),
            EQ,
            f"generalized force of the actuators on {c}, J^T W tau ({u})",
        )
        for k, (c, u) in enumerate(zip(axes, units))
    ]
    rhs = [
        prog.define(
            f"rhs_{c}", Qa[k] + wrench[k] - h[k], EQ, f"J^T W tau + Q_ext - C - G on {c} ({u})"
        )
        for k, (c, u) in enumerate(zip(axes, units))
    ]
    names = sp.Matrix(
        3,
        3,
        lambda r, c: (
            M[r, c]
            if sp.sympify(M[r, c]).is_Atom
            else prog.define(f"Mf{r}{c}", M[r, c], EQ, f"mass matrix, entry ({r}, {c})")
        ),
    )
    adj = names.adjugate()
    det = prog.define("detM", sum(names[0, c] * adj[c, 0] for c in range(3)), EQ, "det(M)")
    inv_det = prog.define("inv_detM", 1 / det, EQ, "1 / det(M)")
    Minv = sp.Matrix(
        3,
        3,
        lambda r, c: prog.define(f"Minv{r}{c}", adj[r, c] * inv_det, EQ, f"M^-1, entry ({r}, {c})"),
    )
    pddot = [
        prog.define(
            f"{a}_fd",
            sum(Minv[r, c] * rhs[c] for c in range(3)),
            EQ,
            f"acceleration {a} from the forces ({u})",
        )
        for r, (a, u) in enumerate(zip(ACCEL, ("m/s^2", "m/s^2", "rad/s^2")))
    ]

    def fro2(A):
        return sum(A[r, c] ** 2 for r in range(3) for c in range(3))

    cond = prog.define(
        "cond_M", sp.sqrt(fro2(names) * fro2(Minv)), EQ, "condF(M) = |M|_F |M^-1|_F >= cond2(M)"
    )
    return pddot, cond
