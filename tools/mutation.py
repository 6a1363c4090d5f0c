"""The mutation check (``make mutation``; not part of ``make test``).

Each mutation is a plausible bug: a sign, an index, left for right, one strut's number for
another's, a constant typed in, a chunk boundary, the force distribution. Each is applied to a
fresh copy of the repository in a temporary folder (the working tree is never touched); where
``derive/`` changed, the copy's ``generated/`` is emitted again from the mutated derivation (and
the audit written again when an audit test is among the mutation's tests); then the tests
relevant to the mutation run in the copy, stopping at the first failure. A mutation is killed
when a test fails. The run prints every mutation with its verdict and the test that killed it,
the kill rate and the survivors; a survivor marked ``equivalent`` comes with the reason it
cannot change any output. Exit status 0 when every mutation that is not equivalent is killed.

How the copy's code, not the working tree's, is what runs: the copy's ``src`` is first on
``PYTHONPATH`` and ``src/pkmflex/generated`` links to the copy's ``generated/`` (the editable
install would otherwise map ``pkmflex.generated`` to the working tree); a probe in every copy
prints where ``pkmflex``, ``pkmflex.generated``, ``derive`` and the tests' helpers are imported
from and the run stops if any is outside the copy. Mutations of ``derive/`` run the kernels with
``NUMBA_DISABLE_JIT=1`` (as plain Python, so no recompilation: minutes saved per mutation), the
others with the compiled kernels from a cache warmed once for the unmutated copy. Both modes
first run every selected test on the unmutated copy (the control), which must pass.

    python tools/mutation.py [--jobs N] [--only NAME ...] [--list] [--keep]
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# -- the tests a mutation is run against -------------------------------------------------------
KIN = ("tests/test_kinematics.py",)
LAG = (
    "tests/test_dynamics.py::test_generalized_force_matches_lagrange",
    "tests/test_dynamics.py::test_mass_bias_gravity_match_lagrange",
)
POWER = ("tests/test_power_balance.py",)
DEF = ("tests/test_deformation.py::test_u_and_d_alpha_against_numpy_eqs_45_to_49",)
DIST = ("tests/test_distribution.py",)
AUDIT = ("tests/test_audit.py::test_the_asymmetric_set_gives_the_same_verdicts",)
CHUNKS = ("tests/test_chunks.py",)
POSECODES = ("tests/test_posecodes.py",)
POOL = ("tests/test_resultpool.py",)
ACC = ("tests/test_accuracy.py::test_towards_the_reach_limit_results_stay_finite_or_are_refused",)


@dataclass(frozen=True)
class Mutation:
    """Replace ``old`` (a string, or a tuple of strings, each occurring exactly once in
    ``path``) by ``new`` (the same shape)."""

    name: str
    path: str
    old: str | tuple
    new: str | tuple
    tests: tuple
    why: str
    equivalent: str = ""  # why it cannot change an output (expected to survive)

    @property
    def edits(self):
        if isinstance(self.old, str):
            return [(self.old, self.new)]
        return list(zip(self.old, self.new))

    @property
    def derive(self) -> bool:
        return self.path.startswith("derive/")


M = Mutation
MUTATIONS = [
    # -- physics: the derivation (derive/) ------------------------------------------------------
    M(
        "link2-length-L1",
        "derive/model/geometry.py",
        'prog.define(f"q{i}", y + L * s.cb[i]',
        'prog.define(f"q{i}", y + P["L1"] * s.cb[i]',
        KIN + AUDIT,
        "slider 2's height computed with L1 instead of L2 (left for right)",
    ),
    M(
        "link2-inertia-I21",
        "derive/model/dynamics.py",
        'P[f"m2{i}"],\n            P[f"I2{i}"],',
        'P[f"m2{i}"],\n            P["I21"],',
        POWER + LAG,
        "link 2 given link 1's inertia I21 instead of I22",
    ),
    M(
        "deformation-literal-9.8",
        "derive/model/deformation.py",
        "    g = GRAVITY\n",
        "    g = sp.Matrix([0, -sp.Rational(49, 5)])\n",
        DEF,
        "the deformation uses a literal 9.8 m/s^2 instead of the parameter g",
    ),
    M(
        "columns-swapped",
        "derive/model/symbols.py",
        'return -P["d"] / 2 if i == 1 else P["d"] / 2',
        'return P["d"] / 2 if i == 1 else -P["d"] / 2',
        LAG,
        "column 1 placed at +d/2 and column 2 at -d/2",
    ),
    M(
        "centripetal-sign",
        "derive/model/dynamics.py",
        "- b.omega**2 * b.r_pg)",
        "+ b.omega**2 * b.r_pg)",
        POWER + LAG,
        "sign of the centripetal term of the inertial force",
    ),
    M(
        "lower-part-offset-sign",
        "derive/model/dynamics.py",
        '            P[f"l{i}2"] / 2 * pos.s[i],\n            "Eqs. 38-39",',
        '            -P[f"l{i}2"] / 2 * pos.s[i],\n            "Eqs. 38-39",',
        POWER + LAG,
        "the lower part's centre placed on the wrong side of B",
    ),
    M(
        "upper-part-length-li2",
        "derive/model/dynamics.py",
        '-P[f"l{i}1"] / 2 * pos.s[i],\n            "Eqs. 36-37",',
        '-P[f"l{i}2"] / 2 * pos.s[i],\n            "Eqs. 36-37",',
        POWER + LAG,
        "the upper part's centre at l_i2/2 instead of l_i1/2 from E_i",
    ),
    M(
        "platform-centre-at-B",
        "derive/model/dynamics.py",
        'pos.RrB / 2, "Eqs. 40-41"',
        'pos.RrB, "Eqs. 40-41"',
        POWER + LAG,
        "the platform's centre of mass at B instead of midway A-B",
    ),
    M(
        "strut3-lower-mass-m42",
        "derive/model/dynamics.py",
        'f"lower{i}",\n            P[f"m4{i}"],',
        'f"lower{i}",\n            P[f"m4{min(i, 2)}"],',
        POWER + LAG,
        "strut 3's lower part given strut 2's mass (strut numbers)",
    ),
    M(
        "sin-phi-sign",
        "derive/model/geometry.py",
        'prog.define(f"sphi{i}", -be[0] / s.l[i]',
        'prog.define(f"sphi{i}", be[0] / s.l[i]',
        KIN + POWER,
        "sign of sin(phi_i): the strut direction mirrored in x",
    ),
    M(
        "strut3-top-at-H-plus-h",
        "derive/model/geometry.py",
        "3: sp.Matrix([0, H]),",
        "3: sp.Matrix([0, H + h]),",
        KIN,
        "the fixed pivot E_3 placed at H + h (a constant slip)",
    ),
    M(
        "gravity-sign",
        "derive/model/symbols.py",
        'GRAVITY = sp.Matrix([0, -P["g"]])',
        'GRAVITY = sp.Matrix([0, P["g"]])',
        POWER + LAG,
        "gravity along +Y",
    ),
    M(
        "strut3-pivot-accel-slider2",
        "derive/model/kinematics.py",
        "a.aE = {i: prog.ddt(prog.ddt(pos.Ecol[i])) for i in (1, 2, 3)}",
        "a.aE = {i: prog.ddt(prog.ddt(pos.Ecol[min(i, 2)])) for i in (1, 2, 3)}",
        DEF,
        "the fixed pivot E_3 given slider 2's acceleration (strut numbers)",
    ),
    M(
        "deformation-lower-length-li1",
        "derive/model/deformation.py",
        "+ f_l * li2 / 2) / EA",
        "+ f_l * li1 / 2) / EA",
        DEF,
        "the lower part's term of u_i with l_i1 instead of l_i2",
    ),
    M(
        "joint-deformation-sign",
        "derive/model/deformation.py",
        '-(f_u + f_l) / P["k"]',
        '-(f_u - f_l) / P["k"]',
        DEF,
        "sign of the lower part's load in the joint deformation",
    ),
    M(
        "strut-force-off-by-one",
        "derive/model/deformation.py",
        "(-tau[i + 1] * pos.l[i]",
        "(-tau[i] * pos.l[i]",
        DEF,
        "strut i deformed by the force of the joint before it (off by one)",
    ),
    M(
        "compatibility-column-y",
        "derive/model/deformation.py",
        "U.append(J[i + 1, 2])",
        "U.append(J[i + 1, 1])",
        DEF,
        "U_i taken from the y column of J instead of the alpha column",
    ),
    M(
        "least-squares-not-squared",
        "derive/model/deformation.py",
        "w[i] * U[i] ** 2 for i in range(3)",
        "w[i] * U[i] for i in range(3)",
        DEF,
        "the least-squares denominator sum w_i U_i instead of sum w_i U_i^2",
    ),
    M(
        "distribution-inactive-carry",
        "derive/model/distribution.py",
        "w[j] * sum(J[j, c] * lam[c] for c in range(3))",
        "sum(J[j, c] * lam[c] for c in range(3))",
        DIST,
        "an inactive actuator is given the force of its row",
    ),
    M(
        "distribution-drops-l3",
        "derive/model/distribution.py",
        "w[j] * J[j, r] * J[j, c] for j in range(5)",
        "w[j] * J[j, r] * J[j, c] for j in range(4)",
        DIST,
        "the normal matrix J_a^T J_a summed over the first four actuators only",
    ),
    M(
        "distribution-adjugate-transposed",
        "derive/model/distribution.py",
        "adj[r, c] * inv_det",
        "adj[c, r] * inv_det",
        DIST,
        "the adjugate read transposed",
        equivalent="J_a^T J_a is symmetric, so its adjugate is too: the emitted kernels are "
        "byte-identical",
    ),
    M(
        "strut-inertias-I3-I4-swapped",
        "derive/model/dynamics.py",
        ('P[f"m3{i}"],\n            P[f"I3{i}"],', 'P[f"m4{i}"],\n            P[f"I4{i}"],'),
        ('P[f"m3{i}"],\n            P[f"I4{i}"],', 'P[f"m4{i}"],\n            P[f"I3{i}"],'),
        POWER + LAG + DEF,
        "the inertias of the upper and lower parts of strut i swapped",
        equivalent="both parts of strut i rotate with phi_i, so only I3i + I4i enters Q (and the "
        "deformation uses no inertia): every output is unchanged to round-off",
    ),
    # -- the runtime (src/pkmflex) ---------------------------------------------------------------
    M(
        "absent-strut-keeps-inertia",
        "src/pkmflex/robot/manipulator.py",
        "theta[..., [PARAMETER_NAMES.index(f) for f in fields]] = 0.0",
        "theta[..., [PARAMETER_NAMES.index(f) for f in fields]] *= 1.0",
        LAG,
        "an absent strut keeps its masses and inertias",
    ),
    M(
        "absent-strut-keeps-I3",
        "src/pkmflex/robot/manipulator.py",
        '(f"m3{i}", f"m4{i}", f"I3{i}", f"I4{i}")',
        '(f"m3{i}", f"m4{i}", f"I4{i}")',
        LAG,
        "an absent strut keeps its upper part's inertia",
    ),
    M(
        "absent-strut-index",
        "src/pkmflex/robot/manipulator.py",
        "N_SLIDERS + i - 1: (",
        "N_SLIDERS + i - 2: (",
        LAG,
        "the struts present read from the wrong actuator (strut numbers)",
    ),
    M(
        "chunk-boundary",
        "src/pkmflex/engine/batches.py",
        "hi = min(n, lo + step)",
        "hi = min(n, lo + step - 1)",
        CHUNKS,
        "each chunk stops one sample short of the next",
    ),
    M(
        "row-flags-ignored",
        "src/pkmflex/engine/batches.py",
        "flagged = cc.any()",
        "flagged = False",
        CHUNKS,
        "a chunk the row kernel flagged samples in skips the checks after the kernel",
    ),
    M(
        "row-flags-not-reset",
        "src/pkmflex/engine/batches.py",
        "cc[cc == poses.TO_CONFIRM] = poses.VALID",
        "cc[cc == poses.TO_CONFIRM] = poses.TO_CONFIRM",
        CHUNKS,
        "the samples flagged to be confirmed keep their flag through the checks",
    ),
    M(
        "validity-check-skipped",
        "src/pkmflex/engine/batches.py",
        "(any_flagged or not qty.flags_check)",
        "(not qty.flags_check)",
        CHUNKS,
        "the small-deformation check never runs for the deformation twin's batches",
    ),
    M(
        "row-cond-flag-dropped",
        "generated/chain.py",
        "confirm = (result != 0.0) | (not (math.sqrt(cond) <= lim[12]))",
        "confirm = result != 0.0",
        CHUNKS,
        "the row kernels do not flag a condition estimate above cond_max",
    ),
    M(
        "row-strain-flag-dropped",
        "generated/chain.py",
        "outside = (abs(d_alpha) > lim[13]) | (e > lim[17])",
        "outside = abs(d_alpha) > lim[13]",
        POSECODES,
        "the deformation twin does not flag a strain past the small-deformation limit",
    ),
    M(
        "pool-block-not-taken",
        "src/pkmflex/engine/resultpool.py",
        "mem = _free.pop(i)",
        "mem = _free[i]",
        POOL,
        "the pool hands out memory and keeps it, so two live results can share it",
    ),
    M(
        "pool-given-back-at-once",
        "src/pkmflex/engine/resultpool.py",
        "    return np.asarray(_Block(mem, shape))",
        "    _give_back(mem)\n    return mem.reshape(shape)",
        POOL,
        "the memory goes back to the pool as it is handed out, not when the result is dropped",
    ),
    M(
        "pool-fork-unhandled",
        "src/pkmflex/engine/resultpool.py",
        "os.register_at_fork(after_in_child=_after_fork_in_child)",
        "pass",
        POOL,
        "a forked child inherits the parent's pool and its lock as they were at the fork",
    ),
    M(
        "pool-limit-ignored",
        "src/pkmflex/engine/resultpool.py",
        'while _state["held"] > nbytes:',
        'while _state["held"] > 2 * nbytes:',
        POOL,
        "dropped memory is kept beyond the limit",
    ),
    M(
        "pool-any-larger-block",
        "src/pkmflex/engine/resultpool.py",
        "if _free[i].size == count:",
        "if _free[i].size >= count:",
        POOL,
        "a request takes any larger block, not one of its own size",
    ),
    M(
        "error-index-in-chunk",
        "src/pkmflex/engine/batches.py",
        "index=lo + i, reason=reason)",
        "index=i, reason=reason)",
        CHUNKS,
        "the exception's index counted within the chunk, not the batch",
    ),
    M(
        "message-index-in-chunk",
        "src/pkmflex/engine/batches.py",
        "index=lo + i), reason",
        "index=i), reason",
        CHUNKS,
        "the message's sample number counted within the chunk",
    ),
    M(
        "broadcast-row",
        "src/pkmflex/engine/layout.py",
        "a[:1] if a.shape[0] == 1 else",
        "a[:1] if a.shape[0] == 0 else",
        CHUNKS,
        "one row given for the whole batch is not broadcast (the column kernels' copy)",
    ),
    M(
        "first-invalid-off-by-one",
        "src/pkmflex/engine/layout.py",
        "        if code[j] != 0:\n            return j\n",
        "        if code[j] != 0:\n            return j + 1\n",
        CHUNKS,
        "the first bad sample of a chunk one too far",
    ),
    M(
        "beta-from-cos-sin",
        "src/pkmflex/engine/quantities.py",
        'np.arctan2(o["beta_sc"][..., 0::2], o["beta_sc"][..., 1::2])',
        'np.arctan2(o["beta_sc"][..., 1::2], o["beta_sc"][..., 0::2])',
        KIN,
        "the link angle from (cos, sin) instead of (sin, cos)",
    ),
    M(
        "reach-limits-L1-L2-swapped",
        "src/pkmflex/engine/poses.py",
        'v[at("x_min")], v[at("x_max")] = params.d / 2 - params.L2, -params.d / 2 + params.L1',
        'v[at("x_min")], v[at("x_max")] = params.d / 2 - params.L1, -params.d / 2 + params.L2',
        ACC + ("tests/test_posecodes.py",),
        "the reach limits of the two links swapped (left for right)",
    ),
]


# -- copies of the repository -------------------------------------------------------------------
def tracked_files(root: Path) -> list:
    """Files of the repository: tracked and untracked, not ignored (git ls-files)."""
    out = subprocess.run(
        ["git", "ls-files", "-z", "-co", "--exclude-standard"],
        cwd=root,
        capture_output=True,
        check=True,
    ).stdout
    return [f for f in out.decode().split("\0") if f and (root / f).is_file()]


def make_copy(src: Path, files, dest: Path) -> Path:
    """Copy ``files`` of ``src`` into ``dest`` (modification times kept) and link
    ``src/pkmflex/generated`` to the copy's ``generated/``."""
    for f in files:
        target = dest / f
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src / f, target)
    link = dest / "src" / "pkmflex" / "generated"
    if not link.exists():
        link.symlink_to(Path("..") / ".." / "generated", target_is_directory=True)
    return dest


