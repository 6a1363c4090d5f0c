"""Forward dynamics: the platform accelerations that given actuator forces produce.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-43 and 50, solved for pddot.

Template: derive/codegen/backends/numba/kernel_module.py
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42')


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
    tau : (4, N) float64, rows (tau1, tau2, tau3, tau4)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (44,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (4,) float64, actuator activity weights (1 active, 0 inactive), joint order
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
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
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
        # Eq. 2
        t12 = 1.0/L1
        t13 = (0.5)*d
        sb1 = t12*(t13 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t14 = L1*cb1
        q1 = t14 + y  # slider 1 position (m)
        # Eq. 2
        t15 = 1.0/L2
        sb2 = t15*(-t13 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t16 = L2*cb2
        q2 = t16 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t13 + on12*t13  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t13 + on22*t13  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t17 = 1.0/l1
        sphi1 = -BE1_x*t17  # sin(phi_1)
        cphi1 = BE1_y*t17  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t18 = 1.0/l2
        sphi2 = -BE2_x*t18  # sin(phi_2)
        cphi2 = BE2_y*t18  # cos(phi_2)
        # Eq. 29
        t19 = 1.0/cb1
        t20 = t12*t19
        bdd1_m0 = t20  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t21 = sb1*t19
        t22 = -t21
        qdd1_m0 = t22  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t23 = 1.0/cb2
        t24 = t15*t23
        bdd2_m0 = t24  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t25 = sb2*t23
        t26 = -t25
        qdd2_m0 = t26  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t27 = cphi1*t17
        t28 = on11*qdd1_m0 + on12*qdd2_m0
        t29 = sphi1*t17
        phidd1_m0 = t27 - t28*t29  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = cphi2*t18
        t31 = on21*qdd1_m0 + on22*qdd2_m0
        t32 = sphi2*t18
        phidd2_m0 = t30 - t31*t32  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t28  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t31  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t33 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t33 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t34 = m21*t33
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t34  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t35 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = m22*t35
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t36  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t37 = (0.5)*phidd1_m0
        t38 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t37*t38)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = (0.5)*t38
        t40 = m31*t39
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t40  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t41 = (0.5)*phidd2_m0
        t42 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t41*t42)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t43 = (0.5)*t42
        t44 = m32*t43
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t44  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t45 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t37*t45 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t46 = l12*sphi1
        F_lower1_y_m0 = m41*t37*t46  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t47 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t41*t47 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t48 = l22*sphi2
        F_lower2_y_m0 = m42*t41*t48  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t49 = -mN
        F_platform_x_m0 = t49  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t50 = (0.5)*l0*mN
        t51 = ca*t50
        M_platform_m0 = t51  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t52 = on11*t21 + on12*t25
        t53 = on21*t21 + on22*t25
        t54 = t17*(cphi1 + sphi1*t52)
        t55 = t18*(cphi2 + sphi2*t53)
        Q_x_m0 = F_link1_y_m0*sb1*t19 + F_link2_y_m0*sb2*t23 - F_lower1_x_m0 - F_lower2_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t19 + F_slider2_y_m0*sb2*t23 + F_upper1_y_m0*t52 + F_upper2_y_m0*t53 - M_link1_m0*t20 - M_link2_m0*t24 - M_lower1_m0*t54 - M_lower2_m0*t55 - M_upper1_m0*t54 - M_upper2_m0*t55  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t56 = on11 + on12
        t57 = on21 + on22
        t58 = t56 - 1.0
        t59 = -t29*t58
        t60 = t57 - 1.0
        t61 = -t32*t60
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t56 - F_upper2_y_m0*t57 - M_lower1_m0*t59 - M_lower2_m0*t61 - M_upper1_m0*t59 - M_upper2_m0*t61  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t62 = t17*(-cphi1*t5 + sphi1*t2)
        t63 = t18*(-cphi2*t11 + sphi2*t8)
        Q_alpha_m0 = F_lower1_x_m0*t5 - F_lower1_y_m0*t2 + F_lower2_x_m0*t11 - F_lower2_y_m0*t8 - M_lower1_m0*t62 - M_lower2_m0*t63 - M_platform_m0 - M_upper1_m0*t62 - M_upper2_m0*t63  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t17 - t29*t56  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t18 - t32*t57  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t56  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t57  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t34  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t36  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t64 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t38*t64)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t40  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t65 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t42*t65)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t44  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t45  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t46*t64 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t47  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t48*t65 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t49  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t66 = sa*t50
        M_platform_m1 = t66  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t19 + F_link2_y_m1*sb2*t23 - F_lower1_x_m1 - F_lower2_x_m1 + F_slider1_y_m1*sb1*t19 + F_slider2_y_m1*sb2*t23 + F_upper1_y_m1*t52 + F_upper2_y_m1*t53 - M_link1_m1*t20 - M_link2_m1*t24 - M_lower1_m1*t54 - M_lower2_m1*t55 - M_upper1_m1*t54 - M_upper2_m1*t55  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t56 - F_upper2_y_m1*t57 - M_lower1_m1*t59 - M_lower2_m1*t61 - M_upper1_m1*t59 - M_upper2_m1*t61  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t5 - F_lower1_y_m1*t2 + F_lower2_x_m1*t11 - F_lower2_y_m1*t8 - M_lower1_m1*t62 - M_lower2_m1*t63 - M_platform_m1 - M_upper1_m1*t62 - M_upper2_m1*t63  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t5  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t2  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t11  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t8  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t27 + aB1_y_m2*t29  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t30 + aB2_y_m2*t32  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t67 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t38*t67  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t68 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t42*t68  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t45*t67)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t46*t67)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t69 = (0.5)*t45
        t70 = (0.5)*t46
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-aB1_x_m2*t69 - aB1_y_m2*t70)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t47*t68)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t48*t68)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t71 = (0.5)*t47
        t72 = (0.5)*t48
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-aB2_x_m2*t71 - aB2_y_m2*t72)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t51  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t66  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t52 + F_upper2_y_m2*t53 - M_lower1_m2*t54 - M_lower2_m2*t55 - M_upper1_m2*t54 - M_upper2_m2*t55  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t56 - F_upper2_y_m2*t57 - M_lower1_m2*t59 - M_lower2_m2*t61 - M_upper1_m2*t59 - M_upper2_m2*t61  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t5 - F_lower1_y_m2*t2 + F_lower2_x_m2*t11 - F_lower2_y_m2*t8 - M_lower1_m2*t62 - M_lower2_m2*t63 - M_platform_m2 - M_upper1_m2*t62 - M_upper2_m2*t63  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        t73 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t73  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t73  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        # Eq. 10
        t74 = sb1*xd
        t75 = cb1*yd - t74
        qd1 = t19*t75  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t20*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t76 = sb2*xd
        t77 = cb2*yd - t76
        qd2 = t23*t77  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t24*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        t78 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t17*t78  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        t79 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t18*t79  # d phi_2/dt (rad/s)
        # Eq. 26
        t80 = (alphad*alphad)
        aB1_x_h = b1y*sa*t80 - t0*t80  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -t3*t80 - t4*t80  # acceleration of B1 (m/s^2), at pddot = 0
        aB2_x_h = b2y*sa*t80 - t6*t80  # acceleration of B2 (m/s^2), at pddot = 0
        aB2_y_h = -t10*t80 - t80*t9  # acceleration of B2 (m/s^2), at pddot = 0
        # Eq. 29
        t81 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t12*t74*t81  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(t19*yd - t75*t81) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t82 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t15*t76*t82  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(t23*yd - t77*t82) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 30
        t83 = on11*qdd1_h + on12*qdd2_h
        phidd1_h = aB1_x_h*t27 + aB1_y_h*t29 + phid1*t27*(vB1_y - vE1_y) - phid1*t29*vB1_x - t29*t83 - ld1*t78/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        t84 = on21*qdd1_h + on22*qdd2_h
        phidd2_h = aB2_x_h*t30 + aB2_y_h*t32 + phid2*t30*(vB2_y - vE2_y) - phid2*t32*vB2_x - t32*t84 - ld2*t79/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 31
        aE1_y_h = t83  # acceleration of E_1 (m/s^2), at pddot = 0
        aE2_y_h = t84  # acceleration of E_2 (m/s^2), at pddot = 0
        # Eqs. 32-33
        t85 = g + qdd1_h
        F_slider1_y_h = -m11*t85  # inertial force on slider1 (N), at pddot = 0
        t86 = g + qdd2_h
        F_slider2_y_h = -m12*t86  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t14 + bdd1_h*t33 + t85)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t34*t85  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t16 + bdd2_h*t35 + t86)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t36*t86  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t87 = (phid1*phid1)
        t88 = aE1_y_h + g
        F_upper1_y_h = -m31*((0.5)*cphi1*l11*t87 + phidd1_h*t39 + t88)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t40*t88  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t89 = (phid2*phid2)
        t90 = aE2_y_h + g
        F_upper2_y_h = -m32*((0.5)*cphi2*l21*t89 + phidd2_h*t43 + t90)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t44*t90  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h - phidd1_h*t69 + t70*t87)  # inertial force on lower1 (N), at pddot = 0
        t91 = aB1_y_h + g
        F_lower1_y_h = -m41*(-phidd1_h*t70 - t69*t87 + t91)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-aB1_x_h*t69 - t70*t91)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        F_lower2_x_h = -m42*(aB2_x_h - phidd2_h*t71 + t72*t89)  # inertial force on lower2 (N), at pddot = 0
        t92 = aB2_y_h + g
        F_lower2_y_h = -m42*(-phidd2_h*t72 - t71*t89 + t92)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-aB2_x_h*t71 - t72*t92)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t66*t80  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t80 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t66  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        Q_x_h = F_link1_y_h*sb1*t19 + F_link2_y_h*sb2*t23 - F_lower1_x_h - F_lower2_x_h - F_platform_x_h + F_slider1_y_h*sb1*t19 + F_slider2_y_h*sb2*t23 + F_upper1_y_h*t52 + F_upper2_y_h*t53 - M_link1_h*t20 - M_link2_h*t24 - M_lower1_h*t54 - M_lower2_h*t55 - M_upper1_h*t54 - M_upper2_h*t55  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t56 - F_upper2_y_h*t57 - M_lower1_h*t59 - M_lower2_h*t61 - M_upper1_h*t59 - M_upper2_h*t61  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*t5 - F_lower1_y_h*t2 + F_lower2_x_h*t11 - F_lower2_y_h*t8 - M_lower1_h*t62 - M_lower2_h*t63 - M_platform_h - M_upper1_h*t62 - M_upper2_h*t63  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t22  # dq1/dx (m/m)
        J_q2_x = t26  # dq2/dx (m/m)
        J_l1_x = -cphi1*t52 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t58  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t53 + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*t60  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t93 = tau3*w3
        t94 = tau4*w4
        t95 = tau1*w1
        t96 = tau2*w2
        Qa_x = J_l1_x*t93 + J_l2_x*t94 + J_q1_x*t95 + J_q2_x*t96  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t93 + J_l2_y*t94 + t95 + t96  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t93 + J_l2_a*t94  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t97 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t98 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t99 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t97 + Q_x_m1*t98 + Q_x_m2*t99  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t97  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t98  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t99  # M^-1, entry (2, 0)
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
