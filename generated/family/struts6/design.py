"""Workspace maps and design sweeps: the full chain with the payload sensitivities.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49, the minimum-norm force distribution and its exact slopes with respect to a horizontal force at A.

Template: derive/codegen/backends/numba/kernel_module.py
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


@njit(parallel=True, cache=True, error_model="numpy")
def design_chain(p, pd, pdd, fext, theta, w, out_q, out_cb, out_tau, out_tau_fx, out_d_alpha, out_d_alpha_fx, out_cond):
    """As ``full_chain``, with the joint coordinates q (m), cos(beta_i) and the exact slopes of tau (N/N) and d_alpha (rad/N) per unit horizontal force Fx at A (tau and d_alpha are affine in Fx), in one pass: everything a workspace map point or a sample of a design sweep needs.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (92,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (8,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_q : (8, N) float64, written: joint coordinates q1, q2, l1, l2, l3, l4, l5, l6 (m)
    out_cb : (2, N) float64, written: cos(beta_1), cos(beta_2)
    out_tau : (8, N) float64, written: tau1..tau8 (N), 0 for inactive actuators
    out_tau_fx : (8, N) float64, written: d tau_j / d Fx for a force Fx at A (N/N)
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
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    w6 = w[5]
    w7 = w[6]
    w8 = w[7]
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
        # Eq. 15
        t68 = sb1*t48
        J_q1_x = -t68  # dq1/dx (m/m)
        t69 = sb2*t52
        J_q2_x = -t69  # dq2/dx (m/m)
        t70 = on11*t68 + on12*t69
        J_l1_x = -cphi1*t70 + sphi1  # dl1/dx (m/m)
        t71 = on11 + on12
        t72 = t71 - 1.0
        J_l1_y = cphi1*t72  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        t73 = on21*t68 + on22*t69
        J_l2_x = -cphi2*t73 + sphi2  # dl2/dx (m/m)
        t74 = on21 + on22
        t75 = t74 - 1.0
        J_l2_y = cphi2*t75  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        t76 = on31*t68 + on32*t69
        J_l3_x = -cphi3*t76 + sphi3  # dl3/dx (m/m)
        t77 = on31 + on32
        t78 = t77 - 1.0
        J_l3_y = cphi3*t78  # dl3/dy (m/m)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        t79 = on41*t68 + on42*t69
        J_l4_x = -cphi4*t79 + sphi4  # dl4/dx (m/m)
        t80 = on41 + on42
        t81 = t80 - 1.0
        J_l4_y = cphi4*t81  # dl4/dy (m/m)
        J_l4_a = -cphi4*t20 - sphi4*t23  # dl4/dalpha (m/rad)
        t82 = on51*t68 + on52*t69
        J_l5_x = -cphi5*t82 + sphi5  # dl5/dx (m/m)
        t83 = on51 + on52
        t84 = t83 - 1.0
        J_l5_y = cphi5*t84  # dl5/dy (m/m)
        J_l5_a = -cphi5*t26 - sphi5*t29  # dl5/dalpha (m/rad)
        t85 = on61*t68 + on62*t69
        J_l6_x = -cphi6*t85 + sphi6  # dl6/dx (m/m)
        t86 = on61 + on62
        t87 = t86 - 1.0
        J_l6_y = cphi6*t87  # dl6/dy (m/m)
        J_l6_a = -cphi6*t32 - sphi6*t35  # dl6/dalpha (m/rad)
        # Eq. 26
        t88 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t88 + t1*t88 + xdd  # acceleration of B1 (m/s^2)
        t89 = -ydd
        aB1_y = alphadd*t2 - t3*t88 - t4*t88 - t89  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t6*t88 + t7*t88 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t88 - t88*t9 - t89  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t88 + t13*t88 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t88 - t16*t88 - t89  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t88 + t19*t88 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t88 - t22*t88 - t89  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*t29 - t24*t88 + t25*t88 + xdd  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*t26 - t27*t88 - t28*t88 - t89  # acceleration of B5 (m/s^2)
        aB6_x = -alphadd*t35 - t30*t88 + t31*t88 + xdd  # acceleration of B6 (m/s^2)
        aB6_y = alphadd*t32 - t33*t88 - t34*t88 - t89  # acceleration of B6 (m/s^2)
        # Eq. 29
        t90 = 1.0/(cb1*cb1)
        bdd1 = bd1*t36*t49*t90 + t51*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t48*yd - t50*t90) - bd1*xd - t68*xdd - t89  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t91 = 1.0/(cb2*cb2)
        bdd2 = bd2*t39*t53*t91 + t55*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t52*yd - t54*t91) - bd2*xd - t69*xdd - t89  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t92 = cphi1*t41
        t93 = sphi1*t41
        t94 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t92 + aB1_y*t93 - phid1*t41*t56 + phid1*t92*(vB1_y - vE1_y) - t93*t94 - ld1*t57/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t95 = cphi2*t42
        t96 = sphi2*t42
        t97 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t95 + aB2_y*t96 - phid2*t42*t58 + phid2*t95*(vB2_y - vE2_y) - t96*t97 - ld2*t59/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t98 = cphi3*t43
        t99 = sphi3*t43
        t100 = on31*qdd1 + on32*qdd2
        phidd3 = aB3_x*t98 + aB3_y*t99 - phid3*t43*t60 + phid3*t98*(vB3_y - vE3_y) - t100*t99 - ld3*t61/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t101 = cphi4*t44
        t102 = sphi4*t44
        t103 = on41*qdd1 + on42*qdd2
        phidd4 = aB4_x*t101 + aB4_y*t102 + phid4*t101*(vB4_y - vE4_y) - phid4*t44*t62 - t102*t103 - ld4*t63/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        t104 = cphi5*t45
        t105 = sphi5*t45
        t106 = on51*qdd1 + on52*qdd2
        phidd5 = aB5_x*t104 + aB5_y*t105 + phid5*t104*(vB5_y - vE5_y) - phid5*t45*t64 - t105*t106 - ld5*t65/(l5*l5)  # d2 phi_5/dt2 (rad/s^2)
        t107 = cphi6*t46
        t108 = sphi6*t46
        t109 = on61*qdd1 + on62*qdd2
        phidd6 = aB6_x*t107 + aB6_y*t108 + phid6*t107*(vB6_y - vE6_y) - phid6*t46*t66 - t108*t109 - ld6*t67/(l6*l6)  # d2 phi_6/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t94  # acceleration of E_1 (m/s^2)
        aE2_y = t97  # acceleration of E_2 (m/s^2)
        aE3_y = t100  # acceleration of E_3 (m/s^2)
        aE4_y = t103  # acceleration of E_4 (m/s^2)
        aE5_y = t106  # acceleration of E_5 (m/s^2)
        aE6_y = t109  # acceleration of E_6 (m/s^2)
        # Eqs. 32-33
        t110 = g + qdd1
        F_slider1_y = -m11*t110  # inertial force on slider1 (N)
        t111 = g + qdd2
        F_slider2_y = -m12*t111  # inertial force on slider2 (N)
        # Eqs. 34-35
        t112 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t38 + bdd1*t112 + t110)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t110*t112  # inertial moment on link1 about its pivot (N m)
        t113 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t40 + bdd2*t113 + t111)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t111*t113  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t114 = aE1_y + g
        t115 = (0.5)*l11
        t116 = (phid1*phid1)
        t117 = cphi1*t116
        t118 = phidd1*sphi1
        t119 = t115*t117 + t115*t118
        F_upper1_y = -m31*(t114 + t119)  # inertial force on upper1 (N)
        t120 = sphi1*t115
        M_upper1 = -I31*phidd1 - m31*t114*t120  # inertial moment on upper1 about its pivot (N m)
        t121 = aE2_y + g
        t122 = (0.5)*l21
        t123 = (phid2*phid2)
        t124 = cphi2*t123
        t125 = phidd2*sphi2
        t126 = t122*t124 + t122*t125
        F_upper2_y = -m32*(t121 + t126)  # inertial force on upper2 (N)
        t127 = sphi2*t122
        M_upper2 = -I32*phidd2 - m32*t121*t127  # inertial moment on upper2 about its pivot (N m)
        t128 = aE3_y + g
        t129 = (0.5)*l31
        t130 = (phid3*phid3)
        t131 = cphi3*t130
        t132 = phidd3*sphi3
        t133 = t129*t131 + t129*t132
        F_upper3_y = -m33*(t128 + t133)  # inertial force on upper3 (N)
        t134 = sphi3*t129
        M_upper3 = -I33*phidd3 - m33*t128*t134  # inertial moment on upper3 about its pivot (N m)
        t135 = aE4_y + g
        t136 = (0.5)*l41
        t137 = (phid4*phid4)
        t138 = cphi4*t137
        t139 = phidd4*sphi4
        t140 = t136*t138 + t136*t139
        F_upper4_y = -m34*(t135 + t140)  # inertial force on upper4 (N)
        t141 = sphi4*t136
        M_upper4 = -I34*phidd4 - m34*t135*t141  # inertial moment on upper4 about its pivot (N m)
        t142 = aE5_y + g
        t143 = (0.5)*l51
        t144 = (phid5*phid5)
        t145 = cphi5*t144
        t146 = phidd5*sphi5
        t147 = t143*t145 + t143*t146
        F_upper5_y = -m35*(t142 + t147)  # inertial force on upper5 (N)
        t148 = sphi5*t143
        M_upper5 = -I35*phidd5 - m35*t142*t148  # inertial moment on upper5 about its pivot (N m)
        t149 = aE6_y + g
        t150 = (0.5)*l61
        t151 = (phid6*phid6)
        t152 = cphi6*t151
        t153 = phidd6*sphi6
        t154 = t150*t152 + t150*t153
        F_upper6_y = -m36*(t149 + t154)  # inertial force on upper6 (N)
        t155 = sphi6*t150
        M_upper6 = -I36*phidd6 - m36*t149*t155  # inertial moment on upper6 about its pivot (N m)
        # Eqs. 38-39
        t156 = (0.5)*l12
        t157 = sphi1*t156
        t158 = cphi1*t156
        t159 = aB1_x - phidd1*t158 + t116*t157
        F_lower1_x = -m41*t159  # inertial force on lower1 (N)
        t160 = t117*t156
        t161 = t118*t156
        t162 = aB1_y + g
        F_lower1_y = -m41*(-t160 - t161 + t162)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t158 - t157*t162)  # inertial moment on lower1 about its pivot (N m)
        t163 = (0.5)*l22
        t164 = sphi2*t163
        t165 = cphi2*t163
        t166 = aB2_x - phidd2*t165 + t123*t164
        F_lower2_x = -m42*t166  # inertial force on lower2 (N)
        t167 = t124*t163
        t168 = t125*t163
        t169 = aB2_y + g
        F_lower2_y = -m42*(-t167 - t168 + t169)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t165 - t164*t169)  # inertial moment on lower2 about its pivot (N m)
        t170 = (0.5)*l32
        t171 = sphi3*t170
        t172 = cphi3*t170
        t173 = aB3_x - phidd3*t172 + t130*t171
        F_lower3_x = -m43*t173  # inertial force on lower3 (N)
        t174 = t131*t170
        t175 = t132*t170
        t176 = aB3_y + g
        F_lower3_y = -m43*(-t174 - t175 + t176)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t172 - t171*t176)  # inertial moment on lower3 about its pivot (N m)
        t177 = (0.5)*l42
        t178 = sphi4*t177
        t179 = cphi4*t177
        t180 = aB4_x - phidd4*t179 + t137*t178
        F_lower4_x = -m44*t180  # inertial force on lower4 (N)
        t181 = t138*t177
        t182 = t139*t177
        t183 = aB4_y + g
        F_lower4_y = -m44*(-t181 - t182 + t183)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-aB4_x*t179 - t178*t183)  # inertial moment on lower4 about its pivot (N m)
        t184 = (0.5)*l52
        t185 = sphi5*t184
        t186 = cphi5*t184
        t187 = aB5_x - phidd5*t186 + t144*t185
        F_lower5_x = -m45*t187  # inertial force on lower5 (N)
        t188 = t145*t184
        t189 = t146*t184
        t190 = aB5_y + g
        F_lower5_y = -m45*(-t188 - t189 + t190)  # inertial force on lower5 (N)
        M_lower5 = -I45*phidd5 - m45*(-aB5_x*t186 - t185*t190)  # inertial moment on lower5 about its pivot (N m)
        t191 = (0.5)*l62
        t192 = sphi6*t191
        t193 = cphi6*t191
        t194 = aB6_x - phidd6*t193 + t151*t192
        F_lower6_x = -m46*t194  # inertial force on lower6 (N)
        t195 = t152*t191
        t196 = t153*t191
        t197 = aB6_y + g
        F_lower6_y = -m46*(-t195 - t196 + t197)  # inertial force on lower6 (N)
        M_lower6 = -I46*phidd6 - m46*(-aB6_x*t193 - t192*t197)  # inertial moment on lower6 about its pivot (N m)
        # Eqs. 40-41
        t198 = (0.5)*l0
        t199 = sa*t198
        t200 = ca*t198
        F_platform_x = -mN*(-alphadd*t200 + t199*t88 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t199 + g - t200*t88 - t89)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t199*(g + ydd) - t200*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t201 = t41*(cphi1 + sphi1*t70)
        t202 = t42*(cphi2 + sphi2*t73)
        t203 = t43*(cphi3 + sphi3*t76)
        t204 = t44*(cphi4 + sphi4*t79)
        t205 = t45*(cphi5 + sphi5*t82)
        t206 = t46*(cphi6 + sphi6*t85)
        Q_x = F_link1_y*sb1*t48 + F_link2_y*sb2*t52 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_lower5_x - F_lower6_x - F_platform_x + F_slider1_y*sb1*t48 + F_slider2_y*sb2*t52 + F_upper1_y*t70 + F_upper2_y*t73 + F_upper3_y*t76 + F_upper4_y*t79 + F_upper5_y*t82 + F_upper6_y*t85 - M_link1*t51 - M_link2*t55 - M_lower1*t201 - M_lower2*t202 - M_lower3*t203 - M_lower4*t204 - M_lower5*t205 - M_lower6*t206 - M_upper1*t201 - M_upper2*t202 - M_upper3*t203 - M_upper4*t204 - M_upper5*t205 - M_upper6*t206  # generalized force on x (N)
        t207 = -t72*t93
        t208 = -t75*t96
        t209 = -t78*t99
        t210 = -t102*t81
        t211 = -t105*t84
        t212 = -t108*t87
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_lower5_y - F_lower6_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t71 - F_upper2_y*t74 - F_upper3_y*t77 - F_upper4_y*t80 - F_upper5_y*t83 - F_upper6_y*t86 - M_lower1*t207 - M_lower2*t208 - M_lower3*t209 - M_lower4*t210 - M_lower5*t211 - M_lower6*t212 - M_upper1*t207 - M_upper2*t208 - M_upper3*t209 - M_upper4*t210 - M_upper5*t211 - M_upper6*t212  # generalized force on y (N)
        t213 = t41*(-cphi1*t5 + sphi1*t2)
        t214 = t42*(-cphi2*t11 + sphi2*t8)
        t215 = t43*(-cphi3*t17 + sphi3*t14)
        t216 = t44*(-cphi4*t23 + sphi4*t20)
        t217 = t45*(-cphi5*t29 + sphi5*t26)
        t218 = t46*(-cphi6*t35 + sphi6*t32)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 + F_lower4_x*t23 - F_lower4_y*t20 + F_lower5_x*t29 - F_lower5_y*t26 + F_lower6_x*t35 - F_lower6_y*t32 - M_lower1*t213 - M_lower2*t214 - M_lower3*t215 - M_lower4*t216 - M_lower5*t217 - M_lower6*t218 - M_platform - M_upper1*t213 - M_upper2*t214 - M_upper3*t215 - M_upper4*t216 - M_upper5*t217 - M_upper6*t218  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_l3_x*J_l3_x)*w5 + (J_l4_x*J_l4_x)*w6 + (J_l5_x*J_l5_x)*w7 + (J_l6_x*J_l6_x)*w8 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t219 = J_q1_x*w1
        t220 = J_q2_x*w2
        t221 = J_l1_x*w3
        t222 = J_l2_x*w4
        t223 = J_l3_x*w5
        t224 = J_l4_x*w6
        t225 = J_l5_x*w7
        t226 = J_l6_x*w8
        N01 = J_l1_y*t221 + J_l2_y*t222 + J_l3_y*t223 + J_l4_y*t224 + J_l5_y*t225 + J_l6_y*t226 + t219 + t220  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t221 + J_l2_a*t222 + J_l3_a*t223 + J_l4_a*t224 + J_l5_a*t225 + J_l6_a*t226  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + (J_l2_y*J_l2_y)*w4 + (J_l3_y*J_l3_y)*w5 + (J_l4_y*J_l4_y)*w6 + (J_l5_y*J_l5_y)*w7 + (J_l6_y*J_l6_y)*w8 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t227 = J_l1_a*w3
        t228 = J_l2_a*w4
        t229 = J_l3_a*w5
        t230 = J_l4_a*w6
        t231 = J_l5_a*w7
        t232 = J_l6_a*w8
        N12 = J_l1_y*t227 + J_l2_y*t228 + J_l3_y*t229 + J_l4_y*t230 + J_l5_y*t231 + J_l6_y*t232  # J_a^T J_a, entry (1, 2)
        t233 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5 + (J_l4_a*J_l4_a)*w6 + (J_l5_a*J_l5_a)*w7 + (J_l6_a*J_l6_a)*w8
        N22 = t233  # J_a^T J_a, entry (2, 2)
        t234 = (N12*N12)
        t235 = N11*N22 - t234
        t236 = -N01*N22 + N02*N12
        t237 = N01*N12 - N02*N11
        detN = N00*t235 + N01*t236 + N02*t237  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t235  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t236  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t237  # (J_a^T J_a)^-1, entry (0, 2)
        t238 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t238)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t239 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t239)  # (J_a^T J_a)^-1, entry (2, 2)
        t240 = -Fx + Q_x
        t241 = -Fy + Q_y
        t242 = -Mz + Q_alpha
        lam0 = Ninv00*t240 + Ninv01*t241 + Ninv02*t242  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t240 + Ninv11*t241 + Ninv12*t242  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t240 + Ninv12*t241 + Ninv22*t242  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0 + J_l2_y*lam1)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_x*lam0 + J_l3_y*lam1)  # force of actuator l3 (N)
        tau6 = w6*(J_l4_a*lam2 + J_l4_x*lam0 + J_l4_y*lam1)  # force of actuator l4 (N)
        tau7 = w7*(J_l5_a*lam2 + J_l5_x*lam0 + J_l5_y*lam1)  # force of actuator l5 (N)
        tau8 = w8*(J_l6_a*lam2 + J_l6_x*lam0 + J_l6_y*lam1)  # force of actuator l6 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t234 + 2.0*t238 + 2.0*t239)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 46
        a_upper1_x = cphi1*phidd1*t115 - t116*t120  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = aE1_y + t119  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        a_lower1_x = t159  # acceleration of the centre of lower part 1 (m/s^2)
        a_lower1_y = aB1_y - t160 - t161  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        t243 = 1.0/(E0*SA)
        u1 = t243*((0.5)*fs_lower1*l12 - fs_upper1*t115 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t244 = 1.0/k
        uJ1 = t244*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        a_upper2_x = cphi2*phidd2*t122 - t123*t127  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = aE2_y + t126  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        a_lower2_x = t166  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = aB2_y - t167 - t168  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        u2 = t243*((0.5)*fs_lower2*l22 - fs_upper2*t122 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t244*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        a_upper3_x = cphi3*phidd3*t129 - t130*t134  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = aE3_y + t133  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        a_lower3_x = t173  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = aB3_y - t174 - t175  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        u3 = t243*((0.5)*fs_lower3*l32 - fs_upper3*t129 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t244*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 46
        a_upper4_x = cphi4*phidd4*t136 - t137*t141  # acceleration of the centre of upper part 4 (m/s^2)
        a_upper4_y = aE4_y + t140  # acceleration of the centre of upper part 4 (m/s^2)
        # Eq. 47
        a_lower4_x = t180  # acceleration of the centre of lower part 4 (m/s^2)
        a_lower4_y = aB4_y - t181 - t182  # acceleration of the centre of lower part 4 (m/s^2)
        # Eq. 45
        fs_upper4 = m34*(a_upper4_x*sphi4 + cphi4*(-a_upper4_y - g))  # m34 s_4.(g - a_u) (N)
        fs_lower4 = m44*(a_lower4_x*sphi4 + cphi4*(-a_lower4_y - g))  # m44 s_4.(g - a_l) (N)
        u4 = t243*((0.5)*fs_lower4*l42 - fs_upper4*t136 - l4*tau6)  # axial deformation of strut 4 (m)
        # Eq. 48
        uJ4 = t244*(-fs_lower4 - fs_upper4)  # deformation of joint 4 (m)
        # Eq. 46
        a_upper5_x = cphi5*phidd5*t143 - t144*t148  # acceleration of the centre of upper part 5 (m/s^2)
        a_upper5_y = aE5_y + t147  # acceleration of the centre of upper part 5 (m/s^2)
        # Eq. 47
        a_lower5_x = t187  # acceleration of the centre of lower part 5 (m/s^2)
        a_lower5_y = aB5_y - t188 - t189  # acceleration of the centre of lower part 5 (m/s^2)
        # Eq. 45
        fs_upper5 = m35*(a_upper5_x*sphi5 + cphi5*(-a_upper5_y - g))  # m35 s_5.(g - a_u) (N)
        fs_lower5 = m45*(a_lower5_x*sphi5 + cphi5*(-a_lower5_y - g))  # m45 s_5.(g - a_l) (N)
        u5 = t243*((0.5)*fs_lower5*l52 - fs_upper5*t143 - l5*tau7)  # axial deformation of strut 5 (m)
        # Eq. 48
        uJ5 = t244*(-fs_lower5 - fs_upper5)  # deformation of joint 5 (m)
        # Eq. 46
        a_upper6_x = cphi6*phidd6*t150 - t151*t155  # acceleration of the centre of upper part 6 (m/s^2)
        a_upper6_y = aE6_y + t154  # acceleration of the centre of upper part 6 (m/s^2)
        # Eq. 47
        a_lower6_x = t194  # acceleration of the centre of lower part 6 (m/s^2)
        a_lower6_y = aB6_y - t195 - t196  # acceleration of the centre of lower part 6 (m/s^2)
        # Eq. 45
        fs_upper6 = m36*(a_upper6_x*sphi6 + cphi6*(-a_upper6_y - g))  # m36 s_6.(g - a_u) (N)
        fs_lower6 = m46*(a_lower6_x*sphi6 + cphi6*(-a_lower6_y - g))  # m46 s_6.(g - a_l) (N)
        u6 = t243*((0.5)*fs_lower6*l62 - fs_upper6*t150 - l6*tau8)  # axial deformation of strut 6 (m)
        # Eq. 48
        uJ6 = t244*(-fs_lower6 - fs_upper6)  # deformation of joint 6 (m)
        # Eq. 49
        t245 = 1.0/t233
        d_alpha = t245*(t227*(u1 + uJ1) + t228*(u2 + uJ2) + t229*(u3 + uJ3) + t230*(u4 + uJ4) + t231*(u5 + uJ5) + t232*(u6 + uJ6))  # angular deformation of the platform (rad)
        # payload
        tau1_fx = -Ninv00*t219 - Ninv01*w1  # d tau_q1 / d Fx, force at A (N/N)
        tau2_fx = -Ninv00*t220 - Ninv01*w2  # d tau_q2 / d Fx, force at A (N/N)
        tau3_fx = -J_l1_y*Ninv01*w3 - Ninv00*t221 - Ninv02*t227  # d tau_l1 / d Fx, force at A (N/N)
        tau4_fx = -J_l2_y*Ninv01*w4 - Ninv00*t222 - Ninv02*t228  # d tau_l2 / d Fx, force at A (N/N)
        tau5_fx = -J_l3_y*Ninv01*w5 - Ninv00*t223 - Ninv02*t229  # d tau_l3 / d Fx, force at A (N/N)
        tau6_fx = -J_l4_y*Ninv01*w6 - Ninv00*t224 - Ninv02*t230  # d tau_l4 / d Fx, force at A (N/N)
        tau7_fx = -J_l5_y*Ninv01*w7 - Ninv00*t225 - Ninv02*t231  # d tau_l5 / d Fx, force at A (N/N)
        tau8_fx = -J_l6_y*Ninv01*w8 - Ninv00*t226 - Ninv02*t232  # d tau_l6 / d Fx, force at A (N/N)
        t246 = t243*t245
        d_alpha_fx = -l1*t227*t246*tau3_fx - l2*t228*t246*tau4_fx - l3*t229*t246*tau5_fx - l4*t230*t246*tau6_fx - l5*t231*t246*tau7_fx - l6*t232*t246*tau8_fx  # d d_alpha / d Fx, force at A (rad/N)
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_q[3, i] = l2
        out_q[4, i] = l3
        out_q[5, i] = l4
        out_q[6, i] = l5
        out_q[7, i] = l6
        out_cb[0, i] = cb1
        out_cb[1, i] = cb2
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau[4, i] = tau5
        out_tau[5, i] = tau6
        out_tau[6, i] = tau7
        out_tau[7, i] = tau8
        out_tau_fx[0, i] = tau1_fx
        out_tau_fx[1, i] = tau2_fx
        out_tau_fx[2, i] = tau3_fx
        out_tau_fx[3, i] = tau4_fx
        out_tau_fx[4, i] = tau5_fx
        out_tau_fx[5, i] = tau6_fx
        out_tau_fx[6, i] = tau7_fx
        out_tau_fx[7, i] = tau8_fx
        out_d_alpha[0, i] = d_alpha
        out_d_alpha_fx[0, i] = d_alpha_fx
        out_cond[0, i] = cond_N
