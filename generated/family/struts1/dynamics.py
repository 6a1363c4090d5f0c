"""Inverse dynamics by the principle of virtual work.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-43 (generalized force Q = M pddot + C + G).

Template: derive/codegen/backends/numba/kernel_module.py
Template: derive/codegen/backends/numba/pose_checks.py
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41')


@njit(inline="always", error_model="numpy")
def _reduce_quadrant(x):
    """(quadrant mod 4, sin r, cos r) with x = quadrant * pi/2 + r, |r| <= pi/4."""
    q = math.floor(x * 0.6366197723675814 + 0.5)
    r = ((x - q * 1.5707963267341256) - q * 6.077100506303966e-11) - q * 2.0222662487111665e-21
    z = r * r
    s = r + r * z * (((((1.5896230157654656e-10 * z - 2.5050747762857807e-08) * z
                        + 2.7557313621385722e-06) * z - 1.9841269829589539e-04) * z
                      + 8.3333333333221186e-03) * z - 1.6666666666666630e-01)
    c = 1.0 - 0.5 * z + z * z * (((((-1.1358536521387682e-11 * z + 2.0875700841974731e-09) * z
                                    - 2.7557314179296739e-07) * z + 2.4801587288851704e-05) * z
                                  - 1.3888888888873056e-03) * z + 4.1666666666666593e-02)
    return np.int64(q) & 3, s, c


@njit(inline="always", error_model="numpy")
def _sin(x):
    n, s, c = _reduce_quadrant(x)
    v = c if n & 1 else s
    return -v if n & 2 else v


@njit(inline="always", error_model="numpy")
def _cos(x):
    n, s, c = _reduce_quadrant(x)
    v = s if n & 1 else c
    return -v if (n + 1) & 2 else v


#: Reason codes (those of ``pkmflex.validation``).
_NONFINITE, _ALPHA_RANGE, _UNREACHABLE, _ZERO_STRUT, _OFF_COLUMN, _BAD_RESULT, _TELESCOPIC = (
    1, 2, 3, 4, 5, 7, 8,
)  # fmt: skip
#: Not a reason: a sample whose outputs the runtime confirms (``pkmflex.batches``); it becomes
#: 0 or a reason there and is never reported.
_TO_CONFIRM = -1


@njit(inline="always", error_model="numpy")
def _pose_reason(x, alpha, q1, q2, l1, l2, l3, cb1, cb2, nonfinite, lim):
    """The reason code of the first pose check a sample fails, 0 for none.

    ``nonfinite``: 0.0 where every input of the sample is finite; ``lim`` (18,): the reach
    interval of x, ``alpha_max``, ``strut_min``, ``H - h``, 1.0 with the column check (0.0
    without), the telescopic ranges of struts 1-3 (lower, upper); then ``cond_max`` (for
    :func:`_result_reason`), ``D_ALPHA_MAX``, the reciprocals of the struts' scales and
    ``STRAIN_MAX`` (for :func:`_validity_reason`).
    """
    reach = (x > lim[0]) & (x < lim[1]) & (cb1 > 0.0) & (cb2 > 0.0)
    finite = (l1 < np.inf) & (l2 < np.inf) & (l3 < np.inf)
    length = (l1 > lim[3]) & (l2 > lim[3]) & (l3 > lim[3])
    top = lim[4]
    column = (lim[5] == 0.0) | ((q1 >= 0.0) & (q1 <= top) & (q2 >= 0.0) & (q2 <= top))
    tele = (
        (l1 >= lim[6]) & (l1 <= lim[9]) & (l2 >= lim[7]) & (l2 <= lim[10])
        & (l3 >= lim[8]) & (l3 <= lim[11])
    )  # fmt: skip
    # the first failing check gives the reason
    r = _TELESCOPIC if not tele else 0
    r = _OFF_COLUMN if not column else r
    r = _ZERO_STRUT if not length else r
    r = _BAD_RESULT if not finite else r
    r = _UNREACHABLE if not reach else r
    r = _ALPHA_RANGE if not (abs(alpha) <= lim[2]) else r
    return _NONFINITE if nonfinite != 0.0 else r


@njit(inline="always", error_model="numpy")
def _result_reason(r, result, cond, lim):
    """``r``, or ``_TO_CONFIRM`` where ``r`` is 0 but an output is not finite (``result``, a sum
    of ``v - v`` over the outputs, not 0.0) or ``sqrt(cond)`` is not at most ``lim[12]``
    (NaN included): the samples ``pkmflex.posecodes.singular_candidates`` and the outputs'
    finiteness check would single out."""
    confirm = (result != 0.0) | (not (math.sqrt(cond) <= lim[12]))
    return _TO_CONFIRM if (r == 0) & confirm else r


@njit(inline="always", error_model="numpy")
def _validity_reason(r, d_alpha, u1, u2, u3, uj1, uj2, uj3, lim):
    """``r``, or ``_TO_CONFIRM`` where ``r`` is 0 but the sample leaves the small-deformation
    model's validity: ``|d_alpha| > lim[13]`` or the largest strain bound
    ``(|u_i| + |u_i^J|) * lim[14 + i]`` above ``lim[17]``, the operations of
    ``pkmflex.validity`` (NaN counts as inside there and here)."""
    e = max(
        (abs(u1) + abs(uj1)) * lim[14],
        max((abs(u2) + abs(uj2)) * lim[15], (abs(u3) + abs(uj3)) * lim[16]),
    )
    outside = (abs(d_alpha) > lim[13]) | (e > lim[17])
    return _TO_CONFIRM if (r == 0) & outside else r


@njit(parallel=True, cache=True, error_model="numpy")
def generalized_forces(p, pd, pdd, theta, out_Q):
    """Generalized force Q (N, N, N m) on p = (x, y, alpha) that inertia and gravity demand, J_a^T tau_a = Q - Q_ext (Eqs. 1-43).

    Operations per sample of the emitted expressions: 96 additions, 155 multiplications, 7 divisions, 3 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_Q : (3, N) float64, written: Q = (Qx, Qy, Qalpha)
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    d = theta[5]
    I21 = theta[6]
    I22 = theta[7]
    IN = theta[8]
    m11 = theta[9]
    m12 = theta[10]
    m21 = theta[11]
    m22 = theta[12]
    mN = theta[13]
    g = theta[17]
    on11 = theta[20]
    on12 = theta[21]
    a1x = theta[22]
    a1y = theta[23]
    b1x = theta[24]
    b1y = theta[25]
    l11 = theta[26]
    l12 = theta[27]
    m31 = theta[28]
    m41 = theta[29]
    I31 = theta[30]
    I41 = theta[31]
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        xd = pd[0, i]
        yd = pd[1, i]
        alphad = pd[2, i]
        xdd = pdd[0, i]
        ydd = pdd[1, i]
        alphadd = pdd[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        # Eq. 2
        t0 = 1.0/L1
        t1 = (0.5)*d
        sb1 = t0*(t1 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t2 = L1*cb1
        q1 = t2 + y  # slider 1 position (m)
        # Eq. 2
        t3 = 1.0/L2
        sb2 = t3*(-t1 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t4 = L2*cb2
        q2 = t4 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t1 + on12*t1  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t5 = 1.0/l1
        sphi1 = -BE1_x*t5  # sin(phi_1)
        cphi1 = BE1_y*t5  # cos(phi_1)
        # Eq. 9
        vB1_x = -alphad*rB1_y + xd  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        # Eq. 10
        t6 = 1.0/cb1
        t7 = sb1*xd
        t8 = cb1*yd - t7
        qd1 = t6*t8  # slider 1 rate (m/s)
        # Eq. 11
        t9 = t0*t6
        bd1 = t9*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t10 = 1.0/cb2
        t11 = sb2*xd
        t12 = cb2*yd - t11
        qd2 = t10*t12  # slider 2 rate (m/s)
        # Eq. 11
        t13 = t10*t3
        bd2 = t13*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 26
        t14 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t14 + xdd  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t14 + ydd  # acceleration of B1 (m/s^2)
        # Eq. 29
        t15 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t15*t7 + t9*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t16 = -ydd
        t17 = sb1*t6
        qdd1 = -bd1*sb1*(-t15*t8 + t6*yd) - bd1*xd - t16 - t17*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t18 = 1.0/(cb2*cb2)
        bdd2 = bd2*t11*t18*t3 + t13*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t19 = sb2*t10
        qdd2 = -bd2*sb2*(t10*yd - t12*t18) - bd2*xd - t16 - t19*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        # Eq. 30
        t20 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t20)  # d2 phi_1/dt2 (rad/s^2)
        # Eqs. 32-33
        t21 = g + qdd1
        F_slider1_y = -m11*t21  # inertial force on slider1 (N)
        t22 = g + qdd2
        F_slider2_y = -m12*t22  # inertial force on slider2 (N)
        # Eqs. 34-35
        t23 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t23 + t21)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t21*t23  # inertial moment on link1 about its pivot (N m)
        t24 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t24 + t22)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t22*t24  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t25 = (0.5)*l11
        t26 = (phid1*phid1)
        t27 = cphi1*t26
        t28 = phidd1*sphi1
        t29 = aE1_y + g
        F_upper1_y = -m31*(t25*t27 + t25*t28 + t29)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t25*t29  # inertial moment on upper1 about its pivot (N m)
        # Eqs. 38-39
        t30 = (0.5)*l12
        t31 = sphi1*t30
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t30 + t26*t31)  # inertial force on lower1 (N)
        t32 = aB1_y + g
        F_lower1_y = -m41*(-t27*t30 - t28*t30 + t32)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-t20*t30 - t31*t32)  # inertial moment on lower1 about its pivot (N m)
        # Eqs. 40-41
        t33 = (0.5)*l0
        t34 = sa*t33
        t35 = ca*t33
        F_platform_x = -mN*(-alphadd*t35 + t14*t34 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t34 + g - t14*t35 - t16)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t34*(g + ydd) - t35*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t36 = on11*t17 + on12*t19
        t37 = t5*(M_lower1 + M_upper1)
        Q_x = F_link1_y*t17 + F_link2_y*t19 - F_lower1_x - F_platform_x + F_slider1_y*t17 + F_slider2_y*t19 + F_upper1_y*t36 - M_link1*t9 - M_link2*t13 - t37*(cphi1 + sphi1*t36)  # generalized force on x (N)
        t38 = on11 + on12
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t38 - sphi1*t37*(1.0 - t38)  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x - M_platform - t37*(-cphi1*rB1_y + rB1_x*sphi1)  # generalized force on alpha (N m)
        # outputs
        out_Q[0, i] = Q_x
        out_Q[1, i] = Q_y
        out_Q[2, i] = Q_alpha


