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
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42', 'on31', 'on32', 'a3x', 'a3y', 'b3x', 'b3y', 'l31', 'l32', 'm33', 'm43', 'I33', 'I43', 'on41', 'on42', 'a4x', 'a4y', 'b4x', 'b4y', 'l41', 'l42', 'm34', 'm44', 'I34', 'I44', 'on51', 'on52', 'a5x', 'a5y', 'b5x', 'b5y', 'l51', 'l52', 'm35', 'm45', 'I35', 'I45')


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
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on51 = theta[68]
    on52 = theta[69]
    a5x = theta[70]
    a5y = theta[71]
    b5x = theta[72]
    b5y = theta[73]
    l51 = theta[74]
    l52 = theta[75]
    m35 = theta[76]
    m45 = theta[77]
    I35 = theta[78]
    I45 = theta[79]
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
        t24 = b5x*ca
        t25 = b5y*sa
        t26 = t24 - t25
        B5_x = t26 + x  # position of strut 5's platform joint B_5 (m)
        t27 = b5x*sa
        t28 = b5y*ca
        t29 = t27 + t28
        B5_y = t29 + y  # position of strut 5's platform joint B_5 (m)
        # Eq. 2
        t30 = 1.0/L1
        t31 = (0.5)*d
        sb1 = t30*(t31 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t32 = L1*cb1
        q1 = t32 + y  # slider 1 position (m)
        # Eq. 2
        t33 = 1.0/L2
        sb2 = t33*(-t31 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t34 = L2*cb2
        q2 = t34 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t31 + on12*t31  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t31 + on22*t31  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t31 + on32*t31  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t31 + on42*t31  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t31 + on52*t31  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t35 = 1.0/l1
        sphi1 = -BE1_x*t35  # sin(phi_1)
        cphi1 = BE1_y*t35  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t36 = 1.0/l2
        sphi2 = -BE2_x*t36  # sin(phi_2)
        cphi2 = BE2_y*t36  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t37 = 1.0/l3
        sphi3 = -BE3_x*t37  # sin(phi_3)
        cphi3 = BE3_y*t37  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t38 = 1.0/l4
        sphi4 = -BE4_x*t38  # sin(phi_4)
        cphi4 = BE4_y*t38  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t39 = 1.0/l5
        sphi5 = -BE5_x*t39  # sin(phi_5)
        cphi5 = BE5_y*t39  # cos(phi_5)
        # Eq. 9
        t40 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t40  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t40  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t40  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t40  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*t27 - alphad*t28 - t40  # velocity of B5 (m/s)
        vB5_y = alphad*t24 - alphad*t25 + yd  # velocity of B5 (m/s)
        # Eq. 10
        t41 = 1.0/cb1
        t42 = sb1*xd
        t43 = cb1*yd - t42
        qd1 = t41*t43  # slider 1 rate (m/s)
        # Eq. 11
        t44 = t30*t41
        bd1 = t44*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t45 = 1.0/cb2
        t46 = sb2*xd
        t47 = cb2*yd - t46
        qd2 = t45*t47  # slider 2 rate (m/s)
        # Eq. 11
        t48 = t33*t45
        bd2 = t48*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        # Eq. 12
        t49 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t49  # strut 1 stretch rate (m/s)
        # Eq. 13
        t50 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t35*t50  # d phi_1/dt (rad/s)
        # Eq. 12
        t51 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t51  # strut 2 stretch rate (m/s)
        # Eq. 13
        t52 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t36*t52  # d phi_2/dt (rad/s)
        # Eq. 12
        t53 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t53  # strut 3 stretch rate (m/s)
        # Eq. 13
        t54 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t37*t54  # d phi_3/dt (rad/s)
        # Eq. 12
        t55 = sphi4*vB4_x
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + t55  # strut 4 stretch rate (m/s)
        # Eq. 13
        t56 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t38*t56  # d phi_4/dt (rad/s)
        # Eq. 12
        t57 = sphi5*vB5_x
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + t57  # strut 5 stretch rate (m/s)
        # Eq. 13
        t58 = cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y
        phid5 = t39*t58  # d phi_5/dt (rad/s)
        # Eq. 26
        t59 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t59 + t1*t59 + xdd  # acceleration of B1 (m/s^2)
        t60 = -ydd
        aB1_y = alphadd*t2 - t3*t59 - t4*t59 - t60  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t59*t6 + t59*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t59 - t59*t9 - t60  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t59 + t13*t59 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t59 - t16*t59 - t60  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t59 + t19*t59 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t59 - t22*t59 - t60  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*t29 - t24*t59 + t25*t59 + xdd  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*t26 - t27*t59 - t28*t59 - t60  # acceleration of B5 (m/s^2)
        # Eq. 29
        t61 = 1.0/(cb1*cb1)
        bdd1 = bd1*t30*t42*t61 + t44*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t62 = sb1*t41
        qdd1 = -bd1*sb1*(t41*yd - t43*t61) - bd1*xd - t60 - t62*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t63 = 1.0/(cb2*cb2)
        bdd2 = bd2*t33*t46*t63 + t48*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t64 = sb2*t45
        qdd2 = -bd2*sb2*(t45*yd - t47*t63) - bd2*xd - t60 - t64*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t65 = cphi1*t35
        t66 = sphi1*t35
        t67 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t65 + aB1_y*t66 - phid1*t35*t49 + phid1*t65*(vB1_y - vE1_y) - t66*t67 - ld1*t50/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t68 = cphi2*t36
        t69 = sphi2*t36
        t70 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t68 + aB2_y*t69 - phid2*t36*t51 + phid2*t68*(vB2_y - vE2_y) - t69*t70 - ld2*t52/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t71 = cphi3*t37
        t72 = sphi3*t37
        t73 = on31*qdd1 + on32*qdd2
        phidd3 = aB3_x*t71 + aB3_y*t72 - phid3*t37*t53 + phid3*t71*(vB3_y - vE3_y) - t72*t73 - ld3*t54/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t74 = cphi4*t38
        t75 = sphi4*t38
        t76 = on41*qdd1 + on42*qdd2
        phidd4 = aB4_x*t74 + aB4_y*t75 - phid4*t38*t55 + phid4*t74*(vB4_y - vE4_y) - t75*t76 - ld4*t56/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        t77 = cphi5*t39
        t78 = sphi5*t39
        t79 = on51*qdd1 + on52*qdd2
        phidd5 = aB5_x*t77 + aB5_y*t78 - phid5*t39*t57 + phid5*t77*(vB5_y - vE5_y) - t78*t79 - ld5*t58/(l5*l5)  # d2 phi_5/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t67  # acceleration of E_1 (m/s^2)
        aE2_y = t70  # acceleration of E_2 (m/s^2)
        aE3_y = t73  # acceleration of E_3 (m/s^2)
        aE4_y = t76  # acceleration of E_4 (m/s^2)
        aE5_y = t79  # acceleration of E_5 (m/s^2)
        # Eqs. 32-33
        t80 = g + qdd1
        F_slider1_y = -m11*t80  # inertial force on slider1 (N)
        t81 = g + qdd2
        F_slider2_y = -m12*t81  # inertial force on slider2 (N)
        # Eqs. 34-35
        t82 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t32 + bdd1*t82 + t80)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t80*t82  # inertial moment on link1 about its pivot (N m)
        t83 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t34 + bdd2*t83 + t81)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t81*t83  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t84 = (0.5)*l11
        t85 = (phid1*phid1)
        t86 = cphi1*t85
        t87 = phidd1*sphi1
        t88 = aE1_y + g
        F_upper1_y = -m31*(t84*t86 + t84*t87 + t88)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t84*t88  # inertial moment on upper1 about its pivot (N m)
        t89 = (0.5)*l21
        t90 = (phid2*phid2)
        t91 = cphi2*t90
        t92 = phidd2*sphi2
        t93 = aE2_y + g
        F_upper2_y = -m32*(t89*t91 + t89*t92 + t93)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t89*t93  # inertial moment on upper2 about its pivot (N m)
        t94 = (0.5)*l31
        t95 = (phid3*phid3)
        t96 = cphi3*t95
        t97 = phidd3*sphi3
        t98 = aE3_y + g
        F_upper3_y = -m33*(t94*t96 + t94*t97 + t98)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t94*t98  # inertial moment on upper3 about its pivot (N m)
        t99 = (0.5)*l41
        t100 = (phid4*phid4)
        t101 = cphi4*t100
        t102 = phidd4*sphi4
        t103 = aE4_y + g
        F_upper4_y = -m34*(t101*t99 + t102*t99 + t103)  # inertial force on upper4 (N)
        M_upper4 = -I34*phidd4 - m34*sphi4*t103*t99  # inertial moment on upper4 about its pivot (N m)
        t104 = (0.5)*l51
        t105 = (phid5*phid5)
        t106 = cphi5*t105
        t107 = phidd5*sphi5
        t108 = aE5_y + g
        F_upper5_y = -m35*(t104*t106 + t104*t107 + t108)  # inertial force on upper5 (N)
        M_upper5 = -I35*phidd5 - m35*sphi5*t104*t108  # inertial moment on upper5 about its pivot (N m)
        # Eqs. 38-39
        t109 = (0.5)*l12
        t110 = sphi1*t109
        t111 = cphi1*t109
        F_lower1_x = -m41*(aB1_x - phidd1*t111 + t110*t85)  # inertial force on lower1 (N)
        t112 = aB1_y + g
        F_lower1_y = -m41*(-t109*t86 - t109*t87 + t112)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t111 - t110*t112)  # inertial moment on lower1 about its pivot (N m)
        t113 = (0.5)*l22
        t114 = sphi2*t113
        t115 = cphi2*t113
        F_lower2_x = -m42*(aB2_x - phidd2*t115 + t114*t90)  # inertial force on lower2 (N)
        t116 = aB2_y + g
        F_lower2_y = -m42*(-t113*t91 - t113*t92 + t116)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t115 - t114*t116)  # inertial moment on lower2 about its pivot (N m)
        t117 = (0.5)*l32
        t118 = sphi3*t117
        t119 = cphi3*t117
        F_lower3_x = -m43*(aB3_x - phidd3*t119 + t118*t95)  # inertial force on lower3 (N)
        t120 = aB3_y + g
        F_lower3_y = -m43*(-t117*t96 - t117*t97 + t120)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t119 - t118*t120)  # inertial moment on lower3 about its pivot (N m)
        t121 = (0.5)*l42
        t122 = sphi4*t121
        t123 = cphi4*t121
        F_lower4_x = -m44*(aB4_x - phidd4*t123 + t100*t122)  # inertial force on lower4 (N)
        t124 = aB4_y + g
        F_lower4_y = -m44*(-t101*t121 - t102*t121 + t124)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-aB4_x*t123 - t122*t124)  # inertial moment on lower4 about its pivot (N m)
        t125 = (0.5)*l52
        t126 = sphi5*t125
        t127 = cphi5*t125
        F_lower5_x = -m45*(aB5_x - phidd5*t127 + t105*t126)  # inertial force on lower5 (N)
        t128 = aB5_y + g
        F_lower5_y = -m45*(-t106*t125 - t107*t125 + t128)  # inertial force on lower5 (N)
        M_lower5 = -I45*phidd5 - m45*(-aB5_x*t127 - t126*t128)  # inertial moment on lower5 about its pivot (N m)
        # Eqs. 40-41
        t129 = (0.5)*l0
        t130 = sa*t129
        t131 = ca*t129
        F_platform_x = -mN*(-alphadd*t131 + t130*t59 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t130 + g - t131*t59 - t60)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t130*(g + ydd) - t131*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t132 = on11*t62 + on12*t64
        t133 = on21*t62 + on22*t64
        t134 = on31*t62 + on32*t64
        t135 = on41*t62 + on42*t64
        t136 = on51*t62 + on52*t64
        t137 = t35*(cphi1 + sphi1*t132)
        t138 = t36*(cphi2 + sphi2*t133)
        t139 = t37*(cphi3 + sphi3*t134)
        t140 = t38*(cphi4 + sphi4*t135)
        t141 = t39*(cphi5 + sphi5*t136)
        Q_x = F_link1_y*sb1*t41 + F_link2_y*sb2*t45 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_lower5_x - F_platform_x + F_slider1_y*sb1*t41 + F_slider2_y*sb2*t45 + F_upper1_y*t132 + F_upper2_y*t133 + F_upper3_y*t134 + F_upper4_y*t135 + F_upper5_y*t136 - M_link1*t44 - M_link2*t48 - M_lower1*t137 - M_lower2*t138 - M_lower3*t139 - M_lower4*t140 - M_lower5*t141 - M_upper1*t137 - M_upper2*t138 - M_upper3*t139 - M_upper4*t140 - M_upper5*t141  # generalized force on x (N)
        t142 = on11 + on12
        t143 = on21 + on22
        t144 = on31 + on32
        t145 = on41 + on42
        t146 = on51 + on52
        t147 = t66*(1.0 - t142)
        t148 = t69*(1.0 - t143)
        t149 = t72*(1.0 - t144)
        t150 = t75*(1.0 - t145)
        t151 = t78*(1.0 - t146)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_lower5_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t142 - F_upper2_y*t143 - F_upper3_y*t144 - F_upper4_y*t145 - F_upper5_y*t146 - M_lower1*t147 - M_lower2*t148 - M_lower3*t149 - M_lower4*t150 - M_lower5*t151 - M_upper1*t147 - M_upper2*t148 - M_upper3*t149 - M_upper4*t150 - M_upper5*t151  # generalized force on y (N)
        t152 = t35*(-cphi1*t5 + sphi1*t2)
        t153 = t36*(-cphi2*t11 + sphi2*t8)
        t154 = t37*(-cphi3*t17 + sphi3*t14)
        t155 = t38*(-cphi4*t23 + sphi4*t20)
        t156 = t39*(-cphi5*t29 + sphi5*t26)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 + F_lower4_x*t23 - F_lower4_y*t20 + F_lower5_x*t29 - F_lower5_y*t26 - M_lower1*t152 - M_lower2*t153 - M_lower3*t154 - M_lower4*t155 - M_lower5*t156 - M_platform - M_upper1*t152 - M_upper2*t153 - M_upper3*t154 - M_upper4*t155 - M_upper5*t156  # generalized force on alpha (N m)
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
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on51 = theta[68]
    on52 = theta[69]
    a5x = theta[70]
    a5y = theta[71]
    b5x = theta[72]
    b5y = theta[73]
    l51 = theta[74]
    l52 = theta[75]
    m35 = theta[76]
    m45 = theta[77]
    I35 = theta[78]
    I45 = theta[79]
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
        t8 = b5x*ca - b5y*sa
        B5_x = t8 + x  # position of strut 5's platform joint B_5 (m)
        t9 = b5x*sa + b5y*ca
        B5_y = t9 + y  # position of strut 5's platform joint B_5 (m)
        # Eq. 2
        t10 = 1.0/L1
        t11 = (0.5)*d
        sb1 = t10*(t11 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t12 = 1.0/L2
        sb2 = t12*(-t11 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t11 + on12*t11  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t11 + on22*t11  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t11 + on32*t11  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t11 + on42*t11  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t11 + on52*t11  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t13 = 1.0/l1
        sphi1 = -BE1_x*t13  # sin(phi_1)
        cphi1 = BE1_y*t13  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t14 = 1.0/l2
        sphi2 = -BE2_x*t14  # sin(phi_2)
        cphi2 = BE2_y*t14  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t15 = 1.0/l3
        sphi3 = -BE3_x*t15  # sin(phi_3)
        cphi3 = BE3_y*t15  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t16 = 1.0/l4
        sphi4 = -BE4_x*t16  # sin(phi_4)
        cphi4 = BE4_y*t16  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t17 = 1.0/l5
        sphi5 = -BE5_x*t17  # sin(phi_5)
        cphi5 = BE5_y*t17  # cos(phi_5)
        # Eq. 29
        t18 = 1.0/cb1
        t19 = t10*t18
        bdd1_m0 = t19  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t20 = sb1*t18
        qdd1_m0 = -t20  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t21 = 1.0/cb2
        t22 = t12*t21
        bdd2_m0 = t22  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t23 = sb2*t21
        qdd2_m0 = -t23  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t24 = cphi1*t13
        t25 = on11*qdd1_m0 + on12*qdd2_m0
        t26 = sphi1*t13
        phidd1_m0 = t24 - t25*t26  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t27 = cphi2*t14
        t28 = on21*qdd1_m0 + on22*qdd2_m0
        t29 = sphi2*t14
        phidd2_m0 = t27 - t28*t29  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = cphi3*t15
        t31 = on31*qdd1_m0 + on32*qdd2_m0
        t32 = sphi3*t15
        phidd3_m0 = t30 - t31*t32  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = cphi4*t16
        t34 = on41*qdd1_m0 + on42*qdd2_m0
        t35 = sphi4*t16
        phidd4_m0 = t33 - t34*t35  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = cphi5*t17
        t37 = on51*qdd1_m0 + on52*qdd2_m0
        t38 = sphi5*t17
        phidd5_m0 = t36 - t37*t38  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t25  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t28  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = t31  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE4_y_m0 = t34  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE5_y_m0 = t37  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t39 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t39 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t40 = m21*t39
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t40  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t41 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t41 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t42 = m22*t41
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t42  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t43 = (0.5)*phidd1_m0
        t44 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t43*t44)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t45 = m31*t44
        t46 = (0.5)*t45
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t46  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t47 = (0.5)*phidd2_m0
        t48 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t47*t48)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t49 = m32*t48
        t50 = (0.5)*t49
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t50  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t51 = (0.5)*phidd3_m0
        t52 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t51*t52)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t53 = m33*t52
        t54 = (0.5)*t53
        M_upper3_m0 = -I33*phidd3_m0 - aE3_y_m0*t54  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t55 = (0.5)*phidd4_m0
        t56 = l41*sphi4
        F_upper4_y_m0 = -m34*(aE4_y_m0 + t55*t56)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t57 = m34*t56
        t58 = (0.5)*t57
        M_upper4_m0 = -I34*phidd4_m0 - aE4_y_m0*t58  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t59 = (0.5)*phidd5_m0
        t60 = l51*sphi5
        F_upper5_y_m0 = -m35*(aE5_y_m0 + t59*t60)  # inertial force on upper5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t61 = m35*t60
        t62 = (0.5)*t61
        M_upper5_m0 = -I35*phidd5_m0 - aE5_y_m0*t62  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t63 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t43*t63 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t64 = l12*sphi1
        F_lower1_y_m0 = m41*t43*t64  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t65 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t47*t65 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t66 = l22*sphi2
        F_lower2_y_m0 = m42*t47*t66  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t67 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t51*t67 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t68 = l32*sphi3
        F_lower3_y_m0 = m43*t51*t68  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t69 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t55*t69 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t70 = l42*sphi4
        F_lower4_y_m0 = m44*t55*t70  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t71 = cphi5*l52
        F_lower5_x_m0 = -m45*(-t59*t71 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t72 = l52*sphi5
        F_lower5_y_m0 = m45*t59*t72  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower5_m0 = -I45*phidd5_m0 + (0.5)*cphi5*l52*m45  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t73 = -mN
        F_platform_x_m0 = t73  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t74 = (0.5)*l0*mN
        t75 = ca*t74
        M_platform_m0 = t75  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t76 = on11*t20 + on12*t23
        t77 = on21*t20 + on22*t23
        t78 = on31*t20 + on32*t23
        t79 = on41*t20 + on42*t23
        t80 = on51*t20 + on52*t23
        t81 = t13*(cphi1 + sphi1*t76)
        t82 = t14*(cphi2 + sphi2*t77)
        t83 = t15*(cphi3 + sphi3*t78)
        t84 = t16*(cphi4 + sphi4*t79)
        t85 = t17*(cphi5 + sphi5*t80)
        Q_x_m0 = F_link1_y_m0*sb1*t18 + F_link2_y_m0*sb2*t21 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_lower5_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t18 + F_slider2_y_m0*sb2*t21 + F_upper1_y_m0*t76 + F_upper2_y_m0*t77 + F_upper3_y_m0*t78 + F_upper4_y_m0*t79 + F_upper5_y_m0*t80 - M_link1_m0*t19 - M_link2_m0*t22 - M_lower1_m0*t81 - M_lower2_m0*t82 - M_lower3_m0*t83 - M_lower4_m0*t84 - M_lower5_m0*t85 - M_upper1_m0*t81 - M_upper2_m0*t82 - M_upper3_m0*t83 - M_upper4_m0*t84 - M_upper5_m0*t85  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t86 = on11 + on12
        t87 = on21 + on22
        t88 = on31 + on32
        t89 = on41 + on42
        t90 = on51 + on52
        t91 = t26*(1.0 - t86)
        t92 = t29*(1.0 - t87)
        t93 = t32*(1.0 - t88)
        t94 = t35*(1.0 - t89)
        t95 = t38*(1.0 - t90)
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_lower5_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t86 - F_upper2_y_m0*t87 - F_upper3_y_m0*t88 - F_upper4_y_m0*t89 - F_upper5_y_m0*t90 - M_lower1_m0*t91 - M_lower2_m0*t92 - M_lower3_m0*t93 - M_lower4_m0*t94 - M_lower5_m0*t95 - M_upper1_m0*t91 - M_upper2_m0*t92 - M_upper3_m0*t93 - M_upper4_m0*t94 - M_upper5_m0*t95  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t96 = t13*(-cphi1*t1 + sphi1*t0)
        t97 = t14*(-cphi2*t3 + sphi2*t2)
        t98 = t15*(-cphi3*t5 + sphi3*t4)
        t99 = t16*(-cphi4*t7 + sphi4*t6)
        t100 = t17*(-cphi5*t9 + sphi5*t8)
        Q_alpha_m0 = F_lower1_x_m0*t1 - F_lower1_y_m0*t0 + F_lower2_x_m0*t3 - F_lower2_y_m0*t2 + F_lower3_x_m0*t5 - F_lower3_y_m0*t4 + F_lower4_x_m0*t7 - F_lower4_y_m0*t6 + F_lower5_x_m0*t9 - F_lower5_y_m0*t8 - M_lower1_m0*t96 - M_lower2_m0*t97 - M_lower3_m0*t98 - M_lower4_m0*t99 - M_lower5_m0*t100 - M_platform_m0 - M_upper1_m0*t96 - M_upper2_m0*t97 - M_upper3_m0*t98 - M_upper4_m0*t99 - M_upper5_m0*t100  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t13 - t26*t86  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t14 - t29*t87  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = sphi3*t15 - t32*t88  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd4_m1 = sphi4*t16 - t35*t89  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd5_m1 = sphi5*t17 - t38*t90  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t86  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t87  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t88  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE4_y_m1 = t89  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE5_y_m1 = t90  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t40  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t42  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t101 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t101*t44)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t46  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t102 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t102*t48)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t50  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t103 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t103*t52)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t54  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t104 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(aE4_y_m1 + t104*t56)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper4_m1 = -I34*phidd4_m1 - aE4_y_m1*t58  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t105 = (0.5)*phidd5_m1
        F_upper5_y_m1 = -m35*(aE5_y_m1 + t105*t60)  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper5_m1 = -I35*phidd5_m1 - aE5_y_m1*t62  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t63  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t101*t64 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t65  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t102*t66 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t67  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t103*t68 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t69  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t104*t70 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_x_m1 = (0.5)*m45*phidd5_m1*t71  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_y_m1 = -m45*(-t105*t72 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower5_m1 = -I45*phidd5_m1 + (0.5)*l52*m45*sphi5  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t73  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t106 = sa*t74
        M_platform_m1 = t106  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t18 + F_link2_y_m1*sb2*t21 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 - F_lower5_x_m1 + F_slider1_y_m1*sb1*t18 + F_slider2_y_m1*sb2*t21 + F_upper1_y_m1*t76 + F_upper2_y_m1*t77 + F_upper3_y_m1*t78 + F_upper4_y_m1*t79 + F_upper5_y_m1*t80 - M_link1_m1*t19 - M_link2_m1*t22 - M_lower1_m1*t81 - M_lower2_m1*t82 - M_lower3_m1*t83 - M_lower4_m1*t84 - M_lower5_m1*t85 - M_upper1_m1*t81 - M_upper2_m1*t82 - M_upper3_m1*t83 - M_upper4_m1*t84 - M_upper5_m1*t85  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_lower5_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t86 - F_upper2_y_m1*t87 - F_upper3_y_m1*t88 - F_upper4_y_m1*t89 - F_upper5_y_m1*t90 - M_lower1_m1*t91 - M_lower2_m1*t92 - M_lower3_m1*t93 - M_lower4_m1*t94 - M_lower5_m1*t95 - M_upper1_m1*t91 - M_upper2_m1*t92 - M_upper3_m1*t93 - M_upper4_m1*t94 - M_upper5_m1*t95  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t1 - F_lower1_y_m1*t0 + F_lower2_x_m1*t3 - F_lower2_y_m1*t2 + F_lower3_x_m1*t5 - F_lower3_y_m1*t4 + F_lower4_x_m1*t7 - F_lower4_y_m1*t6 + F_lower5_x_m1*t9 - F_lower5_y_m1*t8 - M_lower1_m1*t96 - M_lower2_m1*t97 - M_lower3_m1*t98 - M_lower4_m1*t99 - M_lower5_m1*t100 - M_platform_m1 - M_upper1_m1*t96 - M_upper2_m1*t97 - M_upper3_m1*t98 - M_upper4_m1*t99 - M_upper5_m1*t100  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t1  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t0  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t3  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t2  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -t5  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = t4  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_x_m2 = -t7  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_y_m2 = t6  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB5_x_m2 = -t9  # acceleration of B5 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB5_y_m2 = t8  # acceleration of B5 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t24 + aB1_y_m2*t26  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t27 + aB2_y_m2*t29  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*t30 + aB3_y_m2*t32  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd4_m2 = aB4_x_m2*t33 + aB4_y_m2*t35  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd5_m2 = aB5_x_m2*t36 + aB5_y_m2*t38  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t107 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -t107*t45  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t108 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -t108*t49  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t109 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -t109*t53  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t110 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -t110*t57  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t111 = (0.5)*phidd5_m2
        F_upper5_y_m2 = -t111*t61  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper5_m2 = -I35*phidd5_m2  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t107*t63)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t107*t64)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-0.5*aB1_x_m2*t63 - 0.5*aB1_y_m2*t64)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t108*t65)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t108*t66)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-0.5*aB2_x_m2*t65 - 0.5*aB2_y_m2*t66)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t109*t67)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t109*t68)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-0.5*aB3_x_m2*t67 - 0.5*aB3_y_m2*t68)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t110*t69)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t110*t70)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-0.5*aB4_x_m2*t69 - 0.5*aB4_y_m2*t70)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_x_m2 = -m45*(aB5_x_m2 - t111*t71)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_y_m2 = -m45*(aB5_y_m2 - t111*t72)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower5_m2 = -I45*phidd5_m2 - m45*(-0.5*aB5_x_m2*t71 - 0.5*aB5_y_m2*t72)  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t75  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t106  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_lower5_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t76 + F_upper2_y_m2*t77 + F_upper3_y_m2*t78 + F_upper4_y_m2*t79 + F_upper5_y_m2*t80 - M_lower1_m2*t81 - M_lower2_m2*t82 - M_lower3_m2*t83 - M_lower4_m2*t84 - M_lower5_m2*t85 - M_upper1_m2*t81 - M_upper2_m2*t82 - M_upper3_m2*t83 - M_upper4_m2*t84 - M_upper5_m2*t85  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_lower5_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t86 - F_upper2_y_m2*t87 - F_upper3_y_m2*t88 - F_upper4_y_m2*t89 - F_upper5_y_m2*t90 - M_lower1_m2*t91 - M_lower2_m2*t92 - M_lower3_m2*t93 - M_lower4_m2*t94 - M_lower5_m2*t95 - M_upper1_m2*t91 - M_upper2_m2*t92 - M_upper3_m2*t93 - M_upper4_m2*t94 - M_upper5_m2*t95  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t1 - F_lower1_y_m2*t0 + F_lower2_x_m2*t3 - F_lower2_y_m2*t2 + F_lower3_x_m2*t5 - F_lower3_y_m2*t4 + F_lower4_x_m2*t7 - F_lower4_y_m2*t6 + F_lower5_x_m2*t9 - F_lower5_y_m2*t8 - M_lower1_m2*t96 - M_lower2_m2*t97 - M_lower3_m2*t98 - M_lower4_m2*t99 - M_lower5_m2*t100 - M_platform_m2 - M_upper1_m2*t96 - M_upper2_m2*t97 - M_upper3_m2*t98 - M_upper4_m2*t99 - M_upper5_m2*t100  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on51 = theta[68]
    on52 = theta[69]
    a5x = theta[70]
    a5y = theta[71]
    b5x = theta[72]
    b5y = theta[73]
    l51 = theta[74]
    l52 = theta[75]
    m35 = theta[76]
    m45 = theta[77]
    I35 = theta[78]
    I45 = theta[79]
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
        t24 = b5x*ca
        t25 = b5y*sa
        t26 = t24 - t25
        B5_x = t26 + x  # position of strut 5's platform joint B_5 (m)
        t27 = b5x*sa
        t28 = b5y*ca
        t29 = t27 + t28
        B5_y = t29 + y  # position of strut 5's platform joint B_5 (m)
        # Eq. 2
        t30 = 1.0/L1
        t31 = (0.5)*d
        sb1 = t30*(t31 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t32 = L1*cb1
        q1 = t32 + y  # slider 1 position (m)
        # Eq. 2
        t33 = 1.0/L2
        sb2 = t33*(-t31 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t34 = L2*cb2
        q2 = t34 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t31 + on12*t31  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t31 + on22*t31  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t31 + on32*t31  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t31 + on42*t31  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t31 + on52*t31  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t35 = 1.0/l1
        sphi1 = -BE1_x*t35  # sin(phi_1)
        cphi1 = BE1_y*t35  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t36 = 1.0/l2
        sphi2 = -BE2_x*t36  # sin(phi_2)
        cphi2 = BE2_y*t36  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t37 = 1.0/l3
        sphi3 = -BE3_x*t37  # sin(phi_3)
        cphi3 = BE3_y*t37  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t38 = 1.0/l4
        sphi4 = -BE4_x*t38  # sin(phi_4)
        cphi4 = BE4_y*t38  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t39 = 1.0/l5
        sphi5 = -BE5_x*t39  # sin(phi_5)
        cphi5 = BE5_y*t39  # cos(phi_5)
        # Eq. 9
        t40 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t40  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t40  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t40  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t40  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*t27 - alphad*t28 - t40  # velocity of B5 (m/s)
        vB5_y = alphad*t24 - alphad*t25 + yd  # velocity of B5 (m/s)
        # Eq. 10
        t41 = 1.0/cb1
        t42 = sb1*xd
        t43 = cb1*yd - t42
        qd1 = t41*t43  # slider 1 rate (m/s)
        # Eq. 11
        t44 = t30*t41
        bd1 = t44*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t45 = 1.0/cb2
        t46 = sb2*xd
        t47 = cb2*yd - t46
        qd2 = t45*t47  # slider 2 rate (m/s)
        # Eq. 11
        t48 = t33*t45
        bd2 = t48*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        # Eq. 12
        t49 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t49  # strut 1 stretch rate (m/s)
        # Eq. 13
        t50 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t35*t50  # d phi_1/dt (rad/s)
        # Eq. 12
        t51 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t51  # strut 2 stretch rate (m/s)
        # Eq. 13
        t52 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t36*t52  # d phi_2/dt (rad/s)
        # Eq. 12
        t53 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t53  # strut 3 stretch rate (m/s)
        # Eq. 13
        t54 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t37*t54  # d phi_3/dt (rad/s)
        # Eq. 12
        t55 = sphi4*vB4_x
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + t55  # strut 4 stretch rate (m/s)
        # Eq. 13
        t56 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t38*t56  # d phi_4/dt (rad/s)
        # Eq. 12
        t57 = sphi5*vB5_x
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + t57  # strut 5 stretch rate (m/s)
        # Eq. 13
        t58 = cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y
        phid5 = t39*t58  # d phi_5/dt (rad/s)
        # Eq. 26
        t59 = (alphad*alphad)
        aB1_x_c = b1y*sa*t59 - t0*t59  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -t3*t59 - t4*t59  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = b2y*sa*t59 - t59*t6  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -t10*t59 - t59*t9  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB3_x_c = b3y*sa*t59 - t12*t59  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB3_y_c = -t15*t59 - t16*t59  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB4_x_c = b4y*sa*t59 - t18*t59  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB4_y_c = -t21*t59 - t22*t59  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB5_x_c = b5y*sa*t59 - t24*t59  # acceleration of B5 (m/s^2), at pddot = 0, g = 0
        aB5_y_c = -t27*t59 - t28*t59  # acceleration of B5 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t60 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t30*t42*t60  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t41*yd - t43*t60) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t61 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t33*t46*t61  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t45*yd - t47*t61) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t62 = cphi1*t35
        t63 = sphi1*t35
        t64 = on11*qdd1_c + on12*qdd2_c
        phidd1_c = aB1_x_c*t62 + aB1_y_c*t63 - phid1*t35*t49 + phid1*t62*(vB1_y - vE1_y) - t63*t64 - ld1*t50/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t65 = cphi2*t36
        t66 = sphi2*t36
        t67 = on21*qdd1_c + on22*qdd2_c
        phidd2_c = aB2_x_c*t65 + aB2_y_c*t66 - phid2*t36*t51 + phid2*t65*(vB2_y - vE2_y) - t66*t67 - ld2*t52/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t68 = cphi3*t37
        t69 = sphi3*t37
        t70 = on31*qdd1_c + on32*qdd2_c
        phidd3_c = aB3_x_c*t68 + aB3_y_c*t69 - phid3*t37*t53 + phid3*t68*(vB3_y - vE3_y) - t69*t70 - ld3*t54/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        t71 = cphi4*t38
        t72 = sphi4*t38
        t73 = on41*qdd1_c + on42*qdd2_c
        phidd4_c = aB4_x_c*t71 + aB4_y_c*t72 - phid4*t38*t55 + phid4*t71*(vB4_y - vE4_y) - t72*t73 - ld4*t56/(l4*l4)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0, g = 0
        t74 = cphi5*t39
        t75 = sphi5*t39
        t76 = on51*qdd1_c + on52*qdd2_c
        phidd5_c = aB5_x_c*t74 + aB5_y_c*t75 - phid5*t39*t57 + phid5*t74*(vB5_y - vE5_y) - t75*t76 - ld5*t58/(l5*l5)  # d2 phi_5/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 31
        aE1_y_c = t64  # acceleration of E_1 (m/s^2), at pddot = 0, g = 0
        aE2_y_c = t67  # acceleration of E_2 (m/s^2), at pddot = 0, g = 0
        aE3_y_c = t70  # acceleration of E_3 (m/s^2), at pddot = 0, g = 0
        aE4_y_c = t73  # acceleration of E_4 (m/s^2), at pddot = 0, g = 0
        aE5_y_c = t76  # acceleration of E_5 (m/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t77 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t32 + bdd1_c*t77 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t77  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t78 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t34 + bdd2_c*t78 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t78  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t79 = (0.5)*l11
        t80 = (phid1*phid1)
        t81 = cphi1*t80
        t82 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(aE1_y_c + t79*t81 + t79*t82)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - aE1_y_c*m31*sphi1*t79  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t83 = (0.5)*l21
        t84 = (phid2*phid2)
        t85 = cphi2*t84
        t86 = phidd2_c*sphi2
        F_upper2_y_c = -m32*(aE2_y_c + t83*t85 + t83*t86)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - aE2_y_c*m32*sphi2*t83  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        t87 = (0.5)*l31
        t88 = (phid3*phid3)
        t89 = cphi3*t88
        t90 = phidd3_c*sphi3
        F_upper3_y_c = -m33*(aE3_y_c + t87*t89 + t87*t90)  # inertial force on upper3 (N), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c - aE3_y_c*m33*sphi3*t87  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        t91 = (0.5)*l41
        t92 = (phid4*phid4)
        t93 = cphi4*t92
        t94 = phidd4_c*sphi4
        F_upper4_y_c = -m34*(aE4_y_c + t91*t93 + t91*t94)  # inertial force on upper4 (N), at pddot = 0, g = 0
        M_upper4_c = -I34*phidd4_c - aE4_y_c*m34*sphi4*t91  # inertial moment on upper4 about its pivot (N m), at pddot = 0, g = 0
        t95 = (0.5)*l51
        t96 = (phid5*phid5)
        t97 = cphi5*t96
        t98 = phidd5_c*sphi5
        F_upper5_y_c = -m35*(aE5_y_c + t95*t97 + t95*t98)  # inertial force on upper5 (N), at pddot = 0, g = 0
        M_upper5_c = -I35*phidd5_c - aE5_y_c*m35*sphi5*t95  # inertial moment on upper5 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t99 = (0.5)*l12
        t100 = sphi1*t99
        t101 = cphi1*t99
        F_lower1_x_c = -m41*(aB1_x_c - phidd1_c*t101 + t100*t80)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t81*t99 - t82*t99)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_x_c*t101 - aB1_y_c*t100)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t102 = (0.5)*l22
        t103 = sphi2*t102
        t104 = cphi2*t102
        F_lower2_x_c = -m42*(aB2_x_c - phidd2_c*t104 + t103*t84)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t102*t85 - t102*t86)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_x_c*t104 - aB2_y_c*t103)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t105 = (0.5)*l32
        t106 = sphi3*t105
        t107 = cphi3*t105
        F_lower3_x_c = -m43*(aB3_x_c - phidd3_c*t107 + t106*t88)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(aB3_y_c - t105*t89 - t105*t90)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB3_x_c*t107 - aB3_y_c*t106)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        t108 = (0.5)*l42
        t109 = sphi4*t108
        t110 = cphi4*t108
        F_lower4_x_c = -m44*(aB4_x_c - phidd4_c*t110 + t109*t92)  # inertial force on lower4 (N), at pddot = 0, g = 0
        F_lower4_y_c = -m44*(aB4_y_c - t108*t93 - t108*t94)  # inertial force on lower4 (N), at pddot = 0, g = 0
        M_lower4_c = -I44*phidd4_c - m44*(-aB4_x_c*t110 - aB4_y_c*t109)  # inertial moment on lower4 about its pivot (N m), at pddot = 0, g = 0
        t111 = (0.5)*l52
        t112 = sphi5*t111
        t113 = cphi5*t111
        F_lower5_x_c = -m45*(aB5_x_c - phidd5_c*t113 + t112*t96)  # inertial force on lower5 (N), at pddot = 0, g = 0
        F_lower5_y_c = -m45*(aB5_y_c - t111*t97 - t111*t98)  # inertial force on lower5 (N), at pddot = 0, g = 0
        M_lower5_c = -I45*phidd5_c - m45*(-aB5_x_c*t113 - aB5_y_c*t112)  # inertial moment on lower5 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t114 = (0.5)*l0*mN*t59
        F_platform_x_c = -sa*t114  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t114  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t115 = sb1*t41
        t116 = sb2*t45
        t117 = on11*t115 + on12*t116
        t118 = on21*t115 + on22*t116
        t119 = on31*t115 + on32*t116
        t120 = on41*t115 + on42*t116
        t121 = on51*t115 + on52*t116
        t122 = t35*(cphi1 + sphi1*t117)
        t123 = t36*(cphi2 + sphi2*t118)
        t124 = t37*(cphi3 + sphi3*t119)
        t125 = t38*(cphi4 + sphi4*t120)
        t126 = t39*(cphi5 + sphi5*t121)
        Q_x_c = F_link1_y_c*sb1*t41 + F_link2_y_c*sb2*t45 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_lower4_x_c - F_lower5_x_c - F_platform_x_c + F_slider1_y_c*sb1*t41 + F_slider2_y_c*sb2*t45 + F_upper1_y_c*t117 + F_upper2_y_c*t118 + F_upper3_y_c*t119 + F_upper4_y_c*t120 + F_upper5_y_c*t121 - M_link1_c*t44 - M_link2_c*t48 - M_lower1_c*t122 - M_lower2_c*t123 - M_lower3_c*t124 - M_lower4_c*t125 - M_lower5_c*t126 - M_upper1_c*t122 - M_upper2_c*t123 - M_upper3_c*t124 - M_upper4_c*t125 - M_upper5_c*t126  # generalized force on x (N), at pddot = 0, g = 0
        t127 = on11 + on12
        t128 = on21 + on22
        t129 = on31 + on32
        t130 = on41 + on42
        t131 = on51 + on52
        t132 = t63*(1.0 - t127)
        t133 = t66*(1.0 - t128)
        t134 = t69*(1.0 - t129)
        t135 = t72*(1.0 - t130)
        t136 = t75*(1.0 - t131)
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_lower4_y_c - F_lower5_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t127 - F_upper2_y_c*t128 - F_upper3_y_c*t129 - F_upper4_y_c*t130 - F_upper5_y_c*t131 - M_lower1_c*t132 - M_lower2_c*t133 - M_lower3_c*t134 - M_lower4_c*t135 - M_lower5_c*t136 - M_upper1_c*t132 - M_upper2_c*t133 - M_upper3_c*t134 - M_upper4_c*t135 - M_upper5_c*t136  # generalized force on y (N), at pddot = 0, g = 0
        t137 = t35*(-cphi1*t5 + sphi1*t2)
        t138 = t36*(-cphi2*t11 + sphi2*t8)
        t139 = t37*(-cphi3*t17 + sphi3*t14)
        t140 = t38*(-cphi4*t23 + sphi4*t20)
        t141 = t39*(-cphi5*t29 + sphi5*t26)
        Q_alpha_c = F_lower1_x_c*t5 - F_lower1_y_c*t2 + F_lower2_x_c*t11 - F_lower2_y_c*t8 + F_lower3_x_c*t17 - F_lower3_y_c*t14 + F_lower4_x_c*t23 - F_lower4_y_c*t20 + F_lower5_x_c*t29 - F_lower5_y_c*t26 - M_lower1_c*t137 - M_lower2_c*t138 - M_lower3_c*t139 - M_lower4_c*t140 - M_lower5_c*t141 - M_upper1_c*t137 - M_upper2_c*t138 - M_upper3_c*t139 - M_upper4_c*t140 - M_upper5_c*t141  # generalized force on alpha (N m), at pddot = 0, g = 0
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
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on51 = theta[68]
    on52 = theta[69]
    a5x = theta[70]
    a5y = theta[71]
    b5x = theta[72]
    b5y = theta[73]
    l51 = theta[74]
    l52 = theta[75]
    m35 = theta[76]
    m45 = theta[77]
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
        t8 = b5x*ca - b5y*sa
        B5_x = t8 + x  # position of strut 5's platform joint B_5 (m)
        t9 = b5x*sa + b5y*ca
        B5_y = t9 + y  # position of strut 5's platform joint B_5 (m)
        # Eq. 2
        t10 = 1.0/L1
        t11 = (0.5)*d
        sb1 = t10*(t11 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t12 = 1.0/L2
        sb2 = t12*(-t11 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t11 + on12*t11  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t11 + on22*t11  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t11 + on32*t11  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t11 + on42*t11  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t11 + on52*t11  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t13 = 1.0/l1
        sphi1 = -BE1_x*t13  # sin(phi_1)
        cphi1 = BE1_y*t13  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t14 = 1.0/l2
        sphi2 = -BE2_x*t14  # sin(phi_2)
        cphi2 = BE2_y*t14  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t15 = 1.0/l3
        sphi3 = -BE3_x*t15  # sin(phi_3)
        cphi3 = BE3_y*t15  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t16 = 1.0/l4
        sphi4 = -BE4_x*t16  # sin(phi_4)
        cphi4 = BE4_y*t16  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t17 = 1.0/l5
        sphi5 = -BE5_x*t17  # sin(phi_5)
        cphi5 = BE5_y*t17  # cos(phi_5)
        # Eqs. 32-33
        F_slider1_y_g = -g*m11  # inertial force on slider1 (N), at pdot = 0, pddot = 0
        F_slider2_y_g = -g*m12  # inertial force on slider2 (N), at pdot = 0, pddot = 0
        # Eqs. 34-35
        t18 = g*m21
        F_link1_y_g = -t18  # inertial force on link1 (N), at pdot = 0, pddot = 0
        M_link1_g = -0.5*L1*sb1*t18  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = 0
        t19 = g*m22
        F_link2_y_g = -t19  # inertial force on link2 (N), at pdot = 0, pddot = 0
        M_link2_g = -0.5*L2*sb2*t19  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 36-37
        t20 = g*m31
        F_upper1_y_g = -t20  # inertial force on upper1 (N), at pdot = 0, pddot = 0
        t21 = (0.5)*sphi1
        M_upper1_g = -l11*t20*t21  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = 0
        t22 = g*m32
        F_upper2_y_g = -t22  # inertial force on upper2 (N), at pdot = 0, pddot = 0
        t23 = (0.5)*sphi2
        M_upper2_g = -l21*t22*t23  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = 0
        t24 = g*m33
        F_upper3_y_g = -t24  # inertial force on upper3 (N), at pdot = 0, pddot = 0
        t25 = (0.5)*sphi3
        M_upper3_g = -l31*t24*t25  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = 0
        t26 = g*m34
        F_upper4_y_g = -t26  # inertial force on upper4 (N), at pdot = 0, pddot = 0
        t27 = (0.5)*sphi4
        M_upper4_g = -l41*t26*t27  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = 0
        t28 = g*m35
        F_upper5_y_g = -t28  # inertial force on upper5 (N), at pdot = 0, pddot = 0
        t29 = (0.5)*sphi5
        M_upper5_g = -l51*t28*t29  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t30 = g*m41
        F_lower1_y_g = -t30  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t21*t30  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        t31 = g*m42
        F_lower2_y_g = -t31  # inertial force on lower2 (N), at pdot = 0, pddot = 0
        M_lower2_g = l22*t23*t31  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = 0
        t32 = g*m43
        F_lower3_y_g = -t32  # inertial force on lower3 (N), at pdot = 0, pddot = 0
        M_lower3_g = l32*t25*t32  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = 0
        t33 = g*m44
        F_lower4_y_g = -t33  # inertial force on lower4 (N), at pdot = 0, pddot = 0
        M_lower4_g = l42*t27*t33  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = 0
        t34 = g*m45
        F_lower5_y_g = -t34  # inertial force on lower5 (N), at pdot = 0, pddot = 0
        M_lower5_g = l52*t29*t34  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 40-41
        t35 = g*mN
        F_platform_y_g = -t35  # inertial force on platform (N), at pdot = 0, pddot = 0
        M_platform_g = (0.5)*l0*sa*t35  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = 0
        # Eq. 43
        t36 = 1.0/cb1
        t38 = 1.0/cb2
        t37 = sb1*t36
        t39 = sb2*t38
        t40 = on11*t37 + on12*t39
        t41 = on21*t37 + on22*t39
        t42 = on31*t37 + on32*t39
        t43 = on41*t37 + on42*t39
        t44 = on51*t37 + on52*t39
        t45 = t13*(cphi1 + sphi1*t40)
        t46 = t14*(cphi2 + sphi2*t41)
        t47 = t15*(cphi3 + sphi3*t42)
        t48 = t16*(cphi4 + sphi4*t43)
        t49 = t17*(cphi5 + sphi5*t44)
        Q_x_g = F_link1_y_g*sb1*t36 + F_link2_y_g*sb2*t38 + F_slider1_y_g*sb1*t36 + F_slider2_y_g*sb2*t38 + F_upper1_y_g*t40 + F_upper2_y_g*t41 + F_upper3_y_g*t42 + F_upper4_y_g*t43 + F_upper5_y_g*t44 - M_link1_g*t10*t36 - M_link2_g*t12*t38 - M_lower1_g*t45 - M_lower2_g*t46 - M_lower3_g*t47 - M_lower4_g*t48 - M_lower5_g*t49 - M_upper1_g*t45 - M_upper2_g*t46 - M_upper3_g*t47 - M_upper4_g*t48 - M_upper5_g*t49  # generalized force on x (N), at pdot = 0, pddot = 0
        t50 = on11 + on12
        t51 = on21 + on22
        t52 = on31 + on32
        t53 = on41 + on42
        t54 = on51 + on52
        t55 = sphi1*t13*(1.0 - t50)
        t56 = sphi2*t14*(1.0 - t51)
        t57 = sphi3*t15*(1.0 - t52)
        t58 = sphi4*t16*(1.0 - t53)
        t59 = sphi5*t17*(1.0 - t54)
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_lower4_y_g - F_lower5_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t50 - F_upper2_y_g*t51 - F_upper3_y_g*t52 - F_upper4_y_g*t53 - F_upper5_y_g*t54 - M_lower1_g*t55 - M_lower2_g*t56 - M_lower3_g*t57 - M_lower4_g*t58 - M_lower5_g*t59 - M_upper1_g*t55 - M_upper2_g*t56 - M_upper3_g*t57 - M_upper4_g*t58 - M_upper5_g*t59  # generalized force on y (N), at pdot = 0, pddot = 0
        t60 = t13*(-cphi1*t1 + sphi1*t0)
        t61 = t14*(-cphi2*t3 + sphi2*t2)
        t62 = t15*(-cphi3*t5 + sphi3*t4)
        t63 = t16*(-cphi4*t7 + sphi4*t6)
        t64 = t17*(-cphi5*t9 + sphi5*t8)
        Q_alpha_g = -F_lower1_y_g*t0 - F_lower2_y_g*t2 - F_lower3_y_g*t4 - F_lower4_y_g*t6 - F_lower5_y_g*t8 - M_lower1_g*t60 - M_lower2_g*t61 - M_lower3_g*t62 - M_lower4_g*t63 - M_lower5_g*t64 - M_platform_g - M_upper1_g*t60 - M_upper2_g*t61 - M_upper3_g*t62 - M_upper4_g*t63 - M_upper5_g*t64  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
