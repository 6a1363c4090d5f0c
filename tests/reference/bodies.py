"""An independent NumPy model of the eleven bodies, written from MODEL.md's geometry only.

Used by the tests as ground truth that shares no code with derive/ or generated/: body centres,
angles, and the kinetic and potential energy of the bodies present.
"""

import numpy as np


def body_frames(par, p):
    """Centres (x, y), angles and (mass, central inertia) of each body for poses p (N, 3)."""
    x, y, a = p[:, 0], p[:, 1], p[:, 2]
    c = {1: -par.d / 2, 2: par.d / 2}
    L = {1: par.L1, 2: par.L2}
    Bx, By = x - par.l0 * np.sin(a), y + par.l0 * np.cos(a)
    out = {"platform": ((x + Bx) / 2, (y + By) / 2, a, par.mN, par.IN - par.mN * (par.l0 / 2) ** 2)}
    tops = {}
    for i in (1, 2):
        q = y + np.sqrt(L[i] ** 2 - (x - c[i]) ** 2)
        beta = np.arcsin((x - c[i]) / L[i])
        m1, m2, I2 = (getattr(par, f"m1{i}"), getattr(par, f"m2{i}"), getattr(par, f"I2{i}"))
        out[f"slider{i}"] = (np.full_like(x, c[i]), q, np.zeros_like(x), m1, 0.0)
        out[f"link{i}"] = ((x + c[i]) / 2, (y + q) / 2, beta, m2, I2 - m2 * (L[i] / 2) ** 2)
        tops[i] = (np.full_like(x, c[i]), q + par.h)
    tops[3] = (np.zeros_like(x), np.full_like(x, par.H))
    for i in (1, 2, 3):
        ex, ey = tops[i]
        dx, dy = ex - Bx, ey - By
        length = np.hypot(dx, dy)
        phi = np.arctan2(-dx, dy)
        l1, l2 = getattr(par, f"l{i}1"), getattr(par, f"l{i}2")
        m3, m4 = getattr(par, f"m3{i}"), getattr(par, f"m4{i}")
        I3, I4 = getattr(par, f"I3{i}"), getattr(par, f"I4{i}")
        out[f"upper{i}"] = (
            ex - l1 / 2 * dx / length,
            ey - l1 / 2 * dy / length,
            phi,
            m3,
            I3 - m3 * (l1 / 2) ** 2,
        )
        out[f"lower{i}"] = (
            Bx + l2 / 2 * dx / length,
            By + l2 / 2 * dy / length,
            phi,
            m4,
            I4 - m4 * (l2 / 2) ** 2,
        )
    return out


def present_bodies(actuators):
    """Names of the bodies in the model: sliders, links, platform, and the actuated struts."""
    names = ["platform", "slider1", "slider2", "link1", "link2"]
    for i in (1, 2, 3):
        if f"l{i}" in actuators:
            names += [f"upper{i}", f"lower{i}"]
    return names


def energy(par, actuators, p_of_t, t, h=1e-4):
    """Kinetic + potential energy (J) at times t, body velocities by 6th-order differences."""
    stencil = np.array([-3, -2, -1, 1, 2, 3])
    weights = np.array([-1, 9, -45, 45, -9, 1]) / 60.0
    frames = body_frames(par, p_of_t(t))
    shifted = [body_frames(par, p_of_t(t + k * h)) for k in stencil]
    total = np.zeros_like(t)
    for name in present_bodies(actuators):
        cx, cy, ang, m, Ic = frames[name]
        vx = sum(w * f[name][0] for w, f in zip(weights, shifted)) / h
        vy = sum(w * f[name][1] for w, f in zip(weights, shifted)) / h
        om = sum(w * f[name][2] for w, f in zip(weights, shifted)) / h
        total += 0.5 * m * (vx**2 + vy**2) + 0.5 * Ic * om**2 + m * par.g * cy
    return total


def state_energy(par, actuators, p, pdot, h=1e-4):
    """(total, kinetic) energy (J) of states (N, 3): body velocities by 6th-order differences of
    the body positions along the direction of motion, r(p + k h pdot), h in seconds."""
    stencil = np.array([-3, -2, -1, 1, 2, 3])
    weights = np.array([-1, 9, -45, 45, -9, 1]) / 60.0
    frames = body_frames(par, p)
    shifted = [body_frames(par, p + k * h * pdot) for k in stencil]
    total, kinetic = np.zeros(len(p)), np.zeros(len(p))
    for name in present_bodies(actuators):
        cx, cy, ang, m, Ic = frames[name]
        vx = sum(w * f[name][0] for w, f in zip(weights, shifted)) / h
        vy = sum(w * f[name][1] for w, f in zip(weights, shifted)) / h
        om = sum(w * f[name][2] for w, f in zip(weights, shifted)) / h
        k = 0.5 * m * (vx**2 + vy**2) + 0.5 * Ic * om**2
        kinetic += k
        total += k + m * par.g * cy
    return total, kinetic