@njit(parallel=True, cache=True, error_model="numpy")
def mass_matrix(p, theta, out_M):
    """Mass matrix M(p) (3x3, row-major flat; kg, kg m, kg m^2): the pddot-linear part of Q (Eqs. 1-43 with pdot = 0, g = 0).

    Operations per sample of the emitted expressions: 90 additions, 141 multiplications, 5 divisions, 3 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_M : (9, N) float64, written: M row-major
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    d = theta[5]
    I21 = theta[6]
    I22 = theta[7]
    IN = theta[8]
    m11 = theta[9]
    m12 = theta[10]
    m21 = theta[11]
    m22 = theta[12]
    mN = theta[13]
    on11 = theta[20]
    on12 = theta[21]
    a1x = theta[22]
    a1y = theta[23]
    b1x = theta[24]
    b1y = theta[25]
    l11 = theta[26]
    l12 = theta[27]
    m31 = theta[28]
    m41 = theta[29]
    I31 = theta[30]
    I41 = theta[31]
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        # Eq. 2
        t0 = 1.0/L1
        t1 = (0.5)*d
        sb1 = t0*(t1 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t2 = 1.0/L2
        sb2 = t2*(-t1 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t1 + on12*t1  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t3 = 1.0/l1
        sphi1 = -BE1_x*t3  # sin(phi_1)
        cphi1 = BE1_y*t3  # cos(phi_1)
        # Eq. 29
        t4 = 1.0/cb1
        t5 = t0*t4
        bdd1_m0 = t5  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t6 = sb1*t4
        qdd1_m0 = -t6  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t7 = 1.0/cb2
        t8 = t2*t7
        bdd2_m0 = t8  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t9 = sb2*t7
        qdd2_m0 = -t9  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = on11*qdd1_m0 + on12*qdd2_m0  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t10 = aE1_y_m0*sphi1
        phidd1_m0 = t3*(cphi1 - t10)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t11 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t11 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t12 = m21*t11
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t12  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t13 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t13 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t14 = m22*t13
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t14  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t15 = (0.5)*phidd1_m0
        t16 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t15*t16)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t17 = (0.5)*m31
        M_upper1_m0 = -I31*phidd1_m0 - l11*t10*t17  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t18 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t15*t18 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t19 = l12*sphi1
        F_lower1_y_m0 = m41*t15*t19  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t20 = -mN
        F_platform_x_m0 = t20  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t21 = (0.5)*l0*mN
        t22 = ca*t21
        M_platform_m0 = t22  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t23 = on11*t6 + on12*t9
        t24 = cphi1 + sphi1*t23
        t25 = t3*(M_lower1_m0 + M_upper1_m0)
        Q_x_m0 = F_link1_y_m0*t6 + F_link2_y_m0*t9 - F_lower1_x_m0 - F_platform_x_m0 + F_slider1_y_m0*t6 + F_slider2_y_m0*t9 + F_upper1_y_m0*t23 - M_link1_m0*t5 - M_link2_m0*t8 - t24*t25  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t26 = on11 + on12
        t27 = 1.0 - t26
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t26 - sphi1*t25*t27  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t28 = -cphi1*rB1_y + rB1_x*sphi1
        Q_alpha_m0 = F_lower1_x_m0*rB1_y - F_lower1_y_m0*rB1_x - M_platform_m0 - t25*t28  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t26  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 30
        t29 = sphi1*t3
        phidd1_m1 = t29*(1.0 - aE1_y_m1)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t12  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t14  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t30 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t16*t30)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t16*t17  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t18  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t19*t30 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t20  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t31 = sa*t21
        M_platform_m1 = t31  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        t32 = M_lower1_m1 + M_upper1_m1
        t33 = t3*t32
        Q_x_m1 = F_link1_y_m1*t6 + F_link2_y_m1*t9 - F_lower1_x_m1 + F_slider1_y_m1*t6 + F_slider2_y_m1*t9 + F_upper1_y_m1*t23 - M_link1_m1*t5 - M_link2_m1*t8 - t24*t33  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t34 = t27*t29
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t26 - t32*t34  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*rB1_y - F_lower1_y_m1*rB1_x - M_platform_m1 - t28*t33  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -rB1_y  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = rB1_x  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        t35 = aB1_x_m2*cphi1
        t36 = aB1_y_m2*sphi1
        phidd1_m2 = t3*(t35 + t36)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t37 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t16*t37  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t18*t37)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t19*t37)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t38 = (0.5)*l12
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-t35*t38 - t36*t38)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t22  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t31  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        t39 = M_lower1_m2 + M_upper1_m2
        t40 = t3*t39
        Q_x_m2 = -F_lower1_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t23 - t24*t40  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t26 - t34*t39  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*rB1_y - F_lower1_y_m2*rB1_x - M_platform_m2 - t28*t40  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # outputs
        out_M[0, i] = Q_x_m0
        out_M[1, i] = Q_x_m1
        out_M[2, i] = Q_x_m2
        out_M[3, i] = Q_y_m0
        out_M[4, i] = Q_y_m1
        out_M[5, i] = Q_y_m2
        out_M[6, i] = Q_alpha_m0
        out_M[7, i] = Q_alpha_m1
        out_M[8, i] = Q_alpha_m2


@njit(parallel=True, cache=True, error_model="numpy")
def bias_forces(p, pd, theta, out_C):
    """Velocity-product forces C(p, pdot) (N, N, N m): Q with pddot = 0, g = 0 (Eqs. 1-43).

    Operations per sample of the emitted expressions: 73 additions, 141 multiplications, 7 divisions, 3 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_C : (3, N) float64, written: C
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    d = theta[5]
    I21 = theta[6]
    I22 = theta[7]
    m11 = theta[9]
    m12 = theta[10]
    m21 = theta[11]
    m22 = theta[12]
    mN = theta[13]
    on11 = theta[20]
    on12 = theta[21]
    a1x = theta[22]
    a1y = theta[23]
    b1x = theta[24]
    b1y = theta[25]
    l11 = theta[26]
    l12 = theta[27]
    m31 = theta[28]
    m41 = theta[29]
    I31 = theta[30]
    I41 = theta[31]
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        xd = pd[0, i]
        yd = pd[1, i]
        alphad = pd[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        # Eq. 2
        t0 = 1.0/L1
        t1 = (0.5)*d
        sb1 = t0*(t1 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t2 = L1*cb1
        q1 = t2 + y  # slider 1 position (m)
        # Eq. 2
        t3 = 1.0/L2
        sb2 = t3*(-t1 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t4 = L2*cb2
        q2 = t4 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t1 + on12*t1  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t5 = 1.0/l1
        sphi1 = -BE1_x*t5  # sin(phi_1)
        cphi1 = BE1_y*t5  # cos(phi_1)
        # Eq. 9
        vB1_x = -alphad*rB1_y + xd  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        # Eq. 10
        t6 = 1.0/cb1
        t7 = sb1*xd
        t8 = cb1*yd - t7
        qd1 = t6*t8  # slider 1 rate (m/s)
        # Eq. 11
        t9 = t0*t6
        bd1 = t9*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t10 = 1.0/cb2
        t11 = sb2*xd
        t12 = cb2*yd - t11
        qd2 = t10*t12  # slider 2 rate (m/s)
        # Eq. 11
        t13 = t10*t3
        bd2 = t13*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 26
        t14 = (alphad*alphad)
        aB1_x_c = -rB1_x*t14  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -rB1_y*t14  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t15 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t0*t15*t7  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(-t15*t8 + t6*yd) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t16 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t11*t16*t3  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t10*yd - t12*t16) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 31
        aE1_y_c = on11*qdd1_c + on12*qdd2_c  # acceleration of E_1 (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t17 = aB1_x_c*cphi1
        phidd1_c = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y_c - aE1_y_c) + t17)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t18 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t2 + bdd1_c*t18 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t18  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t19 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t4 + bdd2_c*t19 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t19  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t20 = (0.5)*l11
        t21 = (phid1*phid1)
        t22 = cphi1*t21
        t23 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(aE1_y_c + t20*t22 + t20*t23)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - aE1_y_c*m31*sphi1*t20  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t24 = (0.5)*l12
        t25 = sphi1*t24
        F_lower1_x_c = -m41*(aB1_x_c - cphi1*phidd1_c*t24 + t21*t25)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t22*t24 - t23*t24)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_y_c*t25 - t17*t24)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t26 = (0.5)*l0*mN*t14
        F_platform_x_c = -sa*t26  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t26  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t27 = sb1*t6
        t28 = sb2*t10
        t29 = on11*t27 + on12*t28
        t30 = t5*(M_lower1_c + M_upper1_c)
        Q_x_c = F_link1_y_c*t27 + F_link2_y_c*t28 - F_lower1_x_c - F_platform_x_c + F_slider1_y_c*t27 + F_slider2_y_c*t28 + F_upper1_y_c*t29 - M_link1_c*t9 - M_link2_c*t13 - t30*(cphi1 + sphi1*t29)  # generalized force on x (N), at pddot = 0, g = 0
        t31 = on11 + on12
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t31 - sphi1*t30*(1.0 - t31)  # generalized force on y (N), at pddot = 0, g = 0
        Q_alpha_c = F_lower1_x_c*rB1_y - F_lower1_y_c*rB1_x - t30*(-cphi1*rB1_y + rB1_x*sphi1)  # generalized force on alpha (N m), at pddot = 0, g = 0
        # outputs
        out_C[0, i] = Q_x_c
        out_C[1, i] = Q_y_c
        out_C[2, i] = Q_alpha_c


