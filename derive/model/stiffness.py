"""The position-controlled stiffness model: Cartesian compliance of the whole machine (MODEL.md,
"Stiffness").

Every compliant element is a spring between the commanded and the actual configuration:

- strut i (when actuated): axial compliance ``c_S,i = l_i / (E0 SA) + 1 / k`` (strut in series with
  its slider-strut joint, the elements of Eqs. 45 and 48);
- the drive of slider i (when actuated): ``c_d = 1 / k_slider``;
- link A-D_i: ``c_L = 1 / k_link``.

The unknowns are the small platform displacement ``dp = (dx, dy, d_alpha)`` and the sliders'
deviations ``s_i`` from their commanded positions. An element's elongation is the first-order
change of its length at fixed commanded actuator coordinates (:func:`element_rows`, derived by
differentiating the lengths). Slider i appears only in its own drive, link and strut, so each
slider condenses out of its chain on its own (:func:`chain_compliance`: the Schur complement
``H_pp - H_ps H_ss^-1 H_sp`` of the chain's energy). In the chain's joint coordinates
``(u_i, r_i) = (J_qi dp, J_li dp)`` the condensed chain has the compliance

    [[c_d + c_L / l_s^2,    s_s c_L / l_s^2       ],
     [s_s c_L / l_s^2,      c_S + s_s^2 c_L / l_s^2]]

(``l_s``, ``s_s``: the changes of the link and strut lengths per unit slider deviation), a
polynomial in the compliances: a rigid element is a compliance 0, never a huge stiffness, and an
element that is absent (a passive slider's drive, a strut that is not actuated) deletes its
port. With the strut ports eliminated (always compliant), the slider ports remain as
constraints with compliance ``d_i >= 0``:

    [[K_s, G^T], [G, -D]] [dp; f_q] = [g; 0],      g = Q_ext - Q,

solved in closed form (:func:`bordered_solve`) by the adjugates of the rank-two update, with one
division by its determinant ``Delta >= 0`` (zero exactly where the platform has a free
direction). ``dp = C g``, ``C`` the Cartesian compliance; the forces follow from the
displacement.
"""

from types import SimpleNamespace

import sympy as sp

from .symbols import ACTIVE, JOINT_NAMES, P, alpha, x, y

#: The small displacement of the platform and the deviation of a slider (local symbols: they are
#: differentiated away and never reach a kernel).
DELTA = sp.symbols("delta_x delta_y delta_alpha", real=True)
DELTA_S = sp.Symbol("delta_s", real=True)

TAG = "stiffness"


def element_rows(pos):
    """First-order elongations of the links and struts in (dx, dy, d_alpha, s_i).

    The length of link i is ``|D_i(q_i + s_i) - A(p + dp)|`` and of strut i
    ``|E_i(q_i + s_i) - B(p + dp)|`` (``E_3`` fixed, so no ``s``), at fixed commanded ``q_i``
    and ``l_i``. Its gradient at ``dp = 0, s = 0`` is the unit vector of the element times the
    derivative of the element vector (chain rule of the norm); the nominal lengths are ``L_i``
    (Eq. 2) and ``l_i`` (Eqs. 6-8).

    Returns ``{"link": {i: [4 expr]}, "strut": {i: [4 expr]}}``, each ``[d/ddx, d/ddy,
    d/dd_alpha, d/ds_i]`` (the last 0 for strut 3).
    """
    dx, dy, da = DELTA
    ds = DELTA_S
    at0 = {dx: 0, dy: 0, da: 0, ds: 0}
    trig = {sp.sin(alpha): pos.sa, sp.cos(alpha): pos.ca}
    A_moved = sp.Matrix([x + dx, y + dy])
    l0 = P["l0"]
    B_moved = sp.Matrix([x + dx - l0 * sp.sin(alpha + da), y + dy + l0 * sp.cos(alpha + da)])
    B_now = B_moved.subs(at0)
    rows = {"link": {}, "strut": {}}

    def gradient(vec_moved, vec_now, unit):
        out = []
        for var in (dx, dy, da, ds):
            dvec = sp.diff(vec_moved - vec_now, var).subs(at0).xreplace(trig)
            out.append(sp.expand((unit.T * dvec)[0]))
        return out

    for i in (1, 2):
        # D_i - A = L_i n_i (Eq. 2); the slider deviation moves D_i along the column
        D_moved = pos.D[i] + sp.Matrix([0, ds])
        rows["link"][i] = gradient(D_moved - A_moved, pos.D[i] - sp.Matrix([x, y]), pos.n[i])
    for i in (1, 2, 3):
        E_moved = pos.Ecol[i] + (sp.Matrix([0, ds]) if i < 3 else sp.zeros(2, 1))
        rows["strut"][i] = gradient(E_moved - B_moved, pos.Ecol[i] - B_now, pos.s[i])
    return rows


