"""The machine description: every name and width of the emitted kernels, from the derivation.

``python -m derive`` writes it into ``generated/machine.py`` as plain Python literals (the text
by the backend, ``derive/codegen/backends/<name>/``), the one place the runtime takes the joint,
pose and parameter names, the array widths, the kernels' calling convention, the slots of the
pose checks' limit vector and the reason codes from. Everything here is read off the derivation
(:mod:`derive.model.symbols`, the position analysis of :mod:`derive.model.geometry`) and the
catalog of kernels (:mod:`derive.codegen.catalog`); the only lists written by hand are the
slots of ``lim`` and the reason codes, which the backends' pose checks take from here.
"""

from __future__ import annotations

import sympy as sp

from ..model import geometry
from ..model.layout import PAPER
from ..model.symbols import ACCEL, JOINT_NAMES, POSE, RATE, WRENCH
from .catalog import Output, input_arrays
from .program import Program


def pose_limit_docs(struts) -> dict:
    """The slots of the pose checks' limit vector ``lim`` for a machine with ``struts``, in
    order, with what each holds (the struts' slots contiguous, strut by strut)."""
    return {
        "x_min": "d/2 - L2: x above it (link 2 within reach)",
        "x_max": "L1 - d/2: x below it (link 1 within reach)",
        "alpha_max": "|alpha| at most this (rad)",
        "strut_min": "every strut longer than this (m)",
        "column_top": "H - h: the top of a slider's range (m), with the column check",
        "columns": "1.0 with the column check (q1, q2 in [0, H - h]), 0.0 without",
        **{f"{s}_lo": f"max({s}1, {s}2): {s} at least this (m), -inf unchecked" for s in struts},
        **{f"{s}_hi": f"{s}1 + {s}2: {s} at most this (m), inf unchecked" for s in struts},
        "cond_max": "sqrt(cond) above it is flagged to confirm (inf: no check)",
        "d_alpha_max": "|d_alpha| above it leaves the small-deformation model (rad)",
        **{
            f"{s}_inv_scale": f"1 / max({s}1, {s}2) (1/m), the scale of {s}'s strain"
            for s in struts
        },
        "strain_max": "a strain bound above it leaves the small-deformation model",
    }


#: The slots of the paper's machine's limit vector ``lim``, in order, with what each holds.
POSE_LIMIT_DOCS = pose_limit_docs(JOINT_NAMES[2:])
POSE_LIMITS = tuple(POSE_LIMIT_DOCS)

#: The reason codes the emitted pose checks write (those of the runtime's reasons), and
#: ``TO_CONFIRM``: no reason, a sample whose outputs the runtime confirms.
REASON_CODES = {
    "NONFINITE": 1,
    "ALPHA_RANGE": 2,
    "UNREACHABLE": 3,
    "ZERO_STRUT": 4,
    "OFF_COLUMN": 5,
    "BAD_RESULT": 7,
    "TELESCOPIC": 8,
    "TO_CONFIRM": -1,
}

#: The runtime's name of each input array of the kernels (their argument names).
INPUT_NAMES = {"p": "p", "pd": "pdot", "pdd": "pddot", "fext": "f_ext", "tau": "tau"}

#: The reason codes a kernel with pose checks writes, as its last output (int8).
CODE = Output("code", [None], "reason code of the first pose check failed", (), ("code",))


def arguments(k):
    """(inputs, outputs) of the kernel ``k`` in its call order: ``[(argument name, rows)]``
    (rows None for a constant whose width the catalog does not give) and ``[(argument name,
    Output)]`` (a finishing program's results first, then the outputs, then the codes)."""
    arrays = input_arrays(k.machine)
    inputs = [(a, len(arrays[a])) for a in k.inputs] + [("theta", len(k.machine.parameter_names))]
    if k.uses_active:
        inputs.append(("w", len(k.machine.active)))
    inputs += [(c[0], c[2] if len(c) > 2 else None) for c in k.constants]
    if k.pose_checks:
        inputs.append(("lim", len(POSE_LIMITS)))
    stores = list(k.finish.stores) if k.finish else []
    outputs = [(f"out_{o[0]}", o) for o in stores + list(k.outputs)]
    if k.pose_checks:
        outputs.append(("out_code", CODE))
    return inputs, outputs


def _names(symbols):
    return tuple(str(s) for s in symbols)


def _geometry(layout):
    """Sliders, struts, links, angles and the points each strut joins, from Eqs. 1-8."""
    prog = Program(inputs=POSE + RATE, parameters=layout.parameters)
    pos = geometry.position_analysis(prog, layout)
    sliders = tuple(str(pos.q[i]) for i in sorted(pos.q))
    struts = tuple(str(pos.l[i]) for i in sorted(pos.l))
    if sliders + struts != layout.joint_names:
        raise ValueError(
            f"joint order {layout.joint_names} is not sliders {sliders} + struts {struts}"
        )
    attachments = {}
    for i, strut in zip(sorted(pos.l), struts):
        upper = pos.Ecol[i]
        if layout.generic:
            # E_i = a_i + on_i1 (c_1, q_1) + on_i2 (c_2, q_2): the anchor is in theta
            attachments[strut] = {"upper": f"E{i}", "anchor": "theta", "lower": pos.point[i]}
            continue
        on = [j for j in sorted(pos.q) if pos.q[j] in upper.free_symbols]
        if len(on) > 1 or not upper.free_symbols <= set(layout.parameters) | {pos.q[j] for j in on}:
            raise ValueError(f"E{i} is neither on one slider nor on the base")
        # strut i runs from B to E_i: E_i - B is its definition (Eq. 3)
        lower = {str(b).rsplit("_", 1)[0] for b in pos.B}
        if len(lower) != 1 or any(
            sp.simplify(prog.definition(c).expr - (upper[r] - pos.B[r])) != 0
            for r, c in enumerate(pos.BE[i])
        ):
            raise ValueError(f"strut {strut} does not join B to E{i}")
        attachments[strut] = {
            "upper": f"E{i}",
            "anchor": f"slider{on[0]}" if on else "base",
            "lower": lower.pop(),
        }
    return {
        "sliders": sliders,
        "struts": struts,
        "links": tuple(f"link{i}" for i in sorted(pos.D)),
        "beta": tuple(f"beta{i}" for i in sorted(pos.sb)),
        "phi": tuple(f"phi{i}" for i in sorted(pos.sphi)),
        "attachments": attachments,
    }


