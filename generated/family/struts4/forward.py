"""Forward dynamics: the platform accelerations that given actuator forces produce.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-43 and 50, solved for pddot.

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
def forward_dynamics(p, pd, tau, fext, theta, w, out_pdd, out_cond_M):
    """Platform acceleration pddot (m/s^2, m/s^2, rad/s^2) from the actuator forces tau (N; inactive ones do not act) and the external wrench at A: pddot = M^-1 (J^T W tau + Q_ext - C - G), with M, C + G the inverse dynamics' own (Eqs. 1-43, 50); plus the Frobenius condition number of M.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    tau : (6, N) float64, rows (tau1, tau2, tau3, tau4, tau5, tau6)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (68,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (6,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_pdd : (3, N) float64, written: pddot = (xdd, ydd, alphadd)
    out_cond_M : (1, N) float64, written: condF(M) >= cond2(M)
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
        tau1 = tau[0, i]
        tau2 = tau[1, i]
        tau3 = tau[2, i]
        tau4 = tau[3, i]
        tau5 = tau[4, i]
        tau6 = tau[5, i]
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
        # Eq. 29
        t33 = 1.0/cb1
        t34 = t24*t33
        bdd1_m0 = t34  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t35 = sb1*t33
        t36 = -t35
        qdd1_m0 = t36  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t37 = 1.0/cb2
        t38 = t27*t37
        bdd2_m0 = t38  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t39 = sb2*t37
        t40 = -t39
        qdd2_m0 = t40  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t41 = cphi1*t29
        t42 = on11*qdd1_m0 + on12*qdd2_m0
        t43 = sphi1*t29
        phidd1_m0 = t41 - t42*t43  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t44 = cphi2*t30
        t45 = on21*qdd1_m0 + on22*qdd2_m0
        t46 = sphi2*t30
        phidd2_m0 = t44 - t45*t46  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t47 = cphi3*t31
        t48 = on31*qdd1_m0 + on32*qdd2_m0
        t49 = sphi3*t31
        phidd3_m0 = t47 - t48*t49  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t50 = cphi4*t32
        t51 = on41*qdd1_m0 + on42*qdd2_m0
        t52 = sphi4*t32
        phidd4_m0 = t50 - t51*t52  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t42  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t45  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = t48  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE4_y_m0 = t51  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t53 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t53 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t54 = m21*t53
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t54  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t55 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t55 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t56 = m22*t55
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t56  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t57 = (0.5)*phidd1_m0
        t58 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t57*t58)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t59 = (0.5)*t58
        t60 = m31*t59
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t60  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t61 = (0.5)*phidd2_m0
        t62 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t61*t62)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t63 = (0.5)*t62
        t64 = m32*t63
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t64  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t65 = (0.5)*phidd3_m0
        t66 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t65*t66)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t67 = (0.5)*t66
        t68 = m33*t67
        M_upper3_m0 = -I33*phidd3_m0 - aE3_y_m0*t68  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t69 = (0.5)*phidd4_m0
        t70 = l41*sphi4
        F_upper4_y_m0 = -m34*(aE4_y_m0 + t69*t70)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t71 = (0.5)*t70
        t72 = m34*t71
        M_upper4_m0 = -I34*phidd4_m0 - aE4_y_m0*t72  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t73 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t57*t73 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t74 = l12*sphi1
        F_lower1_y_m0 = m41*t57*t74  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t75 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t61*t75 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t76 = l22*sphi2
        F_lower2_y_m0 = m42*t61*t76  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t77 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t65*t77 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t78 = l32*sphi3
        F_lower3_y_m0 = m43*t65*t78  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t79 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t69*t79 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t80 = l42*sphi4
        F_lower4_y_m0 = m44*t69*t80  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t81 = -mN
        F_platform_x_m0 = t81  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t82 = (0.5)*l0*mN
        t83 = ca*t82
        M_platform_m0 = t83  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t84 = on11*t35 + on12*t39
        t85 = on21*t35 + on22*t39
        t86 = on31*t35 + on32*t39
        t87 = on41*t35 + on42*t39
        t88 = t29*(cphi1 + sphi1*t84)
        t89 = t30*(cphi2 + sphi2*t85)
        t90 = t31*(cphi3 + sphi3*t86)
        t91 = t32*(cphi4 + sphi4*t87)
        Q_x_m0 = F_link1_y_m0*sb1*t33 + F_link2_y_m0*sb2*t37 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t33 + F_slider2_y_m0*sb2*t37 + F_upper1_y_m0*t84 + F_upper2_y_m0*t85 + F_upper3_y_m0*t86 + F_upper4_y_m0*t87 - M_link1_m0*t34 - M_link2_m0*t38 - M_lower1_m0*t88 - M_lower2_m0*t89 - M_lower3_m0*t90 - M_lower4_m0*t91 - M_upper1_m0*t88 - M_upper2_m0*t89 - M_upper3_m0*t90 - M_upper4_m0*t91  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t92 = on11 + on12
        t93 = on21 + on22
        t94 = on31 + on32
        t95 = on41 + on42
        t96 = t92 - 1.0
        t97 = -t43*t96
        t98 = t93 - 1.0
        t99 = -t46*t98
        t100 = t94 - 1.0
        t101 = -t100*t49
        t102 = t95 - 1.0
        t103 = -t102*t52
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t92 - F_upper2_y_m0*t93 - F_upper3_y_m0*t94 - F_upper4_y_m0*t95 - M_lower1_m0*t97 - M_lower2_m0*t99 - M_lower3_m0*t101 - M_lower4_m0*t103 - M_upper1_m0*t97 - M_upper2_m0*t99 - M_upper3_m0*t101 - M_upper4_m0*t103  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t104 = t29*(-cphi1*t5 + sphi1*t2)
        t105 = t30*(-cphi2*t11 + sphi2*t8)
        t106 = t31*(-cphi3*t17 + sphi3*t14)
        t107 = t32*(-cphi4*t23 + sphi4*t20)
        Q_alpha_m0 = F_lower1_x_m0*t5 - F_lower1_y_m0*t2 + F_lower2_x_m0*t11 - F_lower2_y_m0*t8 + F_lower3_x_m0*t17 - F_lower3_y_m0*t14 + F_lower4_x_m0*t23 - F_lower4_y_m0*t20 - M_lower1_m0*t104 - M_lower2_m0*t105 - M_lower3_m0*t106 - M_lower4_m0*t107 - M_platform_m0 - M_upper1_m0*t104 - M_upper2_m0*t105 - M_upper3_m0*t106 - M_upper4_m0*t107  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t29 - t43*t92  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t30 - t46*t93  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = sphi3*t31 - t49*t94  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd4_m1 = sphi4*t32 - t52*t95  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t92  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t93  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t94  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE4_y_m1 = t95  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t54  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t56  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t108 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t108*t58)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t60  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t109 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t109*t62)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t64  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t110 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t110*t66)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t68  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t111 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(aE4_y_m1 + t111*t70)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper4_m1 = -I34*phidd4_m1 - aE4_y_m1*t72  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t73  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t108*t74 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t75  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t109*t76 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t77  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t110*t78 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t79  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t111*t80 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t81  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t112 = sa*t82
        M_platform_m1 = t112  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t33 + F_link2_y_m1*sb2*t37 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 + F_slider1_y_m1*sb1*t33 + F_slider2_y_m1*sb2*t37 + F_upper1_y_m1*t84 + F_upper2_y_m1*t85 + F_upper3_y_m1*t86 + F_upper4_y_m1*t87 - M_link1_m1*t34 - M_link2_m1*t38 - M_lower1_m1*t88 - M_lower2_m1*t89 - M_lower3_m1*t90 - M_lower4_m1*t91 - M_upper1_m1*t88 - M_upper2_m1*t89 - M_upper3_m1*t90 - M_upper4_m1*t91  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t92 - F_upper2_y_m1*t93 - F_upper3_y_m1*t94 - F_upper4_y_m1*t95 - M_lower1_m1*t97 - M_lower2_m1*t99 - M_lower3_m1*t101 - M_lower4_m1*t103 - M_upper1_m1*t97 - M_upper2_m1*t99 - M_upper3_m1*t101 - M_upper4_m1*t103  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t5 - F_lower1_y_m1*t2 + F_lower2_x_m1*t11 - F_lower2_y_m1*t8 + F_lower3_x_m1*t17 - F_lower3_y_m1*t14 + F_lower4_x_m1*t23 - F_lower4_y_m1*t20 - M_lower1_m1*t104 - M_lower2_m1*t105 - M_lower3_m1*t106 - M_lower4_m1*t107 - M_platform_m1 - M_upper1_m1*t104 - M_upper2_m1*t105 - M_upper3_m1*t106 - M_upper4_m1*t107  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t5  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t2  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t11  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t8  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -t17  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = t14  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_x_m2 = -t23  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_y_m2 = t20  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t41 + aB1_y_m2*t43  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t44 + aB2_y_m2*t46  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*t47 + aB3_y_m2*t49  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd4_m2 = aB4_x_m2*t50 + aB4_y_m2*t52  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t113 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t113*t58  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t114 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t114*t62  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t115 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -m33*t115*t66  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t116 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -m34*t116*t70  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t113*t73)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t113*t74)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t117 = (0.5)*t73
        t118 = (0.5)*t74
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-aB1_x_m2*t117 - aB1_y_m2*t118)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t114*t75)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t114*t76)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t119 = (0.5)*t75
        t120 = (0.5)*t76
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-aB2_x_m2*t119 - aB2_y_m2*t120)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t115*t77)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t115*t78)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t121 = (0.5)*t77
        t122 = (0.5)*t78
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-aB3_x_m2*t121 - aB3_y_m2*t122)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t116*t79)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t116*t80)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t123 = (0.5)*t79
        t124 = (0.5)*t80
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-aB4_x_m2*t123 - aB4_y_m2*t124)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t83  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t112  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t84 + F_upper2_y_m2*t85 + F_upper3_y_m2*t86 + F_upper4_y_m2*t87 - M_lower1_m2*t88 - M_lower2_m2*t89 - M_lower3_m2*t90 - M_lower4_m2*t91 - M_upper1_m2*t88 - M_upper2_m2*t89 - M_upper3_m2*t90 - M_upper4_m2*t91  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t92 - F_upper2_y_m2*t93 - F_upper3_y_m2*t94 - F_upper4_y_m2*t95 - M_lower1_m2*t97 - M_lower2_m2*t99 - M_lower3_m2*t101 - M_lower4_m2*t103 - M_upper1_m2*t97 - M_upper2_m2*t99 - M_upper3_m2*t101 - M_upper4_m2*t103  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t5 - F_lower1_y_m2*t2 + F_lower2_x_m2*t11 - F_lower2_y_m2*t8 + F_lower3_x_m2*t17 - F_lower3_y_m2*t14 + F_lower4_x_m2*t23 - F_lower4_y_m2*t20 - M_lower1_m2*t104 - M_lower2_m2*t105 - M_lower3_m2*t106 - M_lower4_m2*t107 - M_platform_m2 - M_upper1_m2*t104 - M_upper2_m2*t105 - M_upper3_m2*t106 - M_upper4_m2*t107  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        t125 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t125  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t125  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t125  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t125  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        # Eq. 10
        t126 = sb1*xd
        t127 = cb1*yd - t126
        qd1 = t127*t33  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t34*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t128 = sb2*xd
        t129 = cb2*yd - t128
        qd2 = t129*t37  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t38*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        t130 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t130*t29  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        t131 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t131*t30  # d phi_2/dt (rad/s)
        # Eq. 12
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + sphi3*vB3_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        t132 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t132*t31  # d phi_3/dt (rad/s)
        # Eq. 12
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + sphi4*vB4_x  # strut 4 stretch rate (m/s)
        # Eq. 13
        t133 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t133*t32  # d phi_4/dt (rad/s)
        # Eq. 26
        t134 = (alphad*alphad)
        aB1_x_h = b1y*sa*t134 - t0*t134  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -t134*t3 - t134*t4  # acceleration of B1 (m/s^2), at pddot = 0
        aB2_x_h = b2y*sa*t134 - t134*t6  # acceleration of B2 (m/s^2), at pddot = 0
        aB2_y_h = -t10*t134 - t134*t9  # acceleration of B2 (m/s^2), at pddot = 0
        aB3_x_h = b3y*sa*t134 - t12*t134  # acceleration of B3 (m/s^2), at pddot = 0
        aB3_y_h = -t134*t15 - t134*t16  # acceleration of B3 (m/s^2), at pddot = 0
        aB4_x_h = b4y*sa*t134 - t134*t18  # acceleration of B4 (m/s^2), at pddot = 0
        aB4_y_h = -t134*t21 - t134*t22  # acceleration of B4 (m/s^2), at pddot = 0
        # Eq. 29
        t135 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t126*t135*t24  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(-t127*t135 + t33*yd) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t136 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t128*t136*t27  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(-t129*t136 + t37*yd) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 30
        t137 = on11*qdd1_h + on12*qdd2_h
        phidd1_h = aB1_x_h*t41 + aB1_y_h*t43 + phid1*t41*(vB1_y - vE1_y) - phid1*t43*vB1_x - t137*t43 - ld1*t130/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        t138 = on21*qdd1_h + on22*qdd2_h
        phidd2_h = aB2_x_h*t44 + aB2_y_h*t46 + phid2*t44*(vB2_y - vE2_y) - phid2*t46*vB2_x - t138*t46 - ld2*t131/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        t139 = on31*qdd1_h + on32*qdd2_h
        phidd3_h = aB3_x_h*t47 + aB3_y_h*t49 + phid3*t47*(vB3_y - vE3_y) - phid3*t49*vB3_x - t139*t49 - ld3*t132/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0
        t140 = on41*qdd1_h + on42*qdd2_h
        phidd4_h = aB4_x_h*t50 + aB4_y_h*t52 + phid4*t50*(vB4_y - vE4_y) - phid4*t52*vB4_x - t140*t52 - ld4*t133/(l4*l4)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0
        # Eq. 31
        aE1_y_h = t137  # acceleration of E_1 (m/s^2), at pddot = 0
        aE2_y_h = t138  # acceleration of E_2 (m/s^2), at pddot = 0
        aE3_y_h = t139  # acceleration of E_3 (m/s^2), at pddot = 0
        aE4_y_h = t140  # acceleration of E_4 (m/s^2), at pddot = 0
        # Eqs. 32-33
        t141 = g + qdd1_h
        F_slider1_y_h = -m11*t141  # inertial force on slider1 (N), at pddot = 0
        t142 = g + qdd2_h
        F_slider2_y_h = -m12*t142  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t26 + bdd1_h*t53 + t141)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t141*t54  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t28 + bdd2_h*t55 + t142)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t142*t56  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t143 = (phid1*phid1)
        t144 = aE1_y_h + g
        F_upper1_y_h = -m31*((0.5)*cphi1*l11*t143 + phidd1_h*t59 + t144)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t144*t60  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t145 = (phid2*phid2)
        t146 = aE2_y_h + g
        F_upper2_y_h = -m32*((0.5)*cphi2*l21*t145 + phidd2_h*t63 + t146)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t146*t64  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        t147 = (phid3*phid3)
        t148 = aE3_y_h + g
        F_upper3_y_h = -m33*((0.5)*cphi3*l31*t147 + phidd3_h*t67 + t148)  # inertial force on upper3 (N), at pddot = 0
        M_upper3_h = -I33*phidd3_h - t148*t68  # inertial moment on upper3 about its pivot (N m), at pddot = 0
        t149 = (phid4*phid4)
        t150 = aE4_y_h + g
        F_upper4_y_h = -m34*((0.5)*cphi4*l41*t149 + phidd4_h*t71 + t150)  # inertial force on upper4 (N), at pddot = 0
        M_upper4_h = -I34*phidd4_h - t150*t72  # inertial moment on upper4 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h - phidd1_h*t117 + t118*t143)  # inertial force on lower1 (N), at pddot = 0
        t151 = aB1_y_h + g
        F_lower1_y_h = -m41*(-phidd1_h*t118 - t117*t143 + t151)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-aB1_x_h*t117 - t118*t151)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        F_lower2_x_h = -m42*(aB2_x_h - phidd2_h*t119 + t120*t145)  # inertial force on lower2 (N), at pddot = 0
        t152 = aB2_y_h + g
        F_lower2_y_h = -m42*(-phidd2_h*t120 - t119*t145 + t152)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-aB2_x_h*t119 - t120*t152)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        F_lower3_x_h = -m43*(aB3_x_h - phidd3_h*t121 + t122*t147)  # inertial force on lower3 (N), at pddot = 0
        t153 = aB3_y_h + g
        F_lower3_y_h = -m43*(-phidd3_h*t122 - t121*t147 + t153)  # inertial force on lower3 (N), at pddot = 0
        M_lower3_h = -I43*phidd3_h - m43*(-aB3_x_h*t121 - t122*t153)  # inertial moment on lower3 about its pivot (N m), at pddot = 0
        F_lower4_x_h = -m44*(aB4_x_h - phidd4_h*t123 + t124*t149)  # inertial force on lower4 (N), at pddot = 0
        t154 = aB4_y_h + g
        F_lower4_y_h = -m44*(-phidd4_h*t124 - t123*t149 + t154)  # inertial force on lower4 (N), at pddot = 0
        M_lower4_h = -I44*phidd4_h - m44*(-aB4_x_h*t123 - t124*t154)  # inertial moment on lower4 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t112*t134  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t134 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t112  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        Q_x_h = F_link1_y_h*sb1*t33 + F_link2_y_h*sb2*t37 - F_lower1_x_h - F_lower2_x_h - F_lower3_x_h - F_lower4_x_h - F_platform_x_h + F_slider1_y_h*sb1*t33 + F_slider2_y_h*sb2*t37 + F_upper1_y_h*t84 + F_upper2_y_h*t85 + F_upper3_y_h*t86 + F_upper4_y_h*t87 - M_link1_h*t34 - M_link2_h*t38 - M_lower1_h*t88 - M_lower2_h*t89 - M_lower3_h*t90 - M_lower4_h*t91 - M_upper1_h*t88 - M_upper2_h*t89 - M_upper3_h*t90 - M_upper4_h*t91  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_lower3_y_h - F_lower4_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t92 - F_upper2_y_h*t93 - F_upper3_y_h*t94 - F_upper4_y_h*t95 - M_lower1_h*t97 - M_lower2_h*t99 - M_lower3_h*t101 - M_lower4_h*t103 - M_upper1_h*t97 - M_upper2_h*t99 - M_upper3_h*t101 - M_upper4_h*t103  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*t5 - F_lower1_y_h*t2 + F_lower2_x_h*t11 - F_lower2_y_h*t8 + F_lower3_x_h*t17 - F_lower3_y_h*t14 + F_lower4_x_h*t23 - F_lower4_y_h*t20 - M_lower1_h*t104 - M_lower2_h*t105 - M_lower3_h*t106 - M_lower4_h*t107 - M_platform_h - M_upper1_h*t104 - M_upper2_h*t105 - M_upper3_h*t106 - M_upper4_h*t107  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t36  # dq1/dx (m/m)
        J_q2_x = t40  # dq2/dx (m/m)
        J_l1_x = -cphi1*t84 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t96  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t85 + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*t98  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        J_l3_x = -cphi3*t86 + sphi3  # dl3/dx (m/m)
        J_l3_y = cphi3*t100  # dl3/dy (m/m)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        J_l4_x = -cphi4*t87 + sphi4  # dl4/dx (m/m)
        J_l4_y = cphi4*t102  # dl4/dy (m/m)
        J_l4_a = -cphi4*t20 - sphi4*t23  # dl4/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t155 = tau3*w3
        t156 = tau4*w4
        t157 = tau5*w5
        t158 = tau6*w6
        t159 = tau1*w1
        t160 = tau2*w2
        Qa_x = J_l1_x*t155 + J_l2_x*t156 + J_l3_x*t157 + J_l4_x*t158 + J_q1_x*t159 + J_q2_x*t160  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t155 + J_l2_y*t156 + J_l3_y*t157 + J_l4_y*t158 + t159 + t160  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t155 + J_l2_a*t156 + J_l3_a*t157 + J_l4_a*t158  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t161 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t162 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t163 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t161 + Q_x_m1*t162 + Q_x_m2*t163  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t161  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t162  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t163  # M^-1, entry (2, 0)
        Minv21 = inv_detM*(Q_alpha_m0*Q_x_m1 - Q_alpha_m1*Q_x_m0)  # M^-1, entry (2, 1)
        Minv22 = inv_detM*(Q_x_m0*Q_y_m1 - Q_x_m1*Q_y_m0)  # M^-1, entry (2, 2)
        xdd_fd = Minv00*rhs_x + Minv01*rhs_y + Minv02*rhs_alpha  # acceleration xdd from the forces (m/s^2)
        ydd_fd = Minv10*rhs_x + Minv11*rhs_y + Minv12*rhs_alpha  # acceleration ydd from the forces (m/s^2)
        alphadd_fd = Minv20*rhs_x + Minv21*rhs_y + Minv22*rhs_alpha  # acceleration alphadd from the forces (rad/s^2)
        cond_M = math.sqrt((Minv00*Minv00) + (Minv01*Minv01) + (Minv02*Minv02) + (Minv10*Minv10) + (Minv11*Minv11) + (Minv12*Minv12) + (Minv20*Minv20) + (Minv21*Minv21) + (Minv22*Minv22))*math.sqrt((Q_alpha_m0*Q_alpha_m0) + (Q_alpha_m1*Q_alpha_m1) + (Q_alpha_m2*Q_alpha_m2) + (Q_x_m0*Q_x_m0) + (Q_x_m1*Q_x_m1) + (Q_x_m2*Q_x_m2) + (Q_y_m0*Q_y_m0) + (Q_y_m1*Q_y_m1) + (Q_y_m2*Q_y_m2))  # condF(M) = |M|_F |M^-1|_F >= cond2(M)
        # outputs
        out_pdd[0, i] = xdd_fd
        out_pdd[1, i] = ydd_fd
        out_pdd[2, i] = alphadd_fd
        out_cond_M[0, i] = cond_M
