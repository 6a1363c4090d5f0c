"""The compiled sampler of a planned motion: every sample's segment, phase and closed form in
one loop (:meth:`pkmflex.motion.trajectory.Motion.sample` hands it the motion's tables).

The profile's closed form is written as :meth:`pkmflex.motion.profile.Profile.__call__` writes
it, so the samples are those of that NumPy form bit for bit (tested).
"""

from __future__ import annotations

from numba import njit, prange


@njit(parallel=True, cache=True, error_model="numpy")
def sample_motion(
    t,
    starts,
    bounds,
    jerk,
    acc,
    vel,
    pos,
    length,
    travelled,
    waypoints,
    directions,
    moves,
    out_p,
    out_pd,
    out_pdd,
    out_s,
    out_sd,
    out_sdd,
    out_sddd,
):
    """The motion at the times ``t`` (N,) (the tables of :attr:`Motion._tables`): per sample
    its segment (the last whose start is at or before t), its phase (the last boundary at or
    before t, at most the seventh), the profile's closed form (exact at rest before its start
    and after its end), the pose on the segment's line and the path length of A."""
    K = length.size
    for i in prange(t.size):
        ti = t[i]
        k = 0
        while k < K - 1 and starts[k + 1] <= ti:
            k += 1
        tk = ti - starts[k]
        ph = 0
        while ph < 6 and bounds[k, ph + 1] <= tk:
            ph += 1
        tau = tk - bounds[k, ph]
        j, a, v, s0 = jerk[k, ph], acc[k, ph], vel[k, ph], pos[k, ph]
        sig = s0 + tau * (v + tau * (0.5 * a + tau * j / 6.0))
        sd = v + tau * (a + 0.5 * tau * j)
        sdd = a + tau * j
        sddd = j
        if tk >= bounds[k, 7]:
            sig, sd, sdd, sddd = length[k], 0.0, 0.0, 0.0
        if tk <= 0.0:
            sig, sd, sdd = 0.0, 0.0, 0.0
        if tk < 0.0:
            sddd = 0.0
        end = ti >= starts[k + 1]
        for c in range(3):
            d = directions[k, c]
            out_p[i, c] = waypoints[k + 1, c] if end else waypoints[k, c] + sig * d
            out_pd[i, c] = sd * d
            out_pdd[i, c] = sdd * d
        if moves[k]:
            out_s[i] = travelled[k] + sig
            out_sd[i], out_sdd[i], out_sddd[i] = sd, sdd, sddd
        else:
            out_s[i] = travelled[k]
            out_sd[i], out_sdd[i], out_sddd[i] = 0.0, 0.0, 0.0
