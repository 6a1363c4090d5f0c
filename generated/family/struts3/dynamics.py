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
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42', 'on31', 'on32', 'a3x', 'a3y', 'b3x', 'b3y', 'l31', 'l32', 'm33', 'm43', 'I33', 'I43')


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

    Operations per sample of the emitted expressions: 200 additions, 303 multiplications, 9 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eq. 9
        t8 = -xd
        vB1_x = -alphad*rB1_y - t8  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t8  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t8  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        # Eq. 10
        t9 = 1.0/cb1
        t10 = sb1*xd
        t11 = cb1*yd - t10
        qd1 = t11*t9  # slider 1 rate (m/s)
        # Eq. 11
        t12 = t0*t9
        bd1 = t12*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t13 = 1.0/cb2
        t14 = sb2*xd
        t15 = cb2*yd - t14
        qd2 = t13*t15  # slider 2 rate (m/s)
        # Eq. 11
        t16 = t13*t3
        bd2 = t16*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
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
        # Eq. 26
        t17 = -xdd
        t18 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t18 - t17  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t18 + ydd  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*rB2_y - rB2_x*t18 - t17  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*rB2_x - rB2_y*t18 + ydd  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*rB3_y - rB3_x*t18 - t17  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*rB3_x - rB3_y*t18 + ydd  # acceleration of B3 (m/s^2)
        # Eq. 29
        t19 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t10*t19 + t12*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t20 = -ydd
        t21 = sb1*t9
        qdd1 = -bd1*sb1*(-t11*t19 + t9*yd) - bd1*xd - t20 - t21*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t22 = 1.0/(cb2*cb2)
        bdd2 = bd2*t14*t22*t3 + t16*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t23 = sb2*t13
        qdd2 = -bd2*sb2*(t13*yd - t15*t22) - bd2*xd - t20 - t23*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        aE2_y = on21*qdd1 + on22*qdd2  # acceleration of E_2 (m/s^2)
        aE3_y = on31*qdd1 + on32*qdd2  # acceleration of E_3 (m/s^2)
        # Eq. 30
        t24 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t24)  # d2 phi_1/dt2 (rad/s^2)
        t25 = aB2_x*cphi2
        phidd2 = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y - aE2_y) + t25)  # d2 phi_2/dt2 (rad/s^2)
        t26 = aB3_x*cphi3
        phidd3 = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y - aE3_y) + t26)  # d2 phi_3/dt2 (rad/s^2)
        # Eqs. 32-33
        t27 = g + qdd1
        F_slider1_y = -m11*t27  # inertial force on slider1 (N)
        t28 = g + qdd2
        F_slider2_y = -m12*t28  # inertial force on slider2 (N)
        # Eqs. 34-35
        t29 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t29 + t27)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t27*t29  # inertial moment on link1 about its pivot (N m)
        t30 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t30 + t28)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t28*t30  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t31 = (0.5)*l11
        t32 = (phid1*phid1)
        t33 = cphi1*t32
        t34 = phidd1*sphi1
        t35 = aE1_y + g
        F_upper1_y = -m31*(t31*t33 + t31*t34 + t35)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t31*t35  # inertial moment on upper1 about its pivot (N m)
        t36 = (0.5)*l21
        t37 = (phid2*phid2)
        t38 = cphi2*t37
        t39 = phidd2*sphi2
        t40 = aE2_y + g
        F_upper2_y = -m32*(t36*t38 + t36*t39 + t40)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t36*t40  # inertial moment on upper2 about its pivot (N m)
        t41 = (0.5)*l31
        t42 = (phid3*phid3)
        t43 = cphi3*t42
        t44 = phidd3*sphi3
        t45 = aE3_y + g
        F_upper3_y = -m33*(t41*t43 + t41*t44 + t45)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t41*t45  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t46 = (0.5)*l12
        t47 = sphi1*t46
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t46 + t32*t47)  # inertial force on lower1 (N)
        t48 = aB1_y + g
        F_lower1_y = -m41*(-t33*t46 - t34*t46 + t48)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-t24*t46 - t47*t48)  # inertial moment on lower1 about its pivot (N m)
        t49 = (0.5)*l22
        t50 = sphi2*t49
        F_lower2_x = -m42*(aB2_x - cphi2*phidd2*t49 + t37*t50)  # inertial force on lower2 (N)
        t51 = aB2_y + g
        F_lower2_y = -m42*(-t38*t49 - t39*t49 + t51)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-t25*t49 - t50*t51)  # inertial moment on lower2 about its pivot (N m)
        t52 = (0.5)*l32
        t53 = sphi3*t52
        F_lower3_x = -m43*(aB3_x - cphi3*phidd3*t52 + t42*t53)  # inertial force on lower3 (N)
        t54 = aB3_y + g
        F_lower3_y = -m43*(-t43*t52 - t44*t52 + t54)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-t26*t52 - t53*t54)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        t55 = (0.5)*l0
        t56 = sa*t55
        t57 = ca*t55
        F_platform_x = -mN*(-alphadd*t57 + t18*t56 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t56 + g - t18*t57 - t20)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t56*(g + ydd) - t57*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t58 = on11*t21 + on12*t23
        t59 = on21*t21 + on22*t23
        t60 = on31*t21 + on32*t23
        t61 = t5*(M_lower1 + M_upper1)
        t62 = t6*(M_lower2 + M_upper2)
        t63 = t7*(M_lower3 + M_upper3)
        Q_x = F_link1_y*sb1*t9 + F_link2_y*sb2*t13 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t9 + F_slider2_y*sb2*t13 + F_upper1_y*t58 + F_upper2_y*t59 + F_upper3_y*t60 - M_link1*t12 - M_link2*t16 - t61*(cphi1 + sphi1*t58) - t62*(cphi2 + sphi2*t59) - t63*(cphi3 + sphi3*t60)  # generalized force on x (N)
        t64 = on11 + on12
        t65 = on21 + on22
        t66 = on31 + on32
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t64 - F_upper2_y*t65 - F_upper3_y*t66 - sphi1*t61*(1.0 - t64) - sphi2*t62*(1.0 - t65) - sphi3*t63*(1.0 - t66)  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x + F_lower2_x*rB2_y - F_lower2_y*rB2_x + F_lower3_x*rB3_y - F_lower3_y*rB3_x - M_platform - t61*(-cphi1*rB1_y + rB1_x*sphi1) - t62*(-cphi2*rB2_y + rB2_x*sphi2) - t63*(-cphi3*rB3_y + rB3_x*sphi3)  # generalized force on alpha (N m)
        # outputs
        out_Q[0, i] = Q_x
        out_Q[1, i] = Q_y
        out_Q[2, i] = Q_alpha