@njit(parallel=True, cache=True, error_model="numpy")
def gravity_forces(p, theta, out_G):
    """Gravity forces G(p) (N, N, N m): Q with pdot = pddot = 0 (Eqs. 1-43).

    Operations per sample of the emitted expressions: 39 additions, 63 multiplications, 5 divisions, 3 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_G : (3, N) float64, written: G
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    d = theta[5]
    m11 = theta[9]
    m12 = theta[10]
    m21 = theta[11]
    m22 = theta[12]
    mN = theta[13]
    g = theta[17]
    on11 = theta[20]
    on12 = theta[21]
    a1x = theta[22]
    a1y = theta[23]
    b1x = theta[24]
    b1y = theta[25]
    l11 = theta[26]
    l12 = theta[27]
    m31 = theta[28]
    m41 = theta[29]
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        # Eq. 2
        t0 = 1.0/L1
        t1 = (0.5)*d
        sb1 = t0*(t1 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t2 = 1.0/L2
        sb2 = t2*(-t1 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t1 + on12*t1  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t3 = 1.0/l1
        sphi1 = -BE1_x*t3  # sin(phi_1)
        cphi1 = BE1_y*t3  # cos(phi_1)
        # Eqs. 32-33
        F_slider1_y_g = -g*m11  # inertial force on slider1 (N), at pdot = 0, pddot = 0
        F_slider2_y_g = -g*m12  # inertial force on slider2 (N), at pdot = 0, pddot = 0
        # Eqs. 34-35
        t4 = g*m21
        F_link1_y_g = -t4  # inertial force on link1 (N), at pdot = 0, pddot = 0
        M_link1_g = -0.5*L1*sb1*t4  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = 0
        t5 = g*m22
        F_link2_y_g = -t5  # inertial force on link2 (N), at pdot = 0, pddot = 0
        M_link2_g = -0.5*L2*sb2*t5  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 36-37
        t6 = g*m31
        F_upper1_y_g = -t6  # inertial force on upper1 (N), at pdot = 0, pddot = 0
        t7 = (0.5)*sphi1
        M_upper1_g = -l11*t6*t7  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t8 = g*m41
        F_lower1_y_g = -t8  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t7*t8  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 40-41
        t9 = g*mN
        F_platform_y_g = -t9  # inertial force on platform (N), at pdot = 0, pddot = 0
        M_platform_g = (0.5)*l0*sa*t9  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = 0
        # Eq. 43
        t10 = 1.0/cb1
        t11 = sb1*t10
        t12 = 1.0/cb2
        t13 = sb2*t12
        t14 = on11*t11 + on12*t13
        t15 = t3*(M_lower1_g + M_upper1_g)
        Q_x_g = F_link1_y_g*t11 + F_link2_y_g*t13 + F_slider1_y_g*t11 + F_slider2_y_g*t13 + F_upper1_y_g*t14 - M_link1_g*t0*t10 - M_link2_g*t12*t2 - t15*(cphi1 + sphi1*t14)  # generalized force on x (N), at pdot = 0, pddot = 0
        t16 = on11 + on12
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t16 - sphi1*t15*(1.0 - t16)  # generalized force on y (N), at pdot = 0, pddot = 0
        Q_alpha_g = -F_lower1_y_g*rB1_x - M_platform_g - t15*(-cphi1*rB1_y + rB1_x*sphi1)  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
