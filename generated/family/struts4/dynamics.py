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
        t18 = b4x*ca
        t19 = b4y*sa
        t20 = t18 - t19
        B4_x = t20 + x  # position of strut 4's platform joint B_4 (m)
        t21 = b4x*sa
        t22 = b4y*ca
        t23 = t21 + t22
        B4_y = t23 + y  # position of strut 4's platform joint B_4 (m)
        # Eq. 2
        t24 = 1.0/L1
        t25 = (0.5)*d
        sb1 = t24*(t25 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t26 = L1*cb1
        q1 = t26 + y  # slider 1 position (m)
        # Eq. 2
        t27 = 1.0/L2
        sb2 = t27*(-t25 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t28 = L2*cb2
        q2 = t28 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t25 + on12*t25  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t25 + on22*t25  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t25 + on32*t25  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t25 + on42*t25  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t29 = 1.0/l1
        sphi1 = -BE1_x*t29  # sin(phi_1)
        cphi1 = BE1_y*t29  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t30 = 1.0/l2
        sphi2 = -BE2_x*t30  # sin(phi_2)
        cphi2 = BE2_y*t30  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t31 = 1.0/l3
        sphi3 = -BE3_x*t31  # sin(phi_3)
        cphi3 = BE3_y*t31  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t32 = 1.0/l4
        sphi4 = -BE4_x*t32  # sin(phi_4)
        cphi4 = BE4_y*t32  # cos(phi_4)
        # Eq. 9
        t33 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t33  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t33  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t33  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t33  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        # Eq. 10
        t34 = 1.0/cb1
        t35 = sb1*xd
        t36 = cb1*yd - t35
        qd1 = t34*t36  # slider 1 rate (m/s)
        # Eq. 11
        t37 = t24*t34
        bd1 = t37*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t38 = 1.0/cb2
        t39 = sb2*xd
        t40 = cb2*yd - t39
        qd2 = t38*t40  # slider 2 rate (m/s)
        # Eq. 11
        t41 = t27*t38
        bd2 = t41*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        # Eq. 12
        t42 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t42  # strut 1 stretch rate (m/s)
        # Eq. 13
        t43 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t29*t43  # d phi_1/dt (rad/s)
        # Eq. 12
        t44 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t44  # strut 2 stretch rate (m/s)
        # Eq. 13
        t45 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t30*t45  # d phi_2/dt (rad/s)
        # Eq. 12
        t46 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t46  # strut 3 stretch rate (m/s)
        # Eq. 13
        t47 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t31*t47  # d phi_3/dt (rad/s)
        # Eq. 12
        t48 = sphi4*vB4_x
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + t48  # strut 4 stretch rate (m/s)
        # Eq. 13
        t49 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t32*t49  # d phi_4/dt (rad/s)
        # Eq. 26
        t50 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t50 + t1*t50 + xdd  # acceleration of B1 (m/s^2)
        t51 = -ydd
        aB1_y = alphadd*t2 - t3*t50 - t4*t50 - t51  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t50*t6 + t50*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t50 - t50*t9 - t51  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t50 + t13*t50 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t50 - t16*t50 - t51  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t50 + t19*t50 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t50 - t22*t50 - t51  # acceleration of B4 (m/s^2)
        # Eq. 29
        t52 = 1.0/(cb1*cb1)
        bdd1 = bd1*t24*t35*t52 + t37*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t53 = sb1*t34
        qdd1 = -bd1*sb1*(t34*yd - t36*t52) - bd1*xd - t51 - t53*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t54 = 1.0/(cb2*cb2)
        bdd2 = bd2*t27*t39*t54 + t41*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t55 = sb2*t38
        qdd2 = -bd2*sb2*(t38*yd - t40*t54) - bd2*xd - t51 - t55*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t56 = cphi1*t29
        t57 = sphi1*t29
        t58 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t56 + aB1_y*t57 - phid1*t29*t42 + phid1*t56*(vB1_y - vE1_y) - t57*t58 - ld1*t43/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t59 = cphi2*t30
        t60 = sphi2*t30
        t61 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t59 + aB2_y*t60 - phid2*t30*t44 + phid2*t59*(vB2_y - vE2_y) - t60*t61 - ld2*t45/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t62 = cphi3*t31
        t63 = sphi3*t31
        t64 = on31*qdd1 + on32*qdd2
        phidd3 = aB3_x*t62 + aB3_y*t63 - phid3*t31*t46 + phid3*t62*(vB3_y - vE3_y) - t63*t64 - ld3*t47/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t65 = cphi4*t32
        t66 = sphi4*t32
        t67 = on41*qdd1 + on42*qdd2
        phidd4 = aB4_x*t65 + aB4_y*t66 - phid4*t32*t48 + phid4*t65*(vB4_y - vE4_y) - t66*t67 - ld4*t49/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t58  # acceleration of E_1 (m/s^2)
        aE2_y = t61  # acceleration of E_2 (m/s^2)
        aE3_y = t64  # acceleration of E_3 (m/s^2)
        aE4_y = t67  # acceleration of E_4 (m/s^2)
        # Eqs. 32-33
        t68 = g + qdd1
        F_slider1_y = -m11*t68  # inertial force on slider1 (N)
        t69 = g + qdd2
        F_slider2_y = -m12*t69  # inertial force on slider2 (N)
        # Eqs. 34-35
        t70 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t26 + bdd1*t70 + t68)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t68*t70  # inertial moment on link1 about its pivot (N m)
        t71 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t28 + bdd2*t71 + t69)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t69*t71  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t72 = (0.5)*l11
        t73 = (phid1*phid1)
        t74 = cphi1*t73
        t75 = phidd1*sphi1
        t76 = aE1_y + g
        F_upper1_y = -m31*(t72*t74 + t72*t75 + t76)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t72*t76  # inertial moment on upper1 about its pivot (N m)
        t77 = (0.5)*l21
        t78 = (phid2*phid2)
        t79 = cphi2*t78
        t80 = phidd2*sphi2
        t81 = aE2_y + g
        F_upper2_y = -m32*(t77*t79 + t77*t80 + t81)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t77*t81  # inertial moment on upper2 about its pivot (N m)
        t82 = (0.5)*l31
        t83 = (phid3*phid3)
        t84 = cphi3*t83
        t85 = phidd3*sphi3
        t86 = aE3_y + g
        F_upper3_y = -m33*(t82*t84 + t82*t85 + t86)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t82*t86  # inertial moment on upper3 about its pivot (N m)
        t87 = (0.5)*l41
        t88 = (phid4*phid4)
        t89 = cphi4*t88
        t90 = phidd4*sphi4
        t91 = aE4_y + g
        F_upper4_y = -m34*(t87*t89 + t87*t90 + t91)  # inertial force on upper4 (N)
        M_upper4 = -I34*phidd4 - m34*sphi4*t87*t91  # inertial moment on upper4 about its pivot (N m)
        # Eqs. 38-39
        t92 = (0.5)*l12
        t93 = sphi1*t92
        t94 = cphi1*t92
        F_lower1_x = -m41*(aB1_x - phidd1*t94 + t73*t93)  # inertial force on lower1 (N)
        t95 = aB1_y + g
        F_lower1_y = -m41*(-t74*t92 - t75*t92 + t95)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t94 - t93*t95)  # inertial moment on lower1 about its pivot (N m)
        t96 = (0.5)*l22
        t97 = sphi2*t96
        t98 = cphi2*t96
        F_lower2_x = -m42*(aB2_x - phidd2*t98 + t78*t97)  # inertial force on lower2 (N)
        t99 = aB2_y + g
        F_lower2_y = -m42*(-t79*t96 - t80*t96 + t99)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t98 - t97*t99)  # inertial moment on lower2 about its pivot (N m)
        t100 = (0.5)*l32
        t101 = sphi3*t100
        t102 = cphi3*t100
        F_lower3_x = -m43*(aB3_x - phidd3*t102 + t101*t83)  # inertial force on lower3 (N)
        t103 = aB3_y + g
        F_lower3_y = -m43*(-t100*t84 - t100*t85 + t103)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t102 - t101*t103)  # inertial moment on lower3 about its pivot (N m)
        t104 = (0.5)*l42
        t105 = sphi4*t104
        t106 = cphi4*t104
        F_lower4_x = -m44*(aB4_x - phidd4*t106 + t105*t88)  # inertial force on lower4 (N)
        t107 = aB4_y + g
        F_lower4_y = -m44*(-t104*t89 - t104*t90 + t107)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-aB4_x*t106 - t105*t107)  # inertial moment on lower4 about its pivot (N m)
        # Eqs. 40-41
        t108 = (0.5)*l0
        t109 = sa*t108
        t110 = ca*t108
        F_platform_x = -mN*(-alphadd*t110 + t109*t50 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t109 + g - t110*t50 - t51)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t109*(g + ydd) - t110*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t111 = on11*t53 + on12*t55
        t112 = on21*t53 + on22*t55
        t113 = on31*t53 + on32*t55
        t114 = on41*t53 + on42*t55
        t115 = t29*(cphi1 + sphi1*t111)
        t116 = t30*(cphi2 + sphi2*t112)
        t117 = t31*(cphi3 + sphi3*t113)
        t118 = t32*(cphi4 + sphi4*t114)
        Q_x = F_link1_y*sb1*t34 + F_link2_y*sb2*t38 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_platform_x + F_slider1_y*sb1*t34 + F_slider2_y*sb2*t38 + F_upper1_y*t111 + F_upper2_y*t112 + F_upper3_y*t113 + F_upper4_y*t114 - M_link1*t37 - M_link2*t41 - M_lower1*t115 - M_lower2*t116 - M_lower3*t117 - M_lower4*t118 - M_upper1*t115 - M_upper2*t116 - M_upper3*t117 - M_upper4*t118  # generalized force on x (N)
        t119 = on11 + on12
        t120 = on21 + on22
        t121 = on31 + on32
        t122 = on41 + on42
        t123 = t57*(1.0 - t119)
        t124 = t60*(1.0 - t120)
        t125 = t63*(1.0 - t121)
        t126 = t66*(1.0 - t122)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t119 - F_upper2_y*t120 - F_upper3_y*t121 - F_upper4_y*t122 - M_lower1*t123 - M_lower2*t124 - M_lower3*t125 - M_lower4*t126 - M_upper1*t123 - M_upper2*t124 - M_upper3*t125 - M_upper4*t126  # generalized force on y (N)
        t127 = t29*(-cphi1*t5 + sphi1*t2)
        t128 = t30*(-cphi2*t11 + sphi2*t8)
        t129 = t31*(-cphi3*t17 + sphi3*t14)
        t130 = t32*(-cphi4*t23 + sphi4*t20)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 + F_lower4_x*t23 - F_lower4_y*t20 - M_lower1*t127 - M_lower2*t128 - M_lower3*t129 - M_lower4*t130 - M_platform - M_upper1*t127 - M_upper2*t128 - M_upper3*t129 - M_upper4*t130  # generalized force on alpha (N m)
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
        t6 = b4x*ca - b4y*sa
        B4_x = t6 + x  # position of strut 4's platform joint B_4 (m)
        t7 = b4x*sa + b4y*ca
        B4_y = t7 + y  # position of strut 4's platform joint B_4 (m)
        # Eq. 2
        t8 = 1.0/L1
        t9 = (0.5)*d
        sb1 = t8*(t9 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t10 = 1.0/L2
        sb2 = t10*(-t9 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t9 + on12*t9  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t9 + on22*t9  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t9 + on32*t9  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t9 + on42*t9  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t11 = 1.0/l1
        sphi1 = -BE1_x*t11  # sin(phi_1)
        cphi1 = BE1_y*t11  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t12 = 1.0/l2
        sphi2 = -BE2_x*t12  # sin(phi_2)
        cphi2 = BE2_y*t12  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t13 = 1.0/l3
        sphi3 = -BE3_x*t13  # sin(phi_3)
        cphi3 = BE3_y*t13  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t14 = 1.0/l4
        sphi4 = -BE4_x*t14  # sin(phi_4)
        cphi4 = BE4_y*t14  # cos(phi_4)
        # Eq. 29
        t15 = 1.0/cb1
        t16 = t15*t8
        bdd1_m0 = t16  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t17 = sb1*t15
        qdd1_m0 = -t17  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t18 = 1.0/cb2
        t19 = t10*t18
        bdd2_m0 = t19  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t20 = sb2*t18
        qdd2_m0 = -t20  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t21 = cphi1*t11
        t22 = on11*qdd1_m0 + on12*qdd2_m0
        t23 = sphi1*t11
        phidd1_m0 = t21 - t22*t23  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = cphi2*t12
        t25 = on21*qdd1_m0 + on22*qdd2_m0
        t26 = sphi2*t12
        phidd2_m0 = t24 - t25*t26  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t27 = cphi3*t13
        t28 = on31*qdd1_m0 + on32*qdd2_m0
        t29 = sphi3*t13
        phidd3_m0 = t27 - t28*t29  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = cphi4*t14
        t31 = on41*qdd1_m0 + on42*qdd2_m0
        t32 = sphi4*t14
        phidd4_m0 = t30 - t31*t32  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t22  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t25  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = t28  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE4_y_m0 = t31  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t33 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t33 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t34 = m21*t33
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t34  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t35 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = m22*t35
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t36  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t37 = (0.5)*phidd1_m0
        t38 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t37*t38)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = m31*t38
        t40 = (0.5)*t39
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t40  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t41 = (0.5)*phidd2_m0
        t42 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t41*t42)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t43 = m32*t42
        t44 = (0.5)*t43
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t44  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t45 = (0.5)*phidd3_m0
        t46 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t45*t46)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t47 = m33*t46
        t48 = (0.5)*t47
        M_upper3_m0 = -I33*phidd3_m0 - aE3_y_m0*t48  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t49 = (0.5)*phidd4_m0
        t50 = l41*sphi4
        F_upper4_y_m0 = -m34*(aE4_y_m0 + t49*t50)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t51 = m34*t50
        t52 = (0.5)*t51
        M_upper4_m0 = -I34*phidd4_m0 - aE4_y_m0*t52  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t53 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t37*t53 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t54 = l12*sphi1
        F_lower1_y_m0 = m41*t37*t54  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t55 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t41*t55 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t56 = l22*sphi2
        F_lower2_y_m0 = m42*t41*t56  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t57 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t45*t57 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t58 = l32*sphi3
        F_lower3_y_m0 = m43*t45*t58  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t59 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t49*t59 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t60 = l42*sphi4
        F_lower4_y_m0 = m44*t49*t60  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t61 = -mN
        F_platform_x_m0 = t61  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t62 = (0.5)*l0*mN
        t63 = ca*t62
        M_platform_m0 = t63  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t64 = on11*t17 + on12*t20
        t65 = on21*t17 + on22*t20
        t66 = on31*t17 + on32*t20
        t67 = on41*t17 + on42*t20
        t68 = t11*(cphi1 + sphi1*t64)
        t69 = t12*(cphi2 + sphi2*t65)
        t70 = t13*(cphi3 + sphi3*t66)
        t71 = t14*(cphi4 + sphi4*t67)
        Q_x_m0 = F_link1_y_m0*sb1*t15 + F_link2_y_m0*sb2*t18 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t15 + F_slider2_y_m0*sb2*t18 + F_upper1_y_m0*t64 + F_upper2_y_m0*t65 + F_upper3_y_m0*t66 + F_upper4_y_m0*t67 - M_link1_m0*t16 - M_link2_m0*t19 - M_lower1_m0*t68 - M_lower2_m0*t69 - M_lower3_m0*t70 - M_lower4_m0*t71 - M_upper1_m0*t68 - M_upper2_m0*t69 - M_upper3_m0*t70 - M_upper4_m0*t71  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t72 = on11 + on12
        t73 = on21 + on22
        t74 = on31 + on32
        t75 = on41 + on42
        t76 = t23*(1.0 - t72)
        t77 = t26*(1.0 - t73)
        t78 = t29*(1.0 - t74)
        t79 = t32*(1.0 - t75)
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t72 - F_upper2_y_m0*t73 - F_upper3_y_m0*t74 - F_upper4_y_m0*t75 - M_lower1_m0*t76 - M_lower2_m0*t77 - M_lower3_m0*t78 - M_lower4_m0*t79 - M_upper1_m0*t76 - M_upper2_m0*t77 - M_upper3_m0*t78 - M_upper4_m0*t79  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t80 = t11*(-cphi1*t1 + sphi1*t0)
        t81 = t12*(-cphi2*t3 + sphi2*t2)
        t82 = t13*(-cphi3*t5 + sphi3*t4)
        t83 = t14*(-cphi4*t7 + sphi4*t6)
        Q_alpha_m0 = F_lower1_x_m0*t1 - F_lower1_y_m0*t0 + F_lower2_x_m0*t3 - F_lower2_y_m0*t2 + F_lower3_x_m0*t5 - F_lower3_y_m0*t4 + F_lower4_x_m0*t7 - F_lower4_y_m0*t6 - M_lower1_m0*t80 - M_lower2_m0*t81 - M_lower3_m0*t82 - M_lower4_m0*t83 - M_platform_m0 - M_upper1_m0*t80 - M_upper2_m0*t81 - M_upper3_m0*t82 - M_upper4_m0*t83  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t11 - t23*t72  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t12 - t26*t73  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = sphi3*t13 - t29*t74  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd4_m1 = sphi4*t14 - t32*t75  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t72  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t73  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t74  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE4_y_m1 = t75  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t34  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t36  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t84 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t38*t84)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t40  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t85 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t42*t85)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t44  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t86 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t46*t86)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t48  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t87 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(aE4_y_m1 + t50*t87)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper4_m1 = -I34*phidd4_m1 - aE4_y_m1*t52  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t53  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t54*t84 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t55  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t56*t85 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t57  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t58*t86 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t59  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t60*t87 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t61  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t88 = sa*t62
        M_platform_m1 = t88  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t15 + F_link2_y_m1*sb2*t18 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 + F_slider1_y_m1*sb1*t15 + F_slider2_y_m1*sb2*t18 + F_upper1_y_m1*t64 + F_upper2_y_m1*t65 + F_upper3_y_m1*t66 + F_upper4_y_m1*t67 - M_link1_m1*t16 - M_link2_m1*t19 - M_lower1_m1*t68 - M_lower2_m1*t69 - M_lower3_m1*t70 - M_lower4_m1*t71 - M_upper1_m1*t68 - M_upper2_m1*t69 - M_upper3_m1*t70 - M_upper4_m1*t71  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t72 - F_upper2_y_m1*t73 - F_upper3_y_m1*t74 - F_upper4_y_m1*t75 - M_lower1_m1*t76 - M_lower2_m1*t77 - M_lower3_m1*t78 - M_lower4_m1*t79 - M_upper1_m1*t76 - M_upper2_m1*t77 - M_upper3_m1*t78 - M_upper4_m1*t79  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t1 - F_lower1_y_m1*t0 + F_lower2_x_m1*t3 - F_lower2_y_m1*t2 + F_lower3_x_m1*t5 - F_lower3_y_m1*t4 + F_lower4_x_m1*t7 - F_lower4_y_m1*t6 - M_lower1_m1*t80 - M_lower2_m1*t81 - M_lower3_m1*t82 - M_lower4_m1*t83 - M_platform_m1 - M_upper1_m1*t80 - M_upper2_m1*t81 - M_upper3_m1*t82 - M_upper4_m1*t83  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t1  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t0  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t3  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t2  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -t5  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = t4  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_x_m2 = -t7  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_y_m2 = t6  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t21 + aB1_y_m2*t23  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t24 + aB2_y_m2*t26  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*t27 + aB3_y_m2*t29  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd4_m2 = aB4_x_m2*t30 + aB4_y_m2*t32  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t89 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -t39*t89  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t90 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -t43*t90  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t91 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -t47*t91  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t92 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -t51*t92  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t53*t89)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t54*t89)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-0.5*aB1_x_m2*t53 - 0.5*aB1_y_m2*t54)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t55*t90)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t56*t90)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-0.5*aB2_x_m2*t55 - 0.5*aB2_y_m2*t56)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t57*t91)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t58*t91)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-0.5*aB3_x_m2*t57 - 0.5*aB3_y_m2*t58)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t59*t92)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t60*t92)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-0.5*aB4_x_m2*t59 - 0.5*aB4_y_m2*t60)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t63  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t88  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t64 + F_upper2_y_m2*t65 + F_upper3_y_m2*t66 + F_upper4_y_m2*t67 - M_lower1_m2*t68 - M_lower2_m2*t69 - M_lower3_m2*t70 - M_lower4_m2*t71 - M_upper1_m2*t68 - M_upper2_m2*t69 - M_upper3_m2*t70 - M_upper4_m2*t71  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t72 - F_upper2_y_m2*t73 - F_upper3_y_m2*t74 - F_upper4_y_m2*t75 - M_lower1_m2*t76 - M_lower2_m2*t77 - M_lower3_m2*t78 - M_lower4_m2*t79 - M_upper1_m2*t76 - M_upper2_m2*t77 - M_upper3_m2*t78 - M_upper4_m2*t79  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t1 - F_lower1_y_m2*t0 + F_lower2_x_m2*t3 - F_lower2_y_m2*t2 + F_lower3_x_m2*t5 - F_lower3_y_m2*t4 + F_lower4_x_m2*t7 - F_lower4_y_m2*t6 - M_lower1_m2*t80 - M_lower2_m2*t81 - M_lower3_m2*t82 - M_lower4_m2*t83 - M_platform_m2 - M_upper1_m2*t80 - M_upper2_m2*t81 - M_upper3_m2*t82 - M_upper4_m2*t83  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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
        t18 = b4x*ca
        t19 = b4y*sa
        t20 = t18 - t19
        B4_x = t20 + x  # position of strut 4's platform joint B_4 (m)
        t21 = b4x*sa
        t22 = b4y*ca
        t23 = t21 + t22
        B4_y = t23 + y  # position of strut 4's platform joint B_4 (m)
        # Eq. 2
        t24 = 1.0/L1
        t25 = (0.5)*d
        sb1 = t24*(t25 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t26 = L1*cb1
        q1 = t26 + y  # slider 1 position (m)
        # Eq. 2
        t27 = 1.0/L2
        sb2 = t27*(-t25 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t28 = L2*cb2
        q2 = t28 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t25 + on12*t25  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t25 + on22*t25  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t25 + on32*t25  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t25 + on42*t25  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t29 = 1.0/l1
        sphi1 = -BE1_x*t29  # sin(phi_1)
        cphi1 = BE1_y*t29  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t30 = 1.0/l2
        sphi2 = -BE2_x*t30  # sin(phi_2)
        cphi2 = BE2_y*t30  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t31 = 1.0/l3
        sphi3 = -BE3_x*t31  # sin(phi_3)
        cphi3 = BE3_y*t31  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t32 = 1.0/l4
        sphi4 = -BE4_x*t32  # sin(phi_4)
        cphi4 = BE4_y*t32  # cos(phi_4)
        # Eq. 9
        t33 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t33  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t33  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t33  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t33  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        # Eq. 10
        t34 = 1.0/cb1
        t35 = sb1*xd
        t36 = cb1*yd - t35
        qd1 = t34*t36  # slider 1 rate (m/s)
        # Eq. 11
        t37 = t24*t34
        bd1 = t37*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t38 = 1.0/cb2
        t39 = sb2*xd
        t40 = cb2*yd - t39
        qd2 = t38*t40  # slider 2 rate (m/s)
        # Eq. 11
        t41 = t27*t38
        bd2 = t41*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        # Eq. 12
        t42 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t42  # strut 1 stretch rate (m/s)
        # Eq. 13
        t43 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t29*t43  # d phi_1/dt (rad/s)
        # Eq. 12
        t44 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t44  # strut 2 stretch rate (m/s)
        # Eq. 13
        t45 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t30*t45  # d phi_2/dt (rad/s)
        # Eq. 12
        t46 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t46  # strut 3 stretch rate (m/s)
        # Eq. 13
        t47 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t31*t47  # d phi_3/dt (rad/s)
        # Eq. 12
        t48 = sphi4*vB4_x
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + t48  # strut 4 stretch rate (m/s)
        # Eq. 13
        t49 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t32*t49  # d phi_4/dt (rad/s)
        # Eq. 26
        t50 = (alphad*alphad)
        aB1_x_c = b1y*sa*t50 - t0*t50  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -t3*t50 - t4*t50  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = b2y*sa*t50 - t50*t6  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -t10*t50 - t50*t9  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB3_x_c = b3y*sa*t50 - t12*t50  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB3_y_c = -t15*t50 - t16*t50  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB4_x_c = b4y*sa*t50 - t18*t50  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB4_y_c = -t21*t50 - t22*t50  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t51 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t24*t35*t51  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t34*yd - t36*t51) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t52 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t27*t39*t52  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t38*yd - t40*t52) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t53 = cphi1*t29
        t54 = sphi1*t29
        t55 = on11*qdd1_c + on12*qdd2_c
        phidd1_c = aB1_x_c*t53 + aB1_y_c*t54 - phid1*t29*t42 + phid1*t53*(vB1_y - vE1_y) - t54*t55 - ld1*t43/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t56 = cphi2*t30
        t57 = sphi2*t30
        t58 = on21*qdd1_c + on22*qdd2_c
        phidd2_c = aB2_x_c*t56 + aB2_y_c*t57 - phid2*t30*t44 + phid2*t56*(vB2_y - vE2_y) - t57*t58 - ld2*t45/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t59 = cphi3*t31
        t60 = sphi3*t31
        t61 = on31*qdd1_c + on32*qdd2_c
        phidd3_c = aB3_x_c*t59 + aB3_y_c*t60 - phid3*t31*t46 + phid3*t59*(vB3_y - vE3_y) - t60*t61 - ld3*t47/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        t62 = cphi4*t32
        t63 = sphi4*t32
        t64 = on41*qdd1_c + on42*qdd2_c
        phidd4_c = aB4_x_c*t62 + aB4_y_c*t63 - phid4*t32*t48 + phid4*t62*(vB4_y - vE4_y) - t63*t64 - ld4*t49/(l4*l4)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 31
        aE1_y_c = t55  # acceleration of E_1 (m/s^2), at pddot = 0, g = 0
        aE2_y_c = t58  # acceleration of E_2 (m/s^2), at pddot = 0, g = 0
        aE3_y_c = t61  # acceleration of E_3 (m/s^2), at pddot = 0, g = 0
        aE4_y_c = t64  # acceleration of E_4 (m/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t65 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t26 + bdd1_c*t65 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t65  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t66 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t28 + bdd2_c*t66 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t66  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t67 = (0.5)*l11
        t68 = (phid1*phid1)
        t69 = cphi1*t68
        t70 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(aE1_y_c + t67*t69 + t67*t70)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - aE1_y_c*m31*sphi1*t67  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t71 = (0.5)*l21
        t72 = (phid2*phid2)
        t73 = cphi2*t72
        t74 = phidd2_c*sphi2
        F_upper2_y_c = -m32*(aE2_y_c + t71*t73 + t71*t74)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - aE2_y_c*m32*sphi2*t71  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        t75 = (0.5)*l31
        t76 = (phid3*phid3)
        t77 = cphi3*t76
        t78 = phidd3_c*sphi3
        F_upper3_y_c = -m33*(aE3_y_c + t75*t77 + t75*t78)  # inertial force on upper3 (N), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c - aE3_y_c*m33*sphi3*t75  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        t79 = (0.5)*l41
        t80 = (phid4*phid4)
        t81 = cphi4*t80
        t82 = phidd4_c*sphi4
        F_upper4_y_c = -m34*(aE4_y_c + t79*t81 + t79*t82)  # inertial force on upper4 (N), at pddot = 0, g = 0
        M_upper4_c = -I34*phidd4_c - aE4_y_c*m34*sphi4*t79  # inertial moment on upper4 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t83 = (0.5)*l12
        t84 = sphi1*t83
        t85 = cphi1*t83
        F_lower1_x_c = -m41*(aB1_x_c - phidd1_c*t85 + t68*t84)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t69*t83 - t70*t83)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_x_c*t85 - aB1_y_c*t84)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t86 = (0.5)*l22
        t87 = sphi2*t86
        t88 = cphi2*t86
        F_lower2_x_c = -m42*(aB2_x_c - phidd2_c*t88 + t72*t87)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t73*t86 - t74*t86)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_x_c*t88 - aB2_y_c*t87)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t89 = (0.5)*l32
        t90 = sphi3*t89
        t91 = cphi3*t89
        F_lower3_x_c = -m43*(aB3_x_c - phidd3_c*t91 + t76*t90)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(aB3_y_c - t77*t89 - t78*t89)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB3_x_c*t91 - aB3_y_c*t90)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        t92 = (0.5)*l42
        t93 = sphi4*t92
        t94 = cphi4*t92
        F_lower4_x_c = -m44*(aB4_x_c - phidd4_c*t94 + t80*t93)  # inertial force on lower4 (N), at pddot = 0, g = 0
        F_lower4_y_c = -m44*(aB4_y_c - t81*t92 - t82*t92)  # inertial force on lower4 (N), at pddot = 0, g = 0
        M_lower4_c = -I44*phidd4_c - m44*(-aB4_x_c*t94 - aB4_y_c*t93)  # inertial moment on lower4 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t95 = (0.5)*l0*mN*t50
        F_platform_x_c = -sa*t95  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t95  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t96 = sb1*t34
        t97 = sb2*t38
        t98 = on11*t96 + on12*t97
        t99 = on21*t96 + on22*t97
        t100 = on31*t96 + on32*t97
        t101 = on41*t96 + on42*t97
        t102 = t29*(cphi1 + sphi1*t98)
        t103 = t30*(cphi2 + sphi2*t99)
        t104 = t31*(cphi3 + sphi3*t100)
        t105 = t32*(cphi4 + sphi4*t101)
        Q_x_c = F_link1_y_c*sb1*t34 + F_link2_y_c*sb2*t38 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_lower4_x_c - F_platform_x_c + F_slider1_y_c*sb1*t34 + F_slider2_y_c*sb2*t38 + F_upper1_y_c*t98 + F_upper2_y_c*t99 + F_upper3_y_c*t100 + F_upper4_y_c*t101 - M_link1_c*t37 - M_link2_c*t41 - M_lower1_c*t102 - M_lower2_c*t103 - M_lower3_c*t104 - M_lower4_c*t105 - M_upper1_c*t102 - M_upper2_c*t103 - M_upper3_c*t104 - M_upper4_c*t105  # generalized force on x (N), at pddot = 0, g = 0
        t106 = on11 + on12
        t107 = on21 + on22
        t108 = on31 + on32
        t109 = on41 + on42
        t110 = t54*(1.0 - t106)
        t111 = t57*(1.0 - t107)
        t112 = t60*(1.0 - t108)
        t113 = t63*(1.0 - t109)
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_lower4_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t106 - F_upper2_y_c*t107 - F_upper3_y_c*t108 - F_upper4_y_c*t109 - M_lower1_c*t110 - M_lower2_c*t111 - M_lower3_c*t112 - M_lower4_c*t113 - M_upper1_c*t110 - M_upper2_c*t111 - M_upper3_c*t112 - M_upper4_c*t113  # generalized force on y (N), at pddot = 0, g = 0
        t114 = t29*(-cphi1*t5 + sphi1*t2)
        t115 = t30*(-cphi2*t11 + sphi2*t8)
        t116 = t31*(-cphi3*t17 + sphi3*t14)
        t117 = t32*(-cphi4*t23 + sphi4*t20)
        Q_alpha_c = F_lower1_x_c*t5 - F_lower1_y_c*t2 + F_lower2_x_c*t11 - F_lower2_y_c*t8 + F_lower3_x_c*t17 - F_lower3_y_c*t14 + F_lower4_x_c*t23 - F_lower4_y_c*t20 - M_lower1_c*t114 - M_lower2_c*t115 - M_lower3_c*t116 - M_lower4_c*t117 - M_upper1_c*t114 - M_upper2_c*t115 - M_upper3_c*t116 - M_upper4_c*t117  # generalized force on alpha (N m), at pddot = 0, g = 0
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
        t6 = b4x*ca - b4y*sa
        B4_x = t6 + x  # position of strut 4's platform joint B_4 (m)
        t7 = b4x*sa + b4y*ca
        B4_y = t7 + y  # position of strut 4's platform joint B_4 (m)
        # Eq. 2
        t8 = 1.0/L1
        t9 = (0.5)*d
        sb1 = t8*(t9 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t10 = 1.0/L2
        sb2 = t10*(-t9 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t9 + on12*t9  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t9 + on22*t9  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t9 + on32*t9  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t9 + on42*t9  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t11 = 1.0/l1
        sphi1 = -BE1_x*t11  # sin(phi_1)
        cphi1 = BE1_y*t11  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t12 = 1.0/l2
        sphi2 = -BE2_x*t12  # sin(phi_2)
        cphi2 = BE2_y*t12  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t13 = 1.0/l3
        sphi3 = -BE3_x*t13  # sin(phi_3)
        cphi3 = BE3_y*t13  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t14 = 1.0/l4
        sphi4 = -BE4_x*t14  # sin(phi_4)
        cphi4 = BE4_y*t14  # cos(phi_4)
        # Eqs. 32-33
        F_slider1_y_g = -g*m11  # inertial force on slider1 (N), at pdot = 0, pddot = 0
        F_slider2_y_g = -g*m12  # inertial force on slider2 (N), at pdot = 0, pddot = 0
        # Eqs. 34-35
        t15 = g*m21
        F_link1_y_g = -t15  # inertial force on link1 (N), at pdot = 0, pddot = 0
        M_link1_g = -0.5*L1*sb1*t15  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = 0
        t16 = g*m22
        F_link2_y_g = -t16  # inertial force on link2 (N), at pdot = 0, pddot = 0
        M_link2_g = -0.5*L2*sb2*t16  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 36-37
        t17 = g*m31
        F_upper1_y_g = -t17  # inertial force on upper1 (N), at pdot = 0, pddot = 0
        t18 = (0.5)*sphi1
        M_upper1_g = -l11*t17*t18  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = 0
        t19 = g*m32
        F_upper2_y_g = -t19  # inertial force on upper2 (N), at pdot = 0, pddot = 0
        t20 = (0.5)*sphi2
        M_upper2_g = -l21*t19*t20  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = 0
        t21 = g*m33
        F_upper3_y_g = -t21  # inertial force on upper3 (N), at pdot = 0, pddot = 0
        t22 = (0.5)*sphi3
        M_upper3_g = -l31*t21*t22  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = 0
        t23 = g*m34
        F_upper4_y_g = -t23  # inertial force on upper4 (N), at pdot = 0, pddot = 0
        t24 = (0.5)*sphi4
        M_upper4_g = -l41*t23*t24  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t25 = g*m41
        F_lower1_y_g = -t25  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t18*t25  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        t26 = g*m42
        F_lower2_y_g = -t26  # inertial force on lower2 (N), at pdot = 0, pddot = 0
        M_lower2_g = l22*t20*t26  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = 0
        t27 = g*m43
        F_lower3_y_g = -t27  # inertial force on lower3 (N), at pdot = 0, pddot = 0
        M_lower3_g = l32*t22*t27  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = 0
        t28 = g*m44
        F_lower4_y_g = -t28  # inertial force on lower4 (N), at pdot = 0, pddot = 0
        M_lower4_g = l42*t24*t28  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 40-41
        t29 = g*mN
        F_platform_y_g = -t29  # inertial force on platform (N), at pdot = 0, pddot = 0
        M_platform_g = (0.5)*l0*sa*t29  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = 0
        # Eq. 43
        t30 = 1.0/cb1
        t32 = 1.0/cb2
        t31 = sb1*t30
        t33 = sb2*t32
        t34 = on11*t31 + on12*t33
        t35 = on21*t31 + on22*t33
        t36 = on31*t31 + on32*t33
        t37 = on41*t31 + on42*t33
        t38 = t11*(cphi1 + sphi1*t34)
        t39 = t12*(cphi2 + sphi2*t35)
        t40 = t13*(cphi3 + sphi3*t36)
        t41 = t14*(cphi4 + sphi4*t37)
        Q_x_g = F_link1_y_g*sb1*t30 + F_link2_y_g*sb2*t32 + F_slider1_y_g*sb1*t30 + F_slider2_y_g*sb2*t32 + F_upper1_y_g*t34 + F_upper2_y_g*t35 + F_upper3_y_g*t36 + F_upper4_y_g*t37 - M_link1_g*t30*t8 - M_link2_g*t10*t32 - M_lower1_g*t38 - M_lower2_g*t39 - M_lower3_g*t40 - M_lower4_g*t41 - M_upper1_g*t38 - M_upper2_g*t39 - M_upper3_g*t40 - M_upper4_g*t41  # generalized force on x (N), at pdot = 0, pddot = 0
        t42 = on11 + on12
        t43 = on21 + on22
        t44 = on31 + on32
        t45 = on41 + on42
        t46 = sphi1*t11*(1.0 - t42)
        t47 = sphi2*t12*(1.0 - t43)
        t48 = sphi3*t13*(1.0 - t44)
        t49 = sphi4*t14*(1.0 - t45)
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_lower4_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t42 - F_upper2_y_g*t43 - F_upper3_y_g*t44 - F_upper4_y_g*t45 - M_lower1_g*t46 - M_lower2_g*t47 - M_lower3_g*t48 - M_lower4_g*t49 - M_upper1_g*t46 - M_upper2_g*t47 - M_upper3_g*t48 - M_upper4_g*t49  # generalized force on y (N), at pdot = 0, pddot = 0
        t50 = t11*(-cphi1*t1 + sphi1*t0)
        t51 = t12*(-cphi2*t3 + sphi2*t2)
        t52 = t13*(-cphi3*t5 + sphi3*t4)
        t53 = t14*(-cphi4*t7 + sphi4*t6)
        Q_alpha_g = -F_lower1_y_g*t0 - F_lower2_y_g*t2 - F_lower3_y_g*t4 - F_lower4_y_g*t6 - M_lower1_g*t50 - M_lower2_g*t51 - M_lower3_g*t52 - M_lower4_g*t53 - M_platform_g - M_upper1_g*t50 - M_upper2_g*t51 - M_upper3_g*t52 - M_upper4_g*t53  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
