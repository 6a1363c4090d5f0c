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
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42', 'on31', 'on32', 'a3x', 'a3y', 'b3x', 'b3y', 'l31', 'l32', 'm33', 'm43', 'I33', 'I43', 'on41', 'on42', 'a4x', 'a4y', 'b4x', 'b4y', 'l41', 'l42', 'm34', 'm44', 'I34', 'I44')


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

    Operations per sample of the emitted expressions: 252 additions, 375 multiplications, 10 divisions, 6 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    theta : (68,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on21 = theta[32]
    on22 = theta[33]
    a2x = theta[34]
    a2y = theta[35]
    b2x = theta[36]
    b2y = theta[37]
    l21 = theta[38]
    l22 = theta[39]
    m32 = theta[40]
    m42 = theta[41]
    I32 = theta[42]
    I42 = theta[43]
    on31 = theta[44]
    on32 = theta[45]
    a3x = theta[46]
    a3y = theta[47]
    b3x = theta[48]
    b3y = theta[49]
    l31 = theta[50]
    l32 = theta[51]
    m33 = theta[52]
    m43 = theta[53]
    I33 = theta[54]
    I43 = theta[55]
    on41 = theta[56]
    on42 = theta[57]
    a4x = theta[58]
    a4y = theta[59]
    b4x = theta[60]
    b4y = theta[61]
    l41 = theta[62]
    l42 = theta[63]
    m34 = theta[64]
    m44 = theta[65]
    I34 = theta[66]
    I44 = theta[67]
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
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
        rB3_x = b3x*ca - b3y*sa  # R b_3: B_3 - A in the base frame (m)
        rB3_y = b3x*sa + b3y*ca  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        rB4_x = b4x*ca - b4y*sa  # R b_4: B_4 - A in the base frame (m)
        rB4_y = b4x*sa + b4y*ca  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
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
        E2_x = a2x - on21*t1 + on22*t1  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t1 + on32*t1  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t1 + on42*t1  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t5 = 1.0/l1
        sphi1 = -BE1_x*t5  # sin(phi_1)
        cphi1 = BE1_y*t5  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t6 = 1.0/l2
        sphi2 = -BE2_x*t6  # sin(phi_2)
        cphi2 = BE2_y*t6  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t7 = 1.0/l3
        sphi3 = -BE3_x*t7  # sin(phi_3)
        cphi3 = BE3_y*t7  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t8 = 1.0/l4
        sphi4 = -BE4_x*t8  # sin(phi_4)
        cphi4 = BE4_y*t8  # cos(phi_4)
        # Eq. 9
        t9 = -xd
        vB1_x = -alphad*rB1_y - t9  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t9  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t9  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*rB4_y - t9  # velocity of B4 (m/s)
        vB4_y = alphad*rB4_x + yd  # velocity of B4 (m/s)
        # Eq. 10
        t10 = 1.0/cb1
        t11 = sb1*xd
        t12 = cb1*yd - t11
        qd1 = t10*t12  # slider 1 rate (m/s)
        # Eq. 11
        t13 = t0*t10
        bd1 = t13*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t14 = 1.0/cb2
        t15 = sb2*xd
        t16 = cb2*yd - t15
        qd2 = t14*t16  # slider 2 rate (m/s)
        # Eq. 11
        t17 = t14*t3
        bd2 = t17*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        phid2 = t6*(cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y)  # d phi_2/dt (rad/s)
        # Eq. 12
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + sphi3*vB3_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        phid3 = t7*(cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y)  # d phi_3/dt (rad/s)
        # Eq. 12
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + sphi4*vB4_x  # strut 4 stretch rate (m/s)
        # Eq. 13
        phid4 = t8*(cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y)  # d phi_4/dt (rad/s)
        # Eq. 26
        t18 = -xdd
        t19 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t19 - t18  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t19 + ydd  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*rB2_y - rB2_x*t19 - t18  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*rB2_x - rB2_y*t19 + ydd  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*rB3_y - rB3_x*t19 - t18  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*rB3_x - rB3_y*t19 + ydd  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*rB4_y - rB4_x*t19 - t18  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*rB4_x - rB4_y*t19 + ydd  # acceleration of B4 (m/s^2)
        # Eq. 29
        t20 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t11*t20 + t13*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t21 = -ydd
        t22 = sb1*t10
        qdd1 = -bd1*sb1*(t10*yd - t12*t20) - bd1*xd - t21 - t22*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t23 = 1.0/(cb2*cb2)
        bdd2 = bd2*t15*t23*t3 + t17*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t24 = sb2*t14
        qdd2 = -bd2*sb2*(t14*yd - t16*t23) - bd2*xd - t21 - t24*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        aE2_y = on21*qdd1 + on22*qdd2  # acceleration of E_2 (m/s^2)
        aE3_y = on31*qdd1 + on32*qdd2  # acceleration of E_3 (m/s^2)
        aE4_y = on41*qdd1 + on42*qdd2  # acceleration of E_4 (m/s^2)
        # Eq. 30
        t25 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t25)  # d2 phi_1/dt2 (rad/s^2)
        t26 = aB2_x*cphi2
        phidd2 = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y - aE2_y) + t26)  # d2 phi_2/dt2 (rad/s^2)
        t27 = aB3_x*cphi3
        phidd3 = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y - aE3_y) + t27)  # d2 phi_3/dt2 (rad/s^2)
        t28 = aB4_x*cphi4
        phidd4 = t8*(-2.0*ld4*phid4 + sphi4*(aB4_y - aE4_y) + t28)  # d2 phi_4/dt2 (rad/s^2)
        # Eqs. 32-33
        t29 = g + qdd1
        F_slider1_y = -m11*t29  # inertial force on slider1 (N)
        t30 = g + qdd2
        F_slider2_y = -m12*t30  # inertial force on slider2 (N)
        # Eqs. 34-35
        t31 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t31 + t29)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t29*t31  # inertial moment on link1 about its pivot (N m)
        t32 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t32 + t30)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t30*t32  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t33 = (0.5)*l11
        t34 = (phid1*phid1)
        t35 = cphi1*t34
        t36 = phidd1*sphi1
        t37 = aE1_y + g
        F_upper1_y = -m31*(t33*t35 + t33*t36 + t37)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t33*t37  # inertial moment on upper1 about its pivot (N m)
        t38 = (0.5)*l21
        t39 = (phid2*phid2)
        t40 = cphi2*t39
        t41 = phidd2*sphi2
        t42 = aE2_y + g
        F_upper2_y = -m32*(t38*t40 + t38*t41 + t42)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t38*t42  # inertial moment on upper2 about its pivot (N m)
        t43 = (0.5)*l31
        t44 = (phid3*phid3)
        t45 = cphi3*t44
        t46 = phidd3*sphi3
        t47 = aE3_y + g
        F_upper3_y = -m33*(t43*t45 + t43*t46 + t47)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t43*t47  # inertial moment on upper3 about its pivot (N m)
        t48 = (0.5)*l41
        t49 = (phid4*phid4)
        t50 = cphi4*t49
        t51 = phidd4*sphi4
        t52 = aE4_y + g
        F_upper4_y = -m34*(t48*t50 + t48*t51 + t52)  # inertial force on upper4 (N)
        M_upper4 = -I34*phidd4 - m34*sphi4*t48*t52  # inertial moment on upper4 about its pivot (N m)
        # Eqs. 38-39
        t53 = (0.5)*l12
        t54 = sphi1*t53
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t53 + t34*t54)  # inertial force on lower1 (N)
        t55 = aB1_y + g
        F_lower1_y = -m41*(-t35*t53 - t36*t53 + t55)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-t25*t53 - t54*t55)  # inertial moment on lower1 about its pivot (N m)
        t56 = (0.5)*l22
        t57 = sphi2*t56
        F_lower2_x = -m42*(aB2_x - cphi2*phidd2*t56 + t39*t57)  # inertial force on lower2 (N)
        t58 = aB2_y + g
        F_lower2_y = -m42*(-t40*t56 - t41*t56 + t58)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-t26*t56 - t57*t58)  # inertial moment on lower2 about its pivot (N m)
        t59 = (0.5)*l32
        t60 = sphi3*t59
        F_lower3_x = -m43*(aB3_x - cphi3*phidd3*t59 + t44*t60)  # inertial force on lower3 (N)
        t61 = aB3_y + g
        F_lower3_y = -m43*(-t45*t59 - t46*t59 + t61)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-t27*t59 - t60*t61)  # inertial moment on lower3 about its pivot (N m)
        t62 = (0.5)*l42
        t63 = sphi4*t62
        F_lower4_x = -m44*(aB4_x - cphi4*phidd4*t62 + t49*t63)  # inertial force on lower4 (N)
        t64 = aB4_y + g
        F_lower4_y = -m44*(-t50*t62 - t51*t62 + t64)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-t28*t62 - t63*t64)  # inertial moment on lower4 about its pivot (N m)
        # Eqs. 40-41
        t65 = (0.5)*l0
        t66 = sa*t65
        t67 = ca*t65
        F_platform_x = -mN*(-alphadd*t67 + t19*t66 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t66 + g - t19*t67 - t21)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t66*(g + ydd) - t67*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t68 = on11*t22 + on12*t24
        t69 = on21*t22 + on22*t24
        t70 = on31*t22 + on32*t24
        t71 = on41*t22 + on42*t24
        t72 = t5*(M_lower1 + M_upper1)
        t73 = t6*(M_lower2 + M_upper2)
        t74 = t7*(M_lower3 + M_upper3)
        t75 = t8*(M_lower4 + M_upper4)
        Q_x = F_link1_y*sb1*t10 + F_link2_y*sb2*t14 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_platform_x + F_slider1_y*sb1*t10 + F_slider2_y*sb2*t14 + F_upper1_y*t68 + F_upper2_y*t69 + F_upper3_y*t70 + F_upper4_y*t71 - M_link1*t13 - M_link2*t17 - t72*(cphi1 + sphi1*t68) - t73*(cphi2 + sphi2*t69) - t74*(cphi3 + sphi3*t70) - t75*(cphi4 + sphi4*t71)  # generalized force on x (N)
        t76 = on11 + on12
        t77 = on21 + on22
        t78 = on31 + on32
        t79 = on41 + on42
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t76 - F_upper2_y*t77 - F_upper3_y*t78 - F_upper4_y*t79 - sphi1*t72*(1.0 - t76) - sphi2*t73*(1.0 - t77) - sphi3*t74*(1.0 - t78) - sphi4*t75*(1.0 - t79)  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x + F_lower2_x*rB2_y - F_lower2_y*rB2_x + F_lower3_x*rB3_y - F_lower3_y*rB3_x + F_lower4_x*rB4_y - F_lower4_y*rB4_x - M_platform - t72*(-cphi1*rB1_y + rB1_x*sphi1) - t73*(-cphi2*rB2_y + rB2_x*sphi2) - t74*(-cphi3*rB3_y + rB3_x*sphi3) - t75*(-cphi4*rB4_y + rB4_x*sphi4)  # generalized force on alpha (N m)
        # outputs
        out_Q[0, i] = Q_x
        out_Q[1, i] = Q_y
        out_Q[2, i] = Q_alpha


