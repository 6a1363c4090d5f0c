"""The house: the runtime's layers, and the import paths of the flat layout before them.

The layer checks read the code's own imports (``ast``), so they fail on the change that breaks
them: an import circle, an import of a higher layer, an import of the package's own modules
inside a function, a module over 700 lines, a private name imported from another module, an
import of pkmflex in ``derive/``. The old paths are checked against the public names the flat
modules defined (read from their sources at the last commit of that layout, 5600dd4).
"""

import ast
import importlib
import inspect
from pathlib import Path

import pytest

import pkmflex as pf

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "pkmflex"

#: The layers, bottom to top: a module may import its own layer's modules and lower layers'.
LAYERS = {
    "model": 0,
    "engine": 1,
    "io": 2,
    "forces": 2,
    "stiffness": 2,
    "vibration": 2,
    "robot": 3,
    "motion": 4,
    "plots": 5,
    "design": 6,
    "paper": 7,
    "compilecache": 8,
    "cli": 9,
    "__init__": 10,
    "__main__": 11,
}

#: Public names of each module of the flat layout (the sources at 5600dd4, top-level
#: definitions and assignments without a leading underscore).
FLAT_LAYOUT = {
    "animation": ["FORMATS", "GifWriter", "SHOWN_ROTATION", "animate", "magnification"],
    "batches": [
        "CHUNK",
        "ROW_CHUNK_FACTOR",
        "evaluate",
        "progress_hook",
        "result_arrays",
        "stderr_progress",
    ],
    "compilecache": [
        "DISTRIBUTED_SIMULATION",
        "KERNELS",
        "SIMULATION",
        "SOLVERS",
        "TARGETS",
        "compile_kernel",
        "ensure",
        "is_cached",
        "missing",
        "warm_up",
    ],
    "design_plots": [
        "BINDING_COLOURS",
        "EXTRA_MAPS",
        "MAPS",
        "REASON_COLOURS",
        "pareto_front",
        "pareto_plot",
        "sensitivity_plot",
        "workspace_figures",
    ],
    "designs": ["DesignTable", "design_table", "machine_problems", "parse_axis", "read_designs"],
    "distribution_study": [
        "JOINTS",
        "LOADS",
        "run",
        "summary_columns",
        "summary_lines",
        "summary_markdown",
    ],
    "distributions": [
        "CONSTRAINED",
        "JOINTS",
        "PAYLOAD_DISTRIBUTIONS",
        "STRATEGIES",
        "TAU_MAX_DEFAULT",
        "binding_names",
        "check_strategy",
        "deformation_chain",
        "family",
        "forces_chain",
        "payload",
        "per_joint",
        "row",
        "settings",
        "tau_limits",
    ],
    "drawing": [
        "COLUMN_WIDTH",
        "DEFORMED_COLOUR",
        "FORCE_CMAP",
        "FRAME_COLOUR",
        "GAP_COLOUR",
        "LINK_COLOUR",
        "MachineDrawing",
        "PLATFORM_COLOUR",
        "SLIDER_COLOUR",
        "SLIDER_WIDTH",
        "STRUT_COLOUR",
        "draw",
        "figure1",
        "machine_points",
        "present_struts",
    ],
    "integration": [
        "ATOL",
        "IVP_METHODS",
        "IntegrationError",
        "IntegrationResult",
        "METHODS",
        "SERIAL_BELOW",
        "integrate",
    ],
    "kernels": [
        "ONE_PASS_DISTRIBUTIONS",
        "bias_forces",
        "compliance",
        "deflection",
        "deformation_chain",
        "deformation_chain_checked",
        "deformation_kernel",
        "design_chain",
        "forward_dynamics",
        "full_chain",
        "full_chain_checked",
        "generalized_forces",
        "generalized_forces_checked",
        "gravity_forces",
        "inverse_kinematics",
        "jacobian",
        "mass_matrix",
        "redundancy_chain",
        "require_current",
        "stiffness_matrix",
        "weighted_deformation_chain",
    ],
    "layout": ["gather", "mark_nonfinite", "mark_rows_first_invalid", "records", "scatter"],
    "lpsolve": [
        "MIN_DEFORMATION",
        "MIN_MAX_FORCE",
        "MIN_MAX_PAYLOAD",
        "OPTIMAL",
        "WEIGHTED",
        "distribute",
        "payload",
    ],
    "manipulator": ["JOINTS", "Manipulator", "PAPER_CASES", "kernel_theta"],
    "memory": [
        "ADVICE",
        "MemoryBudgetError",
        "PAYLOAD_BYTES",
        "SIMULATION_BYTES",
        "TRAJECTORY_BYTES",
        "USABLE_FRACTION",
        "available_bytes",
        "human",
        "require",
    ],
    "metrics": [
        "DEFAULT_METRICS",
        "LIMIT_NAMES",
        "Limits",
        "METRICS",
        "Metric",
        "N_STATS",
        "Path",
        "PathContext",
        "S",
        "STAT_NAMES",
        "UNITS",
        "case_actuators",
        "case_label",
        "design_bounds",
        "exact_stats",
        "path_stats",
        "register_metric",
        "resolve",
        "stat_columns",
    ],
    "output": [
        "EXTENSIONS",
        "FORMATS",
        "PIECE",
        "RunSummary",
        "STRING_WIDTH",
        "TableWriter",
        "format_of",
        "read",
        "remove_quietly",
        "stream_simulation",
        "write",
    ],
    "paper": [
        "CASES",
        "MIN_SAMPLES_PER_PHASE",
        "PAPER_END",
        "PAPER_START",
        "PaperStudy",
        "STUDY",
        "consistency_findings",
        "joint_coordinates",
        "most_common",
        "not_conclusive",
        "reference_path",
        "reproduce",
        "run",
        "setup_text",
        "summary",
        "summary_markdown",
        "verdicts",
        "warn_findings",
    ],
    "parameters": [
        "DESCRIPTIONS",
        "MAY_BE_RIGID",
        "NON_NEGATIVE",
        "OPTIONAL",
        "PARAMETER_NAMES",
        "ParameterFileError",
        "Parameters",
        "UNITS",
    ],
    "plots": [
        "ACTUATOR_COLOURS",
        "ACTUATOR_NAMES",
        "BINDING_COLOURS",
        "CASE_COLOURS",
        "CASE_LABELS",
        "DISTRIBUTION_STYLES",
        "FORMATS",
        "MODEL_STYLES",
        "binding_text",
        "deformation_figure",
        "distribution_figures",
        "forces_figure",
        "mark_phases",
        "paper_figures",
        "payload_figure",
        "require",
        "stiffness_figures",
        "tracking_figure",
    ],
    "posecodes": ["limits", "singular_candidates"],
    "quantities": [
        "CHAIN_TAIL",
        "CHECKS",
        "IK_OUTPUTS",
        "INPUT_WIDTH",
        "Output",
        "QUANTITIES",
        "Quantity",
        "REDUNDANCY_OUTPUTS",
    ],
    "resultpool": [
        "DEFAULT_LIMIT",
        "MIN_BYTES",
        "disabled",
        "empty",
        "limit",
        "release",
        "set_limit",
        "stats",
    ],
    "results": [
        "Deflection",
        "Deformation",
        "ForceFamily",
        "InverseKinematics",
        "PrincipalStiffness",
    ],
    "simulation": [
        "APPLICATION_POINTS",
        "Payload",
        "SimulationResult",
        "TAU_MAX_DEFAULT",
        "largest_load",
        "read_csv",
        "simulate",
        "wrench_at_A",
        "write_csv",
    ],
    "states": ["ALPHA_RANGE", "PDDOT_SCALE", "PDOT_SCALE", "X_RANGE", "Y_RANGE", "random_states"],
    "stiffness": [
        "BALL_SCREW",
        "ball_screw_stiffness",
        "principal_stiffness",
        "realistic_parameters",
        "rigid_chains",
        "stiffness",
    ],
    "stiffness_study": [
        "MODELS",
        "MODEL_LABELS",
        "finite_parameters",
        "finite_text",
        "run",
        "summary_columns",
        "summary_lines",
        "summary_markdown",
    ],
    "sweeps": [
        "ENGINES",
        "SINGLE_THREAD_BELOW",
        "TARGET_SAMPLES",
        "partition_bounds",
        "read_parquet",
        "run_partition",
        "summary",
        "sweep",
        "units",
        "write_parquet",
    ],
    "tracking": [
        "DISTRIBUTIONS",
        "TrackingResult",
        "controller",
        "scaled",
        "time_scale_limit",
        "track",
    ],
    "trajectory": [
        "DDW_MAX",
        "DIFFERENTIATION",
        "DW_MAX",
        "Motion",
        "PHASES",
        "Profile",
        "Trajectory",
        "W_MAX",
        "line_motion",
        "line_trajectory",
        "paper_trajectory",
        "plan_profile",
        "waypoint_motion",
    ],
    "validation": [
        "ALPHA_MAX",
        "ALPHA_RANGE",
        "BAD_RESULT",
        "COND_MAX",
        "FREE",
        "INFEASIBLE",
        "InvalidSampleError",
        "Masked",
        "NONFINITE",
        "OFF_COLUMN",
        "ON_INVALID",
        "PkmflexWarning",
        "PoseReport",
        "REASONS",
        "SINGULAR",
        "SINGULAR_MASS",
        "STRUT_MIN",
        "TELESCOPIC",
        "UNREACHABLE",
        "VALID",
        "ZERO_STRUT",
        "active_cond_estimate",
        "as_batch",
        "describe",
        "exact_cond",
        "first_invalid",
        "infeasible_codes",
        "invalid_message",
        "mass_codes",
        "match_batch",
        "on_invalid_mode",
        "real_array",
        "report",
        "singular_codes",
        "telescopic_range",
    ],
    "validity": [
        "D_ALPHA_MAX",
        "STRAIN_MAX",
        "ValidityWarning",
        "findings",
        "inverse_strut_scale",
        "outside",
        "strain",
        "warn_outside",
    ],
    "workspace": [
        "MAP_DISTRIBUTIONS",
        "MODEL_FAILURES",
        "STIFFNESS_PARAMETERS",
        "UNITS",
        "WorkspaceMap",
        "active_cond",
        "default_axes",
        "distribution_fields",
        "grid_points",
        "payload_limits",
        "stiffness_fields",
        "summary",
        "workspace_map",
        "write",
    ],
}


