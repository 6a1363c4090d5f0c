"""Flexible deformation of the struts and joints.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 44-49 (with Eqs. 1-31).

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
def deformation(p, pd, pdd, tau, theta, w, out_u, out_u_joint, out_U, out_d_alpha):
    """Strut deformations u_i (m, Eq. 45), joint deformations u^J_i (m, Eq. 48), compatibility U_i (m/rad, Eq. 44) and the least-squares angular deformation d_alpha (rad, Eq. 49) over the active struts, for given actuator forces tau.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    tau : (7, N) float64, rows (tau1, tau2, tau3, tau4, tau5, tau6, tau7)
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (7,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_u : (5, N) float64, written: u1..u5 (m)
    out_u_joint : (5, N) float64, written: uJ1..uJ5 (m)
    out_U : (5, N) float64, written: U1..U5 (m/rad)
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
        tau3 = tau[2, i]
        tau4 = tau[3, i]
        tau5 = tau[4, i]
        tau6 = tau[5, i]
        tau7 = tau[6, i]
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
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t32 = 1.0/L2
        sb2 = t32*(-t31 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t31 + on12*t31  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t31 + on22*t31  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t31 + on32*t31  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t31 + on42*t31  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t31 + on52*t31  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t33 = 1.0/l1
        sphi1 = -BE1_x*t33  # sin(phi_1)
        cphi1 = BE1_y*t33  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t34 = 1.0/l2
        sphi2 = -BE2_x*t34  # sin(phi_2)
        cphi2 = BE2_y*t34  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t35 = 1.0/l3
        sphi3 = -BE3_x*t35  # sin(phi_3)
        cphi3 = BE3_y*t35  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t36 = 1.0/l4
        sphi4 = -BE4_x*t36  # sin(phi_4)
        cphi4 = BE4_y*t36  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t37 = 1.0/l5
        sphi5 = -BE5_x*t37  # sin(phi_5)
        cphi5 = BE5_y*t37  # cos(phi_5)
        # Eq. 9
        t38 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t38  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t38  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t38  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t38  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*t27 - alphad*t28 - t38  # velocity of B5 (m/s)
        vB5_y = alphad*t24 - alphad*t25 + yd  # velocity of B5 (m/s)
        # Eq. 10
        t39 = 1.0/cb1
        t40 = cb1*yd - sb1*xd
        qd1 = t39*t40  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t30*t39*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t41 = 1.0/cb2
        t42 = cb2*yd - sb2*xd
        qd2 = t41*t42  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t32*t41*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        # Eq. 12
        t43 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t43  # strut 1 stretch rate (m/s)
        # Eq. 13
        t44 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t33*t44  # d phi_1/dt (rad/s)
        # Eq. 12
        t45 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t45  # strut 2 stretch rate (m/s)
        # Eq. 13
        t46 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t34*t46  # d phi_2/dt (rad/s)
        # Eq. 12
        t47 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t47  # strut 3 stretch rate (m/s)
        # Eq. 13
        t48 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t35*t48  # d phi_3/dt (rad/s)
        # Eq. 12
        t49 = sphi4*vB4_x
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + t49  # strut 4 stretch rate (m/s)
        # Eq. 13
        t50 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t36*t50  # d phi_4/dt (rad/s)
        # Eq. 12
        t51 = sphi5*vB5_x
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + t51  # strut 5 stretch rate (m/s)
        # Eq. 13
        t52 = cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y
        phid5 = t37*t52  # d phi_5/dt (rad/s)
        # Eq. 15
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        J_l4_a = -cphi4*t20 - sphi4*t23  # dl4/dalpha (m/rad)
        J_l5_a = -cphi5*t26 - sphi5*t29  # dl5/dalpha (m/rad)
        # Eq. 26
        t53 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t53 + t1*t53 + xdd  # acceleration of B1 (m/s^2)
        t54 = -ydd
        aB1_y = alphadd*t2 - t3*t53 - t4*t53 - t54  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t53*t6 + t53*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t53 - t53*t9 - t54  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t53 + t13*t53 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t53 - t16*t53 - t54  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t53 + t19*t53 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t53 - t22*t53 - t54  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*t29 - t24*t53 + t25*t53 + xdd  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*t26 - t27*t53 - t28*t53 - t54  # acceleration of B5 (m/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t39*yd - t40/(cb1*cb1)) - bd1*xd - sb1*t39*xdd - t54  # slider 1 acceleration (m/s^2)
        qdd2 = -bd2*sb2*(t41*yd - t42/(cb2*cb2)) - bd2*xd - sb2*t41*xdd - t54  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t55 = cphi1*t33
        t56 = sphi1*t33
        t57 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t55 + aB1_y*t56 - phid1*t33*t43 + phid1*t55*(vB1_y - vE1_y) - t56*t57 - ld1*t44/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t58 = cphi2*t34
        t59 = sphi2*t34
        t60 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t58 + aB2_y*t59 - phid2*t34*t45 + phid2*t58*(vB2_y - vE2_y) - t59*t60 - ld2*t46/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t61 = cphi3*t35
        t62 = sphi3*t35
        t63 = on31*qdd1 + on32*qdd2
        phidd3 = aB3_x*t61 + aB3_y*t62 - phid3*t35*t47 + phid3*t61*(vB3_y - vE3_y) - t62*t63 - ld3*t48/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t64 = cphi4*t36
        t65 = sphi4*t36
        t66 = on41*qdd1 + on42*qdd2
        phidd4 = aB4_x*t64 + aB4_y*t65 - phid4*t36*t49 + phid4*t64*(vB4_y - vE4_y) - t65*t66 - ld4*t50/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        t67 = cphi5*t37
        t68 = sphi5*t37
        t69 = on51*qdd1 + on52*qdd2
        phidd5 = aB5_x*t67 + aB5_y*t68 - phid5*t37*t51 + phid5*t67*(vB5_y - vE5_y) - t68*t69 - ld5*t52/(l5*l5)  # d2 phi_5/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t57  # acceleration of E_1 (m/s^2)
        aE2_y = t60  # acceleration of E_2 (m/s^2)
        aE3_y = t63  # acceleration of E_3 (m/s^2)
        aE4_y = t66  # acceleration of E_4 (m/s^2)
        aE5_y = t69  # acceleration of E_5 (m/s^2)
        # Eq. 46
        t70 = (0.5)*l11
        t71 = cphi1*t70
        t72 = (phid1*phid1)
        t73 = sphi1*t70
        a_upper1_x = phidd1*t71 - t72*t73  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = aE1_y + phidd1*t73 + t71*t72  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        t74 = (0.5)*l12
        t75 = t72*t74
        t76 = phidd1*t74
        a_lower1_x = aB1_x - cphi1*t76 + sphi1*t75  # acceleration of the centre of lower part 1 (m/s^2)
        a_lower1_y = aB1_y - cphi1*t75 - sphi1*t76  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        t77 = 1.0/(E0*SA)
        u1 = t77*((0.5)*fs_lower1*l12 - fs_upper1*t70 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t78 = 1.0/k
        uJ1 = t78*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        t79 = (0.5)*l21
        t80 = cphi2*t79
        t81 = (phid2*phid2)
        t82 = sphi2*t79
        a_upper2_x = phidd2*t80 - t81*t82  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = aE2_y + phidd2*t82 + t80*t81  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        t83 = (0.5)*l22
        t84 = t81*t83
        t85 = phidd2*t83
        a_lower2_x = aB2_x - cphi2*t85 + sphi2*t84  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = aB2_y - cphi2*t84 - sphi2*t85  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        u2 = t77*((0.5)*fs_lower2*l22 - fs_upper2*t79 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t78*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        t86 = (0.5)*l31
        t87 = cphi3*t86
        t88 = (phid3*phid3)
        t89 = sphi3*t86
        a_upper3_x = phidd3*t87 - t88*t89  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = aE3_y + phidd3*t89 + t87*t88  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        t90 = (0.5)*l32
        t91 = t88*t90
        t92 = phidd3*t90
        a_lower3_x = aB3_x - cphi3*t92 + sphi3*t91  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = aB3_y - cphi3*t91 - sphi3*t92  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        u3 = t77*((0.5)*fs_lower3*l32 - fs_upper3*t86 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t78*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 46
        t93 = (0.5)*l41
        t94 = cphi4*t93
        t95 = (phid4*phid4)
        t96 = sphi4*t93
        a_upper4_x = phidd4*t94 - t95*t96  # acceleration of the centre of upper part 4 (m/s^2)
        a_upper4_y = aE4_y + phidd4*t96 + t94*t95  # acceleration of the centre of upper part 4 (m/s^2)
        # Eq. 47
        t97 = (0.5)*l42
        t98 = t95*t97
        t99 = phidd4*t97
        a_lower4_x = aB4_x - cphi4*t99 + sphi4*t98  # acceleration of the centre of lower part 4 (m/s^2)
        a_lower4_y = aB4_y - cphi4*t98 - sphi4*t99  # acceleration of the centre of lower part 4 (m/s^2)
        # Eq. 45
        fs_upper4 = m34*(a_upper4_x*sphi4 + cphi4*(-a_upper4_y - g))  # m34 s_4.(g - a_u) (N)
        fs_lower4 = m44*(a_lower4_x*sphi4 + cphi4*(-a_lower4_y - g))  # m44 s_4.(g - a_l) (N)
        u4 = t77*((0.5)*fs_lower4*l42 - fs_upper4*t93 - l4*tau6)  # axial deformation of strut 4 (m)
        # Eq. 48
        uJ4 = t78*(-fs_lower4 - fs_upper4)  # deformation of joint 4 (m)
        # Eq. 46
        t100 = (0.5)*l51
        t101 = cphi5*t100
        t102 = (phid5*phid5)
        t103 = sphi5*t100
        a_upper5_x = phidd5*t101 - t102*t103  # acceleration of the centre of upper part 5 (m/s^2)
        a_upper5_y = aE5_y + phidd5*t103 + t101*t102  # acceleration of the centre of upper part 5 (m/s^2)
        # Eq. 47
        t104 = (0.5)*l52
        t105 = t102*t104
        t106 = phidd5*t104
        a_lower5_x = aB5_x - cphi5*t106 + sphi5*t105  # acceleration of the centre of lower part 5 (m/s^2)
        a_lower5_y = aB5_y - cphi5*t105 - sphi5*t106  # acceleration of the centre of lower part 5 (m/s^2)
        # Eq. 45
        fs_upper5 = m35*(a_upper5_x*sphi5 + cphi5*(-a_upper5_y - g))  # m35 s_5.(g - a_u) (N)
        fs_lower5 = m45*(a_lower5_x*sphi5 + cphi5*(-a_lower5_y - g))  # m45 s_5.(g - a_l) (N)
        u5 = t77*((0.5)*fs_lower5*l52 - fs_upper5*t100 - l5*tau7)  # axial deformation of strut 5 (m)
        # Eq. 48
        uJ5 = t78*(-fs_lower5 - fs_upper5)  # deformation of joint 5 (m)
        # Eq. 49
        d_alpha = (J_l1_a*w3*(u1 + uJ1) + J_l2_a*w4*(u2 + uJ2) + J_l3_a*w5*(u3 + uJ3) + J_l4_a*w6*(u4 + uJ4) + J_l5_a*w7*(u5 + uJ5))/((J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5 + (J_l4_a*J_l4_a)*w6 + (J_l5_a*J_l5_a)*w7)  # angular deformation of the platform (rad)
        # outputs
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
