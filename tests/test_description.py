"""The machine description ``generated/machine.py`` against independent truths: MODEL.md's
names and geometry, the emitted kernels' own signatures and behaviour, the pose checks' use of
their limit vector, and the outputs the runtime declares."""

from __future__ import annotations

import ast
import importlib
import importlib.util
import inspect
import math
import re
import sys
from pathlib import Path

import numpy as np
import pytest

from derive.audit.printed import TABLE_1

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "generated"


def _generated(name):
    """``pkmflex.generated.<name>``; if the installed package cannot be imported (the runtime
    being restructured), the file of ``generated/`` loaded under that same module name."""
    try:
        return importlib.import_module(f"pkmflex.generated.{name}")
    except Exception:  # any error of a package mid-move
        full = f"pkmflex.generated.{name}"
        if full in sys.modules:
            return sys.modules[full]
        spec = importlib.util.spec_from_file_location(full, GENERATED / f"{name}.py")
        mod = importlib.util.module_from_spec(spec)
        sys.modules[full] = mod
        spec.loader.exec_module(mod)
        return mod


machine = _generated("machine")
KERNELS = machine.KERNELS

# MODEL.md, "Geometry" and "Actuation": the joint order, the pose, the wrench at A
JOINTS = ("q1", "q2", "l1", "l2", "l3")
#: Table 1 of the paper with MODEL.md's k and g (as the paper audit takes them), rigid sliders
#: and links.
PARAMS = {**TABLE_1, "k_slider": math.inf, "k_link": math.inf}


def test_names_are_those_of_model_md():
    assert machine.JOINTS == JOINTS
    assert machine.SLIDERS == ("q1", "q2") and machine.STRUTS == ("l1", "l2", "l3")
    assert machine.SLIDERS + machine.STRUTS == machine.JOINTS
    assert machine.N_JOINTS == len(machine.JOINTS) == 5
    assert machine.POSE == ("x", "y", "alpha") and machine.N_POSE == len(machine.POSE) == 3
    assert machine.WRENCH == ("Fx", "Fy", "Mz")
    assert machine.BETA == ("beta1", "beta2") and machine.PHI == ("phi1", "phi2", "phi3")
    assert len(machine.LINKS) == len(machine.SLIDERS)
    # strut i joins B to E_i; E_1, E_2 ride on the sliders, E_3 is fixed to the base
    assert machine.STRUT_ATTACHMENTS == {
        "l1": {"upper": "E1", "anchor": "slider1", "lower": "B"},
        "l2": {"upper": "E2", "anchor": "slider2", "lower": "B"},
        "l3": {"upper": "E3", "anchor": "base", "lower": "B"},
    }
    assert set(PARAMS) == set(machine.PARAMETERS)


