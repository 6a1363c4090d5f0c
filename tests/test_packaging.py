"""Packaging: license, typing marker, citation, extras and the errors that name them, the
Makefile's install of `make reproduce`, and one compilation per kernel.
"""

import builtins
import json
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import pkmflex as pf
from pkmflex import cli
from pkmflex.engine import optional
from pkmflex.io import tables

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
PROJECT = PYPROJECT["project"]


def test_the_license_file_is_the_declared_license():
    text = (ROOT / "LICENSE").read_text()
    assert PROJECT["license"] == "MIT" and PROJECT["license-files"] == ["LICENSE"]
    assert text.startswith("MIT License") and "pkmflex contributors" in text
    assert "WITHOUT WARRANTY OF ANY KIND" in text


def test_the_package_is_typed():
    assert (ROOT / "src" / "pkmflex" / "py.typed").is_file()
    assert "py.typed" in PYPROJECT["tool"]["setuptools"]["package-data"]["pkmflex"]


@pytest.mark.parametrize("where", ["README.md", "pyproject.toml", "MODEL.md"])
def test_the_paper_is_cited_with_authors_title_and_year(where):
    text = " ".join((ROOT / where).read_text().split())
    assert "Chen, Wu, Yu and Wang" in text
    assert (
        "Deformation analysis of a 3-DOF parallel manipulator with one or two additional "
        "branches" in text
    )
    assert "2013" in text


def test_model_md_refers_to_no_file_the_repository_lacks():
    text = (ROOT / "MODEL.md").read_text()
    assert "paper/paper.md" not in text


def test_the_main_job_needs_no_extra_and_all_holds_the_rest():
    deps = " ".join(PROJECT["dependencies"])
    assert "ruckig" in deps and "numpy" in deps and "numba" in deps
    extras = PROJECT["optional-dependencies"]
    named = {e for k in ("plot", "io", "motion", "sweep") for e in extras[k]}
    assert set(extras["all"]) == named
    for name in ("matplotlib", "pyarrow", "ruckig"):
        assert any(d.startswith(name) for d in extras["test"]), name


def test_missing_extras_are_named_in_one_line(monkeypatch, tmp_path, capsys):
    real_import = builtins.__import__

    def without(*names):
        def fake(name, *a, **kw):
            if name.split(".")[0] in names:
                raise ImportError(f"No module named {name!r}")
            return real_import(name, *a, **kw)

        return fake

    monkeypatch.setattr(builtins, "__import__", without("matplotlib"))
    with pytest.raises(ImportError, match=r"pip install pkmflex\[plot\]"):
        optional.pyplot()
    assert cli.main(["reproduce", "-n", "11", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "pkmflex[all]" in err[0] and err[0].startswith("pkmflex: error:")
    monkeypatch.setattr(builtins, "__import__", without("pyarrow"))
    with pytest.raises(ImportError, match=r"pip install pkmflex\[io\]"):
        tables.TableWriter(tmp_path / "x.parquet")


def test_the_all_extra_holds_every_extra_a_user_needs_and_the_readme_lists_them():
    """Truth: pyproject.toml's own tables, read by tomllib, and the README's extras table."""
    import tomllib

    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"
    ]
    everything = set(extras["all"])
    for module, extra in optional.EXTRAS.items():
        if extra is not None:
            missing = set(extras[extra]) - everything
            assert not missing, (module, extra, missing)
    readme = (ROOT / "README.md").read_text()
    for extra in ("plot", "io", "motion", "sweep", "all"):
        assert f"| `{extra}` |" in readme, extra
    assert "pip install -e '.[motion]'" in optional.hint("scipy")


def test_make_reproduce_installs_only_the_extra_it_needs_and_quietly():
    make = (ROOT / "Makefile").read_text()
    assert "reproduce: venv-run" in make and "RUN_EXTRAS := [all]" in make
    rule = make.split("define pip_install", 1)[1].split("endef", 1)[0]
    assert "> $(LOG)" in rule and ">> $(LOG)" in rule  # pip's output goes to the log


def test_one_sample_and_a_batch_share_one_compilation():
    """A single sample used to reach the kernels as a read-only array: a second signature,
    i.e. a second compilation of every kernel, once a batch followed."""
    code = """
import json, numpy as np, pkmflex as pf
from pkmflex.engine import kernels
r = pf.Manipulator.paper_case("two")
p, pd, pdd = pf.random_states(8, seed=1, robot=r)
for x in (slice(0, 1), slice(None)):
    one = (lambda a: a[0]) if x == slice(0, 1) else (lambda a: a)
    r.inverse_kinematics(one(p)); r.jacobian(one(p))
    r.generalized_forces(one(p), one(pd), one(pdd))
    r.mass_matrix(one(p)); r.bias_forces(one(p), one(pd)); r.gravity_forces(one(p))
    r.actuator_forces(one(p), one(pd), one(pdd)); r.deformation(one(p), one(pd), one(pdd))
print(json.dumps({n: len(getattr(kernels, n).signatures) for n in kernels.__all__}))
"""
    counts = json.loads(
        subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, check=True
        ).stdout
    )
    # every kernel the API called was compiled once, whatever the calls' shapes
    assert max(counts.values()) == 1 and set(counts.values()) <= {0, 1}, counts
    assert counts["inverse_kinematics"] == counts["jacobian"] == 1


def test_the_version_is_the_packages():
    assert pf.__version__ == PROJECT["version"]


def test_make_generate_ends_with_a_sentence(monkeypatch, tmp_path):
    import derive.__main__ as entry

    monkeypatch.setattr(entry.emit, "main", lambda argv, log, pool=None: {"a.py": 10, "b.py": 5})
    monkeypatch.setattr(
        entry.compare,
        "main",
        lambda argv, log: {
            "meta": {"counts": {"match": 19, "erratum": 23, "convention": 8, "not-checkable": 0}}
        },
    )
    # the audit runs in a forked worker, which sees the stub; the log is sent to it
    text = entry.generate(tmp_path, log=entry.emit.quiet)
    assert text.startswith("Re-derived the model and wrote 2 kernel modules (15 lines)")
    assert (
        "of Eqs. 1-50, 19 match the paper, 23 are errata, 8 agree after a stated "
        "convention and 0 could not be checked." in text
    )
    assert text.endswith(f"`git diff {tmp_path}/` shows what changed.")
