"""The full per-sample chain in one pass.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49 and the minimum-norm force distribution.

Template: derive/codegen/backends/numba/kernel_module.py
Template: derive/codegen/backends/numba/family_pose_checks.py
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


#: Reason codes (those of ``pkmflex.engine.poses.REASONS``).
_NONFINITE, _ALPHA_RANGE, _UNREACHABLE, _ZERO_STRUT, _OFF_COLUMN, _BAD_RESULT, _TELESCOPIC = (
    1, 2, 3, 4, 5, 7, 8,
)  # fmt: skip


@njit(cache=True, error_model="numpy")
def pose_codes(P, q, cos_beta, lim, code):
    """Reason codes of the pose checks over a chunk of columns, in place.

    Parameters
    ----------
    P : (3, m) poses; q : (2 + n, m) joint coordinates q1, q2, l1, ..., ln (m);
    cos_beta : (2, m)
    lim : float64, the limits of ``machine.POSE_LIMITS`` (n struts)
    code : (m,) int8, 0 where no earlier check failed; written
    """
    n = q.shape[0] - 2
    top = lim[4]
    for j in range(P.shape[1]):
        x, alpha, q1, q2 = P[0, j], P[2, j], q[0, j], q[1, j]
        reach = (x > lim[0]) & (x < lim[1]) & (cos_beta[0, j] > 0.0)
        reach &= cos_beta[1, j] > 0.0
        finite, length, tele = True, True, True
        for k in range(n):
            length_k = q[2 + k, j]
            finite &= length_k < np.inf
            length &= length_k > lim[3]
            tele &= (length_k >= lim[6 + k]) & (length_k <= lim[6 + n + k])
        column = (lim[5] == 0.0) | ((q1 >= 0.0) & (q1 <= top) & (q2 >= 0.0) & (q2 <= top))
        # the first failing check gives the reason
        r = _TELESCOPIC if not tele else 0
        r = _OFF_COLUMN if not column else r
        r = _ZERO_STRUT if not length else r
        r = _BAD_RESULT if not finite else r
        r = _UNREACHABLE if not reach else r
        r = _ALPHA_RANGE if not (abs(alpha) <= lim[2]) else r
        code[j] = code[j] if code[j] != 0 else r


@njit(parallel=True, cache=True, error_model="numpy")
def full_chain(p, pd, pdd, fext, theta, w, out_tau, out_d_alpha, out_cond):
    """Inverse kinematics, Jacobian, generalized force Q, minimum-norm actuator forces tau (N) and angular deformation d_alpha (rad) in one pass, plus the Frobenius condition number of J_a^T J_a (>= cond2(J_a)^2).

    Operations per sample of the emitted expressions: 432 additions, 674 multiplications, 15 divisions, 9 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (7,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_tau : (7, N) float64, written: tau1..tau7 (N), 0 for inactive actuators
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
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
    E0 = theta[14]
    SA = theta[15]
    k = theta[16]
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
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    w6 = w[5]
    w7 = w[6]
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
        Fx = fext[0, i]
        Fy = fext[1, i]
        Mz = fext[2, i]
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
        rB3_x = b3x*ca - b3y*sa  # R b_3: B_3 - A in the base frame (m)
        rB3_y = b3x*sa + b3y*ca  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        rB4_x = b4x*ca - b4y*sa  # R b_4: B_4 - A in the base frame (m)
        rB4_y = b4x*sa + b4y*ca  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
        rB5_x = b5x*ca - b5y*sa  # R b_5: B_5 - A in the base frame (m)
        rB5_y = b5x*sa + b5y*ca  # R b_5: B_5 - A in the base frame (m)
        B5_x = rB5_x + x  # position of strut 5's platform joint B_5 (m)
        B5_y = rB5_y + y  # position of strut 5's platform joint B_5 (m)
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
        E3_x = a3x - on31*t1 + on32*t1  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t1 + on42*t1  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t1 + on52*t1  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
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
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t7 = 1.0/l3
        sphi3 = -BE3_x*t7  # sin(phi_3)
        cphi3 = BE3_y*t7  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t8 = 1.0/l4
        sphi4 = -BE4_x*t8  # sin(phi_4)
        cphi4 = BE4_y*t8  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t9 = 1.0/l5
        sphi5 = -BE5_x*t9  # sin(phi_5)
        cphi5 = BE5_y*t9  # cos(phi_5)
        # Eq. 9
        t10 = -xd
        vB1_x = -alphad*rB1_y - t10  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t10  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t10  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*rB4_y - t10  # velocity of B4 (m/s)
        vB4_y = alphad*rB4_x + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*rB5_y - t10  # velocity of B5 (m/s)
        vB5_y = alphad*rB5_x + yd  # velocity of B5 (m/s)
        # Eq. 10
        t11 = 1.0/cb1
        t12 = sb1*xd
        t13 = cb1*yd - t12
        qd1 = t11*t13  # slider 1 rate (m/s)
        # Eq. 11
        t14 = t0*t11
        bd1 = t14*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t15 = 1.0/cb2
        t16 = sb2*xd
        t17 = cb2*yd - t16
        qd2 = t15*t17  # slider 2 rate (m/s)
        # Eq. 11
        t18 = t15*t3
        bd2 = t18*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        phid2 = t6*(cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y)  # d phi_2/dt (rad/s)
        # Eq. 12
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + sphi3*vB3_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        phid3 = t7*(cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y)  # d phi_3/dt (rad/s)
        # Eq. 12
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + sphi4*vB4_x  # strut 4 stretch rate (m/s)
        # Eq. 13
        phid4 = t8*(cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y)  # d phi_4/dt (rad/s)
        # Eq. 12
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + sphi5*vB5_x  # strut 5 stretch rate (m/s)
        # Eq. 13
        phid5 = t9*(cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y)  # d phi_5/dt (rad/s)
        # Eq. 15
        t19 = sb1*t11
        J_q1_x = -t19  # dq1/dx (m/m)
        t20 = sb2*t15
        J_q2_x = -t20  # dq2/dx (m/m)
        t21 = on11*t19 + on12*t20
        J_l1_x = -cphi1*t21 + sphi1  # dl1/dx (m/m)
        t22 = on11 + on12
        t23 = t22 - 1.0
        J_l1_y = cphi1*t23  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        t24 = on21*t19 + on22*t20
        J_l2_x = -cphi2*t24 + sphi2  # dl2/dx (m/m)
        t25 = on21 + on22
        t26 = t25 - 1.0
        J_l2_y = cphi2*t26  # dl2/dy (m/m)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        t27 = on31*t19 + on32*t20
        J_l3_x = -cphi3*t27 + sphi3  # dl3/dx (m/m)
        t28 = on31 + on32
        t29 = t28 - 1.0
        J_l3_y = cphi3*t29  # dl3/dy (m/m)
        J_l3_a = -cphi3*rB3_x - rB3_y*sphi3  # dl3/dalpha (m/rad)
        t30 = on41*t19 + on42*t20
        J_l4_x = -cphi4*t30 + sphi4  # dl4/dx (m/m)
        t31 = on41 + on42
        t32 = t31 - 1.0
        J_l4_y = cphi4*t32  # dl4/dy (m/m)
        J_l4_a = -cphi4*rB4_x - rB4_y*sphi4  # dl4/dalpha (m/rad)
        t33 = on51*t19 + on52*t20
        J_l5_x = -cphi5*t33 + sphi5  # dl5/dx (m/m)
        t34 = on51 + on52
        t35 = t34 - 1.0
        J_l5_y = cphi5*t35  # dl5/dy (m/m)
        J_l5_a = -cphi5*rB5_x - rB5_y*sphi5  # dl5/dalpha (m/rad)
        # Eq. 26
        t36 = -xdd
        t37 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t37 - t36  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t37 + ydd  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*rB2_y - rB2_x*t37 - t36  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*rB2_x - rB2_y*t37 + ydd  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*rB3_y - rB3_x*t37 - t36  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*rB3_x - rB3_y*t37 + ydd  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*rB4_y - rB4_x*t37 - t36  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*rB4_x - rB4_y*t37 + ydd  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*rB5_y - rB5_x*t37 - t36  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*rB5_x - rB5_y*t37 + ydd  # acceleration of B5 (m/s^2)
        # Eq. 29
        t38 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t12*t38 + t14*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t39 = -ydd
        qdd1 = -bd1*sb1*(t11*yd - t13*t38) - bd1*xd - t19*xdd - t39  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t40 = 1.0/(cb2*cb2)
        bdd2 = bd2*t16*t3*t40 + t18*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t15*yd - t17*t40) - bd2*xd - t20*xdd - t39  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        aE2_y = on21*qdd1 + on22*qdd2  # acceleration of E_2 (m/s^2)
        aE3_y = on31*qdd1 + on32*qdd2  # acceleration of E_3 (m/s^2)
        aE4_y = on41*qdd1 + on42*qdd2  # acceleration of E_4 (m/s^2)
        aE5_y = on51*qdd1 + on52*qdd2  # acceleration of E_5 (m/s^2)
        # Eq. 30
        t41 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t41)  # d2 phi_1/dt2 (rad/s^2)
        t42 = aB2_x*cphi2
        phidd2 = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y - aE2_y) + t42)  # d2 phi_2/dt2 (rad/s^2)
        t43 = aB3_x*cphi3
        phidd3 = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y - aE3_y) + t43)  # d2 phi_3/dt2 (rad/s^2)
        t44 = aB4_x*cphi4
        phidd4 = t8*(-2.0*ld4*phid4 + sphi4*(aB4_y - aE4_y) + t44)  # d2 phi_4/dt2 (rad/s^2)
        t45 = aB5_x*cphi5
        phidd5 = t9*(-2.0*ld5*phid5 + sphi5*(aB5_y - aE5_y) + t45)  # d2 phi_5/dt2 (rad/s^2)
        # Eqs. 32-33
        t46 = g + qdd1
        F_slider1_y = -m11*t46  # inertial force on slider1 (N)
        t47 = g + qdd2
        F_slider2_y = -m12*t47  # inertial force on slider2 (N)
        # Eqs. 34-35
        t48 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t48 + t46)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t46*t48  # inertial moment on link1 about its pivot (N m)
        t49 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t49 + t47)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t47*t49  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t50 = (0.5)*(phid1*phid1)
        t51 = l11*t50
        t52 = (0.5)*l11
        t53 = phidd1*sphi1
        t54 = aE1_y + g
        F_upper1_y = -m31*(cphi1*t51 + t52*t53 + t54)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t52*t54  # inertial moment on upper1 about its pivot (N m)
        t55 = (0.5)*(phid2*phid2)
        t56 = l21*t55
        t57 = (0.5)*l21
        t58 = phidd2*sphi2
        t59 = aE2_y + g
        F_upper2_y = -m32*(cphi2*t56 + t57*t58 + t59)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t57*t59  # inertial moment on upper2 about its pivot (N m)
        t60 = (0.5)*(phid3*phid3)
        t61 = l31*t60
        t62 = (0.5)*l31
        t63 = phidd3*sphi3
        t64 = aE3_y + g
        F_upper3_y = -m33*(cphi3*t61 + t62*t63 + t64)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t62*t64  # inertial moment on upper3 about its pivot (N m)
        t65 = (0.5)*(phid4*phid4)
        t66 = l41*t65
        t67 = (0.5)*l41
        t68 = phidd4*sphi4
        t69 = aE4_y + g
        F_upper4_y = -m34*(cphi4*t66 + t67*t68 + t69)  # inertial force on upper4 (N)
        M_upper4 = -I34*phidd4 - m34*sphi4*t67*t69  # inertial moment on upper4 about its pivot (N m)
        t70 = (0.5)*(phid5*phid5)
        t71 = l51*t70
        t72 = (0.5)*l51
        t73 = phidd5*sphi5
        t74 = aE5_y + g
        F_upper5_y = -m35*(cphi5*t71 + t72*t73 + t74)  # inertial force on upper5 (N)
        M_upper5 = -I35*phidd5 - m35*sphi5*t72*t74  # inertial moment on upper5 about its pivot (N m)
        # Eqs. 38-39
        t75 = l12*t50
        t76 = (0.5)*l12
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t76 + sphi1*t75)  # inertial force on lower1 (N)
        t77 = aB1_y + g
        F_lower1_y = -m41*(-cphi1*t75 - t53*t76 + t77)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-sphi1*t76*t77 - t41*t76)  # inertial moment on lower1 about its pivot (N m)
        t78 = l22*t55
        t79 = (0.5)*l22
        F_lower2_x = -m42*(aB2_x - cphi2*phidd2*t79 + sphi2*t78)  # inertial force on lower2 (N)
        t80 = aB2_y + g
        F_lower2_y = -m42*(-cphi2*t78 - t58*t79 + t80)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-sphi2*t79*t80 - t42*t79)  # inertial moment on lower2 about its pivot (N m)
        t81 = l32*t60
        t82 = (0.5)*l32
        F_lower3_x = -m43*(aB3_x - cphi3*phidd3*t82 + sphi3*t81)  # inertial force on lower3 (N)
        t83 = aB3_y + g
        F_lower3_y = -m43*(-cphi3*t81 - t63*t82 + t83)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-sphi3*t82*t83 - t43*t82)  # inertial moment on lower3 about its pivot (N m)
        t84 = l42*t65
        t85 = (0.5)*l42
        F_lower4_x = -m44*(aB4_x - cphi4*phidd4*t85 + sphi4*t84)  # inertial force on lower4 (N)
        t86 = aB4_y + g
        F_lower4_y = -m44*(-cphi4*t84 - t68*t85 + t86)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-sphi4*t85*t86 - t44*t85)  # inertial moment on lower4 about its pivot (N m)
        t87 = l52*t70
        t88 = (0.5)*l52
        F_lower5_x = -m45*(aB5_x - cphi5*phidd5*t88 + sphi5*t87)  # inertial force on lower5 (N)
        t89 = aB5_y + g
        F_lower5_y = -m45*(-cphi5*t87 - t73*t88 + t89)  # inertial force on lower5 (N)
        M_lower5 = -I45*phidd5 - m45*(-sphi5*t88*t89 - t45*t88)  # inertial moment on lower5 about its pivot (N m)
        # Eqs. 40-41
        t90 = (0.5)*l0
        t91 = sa*t90
        t92 = ca*t90
        F_platform_x = -mN*(-alphadd*t92 + t37*t91 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t91 + g - t37*t92 - t39)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t91*(g + ydd) - t92*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t93 = t5*(M_lower1 + M_upper1)
        t94 = t6*(M_lower2 + M_upper2)
        t95 = t7*(M_lower3 + M_upper3)
        t96 = t8*(M_lower4 + M_upper4)
        t97 = t9*(M_lower5 + M_upper5)
        Q_x = F_link1_y*sb1*t11 + F_link2_y*sb2*t15 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_lower5_x - F_platform_x + F_slider1_y*sb1*t11 + F_slider2_y*sb2*t15 + F_upper1_y*t21 + F_upper2_y*t24 + F_upper3_y*t27 + F_upper4_y*t30 + F_upper5_y*t33 - M_link1*t14 - M_link2*t18 - t93*(cphi1 + sphi1*t21) - t94*(cphi2 + sphi2*t24) - t95*(cphi3 + sphi3*t27) - t96*(cphi4 + sphi4*t30) - t97*(cphi5 + sphi5*t33)  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_lower5_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t22 - F_upper2_y*t25 - F_upper3_y*t28 - F_upper4_y*t31 - F_upper5_y*t34 + sphi1*t23*t93 + sphi2*t26*t94 + sphi3*t29*t95 + sphi4*t32*t96 + sphi5*t35*t97  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x + F_lower2_x*rB2_y - F_lower2_y*rB2_x + F_lower3_x*rB3_y - F_lower3_y*rB3_x + F_lower4_x*rB4_y - F_lower4_y*rB4_x + F_lower5_x*rB5_y - F_lower5_y*rB5_x - M_platform - t93*(-cphi1*rB1_y + rB1_x*sphi1) - t94*(-cphi2*rB2_y + rB2_x*sphi2) - t95*(-cphi3*rB3_y + rB3_x*sphi3) - t96*(-cphi4*rB4_y + rB4_x*sphi4) - t97*(-cphi5*rB5_y + rB5_x*sphi5)  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_l3_x*J_l3_x)*w5 + (J_l4_x*J_l4_x)*w6 + (J_l5_x*J_l5_x)*w7 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t98 = J_l1_x*w3
        t99 = J_l2_x*w4
        t100 = J_l3_x*w5
        t101 = J_l4_x*w6
        t102 = J_l5_x*w7
        N01 = J_l1_y*t98 + J_l2_y*t99 + J_l3_y*t100 + J_l4_y*t101 + J_l5_y*t102 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t98 + J_l2_a*t99 + J_l3_a*t100 + J_l4_a*t101 + J_l5_a*t102  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + (J_l2_y*J_l2_y)*w4 + (J_l3_y*J_l3_y)*w5 + (J_l4_y*J_l4_y)*w6 + (J_l5_y*J_l5_y)*w7 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t103 = J_l1_a*w3
        t104 = J_l2_a*w4
        t105 = J_l3_a*w5
        t106 = J_l4_a*w6
        t107 = J_l5_a*w7
        N12 = J_l1_y*t103 + J_l2_y*t104 + J_l3_y*t105 + J_l4_y*t106 + J_l5_y*t107  # J_a^T J_a, entry (1, 2)
        t108 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5 + (J_l4_a*J_l4_a)*w6 + (J_l5_a*J_l5_a)*w7
        N22 = t108  # J_a^T J_a, entry (2, 2)
        t109 = (N12*N12)
        t110 = N11*N22 - t109
        t111 = -N01*N22 + N02*N12
        t112 = N01*N12 - N02*N11
        detN = N00*t110 + N01*t111 + N02*t112  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t110  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t111  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t112  # (J_a^T J_a)^-1, entry (0, 2)
        t113 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t113)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t114 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t114)  # (J_a^T J_a)^-1, entry (2, 2)
        t115 = -Fx + Q_x
        t116 = -Fy + Q_y
        t117 = -Mz + Q_alpha
        lam0 = Ninv00*t115 + Ninv01*t116 + Ninv02*t117  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t115 + Ninv11*t116 + Ninv12*t117  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t115 + Ninv12*t116 + Ninv22*t117  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0 + J_l2_y*lam1)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_x*lam0 + J_l3_y*lam1)  # force of actuator l3 (N)
        tau6 = w6*(J_l4_a*lam2 + J_l4_x*lam0 + J_l4_y*lam1)  # force of actuator l4 (N)
        tau7 = w7*(J_l5_a*lam2 + J_l5_x*lam0 + J_l5_y*lam1)  # force of actuator l5 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t109 + 2.0*t113 + 2.0*t114)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 45
        t118 = cphi1*g
        fs_upper1 = m31*(-aE1_y*cphi1 - t118 - t51)  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(aB1_x*sphi1 - aB1_y*cphi1 - t118 + t75)  # m41 s_1.(g - a_l) (N)
        t119 = 1.0/(E0*SA)
        u1 = t119*((0.5)*fs_lower1*l12 - fs_upper1*t52 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t120 = 1.0/k
        uJ1 = t120*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 45
        t121 = cphi2*g
        fs_upper2 = m32*(-aE2_y*cphi2 - t121 - t56)  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(aB2_x*sphi2 - aB2_y*cphi2 - t121 + t78)  # m42 s_2.(g - a_l) (N)
        u2 = t119*((0.5)*fs_lower2*l22 - fs_upper2*t57 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t120*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 45
        t122 = cphi3*g
        fs_upper3 = m33*(-aE3_y*cphi3 - t122 - t61)  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(aB3_x*sphi3 - aB3_y*cphi3 - t122 + t81)  # m43 s_3.(g - a_l) (N)
        u3 = t119*((0.5)*fs_lower3*l32 - fs_upper3*t62 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t120*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 45
        t123 = cphi4*g
        fs_upper4 = m34*(-aE4_y*cphi4 - t123 - t66)  # m34 s_4.(g - a_u) (N)
        fs_lower4 = m44*(aB4_x*sphi4 - aB4_y*cphi4 - t123 + t84)  # m44 s_4.(g - a_l) (N)
        u4 = t119*((0.5)*fs_lower4*l42 - fs_upper4*t67 - l4*tau6)  # axial deformation of strut 4 (m)
        # Eq. 48
        uJ4 = t120*(-fs_lower4 - fs_upper4)  # deformation of joint 4 (m)
        # Eq. 45
        t124 = cphi5*g
        fs_upper5 = m35*(-aE5_y*cphi5 - t124 - t71)  # m35 s_5.(g - a_u) (N)
        fs_lower5 = m45*(aB5_x*sphi5 - aB5_y*cphi5 - t124 + t87)  # m45 s_5.(g - a_l) (N)
        u5 = t119*((0.5)*fs_lower5*l52 - fs_upper5*t72 - l5*tau7)  # axial deformation of strut 5 (m)
        # Eq. 48
        uJ5 = t120*(-fs_lower5 - fs_upper5)  # deformation of joint 5 (m)
        # Eq. 49
        d_alpha = (t103*(u1 + uJ1) + t104*(u2 + uJ2) + t105*(u3 + uJ3) + t106*(u4 + uJ4) + t107*(u5 + uJ5))/t108  # angular deformation of the platform (rad)
        # outputs
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau[4, i] = tau5
        out_tau[5, i] = tau6
        out_tau[6, i] = tau7
        out_d_alpha[0, i] = d_alpha
        out_cond[0, i] = cond_N


@njit(parallel=True, cache=True, error_model="numpy")
def deformation_chain(p, pd, pdd, fext, theta, w, out_tau, out_u, out_u_joint, out_U, out_d_alpha, out_cond):
    """As ``full_chain``, with the strut deformations u_i (m, Eq. 45), the joint deformations u^J_i (m, Eq. 48) and the compatibility U_i (m/rad, Eq. 44) under the minimum-norm forces, in one pass.

    Operations per sample of the emitted expressions: 432 additions, 674 multiplications, 15 divisions, 9 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (7,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_tau : (7, N) float64, written: tau1..tau7 (N), 0 for inactive actuators
    out_u : (5, N) float64, written: u1..u5 (m)
    out_u_joint : (5, N) float64, written: uJ1..uJ5 (m)
    out_U : (5, N) float64, written: U1..U5 (m/rad)
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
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
    E0 = theta[14]
    SA = theta[15]
    k = theta[16]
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
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    w6 = w[5]
    w7 = w[6]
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
        Fx = fext[0, i]
        Fy = fext[1, i]
        Mz = fext[2, i]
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
        rB3_x = b3x*ca - b3y*sa  # R b_3: B_3 - A in the base frame (m)
        rB3_y = b3x*sa + b3y*ca  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        rB4_x = b4x*ca - b4y*sa  # R b_4: B_4 - A in the base frame (m)
        rB4_y = b4x*sa + b4y*ca  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
        rB5_x = b5x*ca - b5y*sa  # R b_5: B_5 - A in the base frame (m)
        rB5_y = b5x*sa + b5y*ca  # R b_5: B_5 - A in the base frame (m)
        B5_x = rB5_x + x  # position of strut 5's platform joint B_5 (m)
        B5_y = rB5_y + y  # position of strut 5's platform joint B_5 (m)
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
        E3_x = a3x - on31*t1 + on32*t1  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t1 + on42*t1  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t1 + on52*t1  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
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
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t7 = 1.0/l3
        sphi3 = -BE3_x*t7  # sin(phi_3)
        cphi3 = BE3_y*t7  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t8 = 1.0/l4
        sphi4 = -BE4_x*t8  # sin(phi_4)
        cphi4 = BE4_y*t8  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t9 = 1.0/l5
        sphi5 = -BE5_x*t9  # sin(phi_5)
        cphi5 = BE5_y*t9  # cos(phi_5)
        # Eq. 9
        t10 = -xd
        vB1_x = -alphad*rB1_y - t10  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t10  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t10  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*rB4_y - t10  # velocity of B4 (m/s)
        vB4_y = alphad*rB4_x + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*rB5_y - t10  # velocity of B5 (m/s)
        vB5_y = alphad*rB5_x + yd  # velocity of B5 (m/s)
        # Eq. 10
        t11 = 1.0/cb1
        t12 = sb1*xd
        t13 = cb1*yd - t12
        qd1 = t11*t13  # slider 1 rate (m/s)
        # Eq. 11
        t14 = t0*t11
        bd1 = t14*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t15 = 1.0/cb2
        t16 = sb2*xd
        t17 = cb2*yd - t16
        qd2 = t15*t17  # slider 2 rate (m/s)
        # Eq. 11
        t18 = t15*t3
        bd2 = t18*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        phid2 = t6*(cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y)  # d phi_2/dt (rad/s)
        # Eq. 12
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + sphi3*vB3_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        phid3 = t7*(cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y)  # d phi_3/dt (rad/s)
        # Eq. 12
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + sphi4*vB4_x  # strut 4 stretch rate (m/s)
        # Eq. 13
        phid4 = t8*(cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y)  # d phi_4/dt (rad/s)
        # Eq. 12
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + sphi5*vB5_x  # strut 5 stretch rate (m/s)
        # Eq. 13
        phid5 = t9*(cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y)  # d phi_5/dt (rad/s)
        # Eq. 15
        t19 = sb1*t11
        J_q1_x = -t19  # dq1/dx (m/m)
        t20 = sb2*t15
        J_q2_x = -t20  # dq2/dx (m/m)
        t21 = on11*t19 + on12*t20
        J_l1_x = -cphi1*t21 + sphi1  # dl1/dx (m/m)
        t22 = on11 + on12
        t23 = t22 - 1.0
        J_l1_y = cphi1*t23  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        t24 = on21*t19 + on22*t20
        J_l2_x = -cphi2*t24 + sphi2  # dl2/dx (m/m)
        t25 = on21 + on22
        t26 = t25 - 1.0
        J_l2_y = cphi2*t26  # dl2/dy (m/m)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        t27 = on31*t19 + on32*t20
        J_l3_x = -cphi3*t27 + sphi3  # dl3/dx (m/m)
        t28 = on31 + on32
        t29 = t28 - 1.0
        J_l3_y = cphi3*t29  # dl3/dy (m/m)
        J_l3_a = -cphi3*rB3_x - rB3_y*sphi3  # dl3/dalpha (m/rad)
        t30 = on41*t19 + on42*t20
        J_l4_x = -cphi4*t30 + sphi4  # dl4/dx (m/m)
        t31 = on41 + on42
        t32 = t31 - 1.0
        J_l4_y = cphi4*t32  # dl4/dy (m/m)
        J_l4_a = -cphi4*rB4_x - rB4_y*sphi4  # dl4/dalpha (m/rad)
        t33 = on51*t19 + on52*t20
        J_l5_x = -cphi5*t33 + sphi5  # dl5/dx (m/m)
        t34 = on51 + on52
        t35 = t34 - 1.0
        J_l5_y = cphi5*t35  # dl5/dy (m/m)
        J_l5_a = -cphi5*rB5_x - rB5_y*sphi5  # dl5/dalpha (m/rad)
        # Eq. 26
        t36 = -xdd
        t37 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t37 - t36  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t37 + ydd  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*rB2_y - rB2_x*t37 - t36  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*rB2_x - rB2_y*t37 + ydd  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*rB3_y - rB3_x*t37 - t36  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*rB3_x - rB3_y*t37 + ydd  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*rB4_y - rB4_x*t37 - t36  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*rB4_x - rB4_y*t37 + ydd  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*rB5_y - rB5_x*t37 - t36  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*rB5_x - rB5_y*t37 + ydd  # acceleration of B5 (m/s^2)
        # Eq. 29
        t38 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t12*t38 + t14*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t39 = -ydd
        qdd1 = -bd1*sb1*(t11*yd - t13*t38) - bd1*xd - t19*xdd - t39  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t40 = 1.0/(cb2*cb2)
        bdd2 = bd2*t16*t3*t40 + t18*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t15*yd - t17*t40) - bd2*xd - t20*xdd - t39  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        aE2_y = on21*qdd1 + on22*qdd2  # acceleration of E_2 (m/s^2)
        aE3_y = on31*qdd1 + on32*qdd2  # acceleration of E_3 (m/s^2)
        aE4_y = on41*qdd1 + on42*qdd2  # acceleration of E_4 (m/s^2)
        aE5_y = on51*qdd1 + on52*qdd2  # acceleration of E_5 (m/s^2)
        # Eq. 30
        t41 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t41)  # d2 phi_1/dt2 (rad/s^2)
        t42 = aB2_x*cphi2
        phidd2 = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y - aE2_y) + t42)  # d2 phi_2/dt2 (rad/s^2)
        t43 = aB3_x*cphi3
        phidd3 = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y - aE3_y) + t43)  # d2 phi_3/dt2 (rad/s^2)
        t44 = aB4_x*cphi4
        phidd4 = t8*(-2.0*ld4*phid4 + sphi4*(aB4_y - aE4_y) + t44)  # d2 phi_4/dt2 (rad/s^2)
        t45 = aB5_x*cphi5
        phidd5 = t9*(-2.0*ld5*phid5 + sphi5*(aB5_y - aE5_y) + t45)  # d2 phi_5/dt2 (rad/s^2)
        # Eqs. 32-33
        t46 = g + qdd1
        F_slider1_y = -m11*t46  # inertial force on slider1 (N)
        t47 = g + qdd2
        F_slider2_y = -m12*t47  # inertial force on slider2 (N)
        # Eqs. 34-35
        t48 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t48 + t46)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t46*t48  # inertial moment on link1 about its pivot (N m)
        t49 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t49 + t47)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t47*t49  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t50 = (0.5)*(phid1*phid1)
        t51 = l11*t50
        t52 = (0.5)*l11
        t53 = phidd1*sphi1
        t54 = aE1_y + g
        F_upper1_y = -m31*(cphi1*t51 + t52*t53 + t54)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t52*t54  # inertial moment on upper1 about its pivot (N m)
        t55 = (0.5)*(phid2*phid2)
        t56 = l21*t55
        t57 = (0.5)*l21
        t58 = phidd2*sphi2
        t59 = aE2_y + g
        F_upper2_y = -m32*(cphi2*t56 + t57*t58 + t59)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t57*t59  # inertial moment on upper2 about its pivot (N m)
        t60 = (0.5)*(phid3*phid3)
        t61 = l31*t60
        t62 = (0.5)*l31
        t63 = phidd3*sphi3
        t64 = aE3_y + g
        F_upper3_y = -m33*(cphi3*t61 + t62*t63 + t64)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t62*t64  # inertial moment on upper3 about its pivot (N m)
        t65 = (0.5)*(phid4*phid4)
        t66 = l41*t65
        t67 = (0.5)*l41
        t68 = phidd4*sphi4
        t69 = aE4_y + g
        F_upper4_y = -m34*(cphi4*t66 + t67*t68 + t69)  # inertial force on upper4 (N)
        M_upper4 = -I34*phidd4 - m34*sphi4*t67*t69  # inertial moment on upper4 about its pivot (N m)
        t70 = (0.5)*(phid5*phid5)
        t71 = l51*t70
        t72 = (0.5)*l51
        t73 = phidd5*sphi5
        t74 = aE5_y + g
        F_upper5_y = -m35*(cphi5*t71 + t72*t73 + t74)  # inertial force on upper5 (N)
        M_upper5 = -I35*phidd5 - m35*sphi5*t72*t74  # inertial moment on upper5 about its pivot (N m)
        # Eqs. 38-39
        t75 = l12*t50
        t76 = (0.5)*l12
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t76 + sphi1*t75)  # inertial force on lower1 (N)
        t77 = aB1_y + g
        F_lower1_y = -m41*(-cphi1*t75 - t53*t76 + t77)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-sphi1*t76*t77 - t41*t76)  # inertial moment on lower1 about its pivot (N m)
        t78 = l22*t55
        t79 = (0.5)*l22
        F_lower2_x = -m42*(aB2_x - cphi2*phidd2*t79 + sphi2*t78)  # inertial force on lower2 (N)
        t80 = aB2_y + g
        F_lower2_y = -m42*(-cphi2*t78 - t58*t79 + t80)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-sphi2*t79*t80 - t42*t79)  # inertial moment on lower2 about its pivot (N m)
        t81 = l32*t60
        t82 = (0.5)*l32
        F_lower3_x = -m43*(aB3_x - cphi3*phidd3*t82 + sphi3*t81)  # inertial force on lower3 (N)
        t83 = aB3_y + g
        F_lower3_y = -m43*(-cphi3*t81 - t63*t82 + t83)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-sphi3*t82*t83 - t43*t82)  # inertial moment on lower3 about its pivot (N m)
        t84 = l42*t65
        t85 = (0.5)*l42
        F_lower4_x = -m44*(aB4_x - cphi4*phidd4*t85 + sphi4*t84)  # inertial force on lower4 (N)
        t86 = aB4_y + g
        F_lower4_y = -m44*(-cphi4*t84 - t68*t85 + t86)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-sphi4*t85*t86 - t44*t85)  # inertial moment on lower4 about its pivot (N m)
        t87 = l52*t70
        t88 = (0.5)*l52
        F_lower5_x = -m45*(aB5_x - cphi5*phidd5*t88 + sphi5*t87)  # inertial force on lower5 (N)
        t89 = aB5_y + g
        F_lower5_y = -m45*(-cphi5*t87 - t73*t88 + t89)  # inertial force on lower5 (N)
        M_lower5 = -I45*phidd5 - m45*(-sphi5*t88*t89 - t45*t88)  # inertial moment on lower5 about its pivot (N m)
        # Eqs. 40-41
        t90 = (0.5)*l0
        t91 = sa*t90
        t92 = ca*t90
        F_platform_x = -mN*(-alphadd*t92 + t37*t91 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t91 + g - t37*t92 - t39)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t91*(g + ydd) - t92*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t93 = t5*(M_lower1 + M_upper1)
        t94 = t6*(M_lower2 + M_upper2)
        t95 = t7*(M_lower3 + M_upper3)
        t96 = t8*(M_lower4 + M_upper4)
        t97 = t9*(M_lower5 + M_upper5)
        Q_x = F_link1_y*sb1*t11 + F_link2_y*sb2*t15 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_lower5_x - F_platform_x + F_slider1_y*sb1*t11 + F_slider2_y*sb2*t15 + F_upper1_y*t21 + F_upper2_y*t24 + F_upper3_y*t27 + F_upper4_y*t30 + F_upper5_y*t33 - M_link1*t14 - M_link2*t18 - t93*(cphi1 + sphi1*t21) - t94*(cphi2 + sphi2*t24) - t95*(cphi3 + sphi3*t27) - t96*(cphi4 + sphi4*t30) - t97*(cphi5 + sphi5*t33)  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_lower5_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t22 - F_upper2_y*t25 - F_upper3_y*t28 - F_upper4_y*t31 - F_upper5_y*t34 + sphi1*t23*t93 + sphi2*t26*t94 + sphi3*t29*t95 + sphi4*t32*t96 + sphi5*t35*t97  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x + F_lower2_x*rB2_y - F_lower2_y*rB2_x + F_lower3_x*rB3_y - F_lower3_y*rB3_x + F_lower4_x*rB4_y - F_lower4_y*rB4_x + F_lower5_x*rB5_y - F_lower5_y*rB5_x - M_platform - t93*(-cphi1*rB1_y + rB1_x*sphi1) - t94*(-cphi2*rB2_y + rB2_x*sphi2) - t95*(-cphi3*rB3_y + rB3_x*sphi3) - t96*(-cphi4*rB4_y + rB4_x*sphi4) - t97*(-cphi5*rB5_y + rB5_x*sphi5)  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_l3_x*J_l3_x)*w5 + (J_l4_x*J_l4_x)*w6 + (J_l5_x*J_l5_x)*w7 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t98 = J_l1_x*w3
        t99 = J_l2_x*w4
        t100 = J_l3_x*w5
        t101 = J_l4_x*w6
        t102 = J_l5_x*w7
        N01 = J_l1_y*t98 + J_l2_y*t99 + J_l3_y*t100 + J_l4_y*t101 + J_l5_y*t102 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t98 + J_l2_a*t99 + J_l3_a*t100 + J_l4_a*t101 + J_l5_a*t102  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + (J_l2_y*J_l2_y)*w4 + (J_l3_y*J_l3_y)*w5 + (J_l4_y*J_l4_y)*w6 + (J_l5_y*J_l5_y)*w7 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t103 = J_l1_a*w3
        t104 = J_l2_a*w4
        t105 = J_l3_a*w5
        t106 = J_l4_a*w6
        t107 = J_l5_a*w7
        N12 = J_l1_y*t103 + J_l2_y*t104 + J_l3_y*t105 + J_l4_y*t106 + J_l5_y*t107  # J_a^T J_a, entry (1, 2)
        t108 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5 + (J_l4_a*J_l4_a)*w6 + (J_l5_a*J_l5_a)*w7
        N22 = t108  # J_a^T J_a, entry (2, 2)
        t109 = (N12*N12)
        t110 = N11*N22 - t109
        t111 = -N01*N22 + N02*N12
        t112 = N01*N12 - N02*N11
        detN = N00*t110 + N01*t111 + N02*t112  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t110  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t111  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t112  # (J_a^T J_a)^-1, entry (0, 2)
        t113 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t113)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t114 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t114)  # (J_a^T J_a)^-1, entry (2, 2)
        t115 = -Fx + Q_x
        t116 = -Fy + Q_y
        t117 = -Mz + Q_alpha
        lam0 = Ninv00*t115 + Ninv01*t116 + Ninv02*t117  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t115 + Ninv11*t116 + Ninv12*t117  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t115 + Ninv12*t116 + Ninv22*t117  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0 + J_l2_y*lam1)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_x*lam0 + J_l3_y*lam1)  # force of actuator l3 (N)
        tau6 = w6*(J_l4_a*lam2 + J_l4_x*lam0 + J_l4_y*lam1)  # force of actuator l4 (N)
        tau7 = w7*(J_l5_a*lam2 + J_l5_x*lam0 + J_l5_y*lam1)  # force of actuator l5 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t109 + 2.0*t113 + 2.0*t114)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 45
        t118 = cphi1*g
        fs_upper1 = m31*(-aE1_y*cphi1 - t118 - t51)  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(aB1_x*sphi1 - aB1_y*cphi1 - t118 + t75)  # m41 s_1.(g - a_l) (N)
        t119 = 1.0/(E0*SA)
        u1 = t119*((0.5)*fs_lower1*l12 - fs_upper1*t52 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t120 = 1.0/k
        uJ1 = t120*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 45
        t121 = cphi2*g
        fs_upper2 = m32*(-aE2_y*cphi2 - t121 - t56)  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(aB2_x*sphi2 - aB2_y*cphi2 - t121 + t78)  # m42 s_2.(g - a_l) (N)
        u2 = t119*((0.5)*fs_lower2*l22 - fs_upper2*t57 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t120*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 45
        t122 = cphi3*g
        fs_upper3 = m33*(-aE3_y*cphi3 - t122 - t61)  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(aB3_x*sphi3 - aB3_y*cphi3 - t122 + t81)  # m43 s_3.(g - a_l) (N)
        u3 = t119*((0.5)*fs_lower3*l32 - fs_upper3*t62 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t120*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 45
        t123 = cphi4*g
        fs_upper4 = m34*(-aE4_y*cphi4 - t123 - t66)  # m34 s_4.(g - a_u) (N)
        fs_lower4 = m44*(aB4_x*sphi4 - aB4_y*cphi4 - t123 + t84)  # m44 s_4.(g - a_l) (N)
        u4 = t119*((0.5)*fs_lower4*l42 - fs_upper4*t67 - l4*tau6)  # axial deformation of strut 4 (m)
        # Eq. 48
        uJ4 = t120*(-fs_lower4 - fs_upper4)  # deformation of joint 4 (m)
        # Eq. 45
        t124 = cphi5*g
        fs_upper5 = m35*(-aE5_y*cphi5 - t124 - t71)  # m35 s_5.(g - a_u) (N)
        fs_lower5 = m45*(aB5_x*sphi5 - aB5_y*cphi5 - t124 + t87)  # m45 s_5.(g - a_l) (N)
        u5 = t119*((0.5)*fs_lower5*l52 - fs_upper5*t72 - l5*tau7)  # axial deformation of strut 5 (m)
        # Eq. 48
        uJ5 = t120*(-fs_lower5 - fs_upper5)  # deformation of joint 5 (m)
        # Eq. 49
        d_alpha = (t103*(u1 + uJ1) + t104*(u2 + uJ2) + t105*(u3 + uJ3) + t106*(u4 + uJ4) + t107*(u5 + uJ5))/t108  # angular deformation of the platform (rad)
        # outputs
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau[4, i] = tau5
        out_tau[5, i] = tau6
        out_tau[6, i] = tau7
        out_u[0, i] = u1
        out_u[1, i] = u2
        out_u[2, i] = u3
        out_u[3, i] = u4
        out_u[4, i] = u5
        out_u_joint[0, i] = uJ1
        out_u_joint[1, i] = uJ2
        out_u_joint[2, i] = uJ3
        out_u_joint[3, i] = uJ4
        out_u_joint[4, i] = uJ5
        out_U[0, i] = J_l1_a
        out_U[1, i] = J_l2_a
        out_U[2, i] = J_l3_a
        out_U[3, i] = J_l4_a
        out_U[4, i] = J_l5_a
        out_d_alpha[0, i] = d_alpha
        out_cond[0, i] = cond_N
