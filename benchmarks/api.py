"""The public API and the force distributions against the bare kernel, at one N.

Variants (:class:`benchmarks.harness.Case`, timed with the rest of the suite so that the
ratios to the bare ``full_chain`` kernel come from the same rounds):

- ``full_chain`` writing into freshly allocated outputs (``np.empty`` every call), to tell
  the first-touch cost of new arrays from the API's own overhead; the row twin the API runs
  (``full_chain_checked`` on the users' rows, with the pose codes) into reused and into fresh
  outputs; and the bare
  ``deformation_chain`` and ``generalized_forces`` kernels (outputs reused), the references of
  the API calls that run them;
- ``robot.deformation``, ``robot.generalized_forces`` and ``pf.simulate`` along the paper's
  path sampled ``n`` times (``robot.actuator_forces`` is the suite's API case), and the four
  calls writing into an earlier result (``out=``); the default calls take the memory of the
  result they dropped a call before from :mod:`pkmflex.resultpool`, and ``actuator_forces``,
  ``deformation`` and ``simulate`` are timed again with the pool off (every result new);
- ``robot.actuator_forces`` under the strategies ``weighted``, ``min-deformation`` and
  ``min-max-force`` (``tau_max`` large, so every sample is feasible), the one-pass chains
  they run (``kernels.ONE_PASS_DISTRIBUTIONS``, outputs reused, as the bare kernel), and the
  two passes those fuse: ``kernels.redundancy_chain`` alone and ``exact.distribute`` alone;
- ``SimulationResult.max_payload(distribution="optimal")`` on the paper's 1001-sample path.
"""

from __future__ import annotations

import numpy as np

from .harness import Case

#: ``tau_max`` (N) of the distribution rows: large, every sample feasible.
TAU_MAX = 1e5
STRATEGIES = ("weighted", "min-deformation", "min-max-force")

KERNEL_FRESH = "kernel_fresh"
#: The row twin the API runs (``full_chain_checked`` on the users' rows, with the pose codes),
#: outputs reused and outputs allocated each call.
ROWS, ROWS_FRESH = "rows_kernel", "rows_kernel_fresh"
#: The bare kernels the other API calls run, outputs reused (each API's own reference).
BARE_DEFORMATION, BARE_GENERALIZED = "bare_deformation_chain", "bare_generalized_forces"
DEFORMATION, GENERALIZED, SIMULATE = "api_deformation", "api_generalized", "api_simulate"
#: The same API calls writing into the result of an earlier call (``out=``), as the bare
#: kernels write into reused outputs.
ACTUATOR_OUT, DEFORMATION_OUT, GENERALIZED_OUT = "api_out", "api_deformation_out", "api_gen_out"
SIMULATE_OUT = "api_simulate_out"
#: The default calls with the result pool off (``pkmflex.engine.resultpool.disabled``): every result
#: in new memory, as a call whose previous result is still held gets it.
ACTUATOR_NEW, DEFORMATION_NEW, SIMULATE_NEW = "api_new", "api_deformation_new", "api_simulate_new"
REDUNDANCY, PAYLOAD = "redundancy_chain", "max_payload"


def dist_key(strategy):
    return f"dist:{strategy}"


def distribute_key(strategy):
    return f"distribute:{strategy}"


def one_pass_key(strategy):
    return f"one-pass:{strategy}"