def clone(base: Path, dest: Path) -> Path:
    """A copy of a prepared copy (its kernel cache included, times kept)."""
    shutil.copytree(base, dest, symlinks=True)
    return dest


def environment(copy: Path, jit: bool) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "NUMBA_"))}
    env.update(
        PYTHONPATH=str(copy / "src"),
        PYTHONHASHSEED="0",
        PKMFLEX_ROOT=str(copy),
        HYPOTHESIS_PROFILE="ci",
        NUMBA_NUM_THREADS="1",
        MPLBACKEND="Agg",
    )
    if not jit:
        env["NUMBA_DISABLE_JIT"] = "1"
    return env


PROBE = (
    "import sys, pkmflex, pkmflex.generated, derive; from reference import bodies; "
    "print(pkmflex.__file__); print(pkmflex.generated.__file__); print(derive.__file__); "
    "print(bodies.__file__)"
)


def probe(copy: Path, jit: bool) -> None:
    """Stop unless the copy's own packages are the ones imported."""
    out = subprocess.run(
        [sys.executable, "-c", PROBE],
        cwd=copy,
        capture_output=True,
        text=True,
        env={**environment(copy, jit), "PYTHONPATH": f"{copy / 'src'}:{copy}:{copy / 'tests'}"},
    )
    paths = out.stdout.split()
    real = copy.resolve()
    if (
        out.returncode != 0
        or len(paths) != 4
        or not all(Path(p).resolve().is_relative_to(real) for p in paths)
    ):
        raise SystemExit(f"the copy {copy} does not import its own code:\n{out.stdout}{out.stderr}")


