"""Position analysis, Eqs. 1-8: joint coordinates and link angles from the pose p = (x, y, alpha).

Geometry (MODEL.md): A = (x, y); B = A + R(alpha) (0, l0) (Eq. 1); link i joins A to
D_i = (c_i, q_i) with D_i - A = L_i n_i, n_i = (-sin beta_i, cos beta_i) (Eq. 2); strut i joins
B to E_i with E_i - B = l_i s_i, s_i = (-sin phi_i, cos phi_i) (Eq. 3); E_i = (c_i, q_i + h) for
i = 1, 2 and E_3 = (0, H).

Angles are carried by their sine and cosine (``sb1, cb1``: beta_1; ``sphi1, cphi1``: phi_1), so
no inverse trigonometric function enters the kernels.
"""

from types import SimpleNamespace

import sympy as sp

from .layout import PAPER
from .symbols import P, alpha, alphad, column_x, x, y


def position_analysis(prog, layout=PAPER):
    """Add Eqs. 1-8 to ``prog`` for the struts of ``layout``; return the position-level
    quantities (``B``: the paper's B; ``Bp[j]``: strut j's lower joint, ``point[j]`` its name)."""
    l0 = P["l0"]
    s = SimpleNamespace(layout=layout)
    s.ca = prog.define("ca", sp.cos(alpha), "Eq. 1", "cos(alpha)")
    s.sa = prog.define("sa", sp.sin(alpha), "Eq. 1", "sin(alpha)")
    prog.set_rate(s.ca, -s.sa * alphad)
    prog.set_rate(s.sa, s.ca * alphad)
    s.A = sp.Matrix([x, y])
    # Eq. 1: r_B = r_A + R r'_B, r'_B = (0, l0)
    s.RrB = sp.Matrix([-l0 * s.sa, l0 * s.ca])
    s.Bp, s.point = {}, {}
    if layout.generic:
        s.B = None
        for j in layout.struts:
            b = layout.platform_point(j)
            Rb = prog.define_vector(
                f"rB{j}",
                [s.ca * b[0] - s.sa * b[1], s.sa * b[0] + s.ca * b[1]],
                "Eq. 1",
                f"R b_{j}: B_{j} - A in the base frame (m)",
            )
            # it turns with the platform: d(R b)/dt = alphad x R b, one symbol per component
            prog.set_rate(Rb[0], -alphad * Rb[1])
            prog.set_rate(Rb[1], alphad * Rb[0])
            s.Bp[j] = prog.define_vector(
                f"B{j}", s.A + Rb, "Eq. 1", f"position of strut {j}'s platform joint B_{j} (m)"
            )
            s.point[j] = f"B{j}"
    else:
        s.B = prog.define_vector("B", s.A + s.RrB, "Eq. 1", "position of B (m)")
        s.Bp = dict.fromkeys(layout.struts, s.B)
        s.point = dict.fromkeys(layout.struts, "B")

    s.sb, s.cb, s.q, s.D, s.n = {}, {}, {}, {}, {}
    for i in (1, 2):
        L = P[f"L{i}"]
        # Eq. 2, x component: x_D - x_A = -L sin(beta)  ->  sin(beta) = (x - c_i)/L
        s.sb[i] = prog.define(f"sb{i}", (x - column_x(i)) / L, "Eq. 2", f"sin(beta_{i})")
        # assembly mode: D_i above A, cos(beta_i) > 0
        s.cb[i] = prog.define(f"cb{i}", sp.sqrt(1 - s.sb[i] ** 2), "Eq. 2", f"cos(beta_{i}) > 0")
        # Eqs. 4-5: y component of Eq. 2
        s.q[i] = prog.define(f"q{i}", y + L * s.cb[i], f"Eq. {3 + i}", f"slider {i} position (m)")
        s.n[i] = sp.Matrix([-s.sb[i], s.cb[i]])
        s.D[i] = sp.Matrix([column_x(i), s.q[i]])

    s.Ecol = {j: layout.upper_joint(j, s.q) for j in layout.struts}
    if layout.generic:  # named, so that its rates below are one symbol each, not sums
        s.Ecol = {
            j: prog.define_vector(f"E{j}", e, "Eq. 3", f"upper joint E_{j} of strut {j} (m)")
            for j, e in s.Ecol.items()
        }
    # a point of each slider (it translates: any point moves with q_i): E_i on the paper's
    # machine, D_i on the family's, whose struts need not ride on the sliders
    s.slider_point = {i: s.D[i] if layout.generic else s.Ecol[i] for i in (1, 2)}
    s.l, s.sphi, s.cphi, s.s, s.BE = {}, {}, {}, {}, {}
    for i in layout.struts:
        # Eq. 3: E_i - B = l_i s_i; Eqs. 6-8: l_i = |E_i - B| (the printed '-' is a '+')
        be = prog.define_vector(f"BE{i}", s.Ecol[i] - s.Bp[i], "Eq. 3", f"E_{i} - {s.point[i]} (m)")
        s.BE[i] = be
        eq = "Eqs. 6-8" if layout.generic else f"Eq. {5 + i}"
        s.l[i] = prog.define(f"l{i}", sp.sqrt(be[0] ** 2 + be[1] ** 2), eq, f"strut {i} length (m)")
        s.sphi[i] = prog.define(f"sphi{i}", -be[0] / s.l[i], "Eq. 3", f"sin(phi_{i})")
        s.cphi[i] = prog.define(f"cphi{i}", be[1] / s.l[i], "Eq. 3", f"cos(phi_{i})")
        s.s[i] = sp.Matrix([-s.sphi[i], s.cphi[i]])
    return s
