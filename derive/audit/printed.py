"""The paper's numbered equations, Eqs. 1-50, transcribed as printed (typos included).

Every equation is a :class:`PrintedEquation`: its LaTeX as printed, a note on how the printed
symbols are read, and three kinds of *readings*, each a function of the quantities the equation
takes from elsewhere (a :class:`Given`) returning, for every index label (``"i=1"``, ...), a SymPy
matrix in MODEL.md's symbols (or a pair ``(lhs, rhs)`` for a relation):

- ``printed``: the literal reading;
- ``conventions``: candidate readings under a stated change of sign or reference;
- ``corrected``: the corrected form.

Nothing here says whether a reading is right: :mod:`derive.audit.compare` compares every
reading with the project's derivation and computes the verdict.

Symbols and the paper's conventions
-----------------------------------
Angles are carried by their sines and cosines, as in :mod:`derive.model.geometry`: ``sb1, cb1``
for beta_1, ``sphi1, cphi1`` for phi_1, ``sa, ca`` for alpha. Rates and accelerations of the
staged quantities use the program's names (``bd1`` = d beta_1/dt, ``phidd1``, ``qd1``, ``ld1``,
``vB_x``, ``aB_y``, ...). The paper leaves the orientation of its vectors to its Fig. 1, which is
missing; it is read off the printed equations:

- ``n_i = (-sin beta_i, cos beta_i)`` from A_i to D_i (Eq. 2 with Eqs. 4 and 11);
- ``s_i = (-sin phi_i, cos phi_i)`` from B_i to E_i (Eq. 3 with Eqs. 12-13 and Eq. 15);
  both as in MODEL.md. Eqs. 46-47 write ``[sin phi_i, -cos phi_i]``, i.e. ``-s_i``;
- ``J_i`` is the i-th row of ``J`` (5x3) (the columns of the printed 3x5 matrix ``J^T``);
- ``e_1, e_2, e_3`` are column vectors, so ``[e_1, e_2]^T`` is the 2x3 matrix with rows
  ``e_1^T, e_2^T``; ``r'_A = 0`` (A is the origin of ``O'x'y'``); ``g = [0, -g]^T``;
- a product ``a b c`` of a vector, ``E`` and a vector is read as the scalar ``a^T E c``;
- the pivots are the paper's (Section 2.3): E_i for a slider and an upper strut part, D_i for a
  link, B_i for a lower strut part, A for the platform; the paper's ``q_3`` (strut 3 has no
  slider: E_3 is fixed) is read as ``q_3 = const``.

Each equation is checked locally: the quantities it takes from other equations (rates, link
Jacobians, wrenches) are given their derived values, so an error is reported where it is printed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp

from ..model.symbols import GRAVITY, RATE, TAU, WRENCH, P, alphad, alphadd, x, xd, xdd, y, yd, ydd

#: Table 1 of the paper as printed (SI units), then MODEL.md's defaults for k and g.
TABLE_1 = {
    "l0": 0.25,
    "L1": 1.15,
    "L2": 1.15,
    "h": 0.25,
    "H": 3.0,
    "d": 1.17,
    "l11": 1.0,
    "l21": 1.0,
    "l31": 1.0,
    "l12": 0.5,
    "l22": 0.5,
    "l32": 0.5,
    "I21": 105.6,
    "I22": 105.6,
    "I31": 7.2,
    "I32": 7.2,
    "I33": 7.2,
    "I41": 4.27,
    "I42": 4.27,
    "I43": 4.27,
    "IN": 10.12,
    "m11": 120.0,
    "m12": 120.0,
    "m21": 220.0,
    "m22": 220.0,
    "m31": 60.0,
    "m32": 60.0,
    "m33": 60.0,
    "m41": 20.0,
    "m42": 20.0,
    "m43": 20.0,
    "mN": 150.0,
    "E0": 2.1e11,
    "SA": 1.5e-3,
    "k": 1.0e8,
    "g": 9.8,
}


class Unreadable(Exception):
    """A printed form that cannot be evaluated as a formula; the message says why."""


@dataclass
class Given:
    """The quantities an equation takes from other equations (from the project's derivation).

    ``J`` is the 5x3 Jacobian; ``H``, ``G``, ``F``, ``M``, ``v``, ``omega`` map a body name
    (``slider1``, ``link2``, ``upper3``, ``lower1``, ``platform``) to its link Jacobians (2x3,
    1x3), inertial force (2x1) and moment about its pivot, pivot velocity (2x1) and angular
    velocity. ``U`` holds the compatibility column U_i (Eq. 44), ``u``/``uJ`` the strut and joint
    deformations, ``d_alpha`` the angular deformation.
    """

    J: sp.Matrix
    H: dict
    G: dict
    F: dict
    M: dict
    v: dict
    omega: dict
    U: list
    u: list
    uJ: list
    d_alpha: sp.Expr

    def body(self, j, i):
        """Name of the paper's body (j, i): j = 1 slider, 2 link, 3 upper part, 4 lower part."""
        kinds = {
            1: ("slider", (1, 2)),
            2: ("link", (1, 2)),
            3: ("upper", (1, 2, 3)),
            4: ("lower", (1, 2, 3)),
        }
        kind, idx = kinds.get(j, (None, ()))
        if i not in idx:
            raise Unreadable(
                f"body ({j}, {i}) does not exist (sliders and links are i = 1, 2, "
                f"strut parts i = 1, 2, 3)"
            )
        return f"{kind}{i}"


Reading = Callable[[Given], dict]


@dataclass
class PrintedEquation:
    """One numbered equation of the paper and its readings (see the module docstring)."""

    number: int
    latex: str
    quantity: str
    reading: str
    printed: Reading
    conventions: list = field(default_factory=list)  # [(description, Reading)]
    corrected: tuple | None = None  # (corrected form, Reading)
    remark: str = ""  # what the error or convention amounts to


# -- the paper's symbols in MODEL.md's ------------------------------------------------------
def S(name):
    """A staged quantity of the derivation by its program name (e.g. ``S('sphi1')``)."""
    return sp.Symbol(name, real=True)


E = sp.Matrix([[0, -1], [1, 0]])
R = sp.Matrix([[S("ca"), -S("sa")], [S("sa"), S("ca")]])
rB_local = sp.Matrix([0, P["l0"]])  # r'_B = [0, l0]
rA_local = sp.Matrix([0, 0])  # r'_A: A is the origin of O'x'y'
e1, e2, e3 = (sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1]))
e12T = sp.Matrix.hstack(e1, e2).T  # [e1, e2]^T, 2x3
g_vec = GRAVITY
r_A, rd_A, rdd_A = sp.Matrix([x, y]), sp.Matrix([xd, yd]), sp.Matrix([xdd, ydd])
pdot = sp.Matrix(RATE)