def regenerate(copy: Path, audit: bool) -> subprocess.CompletedProcess:
    """Emit the kernels (and, with ``audit``, the paper audit) of the copy's derivation."""
    code = (
        "import sys; from pathlib import Path; from derive.codegen import emit; "
        "emit.main(['generated'], log=lambda *a: None)"
    )
    if audit:
        code += (
            "; from derive.audit import compare; compare.main(['generated'], log=lambda *a: None)"
        )
    return subprocess.run(
        [sys.executable, "-c", code],
        cwd=copy,
        capture_output=True,
        text=True,
        env=environment(copy, jit=True),
        timeout=900,
    )


def run_tests(copy: Path, tests, jit: bool, first_failure=True) -> subprocess.CompletedProcess:
    args = [
        sys.executable,
        "-m",
        "pytest",
        "-q",
        "-rfE",
        "-p",
        "no:cacheprovider",
        f"--rootdir={copy}",
        "-c",
        str(copy / "pyproject.toml"),
        *tests,
    ]
    if first_failure:
        args.insert(4, "-x")
    return subprocess.run(
        args, cwd=copy, capture_output=True, text=True, env=environment(copy, jit), timeout=1800
    )


def _kernels(copy: Path) -> dict:
    return {
        p.name: p.read_bytes()
        for p in sorted((copy / "generated").glob("*.py"))
        if p.name != "__init__.py"
    }


