"""The compliant elements of any machine of the family: their first-order elongations and their
compliances (MODEL.md, "Stiffness", and "A family of machines").

The stiffness model's elements are the drives of the two sliders, the two links and the struts
(each in series with its joint). With the platform's small displacement ``dp = (dx, dy,
d_alpha)`` and the sliders' deviations ``s = (s_1, s_2)`` from their commanded positions, every
element's elongation is, to first order, a row ``a_e . z`` of ``z = (dx, dy, d_alpha, s_1,
s_2)``, derived here by differentiating the element's length at fixed commanded actuator
coordinates:

- drive i: ``s_i``;
- link i: ``|D_i(q_i + s_i) - A(p + dp)| - L_i``;
- strut j: ``|E_j(q + s) - B_j(p + dp)| - l_j``, ``E_j`` riding on the slider its anchor
  selects (or fixed on the base), ``B_j`` its platform point.

On the paper's machine :mod:`derive.model.stiffness` condenses each slider out of its own
chain in closed form; on the family's, a slider may carry any number of struts, so the runtime
solves the equilibrium ``sum_e a_e f_e = (Q_ext - Q, 0, 0)``, ``a_e . z = c_e f_e`` (rigid
elements: ``c_e = 0``) per sample.
"""

import sympy as sp

from .symbols import P, alpha, x, y

#: The small displacement of the platform and the deviations of the sliders (local symbols:
#: they are differentiated away and never reach a kernel).
DELTA = sp.symbols("delta_x delta_y delta_alpha delta_s1 delta_s2", real=True)

TAG = "stiffness"


def elements(prog, pos):
    """The rows and compliances of the elements of ``pos``'s machine.

    Returns ``(names, rows, compliances)``: the element names (``drive1``, ``drive2``,
    ``link1``, ``link2``, ``strut1`` ...), their rows ``[d e / d z_k for the 5 entries of z]``
    and their compliances (m/N; 0 for a rigid element) as defined symbols.
    """
    layout = pos.layout
    dx, dy, da, ds1, ds2 = DELTA
    z = DELTA
    at0 = dict.fromkeys(DELTA, 0)
    trig = {sp.sin(alpha): pos.sa, sp.cos(alpha): pos.ca}
    A_moved = sp.Matrix([x + dx, y + dy])
    q_moved = {1: pos.q[1] + ds1, 2: pos.q[2] + ds2}

    def row(vec_moved, unit):
        return [sp.expand((unit.T * sp.diff(vec_moved, v).subs(at0).xreplace(trig))[0]) for v in z]

    names, rows = ["drive1", "drive2"], [[0, 0, 0, 1, 0], [0, 0, 0, 0, 1]]
    for i in (1, 2):
        D_moved = pos.D[i] + sp.Matrix([0, z[2 + i]])
        names.append(f"link{i}")
        rows.append(row(D_moved - A_moved, pos.n[i]))  # D_i - A = L_i n_i (Eq. 2)
    for j in layout.struts:
        b = layout.platform_point(j)
        Rb = sp.Matrix(
            [
                sp.cos(alpha + da) * b[0] - sp.sin(alpha + da) * b[1],
                sp.sin(alpha + da) * b[0] + sp.cos(alpha + da) * b[1],
            ]
        )
        names.append(f"strut{j}")
        rows.append(row(layout.upper_joint(j, q_moved) - (A_moved + Rb), pos.s[j]))
    defined = []
    for name, r in zip(names, rows):
        defined.append(
            [
                e
                if sp.sympify(e).is_Number
                else prog.define(f"a_{name}_{k}", e, TAG, f"d elongation of {name} / d z_{k}")
                for k, e in enumerate(r)
            ]
        )
    c_d = prog.define("c_slider", 1 / P["k_slider"], TAG, "drive compliance 1/k_slider (m/N)")
    c_L = prog.define("c_link", 1 / P["k_link"], TAG, "link compliance 1/k_link (m/N)")
    EA = P["E0"] * P["SA"]
    c_S = [
        prog.define(
            f"c_strut{j}",
            pos.l[j] / EA + 1 / P["k"],
            TAG,
            f"compliance of strut {j} and its joint, l_{j}/(E0 SA) + 1/k (m/N)",
        )
        for j in layout.struts
    ]
    return names, defined, [c_d, c_d, c_L, c_L, *c_S]