def sb(i):
    return S(f"sb{i}")


def cb(i):
    return S(f"cb{i}")


def tb(i):
    return sb(i) / cb(i)


def sphi(i):
    return S(f"sphi{i}")


def cphi(i):
    return S(f"cphi{i}")


def L(i):
    return P[f"L{i}"]


def l(i):
    return S(f"l{i}")


def q(i):
    return S(f"q{i}")


def bd(i):
    return S(f"bd{i}")


def bdd(i):
    return S(f"bdd{i}")


def phid(i):
    return S(f"phid{i}")


def phidd(i):
    return S(f"phidd{i}")


def ld(i):
    return S(f"ld{i}")


def qd(i):
    return S(f"qd{i}") if i < 3 else sp.S.Zero  # q_3: E_3 is fixed


def qdd(i):
    return S(f"qdd{i}") if i < 3 else sp.S.Zero


def n(i):
    return sp.Matrix([-sb(i), cb(i)])


def s(i):
    return sp.Matrix([-sphi(i), cphi(i)])


def c(i):
    return -P["d"] / 2 if i == 1 else P["d"] / 2


vB = sp.Matrix([S("vB_x"), S("vB_y")])
aB = sp.Matrix([S("aB_x"), S("aB_y")])


def a_E(i):
    """Eq. 31: acceleration of D_i and E_i (E_3 is fixed)."""
    return sp.Matrix([0, qdd(i)])


def a_u(i):
    return sp.Matrix([S(f"a_upper{i}_x"), S(f"a_upper{i}_y")])


def a_l(i):
    return sp.Matrix([S(f"a_lower{i}_x"), S(f"a_lower{i}_y")])


def dot(a, b):
    """a^T b of two column vectors, as a scalar."""
    return (a.T * b)[0, 0]


def m1(e):
    """A scalar as a 1x1 matrix."""
    return sp.Matrix([[e]])


def each(indices, fn):
    """{'i=k': fn(k)} over ``indices``."""
    return {f"i={i}": fn(i) for i in indices}


