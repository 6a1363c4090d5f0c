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

    Operations per sample of the emitted expressions: 148 additions, 231 multiplications, 8 divisions, 4 square roots, 2 sines and cosines.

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
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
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
        # Eq. 9
        t7 = -xd
        vB1_x = -alphad*rB1_y - t7  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t7  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        # Eq. 10
        t8 = 1.0/cb1
        t9 = sb1*xd
        t10 = cb1*yd - t9
        qd1 = t10*t8  # slider 1 rate (m/s)
        # Eq. 11
        t11 = t0*t8
        bd1 = t11*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t12 = 1.0/cb2
        t13 = sb2*xd
        t14 = cb2*yd - t13
        qd2 = t12*t14  # slider 2 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd2 = t15*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        phid2 = t6*(cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y)  # d phi_2/dt (rad/s)
        # Eq. 26
        t16 = -xdd
        t17 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t17 - t16  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t17 + ydd  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*rB2_y - rB2_x*t17 - t16  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*rB2_x - rB2_y*t17 + ydd  # acceleration of B2 (m/s^2)
        # Eq. 29
        t18 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t18*t9 + t11*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t19 = -ydd
        t20 = sb1*t8
        qdd1 = -bd1*sb1*(-t10*t18 + t8*yd) - bd1*xd - t19 - t20*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t21 = 1.0/(cb2*cb2)
        bdd2 = bd2*t13*t21*t3 + t15*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t22 = sb2*t12
        qdd2 = -bd2*sb2*(t12*yd - t14*t21) - bd2*xd - t19 - t22*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        aE2_y = on21*qdd1 + on22*qdd2  # acceleration of E_2 (m/s^2)
        # Eq. 30
        t23 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t23)  # d2 phi_1/dt2 (rad/s^2)
        t24 = aB2_x*cphi2
        phidd2 = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y - aE2_y) + t24)  # d2 phi_2/dt2 (rad/s^2)
        # Eqs. 32-33
        t25 = g + qdd1
        F_slider1_y = -m11*t25  # inertial force on slider1 (N)
        t26 = g + qdd2
        F_slider2_y = -m12*t26  # inertial force on slider2 (N)
        # Eqs. 34-35
        t27 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t27 + t25)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t25*t27  # inertial moment on link1 about its pivot (N m)
        t28 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t28 + t26)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t26*t28  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t29 = (0.5)*l11
        t30 = (phid1*phid1)
        t31 = cphi1*t30
        t32 = phidd1*sphi1
        t33 = aE1_y + g
        F_upper1_y = -m31*(t29*t31 + t29*t32 + t33)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t29*t33  # inertial moment on upper1 about its pivot (N m)
        t34 = (0.5)*l21
        t35 = (phid2*phid2)
        t36 = cphi2*t35
        t37 = phidd2*sphi2
        t38 = aE2_y + g
        F_upper2_y = -m32*(t34*t36 + t34*t37 + t38)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t34*t38  # inertial moment on upper2 about its pivot (N m)
        # Eqs. 38-39
        t39 = (0.5)*l12
        t40 = sphi1*t39
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t39 + t30*t40)  # inertial force on lower1 (N)
        t41 = aB1_y + g
        F_lower1_y = -m41*(-t31*t39 - t32*t39 + t41)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-t23*t39 - t40*t41)  # inertial moment on lower1 about its pivot (N m)
        t42 = (0.5)*l22
        t43 = sphi2*t42
        F_lower2_x = -m42*(aB2_x - cphi2*phidd2*t42 + t35*t43)  # inertial force on lower2 (N)
        t44 = aB2_y + g
        F_lower2_y = -m42*(-t36*t42 - t37*t42 + t44)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-t24*t42 - t43*t44)  # inertial moment on lower2 about its pivot (N m)
        # Eqs. 40-41
        t45 = (0.5)*l0
        t46 = sa*t45
        t47 = ca*t45
        F_platform_x = -mN*(-alphadd*t47 + t17*t46 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t46 + g - t17*t47 - t19)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t46*(g + ydd) - t47*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t48 = on11*t20 + on12*t22
        t49 = on21*t20 + on22*t22
        t50 = t5*(M_lower1 + M_upper1)
        t51 = t6*(M_lower2 + M_upper2)
        Q_x = F_link1_y*sb1*t8 + F_link2_y*sb2*t12 - F_lower1_x - F_lower2_x - F_platform_x + F_slider1_y*sb1*t8 + F_slider2_y*sb2*t12 + F_upper1_y*t48 + F_upper2_y*t49 - M_link1*t11 - M_link2*t15 - t50*(cphi1 + sphi1*t48) - t51*(cphi2 + sphi2*t49)  # generalized force on x (N)
        t52 = on11 + on12
        t53 = on21 + on22
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t52 - F_upper2_y*t53 - sphi1*t50*(1.0 - t52) - sphi2*t51*(1.0 - t53)  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x + F_lower2_x*rB2_y - F_lower2_y*rB2_x - M_platform - t50*(-cphi1*rB1_y + rB1_x*sphi1) - t51*(-cphi2*rB2_y + rB2_x*sphi2)  # generalized force on alpha (N m)
        # outputs
        out_Q[0, i] = Q_x
        out_Q[1, i] = Q_y
        out_Q[2, i] = Q_alpha


