"""Strut and joint deformation and the angular deformation of the platform (Eqs. 44-49).

MODEL.md reads the printed factor ``l_i s_i`` as the projection ``s_i^T``. With
a^u_i, a^l_i the accelerations of the centres of the upper and lower parts (Eqs. 46-47):

    u_i   = -tau_{i+2} l_i / (E0 SA) - m3i s_i.(g - a^u_i) l_i1/(2 E0 SA)
            + m4i s_i.(g - a^l_i) l_i2/(2 E0 SA)                                  (Eq. 45)
    u^J_i = -(m3i s_i.(g - a^u_i) + m4i s_i.(g - a^l_i)) / k                       (Eq. 48)
    U_i   = d l_i / d alpha at fixed A   (= J[l_i, alpha])                           (Eq. 44)
    d_alpha = sum_i w_i U_i (u_i + u^J_i) / sum_i w_i U_i^2  over the active struts (Eq. 49)
"""

import sympy as sp

from .layout import symbol
from .planar import rotate90
from .symbols import GRAVITY, P


def deformation(prog, pos, vel, acc, J, tau):
    """Add Eqs. 44-49 to ``prog``; return dict of u, u_joint, U (3 each) and d_alpha.

    ``tau``: the actuator forces (symbols or expressions), joint order (q1, q2, l1, ..., ln).
    """
    EA = P["E0"] * P["SA"]
    u, uJ, U = [], [], []
    layout = pos.layout
    for i in layout.struts:
        m3, m4, li1, li2 = (symbol(n) for n in (f"m3{i}", f"m4{i}", f"l{i}1", f"l{i}2"))
        axial = _axial_inertia if layout.generic else _axial_inertia_of_centres
        f_u, f_l = axial(prog, pos, vel, acc, i, (m3, m4, li1, li2))
        u.append(
            prog.define(
                f"u{i}",
                (-tau[i + 1] * pos.l[i] - f_u * li1 / 2 + f_l * li2 / 2) / EA,
                "Eq. 45",
                f"axial deformation of strut {i} (m)",
            )
        )
        uJ.append(
            prog.define(f"uJ{i}", -(f_u + f_l) / P["k"], "Eq. 48", f"deformation of joint {i} (m)")
        )
        U.append(J[i + 1, 2])
    w = layout.active[2:]
    num = sp.Add(*[w[i] * U[i] * (u[i] + uJ[i]) for i in range(layout.n_struts)])
    den = sp.Add(*[w[i] * U[i] ** 2 for i in range(layout.n_struts)])
    d_alpha = prog.define(
        "d_alpha", num / den, "Eq. 49", "angular deformation of the platform (rad)"
    )
    return {"u": u, "u_joint": uJ, "U": U, "d_alpha": d_alpha}


def _axial_inertia_of_centres(prog, pos, vel, acc, i, parts):
    """m3i s_i.(g - a^u_i) and m4i s_i.(g - a^l_i) (N) from the centres' accelerations
    (Eqs. 46-47), as the paper writes them."""
    m3, m4, li1, li2 = parts
    g = GRAVITY
    s = pos.s[i]
    w, wd = vel.phid[i], acc.phidd[i]
    r_u = -li1 / 2 * s
    r_l = li2 / 2 * s
    a_u = prog.define_vector(
        f"a_upper{i}",
        acc.aE[i] + wd * rotate90(r_u) - w**2 * r_u,
        "Eq. 46",
        f"acceleration of the centre of upper part {i} (m/s^2)",
    )
    a_l = prog.define_vector(
        f"a_lower{i}",
        acc.aBp[pos.point[i]] + wd * rotate90(r_l) - w**2 * r_l,
        "Eq. 47",
        f"acceleration of the centre of lower part {i} (m/s^2)",
    )
    f_u = prog.define(
        f"fs_upper{i}", m3 * (s.T * (g - a_u))[0], "Eq. 45", f"m3{i} s_{i}.(g - a_u) (N)"
    )
    f_l = prog.define(
        f"fs_lower{i}", m4 * (s.T * (g - a_l))[0], "Eq. 45", f"m4{i} s_{i}.(g - a_l) (N)"
    )
    return f_u, f_l


def _axial_inertia(prog, pos, vel, acc, i, parts):
    """The same in fewer operations, for the family's machines. Both centres lie on the strut
    axis s_i, so the projection on s_i keeps only their centripetal terms (s.rot90(s) = 0):
    s.a^u = s.a_E + phid^2 l_i1/2 and s.a^l = s.a_B - phid^2 l_i2/2 (Eqs. 45-47)."""
    m3, m4, li1, li2 = parts
    s = pos.s[i]
    w2 = vel.phid[i] ** 2
    s_g = (s.T * GRAVITY)[0]
    s_aE = (s.T * acc.aE[i])[0]
    s_aB = (s.T * acc.aBp[pos.point[i]])[0]
    f_u = prog.define(
        f"fs_upper{i}", m3 * (s_g - s_aE - w2 * li1 / 2), "Eq. 45", f"m3{i} s_{i}.(g - a_u) (N)"
    )
    f_l = prog.define(
        f"fs_lower{i}", m4 * (s_g - s_aB + w2 * li2 / 2), "Eq. 45", f"m4{i} s_{i}.(g - a_l) (N)"
    )
    return f_u, f_l
