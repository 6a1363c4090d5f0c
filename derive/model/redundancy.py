"""The redundancy of the force distribution: every balancing tau, and d_alpha affine in tau.

With r = n_active - 3 redundant actuators the forces that balance a motion,
J_a^T tau_a = Q - Q_ext, form an r-dimensional affine family around the minimum-norm forces
(:mod:`derive.model.distribution`). With the activity weights W = diag(w), w_j in {0, 1},
and N = J_a^T J_a,

    P = W - W J N^-1 J^T W                                          (joint order, 5 x 5)

is the orthogonal projector onto null(J_a^T): P J_a = 0 on the active rows, P^2 = P, rank r,
zero rows and columns for an inactive actuator. Every balancing tau is tau_mn + P mu, and
since tau_mn = J_a N^-1 (Q - Q_ext) lies in range(J_a), P tau_mn = 0 and
|tau_mn + P mu|^2 = |tau_mn|^2 + |P mu|^2.

Eq. 45 makes each strut deformation u_i affine in its own force tau_{i+2}, so the
least-squares angular deformation of Eq. 49 is affine in tau:

    d_alpha = a0 + sum_j b_j tau_j,    b_j = d d_alpha / d tau_j,   a0 = d_alpha at tau = 0.

b_j is obtained by differentiating the Eq. 49 definition through the Eq. 45 definitions;
b_1 = b_2 = 0 (the sliders' forces do not load the struts). a0 is Eq. 49 with each u_i
evaluated at tau = 0.
"""

import sympy as sp

from .layout import PAPER


def null_space_projector(prog, J, layout=PAPER):
    """Add P = W - W J N^-1 J^T W; return {(j, k): symbol} for j <= k (joint order).

    Uses the entries ``Ninv{r}{c}`` of N^-1 that :func:`minimum_norm_forces` defined.
    """
    w = layout.active
    names = layout.joint_names
    n = len(w)
    Ninv = {}
    for r in range(3):
        for c in range(r, 3):
            s = sp.Symbol(f"Ninv{r}{c}", real=True)
            if s not in prog:
                raise ValueError("the null-space projector needs the minimum-norm distribution")
            Ninv[r, c] = Ninv[c, r] = s
    # g_j = J_j N^-1 (a row per actuator), shared by the entries of P
    g = {}
    for j in range(n):
        g[j] = [
            prog.define(
                f"JNinv_{names[j]}_{c}",
                sp.Add(*[J[j, r] * Ninv[r, c] for r in range(3)]),
                "null space",
                f"(J N^-1)[{names[j]}, {c}]",
            )
            for c in range(3)
        ]
    P = {}
    for j in range(n):
        for k in range(j, n):
            jk = sp.Add(*[g[j][c] * J[k, c] for c in range(3)])
            e = (w[j] if j == k else 0) - w[j] * w[k] * jk
            P[j, k] = prog.define(
                f"P_{names[j]}_{names[k]}",
                e,
                "null space",
                f"projector onto null(J_a^T), entry ({names[j]}, {names[k]})",
            )
    return P


def deformation_affine_in_tau(prog, deform, tau, layout=PAPER):
    """Add a0 and b_j of d_alpha = a0 + b . tau (Eq. 49); return (a0, [b_1..b_5]).

    ``deform``: the result of :func:`derive.model.deformation.deformation` built on the
    forces ``tau`` (five defined symbols). b_1 and b_2 are returned as the number 0.
    """
    d_alpha = deform["d_alpha"]
    names = layout.joint_names
    b = []
    for j, t in enumerate(tau):
        e = sp.factor_terms(prog.grad(prog.definition(d_alpha).expr, t))
        if e == 0:
            b.append(sp.S.Zero)
            continue
        sym = prog.define(f"b_{names[j]}", e, "Eq. 49", f"d d_alpha / d tau_{names[j]} (rad/N)")
        if set(tau) & {d.symbol for d in prog.dependencies([sym])}:
            raise ValueError(f"d_alpha is not affine in tau_{names[j]}")
        b.append(sym)
    if b[0] != 0 or b[1] != 0:
        raise ValueError("the slider forces should not enter d_alpha")
    # Eq. 49 with every strut deformation u_i taken at tau = 0
    zero = {t: 0 for t in tau}
    u0 = {}
    for i, u in enumerate(deform["u"], start=1):
        u0[u] = prog.define(
            f"u0_{i}",
            prog.definition(u).expr.xreplace(zero),
            "Eq. 45",
            f"axial deformation of strut {i} at tau = 0 (m)",
        )
    a0 = prog.define(
        "a0",
        prog.definition(d_alpha).expr.xreplace(u0),
        "Eq. 49",
        "angular deformation of the platform at tau = 0 (rad)",
    )
    return a0, b
