"""The table of quantities of a machine of the family: what each :class:`~pkmflex.Manipulator`
method computes on the family's kernels.

The paper's machine has :data:`pkmflex.engine.quantities.QUANTITIES`; a machine of the family
has the same rows (:func:`pkmflex.engine.quantities.family_table`, on its column kernels), the
force distributions of :mod:`pkmflex.forces.family_chains` and the stiffness model of
:mod:`pkmflex.stiffness.equilibrium`.
"""

from __future__ import annotations

import functools
from dataclasses import replace

from ..engine import quantities
from ..engine.quantities import Output, Quantity
from ..forces import family_chains
from ..stiffness import equilibrium


@functools.cache
def family_table(ks) -> dict:
    """The table of the family's machines with the kernels ``ks``
    (:func:`pkmflex.engine.kernels.family`)."""
    desc = ks.description
    table = quantities.family_table(desc) | family_chains.distribution_rows(ks)
    n = desc.N_JOINTS
    J = Output("J", 3 * n, (n, 3))
    matrix = Output("C", 9, (3, 3))
    table["compliance"] = Quantity(
        functools.partial(equilibrium.compliance_chain, ks),
        (),
        (matrix, J),
        "compliance",
        uses_active=True,
        singular="jacobian",
        free=True,
        keep=("C",),
    )
    table["stiffness"] = Quantity(
        functools.partial(equilibrium.stiffness_chain, ks),
        (),
        (Output("K", 9, (3, 3)), J),
        "stiffness",
        uses_active=True,
        keep=("K",),
    )
    table["deflection"] = Quantity(
        functools.partial(equilibrium.deflection_chain, ks),
        ("pdot", "pddot", "f_ext"),
        (
            Output("dp", 3, (3,)),
            Output("tau", n, (n,)),
            Output("link_force", 2, (2,)),
            Output("slider_deviation", 2, (2,)),
            J,
        ),
        "deflection",
        uses_active=True,
        singular="jacobian",
        result=quantities.QUANTITIES["deflection"].result,
        optional=("pdot", "pddot", "f_ext"),
        free=True,
        keep=("dp", "tau", "link_force", "slider_deviation"),
    )
    table["stiffness_forces"] = replace(
        table["deflection"],
        what="tau",
        result=quantities.tau_result,
        keep=("tau",),
        optional=("f_ext",),
    )
    deformation = table["deformation"]
    table["weighted_deformation"] = replace(
        deformation, kernel=functools.partial(equilibrium.weighted_deformation_chain, ks)
    )
    return table
