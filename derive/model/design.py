"""Payload sensitivities of the full chain, for the workspace maps and the design sweeps.

The minimum-norm forces are affine in the external wrench, ``tau_a = J_a (J_a^T J_a)^-1
(Q - Q_ext)``, and the deformation of Eqs. 45-49 is affine in ``tau``, so ``tau`` and
``d_alpha`` are affine in a horizontal force ``Fx`` at A (MODEL.md, the maximum payload). Their
derivatives with respect to ``Fx``, taken through the program's definitions
(:meth:`~derive.codegen.program.Program.grad`), are therefore exact slopes:

    tau_j(Fx) = tau_j(0) + Fx dtau_j/dFx,     d_alpha(Fx) = d_alpha(0) + Fx dd_alpha/dFx,

from which the largest admissible ``Fx`` follows in closed form at every state.
"""

from .layout import PAPER
from .symbols import WRENCH


def payload_sensitivity(prog, tau, d_alpha, layout=PAPER):
    """Add d tau_j / d Fx and d d_alpha / d Fx to ``prog``; return (tau_fx (5,), d_alpha_fx).

    ``tau``: the five defined actuator forces of the chain; ``d_alpha``: its defined angular
    deformation. The derivative of ``d_alpha`` is written over the defined ``tau_fx`` (the chain
    rule stops at them), so the kernel computes each slope once.
    """
    Fx = WRENCH[0]
    memo = {}
    tau_fx = []
    for j, name in enumerate(layout.joint_names):
        sym = prog.define(
            f"tau{j + 1}_fx",
            prog.grad(tau[j], Fx, memo),
            "payload",
            f"d tau_{name} / d Fx, force at A (N/N)",
        )
        memo[tau[j]] = sym
        tau_fx.append(sym)
    d_alpha_fx = prog.define(
        "d_alpha_fx",
        prog.grad(d_alpha, Fx, memo),
        "payload",
        "d d_alpha / d Fx, force at A (rad/N)",
    )
    return tau_fx, d_alpha_fx