# -- the equations ----------------------------------------------------------------------------
def _equations():
    eqs = []

    def add(*a, **k):
        eqs.append(PrintedEquation(*a, **k))

    # ---- 2.1 Position analysis ------------------------------------------------------------
    add(
        1,
        r"\mathbf{r}_{B_i} = \mathbf{r}_{A_i} + \mathbf{R}\mathbf{r}'_{B_i},\quad "
        r"\mathbf{r}'_{B_i} = [0, l_0]^T",
        "r_B",
        "R is the rotation matrix printed after Eq. 1.",
        lambda G: {"": r_A + R * rB_local},
    )
    add(
        2,
        r"\mathbf{r}_{D_i} = \mathbf{r}_{A_i} + L_i \mathbf{n}_i",
        "r_D",
        "n_i is not given in components; n_i = (-sin beta_i, cos beta_i), from A_i to D_i, is "
        "what Eqs. 4 and 11 imply.",
        lambda G: each((1, 2), lambda i: r_A + L(i) * n(i)),
    )
    add(
        3,
        r"\mathbf{r}_{E_i} = \mathbf{r}_{B_i} + l_i \mathbf{s}_i",
        "r_E",
        "s_i is not given in components; s_i = (-sin phi_i, cos phi_i), from B_i to E_i, is "
        "what Eqs. 12-13 imply.",
        lambda G: each((1, 2, 3), lambda i: sp.Matrix([S("B_x"), S("B_y")]) + l(i) * s(i)),
    )
    for k, i in ((4, 1), (5, 2)):
        add(
            k,
            rf"q_{i} = y + L_{i} \cos \beta_{i}",
            f"q_{i}",
            "",
            (lambda i: lambda G: {"": m1(y + L(i) * cb(i))})(i),
        )

    def strut_len(i, sign):
        bx = x - P["l0"] * S("sa")
        by = y + P["l0"] * S("ca")
        dx = {1: bx + P["d"] / 2, 2: bx - P["d"] / 2, 3: bx}[i]
        dy = {1: by - q(1) - P["h"], 2: by - q(2) - P["h"], 3: by - P["H"]}[i]
        return m1(sp.sqrt(dx**2 + sign * dy**2))

    texts = {
        1: r"l_1 = \sqrt{(x - l_0 \sin \alpha + \tfrac{d}{2})^2 - (y + l_0 \cos \alpha - q_1 - h)^2}",
        2: r"l_2 = \sqrt{(x - l_0 \sin \alpha - \tfrac{d}{2})^2 - (y + l_0 \cos \alpha - q_2 - h)^2}",
        3: r"l_3 = \sqrt{(x - l_0 \sin \alpha)^2 - (y + l_0 \cos \alpha - H)^2}",
    }
    for i in (1, 2, 3):
        add(
            5 + i,
            texts[i],
            f"l_{i}",
            "The radicand is evaluated over the complex numbers where it is negative.",
            (lambda i: lambda G: {"": strut_len(i, -1)})(i),
            corrected=(
                texts[i].replace(")^2 - (", ")^2 + ("),
                (lambda i: lambda G: {"": strut_len(i, +1)})(i),
            ),
        )

    # ---- 2.2 Velocity analysis ------------------------------------------------------------
    add(
        9,
        r"\dot{\mathbf{r}}_{B_i} = \dot{\mathbf{r}}_{A_i} + \dot\alpha \mathbf{E} \mathbf{r}'_{B_i}",
        "v_B",
        "",
        lambda G: {"": rd_A + alphad * E * rB_local},
        corrected=(
            r"\dot{\mathbf{r}}_{B} = \dot{\mathbf{r}}_{A} + \dot\alpha \mathbf{E}\mathbf{R}\mathbf{r}'_{B}",
            lambda G: {"": rd_A + alphad * E * R * rB_local},
        ),
    )
    add(
        10,
        r"\dot q_i = \dot y - L_i \dot\beta_i \sin \beta_i",
        "qdot_i",
        "",
        lambda G: each((1, 2), lambda i: m1(yd - L(i) * bd(i) * sb(i))),
    )
    add(
        11,
        r"\dot\beta_i = \frac{\dot x}{L_i \cos \beta_i}",
        "betadot_i",
        "",
        lambda G: each((1, 2), lambda i: m1(xd / (L(i) * cb(i)))),
    )
    add(
        12,
        r"\dot l_i = \dot x_{B_i} \sin \varphi_i + (\dot q_i - \dot y_{B_i}) \cos \varphi_i",
        "ldot_i",
        "q_3 is not defined: E_3 is fixed, so qdot_3 = 0.",
        lambda G: each((1, 2, 3), lambda i: m1(vB[0] * sphi(i) + (qd(i) - vB[1]) * cphi(i))),
    )
    add(
        13,
        r"\dot\varphi_i = \frac{\dot x \cos \varphi_i + (\dot y - \dot q_i) \sin \varphi_i}{l_i}",
        "phidot_i",
        "qdot_3 = 0 (E_3 fixed).",
        lambda G: each((1, 2, 3), lambda i: m1((xd * cphi(i) + (yd - qd(i)) * sphi(i)) / l(i))),
        corrected=(
            r"\dot\varphi_i = \frac{\dot x_{B_i} \cos \varphi_i + (\dot y_{B_i} - \dot q_i) "
            r"\sin \varphi_i}{l_i}",
            lambda G: each(
                (1, 2, 3), lambda i: m1((vB[0] * cphi(i) + (vB[1] - qd(i)) * sphi(i)) / l(i))
            ),
        ),
    )

    # ---- 2.3 Jacobian -----------------------------------------------------------------------
    add(
        14,
        r"\dot{\mathbf{q}} = \mathbf{J} \cdot \dot{\mathbf{p}}",
        "qdot",
        "The definition of J: checked as J pdot against the joint rates of Eqs. 10 and 12.",
        lambda G: {"": G.J * pdot},
    )

    def jac_T(j13, j14, j15, j25=0):
        la, l0 = (S("ca"), S("sa")), P["l0"]
        j3 = [-l0 * la[0] * sphi(i) + l0 * la[1] * cphi(i) for i in (1, 2, 3)]
        return sp.Matrix([[-tb(1), -tb(2), j13, j14, j15], [1, 1, 0, 0, j25], [0, 0, *j3]]).T

    add(
        15,
        r"\mathbf{J} = \begin{bmatrix} -\tan\beta_1 & -\tan\beta_2 & J_{13} & J_{14} & J_{15} \\ "
        r"1 & 1 & 0 & 0 & 0 \\ 0 & 0 & J_{33} & J_{34} & J_{35} \end{bmatrix}^T,\ "
        r"J_{13} = \sin\varphi_1 - \cos\varphi_1 - \tan\beta_1\cos\varphi_1,\ "
        r"J_{14} = \sin\varphi_2 - \cos\varphi_2 - \tan\beta_2\cos\varphi_2,\ "
        r"J_{15} = \sin\varphi_3 - \cos\varphi_3,\ "
        r"J_{3k} = -l_0\cos\alpha\sin\varphi_{k-2} + l_0\sin\alpha\cos\varphi_{k-2}",
        "J",
        "",
        lambda G: {
            "": jac_T(
                sphi(1) - cphi(1) - tb(1) * cphi(1),
                sphi(2) - cphi(2) - tb(2) * cphi(2),
                sphi(3) - cphi(3),
            )
        },
        corrected=(
            r"J_{13} = \sin\varphi_1 - \tan\beta_1\cos\varphi_1,\ "
            r"J_{14} = \sin\varphi_2 - \tan\beta_2\cos\varphi_2,\ J_{15} = \sin\varphi_3,\ "
            r"J_{25} = -\cos\varphi_3 \text{ (printed 0)}",
            lambda G: {
                "": jac_T(sphi(1) - tb(1) * cphi(1), sphi(2) - tb(2) * cphi(2), sphi(3), -cphi(3))
            },
        ),
    )

    def Jrow(G, k):
        return G.J[k - 1, :]  # J_k: the k-th row of J

    add(
        16,
        r"\mathbf{H}_{1i} = [0\ 1] \cdot \mathbf{J}_i",
        "H_1i (slider)",
        "[0 1] is a row (1x2), J_i a row of J (1x3).",
        lambda G: each((1, 2), lambda i: sp.Matrix([[0, 1]]) * Jrow(G, i)),
        corrected=(
            r"\mathbf{H}_{1i} = [0, 1]^T \mathbf{J}_i",
            lambda G: each((1, 2), lambda i: sp.Matrix([0, 1]) * Jrow(G, i)),
        ),
    )
    add(
        17,
        r"\mathbf{G}_{1i} = 0",
        "G_1i (slider)",
        "",
        lambda G: each((1, 2), lambda i: sp.zeros(1, 3)),
    )
    add(
        18,
        r"\mathbf{H}_{2i} = \mathbf{H}_{1i}",
        "H_2i (link)",
        "H_1i as derived (Eq. 16).",
        lambda G: each((1, 2), lambda i: G.H[f"slider{i}"]),
    )
    add(
        19,
        r"\mathbf{G}_{2i} = \left[\frac{1}{L_i \cos\beta_i}, 0\right] \cdot "
        r"([\mathbf{e}_1, \mathbf{e}_2]^T + \mathbf{E}\mathbf{R}\mathbf{r}'_{A_i}\mathbf{e}_3^T)",
        "G_2i (link)",
        "r'_A = 0, so the second term vanishes.",
        lambda G: each(
            (1, 2),
            lambda i: sp.Matrix([[1 / (L(i) * cb(i)), 0]]) * (e12T + E * R * rA_local * e3.T),
        ),
    )
    add(
        20,
        r"\mathbf{H}_{3i} = [0, 1]^T \cdot \mathbf{J}_i,\ i = 1, 2, 3",
        "H_3i (upper part)",
        "For i = 3, J_3 is the row of l_1.",
        lambda G: each((1, 2, 3), lambda i: sp.Matrix([0, 1]) * Jrow(G, i)),
        corrected=(
            r"\mathbf{H}_{3i} = [0, 1]^T \mathbf{J}_i\ (i = 1, 2),\ \mathbf{H}_{33} = 0",
            lambda G: each(
                (1, 2, 3), lambda i: sp.Matrix([0, 1]) * Jrow(G, i) if i < 3 else sp.zeros(2, 3)
            ),
        ),
    )

    def G3(G, i, k):
        base = sp.Matrix([[cphi(i) / l(i), sphi(i) / l(i)]]) * (e12T + E * R * rB_local * e3.T)
        return base if k is None else base - sphi(i) / l(i) * Jrow(G, k)

    add(
        21,
        r"\mathbf{G}_{3i} = \left[\frac{\cos\varphi_i}{l_i}, \frac{\sin\varphi_i}{l_i}\right] "
        r"\cdot ([\mathbf{e}_1, \mathbf{e}_2]^T + \mathbf{E}\mathbf{R}\mathbf{r}'_{B_i}\mathbf{e}_3^T)"
        r" - \frac{\sin\varphi_i}{l_i} \cdot \mathbf{J}_{i+2}",
        "G_3i (upper part)",
        "J_{i+2} is the row of l_i.",
        lambda G: each((1, 2, 3), lambda i: G3(G, i, i + 2)),
        corrected=(
            r"\mathbf{G}_{3i} = \left[\frac{\cos\varphi_i}{l_i}, \frac{\sin\varphi_i}{l_i}\right]"
            r"([\mathbf{e}_1, \mathbf{e}_2]^T + \mathbf{E}\mathbf{R}\mathbf{r}'_{B}\mathbf{e}_3^T)"
            r" - \frac{\sin\varphi_i}{l_i}\mathbf{J}_i\ (i = 1, 2;\ \text{no last term for } i = 3)",
            lambda G: each((1, 2, 3), lambda i: G3(G, i, i if i < 3 else None)),
        ),
    )
    add(
        22,
        r"\mathbf{H}_{4i} = [\mathbf{e}_1, \mathbf{e}_2]^T + \mathbf{E}\mathbf{R}\mathbf{r}'_{B_i}"
        r"\mathbf{e}_3^T",
        "H_4i (lower part)",
        "",
        lambda G: each((1, 2, 3), lambda i: e12T + E * R * rB_local * e3.T),
    )
    add(
        23,
        r"\mathbf{G}_{4i} = \mathbf{G}_{3i}",
        "G_4i (lower part)",
        "G_3i as derived (Eq. 21).",
        lambda G: each((1, 2, 3), lambda i: G.G[f"upper{i}"]),
    )
    add(
        24,
        r"\mathbf{H}_N = [\mathbf{e}_1, \mathbf{e}_2]^T",
        "H_N (platform)",
        "",
        lambda G: {"": e12T},
    )
    add(25, r"\mathbf{G}_N = \mathbf{e}_3^T", "G_N (platform)", "", lambda G: {"": e3.T})

    # ---- 3.1 Acceleration analysis --------------------------------------------------------
    add(
        26,
        r"\ddot{\mathbf{r}}_{B_i} = \ddot{\mathbf{r}}_{A_i} + \ddot\alpha \mathbf{E}\mathbf{R}"
        r"\mathbf{r}'_{B_i} - \dot\alpha^2 \mathbf{E}\mathbf{R}\mathbf{r}'_{B_i}",
        "a_B",
        "",
        lambda G: {"": rdd_A + alphadd * E * R * rB_local - alphad**2 * E * R * rB_local},
        corrected=(
            r"\ddot{\mathbf{r}}_{B} = \ddot{\mathbf{r}}_{A} + \ddot\alpha \mathbf{E}\mathbf{R}"
            r"\mathbf{r}'_{B} - \dot\alpha^2 \mathbf{R}\mathbf{r}'_{B}",
            lambda G: {"": rdd_A + alphadd * E * R * rB_local - alphad**2 * R * rB_local},
        ),
    )
    add(
        27,
        r"\ddot q_i = \ddot y - L_i \ddot\beta_i \sin\beta_i - L_i \dot\beta_i \cos\beta_i",
        "qddot_i",
        "",
        lambda G: each((1, 2), lambda i: m1(ydd - L(i) * bdd(i) * sb(i) - L(i) * bd(i) * cb(i))),
        corrected=(
            r"\ddot q_i = \ddot y - L_i \ddot\beta_i \sin\beta_i - L_i \dot\beta_i^2 \cos\beta_i",
            lambda G: each(
                (1, 2), lambda i: m1(ydd - L(i) * bdd(i) * sb(i) - L(i) * bd(i) ** 2 * cb(i))
            ),
        ),
    )

    def ldd(i, k):
        return m1(
            aB[0] * sphi(i)
            + vB[0] * phid(i) * cphi(i)
            + (qdd(k) - aB[1]) * cphi(k)
            - (qd(i) - vB[1]) * phid(i) * sphi(i)
        )

    add(
        28,
        r"\ddot l_i = \ddot x_{B_i}\sin\varphi_i + \dot x_{B_i}\dot\varphi_i\cos\varphi_i + "
        r"(\ddot q_2 - \ddot y_{B_i})\cos\varphi_2 - (\dot q_i - \dot y_{B_i})\dot\varphi_i\sin\varphi_i",
        "lddot_i",
        "q_3 = const (E_3 fixed).",
        lambda G: each((1, 2, 3), lambda i: ldd(i, 2)),
        corrected=(
            r"\ddot l_i = \ddot x_{B_i}\sin\varphi_i + \dot x_{B_i}\dot\varphi_i\cos\varphi_i + "
            r"(\ddot q_i - \ddot y_{B_i})\cos\varphi_i - (\dot q_i - \dot y_{B_i})\dot\varphi_i\sin\varphi_i",
            lambda G: each((1, 2, 3), lambda i: ldd(i, i)),
        ),
    )
    add(
        29,
        r"\ddot\beta_i = \frac{\ddot x L_i \cos\beta_i + \dot x \tan\beta_i}{L_i^2 \cos^2\beta_i}",
        "betaddot_i",
        "",
        lambda G: each(
            (1, 2), lambda i: m1((xdd * L(i) * cb(i) + xd * tb(i)) / (L(i) ** 2 * cb(i) ** 2))
        ),
        corrected=(
            r"\ddot\beta_i = \frac{\ddot x L_i \cos\beta_i + \dot x^2 \tan\beta_i}{L_i^2 \cos^2\beta_i}",
            lambda G: each(
                (1, 2),
                lambda i: m1((xdd * L(i) * cb(i) + xd**2 * tb(i)) / (L(i) ** 2 * cb(i) ** 2)),
            ),
        ),
    )

    def phdd(i, v, a):
        return m1(
            (
                a[0] * cphi(i)
                - v[0] * phid(i) * sphi(i)
                + (a[1] - qdd(i)) * sphi(i)
                + (v[1] - qd(i)) * phid(i) * cphi(i)
                - phid(i) * ld(i)
            )
            / l(i)
        )

    add(
        30,
        r"\ddot\varphi_i = \frac{\ddot x\cos\varphi_i - \dot x\dot\varphi_i\sin\varphi_i + "
        r"(\ddot y - \ddot q_i)\sin\varphi_i + (\dot y - \dot q_i)\dot\varphi_i\cos\varphi_i - "
        r"\dot\varphi_i \dot l_i}{l_i}",
        "phiddot_i",
        "q_3 = const (E_3 fixed).",
        lambda G: each((1, 2, 3), lambda i: phdd(i, rd_A, rdd_A)),
        corrected=(
            r"\ddot\varphi_i = \frac{\ddot x_{B_i}\cos\varphi_i - \dot x_{B_i}\dot\varphi_i\sin"
            r"\varphi_i + (\ddot y_{B_i} - \ddot q_i)\sin\varphi_i + (\dot y_{B_i} - \dot q_i)"
            r"\dot\varphi_i\cos\varphi_i - \dot\varphi_i \dot l_i}{l_i}",
            lambda G: each((1, 2, 3), lambda i: phdd(i, vB, aB)),
        ),
    )
    add(
        31,
        r"\mathbf{a}_{D_i} = \mathbf{a}_{E_i} = [0, 1]^T \ddot q_i",
        "a_D = a_E",
        "",
        lambda G: each((1, 2), lambda i: sp.Matrix([0, 1]) * qdd(i)),
    )

    # ---- 3.2 Inertial forces and moments --------------------------------------------------
    add(
        32,
        r"\mathbf{F}_{1i} = -m_{1i}(\mathbf{a}_{E_i} - \mathbf{g})",
        "F_1i (slider)",
        "",
        lambda G: each((1, 2), lambda i: -P[f"m1{i}"] * (a_E(i) - g_vec)),
    )
    add(33, r"\mathbf{M}_{1i} = 0", "M_1i (slider)", "", lambda G: each((1, 2), lambda i: m1(0)))

    def F2(i, nn):
        m, Li = P[f"m2{i}"], L(i)
        return -m * (a_E(i) + bdd(i) * Li * E * nn / 2 - bd(i) ** 2 * Li * nn / 2 - g_vec)

    def M2(i, nn):
        return m1(-P[f"I2{i}"] * bdd(i) + P[f"m2{i}"] * L(i) * dot(nn, E * (a_E(i) - g_vec)) / 2)

    flip_n = "n_i reversed: n_i = (A_i - D_i)/L_i, from D_i to A_i (opposite to Eq. 2)"
    add(
        34,
        r"\mathbf{F}_{2i} = -m_{2i}\left(\mathbf{a}_{D_i} + \frac{\ddot\beta_i L_i \mathbf{E}"
        r"\mathbf{n}_i}{2} - \frac{\dot\beta_i^2 L_i \mathbf{n}_i}{2} - \mathbf{g}\right)",
        "F_2i (link)",
        "n_i as in Eq. 2.",
        lambda G: each((1, 2), lambda i: F2(i, n(i))),
        conventions=[(flip_n, lambda G: each((1, 2), lambda i: F2(i, -n(i))))],
    )
    add(
        35,
        r"\mathbf{M}_{2i} = -I_{2i}\ddot\beta_i + \frac{m_{2i} L_i \mathbf{n}_i \mathbf{E}"
        r"(\mathbf{a}_{D_i} - \mathbf{g})}{2}",
        "M_2i (link)",
        "n_i E (a - g) read as n_i^T E (a - g); n_i as in Eq. 2.",
        lambda G: each((1, 2), lambda i: M2(i, n(i))),
        conventions=[(flip_n, lambda G: each((1, 2), lambda i: M2(i, -n(i))))],
    )

    def F3(i, ss):
        m, li1 = P[f"m3{i}"], P[f"l{i}1"]
        return -m * (a_E(i) + phidd(i) * li1 * E * ss / 2 - phid(i) ** 2 * li1 * ss / 2 - g_vec)

    def M3(i, ss):
        return m1(
            -P[f"I3{i}"] * phidd(i) + P[f"m3{i}"] * P[f"l{i}1"] * dot(ss, E * (a_E(i) - g_vec)) / 2
        )

    def F4(i, ss):
        m, li2 = P[f"m4{i}"], P[f"l{i}2"]
        return -m * (aB - phidd(i) * li2 * E * ss / 2 + phid(i) ** 2 * li2 * ss / 2 - g_vec)

    def M4(i, ss):
        return m1(
            -P[f"I4{i}"] * phidd(i) - P[f"m4{i}"] * P[f"l{i}2"] * dot(ss, E * (aB - g_vec)) / 2
        )

    flip_s = (
        "s_i reversed: s_i = (sin phi_i, -cos phi_i), from E_i to B_i (opposite to Eq. 3; "
        "the vector Eqs. 46-47 write out)"
    )
    for k, fn, tex, name in (
        (
            36,
            F3,
            r"\mathbf{F}_{3i} = -m_{3i}\left(\mathbf{a}_{E_i} + \frac{\ddot\phi_i l_{i1}\mathbf{E}"
            r"\mathbf{s}_i}{2} - \frac{\dot\phi_i^2 l_{i1}\mathbf{s}_i}{2} - \mathbf{g}\right)",
            "F_3i (upper part)",
        ),
        (
            37,
            M3,
            r"\mathbf{M}_{3i} = -I_{3i}\ddot\phi_i + \frac{m_{3i} l_{i1}\mathbf{s}_i\mathbf{E}"
            r"(\mathbf{a}_{E_i} - \mathbf{g})}{2}",
            "M_3i (upper part)",
        ),
        (
            38,
            F4,
            r"\mathbf{F}_{4i} = -m_{4i}\left(\mathbf{a}_{B_i} - \frac{\ddot\phi_i l_{i2}\mathbf{E}"
            r"\mathbf{s}_i}{2} + \frac{\dot\phi_i^2 l_{i2}\mathbf{s}_i}{2} - \mathbf{g}\right)",
            "F_4i (lower part)",
        ),
        (
            39,
            M4,
            r"\mathbf{M}_{4i} = -I_{4i}\ddot\phi_i - \frac{m_{4i} l_{i2}\mathbf{s}_i\mathbf{E}"
            r"(\mathbf{a}_{B_i} - \mathbf{g})}{2}",
            "M_4i (lower part)",
        ),
    ):
        note = "s_i as in Eq. 3; a_E3 = 0 (E_3 fixed)."
        if k in (37, 39):
            note = "s_i E (a - g) read as s_i^T E (a - g); " + note
        add(
            k,
            tex,
            name,
            note,
            (lambda fn: lambda G: each((1, 2, 3), lambda i: fn(i, s(i))))(fn),
            conventions=[
                (flip_s, (lambda fn: lambda G: each((1, 2, 3), lambda i: fn(i, -s(i))))(fn))
            ],
        )

    RrB = R * rB_local

    def FN(r):
        return -P["mN"] * (rdd_A - alphadd * E * r / 2 + alphad**2 * r / 2 - g_vec)

    def MN(r):
        return m1(-P["IN"] * alphadd - P["mN"] * dot(r, E * (rdd_A - g_vec)) / 2)

    add(
        40,
        r"\mathbf{F}_N = -m_N\left(\mathbf{a}_{A_i} - \frac{\ddot\alpha\mathbf{E}\mathbf{R}"
        r"\mathbf{r}'_{B_i}}{2} + \frac{\dot\alpha^2\mathbf{R}\mathbf{r}'_{B_i}}{2} - \mathbf{g}\right)",
        "F_N (platform)",
        "Pivot A; r'_B = [0, l0] (Eq. 1).",
        lambda G: {"": FN(RrB)},
        corrected=(
            r"\mathbf{F}_N = -m_N\left(\mathbf{a}_{A} + \frac{\ddot\alpha\mathbf{E}\mathbf{R}"
            r"\mathbf{r}'_{B}}{2} - \frac{\dot\alpha^2\mathbf{R}\mathbf{r}'_{B}}{2} - \mathbf{g}\right)",
            lambda G: {"": FN(-RrB)},
        ),
    )
    add(
        41,
        r"\mathbf{M}_N = -I_N\ddot\alpha - \frac{m_N\mathbf{R}\mathbf{r}'_{B_i}\mathbf{E}"
        r"(\mathbf{a}_{A_i} - \mathbf{g})}{2}",
        "M_N (platform)",
        "R r'_B E (a - g) read as (R r'_B)^T E (a - g); pivot A.",
        lambda G: {"": MN(RrB)},
        corrected=(
            r"\mathbf{M}_N = -I_N\ddot\alpha + \frac{m_N(\mathbf{R}\mathbf{r}'_{B})^T\mathbf{E}"
            r"(\mathbf{a}_{A} - \mathbf{g})}{2}",
            lambda G: {"": MN(-RrB)},
        ),
    )

    # ---- 3.3 Dynamic equation -------------------------------------------------------------
    bodies_all = [
        f"{k}{i}"
        for k, idx in (
            ("slider", (1, 2)),
            ("link", (1, 2)),
            ("upper", (1, 2, 3)),
            ("lower", (1, 2, 3)),
        )
        for i in idx
    ] + ["platform"]
    dq = sp.Matrix(sp.symbols("Delta_q1:6", real=True))
    qdot = sp.Matrix([qd(1), qd(2), ld(1), ld(2), ld(3)])
    tau = sp.Matrix(TAU)

    def power(G, virtual):
        inertial = sum((dot(G.F[b], G.v[b]) + G.M[b] * G.omega[b] for b in bodies_all), sp.S.Zero)
        return {"": (m1(dot(tau, virtual)), m1(-inertial))}

    add(
        42,
        r"\boldsymbol\tau^T \cdot \Delta\mathbf{q} + \sum_1^n \mathbf{R}_i^T\cdot\mathbf{v}_i + "
        r"\sum_1^n \mathbf{T}_i^T\cdot\boldsymbol\omega_i = 0",
        "virtual work",
        "R_i, T_i: the inertial force and moment of body i about its pivot (Eqs. 32-41), v_i, "
        "omega_i its pivot velocity and angular velocity; checked as tau^T Delta q = -sum(...) with "
        "tau the minimum-norm solution of J^T tau = Q (all five actuators). Delta q (a virtual "
        "displacement) is not a state quantity of the model.",
        lambda G: power(G, dq),
        conventions=[
            ("Delta q read as the virtual velocity qdot (virtual power)", lambda G: power(G, qdot))
        ],
    )

    def inertial_sum(G, pairs):
        total = sp.zeros(3, 1)
        for j, i in pairs:
            b = G.body(j, i)
            total += G.H[b].T * G.F[b] + G.G[b].T * G.M[b]
        return total + G.H["platform"].T * G.F["platform"] + G.G["platform"].T * G.M["platform"]

    printed_pairs = [(j, i) for j in (1, 2) for i in (1, 2, 3, 4)] + [(j, 3) for j in (3, 4)]
    fixed_pairs = [(j, i) for j in (1, 2, 3, 4) for i in (1, 2)] + [(j, 3) for j in (3, 4)]
    sum43 = (
        r"\mathbf{J}^T\boldsymbol\tau + \sum_{j=1}^2\sum_{i=1}^4[\mathbf{H}_{ji}^T, \mathbf{G}_{ji}^T]"
        r"\begin{bmatrix}\mathbf{F}_{ji}\\ \mathbf{M}_{ji}\end{bmatrix} + \sum_{j=3}^4[\mathbf{H}_{j3}^T,"
        r"\mathbf{G}_{j3}^T]\begin{bmatrix}\mathbf{F}_{j3}\\ \mathbf{M}_{j3}\end{bmatrix} + "
        r"[\mathbf{H}_N^T, \mathbf{G}_N^T]\begin{bmatrix}\mathbf{F}_N\\ \mathbf{M}_N\end{bmatrix}"
    )
    read43 = (
        "Checked as J^T tau = -sum(...) against the derived J^T tau = Q; H, G, F, M as "
        "derived (Eqs. 16-41)."
    )
    add(
        43,
        sum43 + " = 0",
        "J^T tau",
        read43,
        lambda G: {"": -inertial_sum(G, printed_pairs)},
        corrected=(
            sum43.replace(r"\sum_{j=1}^2\sum_{i=1}^4", r"\sum_{j=1}^4\sum_{i=1}^2") + " = 0",
            lambda G: {"": -inertial_sum(G, fixed_pairs)},
        ),
    )

    # ---- 3.4 Deformation --------------------------------------------------------------------
    def U_printed():
        return sp.Matrix([P["l0"] * (sphi(i) * S("ca") + cphi(i) * S("sa")) for i in (1, 2, 3)])

    def U_corrected():
        return sp.Matrix([P["l0"] * (S("sa") * cphi(i) - S("ca") * sphi(i)) for i in (1, 2, 3)])

    add(
        44,
        r"[u_1, u_2, u_3]^T = \mathbf{U}\,d\alpha,\ \mathbf{U} = l_0 [\sin\varphi_i\cos\alpha + "
        r"\cos\varphi_i\sin\alpha]_{i=1,2,3}",
        "U",
        "Compared as U, the change of l_i per unit rotation of the platform about A.",
        lambda G: {"": U_printed()},
        corrected=(
            r"\mathbf{U} = l_0 [\sin\alpha\cos\varphi_i - \cos\alpha\sin\varphi_i]_{i=1,2,3} "
            r"\ (= \mathbf{J}_{3,i+2})",
            lambda G: {"": U_corrected()},
        ),
    )
    EA = P["E0"] * P["SA"]

    def forces(i, factor):
        m3, m4 = P[f"m3{i}"], P[f"m4{i}"]
        return (m3 * factor * dot(s(i), g_vec - a_u(i)), m4 * factor * dot(s(i), g_vec - a_l(i)))

    def u45(i, factor):
        fu, fl = forces(i, factor)
        return m1(
            -TAU[i + 1] * l(i) / EA - fu * P[f"l{i}1"] / (2 * EA) + fl * P[f"l{i}2"] / (2 * EA)
        )

    def u48(i, factor):
        fu, fl = forces(i, factor)
        return m1(-(fu + fl) / P["k"])

    add(
        45,
        r"u_i = -\tau_{i+2}\frac{l_i}{E_0 S_A} - m_{3i} l_i s_i(\mathbf{g} - \mathbf{a}^u_{i_i})"
        r"\frac{l_{i1}}{2E_0S_A} + m_{4i} l_i s_i(\mathbf{g} - \mathbf{a}^l_{i_i})\frac{l_{i2}}{2E_0S_A}",
        "u_i",
        "l_i s_i (g - a) read as l_i s_i^T (g - a); a^u, a^l as derived (Eqs. 46-47); "
        "tau_{i+2} the force of strut i.",
        lambda G: each((1, 2, 3), lambda i: u45(i, l(i))),
        corrected=(
            r"u_i = -\tau_{i+2}\frac{l_i}{E_0 S_A} - m_{3i}\mathbf{s}_i^T(\mathbf{g} - \mathbf{a}^u_i)"
            r"\frac{l_{i1}}{2E_0S_A} + m_{4i}\mathbf{s}_i^T(\mathbf{g} - \mathbf{a}^l_i)"
            r"\frac{l_{i2}}{2E_0S_A}",
            lambda G: each((1, 2, 3), lambda i: u45(i, 1)),
        ),
    )

    def acc_centre(i, base, sign, dist):
        w = sp.Matrix([sphi(i), -cphi(i)])
        return base + sign * (dist * phidd(i) * E * w - dist * phid(i) ** 2 * w)

    add(
        46,
        r"\mathbf{a}^u_{i_i} = \mathbf{a}_{E_i} + s_{3i}\ddot\varphi\mathbf{E}[\sin\varphi_i, "
        r"-\cos\varphi_i]^T - s_{3i}\dot\varphi_i^2[\sin\varphi_i, -\cos\varphi_i]^T",
        "a^u_i",
        "phi-double-dot read as that of strut i; s_3i as the text defines it, the distance "
        "from B_i to the centre of the upper part: s_3i = l_i - l_i1/2.",
        lambda G: each((1, 2, 3), lambda i: acc_centre(i, a_E(i), 1, l(i) - P[f"l{i}1"] / 2)),
        corrected=(
            r"s_{3i} = l_{i1}/2 \text{ (the distance from } E_i\text{, not } B_i\text{)}",
            lambda G: each((1, 2, 3), lambda i: acc_centre(i, a_E(i), 1, P[f"l{i}1"] / 2)),
        ),
    )
    add(
        47,
        r"\mathbf{a}^l_{i_i} = \mathbf{a}_{B_i} - s_{4i}\ddot\varphi\mathbf{E}[\sin\varphi_i, "
        r"-\cos\varphi_i]^T + s_{4i}\dot\varphi_i^2[\sin\varphi_i, -\cos\varphi_i]^T",
        "a^l_i",
        "s_4i as the text defines it, the distance from E_i to the centre of the lower "
        "part: s_4i = l_i - l_i2/2.",
        lambda G: each((1, 2, 3), lambda i: acc_centre(i, aB, -1, l(i) - P[f"l{i}2"] / 2)),
        corrected=(
            r"s_{4i} = l_{i2}/2 \text{ (the distance from } B_i\text{, not } E_i\text{)}",
            lambda G: each((1, 2, 3), lambda i: acc_centre(i, aB, -1, P[f"l{i}2"] / 2)),
        ),
    )
    add(
        48,
        r"u^J_i = -\frac{m_{3i} l_i s_i(\mathbf{g} - \mathbf{a}^u_{i_i}) + m_{4i} l_i s_i"
        r"(\mathbf{g} - \mathbf{a}^l_{i_i})}{k}",
        "u^J_i",
        "l_i s_i (g - a) read as l_i s_i^T (g - a); k is not given by the paper (MODEL.md: 1e8 N/m).",
        lambda G: each((1, 2, 3), lambda i: u48(i, l(i))),
        corrected=(
            r"u^J_i = -\frac{m_{3i}\mathbf{s}_i^T(\mathbf{g} - \mathbf{a}^u_i) + m_{4i}"
            r"\mathbf{s}_i^T(\mathbf{g} - \mathbf{a}^l_i)}{k}",
            lambda G: each((1, 2, 3), lambda i: u48(i, 1)),
        ),
    )

    def compat(G, lsq):
        U = sp.Matrix(G.U)
        up = sp.Matrix([G.u[k] + G.uJ[k] for k in range(3)])
        if lsq:
            return {"": (U.T * up, U.T * U * G.d_alpha)}
        return {"": (up, U * G.d_alpha)}

    add(
        49,
        r"[u'_1, u'_2, u'_3]^T = \mathbf{U}\,d\alpha,\ u'_i = u_i + u^J_i",
        "d alpha",
        "Checked for the two-branch machine (all three struts active) at the derived d alpha, "
        "with U, u, u^J as derived.",
        lambda G: compat(G, False),
        conventions=[
            (
                "the overdetermined system read in the least-squares sense, "
                "U^T u' = U^T U d alpha (exact for one active strut); unweighted, it "
                "takes every strut chain as equally stiff, while weighted by the chain "
                "stiffnesses k_i it is the force-controlled counterpart of the stiffness "
                "model (MODEL.md, Stiffness)",
                lambda G: compat(G, True),
            )
        ],
    )

    # ---- 4.2 Payload ------------------------------------------------------------------------
    F_ext = sp.Matrix(WRENCH)
    add(
        50,
        sum43 + r" + \mathbf{F}_{ext} = 0",
        "J^T tau with F_ext",
        read43 + " F_ext read as the wrench (Fx, Fy, Mz) at A added to the generalized force.",
        lambda G: {"": -inertial_sum(G, printed_pairs) - F_ext},
        corrected=(
            sum43.replace(r"\sum_{j=1}^2\sum_{i=1}^4", r"\sum_{j=1}^4\sum_{i=1}^2")
            + r" + \mathbf{F}_{ext} = 0",
            lambda G: {"": -inertial_sum(G, fixed_pairs) - F_ext},
        ),
    )
    return eqs


