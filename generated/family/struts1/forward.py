"""Forward dynamics: the platform accelerations that given actuator forces produce.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-43 and 50, solved for pddot.

Template: derive/codegen/backends/numba/kernel_module.py
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41')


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
    tau : (3, N) float64, rows (tau1, tau2, tau3)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (3,) float64, actuator activity weights (1 active, 0 inactive), joint order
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
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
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
        # Eq. 2
        t6 = 1.0/L1
        t7 = (0.5)*d
        sb1 = t6*(t7 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t8 = L1*cb1
        q1 = t8 + y  # slider 1 position (m)
        # Eq. 2
        t9 = 1.0/L2
        sb2 = t9*(-t7 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t10 = L2*cb2
        q2 = t10 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t7 + on12*t7  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t11 = 1.0/l1
        sphi1 = -BE1_x*t11  # sin(phi_1)
        cphi1 = BE1_y*t11  # cos(phi_1)
        # Eq. 29
        t12 = 1.0/cb1
        t13 = t12*t6
        bdd1_m0 = t13  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t14 = sb1*t12
        t15 = -t14
        qdd1_m0 = t15  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t16 = 1.0/cb2
        t17 = t16*t9
        bdd2_m0 = t17  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t18 = sb2*t16
        t19 = -t18
        qdd2_m0 = t19  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t20 = cphi1*t11
        t21 = on11*qdd1_m0 + on12*qdd2_m0
        t22 = sphi1*t11
        phidd1_m0 = t20 - t21*t22  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t21  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t23 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t23 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = m21*t23
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t24  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t25 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t25 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t26 = m22*t25
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t26  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t27 = (0.5)*phidd1_m0
        t28 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t27*t28)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t29 = (0.5)*t28
        t30 = m31*t29
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t30  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t31 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t27*t31 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t32 = l12*sphi1
        F_lower1_y_m0 = m41*t27*t32  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t33 = -mN
        F_platform_x_m0 = t33  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t34 = (0.5)*l0*mN
        t35 = ca*t34
        M_platform_m0 = t35  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t36 = on11*t14 + on12*t18
        t37 = t11*(cphi1 + sphi1*t36)
        Q_x_m0 = F_link1_y_m0*sb1*t12 + F_link2_y_m0*sb2*t16 - F_lower1_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t12 + F_slider2_y_m0*sb2*t16 + F_upper1_y_m0*t36 - M_link1_m0*t13 - M_link2_m0*t17 - M_lower1_m0*t37 - M_upper1_m0*t37  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t38 = on11 + on12
        t39 = t38 - 1.0
        t40 = -t22*t39
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t38 - M_lower1_m0*t40 - M_upper1_m0*t40  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t41 = t11*(-cphi1*t5 + sphi1*t2)
        Q_alpha_m0 = F_lower1_x_m0*t5 - F_lower1_y_m0*t2 - M_lower1_m0*t41 - M_platform_m0 - M_upper1_m0*t41  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t11 - t22*t38  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t38  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t24  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t26  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t42 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t28*t42)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t30  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t31  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t32*t42 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t33  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t43 = sa*t34
        M_platform_m1 = t43  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*t14 + F_link2_y_m1*t18 - F_lower1_x_m1 + F_slider1_y_m1*t14 + F_slider2_y_m1*t18 + F_upper1_y_m1*t36 - M_link1_m1*t13 - M_link2_m1*t17 - M_lower1_m1*t37 - M_upper1_m1*t37  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t38 - M_lower1_m1*t40 - M_upper1_m1*t40  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t5 - F_lower1_y_m1*t2 - M_lower1_m1*t41 - M_platform_m1 - M_upper1_m1*t41  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t5  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t2  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t20 + aB1_y_m2*t22  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t44 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t28*t44  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t31*t44)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t32*t44)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t45 = (0.5)*t31
        t46 = (0.5)*t32
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-aB1_x_m2*t45 - aB1_y_m2*t46)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t35  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t43  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t36 - M_lower1_m2*t37 - M_upper1_m2*t37  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t38 - M_lower1_m2*t40 - M_upper1_m2*t40  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t5 - F_lower1_y_m2*t2 - M_lower1_m2*t41 - M_platform_m2 - M_upper1_m2*t41  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        vB1_x = -alphad*t3 - alphad*t4 + xd  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        # Eq. 10
        t47 = sb1*xd
        t48 = cb1*yd - t47
        qd1 = t12*t48  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t13*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t49 = sb2*xd
        t50 = cb2*yd - t49
        qd2 = t16*t50  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t17*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        t51 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t11*t51  # d phi_1/dt (rad/s)
        # Eq. 26
        t52 = (alphad*alphad)
        aB1_x_h = b1y*sa*t52 - t0*t52  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -t3*t52 - t4*t52  # acceleration of B1 (m/s^2), at pddot = 0
        # Eq. 29
        t53 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t47*t53*t6  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(t12*yd - t48*t53) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t54 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t49*t54*t9  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(t16*yd - t50*t54) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 30
        t55 = on11*qdd1_h + on12*qdd2_h
        phidd1_h = aB1_x_h*t20 + aB1_y_h*t22 + phid1*t20*(vB1_y - vE1_y) - phid1*t22*vB1_x - t22*t55 - ld1*t51/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 31
        aE1_y_h = t55  # acceleration of E_1 (m/s^2), at pddot = 0
        # Eqs. 32-33
        t56 = g + qdd1_h
        F_slider1_y_h = -m11*t56  # inertial force on slider1 (N), at pddot = 0
        t57 = g + qdd2_h
        F_slider2_y_h = -m12*t57  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t8 + bdd1_h*t23 + t56)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t24*t56  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t10 + bdd2_h*t25 + t57)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t26*t57  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t58 = (phid1*phid1)
        t59 = aE1_y_h + g
        F_upper1_y_h = -m31*((0.5)*cphi1*l11*t58 + phidd1_h*t29 + t59)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t30*t59  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h - phidd1_h*t45 + t46*t58)  # inertial force on lower1 (N), at pddot = 0
        t60 = aB1_y_h + g
        F_lower1_y_h = -m41*(-phidd1_h*t46 - t45*t58 + t60)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-aB1_x_h*t45 - t46*t60)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t43*t52  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t52 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t43  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        Q_x_h = F_link1_y_h*sb1*t12 + F_link2_y_h*sb2*t16 - F_lower1_x_h - F_platform_x_h + F_slider1_y_h*sb1*t12 + F_slider2_y_h*sb2*t16 + F_upper1_y_h*t36 - M_link1_h*t13 - M_link2_h*t17 - M_lower1_h*t37 - M_upper1_h*t37  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t38 - M_lower1_h*t40 - M_upper1_h*t40  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*t5 - F_lower1_y_h*t2 - M_lower1_h*t41 - M_platform_h - M_upper1_h*t41  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t15  # dq1/dx (m/m)
        J_q2_x = t19  # dq2/dx (m/m)
        J_l1_x = -cphi1*t36 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t39  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t61 = tau3*w3
        t62 = tau1*w1
        t63 = tau2*w2
        Qa_x = J_l1_x*t61 + J_q1_x*t62 + J_q2_x*t63  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t61 + t62 + t63  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t61  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t64 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t65 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t66 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t64 + Q_x_m1*t65 + Q_x_m2*t66  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t64  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t65  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t66  # M^-1, entry (2, 0)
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
