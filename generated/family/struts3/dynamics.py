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
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t19  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t23 = 1.0/l1
        sphi1 = -BE1_x*t23  # sin(phi_1)
        cphi1 = BE1_y*t23  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t19  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t24 = 1.0/l2
        sphi2 = -BE2_x*t24  # sin(phi_2)
        cphi2 = BE2_y*t24  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t19  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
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
        # Eq. 12
        t35 = sphi1*vB1_x
        t36 = on11*qd1
        t37 = on12*qd2
        ld1 = cphi1*t36 + cphi1*t37 - cphi1*vB1_y + t35  # strut 1 stretch rate (m/s)
        # Eq. 13
        t38 = cphi1*vB1_x - sphi1*t36 - sphi1*t37 + sphi1*vB1_y
        phid1 = t23*t38  # d phi_1/dt (rad/s)
        # Eq. 12
        t39 = sphi2*vB2_x
        t40 = on21*qd1
        t41 = on22*qd2
        ld2 = cphi2*t40 + cphi2*t41 - cphi2*vB2_y + t39  # strut 2 stretch rate (m/s)
        # Eq. 13
        t42 = cphi2*vB2_x - sphi2*t40 - sphi2*t41 + sphi2*vB2_y
        phid2 = t24*t42  # d phi_2/dt (rad/s)
        # Eq. 12
        t43 = sphi3*vB3_x
        t44 = on31*qd1
        t45 = on32*qd2
        ld3 = cphi3*t44 + cphi3*t45 - cphi3*vB3_y + t43  # strut 3 stretch rate (m/s)
        # Eq. 13
        t46 = cphi3*vB3_x - sphi3*t44 - sphi3*t45 + sphi3*vB3_y
        phid3 = t25*t46  # d phi_3/dt (rad/s)
        # Eq. 26
        t47 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t47 + t1*t47 + xdd  # acceleration of B1 (m/s^2)
        t48 = -ydd
        aB1_y = alphadd*t2 - t3*t47 - t4*t47 - t48  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t47*t6 + t47*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t47 - t47*t9 - t48  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t47 + t13*t47 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t47 - t16*t47 - t48  # acceleration of B3 (m/s^2)
        # Eq. 29
        t49 = 1.0/(cb1*cb1)
        bdd1 = bd1*t18*t28*t49 + t30*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t50 = sb1*t27
        qdd1 = -bd1*sb1*(t27*yd - t29*t49) - bd1*xd - t48 - t50*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t51 = 1.0/(cb2*cb2)
        bdd2 = bd2*t21*t32*t51 + t34*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t52 = sb2*t31
        qdd2 = -bd2*sb2*(t31*yd - t33*t51) - bd2*xd - t48 - t52*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t53 = on11*qdd1
        t54 = sphi1*t23
        t55 = on12*qdd2
        phidd1 = aB1_x*cphi1*t23 + aB1_y*sphi1*t23 + cphi1*phid1*t23*(-t36 - t37 + vB1_y) - phid1*t23*t35 - t53*t54 - t54*t55 - ld1*t38/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t56 = on21*qdd1
        t57 = sphi2*t24
        t58 = on22*qdd2
        phidd2 = aB2_x*cphi2*t24 + aB2_y*sphi2*t24 + cphi2*phid2*t24*(-t40 - t41 + vB2_y) - phid2*t24*t39 - t56*t57 - t57*t58 - ld2*t42/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t59 = on31*qdd1
        t60 = sphi3*t25
        t61 = on32*qdd2
        phidd3 = aB3_x*cphi3*t25 + aB3_y*sphi3*t25 + cphi3*phid3*t25*(-t44 - t45 + vB3_y) - phid3*t25*t43 - t59*t60 - t60*t61 - ld3*t46/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eqs. 32-33
        t62 = g + qdd1
        F_slider1_y = -m11*t62  # inertial force on slider1 (N)
        t63 = g + qdd2
        F_slider2_y = -m12*t63  # inertial force on slider2 (N)
        # Eqs. 34-35
        t64 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t20 + bdd1*t64 + t62)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t62*t64  # inertial moment on link1 about its pivot (N m)
        t65 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t22 + bdd2*t65 + t63)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t63*t65  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t66 = (0.5)*l11
        t67 = (phid1*phid1)
        t68 = cphi1*t67
        t69 = phidd1*sphi1
        t70 = g + t53 + t55
        F_upper1_y = -m31*(t66*t68 + t66*t69 + t70)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t66*t70  # inertial moment on upper1 about its pivot (N m)
        t71 = (0.5)*l21
        t72 = (phid2*phid2)
        t73 = cphi2*t72
        t74 = phidd2*sphi2
        t75 = g + t56 + t58
        F_upper2_y = -m32*(t71*t73 + t71*t74 + t75)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t71*t75  # inertial moment on upper2 about its pivot (N m)
        t76 = (0.5)*l31
        t77 = (phid3*phid3)
        t78 = cphi3*t77
        t79 = phidd3*sphi3
        t80 = g + t59 + t61
        F_upper3_y = -m33*(t76*t78 + t76*t79 + t80)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t76*t80  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t81 = (0.5)*l12
        t82 = sphi1*t81
        t83 = cphi1*t81
        F_lower1_x = -m41*(aB1_x - phidd1*t83 + t67*t82)  # inertial force on lower1 (N)
        t84 = aB1_y + g
        F_lower1_y = -m41*(-t68*t81 - t69*t81 + t84)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t83 - t82*t84)  # inertial moment on lower1 about its pivot (N m)
        t85 = (0.5)*l22
        t86 = sphi2*t85
        t87 = cphi2*t85
        F_lower2_x = -m42*(aB2_x - phidd2*t87 + t72*t86)  # inertial force on lower2 (N)
        t88 = aB2_y + g
        F_lower2_y = -m42*(-t73*t85 - t74*t85 + t88)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t87 - t86*t88)  # inertial moment on lower2 about its pivot (N m)
        t89 = (0.5)*l32
        t90 = sphi3*t89
        t91 = cphi3*t89
        F_lower3_x = -m43*(aB3_x - phidd3*t91 + t77*t90)  # inertial force on lower3 (N)
        t92 = aB3_y + g
        F_lower3_y = -m43*(-t78*t89 - t79*t89 + t92)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t91 - t90*t92)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        t93 = (0.5)*l0
        t94 = sa*t93
        t95 = ca*t93
        F_platform_x = -mN*(-alphadd*t95 + t47*t94 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t94 + g - t47*t95 - t48)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t94*(g + ydd) - t95*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t96 = on11*t50
        t97 = on12*t52
        t98 = on21*t50
        t99 = on22*t52
        t100 = on31*t50
        t101 = on32*t52
        t102 = t23*(cphi1 + sphi1*t96 + sphi1*t97)
        t103 = t24*(cphi2 + sphi2*t98 + sphi2*t99)
        t104 = t25*(cphi3 + sphi3*t100 + sphi3*t101)
        Q_x = F_link1_y*sb1*t27 + F_link2_y*sb2*t31 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t27 + F_slider2_y*sb2*t31 + F_upper1_y*(t96 + t97) + F_upper2_y*(t98 + t99) + F_upper3_y*(t100 + t101) - M_link1*t30 - M_link2*t34 - M_lower1*t102 - M_lower2*t103 - M_lower3*t104 - M_upper1*t102 - M_upper2*t103 - M_upper3*t104  # generalized force on x (N)
        t105 = on11 + on12
        t106 = on21 + on22
        t107 = on31 + on32
        t108 = t54*(1.0 - t105)
        t109 = t57*(1.0 - t106)
        t110 = t60*(1.0 - t107)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t105 - F_upper2_y*t106 - F_upper3_y*t107 - M_lower1*t108 - M_lower2*t109 - M_lower3*t110 - M_upper1*t108 - M_upper2*t109 - M_upper3*t110  # generalized force on y (N)
        t111 = t23*(-cphi1*t5 + sphi1*t2)
        t112 = t24*(-cphi2*t11 + sphi2*t8)
        t113 = t25*(-cphi3*t17 + sphi3*t14)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 - M_lower1*t111 - M_lower2*t112 - M_lower3*t113 - M_platform - M_upper1*t111 - M_upper2*t112 - M_upper3*t113  # generalized force on alpha (N m)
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
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t7  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t7  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t7  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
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
        t18 = on11*qdd1_m0
        t19 = sphi1*t9
        t20 = on12*qdd2_m0
        phidd1_m0 = cphi1*t9 - t18*t19 - t19*t20  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t21 = on21*qdd1_m0
        t22 = sphi2*t10
        t23 = on22*qdd2_m0
        phidd2_m0 = cphi2*t10 - t21*t22 - t22*t23  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = on31*qdd1_m0
        t25 = sphi3*t11
        t26 = on32*qdd2_m0
        phidd3_m0 = cphi3*t11 - t24*t25 - t25*t26  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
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
        t33 = t18 + t20
        F_upper1_y_m0 = -m31*(t31*t32 + t33)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t34 = m31*t32
        t35 = (0.5)*t34
        M_upper1_m0 = -I31*phidd1_m0 - t33*t35  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = (0.5)*phidd2_m0
        t37 = l21*sphi2
        t38 = t21 + t23
        F_upper2_y_m0 = -m32*(t36*t37 + t38)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = m32*t37
        t40 = (0.5)*t39
        M_upper2_m0 = -I32*phidd2_m0 - t38*t40  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t41 = (0.5)*phidd3_m0
        t42 = l31*sphi3
        t43 = t24 + t26
        F_upper3_y_m0 = -m33*(t41*t42 + t43)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t44 = m33*t42
        t45 = (0.5)*t44
        M_upper3_m0 = -I33*phidd3_m0 - t43*t45  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t46 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t31*t46 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t47 = l12*sphi1
        F_lower1_y_m0 = m41*t31*t47  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t48 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t36*t48 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t49 = l22*sphi2
        F_lower2_y_m0 = m42*t36*t49  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t50 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t41*t50 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t51 = l32*sphi3
        F_lower3_y_m0 = m43*t41*t51  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t52 = -mN
        F_platform_x_m0 = t52  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t53 = (0.5)*l0*mN
        t54 = ca*t53
        M_platform_m0 = t54  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t55 = on11*t14
        t56 = on12*t17
        t57 = t55 + t56
        t58 = on21*t14
        t59 = on22*t17
        t60 = t58 + t59
        t61 = on31*t14
        t62 = on32*t17
        t63 = t61 + t62
        t64 = t9*(cphi1 + sphi1*t55 + sphi1*t56)
        t65 = t10*(cphi2 + sphi2*t58 + sphi2*t59)
        t66 = t11*(cphi3 + sphi3*t61 + sphi3*t62)
        Q_x_m0 = F_link1_y_m0*sb1*t12 + F_link2_y_m0*sb2*t15 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t12 + F_slider2_y_m0*sb2*t15 + F_upper1_y_m0*t57 + F_upper2_y_m0*t60 + F_upper3_y_m0*t63 - M_link1_m0*t13 - M_link2_m0*t16 - M_lower1_m0*t64 - M_lower2_m0*t65 - M_lower3_m0*t66 - M_upper1_m0*t64 - M_upper2_m0*t65 - M_upper3_m0*t66  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t67 = on11 + on12
        t68 = on21 + on22
        t69 = on31 + on32
        t70 = t19*(1.0 - t67)
        t71 = t22*(1.0 - t68)
        t72 = t25*(1.0 - t69)
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t67 - F_upper2_y_m0*t68 - F_upper3_y_m0*t69 - M_lower1_m0*t70 - M_lower2_m0*t71 - M_lower3_m0*t72 - M_upper1_m0*t70 - M_upper2_m0*t71 - M_upper3_m0*t72  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t73 = t9*(-cphi1*t1 + sphi1*t0)
        t74 = t10*(-cphi2*t3 + sphi2*t2)
        t75 = t11*(-cphi3*t5 + sphi3*t4)
        Q_alpha_m0 = F_lower1_x_m0*t1 - F_lower1_y_m0*t0 + F_lower2_x_m0*t3 - F_lower2_y_m0*t2 + F_lower3_x_m0*t5 - F_lower3_y_m0*t4 - M_lower1_m0*t73 - M_lower2_m0*t74 - M_lower3_m0*t75 - M_platform_m0 - M_upper1_m0*t73 - M_upper2_m0*t74 - M_upper3_m0*t75  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = -on11*t19 - on12*t19 + sphi1*t9  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = -on21*t22 - on22*t22 + sphi2*t10  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = -on31*t25 - on32*t25 + sphi3*t11  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t28  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t30  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t76 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(t32*t76 + t67)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - t35*t67  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t77 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(t37*t77 + t68)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - t40*t68  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t78 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(t42*t78 + t69)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - t45*t69  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t46  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t47*t76 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t48  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t49*t77 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t50  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t51*t78 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t52  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t79 = sa*t53
        M_platform_m1 = t79  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t12 + F_link2_y_m1*sb2*t15 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 + F_slider1_y_m1*sb1*t12 + F_slider2_y_m1*sb2*t15 + F_upper1_y_m1*t57 + F_upper2_y_m1*t60 + F_upper3_y_m1*t63 - M_link1_m1*t13 - M_link2_m1*t16 - M_lower1_m1*t64 - M_lower2_m1*t65 - M_lower3_m1*t66 - M_upper1_m1*t64 - M_upper2_m1*t65 - M_upper3_m1*t66  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t67 - F_upper2_y_m1*t68 - F_upper3_y_m1*t69 - M_lower1_m1*t70 - M_lower2_m1*t71 - M_lower3_m1*t72 - M_upper1_m1*t70 - M_upper2_m1*t71 - M_upper3_m1*t72  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t1 - F_lower1_y_m1*t0 + F_lower2_x_m1*t3 - F_lower2_y_m1*t2 + F_lower3_x_m1*t5 - F_lower3_y_m1*t4 - M_lower1_m1*t73 - M_lower2_m1*t74 - M_lower3_m1*t75 - M_platform_m1 - M_upper1_m1*t73 - M_upper2_m1*t74 - M_upper3_m1*t75  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t1  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t0  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t3  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t2  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -t5  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = t4  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*cphi1*t9 + aB1_y_m2*t19  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*cphi2*t10 + aB2_y_m2*t22  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*cphi3*t11 + aB3_y_m2*t25  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t80 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -t34*t80  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t81 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -t39*t81  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t82 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -t44*t82  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t46*t80)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t47*t80)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-0.5*aB1_x_m2*t46 - 0.5*aB1_y_m2*t47)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t48*t81)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t49*t81)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-0.5*aB2_x_m2*t48 - 0.5*aB2_y_m2*t49)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t50*t82)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t51*t82)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-0.5*aB3_x_m2*t50 - 0.5*aB3_y_m2*t51)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t54  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t79  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t57 + F_upper2_y_m2*t60 + F_upper3_y_m2*t63 - M_lower1_m2*t64 - M_lower2_m2*t65 - M_lower3_m2*t66 - M_upper1_m2*t64 - M_upper2_m2*t65 - M_upper3_m2*t66  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t67 - F_upper2_y_m2*t68 - F_upper3_y_m2*t69 - M_lower1_m2*t70 - M_lower2_m2*t71 - M_lower3_m2*t72 - M_upper1_m2*t70 - M_upper2_m2*t71 - M_upper3_m2*t72  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t1 - F_lower1_y_m2*t0 + F_lower2_x_m2*t3 - F_lower2_y_m2*t2 + F_lower3_x_m2*t5 - F_lower3_y_m2*t4 - M_lower1_m2*t73 - M_lower2_m2*t74 - M_lower3_m2*t75 - M_platform_m2 - M_upper1_m2*t73 - M_upper2_m2*t74 - M_upper3_m2*t75  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t19  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t23 = 1.0/l1
        sphi1 = -BE1_x*t23  # sin(phi_1)
        cphi1 = BE1_y*t23  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t19  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t24 = 1.0/l2
        sphi2 = -BE2_x*t24  # sin(phi_2)
        cphi2 = BE2_y*t24  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t19  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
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
        # Eq. 12
        t35 = sphi1*vB1_x
        t36 = on11*qd1
        t37 = on12*qd2
        ld1 = cphi1*t36 + cphi1*t37 - cphi1*vB1_y + t35  # strut 1 stretch rate (m/s)
        # Eq. 13
        t38 = cphi1*vB1_x - sphi1*t36 - sphi1*t37 + sphi1*vB1_y
        phid1 = t23*t38  # d phi_1/dt (rad/s)
        # Eq. 12
        t39 = sphi2*vB2_x
        t40 = on21*qd1
        t41 = on22*qd2
        ld2 = cphi2*t40 + cphi2*t41 - cphi2*vB2_y + t39  # strut 2 stretch rate (m/s)
        # Eq. 13
        t42 = cphi2*vB2_x - sphi2*t40 - sphi2*t41 + sphi2*vB2_y
        phid2 = t24*t42  # d phi_2/dt (rad/s)
        # Eq. 12
        t43 = sphi3*vB3_x
        t44 = on31*qd1
        t45 = on32*qd2
        ld3 = cphi3*t44 + cphi3*t45 - cphi3*vB3_y + t43  # strut 3 stretch rate (m/s)
        # Eq. 13
        t46 = cphi3*vB3_x - sphi3*t44 - sphi3*t45 + sphi3*vB3_y
        phid3 = t25*t46  # d phi_3/dt (rad/s)
        # Eq. 26
        t47 = (alphad*alphad)
        aB1_x_c = b1y*sa*t47 - t0*t47  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -t3*t47 - t4*t47  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = b2y*sa*t47 - t47*t6  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -t10*t47 - t47*t9  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB3_x_c = b3y*sa*t47 - t12*t47  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB3_y_c = -t15*t47 - t16*t47  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t48 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t18*t28*t48  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t27*yd - t29*t48) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t49 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t21*t32*t49  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t31*yd - t33*t49) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t50 = on11*qdd1_c
        t51 = sphi1*t23
        t52 = on12*qdd2_c
        phidd1_c = aB1_x_c*cphi1*t23 + aB1_y_c*sphi1*t23 + cphi1*phid1*t23*(-t36 - t37 + vB1_y) - phid1*t23*t35 - t50*t51 - t51*t52 - ld1*t38/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t53 = on21*qdd1_c
        t54 = sphi2*t24
        t55 = on22*qdd2_c
        phidd2_c = aB2_x_c*cphi2*t24 + aB2_y_c*sphi2*t24 + cphi2*phid2*t24*(-t40 - t41 + vB2_y) - phid2*t24*t39 - t53*t54 - t54*t55 - ld2*t42/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t56 = on31*qdd1_c
        t57 = sphi3*t25
        t58 = on32*qdd2_c
        phidd3_c = aB3_x_c*cphi3*t25 + aB3_y_c*sphi3*t25 + cphi3*phid3*t25*(-t44 - t45 + vB3_y) - phid3*t25*t43 - t56*t57 - t57*t58 - ld3*t46/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t59 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t20 + bdd1_c*t59 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t59  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t60 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t22 + bdd2_c*t60 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t60  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t61 = (0.5)*l11
        t62 = (phid1*phid1)
        t63 = cphi1*t62
        t64 = phidd1_c*sphi1
        t65 = t50 + t52
        F_upper1_y_c = -m31*(t61*t63 + t61*t64 + t65)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - m31*sphi1*t61*t65  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t66 = (0.5)*l21
        t67 = (phid2*phid2)
        t68 = cphi2*t67
        t69 = phidd2_c*sphi2
        t70 = t53 + t55
        F_upper2_y_c = -m32*(t66*t68 + t66*t69 + t70)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - m32*sphi2*t66*t70  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        t71 = (0.5)*l31
        t72 = (phid3*phid3)
        t73 = cphi3*t72
        t74 = phidd3_c*sphi3
        t75 = t56 + t58
        F_upper3_y_c = -m33*(t71*t73 + t71*t74 + t75)  # inertial force on upper3 (N), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c - m33*sphi3*t71*t75  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t76 = (0.5)*l12
        t77 = sphi1*t76
        t78 = cphi1*t76
        F_lower1_x_c = -m41*(aB1_x_c - phidd1_c*t78 + t62*t77)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t63*t76 - t64*t76)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_x_c*t78 - aB1_y_c*t77)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t79 = (0.5)*l22
        t80 = sphi2*t79
        t81 = cphi2*t79
        F_lower2_x_c = -m42*(aB2_x_c - phidd2_c*t81 + t67*t80)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t68*t79 - t69*t79)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_x_c*t81 - aB2_y_c*t80)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t82 = (0.5)*l32
        t83 = sphi3*t82
        t84 = cphi3*t82
        F_lower3_x_c = -m43*(aB3_x_c - phidd3_c*t84 + t72*t83)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(aB3_y_c - t73*t82 - t74*t82)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB3_x_c*t84 - aB3_y_c*t83)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t85 = (0.5)*l0*mN*t47
        F_platform_x_c = -sa*t85  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t85  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t86 = sb1*t27
        t87 = on11*t86
        t88 = sb2*t31
        t89 = on12*t88
        t90 = on21*t86
        t91 = on22*t88
        t92 = on31*t86
        t93 = on32*t88
        t94 = t23*(cphi1 + sphi1*t87 + sphi1*t89)
        t95 = t24*(cphi2 + sphi2*t90 + sphi2*t91)
        t96 = t25*(cphi3 + sphi3*t92 + sphi3*t93)
        Q_x_c = F_link1_y_c*sb1*t27 + F_link2_y_c*sb2*t31 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_platform_x_c + F_slider1_y_c*sb1*t27 + F_slider2_y_c*sb2*t31 + F_upper1_y_c*(t87 + t89) + F_upper2_y_c*(t90 + t91) + F_upper3_y_c*(t92 + t93) - M_link1_c*t30 - M_link2_c*t34 - M_lower1_c*t94 - M_lower2_c*t95 - M_lower3_c*t96 - M_upper1_c*t94 - M_upper2_c*t95 - M_upper3_c*t96  # generalized force on x (N), at pddot = 0, g = 0
        t97 = on11 + on12
        t98 = on21 + on22
        t99 = on31 + on32
        t100 = t51*(1.0 - t97)
        t101 = t54*(1.0 - t98)
        t102 = t57*(1.0 - t99)
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t97 - F_upper2_y_c*t98 - F_upper3_y_c*t99 - M_lower1_c*t100 - M_lower2_c*t101 - M_lower3_c*t102 - M_upper1_c*t100 - M_upper2_c*t101 - M_upper3_c*t102  # generalized force on y (N), at pddot = 0, g = 0
        t103 = t23*(-cphi1*t5 + sphi1*t2)
        t104 = t24*(-cphi2*t11 + sphi2*t8)
        t105 = t25*(-cphi3*t17 + sphi3*t14)
        Q_alpha_c = F_lower1_x_c*t5 - F_lower1_y_c*t2 + F_lower2_x_c*t11 - F_lower2_y_c*t8 + F_lower3_x_c*t17 - F_lower3_y_c*t14 - M_lower1_c*t103 - M_lower2_c*t104 - M_lower3_c*t105 - M_upper1_c*t103 - M_upper2_c*t104 - M_upper3_c*t105  # generalized force on alpha (N m), at pddot = 0, g = 0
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
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t7  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t7  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t7  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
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
        t25 = sb1*t24
        t26 = on11*t25
        t27 = 1.0/cb2
        t28 = sb2*t27
        t29 = on12*t28
        t30 = on21*t25
        t31 = on22*t28
        t32 = on31*t25
        t33 = on32*t28
        t34 = t9*(cphi1 + sphi1*t26 + sphi1*t29)
        t35 = t10*(cphi2 + sphi2*t30 + sphi2*t31)
        t36 = t11*(cphi3 + sphi3*t32 + sphi3*t33)
        Q_x_g = F_link1_y_g*sb1*t24 + F_link2_y_g*sb2*t27 + F_slider1_y_g*sb1*t24 + F_slider2_y_g*sb2*t27 + F_upper1_y_g*(t26 + t29) + F_upper2_y_g*(t30 + t31) + F_upper3_y_g*(t32 + t33) - M_link1_g*t24*t6 - M_link2_g*t27*t8 - M_lower1_g*t34 - M_lower2_g*t35 - M_lower3_g*t36 - M_upper1_g*t34 - M_upper2_g*t35 - M_upper3_g*t36  # generalized force on x (N), at pdot = 0, pddot = 0
        t37 = on11 + on12
        t38 = on21 + on22
        t39 = on31 + on32
        t40 = sphi1*t9*(1.0 - t37)
        t41 = sphi2*t10*(1.0 - t38)
        t42 = sphi3*t11*(1.0 - t39)
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t37 - F_upper2_y_g*t38 - F_upper3_y_g*t39 - M_lower1_g*t40 - M_lower2_g*t41 - M_lower3_g*t42 - M_upper1_g*t40 - M_upper2_g*t41 - M_upper3_g*t42  # generalized force on y (N), at pdot = 0, pddot = 0
        t43 = t9*(-cphi1*t1 + sphi1*t0)
        t44 = t10*(-cphi2*t3 + sphi2*t2)
        t45 = t11*(-cphi3*t5 + sphi3*t4)
        Q_alpha_g = -F_lower1_y_g*t0 - F_lower2_y_g*t2 - F_lower3_y_g*t4 - M_lower1_g*t43 - M_lower2_g*t44 - M_lower3_g*t45 - M_platform_g - M_upper1_g*t43 - M_upper2_g*t44 - M_upper3_g*t45  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