#: What an error or convention amounts to (commentary; the verdicts are computed).
REMARKS = {
    6: "The sign between the two squares is printed '-' instead of '+'.",
    7: "The sign between the two squares is printed '-' instead of '+'.",
    8: "The sign between the two squares is printed '-' instead of '+'.",
    9: "The printed form omits R: it holds only at alpha = 0 (Eq. 26 has the R).",
    13: "The printed form uses the rates of A where those of B are needed (Eq. 12 uses those of B); it holds only for alpha-dot = 0.",
    15: "The printed -cos(phi_i) in J_13 and J_14 does not belong there, and for strut 3 (E_3 fixed, so l_3 depends on y) the y entry -cos(phi_3) is printed inside J_15 while J_25 is printed 0.",
    16: "Eq. 20 prints the transpose that Eq. 16 lacks.",
    20: "The pivot E_3 of the upper part of strut 3 is fixed, so H_33 = 0; J_3 is the row of l_1.",
    21: "phi_i depends on the slider through q_i, i.e. through J_i (i = 1, 2), not through the strut row J_{i+2}; E_3 is fixed.",
    26: "The centripetal term of B is -alpha-dot^2 R r'_B (E E = -I); the printed E rotates it by 90 degrees.",
    27: "The printed form lacks the square of beta-dot (it is dimensionally inconsistent).",
    28: "The indices of q-double-dot and cos(phi) are printed 2 instead of i.",
    29: "The printed form lacks the square of x-dot (it is dimensionally inconsistent).",
    30: "As Eq. 13: the rates and accelerations of A are printed where those of B are needed.",
    34: "Equivalently: the printed forms use the offset from the centre of mass to the pivot.",
    35: "Equivalently: the printed forms use the offset from the centre of mass to the pivot.",
    36: "Equivalently: the printed forms use the offset from the centre of mass to the pivot.",
    37: "Equivalently: the printed forms use the offset from the centre of mass to the pivot.",
    38: "Equivalently: the printed forms use the offset from the centre of mass to the pivot.",
    39: "Equivalently: the printed forms use the offset from the centre of mass to the pivot.",
    40: "The printed signs are those of the offset from the centre of mass to A; Eq. 1 fixes R r'_B from A to B, so no convention explains them.",
    41: "As Eq. 40: the printed sign is that of the offset from the centre of mass to A.",
    43: "The limits of the double sum are swapped: j (the kind of body) runs over 1..4 and i over 1, 2.",
    44: "U_i is the alpha column of J, printed correctly in Eq. 15 as J_{3,i+2}; the printed U equals it with phi_i replaced by -phi_i.",
    45: "The extra factor l_i makes the inertial terms m^2, not m (MODEL.md reads l_i s_i as s_i^T).",
    46: "The text's definitions of s_3i and s_4i have B_i and E_i swapped.",
    47: "The text's definitions of s_3i and s_4i have B_i and E_i swapped.",
    48: "As Eq. 45: the extra factor l_i makes the joint deformation m^2, not m.",
    50: "As Eq. 43: the limits of the double sum are swapped.",
}


def _with_remarks(eqs):
    for e in eqs:
        e.remark = REMARKS.get(e.number, "")
    return eqs


#: Eqs. 1-50 in order.
EQUATIONS = {e.number: e for e in _with_remarks(_equations())}
assert sorted(EQUATIONS) == list(range(1, 51)), sorted(set(range(1, 51)) - set(EQUATIONS))
