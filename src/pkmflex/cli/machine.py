"""``pkmflex check-machine``: load a machine file and report what the model makes of it."""

from __future__ import annotations

import numpy as np

from ..model.machines import load_machine
from ..model.study import PAPER_START
from ..robot.manipulator import Manipulator
from .shared import pose, subcommand


def _names(text):
    return tuple(a for a in text.replace(" ", "").split(",") if a)


def cmd_check_machine(args) -> int:
    machine = load_machine(args.file)
    acts = machine.check_actuators(args.actuators) if args.actuators else machine.joints
    robot = Manipulator(machine=machine, actuators=acts, check_struts=True, check_columns=True)
    p = np.array(args.pose if args.pose is not None else PAPER_START, dtype=float)
    kernels = (
        "the paper's kernels" if robot.is_paper_layout else f"{machine.n_struts}-strut kernels"
    )
    print(f"{machine.name} ({args.file}): {machine.n_struts} strut(s), {kernels}")
    print(f"actuators: {', '.join(robot.actuators)}")
    print(f"{'strut':<6} {'anchor':<8} {'at (m)':<16} {'platform (m)':<16} parts (upper; lower)")
    for j, s in enumerate(machine.struts, 1):
        at = f"({s.at[0]:.4g}, {s.at[1]:.4g})"
        on = f"({s.platform[0]:.4g}, {s.platform[1]:.4g})"
        print(
            f"l{j:<5} {s.anchor:<8} {at:<16} {on:<16} "
            f"{s.l_upper:g} m, {s.m_upper:g} kg, {s.I_upper:g} kg m^2; "
            f"{s.l_lower:g} m, {s.m_lower:g} kg, {s.I_lower:g} kg m^2"
        )
    report = robot.check_poses(p)
    where = f"at p = ({p[0]:g}, {p[1]:g}, {p[2]:g})"
    if report.valid[0]:
        q = robot.inverse_kinematics(p).q
        J = robot.jacobian(p)[robot.active > 0]
        joints = ", ".join(f"{n} = {v:.4g} m" for n, v in zip(robot.joints, q))
        print(f"{where}: {joints}; cond(J_a) = {np.linalg.cond(J):.3g}")
    else:
        print(f"{where}: {report.first.split(': ', 1)[-1]}")
    return 0 if report.valid[0] else 1


def add_check_machine(sub):
    chk = subcommand(
        sub,
        "check-machine",
        "load a machine file and check it at a pose",
        "Read a machine file (TOML: [machine] with the common parameters, one [[strut]]\n"
        "table per strut; MODEL.md, 'A family of machines'), list its struts and actuators,\n"
        "and check it at a pose (default: the start of the paper's path) with every check of\n"
        "the model, columns and telescopic ranges included. Exit status 0 if the pose is\n"
        "valid, 1 if not, 2 if the file describes no machine. Writes nothing.",
        [
            "pkmflex check-machine machine.toml",
            "pkmflex check-machine machine.toml --actuators q1,q2,l1,l3 --pose 0.1,0.4,0",
        ],
    )
    chk.add_argument("file", metavar="FILE.toml", help="machine file")
    chk.add_argument(
        "--actuators", type=_names, metavar="LIST", help="active actuators (default: every one)"
    )
    chk.add_argument("--pose", type=pose, metavar="X,Y,ALPHA", help="pose (m, m, rad)")
    chk.set_defaults(run=cmd_check_machine)
