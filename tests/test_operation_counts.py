"""The operation counts each emitted kernel's docstring states (derived from the SymPy
expressions in ``derive/codegen/cse.py``) against a count of the emitted source itself: the
binary operators and calls of its loop body, read with Python's ``ast`` (the stores' ``+ 0.0``
and the pose checks' finiteness sums, which the docstring leaves out, set apart)."""

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MODULES = sorted((ROOT / "generated").glob("*.py")) + sorted(
    (ROOT / "generated" / "family").glob("struts*/*.py")
)
STATED = re.compile(
    r"Operations per sample of the emitted expressions: (\d+) additions, (\d+) "
    r"multiplications, (\d+) divisions, (\d+) square roots, (\d+) sines and cosines\."
)
CHECKS = {"nonfinite", "result", "code", "flag"}  # the pose checks' own lines


def _loop(fn):
    for node in ast.walk(fn):
        if (
            isinstance(node, ast.For)
            and isinstance(node.iter, ast.Call)
            and getattr(node.iter.func, "id", "") in ("prange", "range")
        ):
            return node
    return None


def _count(loop) -> list:
    adds = muls = divs = roots = trig = 0
    for stmt in loop.body:
        target = stmt.targets[0] if isinstance(stmt, ast.Assign) else None
        if isinstance(target, ast.Name) and target.id in CHECKS:
            continue
        value = stmt.value if isinstance(stmt, ast.Assign) else None
        if value is None:
            continue
        for node in ast.walk(value):
            if isinstance(node, ast.BinOp):
                if isinstance(node.op, (ast.Add, ast.Sub)):
                    zero = isinstance(node.right, ast.Constant) and node.right.value == 0.0
                    adds += 0 if zero and node is value else 1
                elif isinstance(node.op, ast.Mult):
                    muls += 1
                elif isinstance(node.op, ast.Div):
                    divs += 1
            elif isinstance(node, ast.Call):
                name = ast.unparse(node.func)
                roots += name == "math.sqrt"
                trig += name in ("_sin", "_cos")
    return [adds, muls, divs, roots, trig]


def _kernels():
    out = []
    for path in MODULES:
        tree = ast.parse(path.read_text())
        for fn in tree.body:
            if isinstance(fn, ast.FunctionDef):
                m = STATED.search(ast.get_docstring(fn) or "")
                if m:
                    out.append(
                        pytest.param(
                            fn,
                            [int(g) for g in m.groups()],
                            id=f"{path.parent.name}/{path.stem}.{fn.name}",
                        )
                    )
    return out


KERNELS = _kernels()


def test_every_emitted_kernel_states_its_operations():
    assert len(KERNELS) >= 14 * 7, len(KERNELS)


@pytest.mark.parametrize("fn, stated", KERNELS)
def test_the_stated_operations_are_those_of_the_emitted_source(fn, stated):
    loop = _loop(fn)
    assert loop is not None
    counted = _count(loop)
    # the finishing programs' helper calls are not counted by the docstring, nor by this count
    assert counted == stated, (fn.name, counted, stated)