@njit(parallel=True, cache=True, error_model="numpy")
def mass_matrix(p, theta, out_M):
    """Mass matrix M(p) (3x3, row-major flat; kg, kg m, kg m^2): the pddot-linear part of Q (Eqs. 1-43 with pdot = 0, g = 0).

    Operations per sample of the emitted expressions: 152 additions, 243 multiplications, 6 divisions, 4 square roots, 2 sines and cosines.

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
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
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
        # Eq. 29
        t5 = 1.0/cb1
        t6 = t0*t5
        bdd1_m0 = t6  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t7 = sb1*t5
        qdd1_m0 = -t7  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t8 = 1.0/cb2
        t9 = t2*t8
        bdd2_m0 = t9  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t10 = sb2*t8
        qdd2_m0 = -t10  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = on11*qdd1_m0 + on12*qdd2_m0  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = on21*qdd1_m0 + on22*qdd2_m0  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t11 = aE1_y_m0*sphi1
        phidd1_m0 = t3*(cphi1 - t11)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t12 = aE2_y_m0*sphi2
        phidd2_m0 = t4*(cphi2 - t12)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t13 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t13 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t14 = m21*t13
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t14  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t15 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t15 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t16 = m22*t15
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t16  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t17 = (0.5)*phidd1_m0
        t18 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t17*t18)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t19 = (0.5)*m31
        M_upper1_m0 = -I31*phidd1_m0 - l11*t11*t19  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t20 = (0.5)*phidd2_m0
        t21 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t20*t21)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t22 = (0.5)*m32
        M_upper2_m0 = -I32*phidd2_m0 - l21*t12*t22  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t23 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t17*t23 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = l12*sphi1
        F_lower1_y_m0 = m41*t17*t24  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t25 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t20*t25 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t26 = l22*sphi2
        F_lower2_y_m0 = m42*t20*t26  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t27 = -mN
        F_platform_x_m0 = t27  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t28 = (0.5)*l0*mN
        t29 = ca*t28
        M_platform_m0 = t29  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t30 = on11*t7 + on12*t10
        t31 = on21*t7 + on22*t10
        t32 = cphi1 + sphi1*t30
        t33 = t3*(M_lower1_m0 + M_upper1_m0)
        t34 = cphi2 + sphi2*t31
        t35 = t4*(M_lower2_m0 + M_upper2_m0)
        Q_x_m0 = F_link1_y_m0*sb1*t5 + F_link2_y_m0*sb2*t8 - F_lower1_x_m0 - F_lower2_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t5 + F_slider2_y_m0*sb2*t8 + F_upper1_y_m0*t30 + F_upper2_y_m0*t31 - M_link1_m0*t6 - M_link2_m0*t9 - t32*t33 - t34*t35  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = on11 + on12
        t37 = on21 + on22
        t38 = 1.0 - t36
        t39 = 1.0 - t37
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t36 - F_upper2_y_m0*t37 - sphi1*t33*t38 - sphi2*t35*t39  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t40 = -cphi1*rB1_y + rB1_x*sphi1
        t41 = -cphi2*rB2_y + rB2_x*sphi2
        Q_alpha_m0 = F_lower1_x_m0*rB1_y - F_lower1_y_m0*rB1_x + F_lower2_x_m0*rB2_y - F_lower2_y_m0*rB2_x - M_platform_m0 - t33*t40 - t35*t41  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t36  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t37  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 30
        t42 = sphi1*t3
        phidd1_m1 = t42*(1.0 - aE1_y_m1)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t43 = sphi2*t4
        phidd2_m1 = t43*(1.0 - aE2_y_m1)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t14  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t16  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t44 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t18*t44)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t18*t19  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t45 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t21*t45)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t21*t22  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t23  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t24*t44 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t25  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t26*t45 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t27  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t46 = sa*t28
        M_platform_m1 = t46  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        t47 = M_lower1_m1 + M_upper1_m1
        t48 = t3*t47
        t49 = M_lower2_m1 + M_upper2_m1
        t50 = t4*t49
        Q_x_m1 = F_link1_y_m1*t7 + F_link2_y_m1*t10 - F_lower1_x_m1 - F_lower2_x_m1 + F_slider1_y_m1*t7 + F_slider2_y_m1*t10 + F_upper1_y_m1*t30 + F_upper2_y_m1*t31 - M_link1_m1*t6 - M_link2_m1*t9 - t32*t48 - t34*t50  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t51 = t38*t42
        t52 = t39*t43
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t36 - F_upper2_y_m1*t37 - t47*t51 - t49*t52  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*rB1_y - F_lower1_y_m1*rB1_x + F_lower2_x_m1*rB2_y - F_lower2_y_m1*rB2_x - M_platform_m1 - t40*t48 - t41*t50  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -rB1_y  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = rB1_x  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -rB2_y  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = rB2_x  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        t53 = aB1_x_m2*cphi1
        t54 = aB1_y_m2*sphi1
        phidd1_m2 = t3*(t53 + t54)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t55 = aB2_x_m2*cphi2
        t56 = aB2_y_m2*sphi2
        phidd2_m2 = t4*(t55 + t56)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t57 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t18*t57  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t58 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t21*t58  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t23*t57)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t24*t57)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t59 = (0.5)*l12
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-t53*t59 - t54*t59)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t25*t58)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t26*t58)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t60 = (0.5)*l22
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-t55*t60 - t56*t60)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t29  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t46  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        t61 = M_lower1_m2 + M_upper1_m2
        t62 = t3*t61
        t63 = M_lower2_m2 + M_upper2_m2
        t64 = t4*t63
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t30 + F_upper2_y_m2*t31 - t32*t62 - t34*t64  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t36 - F_upper2_y_m2*t37 - t51*t61 - t52*t63  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*rB1_y - F_lower1_y_m2*rB1_x + F_lower2_x_m2*rB2_y - F_lower2_y_m2*rB2_x - M_platform_m2 - t40*t62 - t41*t64  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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

    Operations per sample of the emitted expressions: 119 additions, 215 multiplications, 8 divisions, 4 square roots, 2 sines and cosines.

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
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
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
        # Eq. 9
        t7 = -xd
        vB1_x = -alphad*rB1_y - t7  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t7  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        # Eq. 10
        t8 = 1.0/cb1
        t9 = sb1*xd
        t10 = cb1*yd - t9
        qd1 = t10*t8  # slider 1 rate (m/s)
        # Eq. 11
        t11 = t0*t8
        bd1 = t11*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t12 = 1.0/cb2
        t13 = sb2*xd
        t14 = cb2*yd - t13
        qd2 = t12*t14  # slider 2 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd2 = t15*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        phid2 = t6*(cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y)  # d phi_2/dt (rad/s)
        # Eq. 26
        t16 = (alphad*alphad)
        aB1_x_c = -rB1_x*t16  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB1_y_c = -rB1_y*t16  # acceleration of B1 (m/s^2), at pddot = 0, g = 0
        aB2_x_c = -rB2_x*t16  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        aB2_y_c = -rB2_y*t16  # acceleration of B2 (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t17 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t0*t17*t9  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(-t10*t17 + t8*yd) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t18 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t13*t18*t3  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t12*yd - t14*t18) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 31
        aE1_y_c = on11*qdd1_c + on12*qdd2_c  # acceleration of E_1 (m/s^2), at pddot = 0, g = 0
        aE2_y_c = on21*qdd1_c + on22*qdd2_c  # acceleration of E_2 (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t19 = aB1_x_c*cphi1
        phidd1_c = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y_c - aE1_y_c) + t19)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t20 = aB2_x_c*cphi2
        phidd2_c = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y_c - aE2_y_c) + t20)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t21 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t2 + bdd1_c*t21 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t21  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t22 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t4 + bdd2_c*t22 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t22  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t23 = (0.5)*l11
        t24 = (phid1*phid1)
        t25 = cphi1*t24
        t26 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(aE1_y_c + t23*t25 + t23*t26)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - aE1_y_c*m31*sphi1*t23  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t27 = (0.5)*l21
        t28 = (phid2*phid2)
        t29 = cphi2*t28
        t30 = phidd2_c*sphi2
        F_upper2_y_c = -m32*(aE2_y_c + t27*t29 + t27*t30)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - aE2_y_c*m32*sphi2*t27  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t31 = (0.5)*l12
        t32 = sphi1*t31
        F_lower1_x_c = -m41*(aB1_x_c - cphi1*phidd1_c*t31 + t24*t32)  # inertial force on lower1 (N), at pddot = 0, g = 0
        F_lower1_y_c = -m41*(aB1_y_c - t25*t31 - t26*t31)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB1_y_c*t32 - t19*t31)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t33 = (0.5)*l22
        t34 = sphi2*t33
        F_lower2_x_c = -m42*(aB2_x_c - cphi2*phidd2_c*t33 + t28*t34)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(aB2_y_c - t29*t33 - t30*t33)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB2_y_c*t34 - t20*t33)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t35 = (0.5)*l0*mN*t16
        F_platform_x_c = -sa*t35  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = ca*t35  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t36 = sb1*t8
        t37 = sb2*t12
        t38 = on11*t36 + on12*t37
        t39 = on21*t36 + on22*t37
        t40 = t5*(M_lower1_c + M_upper1_c)
        t41 = t6*(M_lower2_c + M_upper2_c)
        Q_x_c = F_link1_y_c*sb1*t8 + F_link2_y_c*sb2*t12 - F_lower1_x_c - F_lower2_x_c - F_platform_x_c + F_slider1_y_c*sb1*t8 + F_slider2_y_c*sb2*t12 + F_upper1_y_c*t38 + F_upper2_y_c*t39 - M_link1_c*t11 - M_link2_c*t15 - t40*(cphi1 + sphi1*t38) - t41*(cphi2 + sphi2*t39)  # generalized force on x (N), at pddot = 0, g = 0
        t42 = on11 + on12
        t43 = on21 + on22
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c*t42 - F_upper2_y_c*t43 - sphi1*t40*(1.0 - t42) - sphi2*t41*(1.0 - t43)  # generalized force on y (N), at pddot = 0, g = 0
        Q_alpha_c = F_lower1_x_c*rB1_y - F_lower1_y_c*rB1_x + F_lower2_x_c*rB2_y - F_lower2_y_c*rB2_x - t40*(-cphi1*rB1_y + rB1_x*sphi1) - t41*(-cphi2*rB2_y + rB2_x*sphi2)  # generalized force on alpha (N m), at pddot = 0, g = 0
        # outputs
        out_C[0, i] = Q_x_c
        out_C[1, i] = Q_y_c
        out_C[2, i] = Q_alpha_c


@njit(parallel=True, cache=True, error_model="numpy")
def gravity_forces(p, theta, out_G):
    """Gravity forces G(p) (N, N, N m): Q with pdot = pddot = 0 (Eqs. 1-43).

    Operations per sample of the emitted expressions: 63 additions, 95 multiplications, 6 divisions, 4 square roots, 2 sines and cosines.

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
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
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
        # Eqs. 32-33
        F_slider1_y_g = -g*m11  # inertial force on slider1 (N), at pdot = 0, pddot = 0
        F_slider2_y_g = -g*m12  # inertial force on slider2 (N), at pdot = 0, pddot = 0
        # Eqs. 34-35
        t5 = g*m21
        F_link1_y_g = -t5  # inertial force on link1 (N), at pdot = 0, pddot = 0
        M_link1_g = -0.5*L1*sb1*t5  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = 0
        t6 = g*m22
        F_link2_y_g = -t6  # inertial force on link2 (N), at pdot = 0, pddot = 0
        M_link2_g = -0.5*L2*sb2*t6  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 36-37
        t7 = g*m31
        F_upper1_y_g = -t7  # inertial force on upper1 (N), at pdot = 0, pddot = 0
        t8 = (0.5)*sphi1
        M_upper1_g = -l11*t7*t8  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = 0
        t9 = g*m32
        F_upper2_y_g = -t9  # inertial force on upper2 (N), at pdot = 0, pddot = 0
        t10 = (0.5)*sphi2
        M_upper2_g = -l21*t10*t9  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t11 = g*m41
        F_lower1_y_g = -t11  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t11*t8  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        t12 = g*m42
        F_lower2_y_g = -t12  # inertial force on lower2 (N), at pdot = 0, pddot = 0
        M_lower2_g = l22*t10*t12  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 40-41
        t13 = g*mN
        F_platform_y_g = -t13  # inertial force on platform (N), at pdot = 0, pddot = 0
        M_platform_g = (0.5)*l0*sa*t13  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = 0
        # Eq. 43
        t14 = 1.0/cb1
        t15 = sb1*t14
        t16 = 1.0/cb2
        t17 = sb2*t16
        t18 = on11*t15 + on12*t17
        t19 = on21*t15 + on22*t17
        t20 = t3*(M_lower1_g + M_upper1_g)
        t21 = t4*(M_lower2_g + M_upper2_g)
        Q_x_g = F_link1_y_g*t15 + F_link2_y_g*t17 + F_slider1_y_g*t15 + F_slider2_y_g*t17 + F_upper1_y_g*t18 + F_upper2_y_g*t19 - M_link1_g*t0*t14 - M_link2_g*t16*t2 - t20*(cphi1 + sphi1*t18) - t21*(cphi2 + sphi2*t19)  # generalized force on x (N), at pdot = 0, pddot = 0
        t22 = on11 + on12
        t23 = on21 + on22
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g*t22 - F_upper2_y_g*t23 - sphi1*t20*(1.0 - t22) - sphi2*t21*(1.0 - t23)  # generalized force on y (N), at pdot = 0, pddot = 0
        Q_alpha_g = -F_lower1_y_g*rB1_x - F_lower2_y_g*rB2_x - M_platform_g - t20*(-cphi1*rB1_y + rB1_x*sphi1) - t21*(-cphi2*rB2_y + rB2_x*sphi2)  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