def chain_compliance():
    """The compliance of a slider chain (drive, link and strut on one slider) in its joint
    coordinates ``(u, r)``, derived by condensing the slider out of the chain's energy.

    Generic symbols: stiffnesses ``k_d, k_L, k_S``, the link's and strut's elongations
    ``lambda + l_s s`` and ``mu + s_s s`` (``lambda``, ``mu``: their parts in dp). A rigid chain
    (``k_d, k_L -> inf``) moves the slider by ``u`` with ``lambda + l_s u = 0`` and lengthens the
    strut by ``r = mu + s_s u``: the joint coordinates of the Jacobian, ``u = J_q dp``,
    ``r = J_l dp``.

    Returns ``(function(c_d, c_L, c_S, l_s, s_s) -> 2x2 Matrix, checks)``; the matrix is
    polynomial in the compliances (checked), so it holds for rigid elements (compliance 0).
    """
    kd, kL, kS = sp.symbols("k_d k_L k_S", positive=True)
    cd, cL, cS = sp.symbols("c_d c_L c_S", positive=True)
    ls, ss = sp.symbols("l_s s_s", real=True)
    lam, mu, s, u, r = sp.symbols("lambda mu s u r", real=True)
    energy = (kd * s**2 + kL * (lam + ls * s) ** 2 + kS * (mu + ss * s) ** 2) / 2
    H = sp.hessian(energy, (lam, mu, s))
    Hpp, Hps, Hss = H[:2, :2], H[:2, 2:], H[2:, 2:]
    K_chain = sp.simplify(Hpp - Hps * Hss.inv() * Hps.T)  # Schur complement: s out
    T = sp.Matrix([[-ls, 0], [-ss, 1]])  # (lambda, mu) = T (u, r)
    K_joint = sp.simplify(T.T * K_chain * T)
    C_joint = sp.simplify(K_joint.inv().subs({kd: 1 / cd, kL: 1 / cL, kS: 1 / cS}))
    C_joint = C_joint.applyfunc(sp.expand)
    for e in C_joint:
        _, den = sp.fraction(sp.together(e))
        if den.free_symbols & {cd, cL, cS}:
            raise AssertionError(f"chain compliance not polynomial in the compliances: {e}")
    # without a drive (a passive slider, k_d = 0) only r is held, with the compliance C_rr:
    # the absent port is deleted, which is what the activity weights do
    K_free = sp.simplify(K_joint.subs(kd, 0))
    if (
        sp.simplify(K_free[0, 0]) != 0
        or sp.simplify(K_free[0, 1]) != 0
        or sp.simplify(1 / K_free[1, 1] - C_joint[1, 1].subs({cL: 1 / kL, cS: 1 / kS})) != 0
    ):
        raise AssertionError("passive slider: the chain is not the strut in series with the link")

    def at(c_d, c_L, c_S, l_s, s_s):
        return C_joint.xreplace({cd: c_d, cL: c_L, cS: c_S, ls: l_s, ss: s_s})

    return at


