"""Forward dynamics: the platform accelerations that given actuator forces produce.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-43 and 50, solved for pddot.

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
def forward_dynamics(p, pd, tau, fext, theta, w, out_pdd, out_cond_M):
    """Platform acceleration pddot (m/s^2, m/s^2, rad/s^2) from the actuator forces tau (N; inactive ones do not act) and the external wrench at A: pddot = M^-1 (J^T W tau + Q_ext - C - G), with M, C + G the inverse dynamics' own (Eqs. 1-43, 50); plus the Frobenius condition number of M.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    tau : (5, N) float64, rows (tau1, tau2, tau3, tau4, tau5)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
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
        tau1 = tau[0, i]
        tau2 = tau[1, i]
        tau3 = tau[2, i]
        tau4 = tau[3, i]
        tau5 = tau[4, i]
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
        # Eq. 29
        t26 = 1.0/cb1
        t27 = t18*t26
        bdd1_m0 = t27  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t28 = sb1*t26
        t29 = -t28
        qdd1_m0 = t29  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t30 = 1.0/cb2
        t31 = t21*t30
        bdd2_m0 = t31  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t32 = sb2*t30
        t33 = -t32
        qdd2_m0 = t33  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t34 = cphi1*t23
        t35 = on11*qdd1_m0 + on12*qdd2_m0
        t36 = sphi1*t23
        phidd1_m0 = t34 - t35*t36  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t37 = cphi2*t24
        t38 = on21*qdd1_m0 + on22*qdd2_m0
        t39 = sphi2*t24
        phidd2_m0 = t37 - t38*t39  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t40 = cphi3*t25
        t41 = on31*qdd1_m0 + on32*qdd2_m0
        t42 = sphi3*t25
        phidd3_m0 = t40 - t41*t42  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t35  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t38  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = t41  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t43 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t43 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t44 = m21*t43
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t44  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t45 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t45 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t46 = m22*t45
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t46  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t47 = (0.5)*phidd1_m0
        t48 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t47*t48)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t49 = (0.5)*t48
        t50 = m31*t49
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t50  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t51 = (0.5)*phidd2_m0
        t52 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t51*t52)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t53 = (0.5)*t52
        t54 = m32*t53
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t54  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t55 = (0.5)*phidd3_m0
        t56 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t55*t56)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t57 = (0.5)*t56
        t58 = m33*t57
        M_upper3_m0 = -I33*phidd3_m0 - aE3_y_m0*t58  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t59 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t47*t59 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t60 = l12*sphi1
        F_lower1_y_m0 = m41*t47*t60  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t61 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t51*t61 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t62 = l22*sphi2
        F_lower2_y_m0 = m42*t51*t62  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t63 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t55*t63 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t64 = l32*sphi3
        F_lower3_y_m0 = m43*t55*t64  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t65 = -mN
        F_platform_x_m0 = t65  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t66 = (0.5)*l0*mN
        t67 = ca*t66
        M_platform_m0 = t67  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t68 = on11*t28 + on12*t32
        t69 = on21*t28 + on22*t32
        t70 = on31*t28 + on32*t32
        t71 = t23*(cphi1 + sphi1*t68)
        t72 = t24*(cphi2 + sphi2*t69)
        t73 = t25*(cphi3 + sphi3*t70)
        Q_x_m0 = F_link1_y_m0*sb1*t26 + F_link2_y_m0*sb2*t30 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t26 + F_slider2_y_m0*sb2*t30 + F_upper1_y_m0*t68 + F_upper2_y_m0*t69 + F_upper3_y_m0*t70 - M_link1_m0*t27 - M_link2_m0*t31 - M_lower1_m0*t71 - M_lower2_m0*t72 - M_lower3_m0*t73 - M_upper1_m0*t71 - M_upper2_m0*t72 - M_upper3_m0*t73  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t74 = on11 + on12
        t75 = on21 + on22
        t76 = on31 + on32
        t77 = t74 - 1.0
        t78 = -t36*t77
        t79 = t75 - 1.0
        t80 = -t39*t79
        t81 = t76 - 1.0
        t82 = -t42*t81
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t74 - F_upper2_y_m0*t75 - F_upper3_y_m0*t76 - M_lower1_m0*t78 - M_lower2_m0*t80 - M_lower3_m0*t82 - M_upper1_m0*t78 - M_upper2_m0*t80 - M_upper3_m0*t82  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t83 = t23*(-cphi1*t5 + sphi1*t2)
        t84 = t24*(-cphi2*t11 + sphi2*t8)
        t85 = t25*(-cphi3*t17 + sphi3*t14)
        Q_alpha_m0 = F_lower1_x_m0*t5 - F_lower1_y_m0*t2 + F_lower2_x_m0*t11 - F_lower2_y_m0*t8 + F_lower3_x_m0*t17 - F_lower3_y_m0*t14 - M_lower1_m0*t83 - M_lower2_m0*t84 - M_lower3_m0*t85 - M_platform_m0 - M_upper1_m0*t83 - M_upper2_m0*t84 - M_upper3_m0*t85  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t23 - t36*t74  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t24 - t39*t75  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = sphi3*t25 - t42*t76  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t74  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t75  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t76  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t44  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t46  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t86 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t48*t86)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t50  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t87 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t52*t87)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t54  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t88 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t56*t88)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t58  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t59  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t60*t86 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t61  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t62*t87 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t63  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t64*t88 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t65  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t89 = sa*t66
        M_platform_m1 = t89  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t26 + F_link2_y_m1*sb2*t30 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 + F_slider1_y_m1*sb1*t26 + F_slider2_y_m1*sb2*t30 + F_upper1_y_m1*t68 + F_upper2_y_m1*t69 + F_upper3_y_m1*t70 - M_link1_m1*t27 - M_link2_m1*t31 - M_lower1_m1*t71 - M_lower2_m1*t72 - M_lower3_m1*t73 - M_upper1_m1*t71 - M_upper2_m1*t72 - M_upper3_m1*t73  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t74 - F_upper2_y_m1*t75 - F_upper3_y_m1*t76 - M_lower1_m1*t78 - M_lower2_m1*t80 - M_lower3_m1*t82 - M_upper1_m1*t78 - M_upper2_m1*t80 - M_upper3_m1*t82  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t5 - F_lower1_y_m1*t2 + F_lower2_x_m1*t11 - F_lower2_y_m1*t8 + F_lower3_x_m1*t17 - F_lower3_y_m1*t14 - M_lower1_m1*t83 - M_lower2_m1*t84 - M_lower3_m1*t85 - M_platform_m1 - M_upper1_m1*t83 - M_upper2_m1*t84 - M_upper3_m1*t85  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t5  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t2  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t11  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t8  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -t17  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = t14  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t34 + aB1_y_m2*t36  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t37 + aB2_y_m2*t39  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*t40 + aB3_y_m2*t42  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t90 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t48*t90  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t91 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t52*t91  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t92 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -m33*t56*t92  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t59*t90)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t60*t90)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t93 = (0.5)*t59
        t94 = (0.5)*t60
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-aB1_x_m2*t93 - aB1_y_m2*t94)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t61*t91)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t62*t91)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t95 = (0.5)*t61
        t96 = (0.5)*t62
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-aB2_x_m2*t95 - aB2_y_m2*t96)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t63*t92)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t64*t92)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t97 = (0.5)*t63
        t98 = (0.5)*t64
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-aB3_x_m2*t97 - aB3_y_m2*t98)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t67  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t89  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t68 + F_upper2_y_m2*t69 + F_upper3_y_m2*t70 - M_lower1_m2*t71 - M_lower2_m2*t72 - M_lower3_m2*t73 - M_upper1_m2*t71 - M_upper2_m2*t72 - M_upper3_m2*t73  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t74 - F_upper2_y_m2*t75 - F_upper3_y_m2*t76 - M_lower1_m2*t78 - M_lower2_m2*t80 - M_lower3_m2*t82 - M_upper1_m2*t78 - M_upper2_m2*t80 - M_upper3_m2*t82  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t5 - F_lower1_y_m2*t2 + F_lower2_x_m2*t11 - F_lower2_y_m2*t8 + F_lower3_x_m2*t17 - F_lower3_y_m2*t14 - M_lower1_m2*t83 - M_lower2_m2*t84 - M_lower3_m2*t85 - M_platform_m2 - M_upper1_m2*t83 - M_upper2_m2*t84 - M_upper3_m2*t85  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        t99 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t99  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t99  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t99  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        # Eq. 10
        t100 = sb1*xd
        t101 = cb1*yd - t100
        qd1 = t101*t26  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t27*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t102 = sb2*xd
        t103 = cb2*yd - t102
        qd2 = t103*t30  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t31*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        t104 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t104*t23  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        t105 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t105*t24  # d phi_2/dt (rad/s)
        # Eq. 12
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + sphi3*vB3_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        t106 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t106*t25  # d phi_3/dt (rad/s)
        # Eq. 26
        t107 = (alphad*alphad)
        aB1_x_h = b1y*sa*t107 - t0*t107  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -t107*t3 - t107*t4  # acceleration of B1 (m/s^2), at pddot = 0
        aB2_x_h = b2y*sa*t107 - t107*t6  # acceleration of B2 (m/s^2), at pddot = 0
        aB2_y_h = -t10*t107 - t107*t9  # acceleration of B2 (m/s^2), at pddot = 0
        aB3_x_h = b3y*sa*t107 - t107*t12  # acceleration of B3 (m/s^2), at pddot = 0
        aB3_y_h = -t107*t15 - t107*t16  # acceleration of B3 (m/s^2), at pddot = 0
        # Eq. 29
        t108 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t100*t108*t18  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(-t101*t108 + t26*yd) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t109 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t102*t109*t21  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(-t103*t109 + t30*yd) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 30
        t110 = on11*qdd1_h + on12*qdd2_h
        phidd1_h = aB1_x_h*t34 + aB1_y_h*t36 + phid1*t34*(vB1_y - vE1_y) - phid1*t36*vB1_x - t110*t36 - ld1*t104/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        t111 = on21*qdd1_h + on22*qdd2_h
        phidd2_h = aB2_x_h*t37 + aB2_y_h*t39 + phid2*t37*(vB2_y - vE2_y) - phid2*t39*vB2_x - t111*t39 - ld2*t105/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        t112 = on31*qdd1_h + on32*qdd2_h
        phidd3_h = aB3_x_h*t40 + aB3_y_h*t42 + phid3*t40*(vB3_y - vE3_y) - phid3*t42*vB3_x - t112*t42 - ld3*t106/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0
        # Eq. 31
        aE1_y_h = t110  # acceleration of E_1 (m/s^2), at pddot = 0
        aE2_y_h = t111  # acceleration of E_2 (m/s^2), at pddot = 0
        aE3_y_h = t112  # acceleration of E_3 (m/s^2), at pddot = 0
        # Eqs. 32-33
        t113 = g + qdd1_h
        F_slider1_y_h = -m11*t113  # inertial force on slider1 (N), at pddot = 0
        t114 = g + qdd2_h
        F_slider2_y_h = -m12*t114  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t20 + bdd1_h*t43 + t113)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t113*t44  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t22 + bdd2_h*t45 + t114)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t114*t46  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t115 = (phid1*phid1)
        t116 = aE1_y_h + g
        F_upper1_y_h = -m31*((0.5)*cphi1*l11*t115 + phidd1_h*t49 + t116)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t116*t50  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t117 = (phid2*phid2)
        t118 = aE2_y_h + g
        F_upper2_y_h = -m32*((0.5)*cphi2*l21*t117 + phidd2_h*t53 + t118)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t118*t54  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        t119 = (phid3*phid3)
        t120 = aE3_y_h + g
        F_upper3_y_h = -m33*((0.5)*cphi3*l31*t119 + phidd3_h*t57 + t120)  # inertial force on upper3 (N), at pddot = 0
        M_upper3_h = -I33*phidd3_h - t120*t58  # inertial moment on upper3 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h - phidd1_h*t93 + t115*t94)  # inertial force on lower1 (N), at pddot = 0
        t121 = aB1_y_h + g
        F_lower1_y_h = -m41*(-phidd1_h*t94 - t115*t93 + t121)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-aB1_x_h*t93 - t121*t94)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        F_lower2_x_h = -m42*(aB2_x_h - phidd2_h*t95 + t117*t96)  # inertial force on lower2 (N), at pddot = 0
        t122 = aB2_y_h + g
        F_lower2_y_h = -m42*(-phidd2_h*t96 - t117*t95 + t122)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-aB2_x_h*t95 - t122*t96)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        F_lower3_x_h = -m43*(aB3_x_h - phidd3_h*t97 + t119*t98)  # inertial force on lower3 (N), at pddot = 0
        t123 = aB3_y_h + g
        F_lower3_y_h = -m43*(-phidd3_h*t98 - t119*t97 + t123)  # inertial force on lower3 (N), at pddot = 0
        M_lower3_h = -I43*phidd3_h - m43*(-aB3_x_h*t97 - t123*t98)  # inertial moment on lower3 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t107*t89  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t107 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t89  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        Q_x_h = F_link1_y_h*sb1*t26 + F_link2_y_h*sb2*t30 - F_lower1_x_h - F_lower2_x_h - F_lower3_x_h - F_platform_x_h + F_slider1_y_h*sb1*t26 + F_slider2_y_h*sb2*t30 + F_upper1_y_h*t68 + F_upper2_y_h*t69 + F_upper3_y_h*t70 - M_link1_h*t27 - M_link2_h*t31 - M_lower1_h*t71 - M_lower2_h*t72 - M_lower3_h*t73 - M_upper1_h*t71 - M_upper2_h*t72 - M_upper3_h*t73  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_lower3_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t74 - F_upper2_y_h*t75 - F_upper3_y_h*t76 - M_lower1_h*t78 - M_lower2_h*t80 - M_lower3_h*t82 - M_upper1_h*t78 - M_upper2_h*t80 - M_upper3_h*t82  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*t5 - F_lower1_y_h*t2 + F_lower2_x_h*t11 - F_lower2_y_h*t8 + F_lower3_x_h*t17 - F_lower3_y_h*t14 - M_lower1_h*t83 - M_lower2_h*t84 - M_lower3_h*t85 - M_platform_h - M_upper1_h*t83 - M_upper2_h*t84 - M_upper3_h*t85  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t29  # dq1/dx (m/m)
        J_q2_x = t33  # dq2/dx (m/m)
        J_l1_x = -cphi1*t68 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t77  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t69 + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*t79  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        J_l3_x = -cphi3*t70 + sphi3  # dl3/dx (m/m)
        J_l3_y = cphi3*t81  # dl3/dy (m/m)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t124 = tau3*w3
        t125 = tau4*w4
        t126 = tau5*w5
        t127 = tau1*w1
        t128 = tau2*w2
        Qa_x = J_l1_x*t124 + J_l2_x*t125 + J_l3_x*t126 + J_q1_x*t127 + J_q2_x*t128  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t124 + J_l2_y*t125 + J_l3_y*t126 + t127 + t128  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t124 + J_l2_a*t125 + J_l3_a*t126  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t129 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t130 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t131 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t129 + Q_x_m1*t130 + Q_x_m2*t131  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t129  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t130  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t131  # M^-1, entry (2, 0)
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