def _modules():
    out = {}
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC).with_suffix("")
        parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
        out[".".join(("pkmflex",) + parts)] = path
    return out


def _package_imports(name, path):
    """(imported module, line, at top level, names) for every import of pkmflex's own modules."""
    tree = ast.parse(path.read_text())
    pkg = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    top = {id(n) for n in tree.body}
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = pkg[: len(pkg) - node.level + 1]
            target = ".".join(base + ([node.module] if node.module else []))
            out.append((target, node.lineno, id(node) in top, [a.name for a in node.names]))
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("pkmflex"):
            out.append((node.module, node.lineno, id(node) in top, [a.name for a in node.names]))
    return out


def _graph():
    mods = _modules()
    edges = {m: set() for m in mods}
    for name, path in mods.items():
        for target, _, _, names in _package_imports(name, path):
            for n in names:
                full = f"{target}.{n}"
                if full in mods:
                    edges[name].add(full)
                elif target in mods:
                    edges[name].add(target)
    return mods, edges


def _layer(module):
    parts = module.split(".")
    return LAYERS[parts[1] if len(parts) > 1 else "__init__"]


def test_no_import_circle():
    _, edges = _graph()
    state = {}

    def visit(m, stack):
        state[m] = "open"
        for n in sorted(edges[m]):
            if n == m or n.startswith("pkmflex.generated"):
                continue
            if state.get(n) == "open":
                raise AssertionError(f"import circle: {' -> '.join(stack + [n])}")
            if n not in state:
                visit(n, stack + [n])
        state[m] = "done"

    for m in sorted(edges):
        if m not in state:
            visit(m, [m])


