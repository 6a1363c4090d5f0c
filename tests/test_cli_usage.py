"""The command line as a newcomer meets it, through real processes: version, usage, help with
examples, parameter files (partial, template, bad paths), defaults, trajectories from files,
output formats, large runs in bounded memory, and flags for results outside the model.

Truths: the Python API computing the same run, the TOML parser, the files written.
"""

import builtins
import json
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

import pkmflex as pf
from pkmflex import cli, compilecache
from pkmflex.engine import memory
from pkmflex.io import tables

pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")

EXE = Path(sys.executable).with_name("pkmflex")


def run(*args, cwd=None, env=None):
    if not EXE.exists():
        pytest.skip("the pkmflex command is not installed")
    return subprocess.run(
        [str(EXE), *map(str, args)], capture_output=True, text=True, cwd=cwd, env=env, timeout=600
    )


def one_error_line(r):
    lines = [
        ln
        for ln in r.stderr.splitlines()
        if ln.strip() and not ln.startswith(("pkmflex: warning:", "pkmflex: note:"))
    ]
    assert r.returncode == 2 and len(lines) == 1 and lines[0].startswith("pkmflex: error: "), (
        r.returncode,
        r.stderr,
    )
    return lines[0]


def test_version_and_bare_usage():
    r = run("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"pkmflex {pf.__version__}"
    r = run()
    assert r.returncode == 0 and r.stdout.startswith("usage: pkmflex")
    commands = cli.build_parser()._subparsers._group_actions[0].choices
    lines = r.stdout.splitlines()
    for name, _sub in commands.items():
        hit = [ln for ln in lines if ln.strip().startswith(name + " ")]
        assert len(hit) == 1, name  # the command and its summary, one line
        summary = next(
            a.help
            for a in cli.build_parser()._subparsers._group_actions[0]._choices_actions
            if a.dest == name
        )
        assert summary and summary in hit[0]


def test_python_dash_m_is_the_command():
    r = subprocess.run(
        [sys.executable, "-m", "pkmflex", "--version"], capture_output=True, text=True, timeout=600
    )
    assert r.returncode == 0 and r.stdout.strip() == f"pkmflex {pf.__version__}"


def test_every_subcommand_has_a_description_and_an_example():
    commands = cli.build_parser()._subparsers._group_actions[0].choices
    assert {"reproduce", "simulate", "check-params", "params", "warm-up"} <= set(commands)
    for name in commands:
        r = run(name, "--help")
        assert r.returncode == 0, name
        desc = commands[name].description
        assert desc and desc.split("\n")[0] in r.stdout, name
        examples = r.stdout.split("examples:\n", 1)
        assert len(examples) == 2 and f"pkmflex {name}" in examples[1], name


# -- parameter files --------------------------------------------------------------------------
def test_bad_parameter_paths_get_one_line_naming_the_path_and_the_problem(tmp_path):
    (tmp_path / "folder.toml").mkdir()
    (tmp_path / "prose.toml").write_text("this is not TOML\n")
    (tmp_path / "binary.toml").write_bytes(b"\xff\xfe\x00\x01")
    for name, problem in (
        ("folder.toml", "is a directory"),
        ("prose.toml", "not a valid TOML"),
        ("binary.toml", "not a UTF-8 text file"),
        ("absent.toml", "no such"),
    ):
        line = one_error_line(run("simulate", "-n", "11", "--params", tmp_path / name))
        assert str(tmp_path / name) in line and problem in line, line


def test_an_unreadable_parameter_file(tmp_path, monkeypatch, capsys):
    # the tests run as root, who reads any file: refuse the read the way the OS would
    path = tmp_path / "locked.toml"
    path.write_text("k = 1e7\n")
    real_open = builtins.open

    def locked(file, *a, **kw):
        if Path(file) == path:
            raise PermissionError(13, "Permission denied", str(path))
        return real_open(file, *a, **kw)

    monkeypatch.setattr(builtins, "open", locked)
    assert cli.main(["check-params", "--params", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(path) in err[0] and "Permission denied" in err[0]


def test_a_partial_parameter_file_takes_the_rest_from_the_paper(tmp_path):
    (tmp_path / "mine.toml").write_text("# only what changes\nk = 5.0e7\nmN = 180.0\n")
    out = tmp_path / "run.csv"
    r = run(
        "simulate", "--case", "one", "-n", "101", "--params", tmp_path / "mine.toml", "--out", out
    )
    assert r.returncode == 0, r.stderr
    expect = pf.simulate(
        pf.Manipulator.paper_case("one", pf.Parameters.paper().replace(k=5.0e7, mN=180.0)),
        pf.paper_trajectory(n=101),
    )
    np.testing.assert_array_equal(tables.read(out)["d_alpha [rad]"], expect.d_alpha)
    r = run("params", "--params", tmp_path / "mine.toml")
    assert tomllib.loads(r.stdout) == pf.Parameters.paper().replace(k=5.0e7, mN=180.0).as_dict()


def test_the_template_is_commented_with_units_and_uncommented_is_the_paper_set(tmp_path):
    r = run("params", "--template")
    assert r.returncode == 0
    assert tomllib.loads(r.stdout) == {}  # every field commented out
    body = [ln for ln in r.stdout.splitlines() if ln.startswith("# ") and " = " in ln]
    assert [ln.split()[1] for ln in body] == list(pf.PARAMETER_NAMES)
    for ln, name in zip(body, pf.PARAMETER_NAMES):
        assert f"# {pf.model.parameters.UNITS[name]}: " in ln, ln
    active = "\n".join(ln[2:] for ln in body) + "\n"
    assert tomllib.loads(active) == pf.Parameters.paper().as_dict()
    (tmp_path / "t.toml").write_text(r.stdout)
    assert pf.Parameters.from_toml(tmp_path / "t.toml") == pf.Parameters.paper()


# -- defaults and options -------------------------------------------------------------------------
def test_reproduce_writes_into_out_by_default(tmp_path):
    r = run("reproduce", "-n", "501", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out" / "fig2.png").is_file() and (tmp_path / "out" / "summary.md").is_file()
    assert "out/" in r.stdout.splitlines()[-1]


def test_counts_in_scientific_notation_and_the_column_check(tmp_path):
    r = run("simulate", "-n", "1e3")
    assert r.returncode == 0 and "1000 samples" in r.stdout, r.stderr
    # y = 1.9 m puts q_i = y + L_i cos(beta_i) above H - h = 2.75 m
    args = ("simulate", "--start", "0,1.9,0", "--end", "0.1,1.9,0", "-n", "51")
    assert run(*args).returncode == 0
    line = one_error_line(run(*args, "--check-columns"))
    assert "slider off column" in line and "sample 0" in line


def test_a_trajectory_file_drives_the_simulation(tmp_path):
    tr = pf.Trajectory.from_waypoints([(-0.3, 0.4, 0.0), (0.2, 0.5, 0.2), (0.2, 0.5, -0.1)], n=801)
    traj_file = tmp_path / "motion.csv"
    tables.write(
        traj_file,
        {"t [s]": tr.t, "x [m]": tr.p[:, 0], "y [m]": tr.p[:, 1], "alpha [rad]": tr.p[:, 2]},
    )
    out = tmp_path / "run.parquet"
    r = run("simulate", "--case", "one", "--trajectory", traj_file, "--out", out)
    assert r.returncode == 0, r.stderr
    assert "801 samples" in r.stdout and "parquet" in r.stdout
    expect = pf.simulate(pf.Manipulator.paper_case("one"), pf.Trajectory.from_csv(traj_file))
    back = tables.read(out)
    np.testing.assert_array_equal(back["d_alpha [rad]"], expect.d_alpha)
    np.testing.assert_array_equal(back["alphadot [rad/s]"], expect.pdot[:, 2])
    line = one_error_line(run("simulate", "--trajectory", traj_file, "--start", "0,0.4,0"))
    assert "drop --start" in line


@pytest.mark.parametrize("fmt", ["csv", "npz", "parquet"])
def test_output_formats_hold_the_same_samples(tmp_path, fmt):
    out = tmp_path / "run.data"
    r = run("simulate", "-n", "201", "--fx", "-1e3", "--out", out, "--format", fmt)
    assert r.returncode == 0, r.stderr
    res = pf.simulate(
        pf.Manipulator.paper_case("two"), pf.paper_trajectory(n=201), f_ext=[-1000.0, 0.0, 0.0]
    )
    pay = res.max_payload(direction=-1)
    back = tables.read(out, fmt)
    for k, v in res.columns(pay).items():
        assert np.array_equal(back[k], v), k


def test_a_large_run_streams_in_bounded_memory(tmp_path):
    """3e6 samples held at once need about 2 GB (trajectory, result and payload); streamed
    in pieces the process stays far below that."""
    out = tmp_path / "big.npz"
    code = (
        "import resource, subprocess, sys; "
        f"r = subprocess.run([{str(EXE)!r}, 'simulate', '-n', '3e6', '--out', {str(out)!r}],"
        " capture_output=True, text=True); "
        "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss); "
        "sys.stderr.write(r.stderr)"
    )
    if not EXE.exists():
        pytest.skip("the pkmflex command is not installed")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    status, peak_kib = map(int, r.stdout.split())
    assert status == 0, r.stderr
    in_memory = 3e6 * (memory.TRAJECTORY_BYTES + memory.SIMULATION_BYTES + memory.PAYLOAD_BYTES)
    assert peak_kib * 1024 < 0.4 * in_memory, (peak_kib, in_memory)
    with np.load(out) as z:
        assert z["d_alpha"].shape == (3_000_000,) and z["columns"][0] == "t [s]"


def test_results_outside_the_models_validity_are_flagged(tmp_path):
    (tmp_path / "weak.toml").write_text("E0 = 2.1e-11\n")
    r = run("simulate", "-n", "101", "--params", tmp_path / "weak.toml")
    assert r.returncode == 0, r.stderr
    line = next(ln for ln in r.stdout.splitlines() if ln.startswith("max |d_alpha|"))
    assert "OUTSIDE THE MODEL'S VALIDITY at 101 of 101 samples" in line
    validity_lines = [ln for ln in r.stderr.splitlines() if "small-deformation" in ln]
    assert len(validity_lines) == 1 and validity_lines[0].startswith("pkmflex: warning:")


def test_only_the_joint_stiffness_changed_gives_at_most_one_warning_line(tmp_path):
    (tmp_path / "k.toml").write_text("k = 5e7\n")
    r = run("simulate", "-n", "51", "--params", tmp_path / "k.toml")
    warn = [ln for ln in r.stderr.splitlines() if ln.startswith("pkmflex: warning:")]
    assert r.returncode == 0 and len(warn) <= 1
    assert all("reference path" not in ln for ln in warn)


def test_warm_up_fills_an_empty_cache_and_the_cli_says_when_it_compiles(tmp_path):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    r = run("simulate", "-n", "11", env=env)
    notes = [ln for ln in r.stderr.splitlines() if ln.startswith("pkmflex: note:")]
    assert r.returncode == 0 and len(notes) == 1 and "compiling 3 kernel(s)" in notes[0]
    r = run("simulate", "-n", "11", env=env)
    assert r.returncode == 0 and "pkmflex: note:" not in r.stderr
    # under a force distribution: the redundancy and Eq. 49 kernels and the per-sample programs
    dist = ("simulate", "-n", "11", "--case", "two", "--distribution", "min-max-force")
    r = run(*dist, "--tau-max", "9000", env=env)
    notes = [ln for ln in r.stderr.splitlines() if ln.startswith("pkmflex: note:")]
    assert r.returncode == 0 and len(notes) == 1 and "compiling 3 kernel(s)" in notes[0]
    r = run(*dist, "--tau-max", "9500", env=env)
    assert r.returncode == 0 and "pkmflex: note:" not in r.stderr
    probe = "import json, pkmflex.compilecache as c; print(json.dumps(c.missing()))"
    missing = json.loads(
        subprocess.run(
            [sys.executable, "-c", probe], capture_output=True, text=True, env=env
        ).stdout
    )
    assert set(missing) == set(compilecache.TARGETS) - set(compilecache.DISTRIBUTED_SIMULATION)


def test_a_study_that_does_not_fit_is_refused_up_front(tmp_path, capsys):
    assert cli.main(["reproduce", "-n", "1e11", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "would need about" in err[0] and "use fewer samples" in err[0]
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("sig, status", [("SIGINT", 130), ("SIGTERM", 143)])
def test_an_interrupted_run_ends_in_one_line_and_leaves_nothing(tmp_path, sig, status):
    """Truth: the signal's conventional exit status (128 + its number) and the folder's
    listing, after the run has started writing its output."""
    import signal
    import time

    if not EXE.exists():
        pytest.skip("the pkmflex command is not installed")
    out = tmp_path / "out"
    out.mkdir()
    proc = subprocess.Popen(
        [str(EXE), "simulate", "-n", "5e7", "--out", str(out / "big.npz")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 300
        while not any(out.iterdir()) and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.5)  # well into the writing
        proc.send_signal(getattr(signal, sig))
        _, err = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == status, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert lines[-1] == "pkmflex: interrupted" and "Traceback" not in err, err
    assert list(out.iterdir()) == []


def test_progress_lines_elsewhere_than_a_terminal_every_few_seconds_with_the_time_left():
    """Truth: a clock stepped by hand; the time left is the elapsed time scaled by the
    fraction still to do. The first call starts the clock; no line until 5 s later."""
    import io

    from pkmflex.engine.progress import ProgressLines

    now = [100.0]
    out = io.StringIO()
    report = ProgressLines("simulate", every=5.0, stream=out, tty=False, clock=lambda: now[0])
    for done, t in ((0, 100.0), (10, 101.0), (25, 105.0), (40, 106.0), (50, 112.5), (100, 113)):
        now[0] = t
        report(done, 100)
    assert out.getvalue().splitlines() == [
        "simulate: 25 % (25 of 100), 15 s left",  # 5 s for a quarter: 15 s for the rest
        "simulate: 50 % (50 of 100), 12 s left",  # 12.5 s for a half (12.5 rounds to 12)
        "simulate: 100 % (100 of 100), done",
    ]


def test_simulate_with_progress_writes_lines_to_a_log():
    r = run("simulate", "-n", "3e5", "--progress")
    assert r.returncode == 0, r.stderr
    lines = [ln for ln in r.stderr.splitlines() if ln.startswith("simulate: ")]
    assert lines and lines[-1] == "simulate: 100 % (3e+05 of 3e+05), done", r.stderr
    assert "\r" not in r.stderr


def test_after_warm_up_the_public_calls_compile_nothing(tmp_path):
    """Truth: Numba's own count of cache misses per dispatcher in a new process after
    ``warm_up`` of the kernels these calls run: every public call with documented input types
    (one pose, a batch from random_states, lists, float32, a trajectory) finds its
    specialization in the cache."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    names = [
        "full_chain_checked",
        "deformation_chain_checked",
        "inverse_kinematics",
        "jacobian",
        "generalized_forces_checked",
    ]
    warm = f"import pkmflex.compilecache as c; c.warm_up({names!r}, processes=1)"
    subprocess.run([sys.executable, "-c", warm], check=True, env=env, capture_output=True)
    calls = f"""
import json, numpy as np, pkmflex as pf
from pkmflex.engine import kernels
robot = pf.Manipulator.paper_case("two")
p, pd, pdd = pf.random_states(20000, robot=robot)
robot.actuator_forces(p, pd, pdd)
robot.actuator_forces(p[0], pd[0], pdd[0], f_ext=[100.0, 0.0, 0.0])
robot.actuator_forces(p.astype(np.float32), pd.tolist(), pdd)
robot.deformation(p, pd, pdd)
robot.deformation(p[3], pd[3], pdd[3])
robot.generalized_forces(p, pd, pdd)
robot.inverse_kinematics(p)
robot.jacobian(p[0])
pf.simulate(robot, pf.paper_trajectory(n=101))
print(json.dumps({{n: len(getattr(kernels, n).stats.cache_misses) for n in {names!r}}}))
"""
    r = subprocess.run([sys.executable, "-c", calls], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    misses = json.loads(r.stdout.strip().splitlines()[-1])
    assert misses == dict.fromkeys(names, 0), misses
