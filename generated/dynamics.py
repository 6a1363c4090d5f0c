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
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'l11', 'l21', 'l31', 'l12', 'l22', 'l32', 'I21', 'I22', 'I31', 'I32', 'I33', 'I41', 'I42', 'I43', 'IN', 'm11', 'm12', 'm21', 'm22', 'm31', 'm32', 'm33', 'm41', 'm42', 'm43', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link')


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

    Operations per sample of the emitted expressions: 148 additions, 266 multiplications, 12 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_Q : (3, N) float64, written: Q = (Qx, Qy, Qalpha)
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    l11 = theta[6]
    l21 = theta[7]
    l31 = theta[8]
    l12 = theta[9]
    l22 = theta[10]
    l32 = theta[11]
    I21 = theta[12]
    I22 = theta[13]
    I31 = theta[14]
    I32 = theta[15]
    I33 = theta[16]
    I41 = theta[17]
    I42 = theta[18]
    I43 = theta[19]
    IN = theta[20]
    m11 = theta[21]
    m12 = theta[22]
    m21 = theta[23]
    m22 = theta[24]
    m31 = theta[25]
    m32 = theta[26]
    m33 = theta[27]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    mN = theta[31]
    g = theta[35]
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
        t0 = -x
        t1 = l0*sa
        B_x = -t0 - t1  # position of B (m)
        t2 = ca*l0
        B_y = t2 + y  # position of B (m)
        # Eq. 2
        t3 = 1.0/L1
        t4 = (0.5)*d
        sb1 = t3*(t4 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t5 = L1*cb1
        q1 = t5 + y  # slider 1 position (m)
        # Eq. 2
        t6 = 1.0/L2
        sb2 = t6*(-t0 - t4)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t7 = L2*cb2
        q2 = t7 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t4  # E_1 - B (m)
        t8 = -B_y + h
        BE1_y = q1 + t8  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B_x + t4  # E_2 - B (m)
        BE2_y = q2 + t8  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t11 = 1.0/l3
        sphi3 = -BE3_x*t11  # sin(phi_3)
        cphi3 = BE3_y*t11  # cos(phi_3)
        # Eq. 9
        vB_x = -alphad*t2 + xd  # velocity of B (m/s)
        vB_y = -alphad*t1 + yd  # velocity of B (m/s)
        # Eq. 10
        t12 = 1.0/cb1
        t13 = sb1*xd
        t14 = cb1*yd - t13
        qd1 = t12*t14  # slider 1 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd1 = t15*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t16 = 1.0/cb2
        t17 = sb2*xd
        t18 = cb2*yd - t17
        qd2 = t16*t18  # slider 2 rate (m/s)
        # Eq. 11
        t19 = t16*t6
        bd2 = t19*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t20 = sphi1*vB_x
        ld1 = cphi1*qd1 - cphi1*vB_y + t20  # strut 1 stretch rate (m/s)
        # Eq. 13
        t21 = cphi1*vB_x - qd1*sphi1 + sphi1*vB_y
        phid1 = t21*t9  # d phi_1/dt (rad/s)
        # Eq. 12
        t22 = sphi2*vB_x
        ld2 = cphi2*qd2 - cphi2*vB_y + t22  # strut 2 stretch rate (m/s)
        # Eq. 13
        t23 = cphi2*vB_x - qd2*sphi2 + sphi2*vB_y
        phid2 = t10*t23  # d phi_2/dt (rad/s)
        # Eq. 12
        t24 = cphi3*vB_y
        ld3 = sphi3*vB_x - t24  # strut 3 stretch rate (m/s)
        # Eq. 13
        t25 = cphi3*vB_x + sphi3*vB_y
        phid3 = t11*t25  # d phi_3/dt (rad/s)
        # Eq. 26
        t26 = (alphad*alphad)
        t27 = t1*t26
        t28 = alphadd*t2
        aB_x = t27 - t28 + xdd  # acceleration of B (m/s^2)
        t29 = -ydd
        t30 = alphadd*t1
        t31 = t2*t26
        aB_y = -t29 - t30 - t31  # acceleration of B (m/s^2)
        # Eq. 29
        t32 = 1.0/(cb1*cb1)
        bdd1 = bd1*t13*t3*t32 + t15*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t33 = sb1*t12
        qdd1 = -bd1*sb1*(t12*yd - t14*t32) - bd1*xd - t29 - t33*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t34 = 1.0/(cb2*cb2)
        bdd2 = bd2*t17*t34*t6 + t19*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t35 = sb2*t16
        qdd2 = -bd2*sb2*(t16*yd - t18*t34) - bd2*xd - t29 - t35*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t36 = cphi1*t9
        t37 = sphi1*t9
        t38 = -vB_y
        phidd1 = aB_x*t36 + aB_y*t37 - phid1*t20*t9 + phid1*t36*(-qd1 - t38) - qdd1*t37 - ld1*t21/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t39 = cphi2*t10
        t40 = sphi2*t10
        phidd2 = aB_x*t39 + aB_y*t40 - phid2*t10*t22 + phid2*t39*(-qd2 - t38) - qdd2*t40 - ld2*t23/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t41 = cphi3*t11
        t42 = sphi3*t11
        t43 = phid3*t11
        phidd3 = aB_x*t41 + aB_y*t42 - sphi3*t43*vB_x + t24*t43 - ld3*t25/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eqs. 32-33
        t44 = g + qdd1
        F_slider1_y = -m11*t44  # inertial force on slider1 (N)
        t45 = g + qdd2
        F_slider2_y = -m12*t45  # inertial force on slider2 (N)
        # Eqs. 34-35
        t46 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t5 + bdd1*t46 + t44)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t44*t46  # inertial moment on link1 about its pivot (N m)
        t47 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t7 + bdd2*t47 + t45)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t45*t47  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t48 = (0.5)*l11
        t49 = (phid1*phid1)
        t50 = cphi1*t49
        t51 = phidd1*sphi1
        F_upper1_y = -m31*(t44 + t48*t50 + t48*t51)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t44*t48  # inertial moment on upper1 about its pivot (N m)
        t52 = (0.5)*l21
        t53 = (phid2*phid2)
        t54 = cphi2*t53
        t55 = phidd2*sphi2
        F_upper2_y = -m32*(t45 + t52*t54 + t52*t55)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t45*t52  # inertial moment on upper2 about its pivot (N m)
        M_upper3 = -I33*phidd3 - 0.5*g*l31*m33*sphi3  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t56 = (0.5)*l12
        t57 = sphi1*t56
        t58 = cphi1*t56
        F_lower1_x = -m41*(aB_x - phidd1*t58 + t49*t57)  # inertial force on lower1 (N)
        t59 = aB_y + g
        F_lower1_y = -m41*(-t50*t56 - t51*t56 + t59)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB_x*t58 - t57*t59)  # inertial moment on lower1 about its pivot (N m)
        t60 = (0.5)*l22
        t61 = sphi2*t60
        t62 = cphi2*t60
        F_lower2_x = -m42*(aB_x - phidd2*t62 + t53*t61)  # inertial force on lower2 (N)
        F_lower2_y = -m42*(-t54*t60 - t55*t60 + t59)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB_x*t62 - t59*t61)  # inertial moment on lower2 about its pivot (N m)
        t63 = (0.5)*l32
        t64 = (phid3*phid3)*t63
        t65 = phidd3*t63
        F_lower3_x = -m43*(aB_x - cphi3*t65 + sphi3*t64)  # inertial force on lower3 (N)
        F_lower3_y = -m43*(-cphi3*t64 - sphi3*t65 + t59)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB_x*cphi3*t63 - sphi3*t59*t63)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        F_platform_x = -mN*((0.5)*t27 - 0.5*t28 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(g - t29 - 0.5*t30 - 0.5*t31)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-0.5*t1*(g + ydd) - 0.5*t2*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t66 = t9*(cphi1 + sphi1*t33)
        t67 = t10*(cphi2 + sphi2*t35)
        Q_x = F_link1_y*sb1*t12 + F_link2_y*sb2*t16 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t12 + F_slider2_y*sb2*t16 + F_upper1_y*sb1*t12 + F_upper2_y*sb2*t16 - M_link1*t15 - M_link2*t19 - M_lower1*t66 - M_lower2*t67 - M_lower3*t41 - M_upper1*t66 - M_upper2*t67 - M_upper3*t41  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y - F_upper2_y - M_lower3*t42 - M_upper3*t42  # generalized force on y (N)
        t68 = l0*t9*(ca*cphi1 + sa*sphi1)
        t69 = l0*t10*(ca*cphi2 + sa*sphi2)
        t70 = l0*t11*(ca*cphi3 + sa*sphi3)
        Q_alpha = F_lower1_x*t2 + F_lower1_y*t1 + F_lower2_x*t2 + F_lower2_y*t1 + F_lower3_x*t2 + F_lower3_y*t1 + M_lower1*t68 + M_lower2*t69 + M_lower3*t70 - M_platform + M_upper1*t68 + M_upper2*t69 + M_upper3*t70  # generalized force on alpha (N m)
        # outputs
        out_Q[0, i] = Q_x
        out_Q[1, i] = Q_y
        out_Q[2, i] = Q_alpha


@njit(parallel=True, cache=True, error_model="numpy")
def generalized_forces_checked(p, pd, pdd, theta, lim, out_Q, out_code):
    """Generalized force Q (N, N, N m) on p = (x, y, alpha) that inertia and gravity demand, J_a^T tau_a = Q - Q_ext (Eqs. 1-43). Also writes each sample's reason code of the pose checks.

    Operations per sample of the emitted expressions: 148 additions, 266 multiplications, 12 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (N,) records of 3 float64, fields (x, y, alpha)
    pd : (N,) records of 3 float64, fields (xd, yd, alphad)
    pdd : (N,) records of 3 float64, fields (xdd, ydd, alphadd)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    lim : (18,) float64, the limits of the pose checks (``_pose_reason``), cond_max and the small-deformation limits (``_result_reason``, ``_validity_reason``)
    out_Q : (N,) records of 3 float64, written: Q = (Qx, Qy, Qalpha)
    out_code : (N,) int8, written: the reason code of the first pose check the sample fails (``pkmflex.validation.REASONS``), -1 where the outputs are to be confirmed (``_result_reason``), 0 if neither
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    l11 = theta[6]
    l21 = theta[7]
    l31 = theta[8]
    l12 = theta[9]
    l22 = theta[10]
    l32 = theta[11]
    I21 = theta[12]
    I22 = theta[13]
    I31 = theta[14]
    I32 = theta[15]
    I33 = theta[16]
    I41 = theta[17]
    I42 = theta[18]
    I43 = theta[19]
    IN = theta[20]
    m11 = theta[21]
    m12 = theta[22]
    m21 = theta[23]
    m22 = theta[24]
    m31 = theta[25]
    m32 = theta[26]
    m33 = theta[27]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    mN = theta[31]
    g = theta[35]
    for i in prange(p.shape[0]):
        x = p[i].f0
        y = p[i].f1
        alpha = p[i].f2
        xd = pd[i].f0
        yd = pd[i].f1
        alphad = pd[i].f2
        xdd = pdd[i].f0
        ydd = pdd[i].f1
        alphadd = pdd[i].f2
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = -x
        t1 = l0*sa
        B_x = -t0 - t1  # position of B (m)
        t2 = ca*l0
        B_y = t2 + y  # position of B (m)
        # Eq. 2
        t3 = 1.0/L1
        t4 = (0.5)*d
        sb1 = t3*(t4 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t5 = L1*cb1
        q1 = t5 + y  # slider 1 position (m)
        # Eq. 2
        t6 = 1.0/L2
        sb2 = t6*(-t0 - t4)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t7 = L2*cb2
        q2 = t7 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t4  # E_1 - B (m)
        t8 = -B_y + h
        BE1_y = q1 + t8  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B_x + t4  # E_2 - B (m)
        BE2_y = q2 + t8  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t11 = 1.0/l3
        sphi3 = -BE3_x*t11  # sin(phi_3)
        cphi3 = BE3_y*t11  # cos(phi_3)
        # Eq. 9
        vB_x = -alphad*t2 + xd  # velocity of B (m/s)
        vB_y = -alphad*t1 + yd  # velocity of B (m/s)
        # Eq. 10
        t12 = 1.0/cb1
        t13 = sb1*xd
        t14 = cb1*yd - t13
        qd1 = t12*t14  # slider 1 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd1 = t15*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t16 = 1.0/cb2
        t17 = sb2*xd
        t18 = cb2*yd - t17
        qd2 = t16*t18  # slider 2 rate (m/s)
        # Eq. 11
        t19 = t16*t6
        bd2 = t19*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t20 = sphi1*vB_x
        ld1 = cphi1*qd1 - cphi1*vB_y + t20  # strut 1 stretch rate (m/s)
        # Eq. 13
        t21 = cphi1*vB_x - qd1*sphi1 + sphi1*vB_y
        phid1 = t21*t9  # d phi_1/dt (rad/s)
        # Eq. 12
        t22 = sphi2*vB_x
        ld2 = cphi2*qd2 - cphi2*vB_y + t22  # strut 2 stretch rate (m/s)
        # Eq. 13
        t23 = cphi2*vB_x - qd2*sphi2 + sphi2*vB_y
        phid2 = t10*t23  # d phi_2/dt (rad/s)
        # Eq. 12
        t24 = cphi3*vB_y
        ld3 = sphi3*vB_x - t24  # strut 3 stretch rate (m/s)
        # Eq. 13
        t25 = cphi3*vB_x + sphi3*vB_y
        phid3 = t11*t25  # d phi_3/dt (rad/s)
        # Eq. 26
        t26 = (alphad*alphad)
        t27 = t1*t26
        t28 = alphadd*t2
        aB_x = t27 - t28 + xdd  # acceleration of B (m/s^2)
        t29 = -ydd
        t30 = alphadd*t1
        t31 = t2*t26
        aB_y = -t29 - t30 - t31  # acceleration of B (m/s^2)
        # Eq. 29
        t32 = 1.0/(cb1*cb1)
        bdd1 = bd1*t13*t3*t32 + t15*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t33 = sb1*t12
        qdd1 = -bd1*sb1*(t12*yd - t14*t32) - bd1*xd - t29 - t33*xdd  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t34 = 1.0/(cb2*cb2)
        bdd2 = bd2*t17*t34*t6 + t19*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        t35 = sb2*t16
        qdd2 = -bd2*sb2*(t16*yd - t18*t34) - bd2*xd - t29 - t35*xdd  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t36 = cphi1*t9
        t37 = sphi1*t9
        t38 = -vB_y
        phidd1 = aB_x*t36 + aB_y*t37 - phid1*t20*t9 + phid1*t36*(-qd1 - t38) - qdd1*t37 - ld1*t21/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t39 = cphi2*t10
        t40 = sphi2*t10
        phidd2 = aB_x*t39 + aB_y*t40 - phid2*t10*t22 + phid2*t39*(-qd2 - t38) - qdd2*t40 - ld2*t23/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t41 = cphi3*t11
        t42 = sphi3*t11
        t43 = phid3*t11
        phidd3 = aB_x*t41 + aB_y*t42 - sphi3*t43*vB_x + t24*t43 - ld3*t25/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eqs. 32-33
        t44 = g + qdd1
        F_slider1_y = -m11*t44  # inertial force on slider1 (N)
        t45 = g + qdd2
        F_slider2_y = -m12*t45  # inertial force on slider2 (N)
        # Eqs. 34-35
        t46 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t5 + bdd1*t46 + t44)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t44*t46  # inertial moment on link1 about its pivot (N m)
        t47 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t7 + bdd2*t47 + t45)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t45*t47  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t48 = (0.5)*l11
        t49 = (phid1*phid1)
        t50 = cphi1*t49
        t51 = phidd1*sphi1
        F_upper1_y = -m31*(t44 + t48*t50 + t48*t51)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t44*t48  # inertial moment on upper1 about its pivot (N m)
        t52 = (0.5)*l21
        t53 = (phid2*phid2)
        t54 = cphi2*t53
        t55 = phidd2*sphi2
        F_upper2_y = -m32*(t45 + t52*t54 + t52*t55)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t45*t52  # inertial moment on upper2 about its pivot (N m)
        M_upper3 = -I33*phidd3 - 0.5*g*l31*m33*sphi3  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t56 = (0.5)*l12
        t57 = sphi1*t56
        t58 = cphi1*t56
        F_lower1_x = -m41*(aB_x - phidd1*t58 + t49*t57)  # inertial force on lower1 (N)
        t59 = aB_y + g
        F_lower1_y = -m41*(-t50*t56 - t51*t56 + t59)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB_x*t58 - t57*t59)  # inertial moment on lower1 about its pivot (N m)
        t60 = (0.5)*l22
        t61 = sphi2*t60
        t62 = cphi2*t60
        F_lower2_x = -m42*(aB_x - phidd2*t62 + t53*t61)  # inertial force on lower2 (N)
        F_lower2_y = -m42*(-t54*t60 - t55*t60 + t59)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB_x*t62 - t59*t61)  # inertial moment on lower2 about its pivot (N m)
        t63 = (0.5)*l32
        t64 = (phid3*phid3)*t63
        t65 = phidd3*t63
        F_lower3_x = -m43*(aB_x - cphi3*t65 + sphi3*t64)  # inertial force on lower3 (N)
        F_lower3_y = -m43*(-cphi3*t64 - sphi3*t65 + t59)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB_x*cphi3*t63 - sphi3*t59*t63)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        F_platform_x = -mN*((0.5)*t27 - 0.5*t28 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(g - t29 - 0.5*t30 - 0.5*t31)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-0.5*t1*(g + ydd) - 0.5*t2*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t66 = t9*(cphi1 + sphi1*t33)
        t67 = t10*(cphi2 + sphi2*t35)
        Q_x = F_link1_y*sb1*t12 + F_link2_y*sb2*t16 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t12 + F_slider2_y*sb2*t16 + F_upper1_y*sb1*t12 + F_upper2_y*sb2*t16 - M_link1*t15 - M_link2*t19 - M_lower1*t66 - M_lower2*t67 - M_lower3*t41 - M_upper1*t66 - M_upper2*t67 - M_upper3*t41  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y - F_upper2_y - M_lower3*t42 - M_upper3*t42  # generalized force on y (N)
        t68 = l0*t9*(ca*cphi1 + sa*sphi1)
        t69 = l0*t10*(ca*cphi2 + sa*sphi2)
        t70 = l0*t11*(ca*cphi3 + sa*sphi3)
        Q_alpha = F_lower1_x*t2 + F_lower1_y*t1 + F_lower2_x*t2 + F_lower2_y*t1 + F_lower3_x*t2 + F_lower3_y*t1 + M_lower1*t68 + M_lower2*t69 + M_lower3*t70 - M_platform + M_upper1*t68 + M_upper2*t69 + M_upper3*t70  # generalized force on alpha (N m)
        # outputs
        out_Q[i].f0 = Q_x + 0.0
        out_Q[i].f1 = Q_y + 0.0
        out_Q[i].f2 = Q_alpha + 0.0
        # the pose checks (v - v is 0.0 for a finite v, NaN for NaN, +-inf)
        nonfinite = (x - x) + (y - y) + (alpha - alpha) + (xd - xd) + (yd - yd) + (alphad - alphad) + (xdd - xdd) + (ydd - ydd) + (alphadd - alphadd)  # 0.0 where every input is finite
        result = (Q_x - Q_x) + (Q_y - Q_y) + (Q_alpha - Q_alpha)  # 0.0 where every output is finite
        code = _pose_reason(x, alpha, q1, q2, l1, l2, l3, cb1, cb2, nonfinite, lim)  # the first pose check failed, 0 for none
        code = _result_reason(code, result, 0.0, lim)  # -1 where the outputs are to be confirmed
        out_code[i] = code


@njit(parallel=True, cache=True, error_model="numpy")
def mass_matrix(p, theta, out_M):
    """Mass matrix M(p) (3x3, row-major flat; kg, kg m, kg m^2): the pddot-linear part of Q (Eqs. 1-43 with pdot = 0, g = 0).

    Operations per sample of the emitted expressions: 159 additions, 258 multiplications, 7 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_M : (9, N) float64, written: M row-major
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    l11 = theta[6]
    l21 = theta[7]
    l12 = theta[9]
    l22 = theta[10]
    l32 = theta[11]
    I21 = theta[12]
    I22 = theta[13]
    I31 = theta[14]
    I32 = theta[15]
    I33 = theta[16]
    I41 = theta[17]
    I42 = theta[18]
    I43 = theta[19]
    IN = theta[20]
    m11 = theta[21]
    m12 = theta[22]
    m21 = theta[23]
    m22 = theta[24]
    m31 = theta[25]
    m32 = theta[26]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    mN = theta[31]
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = -x
        t1 = l0*sa
        B_x = -t0 - t1  # position of B (m)
        t2 = ca*l0
        B_y = t2 + y  # position of B (m)
        # Eq. 2
        t3 = 1.0/L1
        t4 = (0.5)*d
        sb1 = t3*(t4 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t5 = 1.0/L2
        sb2 = t5*(-t0 - t4)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t4  # E_1 - B (m)
        t6 = -B_y + h
        BE1_y = q1 + t6  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t7 = 1.0/l1
        sphi1 = -BE1_x*t7  # sin(phi_1)
        cphi1 = BE1_y*t7  # cos(phi_1)
        BE2_x = -B_x + t4  # E_2 - B (m)
        BE2_y = q2 + t6  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t8 = 1.0/l2
        sphi2 = -BE2_x*t8  # sin(phi_2)
        cphi2 = BE2_y*t8  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t9 = 1.0/l3
        sphi3 = -BE3_x*t9  # sin(phi_3)
        cphi3 = BE3_y*t9  # cos(phi_3)
        # Eq. 29
        t10 = 1.0/cb1
        t11 = t10*t3
        bdd1_m0 = t11  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t12 = sb1*t10
        qdd1_m0 = -t12  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t13 = 1.0/cb2
        t14 = t13*t5
        bdd2_m0 = t14  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t15 = sb2*t13
        qdd2_m0 = -t15  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t16 = cphi1*t7
        t17 = sphi1*t7
        phidd1_m0 = -qdd1_m0*t17 + t16  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t18 = cphi2*t8
        t19 = sphi2*t8
        phidd2_m0 = -qdd2_m0*t19 + t18  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t20 = cphi3*t9
        phidd3_m0 = t20  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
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
        F_upper1_y_m0 = -m31*(qdd1_m0 + t25*t26)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t27 = (0.5)*m31*t26
        M_upper1_m0 = -I31*phidd1_m0 - qdd1_m0*t27  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t28 = (0.5)*phidd2_m0
        t29 = l21*sphi2
        F_upper2_y_m0 = -m32*(qdd2_m0 + t28*t29)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = (0.5)*m32*t29
        M_upper2_m0 = -I32*phidd2_m0 - qdd2_m0*t30  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_upper3_m0 = -I33*phidd3_m0  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t31 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t25*t31 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t32 = l12*sphi1
        F_lower1_y_m0 = m41*t25*t32  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t28*t33 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t34 = l22*sphi2
        F_lower2_y_m0 = m42*t28*t34  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = (0.5)*l32
        t36 = cphi3*t35
        F_lower3_x_m0 = -m43*(-phidd3_m0*t36 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t37 = sphi3*t35
        F_lower3_y_m0 = m43*phidd3_m0*t37  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t38 = -mN
        F_platform_x_m0 = t38  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = (0.5)*mN
        t40 = t2*t39
        M_platform_m0 = t40  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t41 = t7*(cphi1 + sphi1*t12)
        t42 = t8*(cphi2 + sphi2*t15)
        Q_x_m0 = F_link1_y_m0*sb1*t10 + F_link2_y_m0*sb2*t13 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t10 + F_slider2_y_m0*sb2*t13 + F_upper1_y_m0*sb1*t10 + F_upper2_y_m0*sb2*t13 - M_link1_m0*t11 - M_link2_m0*t14 - M_lower1_m0*t41 - M_lower2_m0*t42 - M_lower3_m0*t20 - M_upper1_m0*t41 - M_upper2_m0*t42 - M_upper3_m0*t20  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t43 = sphi3*t9
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0 - F_upper2_y_m0 - M_lower3_m0*t43 - M_upper3_m0*t43  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t44 = l0*t7*(ca*cphi1 + sa*sphi1)
        t45 = l0*t8*(ca*cphi2 + sa*sphi2)
        t46 = l0*t9*(ca*cphi3 + sa*sphi3)
        Q_alpha_m0 = F_lower1_x_m0*t2 + F_lower1_y_m0*t1 + F_lower2_x_m0*t2 + F_lower2_y_m0*t1 + F_lower3_x_m0*t2 + F_lower3_y_m0*t1 + M_lower1_m0*t44 + M_lower2_m0*t45 + M_lower3_m0*t46 - M_platform_m0 + M_upper1_m0*t44 + M_upper2_m0*t45 + M_upper3_m0*t46  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd3_m1 = t43  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t22  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t24  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        F_upper1_y_m1 = -m31  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -t27  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_upper2_y_m1 = -m32  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -t30  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_y_m1 = -m41  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = (0.5)*m41*t32  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = (0.5)*m42*t34  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = m43*phidd3_m1*t36  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-phidd3_m1*t37 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t38  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t47 = t1*t39
        M_platform_m1 = t47  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t10 + F_link2_y_m1*sb2*t13 - F_lower3_x_m1 + F_slider1_y_m1*sb1*t10 + F_slider2_y_m1*sb2*t13 + F_upper1_y_m1*sb1*t10 + F_upper2_y_m1*sb2*t13 - M_link1_m1*t11 - M_link2_m1*t14 - M_lower1_m1*t41 - M_lower2_m1*t42 - M_lower3_m1*t20 - M_upper1_m1*t41 - M_upper2_m1*t42 - M_upper3_m1*t20  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1 - F_upper2_y_m1 - M_lower3_m1*t43 - M_upper3_m1*t43  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_y_m1*t1 + F_lower2_y_m1*t1 + F_lower3_x_m1*t2 + F_lower3_y_m1*t1 + M_lower1_m1*t44 + M_lower2_m1*t45 + M_lower3_m1*t46 - M_platform_m1 + M_upper1_m1*t44 + M_upper2_m1*t45 + M_upper3_m1*t46  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB_x_m2 = -t2  # acceleration of B (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB_y_m2 = -t1  # acceleration of B (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB_x_m2*t16 + aB_y_m2*t17  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB_x_m2*t18 + aB_y_m2*t19  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB_x_m2*t20 + aB_y_m2*t43  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        F_upper1_y_m2 = -phidd1_m2*t27  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_upper2_y_m2 = -phidd2_m2*t30  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        t48 = (0.5)*phidd1_m2
        F_lower1_x_m2 = -m41*(aB_x_m2 - t31*t48)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB_y_m2 - t32*t48)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t49 = (0.5)*aB_x_m2
        t50 = (0.5)*aB_y_m2
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-t31*t49 - t32*t50)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t51 = (0.5)*phidd2_m2
        F_lower2_x_m2 = -m42*(aB_x_m2 - t33*t51)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB_y_m2 - t34*t51)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-t33*t49 - t34*t50)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB_x_m2 - phidd3_m2*t36)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB_y_m2 - phidd3_m2*t37)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-aB_x_m2*t36 - aB_y_m2*t37)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t40  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t47  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_platform_x_m2 + F_upper1_y_m2*sb1*t10 + F_upper2_y_m2*sb2*t13 - M_lower1_m2*t41 - M_lower2_m2*t42 - M_lower3_m2*t20 - M_upper1_m2*t41 - M_upper2_m2*t42 - M_upper3_m2*t20  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_platform_y_m2 - F_upper1_y_m2 - F_upper2_y_m2 - M_lower3_m2*t43 - M_upper3_m2*t43  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t2 + F_lower1_y_m2*t1 + F_lower2_x_m2*t2 + F_lower2_y_m2*t1 + F_lower3_x_m2*t2 + F_lower3_y_m2*t1 + M_lower1_m2*t44 + M_lower2_m2*t45 + M_lower3_m2*t46 - M_platform_m2 + M_upper1_m2*t44 + M_upper2_m2*t45 + M_upper3_m2*t46  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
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

    Operations per sample of the emitted expressions: 125 additions, 247 multiplications, 12 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_C : (3, N) float64, written: C
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    l11 = theta[6]
    l21 = theta[7]
    l12 = theta[9]
    l22 = theta[10]
    l32 = theta[11]
    I21 = theta[12]
    I22 = theta[13]
    I31 = theta[14]
    I32 = theta[15]
    I33 = theta[16]
    I41 = theta[17]
    I42 = theta[18]
    I43 = theta[19]
    m11 = theta[21]
    m12 = theta[22]
    m21 = theta[23]
    m22 = theta[24]
    m31 = theta[25]
    m32 = theta[26]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    mN = theta[31]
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
        t0 = -x
        t1 = l0*sa
        B_x = -t0 - t1  # position of B (m)
        t2 = ca*l0
        B_y = t2 + y  # position of B (m)
        # Eq. 2
        t3 = 1.0/L1
        t4 = (0.5)*d
        sb1 = t3*(t4 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t5 = L1*cb1
        q1 = t5 + y  # slider 1 position (m)
        # Eq. 2
        t6 = 1.0/L2
        sb2 = t6*(-t0 - t4)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t7 = L2*cb2
        q2 = t7 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t4  # E_1 - B (m)
        t8 = -B_y + h
        BE1_y = q1 + t8  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B_x + t4  # E_2 - B (m)
        BE2_y = q2 + t8  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t11 = 1.0/l3
        sphi3 = -BE3_x*t11  # sin(phi_3)
        cphi3 = BE3_y*t11  # cos(phi_3)
        # Eq. 9
        vB_x = -alphad*t2 + xd  # velocity of B (m/s)
        vB_y = -alphad*t1 + yd  # velocity of B (m/s)
        # Eq. 10
        t12 = 1.0/cb1
        t13 = sb1*xd
        t14 = cb1*yd - t13
        qd1 = t12*t14  # slider 1 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd1 = t15*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t16 = 1.0/cb2
        t17 = sb2*xd
        t18 = cb2*yd - t17
        qd2 = t16*t18  # slider 2 rate (m/s)
        # Eq. 11
        t19 = t16*t6
        bd2 = t19*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t20 = sphi1*vB_x
        ld1 = cphi1*qd1 - cphi1*vB_y + t20  # strut 1 stretch rate (m/s)
        # Eq. 13
        t21 = cphi1*vB_x - qd1*sphi1 + sphi1*vB_y
        phid1 = t21*t9  # d phi_1/dt (rad/s)
        # Eq. 12
        t22 = sphi2*vB_x
        ld2 = cphi2*qd2 - cphi2*vB_y + t22  # strut 2 stretch rate (m/s)
        # Eq. 13
        t23 = cphi2*vB_x - qd2*sphi2 + sphi2*vB_y
        phid2 = t10*t23  # d phi_2/dt (rad/s)
        # Eq. 12
        t24 = cphi3*vB_y
        ld3 = sphi3*vB_x - t24  # strut 3 stretch rate (m/s)
        # Eq. 13
        t25 = cphi3*vB_x + sphi3*vB_y
        phid3 = t11*t25  # d phi_3/dt (rad/s)
        # Eq. 26
        t26 = (alphad*alphad)
        t27 = t1*t26
        aB_x_c = t27  # acceleration of B (m/s^2), at pddot = 0, g = 0
        t28 = t2*t26
        aB_y_c = -t28  # acceleration of B (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t29 = 1.0/(cb1*cb1)
        bdd1_c = bd1*t13*t29*t3  # d2 beta_1/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd1_c = -bd1*sb1*(t12*yd - t14*t29) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 29
        t30 = 1.0/(cb2*cb2)
        bdd2_c = bd2*t17*t30*t6  # d2 beta_2/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eq. 27
        qdd2_c = -bd2*sb2*(t16*yd - t18*t30) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0, g = 0
        # Eq. 30
        t31 = cphi1*t9
        t32 = sphi1*t9
        t33 = -vB_y
        phidd1_c = aB_x_c*t31 + aB_y_c*t32 - phid1*t20*t9 + phid1*t31*(-qd1 - t33) - qdd1_c*t32 - ld1*t21/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0, g = 0
        t34 = cphi2*t10
        t35 = sphi2*t10
        phidd2_c = aB_x_c*t34 + aB_y_c*t35 - phid2*t10*t22 + phid2*t34*(-qd2 - t33) - qdd2_c*t35 - ld2*t23/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0, g = 0
        t36 = cphi3*t11
        t37 = sphi3*t11
        t38 = phid3*t11
        phidd3_c = aB_x_c*t36 + aB_y_c*t37 - sphi3*t38*vB_x + t24*t38 - ld3*t25/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0, g = 0
        # Eqs. 32-33
        F_slider1_y_c = -m11*qdd1_c  # inertial force on slider1 (N), at pddot = 0, g = 0
        F_slider2_y_c = -m12*qdd2_c  # inertial force on slider2 (N), at pddot = 0, g = 0
        # Eqs. 34-35
        t39 = (0.5)*L1*sb1
        F_link1_y_c = -m21*((0.5)*(bd1*bd1)*t5 + bdd1_c*t39 + qdd1_c)  # inertial force on link1 (N), at pddot = 0, g = 0
        M_link1_c = -I21*bdd1_c - m21*qdd1_c*t39  # inertial moment on link1 about its pivot (N m), at pddot = 0, g = 0
        t40 = (0.5)*L2*sb2
        F_link2_y_c = -m22*((0.5)*(bd2*bd2)*t7 + bdd2_c*t40 + qdd2_c)  # inertial force on link2 (N), at pddot = 0, g = 0
        M_link2_c = -I22*bdd2_c - m22*qdd2_c*t40  # inertial moment on link2 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 36-37
        t41 = (0.5)*l11
        t42 = (phid1*phid1)
        t43 = cphi1*t42
        t44 = phidd1_c*sphi1
        F_upper1_y_c = -m31*(qdd1_c + t41*t43 + t41*t44)  # inertial force on upper1 (N), at pddot = 0, g = 0
        M_upper1_c = -I31*phidd1_c - m31*qdd1_c*sphi1*t41  # inertial moment on upper1 about its pivot (N m), at pddot = 0, g = 0
        t45 = (0.5)*l21
        t46 = (phid2*phid2)
        t47 = cphi2*t46
        t48 = phidd2_c*sphi2
        F_upper2_y_c = -m32*(qdd2_c + t45*t47 + t45*t48)  # inertial force on upper2 (N), at pddot = 0, g = 0
        M_upper2_c = -I32*phidd2_c - m32*qdd2_c*sphi2*t45  # inertial moment on upper2 about its pivot (N m), at pddot = 0, g = 0
        M_upper3_c = -I33*phidd3_c  # inertial moment on upper3 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 38-39
        t49 = (0.5)*l12
        t50 = sphi1*t49
        t51 = cphi1*t49
        F_lower1_x_c = -m41*(aB_x_c - phidd1_c*t51 + t42*t50)  # inertial force on lower1 (N), at pddot = 0, g = 0
        t52 = -aB_y_c
        F_lower1_y_c = -m41*(-t43*t49 - t44*t49 - t52)  # inertial force on lower1 (N), at pddot = 0, g = 0
        M_lower1_c = -I41*phidd1_c - m41*(-aB_x_c*t51 - aB_y_c*t50)  # inertial moment on lower1 about its pivot (N m), at pddot = 0, g = 0
        t53 = (0.5)*l22
        t54 = sphi2*t53
        t55 = cphi2*t53
        F_lower2_x_c = -m42*(aB_x_c - phidd2_c*t55 + t46*t54)  # inertial force on lower2 (N), at pddot = 0, g = 0
        F_lower2_y_c = -m42*(-t47*t53 - t48*t53 - t52)  # inertial force on lower2 (N), at pddot = 0, g = 0
        M_lower2_c = -I42*phidd2_c - m42*(-aB_x_c*t55 - aB_y_c*t54)  # inertial moment on lower2 about its pivot (N m), at pddot = 0, g = 0
        t56 = (0.5)*l32
        t57 = (phid3*phid3)*t56
        t58 = phidd3_c*t56
        F_lower3_x_c = -m43*(aB_x_c - cphi3*t58 + sphi3*t57)  # inertial force on lower3 (N), at pddot = 0, g = 0
        F_lower3_y_c = -m43*(-cphi3*t57 - sphi3*t58 - t52)  # inertial force on lower3 (N), at pddot = 0, g = 0
        M_lower3_c = -I43*phidd3_c - m43*(-aB_x_c*cphi3*t56 - aB_y_c*sphi3*t56)  # inertial moment on lower3 about its pivot (N m), at pddot = 0, g = 0
        # Eqs. 40-41
        t59 = (0.5)*mN
        F_platform_x_c = -t27*t59  # inertial force on platform (N), at pddot = 0, g = 0
        F_platform_y_c = t28*t59  # inertial force on platform (N), at pddot = 0, g = 0
        # Eq. 43
        t60 = t9*(cphi1 + sb1*sphi1*t12)
        t61 = t10*(cphi2 + sb2*sphi2*t16)
        Q_x_c = F_link1_y_c*sb1*t12 + F_link2_y_c*sb2*t16 - F_lower1_x_c - F_lower2_x_c - F_lower3_x_c - F_platform_x_c + F_slider1_y_c*sb1*t12 + F_slider2_y_c*sb2*t16 + F_upper1_y_c*sb1*t12 + F_upper2_y_c*sb2*t16 - M_link1_c*t15 - M_link2_c*t19 - M_lower1_c*t60 - M_lower2_c*t61 - M_lower3_c*t36 - M_upper1_c*t60 - M_upper2_c*t61 - M_upper3_c*t36  # generalized force on x (N), at pddot = 0, g = 0
        Q_y_c = -F_link1_y_c - F_link2_y_c - F_lower1_y_c - F_lower2_y_c - F_lower3_y_c - F_platform_y_c - F_slider1_y_c - F_slider2_y_c - F_upper1_y_c - F_upper2_y_c - M_lower3_c*t37 - M_upper3_c*t37  # generalized force on y (N), at pddot = 0, g = 0
        t62 = l0*t9*(ca*cphi1 + sa*sphi1)
        t63 = l0*t10*(ca*cphi2 + sa*sphi2)
        t64 = l0*t11*(ca*cphi3 + sa*sphi3)
        Q_alpha_c = F_lower1_x_c*t2 + F_lower1_y_c*t1 + F_lower2_x_c*t2 + F_lower2_y_c*t1 + F_lower3_x_c*t2 + F_lower3_y_c*t1 + M_lower1_c*t62 + M_lower2_c*t63 + M_lower3_c*t64 + M_upper1_c*t62 + M_upper2_c*t63 + M_upper3_c*t64  # generalized force on alpha (N m), at pddot = 0, g = 0
        # outputs
        out_C[0, i] = Q_x_c
        out_C[1, i] = Q_y_c
        out_C[2, i] = Q_alpha_c


@njit(parallel=True, cache=True, error_model="numpy")
def gravity_forces(p, theta, out_G):
    """Gravity forces G(p) (N, N, N m): Q with pdot = pddot = 0 (Eqs. 1-43).

    Operations per sample of the emitted expressions: 55 additions, 108 multiplications, 7 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_G : (3, N) float64, written: G
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    l11 = theta[6]
    l21 = theta[7]
    l31 = theta[8]
    l12 = theta[9]
    l22 = theta[10]
    l32 = theta[11]
    m11 = theta[21]
    m12 = theta[22]
    m21 = theta[23]
    m22 = theta[24]
    m31 = theta[25]
    m32 = theta[26]
    m33 = theta[27]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    mN = theta[31]
    g = theta[35]
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = -x
        t1 = l0*sa
        B_x = -t0 - t1  # position of B (m)
        B_y = ca*l0 + y  # position of B (m)
        # Eq. 2
        t2 = 1.0/L1
        t3 = (0.5)*d
        sb1 = t2*(t3 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t4 = 1.0/L2
        sb2 = t4*(-t0 - t3)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t3  # E_1 - B (m)
        t5 = -B_y + h
        BE1_y = q1 + t5  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t6 = 1.0/l1
        sphi1 = -BE1_x*t6  # sin(phi_1)
        cphi1 = BE1_y*t6  # cos(phi_1)
        BE2_x = -B_x + t3  # E_2 - B (m)
        BE2_y = q2 + t5  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t7 = 1.0/l2
        sphi2 = -BE2_x*t7  # sin(phi_2)
        cphi2 = BE2_y*t7  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t8 = 1.0/l3
        sphi3 = -BE3_x*t8  # sin(phi_3)
        cphi3 = BE3_y*t8  # cos(phi_3)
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
        t15 = (0.5)*sphi3
        M_upper3_g = -g*l31*m33*t15  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 38-39
        t16 = g*m41
        F_lower1_y_g = -t16  # inertial force on lower1 (N), at pdot = 0, pddot = 0
        M_lower1_g = l12*t12*t16  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = 0
        t17 = g*m42
        F_lower2_y_g = -t17  # inertial force on lower2 (N), at pdot = 0, pddot = 0
        M_lower2_g = l22*t14*t17  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = 0
        t18 = g*m43
        F_lower3_y_g = -t18  # inertial force on lower3 (N), at pdot = 0, pddot = 0
        M_lower3_g = l32*t15*t18  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = 0
        # Eqs. 40-41
        t19 = g*mN
        F_platform_y_g = -t19  # inertial force on platform (N), at pdot = 0, pddot = 0
        M_platform_g = (0.5)*t1*t19  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = 0
        # Eq. 43
        t20 = 1.0/cb1
        t21 = 1.0/cb2
        t22 = t6*(cphi1 + sb1*sphi1*t20)
        t23 = t7*(cphi2 + sb2*sphi2*t21)
        t24 = cphi3*t8
        Q_x_g = F_link1_y_g*sb1*t20 + F_link2_y_g*sb2*t21 + F_slider1_y_g*sb1*t20 + F_slider2_y_g*sb2*t21 + F_upper1_y_g*sb1*t20 + F_upper2_y_g*sb2*t21 - M_link1_g*t2*t20 - M_link2_g*t21*t4 - M_lower1_g*t22 - M_lower2_g*t23 - M_lower3_g*t24 - M_upper1_g*t22 - M_upper2_g*t23 - M_upper3_g*t24  # generalized force on x (N), at pdot = 0, pddot = 0
        t25 = sphi3*t8
        Q_y_g = -F_link1_y_g - F_link2_y_g - F_lower1_y_g - F_lower2_y_g - F_lower3_y_g - F_platform_y_g - F_slider1_y_g - F_slider2_y_g - F_upper1_y_g - F_upper2_y_g - M_lower3_g*t25 - M_upper3_g*t25  # generalized force on y (N), at pdot = 0, pddot = 0
        t26 = l0*t6*(ca*cphi1 + sa*sphi1)
        t27 = l0*t7*(ca*cphi2 + sa*sphi2)
        t28 = l0*t8*(ca*cphi3 + sa*sphi3)
        Q_alpha_g = F_lower1_y_g*t1 + F_lower2_y_g*t1 + F_lower3_y_g*t1 + M_lower1_g*t26 + M_lower2_g*t27 + M_lower3_g*t28 - M_platform_g + M_upper1_g*t26 + M_upper2_g*t27 + M_upper3_g*t28  # generalized force on alpha (N m), at pdot = 0, pddot = 0
        # outputs
        out_G[0, i] = Q_x_g
        out_G[1, i] = Q_y_g
        out_G[2, i] = Q_alpha_g
