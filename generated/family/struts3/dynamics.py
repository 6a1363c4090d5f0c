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
        t0 = b1x*ca
        t1 = b1y*sa
        t2 = t0 - t1
        B1_x = t2 + x  # position of strut 1's platform joint B_1 (m)
        t3 = b1x*sa
        t4 = b1y*ca
        t5 = t3 + t4
        B1_y = t5 + y  # position of strut 1's platform joint B_1 (m)
        t6 = b2x*ca
        t7 = b2y*sa
        t8 = t6 - t7
        B2_x = t8 + x  # position of strut 2's platform joint B_2 (m)
        t9 = b2x*sa
        t10 = b2y*ca
        t11 = t10 + t9
        B2_y = t11 + y  # position of strut 2's platform joint B_2 (m)
        t12 = b3x*ca
        t13 = b3y*sa
        t14 = t12 - t13
        B3_x = t14 + x  # position of strut 3's platform joint B_3 (m)
        t15 = b3x*sa
        t16 = b3y*ca
        t17 = t15 + t16
        B3_y = t17 + y  # position of strut 3's platform joint B_3 (m)
        # Eq. 2
        t18 = 1.0/L1
        t19 = (0.5)*d
        sb1 = t18*(t19 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t20 = L1*cb1
        q1 = t20 + y  # slider 1 position (m)
        # Eq. 2
        t21 = 1.0/L2
        sb2 = t21*(-t19 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t22 = L2*cb2
        q2 = t22 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t19 + on12*t19  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t19 + on22*t19  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t19 + on32*t19  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t23 = 1.0/l1
        sphi1 = -BE1_x*t23  # sin(phi_1)
        cphi1 = BE1_y*t23  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t24 = 1.0/l2
        sphi2 = -BE2_x*t24  # sin(phi_2)
        cphi2 = BE2_y*t24  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t25 = 1.0/l3
        sphi3 = -BE3_x*t25  # sin(phi_3)
        cphi3 = BE3_y*t25  # cos(phi_3)
        # Eq. 9
        t26 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t26  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t26  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t26  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        # Eq. 10
        t27 = 1.0/cb1
        t28 = sb1*xd
        t29 = cb1*yd - t28
        qd1 = t27*t29  # slider 1 rate (m/s)
        # Eq. 11
        t30 = t18*t27
        bd1 = t30*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t31 = 1.0/cb2
        t32 = sb2*xd
        t33 = cb2*yd - t32
        qd2 = t31*t33  # slider 2 rate (m/s)
        # Eq. 11
        t34 = t21*t31
        bd2 = t34*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        # Eq. 12
        t35 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t35  # strut 1 stretch rate (m/s)
        # Eq. 13
        t36 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t23*t36  # d phi_1/dt (rad/s)
        # Eq. 12
        t37 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t37  # strut 2 stretch rate (m/s)
        # Eq. 13
        t38 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t24*t38  # d phi_2/dt (rad/s)
        # Eq. 12
        t39 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t39  # strut 3 stretch rate (m/s)
        # Eq. 13
        t40 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t25*t40  # d phi_3/dt (rad/s)
        # Eq. 26
        t41 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t41 + t1*t41 + xdd  # acceleration of B1 (m/s^2)
        t42 = -ydd
        aB1_y = alphadd*t2 - t3*t41 - t4*t41 - t42  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t41*t6 + t41*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t41 - t41*t9 - t42  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t41 + t13*t41 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t41 - t16*t41 - t42  # acceleration of B3 (m/s^2)
        # Eq. 29
        t43 = 1.0/(cb1*cb1)
        bdd1 = bd1*t18*t28*t43 + t30*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t44 = sb1*t27
        qdd1 = -bd1*sb1*(t27*yd - t29*t43) - bd1*xd - t42 - t44*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t45 = 1.0/(cb2*cb2)
        bdd2 = bd2*t21*t32*t45 + t34*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t46 = sb2*t31
        qdd2 = -bd2*sb2*(t31*yd - t33*t45) - bd2*xd - t42 - t46*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t47 = cphi1*t23
        t48 = sphi1*t23
        t49 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t47 + aB1_y*t48 - phid1*t23*t35 + phid1*t47*(vB1_y - vE1_y) - t48*t49 - ld1*t36/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t50 = cphi2*t24
        t51 = sphi2*t24
        t52 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t50 + aB2_y*t51 - phid2*t24*t37 + phid2*t50*(vB2_y - vE2_y) - t51*t52 - ld2*t38/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t53 = cphi3*t25
        t54 = sphi3*t25
        t55 = on31*qdd1 + on32*qdd2
        phidd3 = aB3_x*t53 + aB3_y*t54 - phid3*t25*t39 + phid3*t53*(vB3_y - vE3_y) - t54*t55 - ld3*t40/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t49  # acceleration of E_1 (m/s^2)
        aE2_y = t52  # acceleration of E_2 (m/s^2)
        aE3_y = t55  # acceleration of E_3 (m/s^2)
        # Eqs. 32-33
        t56 = g + qdd1
        F_slider1_y = -m11*t56  # inertial force on slider1 (N)
        t57 = g + qdd2
        F_slider2_y = -m12*t57  # inertial force on slider2 (N)
        # Eqs. 34-35
        t58 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t20 + bdd1*t58 + t56)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t56*t58  # inertial moment on link1 about its pivot (N m)
        t59 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t22 + bdd2*t59 + t57)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t57*t59  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t60 = (0.5)*l11
        t61 = (phid1*phid1)
        t62 = cphi1*t61
        t63 = phidd1*sphi1
        t64 = aE1_y + g
        F_upper1_y = -m31*(t60*t62 + t60*t63 + t64)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t60*t64  # inertial moment on upper1 about its pivot (N m)
        t65 = (0.5)*l21
        t66 = (phid2*phid2)
        t67 = cphi2*t66
        t68 = phidd2*sphi2
        t69 = aE2_y + g
        F_upper2_y = -m32*(t65*t67 + t65*t68 + t69)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t65*t69  # inertial moment on upper2 about its pivot (N m)
        t70 = (0.5)*l31
        t71 = (phid3*phid3)
        t72 = cphi3*t71
        t73 = phidd3*sphi3
        t74 = aE3_y + g
        F_upper3_y = -m33*(t70*t72 + t70*t73 + t74)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t70*t74  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t75 = (0.5)*l12
        t76 = sphi1*t75
        t77 = cphi1*t75
        F_lower1_x = -m41*(aB1_x - phidd1*t77 + t61*t76)  # inertial force on lower1 (N)
        t78 = aB1_y + g
        F_lower1_y = -m41*(-t62*t75 - t63*t75 + t78)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t77 - t76*t78)  # inertial moment on lower1 about its pivot (N m)
        t79 = (0.5)*l22
        t80 = sphi2*t79
        t81 = cphi2*t79
        F_lower2_x = -m42*(aB2_x - phidd2*t81 + t66*t80)  # inertial force on lower2 (N)
        t82 = aB2_y + g
        F_lower2_y = -m42*(-t67*t79 - t68*t79 + t82)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t81 - t80*t82)  # inertial moment on lower2 about its pivot (N m)
        t83 = (0.5)*l32
        t84 = sphi3*t83
        t85 = cphi3*t83
        F_lower3_x = -m43*(aB3_x - phidd3*t85 + t71*t84)  # inertial force on lower3 (N)
        t86 = aB3_y + g
        F_lower3_y = -m43*(-t72*t83 - t73*t83 + t86)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t85 - t84*t86)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        t87 = (0.5)*l0
        t88 = sa*t87
        t89 = ca*t87
        F_platform_x = -mN*(-alphadd*t89 + t41*t88 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t88 + g - t41*t89 - t42)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t88*(g + ydd) - t89*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t90 = on11*t44 + on12*t46
        t91 = on21*t44 + on22*t46
        t92 = on31*t44 + on32*t46
        t93 = t23*(cphi1 + sphi1*t90)
        t94 = t24*(cphi2 + sphi2*t91)
        t95 = t25*(cphi3 + sphi3*t92)
        Q_x = F_link1_y*sb1*t27 + F_link2_y*sb2*t31 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t27 + F_slider2_y*sb2*t31 + F_upper1_y*t90 + F_upper2_y*t91 + F_upper3_y*t92 - M_link1*t30 - M_link2*t34 - M_lower1*t93 - M_lower2*t94 - M_lower3*t95 - M_upper1*t93 - M_upper2*t94 - M_upper3*t95  # generalized force on x (N)
        t96 = on11 + on12
        t97 = on21 + on22
        t98 = on31 + on32
        t99 = t48*(1.0 - t96)
        t100 = t51*(1.0 - t97)
        t101 = t54*(1.0 - t98)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t96 - F_upper2_y*t97 - F_upper3_y*t98 - M_lower1*t99 - M_lower2*t100 - M_lower3*t101 - M_upper1*t99 - M_upper2*t100 - M_upper3*t101  # generalized force on y (N)
        t102 = t23*(-cphi1*t5 + sphi1*t2)
        t103 = t24*(-cphi2*t11 + sphi2*t8)
        t104 = t25*(-cphi3*t17 + sphi3*t14)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 - M_lower1*t102 - M_lower2*t103 - M_lower3*t104 - M_platform - M_upper1*t102 - M_upper2*t103 - M_upper3*t104  # generalized force on alpha (N m)
        # outputs
        out_Q[0, i] = Q_x
        out_Q[1, i] = Q_y
        out_Q[2, i] = Q_alpha