def bordered_solve(prog, K, u, v, d1, d2, names):
    """Closed-form solution of ``[[K, B^T], [B, -D]] [x; f] = [g; 0]`` for every ``g``.

    ``K`` symmetric 3x3 (positive semidefinite), ``B`` with rows ``u``, ``v``,
    ``D = diag(d1, d2) >= 0``. For ``D`` invertible, ``x = (K + u u^T/d1 + v v^T/d2)^-1 g``;
    the adjugate of that rank-two update times ``d1 d2`` and its determinant times ``d1 d2`` are
    polynomials, so the solution extends to ``d_i = 0`` (a rigid constraint):

        X     = (d1 d2 adj K + d2 [u]x K [u]x^T + d1 [v]x K [v]x^T + n n^T) / Delta
        Delta = d1 d2 det K + d2 u^T adj K u + d1 v^T adj K v + n^T K n,   n = u x v
        f_1   = (d2 u^T adj K + n^T K [v]x^T) g / Delta
        f_2   = (d1 v^T adj K - n^T K [u]x^T) g / Delta

    ([w]x is the cross-product matrix, [w]x a = w x a.) Every term of Delta is >= 0; Delta = 0
    exactly where the system is singular. Returns (X 3x3 Matrix of symbols, F 2x3, Delta).
    """

    def sym3(name, M, doc):
        out = {}
        for r in range(3):
            for c in range(r, 3):
                out[r, c] = out[c, r] = prog.define(
                    f"{name}{r}{c}", M[r, c], TAG, f"{doc}, entry ({r}, {c})"
                )
        return sp.Matrix(3, 3, lambda r, c: out[r, c])

    def skew(w):
        return sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])

    u, v = sp.Matrix(u), sp.Matrix(v)
    adj = sym3(names["adj"], K.adjugate(), "adjugate of K_s")
    det = prog.define(names["det"], sum(K[0, c] * adj[c, 0] for c in range(3)), TAG, "det K_s")
    nv = sp.Matrix(
        [
            prog.define(f"{names['n']}_{c}", e, TAG, "u x v of the slider rows")
            for c, e in zip("xya", u.cross(v))
        ]
    )
    Xu = sym3(names["Xu"], skew(u) * K * skew(u).T, "[u]x K_s [u]x^T")
    Xv = sym3(names["Xv"], skew(v) * K * skew(v).T, "[v]x K_s [v]x^T")
    num = sym3(
        names["num"],
        d1 * d2 * adj + d2 * Xu + d1 * Xv + nv * nv.T,
        "Delta C, numerator of the compliance",
    )
    delta = prog.define(
        names["Delta"],
        d1 * d2 * det + d2 * (u.T * adj * u)[0] + d1 * (v.T * adj * v)[0] + (nv.T * K * nv)[0],
        TAG,
        "Delta >= 0, zero where the platform has a free direction",
    )
    inv = prog.define(f"inv_{names['Delta']}", 1 / delta, TAG, "1 / Delta")
    X = sym3(names["X"], num * inv, "Cartesian compliance C")
    F = sp.zeros(2, 3)
    rows = (d2 * u.T * adj + nv.T * K * skew(v).T, d1 * v.T * adj - nv.T * K * skew(u).T)
    for k, row in enumerate(rows):
        for c in range(3):
            F[k, c] = prog.define(
                f"{names['F']}{k + 1}_{'xya'[c]}",
                row[c] * inv,
                TAG,
                f"slider port {k + 1}: force per unit load {'xya'[c]}",
            )
    return X, F, delta


