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
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t31  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t35 = 1.0/l1
        sphi1 = -BE1_x*t35  # sin(phi_1)
        cphi1 = BE1_y*t35  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t31  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t36 = 1.0/l2
        sphi2 = -BE2_x*t36  # sin(phi_2)
        cphi2 = BE2_y*t36  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t31  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t37 = 1.0/l3
        sphi3 = -BE3_x*t37  # sin(phi_3)
        cphi3 = BE3_y*t37  # cos(phi_3)
        BE4_x = -B4_x + a4x + (0.5)*d*on42 - on41*t31  # E_4 - B4 (m)
        BE4_y = -B4_y + a4y + on41*q1 + on42*q2  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t38 = 1.0/l4
        sphi4 = -BE4_x*t38  # sin(phi_4)
        cphi4 = BE4_y*t38  # cos(phi_4)
        BE5_x = -B5_x + a5x + (0.5)*d*on52 - on51*t31  # E_5 - B5 (m)
        BE5_y = -B5_y + a5y + on51*q1 + on52*q2  # E_5 - B5 (m)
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
        # Eq. 12
        t49 = sphi1*vB1_x
        t50 = on11*qd1
        t51 = on12*qd2
        ld1 = cphi1*t50 + cphi1*t51 - cphi1*vB1_y + t49  # strut 1 stretch rate (m/s)
        # Eq. 13
        t52 = cphi1*vB1_x - sphi1*t50 - sphi1*t51 + sphi1*vB1_y
        phid1 = t35*t52  # d phi_1/dt (rad/s)
        # Eq. 12
        t53 = sphi2*vB2_x
        t54 = on21*qd1
        t55 = on22*qd2
        ld2 = cphi2*t54 + cphi2*t55 - cphi2*vB2_y + t53  # strut 2 stretch rate (m/s)
        # Eq. 13
        t56 = cphi2*vB2_x - sphi2*t54 - sphi2*t55 + sphi2*vB2_y
        phid2 = t36*t56  # d phi_2/dt (rad/s)
        # Eq. 12
        t57 = sphi3*vB3_x
        t58 = on31*qd1
        t59 = on32*qd2
        ld3 = cphi3*t58 + cphi3*t59 - cphi3*vB3_y + t57  # strut 3 stretch rate (m/s)
        # Eq. 13
        t60 = cphi3*vB3_x - sphi3*t58 - sphi3*t59 + sphi3*vB3_y
        phid3 = t37*t60  # d phi_3/dt (rad/s)
        # Eq. 12
        t61 = sphi4*vB4_x
        t62 = on41*qd1
        t63 = on42*qd2
        ld4 = cphi4*t62 + cphi4*t63 - cphi4*vB4_y + t61  # strut 4 stretch rate (m/s)
        # Eq. 13
        t64 = cphi4*vB4_x - sphi4*t62 - sphi4*t63 + sphi4*vB4_y
        phid4 = t38*t64  # d phi_4/dt (rad/s)
        # Eq. 12
        t65 = sphi5*vB5_x
        t66 = on51*qd1
        t67 = on52*qd2
        ld5 = cphi5*t66 + cphi5*t67 - cphi5*vB5_y + t65  # strut 5 stretch rate (m/s)
        # Eq. 13
        t68 = cphi5*vB5_x - sphi5*t66 - sphi5*t67 + sphi5*vB5_y
        phid5 = t39*t68  # d phi_5/dt (rad/s)
        # Eq. 26
        t69 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t69 + t1*t69 + xdd  # acceleration of B1 (m/s^2)
        t70 = -ydd
        aB1_y = alphadd*t2 - t3*t69 - t4*t69 - t70  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t6*t69 + t69*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t69 - t69*t9 - t70  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t69 + t13*t69 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t69 - t16*t69 - t70  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t69 + t19*t69 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t69 - t22*t69 - t70  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*t29 - t24*t69 + t25*t69 + xdd  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*t26 - t27*t69 - t28*t69 - t70  # acceleration of B5 (m/s^2)
        # Eq. 29
        t71 = 1.0/(cb1*cb1)
        bdd1 = bd1*t30*t42*t71 + t44*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t72 = sb1*t41
        qdd1 = -bd1*sb1*(t41*yd - t43*t71) - bd1*xd - t70 - t72*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t73 = 1.0/(cb2*cb2)
        bdd2 = bd2*t33*t46*t73 + t48*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t74 = sb2*t45
        qdd2 = -bd2*sb2*(t45*yd - t47*t73) - bd2*xd - t70 - t74*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t75 = on11*qdd1
        t76 = sphi1*t35
        t77 = on12*qdd2
        phidd1 = aB1_x*cphi1*t35 + aB1_y*sphi1*t35 + cphi1*phid1*t35*(-t50 - t51 + vB1_y) - phid1*t35*t49 - t75*t76 - t76*t77 - ld1*t52/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t78 = on21*qdd1
        t79 = sphi2*t36
        t80 = on22*qdd2
        phidd2 = aB2_x*cphi2*t36 + aB2_y*sphi2*t36 + cphi2*phid2*t36*(-t54 - t55 + vB2_y) - phid2*t36*t53 - t78*t79 - t79*t80 - ld2*t56/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t81 = on31*qdd1
        t82 = sphi3*t37
        t83 = on32*qdd2
        phidd3 = aB3_x*cphi3*t37 + aB3_y*sphi3*t37 + cphi3*phid3*t37*(-t58 - t59 + vB3_y) - phid3*t37*t57 - t81*t82 - t82*t83 - ld3*t60/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t84 = on41*qdd1
        t85 = sphi4*t38
        t86 = on42*qdd2
        phidd4 = aB4_x*cphi4*t38 + aB4_y*sphi4*t38 + cphi4*phid4*t38*(-t62 - t63 + vB4_y) - phid4*t38*t61 - t84*t85 - t85*t86 - ld4*t64/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        t87 = on51*qdd1
        t88 = sphi5*t39
        t89 = on52*qdd2
        phidd5 = aB5_x*cphi5*t39 + aB5_y*sphi5*t39 + cphi5*phid5*t39*(-t66 - t67 + vB5_y) - phid5*t39*t65 - t87*t88 - t88*t89 - ld5*t68/(l5*l5)  # d2 phi_5/dt2 (rad/s^2)
        # Eqs. 32-33
        t90 = g + qdd1
        F_slider1_y = -m11*t90  # inertial force on slider1 (N)
        t91 = g + qdd2
        F_slider2_y = -m12*t91  # inertial force on slider2 (N)
        # Eqs. 34-35
        t92 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t32 + bdd1*t92 + t90)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t90*t92  # inertial moment on link1 about its pivot (N m)
        t93 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t34 + bdd2*t93 + t91)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t91*t93  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t94 = (0.5)*l11
        t95 = (phid1*phid1)
        t96 = cphi1*t95
        t97 = phidd1*sphi1
        t98 = g + t75 + t77
        F_upper1_y = -m31*(t94*t96 + t94*t97 + t98)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t94*t98  # inertial moment on upper1 about its pivot (N m)
        t99 = (0.5)*l21
        t100 = (phid2*phid2)
        t101 = cphi2*t100
        t102 = phidd2*sphi2
        t103 = g + t78 + t80
        F_upper2_y = -m32*(t101*t99 + t102*t99 + t103)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t103*t99  # inertial moment on upper2 about its pivot (N m)
        t104 = (0.5)*l31
        t105 = (phid3*phid3)
        t106 = cphi3*t105
        t107 = phidd3*sphi3
        t108 = g + t81 + t83
        F_upper3_y = -m33*(t104*t106 + t104*t107 + t108)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t104*t108  # inertial moment on upper3 about its pivot (N m)
        t109 = (0.5)*l41
        t110 = (phid4*phid4)
        t111 = cphi4*t110
        t112 = phidd4*sphi4
        t113 = g + t84 + t86
        F_upper4_y = -m34*(t109*t111 + t109*t112 + t113)  # inertial force on upper4 (N)
        M_upper4 = -I34*phidd4 - m34*sphi4*t109*t113  # inertial moment on upper4 about its pivot (N m)
        t114 = (0.5)*l51
        t115 = (phid5*phid5)
        t116 = cphi5*t115
        t117 = phidd5*sphi5
        t118 = g + t87 + t89
        F_upper5_y = -m35*(t114*t116 + t114*t117 + t118)  # inertial force on upper5 (N)
        M_upper5 = -I35*phidd5 - m35*sphi5*t114*t118  # inertial moment on upper5 about its pivot (N m)
        # Eqs. 38-39
        t119 = (0.5)*l12
        t120 = sphi1*t119
        t121 = cphi1*t119
        F_lower1_x = -m41*(aB1_x - phidd1*t121 + t120*t95)  # inertial force on lower1 (N)
        t122 = aB1_y + g
        F_lower1_y = -m41*(-t119*t96 - t119*t97 + t122)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t121 - t120*t122)  # inertial moment on lower1 about its pivot (N m)
        t123 = (0.5)*l22
        t124 = sphi2*t123
        t125 = cphi2*t123
        F_lower2_x = -m42*(aB2_x - phidd2*t125 + t100*t124)  # inertial force on lower2 (N)
        t126 = aB2_y + g
        F_lower2_y = -m42*(-t101*t123 - t102*t123 + t126)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t125 - t124*t126)  # inertial moment on lower2 about its pivot (N m)
        t127 = (0.5)*l32
        t128 = sphi3*t127
        t129 = cphi3*t127
        F_lower3_x = -m43*(aB3_x - phidd3*t129 + t105*t128)  # inertial force on lower3 (N)
        t130 = aB3_y + g
        F_lower3_y = -m43*(-t106*t127 - t107*t127 + t130)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t129 - t128*t130)  # inertial moment on lower3 about its pivot (N m)
        t131 = (0.5)*l42
        t132 = sphi4*t131
        t133 = cphi4*t131
        F_lower4_x = -m44*(aB4_x - phidd4*t133 + t110*t132)  # inertial force on lower4 (N)
        t134 = aB4_y + g
        F_lower4_y = -m44*(-t111*t131 - t112*t131 + t134)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-aB4_x*t133 - t132*t134)  # inertial moment on lower4 about its pivot (N m)
        t135 = (0.5)*l52
        t136 = sphi5*t135
        t137 = cphi5*t135
        F_lower5_x = -m45*(aB5_x - phidd5*t137 + t115*t136)  # inertial force on lower5 (N)
        t138 = aB5_y + g
        F_lower5_y = -m45*(-t116*t135 - t117*t135 + t138)  # inertial force on lower5 (N)
        M_lower5 = -I45*phidd5 - m45*(-aB5_x*t137 - t136*t138)  # inertial moment on lower5 about its pivot (N m)
        # Eqs. 40-41
        t139 = (0.5)*l0
        t140 = sa*t139
        t141 = ca*t139
        F_platform_x = -mN*(-alphadd*t141 + t140*t69 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t140 + g - t141*t69 - t70)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t140*(g + ydd) - t141*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t142 = on11*t72
        t143 = on12*t74
        t144 = on21*t72
        t145 = on22*t74
        t146 = on31*t72
        t147 = on32*t74
        t148 = on41*t72
        t149 = on42*t74
        t150 = on51*t72
        t151 = on52*t74
        t152 = t35*(cphi1 + sphi1*t142 + sphi1*t143)
        t153 = t36*(cphi2 + sphi2*t144 + sphi2*t145)
        t154 = t37*(cphi3 + sphi3*t146 + sphi3*t147)
        t155 = t38*(cphi4 + sphi4*t148 + sphi4*t149)
        t156 = t39*(cphi5 + sphi5*t150 + sphi5*t151)
        Q_x = F_link1_y*sb1*t41 + F_link2_y*sb2*t45 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_lower5_x - F_platform_x + F_slider1_y*sb1*t41 + F_slider2_y*sb2*t45 + F_upper1_y*(t142 + t143) + F_upper2_y*(t144 + t145) + F_upper3_y*(t146 + t147) + F_upper4_y*(t148 + t149) + F_upper5_y*(t150 + t151) - M_link1*t44 - M_link2*t48 - M_lower1*t152 - M_lower2*t153 - M_lower3*t154 - M_lower4*t155 - M_lower5*t156 - M_upper1*t152 - M_upper2*t153 - M_upper3*t154 - M_upper4*t155 - M_upper5*t156  # generalized force on x (N)
        t157 = on11 + on12
        t158 = on21 + on22
        t159 = on31 + on32
        t160 = on41 + on42
        t161 = on51 + on52
        t162 = t76*(1.0 - t157)
        t163 = t79*(1.0 - t158)
        t164 = t82*(1.0 - t159)
        t165 = t85*(1.0 - t160)
        t166 = t88*(1.0 - t161)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_lower5_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t157 - F_upper2_y*t158 - F_upper3_y*t159 - F_upper4_y*t160 - F_upper5_y*t161 - M_lower1*t162 - M_lower2*t163 - M_lower3*t164 - M_lower4*t165 - M_lower5*t166 - M_upper1*t162 - M_upper2*t163 - M_upper3*t164 - M_upper4*t165 - M_upper5*t166  # generalized force on y (N)
        t167 = t35*(-cphi1*t5 + sphi1*t2)
        t168 = t36*(-cphi2*t11 + sphi2*t8)
        t169 = t37*(-cphi3*t17 + sphi3*t14)
        t170 = t38*(-cphi4*t23 + sphi4*t20)
        t171 = t39*(-cphi5*t29 + sphi5*t26)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 + F_lower4_x*t23 - F_lower4_y*t20 + F_lower5_x*t29 - F_lower5_y*t26 - M_lower1*t167 - M_lower2*t168 - M_lower3*t169 - M_lower4*t170 - M_lower5*t171 - M_platform - M_upper1*t167 - M_upper2*t168 - M_upper3*t169 - M_upper4*t170 - M_upper5*t171  # generalized force on alpha (N m)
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
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t11  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t13 = 1.0/l1
        sphi1 = -BE1_x*t13  # sin(phi_1)
        cphi1 = BE1_y*t13  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t11  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t14 = 1.0/l2
        sphi2 = -BE2_x*t14  # sin(phi_2)
        cphi2 = BE2_y*t14  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t11  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t15 = 1.0/l3
        sphi3 = -BE3_x*t15  # sin(phi_3)
        cphi3 = BE3_y*t15  # cos(phi_3)
        BE4_x = -B4_x + a4x + (0.5)*d*on42 - on41*t11  # E_4 - B4 (m)
        BE4_y = -B4_y + a4y + on41*q1 + on42*q2  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t16 = 1.0/l4
        sphi4 = -BE4_x*t16  # sin(phi_4)
        cphi4 = BE4_y*t16  # cos(phi_4)
        BE5_x = -B5_x + a5x + (0.5)*d*on52 - on51*t11  # E_5 - B5 (m)
        BE5_y = -B5_y + a5y + on51*q1 + on52*q2  # E_5 - B5 (m)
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
        t24 = on11*qdd1_m0
        t25 = sphi1*t13
        t26 = on12*qdd2_m0
        phidd1_m0 = cphi1*t13 - t24*t25 - t25*t26  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t27 = on21*qdd1_m0
        t28 = sphi2*t14
        t29 = on22*qdd2_m0
        phidd2_m0 = cphi2*t14 - t27*t28 - t28*t29  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = on31*qdd1_m0
        t31 = sphi3*t15
        t32 = on32*qdd2_m0
        phidd3_m0 = cphi3*t15 - t30*t31 - t31*t32  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = on41*qdd1_m0
        t34 = sphi4*t16
        t35 = on42*qdd2_m0
        phidd4_m0 = cphi4*t16 - t33*t34 - t34*t35  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = on51*qdd1_m0
        t37 = sphi5*t17
        t38 = on52*qdd2_m0
        phidd5_m0 = cphi5*t17 - t36*t37 - t37*t38  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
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
        t45 = t24 + t26
        F_upper1_y_m0 = -m31*(t43*t44 + t45)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t46 = m31*t44
        t47 = (0.5)*t46
        M_upper1_m0 = -I31*phidd1_m0 - t45*t47  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t48 = (0.5)*phidd2_m0
        t49 = l21*sphi2
        t50 = t27 + t29
        F_upper2_y_m0 = -m32*(t48*t49 + t50)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t51 = m32*t49
        t52 = (0.5)*t51
        M_upper2_m0 = -I32*phidd2_m0 - t50*t52  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t53 = (0.5)*phidd3_m0
        t54 = l31*sphi3
        t55 = t30 + t32
        F_upper3_y_m0 = -m33*(t53*t54 + t55)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t56 = m33*t54
        t57 = (0.5)*t56
        M_upper3_m0 = -I33*phidd3_m0 - t55*t57  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t58 = (0.5)*phidd4_m0
        t59 = l41*sphi4
        t60 = t33 + t35
        F_upper4_y_m0 = -m34*(t58*t59 + t60)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t61 = m34*t59
        t62 = (0.5)*t61
        M_upper4_m0 = -I34*phidd4_m0 - t60*t62  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t63 = (0.5)*phidd5_m0
        t64 = l51*sphi5
        t65 = t36 + t38
        F_upper5_y_m0 = -m35*(t63*t64 + t65)  # inertial force on upper5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t66 = m35*t64
        t67 = (0.5)*t66
        M_upper5_m0 = -I35*phidd5_m0 - t65*t67  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t68 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t43*t68 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t69 = l12*sphi1
        F_lower1_y_m0 = m41*t43*t69  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t70 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t48*t70 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t71 = l22*sphi2
        F_lower2_y_m0 = m42*t48*t71  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t72 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t53*t72 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t73 = l32*sphi3
        F_lower3_y_m0 = m43*t53*t73  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t74 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t58*t74 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t75 = l42*sphi4
        F_lower4_y_m0 = m44*t58*t75  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t76 = cphi5*l52
        F_lower5_x_m0 = -m45*(-t63*t76 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t77 = l52*sphi5
        F_lower5_y_m0 = m45*t63*t77  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower5_m0 = -I45*phidd5_m0 + (0.5)*cphi5*l52*m45  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t78 = -mN
        F_platform_x_m0 = t78  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t79 = (0.5)*l0*mN
        t80 = ca*t79
        M_platform_m0 = t80  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t81 = on11*t20
        t82 = on12*t23
        t83 = t81 + t82
        t84 = on21*t20
        t85 = on22*t23
        t86 = t84 + t85
        t87 = on31*t20
        t88 = on32*t23
        t89 = t87 + t88
        t90 = on41*t20
        t91 = on42*t23
        t92 = t90 + t91
        t93 = on51*t20
        t94 = on52*t23
        t95 = t93 + t94
        t96 = t13*(cphi1 + sphi1*t81 + sphi1*t82)
        t97 = t14*(cphi2 + sphi2*t84 + sphi2*t85)
        t98 = t15*(cphi3 + sphi3*t87 + sphi3*t88)
        t99 = t16*(cphi4 + sphi4*t90 + sphi4*t91)
        t100 = t17*(cphi5 + sphi5*t93 + sphi5*t94)
        Q_x_m0 = F_link1_y_m0*sb1*t18 + F_link2_y_m0*sb2*t21 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_lower5_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t18 + F_slider2_y_m0*sb2*t21 + F_upper1_y_m0*t83 + F_upper2_y_m0*t86 + F_upper3_y_m0*t89 + F_upper4_y_m0*t92 + F_upper5_y_m0*t95 - M_link1_m0*t19 - M_link2_m0*t22 - M_lower1_m0*t96 - M_lower2_m0*t97 - M_lower3_m0*t98 - M_lower4_m0*t99 - M_lower5_m0*t100 - M_upper1_m0*t96 - M_upper2_m0*t97 - M_upper3_m0*t98 - M_upper4_m0*t99 - M_upper5_m0*t100  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t101 = on11 + on12
        t102 = on21 + on22
        t103 = on31 + on32
        t104 = on41 + on42
        t105 = on51 + on52
        t106 = t25*(1.0 - t101)
        t107 = t28*(1.0 - t102)
        t108 = t31*(1.0 - t103)
        t109 = t34*(1.0 - t104)
        t110 = t37*(1.0 - t105)
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_lower5_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t101 - F_upper2_y_m0*t102 - F_upper3_y_m0*t103 - F_upper4_y_m0*t104 - F_upper5_y_m0*t105 - M_lower1_m0*t106 - M_lower2_m0*t107 - M_lower3_m0*t108 - M_lower4_m0*t109 - M_lower5_m0*t110 - M_upper1_m0*t106 - M_upper2_m0*t107 - M_upper3_m0*t108 - M_upper4_m0*t109 - M_upper5_m0*t110  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t111 = t13*(-cphi1*t1 + sphi1*t0)
        t112 = t14*(-cphi2*t3 + sphi2*t2)
        t113 = t15*(-cphi3*t5 + sphi3*t4)
        t114 = t16*(-cphi4*t7 + sphi4*t6)
        t115 = t17*(-cphi5*t9 + sphi5*t8)
        Q_alpha_m0 = F_lower1_x_m0*t1 - F_lower1_y_m0*t0 + F_lower2_x_m0*t3 - F_lower2_y_m0*t2 + F_lower3_x_m0*t5 - F_lower3_y_m0*t4 + F_lower4_x_m0*t7 - F_lower4_y_m0*t6 + F_lower5_x_m0*t9 - F_lower5_y_m0*t8 - M_lower1_m0*t111 - M_lower2_m0*t112 - M_lower3_m0*t113 - M_lower4_m0*t114 - M_lower5_m0*t115 - M_platform_m0 - M_upper1_m0*t111 - M_upper2_m0*t112 - M_upper3_m0*t113 - M_upper4_m0*t114 - M_upper5_m0*t115  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = -on11*t25 - on12*t25 + sphi1*t13  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = -on21*t28 - on22*t28 + sphi2*t14  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = -on31*t31 - on32*t31 + sphi3*t15  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd4_m1 = -on41*t34 - on42*t34 + sphi4*t16  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd5_m1 = -on51*t37 - on52*t37 + sphi5*t17  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t40  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t42  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t116 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(t101 + t116*t44)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - t101*t47  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t117 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(t102 + t117*t49)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - t102*t52  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t118 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(t103 + t118*t54)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - t103*t57  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t119 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(t104 + t119*t59)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper4_m1 = -I34*phidd4_m1 - t104*t62  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t120 = (0.5)*phidd5_m1
        F_upper5_y_m1 = -m35*(t105 + t120*t64)  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper5_m1 = -I35*phidd5_m1 - t105*t67  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t68  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t116*t69 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t70  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t117*t71 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t72  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t118*t73 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t74  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t119*t75 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_x_m1 = (0.5)*m45*phidd5_m1*t76  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_y_m1 = -m45*(-t120*t77 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower5_m1 = -I45*phidd5_m1 + (0.5)*l52*m45*sphi5  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t78  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t121 = sa*t79
        M_platform_m1 = t121  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t18 + F_link2_y_m1*sb2*t21 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 - F_lower5_x_m1 + F_slider1_y_m1*sb1*t18 + F_slider2_y_m1*sb2*t21 + F_upper1_y_m1*t83 + F_upper2_y_m1*t86 + F_upper3_y_m1*t89 + F_upper4_y_m1*t92 + F_upper5_y_m1*t95 - M_link1_m1*t19 - M_link2_m1*t22 - M_lower1_m1*t96 - M_lower2_m1*t97 - M_lower3_m1*t98 - M_lower4_m1*t99 - M_lower5_m1*t100 - M_upper1_m1*t96 - M_upper2_m1*t97 - M_upper3_m1*t98 - M_upper4_m1*t99 - M_upper5_m1*t100  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_lower5_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t101 - F_upper2_y_m1*t102 - F_upper3_y_m1*t103 - F_upper4_y_m1*t104 - F_upper5_y_m1*t105 - M_lower1_m1*t106 - M_lower2_m1*t107 - M_lower3_m1*t108 - M_lower4_m1*t109 - M_lower5_m1*t110 - M_upper1_m1*t106 - M_upper2_m1*t107 - M_upper3_m1*t108 - M_upper4_m1*t109 - M_upper5_m1*t110  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t1 - F_lower1_y_m1*t0 + F_lower2_x_m1*t3 - F_lower2_y_m1*t2 + F_lower3_x_m1*t5 - F_lower3_y_m1*t4 + F_lower4_x_m1*t7 - F_lower4_y_m1*t6 + F_lower5_x_m1*t9 - F_lower5_y_m1*t8 - M_lower1_m1*t111 - M_lower2_m1*t112 - M_lower3_m1*t113 - M_lower4_m1*t114 - M_lower5_m1*t115 - M_platform_m1 - M_upper1_m1*t111 - M_upper2_m1*t112 - M_upper3_m1*t113 - M_upper4_m1*t114 - M_upper5_m1*t115  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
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
        phidd1_m2 = aB1_x_m2*cphi1*t13 + aB1_y_m2*t25  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*cphi2*t14 + aB2_y_m2*t28  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*cphi3*t15 + aB3_y_m2*t31  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd4_m2 = aB4_x_m2*cphi4*t16 + aB4_y_m2*t34  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd5_m2 = aB5_x_m2*cphi5*t17 + aB5_y_m2*t37  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t122 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -t122*t46  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t123 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -t123*t51  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t124 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -t124*t56  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t125 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -t125*t61  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t126 = (0.5)*phidd5_m2
        F_upper5_y_m2 = -t126*t66  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper5_m2 = -I35*phidd5_m2  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t122*t68)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t122*t69)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-0.5*aB1_x_m2*t68 - 0.5*aB1_y_m2*t69)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t123*t70)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t123*t71)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-0.5*aB2_x_m2*t70 - 0.5*aB2_y_m2*t71)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t124*t72)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t124*t73)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-0.5*aB3_x_m2*t72 - 0.5*aB3_y_m2*t73)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t125*t74)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t125*t75)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-0.5*aB4_x_m2*t74 - 0.5*aB4_y_m2*t75)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_x_m2 = -m45*(aB5_x_m2 - t126*t76)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_y_m2 = -m45*(aB5_y_m2 - t126*t77)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower5_m2 = -I45*phidd5_m2 - m45*(-0.5*aB5_x_m2*t76 - 0.5*aB5_y_m2*t77)  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t80  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t121  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_lower5_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t83 + F_upper2_y_m2*t86 + F_upper3_y_m2*t89 + F_upper4_y_m2*t92 + F_upper5_y_m2*t95 - M_lower1_m2*t96 - M_lower2_m2*t97 - M_lower3_m2*t98 - M_lower4_m2*t99 - M_lower5_m2*t100 - M_upper1_m2*t96 - M_upper2_m2*t97 - M_upper3_m2*t98 - M_upper4_m2*t99 - M_upper5_m2*t100  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_lower5_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t101 - F_upper2_y_m2*t102 - F_upper3_y_m2*t103 - F_upper4_y_m2*t104 - F_upper5_y_m2*t105 - M_lower1_m2*t106 - M_lower2_m2*t107 - M_lower3_m2*t108 - M_lower4_m2*t109 - M_lower5_m2*t110 - M_upper1_m2*t106 - M_upper2_m2*t107 - M_upper3_m2*t108 - M_upper4_m2*t109 - M_upper5_m2*t110  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t1 - F_lower1_y_m2*t0 + F_lower2_x_m2*t3 - F_lower2_y_m2*t2 + F_lower3_x_m2*t5 - F_lower3_y_m2*t4 + F_lower4_x_m2*t7 - F_lower4_y_m2*t6 + F_lower5_x_m2*t9 - F_lower5_y_m2*t8 - M_lower1_m2*t111 - M_lower2_m2*t112 - M_lower3_m2*t113 - M_lower4_m2*t114 - M_lower5_m2*t115 - M_platform_m2 - M_upper1_m2*t111 - M_upper2_m2*t112 - M_upper3_m2*t113 - M_upper4_m2*t114 - M_upper5_m2*t115  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t31  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t35 = 1.0/l1
        sphi1 = -BE1_x*t35  # sin(phi_1)
        cphi1 = BE1_y*t35  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t31  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t36 = 1.0/l2
        sphi2 = -BE2_x*t36  # sin(phi_2)
        cphi2 = BE2_y*t36  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t31  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t37 = 1.0/l3
        sphi3 = -BE3_x*t37  # sin(phi_3)
        cphi3 = BE3_y*t37  # cos(phi_3)
        BE4_x = -B4_x + a4x + (0.5)*d*on42 - on41*t31  # E_4 - B4 (m)
        BE4_y = -B4_y + a4y + on41*q1 + on42*q2  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t38 = 1.0/l4
        sphi4 = -BE4_x*t38  # sin(phi_4)
        cphi4 = BE4_y*t38  # cos(phi_4)
        BE5_x = -B5_x + a5x + (0.5)*d*on52 - on51*t31  # E_5 - B5 (m)
        BE5_y = -B5_y + a5y + on51*q1 + on52*q2  # E_5 - B5 (m)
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
        # Eq. 12
        t49 = sphi1*vB1_x
        t50 = on11*qd1
        t51 = on12*qd2
        ld1 = cphi1*t50 + cphi1*t51 - cphi1*vB1_y + t49  # strut 1 stretch rate (m/s)
        # Eq. 13
        t52 = cphi1*vB1_x - sphi1*t50 - sphi1*t51 + sphi1*vB1_y
        phid1 = t35*t52  # d phi_1/dt (rad/s)
        # Eq. 12
        t53 = sphi2*vB2_x
        t54 = on21*qd1
        t55 = on22*qd2
        ld2 = cphi2*t54 + cphi2*t55 - cphi2*vB2_y + t53  # strut 2 stretch rate (m/s)
        # Eq. 13
        t56 = cphi2*vB2_x - sphi2*t54 - sphi2*t55 + sphi2*vB2_y
        phid2 = t36*t56  # d phi_2/dt (rad/s)
        # Eq. 12
        t57 = sphi3*vB3_x
        t58 = on31*qd1
        t59 = on32*qd2
        ld3 = cphi3*t58 + cphi3*t59 - cphi3*vB3_y + t57  # strut 3 stretch rate (m/s)
        # Eq. 13
        t60 = cphi3*vB3_x - sphi3*t58 - sphi3*t59 + sphi3*vB3_y
        phid3 = t37*t60  # d phi_3/dt (rad/s)
        # Eq. 12
        t61 = sphi4*vB4_x
        t62 = on41*qd1
        t63 = on42*qd2
        ld4 = cphi4*t62 + cphi4*t63 - cphi4*vB4_y + t61  # strut 4 stretch rate (m/s)
        # Eq. 13
        t64 = cphi4*vB4_x - sphi4*t62 - sphi4*t63 + sphi4*vB4_y
        phid4 = t38*t64  # d phi_4/dt (rad/s)
        # Eq. 12
        t65 = sphi5*vB5_x
        t66 = on51*qd1
        t67 = on52*qd2
        ld5 = cphi5*t66 + cphi5*t67 - cphi5*vB5_y + t65  # strut 5 stretch rate (m/s)
        # Eq. 13
        t68 = cphi5*vB5_x - sphi5*t66 - sphi5*t67 + sphi5*vB5_y
        phid5 = t39*t68  # d phi_5/dt (rad/s)
        # Eq. 26
        t69 = (alphad*alphad)
        aB1_x_c = b1y*sa*t69 - t0*t69  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -t3*t69 - t4*t69  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = b2y*sa*t69 - t6*t69  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -t10*t69 - t69*t9  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB3_x_c = b3y*sa*t69 - t12*t69  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB3_y_c = -t15*t69 - t16*t69  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB4_x_c = b4y*sa*t69 - t18*t69  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB4_y_c = -t21*t69 - t22*t69  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB5_x_c = b5y*sa*t69 - t24*t69  # acceleration of B5 (m/s^2), at pddot = 0, g = 0
        aB5_y_c = -t27*t69 - t28*t69  # acceleration of B5 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t70 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t30*t42*t70  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t41*yd - t43*t70) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t71 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t33*t46*t71  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t45*yd - t47*t71) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t72 = on11*qdd1_c
        t73 = sphi1*t35
        t74 = on12*qdd2_c
        phidd1_c = aB1_x_c*cphi1*t35 + aB1_y_c*sphi1*t35 + cphi1*phid1*t35*(-t50 - t51 + vB1_y) - phid1*t35*t49 - t72*t73 - t73*t74 - ld1*t52/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t75 = on21*qdd1_c
        t76 = sphi2*t36
        t77 = on22*qdd2_c
        phidd2_c = aB2_x_c*cphi2*t36 + aB2_y_c*sphi2*t36 + cphi2*phid2*t36*(-t54 - t55 + vB2_y) - phid2*t36*t53 - t75*t76 - t76*t77 - ld2*t56/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t78 = on31*qdd1_c
        t79 = sphi3*t37
        t80 = on32*qdd2_c
        phidd3_c = aB3_x_c*cphi3*t37 + aB3_y_c*sphi3*t37 + cphi3*phid3*t37*(-t58 - t59 + vB3_y) - phid3*t37*t57 - t78*t79 - t79*t80 - ld3*t60/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        t81 = on41*qdd1_c
        t82 = sphi4*t38
        t83 = on42*qdd2_c
        phidd4_c = aB4_x_c*cphi4*t38 + aB4_y_c*sphi4*t38 + cphi4*phid4*t38*(-t62 - t63 + vB4_y) - phid4*t38*t61 - t81*t82 - t82*t83 - ld4*t64/(l4*l4)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0, g = 0
        t84 = on51*qdd1_c
        t85 = sphi5*t39
        t86 = on52*qdd2_c
        phidd5_c = aB5_x_c*cphi5*t39 + aB5_y_c*sphi5*t39 + cphi5*phid5*t39*(-t66 - t67 + vB5_y) - phid5*t39*t65 - t84*t85 - t85*t86 - ld5*t68/(l5*l5)  # d2 phi_5/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t87 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t32 + bdd1_c*t87 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t87  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t88 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t34 + bdd2_c*t88 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t88  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t89 = (0.5)*l11
        t90 = (phid1*phid1)
        t91 = cphi1*t90
        t92 = phidd1_c*sphi1
        t93 = t72 + t74
        F_upper1_y_c = -m31*(t89*t91 + t89*t92 + t93)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - m31*sphi1*t89*t93  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t94 = (0.5)*l21
        t95 = (phid2*phid2)
        t96 = cphi2*t95
        t97 = phidd2_c*sphi2
        t98 = t75 + t77
        F_upper2_y_c = -m32*(t94*t96 + t94*t97 + t98)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - m32*sphi2*t94*t98  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        t99 = (0.5)*l31
        t100 = (phid3*phid3)
        t101 = cphi3*t100
        t102 = phidd3_c*sphi3
        t103 = t78 + t80
        F_upper3_y_c = -m33*(t101*t99 + t102*t99 + t103)  # inertial force on upper3 (N), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c - m33*sphi3*t103*t99  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        t104 = (0.5)*l41
        t105 = (phid4*phid4)
        t106 = cphi4*t105
        t107 = phidd4_c*sphi4
        t108 = t81 + t83
        F_upper4_y_c = -m34*(t104*t106 + t104*t107 + t108)  # inertial force on upper4 (N), at pddot = 0, g = 0
        M_upper4_c = -I34*phidd4_c - m34*sphi4*t104*t108  # inertial moment on upper4 about its pivot (N m), at pddot = 0, g = 0
        t109 = (0.5)*l51
        t110 = (phid5*phid5)
        t111 = cphi5*t110
        t112 = phidd5_c*sphi5
        t113 = t84 + t86
        F_upper5_y_c = -m35*(t109*t111 + t109*t112 + t113)  # inertial force on upper5 (N), at pddot = 0, g = 0
        M_upper5_c = -I35*phidd5_c - m35*sphi5*t109*t113  # inertial moment on upper5 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t114 = (0.5)*l12
        t115 = sphi1*t114
        t116 = cphi1*t114
        F_lower1_x_c = -m41*(aB1_x_c - phidd1_c*t116 + t115*t90)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t114*t91 - t114*t92)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_x_c*t116 - aB1_y_c*t115)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t117 = (0.5)*l22
        t118 = sphi2*t117
        t119 = cphi2*t117
        F_lower2_x_c = -m42*(aB2_x_c - phidd2_c*t119 + t118*t95)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t117*t96 - t117*t97)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_x_c*t119 - aB2_y_c*t118)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t120 = (0.5)*l32
        t121 = sphi3*t120
        t122 = cphi3*t120
        F_lower3_x_c = -m43*(aB3_x_c - phidd3_c*t122 + t100*t121)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(aB3_y_c - t101*t120 - t102*t120)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB3_x_c*t122 - aB3_y_c*t121)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        t123 = (0.5)*l42
        t124 = sphi4*t123
        t125 = cphi4*t123
        F_lower4_x_c = -m44*(aB4_x_c - phidd4_c*t125 + t105*t124)  # inertial force on lower4 (N), at pddot = 0, g = 0
        F_lower4_y_c = -m44*(aB4_y_c - t106*t123 - t107*t123)  # inertial force on lower4 (N), at pddot = 0, g = 0
        M_lower4_c = -I44*phidd4_c - m44*(-aB4_x_c*t125 - aB4_y_c*t124)  # inertial moment on lower4 about its pivot (N m), at pddot = 0, g = 0
        t126 = (0.5)*l52
        t127 = sphi5*t126
        t128 = cphi5*t126
        F_lower5_x_c = -m45*(aB5_x_c - phidd5_c*t128 + t110*t127)  # inertial force on lower5 (N), at pddot = 0, g = 0
        F_lower5_y_c = -m45*(aB5_y_c - t111*t126 - t112*t126)  # inertial force on lower5 (N), at pddot = 0, g = 0
        M_lower5_c = -I45*phidd5_c - m45*(-aB5_x_c*t128 - aB5_y_c*t127)  # inertial moment on lower5 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t129 = (0.5)*l0*mN*t69
        F_platform_x_c = -sa*t129  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t129  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t130 = sb1*t41
        t131 = on11*t130
        t132 = sb2*t45
        t133 = on12*t132
        t134 = on21*t130
        t135 = on22*t132
        t136 = on31*t130
        t137 = on32*t132
        t138 = on41*t130
        t139 = on42*t132
        t140 = on51*t130
        t141 = on52*t132
        t142 = t35*(cphi1 + sphi1*t131 + sphi1*t133)
        t143 = t36*(cphi2 + sphi2*t134 + sphi2*t135)
        t144 = t37*(cphi3 + sphi3*t136 + sphi3*t137)
        t145 = t38*(cphi4 + sphi4*t138 + sphi4*t139)
        t146 = t39*(cphi5 + sphi5*t140 + sphi5*t141)
        Q_x_c = F_link1_y_c*sb1*t41 + F_link2_y_c*sb2*t45 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_lower4_x_c - F_lower5_x_c - F_platform_x_c + F_slider1_y_c*sb1*t41 + F_slider2_y_c*sb2*t45 + F_upper1_y_c*(t131 + t133) + F_upper2_y_c*(t134 + t135) + F_upper3_y_c*(t136 + t137) + F_upper4_y_c*(t138 + t139) + F_upper5_y_c*(t140 + t141) - M_link1_c*t44 - M_link2_c*t48 - M_lower1_c*t142 - M_lower2_c*t143 - M_lower3_c*t144 - M_lower4_c*t145 - M_lower5_c*t146 - M_upper1_c*t142 - M_upper2_c*t143 - M_upper3_c*t144 - M_upper4_c*t145 - M_upper5_c*t146  # generalized force on x (N), at pddot = 0, g = 0
        t147 = on11 + on12
        t148 = on21 + on22
        t149 = on31 + on32
        t150 = on41 + on42
        t151 = on51 + on52
        t152 = t73*(1.0 - t147)
        t153 = t76*(1.0 - t148)
        t154 = t79*(1.0 - t149)
        t155 = t82*(1.0 - t150)
        t156 = t85*(1.0 - t151)
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_lower4_y_c - F_lower5_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t147 - F_upper2_y_c*t148 - F_upper3_y_c*t149 - F_upper4_y_c*t150 - F_upper5_y_c*t151 - M_lower1_c*t152 - M_lower2_c*t153 - M_lower3_c*t154 - M_lower4_c*t155 - M_lower5_c*t156 - M_upper1_c*t152 - M_upper2_c*t153 - M_upper3_c*t154 - M_upper4_c*t155 - M_upper5_c*t156  # generalized force on y (N), at pddot = 0, g = 0
        t157 = t35*(-cphi1*t5 + sphi1*t2)
        t158 = t36*(-cphi2*t11 + sphi2*t8)
        t159 = t37*(-cphi3*t17 + sphi3*t14)
        t160 = t38*(-cphi4*t23 + sphi4*t20)
        t161 = t39*(-cphi5*t29 + sphi5*t26)
        Q_alpha_c = F_lower1_x_c*t5 - F_lower1_y_c*t2 + F_lower2_x_c*t11 - F_lower2_y_c*t8 + F_lower3_x_c*t17 - F_lower3_y_c*t14 + F_lower4_x_c*t23 - F_lower4_y_c*t20 + F_lower5_x_c*t29 - F_lower5_y_c*t26 - M_lower1_c*t157 - M_lower2_c*t158 - M_lower3_c*t159 - M_lower4_c*t160 - M_lower5_c*t161 - M_upper1_c*t157 - M_upper2_c*t158 - M_upper3_c*t159 - M_upper4_c*t160 - M_upper5_c*t161  # generalized force on alpha (N m), at pddot = 0, g = 0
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
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t11  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t13 = 1.0/l1
        sphi1 = -BE1_x*t13  # sin(phi_1)
        cphi1 = BE1_y*t13  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t11  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t14 = 1.0/l2
        sphi2 = -BE2_x*t14  # sin(phi_2)
        cphi2 = BE2_y*t14  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t11  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t15 = 1.0/l3
        sphi3 = -BE3_x*t15  # sin(phi_3)
        cphi3 = BE3_y*t15  # cos(phi_3)
        BE4_x = -B4_x + a4x + (0.5)*d*on42 - on41*t11  # E_4 - B4 (m)
        BE4_y = -B4_y + a4y + on41*q1 + on42*q2  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t16 = 1.0/l4
        sphi4 = -BE4_x*t16  # sin(phi_4)
        cphi4 = BE4_y*t16  # cos(phi_4)
        BE5_x = -B5_x + a5x + (0.5)*d*on52 - on51*t11  # E_5 - B5 (m)
        BE5_y = -B5_y + a5y + on51*q1 + on52*q2  # E_5 - B5 (m)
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
        t37 = sb1*t36
        t38 = on11*t37
        t39 = 1.0/cb2
        t40 = sb2*t39
        t41 = on12*t40
        t42 = on21*t37
        t43 = on22*t40
        t44 = on31*t37
        t45 = on32*t40
        t46 = on41*t37
        t47 = on42*t40
        t48 = on51*t37
        t49 = on52*t40
        t50 = t13*(cphi1 + sphi1*t38 + sphi1*t41)
        t51 = t14*(cphi2 + sphi2*t42 + sphi2*t43)
        t52 = t15*(cphi3 + sphi3*t44 + sphi3*t45)
        t53 = t16*(cphi4 + sphi4*t46 + sphi4*t47)
        t54 = t17*(cphi5 + sphi5*t48 + sphi5*t49)
        Q_x_g = F_link1_y_g*sb1*t36 + F_link2_y_g*sb2*t39 + F_slider1_y_g*sb1*t36 + F_slider2_y_g*sb2*t39 + F_upper1_y_g*(t38 + t41) + F_upper2_y_g*(t42 + t43) + F_upper3_y_g*(t44 + t45) + F_upper4_y_g*(t46 + t47) + F_upper5_y_g*(t48 + t49) - M_link1_g*t10*t36 - M_link2_g*t12*t39 - M_lower1_g*t50 - M_lower2_g*t51 - M_lower3_g*t52 - M_lower4_g*t53 - M_lower5_g*t54 - M_upper1_g*t50 - M_upper2_g*t51 - M_upper3_g*t52 - M_upper4_g*t53 - M_upper5_g*t54  # generalized force on x (N), at pdot = 0, pddot = 0
        t55 = on11 + on12
        t56 = on21 + on22
        t57 = on31 + on32
        t58 = on41 + on42
        t59 = on51 + on52
        t60 = sphi1*t13*(1.0 - t55)
        t61 = sphi2*t14*(1.0 - t56)
        t62 = sphi3*t15*(1.0 - t57)
        t63 = sphi4*t16*(1.0 - t58)
        t64 = sphi5*t17*(1.0 - t59)
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_lower4_y_g - F_lower5_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t55 - F_upper2_y_g*t56 - F_upper3_y_g*t57 - F_upper4_y_g*t58 - F_upper5_y_g*t59 - M_lower1_g*t60 - M_lower2_g*t61 - M_lower3_g*t62 - M_lower4_g*t63 - M_lower5_g*t64 - M_upper1_g*t60 - M_upper2_g*t61 - M_upper3_g*t62 - M_upper4_g*t63 - M_upper5_g*t64  # generalized force on y (N), at pdot = 0, pddot = 0
        t65 = t13*(-cphi1*t1 + sphi1*t0)
        t66 = t14*(-cphi2*t3 + sphi2*t2)
        t67 = t15*(-cphi3*t5 + sphi3*t4)
        t68 = t16*(-cphi4*t7 + sphi4*t6)
        t69 = t17*(-cphi5*t9 + sphi5*t8)
        Q_alpha_g = -F_lower1_y_g*t0 - F_lower2_y_g*t2 - F_lower3_y_g*t4 - F_lower4_y_g*t6 - F_lower5_y_g*t8 - M_lower1_g*t65 - M_lower2_g*t66 - M_lower3_g*t67 - M_lower4_g*t68 - M_lower5_g*t69 - M_platform_g - M_upper1_g*t65 - M_upper2_g*t66 - M_upper3_g*t67 - M_upper4_g*t68 - M_upper5_g*t69  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