def cases(robot, soa, rows, threads):
    """The variants at ``n`` = the batch size of ``soa`` ((3, n) arrays) and ``rows`` ((n, 3))."""
    import pkmflex as pf
    from pkmflex.engine import kernels, poses, resultpool
    from pkmflex.forces import exact

    theta, act = robot.theta, robot.active
    n = soa[0].shape[1]
    p, pd, pdd, f = rows

    def fresh():
        kernels.full_chain(*soa, theta, act, np.empty((5, n)), np.empty((1, n)), np.empty((1, n)))

    from pkmflex.engine import layout

    R = layout.records
    struts = robot.active[2:] > 0 if robot.check_struts else None  # the API's settings
    lim = poses.limits(robot.params, poses.ALPHA_MAX, poses.STRUT_MIN, robot.check_columns, struts)
    row_in = [R(np.ascontiguousarray(a)) for a in rows]
    row_out = (np.empty((n, 5)), np.empty(n), np.empty(n), np.empty(n, np.int8))

    def rows_kernel(outputs):
        kernels.full_chain_checked(*row_in, theta, act, lim, R(outputs[0]), *outputs[1:])

    def rows_fresh():
        rows_kernel((np.empty((n, 5)), np.empty(n), np.empty(n), np.empty(n, np.int8)))

    def_out = tuple(np.empty((k, n)) for k in (5, 3, 3, 3, 1, 1))
    q_out = np.empty((3, n))

    def bare_deformation():
        kernels.deformation_chain(*soa, theta, act, *def_out)

    def bare_generalized():
        kernels.generalized_forces(*soa[:3], theta, q_out)

    traj = pf.paper_trajectory(n=n)
    red = tuple(np.empty((k, n)) for k in (5, 15, 1, 3, 1))
    kernels.redundancy_chain(*soa, theta, act, *red)
    lim, wts = np.full(5, TAU_MAX), 1.0 / np.full(5, TAU_MAX) ** 2
    dist_out = (np.empty((5, n)), np.empty((1, n)), np.empty((1, n)))
    codes = {
        "weighted": exact.WEIGHTED,
        "min-deformation": exact.MIN_DEFORMATION,
        "min-max-force": exact.MIN_MAX_FORCE,
    }
    paper = pf.simulate(pf.Manipulator.paper_case("two"), pf.paper_trajectory())

    def redundancy():
        kernels.redundancy_chain(*soa, theta, act, *red)

    def api_dist(d):
        return lambda: robot.actuator_forces(p, pd, pdd, f, distribution=d, tau_max=TAU_MAX)

    def distribute(code):
        return lambda: exact.distribute(*red[:4], act, lim, wts, code, *dist_out)

    one_out = tuple(np.empty((k, n)) for k in (5, 1, 1, 1, 1, 7))

    def one_pass(code):
        chain = kernels.ONE_PASS_DISTRIBUTIONS[code]
        return lambda: chain(*soa, theta, act, lim, wts, *one_out)

    tau_out, q_result = robot.actuator_forces(p, pd, pdd, f), robot.generalized_forces(p, pd, pdd)
    earlier = robot.deformation(p, pd, pdd, f)
    earlier_run = pf.simulate(robot, traj)

    def new_memory(call):
        def run():
            with resultpool.disabled():
                call()

        return run

    out = []
    for t in threads:
        out += [
            Case(
                ACTUATOR_NEW,
                "`robot.actuator_forces`, pool off",
                t,
                n,
                new_memory(lambda: robot.actuator_forces(p, pd, pdd, f)),
            ),
            Case(
                DEFORMATION_NEW,
                "`robot.deformation`, pool off",
                t,
                n,
                new_memory(lambda: robot.deformation(p, pd, pdd, f)),
            ),
            Case(
                SIMULATE_NEW,
                "`pf.simulate(robot, traj)`, pool off",
                t,
                n,
                new_memory(lambda: pf.simulate(robot, traj)),
            ),
            Case(
                ACTUATOR_OUT,
                "`robot.actuator_forces(..., out=)`",
                t,
                n,
                lambda: robot.actuator_forces(p, pd, pdd, f, out=tau_out),
            ),
            Case(
                DEFORMATION_OUT,
                "`robot.deformation(..., out=)`",
                t,
                n,
                lambda: robot.deformation(p, pd, pdd, f, out=earlier),
            ),
            Case(
                GENERALIZED_OUT,
                "`robot.generalized_forces(..., out=)`",
                t,
                n,
                lambda: robot.generalized_forces(p, pd, pdd, out=q_result),
            ),
            Case(
                SIMULATE_OUT,
                "`pf.simulate(robot, traj, out=)`",
                t,
                n,
                lambda: pf.simulate(robot, traj, out=earlier_run),
            ),
            Case(KERNEL_FRESH, "bare kernel, outputs allocated each call", t, n, fresh),
            Case(ROWS, "row twin, outputs reused", t, n, lambda: rows_kernel(row_out)),
            Case(ROWS_FRESH, "row twin, outputs allocated each call", t, n, rows_fresh),
            Case(BARE_DEFORMATION, "bare `deformation_chain`", t, n, bare_deformation),
            Case(BARE_GENERALIZED, "bare `generalized_forces`", t, n, bare_generalized),
            Case(
                DEFORMATION, "`robot.deformation`", t, n, lambda: robot.deformation(p, pd, pdd, f)
            ),
            Case(
                GENERALIZED,
                "`robot.generalized_forces`",
                t,
                n,
                lambda: robot.generalized_forces(p, pd, pdd),
            ),
            Case(SIMULATE, "`pf.simulate(robot, traj)`", t, n, lambda: pf.simulate(robot, traj)),
        ]
        out += [
            Case(dist_key(d), f"`actuator_forces(..., distribution={d!r})`", t, n, api_dist(d))
            for d in STRATEGIES
        ]
        out += [
            Case(one_pass_key(d), f"one-pass chain, {d}", t, n, one_pass(c))
            for d, c in codes.items()
        ]
        out.append(Case(REDUNDANCY, "`kernels.redundancy_chain` alone", t, n, redundancy))
        out += [
            Case(distribute_key(d), f"`exact.distribute` alone, {d}", t, n, distribute(c))
            for d, c in codes.items()
        ]
        out.append(
            Case(
                PAYLOAD,
                '`max_payload(distribution="optimal")`, paper path',
                t,
                paper.t.size,
                lambda: paper.max_payload(distribution="optimal"),
            )
        )
    return out
