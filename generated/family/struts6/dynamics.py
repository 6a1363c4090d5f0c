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
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42', 'on31', 'on32', 'a3x', 'a3y', 'b3x', 'b3y', 'l31', 'l32', 'm33', 'm43', 'I33', 'I43', 'on41', 'on42', 'a4x', 'a4y', 'b4x', 'b4y', 'l41', 'l42', 'm34', 'm44', 'I34', 'I44', 'on51', 'on52', 'a5x', 'a5y', 'b5x', 'b5y', 'l51', 'l52', 'm35', 'm45', 'I35', 'I45', 'on61', 'on62', 'a6x', 'a6y', 'b6x', 'b6y', 'l61', 'l62', 'm36', 'm46', 'I36', 'I46')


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
    theta : (92,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on61 = theta[80]
    on62 = theta[81]
    a6x = theta[82]
    a6y = theta[83]
    b6x = theta[84]
    b6y = theta[85]
    l61 = theta[86]
    l62 = theta[87]
    m36 = theta[88]
    m46 = theta[89]
    I36 = theta[90]
    I46 = theta[91]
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
        t30 = b6x*ca
        t31 = b6y*sa
        t32 = t30 - t31
        B6_x = t32 + x  # position of strut 6's platform joint B_6 (m)
        t33 = b6x*sa
        t34 = b6y*ca
        t35 = t33 + t34
        B6_y = t35 + y  # position of strut 6's platform joint B_6 (m)
        # Eq. 2
        t36 = 1.0/L1
        t37 = (0.5)*d
        sb1 = t36*(t37 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t38 = L1*cb1
        q1 = t38 + y  # slider 1 position (m)
        # Eq. 2
        t39 = 1.0/L2
        sb2 = t39*(-t37 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t40 = L2*cb2
        q2 = t40 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t37  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t41 = 1.0/l1
        sphi1 = -BE1_x*t41  # sin(phi_1)
        cphi1 = BE1_y*t41  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t37  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t42 = 1.0/l2
        sphi2 = -BE2_x*t42  # sin(phi_2)
        cphi2 = BE2_y*t42  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t37  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t43 = 1.0/l3
        sphi3 = -BE3_x*t43  # sin(phi_3)
        cphi3 = BE3_y*t43  # cos(phi_3)
        BE4_x = -B4_x + a4x + (0.5)*d*on42 - on41*t37  # E_4 - B4 (m)
        BE4_y = -B4_y + a4y + on41*q1 + on42*q2  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t44 = 1.0/l4
        sphi4 = -BE4_x*t44  # sin(phi_4)
        cphi4 = BE4_y*t44  # cos(phi_4)
        BE5_x = -B5_x + a5x + (0.5)*d*on52 - on51*t37  # E_5 - B5 (m)
        BE5_y = -B5_y + a5y + on51*q1 + on52*q2  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t45 = 1.0/l5
        sphi5 = -BE5_x*t45  # sin(phi_5)
        cphi5 = BE5_y*t45  # cos(phi_5)
        BE6_x = -B6_x + a6x + (0.5)*d*on62 - on61*t37  # E_6 - B6 (m)
        BE6_y = -B6_y + a6y + on61*q1 + on62*q2  # E_6 - B6 (m)
        # Eqs. 6-8
        l6 = math.sqrt((BE6_x*BE6_x) + (BE6_y*BE6_y))  # strut 6 length (m)
        # Eq. 3
        t46 = 1.0/l6
        sphi6 = -BE6_x*t46  # sin(phi_6)
        cphi6 = BE6_y*t46  # cos(phi_6)
        # Eq. 9
        t47 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t47  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t47  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t47  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t47  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*t27 - alphad*t28 - t47  # velocity of B5 (m/s)
        vB5_y = alphad*t24 - alphad*t25 + yd  # velocity of B5 (m/s)
        vB6_x = -alphad*t33 - alphad*t34 - t47  # velocity of B6 (m/s)
        vB6_y = alphad*t30 - alphad*t31 + yd  # velocity of B6 (m/s)
        # Eq. 10
        t48 = 1.0/cb1
        t49 = sb1*xd
        t50 = cb1*yd - t49
        qd1 = t48*t50  # slider 1 rate (m/s)
        # Eq. 11
        t51 = t36*t48
        bd1 = t51*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t52 = 1.0/cb2
        t53 = sb2*xd
        t54 = cb2*yd - t53
        qd2 = t52*t54  # slider 2 rate (m/s)
        # Eq. 11
        t55 = t39*t52
        bd2 = t55*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t56 = sphi1*vB1_x
        t57 = on11*qd1
        t58 = on12*qd2
        ld1 = cphi1*t57 + cphi1*t58 - cphi1*vB1_y + t56  # strut 1 stretch rate (m/s)
        # Eq. 13
        t59 = cphi1*vB1_x - sphi1*t57 - sphi1*t58 + sphi1*vB1_y
        phid1 = t41*t59  # d phi_1/dt (rad/s)
        # Eq. 12
        t60 = sphi2*vB2_x
        t61 = on21*qd1
        t62 = on22*qd2
        ld2 = cphi2*t61 + cphi2*t62 - cphi2*vB2_y + t60  # strut 2 stretch rate (m/s)
        # Eq. 13
        t63 = cphi2*vB2_x - sphi2*t61 - sphi2*t62 + sphi2*vB2_y
        phid2 = t42*t63  # d phi_2/dt (rad/s)
        # Eq. 12
        t64 = sphi3*vB3_x
        t65 = on31*qd1
        t66 = on32*qd2
        ld3 = cphi3*t65 + cphi3*t66 - cphi3*vB3_y + t64  # strut 3 stretch rate (m/s)
        # Eq. 13
        t67 = cphi3*vB3_x - sphi3*t65 - sphi3*t66 + sphi3*vB3_y
        phid3 = t43*t67  # d phi_3/dt (rad/s)
        # Eq. 12
        t68 = sphi4*vB4_x
        t69 = on41*qd1
        t70 = on42*qd2
        ld4 = cphi4*t69 + cphi4*t70 - cphi4*vB4_y + t68  # strut 4 stretch rate (m/s)
        # Eq. 13
        t71 = cphi4*vB4_x - sphi4*t69 - sphi4*t70 + sphi4*vB4_y
        phid4 = t44*t71  # d phi_4/dt (rad/s)
        # Eq. 12
        t72 = sphi5*vB5_x
        t73 = on51*qd1
        t74 = on52*qd2
        ld5 = cphi5*t73 + cphi5*t74 - cphi5*vB5_y + t72  # strut 5 stretch rate (m/s)
        # Eq. 13
        t75 = cphi5*vB5_x - sphi5*t73 - sphi5*t74 + sphi5*vB5_y
        phid5 = t45*t75  # d phi_5/dt (rad/s)
        # Eq. 12
        t76 = sphi6*vB6_x
        t77 = on61*qd1
        t78 = on62*qd2
        ld6 = cphi6*t77 + cphi6*t78 - cphi6*vB6_y + t76  # strut 6 stretch rate (m/s)
        # Eq. 13
        t79 = cphi6*vB6_x - sphi6*t77 - sphi6*t78 + sphi6*vB6_y
        phid6 = t46*t79  # d phi_6/dt (rad/s)
        # Eq. 26
        t80 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t80 + t1*t80 + xdd  # acceleration of B1 (m/s^2)
        t81 = -ydd
        aB1_y = alphadd*t2 - t3*t80 - t4*t80 - t81  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t6*t80 + t7*t80 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t80 - t80*t9 - t81  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t80 + t13*t80 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t80 - t16*t80 - t81  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t80 + t19*t80 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t80 - t22*t80 - t81  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*t29 - t24*t80 + t25*t80 + xdd  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*t26 - t27*t80 - t28*t80 - t81  # acceleration of B5 (m/s^2)
        aB6_x = -alphadd*t35 - t30*t80 + t31*t80 + xdd  # acceleration of B6 (m/s^2)
        aB6_y = alphadd*t32 - t33*t80 - t34*t80 - t81  # acceleration of B6 (m/s^2)
        # Eq. 29
        t82 = 1.0/(cb1*cb1)
        bdd1 = bd1*t36*t49*t82 + t51*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t83 = sb1*t48
        qdd1 = -bd1*sb1*(t48*yd - t50*t82) - bd1*xd - t81 - t83*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t84 = 1.0/(cb2*cb2)
        bdd2 = bd2*t39*t53*t84 + t55*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t85 = sb2*t52
        qdd2 = -bd2*sb2*(t52*yd - t54*t84) - bd2*xd - t81 - t85*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t86 = on11*qdd1
        t87 = sphi1*t41
        t88 = on12*qdd2
        phidd1 = aB1_x*cphi1*t41 + aB1_y*sphi1*t41 + cphi1*phid1*t41*(-t57 - t58 + vB1_y) - phid1*t41*t56 - t86*t87 - t87*t88 - ld1*t59/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t89 = on21*qdd1
        t90 = sphi2*t42
        t91 = on22*qdd2
        phidd2 = aB2_x*cphi2*t42 + aB2_y*sphi2*t42 + cphi2*phid2*t42*(-t61 - t62 + vB2_y) - phid2*t42*t60 - t89*t90 - t90*t91 - ld2*t63/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t92 = on31*qdd1
        t93 = sphi3*t43
        t94 = on32*qdd2
        phidd3 = aB3_x*cphi3*t43 + aB3_y*sphi3*t43 + cphi3*phid3*t43*(-t65 - t66 + vB3_y) - phid3*t43*t64 - t92*t93 - t93*t94 - ld3*t67/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t95 = on41*qdd1
        t96 = sphi4*t44
        t97 = on42*qdd2
        phidd4 = aB4_x*cphi4*t44 + aB4_y*sphi4*t44 + cphi4*phid4*t44*(-t69 - t70 + vB4_y) - phid4*t44*t68 - t95*t96 - t96*t97 - ld4*t71/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        t98 = on51*qdd1
        t99 = sphi5*t45
        t100 = on52*qdd2
        phidd5 = aB5_x*cphi5*t45 + aB5_y*sphi5*t45 + cphi5*phid5*t45*(-t73 - t74 + vB5_y) - phid5*t45*t72 - t100*t99 - t98*t99 - ld5*t75/(l5*l5)  # d2 phi_5/dt2 (rad/s^2)
        t101 = on61*qdd1
        t102 = sphi6*t46
        t103 = on62*qdd2
        phidd6 = aB6_x*cphi6*t46 + aB6_y*sphi6*t46 + cphi6*phid6*t46*(-t77 - t78 + vB6_y) - phid6*t46*t76 - t101*t102 - t102*t103 - ld6*t79/(l6*l6)  # d2 phi_6/dt2 (rad/s^2)
        # Eqs. 32-33
        t104 = g + qdd1
        F_slider1_y = -m11*t104  # inertial force on slider1 (N)
        t105 = g + qdd2
        F_slider2_y = -m12*t105  # inertial force on slider2 (N)
        # Eqs. 34-35
        t106 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t38 + bdd1*t106 + t104)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t104*t106  # inertial moment on link1 about its pivot (N m)
        t107 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t40 + bdd2*t107 + t105)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t105*t107  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t108 = (0.5)*l11
        t109 = (phid1*phid1)
        t110 = cphi1*t109
        t111 = phidd1*sphi1
        t112 = g + t86 + t88
        F_upper1_y = -m31*(t108*t110 + t108*t111 + t112)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t108*t112  # inertial moment on upper1 about its pivot (N m)
        t113 = (0.5)*l21
        t114 = (phid2*phid2)
        t115 = cphi2*t114
        t116 = phidd2*sphi2
        t117 = g + t89 + t91
        F_upper2_y = -m32*(t113*t115 + t113*t116 + t117)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t113*t117  # inertial moment on upper2 about its pivot (N m)
        t118 = (0.5)*l31
        t119 = (phid3*phid3)
        t120 = cphi3*t119
        t121 = phidd3*sphi3
        t122 = g + t92 + t94
        F_upper3_y = -m33*(t118*t120 + t118*t121 + t122)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t118*t122  # inertial moment on upper3 about its pivot (N m)
        t123 = (0.5)*l41
        t124 = (phid4*phid4)
        t125 = cphi4*t124
        t126 = phidd4*sphi4
        t127 = g + t95 + t97
        F_upper4_y = -m34*(t123*t125 + t123*t126 + t127)  # inertial force on upper4 (N)
        M_upper4 = -I34*phidd4 - m34*sphi4*t123*t127  # inertial moment on upper4 about its pivot (N m)
        t128 = (0.5)*l51
        t129 = (phid5*phid5)
        t130 = cphi5*t129
        t131 = phidd5*sphi5
        t132 = g + t100 + t98
        F_upper5_y = -m35*(t128*t130 + t128*t131 + t132)  # inertial force on upper5 (N)
        M_upper5 = -I35*phidd5 - m35*sphi5*t128*t132  # inertial moment on upper5 about its pivot (N m)
        t133 = (0.5)*l61
        t134 = (phid6*phid6)
        t135 = cphi6*t134
        t136 = phidd6*sphi6
        t137 = g + t101 + t103
        F_upper6_y = -m36*(t133*t135 + t133*t136 + t137)  # inertial force on upper6 (N)
        M_upper6 = -I36*phidd6 - m36*sphi6*t133*t137  # inertial moment on upper6 about its pivot (N m)
        # Eqs. 38-39
        t138 = (0.5)*l12
        t139 = sphi1*t138
        t140 = cphi1*t138
        F_lower1_x = -m41*(aB1_x - phidd1*t140 + t109*t139)  # inertial force on lower1 (N)
        t141 = aB1_y + g
        F_lower1_y = -m41*(-t110*t138 - t111*t138 + t141)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t140 - t139*t141)  # inertial moment on lower1 about its pivot (N m)
        t142 = (0.5)*l22
        t143 = sphi2*t142
        t144 = cphi2*t142
        F_lower2_x = -m42*(aB2_x - phidd2*t144 + t114*t143)  # inertial force on lower2 (N)
        t145 = aB2_y + g
        F_lower2_y = -m42*(-t115*t142 - t116*t142 + t145)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t144 - t143*t145)  # inertial moment on lower2 about its pivot (N m)
        t146 = (0.5)*l32
        t147 = sphi3*t146
        t148 = cphi3*t146
        F_lower3_x = -m43*(aB3_x - phidd3*t148 + t119*t147)  # inertial force on lower3 (N)
        t149 = aB3_y + g
        F_lower3_y = -m43*(-t120*t146 - t121*t146 + t149)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t148 - t147*t149)  # inertial moment on lower3 about its pivot (N m)
        t150 = (0.5)*l42
        t151 = sphi4*t150
        t152 = cphi4*t150
        F_lower4_x = -m44*(aB4_x - phidd4*t152 + t124*t151)  # inertial force on lower4 (N)
        t153 = aB4_y + g
        F_lower4_y = -m44*(-t125*t150 - t126*t150 + t153)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-aB4_x*t152 - t151*t153)  # inertial moment on lower4 about its pivot (N m)
        t154 = (0.5)*l52
        t155 = sphi5*t154
        t156 = cphi5*t154
        F_lower5_x = -m45*(aB5_x - phidd5*t156 + t129*t155)  # inertial force on lower5 (N)
        t157 = aB5_y + g
        F_lower5_y = -m45*(-t130*t154 - t131*t154 + t157)  # inertial force on lower5 (N)
        M_lower5 = -I45*phidd5 - m45*(-aB5_x*t156 - t155*t157)  # inertial moment on lower5 about its pivot (N m)
        t158 = (0.5)*l62
        t159 = sphi6*t158
        t160 = cphi6*t158
        F_lower6_x = -m46*(aB6_x - phidd6*t160 + t134*t159)  # inertial force on lower6 (N)
        t161 = aB6_y + g
        F_lower6_y = -m46*(-t135*t158 - t136*t158 + t161)  # inertial force on lower6 (N)
        M_lower6 = -I46*phidd6 - m46*(-aB6_x*t160 - t159*t161)  # inertial moment on lower6 about its pivot (N m)
        # Eqs. 40-41
        t162 = (0.5)*l0
        t163 = sa*t162
        t164 = ca*t162
        F_platform_x = -mN*(-alphadd*t164 + t163*t80 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t163 + g - t164*t80 - t81)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t163*(g + ydd) - t164*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t165 = on11*t83
        t166 = on12*t85
        t167 = on21*t83
        t168 = on22*t85
        t169 = on31*t83
        t170 = on32*t85
        t171 = on41*t83
        t172 = on42*t85
        t173 = on51*t83
        t174 = on52*t85
        t175 = on61*t83
        t176 = on62*t85
        t177 = t41*(cphi1 + sphi1*t165 + sphi1*t166)
        t178 = t42*(cphi2 + sphi2*t167 + sphi2*t168)
        t179 = t43*(cphi3 + sphi3*t169 + sphi3*t170)
        t180 = t44*(cphi4 + sphi4*t171 + sphi4*t172)
        t181 = t45*(cphi5 + sphi5*t173 + sphi5*t174)
        t182 = t46*(cphi6 + sphi6*t175 + sphi6*t176)
        Q_x = F_link1_y*sb1*t48 + F_link2_y*sb2*t52 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_lower5_x - F_lower6_x - F_platform_x + F_slider1_y*sb1*t48 + F_slider2_y*sb2*t52 + F_upper1_y*(t165 + t166) + F_upper2_y*(t167 + t168) + F_upper3_y*(t169 + t170) + F_upper4_y*(t171 + t172) + F_upper5_y*(t173 + t174) + F_upper6_y*(t175 + t176) - M_link1*t51 - M_link2*t55 - M_lower1*t177 - M_lower2*t178 - M_lower3*t179 - M_lower4*t180 - M_lower5*t181 - M_lower6*t182 - M_upper1*t177 - M_upper2*t178 - M_upper3*t179 - M_upper4*t180 - M_upper5*t181 - M_upper6*t182  # generalized force on x (N)
        t183 = on11 + on12
        t184 = on21 + on22
        t185 = on31 + on32
        t186 = on41 + on42
        t187 = on51 + on52
        t188 = on61 + on62
        t189 = t87*(1.0 - t183)
        t190 = t90*(1.0 - t184)
        t191 = t93*(1.0 - t185)
        t192 = t96*(1.0 - t186)
        t193 = t99*(1.0 - t187)
        t194 = t102*(1.0 - t188)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_lower5_y - F_lower6_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t183 - F_upper2_y*t184 - F_upper3_y*t185 - F_upper4_y*t186 - F_upper5_y*t187 - F_upper6_y*t188 - M_lower1*t189 - M_lower2*t190 - M_lower3*t191 - M_lower4*t192 - M_lower5*t193 - M_lower6*t194 - M_upper1*t189 - M_upper2*t190 - M_upper3*t191 - M_upper4*t192 - M_upper5*t193 - M_upper6*t194  # generalized force on y (N)
        t195 = t41*(-cphi1*t5 + sphi1*t2)
        t196 = t42*(-cphi2*t11 + sphi2*t8)
        t197 = t43*(-cphi3*t17 + sphi3*t14)
        t198 = t44*(-cphi4*t23 + sphi4*t20)
        t199 = t45*(-cphi5*t29 + sphi5*t26)
        t200 = t46*(-cphi6*t35 + sphi6*t32)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 + F_lower4_x*t23 - F_lower4_y*t20 + F_lower5_x*t29 - F_lower5_y*t26 + F_lower6_x*t35 - F_lower6_y*t32 - M_lower1*t195 - M_lower2*t196 - M_lower3*t197 - M_lower4*t198 - M_lower5*t199 - M_lower6*t200 - M_platform - M_upper1*t195 - M_upper2*t196 - M_upper3*t197 - M_upper4*t198 - M_upper5*t199 - M_upper6*t200  # generalized force on alpha (N m)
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
    theta : (92,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on61 = theta[80]
    on62 = theta[81]
    a6x = theta[82]
    a6y = theta[83]
    b6x = theta[84]
    b6y = theta[85]
    l61 = theta[86]
    l62 = theta[87]
    m36 = theta[88]
    m46 = theta[89]
    I36 = theta[90]
    I46 = theta[91]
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
        t10 = b6x*ca - b6y*sa
        B6_x = t10 + x  # position of strut 6's platform joint B_6 (m)
        t11 = b6x*sa + b6y*ca
        B6_y = t11 + y  # position of strut 6's platform joint B_6 (m)
        # Eq. 2
        t12 = 1.0/L1
        t13 = (0.5)*d
        sb1 = t12*(t13 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t14 = 1.0/L2
        sb2 = t14*(-t13 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t13  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t15 = 1.0/l1
        sphi1 = -BE1_x*t15  # sin(phi_1)
        cphi1 = BE1_y*t15  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t13  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t16 = 1.0/l2
        sphi2 = -BE2_x*t16  # sin(phi_2)
        cphi2 = BE2_y*t16  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t13  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t17 = 1.0/l3
        sphi3 = -BE3_x*t17  # sin(phi_3)
        cphi3 = BE3_y*t17  # cos(phi_3)
        BE4_x = -B4_x + a4x + (0.5)*d*on42 - on41*t13  # E_4 - B4 (m)
        BE4_y = -B4_y + a4y + on41*q1 + on42*q2  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t18 = 1.0/l4
        sphi4 = -BE4_x*t18  # sin(phi_4)
        cphi4 = BE4_y*t18  # cos(phi_4)
        BE5_x = -B5_x + a5x + (0.5)*d*on52 - on51*t13  # E_5 - B5 (m)
        BE5_y = -B5_y + a5y + on51*q1 + on52*q2  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t19 = 1.0/l5
        sphi5 = -BE5_x*t19  # sin(phi_5)
        cphi5 = BE5_y*t19  # cos(phi_5)
        BE6_x = -B6_x + a6x + (0.5)*d*on62 - on61*t13  # E_6 - B6 (m)
        BE6_y = -B6_y + a6y + on61*q1 + on62*q2  # E_6 - B6 (m)
        # Eqs. 6-8
        l6 = math.sqrt((BE6_x*BE6_x) + (BE6_y*BE6_y))  # strut 6 length (m)
        # Eq. 3
        t20 = 1.0/l6
        sphi6 = -BE6_x*t20  # sin(phi_6)
        cphi6 = BE6_y*t20  # cos(phi_6)
        # Eq. 29
        t21 = 1.0/cb1
        t22 = t12*t21
        bdd1_m0 = t22  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t23 = sb1*t21
        qdd1_m0 = -t23  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t24 = 1.0/cb2
        t25 = t14*t24
        bdd2_m0 = t25  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t26 = sb2*t24
        qdd2_m0 = -t26  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t27 = on11*qdd1_m0
        t28 = sphi1*t15
        t29 = on12*qdd2_m0
        phidd1_m0 = cphi1*t15 - t27*t28 - t28*t29  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = on21*qdd1_m0
        t31 = sphi2*t16
        t32 = on22*qdd2_m0
        phidd2_m0 = cphi2*t16 - t30*t31 - t31*t32  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = on31*qdd1_m0
        t34 = sphi3*t17
        t35 = on32*qdd2_m0
        phidd3_m0 = cphi3*t17 - t33*t34 - t34*t35  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = on41*qdd1_m0
        t37 = sphi4*t18
        t38 = on42*qdd2_m0
        phidd4_m0 = cphi4*t18 - t36*t37 - t37*t38  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = on51*qdd1_m0
        t40 = sphi5*t19
        t41 = on52*qdd2_m0
        phidd5_m0 = cphi5*t19 - t39*t40 - t40*t41  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t42 = on61*qdd1_m0
        t43 = sphi6*t20
        t44 = on62*qdd2_m0
        phidd6_m0 = cphi6*t20 - t42*t43 - t43*t44  # d2 phi_6/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t45 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t45 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t46 = m21*t45
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t46  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t47 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t47 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t48 = m22*t47
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t48  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t49 = (0.5)*phidd1_m0
        t50 = l11*sphi1
        t51 = t27 + t29
        F_upper1_y_m0 = -m31*(t49*t50 + t51)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t52 = m31*t50
        t53 = (0.5)*t52
        M_upper1_m0 = -I31*phidd1_m0 - t51*t53  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t54 = (0.5)*phidd2_m0
        t55 = l21*sphi2
        t56 = t30 + t32
        F_upper2_y_m0 = -m32*(t54*t55 + t56)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t57 = m32*t55
        t58 = (0.5)*t57
        M_upper2_m0 = -I32*phidd2_m0 - t56*t58  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t59 = (0.5)*phidd3_m0
        t60 = l31*sphi3
        t61 = t33 + t35
        F_upper3_y_m0 = -m33*(t59*t60 + t61)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t62 = m33*t60
        t63 = (0.5)*t62
        M_upper3_m0 = -I33*phidd3_m0 - t61*t63  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t64 = (0.5)*phidd4_m0
        t65 = l41*sphi4
        t66 = t36 + t38
        F_upper4_y_m0 = -m34*(t64*t65 + t66)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t67 = m34*t65
        t68 = (0.5)*t67
        M_upper4_m0 = -I34*phidd4_m0 - t66*t68  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t69 = (0.5)*phidd5_m0
        t70 = l51*sphi5
        t71 = t39 + t41
        F_upper5_y_m0 = -m35*(t69*t70 + t71)  # inertial force on upper5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t72 = m35*t70
        t73 = (0.5)*t72
        M_upper5_m0 = -I35*phidd5_m0 - t71*t73  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t74 = (0.5)*phidd6_m0
        t75 = l61*sphi6
        t76 = t42 + t44
        F_upper6_y_m0 = -m36*(t74*t75 + t76)  # inertial force on upper6 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t77 = m36*t75
        t78 = (0.5)*t77
        M_upper6_m0 = -I36*phidd6_m0 - t76*t78  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t79 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t49*t79 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t80 = l12*sphi1
        F_lower1_y_m0 = m41*t49*t80  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t81 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t54*t81 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t82 = l22*sphi2
        F_lower2_y_m0 = m42*t54*t82  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t83 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t59*t83 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t84 = l32*sphi3
        F_lower3_y_m0 = m43*t59*t84  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t85 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t64*t85 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t86 = l42*sphi4
        F_lower4_y_m0 = m44*t64*t86  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t87 = cphi5*l52
        F_lower5_x_m0 = -m45*(-t69*t87 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t88 = l52*sphi5
        F_lower5_y_m0 = m45*t69*t88  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower5_m0 = -I45*phidd5_m0 + (0.5)*cphi5*l52*m45  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t89 = cphi6*l62
        F_lower6_x_m0 = -m46*(-t74*t89 + 1.0)  # inertial force on lower6 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t90 = l62*sphi6
        F_lower6_y_m0 = m46*t74*t90  # inertial force on lower6 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower6_m0 = -I46*phidd6_m0 + (0.5)*cphi6*l62*m46  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t91 = -mN
        F_platform_x_m0 = t91  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t92 = (0.5)*l0*mN
        t93 = ca*t92
        M_platform_m0 = t93  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t94 = on11*t23
        t95 = on12*t26
        t96 = t94 + t95
        t97 = on21*t23
        t98 = on22*t26
        t99 = t97 + t98
        t100 = on31*t23
        t101 = on32*t26
        t102 = t100 + t101
        t103 = on41*t23
        t104 = on42*t26
        t105 = t103 + t104
        t106 = on51*t23
        t107 = on52*t26
        t108 = t106 + t107
        t109 = on61*t23
        t110 = on62*t26
        t111 = t109 + t110
        t112 = t15*(cphi1 + sphi1*t94 + sphi1*t95)
        t113 = t16*(cphi2 + sphi2*t97 + sphi2*t98)
        t114 = t17*(cphi3 + sphi3*t100 + sphi3*t101)
        t115 = t18*(cphi4 + sphi4*t103 + sphi4*t104)
        t116 = t19*(cphi5 + sphi5*t106 + sphi5*t107)
        t117 = t20*(cphi6 + sphi6*t109 + sphi6*t110)
        Q_x_m0 = F_link1_y_m0*sb1*t21 + F_link2_y_m0*sb2*t24 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_lower5_x_m0 - F_lower6_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t21 + F_slider2_y_m0*sb2*t24 + F_upper1_y_m0*t96 + F_upper2_y_m0*t99 + F_upper3_y_m0*t102 + F_upper4_y_m0*t105 + F_upper5_y_m0*t108 + F_upper6_y_m0*t111 - M_link1_m0*t22 - M_link2_m0*t25 - M_lower1_m0*t112 - M_lower2_m0*t113 - M_lower3_m0*t114 - M_lower4_m0*t115 - M_lower5_m0*t116 - M_lower6_m0*t117 - M_upper1_m0*t112 - M_upper2_m0*t113 - M_upper3_m0*t114 - M_upper4_m0*t115 - M_upper5_m0*t116 - M_upper6_m0*t117  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t118 = on11 + on12
        t119 = on21 + on22
        t120 = on31 + on32
        t121 = on41 + on42
        t122 = on51 + on52
        t123 = on61 + on62
        t124 = t28*(1.0 - t118)
        t125 = t31*(1.0 - t119)
        t126 = t34*(1.0 - t120)
        t127 = t37*(1.0 - t121)
        t128 = t40*(1.0 - t122)
        t129 = t43*(1.0 - t123)
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_lower5_y_m0 - F_lower6_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t118 - F_upper2_y_m0*t119 - F_upper3_y_m0*t120 - F_upper4_y_m0*t121 - F_upper5_y_m0*t122 - F_upper6_y_m0*t123 - M_lower1_m0*t124 - M_lower2_m0*t125 - M_lower3_m0*t126 - M_lower4_m0*t127 - M_lower5_m0*t128 - M_lower6_m0*t129 - M_upper1_m0*t124 - M_upper2_m0*t125 - M_upper3_m0*t126 - M_upper4_m0*t127 - M_upper5_m0*t128 - M_upper6_m0*t129  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t130 = t15*(-cphi1*t1 + sphi1*t0)
        t131 = t16*(-cphi2*t3 + sphi2*t2)
        t132 = t17*(-cphi3*t5 + sphi3*t4)
        t133 = t18*(-cphi4*t7 + sphi4*t6)
        t134 = t19*(-cphi5*t9 + sphi5*t8)
        t135 = t20*(-cphi6*t11 + sphi6*t10)
        Q_alpha_m0 = F_lower1_x_m0*t1 - F_lower1_y_m0*t0 + F_lower2_x_m0*t3 - F_lower2_y_m0*t2 + F_lower3_x_m0*t5 - F_lower3_y_m0*t4 + F_lower4_x_m0*t7 - F_lower4_y_m0*t6 + F_lower5_x_m0*t9 - F_lower5_y_m0*t8 + F_lower6_x_m0*t11 - F_lower6_y_m0*t10 - M_lower1_m0*t130 - M_lower2_m0*t131 - M_lower3_m0*t132 - M_lower4_m0*t133 - M_lower5_m0*t134 - M_lower6_m0*t135 - M_platform_m0 - M_upper1_m0*t130 - M_upper2_m0*t131 - M_upper3_m0*t132 - M_upper4_m0*t133 - M_upper5_m0*t134 - M_upper6_m0*t135  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = -on11*t28 - on12*t28 + sphi1*t15  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = -on21*t31 - on22*t31 + sphi2*t16  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = -on31*t34 - on32*t34 + sphi3*t17  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd4_m1 = -on41*t37 - on42*t37 + sphi4*t18  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd5_m1 = -on51*t40 - on52*t40 + sphi5*t19  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd6_m1 = -on61*t43 - on62*t43 + sphi6*t20  # d2 phi_6/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t46  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t48  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t136 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(t118 + t136*t50)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - t118*t53  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t137 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(t119 + t137*t55)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - t119*t58  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t138 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(t120 + t138*t60)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - t120*t63  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t139 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(t121 + t139*t65)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper4_m1 = -I34*phidd4_m1 - t121*t68  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t140 = (0.5)*phidd5_m1
        F_upper5_y_m1 = -m35*(t122 + t140*t70)  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper5_m1 = -I35*phidd5_m1 - t122*t73  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t141 = (0.5)*phidd6_m1
        F_upper6_y_m1 = -m36*(t123 + t141*t75)  # inertial force on upper6 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper6_m1 = -I36*phidd6_m1 - t123*t78  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t79  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t136*t80 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t81  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t137*t82 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t83  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t138*t84 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t85  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t139*t86 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_x_m1 = (0.5)*m45*phidd5_m1*t87  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_y_m1 = -m45*(-t140*t88 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower5_m1 = -I45*phidd5_m1 + (0.5)*l52*m45*sphi5  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower6_x_m1 = (0.5)*m46*phidd6_m1*t89  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower6_y_m1 = -m46*(-t141*t90 + 1.0)  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower6_m1 = -I46*phidd6_m1 + (0.5)*l62*m46*sphi6  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t91  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t142 = sa*t92
        M_platform_m1 = t142  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t21 + F_link2_y_m1*sb2*t24 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 - F_lower5_x_m1 - F_lower6_x_m1 + F_slider1_y_m1*sb1*t21 + F_slider2_y_m1*sb2*t24 + F_upper1_y_m1*t96 + F_upper2_y_m1*t99 + F_upper3_y_m1*t102 + F_upper4_y_m1*t105 + F_upper5_y_m1*t108 + F_upper6_y_m1*t111 - M_link1_m1*t22 - M_link2_m1*t25 - M_lower1_m1*t112 - M_lower2_m1*t113 - M_lower3_m1*t114 - M_lower4_m1*t115 - M_lower5_m1*t116 - M_lower6_m1*t117 - M_upper1_m1*t112 - M_upper2_m1*t113 - M_upper3_m1*t114 - M_upper4_m1*t115 - M_upper5_m1*t116 - M_upper6_m1*t117  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_lower5_y_m1 - F_lower6_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t118 - F_upper2_y_m1*t119 - F_upper3_y_m1*t120 - F_upper4_y_m1*t121 - F_upper5_y_m1*t122 - F_upper6_y_m1*t123 - M_lower1_m1*t124 - M_lower2_m1*t125 - M_lower3_m1*t126 - M_lower4_m1*t127 - M_lower5_m1*t128 - M_lower6_m1*t129 - M_upper1_m1*t124 - M_upper2_m1*t125 - M_upper3_m1*t126 - M_upper4_m1*t127 - M_upper5_m1*t128 - M_upper6_m1*t129  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t1 - F_lower1_y_m1*t0 + F_lower2_x_m1*t3 - F_lower2_y_m1*t2 + F_lower3_x_m1*t5 - F_lower3_y_m1*t4 + F_lower4_x_m1*t7 - F_lower4_y_m1*t6 + F_lower5_x_m1*t9 - F_lower5_y_m1*t8 + F_lower6_x_m1*t11 - F_lower6_y_m1*t10 - M_lower1_m1*t130 - M_lower2_m1*t131 - M_lower3_m1*t132 - M_lower4_m1*t133 - M_lower5_m1*t134 - M_lower6_m1*t135 - M_platform_m1 - M_upper1_m1*t130 - M_upper2_m1*t131 - M_upper3_m1*t132 - M_upper4_m1*t133 - M_upper5_m1*t134 - M_upper6_m1*t135  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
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
        aB6_x_m2 = -t11  # acceleration of B6 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB6_y_m2 = t10  # acceleration of B6 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*cphi1*t15 + aB1_y_m2*t28  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*cphi2*t16 + aB2_y_m2*t31  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*cphi3*t17 + aB3_y_m2*t34  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd4_m2 = aB4_x_m2*cphi4*t18 + aB4_y_m2*t37  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd5_m2 = aB5_x_m2*cphi5*t19 + aB5_y_m2*t40  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd6_m2 = aB6_x_m2*cphi6*t20 + aB6_y_m2*t43  # d2 phi_6/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t143 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -t143*t52  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t144 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -t144*t57  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t145 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -t145*t62  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t146 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -t146*t67  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t147 = (0.5)*phidd5_m2
        F_upper5_y_m2 = -t147*t72  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper5_m2 = -I35*phidd5_m2  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t148 = (0.5)*phidd6_m2
        F_upper6_y_m2 = -t148*t77  # inertial force on upper6 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper6_m2 = -I36*phidd6_m2  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t143*t79)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t143*t80)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-0.5*aB1_x_m2*t79 - 0.5*aB1_y_m2*t80)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t144*t81)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t144*t82)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-0.5*aB2_x_m2*t81 - 0.5*aB2_y_m2*t82)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t145*t83)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t145*t84)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-0.5*aB3_x_m2*t83 - 0.5*aB3_y_m2*t84)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t146*t85)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t146*t86)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-0.5*aB4_x_m2*t85 - 0.5*aB4_y_m2*t86)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_x_m2 = -m45*(aB5_x_m2 - t147*t87)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_y_m2 = -m45*(aB5_y_m2 - t147*t88)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower5_m2 = -I45*phidd5_m2 - m45*(-0.5*aB5_x_m2*t87 - 0.5*aB5_y_m2*t88)  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower6_x_m2 = -m46*(aB6_x_m2 - t148*t89)  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower6_y_m2 = -m46*(aB6_y_m2 - t148*t90)  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower6_m2 = -I46*phidd6_m2 - m46*(-0.5*aB6_x_m2*t89 - 0.5*aB6_y_m2*t90)  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t93  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t142  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_lower5_x_m2 - F_lower6_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t96 + F_upper2_y_m2*t99 + F_upper3_y_m2*t102 + F_upper4_y_m2*t105 + F_upper5_y_m2*t108 + F_upper6_y_m2*t111 - M_lower1_m2*t112 - M_lower2_m2*t113 - M_lower3_m2*t114 - M_lower4_m2*t115 - M_lower5_m2*t116 - M_lower6_m2*t117 - M_upper1_m2*t112 - M_upper2_m2*t113 - M_upper3_m2*t114 - M_upper4_m2*t115 - M_upper5_m2*t116 - M_upper6_m2*t117  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_lower5_y_m2 - F_lower6_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t118 - F_upper2_y_m2*t119 - F_upper3_y_m2*t120 - F_upper4_y_m2*t121 - F_upper5_y_m2*t122 - F_upper6_y_m2*t123 - M_lower1_m2*t124 - M_lower2_m2*t125 - M_lower3_m2*t126 - M_lower4_m2*t127 - M_lower5_m2*t128 - M_lower6_m2*t129 - M_upper1_m2*t124 - M_upper2_m2*t125 - M_upper3_m2*t126 - M_upper4_m2*t127 - M_upper5_m2*t128 - M_upper6_m2*t129  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t1 - F_lower1_y_m2*t0 + F_lower2_x_m2*t3 - F_lower2_y_m2*t2 + F_lower3_x_m2*t5 - F_lower3_y_m2*t4 + F_lower4_x_m2*t7 - F_lower4_y_m2*t6 + F_lower5_x_m2*t9 - F_lower5_y_m2*t8 + F_lower6_x_m2*t11 - F_lower6_y_m2*t10 - M_lower1_m2*t130 - M_lower2_m2*t131 - M_lower3_m2*t132 - M_lower4_m2*t133 - M_lower5_m2*t134 - M_lower6_m2*t135 - M_platform_m2 - M_upper1_m2*t130 - M_upper2_m2*t131 - M_upper3_m2*t132 - M_upper4_m2*t133 - M_upper5_m2*t134 - M_upper6_m2*t135  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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
    theta : (92,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on61 = theta[80]
    on62 = theta[81]
    a6x = theta[82]
    a6y = theta[83]
    b6x = theta[84]
    b6y = theta[85]
    l61 = theta[86]
    l62 = theta[87]
    m36 = theta[88]
    m46 = theta[89]
    I36 = theta[90]
    I46 = theta[91]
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
        t30 = b6x*ca
        t31 = b6y*sa
        t32 = t30 - t31
        B6_x = t32 + x  # position of strut 6's platform joint B_6 (m)
        t33 = b6x*sa
        t34 = b6y*ca
        t35 = t33 + t34
        B6_y = t35 + y  # position of strut 6's platform joint B_6 (m)
        # Eq. 2
        t36 = 1.0/L1
        t37 = (0.5)*d
        sb1 = t36*(t37 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t38 = L1*cb1
        q1 = t38 + y  # slider 1 position (m)
        # Eq. 2
        t39 = 1.0/L2
        sb2 = t39*(-t37 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t40 = L2*cb2
        q2 = t40 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t37  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t41 = 1.0/l1
        sphi1 = -BE1_x*t41  # sin(phi_1)
        cphi1 = BE1_y*t41  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t37  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t42 = 1.0/l2
        sphi2 = -BE2_x*t42  # sin(phi_2)
        cphi2 = BE2_y*t42  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t37  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t43 = 1.0/l3
        sphi3 = -BE3_x*t43  # sin(phi_3)
        cphi3 = BE3_y*t43  # cos(phi_3)
        BE4_x = -B4_x + a4x + (0.5)*d*on42 - on41*t37  # E_4 - B4 (m)
        BE4_y = -B4_y + a4y + on41*q1 + on42*q2  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t44 = 1.0/l4
        sphi4 = -BE4_x*t44  # sin(phi_4)
        cphi4 = BE4_y*t44  # cos(phi_4)
        BE5_x = -B5_x + a5x + (0.5)*d*on52 - on51*t37  # E_5 - B5 (m)
        BE5_y = -B5_y + a5y + on51*q1 + on52*q2  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t45 = 1.0/l5
        sphi5 = -BE5_x*t45  # sin(phi_5)
        cphi5 = BE5_y*t45  # cos(phi_5)
        BE6_x = -B6_x + a6x + (0.5)*d*on62 - on61*t37  # E_6 - B6 (m)
        BE6_y = -B6_y + a6y + on61*q1 + on62*q2  # E_6 - B6 (m)
        # Eqs. 6-8
        l6 = math.sqrt((BE6_x*BE6_x) + (BE6_y*BE6_y))  # strut 6 length (m)
        # Eq. 3
        t46 = 1.0/l6
        sphi6 = -BE6_x*t46  # sin(phi_6)
        cphi6 = BE6_y*t46  # cos(phi_6)
        # Eq. 9
        t47 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t47  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t47  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t47  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t47  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*t27 - alphad*t28 - t47  # velocity of B5 (m/s)
        vB5_y = alphad*t24 - alphad*t25 + yd  # velocity of B5 (m/s)
        vB6_x = -alphad*t33 - alphad*t34 - t47  # velocity of B6 (m/s)
        vB6_y = alphad*t30 - alphad*t31 + yd  # velocity of B6 (m/s)
        # Eq. 10
        t48 = 1.0/cb1
        t49 = sb1*xd
        t50 = cb1*yd - t49
        qd1 = t48*t50  # slider 1 rate (m/s)
        # Eq. 11
        t51 = t36*t48
        bd1 = t51*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t52 = 1.0/cb2
        t53 = sb2*xd
        t54 = cb2*yd - t53
        qd2 = t52*t54  # slider 2 rate (m/s)
        # Eq. 11
        t55 = t39*t52
        bd2 = t55*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t56 = sphi1*vB1_x
        t57 = on11*qd1
        t58 = on12*qd2
        ld1 = cphi1*t57 + cphi1*t58 - cphi1*vB1_y + t56  # strut 1 stretch rate (m/s)
        # Eq. 13
        t59 = cphi1*vB1_x - sphi1*t57 - sphi1*t58 + sphi1*vB1_y
        phid1 = t41*t59  # d phi_1/dt (rad/s)
        # Eq. 12
        t60 = sphi2*vB2_x
        t61 = on21*qd1
        t62 = on22*qd2
        ld2 = cphi2*t61 + cphi2*t62 - cphi2*vB2_y + t60  # strut 2 stretch rate (m/s)
        # Eq. 13
        t63 = cphi2*vB2_x - sphi2*t61 - sphi2*t62 + sphi2*vB2_y
        phid2 = t42*t63  # d phi_2/dt (rad/s)
        # Eq. 12
        t64 = sphi3*vB3_x
        t65 = on31*qd1
        t66 = on32*qd2
        ld3 = cphi3*t65 + cphi3*t66 - cphi3*vB3_y + t64  # strut 3 stretch rate (m/s)
        # Eq. 13
        t67 = cphi3*vB3_x - sphi3*t65 - sphi3*t66 + sphi3*vB3_y
        phid3 = t43*t67  # d phi_3/dt (rad/s)
        # Eq. 12
        t68 = sphi4*vB4_x
        t69 = on41*qd1
        t70 = on42*qd2
        ld4 = cphi4*t69 + cphi4*t70 - cphi4*vB4_y + t68  # strut 4 stretch rate (m/s)
        # Eq. 13
        t71 = cphi4*vB4_x - sphi4*t69 - sphi4*t70 + sphi4*vB4_y
        phid4 = t44*t71  # d phi_4/dt (rad/s)
        # Eq. 12
        t72 = sphi5*vB5_x
        t73 = on51*qd1
        t74 = on52*qd2
        ld5 = cphi5*t73 + cphi5*t74 - cphi5*vB5_y + t72  # strut 5 stretch rate (m/s)
        # Eq. 13
        t75 = cphi5*vB5_x - sphi5*t73 - sphi5*t74 + sphi5*vB5_y
        phid5 = t45*t75  # d phi_5/dt (rad/s)
        # Eq. 12
        t76 = sphi6*vB6_x
        t77 = on61*qd1
        t78 = on62*qd2
        ld6 = cphi6*t77 + cphi6*t78 - cphi6*vB6_y + t76  # strut 6 stretch rate (m/s)
        # Eq. 13
        t79 = cphi6*vB6_x - sphi6*t77 - sphi6*t78 + sphi6*vB6_y
        phid6 = t46*t79  # d phi_6/dt (rad/s)
        # Eq. 26
        t80 = (alphad*alphad)
        aB1_x_c = b1y*sa*t80 - t0*t80  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -t3*t80 - t4*t80  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = b2y*sa*t80 - t6*t80  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -t10*t80 - t80*t9  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB3_x_c = b3y*sa*t80 - t12*t80  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB3_y_c = -t15*t80 - t16*t80  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB4_x_c = b4y*sa*t80 - t18*t80  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB4_y_c = -t21*t80 - t22*t80  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB5_x_c = b5y*sa*t80 - t24*t80  # acceleration of B5 (m/s^2), at pddot = 0, g = 0
        aB5_y_c = -t27*t80 - t28*t80  # acceleration of B5 (m/s^2), at pddot = 0, g = 0
        aB6_x_c = b6y*sa*t80 - t30*t80  # acceleration of B6 (m/s^2), at pddot = 0, g = 0
        aB6_y_c = -t33*t80 - t34*t80  # acceleration of B6 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t81 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t36*t49*t81  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t48*yd - t50*t81) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t82 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t39*t53*t82  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t52*yd - t54*t82) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t83 = on11*qdd1_c
        t84 = sphi1*t41
        t85 = on12*qdd2_c
        phidd1_c = aB1_x_c*cphi1*t41 + aB1_y_c*sphi1*t41 + cphi1*phid1*t41*(-t57 - t58 + vB1_y) - phid1*t41*t56 - t83*t84 - t84*t85 - ld1*t59/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t86 = on21*qdd1_c
        t87 = sphi2*t42
        t88 = on22*qdd2_c
        phidd2_c = aB2_x_c*cphi2*t42 + aB2_y_c*sphi2*t42 + cphi2*phid2*t42*(-t61 - t62 + vB2_y) - phid2*t42*t60 - t86*t87 - t87*t88 - ld2*t63/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t89 = on31*qdd1_c
        t90 = sphi3*t43
        t91 = on32*qdd2_c
        phidd3_c = aB3_x_c*cphi3*t43 + aB3_y_c*sphi3*t43 + cphi3*phid3*t43*(-t65 - t66 + vB3_y) - phid3*t43*t64 - t89*t90 - t90*t91 - ld3*t67/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        t92 = on41*qdd1_c
        t93 = sphi4*t44
        t94 = on42*qdd2_c
        phidd4_c = aB4_x_c*cphi4*t44 + aB4_y_c*sphi4*t44 + cphi4*phid4*t44*(-t69 - t70 + vB4_y) - phid4*t44*t68 - t92*t93 - t93*t94 - ld4*t71/(l4*l4)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0, g = 0
        t95 = on51*qdd1_c
        t96 = sphi5*t45
        t97 = on52*qdd2_c
        phidd5_c = aB5_x_c*cphi5*t45 + aB5_y_c*sphi5*t45 + cphi5*phid5*t45*(-t73 - t74 + vB5_y) - phid5*t45*t72 - t95*t96 - t96*t97 - ld5*t75/(l5*l5)  # d2 phi_5/dt2 (rad/s^2), at pddot = 0, g = 0
        t98 = on61*qdd1_c
        t99 = sphi6*t46
        t100 = on62*qdd2_c
        phidd6_c = aB6_x_c*cphi6*t46 + aB6_y_c*sphi6*t46 + cphi6*phid6*t46*(-t77 - t78 + vB6_y) - phid6*t46*t76 - t100*t99 - t98*t99 - ld6*t79/(l6*l6)  # d2 phi_6/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t101 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t38 + bdd1_c*t101 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t101  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t102 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t40 + bdd2_c*t102 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t102  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t103 = (0.5)*l11
        t104 = (phid1*phid1)
        t105 = cphi1*t104
        t106 = phidd1_c*sphi1
        t107 = t83 + t85
        F_upper1_y_c = -m31*(t103*t105 + t103*t106 + t107)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - m31*sphi1*t103*t107  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t108 = (0.5)*l21
        t109 = (phid2*phid2)
        t110 = cphi2*t109
        t111 = phidd2_c*sphi2
        t112 = t86 + t88
        F_upper2_y_c = -m32*(t108*t110 + t108*t111 + t112)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - m32*sphi2*t108*t112  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        t113 = (0.5)*l31
        t114 = (phid3*phid3)
        t115 = cphi3*t114
        t116 = phidd3_c*sphi3
        t117 = t89 + t91
        F_upper3_y_c = -m33*(t113*t115 + t113*t116 + t117)  # inertial force on upper3 (N), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c - m33*sphi3*t113*t117  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        t118 = (0.5)*l41
        t119 = (phid4*phid4)
        t120 = cphi4*t119
        t121 = phidd4_c*sphi4
        t122 = t92 + t94
        F_upper4_y_c = -m34*(t118*t120 + t118*t121 + t122)  # inertial force on upper4 (N), at pddot = 0, g = 0
        M_upper4_c = -I34*phidd4_c - m34*sphi4*t118*t122  # inertial moment on upper4 about its pivot (N m), at pddot = 0, g = 0
        t123 = (0.5)*l51
        t124 = (phid5*phid5)
        t125 = cphi5*t124
        t126 = phidd5_c*sphi5
        t127 = t95 + t97
        F_upper5_y_c = -m35*(t123*t125 + t123*t126 + t127)  # inertial force on upper5 (N), at pddot = 0, g = 0
        M_upper5_c = -I35*phidd5_c - m35*sphi5*t123*t127  # inertial moment on upper5 about its pivot (N m), at pddot = 0, g = 0
        t128 = (0.5)*l61
        t129 = (phid6*phid6)
        t130 = cphi6*t129
        t131 = phidd6_c*sphi6
        t132 = t100 + t98
        F_upper6_y_c = -m36*(t128*t130 + t128*t131 + t132)  # inertial force on upper6 (N), at pddot = 0, g = 0
        M_upper6_c = -I36*phidd6_c - m36*sphi6*t128*t132  # inertial moment on upper6 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t133 = (0.5)*l12
        t134 = sphi1*t133
        t135 = cphi1*t133
        F_lower1_x_c = -m41*(aB1_x_c - phidd1_c*t135 + t104*t134)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t105*t133 - t106*t133)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_x_c*t135 - aB1_y_c*t134)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t136 = (0.5)*l22
        t137 = sphi2*t136
        t138 = cphi2*t136
        F_lower2_x_c = -m42*(aB2_x_c - phidd2_c*t138 + t109*t137)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t110*t136 - t111*t136)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_x_c*t138 - aB2_y_c*t137)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t139 = (0.5)*l32
        t140 = sphi3*t139
        t141 = cphi3*t139
        F_lower3_x_c = -m43*(aB3_x_c - phidd3_c*t141 + t114*t140)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(aB3_y_c - t115*t139 - t116*t139)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB3_x_c*t141 - aB3_y_c*t140)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        t142 = (0.5)*l42
        t143 = sphi4*t142
        t144 = cphi4*t142
        F_lower4_x_c = -m44*(aB4_x_c - phidd4_c*t144 + t119*t143)  # inertial force on lower4 (N), at pddot = 0, g = 0
        F_lower4_y_c = -m44*(aB4_y_c - t120*t142 - t121*t142)  # inertial force on lower4 (N), at pddot = 0, g = 0
        M_lower4_c = -I44*phidd4_c - m44*(-aB4_x_c*t144 - aB4_y_c*t143)  # inertial moment on lower4 about its pivot (N m), at pddot = 0, g = 0
        t145 = (0.5)*l52
        t146 = sphi5*t145
        t147 = cphi5*t145
        F_lower5_x_c = -m45*(aB5_x_c - phidd5_c*t147 + t124*t146)  # inertial force on lower5 (N), at pddot = 0, g = 0
        F_lower5_y_c = -m45*(aB5_y_c - t125*t145 - t126*t145)  # inertial force on lower5 (N), at pddot = 0, g = 0
        M_lower5_c = -I45*phidd5_c - m45*(-aB5_x_c*t147 - aB5_y_c*t146)  # inertial moment on lower5 about its pivot (N m), at pddot = 0, g = 0
        t148 = (0.5)*l62
        t149 = sphi6*t148
        t150 = cphi6*t148
        F_lower6_x_c = -m46*(aB6_x_c - phidd6_c*t150 + t129*t149)  # inertial force on lower6 (N), at pddot = 0, g = 0
        F_lower6_y_c = -m46*(aB6_y_c - t130*t148 - t131*t148)  # inertial force on lower6 (N), at pddot = 0, g = 0
        M_lower6_c = -I46*phidd6_c - m46*(-aB6_x_c*t150 - aB6_y_c*t149)  # inertial moment on lower6 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t151 = (0.5)*l0*mN*t80
        F_platform_x_c = -sa*t151  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t151  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t152 = sb1*t48
        t153 = on11*t152
        t154 = sb2*t52
        t155 = on12*t154
        t156 = on21*t152
        t157 = on22*t154
        t158 = on31*t152
        t159 = on32*t154
        t160 = on41*t152
        t161 = on42*t154
        t162 = on51*t152
        t163 = on52*t154
        t164 = on61*t152
        t165 = on62*t154
        t166 = t41*(cphi1 + sphi1*t153 + sphi1*t155)
        t167 = t42*(cphi2 + sphi2*t156 + sphi2*t157)
        t168 = t43*(cphi3 + sphi3*t158 + sphi3*t159)
        t169 = t44*(cphi4 + sphi4*t160 + sphi4*t161)
        t170 = t45*(cphi5 + sphi5*t162 + sphi5*t163)
        t171 = t46*(cphi6 + sphi6*t164 + sphi6*t165)
        Q_x_c = F_link1_y_c*sb1*t48 + F_link2_y_c*sb2*t52 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_lower4_x_c - F_lower5_x_c - F_lower6_x_c - F_platform_x_c + F_slider1_y_c*sb1*t48 + F_slider2_y_c*sb2*t52 + F_upper1_y_c*(t153 + t155) + F_upper2_y_c*(t156 + t157) + F_upper3_y_c*(t158 + t159) + F_upper4_y_c*(t160 + t161) + F_upper5_y_c*(t162 + t163) + F_upper6_y_c*(t164 + t165) - M_link1_c*t51 - M_link2_c*t55 - M_lower1_c*t166 - M_lower2_c*t167 - M_lower3_c*t168 - M_lower4_c*t169 - M_lower5_c*t170 - M_lower6_c*t171 - M_upper1_c*t166 - M_upper2_c*t167 - M_upper3_c*t168 - M_upper4_c*t169 - M_upper5_c*t170 - M_upper6_c*t171  # generalized force on x (N), at pddot = 0, g = 0
        t172 = on11 + on12
        t173 = on21 + on22
        t174 = on31 + on32
        t175 = on41 + on42
        t176 = on51 + on52
        t177 = on61 + on62
        t178 = t84*(1.0 - t172)
        t179 = t87*(1.0 - t173)
        t180 = t90*(1.0 - t174)
        t181 = t93*(1.0 - t175)
        t182 = t96*(1.0 - t176)
        t183 = t99*(1.0 - t177)
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_lower4_y_c - F_lower5_y_c - F_lower6_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t172 - F_upper2_y_c*t173 - F_upper3_y_c*t174 - F_upper4_y_c*t175 - F_upper5_y_c*t176 - F_upper6_y_c*t177 - M_lower1_c*t178 - M_lower2_c*t179 - M_lower3_c*t180 - M_lower4_c*t181 - M_lower5_c*t182 - M_lower6_c*t183 - M_upper1_c*t178 - M_upper2_c*t179 - M_upper3_c*t180 - M_upper4_c*t181 - M_upper5_c*t182 - M_upper6_c*t183  # generalized force on y (N), at pddot = 0, g = 0
        t184 = t41*(-cphi1*t5 + sphi1*t2)
        t185 = t42*(-cphi2*t11 + sphi2*t8)
        t186 = t43*(-cphi3*t17 + sphi3*t14)
        t187 = t44*(-cphi4*t23 + sphi4*t20)
        t188 = t45*(-cphi5*t29 + sphi5*t26)
        t189 = t46*(-cphi6*t35 + sphi6*t32)
        Q_alpha_c = F_lower1_x_c*t5 - F_lower1_y_c*t2 + F_lower2_x_c*t11 - F_lower2_y_c*t8 + F_lower3_x_c*t17 - F_lower3_y_c*t14 + F_lower4_x_c*t23 - F_lower4_y_c*t20 + F_lower5_x_c*t29 - F_lower5_y_c*t26 + F_lower6_x_c*t35 - F_lower6_y_c*t32 - M_lower1_c*t184 - M_lower2_c*t185 - M_lower3_c*t186 - M_lower4_c*t187 - M_lower5_c*t188 - M_lower6_c*t189 - M_upper1_c*t184 - M_upper2_c*t185 - M_upper3_c*t186 - M_upper4_c*t187 - M_upper5_c*t188 - M_upper6_c*t189  # generalized force on alpha (N m), at pddot = 0, g = 0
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
    theta : (92,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
    on61 = theta[80]
    on62 = theta[81]
    a6x = theta[82]
    a6y = theta[83]
    b6x = theta[84]
    b6y = theta[85]
    l61 = theta[86]
    l62 = theta[87]
    m36 = theta[88]
    m46 = theta[89]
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
        t10 = b6x*ca - b6y*sa
        B6_x = t10 + x  # position of strut 6's platform joint B_6 (m)
        t11 = b6x*sa + b6y*ca
        B6_y = t11 + y  # position of strut 6's platform joint B_6 (m)
        # Eq. 2
        t12 = 1.0/L1
        t13 = (0.5)*d
        sb1 = t12*(t13 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t14 = 1.0/L2
        sb2 = t14*(-t13 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t13  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t15 = 1.0/l1
        sphi1 = -BE1_x*t15  # sin(phi_1)
        cphi1 = BE1_y*t15  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t13  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t16 = 1.0/l2
        sphi2 = -BE2_x*t16  # sin(phi_2)
        cphi2 = BE2_y*t16  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t13  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t17 = 1.0/l3
        sphi3 = -BE3_x*t17  # sin(phi_3)
        cphi3 = BE3_y*t17  # cos(phi_3)
        BE4_x = -B4_x + a4x + (0.5)*d*on42 - on41*t13  # E_4 - B4 (m)
        BE4_y = -B4_y + a4y + on41*q1 + on42*q2  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t18 = 1.0/l4
        sphi4 = -BE4_x*t18  # sin(phi_4)
        cphi4 = BE4_y*t18  # cos(phi_4)
        BE5_x = -B5_x + a5x + (0.5)*d*on52 - on51*t13  # E_5 - B5 (m)
        BE5_y = -B5_y + a5y + on51*q1 + on52*q2  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t19 = 1.0/l5
        sphi5 = -BE5_x*t19  # sin(phi_5)
        cphi5 = BE5_y*t19  # cos(phi_5)
        BE6_x = -B6_x + a6x + (0.5)*d*on62 - on61*t13  # E_6 - B6 (m)
        BE6_y = -B6_y + a6y + on61*q1 + on62*q2  # E_6 - B6 (m)
        # Eqs. 6-8
        l6 = math.sqrt((BE6_x*BE6_x) + (BE6_y*BE6_y))  # strut 6 length (m)
        # Eq. 3
        t20 = 1.0/l6
        sphi6 = -BE6_x*t20  # sin(phi_6)
        cphi6 = BE6_y*t20  # cos(phi_6)
        # Eqs. 32-33
        F_slider1_y_g = -g*m11  # inertial force on slider1 (N), at pdot = 0, pddot = 0
        F_slider2_y_g = -g*m12  # inertial force on slider2 (N), at pdot = 0, pddot = 0
        # Eqs. 34-35
        t21 = g*m21
        F_link1_y_g = -t21  # inertial force on link1 (N), at pdot = 0, pddot = 0
        M_link1_g = -0.5*L1*sb1*t21  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = 0
        t22 = g*m22
        F_link2_y_g = -t22  # inertial force on link2 (N), at pdot = 0, pddot = 0
        M_link2_g = -0.5*L2*sb2*t22  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 36-37
        t23 = g*m31
        F_upper1_y_g = -t23  # inertial force on upper1 (N), at pdot = 0, pddot = 0
        t24 = (0.5)*sphi1
        M_upper1_g = -l11*t23*t24  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = 0
        t25 = g*m32
        F_upper2_y_g = -t25  # inertial force on upper2 (N), at pdot = 0, pddot = 0
        t26 = (0.5)*sphi2
        M_upper2_g = -l21*t25*t26  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = 0
        t27 = g*m33
        F_upper3_y_g = -t27  # inertial force on upper3 (N), at pdot = 0, pddot = 0
        t28 = (0.5)*sphi3
        M_upper3_g = -l31*t27*t28  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = 0
        t29 = g*m34
        F_upper4_y_g = -t29  # inertial force on upper4 (N), at pdot = 0, pddot = 0
        t30 = (0.5)*sphi4
        M_upper4_g = -l41*t29*t30  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = 0
        t31 = g*m35
        F_upper5_y_g = -t31  # inertial force on upper5 (N), at pdot = 0, pddot = 0
        t32 = (0.5)*sphi5
        M_upper5_g = -l51*t31*t32  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = 0
        t33 = g*m36
        F_upper6_y_g = -t33  # inertial force on upper6 (N), at pdot = 0, pddot = 0
        t34 = (0.5)*sphi6
        M_upper6_g = -l61*t33*t34  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t35 = g*m41
        F_lower1_y_g = -t35  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t24*t35  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        t36 = g*m42
        F_lower2_y_g = -t36  # inertial force on lower2 (N), at pdot = 0, pddot = 0
        M_lower2_g = l22*t26*t36  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = 0
        t37 = g*m43
        F_lower3_y_g = -t37  # inertial force on lower3 (N), at pdot = 0, pddot = 0
        M_lower3_g = l32*t28*t37  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = 0
        t38 = g*m44
        F_lower4_y_g = -t38  # inertial force on lower4 (N), at pdot = 0, pddot = 0
        M_lower4_g = l42*t30*t38  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = 0
        t39 = g*m45
        F_lower5_y_g = -t39  # inertial force on lower5 (N), at pdot = 0, pddot = 0
        M_lower5_g = l52*t32*t39  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = 0
        t40 = g*m46
        F_lower6_y_g = -t40  # inertial force on lower6 (N), at pdot = 0, pddot = 0
        M_lower6_g = l62*t34*t40  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 40-41
        t41 = g*mN
        F_platform_y_g = -t41  # inertial force on platform (N), at pdot = 0, pddot = 0
        M_platform_g = (0.5)*l0*sa*t41  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = 0
        # Eq. 43
        t42 = 1.0/cb1
        t43 = sb1*t42
        t44 = on11*t43
        t45 = 1.0/cb2
        t46 = sb2*t45
        t47 = on12*t46
        t48 = on21*t43
        t49 = on22*t46
        t50 = on31*t43
        t51 = on32*t46
        t52 = on41*t43
        t53 = on42*t46
        t54 = on51*t43
        t55 = on52*t46
        t56 = on61*t43
        t57 = on62*t46
        t58 = t15*(cphi1 + sphi1*t44 + sphi1*t47)
        t59 = t16*(cphi2 + sphi2*t48 + sphi2*t49)
        t60 = t17*(cphi3 + sphi3*t50 + sphi3*t51)
        t61 = t18*(cphi4 + sphi4*t52 + sphi4*t53)
        t62 = t19*(cphi5 + sphi5*t54 + sphi5*t55)
        t63 = t20*(cphi6 + sphi6*t56 + sphi6*t57)
        Q_x_g = F_link1_y_g*sb1*t42 + F_link2_y_g*sb2*t45 + F_slider1_y_g*sb1*t42 + F_slider2_y_g*sb2*t45 + F_upper1_y_g*(t44 + t47) + F_upper2_y_g*(t48 + t49) + F_upper3_y_g*(t50 + t51) + F_upper4_y_g*(t52 + t53) + F_upper5_y_g*(t54 + t55) + F_upper6_y_g*(t56 + t57) - M_link1_g*t12*t42 - M_link2_g*t14*t45 - M_lower1_g*t58 - M_lower2_g*t59 - M_lower3_g*t60 - M_lower4_g*t61 - M_lower5_g*t62 - M_lower6_g*t63 - M_upper1_g*t58 - M_upper2_g*t59 - M_upper3_g*t60 - M_upper4_g*t61 - M_upper5_g*t62 - M_upper6_g*t63  # generalized force on x (N), at pdot = 0, pddot = 0
        t64 = on11 + on12
        t65 = on21 + on22
        t66 = on31 + on32
        t67 = on41 + on42
        t68 = on51 + on52
        t69 = on61 + on62
        t70 = sphi1*t15*(1.0 - t64)
        t71 = sphi2*t16*(1.0 - t65)
        t72 = sphi3*t17*(1.0 - t66)
        t73 = sphi4*t18*(1.0 - t67)
        t74 = sphi5*t19*(1.0 - t68)
        t75 = sphi6*t20*(1.0 - t69)
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_lower4_y_g - F_lower5_y_g - F_lower6_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t64 - F_upper2_y_g*t65 - F_upper3_y_g*t66 - F_upper4_y_g*t67 - F_upper5_y_g*t68 - F_upper6_y_g*t69 - M_lower1_g*t70 - M_lower2_g*t71 - M_lower3_g*t72 - M_lower4_g*t73 - M_lower5_g*t74 - M_lower6_g*t75 - M_upper1_g*t70 - M_upper2_g*t71 - M_upper3_g*t72 - M_upper4_g*t73 - M_upper5_g*t74 - M_upper6_g*t75  # generalized force on y (N), at pdot = 0, pddot = 0
        t76 = t15*(-cphi1*t1 + sphi1*t0)
        t77 = t16*(-cphi2*t3 + sphi2*t2)
        t78 = t17*(-cphi3*t5 + sphi3*t4)
        t79 = t18*(-cphi4*t7 + sphi4*t6)
        t80 = t19*(-cphi5*t9 + sphi5*t8)
        t81 = t20*(-cphi6*t11 + sphi6*t10)
        Q_alpha_g = -F_lower1_y_g*t0 - F_lower2_y_g*t2 - F_lower3_y_g*t4 - F_lower4_y_g*t6 - F_lower5_y_g*t8 - F_lower6_y_g*t10 - M_lower1_g*t76 - M_lower2_g*t77 - M_lower3_g*t78 - M_lower4_g*t79 - M_lower5_g*t80 - M_lower6_g*t81 - M_platform_g - M_upper1_g*t76 - M_upper2_g*t77 - M_upper3_g*t78 - M_upper4_g*t79 - M_upper5_g*t80 - M_upper6_g*t81  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
