"""Flexible deformation of the struts and joints.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 44-49 (with Eqs. 1-31).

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
def deformation(p, pd, pdd, tau, theta, w, out_u, out_u_joint, out_U, out_d_alpha):
    """Strut deformations u_i (m, Eq. 45), joint deformations u^J_i (m, Eq. 48), compatibility U_i (m/rad, Eq. 44) and the least-squares angular deformation d_alpha (rad, Eq. 49) over the active struts, for given actuator forces tau.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    tau : (8, N) float64, rows (tau1, tau2, tau3, tau4, tau5, tau6, tau7, tau8)
    theta : (92,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (8,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_u : (6, N) float64, written: u1..u6 (m)
    out_u_joint : (6, N) float64, written: uJ1..uJ6 (m)
    out_U : (6, N) float64, written: U1..U6 (m/rad)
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
        tau3 = tau[2, i]
        tau4 = tau[3, i]
        tau5 = tau[4, i]
        tau6 = tau[5, i]
        tau7 = tau[6, i]
        tau8 = tau[7, i]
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
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t38 = 1.0/L2
        sb2 = t38*(-t37 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t37  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t39 = 1.0/l1
        sphi1 = -BE1_x*t39  # sin(phi_1)
        cphi1 = BE1_y*t39  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t37  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t40 = 1.0/l2
        sphi2 = -BE2_x*t40  # sin(phi_2)
        cphi2 = BE2_y*t40  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t37  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t41 = 1.0/l3
        sphi3 = -BE3_x*t41  # sin(phi_3)
        cphi3 = BE3_y*t41  # cos(phi_3)
        BE4_x = -B4_x + a4x + (0.5)*d*on42 - on41*t37  # E_4 - B4 (m)
        BE4_y = -B4_y + a4y + on41*q1 + on42*q2  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t42 = 1.0/l4
        sphi4 = -BE4_x*t42  # sin(phi_4)
        cphi4 = BE4_y*t42  # cos(phi_4)
        BE5_x = -B5_x + a5x + (0.5)*d*on52 - on51*t37  # E_5 - B5 (m)
        BE5_y = -B5_y + a5y + on51*q1 + on52*q2  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t43 = 1.0/l5
        sphi5 = -BE5_x*t43  # sin(phi_5)
        cphi5 = BE5_y*t43  # cos(phi_5)
        BE6_x = -B6_x + a6x + (0.5)*d*on62 - on61*t37  # E_6 - B6 (m)
        BE6_y = -B6_y + a6y + on61*q1 + on62*q2  # E_6 - B6 (m)
        # Eqs. 6-8
        l6 = math.sqrt((BE6_x*BE6_x) + (BE6_y*BE6_y))  # strut 6 length (m)
        # Eq. 3
        t44 = 1.0/l6
        sphi6 = -BE6_x*t44  # sin(phi_6)
        cphi6 = BE6_y*t44  # cos(phi_6)
        # Eq. 9
        t45 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t45  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t45  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t45  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t45  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*t27 - alphad*t28 - t45  # velocity of B5 (m/s)
        vB5_y = alphad*t24 - alphad*t25 + yd  # velocity of B5 (m/s)
        vB6_x = -alphad*t33 - alphad*t34 - t45  # velocity of B6 (m/s)
        vB6_y = alphad*t30 - alphad*t31 + yd  # velocity of B6 (m/s)
        # Eq. 10
        t46 = 1.0/cb1
        t47 = cb1*yd - sb1*xd
        qd1 = t46*t47  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t36*t46*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t48 = 1.0/cb2
        t49 = cb2*yd - sb2*xd
        qd2 = t48*t49  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t38*t48*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t50 = sphi1*vB1_x
        t51 = on11*qd1
        t52 = on12*qd2
        ld1 = cphi1*t51 + cphi1*t52 - cphi1*vB1_y + t50  # strut 1 stretch rate (m/s)
        # Eq. 13
        t53 = cphi1*vB1_x - sphi1*t51 - sphi1*t52 + sphi1*vB1_y
        phid1 = t39*t53  # d phi_1/dt (rad/s)
        # Eq. 12
        t54 = sphi2*vB2_x
        t55 = on21*qd1
        t56 = on22*qd2
        ld2 = cphi2*t55 + cphi2*t56 - cphi2*vB2_y + t54  # strut 2 stretch rate (m/s)
        # Eq. 13
        t57 = cphi2*vB2_x - sphi2*t55 - sphi2*t56 + sphi2*vB2_y
        phid2 = t40*t57  # d phi_2/dt (rad/s)
        # Eq. 12
        t58 = sphi3*vB3_x
        t59 = on31*qd1
        t60 = on32*qd2
        ld3 = cphi3*t59 + cphi3*t60 - cphi3*vB3_y + t58  # strut 3 stretch rate (m/s)
        # Eq. 13
        t61 = cphi3*vB3_x - sphi3*t59 - sphi3*t60 + sphi3*vB3_y
        phid3 = t41*t61  # d phi_3/dt (rad/s)
        # Eq. 12
        t62 = sphi4*vB4_x
        t63 = on41*qd1
        t64 = on42*qd2
        ld4 = cphi4*t63 + cphi4*t64 - cphi4*vB4_y + t62  # strut 4 stretch rate (m/s)
        # Eq. 13
        t65 = cphi4*vB4_x - sphi4*t63 - sphi4*t64 + sphi4*vB4_y
        phid4 = t42*t65  # d phi_4/dt (rad/s)
        # Eq. 12
        t66 = sphi5*vB5_x
        t67 = on51*qd1
        t68 = on52*qd2
        ld5 = cphi5*t67 + cphi5*t68 - cphi5*vB5_y + t66  # strut 5 stretch rate (m/s)
        # Eq. 13
        t69 = cphi5*vB5_x - sphi5*t67 - sphi5*t68 + sphi5*vB5_y
        phid5 = t43*t69  # d phi_5/dt (rad/s)
        # Eq. 12
        t70 = sphi6*vB6_x
        t71 = on61*qd1
        t72 = on62*qd2
        ld6 = cphi6*t71 + cphi6*t72 - cphi6*vB6_y + t70  # strut 6 stretch rate (m/s)
        # Eq. 13
        t73 = cphi6*vB6_x - sphi6*t71 - sphi6*t72 + sphi6*vB6_y
        phid6 = t44*t73  # d phi_6/dt (rad/s)
        # Eq. 15
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        J_l4_a = -cphi4*t20 - sphi4*t23  # dl4/dalpha (m/rad)
        J_l5_a = -cphi5*t26 - sphi5*t29  # dl5/dalpha (m/rad)
        J_l6_a = -cphi6*t32 - sphi6*t35  # dl6/dalpha (m/rad)
        # Eq. 26
        t74 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t74 + t1*t74 + xdd  # acceleration of B1 (m/s^2)
        t75 = -ydd
        aB1_y = alphadd*t2 - t3*t74 - t4*t74 - t75  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t6*t74 + t7*t74 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t74 - t74*t9 - t75  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t74 + t13*t74 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t74 - t16*t74 - t75  # acceleration of B3 (m/s^2)
        aB4_x = -alphadd*t23 - t18*t74 + t19*t74 + xdd  # acceleration of B4 (m/s^2)
        aB4_y = alphadd*t20 - t21*t74 - t22*t74 - t75  # acceleration of B4 (m/s^2)
        aB5_x = -alphadd*t29 - t24*t74 + t25*t74 + xdd  # acceleration of B5 (m/s^2)
        aB5_y = alphadd*t26 - t27*t74 - t28*t74 - t75  # acceleration of B5 (m/s^2)
        aB6_x = -alphadd*t35 - t30*t74 + t31*t74 + xdd  # acceleration of B6 (m/s^2)
        aB6_y = alphadd*t32 - t33*t74 - t34*t74 - t75  # acceleration of B6 (m/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t46*yd - t47/(cb1*cb1)) - bd1*xd - sb1*t46*xdd - t75  # slider 1 acceleration (m/s^2)
        qdd2 = -bd2*sb2*(t48*yd - t49/(cb2*cb2)) - bd2*xd - sb2*t48*xdd - t75  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t76 = on11*qdd1
        t77 = sphi1*t39
        t78 = on12*qdd2
        phidd1 = aB1_x*cphi1*t39 + aB1_y*sphi1*t39 + cphi1*phid1*t39*(-t51 - t52 + vB1_y) - phid1*t39*t50 - t76*t77 - t77*t78 - ld1*t53/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t79 = on21*qdd1
        t80 = sphi2*t40
        t81 = on22*qdd2
        phidd2 = aB2_x*cphi2*t40 + aB2_y*sphi2*t40 + cphi2*phid2*t40*(-t55 - t56 + vB2_y) - phid2*t40*t54 - t79*t80 - t80*t81 - ld2*t57/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t82 = on31*qdd1
        t83 = sphi3*t41
        t84 = on32*qdd2
        phidd3 = aB3_x*cphi3*t41 + aB3_y*sphi3*t41 + cphi3*phid3*t41*(-t59 - t60 + vB3_y) - phid3*t41*t58 - t82*t83 - t83*t84 - ld3*t61/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        t85 = on41*qdd1
        t86 = sphi4*t42
        t87 = on42*qdd2
        phidd4 = aB4_x*cphi4*t42 + aB4_y*sphi4*t42 + cphi4*phid4*t42*(-t63 - t64 + vB4_y) - phid4*t42*t62 - t85*t86 - t86*t87 - ld4*t65/(l4*l4)  # d2 phi_4/dt2 (rad/s^2)
        t88 = on51*qdd1
        t89 = sphi5*t43
        t90 = on52*qdd2
        phidd5 = aB5_x*cphi5*t43 + aB5_y*sphi5*t43 + cphi5*phid5*t43*(-t67 - t68 + vB5_y) - phid5*t43*t66 - t88*t89 - t89*t90 - ld5*t69/(l5*l5)  # d2 phi_5/dt2 (rad/s^2)
        t91 = on61*qdd1
        t92 = sphi6*t44
        t93 = on62*qdd2
        phidd6 = aB6_x*cphi6*t44 + aB6_y*sphi6*t44 + cphi6*phid6*t44*(-t71 - t72 + vB6_y) - phid6*t44*t70 - t91*t92 - t92*t93 - ld6*t73/(l6*l6)  # d2 phi_6/dt2 (rad/s^2)
        # Eq. 46
        t94 = (0.5)*l11
        t95 = cphi1*t94
        t96 = (phid1*phid1)
        t97 = sphi1*t94
        a_upper1_x = phidd1*t95 - t96*t97  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = phidd1*t97 + t76 + t78 + t95*t96  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        t98 = (0.5)*l12
        t99 = t96*t98
        t100 = phidd1*t98
        a_lower1_x = aB1_x - cphi1*t100 + sphi1*t99  # acceleration of the centre of lower part 1 (m/s^2)
        a_lower1_y = aB1_y - cphi1*t99 - sphi1*t100  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        t101 = 1.0/(E0*SA)
        u1 = t101*((0.5)*fs_lower1*l12 - fs_upper1*t94 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t102 = 1.0/k
        uJ1 = t102*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        t103 = (0.5)*l21
        t104 = cphi2*t103
        t105 = (phid2*phid2)
        t106 = sphi2*t103
        a_upper2_x = phidd2*t104 - t105*t106  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = phidd2*t106 + t104*t105 + t79 + t81  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        t107 = (0.5)*l22
        t108 = t105*t107
        t109 = phidd2*t107
        a_lower2_x = aB2_x - cphi2*t109 + sphi2*t108  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = aB2_y - cphi2*t108 - sphi2*t109  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        u2 = t101*((0.5)*fs_lower2*l22 - fs_upper2*t103 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t102*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        t110 = (0.5)*l31
        t111 = cphi3*t110
        t112 = (phid3*phid3)
        t113 = sphi3*t110
        a_upper3_x = phidd3*t111 - t112*t113  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = phidd3*t113 + t111*t112 + t82 + t84  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        t114 = (0.5)*l32
        t115 = t112*t114
        t116 = phidd3*t114
        a_lower3_x = aB3_x - cphi3*t116 + sphi3*t115  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = aB3_y - cphi3*t115 - sphi3*t116  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        u3 = t101*((0.5)*fs_lower3*l32 - fs_upper3*t110 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t102*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 46
        t117 = (0.5)*l41
        t118 = cphi4*t117
        t119 = (phid4*phid4)
        t120 = sphi4*t117
        a_upper4_x = phidd4*t118 - t119*t120  # acceleration of the centre of upper part 4 (m/s^2)
        a_upper4_y = phidd4*t120 + t118*t119 + t85 + t87  # acceleration of the centre of upper part 4 (m/s^2)
        # Eq. 47
        t121 = (0.5)*l42
        t122 = t119*t121
        t123 = phidd4*t121
        a_lower4_x = aB4_x - cphi4*t123 + sphi4*t122  # acceleration of the centre of lower part 4 (m/s^2)
        a_lower4_y = aB4_y - cphi4*t122 - sphi4*t123  # acceleration of the centre of lower part 4 (m/s^2)
        # Eq. 45
        fs_upper4 = m34*(a_upper4_x*sphi4 + cphi4*(-a_upper4_y - g))  # m34 s_4.(g - a_u) (N)
        fs_lower4 = m44*(a_lower4_x*sphi4 + cphi4*(-a_lower4_y - g))  # m44 s_4.(g - a_l) (N)
        u4 = t101*((0.5)*fs_lower4*l42 - fs_upper4*t117 - l4*tau6)  # axial deformation of strut 4 (m)
        # Eq. 48
        uJ4 = t102*(-fs_lower4 - fs_upper4)  # deformation of joint 4 (m)
        # Eq. 46
        t124 = (0.5)*l51
        t125 = cphi5*t124
        t126 = (phid5*phid5)
        t127 = sphi5*t124
        a_upper5_x = phidd5*t125 - t126*t127  # acceleration of the centre of upper part 5 (m/s^2)
        a_upper5_y = phidd5*t127 + t125*t126 + t88 + t90  # acceleration of the centre of upper part 5 (m/s^2)
        # Eq. 47
        t128 = (0.5)*l52
        t129 = t126*t128
        t130 = phidd5*t128
        a_lower5_x = aB5_x - cphi5*t130 + sphi5*t129  # acceleration of the centre of lower part 5 (m/s^2)
        a_lower5_y = aB5_y - cphi5*t129 - sphi5*t130  # acceleration of the centre of lower part 5 (m/s^2)
        # Eq. 45
        fs_upper5 = m35*(a_upper5_x*sphi5 + cphi5*(-a_upper5_y - g))  # m35 s_5.(g - a_u) (N)
        fs_lower5 = m45*(a_lower5_x*sphi5 + cphi5*(-a_lower5_y - g))  # m45 s_5.(g - a_l) (N)
        u5 = t101*((0.5)*fs_lower5*l52 - fs_upper5*t124 - l5*tau7)  # axial deformation of strut 5 (m)
        # Eq. 48
        uJ5 = t102*(-fs_lower5 - fs_upper5)  # deformation of joint 5 (m)
        # Eq. 46
        t131 = (0.5)*l61
        t132 = cphi6*t131
        t133 = (phid6*phid6)
        t134 = sphi6*t131
        a_upper6_x = phidd6*t132 - t133*t134  # acceleration of the centre of upper part 6 (m/s^2)
        a_upper6_y = phidd6*t134 + t132*t133 + t91 + t93  # acceleration of the centre of upper part 6 (m/s^2)
        # Eq. 47
        t135 = (0.5)*l62
        t136 = t133*t135
        t137 = phidd6*t135
        a_lower6_x = aB6_x - cphi6*t137 + sphi6*t136  # acceleration of the centre of lower part 6 (m/s^2)
        a_lower6_y = aB6_y - cphi6*t136 - sphi6*t137  # acceleration of the centre of lower part 6 (m/s^2)
        # Eq. 45
        fs_upper6 = m36*(a_upper6_x*sphi6 + cphi6*(-a_upper6_y - g))  # m36 s_6.(g - a_u) (N)
        fs_lower6 = m46*(a_lower6_x*sphi6 + cphi6*(-a_lower6_y - g))  # m46 s_6.(g - a_l) (N)
        u6 = t101*((0.5)*fs_lower6*l62 - fs_upper6*t131 - l6*tau8)  # axial deformation of strut 6 (m)
        # Eq. 48
        uJ6 = t102*(-fs_lower6 - fs_upper6)  # deformation of joint 6 (m)
        # Eq. 49
        d_alpha = (J_l1_a*w3*(u1 + uJ1) + J_l2_a*w4*(u2 + uJ2) + J_l3_a*w5*(u3 + uJ3) + J_l4_a*w6*(u4 + uJ4) + J_l5_a*w7*(u5 + uJ5) + J_l6_a*w8*(u6 + uJ6))/((J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5 + (J_l4_a*J_l4_a)*w6 + (J_l5_a*J_l5_a)*w7 + (J_l6_a*J_l6_a)*w8)  # angular deformation of the platform (rad)
        # outputs
        out_u[0, i] = u1
        out_u[1, i] = u2
        out_u[2, i] = u3
        out_u[3, i] = u4
        out_u[4, i] = u5
        out_u[5, i] = u6
        out_u_joint[0, i] = uJ1
        out_u_joint[1, i] = uJ2
        out_u_joint[2, i] = uJ3
        out_u_joint[3, i] = uJ4
        out_u_joint[4, i] = uJ5
        out_u_joint[5, i] = uJ6
        out_U[0, i] = J_l1_a
        out_U[1, i] = J_l2_a
        out_U[2, i] = J_l3_a
        out_U[3, i] = J_l4_a
        out_U[4, i] = J_l5_a
        out_U[5, i] = J_l6_a
        out_d_alpha[0, i] = d_alpha
