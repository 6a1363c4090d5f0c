"""Flexible deformation of the struts and joints.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 44-49 (with Eqs. 1-31).

Template: derive/codegen/backends/numba/kernel_module.py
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


@njit(parallel=True, cache=True, error_model="numpy")
def deformation(p, pd, pdd, tau, theta, w, out_u, out_u_joint, out_U, out_d_alpha):
    """Strut deformations u_i (m, Eq. 45), joint deformations u^J_i (m, Eq. 48), compatibility U_i (m/rad, Eq. 44) and the least-squares angular deformation d_alpha (rad, Eq. 49) over the active struts, for given actuator forces tau.

    Operations per sample of the emitted expressions: 113 additions, 180 multiplications, 12 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    tau : (5, N) float64, rows (tau1, tau2, tau3, tau4, tau5)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_u : (3, N) float64, written: u1..u3 (m)
    out_u_joint : (3, N) float64, written: uJ1..uJ3 (m)
    out_U : (3, N) float64, written: U1..U3 (m/rad)
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
    """
    L1 = theta[1]
    L2 = theta[2]
    d = theta[5]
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
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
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
        tau3 = tau[2, i]
        tau4 = tau[3, i]
        tau5 = tau[4, i]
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
        E3_x = a3x - on31*t1 + on32*t1  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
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
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t5 = 1.0/l3
        sphi3 = -BE3_x*t5  # sin(phi_3)
        cphi3 = BE3_y*t5  # cos(phi_3)
        # Eq. 9
        t6 = -xd
        vB1_x = -alphad*rB1_y - t6  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t6  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t6  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        # Eq. 10
        t7 = 1.0/cb1
        t8 = cb1*yd - sb1*xd
        qd1 = t7*t8  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t0*t7*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t9 = 1.0/cb2
        t10 = cb2*yd - sb2*xd
        qd2 = t10*t9  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t2*t9*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        # Eq. 13
        phid1 = t3*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        phid2 = t4*(cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y)  # d phi_2/dt (rad/s)
        phid3 = t5*(cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y)  # d phi_3/dt (rad/s)
        # Eq. 15
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        J_l3_a = -cphi3*rB3_x - rB3_y*sphi3  # dl3/dalpha (m/rad)
        # Eq. 26
        t11 = -xdd
        t12 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t12 - t11  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t12 + ydd  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*rB2_y - rB2_x*t12 - t11  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*rB2_x - rB2_y*t12 + ydd  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*rB3_y - rB3_x*t12 - t11  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*rB3_x - rB3_y*t12 + ydd  # acceleration of B3 (m/s^2)
        # Eq. 27
        t13 = -ydd
        qdd1 = -bd1*sb1*(t7*yd - t8/(cb1*cb1)) - bd1*xd - sb1*t7*xdd - t13  # slider 1 acceleration (m/s^2)
        qdd2 = -bd2*sb2*(t9*yd - t10/(cb2*cb2)) - bd2*xd - sb2*t9*xdd - t13  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        aE2_y = on21*qdd1 + on22*qdd2  # acceleration of E_2 (m/s^2)
        aE3_y = on31*qdd1 + on32*qdd2  # acceleration of E_3 (m/s^2)
        # Eq. 45
        t14 = cphi1*g
        t15 = (0.5)*(phid1*phid1)
        fs_upper1 = m31*(-aE1_y*cphi1 - l11*t15 - t14)  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(aB1_x*sphi1 - aB1_y*cphi1 + l12*t15 - t14)  # m41 s_1.(g - a_l) (N)
        t16 = 1.0/(E0*SA)
        u1 = t16*((0.5)*fs_lower1*l12 - 0.5*fs_upper1*l11 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t17 = 1.0/k
        uJ1 = t17*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 45
        t18 = cphi2*g
        t19 = (0.5)*(phid2*phid2)
        fs_upper2 = m32*(-aE2_y*cphi2 - l21*t19 - t18)  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(aB2_x*sphi2 - aB2_y*cphi2 + l22*t19 - t18)  # m42 s_2.(g - a_l) (N)
        u2 = t16*((0.5)*fs_lower2*l22 - 0.5*fs_upper2*l21 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t17*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 45
        t20 = cphi3*g
        t21 = (0.5)*(phid3*phid3)
        fs_upper3 = m33*(-aE3_y*cphi3 - l31*t21 - t20)  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(aB3_x*sphi3 - aB3_y*cphi3 + l32*t21 - t20)  # m43 s_3.(g - a_l) (N)
        u3 = t16*((0.5)*fs_lower3*l32 - 0.5*fs_upper3*l31 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t17*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 49
        d_alpha = (J_l1_a*w3*(u1 + uJ1) + J_l2_a*w4*(u2 + uJ2) + J_l3_a*w5*(u3 + uJ3))/((J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5)  # angular deformation of the platform (rad)
        # outputs
        out_u[0, i] = u1
        out_u[1, i] = u2
        out_u[2, i] = u3
        out_u_joint[0, i] = uJ1
        out_u_joint[1, i] = uJ2
        out_u_joint[2, i] = uJ3
        out_U[0, i] = J_l1_a
        out_U[1, i] = J_l2_a
        out_U[2, i] = J_l3_a
        out_d_alpha[0, i] = d_alpha
