"""Minimum-norm force distribution over the active actuators (MODEL.md, redundancy).

With activity weights w_j in {0, 1} (joint order), the active rows J_a of J give

    N = J_a^T J_a = sum_j w_j J_j^T J_j,    lambda = N^-1 (Q - Q_ext),    tau_j = w_j J_j lambda,

which is tau_a = J_a (J_a^T J_a)^-1 (Q - Q_ext) and tau_j = 0 for an inactive actuator. The
3x3 solve is written out with the adjugate, so the emitted loop has no branch. The Frobenius
condition number of N bounds the 2-norm condition of J_a from above,
cond2(J_a)^2 = cond2(N) <= condF(N) <= 3 cond2(N), so a sample with condF(N) <= cond_max^2 is
certainly regular and only the others need an exact check.
"""

import sympy as sp

from .layout import PAPER


def minimum_norm_forces(prog, J, Qe, layout=PAPER):
    """Add the distribution; return (tau (n_joints,), Frobenius condition number of
    J_a^T J_a)."""
    w = layout.active
    names_j = layout.joint_names
    names = {}
    for r in range(3):
        for c in range(r, 3):
            e = sp.Add(*[w[j] * J[j, r] * J[j, c] for j in range(len(w))])
            names[r, c] = names[c, r] = prog.define(
                f"N{r}{c}", e, "min-norm", f"J_a^T J_a, entry ({r}, {c})"
            )
    N = sp.Matrix(3, 3, lambda r, c: names[r, c])
    adj = N.adjugate()
    det = prog.define(
        "detN",
        N[0, 0] * adj[0, 0] + N[0, 1] * adj[1, 0] + N[0, 2] * adj[2, 0],
        "min-norm",
        "det(J_a^T J_a)",
    )
    inv_det = prog.define("inv_detN", 1 / det, "min-norm", "1 / det(J_a^T J_a)")
    Ninv = {}
    for r in range(3):
        for c in range(r, 3):
            Ninv[r, c] = Ninv[c, r] = prog.define(
                f"Ninv{r}{c}", adj[r, c] * inv_det, "min-norm", f"(J_a^T J_a)^-1, entry ({r}, {c})"
            )
    lam = [
        prog.define(
            f"lam{r}",
            sum(Ninv[r, c] * Qe[c] for c in range(3)),
            "min-norm",
            "lambda = (J_a^T J_a)^-1 (Q - Q_ext)",
        )
        for r in range(3)
    ]
    tau = [
        prog.define(
            f"tau{j + 1}",
            w[j] * sum(J[j, c] * lam[c] for c in range(3)),
            "min-norm",
            f"force of actuator {names_j[j]} (N)",
        )
        for j in range(len(w))
    ]

    def fro2(M):
        return sum(M[r, c] ** 2 for r in range(3) for c in range(3))

    ninv = sp.Matrix(3, 3, lambda r, c: Ninv[r, c])
    cond = prog.define(
        "cond_N",
        sp.sqrt(fro2(N) * fro2(ninv)),
        "min-norm",
        "condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2",
    )
    return tau, cond
