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
        BE1_x = -B1_x + a1x + (0.5)*d*on12 - on11*t19  # E_1 - B1 (m)
        BE1_y = -B1_y + a1y + on11*q1 + on12*q2  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t23 = 1.0/l1
        sphi1 = -BE1_x*t23  # sin(phi_1)
        cphi1 = BE1_y*t23  # cos(phi_1)
        BE2_x = -B2_x + a2x + (0.5)*d*on22 - on21*t19  # E_2 - B2 (m)
        BE2_y = -B2_y + a2y + on21*q1 + on22*q2  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t24 = 1.0/l2
        sphi2 = -BE2_x*t24  # sin(phi_2)
        cphi2 = BE2_y*t24  # cos(phi_2)
        BE3_x = -B3_x + a3x + (0.5)*d*on32 - on31*t19  # E_3 - B3 (m)
        BE3_y = -B3_y + a3y + on31*q1 + on32*q2  # E_3 - B3 (m)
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
        t34 = on11*qdd1_m0
        t35 = sphi1*t23
        t36 = on12*qdd2_m0
        phidd1_m0 = cphi1*t23 - t34*t35 - t35*t36  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t37 = on21*qdd1_m0
        t38 = sphi2*t24
        t39 = on22*qdd2_m0
        phidd2_m0 = cphi2*t24 - t37*t38 - t38*t39  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t40 = on31*qdd1_m0
        t41 = sphi3*t25
        t42 = on32*qdd2_m0
        phidd3_m0 = cphi3*t25 - t40*t41 - t41*t42  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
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
        t49 = t34 + t36
        F_upper1_y_m0 = -m31*(t47*t48 + t49)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t50 = (0.5)*t48
        t51 = m31*t50
        M_upper1_m0 = -I31*phidd1_m0 - t49*t51  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t52 = (0.5)*phidd2_m0
        t53 = l21*sphi2
        t54 = t37 + t39
        F_upper2_y_m0 = -m32*(t52*t53 + t54)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t55 = (0.5)*t53
        t56 = m32*t55
        M_upper2_m0 = -I32*phidd2_m0 - t54*t56  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t57 = (0.5)*phidd3_m0
        t58 = l31*sphi3
        t59 = t40 + t42
        F_upper3_y_m0 = -m33*(t57*t58 + t59)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t60 = (0.5)*t58
        t61 = m33*t60
        M_upper3_m0 = -I33*phidd3_m0 - t59*t61  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t62 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t47*t62 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t63 = l12*sphi1
        F_lower1_y_m0 = m41*t47*t63  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t64 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t52*t64 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t65 = l22*sphi2
        F_lower2_y_m0 = m42*t52*t65  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t66 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t57*t66 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t67 = l32*sphi3
        F_lower3_y_m0 = m43*t57*t67  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t68 = -mN
        F_platform_x_m0 = t68  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t69 = (0.5)*l0*mN
        t70 = ca*t69
        M_platform_m0 = t70  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t71 = on11*t28
        t72 = on12*t32
        t73 = t71 + t72
        t74 = on21*t28
        t75 = on22*t32
        t76 = t74 + t75
        t77 = on31*t28
        t78 = on32*t32
        t79 = t77 + t78
        t80 = t23*(cphi1 + sphi1*t71 + sphi1*t72)
        t81 = t24*(cphi2 + sphi2*t74 + sphi2*t75)
        t82 = t25*(cphi3 + sphi3*t77 + sphi3*t78)
        Q_x_m0 = F_link1_y_m0*sb1*t26 + F_link2_y_m0*sb2*t30 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t26 + F_slider2_y_m0*sb2*t30 + F_upper1_y_m0*t73 + F_upper2_y_m0*t76 + F_upper3_y_m0*t79 - M_link1_m0*t27 - M_link2_m0*t31 - M_lower1_m0*t80 - M_lower2_m0*t81 - M_lower3_m0*t82 - M_upper1_m0*t80 - M_upper2_m0*t81 - M_upper3_m0*t82  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t83 = on11 + on12
        t84 = on21 + on22
        t85 = on31 + on32
        t86 = t83 - 1.0
        t87 = -t35*t86
        t88 = t84 - 1.0
        t89 = -t38*t88
        t90 = t85 - 1.0
        t91 = -t41*t90
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t83 - F_upper2_y_m0*t84 - F_upper3_y_m0*t85 - M_lower1_m0*t87 - M_lower2_m0*t89 - M_lower3_m0*t91 - M_upper1_m0*t87 - M_upper2_m0*t89 - M_upper3_m0*t91  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t92 = t23*(-cphi1*t5 + sphi1*t2)
        t93 = t24*(-cphi2*t11 + sphi2*t8)
        t94 = t25*(-cphi3*t17 + sphi3*t14)
        Q_alpha_m0 = F_lower1_x_m0*t5 - F_lower1_y_m0*t2 + F_lower2_x_m0*t11 - F_lower2_y_m0*t8 + F_lower3_x_m0*t17 - F_lower3_y_m0*t14 - M_lower1_m0*t92 - M_lower2_m0*t93 - M_lower3_m0*t94 - M_platform_m0 - M_upper1_m0*t92 - M_upper2_m0*t93 - M_upper3_m0*t94  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = -on11*t35 - on12*t35 + sphi1*t23  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = -on21*t38 - on22*t38 + sphi2*t24  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = -on31*t41 - on32*t41 + sphi3*t25  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t44  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t46  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t95 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(t48*t95 + t83)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - t51*t83  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t96 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(t53*t96 + t84)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - t56*t84  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t97 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(t58*t97 + t85)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - t61*t85  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t62  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t63*t95 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t64  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t65*t96 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t66  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t67*t97 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t68  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t98 = sa*t69
        M_platform_m1 = t98  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t26 + F_link2_y_m1*sb2*t30 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 + F_slider1_y_m1*sb1*t26 + F_slider2_y_m1*sb2*t30 + F_upper1_y_m1*t73 + F_upper2_y_m1*t76 + F_upper3_y_m1*t79 - M_link1_m1*t27 - M_link2_m1*t31 - M_lower1_m1*t80 - M_lower2_m1*t81 - M_lower3_m1*t82 - M_upper1_m1*t80 - M_upper2_m1*t81 - M_upper3_m1*t82  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t83 - F_upper2_y_m1*t84 - F_upper3_y_m1*t85 - M_lower1_m1*t87 - M_lower2_m1*t89 - M_lower3_m1*t91 - M_upper1_m1*t87 - M_upper2_m1*t89 - M_upper3_m1*t91  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t5 - F_lower1_y_m1*t2 + F_lower2_x_m1*t11 - F_lower2_y_m1*t8 + F_lower3_x_m1*t17 - F_lower3_y_m1*t14 - M_lower1_m1*t92 - M_lower2_m1*t93 - M_lower3_m1*t94 - M_platform_m1 - M_upper1_m1*t92 - M_upper2_m1*t93 - M_upper3_m1*t94  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t5  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t2  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t11  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t8  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -t17  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = t14  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*cphi1*t23 + aB1_y_m2*t35  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*cphi2*t24 + aB2_y_m2*t38  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*cphi3*t25 + aB3_y_m2*t41  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t99 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t48*t99  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t100 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t100*t53  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t101 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -m33*t101*t58  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t62*t99)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t63*t99)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t102 = (0.5)*t62
        t103 = (0.5)*t63
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-aB1_x_m2*t102 - aB1_y_m2*t103)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t100*t64)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t100*t65)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t104 = (0.5)*t64
        t105 = (0.5)*t65
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-aB2_x_m2*t104 - aB2_y_m2*t105)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t101*t66)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t101*t67)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t106 = (0.5)*t66
        t107 = (0.5)*t67
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-aB3_x_m2*t106 - aB3_y_m2*t107)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t70  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t98  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t73 + F_upper2_y_m2*t76 + F_upper3_y_m2*t79 - M_lower1_m2*t80 - M_lower2_m2*t81 - M_lower3_m2*t82 - M_upper1_m2*t80 - M_upper2_m2*t81 - M_upper3_m2*t82  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t83 - F_upper2_y_m2*t84 - F_upper3_y_m2*t85 - M_lower1_m2*t87 - M_lower2_m2*t89 - M_lower3_m2*t91 - M_upper1_m2*t87 - M_upper2_m2*t89 - M_upper3_m2*t91  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t5 - F_lower1_y_m2*t2 + F_lower2_x_m2*t11 - F_lower2_y_m2*t8 + F_lower3_x_m2*t17 - F_lower3_y_m2*t14 - M_lower1_m2*t92 - M_lower2_m2*t93 - M_lower3_m2*t94 - M_platform_m2 - M_upper1_m2*t92 - M_upper2_m2*t93 - M_upper3_m2*t94  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        t108 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t108  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t108  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t108  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        # Eq. 10
        t109 = sb1*xd
        t110 = cb1*yd - t109
        qd1 = t110*t26  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t27*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t111 = sb2*xd
        t112 = cb2*yd - t111
        qd2 = t112*t30  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t31*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t113 = on11*qd1
        t114 = on12*qd2
        ld1 = cphi1*t113 + cphi1*t114 - cphi1*vB1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        t115 = cphi1*vB1_x - sphi1*t113 - sphi1*t114 + sphi1*vB1_y
        phid1 = t115*t23  # d phi_1/dt (rad/s)
        # Eq. 12
        t116 = on21*qd1
        t117 = on22*qd2
        ld2 = cphi2*t116 + cphi2*t117 - cphi2*vB2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        t118 = cphi2*vB2_x - sphi2*t116 - sphi2*t117 + sphi2*vB2_y
        phid2 = t118*t24  # d phi_2/dt (rad/s)
        # Eq. 12
        t119 = on31*qd1
        t120 = on32*qd2
        ld3 = cphi3*t119 + cphi3*t120 - cphi3*vB3_y + sphi3*vB3_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        t121 = cphi3*vB3_x - sphi3*t119 - sphi3*t120 + sphi3*vB3_y
        phid3 = t121*t25  # d phi_3/dt (rad/s)
        # Eq. 26
        t122 = (alphad*alphad)
        aB1_x_h = b1y*sa*t122 - t0*t122  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -t122*t3 - t122*t4  # acceleration of B1 (m/s^2), at pddot = 0
        aB2_x_h = b2y*sa*t122 - t122*t6  # acceleration of B2 (m/s^2), at pddot = 0
        aB2_y_h = -t10*t122 - t122*t9  # acceleration of B2 (m/s^2), at pddot = 0
        aB3_x_h = b3y*sa*t122 - t12*t122  # acceleration of B3 (m/s^2), at pddot = 0
        aB3_y_h = -t122*t15 - t122*t16  # acceleration of B3 (m/s^2), at pddot = 0
        # Eq. 29
        t123 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t109*t123*t18  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(-t110*t123 + t26*yd) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t124 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t111*t124*t21  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(-t112*t124 + t30*yd) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 30
        t125 = on11*qdd1_h
        t126 = on12*qdd2_h
        phidd1_h = aB1_x_h*cphi1*t23 + aB1_y_h*sphi1*t23 + cphi1*phid1*t23*(-t113 - t114 + vB1_y) - phid1*t35*vB1_x - t125*t35 - t126*t35 - ld1*t115/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        t127 = on21*qdd1_h
        t128 = on22*qdd2_h
        phidd2_h = aB2_x_h*cphi2*t24 + aB2_y_h*sphi2*t24 + cphi2*phid2*t24*(-t116 - t117 + vB2_y) - phid2*t38*vB2_x - t127*t38 - t128*t38 - ld2*t118/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        t129 = on31*qdd1_h
        t130 = on32*qdd2_h
        phidd3_h = aB3_x_h*cphi3*t25 + aB3_y_h*sphi3*t25 + cphi3*phid3*t25*(-t119 - t120 + vB3_y) - phid3*t41*vB3_x - t129*t41 - t130*t41 - ld3*t121/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0
        # Eqs. 32-33
        t131 = g + qdd1_h
        F_slider1_y_h = -m11*t131  # inertial force on slider1 (N), at pddot = 0
        t132 = g + qdd2_h
        F_slider2_y_h = -m12*t132  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t20 + bdd1_h*t43 + t131)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t131*t44  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t22 + bdd2_h*t45 + t132)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t132*t46  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t133 = (phid1*phid1)
        t134 = g + t125 + t126
        F_upper1_y_h = -m31*((0.5)*cphi1*l11*t133 + phidd1_h*t50 + t134)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t134*t51  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t135 = (phid2*phid2)
        t136 = g + t127 + t128
        F_upper2_y_h = -m32*((0.5)*cphi2*l21*t135 + phidd2_h*t55 + t136)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t136*t56  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        t137 = (phid3*phid3)
        t138 = g + t129 + t130
        F_upper3_y_h = -m33*((0.5)*cphi3*l31*t137 + phidd3_h*t60 + t138)  # inertial force on upper3 (N), at pddot = 0
        M_upper3_h = -I33*phidd3_h - t138*t61  # inertial moment on upper3 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h - phidd1_h*t102 + t103*t133)  # inertial force on lower1 (N), at pddot = 0
        t139 = aB1_y_h + g
        F_lower1_y_h = -m41*(-phidd1_h*t103 - t102*t133 + t139)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-aB1_x_h*t102 - t103*t139)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        F_lower2_x_h = -m42*(aB2_x_h - phidd2_h*t104 + t105*t135)  # inertial force on lower2 (N), at pddot = 0
        t140 = aB2_y_h + g
        F_lower2_y_h = -m42*(-phidd2_h*t105 - t104*t135 + t140)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-aB2_x_h*t104 - t105*t140)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        F_lower3_x_h = -m43*(aB3_x_h - phidd3_h*t106 + t107*t137)  # inertial force on lower3 (N), at pddot = 0
        t141 = aB3_y_h + g
        F_lower3_y_h = -m43*(-phidd3_h*t107 - t106*t137 + t141)  # inertial force on lower3 (N), at pddot = 0
        M_lower3_h = -I43*phidd3_h - m43*(-aB3_x_h*t106 - t107*t141)  # inertial moment on lower3 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t122*t98  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t122 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t98  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        Q_x_h = F_link1_y_h*sb1*t26 + F_link2_y_h*sb2*t30 - F_lower1_x_h - F_lower2_x_h - F_lower3_x_h - F_platform_x_h + F_slider1_y_h*sb1*t26 + F_slider2_y_h*sb2*t30 + F_upper1_y_h*t73 + F_upper2_y_h*t76 + F_upper3_y_h*t79 - M_link1_h*t27 - M_link2_h*t31 - M_lower1_h*t80 - M_lower2_h*t81 - M_lower3_h*t82 - M_upper1_h*t80 - M_upper2_h*t81 - M_upper3_h*t82  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_lower3_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t83 - F_upper2_y_h*t84 - F_upper3_y_h*t85 - M_lower1_h*t87 - M_lower2_h*t89 - M_lower3_h*t91 - M_upper1_h*t87 - M_upper2_h*t89 - M_upper3_h*t91  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*t5 - F_lower1_y_h*t2 + F_lower2_x_h*t11 - F_lower2_y_h*t8 + F_lower3_x_h*t17 - F_lower3_y_h*t14 - M_lower1_h*t92 - M_lower2_h*t93 - M_lower3_h*t94 - M_platform_h - M_upper1_h*t92 - M_upper2_h*t93 - M_upper3_h*t94  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t29  # dq1/dx (m/m)
        J_q2_x = t33  # dq2/dx (m/m)
        J_l1_x = -cphi1*t71 - cphi1*t72 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t86  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t74 - cphi2*t75 + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*t88  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        J_l3_x = -cphi3*t77 - cphi3*t78 + sphi3  # dl3/dx (m/m)
        J_l3_y = cphi3*t90  # dl3/dy (m/m)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t142 = tau3*w3
        t143 = tau4*w4
        t144 = tau5*w5
        t145 = tau1*w1
        t146 = tau2*w2
        Qa_x = J_l1_x*t142 + J_l2_x*t143 + J_l3_x*t144 + J_q1_x*t145 + J_q2_x*t146  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t142 + J_l2_y*t143 + J_l3_y*t144 + t145 + t146  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t142 + J_l2_a*t143 + J_l3_a*t144  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t147 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t148 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t149 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t147 + Q_x_m1*t148 + Q_x_m2*t149  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t147  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t148  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t149  # M^-1, entry (2, 0)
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