def test_imports_point_down_the_layers():
    _, edges = _graph()
    up = [
        f"{a} -> {b}"
        for a, targets in edges.items()
        for b in targets
        if not b.startswith("pkmflex.generated") and b != "pkmflex" and _layer(b) > _layer(a)
    ]
    assert not up, up


def test_the_package_imports_at_the_top_of_each_file():
    inside = [
        f"{path.relative_to(ROOT)}:{line}"
        for name, path in _modules().items()
        for _, line, at_top, _ in _package_imports(name, path)
        if not at_top
    ]
    assert not inside, inside


def test_no_private_name_imported_from_another_module():
    private = [
        f"{path.relative_to(ROOT)}:{line} {n}"
        for name, path in _modules().items()
        for target, line, _, names in _package_imports(name, path)
        for n in names
        if n.startswith("_") and not n.startswith("__")
    ]
    assert not private, private


def test_every_runtime_module_is_at_most_700_lines_and_there_are_layers():
    long = {
        str(p.relative_to(ROOT)): n
        for p in _modules().values()
        if (n := len(p.read_text().splitlines())) > 700
    }
    assert not long, long
    packages = [p.parent.name for p in SRC.glob("*/__init__.py") if p.parent.name != "generated"]
    assert len(packages) >= 5 and set(packages) <= set(LAYERS), packages


def test_derive_never_imports_the_runtime():
    found = []
    for path in sorted((ROOT / "derive").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            names = (
                [a.name for a in node.names]
                if isinstance(node, ast.Import)
                else [node.module or ""]
                if isinstance(node, ast.ImportFrom) and not node.level
                else []
            )
            found += [
                f"{path.relative_to(ROOT)}:{node.lineno}"
                for n in names
                if n == "pkmflex" or n.startswith("pkmflex.")
            ]
    assert not found, found


@pytest.mark.parametrize("old", sorted(FLAT_LAYOUT))
def test_every_name_of_the_flat_layout_keeps_its_path(old):
    """``pkmflex.<old>.<name>`` and ``import pkmflex.<old>`` for every public name the flat
    module had; a function or class is the very object of its new module."""
    module = importlib.import_module(f"pkmflex.{old}")
    assert getattr(pf, old) is module
    for name in FLAT_LAYOUT[old]:
        obj = getattr(module, name)
        home = getattr(obj, "__module__", None)
        if (inspect.isfunction(obj) or inspect.isclass(obj)) and home.startswith("pkmflex."):
            assert getattr(importlib.import_module(home), obj.__name__) is obj, (old, name)


def test_the_facade_names_what_it_exports():
    missing = [n for n in pf.__all__ if not hasattr(pf, n)]
    assert not missing and len(pf.__all__) == len(set(pf.__all__)), missing