def _failed(out: str) -> str:
    m = re.search(r"^(?:FAILED|ERROR) (\S+)", out, re.M)
    return m[1] if m else "(no test named; see the output)"


# -- one mutation -------------------------------------------------------------------------------
@dataclass
class Outcome:
    mutation: Mutation
    killed: bool
    by: str
    seconds: float
    identical: bool = False


def apply(copy: Path, mut: Mutation) -> None:
    path = copy / mut.path
    text = path.read_text()
    for old, new in mut.edits:
        found = text.count(old)
        if found != 1:
            raise SystemExit(
                f"mutation {mut.name}: {old!r} occurs {found} times in "
                f"{mut.path}, expected once: the list is out of date"
            )
        text = text.replace(old, new)
    path.write_text(text)


def run_one(mut: Mutation, bases: dict, work: Path) -> Outcome:
    t0 = time.perf_counter()
    copy = clone(bases[mut.derive], work / mut.name)
    before = _kernels(copy)
    apply(copy, mut)
    identical = False
    if mut.derive:
        gen = regenerate(copy, audit=any("test_audit" in t for t in mut.tests))
        if gen.returncode != 0:
            last = (gen.stderr.strip().splitlines() or ["?"])[-1]
            return Outcome(mut, True, f"the generator: {last}", time.perf_counter() - t0)
        identical = _kernels(copy) == before
    res = run_tests(copy, mut.tests, jit=not mut.derive)
    killed = res.returncode != 0
    by = _failed(res.stdout) if killed else ""
    return Outcome(mut, killed, by, time.perf_counter() - t0, identical)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2, help="mutations run at once (default 2)")
    ap.add_argument("--only", nargs="+", metavar="NAME", help="run only these mutations")
    ap.add_argument("--list", action="store_true", help="list the mutations and exit")
    ap.add_argument("--keep", action="store_true", help="keep the copies (printed folder)")
    args = ap.parse_args(argv)
    muts = [m for m in MUTATIONS if not args.only or m.name in args.only]
    if args.list or not muts:
        for m in MUTATIONS:
            print(f"{m.name:36s} {m.path:32s} {m.why}")
        return 0 if args.list else 2
    t0 = time.perf_counter()
    work = Path(tempfile.mkdtemp(prefix="pkmflex-mutation-"))
    try:
        files = tracked_files(ROOT)

        def control(derive_mode):
            base = make_copy(ROOT, files, work / ("base-derive" if derive_mode else "base-runtime"))
            jit = not derive_mode
            cache = ROOT / "generated" / "__pycache__"
            if jit and cache.is_dir():  # the working tree's kernel cache, if current
                shutil.copytree(cache, base / "generated" / "__pycache__", dirs_exist_ok=True)
            probe(base, jit)
            tests = sorted({t for m in muts if m.derive == derive_mode for t in m.tests})
            # the control: every selected test passes on the unmutated copy (and, with the
            # compiled kernels, this run warms the copy's kernel cache for every mutation)
            ctl = run_tests(base, tests, jit, first_failure=False)
            if ctl.returncode != 0:
                print(ctl.stdout[-4000:], ctl.stderr[-2000:])
                raise SystemExit("the unmutated copy fails its tests: no mutation can be judged")
            mode = "derive, NUMBA_DISABLE_JIT=1" if derive_mode else "runtime, compiled"
            print(
                f"control ({mode}): {len(tests)} test selections pass on the unmutated copy "
                f"({time.perf_counter() - t0:.0f} s)",
                flush=True,
            )
            return derive_mode, base

        modes = sorted({m.derive for m in muts})
        with ThreadPoolExecutor(max_workers=max(1, min(args.jobs, len(modes)))) as pool:
            bases = dict(pool.map(control, modes))
        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            outcomes = []
            for out in pool.map(lambda m: run_one(m, bases, work), muts):
                outcomes.append(out)
                m = out.mutation
                verdict = f"killed by {out.by}" if out.killed else "SURVIVED"
                if out.identical:
                    verdict += " (kernels byte-identical)"
                print(f"{m.name:36s} {verdict}  [{out.seconds:.0f} s]", flush=True)
    finally:
        if args.keep:
            print(f"copies kept in {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)
    killed = [o for o in outcomes if o.killed]
    survivors = [o for o in outcomes if not o.killed]
    explained = [o for o in survivors if o.mutation.equivalent]
    unexplained = [o for o in survivors if not o.mutation.equivalent]
    judged = len(outcomes) - len(explained)
    print(
        f"\nkill rate: {len(killed)}/{len(outcomes)} mutations killed "
        f"({len(killed)}/{judged} = {100.0 * len(killed) / max(judged, 1):.0f} % of the "
        f"non-equivalent ones), {time.perf_counter() - t0:.0f} s"
    )
    for o in explained:
        print(f"survivor {o.mutation.name} (equivalent): {o.mutation.equivalent}")
    for o in unexplained:
        print(
            f"SURVIVOR {o.mutation.name}: {o.mutation.why} ({o.mutation.path}); "
            f"tests run: {', '.join(o.mutation.tests)}"
        )
    for o in killed:
        if o.mutation.equivalent:
            print(f"note: {o.mutation.name} was marked equivalent but was killed by {o.by}")
    return 1 if unexplained else 0


if __name__ == "__main__":
    sys.exit(main())
