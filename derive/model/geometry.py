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

from .symbols import P, alpha, alphad, column_x, x, y


def position_analysis(prog):
    """Add Eqs. 1-8 to ``prog``; return the position-level quantities."""
    l0, h, H = P["l0"], P["h"], P["H"]
    s = SimpleNamespace()
    s.ca = prog.define("ca", sp.cos(alpha), "Eq. 1", "cos(alpha)")
    s.sa = prog.define("sa", sp.sin(alpha), "Eq. 1", "sin(alpha)")
    prog.set_rate(s.ca, -s.sa * alphad)
    prog.set_rate(s.sa, s.ca * alphad)
    s.A = sp.Matrix([x, y])
    # Eq. 1: r_B = r_A + R r'_B, r'_B = (0, l0)
    s.RrB = sp.Matrix([-l0 * s.sa, l0 * s.ca])
    s.B = prog.define_vector("B", s.A + s.RrB, "Eq. 1", "position of B (m)")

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

    s.Ecol = {
        1: sp.Matrix([column_x(1), s.q[1] + h]),
        2: sp.Matrix([column_x(2), s.q[2] + h]),
        3: sp.Matrix([0, H]),
    }
    s.l, s.sphi, s.cphi, s.s, s.BE = {}, {}, {}, {}, {}
    for i in (1, 2, 3):
        # Eq. 3: E_i - B = l_i s_i; Eqs. 6-8: l_i = |E_i - B| (the printed '-' is a '+')
        be = prog.define_vector(f"BE{i}", s.Ecol[i] - s.B, "Eq. 3", f"E_{i} - B (m)")
        s.BE[i] = be
        s.l[i] = prog.define(
            f"l{i}", sp.sqrt(be[0] ** 2 + be[1] ** 2), f"Eq. {5 + i}", f"strut {i} length (m)"
        )
        s.sphi[i] = prog.define(f"sphi{i}", -be[0] / s.l[i], "Eq. 3", f"sin(phi_{i})")
        s.cphi[i] = prog.define(f"cphi{i}", be[1] / s.l[i], "Eq. 3", f"cos(phi_{i})")
        s.s[i] = sp.Matrix([-s.sphi[i], s.cphi[i]])
    return s
