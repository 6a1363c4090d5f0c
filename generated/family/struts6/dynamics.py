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
        E1_x = a1x - on11*t37 + on12*t37  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t37 + on22*t37  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t37 + on32*t37  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t37 + on42*t37  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t37 + on52*t37  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        E6_x = a6x - on61*t37 + on62*t37  # upper joint E_6 of strut 6 (m)
        E6_y = a6y + on61*q1 + on62*q2  # upper joint E_6 of strut 6 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t41 = 1.0/l1
        sphi1 = -BE1_x*t41  # sin(phi_1)
        cphi1 = BE1_y*t41  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t42 = 1.0/l2
        sphi2 = -BE2_x*t42  # sin(phi_2)
        cphi2 = BE2_y*t42  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t43 = 1.0/l3
        sphi3 = -BE3_x*t43  # sin(phi_3)
        cphi3 = BE3_y*t43  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t44 = 1.0/l4
        sphi4 = -BE4_x*t44  # sin(phi_4)
        cphi4 = BE4_y*t44  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t45 = 1.0/l5
        sphi5 = -BE5_x*t45  # sin(phi_5)
        cphi5 = BE5_y*t45  # cos(phi_5)
        BE6_x = -B6_x + E6_x  # E_6 - B6 (m)
        BE6_y = -B6_y + E6_y  # E_6 - B6 (m)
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
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        vE6_y = on61*qd1 + on62*qd2  # rate of E_6 (m/s)
        # Eq. 12
        t56 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t56  # strut 1 stretch rate (m/s)
        # Eq. 13
        t57 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t41*t57  # d phi_1/dt (rad/s)
        # Eq. 12
        t58 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t58  # strut 2 stretch rate (m/s)
        # Eq. 13
        t59 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t42*t59  # d phi_2/dt (rad/s)
        # Eq. 12
        t60 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t60  # strut 3 stretch rate (m/s)
        # Eq. 13
        t61 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t43*t61  # d phi_3/dt (rad/s)
        # Eq. 12
        t62 = sphi4*vB4_x
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + t62  # strut 4 stretch rate (m/s)
        # Eq. 13
        t63 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t44*t63  # d phi_4/dt (rad/s)
        # Eq. 12
        t64 = sphi5*vB5_x
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + t64  # strut 5 stretch rate (m/s)
        # Eq. 13
        t65 = cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y
        phid5 = t45*t65  # d phi_5/dt (rad/s)
        # Eq. 12
        t66 = sphi6*vB6_x
        ld6 = -cphi6*vB6_y + cphi6*vE6_y + t66  # strut 6 stretch rate (m/s)
        # Eq. 13
        t67 = cphi6*vB6_x + sphi6*vB6_y - sphi6*vE6_y
        phid6 = t46*t67  # d phi_6/dt (rad/s)
        # Eq. 26
        t68 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t68 + t1*t68 + xdd  # acceleration of B1 (m/s^2)
        t69 = -ydd
        aB1_y = alphadd*t2 - t3*t68 - t4*t68 - t69  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t6*t68 + t68*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t68 - t68*t9 - t69  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t68 + t13*t68 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t68 - t16*t68 - t69  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t68 + t19*t68 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t68 - t22*t68 - t69  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*t29 - t24*t68 + t25*t68 + xdd  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*t26 - t27*t68 - t28*t68 - t69  # acceleration of B5 (m/s^2)
        aB6_x = -alphadd*t35 - t30*t68 + t31*t68 + xdd  # acceleration of B6 (m/s^2)
        aB6_y = alphadd*t32 - t33*t68 - t34*t68 - t69  # acceleration of B6 (m/s^2)
        # Eq. 29
        t70 = 1.0/(cb1*cb1)
        bdd1 = bd1*t36*t49*t70 + t51*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t71 = sb1*t48
        qdd1 = -bd1*sb1*(t48*yd - t50*t70) - bd1*xd - t69 - t71*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t72 = 1.0/(cb2*cb2)
        bdd2 = bd2*t39*t53*t72 + t55*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t73 = sb2*t52
        qdd2 = -bd2*sb2*(t52*yd - t54*t72) - bd2*xd - t69 - t73*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t74 = cphi1*t41
        t75 = sphi1*t41
        t76 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t74 + aB1_y*t75 - phid1*t41*t56 + phid1*t74*(vB1_y - vE1_y) - t75*t76 - ld1*t57/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t77 = cphi2*t42
        t78 = sphi2*t42
        t79 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t77 + aB2_y*t78 - phid2*t42*t58 + phid2*t77*(vB2_y - vE2_y) - t78*t79 - ld2*t59/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t80 = cphi3*t43
        t81 = sphi3*t43
        t82 = on31*qdd1 + on32*qdd2
        phidd3 = aB3_x*t80 + aB3_y*t81 - phid3*t43*t60 + phid3*t80*(vB3_y - vE3_y) - t81*t82 - ld3*t61/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t83 = cphi4*t44
        t84 = sphi4*t44
        t85 = on41*qdd1 + on42*qdd2
        phidd4 = aB4_x*t83 + aB4_y*t84 - phid4*t44*t62 + phid4*t83*(vB4_y - vE4_y) - t84*t85 - ld4*t63/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        t86 = cphi5*t45
        t87 = sphi5*t45
        t88 = on51*qdd1 + on52*qdd2
        phidd5 = aB5_x*t86 + aB5_y*t87 - phid5*t45*t64 + phid5*t86*(vB5_y - vE5_y) - t87*t88 - ld5*t65/(l5*l5)  # d2 phi_5/dt2 (rad/s^2)
        t89 = cphi6*t46
        t90 = sphi6*t46
        t91 = on61*qdd1 + on62*qdd2
        phidd6 = aB6_x*t89 + aB6_y*t90 - phid6*t46*t66 + phid6*t89*(vB6_y - vE6_y) - t90*t91 - ld6*t67/(l6*l6)  # d2 phi_6/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t76  # acceleration of E_1 (m/s^2)
        aE2_y = t79  # acceleration of E_2 (m/s^2)
        aE3_y = t82  # acceleration of E_3 (m/s^2)
        aE4_y = t85  # acceleration of E_4 (m/s^2)
        aE5_y = t88  # acceleration of E_5 (m/s^2)
        aE6_y = t91  # acceleration of E_6 (m/s^2)
        # Eqs. 32-33
        t92 = g + qdd1
        F_slider1_y = -m11*t92  # inertial force on slider1 (N)
        t93 = g + qdd2
        F_slider2_y = -m12*t93  # inertial force on slider2 (N)
        # Eqs. 34-35
        t94 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t38 + bdd1*t94 + t92)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t92*t94  # inertial moment on link1 about its pivot (N m)
        t95 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t40 + bdd2*t95 + t93)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t93*t95  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t96 = (0.5)*l11
        t97 = (phid1*phid1)
        t98 = cphi1*t97
        t99 = phidd1*sphi1
        t100 = aE1_y + g
        F_upper1_y = -m31*(t100 + t96*t98 + t96*t99)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t100*t96  # inertial moment on upper1 about its pivot (N m)
        t101 = (0.5)*l21
        t102 = (phid2*phid2)
        t103 = cphi2*t102
        t104 = phidd2*sphi2
        t105 = aE2_y + g
        F_upper2_y = -m32*(t101*t103 + t101*t104 + t105)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t101*t105  # inertial moment on upper2 about its pivot (N m)
        t106 = (0.5)*l31
        t107 = (phid3*phid3)
        t108 = cphi3*t107
        t109 = phidd3*sphi3
        t110 = aE3_y + g
        F_upper3_y = -m33*(t106*t108 + t106*t109 + t110)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t106*t110  # inertial moment on upper3 about its pivot (N m)
        t111 = (0.5)*l41
        t112 = (phid4*phid4)
        t113 = cphi4*t112
        t114 = phidd4*sphi4
        t115 = aE4_y + g
        F_upper4_y = -m34*(t111*t113 + t111*t114 + t115)  # inertial force on upper4 (N)
        M_upper4 = -I34*phidd4 - m34*sphi4*t111*t115  # inertial moment on upper4 about its pivot (N m)
        t116 = (0.5)*l51
        t117 = (phid5*phid5)
        t118 = cphi5*t117
        t119 = phidd5*sphi5
        t120 = aE5_y + g
        F_upper5_y = -m35*(t116*t118 + t116*t119 + t120)  # inertial force on upper5 (N)
        M_upper5 = -I35*phidd5 - m35*sphi5*t116*t120  # inertial moment on upper5 about its pivot (N m)
        t121 = (0.5)*l61
        t122 = (phid6*phid6)
        t123 = cphi6*t122
        t124 = phidd6*sphi6
        t125 = aE6_y + g
        F_upper6_y = -m36*(t121*t123 + t121*t124 + t125)  # inertial force on upper6 (N)
        M_upper6 = -I36*phidd6 - m36*sphi6*t121*t125  # inertial moment on upper6 about its pivot (N m)
        # Eqs. 38-39
        t126 = (0.5)*l12
        t127 = sphi1*t126
        t128 = cphi1*t126
        F_lower1_x = -m41*(aB1_x - phidd1*t128 + t127*t97)  # inertial force on lower1 (N)
        t129 = aB1_y + g
        F_lower1_y = -m41*(-t126*t98 - t126*t99 + t129)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t128 - t127*t129)  # inertial moment on lower1 about its pivot (N m)
        t130 = (0.5)*l22
        t131 = sphi2*t130
        t132 = cphi2*t130
        F_lower2_x = -m42*(aB2_x - phidd2*t132 + t102*t131)  # inertial force on lower2 (N)
        t133 = aB2_y + g
        F_lower2_y = -m42*(-t103*t130 - t104*t130 + t133)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t132 - t131*t133)  # inertial moment on lower2 about its pivot (N m)
        t134 = (0.5)*l32
        t135 = sphi3*t134
        t136 = cphi3*t134
        F_lower3_x = -m43*(aB3_x - phidd3*t136 + t107*t135)  # inertial force on lower3 (N)
        t137 = aB3_y + g
        F_lower3_y = -m43*(-t108*t134 - t109*t134 + t137)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t136 - t135*t137)  # inertial moment on lower3 about its pivot (N m)
        t138 = (0.5)*l42
        t139 = sphi4*t138
        t140 = cphi4*t138
        F_lower4_x = -m44*(aB4_x - phidd4*t140 + t112*t139)  # inertial force on lower4 (N)
        t141 = aB4_y + g
        F_lower4_y = -m44*(-t113*t138 - t114*t138 + t141)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-aB4_x*t140 - t139*t141)  # inertial moment on lower4 about its pivot (N m)
        t142 = (0.5)*l52
        t143 = sphi5*t142
        t144 = cphi5*t142
        F_lower5_x = -m45*(aB5_x - phidd5*t144 + t117*t143)  # inertial force on lower5 (N)
        t145 = aB5_y + g
        F_lower5_y = -m45*(-t118*t142 - t119*t142 + t145)  # inertial force on lower5 (N)
        M_lower5 = -I45*phidd5 - m45*(-aB5_x*t144 - t143*t145)  # inertial moment on lower5 about its pivot (N m)
        t146 = (0.5)*l62
        t147 = sphi6*t146
        t148 = cphi6*t146
        F_lower6_x = -m46*(aB6_x - phidd6*t148 + t122*t147)  # inertial force on lower6 (N)
        t149 = aB6_y + g
        F_lower6_y = -m46*(-t123*t146 - t124*t146 + t149)  # inertial force on lower6 (N)
        M_lower6 = -I46*phidd6 - m46*(-aB6_x*t148 - t147*t149)  # inertial moment on lower6 about its pivot (N m)
        # Eqs. 40-41
        t150 = (0.5)*l0
        t151 = sa*t150
        t152 = ca*t150
        F_platform_x = -mN*(-alphadd*t152 + t151*t68 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t151 + g - t152*t68 - t69)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t151*(g + ydd) - t152*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t153 = on11*t71 + on12*t73
        t154 = on21*t71 + on22*t73
        t155 = on31*t71 + on32*t73
        t156 = on41*t71 + on42*t73
        t157 = on51*t71 + on52*t73
        t158 = on61*t71 + on62*t73
        t159 = t41*(cphi1 + sphi1*t153)
        t160 = t42*(cphi2 + sphi2*t154)
        t161 = t43*(cphi3 + sphi3*t155)
        t162 = t44*(cphi4 + sphi4*t156)
        t163 = t45*(cphi5 + sphi5*t157)
        t164 = t46*(cphi6 + sphi6*t158)
        Q_x = F_link1_y*sb1*t48 + F_link2_y*sb2*t52 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_lower5_x - F_lower6_x - F_platform_x + F_slider1_y*sb1*t48 + F_slider2_y*sb2*t52 + F_upper1_y*t153 + F_upper2_y*t154 + F_upper3_y*t155 + F_upper4_y*t156 + F_upper5_y*t157 + F_upper6_y*t158 - M_link1*t51 - M_link2*t55 - M_lower1*t159 - M_lower2*t160 - M_lower3*t161 - M_lower4*t162 - M_lower5*t163 - M_lower6*t164 - M_upper1*t159 - M_upper2*t160 - M_upper3*t161 - M_upper4*t162 - M_upper5*t163 - M_upper6*t164  # generalized force on x (N)
        t165 = on11 + on12
        t166 = on21 + on22
        t167 = on31 + on32
        t168 = on41 + on42
        t169 = on51 + on52
        t170 = on61 + on62
        t171 = t75*(1.0 - t165)
        t172 = t78*(1.0 - t166)
        t173 = t81*(1.0 - t167)
        t174 = t84*(1.0 - t168)
        t175 = t87*(1.0 - t169)
        t176 = t90*(1.0 - t170)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_lower5_y - F_lower6_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t165 - F_upper2_y*t166 - F_upper3_y*t167 - F_upper4_y*t168 - F_upper5_y*t169 - F_upper6_y*t170 - M_lower1*t171 - M_lower2*t172 - M_lower3*t173 - M_lower4*t174 - M_lower5*t175 - M_lower6*t176 - M_upper1*t171 - M_upper2*t172 - M_upper3*t173 - M_upper4*t174 - M_upper5*t175 - M_upper6*t176  # generalized force on y (N)
        t177 = t41*(-cphi1*t5 + sphi1*t2)
        t178 = t42*(-cphi2*t11 + sphi2*t8)
        t179 = t43*(-cphi3*t17 + sphi3*t14)
        t180 = t44*(-cphi4*t23 + sphi4*t20)
        t181 = t45*(-cphi5*t29 + sphi5*t26)
        t182 = t46*(-cphi6*t35 + sphi6*t32)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 + F_lower4_x*t23 - F_lower4_y*t20 + F_lower5_x*t29 - F_lower5_y*t26 + F_lower6_x*t35 - F_lower6_y*t32 - M_lower1*t177 - M_lower2*t178 - M_lower3*t179 - M_lower4*t180 - M_lower5*t181 - M_lower6*t182 - M_platform - M_upper1*t177 - M_upper2*t178 - M_upper3*t179 - M_upper4*t180 - M_upper5*t181 - M_upper6*t182  # generalized force on alpha (N m)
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
        E1_x = a1x - on11*t13 + on12*t13  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t13 + on22*t13  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t13 + on32*t13  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t13 + on42*t13  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t13 + on52*t13  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        E6_x = a6x - on61*t13 + on62*t13  # upper joint E_6 of strut 6 (m)
        E6_y = a6y + on61*q1 + on62*q2  # upper joint E_6 of strut 6 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t15 = 1.0/l1
        sphi1 = -BE1_x*t15  # sin(phi_1)
        cphi1 = BE1_y*t15  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t16 = 1.0/l2
        sphi2 = -BE2_x*t16  # sin(phi_2)
        cphi2 = BE2_y*t16  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t17 = 1.0/l3
        sphi3 = -BE3_x*t17  # sin(phi_3)
        cphi3 = BE3_y*t17  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t18 = 1.0/l4
        sphi4 = -BE4_x*t18  # sin(phi_4)
        cphi4 = BE4_y*t18  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t19 = 1.0/l5
        sphi5 = -BE5_x*t19  # sin(phi_5)
        cphi5 = BE5_y*t19  # cos(phi_5)
        BE6_x = -B6_x + E6_x  # E_6 - B6 (m)
        BE6_y = -B6_y + E6_y  # E_6 - B6 (m)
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
        t27 = cphi1*t15
        t28 = on11*qdd1_m0 + on12*qdd2_m0
        t29 = sphi1*t15
        phidd1_m0 = t27 - t28*t29  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = cphi2*t16
        t31 = on21*qdd1_m0 + on22*qdd2_m0
        t32 = sphi2*t16
        phidd2_m0 = t30 - t31*t32  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = cphi3*t17
        t34 = on31*qdd1_m0 + on32*qdd2_m0
        t35 = sphi3*t17
        phidd3_m0 = t33 - t34*t35  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = cphi4*t18
        t37 = on41*qdd1_m0 + on42*qdd2_m0
        t38 = sphi4*t18
        phidd4_m0 = t36 - t37*t38  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = cphi5*t19
        t40 = on51*qdd1_m0 + on52*qdd2_m0
        t41 = sphi5*t19
        phidd5_m0 = t39 - t40*t41  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t42 = cphi6*t20
        t43 = on61*qdd1_m0 + on62*qdd2_m0
        t44 = sphi6*t20
        phidd6_m0 = t42 - t43*t44  # d2 phi_6/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t28  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t31  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = t34  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE4_y_m0 = t37  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE5_y_m0 = t40  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE6_y_m0 = t43  # acceleration of E_6 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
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
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t49*t50)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t51 = m31*t50
        t52 = (0.5)*t51
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t52  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t53 = (0.5)*phidd2_m0
        t54 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t53*t54)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t55 = m32*t54
        t56 = (0.5)*t55
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t56  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t57 = (0.5)*phidd3_m0
        t58 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t57*t58)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t59 = m33*t58
        t60 = (0.5)*t59
        M_upper3_m0 = -I33*phidd3_m0 - aE3_y_m0*t60  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t61 = (0.5)*phidd4_m0
        t62 = l41*sphi4
        F_upper4_y_m0 = -m34*(aE4_y_m0 + t61*t62)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t63 = m34*t62
        t64 = (0.5)*t63
        M_upper4_m0 = -I34*phidd4_m0 - aE4_y_m0*t64  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t65 = (0.5)*phidd5_m0
        t66 = l51*sphi5
        F_upper5_y_m0 = -m35*(aE5_y_m0 + t65*t66)  # inertial force on upper5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t67 = m35*t66
        t68 = (0.5)*t67
        M_upper5_m0 = -I35*phidd5_m0 - aE5_y_m0*t68  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t69 = (0.5)*phidd6_m0
        t70 = l61*sphi6
        F_upper6_y_m0 = -m36*(aE6_y_m0 + t69*t70)  # inertial force on upper6 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t71 = m36*t70
        t72 = (0.5)*t71
        M_upper6_m0 = -I36*phidd6_m0 - aE6_y_m0*t72  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t73 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t49*t73 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t74 = l12*sphi1
        F_lower1_y_m0 = m41*t49*t74  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t75 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t53*t75 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t76 = l22*sphi2
        F_lower2_y_m0 = m42*t53*t76  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t77 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t57*t77 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t78 = l32*sphi3
        F_lower3_y_m0 = m43*t57*t78  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t79 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t61*t79 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t80 = l42*sphi4
        F_lower4_y_m0 = m44*t61*t80  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t81 = cphi5*l52
        F_lower5_x_m0 = -m45*(-t65*t81 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t82 = l52*sphi5
        F_lower5_y_m0 = m45*t65*t82  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower5_m0 = -I45*phidd5_m0 + (0.5)*cphi5*l52*m45  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t83 = cphi6*l62
        F_lower6_x_m0 = -m46*(-t69*t83 + 1.0)  # inertial force on lower6 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t84 = l62*sphi6
        F_lower6_y_m0 = m46*t69*t84  # inertial force on lower6 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower6_m0 = -I46*phidd6_m0 + (0.5)*cphi6*l62*m46  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t85 = -mN
        F_platform_x_m0 = t85  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t86 = (0.5)*l0*mN
        t87 = ca*t86
        M_platform_m0 = t87  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t88 = on11*t23 + on12*t26
        t89 = on21*t23 + on22*t26
        t90 = on31*t23 + on32*t26
        t91 = on41*t23 + on42*t26
        t92 = on51*t23 + on52*t26
        t93 = on61*t23 + on62*t26
        t94 = t15*(cphi1 + sphi1*t88)
        t95 = t16*(cphi2 + sphi2*t89)
        t96 = t17*(cphi3 + sphi3*t90)
        t97 = t18*(cphi4 + sphi4*t91)
        t98 = t19*(cphi5 + sphi5*t92)
        t99 = t20*(cphi6 + sphi6*t93)
        Q_x_m0 = F_link1_y_m0*sb1*t21 + F_link2_y_m0*sb2*t24 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_lower5_x_m0 - F_lower6_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t21 + F_slider2_y_m0*sb2*t24 + F_upper1_y_m0*t88 + F_upper2_y_m0*t89 + F_upper3_y_m0*t90 + F_upper4_y_m0*t91 + F_upper5_y_m0*t92 + F_upper6_y_m0*t93 - M_link1_m0*t22 - M_link2_m0*t25 - M_lower1_m0*t94 - M_lower2_m0*t95 - M_lower3_m0*t96 - M_lower4_m0*t97 - M_lower5_m0*t98 - M_lower6_m0*t99 - M_upper1_m0*t94 - M_upper2_m0*t95 - M_upper3_m0*t96 - M_upper4_m0*t97 - M_upper5_m0*t98 - M_upper6_m0*t99  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t100 = on11 + on12
        t101 = on21 + on22
        t102 = on31 + on32
        t103 = on41 + on42
        t104 = on51 + on52
        t105 = on61 + on62
        t106 = t29*(1.0 - t100)
        t107 = t32*(1.0 - t101)
        t108 = t35*(1.0 - t102)
        t109 = t38*(1.0 - t103)
        t110 = t41*(1.0 - t104)
        t111 = t44*(1.0 - t105)
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_lower5_y_m0 - F_lower6_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t100 - F_upper2_y_m0*t101 - F_upper3_y_m0*t102 - F_upper4_y_m0*t103 - F_upper5_y_m0*t104 - F_upper6_y_m0*t105 - M_lower1_m0*t106 - M_lower2_m0*t107 - M_lower3_m0*t108 - M_lower4_m0*t109 - M_lower5_m0*t110 - M_lower6_m0*t111 - M_upper1_m0*t106 - M_upper2_m0*t107 - M_upper3_m0*t108 - M_upper4_m0*t109 - M_upper5_m0*t110 - M_upper6_m0*t111  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t112 = t15*(-cphi1*t1 + sphi1*t0)
        t113 = t16*(-cphi2*t3 + sphi2*t2)
        t114 = t17*(-cphi3*t5 + sphi3*t4)
        t115 = t18*(-cphi4*t7 + sphi4*t6)
        t116 = t19*(-cphi5*t9 + sphi5*t8)
        t117 = t20*(-cphi6*t11 + sphi6*t10)
        Q_alpha_m0 = F_lower1_x_m0*t1 - F_lower1_y_m0*t0 + F_lower2_x_m0*t3 - F_lower2_y_m0*t2 + F_lower3_x_m0*t5 - F_lower3_y_m0*t4 + F_lower4_x_m0*t7 - F_lower4_y_m0*t6 + F_lower5_x_m0*t9 - F_lower5_y_m0*t8 + F_lower6_x_m0*t11 - F_lower6_y_m0*t10 - M_lower1_m0*t112 - M_lower2_m0*t113 - M_lower3_m0*t114 - M_lower4_m0*t115 - M_lower5_m0*t116 - M_lower6_m0*t117 - M_platform_m0 - M_upper1_m0*t112 - M_upper2_m0*t113 - M_upper3_m0*t114 - M_upper4_m0*t115 - M_upper5_m0*t116 - M_upper6_m0*t117  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t15 - t100*t29  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t16 - t101*t32  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = sphi3*t17 - t102*t35  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd4_m1 = sphi4*t18 - t103*t38  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd5_m1 = sphi5*t19 - t104*t41  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd6_m1 = sphi6*t20 - t105*t44  # d2 phi_6/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t100  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t101  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t102  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE4_y_m1 = t103  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE5_y_m1 = t104  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE6_y_m1 = t105  # acceleration of E_6 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t46  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t48  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t118 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t118*t50)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t52  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t119 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t119*t54)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t56  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t120 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t120*t58)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t60  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t121 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(aE4_y_m1 + t121*t62)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper4_m1 = -I34*phidd4_m1 - aE4_y_m1*t64  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t122 = (0.5)*phidd5_m1
        F_upper5_y_m1 = -m35*(aE5_y_m1 + t122*t66)  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper5_m1 = -I35*phidd5_m1 - aE5_y_m1*t68  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t123 = (0.5)*phidd6_m1
        F_upper6_y_m1 = -m36*(aE6_y_m1 + t123*t70)  # inertial force on upper6 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper6_m1 = -I36*phidd6_m1 - aE6_y_m1*t72  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t73  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t118*t74 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t75  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t119*t76 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t77  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t120*t78 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t79  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t121*t80 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_x_m1 = (0.5)*m45*phidd5_m1*t81  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_y_m1 = -m45*(-t122*t82 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower5_m1 = -I45*phidd5_m1 + (0.5)*l52*m45*sphi5  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower6_x_m1 = (0.5)*m46*phidd6_m1*t83  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower6_y_m1 = -m46*(-t123*t84 + 1.0)  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower6_m1 = -I46*phidd6_m1 + (0.5)*l62*m46*sphi6  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t85  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t124 = sa*t86
        M_platform_m1 = t124  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t21 + F_link2_y_m1*sb2*t24 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 - F_lower5_x_m1 - F_lower6_x_m1 + F_slider1_y_m1*sb1*t21 + F_slider2_y_m1*sb2*t24 + F_upper1_y_m1*t88 + F_upper2_y_m1*t89 + F_upper3_y_m1*t90 + F_upper4_y_m1*t91 + F_upper5_y_m1*t92 + F_upper6_y_m1*t93 - M_link1_m1*t22 - M_link2_m1*t25 - M_lower1_m1*t94 - M_lower2_m1*t95 - M_lower3_m1*t96 - M_lower4_m1*t97 - M_lower5_m1*t98 - M_lower6_m1*t99 - M_upper1_m1*t94 - M_upper2_m1*t95 - M_upper3_m1*t96 - M_upper4_m1*t97 - M_upper5_m1*t98 - M_upper6_m1*t99  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_lower5_y_m1 - F_lower6_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t100 - F_upper2_y_m1*t101 - F_upper3_y_m1*t102 - F_upper4_y_m1*t103 - F_upper5_y_m1*t104 - F_upper6_y_m1*t105 - M_lower1_m1*t106 - M_lower2_m1*t107 - M_lower3_m1*t108 - M_lower4_m1*t109 - M_lower5_m1*t110 - M_lower6_m1*t111 - M_upper1_m1*t106 - M_upper2_m1*t107 - M_upper3_m1*t108 - M_upper4_m1*t109 - M_upper5_m1*t110 - M_upper6_m1*t111  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t1 - F_lower1_y_m1*t0 + F_lower2_x_m1*t3 - F_lower2_y_m1*t2 + F_lower3_x_m1*t5 - F_lower3_y_m1*t4 + F_lower4_x_m1*t7 - F_lower4_y_m1*t6 + F_lower5_x_m1*t9 - F_lower5_y_m1*t8 + F_lower6_x_m1*t11 - F_lower6_y_m1*t10 - M_lower1_m1*t112 - M_lower2_m1*t113 - M_lower3_m1*t114 - M_lower4_m1*t115 - M_lower5_m1*t116 - M_lower6_m1*t117 - M_platform_m1 - M_upper1_m1*t112 - M_upper2_m1*t113 - M_upper3_m1*t114 - M_upper4_m1*t115 - M_upper5_m1*t116 - M_upper6_m1*t117  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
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
        phidd1_m2 = aB1_x_m2*t27 + aB1_y_m2*t29  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t30 + aB2_y_m2*t32  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*t33 + aB3_y_m2*t35  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd4_m2 = aB4_x_m2*t36 + aB4_y_m2*t38  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd5_m2 = aB5_x_m2*t39 + aB5_y_m2*t41  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd6_m2 = aB6_x_m2*t42 + aB6_y_m2*t44  # d2 phi_6/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t125 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -t125*t51  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t126 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -t126*t55  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t127 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -t127*t59  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t128 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -t128*t63  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t129 = (0.5)*phidd5_m2
        F_upper5_y_m2 = -t129*t67  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper5_m2 = -I35*phidd5_m2  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t130 = (0.5)*phidd6_m2
        F_upper6_y_m2 = -t130*t71  # inertial force on upper6 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper6_m2 = -I36*phidd6_m2  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t125*t73)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t125*t74)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-0.5*aB1_x_m2*t73 - 0.5*aB1_y_m2*t74)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t126*t75)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t126*t76)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-0.5*aB2_x_m2*t75 - 0.5*aB2_y_m2*t76)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t127*t77)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t127*t78)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-0.5*aB3_x_m2*t77 - 0.5*aB3_y_m2*t78)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t128*t79)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t128*t80)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-0.5*aB4_x_m2*t79 - 0.5*aB4_y_m2*t80)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_x_m2 = -m45*(aB5_x_m2 - t129*t81)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_y_m2 = -m45*(aB5_y_m2 - t129*t82)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower5_m2 = -I45*phidd5_m2 - m45*(-0.5*aB5_x_m2*t81 - 0.5*aB5_y_m2*t82)  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower6_x_m2 = -m46*(aB6_x_m2 - t130*t83)  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower6_y_m2 = -m46*(aB6_y_m2 - t130*t84)  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower6_m2 = -I46*phidd6_m2 - m46*(-0.5*aB6_x_m2*t83 - 0.5*aB6_y_m2*t84)  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t87  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t124  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_lower5_x_m2 - F_lower6_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t88 + F_upper2_y_m2*t89 + F_upper3_y_m2*t90 + F_upper4_y_m2*t91 + F_upper5_y_m2*t92 + F_upper6_y_m2*t93 - M_lower1_m2*t94 - M_lower2_m2*t95 - M_lower3_m2*t96 - M_lower4_m2*t97 - M_lower5_m2*t98 - M_lower6_m2*t99 - M_upper1_m2*t94 - M_upper2_m2*t95 - M_upper3_m2*t96 - M_upper4_m2*t97 - M_upper5_m2*t98 - M_upper6_m2*t99  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_lower5_y_m2 - F_lower6_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t100 - F_upper2_y_m2*t101 - F_upper3_y_m2*t102 - F_upper4_y_m2*t103 - F_upper5_y_m2*t104 - F_upper6_y_m2*t105 - M_lower1_m2*t106 - M_lower2_m2*t107 - M_lower3_m2*t108 - M_lower4_m2*t109 - M_lower5_m2*t110 - M_lower6_m2*t111 - M_upper1_m2*t106 - M_upper2_m2*t107 - M_upper3_m2*t108 - M_upper4_m2*t109 - M_upper5_m2*t110 - M_upper6_m2*t111  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t1 - F_lower1_y_m2*t0 + F_lower2_x_m2*t3 - F_lower2_y_m2*t2 + F_lower3_x_m2*t5 - F_lower3_y_m2*t4 + F_lower4_x_m2*t7 - F_lower4_y_m2*t6 + F_lower5_x_m2*t9 - F_lower5_y_m2*t8 + F_lower6_x_m2*t11 - F_lower6_y_m2*t10 - M_lower1_m2*t112 - M_lower2_m2*t113 - M_lower3_m2*t114 - M_lower4_m2*t115 - M_lower5_m2*t116 - M_lower6_m2*t117 - M_platform_m2 - M_upper1_m2*t112 - M_upper2_m2*t113 - M_upper3_m2*t114 - M_upper4_m2*t115 - M_upper5_m2*t116 - M_upper6_m2*t117  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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
        E1_x = a1x - on11*t37 + on12*t37  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t37 + on22*t37  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t37 + on32*t37  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t37 + on42*t37  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t37 + on52*t37  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        E6_x = a6x - on61*t37 + on62*t37  # upper joint E_6 of strut 6 (m)
        E6_y = a6y + on61*q1 + on62*q2  # upper joint E_6 of strut 6 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t41 = 1.0/l1
        sphi1 = -BE1_x*t41  # sin(phi_1)
        cphi1 = BE1_y*t41  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t42 = 1.0/l2
        sphi2 = -BE2_x*t42  # sin(phi_2)
        cphi2 = BE2_y*t42  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t43 = 1.0/l3
        sphi3 = -BE3_x*t43  # sin(phi_3)
        cphi3 = BE3_y*t43  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t44 = 1.0/l4
        sphi4 = -BE4_x*t44  # sin(phi_4)
        cphi4 = BE4_y*t44  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t45 = 1.0/l5
        sphi5 = -BE5_x*t45  # sin(phi_5)
        cphi5 = BE5_y*t45  # cos(phi_5)
        BE6_x = -B6_x + E6_x  # E_6 - B6 (m)
        BE6_y = -B6_y + E6_y  # E_6 - B6 (m)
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
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        vE6_y = on61*qd1 + on62*qd2  # rate of E_6 (m/s)
        # Eq. 12
        t56 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t56  # strut 1 stretch rate (m/s)
        # Eq. 13
        t57 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t41*t57  # d phi_1/dt (rad/s)
        # Eq. 12
        t58 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t58  # strut 2 stretch rate (m/s)
        # Eq. 13
        t59 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t42*t59  # d phi_2/dt (rad/s)
        # Eq. 12
        t60 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t60  # strut 3 stretch rate (m/s)
        # Eq. 13
        t61 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t43*t61  # d phi_3/dt (rad/s)
        # Eq. 12
        t62 = sphi4*vB4_x
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + t62  # strut 4 stretch rate (m/s)
        # Eq. 13
        t63 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t44*t63  # d phi_4/dt (rad/s)
        # Eq. 12
        t64 = sphi5*vB5_x
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + t64  # strut 5 stretch rate (m/s)
        # Eq. 13
        t65 = cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y
        phid5 = t45*t65  # d phi_5/dt (rad/s)
        # Eq. 12
        t66 = sphi6*vB6_x
        ld6 = -cphi6*vB6_y + cphi6*vE6_y + t66  # strut 6 stretch rate (m/s)
        # Eq. 13
        t67 = cphi6*vB6_x + sphi6*vB6_y - sphi6*vE6_y
        phid6 = t46*t67  # d phi_6/dt (rad/s)
        # Eq. 26
        t68 = (alphad*alphad)
        aB1_x_c = b1y*sa*t68 - t0*t68  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -t3*t68 - t4*t68  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = b2y*sa*t68 - t6*t68  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -t10*t68 - t68*t9  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB3_x_c = b3y*sa*t68 - t12*t68  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB3_y_c = -t15*t68 - t16*t68  # acceleration of B3 (m/s^2), at pddot = 0, g = 0
        aB4_x_c = b4y*sa*t68 - t18*t68  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB4_y_c = -t21*t68 - t22*t68  # acceleration of B4 (m/s^2), at pddot = 0, g = 0
        aB5_x_c = b5y*sa*t68 - t24*t68  # acceleration of B5 (m/s^2), at pddot = 0, g = 0
        aB5_y_c = -t27*t68 - t28*t68  # acceleration of B5 (m/s^2), at pddot = 0, g = 0
        aB6_x_c = b6y*sa*t68 - t30*t68  # acceleration of B6 (m/s^2), at pddot = 0, g = 0
        aB6_y_c = -t33*t68 - t34*t68  # acceleration of B6 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t69 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t36*t49*t69  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t48*yd - t50*t69) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t70 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t39*t53*t70  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t52*yd - t54*t70) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t71 = cphi1*t41
        t72 = sphi1*t41
        t73 = on11*qdd1_c + on12*qdd2_c
        phidd1_c = aB1_x_c*t71 + aB1_y_c*t72 - phid1*t41*t56 + phid1*t71*(vB1_y - vE1_y) - t72*t73 - ld1*t57/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t74 = cphi2*t42
        t75 = sphi2*t42
        t76 = on21*qdd1_c + on22*qdd2_c
        phidd2_c = aB2_x_c*t74 + aB2_y_c*t75 - phid2*t42*t58 + phid2*t74*(vB2_y - vE2_y) - t75*t76 - ld2*t59/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t77 = cphi3*t43
        t78 = sphi3*t43
        t79 = on31*qdd1_c + on32*qdd2_c
        phidd3_c = aB3_x_c*t77 + aB3_y_c*t78 - phid3*t43*t60 + phid3*t77*(vB3_y - vE3_y) - t78*t79 - ld3*t61/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        t80 = cphi4*t44
        t81 = sphi4*t44
        t82 = on41*qdd1_c + on42*qdd2_c
        phidd4_c = aB4_x_c*t80 + aB4_y_c*t81 - phid4*t44*t62 + phid4*t80*(vB4_y - vE4_y) - t81*t82 - ld4*t63/(l4*l4)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0, g = 0
        t83 = cphi5*t45
        t84 = sphi5*t45
        t85 = on51*qdd1_c + on52*qdd2_c
        phidd5_c = aB5_x_c*t83 + aB5_y_c*t84 - phid5*t45*t64 + phid5*t83*(vB5_y - vE5_y) - t84*t85 - ld5*t65/(l5*l5)  # d2 phi_5/dt2 (rad/s^2), at pddot = 0, g = 0
        t86 = cphi6*t46
        t87 = sphi6*t46
        t88 = on61*qdd1_c + on62*qdd2_c
        phidd6_c = aB6_x_c*t86 + aB6_y_c*t87 - phid6*t46*t66 + phid6*t86*(vB6_y - vE6_y) - t87*t88 - ld6*t67/(l6*l6)  # d2 phi_6/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 31
        aE1_y_c = t73  # acceleration of E_1 (m/s^2), at pddot = 0, g = 0
        aE2_y_c = t76  # acceleration of E_2 (m/s^2), at pddot = 0, g = 0
        aE3_y_c = t79  # acceleration of E_3 (m/s^2), at pddot = 0, g = 0
        aE4_y_c = t82  # acceleration of E_4 (m/s^2), at pddot = 0, g = 0
        aE5_y_c = t85  # acceleration of E_5 (m/s^2), at pddot = 0, g = 0
        aE6_y_c = t88  # acceleration of E_6 (m/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t89 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t38 + bdd1_c*t89 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t89  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t90 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t40 + bdd2_c*t90 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t90  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t91 = (0.5)*l11
        t92 = (phid1*phid1)
        t93 = cphi1*t92
        t94 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(aE1_y_c + t91*t93 + t91*t94)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - aE1_y_c*m31*sphi1*t91  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t95 = (0.5)*l21
        t96 = (phid2*phid2)
        t97 = cphi2*t96
        t98 = phidd2_c*sphi2
        F_upper2_y_c = -m32*(aE2_y_c + t95*t97 + t95*t98)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - aE2_y_c*m32*sphi2*t95  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        t99 = (0.5)*l31
        t100 = (phid3*phid3)
        t101 = cphi3*t100
        t102 = phidd3_c*sphi3
        F_upper3_y_c = -m33*(aE3_y_c + t101*t99 + t102*t99)  # inertial force on upper3 (N), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c - aE3_y_c*m33*sphi3*t99  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        t103 = (0.5)*l41
        t104 = (phid4*phid4)
        t105 = cphi4*t104
        t106 = phidd4_c*sphi4
        F_upper4_y_c = -m34*(aE4_y_c + t103*t105 + t103*t106)  # inertial force on upper4 (N), at pddot = 0, g = 0
        M_upper4_c = -I34*phidd4_c - aE4_y_c*m34*sphi4*t103  # inertial moment on upper4 about its pivot (N m), at pddot = 0, g = 0
        t107 = (0.5)*l51
        t108 = (phid5*phid5)
        t109 = cphi5*t108
        t110 = phidd5_c*sphi5
        F_upper5_y_c = -m35*(aE5_y_c + t107*t109 + t107*t110)  # inertial force on upper5 (N), at pddot = 0, g = 0
        M_upper5_c = -I35*phidd5_c - aE5_y_c*m35*sphi5*t107  # inertial moment on upper5 about its pivot (N m), at pddot = 0, g = 0
        t111 = (0.5)*l61
        t112 = (phid6*phid6)
        t113 = cphi6*t112
        t114 = phidd6_c*sphi6
        F_upper6_y_c = -m36*(aE6_y_c + t111*t113 + t111*t114)  # inertial force on upper6 (N), at pddot = 0, g = 0
        M_upper6_c = -I36*phidd6_c - aE6_y_c*m36*sphi6*t111  # inertial moment on upper6 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t115 = (0.5)*l12
        t116 = sphi1*t115
        t117 = cphi1*t115
        F_lower1_x_c = -m41*(aB1_x_c - phidd1_c*t117 + t116*t92)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t115*t93 - t115*t94)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_x_c*t117 - aB1_y_c*t116)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t118 = (0.5)*l22
        t119 = sphi2*t118
        t120 = cphi2*t118
        F_lower2_x_c = -m42*(aB2_x_c - phidd2_c*t120 + t119*t96)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t118*t97 - t118*t98)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_x_c*t120 - aB2_y_c*t119)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t121 = (0.5)*l32
        t122 = sphi3*t121
        t123 = cphi3*t121
        F_lower3_x_c = -m43*(aB3_x_c - phidd3_c*t123 + t100*t122)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(aB3_y_c - t101*t121 - t102*t121)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB3_x_c*t123 - aB3_y_c*t122)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        t124 = (0.5)*l42
        t125 = sphi4*t124
        t126 = cphi4*t124
        F_lower4_x_c = -m44*(aB4_x_c - phidd4_c*t126 + t104*t125)  # inertial force on lower4 (N), at pddot = 0, g = 0
        F_lower4_y_c = -m44*(aB4_y_c - t105*t124 - t106*t124)  # inertial force on lower4 (N), at pddot = 0, g = 0
        M_lower4_c = -I44*phidd4_c - m44*(-aB4_x_c*t126 - aB4_y_c*t125)  # inertial moment on lower4 about its pivot (N m), at pddot = 0, g = 0
        t127 = (0.5)*l52
        t128 = sphi5*t127
        t129 = cphi5*t127
        F_lower5_x_c = -m45*(aB5_x_c - phidd5_c*t129 + t108*t128)  # inertial force on lower5 (N), at pddot = 0, g = 0
        F_lower5_y_c = -m45*(aB5_y_c - t109*t127 - t110*t127)  # inertial force on lower5 (N), at pddot = 0, g = 0
        M_lower5_c = -I45*phidd5_c - m45*(-aB5_x_c*t129 - aB5_y_c*t128)  # inertial moment on lower5 about its pivot (N m), at pddot = 0, g = 0
        t130 = (0.5)*l62
        t131 = sphi6*t130
        t132 = cphi6*t130
        F_lower6_x_c = -m46*(aB6_x_c - phidd6_c*t132 + t112*t131)  # inertial force on lower6 (N), at pddot = 0, g = 0
        F_lower6_y_c = -m46*(aB6_y_c - t113*t130 - t114*t130)  # inertial force on lower6 (N), at pddot = 0, g = 0
        M_lower6_c = -I46*phidd6_c - m46*(-aB6_x_c*t132 - aB6_y_c*t131)  # inertial moment on lower6 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t133 = (0.5)*l0*mN*t68
        F_platform_x_c = -sa*t133  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t133  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t134 = sb1*t48
        t135 = sb2*t52
        t136 = on11*t134 + on12*t135
        t137 = on21*t134 + on22*t135
        t138 = on31*t134 + on32*t135
        t139 = on41*t134 + on42*t135
        t140 = on51*t134 + on52*t135
        t141 = on61*t134 + on62*t135
        t142 = t41*(cphi1 + sphi1*t136)
        t143 = t42*(cphi2 + sphi2*t137)
        t144 = t43*(cphi3 + sphi3*t138)
        t145 = t44*(cphi4 + sphi4*t139)
        t146 = t45*(cphi5 + sphi5*t140)
        t147 = t46*(cphi6 + sphi6*t141)
        Q_x_c = F_link1_y_c*sb1*t48 + F_link2_y_c*sb2*t52 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_lower4_x_c - F_lower5_x_c - F_lower6_x_c - F_platform_x_c + F_slider1_y_c*sb1*t48 + F_slider2_y_c*sb2*t52 + F_upper1_y_c*t136 + F_upper2_y_c*t137 + F_upper3_y_c*t138 + F_upper4_y_c*t139 + F_upper5_y_c*t140 + F_upper6_y_c*t141 - M_link1_c*t51 - M_link2_c*t55 - M_lower1_c*t142 - M_lower2_c*t143 - M_lower3_c*t144 - M_lower4_c*t145 - M_lower5_c*t146 - M_lower6_c*t147 - M_upper1_c*t142 - M_upper2_c*t143 - M_upper3_c*t144 - M_upper4_c*t145 - M_upper5_c*t146 - M_upper6_c*t147  # generalized force on x (N), at pddot = 0, g = 0
        t148 = on11 + on12
        t149 = on21 + on22
        t150 = on31 + on32
        t151 = on41 + on42
        t152 = on51 + on52
        t153 = on61 + on62
        t154 = t72*(1.0 - t148)
        t155 = t75*(1.0 - t149)
        t156 = t78*(1.0 - t150)
        t157 = t81*(1.0 - t151)
        t158 = t84*(1.0 - t152)
        t159 = t87*(1.0 - t153)
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_lower4_y_c - F_lower5_y_c - F_lower6_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t148 - F_upper2_y_c*t149 - F_upper3_y_c*t150 - F_upper4_y_c*t151 - F_upper5_y_c*t152 - F_upper6_y_c*t153 - M_lower1_c*t154 - M_lower2_c*t155 - M_lower3_c*t156 - M_lower4_c*t157 - M_lower5_c*t158 - M_lower6_c*t159 - M_upper1_c*t154 - M_upper2_c*t155 - M_upper3_c*t156 - M_upper4_c*t157 - M_upper5_c*t158 - M_upper6_c*t159  # generalized force on y (N), at pddot = 0, g = 0
        t160 = t41*(-cphi1*t5 + sphi1*t2)
        t161 = t42*(-cphi2*t11 + sphi2*t8)
        t162 = t43*(-cphi3*t17 + sphi3*t14)
        t163 = t44*(-cphi4*t23 + sphi4*t20)
        t164 = t45*(-cphi5*t29 + sphi5*t26)
        t165 = t46*(-cphi6*t35 + sphi6*t32)
        Q_alpha_c = F_lower1_x_c*t5 - F_lower1_y_c*t2 + F_lower2_x_c*t11 - F_lower2_y_c*t8 + F_lower3_x_c*t17 - F_lower3_y_c*t14 + F_lower4_x_c*t23 - F_lower4_y_c*t20 + F_lower5_x_c*t29 - F_lower5_y_c*t26 + F_lower6_x_c*t35 - F_lower6_y_c*t32 - M_lower1_c*t160 - M_lower2_c*t161 - M_lower3_c*t162 - M_lower4_c*t163 - M_lower5_c*t164 - M_lower6_c*t165 - M_upper1_c*t160 - M_upper2_c*t161 - M_upper3_c*t162 - M_upper4_c*t163 - M_upper5_c*t164 - M_upper6_c*t165  # generalized force on alpha (N m), at pddot = 0, g = 0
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
        E1_x = a1x - on11*t13 + on12*t13  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t13 + on22*t13  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t13 + on32*t13  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t13 + on42*t13  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t13 + on52*t13  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        E6_x = a6x - on61*t13 + on62*t13  # upper joint E_6 of strut 6 (m)
        E6_y = a6y + on61*q1 + on62*q2  # upper joint E_6 of strut 6 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t15 = 1.0/l1
        sphi1 = -BE1_x*t15  # sin(phi_1)
        cphi1 = BE1_y*t15  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t16 = 1.0/l2
        sphi2 = -BE2_x*t16  # sin(phi_2)
        cphi2 = BE2_y*t16  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t17 = 1.0/l3
        sphi3 = -BE3_x*t17  # sin(phi_3)
        cphi3 = BE3_y*t17  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t18 = 1.0/l4
        sphi4 = -BE4_x*t18  # sin(phi_4)
        cphi4 = BE4_y*t18  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t19 = 1.0/l5
        sphi5 = -BE5_x*t19  # sin(phi_5)
        cphi5 = BE5_y*t19  # cos(phi_5)
        BE6_x = -B6_x + E6_x  # E_6 - B6 (m)
        BE6_y = -B6_y + E6_y  # E_6 - B6 (m)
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
        t44 = 1.0/cb2
        t43 = sb1*t42
        t45 = sb2*t44
        t46 = on11*t43 + on12*t45
        t47 = on21*t43 + on22*t45
        t48 = on31*t43 + on32*t45
        t49 = on41*t43 + on42*t45
        t50 = on51*t43 + on52*t45
        t51 = on61*t43 + on62*t45
        t52 = t15*(cphi1 + sphi1*t46)
        t53 = t16*(cphi2 + sphi2*t47)
        t54 = t17*(cphi3 + sphi3*t48)
        t55 = t18*(cphi4 + sphi4*t49)
        t56 = t19*(cphi5 + sphi5*t50)
        t57 = t20*(cphi6 + sphi6*t51)
        Q_x_g = F_link1_y_g*sb1*t42 + F_link2_y_g*sb2*t44 + F_slider1_y_g*sb1*t42 + F_slider2_y_g*sb2*t44 + F_upper1_y_g*t46 + F_upper2_y_g*t47 + F_upper3_y_g*t48 + F_upper4_y_g*t49 + F_upper5_y_g*t50 + F_upper6_y_g*t51 - M_link1_g*t12*t42 - M_link2_g*t14*t44 - M_lower1_g*t52 - M_lower2_g*t53 - M_lower3_g*t54 - M_lower4_g*t55 - M_lower5_g*t56 - M_lower6_g*t57 - M_upper1_g*t52 - M_upper2_g*t53 - M_upper3_g*t54 - M_upper4_g*t55 - M_upper5_g*t56 - M_upper6_g*t57  # generalized force on x (N), at pdot = 0, pddot = 0
        t58 = on11 + on12
        t59 = on21 + on22
        t60 = on31 + on32
        t61 = on41 + on42
        t62 = on51 + on52
        t63 = on61 + on62
        t64 = sphi1*t15*(1.0 - t58)
        t65 = sphi2*t16*(1.0 - t59)
        t66 = sphi3*t17*(1.0 - t60)
        t67 = sphi4*t18*(1.0 - t61)
        t68 = sphi5*t19*(1.0 - t62)
        t69 = sphi6*t20*(1.0 - t63)
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_lower4_y_g - F_lower5_y_g - F_lower6_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t58 - F_upper2_y_g*t59 - F_upper3_y_g*t60 - F_upper4_y_g*t61 - F_upper5_y_g*t62 - F_upper6_y_g*t63 - M_lower1_g*t64 - M_lower2_g*t65 - M_lower3_g*t66 - M_lower4_g*t67 - M_lower5_g*t68 - M_lower6_g*t69 - M_upper1_g*t64 - M_upper2_g*t65 - M_upper3_g*t66 - M_upper4_g*t67 - M_upper5_g*t68 - M_upper6_g*t69  # generalized force on y (N), at pdot = 0, pddot = 0
        t70 = t15*(-cphi1*t1 + sphi1*t0)
        t71 = t16*(-cphi2*t3 + sphi2*t2)
        t72 = t17*(-cphi3*t5 + sphi3*t4)
        t73 = t18*(-cphi4*t7 + sphi4*t6)
        t74 = t19*(-cphi5*t9 + sphi5*t8)
        t75 = t20*(-cphi6*t11 + sphi6*t10)
        Q_alpha_g = -F_lower1_y_g*t0 - F_lower2_y_g*t2 - F_lower3_y_g*t4 - F_lower4_y_g*t6 - F_lower5_y_g*t8 - F_lower6_y_g*t10 - M_lower1_g*t70 - M_lower2_g*t71 - M_lower3_g*t72 - M_lower4_g*t73 - M_lower5_g*t74 - M_lower6_g*t75 - M_platform_g - M_upper1_g*t70 - M_upper2_g*t71 - M_upper3_g*t72 - M_upper4_g*t73 - M_upper5_g*t74 - M_upper6_g*t75  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