@njit(parallel=True, cache=True, error_model="numpy")
def mass_matrix(p, theta, out_M):
    """Mass matrix M(p) (3x3, row-major flat; kg, kg m, kg m^2): the pddot-linear part of Q (Eqs. 1-43 with pdot = 0, g = 0).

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
        t0 = b1x*ca - b1y*sa
        B1_x = t0 + x  # position of strut 1's platform joint B_1 (m)
        t1 = b1x*sa + b1y*ca
        B1_y = t1 + y  # position of strut 1's platform joint B_1 (m)
        t2 = b2x*ca - b2y*sa
        B2_x = t2 + x  # position of strut 2's platform joint B_2 (m)
        t3 = b2x*sa + b2y*ca
        B2_y = t3 + y  # position of strut 2's platform joint B_2 (m)
        t4 = b3x*ca - b3y*sa
        B3_x = t4 + x  # position of strut 3's platform joint B_3 (m)
        t5 = b3x*sa + b3y*ca
        B3_y = t5 + y  # position of strut 3's platform joint B_3 (m)
        # Eq. 2
        t6 = 1.0/L1
        t7 = (0.5)*d
        sb1 = t6*(t7 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t8 = 1.0/L2
        sb2 = t8*(-t7 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t7 + on12*t7  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t7 + on22*t7  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t7 + on32*t7  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t11 = 1.0/l3
        sphi3 = -BE3_x*t11  # sin(phi_3)
        cphi3 = BE3_y*t11  # cos(phi_3)
        # Eq. 29
        t12 = 1.0/cb1
        t13 = t12*t6
        bdd1_m0 = t13  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t14 = sb1*t12
        qdd1_m0 = -t14  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t15 = 1.0/cb2
        t16 = t15*t8
        bdd2_m0 = t16  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t17 = sb2*t15
        qdd2_m0 = -t17  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t18 = cphi1*t9
        t19 = on11*qdd1_m0 + on12*qdd2_m0
        t20 = sphi1*t9
        phidd1_m0 = t18 - t19*t20  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t21 = cphi2*t10
        t22 = on21*qdd1_m0 + on22*qdd2_m0
        t23 = sphi2*t10
        phidd2_m0 = t21 - t22*t23  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = cphi3*t11
        t25 = on31*qdd1_m0 + on32*qdd2_m0
        t26 = sphi3*t11
        phidd3_m0 = t24 - t25*t26  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t19  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t22  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = t25  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t27 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t27 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t28 = m21*t27
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t28  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t29 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t29 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = m22*t29
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t30  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t31 = (0.5)*phidd1_m0
        t32 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t31*t32)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = m31*t32
        t34 = (0.5)*t33
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t34  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = (0.5)*phidd2_m0
        t36 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t35*t36)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t37 = m32*t36
        t38 = (0.5)*t37
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t38  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = (0.5)*phidd3_m0
        t40 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t39*t40)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t41 = m33*t40
        t42 = (0.5)*t41
        M_upper3_m0 = -I33*phidd3_m0 - aE3_y_m0*t42  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t43 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t31*t43 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t44 = l12*sphi1
        F_lower1_y_m0 = m41*t31*t44  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t45 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t35*t45 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t46 = l22*sphi2
        F_lower2_y_m0 = m42*t35*t46  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t47 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t39*t47 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t48 = l32*sphi3
        F_lower3_y_m0 = m43*t39*t48  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t49 = -mN
        F_platform_x_m0 = t49  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t50 = (0.5)*l0*mN
        t51 = ca*t50
        M_platform_m0 = t51  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t52 = on11*t14 + on12*t17
        t53 = on21*t14 + on22*t17
        t54 = on31*t14 + on32*t17
        t55 = t9*(cphi1 + sphi1*t52)
        t56 = t10*(cphi2 + sphi2*t53)
        t57 = t11*(cphi3 + sphi3*t54)
        Q_x_m0 = F_link1_y_m0*sb1*t12 + F_link2_y_m0*sb2*t15 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t12 + F_slider2_y_m0*sb2*t15 + F_upper1_y_m0*t52 + F_upper2_y_m0*t53 + F_upper3_y_m0*t54 - M_link1_m0*t13 - M_link2_m0*t16 - M_lower1_m0*t55 - M_lower2_m0*t56 - M_lower3_m0*t57 - M_upper1_m0*t55 - M_upper2_m0*t56 - M_upper3_m0*t57  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t58 = on11 + on12
        t59 = on21 + on22
        t60 = on31 + on32
        t61 = t20*(1.0 - t58)
        t62 = t23*(1.0 - t59)
        t63 = t26*(1.0 - t60)
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t58 - F_upper2_y_m0*t59 - F_upper3_y_m0*t60 - M_lower1_m0*t61 - M_lower2_m0*t62 - M_lower3_m0*t63 - M_upper1_m0*t61 - M_upper2_m0*t62 - M_upper3_m0*t63  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t64 = t9*(-cphi1*t1 + sphi1*t0)
        t65 = t10*(-cphi2*t3 + sphi2*t2)
        t66 = t11*(-cphi3*t5 + sphi3*t4)
        Q_alpha_m0 = F_lower1_x_m0*t1 - F_lower1_y_m0*t0 + F_lower2_x_m0*t3 - F_lower2_y_m0*t2 + F_lower3_x_m0*t5 - F_lower3_y_m0*t4 - M_lower1_m0*t64 - M_lower2_m0*t65 - M_lower3_m0*t66 - M_platform_m0 - M_upper1_m0*t64 - M_upper2_m0*t65 - M_upper3_m0*t66  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t9 - t20*t58  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t10 - t23*t59  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = sphi3*t11 - t26*t60  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t58  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t59  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t60  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t28  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t30  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t67 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t32*t67)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t34  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t68 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t36*t68)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t38  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t69 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t40*t69)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t42  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t43  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t44*t67 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t45  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t46*t68 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t47  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t48*t69 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t49  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t70 = sa*t50
        M_platform_m1 = t70  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t12 + F_link2_y_m1*sb2*t15 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 + F_slider1_y_m1*sb1*t12 + F_slider2_y_m1*sb2*t15 + F_upper1_y_m1*t52 + F_upper2_y_m1*t53 + F_upper3_y_m1*t54 - M_link1_m1*t13 - M_link2_m1*t16 - M_lower1_m1*t55 - M_lower2_m1*t56 - M_lower3_m1*t57 - M_upper1_m1*t55 - M_upper2_m1*t56 - M_upper3_m1*t57  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t58 - F_upper2_y_m1*t59 - F_upper3_y_m1*t60 - M_lower1_m1*t61 - M_lower2_m1*t62 - M_lower3_m1*t63 - M_upper1_m1*t61 - M_upper2_m1*t62 - M_upper3_m1*t63  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t1 - F_lower1_y_m1*t0 + F_lower2_x_m1*t3 - F_lower2_y_m1*t2 + F_lower3_x_m1*t5 - F_lower3_y_m1*t4 - M_lower1_m1*t64 - M_lower2_m1*t65 - M_lower3_m1*t66 - M_platform_m1 - M_upper1_m1*t64 - M_upper2_m1*t65 - M_upper3_m1*t66  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t1  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t0  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t3  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t2  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -t5  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = t4  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t18 + aB1_y_m2*t20  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t21 + aB2_y_m2*t23  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*t24 + aB3_y_m2*t26  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t71 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -t33*t71  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t72 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -t37*t72  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t73 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -t41*t73  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t43*t71)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t44*t71)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-0.5*aB1_x_m2*t43 - 0.5*aB1_y_m2*t44)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t45*t72)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t46*t72)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-0.5*aB2_x_m2*t45 - 0.5*aB2_y_m2*t46)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t47*t73)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t48*t73)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-0.5*aB3_x_m2*t47 - 0.5*aB3_y_m2*t48)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t51  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t70  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t52 + F_upper2_y_m2*t53 + F_upper3_y_m2*t54 - M_lower1_m2*t55 - M_lower2_m2*t56 - M_lower3_m2*t57 - M_upper1_m2*t55 - M_upper2_m2*t56 - M_upper3_m2*t57  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t58 - F_upper2_y_m2*t59 - F_upper3_y_m2*t60 - M_lower1_m2*t61 - M_lower2_m2*t62 - M_lower3_m2*t63 - M_upper1_m2*t61 - M_upper2_m2*t62 - M_upper3_m2*t63  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t1 - F_lower1_y_m2*t0 + F_lower2_x_m2*t3 - F_lower2_y_m2*t2 + F_lower3_x_m2*t5 - F_lower3_y_m2*t4 - M_lower1_m2*t64 - M_lower2_m2*t65 - M_lower3_m2*t66 - M_platform_m2 - M_upper1_m2*t64 - M_upper2_m2*t65 - M_upper3_m2*t66  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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
        t0 = b1x*ca
        t1 = b1y*sa
        t2 = t0 - t1
        B1_x = t2 + x  # position of strut 1's platform joint B_1 (m)
        t3 = b1x*sa
        t4 = b1y*ca
        t5 = t3 + t4
        B1_y = t5 + y  # position of strut 1's platform joint B_1 (m)
        t6 = b2x*ca
        t7 = b2y*sa
        t8 = t6 - t7
        B2_x = t8 + x  # position of strut 2's platform joint B_2 (m)
        t9 = b2x*sa
        t10 = b2y*ca
        t11 = t10 + t9
        B2_y = t11 + y  # position of strut 2's platform joint B_2 (m)
        t12 = b3x*ca
        t13 = b3y*sa
        t14 = t12 - t13
        B3_x = t14 + x  # position of strut 3's platform joint B_3 (m)
        t15 = b3x*sa
        t16 = b3y*ca
        t17 = t15 + t16
        B3_y = t17 + y  # position of strut 3's platform joint B_3 (m)
        # Eq. 2
        t18 = 1.0/L1
        t19 = (0.5)*d
        sb1 = t18*(t19 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t20 = L1*cb1
        q1 = t20 + y  # slider 1 position (m)
        # Eq. 2
        t21 = 1.0/L2
        sb2 = t21*(-t19 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t22 = L2*cb2
        q2 = t22 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t19 + on12*t19  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t19 + on22*t19  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t19 + on32*t19  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t23 = 1.0/l1
        sphi1 = -BE1_x*t23  # sin(phi_1)
        cphi1 = BE1_y*t23  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t24 = 1.0/l2
        sphi2 = -BE2_x*t24  # sin(phi_2)
        cphi2 = BE2_y*t24  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t25 = 1.0/l3
        sphi3 = -BE3_x*t25  # sin(phi_3)
        cphi3 = BE3_y*t25  # cos(phi_3)
        # Eq. 9
        t26 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t26  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t26  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t26  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        # Eq. 10
        t27 = 1.0/cb1
        t28 = sb1*xd
        t29 = cb1*yd - t28
        qd1 = t27*t29  # slider 1 rate (m/s)
        # Eq. 11
        t30 = t18*t27
        bd1 = t30*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t31 = 1.0/cb2
        t32 = sb2*xd
        t33 = cb2*yd - t32
        qd2 = t31*t33  # slider 2 rate (m/s)
        # Eq. 11
        t34 = t21*t31
        bd2 = t34*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        # Eq. 12
        t35 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t35  # strut 1 stretch rate (m/s)
        # Eq. 13
        t36 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t23*t36  # d phi_1/dt (rad/s)
        # Eq. 12
        t37 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t37  # strut 2 stretch rate (m/s)
        # Eq. 13
        t38 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t24*t38  # d phi_2/dt (rad/s)
        # Eq. 12
        t39 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t39  # strut 3 stretch rate (m/s)
        # Eq. 13
        t40 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t25*t40  # d phi_3/dt (rad/s)
        # Eq. 26
        t41 = (alphad*alphad)
        aB1_x_c = b1y*sa*t41 - t0*t41  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -t3*t41 - t4*t41  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = b2y*sa*t41 - t41*t6  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -t10*t41 - t41*t9  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB3_x_c = b3y*sa*t41 - t12*t41  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB3_y_c = -t15*t41 - t16*t41  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t42 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t18*t28*t42  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t27*yd - t29*t42) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t43 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t21*t32*t43  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t31*yd - t33*t43) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t44 = cphi1*t23
        t45 = sphi1*t23
        t46 = on11*qdd1_c + on12*qdd2_c
        phidd1_c = aB1_x_c*t44 + aB1_y_c*t45 - phid1*t23*t35 + phid1*t44*(vB1_y - vE1_y) - t45*t46 - ld1*t36/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t47 = cphi2*t24
        t48 = sphi2*t24
        t49 = on21*qdd1_c + on22*qdd2_c
        phidd2_c = aB2_x_c*t47 + aB2_y_c*t48 - phid2*t24*t37 + phid2*t47*(vB2_y - vE2_y) - t48*t49 - ld2*t38/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t50 = cphi3*t25
        t51 = sphi3*t25
        t52 = on31*qdd1_c + on32*qdd2_c
        phidd3_c = aB3_x_c*t50 + aB3_y_c*t51 - phid3*t25*t39 + phid3*t50*(vB3_y - vE3_y) - t51*t52 - ld3*t40/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 31
        aE1_y_c = t46  # acceleration of E_1 (m/s^2), at pddot = 0, g = 0
        aE2_y_c = t49  # acceleration of E_2 (m/s^2), at pddot = 0, g = 0
        aE3_y_c = t52  # acceleration of E_3 (m/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t53 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t20 + bdd1_c*t53 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t53  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t54 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t22 + bdd2_c*t54 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t54  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t55 = (0.5)*l11
        t56 = (phid1*phid1)
        t57 = cphi1*t56
        t58 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(aE1_y_c + t55*t57 + t55*t58)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - aE1_y_c*m31*sphi1*t55  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t59 = (0.5)*l21
        t60 = (phid2*phid2)
        t61 = cphi2*t60
        t62 = phidd2_c*sphi2
        F_upper2_y_c = -m32*(aE2_y_c + t59*t61 + t59*t62)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - aE2_y_c*m32*sphi2*t59  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        t63 = (0.5)*l31
        t64 = (phid3*phid3)
        t65 = cphi3*t64
        t66 = phidd3_c*sphi3
        F_upper3_y_c = -m33*(aE3_y_c + t63*t65 + t63*t66)  # inertial force on upper3 (N), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c - aE3_y_c*m33*sphi3*t63  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t67 = (0.5)*l12
        t68 = sphi1*t67
        t69 = cphi1*t67
        F_lower1_x_c = -m41*(aB1_x_c - phidd1_c*t69 + t56*t68)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t57*t67 - t58*t67)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_x_c*t69 - aB1_y_c*t68)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t70 = (0.5)*l22
        t71 = sphi2*t70
        t72 = cphi2*t70
        F_lower2_x_c = -m42*(aB2_x_c - phidd2_c*t72 + t60*t71)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t61*t70 - t62*t70)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_x_c*t72 - aB2_y_c*t71)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t73 = (0.5)*l32
        t74 = sphi3*t73
        t75 = cphi3*t73
        F_lower3_x_c = -m43*(aB3_x_c - phidd3_c*t75 + t64*t74)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(aB3_y_c - t65*t73 - t66*t73)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB3_x_c*t75 - aB3_y_c*t74)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t76 = (0.5)*l0*mN*t41
        F_platform_x_c = -sa*t76  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t76  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t77 = sb1*t27
        t78 = sb2*t31
        t79 = on11*t77 + on12*t78
        t80 = on21*t77 + on22*t78
        t81 = on31*t77 + on32*t78
        t82 = t23*(cphi1 + sphi1*t79)
        t83 = t24*(cphi2 + sphi2*t80)
        t84 = t25*(cphi3 + sphi3*t81)
        Q_x_c = F_link1_y_c*sb1*t27 + F_link2_y_c*sb2*t31 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_platform_x_c + F_slider1_y_c*sb1*t27 + F_slider2_y_c*sb2*t31 + F_upper1_y_c*t79 + F_upper2_y_c*t80 + F_upper3_y_c*t81 - M_link1_c*t30 - M_link2_c*t34 - M_lower1_c*t82 - M_lower2_c*t83 - M_lower3_c*t84 - M_upper1_c*t82 - M_upper2_c*t83 - M_upper3_c*t84  # generalized force on x (N), at pddot = 0, g = 0
        t85 = on11 + on12
        t86 = on21 + on22
        t87 = on31 + on32
        t88 = t45*(1.0 - t85)
        t89 = t48*(1.0 - t86)
        t90 = t51*(1.0 - t87)
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t85 - F_upper2_y_c*t86 - F_upper3_y_c*t87 - M_lower1_c*t88 - M_lower2_c*t89 - M_lower3_c*t90 - M_upper1_c*t88 - M_upper2_c*t89 - M_upper3_c*t90  # generalized force on y (N), at pddot = 0, g = 0
        t91 = t23*(-cphi1*t5 + sphi1*t2)
        t92 = t24*(-cphi2*t11 + sphi2*t8)
        t93 = t25*(-cphi3*t17 + sphi3*t14)
        Q_alpha_c = F_lower1_x_c*t5 - F_lower1_y_c*t2 + F_lower2_x_c*t11 - F_lower2_y_c*t8 + F_lower3_x_c*t17 - F_lower3_y_c*t14 - M_lower1_c*t91 - M_lower2_c*t92 - M_lower3_c*t93 - M_upper1_c*t91 - M_upper2_c*t92 - M_upper3_c*t93  # generalized force on alpha (N m), at pddot = 0, g = 0
        # outputs
        out_C[0, i] = Q_x_c
        out_C[1, i] = Q_y_c
        out_C[2, i] = Q_alpha_c


@njit(parallel=True, cache=True, error_model="numpy")
def gravity_forces(p, theta, out_G):
    """Gravity forces G(p) (N, N, N m): Q with pdot = pddot = 0 (Eqs. 1-43).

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
        t0 = b1x*ca - b1y*sa
        B1_x = t0 + x  # position of strut 1's platform joint B_1 (m)
        t1 = b1x*sa + b1y*ca
        B1_y = t1 + y  # position of strut 1's platform joint B_1 (m)
        t2 = b2x*ca - b2y*sa
        B2_x = t2 + x  # position of strut 2's platform joint B_2 (m)
        t3 = b2x*sa + b2y*ca
        B2_y = t3 + y  # position of strut 2's platform joint B_2 (m)
        t4 = b3x*ca - b3y*sa
        B3_x = t4 + x  # position of strut 3's platform joint B_3 (m)
        t5 = b3x*sa + b3y*ca
        B3_y = t5 + y  # position of strut 3's platform joint B_3 (m)
        # Eq. 2
        t6 = 1.0/L1
        t7 = (0.5)*d
        sb1 = t6*(t7 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t8 = 1.0/L2
        sb2 = t8*(-t7 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t7 + on12*t7  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t7 + on22*t7  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t7 + on32*t7  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t11 = 1.0/l3
        sphi3 = -BE3_x*t11  # sin(phi_3)
        cphi3 = BE3_y*t11  # cos(phi_3)
        # Eqs. 32-33
        F_slider1_y_g = -g*m11  # inertial force on slider1 (N), at pdot = 0, pddot = 0
        F_slider2_y_g = -g*m12  # inertial force on slider2 (N), at pdot = 0, pddot = 0
        # Eqs. 34-35
        t12 = g*m21
        F_link1_y_g = -t12  # inertial force on link1 (N), at pdot = 0, pddot = 0
        M_link1_g = -0.5*L1*sb1*t12  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = 0
        t13 = g*m22
        F_link2_y_g = -t13  # inertial force on link2 (N), at pdot = 0, pddot = 0
        M_link2_g = -0.5*L2*sb2*t13  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 36-37
        t14 = g*m31
        F_upper1_y_g = -t14  # inertial force on upper1 (N), at pdot = 0, pddot = 0
        t15 = (0.5)*sphi1
        M_upper1_g = -l11*t14*t15  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = 0
        t16 = g*m32
        F_upper2_y_g = -t16  # inertial force on upper2 (N), at pdot = 0, pddot = 0
        t17 = (0.5)*sphi2
        M_upper2_g = -l21*t16*t17  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = 0
        t18 = g*m33
        F_upper3_y_g = -t18  # inertial force on upper3 (N), at pdot = 0, pddot = 0
        t19 = (0.5)*sphi3
        M_upper3_g = -l31*t18*t19  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t20 = g*m41
        F_lower1_y_g = -t20  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t15*t20  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        t21 = g*m42
        F_lower2_y_g = -t21  # inertial force on lower2 (N), at pdot = 0, pddot = 0
        M_lower2_g = l22*t17*t21  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = 0
        t22 = g*m43
        F_lower3_y_g = -t22  # inertial force on lower3 (N), at pdot = 0, pddot = 0
        M_lower3_g = l32*t19*t22  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 40-41
        t23 = g*mN
        F_platform_y_g = -t23  # inertial force on platform (N), at pdot = 0, pddot = 0
        M_platform_g = (0.5)*l0*sa*t23  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = 0
        # Eq. 43
        t24 = 1.0/cb1
        t26 = 1.0/cb2
        t25 = sb1*t24
        t27 = sb2*t26
        t28 = on11*t25 + on12*t27
        t29 = on21*t25 + on22*t27
        t30 = on31*t25 + on32*t27
        t31 = t9*(cphi1 + sphi1*t28)
        t32 = t10*(cphi2 + sphi2*t29)
        t33 = t11*(cphi3 + sphi3*t30)
        Q_x_g = F_link1_y_g*sb1*t24 + F_link2_y_g*sb2*t26 + F_slider1_y_g*sb1*t24 + F_slider2_y_g*sb2*t26 + F_upper1_y_g*t28 + F_upper2_y_g*t29 + F_upper3_y_g*t30 - M_link1_g*t24*t6 - M_link2_g*t26*t8 - M_lower1_g*t31 - M_lower2_g*t32 - M_lower3_g*t33 - M_upper1_g*t31 - M_upper2_g*t32 - M_upper3_g*t33  # generalized force on x (N), at pdot = 0, pddot = 0
        t34 = on11 + on12
        t35 = on21 + on22
        t36 = on31 + on32
        t37 = sphi1*t9*(1.0 - t34)
        t38 = sphi2*t10*(1.0 - t35)
        t39 = sphi3*t11*(1.0 - t36)
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t34 - F_upper2_y_g*t35 - F_upper3_y_g*t36 - M_lower1_g*t37 - M_lower2_g*t38 - M_lower3_g*t39 - M_upper1_g*t37 - M_upper2_g*t38 - M_upper3_g*t39  # generalized force on y (N), at pdot = 0, pddot = 0
        t40 = t9*(-cphi1*t1 + sphi1*t0)
        t41 = t10*(-cphi2*t3 + sphi2*t2)
        t42 = t11*(-cphi3*t5 + sphi3*t4)
        Q_alpha_g = -F_lower1_y_g*t0 - F_lower2_y_g*t2 - F_lower3_y_g*t4 - M_lower1_g*t40 - M_lower2_g*t41 - M_lower3_g*t42 - M_platform_g - M_upper1_g*t40 - M_upper2_g*t41 - M_upper3_g*t42  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
