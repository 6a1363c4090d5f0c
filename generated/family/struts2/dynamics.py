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
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42')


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
    theta : (44,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eq. 2
        t12 = 1.0/L1
        t13 = (0.5)*d
        sb1 = t12*(t13 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t14 = L1*cb1
        q1 = t14 + y  # slider 1 position (m)
        # Eq. 2
        t15 = 1.0/L2
        sb2 = t15*(-t13 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t16 = L2*cb2
        q2 = t16 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t13 + on12*t13  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t13 + on22*t13  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t17 = 1.0/l1
        sphi1 = -BE1_x*t17  # sin(phi_1)
        cphi1 = BE1_y*t17  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t18 = 1.0/l2
        sphi2 = -BE2_x*t18  # sin(phi_2)
        cphi2 = BE2_y*t18  # cos(phi_2)
        # Eq. 9
        t19 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t19  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t19  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        # Eq. 10
        t20 = 1.0/cb1
        t21 = sb1*xd
        t22 = cb1*yd - t21
        qd1 = t20*t22  # slider 1 rate (m/s)
        # Eq. 11
        t23 = t12*t20
        bd1 = t23*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t24 = 1.0/cb2
        t25 = sb2*xd
        t26 = cb2*yd - t25
        qd2 = t24*t26  # slider 2 rate (m/s)
        # Eq. 11
        t27 = t15*t24
        bd2 = t27*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        # Eq. 12
        t28 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t28  # strut 1 stretch rate (m/s)
        # Eq. 13
        t29 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t17*t29  # d phi_1/dt (rad/s)
        # Eq. 12
        t30 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t30  # strut 2 stretch rate (m/s)
        # Eq. 13
        t31 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t18*t31  # d phi_2/dt (rad/s)
        # Eq. 26
        t32 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t32 + t1*t32 + xdd  # acceleration of B1 (m/s^2)
        t33 = -ydd
        aB1_y = alphadd*t2 - t3*t32 - t32*t4 - t33  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t32*t6 + t32*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t32 - t32*t9 - t33  # acceleration of B2 (m/s^2)
        # Eq. 29
        t34 = 1.0/(cb1*cb1)
        bdd1 = bd1*t12*t21*t34 + t23*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t35 = sb1*t20
        qdd1 = -bd1*sb1*(t20*yd - t22*t34) - bd1*xd - t33 - t35*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t36 = 1.0/(cb2*cb2)
        bdd2 = bd2*t15*t25*t36 + t27*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t37 = sb2*t24
        qdd2 = -bd2*sb2*(t24*yd - t26*t36) - bd2*xd - t33 - t37*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t38 = cphi1*t17
        t39 = sphi1*t17
        t40 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t38 + aB1_y*t39 - phid1*t17*t28 + phid1*t38*(vB1_y - vE1_y) - t39*t40 - ld1*t29/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t41 = cphi2*t18
        t42 = sphi2*t18
        t43 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t41 + aB2_y*t42 - phid2*t18*t30 + phid2*t41*(vB2_y - vE2_y) - t42*t43 - ld2*t31/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t40  # acceleration of E_1 (m/s^2)
        aE2_y = t43  # acceleration of E_2 (m/s^2)
        # Eqs. 32-33
        t44 = g + qdd1
        F_slider1_y = -m11*t44  # inertial force on slider1 (N)
        t45 = g + qdd2
        F_slider2_y = -m12*t45  # inertial force on slider2 (N)
        # Eqs. 34-35
        t46 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t14 + bdd1*t46 + t44)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t44*t46  # inertial moment on link1 about its pivot (N m)
        t47 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t16 + bdd2*t47 + t45)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t45*t47  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t48 = (0.5)*l11
        t49 = (phid1*phid1)
        t50 = cphi1*t49
        t51 = phidd1*sphi1
        t52 = aE1_y + g
        F_upper1_y = -m31*(t48*t50 + t48*t51 + t52)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t48*t52  # inertial moment on upper1 about its pivot (N m)
        t53 = (0.5)*l21
        t54 = (phid2*phid2)
        t55 = cphi2*t54
        t56 = phidd2*sphi2
        t57 = aE2_y + g
        F_upper2_y = -m32*(t53*t55 + t53*t56 + t57)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t53*t57  # inertial moment on upper2 about its pivot (N m)
        # Eqs. 38-39
        t58 = (0.5)*l12
        t59 = sphi1*t58
        t60 = cphi1*t58
        F_lower1_x = -m41*(aB1_x - phidd1*t60 + t49*t59)  # inertial force on lower1 (N)
        t61 = aB1_y + g
        F_lower1_y = -m41*(-t50*t58 - t51*t58 + t61)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t60 - t59*t61)  # inertial moment on lower1 about its pivot (N m)
        t62 = (0.5)*l22
        t63 = sphi2*t62
        t64 = cphi2*t62
        F_lower2_x = -m42*(aB2_x - phidd2*t64 + t54*t63)  # inertial force on lower2 (N)
        t65 = aB2_y + g
        F_lower2_y = -m42*(-t55*t62 - t56*t62 + t65)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t64 - t63*t65)  # inertial moment on lower2 about its pivot (N m)
        # Eqs. 40-41
        t66 = (0.5)*l0
        t67 = sa*t66
        t68 = ca*t66
        F_platform_x = -mN*(-alphadd*t68 + t32*t67 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t67 + g - t32*t68 - t33)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t67*(g + ydd) - t68*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t69 = on11*t35 + on12*t37
        t70 = on21*t35 + on22*t37
        t71 = t17*(cphi1 + sphi1*t69)
        t72 = t18*(cphi2 + sphi2*t70)
        Q_x = F_link1_y*sb1*t20 + F_link2_y*sb2*t24 - F_lower1_x - F_lower2_x - F_platform_x + F_slider1_y*sb1*t20 + F_slider2_y*sb2*t24 + F_upper1_y*t69 + F_upper2_y*t70 - M_link1*t23 - M_link2*t27 - M_lower1*t71 - M_lower2*t72 - M_upper1*t71 - M_upper2*t72  # generalized force on x (N)
        t73 = on11 + on12
        t74 = on21 + on22
        t75 = t39*(1.0 - t73)
        t76 = t42*(1.0 - t74)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t73 - F_upper2_y*t74 - M_lower1*t75 - M_lower2*t76 - M_upper1*t75 - M_upper2*t76  # generalized force on y (N)
        t77 = t17*(-cphi1*t5 + sphi1*t2)
        t78 = t18*(-cphi2*t11 + sphi2*t8)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 - M_lower1*t77 - M_lower2*t78 - M_platform - M_upper1*t77 - M_upper2*t78  # generalized force on alpha (N m)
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
    theta : (44,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eq. 2
        t4 = 1.0/L1
        t5 = (0.5)*d
        sb1 = t4*(t5 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t6 = 1.0/L2
        sb2 = t6*(-t5 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t5 + on12*t5  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t5 + on22*t5  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t7 = 1.0/l1
        sphi1 = -BE1_x*t7  # sin(phi_1)
        cphi1 = BE1_y*t7  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t8 = 1.0/l2
        sphi2 = -BE2_x*t8  # sin(phi_2)
        cphi2 = BE2_y*t8  # cos(phi_2)
        # Eq. 29
        t9 = 1.0/cb1
        t10 = t4*t9
        bdd1_m0 = t10  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t11 = sb1*t9
        qdd1_m0 = -t11  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t12 = 1.0/cb2
        t13 = t12*t6
        bdd2_m0 = t13  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t14 = sb2*t12
        qdd2_m0 = -t14  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t15 = cphi1*t7
        t16 = on11*qdd1_m0 + on12*qdd2_m0
        t17 = sphi1*t7
        phidd1_m0 = t15 - t16*t17  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t18 = cphi2*t8
        t19 = on21*qdd1_m0 + on22*qdd2_m0
        t20 = sphi2*t8
        phidd2_m0 = t18 - t19*t20  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t16  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t19  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t21 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t21 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t22 = m21*t21
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t22  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t23 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t23 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = m22*t23
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t24  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t25 = (0.5)*phidd1_m0
        t26 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t25*t26)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t27 = m31*t26
        t28 = (0.5)*t27
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t28  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t29 = (0.5)*phidd2_m0
        t30 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t29*t30)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t31 = m32*t30
        t32 = (0.5)*t31
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t32  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t33 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t25*t33 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t34 = l12*sphi1
        F_lower1_y_m0 = m41*t25*t34  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t29*t35 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = l22*sphi2
        F_lower2_y_m0 = m42*t29*t36  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t37 = -mN
        F_platform_x_m0 = t37  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t38 = (0.5)*l0*mN
        t39 = ca*t38
        M_platform_m0 = t39  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t40 = on11*t11 + on12*t14
        t41 = on21*t11 + on22*t14
        t42 = t7*(cphi1 + sphi1*t40)
        t43 = t8*(cphi2 + sphi2*t41)
        Q_x_m0 = F_link1_y_m0*sb1*t9 + F_link2_y_m0*sb2*t12 - F_lower1_x_m0 - F_lower2_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t9 + F_slider2_y_m0*sb2*t12 + F_upper1_y_m0*t40 + F_upper2_y_m0*t41 - M_link1_m0*t10 - M_link2_m0*t13 - M_lower1_m0*t42 - M_lower2_m0*t43 - M_upper1_m0*t42 - M_upper2_m0*t43  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t44 = on11 + on12
        t45 = on21 + on22
        t46 = t17*(1.0 - t44)
        t47 = t20*(1.0 - t45)
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t44 - F_upper2_y_m0*t45 - M_lower1_m0*t46 - M_lower2_m0*t47 - M_upper1_m0*t46 - M_upper2_m0*t47  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t48 = t7*(-cphi1*t1 + sphi1*t0)
        t49 = t8*(-cphi2*t3 + sphi2*t2)
        Q_alpha_m0 = F_lower1_x_m0*t1 - F_lower1_y_m0*t0 + F_lower2_x_m0*t3 - F_lower2_y_m0*t2 - M_lower1_m0*t48 - M_lower2_m0*t49 - M_platform_m0 - M_upper1_m0*t48 - M_upper2_m0*t49  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t7 - t17*t44  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t8 - t20*t45  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t44  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t45  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t22  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t24  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t50 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t26*t50)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t28  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t51 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t30*t51)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t32  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t33  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t34*t50 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t35  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t36*t51 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t37  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t52 = sa*t38
        M_platform_m1 = t52  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t9 + F_link2_y_m1*sb2*t12 - F_lower1_x_m1 - F_lower2_x_m1 + F_slider1_y_m1*sb1*t9 + F_slider2_y_m1*sb2*t12 + F_upper1_y_m1*t40 + F_upper2_y_m1*t41 - M_link1_m1*t10 - M_link2_m1*t13 - M_lower1_m1*t42 - M_lower2_m1*t43 - M_upper1_m1*t42 - M_upper2_m1*t43  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t44 - F_upper2_y_m1*t45 - M_lower1_m1*t46 - M_lower2_m1*t47 - M_upper1_m1*t46 - M_upper2_m1*t47  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t1 - F_lower1_y_m1*t0 + F_lower2_x_m1*t3 - F_lower2_y_m1*t2 - M_lower1_m1*t48 - M_lower2_m1*t49 - M_platform_m1 - M_upper1_m1*t48 - M_upper2_m1*t49  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t1  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t0  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t3  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t2  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t15 + aB1_y_m2*t17  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t18 + aB2_y_m2*t20  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t53 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -t27*t53  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t54 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -t31*t54  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t33*t53)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t34*t53)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-0.5*aB1_x_m2*t33 - 0.5*aB1_y_m2*t34)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t35*t54)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t36*t54)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-0.5*aB2_x_m2*t35 - 0.5*aB2_y_m2*t36)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t39  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t52  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t40 + F_upper2_y_m2*t41 - M_lower1_m2*t42 - M_lower2_m2*t43 - M_upper1_m2*t42 - M_upper2_m2*t43  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t44 - F_upper2_y_m2*t45 - M_lower1_m2*t46 - M_lower2_m2*t47 - M_upper1_m2*t46 - M_upper2_m2*t47  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t1 - F_lower1_y_m2*t0 + F_lower2_x_m2*t3 - F_lower2_y_m2*t2 - M_lower1_m2*t48 - M_lower2_m2*t49 - M_platform_m2 - M_upper1_m2*t48 - M_upper2_m2*t49  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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
    theta : (44,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eq. 2
        t12 = 1.0/L1
        t13 = (0.5)*d
        sb1 = t12*(t13 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t14 = L1*cb1
        q1 = t14 + y  # slider 1 position (m)
        # Eq. 2
        t15 = 1.0/L2
        sb2 = t15*(-t13 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t16 = L2*cb2
        q2 = t16 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t13 + on12*t13  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t13 + on22*t13  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t17 = 1.0/l1
        sphi1 = -BE1_x*t17  # sin(phi_1)
        cphi1 = BE1_y*t17  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t18 = 1.0/l2
        sphi2 = -BE2_x*t18  # sin(phi_2)
        cphi2 = BE2_y*t18  # cos(phi_2)
        # Eq. 9
        t19 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t19  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t19  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        # Eq. 10
        t20 = 1.0/cb1
        t21 = sb1*xd
        t22 = cb1*yd - t21
        qd1 = t20*t22  # slider 1 rate (m/s)
        # Eq. 11
        t23 = t12*t20
        bd1 = t23*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t24 = 1.0/cb2
        t25 = sb2*xd
        t26 = cb2*yd - t25
        qd2 = t24*t26  # slider 2 rate (m/s)
        # Eq. 11
        t27 = t15*t24
        bd2 = t27*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        # Eq. 12
        t28 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t28  # strut 1 stretch rate (m/s)
        # Eq. 13
        t29 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t17*t29  # d phi_1/dt (rad/s)
        # Eq. 12
        t30 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t30  # strut 2 stretch rate (m/s)
        # Eq. 13
        t31 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t18*t31  # d phi_2/dt (rad/s)
        # Eq. 26
        t32 = (alphad*alphad)
        aB1_x_c = b1y*sa*t32 - t0*t32  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -t3*t32 - t32*t4  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = b2y*sa*t32 - t32*t6  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -t10*t32 - t32*t9  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t33 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t12*t21*t33  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t20*yd - t22*t33) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t34 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t15*t25*t34  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t24*yd - t26*t34) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t35 = cphi1*t17
        t36 = sphi1*t17
        t37 = on11*qdd1_c + on12*qdd2_c
        phidd1_c = aB1_x_c*t35 + aB1_y_c*t36 - phid1*t17*t28 + phid1*t35*(vB1_y - vE1_y) - t36*t37 - ld1*t29/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t38 = cphi2*t18
        t39 = sphi2*t18
        t40 = on21*qdd1_c + on22*qdd2_c
        phidd2_c = aB2_x_c*t38 + aB2_y_c*t39 - phid2*t18*t30 + phid2*t38*(vB2_y - vE2_y) - t39*t40 - ld2*t31/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 31
        aE1_y_c = t37  # acceleration of E_1 (m/s^2), at pddot = 0, g = 0
        aE2_y_c = t40  # acceleration of E_2 (m/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t41 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t14 + bdd1_c*t41 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t41  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t42 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t16 + bdd2_c*t42 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t42  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t43 = (0.5)*l11
        t44 = (phid1*phid1)
        t45 = cphi1*t44
        t46 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(aE1_y_c + t43*t45 + t43*t46)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - aE1_y_c*m31*sphi1*t43  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t47 = (0.5)*l21
        t48 = (phid2*phid2)
        t49 = cphi2*t48
        t50 = phidd2_c*sphi2
        F_upper2_y_c = -m32*(aE2_y_c + t47*t49 + t47*t50)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - aE2_y_c*m32*sphi2*t47  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t51 = (0.5)*l12
        t52 = sphi1*t51
        t53 = cphi1*t51
        F_lower1_x_c = -m41*(aB1_x_c - phidd1_c*t53 + t44*t52)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t45*t51 - t46*t51)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_x_c*t53 - aB1_y_c*t52)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t54 = (0.5)*l22
        t55 = sphi2*t54
        t56 = cphi2*t54
        F_lower2_x_c = -m42*(aB2_x_c - phidd2_c*t56 + t48*t55)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t49*t54 - t50*t54)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_x_c*t56 - aB2_y_c*t55)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t57 = (0.5)*l0*mN*t32
        F_platform_x_c = -sa*t57  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t57  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t58 = sb1*t20
        t59 = sb2*t24
        t60 = on11*t58 + on12*t59
        t61 = on21*t58 + on22*t59
        t62 = t17*(cphi1 + sphi1*t60)
        t63 = t18*(cphi2 + sphi2*t61)
        Q_x_c = F_link1_y_c*sb1*t20 + F_link2_y_c*sb2*t24 - F_lower1_x_c - F_lower2_x_c - F_platform_x_c + F_slider1_y_c*sb1*t20 + F_slider2_y_c*sb2*t24 + F_upper1_y_c*t60 + F_upper2_y_c*t61 - M_link1_c*t23 - M_link2_c*t27 - M_lower1_c*t62 - M_lower2_c*t63 - M_upper1_c*t62 - M_upper2_c*t63  # generalized force on x (N), at pddot = 0, g = 0
        t64 = on11 + on12
        t65 = on21 + on22
        t66 = t36*(1.0 - t64)
        t67 = t39*(1.0 - t65)
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t64 - F_upper2_y_c*t65 - M_lower1_c*t66 - M_lower2_c*t67 - M_upper1_c*t66 - M_upper2_c*t67  # generalized force on y (N), at pddot = 0, g = 0
        t68 = t17*(-cphi1*t5 + sphi1*t2)
        t69 = t18*(-cphi2*t11 + sphi2*t8)
        Q_alpha_c = F_lower1_x_c*t5 - F_lower1_y_c*t2 + F_lower2_x_c*t11 - F_lower2_y_c*t8 - M_lower1_c*t68 - M_lower2_c*t69 - M_upper1_c*t68 - M_upper2_c*t69  # generalized force on alpha (N m), at pddot = 0, g = 0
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
    theta : (44,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eq. 2
        t4 = 1.0/L1
        t5 = (0.5)*d
        sb1 = t4*(t5 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t6 = 1.0/L2
        sb2 = t6*(-t5 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t5 + on12*t5  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t5 + on22*t5  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t7 = 1.0/l1
        sphi1 = -BE1_x*t7  # sin(phi_1)
        cphi1 = BE1_y*t7  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t8 = 1.0/l2
        sphi2 = -BE2_x*t8  # sin(phi_2)
        cphi2 = BE2_y*t8  # cos(phi_2)
        # Eqs. 32-33
        F_slider1_y_g = -g*m11  # inertial force on slider1 (N), at pdot = 0, pddot = 0
        F_slider2_y_g = -g*m12  # inertial force on slider2 (N), at pdot = 0, pddot = 0
        # Eqs. 34-35
        t9 = g*m21
        F_link1_y_g = -t9  # inertial force on link1 (N), at pdot = 0, pddot = 0
        M_link1_g = -0.5*L1*sb1*t9  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = 0
        t10 = g*m22
        F_link2_y_g = -t10  # inertial force on link2 (N), at pdot = 0, pddot = 0
        M_link2_g = -0.5*L2*sb2*t10  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 36-37
        t11 = g*m31
        F_upper1_y_g = -t11  # inertial force on upper1 (N), at pdot = 0, pddot = 0
        t12 = (0.5)*sphi1
        M_upper1_g = -l11*t11*t12  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = 0
        t13 = g*m32
        F_upper2_y_g = -t13  # inertial force on upper2 (N), at pdot = 0, pddot = 0
        t14 = (0.5)*sphi2
        M_upper2_g = -l21*t13*t14  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t15 = g*m41
        F_lower1_y_g = -t15  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t12*t15  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        t16 = g*m42
        F_lower2_y_g = -t16  # inertial force on lower2 (N), at pdot = 0, pddot = 0
        M_lower2_g = l22*t14*t16  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = 0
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
        t24 = t7*(cphi1 + sphi1*t22)
        t25 = t8*(cphi2 + sphi2*t23)
        Q_x_g = F_link1_y_g*t19 + F_link2_y_g*t21 + F_slider1_y_g*t19 + F_slider2_y_g*t21 + F_upper1_y_g*t22 + F_upper2_y_g*t23 - M_link1_g*t18*t4 - M_link2_g*t20*t6 - M_lower1_g*t24 - M_lower2_g*t25 - M_upper1_g*t24 - M_upper2_g*t25  # generalized force on x (N), at pdot = 0, pddot = 0
        t26 = on11 + on12
        t27 = on21 + on22
        t28 = sphi1*t7*(1.0 - t26)
        t29 = sphi2*t8*(1.0 - t27)
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t26 - F_upper2_y_g*t27 - M_lower1_g*t28 - M_lower2_g*t29 - M_upper1_g*t28 - M_upper2_g*t29  # generalized force on y (N), at pdot = 0, pddot = 0
        t30 = t7*(-cphi1*t1 + sphi1*t0)
        t31 = t8*(-cphi2*t3 + sphi2*t2)
        Q_alpha_g = -F_lower1_y_g*t0 - F_lower2_y_g*t2 - M_lower1_g*t30 - M_lower2_g*t31 - M_platform_g - M_upper1_g*t30 - M_upper2_g*t31  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
