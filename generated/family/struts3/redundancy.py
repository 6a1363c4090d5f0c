"""What every balancing force distribution needs, in one pass.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49, the minimum-norm force distribution, the projector onto null(J_a^T) and d_alpha affine in tau.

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
def redundancy_chain(p, pd, pdd, fext, theta, w, out_tau, out_P, out_a0, out_b, out_cond):
    """Minimum-norm actuator forces tau (N), the orthogonal projector P onto the null space of J_a^T (joint order; every balancing tau is tau + P mu), the coefficients of d_alpha = a0 + b . tau (Eq. 49; b of q1, q2 is 0) and the Frobenius condition number of J_a^T J_a, in one pass.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_tau : (5, N) float64, written: tau1..tau5 (N), 0 for inactive actuators
    out_P : (15, N) float64, written: P upper triangle row by row: (q1,q1), (q1,q2), ..., (l3,l3)
    out_a0 : (1, N) float64, written: d_alpha at tau = 0 (rad)
    out_b : (3, N) float64, written: d d_alpha / d tau of l1, l2, l3 (rad/N)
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
        # Eq. 2
        t18 = 1.0/L1
        t19 = (0.5)*d
        sb1 = t18*(t19 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t20 = L1*cb1
        q1 = t20 + y  # slider 1 position (m)
        # Eq. 2
        t21 = 1.0/L2
        sb2 = t21*(-t19 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t22 = L2*cb2
        q2 = t22 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t19 + on12*t19  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t19 + on22*t19  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t19 + on32*t19  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t23 = 1.0/l1
        sphi1 = -BE1_x*t23  # sin(phi_1)
        cphi1 = BE1_y*t23  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t24 = 1.0/l2
        sphi2 = -BE2_x*t24  # sin(phi_2)
        cphi2 = BE2_y*t24  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t25 = 1.0/l3
        sphi3 = -BE3_x*t25  # sin(phi_3)
        cphi3 = BE3_y*t25  # cos(phi_3)
        # Eq. 9
        t26 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t26  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t26  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t26  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        # Eq. 10
        t27 = 1.0/cb1
        t28 = sb1*xd
        t29 = cb1*yd - t28
        qd1 = t27*t29  # slider 1 rate (m/s)
        # Eq. 11
        t30 = t18*t27
        bd1 = t30*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t31 = 1.0/cb2
        t32 = sb2*xd
        t33 = cb2*yd - t32
        qd2 = t31*t33  # slider 2 rate (m/s)
        # Eq. 11
        t34 = t21*t31
        bd2 = t34*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        # Eq. 12
        t35 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t35  # strut 1 stretch rate (m/s)
        # Eq. 13
        t36 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t23*t36  # d phi_1/dt (rad/s)
        # Eq. 12
        t37 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t37  # strut 2 stretch rate (m/s)
        # Eq. 13
        t38 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t24*t38  # d phi_2/dt (rad/s)
        # Eq. 12
        t39 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t39  # strut 3 stretch rate (m/s)
        # Eq. 13
        t40 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t25*t40  # d phi_3/dt (rad/s)
        # Eq. 15
        t41 = sb1*t27
        J_q1_x = -t41  # dq1/dx (m/m)
        t42 = sb2*t31
        J_q2_x = -t42  # dq2/dx (m/m)
        t43 = on11*t41 + on12*t42
        J_l1_x = -cphi1*t43 + sphi1  # dl1/dx (m/m)
        t44 = on11 + on12
        t45 = t44 - 1.0
        J_l1_y = cphi1*t45  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        t46 = on21*t41 + on22*t42
        J_l2_x = -cphi2*t46 + sphi2  # dl2/dx (m/m)
        t47 = on21 + on22
        t48 = t47 - 1.0
        J_l2_y = cphi2*t48  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        t49 = on31*t41 + on32*t42
        J_l3_x = -cphi3*t49 + sphi3  # dl3/dx (m/m)
        t50 = on31 + on32
        t51 = t50 - 1.0
        J_l3_y = cphi3*t51  # dl3/dy (m/m)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        # Eq. 26
        t52 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t52 + t1*t52 + xdd  # acceleration of B1 (m/s^2)
        t53 = -ydd
        aB1_y = alphadd*t2 - t3*t52 - t4*t52 - t53  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t52*t6 + t52*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t52 - t52*t9 - t53  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t52 + t13*t52 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t52 - t16*t52 - t53  # acceleration of B3 (m/s^2)
        # Eq. 29
        t54 = 1.0/(cb1*cb1)
        bdd1 = bd1*t18*t28*t54 + t30*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t27*yd - t29*t54) - bd1*xd - t41*xdd - t53  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t55 = 1.0/(cb2*cb2)
        bdd2 = bd2*t21*t32*t55 + t34*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t31*yd - t33*t55) - bd2*xd - t42*xdd - t53  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t56 = cphi1*t23
        t57 = sphi1*t23
        t58 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t56 + aB1_y*t57 - phid1*t23*t35 + phid1*t56*(vB1_y - vE1_y) - t57*t58 - ld1*t36/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t59 = cphi2*t24
        t60 = sphi2*t24
        t61 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t59 + aB2_y*t60 - phid2*t24*t37 + phid2*t59*(vB2_y - vE2_y) - t60*t61 - ld2*t38/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t62 = cphi3*t25
        t63 = sphi3*t25
        t64 = on31*qdd1 + on32*qdd2
        phidd3 = aB3_x*t62 + aB3_y*t63 - phid3*t25*t39 + phid3*t62*(vB3_y - vE3_y) - t63*t64 - ld3*t40/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t58  # acceleration of E_1 (m/s^2)
        aE2_y = t61  # acceleration of E_2 (m/s^2)
        aE3_y = t64  # acceleration of E_3 (m/s^2)
        # Eqs. 32-33
        t65 = g + qdd1
        F_slider1_y = -m11*t65  # inertial force on slider1 (N)
        t66 = g + qdd2
        F_slider2_y = -m12*t66  # inertial force on slider2 (N)
        # Eqs. 34-35
        t67 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t20 + bdd1*t67 + t65)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t65*t67  # inertial moment on link1 about its pivot (N m)
        t68 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t22 + bdd2*t68 + t66)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t66*t68  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t69 = aE1_y + g
        t70 = (0.5)*l11
        t71 = (phid1*phid1)
        t72 = cphi1*t71
        t73 = phidd1*sphi1
        t74 = t70*t72 + t70*t73
        F_upper1_y = -m31*(t69 + t74)  # inertial force on upper1 (N)
        t75 = sphi1*t70
        M_upper1 = -I31*phidd1 - m31*t69*t75  # inertial moment on upper1 about its pivot (N m)
        t76 = aE2_y + g
        t77 = (0.5)*l21
        t78 = (phid2*phid2)
        t79 = cphi2*t78
        t80 = phidd2*sphi2
        t81 = t77*t79 + t77*t80
        F_upper2_y = -m32*(t76 + t81)  # inertial force on upper2 (N)
        t82 = sphi2*t77
        M_upper2 = -I32*phidd2 - m32*t76*t82  # inertial moment on upper2 about its pivot (N m)
        t83 = aE3_y + g
        t84 = (0.5)*l31
        t85 = (phid3*phid3)
        t86 = cphi3*t85
        t87 = phidd3*sphi3
        t88 = t84*t86 + t84*t87
        F_upper3_y = -m33*(t83 + t88)  # inertial force on upper3 (N)
        t89 = sphi3*t84
        M_upper3 = -I33*phidd3 - m33*t83*t89  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t90 = (0.5)*l12
        t91 = sphi1*t90
        t92 = cphi1*t90
        t93 = aB1_x - phidd1*t92 + t71*t91
        F_lower1_x = -m41*t93  # inertial force on lower1 (N)
        t94 = t72*t90
        t95 = t73*t90
        t96 = aB1_y + g
        F_lower1_y = -m41*(-t94 - t95 + t96)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t92 - t91*t96)  # inertial moment on lower1 about its pivot (N m)
        t97 = (0.5)*l22
        t98 = sphi2*t97
        t99 = cphi2*t97
        t100 = aB2_x - phidd2*t99 + t78*t98
        F_lower2_x = -m42*t100  # inertial force on lower2 (N)
        t101 = t79*t97
        t102 = t80*t97
        t103 = aB2_y + g
        F_lower2_y = -m42*(-t101 - t102 + t103)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB2_x*t99 - t103*t98)  # inertial moment on lower2 about its pivot (N m)
        t104 = (0.5)*l32
        t105 = sphi3*t104
        t106 = cphi3*t104
        t107 = aB3_x - phidd3*t106 + t105*t85
        F_lower3_x = -m43*t107  # inertial force on lower3 (N)
        t108 = t104*t86
        t109 = t104*t87
        t110 = aB3_y + g
        F_lower3_y = -m43*(-t108 - t109 + t110)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB3_x*t106 - t105*t110)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        t111 = (0.5)*l0
        t112 = sa*t111
        t113 = ca*t111
        F_platform_x = -mN*(-alphadd*t113 + t112*t52 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t112 + g - t113*t52 - t53)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t112*(g + ydd) - t113*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t114 = t23*(cphi1 + sphi1*t43)
        t115 = t24*(cphi2 + sphi2*t46)
        t116 = t25*(cphi3 + sphi3*t49)
        Q_x = F_link1_y*sb1*t27 + F_link2_y*sb2*t31 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t27 + F_slider2_y*sb2*t31 + F_upper1_y*t43 + F_upper2_y*t46 + F_upper3_y*t49 - M_link1*t30 - M_link2*t34 - M_lower1*t114 - M_lower2*t115 - M_lower3*t116 - M_upper1*t114 - M_upper2*t115 - M_upper3*t116  # generalized force on x (N)
        t117 = -t45*t57
        t118 = -t48*t60
        t119 = -t51*t63
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t44 - F_upper2_y*t47 - F_upper3_y*t50 - M_lower1*t117 - M_lower2*t118 - M_lower3*t119 - M_upper1*t117 - M_upper2*t118 - M_upper3*t119  # generalized force on y (N)
        t120 = t23*(-cphi1*t5 + sphi1*t2)
        t121 = t24*(-cphi2*t11 + sphi2*t8)
        t122 = t25*(-cphi3*t17 + sphi3*t14)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 + F_lower2_x*t11 - F_lower2_y*t8 + F_lower3_x*t17 - F_lower3_y*t14 - M_lower1*t120 - M_lower2*t121 - M_lower3*t122 - M_platform - M_upper1*t120 - M_upper2*t121 - M_upper3*t122  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_l3_x*J_l3_x)*w5 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t123 = J_l1_x*w3
        t124 = J_l2_x*w4
        t125 = J_l3_x*w5
        N01 = J_l1_y*t123 + J_l2_y*t124 + J_l3_y*t125 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t123 + J_l2_a*t124 + J_l3_a*t125  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + (J_l2_y*J_l2_y)*w4 + (J_l3_y*J_l3_y)*w5 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t126 = J_l1_a*w3
        t127 = J_l2_a*w4
        t128 = J_l3_a*w5
        N12 = J_l1_y*t126 + J_l2_y*t127 + J_l3_y*t128  # J_a^T J_a, entry (1, 2)
        t129 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5
        N22 = t129  # J_a^T J_a, entry (2, 2)
        t130 = (N12*N12)
        t131 = N11*N22 - t130
        t132 = -N01*N22 + N02*N12
        t133 = N01*N12 - N02*N11
        detN = N00*t131 + N01*t132 + N02*t133  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t131  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t132  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t133  # (J_a^T J_a)^-1, entry (0, 2)
        t134 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t134)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t135 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t135)  # (J_a^T J_a)^-1, entry (2, 2)
        t136 = -Fx + Q_x
        t137 = -Fy + Q_y
        t138 = -Mz + Q_alpha
        lam0 = Ninv00*t136 + Ninv01*t137 + Ninv02*t138  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t136 + Ninv11*t137 + Ninv12*t138  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t136 + Ninv12*t137 + Ninv22*t138  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0 + J_l2_y*lam1)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_x*lam0 + J_l3_y*lam1)  # force of actuator l3 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t130 + 2.0*t134 + 2.0*t135)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 46
        a_upper1_x = cphi1*phidd1*t70 - t71*t75  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = aE1_y + t74  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        a_lower1_x = t93  # acceleration of the centre of lower part 1 (m/s^2)
        a_lower1_y = aB1_y - t94 - t95  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        # Eq. 48
        t139 = 1.0/k
        uJ1 = t139*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        a_upper2_x = cphi2*phidd2*t77 - t78*t82  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = aE2_y + t81  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        a_lower2_x = t100  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = aB2_y - t101 - t102  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        # Eq. 48
        uJ2 = t139*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        a_upper3_x = cphi3*phidd3*t84 - t85*t89  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = aE3_y + t88  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        a_lower3_x = t107  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = aB3_y - t108 - t109  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        # Eq. 48
        uJ3 = t139*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # null space
        JNinv_q1_0 = J_q1_x*Ninv00 + Ninv01  # (J N^-1)[q1, 0]
        JNinv_q1_1 = J_q1_x*Ninv01 + Ninv11  # (J N^-1)[q1, 1]
        JNinv_q1_2 = J_q1_x*Ninv02 + Ninv12  # (J N^-1)[q1, 2]
        JNinv_q2_0 = J_q2_x*Ninv00 + Ninv01  # (J N^-1)[q2, 0]
        JNinv_q2_1 = J_q2_x*Ninv01 + Ninv11  # (J N^-1)[q2, 1]
        JNinv_q2_2 = J_q2_x*Ninv02 + Ninv12  # (J N^-1)[q2, 2]
        JNinv_l1_0 = J_l1_a*Ninv02 + J_l1_x*Ninv00 + J_l1_y*Ninv01  # (J N^-1)[l1, 0]
        JNinv_l1_1 = J_l1_a*Ninv12 + J_l1_x*Ninv01 + J_l1_y*Ninv11  # (J N^-1)[l1, 1]
        JNinv_l1_2 = J_l1_a*Ninv22 + J_l1_x*Ninv02 + J_l1_y*Ninv12  # (J N^-1)[l1, 2]
        JNinv_l2_0 = J_l2_a*Ninv02 + J_l2_x*Ninv00 + J_l2_y*Ninv01  # (J N^-1)[l2, 0]
        JNinv_l2_1 = J_l2_a*Ninv12 + J_l2_x*Ninv01 + J_l2_y*Ninv11  # (J N^-1)[l2, 1]
        JNinv_l2_2 = J_l2_a*Ninv22 + J_l2_x*Ninv02 + J_l2_y*Ninv12  # (J N^-1)[l2, 2]
        JNinv_l3_0 = J_l3_a*Ninv02 + J_l3_x*Ninv00 + J_l3_y*Ninv01  # (J N^-1)[l3, 0]
        JNinv_l3_1 = J_l3_a*Ninv12 + J_l3_x*Ninv01 + J_l3_y*Ninv11  # (J N^-1)[l3, 1]
        JNinv_l3_2 = J_l3_a*Ninv22 + J_l3_x*Ninv02 + J_l3_y*Ninv12  # (J N^-1)[l3, 2]
        P_q1_q1 = -(w1*w1)*(JNinv_q1_0*J_q1_x + JNinv_q1_1) + w1  # projector onto null(J_a^T), entry (q1, q1)
        P_q1_q2 = -w1*w2*(JNinv_q1_0*J_q2_x + JNinv_q1_1)  # projector onto null(J_a^T), entry (q1, q2)
        P_q1_l1 = -w1*w3*(JNinv_q1_0*J_l1_x + JNinv_q1_1*J_l1_y + JNinv_q1_2*J_l1_a)  # projector onto null(J_a^T), entry (q1, l1)
        P_q1_l2 = -w1*w4*(JNinv_q1_0*J_l2_x + JNinv_q1_1*J_l2_y + JNinv_q1_2*J_l2_a)  # projector onto null(J_a^T), entry (q1, l2)
        P_q1_l3 = -w1*w5*(JNinv_q1_0*J_l3_x + JNinv_q1_1*J_l3_y + JNinv_q1_2*J_l3_a)  # projector onto null(J_a^T), entry (q1, l3)
        P_q2_q2 = -(w2*w2)*(JNinv_q2_0*J_q2_x + JNinv_q2_1) + w2  # projector onto null(J_a^T), entry (q2, q2)
        P_q2_l1 = -w2*w3*(JNinv_q2_0*J_l1_x + JNinv_q2_1*J_l1_y + JNinv_q2_2*J_l1_a)  # projector onto null(J_a^T), entry (q2, l1)
        P_q2_l2 = -w2*w4*(JNinv_q2_0*J_l2_x + JNinv_q2_1*J_l2_y + JNinv_q2_2*J_l2_a)  # projector onto null(J_a^T), entry (q2, l2)
        P_q2_l3 = -w2*w5*(JNinv_q2_0*J_l3_x + JNinv_q2_1*J_l3_y + JNinv_q2_2*J_l3_a)  # projector onto null(J_a^T), entry (q2, l3)
        P_l1_l1 = -(w3*w3)*(JNinv_l1_0*J_l1_x + JNinv_l1_1*J_l1_y + JNinv_l1_2*J_l1_a) + w3  # projector onto null(J_a^T), entry (l1, l1)
        P_l1_l2 = -w3*w4*(JNinv_l1_0*J_l2_x + JNinv_l1_1*J_l2_y + JNinv_l1_2*J_l2_a)  # projector onto null(J_a^T), entry (l1, l2)
        P_l1_l3 = -w3*w5*(JNinv_l1_0*J_l3_x + JNinv_l1_1*J_l3_y + JNinv_l1_2*J_l3_a)  # projector onto null(J_a^T), entry (l1, l3)
        P_l2_l2 = -(w4*w4)*(JNinv_l2_0*J_l2_x + JNinv_l2_1*J_l2_y + JNinv_l2_2*J_l2_a) + w4  # projector onto null(J_a^T), entry (l2, l2)
        P_l2_l3 = -w4*w5*(JNinv_l2_0*J_l3_x + JNinv_l2_1*J_l3_y + JNinv_l2_2*J_l3_a)  # projector onto null(J_a^T), entry (l2, l3)
        P_l3_l3 = -(w5*w5)*(JNinv_l3_0*J_l3_x + JNinv_l3_1*J_l3_y + JNinv_l3_2*J_l3_a) + w5  # projector onto null(J_a^T), entry (l3, l3)
        # Eq. 49
        t140 = 1.0/t129
        t141 = 1.0/(E0*SA)
        t142 = t140*t141
        b_l1 = -l1*t126*t142  # d d_alpha / d tau_l1 (rad/N)
        b_l2 = -l2*t127*t142  # d d_alpha / d tau_l2 (rad/N)
        b_l3 = -l3*t128*t142  # d d_alpha / d tau_l3 (rad/N)
        # Eq. 45
        u0_1 = t141*(fs_lower1*t90 - fs_upper1*t70)  # axial deformation of strut 1 at tau = 0 (m)
        u0_2 = t141*(fs_lower2*t97 - fs_upper2*t77)  # axial deformation of strut 2 at tau = 0 (m)
        u0_3 = t141*(fs_lower3*t104 - fs_upper3*t84)  # axial deformation of strut 3 at tau = 0 (m)
        # Eq. 49
        a0 = t140*(t126*(u0_1 + uJ1) + t127*(u0_2 + uJ2) + t128*(u0_3 + uJ3))  # angular deformation of the platform at tau = 0 (rad)
        # outputs
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau[4, i] = tau5
        out_P[0, i] = P_q1_q1
        out_P[1, i] = P_q1_q2
        out_P[2, i] = P_q1_l1
        out_P[3, i] = P_q1_l2
        out_P[4, i] = P_q1_l3
        out_P[5, i] = P_q2_q2
        out_P[6, i] = P_q2_l1
        out_P[7, i] = P_q2_l2
        out_P[8, i] = P_q2_l3
        out_P[9, i] = P_l1_l1
        out_P[10, i] = P_l1_l2
        out_P[11, i] = P_l1_l3
        out_P[12, i] = P_l2_l2
        out_P[13, i] = P_l2_l3
        out_P[14, i] = P_l3_l3
        out_a0[0, i] = a0
        out_b[0, i] = b_l1
        out_b[1, i] = b_l2
        out_b[2, i] = b_l3
        out_cond[0, i] = cond_N
