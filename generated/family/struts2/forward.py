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

    Operations per sample of the emitted expressions: 291 additions, 476 multiplications, 9 divisions, 6 square roots, 2 sines and cosines.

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
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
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
        # Eq. 29
        t7 = 1.0/cb1
        t8 = t0*t7
        bdd1_m0 = t8  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t9 = sb1*t7
        t10 = -t9
        qdd1_m0 = t10  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t11 = 1.0/cb2
        t12 = t11*t3
        bdd2_m0 = t12  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t13 = sb2*t11
        t14 = -t13
        qdd2_m0 = t14  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = on11*qdd1_m0 + on12*qdd2_m0  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = on21*qdd1_m0 + on22*qdd2_m0  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t15 = aE1_y_m0*sphi1
        phidd1_m0 = t5*(cphi1 - t15)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t16 = aE2_y_m0*sphi2
        phidd2_m0 = t6*(cphi2 - t16)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t17 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t17 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t18 = m21*t17
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t18  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t19 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t19 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t20 = m22*t19
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t20  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t21 = (0.5)*phidd1_m0
        t22 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t21*t22)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t23 = (0.5)*m31
        M_upper1_m0 = -I31*phidd1_m0 - l11*t15*t23  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = (0.5)*phidd2_m0
        t25 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t24*t25)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t26 = (0.5)*m32
        M_upper2_m0 = -I32*phidd2_m0 - l21*t16*t26  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t27 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t21*t27 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t28 = l12*sphi1
        F_lower1_y_m0 = m41*t21*t28  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t29 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t24*t29 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = l22*sphi2
        F_lower2_y_m0 = m42*t24*t30  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t31 = -mN
        F_platform_x_m0 = t31  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t32 = (0.5)*l0*mN
        t33 = ca*t32
        M_platform_m0 = t33  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t34 = on11*t9 + on12*t13
        t35 = on21*t9 + on22*t13
        t36 = cphi1 + sphi1*t34
        t37 = t5*(M_lower1_m0 + M_upper1_m0)
        t38 = cphi2 + sphi2*t35
        t39 = t6*(M_lower2_m0 + M_upper2_m0)
        Q_x_m0 = F_link1_y_m0*sb1*t7 + F_link2_y_m0*sb2*t11 - F_lower1_x_m0 - F_lower2_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t7 + F_slider2_y_m0*sb2*t11 + F_upper1_y_m0*t34 + F_upper2_y_m0*t35 - M_link1_m0*t8 - M_link2_m0*t12 - t36*t37 - t38*t39  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t40 = on11 + on12
        t41 = on21 + on22
        t42 = t40 - 1.0
        t43 = -t42
        t44 = t41 - 1.0
        t45 = -t44
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t40 - F_upper2_y_m0*t41 - sphi1*t37*t43 - sphi2*t39*t45  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t46 = -cphi1*rB1_y + rB1_x*sphi1
        t47 = -cphi2*rB2_y + rB2_x*sphi2
        Q_alpha_m0 = F_lower1_x_m0*rB1_y - F_lower1_y_m0*rB1_x + F_lower2_x_m0*rB2_y - F_lower2_y_m0*rB2_x - M_platform_m0 - t37*t46 - t39*t47  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t40  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t41  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 30
        t48 = sphi1*t5
        phidd1_m1 = t48*(1.0 - aE1_y_m1)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t49 = sphi2*t6
        phidd2_m1 = t49*(1.0 - aE2_y_m1)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t18  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t20  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t50 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t22*t50)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t51 = t22*t23
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t51  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t52 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t25*t52)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t53 = t25*t26
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t53  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t27  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t28*t50 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t29  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t30*t52 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t31  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t54 = sa*t32
        M_platform_m1 = t54  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        t55 = M_lower1_m1 + M_upper1_m1
        t56 = t5*t55
        t57 = M_lower2_m1 + M_upper2_m1
        t58 = t57*t6
        Q_x_m1 = F_link1_y_m1*t9 + F_link2_y_m1*t13 - F_lower1_x_m1 - F_lower2_x_m1 + F_slider1_y_m1*t9 + F_slider2_y_m1*t13 + F_upper1_y_m1*t34 + F_upper2_y_m1*t35 - M_link1_m1*t8 - M_link2_m1*t12 - t36*t56 - t38*t58  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t59 = t43*t48
        t60 = t45*t49
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t40 - F_upper2_y_m1*t41 - t55*t59 - t57*t60  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*rB1_y - F_lower1_y_m1*rB1_x + F_lower2_x_m1*rB2_y - F_lower2_y_m1*rB2_x - M_platform_m1 - t46*t56 - t47*t58  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -rB1_y  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = rB1_x  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -rB2_y  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = rB2_x  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        t61 = aB1_x_m2*cphi1
        t62 = aB1_y_m2*sphi1
        phidd1_m2 = t5*(t61 + t62)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t63 = aB2_x_m2*cphi2
        t64 = aB2_y_m2*sphi2
        phidd2_m2 = t6*(t63 + t64)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t65 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t22*t65  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t66 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t25*t66  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t27*t65)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t28*t65)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t67 = (0.5)*l12
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-t61*t67 - t62*t67)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t29*t66)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t30*t66)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t68 = (0.5)*l22
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-t63*t68 - t64*t68)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t33  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t54  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        t69 = M_lower1_m2 + M_upper1_m2
        t70 = t5*t69
        t71 = M_lower2_m2 + M_upper2_m2
        t72 = t6*t71
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t34 + F_upper2_y_m2*t35 - t36*t70 - t38*t72  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t40 - F_upper2_y_m2*t41 - t59*t69 - t60*t71  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*rB1_y - F_lower1_y_m2*rB1_x + F_lower2_x_m2*rB2_y - F_lower2_y_m2*rB2_x - M_platform_m2 - t46*t70 - t47*t72  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        t73 = -xd
        vB1_x = -alphad*rB1_y - t73  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t73  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        # Eq. 10
        t74 = sb1*xd
        t75 = cb1*yd - t74
        qd1 = t7*t75  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t8*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t76 = sb2*xd
        t77 = cb2*yd - t76
        qd2 = t11*t77  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t12*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        phid2 = t6*(cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y)  # d phi_2/dt (rad/s)
        # Eq. 26
        t78 = (alphad*alphad)
        aB1_x_h = -rB1_x*t78  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -rB1_y*t78  # acceleration of B1 (m/s^2), at pddot = 0
        aB2_x_h = -rB2_x*t78  # acceleration of B2 (m/s^2), at pddot = 0
        aB2_y_h = -rB2_y*t78  # acceleration of B2 (m/s^2), at pddot = 0
        # Eq. 29
        t79 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t0*t74*t79  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(t7*yd - t75*t79) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t80 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t3*t76*t80  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(t11*yd - t77*t80) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 31
        aE1_y_h = on11*qdd1_h + on12*qdd2_h  # acceleration of E_1 (m/s^2), at pddot = 0
        aE2_y_h = on21*qdd1_h + on22*qdd2_h  # acceleration of E_2 (m/s^2), at pddot = 0
        # Eq. 30
        t81 = aB1_x_h*cphi1
        phidd1_h = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y_h - aE1_y_h) + t81)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        t82 = aB2_x_h*cphi2
        phidd2_h = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y_h - aE2_y_h) + t82)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        # Eqs. 32-33
        t83 = g + qdd1_h
        F_slider1_y_h = -m11*t83  # inertial force on slider1 (N), at pddot = 0
        t84 = g + qdd2_h
        F_slider2_y_h = -m12*t84  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t2 + bdd1_h*t17 + t83)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t18*t83  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t4 + bdd2_h*t19 + t84)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t20*t84  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t85 = (0.5)*(phid1*phid1)
        t86 = (0.5)*phidd1_h
        t87 = aE1_y_h + g
        F_upper1_y_h = -m31*(cphi1*l11*t85 + t22*t86 + t87)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t51*t87  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t88 = (0.5)*(phid2*phid2)
        t89 = (0.5)*phidd2_h
        t90 = aE2_y_h + g
        F_upper2_y_h = -m32*(cphi2*l21*t88 + t25*t89 + t90)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t53*t90  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h - t27*t86 + t28*t85)  # inertial force on lower1 (N), at pddot = 0
        t91 = aB1_y_h + g
        F_lower1_y_h = -m41*(-t27*t85 - t28*t86 + t91)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-0.5*t28*t91 - t67*t81)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        F_lower2_x_h = -m42*(aB2_x_h - t29*t89 + t30*t88)  # inertial force on lower2 (N), at pddot = 0
        t92 = aB2_y_h + g
        F_lower2_y_h = -m42*(-t29*t88 - t30*t89 + t92)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-0.5*t30*t92 - t68*t82)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t54*t78  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t78 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t54  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        t93 = M_lower1_h + M_upper1_h
        t94 = t5*t93
        t95 = M_lower2_h + M_upper2_h
        t96 = t6*t95
        Q_x_h = F_link1_y_h*sb1*t7 + F_link2_y_h*sb2*t11 - F_lower1_x_h - F_lower2_x_h - F_platform_x_h + F_slider1_y_h*sb1*t7 + F_slider2_y_h*sb2*t11 + F_upper1_y_h*t34 + F_upper2_y_h*t35 - M_link1_h*t8 - M_link2_h*t12 - t36*t94 - t38*t96  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t40 - F_upper2_y_h*t41 - t59*t93 - t60*t95  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*rB1_y - F_lower1_y_h*rB1_x + F_lower2_x_h*rB2_y - F_lower2_y_h*rB2_x - M_platform_h - t46*t94 - t47*t96  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t10  # dq1/dx (m/m)
        J_q2_x = t14  # dq2/dx (m/m)
        J_l1_x = -cphi1*t34 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t42  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t35 + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*t44  # dl2/dy (m/m)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t97 = tau3*w3
        t98 = tau4*w4
        t99 = tau1*w1
        t100 = tau2*w2
        Qa_x = J_l1_x*t97 + J_l2_x*t98 + J_q1_x*t99 + J_q2_x*t100  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t97 + J_l2_y*t98 + t100 + t99  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t97 + J_l2_a*t98  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t101 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t102 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t103 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t101 + Q_x_m1*t102 + Q_x_m2*t103  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t101  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t102  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t103  # M^-1, entry (2, 0)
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