def _output(name, o):
    if o.shape is None or o.rows is None:
        raise ValueError(f"output {name} has no shape or row names in the catalog")
    rows = len(o.exprs)
    size = 1
    for n in o.shape:
        size *= n
    if size != rows or len(o.rows) != rows:
        raise ValueError(f"output {name}: {rows} rows, shape {o.shape}, {len(o.rows)} names")
    return (o.name, rows, tuple(o.shape), tuple(o.rows))


def _kernels(modules):
    table = {}
    for fname, module in modules.items():
        for k in module.kernels:
            if k.name in table:
                raise ValueError(f"kernel {k.name} emitted twice")
            inputs, outputs = arguments(k)
            table[k.name] = {
                "module": fname.removesuffix(".py"),
                "layout": k.layout,
                "inputs": tuple((INPUT_NAMES.get(a, a), rows) for a, rows in inputs),
                "outputs": tuple(_output(k.name, o) for _, o in outputs),
            }
    return table


def describe(modules, layout=PAPER) -> dict:
    """The machine description of the catalog's ``modules`` ({file name: Module}) derived for
    ``layout``: {name: value} in the order ``generated/machine.py`` lists them, every value a
    plain literal."""
    g = _geometry(layout)
    desc = {
        "MACHINE": layout.name,
        "JOINTS": layout.joint_names,
        "SLIDERS": g["sliders"],
        "STRUTS": g["struts"],
        "N_JOINTS": layout.n_joints,
        "POSE": _names(POSE),
        "N_POSE": len(POSE),
        "WRENCH": _names(WRENCH),
        "LINKS": g["links"],
        "BETA": g["beta"],
        "PHI": g["phi"],
        "STRUT_ATTACHMENTS": g["attachments"],
        "PARAMETERS": tuple(layout.parameter_names),
        "INPUT_ROWS": {
            INPUT_NAMES[a]: _names(rows)
            for a, rows in (("p", POSE), ("pd", RATE), ("pdd", ACCEL), ("fext", WRENCH))
        }
        | {"tau": _names(layout.tau), "w": _names(layout.active)},
        "ARGUMENTS": {INPUT_NAMES[a]: a for a in INPUT_NAMES if INPUT_NAMES[a] != a},
        "INT8_OUTPUTS": (CODE.name,),
        "KERNELS": _kernels(modules),
        "POSE_LIMITS": tuple(pose_limit_docs(g["struts"])),
        "REASON_CODES": dict(REASON_CODES),
    }
    return desc


#: What each name of the description is (the comments of ``generated/machine.py``).
DOCS = {
    "MACHINE": (
        "The machine the kernels were derived for: 'paper' (MODEL.md), or 'struts<n>' (the "
        "family's machines with n struts, anchors and platform points in theta)."
    ),
    "JOINTS": "Joint (actuator) coordinates in the kernels' row order.",
    "SLIDERS": "The slider positions among JOINTS.",
    "STRUTS": "The strut lengths among JOINTS.",
    "N_JOINTS": "len(JOINTS).",
    "POSE": "Platform pose coordinates p, in row order.",
    "N_POSE": "len(POSE).",
    "WRENCH": "External wrench on the platform at A (f_ext), in row order.",
    "LINKS": "The links A-D_i, in the order of SLIDERS (link i holds slider i).",
    "BETA": "The link angles (beta_sc: sin, cos of each, in this order).",
    "PHI": "The strut angles (phi_sc: sin, cos of each, in this order).",
    "STRUT_ATTACHMENTS": (
        "For each strut, its upper joint, what that joint rides on and its lower joint "
        "(on the platform)."
    ),
    "PARAMETERS": "Order of the parameter vector theta every kernel takes.",
    "INPUT_ROWS": "The rows of each batched input and of the activity weights w.",
    "ARGUMENTS": (
        "The kernels' argument name of an input where it differs from the name here; an "
        "output <name> is the argument out_<name>."
    ),
    "INT8_OUTPUTS": "Outputs of dtype int8 (every other array is float64).",
    "KERNELS": (
        "Every emitted kernel: its module of generated/, its layout ('columns': (rows, N) "
        "arrays; 'rows': (N, rows) arrays as records), its inputs (name, rows) and outputs "
        "(name, rows, shape per sample in the runtime's result, the name of each row), in "
        "call order."
    ),
    "POSE_LIMITS": "The slots of the pose checks' limit vector lim, in order.",
    "REASON_CODES": "The reason codes the pose checks write; TO_CONFIRM is no reason.",
}
