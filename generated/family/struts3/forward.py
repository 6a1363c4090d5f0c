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

    Operations per sample of the emitted expressions: 390 additions, 634 multiplications, 10 divisions, 7 square roots, 2 sines and cosines.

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
        # Eq. 29
        t8 = 1.0/cb1
        t9 = t0*t8
        bdd1_m0 = t9  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t10 = sb1*t8
        t11 = -t10
        qdd1_m0 = t11  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t12 = 1.0/cb2
        t13 = t12*t3
        bdd2_m0 = t13  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t14 = sb2*t12
        t15 = -t14
        qdd2_m0 = t15  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = on11*qdd1_m0 + on12*qdd2_m0  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = on21*qdd1_m0 + on22*qdd2_m0  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = on31*qdd1_m0 + on32*qdd2_m0  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t16 = aE1_y_m0*sphi1
        phidd1_m0 = t5*(cphi1 - t16)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t17 = aE2_y_m0*sphi2
        phidd2_m0 = t6*(cphi2 - t17)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t18 = aE3_y_m0*sphi3
        phidd3_m0 = t7*(cphi3 - t18)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t19 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t19 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t20 = m21*t19
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t20  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t21 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t21 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t22 = m22*t21
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t22  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t23 = (0.5)*phidd1_m0
        t24 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t23*t24)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t25 = (0.5)*m31
        M_upper1_m0 = -I31*phidd1_m0 - l11*t16*t25  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t26 = (0.5)*phidd2_m0
        t27 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t26*t27)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t28 = (0.5)*m32
        M_upper2_m0 = -I32*phidd2_m0 - l21*t17*t28  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t29 = (0.5)*phidd3_m0
        t30 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t29*t30)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t31 = (0.5)*m33
        M_upper3_m0 = -I33*phidd3_m0 - l31*t18*t31  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t32 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t23*t32 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = l12*sphi1
        F_lower1_y_m0 = m41*t23*t33  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t34 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t26*t34 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = l22*sphi2
        F_lower2_y_m0 = m42*t26*t35  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t29*t36 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t37 = l32*sphi3
        F_lower3_y_m0 = m43*t29*t37  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t38 = -mN
        F_platform_x_m0 = t38  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = (0.5)*l0*mN
        t40 = ca*t39
        M_platform_m0 = t40  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t41 = on11*t10 + on12*t14
        t42 = on21*t10 + on22*t14
        t43 = on31*t10 + on32*t14
        t44 = cphi1 + sphi1*t41
        t45 = t5*(M_lower1_m0 + M_upper1_m0)
        t46 = cphi2 + sphi2*t42
        t47 = t6*(M_lower2_m0 + M_upper2_m0)
        t48 = cphi3 + sphi3*t43
        t49 = t7*(M_lower3_m0 + M_upper3_m0)
        Q_x_m0 = F_link1_y_m0*sb1*t8 + F_link2_y_m0*sb2*t12 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t8 + F_slider2_y_m0*sb2*t12 + F_upper1_y_m0*t41 + F_upper2_y_m0*t42 + F_upper3_y_m0*t43 - M_link1_m0*t9 - M_link2_m0*t13 - t44*t45 - t46*t47 - t48*t49  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t50 = on11 + on12
        t51 = on21 + on22
        t52 = on31 + on32
        t53 = t50 - 1.0
        t54 = -t53
        t55 = t51 - 1.0
        t56 = -t55
        t57 = t52 - 1.0
        t58 = -t57
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t50 - F_upper2_y_m0*t51 - F_upper3_y_m0*t52 - sphi1*t45*t54 - sphi2*t47*t56 - sphi3*t49*t58  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t59 = -cphi1*rB1_y + rB1_x*sphi1
        t60 = -cphi2*rB2_y + rB2_x*sphi2
        t61 = -cphi3*rB3_y + rB3_x*sphi3
        Q_alpha_m0 = F_lower1_x_m0*rB1_y - F_lower1_y_m0*rB1_x + F_lower2_x_m0*rB2_y - F_lower2_y_m0*rB2_x + F_lower3_x_m0*rB3_y - F_lower3_y_m0*rB3_x - M_platform_m0 - t45*t59 - t47*t60 - t49*t61  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t50  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t51  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t52  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 30
        t62 = sphi1*t5
        phidd1_m1 = t62*(1.0 - aE1_y_m1)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t63 = sphi2*t6
        phidd2_m1 = t63*(1.0 - aE2_y_m1)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t64 = sphi3*t7
        phidd3_m1 = t64*(1.0 - aE3_y_m1)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t20  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t22  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t65 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t24*t65)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t66 = t24*t25
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t66  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t67 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t27*t67)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t68 = t27*t28
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t68  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t69 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t30*t69)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t70 = t30*t31
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t70  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t32  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t33*t65 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t34  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t35*t67 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t36  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t37*t69 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t38  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t71 = sa*t39
        M_platform_m1 = t71  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        t72 = M_lower1_m1 + M_upper1_m1
        t73 = t5*t72
        t74 = M_lower2_m1 + M_upper2_m1
        t75 = t6*t74
        t76 = M_lower3_m1 + M_upper3_m1
        t77 = t7*t76
        Q_x_m1 = F_link1_y_m1*sb1*t8 + F_link2_y_m1*sb2*t12 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 + F_slider1_y_m1*sb1*t8 + F_slider2_y_m1*sb2*t12 + F_upper1_y_m1*t41 + F_upper2_y_m1*t42 + F_upper3_y_m1*t43 - M_link1_m1*t9 - M_link2_m1*t13 - t44*t73 - t46*t75 - t48*t77  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t78 = t54*t62
        t79 = t56*t63
        t80 = t58*t64
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t50 - F_upper2_y_m1*t51 - F_upper3_y_m1*t52 - t72*t78 - t74*t79 - t76*t80  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*rB1_y - F_lower1_y_m1*rB1_x + F_lower2_x_m1*rB2_y - F_lower2_y_m1*rB2_x + F_lower3_x_m1*rB3_y - F_lower3_y_m1*rB3_x - M_platform_m1 - t59*t73 - t60*t75 - t61*t77  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -rB1_y  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = rB1_x  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -rB2_y  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = rB2_x  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -rB3_y  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = rB3_x  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        t81 = aB1_x_m2*cphi1
        t82 = aB1_y_m2*sphi1
        phidd1_m2 = t5*(t81 + t82)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t83 = aB2_x_m2*cphi2
        t84 = aB2_y_m2*sphi2
        phidd2_m2 = t6*(t83 + t84)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t85 = aB3_x_m2*cphi3
        t86 = aB3_y_m2*sphi3
        phidd3_m2 = t7*(t85 + t86)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t87 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t24*t87  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t88 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t27*t88  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t89 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -m33*t30*t89  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t32*t87)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t33*t87)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t90 = (0.5)*l12
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-t81*t90 - t82*t90)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t34*t88)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t35*t88)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t91 = (0.5)*l22
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-t83*t91 - t84*t91)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t36*t89)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t37*t89)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t92 = (0.5)*l32
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-t85*t92 - t86*t92)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t40  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t71  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        t93 = M_lower1_m2 + M_upper1_m2
        t94 = t5*t93
        t95 = M_lower2_m2 + M_upper2_m2
        t96 = t6*t95
        t97 = M_lower3_m2 + M_upper3_m2
        t98 = t7*t97
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t41 + F_upper2_y_m2*t42 + F_upper3_y_m2*t43 - t44*t94 - t46*t96 - t48*t98  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t50 - F_upper2_y_m2*t51 - F_upper3_y_m2*t52 - t78*t93 - t79*t95 - t80*t97  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*rB1_y - F_lower1_y_m2*rB1_x + F_lower2_x_m2*rB2_y - F_lower2_y_m2*rB2_x + F_lower3_x_m2*rB3_y - F_lower3_y_m2*rB3_x - M_platform_m2 - t59*t94 - t60*t96 - t61*t98  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        t99 = -xd
        vB1_x = -alphad*rB1_y - t99  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t99  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t99  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        # Eq. 10
        t100 = sb1*xd
        t101 = cb1*yd - t100
        qd1 = t101*t8  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t9*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t102 = sb2*xd
        t103 = cb2*yd - t102
        qd2 = t103*t12  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t13*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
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
        # Eq. 26
        t104 = (alphad*alphad)
        aB1_x_h = -rB1_x*t104  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -rB1_y*t104  # acceleration of B1 (m/s^2), at pddot = 0
        aB2_x_h = -rB2_x*t104  # acceleration of B2 (m/s^2), at pddot = 0
        aB2_y_h = -rB2_y*t104  # acceleration of B2 (m/s^2), at pddot = 0
        aB3_x_h = -rB3_x*t104  # acceleration of B3 (m/s^2), at pddot = 0
        aB3_y_h = -rB3_y*t104  # acceleration of B3 (m/s^2), at pddot = 0
        # Eq. 29
        t105 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t0*t100*t105  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(-t101*t105 + t8*yd) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t106 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t102*t106*t3  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(-t103*t106 + t12*yd) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 31
        aE1_y_h = on11*qdd1_h + on12*qdd2_h  # acceleration of E_1 (m/s^2), at pddot = 0
        aE2_y_h = on21*qdd1_h + on22*qdd2_h  # acceleration of E_2 (m/s^2), at pddot = 0
        aE3_y_h = on31*qdd1_h + on32*qdd2_h  # acceleration of E_3 (m/s^2), at pddot = 0
        # Eq. 30
        t107 = aB1_x_h*cphi1
        phidd1_h = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y_h - aE1_y_h) + t107)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        t108 = aB2_x_h*cphi2
        phidd2_h = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y_h - aE2_y_h) + t108)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        t109 = aB3_x_h*cphi3
        phidd3_h = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y_h - aE3_y_h) + t109)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0
        # Eqs. 32-33
        t110 = g + qdd1_h
        F_slider1_y_h = -m11*t110  # inertial force on slider1 (N), at pddot = 0
        t111 = g + qdd2_h
        F_slider2_y_h = -m12*t111  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t2 + bdd1_h*t19 + t110)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t110*t20  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t4 + bdd2_h*t21 + t111)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t111*t22  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t112 = (0.5)*(phid1*phid1)
        t113 = (0.5)*phidd1_h
        t114 = aE1_y_h + g
        F_upper1_y_h = -m31*(cphi1*l11*t112 + t113*t24 + t114)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t114*t66  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t115 = (0.5)*(phid2*phid2)
        t116 = (0.5)*phidd2_h
        t117 = aE2_y_h + g
        F_upper2_y_h = -m32*(cphi2*l21*t115 + t116*t27 + t117)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t117*t68  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        t118 = (0.5)*(phid3*phid3)
        t119 = (0.5)*phidd3_h
        t120 = aE3_y_h + g
        F_upper3_y_h = -m33*(cphi3*l31*t118 + t119*t30 + t120)  # inertial force on upper3 (N), at pddot = 0
        M_upper3_h = -I33*phidd3_h - t120*t70  # inertial moment on upper3 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h + t112*t33 - t113*t32)  # inertial force on lower1 (N), at pddot = 0
        t121 = aB1_y_h + g
        F_lower1_y_h = -m41*(-t112*t32 - t113*t33 + t121)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-t107*t90 - 0.5*t121*t33)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        F_lower2_x_h = -m42*(aB2_x_h + t115*t35 - t116*t34)  # inertial force on lower2 (N), at pddot = 0
        t122 = aB2_y_h + g
        F_lower2_y_h = -m42*(-t115*t34 - t116*t35 + t122)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-t108*t91 - 0.5*t122*t35)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        F_lower3_x_h = -m43*(aB3_x_h + t118*t37 - t119*t36)  # inertial force on lower3 (N), at pddot = 0
        t123 = aB3_y_h + g
        F_lower3_y_h = -m43*(-t118*t36 - t119*t37 + t123)  # inertial force on lower3 (N), at pddot = 0
        M_lower3_h = -I43*phidd3_h - m43*(-t109*t92 - 0.5*t123*t37)  # inertial moment on lower3 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t104*t71  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t104 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t71  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        t124 = M_lower1_h + M_upper1_h
        t125 = t124*t5
        t126 = M_lower2_h + M_upper2_h
        t127 = t126*t6
        t128 = M_lower3_h + M_upper3_h
        t129 = t128*t7
        Q_x_h = F_link1_y_h*sb1*t8 + F_link2_y_h*sb2*t12 - F_lower1_x_h - F_lower2_x_h - F_lower3_x_h - F_platform_x_h + F_slider1_y_h*sb1*t8 + F_slider2_y_h*sb2*t12 + F_upper1_y_h*t41 + F_upper2_y_h*t42 + F_upper3_y_h*t43 - M_link1_h*t9 - M_link2_h*t13 - t125*t44 - t127*t46 - t129*t48  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_lower3_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t50 - F_upper2_y_h*t51 - F_upper3_y_h*t52 - t124*t78 - t126*t79 - t128*t80  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*rB1_y - F_lower1_y_h*rB1_x + F_lower2_x_h*rB2_y - F_lower2_y_h*rB2_x + F_lower3_x_h*rB3_y - F_lower3_y_h*rB3_x - M_platform_h - t125*t59 - t127*t60 - t129*t61  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t11  # dq1/dx (m/m)
        J_q2_x = t15  # dq2/dx (m/m)
        J_l1_x = -cphi1*t41 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t53  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t42 + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*t55  # dl2/dy (m/m)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        J_l3_x = -cphi3*t43 + sphi3  # dl3/dx (m/m)
        J_l3_y = cphi3*t57  # dl3/dy (m/m)
        J_l3_a = -cphi3*rB3_x - rB3_y*sphi3  # dl3/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t130 = tau3*w3
        t131 = tau4*w4
        t132 = tau5*w5
        t133 = tau1*w1
        t134 = tau2*w2
        Qa_x = J_l1_x*t130 + J_l2_x*t131 + J_l3_x*t132 + J_q1_x*t133 + J_q2_x*t134  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t130 + J_l2_y*t131 + J_l3_y*t132 + t133 + t134  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t130 + J_l2_a*t131 + J_l3_a*t132  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t135 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t136 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t137 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t135 + Q_x_m1*t136 + Q_x_m2*t137  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t135  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t136  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t137  # M^-1, entry (2, 0)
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
