"""Where the struts of a machine are attached: the one thing the derivation takes as its input.

The paper's machine (:data:`PAPER`) has three struts meeting at ``B``: strut 1 on slider 1,
strut 2 on slider 2, their upper joints at ``E_i = (c_i, q_i + h)``, strut 3 on the base at
``E_3 = (0, H)`` (MODEL.md, "Geometry"). A machine of the family (:func:`family`, MODEL.md, "A
family of machines") has 1 to 6 struts, each with its anchor and its platform point as
parameters of the kernels, so that one emitted package per strut count runs every machine with
that many struts:

- upper joint ``E_j = (a_jx + on_j1 c_1 + on_j2 c_2, a_jy + on_j1 q_1 + on_j2 q_2)``, with the
  anchor selectors ``on_j1, on_j2`` (1.0 for the slider the strut rides on, 0.0 otherwise; both
  0.0 on the base) and the anchor point ``a_j`` (the offset from ``D_i`` on a slider, the point
  itself on the base);
- lower joint ``B_j = A + R(alpha) b_j``, ``b_j`` the platform point in the platform frame;
- parts ``l_j1, l_j2`` (m), ``m3j, m4j`` (kg), ``I3j, I4j`` (kg m^2), as Table 1's strut i.

Everything else (sliders, links, platform) is the paper's, with Table 1's names.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .symbols import PARAMETER_NAMES, PARAMETERS, P, column_x

#: The parameters every machine of the family shares (Table 1's names and MODEL.md's), in the
#: order they open a family kernel's ``theta``.
COMMON_NAMES = (
    "l0",
    "L1",
    "L2",
    "h",
    "H",
    "d",
    "I21",
    "I22",
    "IN",
    "m11",
    "m12",
    "m21",
    "m22",
    "mN",
    "E0",
    "SA",
    "k",
    "g",
    "k_slider",
    "k_link",
)

#: Per strut j, the names of its parameters (``{j}`` its number), in ``theta`` order.
STRUT_NAMES = (
    "on{j}1",
    "on{j}2",
    "a{j}x",
    "a{j}y",
    "b{j}x",
    "b{j}y",
    "l{j}1",
    "l{j}2",
    "m3{j}",
    "m4{j}",
    "I3{j}",
    "I4{j}",
)

#: The largest number of struts a machine of the family has.
MAX_STRUTS = 6


def symbol(name: str) -> sp.Symbol:
    """The parameter symbol of ``name``: the paper's own where the name is Table 1's, so that
    both derivations share it; anchor selectors are >= 0, points any real number."""
    if name in P:
        return P[name]
    if name.startswith("on"):
        return sp.Symbol(name, nonnegative=True)
    if name[0] in "ab" and name[-1] in "xy":
        return sp.Symbol(name, real=True)
    return sp.Symbol(name, positive=True)


@dataclass(frozen=True)
class Layout:
    """The struts of a machine as the derivation sees them.

    Attributes
    ----------
    name : str
        ``"paper"``, or ``"struts<n>"`` for the family's machines with n struts.
    n_struts : int
    parameter_names : tuple of str
        The order of the kernels' parameter vector ``theta``.
    generic : bool
        True for the family: the anchors and platform points are parameters.
    """

    name: str
    n_struts: int
    parameter_names: tuple
    generic: bool

    @property
    def parameters(self) -> tuple:
        """The parameter symbols in ``theta`` order."""
        return tuple(symbol(n) for n in self.parameter_names)

    @property
    def struts(self) -> tuple:
        """The strut numbers 1..n."""
        return tuple(range(1, self.n_struts + 1))

    @property
    def joint_names(self) -> tuple:
        """``(q1, q2, l1, ..., ln)``: the sliders, then the struts."""
        return ("q1", "q2") + tuple(f"l{j}" for j in self.struts)

    @property
    def n_joints(self) -> int:
        return 2 + self.n_struts

    @property
    def tau(self) -> tuple:
        """The actuator forces ``tau1..tau(n+2)`` (N), joint order."""
        return sp.symbols(f"tau1:{self.n_joints + 1}", real=True)

    @property
    def active(self) -> tuple:
        """The activity weights ``w1..w(n+2)`` (1 active, 0 inactive), joint order."""
        return sp.symbols(f"w1:{self.n_joints + 1}", nonnegative=True)

    def upper_joint(self, j: int, q: dict) -> sp.Matrix:
        """``E_j`` (base frame) from the slider positions ``q = {1: q1, 2: q2}``."""
        if not self.generic:
            h, H = P["h"], P["H"]
            return sp.Matrix([column_x(j), q[j] + h]) if j in (1, 2) else sp.Matrix([0, H])
        on1, on2, ax, ay = (symbol(s) for s in (f"on{j}1", f"on{j}2", f"a{j}x", f"a{j}y"))
        return sp.Matrix([ax + on1 * column_x(1) + on2 * column_x(2), ay + on1 * q[1] + on2 * q[2]])

    def platform_point(self, j: int) -> sp.Matrix | None:
        """``b_j`` in the platform frame, or None for the paper's ``B = (0, l0)`` shared by
        every strut."""
        if not self.generic:
            return None
        return sp.Matrix([symbol(f"b{j}x"), symbol(f"b{j}y")])


#: The paper's machine: Table 1's parameters in their order (:data:`~.symbols.PARAMETER_NAMES`).
PAPER = Layout("paper", 3, PARAMETER_NAMES, False)
assert PAPER.parameters == PARAMETERS


def family(n: int) -> Layout:
    """The family's machines with ``n`` struts (1 <= n <= :data:`MAX_STRUTS`)."""
    if not 1 <= n <= MAX_STRUTS:
        raise ValueError(f"a machine of the family has 1 to {MAX_STRUTS} struts, not {n}")
    names = COMMON_NAMES + tuple(s.format(j=j) for j in range(1, n + 1) for s in STRUT_NAMES)
    return Layout(f"struts{n}", n, names, True)
