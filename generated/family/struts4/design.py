"""Workspace maps and design sweeps: the full chain with the payload sensitivities.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49, the minimum-norm force distribution and its exact slopes with respect to a horizontal force at A.

Template: derive/codegen/backends/numba/kernel_module.py
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42', 'on31', 'on32', 'a3x', 'a3y', 'b3x', 'b3y', 'l31', 'l32', 'm33', 'm43', 'I33', 'I43', 'on41', 'on42', 'a4x', 'a4y', 'b4x', 'b4y', 'l41', 'l42', 'm34', 'm44', 'I34', 'I44')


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

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (68,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (6,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_q : (6, N) float64, written: joint coordinates q1, q2, l1, l2, l3, l4 (m)
    out_cb : (2, N) float64, written: cos(beta_1), cos(beta_2)
    out_tau : (6, N) float64, written: tau1..tau6 (N), 0 for inactive actuators
    out_tau_fx : (6, N) float64, written: d tau_j / d Fx for a force Fx at A (N/N)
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
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    w6 = w[5]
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
        # Eq. 2
        t24 = 1.0/L1
        t25 = (0.5)*d
        sb1 = t24*(t25 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t26 = L1*cb1
        q1 = t26 + y  # slider 1 position (m)
        # Eq. 2
        t27 = 1.0/L2
        sb2 = t27*(-t25 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t28 = L2*cb2
        q2 = t28 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t25 + on12*t25  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t25 + on22*t25  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t25 + on32*t25  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t25 + on42*t25  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t29 = 1.0/l1
        sphi1 = -BE1_x*t29  # sin(phi_1)
        cphi1 = BE1_y*t29  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t30 = 1.0/l2
        sphi2 = -BE2_x*t30  # sin(phi_2)
        cphi2 = BE2_y*t30  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t31 = 1.0/l3
        sphi3 = -BE3_x*t31  # sin(phi_3)
        cphi3 = BE3_y*t31  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t32 = 1.0/l4
        sphi4 = -BE4_x*t32  # sin(phi_4)
        cphi4 = BE4_y*t32  # cos(phi_4)
        # Eq. 9
        t33 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t33  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t33  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t33  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t33  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        # Eq. 10
        t34 = 1.0/cb1
        t35 = sb1*xd
        t36 = cb1*yd - t35
        qd1 = t34*t36  # slider 1 rate (m/s)
        # Eq. 11
        t37 = t24*t34
        bd1 = t37*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t38 = 1.0/cb2
        t39 = sb2*xd
        t40 = cb2*yd - t39
        qd2 = t38*t40  # slider 2 rate (m/s)
        # Eq. 11
        t41 = t27*t38
        bd2 = t41*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        # Eq. 12
        t42 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t42  # strut 1 stretch rate (m/s)
        # Eq. 13
        t43 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t29*t43  # d phi_1/dt (rad/s)
        # Eq. 12
        t44 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t44  # strut 2 stretch rate (m/s)
        # Eq. 13
        t45 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t30*t45  # d phi_2/dt (rad/s)
        # Eq. 12
        t46 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t46  # strut 3 stretch rate (m/s)
        # Eq. 13
        t47 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t31*t47  # d phi_3/dt (rad/s)
        # Eq. 12
        t48 = sphi4*vB4_x
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + t48  # strut 4 stretch rate (m/s)
        # Eq. 13
        t49 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t32*t49  # d phi_4/dt (rad/s)
        # Eq. 15
        t50 = sb1*t34
        J_q1_x = -t50  # dq1/dx (m/m)
        t51 = sb2*t38
        J_q2_x = -t51  # dq2/dx (m/m)
        t52 = on11*t50 + on12*t51
        J_l1_x = -cphi1*t52 + sphi1  # dl1/dx (m/m)
        t53 = on11 + on12
        t54 = t53 - 1.0
        J_l1_y = cphi1*t54  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        t55 = on21*t50 + on22*t51
        J_l2_x = -cphi2*t55 + sphi2  # dl2/dx (m/m)
        t56 = on21 + on22
        t57 = t56 - 1.0
        J_l2_y = cphi2*t57  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        t58 = on31*t50 + on32*t51
        J_l3_x = -cphi3*t58 + sphi3  # dl3/dx (m/m)
        t59 = on31 + on32
        t60 = t59 - 1.0
        J_l3_y = cphi3*t60  # dl3/dy (m/m)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        t61 = on41*t50 + on42*t51
        J_l4_x = -cphi4*t61 + sphi4  # dl4/dx (m/m)
        t62 = on41 + on42
        t63 = t62 - 1.0
        J_l4_y = cphi4*t63  # dl4/dy (m/m)
        J_l4_a = -cphi4*t20 - sphi4*t23  # dl4/dalpha (m/rad)
        # Eq. 26
        t64 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t64 + t1*t64 + xdd  # acceleration of B1 (m/s^2)
        t65 = -ydd
        aB1_y = alphadd*t2 - t3*t64 - t4*t64 - t65  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t6*t64 + t64*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t64 - t64*t9 - t65  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t64 + t13*t64 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t64 - t16*t64 - t65  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t64 + t19*t64 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t64 - t22*t64 - t65  # acceleration of B4 (m/s^2)
        # Eq. 29
        t66 = 1.0/(cb1*cb1)
        bdd1 = bd1*t24*t35*t66 + t37*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t34*yd - t36*t66) - bd1*xd - t50*xdd - t65  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t67 = 1.0/(cb2*cb2)
        bdd2 = bd2*t27*t39*t67 + t41*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t38*yd - t40*t67) - bd2*xd - t51*xdd - t65  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t68 = cphi1*t29
        t69 = sphi1*t29
        t70 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t68 + aB1_y*t69 - phid1*t29*t42 + phid1*t68*(vB1_y - vE1_y) - t69*t70 - ld1*t43/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t71 = cphi2*t30
        t72 = sphi2*t30
        t73 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t71 + aB2_y*t72 - phid2*t30*t44 + phid2*t71*(vB2_y - vE2_y) - t72*t73 - ld2*t45/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t74 = cphi3*t31
        t75 = sphi3*t31
        t76 = on31*qdd1 + on32*qdd2
        phidd3 = aB3_x*t74 + aB3_y*t75 - phid3*t31*t46 + phid3*t74*(vB3_y - vE3_y) - t75*t76 - ld3*t47/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t77 = cphi4*t32
        t78 = sphi4*t32
        t79 = on41*qdd1 + on42*qdd2
        phidd4 = aB4_x*t77 + aB4_y*t78 - phid4*t32*t48 + phid4*t77*(vB4_y - vE4_y) - t78*t79 - ld4*t49/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t70  # acceleration of E_1 (m/s^2)
        aE2_y = t73  # acceleration of E_2 (m/s^2)
        aE3_y = t76  # acceleration of E_3 (m/s^2)
        aE4_y = t79  # acceleration of E_4 (m/s^2)
        # Eqs. 32-33
        t80 = g + qdd1
        F_slider1_y = -m11*t80  # inertial force on slider1 (N)
        t81 = g + qdd2
        F_slider2_y = -m12*t81  # inertial force on slider2 (N)
        # Eqs. 34-35
        t82 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t26 + bdd1*t82 + t80)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t80*t82  # inertial moment on link1 about its pivot (N m)
        t83 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t28 + bdd2*t83 + t81)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t81*t83  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t84 = aE1_y + g
        t85 = (0.5)*l11
        t86 = (phid1*phid1)
        t87 = cphi1*t86
        t88 = phidd1*sphi1
        t89 = t85*t87 + t85*t88
        F_upper1_y = -m31*(t84 + t89)  # inertial force on upper1 (N)
        t90 = sphi1*t85
        M_upper1 = -I31*phidd1 - m31*t84*t90  # inertial moment on upper1 about its pivot (N m)
        t91 = aE2_y + g
        t92 = (0.5)*l21
        t93 = (phid2*phid2)
        t94 = cphi2*t93
        t95 = phidd2*sphi2
        t96 = t92*t94 + t92*t95
        F_upper2_y = -m32*(t91 + t96)  # inertial force on upper2 (N)
        t97 = sphi2*t92
        M_upper2 = -I32*phidd2 - m32*t91*t97  # inertial moment on upper2 about its pivot (N m)
        t98 = aE3_y + g
        t99 = (0.5)*l31
        t100 = (phid3*phid3)
        t101 = cphi3*t100
        t102 = phidd3*sphi3
        t103 = t101*t99 + t102*t99
        F_upper3_y = -m33*(t103 + t98)  # inertial force on upper3 (N)
        t104 = sphi3*t99
        M_upper3 = -I33*phidd3 - m33*t104*t98  # inertial moment on upper3 about its pivot (N m)
        t105 = aE4_y + g
        t106 = (0.5)*l41
        t107 = (phid4*phid4)
        t108 = cphi4*t107
        t109 = phidd4*sphi4
        t110 = t106*t108 + t106*t109
        F_upper4_y = -m34*(t105 + t110)  # inertial force on upper4 (N)
        t111 = sphi4*t106
        M_upper4 = -I34*phidd4 - m34*t105*t111  # inertial moment on upper4 about its pivot (N m)
        # Eqs. 38-39
        t112 = (0.5)*l12
        t113 = sphi1*t112
        t114 = cphi1*t112
        t115 = aB1_x - phidd1*t114 + t113*t86
        F_lower1_x = -m41*t115  # inertial force on lower1 (N)
        t116 = t112*t87
        t117 = t112*t88
        t118 = aB1_y + g
        F_lower1_y = -m41*(-t116 - t117 + t118)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t114 - t113*t118)  # inertial moment on lower1 about its pivot (N m)
        t119 = (0.5)*l22
        t120 = sphi2*t119
        t121 = cphi2*t119
        t122 = aB2_x - phidd2*t121 + t120*t93
        F_lower2_x = -m42*t122  # inertial force on lower2 (N)
        t123 = t119*t94
        t124 = t119*t95
        t125 = aB2_y + g
        F_lower2_y = -m42*(-t123 - t124 + t125)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t121 - t120*t125)  # inertial moment on lower2 about its pivot (N m)
        t126 = (0.5)*l32
        t127 = sphi3*t126
        t128 = cphi3*t126
        t129 = aB3_x - phidd3*t128 + t100*t127
        F_lower3_x = -m43*t129  # inertial force on lower3 (N)
        t130 = t101*t126
        t131 = t102*t126
        t132 = aB3_y + g
        F_lower3_y = -m43*(-t130 - t131 + t132)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t128 - t127*t132)  # inertial moment on lower3 about its pivot (N m)
        t133 = (0.5)*l42
        t134 = sphi4*t133
        t135 = cphi4*t133
        t136 = aB4_x - phidd4*t135 + t107*t134
        F_lower4_x = -m44*t136  # inertial force on lower4 (N)
        t137 = t108*t133
        t138 = t109*t133
        t139 = aB4_y + g
        F_lower4_y = -m44*(-t137 - t138 + t139)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-aB4_x*t135 - t134*t139)  # inertial moment on lower4 about its pivot (N m)
        # Eqs. 40-41
        t140 = (0.5)*l0
        t141 = sa*t140
        t142 = ca*t140
        F_platform_x = -mN*(-alphadd*t142 + t141*t64 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t141 + g - t142*t64 - t65)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t141*(g + ydd) - t142*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t143 = t29*(cphi1 + sphi1*t52)
        t144 = t30*(cphi2 + sphi2*t55)
        t145 = t31*(cphi3 + sphi3*t58)
        t146 = t32*(cphi4 + sphi4*t61)
        Q_x = F_link1_y*sb1*t34 + F_link2_y*sb2*t38 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_platform_x + F_slider1_y*sb1*t34 + F_slider2_y*sb2*t38 + F_upper1_y*t52 + F_upper2_y*t55 + F_upper3_y*t58 + F_upper4_y*t61 - M_link1*t37 - M_link2*t41 - M_lower1*t143 - M_lower2*t144 - M_lower3*t145 - M_lower4*t146 - M_upper1*t143 - M_upper2*t144 - M_upper3*t145 - M_upper4*t146  # generalized force on x (N)
        t147 = -t54*t69
        t148 = -t57*t72
        t149 = -t60*t75
        t150 = -t63*t78
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t53 - F_upper2_y*t56 - F_upper3_y*t59 - F_upper4_y*t62 - M_lower1*t147 - M_lower2*t148 - M_lower3*t149 - M_lower4*t150 - M_upper1*t147 - M_upper2*t148 - M_upper3*t149 - M_upper4*t150  # generalized force on y (N)
        t151 = t29*(-cphi1*t5 + sphi1*t2)
        t152 = t30*(-cphi2*t11 + sphi2*t8)
        t153 = t31*(-cphi3*t17 + sphi3*t14)
        t154 = t32*(-cphi4*t23 + sphi4*t20)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 + F_lower4_x*t23 - F_lower4_y*t20 - M_lower1*t151 - M_lower2*t152 - M_lower3*t153 - M_lower4*t154 - M_platform - M_upper1*t151 - M_upper2*t152 - M_upper3*t153 - M_upper4*t154  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_l3_x*J_l3_x)*w5 + (J_l4_x*J_l4_x)*w6 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t155 = J_q1_x*w1
        t156 = J_q2_x*w2
        t157 = J_l1_x*w3
        t158 = J_l2_x*w4
        t159 = J_l3_x*w5
        t160 = J_l4_x*w6
        N01 = J_l1_y*t157 + J_l2_y*t158 + J_l3_y*t159 + J_l4_y*t160 + t155 + t156  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t157 + J_l2_a*t158 + J_l3_a*t159 + J_l4_a*t160  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + (J_l2_y*J_l2_y)*w4 + (J_l3_y*J_l3_y)*w5 + (J_l4_y*J_l4_y)*w6 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t161 = J_l1_a*w3
        t162 = J_l2_a*w4
        t163 = J_l3_a*w5
        t164 = J_l4_a*w6
        N12 = J_l1_y*t161 + J_l2_y*t162 + J_l3_y*t163 + J_l4_y*t164  # J_a^T J_a, entry (1, 2)
        t165 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5 + (J_l4_a*J_l4_a)*w6
        N22 = t165  # J_a^T J_a, entry (2, 2)
        t166 = (N12*N12)
        t167 = N11*N22 - t166
        t168 = -N01*N22 + N02*N12
        t169 = N01*N12 - N02*N11
        detN = N00*t167 + N01*t168 + N02*t169  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t167  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t168  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t169  # (J_a^T J_a)^-1, entry (0, 2)
        t170 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t170)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t171 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t171)  # (J_a^T J_a)^-1, entry (2, 2)
        t172 = -Fx + Q_x
        t173 = -Fy + Q_y
        t174 = -Mz + Q_alpha
        lam0 = Ninv00*t172 + Ninv01*t173 + Ninv02*t174  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t172 + Ninv11*t173 + Ninv12*t174  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t172 + Ninv12*t173 + Ninv22*t174  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0 + J_l2_y*lam1)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_x*lam0 + J_l3_y*lam1)  # force of actuator l3 (N)
        tau6 = w6*(J_l4_a*lam2 + J_l4_x*lam0 + J_l4_y*lam1)  # force of actuator l4 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t166 + 2.0*t170 + 2.0*t171)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 46
        a_upper1_x = cphi1*phidd1*t85 - t86*t90  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = aE1_y + t89  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        a_lower1_x = t115  # acceleration of the centre of lower part 1 (m/s^2)
        a_lower1_y = aB1_y - t116 - t117  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        t175 = 1.0/(E0*SA)
        u1 = t175*((0.5)*fs_lower1*l12 - fs_upper1*t85 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t176 = 1.0/k
        uJ1 = t176*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        a_upper2_x = cphi2*phidd2*t92 - t93*t97  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = aE2_y + t96  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        a_lower2_x = t122  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = aB2_y - t123 - t124  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        u2 = t175*((0.5)*fs_lower2*l22 - fs_upper2*t92 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t176*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        a_upper3_x = cphi3*phidd3*t99 - t100*t104  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = aE3_y + t103  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        a_lower3_x = t129  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = aB3_y - t130 - t131  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        u3 = t175*((0.5)*fs_lower3*l32 - fs_upper3*t99 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t176*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 46
        a_upper4_x = cphi4*phidd4*t106 - t107*t111  # acceleration of the centre of upper part 4 (m/s^2)
        a_upper4_y = aE4_y + t110  # acceleration of the centre of upper part 4 (m/s^2)
        # Eq. 47
        a_lower4_x = t136  # acceleration of the centre of lower part 4 (m/s^2)
        a_lower4_y = aB4_y - t137 - t138  # acceleration of the centre of lower part 4 (m/s^2)
        # Eq. 45
        fs_upper4 = m34*(a_upper4_x*sphi4 + cphi4*(-a_upper4_y - g))  # m34 s_4.(g - a_u) (N)
        fs_lower4 = m44*(a_lower4_x*sphi4 + cphi4*(-a_lower4_y - g))  # m44 s_4.(g - a_l) (N)
        u4 = t175*((0.5)*fs_lower4*l42 - fs_upper4*t106 - l4*tau6)  # axial deformation of strut 4 (m)
        # Eq. 48
        uJ4 = t176*(-fs_lower4 - fs_upper4)  # deformation of joint 4 (m)
        # Eq. 49
        t177 = 1.0/t165
        d_alpha = t177*(t161*(u1 + uJ1) + t162*(u2 + uJ2) + t163*(u3 + uJ3) + t164*(u4 + uJ4))  # angular deformation of the platform (rad)
        # payload
        tau1_fx = -Ninv00*t155 - Ninv01*w1  # d tau_q1 / d Fx, force at A (N/N)
        tau2_fx = -Ninv00*t156 - Ninv01*w2  # d tau_q2 / d Fx, force at A (N/N)
        tau3_fx = -J_l1_y*Ninv01*w3 - Ninv00*t157 - Ninv02*t161  # d tau_l1 / d Fx, force at A (N/N)
        tau4_fx = -J_l2_y*Ninv01*w4 - Ninv00*t158 - Ninv02*t162  # d tau_l2 / d Fx, force at A (N/N)
        tau5_fx = -J_l3_y*Ninv01*w5 - Ninv00*t159 - Ninv02*t163  # d tau_l3 / d Fx, force at A (N/N)
        tau6_fx = -J_l4_y*Ninv01*w6 - Ninv00*t160 - Ninv02*t164  # d tau_l4 / d Fx, force at A (N/N)
        t178 = t175*t177
        d_alpha_fx = -l1*t161*t178*tau3_fx - l2*t162*t178*tau4_fx - l3*t163*t178*tau5_fx - l4*t164*t178*tau6_fx  # d d_alpha / d Fx, force at A (rad/N)
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_q[3, i] = l2
        out_q[4, i] = l3
        out_q[5, i] = l4
        out_cb[0, i] = cb1
        out_cb[1, i] = cb2
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau[4, i] = tau5
        out_tau[5, i] = tau6
        out_tau_fx[0, i] = tau1_fx
        out_tau_fx[1, i] = tau2_fx
        out_tau_fx[2, i] = tau3_fx
        out_tau_fx[3, i] = tau4_fx
        out_tau_fx[4, i] = tau5_fx
        out_tau_fx[5, i] = tau6_fx
        out_d_alpha[0, i] = d_alpha
        out_d_alpha_fx[0, i] = d_alpha_fx
        out_cond[0, i] = cond_N