@njit(parallel=True, cache=True, error_model="numpy")
def mass_matrix(p, theta, out_M):
    """Mass matrix M(p) (3x3, row-major flat; kg, kg m, kg m^2): the pddot-linear part of Q (Eqs. 1-43 with pdot = 0, g = 0).

    Operations per sample of the emitted expressions: 214 additions, 345 multiplications, 7 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eq. 29
        t6 = 1.0/cb1
        t7 = t0*t6
        bdd1_m0 = t7  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t8 = sb1*t6
        qdd1_m0 = -t8  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t9 = 1.0/cb2
        t10 = t2*t9
        bdd2_m0 = t10  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t11 = sb2*t9
        qdd2_m0 = -t11  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = on11*qdd1_m0 + on12*qdd2_m0  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = on21*qdd1_m0 + on22*qdd2_m0  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = on31*qdd1_m0 + on32*qdd2_m0  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t12 = aE1_y_m0*sphi1
        phidd1_m0 = t3*(cphi1 - t12)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t13 = aE2_y_m0*sphi2
        phidd2_m0 = t4*(cphi2 - t13)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t14 = aE3_y_m0*sphi3
        phidd3_m0 = t5*(cphi3 - t14)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t15 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t15 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t16 = m21*t15
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t16  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t17 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t17 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t18 = m22*t17
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t18  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t19 = (0.5)*phidd1_m0
        t20 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t19*t20)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t21 = (0.5)*m31
        M_upper1_m0 = -I31*phidd1_m0 - l11*t12*t21  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t22 = (0.5)*phidd2_m0
        t23 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t22*t23)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = (0.5)*m32
        M_upper2_m0 = -I32*phidd2_m0 - l21*t13*t24  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t25 = (0.5)*phidd3_m0
        t26 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t25*t26)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t27 = (0.5)*m33
        M_upper3_m0 = -I33*phidd3_m0 - l31*t14*t27  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t28 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t19*t28 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t29 = l12*sphi1
        F_lower1_y_m0 = m41*t19*t29  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t22*t30 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t31 = l22*sphi2
        F_lower2_y_m0 = m42*t22*t31  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t32 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t25*t32 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = l32*sphi3
        F_lower3_y_m0 = m43*t25*t33  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t34 = -mN
        F_platform_x_m0 = t34  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = (0.5)*l0*mN
        t36 = ca*t35
        M_platform_m0 = t36  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t37 = on11*t8 + on12*t11
        t38 = on21*t8 + on22*t11
        t39 = on31*t8 + on32*t11
        t40 = cphi1 + sphi1*t37
        t41 = t3*(M_lower1_m0 + M_upper1_m0)
        t42 = cphi2 + sphi2*t38
        t43 = t4*(M_lower2_m0 + M_upper2_m0)
        t44 = cphi3 + sphi3*t39
        t45 = t5*(M_lower3_m0 + M_upper3_m0)
        Q_x_m0 = F_link1_y_m0*sb1*t6 + F_link2_y_m0*sb2*t9 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t6 + F_slider2_y_m0*sb2*t9 + F_upper1_y_m0*t37 + F_upper2_y_m0*t38 + F_upper3_y_m0*t39 - M_link1_m0*t7 - M_link2_m0*t10 - t40*t41 - t42*t43 - t44*t45  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t46 = on11 + on12
        t47 = on21 + on22
        t48 = on31 + on32
        t49 = 1.0 - t46
        t50 = 1.0 - t47
        t51 = 1.0 - t48
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t46 - F_upper2_y_m0*t47 - F_upper3_y_m0*t48 - sphi1*t41*t49 - sphi2*t43*t50 - sphi3*t45*t51  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t52 = -cphi1*rB1_y + rB1_x*sphi1
        t53 = -cphi2*rB2_y + rB2_x*sphi2
        t54 = -cphi3*rB3_y + rB3_x*sphi3
        Q_alpha_m0 = F_lower1_x_m0*rB1_y - F_lower1_y_m0*rB1_x + F_lower2_x_m0*rB2_y - F_lower2_y_m0*rB2_x + F_lower3_x_m0*rB3_y - F_lower3_y_m0*rB3_x - M_platform_m0 - t41*t52 - t43*t53 - t45*t54  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t46  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t47  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t48  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 30
        t55 = sphi1*t3
        phidd1_m1 = t55*(1.0 - aE1_y_m1)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t56 = sphi2*t4
        phidd2_m1 = t56*(1.0 - aE2_y_m1)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t57 = sphi3*t5
        phidd3_m1 = t57*(1.0 - aE3_y_m1)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t16  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t18  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t58 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t20*t58)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t20*t21  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t59 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t23*t59)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t23*t24  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t60 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t26*t60)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t26*t27  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t28  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t29*t58 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t30  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t31*t59 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t32  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t33*t60 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t34  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t61 = sa*t35
        M_platform_m1 = t61  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        t62 = M_lower1_m1 + M_upper1_m1
        t63 = t3*t62
        t64 = M_lower2_m1 + M_upper2_m1
        t65 = t4*t64
        t66 = M_lower3_m1 + M_upper3_m1
        t67 = t5*t66
        Q_x_m1 = F_link1_y_m1*sb1*t6 + F_link2_y_m1*sb2*t9 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 + F_slider1_y_m1*sb1*t6 + F_slider2_y_m1*sb2*t9 + F_upper1_y_m1*t37 + F_upper2_y_m1*t38 + F_upper3_y_m1*t39 - M_link1_m1*t7 - M_link2_m1*t10 - t40*t63 - t42*t65 - t44*t67  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t68 = t49*t55
        t69 = t50*t56
        t70 = t51*t57
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t46 - F_upper2_y_m1*t47 - F_upper3_y_m1*t48 - t62*t68 - t64*t69 - t66*t70  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*rB1_y - F_lower1_y_m1*rB1_x + F_lower2_x_m1*rB2_y - F_lower2_y_m1*rB2_x + F_lower3_x_m1*rB3_y - F_lower3_y_m1*rB3_x - M_platform_m1 - t52*t63 - t53*t65 - t54*t67  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -rB1_y  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = rB1_x  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -rB2_y  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = rB2_x  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -rB3_y  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = rB3_x  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        t71 = aB1_x_m2*cphi1
        t72 = aB1_y_m2*sphi1
        phidd1_m2 = t3*(t71 + t72)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t73 = aB2_x_m2*cphi2
        t74 = aB2_y_m2*sphi2
        phidd2_m2 = t4*(t73 + t74)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t75 = aB3_x_m2*cphi3
        t76 = aB3_y_m2*sphi3
        phidd3_m2 = t5*(t75 + t76)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t77 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t20*t77  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t78 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t23*t78  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t79 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -m33*t26*t79  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t28*t77)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t29*t77)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t80 = (0.5)*l12
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-t71*t80 - t72*t80)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t30*t78)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t31*t78)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t81 = (0.5)*l22
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-t73*t81 - t74*t81)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t32*t79)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t33*t79)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t82 = (0.5)*l32
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-t75*t82 - t76*t82)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t36  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t61  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        t83 = M_lower1_m2 + M_upper1_m2
        t84 = t3*t83
        t85 = M_lower2_m2 + M_upper2_m2
        t86 = t4*t85
        t87 = M_lower3_m2 + M_upper3_m2
        t88 = t5*t87
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t37 + F_upper2_y_m2*t38 + F_upper3_y_m2*t39 - t40*t84 - t42*t86 - t44*t88  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t46 - F_upper2_y_m2*t47 - F_upper3_y_m2*t48 - t68*t83 - t69*t85 - t70*t87  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*rB1_y - F_lower1_y_m2*rB1_x + F_lower2_x_m2*rB2_y - F_lower2_y_m2*rB2_x + F_lower3_x_m2*rB3_y - F_lower3_y_m2*rB3_x - M_platform_m2 - t52*t84 - t53*t86 - t54*t88  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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

    Operations per sample of the emitted expressions: 165 additions, 285 multiplications, 9 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eq. 9
        t8 = -xd
        vB1_x = -alphad*rB1_y - t8  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t8  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t8  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        # Eq. 10
        t9 = 1.0/cb1
        t10 = sb1*xd
        t11 = cb1*yd - t10
        qd1 = t11*t9  # slider 1 rate (m/s)
        # Eq. 11
        t12 = t0*t9
        bd1 = t12*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t13 = 1.0/cb2
        t14 = sb2*xd
        t15 = cb2*yd - t14
        qd2 = t13*t15  # slider 2 rate (m/s)
        # Eq. 11
        t16 = t13*t3
        bd2 = t16*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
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
        # Eq. 26
        t17 = (alphad*alphad)
        aB1_x_c = -rB1_x*t17  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -rB1_y*t17  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = -rB2_x*t17  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -rB2_y*t17  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB3_x_c = -rB3_x*t17  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB3_y_c = -rB3_y*t17  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t18 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t0*t10*t18  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(-t11*t18 + t9*yd) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t19 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t14*t19*t3  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t13*yd - t15*t19) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 31
        aE1_y_c = on11*qdd1_c + on12*qdd2_c  # acceleration of E_1 (m/s^2), at pddot = 0, g = 0
        aE2_y_c = on21*qdd1_c + on22*qdd2_c  # acceleration of E_2 (m/s^2), at pddot = 0, g = 0
        aE3_y_c = on31*qdd1_c + on32*qdd2_c  # acceleration of E_3 (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t20 = aB1_x_c*cphi1
        phidd1_c = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y_c - aE1_y_c) + t20)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t21 = aB2_x_c*cphi2
        phidd2_c = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y_c - aE2_y_c) + t21)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t22 = aB3_x_c*cphi3
        phidd3_c = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y_c - aE3_y_c) + t22)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t23 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t2 + bdd1_c*t23 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t23  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t24 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t4 + bdd2_c*t24 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t24  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t25 = (0.5)*l11
        t26 = (phid1*phid1)
        t27 = cphi1*t26
        t28 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(aE1_y_c + t25*t27 + t25*t28)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - aE1_y_c*m31*sphi1*t25  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t29 = (0.5)*l21
        t30 = (phid2*phid2)
        t31 = cphi2*t30
        t32 = phidd2_c*sphi2
        F_upper2_y_c = -m32*(aE2_y_c + t29*t31 + t29*t32)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - aE2_y_c*m32*sphi2*t29  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        t33 = (0.5)*l31
        t34 = (phid3*phid3)
        t35 = cphi3*t34
        t36 = phidd3_c*sphi3
        F_upper3_y_c = -m33*(aE3_y_c + t33*t35 + t33*t36)  # inertial force on upper3 (N), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c - aE3_y_c*m33*sphi3*t33  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t37 = (0.5)*l12
        t38 = sphi1*t37
        F_lower1_x_c = -m41*(aB1_x_c - cphi1*phidd1_c*t37 + t26*t38)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t27*t37 - t28*t37)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_y_c*t38 - t20*t37)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t39 = (0.5)*l22
        t40 = sphi2*t39
        F_lower2_x_c = -m42*(aB2_x_c - cphi2*phidd2_c*t39 + t30*t40)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t31*t39 - t32*t39)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_y_c*t40 - t21*t39)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t41 = (0.5)*l32
        t42 = sphi3*t41
        F_lower3_x_c = -m43*(aB3_x_c - cphi3*phidd3_c*t41 + t34*t42)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(aB3_y_c - t35*t41 - t36*t41)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB3_y_c*t42 - t22*t41)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t43 = (0.5)*l0*mN*t17
        F_platform_x_c = -sa*t43  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t43  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t44 = sb1*t9
        t45 = sb2*t13
        t46 = on11*t44 + on12*t45
        t47 = on21*t44 + on22*t45
        t48 = on31*t44 + on32*t45
        t49 = t5*(M_lower1_c + M_upper1_c)
        t50 = t6*(M_lower2_c + M_upper2_c)
        t51 = t7*(M_lower3_c + M_upper3_c)
        Q_x_c = F_link1_y_c*sb1*t9 + F_link2_y_c*sb2*t13 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_platform_x_c + F_slider1_y_c*sb1*t9 + F_slider2_y_c*sb2*t13 + F_upper1_y_c*t46 + F_upper2_y_c*t47 + F_upper3_y_c*t48 - M_link1_c*t12 - M_link2_c*t16 - t49*(cphi1 + sphi1*t46) - t50*(cphi2 + sphi2*t47) - t51*(cphi3 + sphi3*t48)  # generalized force on x (N), at pddot = 0, g = 0
        t52 = on11 + on12
        t53 = on21 + on22
        t54 = on31 + on32
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t52 - F_upper2_y_c*t53 - F_upper3_y_c*t54 - sphi1*t49*(1.0 - t52) - sphi2*t50*(1.0 - t53) - sphi3*t51*(1.0 - t54)  # generalized force on y (N), at pddot = 0, g = 0
        Q_alpha_c = F_lower1_x_c*rB1_y - F_lower1_y_c*rB1_x + F_lower2_x_c*rB2_y - F_lower2_y_c*rB2_x + F_lower3_x_c*rB3_y - F_lower3_y_c*rB3_x - t49*(-cphi1*rB1_y + rB1_x*sphi1) - t50*(-cphi2*rB2_y + rB2_x*sphi2) - t51*(-cphi3*rB3_y + rB3_x*sphi3)  # generalized force on alpha (N m), at pddot = 0, g = 0
        # outputs
        out_C[0, i] = Q_x_c
        out_C[1, i] = Q_y_c
        out_C[2, i] = Q_alpha_c


@njit(parallel=True, cache=True, error_model="numpy")
def gravity_forces(p, theta, out_G):
    """Gravity forces G(p) (N, N, N m): Q with pdot = pddot = 0 (Eqs. 1-43).

    Operations per sample of the emitted expressions: 87 additions, 127 multiplications, 7 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eqs. 32-33
        F_slider1_y_g = -g*m11  # inertial force on slider1 (N), at pdot = 0, pddot = 0
        F_slider2_y_g = -g*m12  # inertial force on slider2 (N), at pdot = 0, pddot = 0
        # Eqs. 34-35
        t6 = g*m21
        F_link1_y_g = -t6  # inertial force on link1 (N), at pdot = 0, pddot = 0
        M_link1_g = -0.5*L1*sb1*t6  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = 0
        t7 = g*m22
        F_link2_y_g = -t7  # inertial force on link2 (N), at pdot = 0, pddot = 0
        M_link2_g = -0.5*L2*sb2*t7  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 36-37
        t8 = g*m31
        F_upper1_y_g = -t8  # inertial force on upper1 (N), at pdot = 0, pddot = 0
        t9 = (0.5)*sphi1
        M_upper1_g = -l11*t8*t9  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = 0
        t10 = g*m32
        F_upper2_y_g = -t10  # inertial force on upper2 (N), at pdot = 0, pddot = 0
        t11 = (0.5)*sphi2
        M_upper2_g = -l21*t10*t11  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = 0
        t12 = g*m33
        F_upper3_y_g = -t12  # inertial force on upper3 (N), at pdot = 0, pddot = 0
        t13 = (0.5)*sphi3
        M_upper3_g = -l31*t12*t13  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t14 = g*m41
        F_lower1_y_g = -t14  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t14*t9  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        t15 = g*m42
        F_lower2_y_g = -t15  # inertial force on lower2 (N), at pdot = 0, pddot = 0
        M_lower2_g = l22*t11*t15  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = 0
        t16 = g*m43
        F_lower3_y_g = -t16  # inertial force on lower3 (N), at pdot = 0, pddot = 0
        M_lower3_g = l32*t13*t16  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 40-41
        t17 = g*mN
        F_platform_y_g = -t17  # inertial force on platform (N), at pdot = 0, pddot = 0
        M_platform_g = (0.5)*l0*sa*t17  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = 0
        # Eq. 43
        t18 = 1.0/cb1
        t19 = sb1*t18
        t20 = 1.0/cb2
        t21 = sb2*t20
        t22 = on11*t19 + on12*t21
        t23 = on21*t19 + on22*t21
        t24 = on31*t19 + on32*t21
        t25 = t3*(M_lower1_g + M_upper1_g)
        t26 = t4*(M_lower2_g + M_upper2_g)
        t27 = t5*(M_lower3_g + M_upper3_g)
        Q_x_g = F_link1_y_g*t19 + F_link2_y_g*t21 + F_slider1_y_g*t19 + F_slider2_y_g*t21 + F_upper1_y_g*t22 + F_upper2_y_g*t23 + F_upper3_y_g*t24 - M_link1_g*t0*t18 - M_link2_g*t2*t20 - t25*(cphi1 + sphi1*t22) - t26*(cphi2 + sphi2*t23) - t27*(cphi3 + sphi3*t24)  # generalized force on x (N), at pdot = 0, pddot = 0
        t28 = on11 + on12
        t29 = on21 + on22
        t30 = on31 + on32
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t28 - F_upper2_y_g*t29 - F_upper3_y_g*t30 - sphi1*t25*(1.0 - t28) - sphi2*t26*(1.0 - t29) - sphi3*t27*(1.0 - t30)  # generalized force on y (N), at pdot = 0, pddot = 0
        Q_alpha_g = -F_lower1_y_g*rB1_x - F_lower2_y_g*rB2_x - F_lower3_y_g*rB3_x - M_platform_g - t25*(-cphi1*rB1_y + rB1_x*sphi1) - t26*(-cphi2*rB2_y + rB2_x*sphi2) - t27*(-cphi3*rB3_y + rB3_x*sphi3)  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