def stiffness_model(prog, pos, J, g, deform):
    """Add the stiffness model to ``prog``.

    Parameters
    ----------
    prog : Program
    pos : position analysis (:func:`derive.model.geometry.position_analysis`)
    J : 5x3 Jacobian
    g : the load the springs take up, ``Q_ext - Q`` (3 expressions)
    deform : the paper's deformation (:func:`derive.model.deformation.deformation`), for Eq. 49
        weighted by the strut chain stiffnesses

    Returns
    -------
    SimpleNamespace with ``C`` (3x3), ``K`` (3x3, valid without rigid chains), ``Delta``,
    ``dp`` (3), ``tau`` (5), ``link_force`` (2), ``slider_deviation`` (2), ``d_alpha_weighted``,
    ``rows`` (the element rows) and the chain compliances.
    """
    w = ACTIVE
    out = SimpleNamespace()
    out.rows = rows = element_rows(pos)
    chain = chain_compliance()
    c_d = prog.define(
        "c_slider",
        1 / P["k_slider"],
        TAG,
        "compliance of a slider drive 1/k_slider (m/N), 0 if rigid",
    )
    c_L = prog.define(
        "c_link", 1 / P["k_link"], TAG, "compliance of a link 1/k_link (m/N), 0 if rigid"
    )
    EA = P["E0"] * P["SA"]
    c_S = {
        i: prog.define(
            f"c_strut{i}",
            pos.l[i] / EA + 1 / P["k"],
            TAG,
            f"compliance of strut {i} and its joint, l_{i}/(E0 SA) + 1/k (m/N)",
        )
        for i in (1, 2, 3)
    }
    out.c_strut = c_S
    Jq = {i: J[i - 1, :] for i in (1, 2)}
    Jl = {i: J[i + 1, :] for i in (1, 2, 3)}
    alpha_, beta_, gamma_, rho = {}, {}, {}, {}
    for i in (1, 2):
        ls, ss = rows["link"][i][3], rows["strut"][i][3]
        Cj = chain(c_d, c_L, c_S[i], ls, ss)
        alpha_[i] = prog.define(
            f"Cq{i}_uu", Cj[0, 0], TAG, f"chain {i} compliance, slider port (m/N)"
        )
        beta_[i] = prog.define(
            f"Cq{i}_ur", Cj[0, 1], TAG, f"chain {i} compliance, slider-strut coupling (m/N)"
        )
        gamma_[i] = prog.define(
            f"Cq{i}_rr", Cj[1, 1], TAG, f"chain {i} compliance, strut port (m/N)"
        )
        rho[i] = prog.define(
            f"kr{i}", w[1 + i] / gamma_[i], TAG, f"strut {i} port stiffness (N/m), 0 if absent"
        )
    rho[3] = prog.define("kr3", w[4] / c_S[3], TAG, "strut 3 port stiffness (N/m), 0 if absent")
    Ks = {}
    for r in range(3):
        for c in range(r, 3):
            e = sp.Add(*[rho[i] * Jl[i][r] * Jl[i][c] for i in (1, 2, 3)])
            Ks[r, c] = Ks[c, r] = prog.define(
                f"Ks{r}{c}", e, TAG, f"strut stiffness K_s, entry ({r}, {c})"
            )
    K_s = sp.Matrix(3, 3, lambda r, c: Ks[r, c])
    G, d = {}, {}
    for i in (1, 2):
        G[i] = [
            prog.define(
                f"G{i}_{'xya'[c]}",
                w[i - 1] * (Jq[i][c] - beta_[i] * rho[i] * Jl[i][c]),
                TAG,
                f"slider {i} port row, strut {i} eliminated",
            )
            for c in range(3)
        ]
        # 1 - w_i on its own line: w_i d + (1 - w_i) is then exact for w_i in {0, 1}
        passive = prog.define(f"passive_q{i}", 1 - w[i - 1], TAG, f"1 if slider {i} is passive")
        d[i] = prog.define(
            f"dq{i}",
            w[i - 1] * (alpha_[i] - beta_[i] ** 2 * rho[i]) + passive,
            TAG,
            f"slider {i} port compliance after strut {i} (m/N); 1 if passive",
        )
    names = {
        "adj": "adjKs",
        "det": "detKs",
        "n": "nG",
        "Xu": "Xu",
        "Xv": "Xv",
        "num": "Cnum",
        "Delta": "Delta",
        "X": "C",
        "F": "Fq",
    }
    out.C, Fq, out.Delta = bordered_solve(prog, K_s, G[1], G[2], d[1], d[2], names)
    out.K = sp.Matrix(3, 3, lambda r, c: K_s[r, c] + sum(G[i][r] * G[i][c] / d[i] for i in (1, 2)))
    out.chain = {"uu": alpha_, "ur": beta_, "rr": gamma_, "rho": rho, "d": d, "G": G}

    # -- deflection and forces under the load g = Q_ext - Q ------------------------------------
    gv = [
        prog.define(
            f"g_{c}",
            e,
            TAG,
            f"load the springs take up, Q_ext - Q ({'N m' if c == 'alpha' else 'N'})",
        )
        for c, e in zip(("x", "y", "alpha"), g)
    ]
    dp = [
        prog.define(
            f"dp_{c}",
            sum(out.C[r, k] * gv[k] for k in range(3)),
            TAG,
            f"platform displacement d{c} ({'rad' if c == 'alpha' else 'm'})",
        )
        for r, c in enumerate(("x", "y", "alpha"))
    ]
    out.dp = dp
    # element forces, tension positive: f_q on the slider ports, f_l on the strut ports
    f_q = {
        i: prog.define(
            f"fq{i}",
            sum(Fq[i - 1, k] * gv[k] for k in range(3)),
            TAG,
            f"drive {i} tension (N), 0 if passive",
        )
        for i in (1, 2)
    }
    f_l = {}
    for i in (1, 2, 3):
        coupling = beta_[i] * f_q[i] if i < 3 else 0
        f_l[i] = prog.define(
            f"fl{i}",
            rho[i] * (sum(Jl[i][k] * dp[k] for k in range(3)) - coupling),
            TAG,
            f"strut {i} tension (N), 0 if absent",
        )
    # actuator forces: positive tau pushes a slider up / a strut longer (MODEL.md)
    tension = [f_q[1], f_q[2], f_l[1], f_l[2], f_l[3]]
    out.tau = [
        prog.define(
            f"tauK{j + 1}",
            -tension[j],
            TAG,
            f"force of actuator {JOINT_NAMES[j]}, stiffness model (N)",
        )
        for j in range(5)
    ]
    # slider i in equilibrium along its column: drive, link and strut tensions times the
    # slider coefficients of their elongations sum to zero
    T = sp.Symbol("T_unknown", real=True)
    s_unknown = sp.Symbol("s_unknown", real=True)
    out.link_force, out.slider_deviation = [], []
    for i in (1, 2):
        ls, ss = rows["link"][i][3], rows["strut"][i][3]
        T_i = sp.solve(sp.Eq(f_q[i] + T * ls + f_l[i] * ss, 0), T)[0]
        link = prog.define(f"T_link{i}", T_i, TAG, f"link {i} tension (N)")
        out.link_force.append(link)
        # link elongation = tension x compliance, and = its row times (dp, s_i)
        elong = sum(rows["link"][i][k] * dp[k] for k in range(3)) + ls * s_unknown
        s_i = sp.solve(sp.Eq(elong, link * c_L), s_unknown)[0]
        out.slider_deviation.append(
            prog.define(
                f"s_dev{i}", s_i, TAG, f"slider {i} deviation from its commanded position (m)"
            )
        )

    # -- Eq. 49 with its least squares weighted by the strut chain stiffnesses 1/c_S,i ----------
    U, u, uJ = deform["U"], deform["u"], deform["u_joint"]
    num = sp.Add(*[w[i + 1] * U[i - 1] * (u[i - 1] + uJ[i - 1]) / c_S[i] for i in (1, 2, 3)])
    den = sp.Add(*[w[i + 1] * U[i - 1] ** 2 / c_S[i] for i in (1, 2, 3)])
    out.d_alpha_weighted = prog.define(
        "d_alpha_weighted",
        num / den,
        "Eq. 49, weighted",
        "angular deformation, least squares weighted by the strut chain stiffnesses (rad)",
    )
    return out
