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

    Operations per sample of the emitted expressions: 523 additions, 828 multiplications, 16 divisions, 10 square roots, 2 sines and cosines.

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
        rB6_x = b6x*ca - b6y*sa  # R b_6: B_6 - A in the base frame (m)
        rB6_y = b6x*sa + b6y*ca  # R b_6: B_6 - A in the base frame (m)
        B6_x = rB6_x + x  # position of strut 6's platform joint B_6 (m)
        B6_y = rB6_y + y  # position of strut 6's platform joint B_6 (m)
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
        E6_x = a6x - on61*t1 + on62*t1  # upper joint E_6 of strut 6 (m)
        E6_y = a6y + on61*q1 + on62*q2  # upper joint E_6 of strut 6 (m)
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
        BE6_x = -B6_x + E6_x  # E_6 - B6 (m)
        BE6_y = -B6_y + E6_y  # E_6 - B6 (m)
        # Eqs. 6-8
        l6 = math.sqrt((BE6_x*BE6_x) + (BE6_y*BE6_y))  # strut 6 length (m)
        # Eq. 3
        t10 = 1.0/l6
        sphi6 = -BE6_x*t10  # sin(phi_6)
        cphi6 = BE6_y*t10  # cos(phi_6)
        # Eq. 9
        t11 = -xd
        vB1_x = -alphad*rB1_y - t11  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t11  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t11  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*rB4_y - t11  # velocity of B4 (m/s)
        vB4_y = alphad*rB4_x + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*rB5_y - t11  # velocity of B5 (m/s)
        vB5_y = alphad*rB5_x + yd  # velocity of B5 (m/s)
        vB6_x = -alphad*rB6_y - t11  # velocity of B6 (m/s)
        vB6_y = alphad*rB6_x + yd  # velocity of B6 (m/s)
        # Eq. 10
        t12 = 1.0/cb1
        t13 = sb1*xd
        t14 = cb1*yd - t13
        qd1 = t12*t14  # slider 1 rate (m/s)
        # Eq. 11
        t15 = t0*t12
        bd1 = t15*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t16 = 1.0/cb2
        t17 = sb2*xd
        t18 = cb2*yd - t17
        qd2 = t16*t18  # slider 2 rate (m/s)
        # Eq. 11
        t19 = t16*t3
        bd2 = t19*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        vE6_y = on61*qd1 + on62*qd2  # rate of E_6 (m/s)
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
        # Eq. 12
        ld6 = -cphi6*vB6_y + cphi6*vE6_y + sphi6*vB6_x  # strut 6 stretch rate (m/s)
        # Eq. 13
        phid6 = t10*(cphi6*vB6_x + sphi6*vB6_y - sphi6*vE6_y)  # d phi_6/dt (rad/s)
        # Eq. 15
        t20 = sb1*t12
        J_q1_x = -t20  # dq1/dx (m/m)
        t21 = sb2*t16
        J_q2_x = -t21  # dq2/dx (m/m)
        t22 = on11*t20 + on12*t21
        J_l1_x = -cphi1*t22 + sphi1  # dl1/dx (m/m)
        t23 = on11 + on12
        t24 = t23 - 1.0
        J_l1_y = cphi1*t24  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        t25 = on21*t20 + on22*t21
        J_l2_x = -cphi2*t25 + sphi2  # dl2/dx (m/m)
        t26 = on21 + on22
        t27 = t26 - 1.0
        J_l2_y = cphi2*t27  # dl2/dy (m/m)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        t28 = on31*t20 + on32*t21
        J_l3_x = -cphi3*t28 + sphi3  # dl3/dx (m/m)
        t29 = on31 + on32
        t30 = t29 - 1.0
        J_l3_y = cphi3*t30  # dl3/dy (m/m)
        J_l3_a = -cphi3*rB3_x - rB3_y*sphi3  # dl3/dalpha (m/rad)
        t31 = on41*t20 + on42*t21
        J_l4_x = -cphi4*t31 + sphi4  # dl4/dx (m/m)
        t32 = on41 + on42
        t33 = t32 - 1.0
        J_l4_y = cphi4*t33  # dl4/dy (m/m)
        J_l4_a = -cphi4*rB4_x - rB4_y*sphi4  # dl4/dalpha (m/rad)
        t34 = on51*t20 + on52*t21
        J_l5_x = -cphi5*t34 + sphi5  # dl5/dx (m/m)
        t35 = on51 + on52
        t36 = t35 - 1.0
        J_l5_y = cphi5*t36  # dl5/dy (m/m)
        J_l5_a = -cphi5*rB5_x - rB5_y*sphi5  # dl5/dalpha (m/rad)
        t37 = on61*t20 + on62*t21
        J_l6_x = -cphi6*t37 + sphi6  # dl6/dx (m/m)
        t38 = on61 + on62
        t39 = t38 - 1.0
        J_l6_y = cphi6*t39  # dl6/dy (m/m)
        J_l6_a = -cphi6*rB6_x - rB6_y*sphi6  # dl6/dalpha (m/rad)
        # Eq. 26
        t40 = -xdd
        t41 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t41 - t40  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t41 + ydd  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*rB2_y - rB2_x*t41 - t40  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*rB2_x - rB2_y*t41 + ydd  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*rB3_y - rB3_x*t41 - t40  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*rB3_x - rB3_y*t41 + ydd  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*rB4_y - rB4_x*t41 - t40  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*rB4_x - rB4_y*t41 + ydd  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*rB5_y - rB5_x*t41 - t40  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*rB5_x - rB5_y*t41 + ydd  # acceleration of B5 (m/s^2)
        aB6_x = -alphadd*rB6_y - rB6_x*t41 - t40  # acceleration of B6 (m/s^2)
        aB6_y = alphadd*rB6_x - rB6_y*t41 + ydd  # acceleration of B6 (m/s^2)
        # Eq. 29
        t42 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t13*t42 + t15*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t43 = -ydd
        qdd1 = -bd1*sb1*(t12*yd - t14*t42) - bd1*xd - t20*xdd - t43  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t44 = 1.0/(cb2*cb2)
        bdd2 = bd2*t17*t3*t44 + t19*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t16*yd - t18*t44) - bd2*xd - t21*xdd - t43  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        aE2_y = on21*qdd1 + on22*qdd2  # acceleration of E_2 (m/s^2)
        aE3_y = on31*qdd1 + on32*qdd2  # acceleration of E_3 (m/s^2)
        aE4_y = on41*qdd1 + on42*qdd2  # acceleration of E_4 (m/s^2)
        aE5_y = on51*qdd1 + on52*qdd2  # acceleration of E_5 (m/s^2)
        aE6_y = on61*qdd1 + on62*qdd2  # acceleration of E_6 (m/s^2)
        # Eq. 30
        t45 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t45)  # d2 phi_1/dt2 (rad/s^2)
        t46 = aB2_x*cphi2
        phidd2 = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y - aE2_y) + t46)  # d2 phi_2/dt2 (rad/s^2)
        t47 = aB3_x*cphi3
        phidd3 = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y - aE3_y) + t47)  # d2 phi_3/dt2 (rad/s^2)
        t48 = aB4_x*cphi4
        phidd4 = t8*(-2.0*ld4*phid4 + sphi4*(aB4_y - aE4_y) + t48)  # d2 phi_4/dt2 (rad/s^2)
        t49 = aB5_x*cphi5
        phidd5 = t9*(-2.0*ld5*phid5 + sphi5*(aB5_y - aE5_y) + t49)  # d2 phi_5/dt2 (rad/s^2)
        t50 = aB6_x*cphi6
        phidd6 = t10*(-2.0*ld6*phid6 + sphi6*(aB6_y - aE6_y) + t50)  # d2 phi_6/dt2 (rad/s^2)
        # Eqs. 32-33
        t51 = g + qdd1
        F_slider1_y = -m11*t51  # inertial force on slider1 (N)
        t52 = g + qdd2
        F_slider2_y = -m12*t52  # inertial force on slider2 (N)
        # Eqs. 34-35
        t53 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t53 + t51)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t51*t53  # inertial moment on link1 about its pivot (N m)
        t54 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t54 + t52)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t52*t54  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t55 = (0.5)*(phid1*phid1)
        t56 = l11*t55
        t57 = (0.5)*l11
        t58 = phidd1*sphi1
        t59 = aE1_y + g
        F_upper1_y = -m31*(cphi1*t56 + t57*t58 + t59)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t57*t59  # inertial moment on upper1 about its pivot (N m)
        t60 = (0.5)*(phid2*phid2)
        t61 = l21*t60
        t62 = (0.5)*l21
        t63 = phidd2*sphi2
        t64 = aE2_y + g
        F_upper2_y = -m32*(cphi2*t61 + t62*t63 + t64)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t62*t64  # inertial moment on upper2 about its pivot (N m)
        t65 = (0.5)*(phid3*phid3)
        t66 = l31*t65
        t67 = (0.5)*l31
        t68 = phidd3*sphi3
        t69 = aE3_y + g
        F_upper3_y = -m33*(cphi3*t66 + t67*t68 + t69)  # inertial force on upper3 (N)
        M_upper3 = -I33*phidd3 - m33*sphi3*t67*t69  # inertial moment on upper3 about its pivot (N m)
        t70 = (0.5)*(phid4*phid4)
        t71 = l41*t70
        t72 = (0.5)*l41
        t73 = phidd4*sphi4
        t74 = aE4_y + g
        F_upper4_y = -m34*(cphi4*t71 + t72*t73 + t74)  # inertial force on upper4 (N)
        M_upper4 = -I34*phidd4 - m34*sphi4*t72*t74  # inertial moment on upper4 about its pivot (N m)
        t75 = (0.5)*(phid5*phid5)
        t76 = l51*t75
        t77 = (0.5)*l51
        t78 = phidd5*sphi5
        t79 = aE5_y + g
        F_upper5_y = -m35*(cphi5*t76 + t77*t78 + t79)  # inertial force on upper5 (N)
        M_upper5 = -I35*phidd5 - m35*sphi5*t77*t79  # inertial moment on upper5 about its pivot (N m)
        t80 = (0.5)*(phid6*phid6)
        t81 = l61*t80
        t82 = (0.5)*l61
        t83 = phidd6*sphi6
        t84 = aE6_y + g
        F_upper6_y = -m36*(cphi6*t81 + t82*t83 + t84)  # inertial force on upper6 (N)
        M_upper6 = -I36*phidd6 - m36*sphi6*t82*t84  # inertial moment on upper6 about its pivot (N m)
        # Eqs. 38-39
        t85 = l12*t55
        t86 = (0.5)*l12
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t86 + sphi1*t85)  # inertial force on lower1 (N)
        t87 = aB1_y + g
        F_lower1_y = -m41*(-cphi1*t85 - t58*t86 + t87)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-sphi1*t86*t87 - t45*t86)  # inertial moment on lower1 about its pivot (N m)
        t88 = l22*t60
        t89 = (0.5)*l22
        F_lower2_x = -m42*(aB2_x - cphi2*phidd2*t89 + sphi2*t88)  # inertial force on lower2 (N)
        t90 = aB2_y + g
        F_lower2_y = -m42*(-cphi2*t88 - t63*t89 + t90)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-sphi2*t89*t90 - t46*t89)  # inertial moment on lower2 about its pivot (N m)
        t91 = l32*t65
        t92 = (0.5)*l32
        F_lower3_x = -m43*(aB3_x - cphi3*phidd3*t92 + sphi3*t91)  # inertial force on lower3 (N)
        t93 = aB3_y + g
        F_lower3_y = -m43*(-cphi3*t91 - t68*t92 + t93)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-sphi3*t92*t93 - t47*t92)  # inertial moment on lower3 about its pivot (N m)
        t94 = l42*t70
        t95 = (0.5)*l42
        F_lower4_x = -m44*(aB4_x - cphi4*phidd4*t95 + sphi4*t94)  # inertial force on lower4 (N)
        t96 = aB4_y + g
        F_lower4_y = -m44*(-cphi4*t94 - t73*t95 + t96)  # inertial force on lower4 (N)
        M_lower4 = -I44*phidd4 - m44*(-sphi4*t95*t96 - t48*t95)  # inertial moment on lower4 about its pivot (N m)
        t97 = l52*t75
        t98 = (0.5)*l52
        F_lower5_x = -m45*(aB5_x - cphi5*phidd5*t98 + sphi5*t97)  # inertial force on lower5 (N)
        t99 = aB5_y + g
        F_lower5_y = -m45*(-cphi5*t97 - t78*t98 + t99)  # inertial force on lower5 (N)
        M_lower5 = -I45*phidd5 - m45*(-sphi5*t98*t99 - t49*t98)  # inertial moment on lower5 about its pivot (N m)
        t100 = l62*t80
        t101 = (0.5)*l62
        F_lower6_x = -m46*(aB6_x - cphi6*phidd6*t101 + sphi6*t100)  # inertial force on lower6 (N)
        t102 = aB6_y + g
        F_lower6_y = -m46*(-cphi6*t100 - t101*t83 + t102)  # inertial force on lower6 (N)
        M_lower6 = -I46*phidd6 - m46*(-sphi6*t101*t102 - t101*t50)  # inertial moment on lower6 about its pivot (N m)
        # Eqs. 40-41
        t103 = (0.5)*l0
        t104 = sa*t103
        t105 = ca*t103
        F_platform_x = -mN*(-alphadd*t105 + t104*t41 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t104 + g - t105*t41 - t43)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t104*(g + ydd) - t105*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t106 = t5*(M_lower1 + M_upper1)
        t107 = t6*(M_lower2 + M_upper2)
        t108 = t7*(M_lower3 + M_upper3)
        t109 = t8*(M_lower4 + M_upper4)
        t110 = t9*(M_lower5 + M_upper5)
        t111 = t10*(M_lower6 + M_upper6)
        Q_x = F_link1_y*sb1*t12 + F_link2_y*sb2*t16 - F_lower1_x - F_lower2_x - F_lower3_x - F_lower4_x - F_lower5_x - F_lower6_x - F_platform_x + F_slider1_y*sb1*t12 + F_slider2_y*sb2*t16 + F_upper1_y*t22 + F_upper2_y*t25 + F_upper3_y*t28 + F_upper4_y*t31 + F_upper5_y*t34 + F_upper6_y*t37 - M_link1*t15 - M_link2*t19 - t106*(cphi1 + sphi1*t22) - t107*(cphi2 + sphi2*t25) - t108*(cphi3 + sphi3*t28) - t109*(cphi4 + sphi4*t31) - t110*(cphi5 + sphi5*t34) - t111*(cphi6 + sphi6*t37)  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_lower4_y - F_lower5_y - F_lower6_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t23 - F_upper2_y*t26 - F_upper3_y*t29 - F_upper4_y*t32 - F_upper5_y*t35 - F_upper6_y*t38 + sphi1*t106*t24 + sphi2*t107*t27 + sphi3*t108*t30 + sphi4*t109*t33 + sphi5*t110*t36 + sphi6*t111*t39  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x + F_lower2_x*rB2_y - F_lower2_y*rB2_x + F_lower3_x*rB3_y - F_lower3_y*rB3_x + F_lower4_x*rB4_y - F_lower4_y*rB4_x + F_lower5_x*rB5_y - F_lower5_y*rB5_x + F_lower6_x*rB6_y - F_lower6_y*rB6_x - M_platform - t106*(-cphi1*rB1_y + rB1_x*sphi1) - t107*(-cphi2*rB2_y + rB2_x*sphi2) - t108*(-cphi3*rB3_y + rB3_x*sphi3) - t109*(-cphi4*rB4_y + rB4_x*sphi4) - t110*(-cphi5*rB5_y + rB5_x*sphi5) - t111*(-cphi6*rB6_y + rB6_x*sphi6)  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_l3_x*J_l3_x)*w5 + (J_l4_x*J_l4_x)*w6 + (J_l5_x*J_l5_x)*w7 + (J_l6_x*J_l6_x)*w8 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t112 = J_q1_x*w1
        t113 = J_q2_x*w2
        t114 = J_l1_x*w3
        t115 = J_l2_x*w4
        t116 = J_l3_x*w5
        t117 = J_l4_x*w6
        t118 = J_l5_x*w7
        t119 = J_l6_x*w8
        N01 = J_l1_y*t114 + J_l2_y*t115 + J_l3_y*t116 + J_l4_y*t117 + J_l5_y*t118 + J_l6_y*t119 + t112 + t113  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t114 + J_l2_a*t115 + J_l3_a*t116 + J_l4_a*t117 + J_l5_a*t118 + J_l6_a*t119  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + (J_l2_y*J_l2_y)*w4 + (J_l3_y*J_l3_y)*w5 + (J_l4_y*J_l4_y)*w6 + (J_l5_y*J_l5_y)*w7 + (J_l6_y*J_l6_y)*w8 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t120 = J_l1_a*w3
        t121 = J_l2_a*w4
        t122 = J_l3_a*w5
        t123 = J_l4_a*w6
        t124 = J_l5_a*w7
        t125 = J_l6_a*w8
        N12 = J_l1_y*t120 + J_l2_y*t121 + J_l3_y*t122 + J_l4_y*t123 + J_l5_y*t124 + J_l6_y*t125  # J_a^T J_a, entry (1, 2)
        t126 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5 + (J_l4_a*J_l4_a)*w6 + (J_l5_a*J_l5_a)*w7 + (J_l6_a*J_l6_a)*w8
        N22 = t126  # J_a^T J_a, entry (2, 2)
        t127 = (N12*N12)
        t128 = N11*N22 - t127
        t129 = -N01*N22 + N02*N12
        t130 = N01*N12 - N02*N11
        detN = N00*t128 + N01*t129 + N02*t130  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t128  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t129  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t130  # (J_a^T J_a)^-1, entry (0, 2)
        t131 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t131)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t132 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t132)  # (J_a^T J_a)^-1, entry (2, 2)
        t133 = -Fx + Q_x
        t134 = -Fy + Q_y
        t135 = -Mz + Q_alpha
        lam0 = Ninv00*t133 + Ninv01*t134 + Ninv02*t135  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t133 + Ninv11*t134 + Ninv12*t135  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t133 + Ninv12*t134 + Ninv22*t135  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0 + J_l2_y*lam1)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_x*lam0 + J_l3_y*lam1)  # force of actuator l3 (N)
        tau6 = w6*(J_l4_a*lam2 + J_l4_x*lam0 + J_l4_y*lam1)  # force of actuator l4 (N)
        tau7 = w7*(J_l5_a*lam2 + J_l5_x*lam0 + J_l5_y*lam1)  # force of actuator l5 (N)
        tau8 = w8*(J_l6_a*lam2 + J_l6_x*lam0 + J_l6_y*lam1)  # force of actuator l6 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t127 + 2.0*t131 + 2.0*t132)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 45
        t136 = cphi1*g
        fs_upper1 = m31*(-aE1_y*cphi1 - t136 - t56)  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(aB1_x*sphi1 - aB1_y*cphi1 - t136 + t85)  # m41 s_1.(g - a_l) (N)
        t137 = 1.0/(E0*SA)
        u1 = t137*((0.5)*fs_lower1*l12 - fs_upper1*t57 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t138 = 1.0/k
        uJ1 = t138*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 45
        t139 = cphi2*g
        fs_upper2 = m32*(-aE2_y*cphi2 - t139 - t61)  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(aB2_x*sphi2 - aB2_y*cphi2 - t139 + t88)  # m42 s_2.(g - a_l) (N)
        u2 = t137*((0.5)*fs_lower2*l22 - fs_upper2*t62 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t138*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 45
        t140 = cphi3*g
        fs_upper3 = m33*(-aE3_y*cphi3 - t140 - t66)  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(aB3_x*sphi3 - aB3_y*cphi3 - t140 + t91)  # m43 s_3.(g - a_l) (N)
        u3 = t137*((0.5)*fs_lower3*l32 - fs_upper3*t67 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t138*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 45
        t141 = cphi4*g
        fs_upper4 = m34*(-aE4_y*cphi4 - t141 - t71)  # m34 s_4.(g - a_u) (N)
        fs_lower4 = m44*(aB4_x*sphi4 - aB4_y*cphi4 - t141 + t94)  # m44 s_4.(g - a_l) (N)
        u4 = t137*((0.5)*fs_lower4*l42 - fs_upper4*t72 - l4*tau6)  # axial deformation of strut 4 (m)
        # Eq. 48
        uJ4 = t138*(-fs_lower4 - fs_upper4)  # deformation of joint 4 (m)
        # Eq. 45
        t142 = cphi5*g
        fs_upper5 = m35*(-aE5_y*cphi5 - t142 - t76)  # m35 s_5.(g - a_u) (N)
        fs_lower5 = m45*(aB5_x*sphi5 - aB5_y*cphi5 - t142 + t97)  # m45 s_5.(g - a_l) (N)
        u5 = t137*((0.5)*fs_lower5*l52 - fs_upper5*t77 - l5*tau7)  # axial deformation of strut 5 (m)
        # Eq. 48
        uJ5 = t138*(-fs_lower5 - fs_upper5)  # deformation of joint 5 (m)
        # Eq. 45
        t143 = cphi6*g
        fs_upper6 = m36*(-aE6_y*cphi6 - t143 - t81)  # m36 s_6.(g - a_u) (N)
        fs_lower6 = m46*(aB6_x*sphi6 - aB6_y*cphi6 + t100 - t143)  # m46 s_6.(g - a_l) (N)
        u6 = t137*((0.5)*fs_lower6*l62 - fs_upper6*t82 - l6*tau8)  # axial deformation of strut 6 (m)
        # Eq. 48
        uJ6 = t138*(-fs_lower6 - fs_upper6)  # deformation of joint 6 (m)
        # Eq. 49
        t144 = 1.0/t126
        d_alpha = t144*(t120*(u1 + uJ1) + t121*(u2 + uJ2) + t122*(u3 + uJ3) + t123*(u4 + uJ4) + t124*(u5 + uJ5) + t125*(u6 + uJ6))  # angular deformation of the platform (rad)
        # payload
        tau1_fx = -Ninv00*t112 - Ninv01*w1  # d tau_q1 / d Fx, force at A (N/N)
        tau2_fx = -Ninv00*t113 - Ninv01*w2  # d tau_q2 / d Fx, force at A (N/N)
        tau3_fx = -J_l1_y*Ninv01*w3 - Ninv00*t114 - Ninv02*t120  # d tau_l1 / d Fx, force at A (N/N)
        tau4_fx = -J_l2_y*Ninv01*w4 - Ninv00*t115 - Ninv02*t121  # d tau_l2 / d Fx, force at A (N/N)
        tau5_fx = -J_l3_y*Ninv01*w5 - Ninv00*t116 - Ninv02*t122  # d tau_l3 / d Fx, force at A (N/N)
        tau6_fx = -J_l4_y*Ninv01*w6 - Ninv00*t117 - Ninv02*t123  # d tau_l4 / d Fx, force at A (N/N)
        tau7_fx = -J_l5_y*Ninv01*w7 - Ninv00*t118 - Ninv02*t124  # d tau_l5 / d Fx, force at A (N/N)
        tau8_fx = -J_l6_y*Ninv01*w8 - Ninv00*t119 - Ninv02*t125  # d tau_l6 / d Fx, force at A (N/N)
        t145 = t137*t144
        d_alpha_fx = -l1*t120*t145*tau3_fx - l2*t121*t145*tau4_fx - l3*t122*t145*tau5_fx - l4*t123*t145*tau6_fx - l5*t124*t145*tau7_fx - l6*t125*t145*tau8_fx  # d d_alpha / d Fx, force at A (rad/N)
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
