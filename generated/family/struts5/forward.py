"""Forward dynamics: the platform accelerations that given actuator forces produce.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-43 and 50, solved for pddot.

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
def forward_dynamics(p, pd, tau, fext, theta, w, out_pdd, out_cond_M):
    """Platform acceleration pddot (m/s^2, m/s^2, rad/s^2) from the actuator forces tau (N; inactive ones do not act) and the external wrench at A: pddot = M^-1 (J^T W tau + Q_ext - C - G), with M, C + G the inverse dynamics' own (Eqs. 1-43, 50); plus the Frobenius condition number of M.

    Operations per sample of the emitted expressions: 588 additions, 942 multiplications, 12 divisions, 9 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    tau : (7, N) float64, rows (tau1, tau2, tau3, tau4, tau5, tau6, tau7)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (7,) float64, actuator activity weights (1 active, 0 inactive), joint order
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
    I35 = theta[78]
    I45 = theta[79]
    w1 = w[0]
    w2 = w[1]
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
        tau1 = tau[0, i]
        tau2 = tau[1, i]
        tau3 = tau[2, i]
        tau4 = tau[3, i]
        tau5 = tau[4, i]
        tau6 = tau[5, i]
        tau7 = tau[6, i]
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
        rB4_x = b4x*ca - b4y*sa  # R b_4: B_4 - A in the base frame (m)
        rB4_y = b4x*sa + b4y*ca  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
        rB5_x = b5x*ca - b5y*sa  # R b_5: B_5 - A in the base frame (m)
        rB5_y = b5x*sa + b5y*ca  # R b_5: B_5 - A in the base frame (m)
        B5_x = rB5_x + x  # position of strut 5's platform joint B_5 (m)
        B5_y = rB5_y + y  # position of strut 5's platform joint B_5 (m)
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
        E4_x = a4x - on41*t1 + on42*t1  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t1 + on52*t1  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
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
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t8 = 1.0/l4
        sphi4 = -BE4_x*t8  # sin(phi_4)
        cphi4 = BE4_y*t8  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t9 = 1.0/l5
        sphi5 = -BE5_x*t9  # sin(phi_5)
        cphi5 = BE5_y*t9  # cos(phi_5)
        # Eq. 29
        t10 = 1.0/cb1
        t11 = t0*t10
        bdd1_m0 = t11  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t12 = sb1*t10
        t13 = -t12
        qdd1_m0 = t13  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t14 = 1.0/cb2
        t15 = t14*t3
        bdd2_m0 = t15  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t16 = sb2*t14
        t17 = -t16
        qdd2_m0 = t17  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = on11*qdd1_m0 + on12*qdd2_m0  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = on21*qdd1_m0 + on22*qdd2_m0  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = on31*qdd1_m0 + on32*qdd2_m0  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE4_y_m0 = on41*qdd1_m0 + on42*qdd2_m0  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE5_y_m0 = on51*qdd1_m0 + on52*qdd2_m0  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t18 = aE1_y_m0*sphi1
        phidd1_m0 = t5*(cphi1 - t18)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t19 = aE2_y_m0*sphi2
        phidd2_m0 = t6*(cphi2 - t19)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t20 = aE3_y_m0*sphi3
        phidd3_m0 = t7*(cphi3 - t20)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t21 = aE4_y_m0*sphi4
        phidd4_m0 = t8*(cphi4 - t21)  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t22 = aE5_y_m0*sphi5
        phidd5_m0 = t9*(cphi5 - t22)  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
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
        t29 = (0.5)*m31
        M_upper1_m0 = -I31*phidd1_m0 - l11*t18*t29  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t30 = (0.5)*phidd2_m0
        t31 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t30*t31)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t32 = (0.5)*m32
        M_upper2_m0 = -I32*phidd2_m0 - l21*t19*t32  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = (0.5)*phidd3_m0
        t34 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t33*t34)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = (0.5)*m33
        M_upper3_m0 = -I33*phidd3_m0 - l31*t20*t35  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t36 = (0.5)*phidd4_m0
        t37 = l41*sphi4
        F_upper4_y_m0 = -m34*(aE4_y_m0 + t36*t37)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t38 = (0.5)*m34
        M_upper4_m0 = -I34*phidd4_m0 - l41*t21*t38  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = (0.5)*phidd5_m0
        t40 = l51*sphi5
        F_upper5_y_m0 = -m35*(aE5_y_m0 + t39*t40)  # inertial force on upper5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t41 = (0.5)*m35
        M_upper5_m0 = -I35*phidd5_m0 - l51*t22*t41  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t42 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t27*t42 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t43 = l12*sphi1
        F_lower1_y_m0 = m41*t27*t43  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t44 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t30*t44 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t45 = l22*sphi2
        F_lower2_y_m0 = m42*t30*t45  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t46 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t33*t46 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t47 = l32*sphi3
        F_lower3_y_m0 = m43*t33*t47  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t48 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t36*t48 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t49 = l42*sphi4
        F_lower4_y_m0 = m44*t36*t49  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t50 = cphi5*l52
        F_lower5_x_m0 = -m45*(-t39*t50 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t51 = l52*sphi5
        F_lower5_y_m0 = m45*t39*t51  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower5_m0 = -I45*phidd5_m0 + (0.5)*cphi5*l52*m45  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t52 = -mN
        F_platform_x_m0 = t52  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t53 = (0.5)*l0*mN
        t54 = ca*t53
        M_platform_m0 = t54  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t55 = on11*t12 + on12*t16
        t56 = on21*t12 + on22*t16
        t57 = on31*t12 + on32*t16
        t58 = on41*t12 + on42*t16
        t59 = on51*t12 + on52*t16
        t60 = cphi1 + sphi1*t55
        t61 = t5*(M_lower1_m0 + M_upper1_m0)
        t62 = cphi2 + sphi2*t56
        t63 = t6*(M_lower2_m0 + M_upper2_m0)
        t64 = cphi3 + sphi3*t57
        t65 = t7*(M_lower3_m0 + M_upper3_m0)
        t66 = cphi4 + sphi4*t58
        t67 = t8*(M_lower4_m0 + M_upper4_m0)
        t68 = cphi5 + sphi5*t59
        t69 = t9*(M_lower5_m0 + M_upper5_m0)
        Q_x_m0 = F_link1_y_m0*sb1*t10 + F_link2_y_m0*sb2*t14 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_lower5_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t10 + F_slider2_y_m0*sb2*t14 + F_upper1_y_m0*t55 + F_upper2_y_m0*t56 + F_upper3_y_m0*t57 + F_upper4_y_m0*t58 + F_upper5_y_m0*t59 - M_link1_m0*t11 - M_link2_m0*t15 - t60*t61 - t62*t63 - t64*t65 - t66*t67 - t68*t69  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t70 = on11 + on12
        t71 = on21 + on22
        t72 = on31 + on32
        t73 = on41 + on42
        t74 = on51 + on52
        t75 = t70 - 1.0
        t76 = -t75
        t77 = t71 - 1.0
        t78 = -t77
        t79 = t72 - 1.0
        t80 = -t79
        t81 = t73 - 1.0
        t82 = -t81
        t83 = t74 - 1.0
        t84 = -t83
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_lower5_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t70 - F_upper2_y_m0*t71 - F_upper3_y_m0*t72 - F_upper4_y_m0*t73 - F_upper5_y_m0*t74 - sphi1*t61*t76 - sphi2*t63*t78 - sphi3*t65*t80 - sphi4*t67*t82 - sphi5*t69*t84  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t85 = -cphi1*rB1_y + rB1_x*sphi1
        t86 = -cphi2*rB2_y + rB2_x*sphi2
        t87 = -cphi3*rB3_y + rB3_x*sphi3
        t88 = -cphi4*rB4_y + rB4_x*sphi4
        t89 = -cphi5*rB5_y + rB5_x*sphi5
        Q_alpha_m0 = F_lower1_x_m0*rB1_y - F_lower1_y_m0*rB1_x + F_lower2_x_m0*rB2_y - F_lower2_y_m0*rB2_x + F_lower3_x_m0*rB3_y - F_lower3_y_m0*rB3_x + F_lower4_x_m0*rB4_y - F_lower4_y_m0*rB4_x + F_lower5_x_m0*rB5_y - F_lower5_y_m0*rB5_x - M_platform_m0 - t61*t85 - t63*t86 - t65*t87 - t67*t88 - t69*t89  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t70  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t71  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t72  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE4_y_m1 = t73  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE5_y_m1 = t74  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 30
        t90 = sphi1*t5
        phidd1_m1 = t90*(1.0 - aE1_y_m1)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t91 = sphi2*t6
        phidd2_m1 = t91*(1.0 - aE2_y_m1)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t92 = sphi3*t7
        phidd3_m1 = t92*(1.0 - aE3_y_m1)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t93 = sphi4*t8
        phidd4_m1 = t93*(1.0 - aE4_y_m1)  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        t94 = sphi5*t9
        phidd5_m1 = t94*(1.0 - aE5_y_m1)  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t24  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t26  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t95 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t28*t95)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t96 = t28*t29
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t96  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t97 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t31*t97)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t98 = t31*t32
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t98  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t99 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t34*t99)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t100 = t34*t35
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t100  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t101 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(aE4_y_m1 + t101*t37)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t102 = t37*t38
        M_upper4_m1 = -I34*phidd4_m1 - aE4_y_m1*t102  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t103 = (0.5)*phidd5_m1
        F_upper5_y_m1 = -m35*(aE5_y_m1 + t103*t40)  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t104 = t40*t41
        M_upper5_m1 = -I35*phidd5_m1 - aE5_y_m1*t104  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t42  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t43*t95 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t44  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t45*t97 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t46  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t47*t99 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t48  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t101*t49 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_x_m1 = (0.5)*m45*phidd5_m1*t50  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_y_m1 = -m45*(-t103*t51 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower5_m1 = -I45*phidd5_m1 + (0.5)*l52*m45*sphi5  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t52  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t105 = sa*t53
        M_platform_m1 = t105  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        t106 = M_lower1_m1 + M_upper1_m1
        t107 = t106*t5
        t108 = M_lower2_m1 + M_upper2_m1
        t109 = t108*t6
        t110 = M_lower3_m1 + M_upper3_m1
        t111 = t110*t7
        t112 = M_lower4_m1 + M_upper4_m1
        t113 = t112*t8
        t114 = M_lower5_m1 + M_upper5_m1
        t115 = t114*t9
        Q_x_m1 = F_link1_y_m1*sb1*t10 + F_link2_y_m1*sb2*t14 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 - F_lower5_x_m1 + F_slider1_y_m1*sb1*t10 + F_slider2_y_m1*sb2*t14 + F_upper1_y_m1*t55 + F_upper2_y_m1*t56 + F_upper3_y_m1*t57 + F_upper4_y_m1*t58 + F_upper5_y_m1*t59 - M_link1_m1*t11 - M_link2_m1*t15 - t107*t60 - t109*t62 - t111*t64 - t113*t66 - t115*t68  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t116 = t76*t90
        t117 = t78*t91
        t118 = t80*t92
        t119 = t82*t93
        t120 = t84*t94
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_lower5_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t70 - F_upper2_y_m1*t71 - F_upper3_y_m1*t72 - F_upper4_y_m1*t73 - F_upper5_y_m1*t74 - t106*t116 - t108*t117 - t110*t118 - t112*t119 - t114*t120  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*rB1_y - F_lower1_y_m1*rB1_x + F_lower2_x_m1*rB2_y - F_lower2_y_m1*rB2_x + F_lower3_x_m1*rB3_y - F_lower3_y_m1*rB3_x + F_lower4_x_m1*rB4_y - F_lower4_y_m1*rB4_x + F_lower5_x_m1*rB5_y - F_lower5_y_m1*rB5_x - M_platform_m1 - t107*t85 - t109*t86 - t111*t87 - t113*t88 - t115*t89  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -rB1_y  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = rB1_x  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -rB2_y  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = rB2_x  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -rB3_y  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = rB3_x  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_x_m2 = -rB4_y  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_y_m2 = rB4_x  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB5_x_m2 = -rB5_y  # acceleration of B5 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB5_y_m2 = rB5_x  # acceleration of B5 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        t121 = aB1_x_m2*cphi1
        t122 = aB1_y_m2*sphi1
        phidd1_m2 = t5*(t121 + t122)  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t123 = aB2_x_m2*cphi2
        t124 = aB2_y_m2*sphi2
        phidd2_m2 = t6*(t123 + t124)  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t125 = aB3_x_m2*cphi3
        t126 = aB3_y_m2*sphi3
        phidd3_m2 = t7*(t125 + t126)  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t127 = aB4_x_m2*cphi4
        t128 = aB4_y_m2*sphi4
        phidd4_m2 = t8*(t127 + t128)  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        t129 = aB5_x_m2*cphi5
        t130 = aB5_y_m2*sphi5
        phidd5_m2 = t9*(t129 + t130)  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t131 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t131*t28  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t132 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t132*t31  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t133 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -m33*t133*t34  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t134 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -m34*t134*t37  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t135 = (0.5)*phidd5_m2
        F_upper5_y_m2 = -m35*t135*t40  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper5_m2 = -I35*phidd5_m2  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t131*t42)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t131*t43)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t136 = (0.5)*l12
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-t121*t136 - t122*t136)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t132*t44)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t132*t45)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t137 = (0.5)*l22
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-t123*t137 - t124*t137)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t133*t46)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t133*t47)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t138 = (0.5)*l32
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-t125*t138 - t126*t138)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t134*t48)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t134*t49)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t139 = (0.5)*l42
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-t127*t139 - t128*t139)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_x_m2 = -m45*(aB5_x_m2 - t135*t50)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_y_m2 = -m45*(aB5_y_m2 - t135*t51)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t140 = (0.5)*l52
        M_lower5_m2 = -I45*phidd5_m2 - m45*(-t129*t140 - t130*t140)  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t54  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t105  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        t141 = M_lower1_m2 + M_upper1_m2
        t142 = t141*t5
        t143 = M_lower2_m2 + M_upper2_m2
        t144 = t143*t6
        t145 = M_lower3_m2 + M_upper3_m2
        t146 = t145*t7
        t147 = M_lower4_m2 + M_upper4_m2
        t148 = t147*t8
        t149 = M_lower5_m2 + M_upper5_m2
        t150 = t149*t9
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_lower5_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t55 + F_upper2_y_m2*t56 + F_upper3_y_m2*t57 + F_upper4_y_m2*t58 + F_upper5_y_m2*t59 - t142*t60 - t144*t62 - t146*t64 - t148*t66 - t150*t68  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_lower5_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t70 - F_upper2_y_m2*t71 - F_upper3_y_m2*t72 - F_upper4_y_m2*t73 - F_upper5_y_m2*t74 - t116*t141 - t117*t143 - t118*t145 - t119*t147 - t120*t149  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*rB1_y - F_lower1_y_m2*rB1_x + F_lower2_x_m2*rB2_y - F_lower2_y_m2*rB2_x + F_lower3_x_m2*rB3_y - F_lower3_y_m2*rB3_x + F_lower4_x_m2*rB4_y - F_lower4_y_m2*rB4_x + F_lower5_x_m2*rB5_y - F_lower5_y_m2*rB5_x - M_platform_m2 - t142*t85 - t144*t86 - t146*t87 - t148*t88 - t150*t89  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        t151 = -xd
        vB1_x = -alphad*rB1_y - t151  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t151  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*rB3_y - t151  # velocity of B3 (m/s)
        vB3_y = alphad*rB3_x + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*rB4_y - t151  # velocity of B4 (m/s)
        vB4_y = alphad*rB4_x + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*rB5_y - t151  # velocity of B5 (m/s)
        vB5_y = alphad*rB5_x + yd  # velocity of B5 (m/s)
        # Eq. 10
        t152 = sb1*xd
        t153 = cb1*yd - t152
        qd1 = t10*t153  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t11*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t154 = sb2*xd
        t155 = cb2*yd - t154
        qd2 = t14*t155  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t15*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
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
        # Eq. 12
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + sphi4*vB4_x  # strut 4 stretch rate (m/s)
        # Eq. 13
        phid4 = t8*(cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y)  # d phi_4/dt (rad/s)
        # Eq. 12
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + sphi5*vB5_x  # strut 5 stretch rate (m/s)
        # Eq. 13
        phid5 = t9*(cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y)  # d phi_5/dt (rad/s)
        # Eq. 26
        t156 = (alphad*alphad)
        aB1_x_h = -rB1_x*t156  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -rB1_y*t156  # acceleration of B1 (m/s^2), at pddot = 0
        aB2_x_h = -rB2_x*t156  # acceleration of B2 (m/s^2), at pddot = 0
        aB2_y_h = -rB2_y*t156  # acceleration of B2 (m/s^2), at pddot = 0
        aB3_x_h = -rB3_x*t156  # acceleration of B3 (m/s^2), at pddot = 0
        aB3_y_h = -rB3_y*t156  # acceleration of B3 (m/s^2), at pddot = 0
        aB4_x_h = -rB4_x*t156  # acceleration of B4 (m/s^2), at pddot = 0
        aB4_y_h = -rB4_y*t156  # acceleration of B4 (m/s^2), at pddot = 0
        aB5_x_h = -rB5_x*t156  # acceleration of B5 (m/s^2), at pddot = 0
        aB5_y_h = -rB5_y*t156  # acceleration of B5 (m/s^2), at pddot = 0
        # Eq. 29
        t157 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t0*t152*t157  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(t10*yd - t153*t157) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t158 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t154*t158*t3  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(t14*yd - t155*t158) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 31
        aE1_y_h = on11*qdd1_h + on12*qdd2_h  # acceleration of E_1 (m/s^2), at pddot = 0
        aE2_y_h = on21*qdd1_h + on22*qdd2_h  # acceleration of E_2 (m/s^2), at pddot = 0
        aE3_y_h = on31*qdd1_h + on32*qdd2_h  # acceleration of E_3 (m/s^2), at pddot = 0
        aE4_y_h = on41*qdd1_h + on42*qdd2_h  # acceleration of E_4 (m/s^2), at pddot = 0
        aE5_y_h = on51*qdd1_h + on52*qdd2_h  # acceleration of E_5 (m/s^2), at pddot = 0
        # Eq. 30
        t159 = aB1_x_h*cphi1
        phidd1_h = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y_h - aE1_y_h) + t159)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        t160 = aB2_x_h*cphi2
        phidd2_h = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y_h - aE2_y_h) + t160)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        t161 = aB3_x_h*cphi3
        phidd3_h = t7*(-2.0*ld3*phid3 + sphi3*(aB3_y_h - aE3_y_h) + t161)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0
        t162 = aB4_x_h*cphi4
        phidd4_h = t8*(-2.0*ld4*phid4 + sphi4*(aB4_y_h - aE4_y_h) + t162)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0
        t163 = aB5_x_h*cphi5
        phidd5_h = t9*(-2.0*ld5*phid5 + sphi5*(aB5_y_h - aE5_y_h) + t163)  # d2 phi_5/dt2 (rad/s^2), at pddot = 0
        # Eqs. 32-33
        t164 = g + qdd1_h
        F_slider1_y_h = -m11*t164  # inertial force on slider1 (N), at pddot = 0
        t165 = g + qdd2_h
        F_slider2_y_h = -m12*t165  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t2 + bdd1_h*t23 + t164)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t164*t24  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t4 + bdd2_h*t25 + t165)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t165*t26  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t166 = (0.5)*(phid1*phid1)
        t167 = (0.5)*phidd1_h
        t168 = aE1_y_h + g
        F_upper1_y_h = -m31*(cphi1*l11*t166 + t167*t28 + t168)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t168*t96  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t169 = (0.5)*(phid2*phid2)
        t170 = (0.5)*phidd2_h
        t171 = aE2_y_h + g
        F_upper2_y_h = -m32*(cphi2*l21*t169 + t170*t31 + t171)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t171*t98  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        t172 = (0.5)*(phid3*phid3)
        t173 = (0.5)*phidd3_h
        t174 = aE3_y_h + g
        F_upper3_y_h = -m33*(cphi3*l31*t172 + t173*t34 + t174)  # inertial force on upper3 (N), at pddot = 0
        M_upper3_h = -I33*phidd3_h - t100*t174  # inertial moment on upper3 about its pivot (N m), at pddot = 0
        t175 = (0.5)*(phid4*phid4)
        t176 = (0.5)*phidd4_h
        t177 = aE4_y_h + g
        F_upper4_y_h = -m34*(cphi4*l41*t175 + t176*t37 + t177)  # inertial force on upper4 (N), at pddot = 0
        M_upper4_h = -I34*phidd4_h - t102*t177  # inertial moment on upper4 about its pivot (N m), at pddot = 0
        t178 = (0.5)*(phid5*phid5)
        t179 = (0.5)*phidd5_h
        t180 = aE5_y_h + g
        F_upper5_y_h = -m35*(cphi5*l51*t178 + t179*t40 + t180)  # inertial force on upper5 (N), at pddot = 0
        M_upper5_h = -I35*phidd5_h - t104*t180  # inertial moment on upper5 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h + t166*t43 - t167*t42)  # inertial force on lower1 (N), at pddot = 0
        t181 = aB1_y_h + g
        F_lower1_y_h = -m41*(-t166*t42 - t167*t43 + t181)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-t136*t159 - 0.5*t181*t43)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        F_lower2_x_h = -m42*(aB2_x_h + t169*t45 - t170*t44)  # inertial force on lower2 (N), at pddot = 0
        t182 = aB2_y_h + g
        F_lower2_y_h = -m42*(-t169*t44 - t170*t45 + t182)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-t137*t160 - 0.5*t182*t45)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        F_lower3_x_h = -m43*(aB3_x_h + t172*t47 - t173*t46)  # inertial force on lower3 (N), at pddot = 0
        t183 = aB3_y_h + g
        F_lower3_y_h = -m43*(-t172*t46 - t173*t47 + t183)  # inertial force on lower3 (N), at pddot = 0
        M_lower3_h = -I43*phidd3_h - m43*(-t138*t161 - 0.5*t183*t47)  # inertial moment on lower3 about its pivot (N m), at pddot = 0
        F_lower4_x_h = -m44*(aB4_x_h + t175*t49 - t176*t48)  # inertial force on lower4 (N), at pddot = 0
        t184 = aB4_y_h + g
        F_lower4_y_h = -m44*(-t175*t48 - t176*t49 + t184)  # inertial force on lower4 (N), at pddot = 0
        M_lower4_h = -I44*phidd4_h - m44*(-t139*t162 - 0.5*t184*t49)  # inertial moment on lower4 about its pivot (N m), at pddot = 0
        F_lower5_x_h = -m45*(aB5_x_h + t178*t51 - t179*t50)  # inertial force on lower5 (N), at pddot = 0
        t185 = aB5_y_h + g
        F_lower5_y_h = -m45*(-t178*t50 - t179*t51 + t185)  # inertial force on lower5 (N), at pddot = 0
        M_lower5_h = -I45*phidd5_h - m45*(-t140*t163 - 0.5*t185*t51)  # inertial moment on lower5 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t105*t156  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t156 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t105  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        t186 = M_lower1_h + M_upper1_h
        t187 = t186*t5
        t188 = M_lower2_h + M_upper2_h
        t189 = t188*t6
        t190 = M_lower3_h + M_upper3_h
        t191 = t190*t7
        t192 = M_lower4_h + M_upper4_h
        t193 = t192*t8
        t194 = M_lower5_h + M_upper5_h
        t195 = t194*t9
        Q_x_h = F_link1_y_h*sb1*t10 + F_link2_y_h*sb2*t14 - F_lower1_x_h - F_lower2_x_h - F_lower3_x_h - F_lower4_x_h - F_lower5_x_h - F_platform_x_h + F_slider1_y_h*sb1*t10 + F_slider2_y_h*sb2*t14 + F_upper1_y_h*t55 + F_upper2_y_h*t56 + F_upper3_y_h*t57 + F_upper4_y_h*t58 + F_upper5_y_h*t59 - M_link1_h*t11 - M_link2_h*t15 - t187*t60 - t189*t62 - t191*t64 - t193*t66 - t195*t68  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_lower3_y_h - F_lower4_y_h - F_lower5_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t70 - F_upper2_y_h*t71 - F_upper3_y_h*t72 - F_upper4_y_h*t73 - F_upper5_y_h*t74 - t116*t186 - t117*t188 - t118*t190 - t119*t192 - t120*t194  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*rB1_y - F_lower1_y_h*rB1_x + F_lower2_x_h*rB2_y - F_lower2_y_h*rB2_x + F_lower3_x_h*rB3_y - F_lower3_y_h*rB3_x + F_lower4_x_h*rB4_y - F_lower4_y_h*rB4_x + F_lower5_x_h*rB5_y - F_lower5_y_h*rB5_x - M_platform_h - t187*t85 - t189*t86 - t191*t87 - t193*t88 - t195*t89  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t13  # dq1/dx (m/m)
        J_q2_x = t17  # dq2/dx (m/m)
        J_l1_x = -cphi1*t55 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t75  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t56 + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*t77  # dl2/dy (m/m)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        J_l3_x = -cphi3*t57 + sphi3  # dl3/dx (m/m)
        J_l3_y = cphi3*t79  # dl3/dy (m/m)
        J_l3_a = -cphi3*rB3_x - rB3_y*sphi3  # dl3/dalpha (m/rad)
        J_l4_x = -cphi4*t58 + sphi4  # dl4/dx (m/m)
        J_l4_y = cphi4*t81  # dl4/dy (m/m)
        J_l4_a = -cphi4*rB4_x - rB4_y*sphi4  # dl4/dalpha (m/rad)
        J_l5_x = -cphi5*t59 + sphi5  # dl5/dx (m/m)
        J_l5_y = cphi5*t83  # dl5/dy (m/m)
        J_l5_a = -cphi5*rB5_x - rB5_y*sphi5  # dl5/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t196 = tau3*w3
        t197 = tau4*w4
        t198 = tau5*w5
        t199 = tau6*w6
        t200 = tau7*w7
        t201 = tau1*w1
        t202 = tau2*w2
        Qa_x = J_l1_x*t196 + J_l2_x*t197 + J_l3_x*t198 + J_l4_x*t199 + J_l5_x*t200 + J_q1_x*t201 + J_q2_x*t202  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t196 + J_l2_y*t197 + J_l3_y*t198 + J_l4_y*t199 + J_l5_y*t200 + t201 + t202  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t196 + J_l2_a*t197 + J_l3_a*t198 + J_l4_a*t199 + J_l5_a*t200  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t203 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t204 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t205 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t203 + Q_x_m1*t204 + Q_x_m2*t205  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t203  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t204  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t205  # M^-1, entry (2, 0)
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
