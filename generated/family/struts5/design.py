"""Workspace maps and design sweeps: the full chain with the payload sensitivities.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49, the minimum-norm force distribution and its exact slopes with respect to a horizontal force at A.

Template: derive/codegen/backends/numba/kernel_module.py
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


@njit(parallel=True, cache=True, error_model="numpy")
def design_chain(p, pd, pdd, fext, theta, w, out_q, out_cb, out_tau, out_tau_fx, out_d_alpha, out_d_alpha_fx, out_cond):
    """As ``full_chain``, with the joint coordinates q (m), cos(beta_i) and the exact slopes of tau (N/N) and d_alpha (rad/N) per unit horizontal force Fx at A (tau and d_alpha are affine in Fx), in one pass: everything a workspace map point or a sample of a design sweep needs.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (7,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_q : (7, N) float64, written: joint coordinates q1, q2, l1, l2, l3, l4, l5 (m)
    out_cb : (2, N) float64, written: cos(beta_1), cos(beta_2)
    out_tau : (7, N) float64, written: tau1..tau7 (N), 0 for inactive actuators
    out_tau_fx : (7, N) float64, written: d tau_j / d Fx for a force Fx at A (N/N)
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
        # Eq. 15
        t69 = sb1*t41
        J_q1_x = -t69  # dq1/dx (m/m)
        t70 = sb2*t45
        J_q2_x = -t70  # dq2/dx (m/m)
        t71 = on11*t69
        t72 = on12*t70
        J_l1_x = -cphi1*t71 - cphi1*t72 + sphi1  # dl1/dx (m/m)
        t73 = on11 + on12
        t74 = t73 - 1.0
        J_l1_y = cphi1*t74  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        t75 = on21*t69
        t76 = on22*t70
        J_l2_x = -cphi2*t75 - cphi2*t76 + sphi2  # dl2/dx (m/m)
        t77 = on21 + on22
        t78 = t77 - 1.0
        J_l2_y = cphi2*t78  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        t79 = on31*t69
        t80 = on32*t70
        J_l3_x = -cphi3*t79 - cphi3*t80 + sphi3  # dl3/dx (m/m)
        t81 = on31 + on32
        t82 = t81 - 1.0
        J_l3_y = cphi3*t82  # dl3/dy (m/m)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        t83 = on41*t69
        t84 = on42*t70
        J_l4_x = -cphi4*t83 - cphi4*t84 + sphi4  # dl4/dx (m/m)
        t85 = on41 + on42
        t86 = t85 - 1.0
        J_l4_y = cphi4*t86  # dl4/dy (m/m)
        J_l4_a = -cphi4*t20 - sphi4*t23  # dl4/dalpha (m/rad)
        t87 = on51*t69
        t88 = on52*t70
        J_l5_x = -cphi5*t87 - cphi5*t88 + sphi5  # dl5/dx (m/m)
        t89 = on51 + on52
        t90 = t89 - 1.0
        J_l5_y = cphi5*t90  # dl5/dy (m/m)
        J_l5_a = -cphi5*t26 - sphi5*t29  # dl5/dalpha (m/rad)
        # Eq. 26
        t91 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t91 + t1*t91 + xdd  # acceleration of B1 (m/s^2)
        t92 = -ydd
        aB1_y = alphadd*t2 - t3*t91 - t4*t91 - t92  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t6*t91 + t7*t91 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t91 - t9*t91 - t92  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t91 + t13*t91 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t91 - t16*t91 - t92  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t91 + t19*t91 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t91 - t22*t91 - t92  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*t29 - t24*t91 + t25*t91 + xdd  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*t26 - t27*t91 - t28*t91 - t92  # acceleration of B5 (m/s^2)
        # Eq. 29
        t93 = 1.0/(cb1*cb1)
        bdd1 = bd1*t30*t42*t93 + t44*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t41*yd - t43*t93) - bd1*xd - t69*xdd - t92  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t94 = 1.0/(cb2*cb2)
        bdd2 = bd2*t33*t46*t94 + t48*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t45*yd - t47*t94) - bd2*xd - t70*xdd - t92  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t95 = on11*qdd1
        t96 = sphi1*t35
        t97 = on12*qdd2
        phidd1 = aB1_x*cphi1*t35 + aB1_y*sphi1*t35 + cphi1*phid1*t35*(-t50 - t51 + vB1_y) - phid1*t35*t49 - t95*t96 - t96*t97 - ld1*t52/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t98 = on21*qdd1
        t99 = sphi2*t36
        t100 = on22*qdd2
        phidd2 = aB2_x*cphi2*t36 + aB2_y*sphi2*t36 + cphi2*phid2*t36*(-t54 - t55 + vB2_y) - phid2*t36*t53 - t100*t99 - t98*t99 - ld2*t56/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t101 = on31*qdd1
        t102 = sphi3*t37
        t103 = on32*qdd2
        phidd3 = aB3_x*cphi3*t37 + aB3_y*sphi3*t37 + cphi3*phid3*t37*(-t58 - t59 + vB3_y) - phid3*t37*t57 - t101*t102 - t102*t103 - ld3*t60/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t104 = on41*qdd1
        t105 = sphi4*t38
        t106 = on42*qdd2
        phidd4 = aB4_x*cphi4*t38 + aB4_y*sphi4*t38 + cphi4*phid4*t38*(-t62 - t63 + vB4_y) - phid4*t38*t61 - t104*t105 - t105*t106 - ld4*t64/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        t107 = on51*qdd1
        t108 = sphi5*t39
        t109 = on52*qdd2
        phidd5 = aB5_x*cphi5*t39 + aB5_y*sphi5*t39 + cphi5*phid5*t39*(-t66 - t67 + vB5_y) - phid5*t39*t65 - t107*t108 - t108*t109 - ld5*t68/(l5*l5)  # d2 phi_5/dt2 (rad/s^2)
        # Eqs. 32-33
        t110 = g + qdd1
        F_slider1_y = -m11*t110  # inertial force on slider1 (N)
        t111 = g + qdd2
        F_slider2_y = -m12*t111  # inertial force on slider2 (N)
        # Eqs. 34-35
        t112 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t32 + bdd1*t112 + t110)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t110*t112  # inertial moment on link1 about its pivot (N m)
        t113 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t34 + bdd2*t113 + t111)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t111*t113  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t114 = t95 + t97
        t115 = g + t114
        t116 = (0.5)*l11
        t117 = (phid1*phid1)
        t118 = cphi1*t117
        t119 = phidd1*sphi1
        t120 = t116*t118 + t116*t119
        F_upper1_y = -m31*(t115 + t120)  # inertial force on upper1 (N)
        t121 = sphi1*t116
        M_upper1 = -I31*phidd1 - m31*t115*t121  # inertial moment on upper1 about its pivot (N m)
        t122 = t100 + t98
        t123 = g + t122
        t124 = (0.5)*l21
        t125 = (phid2*phid2)
        t126 = cphi2*t125
        t127 = phidd2*sphi2
        t128 = t124*t126 + t124*t127
        F_upper2_y = -m32*(t123 + t128)  # inertial force on upper2 (N)
        t129 = sphi2*t124
        M_upper2 = -I32*phidd2 - m32*t123*t129  # inertial moment on upper2 about its pivot (N m)
        t130 = t101 + t103
        t131 = g + t130
        t132 = (0.5)*l31
        t133 = (phid3*phid3)
        t134 = cphi3*t133
        t135 = phidd3*sphi3
        t136 = t132*t134 + t132*t135
        F_upper3_y = -m33*(t131 + t136)  # inertial force on upper3 (N)
        t137 = sphi3*t132
        M_upper3 = -I33*phidd3 - m33*t131*t137  # inertial moment on upper3 about its pivot (N m)
        t138 = t104 + t106
        t139 = g + t138
        t140 = (0.5)*l41
        t141 = (phid4*phid4)
        t142 = cphi4*t141
        t143 = phidd4*sphi4
        t144 = t140*t142 + t140*t143
        F_upper4_y = -m34*(t139 + t144)  # inertial force on upper4 (N)
        t145 = sphi4*t140
        M_upper4 = -I34*phidd4 - m34*t139*t145  # inertial moment on upper4 about its pivot (N m)
        t146 = t107 + t109
        t147 = g + t146
        t148 = (0.5)*l51
        t149 = (phid5*phid5)
        t150 = cphi5*t149
        t151 = phidd5*sphi5
        t152 = t148*t150 + t148*t151
        F_upper5_y = -m35*(t147 + t152)  # inertial force on upper5 (N)
        t153 = sphi5*t148
        M_upper5 = -I35*phidd5 - m35*t147*t153  # inertial moment on upper5 about its pivot (N m)
        # Eqs. 38-39
        t154 = (0.5)*l12
        t155 = sphi1*t154
        t156 = cphi1*t154
        t157 = aB1_x - phidd1*t156 + t117*t155
        F_lower1_x = -m41*t157  # inertial force on lower1 (N)
        t158 = t118*t154
        t159 = t119*t154
        t160 = aB1_y + g
        F_lower1_y = -m41*(-t158 - t159 + t160)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t156 - t155*t160)  # inertial moment on lower1 about its pivot (N m)
        t161 = (0.5)*l22
        t162 = sphi2*t161
        t163 = cphi2*t161
        t164 = aB2_x - phidd2*t163 + t125*t162
        F_lower2_x = -m42*t164  # inertial force on lower2 (N)
        t165 = t126*t161
        t166 = t127*t161
        t167 = aB2_y + g
        F_lower2_y = -m42*(-t165 - t166 + t167)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t163 - t162*t167)  # inertial moment on lower2 about its pivot (N m)
        t168 = (0.5)*l32
        t169 = sphi3*t168
        t170 = cphi3*t168
        t171 = aB3_x - phidd3*t170 + t133*t169
        F_lower3_x = -m43*t171  # inertial force on lower3 (N)
        t172 = t134*t168
        t173 = t135*t168
        t174 = aB3_y + g
        F_lower3_y = -m43*(-t172 - t173 + t174)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t170 - t169*t174)  # inertial moment on lower3 about its pivot (N m)
        t175 = (0.5)*l42
        t176 = sphi4*t175
        t177 = cphi4*t175
        t178 = aB4_x - phidd4*t177 + t141*t176
        F_lower4_x = -m44*t178  # inertial force on lower4 (N)
        t179 = t142*t175
        t180 = t143*t175
        t181 = aB4_y + g
        F_lower4_y = -m44*(-t179 - t180 + t181)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-aB4_x*t177 - t176*t181)  # inertial moment on lower4 about its pivot (N m)
        t182 = (0.5)*l52
        t183 = sphi5*t182
        t184 = cphi5*t182
        t185 = aB5_x - phidd5*t184 + t149*t183
        F_lower5_x = -m45*t185  # inertial force on lower5 (N)
        t186 = t150*t182
        t187 = t151*t182
        t188 = aB5_y + g
        F_lower5_y = -m45*(-t186 - t187 + t188)  # inertial force on lower5 (N)
        M_lower5 = -I45*phidd5 - m45*(-aB5_x*t184 - t183*t188)  # inertial moment on lower5 about its pivot (N m)
        # Eqs. 40-41
        t189 = (0.5)*l0
        t190 = sa*t189
        t191 = ca*t189
        F_platform_x = -mN*(-alphadd*t191 + t190*t91 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t190 + g - t191*t91 - t92)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t190*(g + ydd) - t191*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t192 = t35*(cphi1 + sphi1*t71 + sphi1*t72)
        t193 = t36*(cphi2 + sphi2*t75 + sphi2*t76)
        t194 = t37*(cphi3 + sphi3*t79 + sphi3*t80)
        t195 = t38*(cphi4 + sphi4*t83 + sphi4*t84)
        t196 = t39*(cphi5 + sphi5*t87 + sphi5*t88)
        Q_x = F_link1_y*sb1*t41 + F_link2_y*sb2*t45 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_lower5_x - F_platform_x + F_slider1_y*sb1*t41 + F_slider2_y*sb2*t45 + F_upper1_y*(t71 + t72) + F_upper2_y*(t75 + t76) + F_upper3_y*(t79 + t80) + F_upper4_y*(t83 + t84) + F_upper5_y*(t87 + t88) - M_link1*t44 - M_link2*t48 - M_lower1*t192 - M_lower2*t193 - M_lower3*t194 - M_lower4*t195 - M_lower5*t196 - M_upper1*t192 - M_upper2*t193 - M_upper3*t194 - M_upper4*t195 - M_upper5*t196  # generalized force on x (N)
        t197 = -t74*t96
        t198 = -t78*t99
        t199 = -t102*t82
        t200 = -t105*t86
        t201 = -t108*t90
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_lower5_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t73 - F_upper2_y*t77 - F_upper3_y*t81 - F_upper4_y*t85 - F_upper5_y*t89 - M_lower1*t197 - M_lower2*t198 - M_lower3*t199 - M_lower4*t200 - M_lower5*t201 - M_upper1*t197 - M_upper2*t198 - M_upper3*t199 - M_upper4*t200 - M_upper5*t201  # generalized force on y (N)
        t202 = t35*(-cphi1*t5 + sphi1*t2)
        t203 = t36*(-cphi2*t11 + sphi2*t8)
        t204 = t37*(-cphi3*t17 + sphi3*t14)
        t205 = t38*(-cphi4*t23 + sphi4*t20)
        t206 = t39*(-cphi5*t29 + sphi5*t26)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 + F_lower4_x*t23 - F_lower4_y*t20 + F_lower5_x*t29 - F_lower5_y*t26 - M_lower1*t202 - M_lower2*t203 - M_lower3*t204 - M_lower4*t205 - M_lower5*t206 - M_platform - M_upper1*t202 - M_upper2*t203 - M_upper3*t204 - M_upper4*t205 - M_upper5*t206  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_l3_x*J_l3_x)*w5 + (J_l4_x*J_l4_x)*w6 + (J_l5_x*J_l5_x)*w7 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t207 = J_q1_x*w1
        t208 = J_q2_x*w2
        t209 = J_l1_x*w3
        t210 = J_l2_x*w4
        t211 = J_l3_x*w5
        t212 = J_l4_x*w6
        t213 = J_l5_x*w7
        N01 = J_l1_y*t209 + J_l2_y*t210 + J_l3_y*t211 + J_l4_y*t212 + J_l5_y*t213 + t207 + t208  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t209 + J_l2_a*t210 + J_l3_a*t211 + J_l4_a*t212 + J_l5_a*t213  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + (J_l2_y*J_l2_y)*w4 + (J_l3_y*J_l3_y)*w5 + (J_l4_y*J_l4_y)*w6 + (J_l5_y*J_l5_y)*w7 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t214 = J_l1_a*w3
        t215 = J_l2_a*w4
        t216 = J_l3_a*w5
        t217 = J_l4_a*w6
        t218 = J_l5_a*w7
        N12 = J_l1_y*t214 + J_l2_y*t215 + J_l3_y*t216 + J_l4_y*t217 + J_l5_y*t218  # J_a^T J_a, entry (1, 2)
        t219 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5 + (J_l4_a*J_l4_a)*w6 + (J_l5_a*J_l5_a)*w7
        N22 = t219  # J_a^T J_a, entry (2, 2)
        t220 = (N12*N12)
        t221 = N11*N22 - t220
        t222 = -N01*N22 + N02*N12
        t223 = N01*N12 - N02*N11
        detN = N00*t221 + N01*t222 + N02*t223  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t221  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t222  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t223  # (J_a^T J_a)^-1, entry (0, 2)
        t224 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t224)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t225 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t225)  # (J_a^T J_a)^-1, entry (2, 2)
        t226 = -Fx + Q_x
        t227 = -Fy + Q_y
        t228 = -Mz + Q_alpha
        lam0 = Ninv00*t226 + Ninv01*t227 + Ninv02*t228  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t226 + Ninv11*t227 + Ninv12*t228  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t226 + Ninv12*t227 + Ninv22*t228  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0 + J_l2_y*lam1)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_x*lam0 + J_l3_y*lam1)  # force of actuator l3 (N)
        tau6 = w6*(J_l4_a*lam2 + J_l4_x*lam0 + J_l4_y*lam1)  # force of actuator l4 (N)
        tau7 = w7*(J_l5_a*lam2 + J_l5_x*lam0 + J_l5_y*lam1)  # force of actuator l5 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t220 + 2.0*t224 + 2.0*t225)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 46
        a_upper1_x = cphi1*phidd1*t116 - t117*t121  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = t114 + t120  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        a_lower1_x = t157  # acceleration of the centre of lower part 1 (m/s^2)
        a_lower1_y = aB1_y - t158 - t159  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        t229 = 1.0/(E0*SA)
        u1 = t229*((0.5)*fs_lower1*l12 - fs_upper1*t116 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t230 = 1.0/k
        uJ1 = t230*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        a_upper2_x = cphi2*phidd2*t124 - t125*t129  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = t122 + t128  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        a_lower2_x = t164  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = aB2_y - t165 - t166  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        u2 = t229*((0.5)*fs_lower2*l22 - fs_upper2*t124 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t230*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        a_upper3_x = cphi3*phidd3*t132 - t133*t137  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = t130 + t136  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        a_lower3_x = t171  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = aB3_y - t172 - t173  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        u3 = t229*((0.5)*fs_lower3*l32 - fs_upper3*t132 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t230*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 46
        a_upper4_x = cphi4*phidd4*t140 - t141*t145  # acceleration of the centre of upper part 4 (m/s^2)
        a_upper4_y = t138 + t144  # acceleration of the centre of upper part 4 (m/s^2)
        # Eq. 47
        a_lower4_x = t178  # acceleration of the centre of lower part 4 (m/s^2)
        a_lower4_y = aB4_y - t179 - t180  # acceleration of the centre of lower part 4 (m/s^2)
        # Eq. 45
        fs_upper4 = m34*(a_upper4_x*sphi4 + cphi4*(-a_upper4_y - g))  # m34 s_4.(g - a_u) (N)
        fs_lower4 = m44*(a_lower4_x*sphi4 + cphi4*(-a_lower4_y - g))  # m44 s_4.(g - a_l) (N)
        u4 = t229*((0.5)*fs_lower4*l42 - fs_upper4*t140 - l4*tau6)  # axial deformation of strut 4 (m)
        # Eq. 48
        uJ4 = t230*(-fs_lower4 - fs_upper4)  # deformation of joint 4 (m)
        # Eq. 46
        a_upper5_x = cphi5*phidd5*t148 - t149*t153  # acceleration of the centre of upper part 5 (m/s^2)
        a_upper5_y = t146 + t152  # acceleration of the centre of upper part 5 (m/s^2)
        # Eq. 47
        a_lower5_x = t185  # acceleration of the centre of lower part 5 (m/s^2)
        a_lower5_y = aB5_y - t186 - t187  # acceleration of the centre of lower part 5 (m/s^2)
        # Eq. 45
        fs_upper5 = m35*(a_upper5_x*sphi5 + cphi5*(-a_upper5_y - g))  # m35 s_5.(g - a_u) (N)
        fs_lower5 = m45*(a_lower5_x*sphi5 + cphi5*(-a_lower5_y - g))  # m45 s_5.(g - a_l) (N)
        u5 = t229*((0.5)*fs_lower5*l52 - fs_upper5*t148 - l5*tau7)  # axial deformation of strut 5 (m)
        # Eq. 48
        uJ5 = t230*(-fs_lower5 - fs_upper5)  # deformation of joint 5 (m)
        # Eq. 49
        t231 = 1.0/t219
        d_alpha = t231*(t214*(u1 + uJ1) + t215*(u2 + uJ2) + t216*(u3 + uJ3) + t217*(u4 + uJ4) + t218*(u5 + uJ5))  # angular deformation of the platform (rad)
        # payload
        tau1_fx = -Ninv00*t207 - Ninv01*w1  # d tau_q1 / d Fx, force at A (N/N)
        tau2_fx = -Ninv00*t208 - Ninv01*w2  # d tau_q2 / d Fx, force at A (N/N)
        tau3_fx = -J_l1_y*Ninv01*w3 - Ninv00*t209 - Ninv02*t214  # d tau_l1 / d Fx, force at A (N/N)
        tau4_fx = -J_l2_y*Ninv01*w4 - Ninv00*t210 - Ninv02*t215  # d tau_l2 / d Fx, force at A (N/N)
        tau5_fx = -J_l3_y*Ninv01*w5 - Ninv00*t211 - Ninv02*t216  # d tau_l3 / d Fx, force at A (N/N)
        tau6_fx = -J_l4_y*Ninv01*w6 - Ninv00*t212 - Ninv02*t217  # d tau_l4 / d Fx, force at A (N/N)
        tau7_fx = -J_l5_y*Ninv01*w7 - Ninv00*t213 - Ninv02*t218  # d tau_l5 / d Fx, force at A (N/N)
        t232 = t229*t231
        d_alpha_fx = -l1*t214*t232*tau3_fx - l2*t215*t232*tau4_fx - l3*t216*t232*tau5_fx - l4*t217*t232*tau6_fx - l5*t218*t232*tau7_fx  # d d_alpha / d Fx, force at A (rad/N)
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_q[3, i] = l2
        out_q[4, i] = l3
        out_q[5, i] = l4
        out_q[6, i] = l5
        out_cb[0, i] = cb1
        out_cb[1, i] = cb2
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau[4, i] = tau5
        out_tau[5, i] = tau6
        out_tau[6, i] = tau7
        out_tau_fx[0, i] = tau1_fx
        out_tau_fx[1, i] = tau2_fx
        out_tau_fx[2, i] = tau3_fx
        out_tau_fx[3, i] = tau4_fx
        out_tau_fx[4, i] = tau5_fx
        out_tau_fx[5, i] = tau6_fx
        out_tau_fx[6, i] = tau7_fx
        out_d_alpha[0, i] = d_alpha
        out_d_alpha_fx[0, i] = d_alpha_fx
        out_cond[0, i] = cond_N