@njit(parallel=True, cache=True, error_model="numpy")
def mass_matrix(p, theta, out_M):
    """Mass matrix M(p) (3x3, row-major flat; kg, kg m, kg m^2): the pddot-linear part of Q (Eqs. 1-43 with pdot = 0, g = 0).

    Operations per sample of the emitted expressions: 276 additions, 443 multiplications, 8 divisions, 6 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (68,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on21 = theta[32]
    on22 = theta[33]
    a2x = theta[34]
    a2y = theta[35]
    b2x = theta[36]
    b2y = theta[37]
    l21 = theta[38]
    l22 = theta[39]
    m32 = theta[40]
    m42 = theta[41]
    I32 = theta[42]
    I42 = theta[43]
    on31 = theta[44]
    on32 = theta[45]
    a3x = theta[46]
    a3y = theta[47]
    b3x = theta[48]
    b3y = theta[49]
    l31 = theta[50]
    l32 = theta[51]
    m33 = theta[52]
    m43 = theta[53]
    I33 = theta[54]
    I43 = theta[55]
    on41 = theta[56]
    on42 = theta[57]
    a4x = theta[58]
    a4y = theta[59]
    b4x = theta[60]
    b4y = theta[61]
    l41 = theta[62]
    l42 = theta[63]
    m34 = theta[64]
    m44 = theta[65]
    I34 = theta[66]
    I44 = theta[67]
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
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
        rB3_x = b3x*ca - b3y*sa  # R b_3: B_3 - A in the base frame (m)
        rB3_y = b3x*sa + b3y*ca  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        rB4_x = b4x*ca - b4y*sa  # R b_4: B_4 - A in the base frame (m)
        rB4_y = b4x*sa + b4y*ca  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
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
        E2_x = a2x - on21*t1 + on22*t1  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t1 + on32*t1  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t1 + on42*t1  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t3 = 1.0/l1
        sphi1 = -BE1_x*t3  # sin(phi_1)
        cphi1 = BE1_y*t3  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t4 = 1.0/l2
        sphi2 = -BE2_x*t4  # sin(phi_2)
        cphi2 = BE2_y*t4  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t5 = 1.0/l3
        sphi3 = -BE3_x*t5  # sin(phi_3)
        cphi3 = BE3_y*t5  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t6 = 1.0/l4
        sphi4 = -BE4_x*t6  # sin(phi_4)
        cphi4 = BE4_y*t6  # cos(phi_4)
        # Eq. 29
        t7 = 1.0/cb1
        t8 = t0*t7
        bdd1_m0 = t8  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t9 = sb1*t7
        qdd1_m0 = -t9  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t10 = 1.0/cb2
        t11 = t10*t2
        bdd2_m0 = t11  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t12 = sb2*t10
        qdd2_m0 = -t12  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = on11*qdd1_m0 + on12*qdd2_m0  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = on21*qdd1_m0 + on22*qdd2_m0  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = on31*qdd1_m0 + on32*qdd2_m0  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE4_y_m0 = on41*qdd1_m0 + on42*qdd2_m0  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t13 = aE1_y_m0*sphi1
        phidd1_m0 = t3*(cphi1 - t13)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t14 = aE2_y_m0*sphi2
        phidd2_m0 = t4*(cphi2 - t14)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t15 = aE3_y_m0*sphi3
        phidd3_m0 = t5*(cphi3 - t15)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t16 = aE4_y_m0*sphi4
        phidd4_m0 = t6*(cphi4 - t16)  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t17 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t17 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t18 = m21*t17
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t18  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t19 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t19 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t20 = m22*t19
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t20  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t21 = (0.5)*phidd1_m0
        t22 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t21*t22)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t23 = (0.5)*m31
        M_upper1_m0 = -I31*phidd1_m0 - l11*t13*t23  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = (0.5)*phidd2_m0
        t25 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t24*t25)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t26 = (0.5)*m32
        M_upper2_m0 = -I32*phidd2_m0 - l21*t14*t26  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t27 = (0.5)*phidd3_m0
        t28 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t27*t28)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t29 = (0.5)*m33
        M_upper3_m0 = -I33*phidd3_m0 - l31*t15*t29  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = (0.5)*phidd4_m0
        t31 = l41*sphi4
        F_upper4_y_m0 = -m34*(aE4_y_m0 + t30*t31)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t32 = (0.5)*m34
        M_upper4_m0 = -I34*phidd4_m0 - l41*t16*t32  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t33 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t21*t33 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t34 = l12*sphi1
        F_lower1_y_m0 = m41*t21*t34  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t24*t35 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = l22*sphi2
        F_lower2_y_m0 = m42*t24*t36  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t37 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t27*t37 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t38 = l32*sphi3
        F_lower3_y_m0 = m43*t27*t38  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t30*t39 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t40 = l42*sphi4
        F_lower4_y_m0 = m44*t30*t40  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t41 = -mN
        F_platform_x_m0 = t41  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t42 = (0.5)*l0*mN
        t43 = ca*t42
        M_platform_m0 = t43  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t44 = on11*t9 + on12*t12
        t45 = on21*t9 + on22*t12
        t46 = on31*t9 + on32*t12
        t47 = on41*t9 + on42*t12
        t48 = cphi1 + sphi1*t44
        t49 = t3*(M_lower1_m0 + M_upper1_m0)
        t50 = cphi2 + sphi2*t45
        t51 = t4*(M_lower2_m0 + M_upper2_m0)
        t52 = cphi3 + sphi3*t46
        t53 = t5*(M_lower3_m0 + M_upper3_m0)
        t54 = cphi4 + sphi4*t47
        t55 = t6*(M_lower4_m0 + M_upper4_m0)
        Q_x_m0 = F_link1_y_m0*sb1*t7 + F_link2_y_m0*sb2*t10 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t7 + F_slider2_y_m0*sb2*t10 + F_upper1_y_m0*t44 + F_upper2_y_m0*t45 + F_upper3_y_m0*t46 + F_upper4_y_m0*t47 - M_link1_m0*t8 - M_link2_m0*t11 - t48*t49 - t50*t51 - t52*t53 - t54*t55  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t56 = on11 + on12
        t57 = on21 + on22
        t58 = on31 + on32
        t59 = on41 + on42
        t60 = 1.0 - t56
        t61 = 1.0 - t57
        t62 = 1.0 - t58
        t63 = 1.0 - t59
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t56 - F_upper2_y_m0*t57 - F_upper3_y_m0*t58 - F_upper4_y_m0*t59 - sphi1*t49*t60 - sphi2*t51*t61 - sphi3*t53*t62 - sphi4*t55*t63  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t64 = -cphi1*rB1_y + rB1_x*sphi1
        t65 = -cphi2*rB2_y + rB2_x*sphi2
        t66 = -cphi3*rB3_y + rB3_x*sphi3
        t67 = -cphi4*rB4_y + rB4_x*sphi4
        Q_alpha_m0 = F_lower1_x_m0*rB1_y - F_lower1_y_m0*rB1_x + F_lower2_x_m0*rB2_y - F_lower2_y_m0*rB2_x + F_lower3_x_m0*rB3_y - F_lower3_y_m0*rB3_x + F_lower4_x_m0*rB4_y - F_lower4_y_m0*rB4_x - M_platform_m0 - t49*t64 - t51*t65 - t53*t66 - t55*t67  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t56  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t57  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t58  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE4_y_m1 = t59  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 30
        t68 = sphi1*t3
        phidd1_m1 = t68*(1.0 - aE1_y_m1)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t69 = sphi2*t4
        phidd2_m1 = t69*(1.0 - aE2_y_m1)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t70 = sphi3*t5
        phidd3_m1 = t70*(1.0 - aE3_y_m1)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t71 = sphi4*t6
        phidd4_m1 = t71*(1.0 - aE4_y_m1)  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t18  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t20  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t72 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t22*t72)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t22*t23  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t73 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t25*t73)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t25*t26  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t74 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t28*t74)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t28*t29  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t75 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(aE4_y_m1 + t31*t75)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper4_m1 = -I34*phidd4_m1 - aE4_y_m1*t31*t32  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t33  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t34*t72 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t35  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t36*t73 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t37  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t38*t74 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t39  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t40*t75 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t41  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t76 = sa*t42
        M_platform_m1 = t76  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        t77 = M_lower1_m1 + M_upper1_m1
        t78 = t3*t77
        t79 = M_lower2_m1 + M_upper2_m1
        t80 = t4*t79
        t81 = M_lower3_m1 + M_upper3_m1
        t82 = t5*t81
        t83 = M_lower4_m1 + M_upper4_m1
        t84 = t6*t83
        Q_x_m1 = F_link1_y_m1*sb1*t7 + F_link2_y_m1*sb2*t10 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 + F_slider1_y_m1*sb1*t7 + F_slider2_y_m1*sb2*t10 + F_upper1_y_m1*t44 + F_upper2_y_m1*t45 + F_upper3_y_m1*t46 + F_upper4_y_m1*t47 - M_link1_m1*t8 - M_link2_m1*t11 - t48*t78 - t50*t80 - t52*t82 - t54*t84  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t85 = t60*t68
        t86 = t61*t69
        t87 = t62*t70
        t88 = t63*t71
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t56 - F_upper2_y_m1*t57 - F_upper3_y_m1*t58 - F_upper4_y_m1*t59 - t77*t85 - t79*t86 - t81*t87 - t83*t88  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*rB1_y - F_lower1_y_m1*rB1_x + F_lower2_x_m1*rB2_y - F_lower2_y_m1*rB2_x + F_lower3_x_m1*rB3_y - F_lower3_y_m1*rB3_x + F_lower4_x_m1*rB4_y - F_lower4_y_m1*rB4_x - M_platform_m1 - t64*t78 - t65*t80 - t66*t82 - t67*t84  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -rB1_y  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = rB1_x  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -rB2_y  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = rB2_x  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -rB3_y  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = rB3_x  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_x_m2 = -rB4_y  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_y_m2 = rB4_x  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        t89 = aB1_x_m2*cphi1
        t90 = aB1_y_m2*sphi1
        phidd1_m2 = t3*(t89 + t90)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t91 = aB2_x_m2*cphi2
        t92 = aB2_y_m2*sphi2
        phidd2_m2 = t4*(t91 + t92)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t93 = aB3_x_m2*cphi3
        t94 = aB3_y_m2*sphi3
        phidd3_m2 = t5*(t93 + t94)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t95 = aB4_x_m2*cphi4
        t96 = aB4_y_m2*sphi4
        phidd4_m2 = t6*(t95 + t96)  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t97 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t22*t97  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t98 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t25*t98  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t99 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -m33*t28*t99  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t100 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -m34*t100*t31  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t33*t97)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t34*t97)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t101 = (0.5)*l12
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-t101*t89 - t101*t90)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t35*t98)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t36*t98)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t102 = (0.5)*l22
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-t102*t91 - t102*t92)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t37*t99)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t38*t99)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t103 = (0.5)*l32
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-t103*t93 - t103*t94)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t100*t39)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t100*t40)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t104 = (0.5)*l42
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-t104*t95 - t104*t96)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t43  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t76  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        t105 = M_lower1_m2 + M_upper1_m2
        t106 = t105*t3
        t107 = M_lower2_m2 + M_upper2_m2
        t108 = t107*t4
        t109 = M_lower3_m2 + M_upper3_m2
        t110 = t109*t5
        t111 = M_lower4_m2 + M_upper4_m2
        t112 = t111*t6
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t44 + F_upper2_y_m2*t45 + F_upper3_y_m2*t46 + F_upper4_y_m2*t47 - t106*t48 - t108*t50 - t110*t52 - t112*t54  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t56 - F_upper2_y_m2*t57 - F_upper3_y_m2*t58 - F_upper4_y_m2*t59 - t105*t85 - t107*t86 - t109*t87 - t111*t88  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*rB1_y - F_lower1_y_m2*rB1_x + F_lower2_x_m2*rB2_y - F_lower2_y_m2*rB2_x + F_lower3_x_m2*rB3_y - F_lower3_y_m2*rB3_x + F_lower4_x_m2*rB4_y - F_lower4_y_m2*rB4_x - M_platform_m2 - t106*t64 - t108*t65 - t110*t66 - t112*t67  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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

    Operations per sample of the emitted expressions: 211 additions, 355 multiplications, 10 divisions, 6 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    theta : (68,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on21 = theta[32]
    on22 = theta[33]
    a2x = theta[34]
    a2y = theta[35]
    b2x = theta[36]
    b2y = theta[37]
    l21 = theta[38]
    l22 = theta[39]
    m32 = theta[40]
    m42 = theta[41]
    I32 = theta[42]
    I42 = theta[43]
    on31 = theta[44]
    on32 = theta[45]
    a3x = theta[46]
    a3y = theta[47]
    b3x = theta[48]
    b3y = theta[49]
    l31 = theta[50]
    l32 = theta[51]
    m33 = theta[52]
    m43 = theta[53]
    I33 = theta[54]
    I43 = theta[55]
    on41 = theta[56]
    on42 = theta[57]
    a4x = theta[58]
    a4y = theta[59]
    b4x = theta[60]
    b4y = theta[61]
    l41 = theta[62]
    l42 = theta[63]
    m34 = theta[64]
    m44 = theta[65]
    I34 = theta[66]
    I44 = theta[67]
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
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
        rB3_x = b3x*ca - b3y*sa  # R b_3: B_3 - A in the base frame (m)
        rB3_y = b3x*sa + b3y*ca  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        rB4_x = b4x*ca - b4y*sa  # R b_4: B_4 - A in the base frame (m)
        rB4_y = b4x*sa + b4y*ca  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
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
        E2_x = a2x - on21*t1 + on22*t1  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t1 + on32*t1  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t1 + on42*t1  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t5 = 1.0/l1
        sphi1 = -BE1_x*t5  # sin(phi_1)
        cphi1 = BE1_y*t5  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t6 = 1.0/l2
        sphi2 = -BE2_x*t6  # sin(phi_2)
        cphi2 = BE2_y*t6  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t7 = 1.0/l3
        sphi3 = -BE3_x*t7  # sin(phi_3)
        cphi3 = BE3_y*t7  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t8 = 1.0/l4
        sphi4 = -BE4_x*t8  # sin(phi_4)
        cphi4 = BE4_y*t8  # cos(phi_4)
        # Eq. 9
        t9 = -xd
        vB1_x = -alphad*rB1_y - t9  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t9  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t9  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*rB4_y - t9  # velocity of B4 (m/s)
        vB4_y = alphad*rB4_x + yd  # velocity of B4 (m/s)
        # Eq. 10
        t10 = 1.0/cb1
        t11 = sb1*xd
        t12 = cb1*yd - t11
        qd1 = t10*t12  # slider 1 rate (m/s)
        # Eq. 11
        t13 = t0*t10
        bd1 = t13*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t14 = 1.0/cb2
        t15 = sb2*xd
        t16 = cb2*yd - t15
        qd2 = t14*t16  # slider 2 rate (m/s)
        # Eq. 11
        t17 = t14*t3
        bd2 = t17*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        phid2 = t6*(cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y)  # d phi_2/dt (rad/s)
        # Eq. 12
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + sphi3*vB3_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        phid3 = t7*(cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y)  # d phi_3/dt (rad/s)
        # Eq. 12
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + sphi4*vB4_x  # strut 4 stretch rate (m/s)
        # Eq. 13
        phid4 = t8*(cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y)  # d phi_4/dt (rad/s)
        # Eq. 26
        t18 = (alphad*alphad)
        aB1_x_c = -rB1_x*t18  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -rB1_y*t18  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = -rB2_x*t18  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -rB2_y*t18  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB3_x_c = -rB3_x*t18  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB3_y_c = -rB3_y*t18  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB4_x_c = -rB4_x*t18  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB4_y_c = -rB4_y*t18  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t19 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t0*t11*t19  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t10*yd - t12*t19) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t20 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t15*t20*t3  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t14*yd - t16*t20) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 31
        aE1_y_c = on11*qdd1_c + on12*qdd2_c  # acceleration of E_1 (m/s^2), at pddot = 0, g = 0
        aE2_y_c = on21*qdd1_c + on22*qdd2_c  # acceleration of E_2 (m/s^2), at pddot = 0, g = 0
        aE3_y_c = on31*qdd1_c + on32*qdd2_c  # acceleration of E_3 (m/s^2), at pddot = 0, g = 0
        aE4_y_c = on41*qdd1_c + on42*qdd2_c  # acceleration of E_4 (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t21 = aB1_x_c*cphi1
        phidd1_c = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y_c - aE1_y_c) + t21)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t22 = aB2_x_c*cphi2
        phidd2_c = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y_c - aE2_y_c) + t22)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t23 = aB3_x_c*cphi3
        phidd3_c = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y_c - aE3_y_c) + t23)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        t24 = aB4_x_c*cphi4
        phidd4_c = t8*(-2.0*ld4*phid4 + sphi4*(aB4_y_c - aE4_y_c) + t24)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t25 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t2 + bdd1_c*t25 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t25  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t26 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t4 + bdd2_c*t26 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t26  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t27 = (0.5)*l11
        t28 = (phid1*phid1)
        t29 = cphi1*t28
        t30 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(aE1_y_c + t27*t29 + t27*t30)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - aE1_y_c*m31*sphi1*t27  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t31 = (0.5)*l21
        t32 = (phid2*phid2)
        t33 = cphi2*t32
        t34 = phidd2_c*sphi2
        F_upper2_y_c = -m32*(aE2_y_c + t31*t33 + t31*t34)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - aE2_y_c*m32*sphi2*t31  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        t35 = (0.5)*l31
        t36 = (phid3*phid3)
        t37 = cphi3*t36
        t38 = phidd3_c*sphi3
        F_upper3_y_c = -m33*(aE3_y_c + t35*t37 + t35*t38)  # inertial force on upper3 (N), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c - aE3_y_c*m33*sphi3*t35  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        t39 = (0.5)*l41
        t40 = (phid4*phid4)
        t41 = cphi4*t40
        t42 = phidd4_c*sphi4
        F_upper4_y_c = -m34*(aE4_y_c + t39*t41 + t39*t42)  # inertial force on upper4 (N), at pddot = 0, g = 0
        M_upper4_c = -I34*phidd4_c - aE4_y_c*m34*sphi4*t39  # inertial moment on upper4 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t43 = (0.5)*l12
        t44 = sphi1*t43
        F_lower1_x_c = -m41*(aB1_x_c - cphi1*phidd1_c*t43 + t28*t44)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t29*t43 - t30*t43)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_y_c*t44 - t21*t43)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t45 = (0.5)*l22
        t46 = sphi2*t45
        F_lower2_x_c = -m42*(aB2_x_c - cphi2*phidd2_c*t45 + t32*t46)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t33*t45 - t34*t45)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_y_c*t46 - t22*t45)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t47 = (0.5)*l32
        t48 = sphi3*t47
        F_lower3_x_c = -m43*(aB3_x_c - cphi3*phidd3_c*t47 + t36*t48)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(aB3_y_c - t37*t47 - t38*t47)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB3_y_c*t48 - t23*t47)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        t49 = (0.5)*l42
        t50 = sphi4*t49
        F_lower4_x_c = -m44*(aB4_x_c - cphi4*phidd4_c*t49 + t40*t50)  # inertial force on lower4 (N), at pddot = 0, g = 0
        F_lower4_y_c = -m44*(aB4_y_c - t41*t49 - t42*t49)  # inertial force on lower4 (N), at pddot = 0, g = 0
        M_lower4_c = -I44*phidd4_c - m44*(-aB4_y_c*t50 - t24*t49)  # inertial moment on lower4 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t51 = (0.5)*l0*mN*t18
        F_platform_x_c = -sa*t51  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t51  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t52 = sb1*t10
        t53 = sb2*t14
        t54 = on11*t52 + on12*t53
        t55 = on21*t52 + on22*t53
        t56 = on31*t52 + on32*t53
        t57 = on41*t52 + on42*t53
        t58 = t5*(M_lower1_c + M_upper1_c)
        t59 = t6*(M_lower2_c + M_upper2_c)
        t60 = t7*(M_lower3_c + M_upper3_c)
        t61 = t8*(M_lower4_c + M_upper4_c)
        Q_x_c = F_link1_y_c*sb1*t10 + F_link2_y_c*sb2*t14 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_lower4_x_c - F_platform_x_c + F_slider1_y_c*sb1*t10 + F_slider2_y_c*sb2*t14 + F_upper1_y_c*t54 + F_upper2_y_c*t55 + F_upper3_y_c*t56 + F_upper4_y_c*t57 - M_link1_c*t13 - M_link2_c*t17 - t58*(cphi1 + sphi1*t54) - t59*(cphi2 + sphi2*t55) - t60*(cphi3 + sphi3*t56) - t61*(cphi4 + sphi4*t57)  # generalized force on x (N), at pddot = 0, g = 0
        t62 = on11 + on12
        t63 = on21 + on22
        t64 = on31 + on32
        t65 = on41 + on42
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_lower4_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t62 - F_upper2_y_c*t63 - F_upper3_y_c*t64 - F_upper4_y_c*t65 - sphi1*t58*(1.0 - t62) - sphi2*t59*(1.0 - t63) - sphi3*t60*(1.0 - t64) - sphi4*t61*(1.0 - t65)  # generalized force on y (N), at pddot = 0, g = 0
        Q_alpha_c = F_lower1_x_c*rB1_y - F_lower1_y_c*rB1_x + F_lower2_x_c*rB2_y - F_lower2_y_c*rB2_x + F_lower3_x_c*rB3_y - F_lower3_y_c*rB3_x + F_lower4_x_c*rB4_y - F_lower4_y_c*rB4_x - t58*(-cphi1*rB1_y + rB1_x*sphi1) - t59*(-cphi2*rB2_y + rB2_x*sphi2) - t60*(-cphi3*rB3_y + rB3_x*sphi3) - t61*(-cphi4*rB4_y + rB4_x*sphi4)  # generalized force on alpha (N m), at pddot = 0, g = 0
        # outputs
        out_C[0, i] = Q_x_c
        out_C[1, i] = Q_y_c
        out_C[2, i] = Q_alpha_c


@njit(parallel=True, cache=True, error_model="numpy")
def gravity_forces(p, theta, out_G):
    """Gravity forces G(p) (N, N, N m): Q with pdot = pddot = 0 (Eqs. 1-43).

    Operations per sample of the emitted expressions: 111 additions, 159 multiplications, 8 divisions, 6 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (68,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on21 = theta[32]
    on22 = theta[33]
    a2x = theta[34]
    a2y = theta[35]
    b2x = theta[36]
    b2y = theta[37]
    l21 = theta[38]
    l22 = theta[39]
    m32 = theta[40]
    m42 = theta[41]
    on31 = theta[44]
    on32 = theta[45]
    a3x = theta[46]
    a3y = theta[47]
    b3x = theta[48]
    b3y = theta[49]
    l31 = theta[50]
    l32 = theta[51]
    m33 = theta[52]
    m43 = theta[53]
    on41 = theta[56]
    on42 = theta[57]
    a4x = theta[58]
    a4y = theta[59]
    b4x = theta[60]
    b4y = theta[61]
    l41 = theta[62]
    l42 = theta[63]
    m34 = theta[64]
    m44 = theta[65]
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
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
        rB3_x = b3x*ca - b3y*sa  # R b_3: B_3 - A in the base frame (m)
        rB3_y = b3x*sa + b3y*ca  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        rB4_x = b4x*ca - b4y*sa  # R b_4: B_4 - A in the base frame (m)
        rB4_y = b4x*sa + b4y*ca  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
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
        E2_x = a2x - on21*t1 + on22*t1  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t1 + on32*t1  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t1 + on42*t1  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t3 = 1.0/l1
        sphi1 = -BE1_x*t3  # sin(phi_1)
        cphi1 = BE1_y*t3  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t4 = 1.0/l2
        sphi2 = -BE2_x*t4  # sin(phi_2)
        cphi2 = BE2_y*t4  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t5 = 1.0/l3
        sphi3 = -BE3_x*t5  # sin(phi_3)
        cphi3 = BE3_y*t5  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t6 = 1.0/l4
        sphi4 = -BE4_x*t6  # sin(phi_4)
        cphi4 = BE4_y*t6  # cos(phi_4)
        # Eqs. 32-33
        F_slider1_y_g = -g*m11  # inertial force on slider1 (N), at pdot = 0, pddot = 0
        F_slider2_y_g = -g*m12  # inertial force on slider2 (N), at pdot = 0, pddot = 0
        # Eqs. 34-35
        t7 = g*m21
        F_link1_y_g = -t7  # inertial force on link1 (N), at pdot = 0, pddot = 0
        M_link1_g = -0.5*L1*sb1*t7  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = 0
        t8 = g*m22
        F_link2_y_g = -t8  # inertial force on link2 (N), at pdot = 0, pddot = 0
        M_link2_g = -0.5*L2*sb2*t8  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 36-37
        t9 = g*m31
        F_upper1_y_g = -t9  # inertial force on upper1 (N), at pdot = 0, pddot = 0
        t10 = (0.5)*sphi1
        M_upper1_g = -l11*t10*t9  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = 0
        t11 = g*m32
        F_upper2_y_g = -t11  # inertial force on upper2 (N), at pdot = 0, pddot = 0
        t12 = (0.5)*sphi2
        M_upper2_g = -l21*t11*t12  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = 0
        t13 = g*m33
        F_upper3_y_g = -t13  # inertial force on upper3 (N), at pdot = 0, pddot = 0
        t14 = (0.5)*sphi3
        M_upper3_g = -l31*t13*t14  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = 0
        t15 = g*m34
        F_upper4_y_g = -t15  # inertial force on upper4 (N), at pdot = 0, pddot = 0
        t16 = (0.5)*sphi4
        M_upper4_g = -l41*t15*t16  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t17 = g*m41
        F_lower1_y_g = -t17  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t10*t17  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        t18 = g*m42
        F_lower2_y_g = -t18  # inertial force on lower2 (N), at pdot = 0, pddot = 0
        M_lower2_g = l22*t12*t18  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = 0
        t19 = g*m43
        F_lower3_y_g = -t19  # inertial force on lower3 (N), at pdot = 0, pddot = 0
        M_lower3_g = l32*t14*t19  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = 0
        t20 = g*m44
        F_lower4_y_g = -t20  # inertial force on lower4 (N), at pdot = 0, pddot = 0
        M_lower4_g = l42*t16*t20  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 40-41
        t21 = g*mN
        F_platform_y_g = -t21  # inertial force on platform (N), at pdot = 0, pddot = 0
        M_platform_g = (0.5)*l0*sa*t21  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = 0
        # Eq. 43
        t22 = 1.0/cb1
        t23 = sb1*t22
        t24 = 1.0/cb2
        t25 = sb2*t24
        t26 = on11*t23 + on12*t25
        t27 = on21*t23 + on22*t25
        t28 = on31*t23 + on32*t25
        t29 = on41*t23 + on42*t25
        t30 = t3*(M_lower1_g + M_upper1_g)
        t31 = t4*(M_lower2_g + M_upper2_g)
        t32 = t5*(M_lower3_g + M_upper3_g)
        t33 = t6*(M_lower4_g + M_upper4_g)
        Q_x_g = F_link1_y_g*t23 + F_link2_y_g*t25 + F_slider1_y_g*t23 + F_slider2_y_g*t25 + F_upper1_y_g*t26 + F_upper2_y_g*t27 + F_upper3_y_g*t28 + F_upper4_y_g*t29 - M_link1_g*t0*t22 - M_link2_g*t2*t24 - t30*(cphi1 + sphi1*t26) - t31*(cphi2 + sphi2*t27) - t32*(cphi3 + sphi3*t28) - t33*(cphi4 + sphi4*t29)  # generalized force on x (N), at pdot = 0, pddot = 0
        t34 = on11 + on12
        t35 = on21 + on22
        t36 = on31 + on32
        t37 = on41 + on42
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_lower4_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t34 - F_upper2_y_g*t35 - F_upper3_y_g*t36 - F_upper4_y_g*t37 - sphi1*t30*(1.0 - t34) - sphi2*t31*(1.0 - t35) - sphi3*t32*(1.0 - t36) - sphi4*t33*(1.0 - t37)  # generalized force on y (N), at pdot = 0, pddot = 0
        Q_alpha_g = -F_lower1_y_g*rB1_x - F_lower2_y_g*rB2_x - F_lower3_y_g*rB3_x - F_lower4_y_g*rB4_x - M_platform_g - t30*(-cphi1*rB1_y + rB1_x*sphi1) - t31*(-cphi2*rB2_y + rB2_x*sphi2) - t32*(-cphi3*rB3_y + rB3_x*sphi3) - t33*(-cphi4*rB4_y + rB4_x*sphi4)  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