def test_the_file_is_plain_literals_and_names_its_template():
    text = (GENERATED / "machine.py").read_text()
    tree = ast.parse(text)
    assert not [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    for node in tree.body[1:]:
        assert isinstance(node, ast.Assign)
        ast.literal_eval(node.value)  # raises unless a plain literal
    assert "Template: derive/codegen/backends/numba/" in ast.get_docstring(tree)


def _modules():
    return sorted({k["module"] for k in KERNELS.values()})


def test_every_module_names_its_template_and_has_the_parameter_order():
    for name in _modules():
        mod = _generated(name)
        assert tuple(mod.PARAMETERS) == machine.PARAMETERS, name
        templates = re.findall(r"^Template: (\S+)$", mod.__doc__, re.M)
        assert templates and all((ROOT / t).is_file() for t in templates), name
    init = (GENERATED / "__init__.py").read_text()
    assert re.search(r"^Template: derive/codegen/backends/numba/\S+$", init, re.M)


def test_every_kernel_exists_with_the_described_arguments_in_order():
    files = {p.stem for p in GENERATED.glob("*.py")} - {"__init__", "machine"}
    assert set(_modules()) == files  # every module of generated/ is described
    for name, k in KERNELS.items():
        mod = _generated(k["module"])
        fn = getattr(mod, name)
        params = list(inspect.signature(fn.py_func).parameters)
        want = [machine.ARGUMENTS.get(n, n) for n, _ in k["inputs"]]
        want += [f"out_{o[0]}" for o in k["outputs"]]
        assert params == want, name
        assert k["layout"] in ("columns", "rows")
        for out, rows, shape, row_names in k["outputs"]:
            assert rows == math.prod(shape) == len(row_names), (name, out)
            assert len(set(row_names)) == rows, (name, out)
        for n, rows in k["inputs"]:
            if n in machine.INPUT_ROWS:
                assert rows == len(machine.INPUT_ROWS[n]), (name, n)
        widths = dict(k["inputs"])
        assert widths["theta"] == len(machine.PARAMETERS)
        if "w" in widths:
            assert widths["w"] == machine.N_JOINTS
    # every kernel the runtime imports by name (pkmflex.kernels before its move) is described
    for name in (
        "inverse_kinematics jacobian generalized_forces generalized_forces_checked mass_matrix "
        "bias_forces gravity_forces deformation full_chain full_chain_checked deformation_chain "
        "deformation_chain_checked compliance stiffness_matrix deflection "
        "weighted_deformation_chain design_chain forward_dynamics redundancy_chain "
        "weighted_chain min_deformation_chain min_max_force_chain"
    ).split():
        assert name in KERNELS, name


def test_row_names_follow_the_joint_and_pose_order():
    outs = {o[0]: o for o in KERNELS["jacobian"]["outputs"]}
    _, rows, shape, names = outs["J"]
    assert (rows, shape) == (15, (5, 3))
    assert names == tuple(f"J[{j},{c}]" for j in JOINTS for c in ("x", "y", "alpha"))
    red = {o[0]: o for o in KERNELS["redundancy_chain"]["outputs"]}
    assert red["P"][1:3] == (15, (15,))
    assert red["P"][3][:2] == ("P[q1,q1]", "P[q1,q2]") and red["P"][3][-1] == "P[l3,l3]"
    checks = {o[0]: o for o in KERNELS["weighted_chain"]["outputs"]}["checks"]
    assert checks[3] == JOINTS + ("cos_beta1", "cos_beta2")
    ik = {o[0]: o for o in KERNELS["inverse_kinematics"]["outputs"]}
    assert ik["q"][3] == JOINTS
    assert ik["beta_sc"][3] == ("sin_beta1", "cos_beta1", "sin_beta2", "cos_beta2")


def _runtime_quantities():
    for name in ("pkmflex.engine.quantities", "pkmflex.quantities"):
        try:
            return importlib.import_module(name).QUANTITIES
        except ImportError:
            continue
    pytest.skip("the runtime's table of quantities is not importable")


def test_the_outputs_the_runtime_declares_are_described():
    checked = 0
    for key, q in _runtime_quantities().items():
        if not isinstance(q.kernel, str):
            continue  # a Python function over several kernels
        k = KERNELS[q.kernel]
        described = [(o[0], o[1], o[2]) for o in k["outputs"] if o[0] not in machine.INT8_OUTPUTS]
        declared = [(o.name, o.rows, tuple(o.shape)) for o in q.outputs]
        assert described == declared, key
        assert (k["layout"] == "rows") == bool(q.rows), key
        assert ("w" in dict(k["inputs"])) == q.uses_active, key
        checked += 1
    assert checked >= 15


# -- the pose checks and their limit vector ------------------------------------------------------
def _lim(**given):
    """A limit vector by slot name: nothing refused unless given."""
    v = dict.fromkeys(machine.POSE_LIMITS, math.inf)
    v.update(x_min=-math.inf, strut_min=0.0, columns=0.0, column_top=math.inf, d_alpha_max=math.inf)
    v.update({f"{s}_lo": -math.inf for s in machine.STRUTS})
    v.update({f"{s}_inv_scale": 0.0 for s in machine.STRUTS})
    v.update(given)
    assert set(v) == set(machine.POSE_LIMITS)
    return np.array([v[n] for n in machine.POSE_LIMITS])


def test_pose_limits_have_the_length_the_checks_index():
    assert len(machine.POSE_LIMITS) == len(set(machine.POSE_LIMITS)) == 18
    chain = (GENERATED / "chain.py").read_text()
    helpers = chain.split("def _pose_reason", 1)[1].split("\n@njit(parallel=True", 1)[0]
    used = {int(i) for i in re.findall(r"lim\[(\d+)\]", helpers)}
    assert used == set(range(len(machine.POSE_LIMITS)))
    for name, k in KERNELS.items():
        if "code" in [o[0] for o in k["outputs"]]:
            assert dict(k["inputs"])["lim"] == len(machine.POSE_LIMITS), name


@pytest.mark.parametrize(
    "slots, pose, reason",
    [
        ({"alpha_max": 0.1}, (0.0, 0.4, 0.3), "ALPHA_RANGE"),
        ({"x_max": 0.0}, (0.1, 0.4, 0.0), "UNREACHABLE"),
        ({"x_min": 0.0}, (-0.1, 0.4, 0.0), "UNREACHABLE"),
        ({"strut_min": 10.0}, (0.0, 0.4, 0.0), "ZERO_STRUT"),
        ({"columns": 1.0, "column_top": 0.1}, (0.0, 0.4, 0.0), "OFF_COLUMN"),
        ({"l2_hi": 0.1}, (0.0, 0.4, 0.0), "TELESCOPIC"),
        ({"l3_lo": 100.0}, (0.0, 0.4, 0.0), "TELESCOPIC"),
        ({}, (0.0, 0.4, 0.0), None),
    ],
)
def test_each_slot_of_the_limits_is_the_check_it_names(slots, pose, reason):
    """The column pass of the emitted pose checks refuses a pose by the slot named here, with
    the reason code of the description."""
    kin, chain = _generated("kinematics"), _generated("chain")
    p = np.array(pose, dtype=float).reshape(3, 1)
    theta = np.array([PARAMS[n] for n in machine.PARAMETERS])
    q, bsc, psc = np.empty((5, 1)), np.empty((4, 1)), np.empty((6, 1))
    kin.inverse_kinematics(p, theta, q, bsc, psc)
    code = np.zeros(1, np.int8)
    chain.pose_codes(p, q, np.ascontiguousarray(bsc[1::2]), _lim(**slots), code)
    assert code[0] == (0 if reason is None else machine.REASON_CODES[reason])


def test_reason_codes_are_those_the_modules_carry_and_the_runtime_reports():
    codes = machine.REASON_CODES
    assert codes["TO_CONFIRM"] == -1 and len(set(codes.values())) == len(codes)
    for name in _modules():
        mod = _generated(name)
        if hasattr(mod, "_pose_reason"):
            assert {c: getattr(mod, f"_{c}") for c in codes} == codes, name
    for runtime in ("pkmflex.engine.poses", "pkmflex.validation"):
        try:
            reasons = importlib.import_module(runtime)
        except ImportError:
            continue
        assert all(getattr(reasons, c) == v for c, v in codes.items() if c != "TO_CONFIRM")
        break


def test_strut_attachments_give_the_strut_lengths_of_the_kernels():
    """|E_i - B| with E_i where STRUT_ATTACHMENTS puts it (MODEL.md's coordinates) equals the
    inverse kinematics' l_i."""
    P = PARAMS
    rng = np.random.default_rng(3)
    n = 64
    p = np.vstack([rng.uniform(-0.4, 0.4, n), rng.uniform(0.2, 0.8, n), rng.uniform(-0.5, 0.5, n)])
    theta = np.array([P[k] for k in machine.PARAMETERS])
    q, bsc, psc = np.empty((5, n)), np.empty((4, n)), np.empty((6, n))
    _generated("kinematics").inverse_kinematics(p, theta, q, bsc, psc)
    x, y, a = p
    B = np.array([x - P["l0"] * np.sin(a), y + P["l0"] * np.cos(a)])
    slider = {f"slider{i + 1}": q[i] for i in range(2)}
    column = {"slider1": -P["d"] / 2, "slider2": P["d"] / 2}
    for j, strut in enumerate(machine.STRUTS):
        at = machine.STRUT_ATTACHMENTS[strut]
        assert at["lower"] == "B"
        if at["anchor"] == "base":
            E = np.array([np.zeros(n), np.full(n, P["H"])])
        else:
            E = np.array([np.full(n, column[at["anchor"]]), slider[at["anchor"]] + P["h"]])
        length = np.hypot(*(E - B))
        np.testing.assert_allclose(q[2 + j], length, rtol=1e-13)


# -- calling kernels with arrays of the described widths -----------------------------------------
def _records(a):
    """(n, k) rows as the row kernels take them: (n,) records of k float64, (n,) for k = 1."""
    if a.shape[1] == 1:
        return a.reshape(-1)
    return a.view(np.dtype([(f"f{i}", "f8") for i in range(a.shape[1])]))[:, 0]


def _inputs(k, n, rng):
    x = rng.uniform(-0.4, 0.4, n)
    values = {
        "p": np.vstack([x, np.full(n, 0.4), rng.uniform(-0.3, 0.3, n)]),
        "pdot": rng.normal(0.0, 1.0, (3, n)),
        "pddot": rng.normal(0.0, 8.0, (3, n)),
        "f_ext": rng.normal(0.0, 100.0, (3, n)),
        "tau": rng.normal(0.0, 1000.0, (5, n)),
    }
    args = []
    for name, rows in k["inputs"]:
        if name == "theta":
            v = np.array([PARAMS[p] for p in machine.PARAMETERS])
        elif name == "w":
            v = np.ones(rows)
        elif name == "lim" and "code" in [o[0] for o in k["outputs"]]:
            v = _lim(x_min=PARAMS["d"] / 2 - PARAMS["L2"], x_max=PARAMS["L1"] - PARAMS["d"] / 2)
        elif name == "lim":
            v = np.full(rows, 1.0e4)  # force limits (N)
        elif name == "wts":
            v = np.full(rows, 1.0e-8)
        elif k["layout"] == "rows":
            v = _records(np.ascontiguousarray(values[name].T))
            assert len(v.dtype.names) == rows, name
        else:
            v = np.ascontiguousarray(values[name])
            assert v.shape == (rows, n), name
        if name not in values:
            assert v.shape == (rows,), name
        args.append(v)
    return args


@pytest.mark.parametrize(
    "name",
    [
        "inverse_kinematics",
        "jacobian",
        "mass_matrix",
        "generalized_forces_checked",
        "deformation_chain_checked",
        "deflection",
        "redundancy_chain",
        "forward_dynamics",
        "design_chain",
        "weighted_chain",
    ],
)
def test_a_kernel_called_with_the_described_widths_writes_every_row(name):
    k = KERNELS[name]
    n = 9
    rng = np.random.default_rng(11)
    args = _inputs(k, n, rng)
    outs = []
    for out, rows, _, _ in k["outputs"]:
        if out in machine.INT8_OUTPUTS:
            outs.append((out, np.full(n, 99, np.int8)))
        elif k["layout"] == "rows":
            outs.append((out, np.full((n, rows), np.nan)))
        else:
            outs.append((out, np.full((rows, n), np.nan)))
    call = [_records(a) if k["layout"] == "rows" and a.dtype != np.int8 else a for _, a in outs]
    getattr(_generated(k["module"]), name)(*args, *call)
    for out, a in outs:
        if a.dtype == np.int8:
            np.testing.assert_array_equal(a, 0)  # every sample valid
        else:
            assert np.isfinite(a).all(), (name, out)
