"""Workspace maps and design sweeps: the full chain with the payload sensitivities.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49, the minimum-norm force distribution and its exact slopes with respect to a horizontal force at A.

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
def design_chain(p, pd, pdd, fext, theta, w, out_q, out_cb, out_tau, out_tau_fx, out_d_alpha, out_d_alpha_fx, out_cond):
    """As ``full_chain``, with the joint coordinates q (m), cos(beta_i) and the exact slopes of tau (N/N) and d_alpha (rad/N) per unit horizontal force Fx at A (tau and d_alpha are affine in Fx), in one pass: everything a workspace map point or a sample of a design sweep needs.

    Operations per sample of the emitted expressions: 298 additions, 489 multiplications, 13 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_q : (5, N) float64, written: joint coordinates q1, q2, l1, l2, l3 (m)
    out_cb : (2, N) float64, written: cos(beta_1), cos(beta_2)
    out_tau : (5, N) float64, written: tau1..tau5 (N), 0 for inactive actuators
    out_tau_fx : (5, N) float64, written: d tau_j / d Fx for a force Fx at A (N/N)
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
    out_d_alpha_fx : (1, N) float64, written: d d_alpha / d Fx for a force Fx at A (rad/N)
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
    w1 = w[0]
    w2 = w[1]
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
        # Eq. 9
        t8 = -xd
        vB1_x = -alphad*rB1_y - t8  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t8  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t8  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        # Eq. 10
        t9 = 1.0/cb1
        t10 = sb1*xd
        t11 = cb1*yd - t10
        qd1 = t11*t9  # slider 1 rate (m/s)
        # Eq. 11
        t12 = t0*t9
        bd1 = t12*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t13 = 1.0/cb2
        t14 = sb2*xd
        t15 = cb2*yd - t14
        qd2 = t13*t15  # slider 2 rate (m/s)
        # Eq. 11
        t16 = t13*t3
        bd2 = t16*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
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
        # Eq. 15
        t17 = sb1*t9
        J_q1_x = -t17  # dq1/dx (m/m)
        t18 = sb2*t13
        J_q2_x = -t18  # dq2/dx (m/m)
        t19 = on11*t17 + on12*t18
        J_l1_x = -cphi1*t19 + sphi1  # dl1/dx (m/m)
        t20 = on11 + on12
        t21 = t20 - 1.0
        J_l1_y = cphi1*t21  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        t22 = on21*t17 + on22*t18
        J_l2_x = -cphi2*t22 + sphi2  # dl2/dx (m/m)
        t23 = on21 + on22
        t24 = t23 - 1.0
        J_l2_y = cphi2*t24  # dl2/dy (m/m)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        t25 = on31*t17 + on32*t18
        J_l3_x = -cphi3*t25 + sphi3  # dl3/dx (m/m)
        t26 = on31 + on32
        t27 = t26 - 1.0
        J_l3_y = cphi3*t27  # dl3/dy (m/m)
        J_l3_a = -cphi3*rB3_x - rB3_y*sphi3  # dl3/dalpha (m/rad)
        # Eq. 26
        t28 = -xdd
        t29 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t29 - t28  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t29 + ydd  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*rB2_y - rB2_x*t29 - t28  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*rB2_x - rB2_y*t29 + ydd  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*rB3_y - rB3_x*t29 - t28  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*rB3_x - rB3_y*t29 + ydd  # acceleration of B3 (m/s^2)
        # Eq. 29
        t30 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t10*t30 + t12*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t31 = -ydd
        qdd1 = -bd1*sb1*(-t11*t30 + t9*yd) - bd1*xd - t17*xdd - t31  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t32 = 1.0/(cb2*cb2)
        bdd2 = bd2*t14*t3*t32 + t16*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t13*yd - t15*t32) - bd2*xd - t18*xdd - t31  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        aE2_y = on21*qdd1 + on22*qdd2  # acceleration of E_2 (m/s^2)
        aE3_y = on31*qdd1 + on32*qdd2  # acceleration of E_3 (m/s^2)
        # Eq. 30
        t33 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t33)  # d2 phi_1/dt2 (rad/s^2)
        t34 = aB2_x*cphi2
        phidd2 = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y - aE2_y) + t34)  # d2 phi_2/dt2 (rad/s^2)
        t35 = aB3_x*cphi3
        phidd3 = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y - aE3_y) + t35)  # d2 phi_3/dt2 (rad/s^2)
        # Eqs. 32-33
        t36 = g + qdd1
        F_slider1_y = -m11*t36  # inertial force on slider1 (N)
        t37 = g + qdd2
        F_slider2_y = -m12*t37  # inertial force on slider2 (N)
        # Eqs. 34-35
        t38 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t38 + t36)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t36*t38  # inertial moment on link1 about its pivot (N m)
        t39 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t39 + t37)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t37*t39  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t40 = (0.5)*(phid1*phid1)
        t41 = l11*t40
        t42 = (0.5)*l11
        t43 = phidd1*sphi1
        t44 = aE1_y + g
        F_upper1_y = -m31*(cphi1*t41 + t42*t43 + t44)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t42*t44  # inertial moment on upper1 about its pivot (N m)
        t45 = (0.5)*(phid2*phid2)
        t46 = l21*t45
        t47 = (0.5)*l21
        t48 = phidd2*sphi2
        t49 = aE2_y + g
        F_upper2_y = -m32*(cphi2*t46 + t47*t48 + t49)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t47*t49  # inertial moment on upper2 about its pivot (N m)
        t50 = (0.5)*(phid3*phid3)
        t51 = l31*t50
        t52 = (0.5)*l31
        t53 = phidd3*sphi3
        t54 = aE3_y + g
        F_upper3_y = -m33*(cphi3*t51 + t52*t53 + t54)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t52*t54  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t55 = l12*t40
        t56 = (0.5)*l12
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t56 + sphi1*t55)  # inertial force on lower1 (N)
        t57 = aB1_y + g
        F_lower1_y = -m41*(-cphi1*t55 - t43*t56 + t57)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-sphi1*t56*t57 - t33*t56)  # inertial moment on lower1 about its pivot (N m)
        t58 = l22*t45
        t59 = (0.5)*l22
        F_lower2_x = -m42*(aB2_x - cphi2*phidd2*t59 + sphi2*t58)  # inertial force on lower2 (N)
        t60 = aB2_y + g
        F_lower2_y = -m42*(-cphi2*t58 - t48*t59 + t60)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-sphi2*t59*t60 - t34*t59)  # inertial moment on lower2 about its pivot (N m)
        t61 = l32*t50
        t62 = (0.5)*l32
        F_lower3_x = -m43*(aB3_x - cphi3*phidd3*t62 + sphi3*t61)  # inertial force on lower3 (N)
        t63 = aB3_y + g
        F_lower3_y = -m43*(-cphi3*t61 - t53*t62 + t63)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-sphi3*t62*t63 - t35*t62)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        t64 = (0.5)*l0
        t65 = sa*t64
        t66 = ca*t64
        F_platform_x = -mN*(-alphadd*t66 + t29*t65 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t65 + g - t29*t66 - t31)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t65*(g + ydd) - t66*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t67 = t5*(M_lower1 + M_upper1)
        t68 = t6*(M_lower2 + M_upper2)
        t69 = t7*(M_lower3 + M_upper3)
        Q_x = F_link1_y*sb1*t9 + F_link2_y*sb2*t13 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t9 + F_slider2_y*sb2*t13 + F_upper1_y*t19 + F_upper2_y*t22 + F_upper3_y*t25 - M_link1*t12 - M_link2*t16 - t67*(cphi1 + sphi1*t19) - t68*(cphi2 + sphi2*t22) - t69*(cphi3 + sphi3*t25)  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t20 - F_upper2_y*t23 - F_upper3_y*t26 + sphi1*t21*t67 + sphi2*t24*t68 + sphi3*t27*t69  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x + F_lower2_x*rB2_y - F_lower2_y*rB2_x + F_lower3_x*rB3_y - F_lower3_y*rB3_x - M_platform - t67*(-cphi1*rB1_y + rB1_x*sphi1) - t68*(-cphi2*rB2_y + rB2_x*sphi2) - t69*(-cphi3*rB3_y + rB3_x*sphi3)  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_l3_x*J_l3_x)*w5 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t70 = J_q1_x*w1
        t71 = J_q2_x*w2
        t72 = J_l1_x*w3
        t73 = J_l2_x*w4
        t74 = J_l3_x*w5
        N01 = J_l1_y*t72 + J_l2_y*t73 + J_l3_y*t74 + t70 + t71  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t72 + J_l2_a*t73 + J_l3_a*t74  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + (J_l2_y*J_l2_y)*w4 + (J_l3_y*J_l3_y)*w5 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t75 = J_l1_a*w3
        t76 = J_l2_a*w4
        t77 = J_l3_a*w5
        N12 = J_l1_y*t75 + J_l2_y*t76 + J_l3_y*t77  # J_a^T J_a, entry (1, 2)
        t78 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5
        N22 = t78  # J_a^T J_a, entry (2, 2)
        t79 = (N12*N12)
        t80 = N11*N22 - t79
        t81 = -N01*N22 + N02*N12
        t82 = N01*N12 - N02*N11
        detN = N00*t80 + N01*t81 + N02*t82  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t80  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t81  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t82  # (J_a^T J_a)^-1, entry (0, 2)
        t83 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t83)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t84 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t84)  # (J_a^T J_a)^-1, entry (2, 2)
        t85 = -Fx + Q_x
        t86 = -Fy + Q_y
        t87 = -Mz + Q_alpha
        lam0 = Ninv00*t85 + Ninv01*t86 + Ninv02*t87  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t85 + Ninv11*t86 + Ninv12*t87  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t85 + Ninv12*t86 + Ninv22*t87  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0 + J_l2_y*lam1)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_x*lam0 + J_l3_y*lam1)  # force of actuator l3 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t79 + 2.0*t83 + 2.0*t84)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 45
        t88 = cphi1*g
        fs_upper1 = m31*(-aE1_y*cphi1 - t41 - t88)  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(aB1_x*sphi1 - aB1_y*cphi1 + t55 - t88)  # m41 s_1.(g - a_l) (N)
        t89 = 1.0/(E0*SA)
        u1 = t89*((0.5)*fs_lower1*l12 - fs_upper1*t42 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t90 = 1.0/k
        uJ1 = t90*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 45
        t91 = cphi2*g
        fs_upper2 = m32*(-aE2_y*cphi2 - t46 - t91)  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(aB2_x*sphi2 - aB2_y*cphi2 + t58 - t91)  # m42 s_2.(g - a_l) (N)
        u2 = t89*((0.5)*fs_lower2*l22 - fs_upper2*t47 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t90*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 45
        t92 = cphi3*g
        fs_upper3 = m33*(-aE3_y*cphi3 - t51 - t92)  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(aB3_x*sphi3 - aB3_y*cphi3 + t61 - t92)  # m43 s_3.(g - a_l) (N)
        u3 = t89*((0.5)*fs_lower3*l32 - fs_upper3*t52 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t90*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 49
        t93 = 1.0/t78
        d_alpha = t93*(t75*(u1 + uJ1) + t76*(u2 + uJ2) + t77*(u3 + uJ3))  # angular deformation of the platform (rad)
        # payload
        tau1_fx = -Ninv00*t70 - Ninv01*w1  # d tau_q1 / d Fx, force at A (N/N)
        tau2_fx = -Ninv00*t71 - Ninv01*w2  # d tau_q2 / d Fx, force at A (N/N)
        tau3_fx = -J_l1_y*Ninv01*w3 - Ninv00*t72 - Ninv02*t75  # d tau_l1 / d Fx, force at A (N/N)
        tau4_fx = -J_l2_y*Ninv01*w4 - Ninv00*t73 - Ninv02*t76  # d tau_l2 / d Fx, force at A (N/N)
        tau5_fx = -J_l3_y*Ninv01*w5 - Ninv00*t74 - Ninv02*t77  # d tau_l3 / d Fx, force at A (N/N)
        t94 = t89*t93
        d_alpha_fx = -l1*t75*t94*tau3_fx - l2*t76*t94*tau4_fx - l3*t77*t94*tau5_fx  # d d_alpha / d Fx, force at A (rad/N)
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_q[3, i] = l2
        out_q[4, i] = l3
        out_cb[0, i] = cb1
        out_cb[1, i] = cb2
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau[4, i] = tau5
        out_tau_fx[0, i] = tau1_fx
        out_tau_fx[1, i] = tau2_fx
        out_tau_fx[2, i] = tau3_fx
        out_tau_fx[3, i] = tau4_fx
        out_tau_fx[4, i] = tau5_fx
        out_d_alpha[0, i] = d_alpha
        out_d_alpha_fx[0, i] = d_alpha_fx
        out_cond[0, i] = cond_N
