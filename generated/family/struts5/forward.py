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
        # Eq. 2
        t30 = 1.0/L1
        t31 = (0.5)*d
        sb1 = t30*(t31 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t32 = L1*cb1
        q1 = t32 + y  # slider 1 position (m)
        # Eq. 2
        t33 = 1.0/L2
        sb2 = t33*(-t31 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t34 = L2*cb2
        q2 = t34 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t31 + on12*t31  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t31 + on22*t31  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t31 + on32*t31  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t31 + on42*t31  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t31 + on52*t31  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t35 = 1.0/l1
        sphi1 = -BE1_x*t35  # sin(phi_1)
        cphi1 = BE1_y*t35  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t36 = 1.0/l2
        sphi2 = -BE2_x*t36  # sin(phi_2)
        cphi2 = BE2_y*t36  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t37 = 1.0/l3
        sphi3 = -BE3_x*t37  # sin(phi_3)
        cphi3 = BE3_y*t37  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t38 = 1.0/l4
        sphi4 = -BE4_x*t38  # sin(phi_4)
        cphi4 = BE4_y*t38  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t39 = 1.0/l5
        sphi5 = -BE5_x*t39  # sin(phi_5)
        cphi5 = BE5_y*t39  # cos(phi_5)
        # Eq. 29
        t40 = 1.0/cb1
        t41 = t30*t40
        bdd1_m0 = t41  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t42 = sb1*t40
        t43 = -t42
        qdd1_m0 = t43  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t44 = 1.0/cb2
        t45 = t33*t44
        bdd2_m0 = t45  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t46 = sb2*t44
        t47 = -t46
        qdd2_m0 = t47  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t48 = cphi1*t35
        t49 = on11*qdd1_m0 + on12*qdd2_m0
        t50 = sphi1*t35
        phidd1_m0 = t48 - t49*t50  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t51 = cphi2*t36
        t52 = on21*qdd1_m0 + on22*qdd2_m0
        t53 = sphi2*t36
        phidd2_m0 = t51 - t52*t53  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t54 = cphi3*t37
        t55 = on31*qdd1_m0 + on32*qdd2_m0
        t56 = sphi3*t37
        phidd3_m0 = t54 - t55*t56  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t57 = cphi4*t38
        t58 = on41*qdd1_m0 + on42*qdd2_m0
        t59 = sphi4*t38
        phidd4_m0 = t57 - t58*t59  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t60 = cphi5*t39
        t61 = on51*qdd1_m0 + on52*qdd2_m0
        t62 = sphi5*t39
        phidd5_m0 = t60 - t61*t62  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t49  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t52  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = t55  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE4_y_m0 = t58  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE5_y_m0 = t61  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t63 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t63 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t64 = m21*t63
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t64  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t65 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t65 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t66 = m22*t65
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t66  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t67 = (0.5)*phidd1_m0
        t68 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t67*t68)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t69 = (0.5)*t68
        t70 = m31*t69
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t70  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t71 = (0.5)*phidd2_m0
        t72 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t71*t72)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t73 = (0.5)*t72
        t74 = m32*t73
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t74  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t75 = (0.5)*phidd3_m0
        t76 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t75*t76)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t77 = (0.5)*t76
        t78 = m33*t77
        M_upper3_m0 = -I33*phidd3_m0 - aE3_y_m0*t78  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t79 = (0.5)*phidd4_m0
        t80 = l41*sphi4
        F_upper4_y_m0 = -m34*(aE4_y_m0 + t79*t80)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t81 = (0.5)*t80
        t82 = m34*t81
        M_upper4_m0 = -I34*phidd4_m0 - aE4_y_m0*t82  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t83 = (0.5)*phidd5_m0
        t84 = l51*sphi5
        F_upper5_y_m0 = -m35*(aE5_y_m0 + t83*t84)  # inertial force on upper5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t85 = (0.5)*t84
        t86 = m35*t85
        M_upper5_m0 = -I35*phidd5_m0 - aE5_y_m0*t86  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t87 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t67*t87 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t88 = l12*sphi1
        F_lower1_y_m0 = m41*t67*t88  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t89 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t71*t89 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t90 = l22*sphi2
        F_lower2_y_m0 = m42*t71*t90  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t91 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t75*t91 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t92 = l32*sphi3
        F_lower3_y_m0 = m43*t75*t92  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t93 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t79*t93 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t94 = l42*sphi4
        F_lower4_y_m0 = m44*t79*t94  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t95 = cphi5*l52
        F_lower5_x_m0 = -m45*(-t83*t95 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t96 = l52*sphi5
        F_lower5_y_m0 = m45*t83*t96  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower5_m0 = -I45*phidd5_m0 + (0.5)*cphi5*l52*m45  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t97 = -mN
        F_platform_x_m0 = t97  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t98 = (0.5)*l0*mN
        t99 = ca*t98
        M_platform_m0 = t99  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t100 = on11*t42 + on12*t46
        t101 = on21*t42 + on22*t46
        t102 = on31*t42 + on32*t46
        t103 = on41*t42 + on42*t46
        t104 = on51*t42 + on52*t46
        t105 = t35*(cphi1 + sphi1*t100)
        t106 = t36*(cphi2 + sphi2*t101)
        t107 = t37*(cphi3 + sphi3*t102)
        t108 = t38*(cphi4 + sphi4*t103)
        t109 = t39*(cphi5 + sphi5*t104)
        Q_x_m0 = F_link1_y_m0*sb1*t40 + F_link2_y_m0*sb2*t44 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_lower5_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t40 + F_slider2_y_m0*sb2*t44 + F_upper1_y_m0*t100 + F_upper2_y_m0*t101 + F_upper3_y_m0*t102 + F_upper4_y_m0*t103 + F_upper5_y_m0*t104 - M_link1_m0*t41 - M_link2_m0*t45 - M_lower1_m0*t105 - M_lower2_m0*t106 - M_lower3_m0*t107 - M_lower4_m0*t108 - M_lower5_m0*t109 - M_upper1_m0*t105 - M_upper2_m0*t106 - M_upper3_m0*t107 - M_upper4_m0*t108 - M_upper5_m0*t109  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t110 = on11 + on12
        t111 = on21 + on22
        t112 = on31 + on32
        t113 = on41 + on42
        t114 = on51 + on52
        t115 = t110 - 1.0
        t116 = -t115*t50
        t117 = t111 - 1.0
        t118 = -t117*t53
        t119 = t112 - 1.0
        t120 = -t119*t56
        t121 = t113 - 1.0
        t122 = -t121*t59
        t123 = t114 - 1.0
        t124 = -t123*t62
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_lower5_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t110 - F_upper2_y_m0*t111 - F_upper3_y_m0*t112 - F_upper4_y_m0*t113 - F_upper5_y_m0*t114 - M_lower1_m0*t116 - M_lower2_m0*t118 - M_lower3_m0*t120 - M_lower4_m0*t122 - M_lower5_m0*t124 - M_upper1_m0*t116 - M_upper2_m0*t118 - M_upper3_m0*t120 - M_upper4_m0*t122 - M_upper5_m0*t124  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t125 = t35*(-cphi1*t5 + sphi1*t2)
        t126 = t36*(-cphi2*t11 + sphi2*t8)
        t127 = t37*(-cphi3*t17 + sphi3*t14)
        t128 = t38*(-cphi4*t23 + sphi4*t20)
        t129 = t39*(-cphi5*t29 + sphi5*t26)
        Q_alpha_m0 = F_lower1_x_m0*t5 - F_lower1_y_m0*t2 + F_lower2_x_m0*t11 - F_lower2_y_m0*t8 + F_lower3_x_m0*t17 - F_lower3_y_m0*t14 + F_lower4_x_m0*t23 - F_lower4_y_m0*t20 + F_lower5_x_m0*t29 - F_lower5_y_m0*t26 - M_lower1_m0*t125 - M_lower2_m0*t126 - M_lower3_m0*t127 - M_lower4_m0*t128 - M_lower5_m0*t129 - M_platform_m0 - M_upper1_m0*t125 - M_upper2_m0*t126 - M_upper3_m0*t127 - M_upper4_m0*t128 - M_upper5_m0*t129  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t35 - t110*t50  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t36 - t111*t53  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = sphi3*t37 - t112*t56  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd4_m1 = sphi4*t38 - t113*t59  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd5_m1 = sphi5*t39 - t114*t62  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t110  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t111  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t112  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE4_y_m1 = t113  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE5_y_m1 = t114  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t64  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t66  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t130 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t130*t68)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t70  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t131 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t131*t72)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t74  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t132 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t132*t76)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t78  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t133 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(aE4_y_m1 + t133*t80)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper4_m1 = -I34*phidd4_m1 - aE4_y_m1*t82  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t134 = (0.5)*phidd5_m1
        F_upper5_y_m1 = -m35*(aE5_y_m1 + t134*t84)  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper5_m1 = -I35*phidd5_m1 - aE5_y_m1*t86  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t87  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t130*t88 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t89  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t131*t90 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t91  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t132*t92 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t93  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t133*t94 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_x_m1 = (0.5)*m45*phidd5_m1*t95  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_y_m1 = -m45*(-t134*t96 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower5_m1 = -I45*phidd5_m1 + (0.5)*l52*m45*sphi5  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t97  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t135 = sa*t98
        M_platform_m1 = t135  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t40 + F_link2_y_m1*sb2*t44 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 - F_lower5_x_m1 + F_slider1_y_m1*sb1*t40 + F_slider2_y_m1*sb2*t44 + F_upper1_y_m1*t100 + F_upper2_y_m1*t101 + F_upper3_y_m1*t102 + F_upper4_y_m1*t103 + F_upper5_y_m1*t104 - M_link1_m1*t41 - M_link2_m1*t45 - M_lower1_m1*t105 - M_lower2_m1*t106 - M_lower3_m1*t107 - M_lower4_m1*t108 - M_lower5_m1*t109 - M_upper1_m1*t105 - M_upper2_m1*t106 - M_upper3_m1*t107 - M_upper4_m1*t108 - M_upper5_m1*t109  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_lower5_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t110 - F_upper2_y_m1*t111 - F_upper3_y_m1*t112 - F_upper4_y_m1*t113 - F_upper5_y_m1*t114 - M_lower1_m1*t116 - M_lower2_m1*t118 - M_lower3_m1*t120 - M_lower4_m1*t122 - M_lower5_m1*t124 - M_upper1_m1*t116 - M_upper2_m1*t118 - M_upper3_m1*t120 - M_upper4_m1*t122 - M_upper5_m1*t124  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t5 - F_lower1_y_m1*t2 + F_lower2_x_m1*t11 - F_lower2_y_m1*t8 + F_lower3_x_m1*t17 - F_lower3_y_m1*t14 + F_lower4_x_m1*t23 - F_lower4_y_m1*t20 + F_lower5_x_m1*t29 - F_lower5_y_m1*t26 - M_lower1_m1*t125 - M_lower2_m1*t126 - M_lower3_m1*t127 - M_lower4_m1*t128 - M_lower5_m1*t129 - M_platform_m1 - M_upper1_m1*t125 - M_upper2_m1*t126 - M_upper3_m1*t127 - M_upper4_m1*t128 - M_upper5_m1*t129  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB1_x_m2 = -t5  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB1_y_m2 = t2  # acceleration of B1 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_x_m2 = -t11  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB2_y_m2 = t8  # acceleration of B2 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_x_m2 = -t17  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB3_y_m2 = t14  # acceleration of B3 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_x_m2 = -t23  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB4_y_m2 = t20  # acceleration of B4 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB5_x_m2 = -t29  # acceleration of B5 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB5_y_m2 = t26  # acceleration of B5 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t48 + aB1_y_m2*t50  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t51 + aB2_y_m2*t53  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*t54 + aB3_y_m2*t56  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd4_m2 = aB4_x_m2*t57 + aB4_y_m2*t59  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd5_m2 = aB5_x_m2*t60 + aB5_y_m2*t62  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t136 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t136*t68  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t137 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t137*t72  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t138 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -m33*t138*t76  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t139 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -m34*t139*t80  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t140 = (0.5)*phidd5_m2
        F_upper5_y_m2 = -m35*t140*t84  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper5_m2 = -I35*phidd5_m2  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t136*t87)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t136*t88)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t141 = (0.5)*t87
        t142 = (0.5)*t88
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-aB1_x_m2*t141 - aB1_y_m2*t142)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t137*t89)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t137*t90)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t143 = (0.5)*t89
        t144 = (0.5)*t90
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-aB2_x_m2*t143 - aB2_y_m2*t144)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t138*t91)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t138*t92)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t145 = (0.5)*t91
        t146 = (0.5)*t92
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-aB3_x_m2*t145 - aB3_y_m2*t146)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t139*t93)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t139*t94)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t147 = (0.5)*t93
        t148 = (0.5)*t94
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-aB4_x_m2*t147 - aB4_y_m2*t148)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_x_m2 = -m45*(aB5_x_m2 - t140*t95)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_y_m2 = -m45*(aB5_y_m2 - t140*t96)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t149 = (0.5)*t95
        t150 = (0.5)*t96
        M_lower5_m2 = -I45*phidd5_m2 - m45*(-aB5_x_m2*t149 - aB5_y_m2*t150)  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t99  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t135  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_lower5_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t100 + F_upper2_y_m2*t101 + F_upper3_y_m2*t102 + F_upper4_y_m2*t103 + F_upper5_y_m2*t104 - M_lower1_m2*t105 - M_lower2_m2*t106 - M_lower3_m2*t107 - M_lower4_m2*t108 - M_lower5_m2*t109 - M_upper1_m2*t105 - M_upper2_m2*t106 - M_upper3_m2*t107 - M_upper4_m2*t108 - M_upper5_m2*t109  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_lower5_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t110 - F_upper2_y_m2*t111 - F_upper3_y_m2*t112 - F_upper4_y_m2*t113 - F_upper5_y_m2*t114 - M_lower1_m2*t116 - M_lower2_m2*t118 - M_lower3_m2*t120 - M_lower4_m2*t122 - M_lower5_m2*t124 - M_upper1_m2*t116 - M_upper2_m2*t118 - M_upper3_m2*t120 - M_upper4_m2*t122 - M_upper5_m2*t124  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t5 - F_lower1_y_m2*t2 + F_lower2_x_m2*t11 - F_lower2_y_m2*t8 + F_lower3_x_m2*t17 - F_lower3_y_m2*t14 + F_lower4_x_m2*t23 - F_lower4_y_m2*t20 + F_lower5_x_m2*t29 - F_lower5_y_m2*t26 - M_lower1_m2*t125 - M_lower2_m2*t126 - M_lower3_m2*t127 - M_lower4_m2*t128 - M_lower5_m2*t129 - M_platform_m2 - M_upper1_m2*t125 - M_upper2_m2*t126 - M_upper3_m2*t127 - M_upper4_m2*t128 - M_upper5_m2*t129  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        t151 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t151  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t151  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t151  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t151  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*t27 - alphad*t28 - t151  # velocity of B5 (m/s)
        vB5_y = alphad*t24 - alphad*t25 + yd  # velocity of B5 (m/s)
        # Eq. 10
        t152 = sb1*xd
        t153 = cb1*yd - t152
        qd1 = t153*t40  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t41*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t154 = sb2*xd
        t155 = cb2*yd - t154
        qd2 = t155*t44  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t45*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        t156 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t156*t35  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        t157 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t157*t36  # d phi_2/dt (rad/s)
        # Eq. 12
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + sphi3*vB3_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        t158 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t158*t37  # d phi_3/dt (rad/s)
        # Eq. 12
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + sphi4*vB4_x  # strut 4 stretch rate (m/s)
        # Eq. 13
        t159 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t159*t38  # d phi_4/dt (rad/s)
        # Eq. 12
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + sphi5*vB5_x  # strut 5 stretch rate (m/s)
        # Eq. 13
        t160 = cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y
        phid5 = t160*t39  # d phi_5/dt (rad/s)
        # Eq. 26
        t161 = (alphad*alphad)
        aB1_x_h = b1y*sa*t161 - t0*t161  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -t161*t3 - t161*t4  # acceleration of B1 (m/s^2), at pddot = 0
        aB2_x_h = b2y*sa*t161 - t161*t6  # acceleration of B2 (m/s^2), at pddot = 0
        aB2_y_h = -t10*t161 - t161*t9  # acceleration of B2 (m/s^2), at pddot = 0
        aB3_x_h = b3y*sa*t161 - t12*t161  # acceleration of B3 (m/s^2), at pddot = 0
        aB3_y_h = -t15*t161 - t16*t161  # acceleration of B3 (m/s^2), at pddot = 0
        aB4_x_h = b4y*sa*t161 - t161*t18  # acceleration of B4 (m/s^2), at pddot = 0
        aB4_y_h = -t161*t21 - t161*t22  # acceleration of B4 (m/s^2), at pddot = 0
        aB5_x_h = b5y*sa*t161 - t161*t24  # acceleration of B5 (m/s^2), at pddot = 0
        aB5_y_h = -t161*t27 - t161*t28  # acceleration of B5 (m/s^2), at pddot = 0
        # Eq. 29
        t162 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t152*t162*t30  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(-t153*t162 + t40*yd) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t163 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t154*t163*t33  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(-t155*t163 + t44*yd) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 30
        t164 = on11*qdd1_h + on12*qdd2_h
        phidd1_h = aB1_x_h*t48 + aB1_y_h*t50 + phid1*t48*(vB1_y - vE1_y) - phid1*t50*vB1_x - t164*t50 - ld1*t156/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        t165 = on21*qdd1_h + on22*qdd2_h
        phidd2_h = aB2_x_h*t51 + aB2_y_h*t53 + phid2*t51*(vB2_y - vE2_y) - phid2*t53*vB2_x - t165*t53 - ld2*t157/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        t166 = on31*qdd1_h + on32*qdd2_h
        phidd3_h = aB3_x_h*t54 + aB3_y_h*t56 + phid3*t54*(vB3_y - vE3_y) - phid3*t56*vB3_x - t166*t56 - ld3*t158/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0
        t167 = on41*qdd1_h + on42*qdd2_h
        phidd4_h = aB4_x_h*t57 + aB4_y_h*t59 + phid4*t57*(vB4_y - vE4_y) - phid4*t59*vB4_x - t167*t59 - ld4*t159/(l4*l4)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0
        t168 = on51*qdd1_h + on52*qdd2_h
        phidd5_h = aB5_x_h*t60 + aB5_y_h*t62 + phid5*t60*(vB5_y - vE5_y) - phid5*t62*vB5_x - t168*t62 - ld5*t160/(l5*l5)  # d2 phi_5/dt2 (rad/s^2), at pddot = 0
        # Eq. 31
        aE1_y_h = t164  # acceleration of E_1 (m/s^2), at pddot = 0
        aE2_y_h = t165  # acceleration of E_2 (m/s^2), at pddot = 0
        aE3_y_h = t166  # acceleration of E_3 (m/s^2), at pddot = 0
        aE4_y_h = t167  # acceleration of E_4 (m/s^2), at pddot = 0
        aE5_y_h = t168  # acceleration of E_5 (m/s^2), at pddot = 0
        # Eqs. 32-33
        t169 = g + qdd1_h
        F_slider1_y_h = -m11*t169  # inertial force on slider1 (N), at pddot = 0
        t170 = g + qdd2_h
        F_slider2_y_h = -m12*t170  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t32 + bdd1_h*t63 + t169)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t169*t64  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t34 + bdd2_h*t65 + t170)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t170*t66  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t171 = (phid1*phid1)
        t172 = aE1_y_h + g
        F_upper1_y_h = -m31*((0.5)*cphi1*l11*t171 + phidd1_h*t69 + t172)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t172*t70  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t173 = (phid2*phid2)
        t174 = aE2_y_h + g
        F_upper2_y_h = -m32*((0.5)*cphi2*l21*t173 + phidd2_h*t73 + t174)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t174*t74  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        t175 = (phid3*phid3)
        t176 = aE3_y_h + g
        F_upper3_y_h = -m33*((0.5)*cphi3*l31*t175 + phidd3_h*t77 + t176)  # inertial force on upper3 (N), at pddot = 0
        M_upper3_h = -I33*phidd3_h - t176*t78  # inertial moment on upper3 about its pivot (N m), at pddot = 0
        t177 = (phid4*phid4)
        t178 = aE4_y_h + g
        F_upper4_y_h = -m34*((0.5)*cphi4*l41*t177 + phidd4_h*t81 + t178)  # inertial force on upper4 (N), at pddot = 0
        M_upper4_h = -I34*phidd4_h - t178*t82  # inertial moment on upper4 about its pivot (N m), at pddot = 0
        t179 = (phid5*phid5)
        t180 = aE5_y_h + g
        F_upper5_y_h = -m35*((0.5)*cphi5*l51*t179 + phidd5_h*t85 + t180)  # inertial force on upper5 (N), at pddot = 0
        M_upper5_h = -I35*phidd5_h - t180*t86  # inertial moment on upper5 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h - phidd1_h*t141 + t142*t171)  # inertial force on lower1 (N), at pddot = 0
        t181 = aB1_y_h + g
        F_lower1_y_h = -m41*(-phidd1_h*t142 - t141*t171 + t181)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-aB1_x_h*t141 - t142*t181)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        F_lower2_x_h = -m42*(aB2_x_h - phidd2_h*t143 + t144*t173)  # inertial force on lower2 (N), at pddot = 0
        t182 = aB2_y_h + g
        F_lower2_y_h = -m42*(-phidd2_h*t144 - t143*t173 + t182)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-aB2_x_h*t143 - t144*t182)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        F_lower3_x_h = -m43*(aB3_x_h - phidd3_h*t145 + t146*t175)  # inertial force on lower3 (N), at pddot = 0
        t183 = aB3_y_h + g
        F_lower3_y_h = -m43*(-phidd3_h*t146 - t145*t175 + t183)  # inertial force on lower3 (N), at pddot = 0
        M_lower3_h = -I43*phidd3_h - m43*(-aB3_x_h*t145 - t146*t183)  # inertial moment on lower3 about its pivot (N m), at pddot = 0
        F_lower4_x_h = -m44*(aB4_x_h - phidd4_h*t147 + t148*t177)  # inertial force on lower4 (N), at pddot = 0
        t184 = aB4_y_h + g
        F_lower4_y_h = -m44*(-phidd4_h*t148 - t147*t177 + t184)  # inertial force on lower4 (N), at pddot = 0
        M_lower4_h = -I44*phidd4_h - m44*(-aB4_x_h*t147 - t148*t184)  # inertial moment on lower4 about its pivot (N m), at pddot = 0
        F_lower5_x_h = -m45*(aB5_x_h - phidd5_h*t149 + t150*t179)  # inertial force on lower5 (N), at pddot = 0
        t185 = aB5_y_h + g
        F_lower5_y_h = -m45*(-phidd5_h*t150 - t149*t179 + t185)  # inertial force on lower5 (N), at pddot = 0
        M_lower5_h = -I45*phidd5_h - m45*(-aB5_x_h*t149 - t150*t185)  # inertial moment on lower5 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t135*t161  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t161 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t135  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        Q_x_h = F_link1_y_h*sb1*t40 + F_link2_y_h*sb2*t44 - F_lower1_x_h - F_lower2_x_h - F_lower3_x_h - F_lower4_x_h - F_lower5_x_h - F_platform_x_h + F_slider1_y_h*sb1*t40 + F_slider2_y_h*sb2*t44 + F_upper1_y_h*t100 + F_upper2_y_h*t101 + F_upper3_y_h*t102 + F_upper4_y_h*t103 + F_upper5_y_h*t104 - M_link1_h*t41 - M_link2_h*t45 - M_lower1_h*t105 - M_lower2_h*t106 - M_lower3_h*t107 - M_lower4_h*t108 - M_lower5_h*t109 - M_upper1_h*t105 - M_upper2_h*t106 - M_upper3_h*t107 - M_upper4_h*t108 - M_upper5_h*t109  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_lower3_y_h - F_lower4_y_h - F_lower5_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t110 - F_upper2_y_h*t111 - F_upper3_y_h*t112 - F_upper4_y_h*t113 - F_upper5_y_h*t114 - M_lower1_h*t116 - M_lower2_h*t118 - M_lower3_h*t120 - M_lower4_h*t122 - M_lower5_h*t124 - M_upper1_h*t116 - M_upper2_h*t118 - M_upper3_h*t120 - M_upper4_h*t122 - M_upper5_h*t124  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*t5 - F_lower1_y_h*t2 + F_lower2_x_h*t11 - F_lower2_y_h*t8 + F_lower3_x_h*t17 - F_lower3_y_h*t14 + F_lower4_x_h*t23 - F_lower4_y_h*t20 + F_lower5_x_h*t29 - F_lower5_y_h*t26 - M_lower1_h*t125 - M_lower2_h*t126 - M_lower3_h*t127 - M_lower4_h*t128 - M_lower5_h*t129 - M_platform_h - M_upper1_h*t125 - M_upper2_h*t126 - M_upper3_h*t127 - M_upper4_h*t128 - M_upper5_h*t129  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t43  # dq1/dx (m/m)
        J_q2_x = t47  # dq2/dx (m/m)
        J_l1_x = -cphi1*t100 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t115  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t101 + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*t117  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        J_l3_x = -cphi3*t102 + sphi3  # dl3/dx (m/m)
        J_l3_y = cphi3*t119  # dl3/dy (m/m)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        J_l4_x = -cphi4*t103 + sphi4  # dl4/dx (m/m)
        J_l4_y = cphi4*t121  # dl4/dy (m/m)
        J_l4_a = -cphi4*t20 - sphi4*t23  # dl4/dalpha (m/rad)
        J_l5_x = -cphi5*t104 + sphi5  # dl5/dx (m/m)
        J_l5_y = cphi5*t123  # dl5/dy (m/m)
        J_l5_a = -cphi5*t26 - sphi5*t29  # dl5/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t186 = tau3*w3
        t187 = tau4*w4
        t188 = tau5*w5
        t189 = tau6*w6
        t190 = tau7*w7
        t191 = tau1*w1
        t192 = tau2*w2
        Qa_x = J_l1_x*t186 + J_l2_x*t187 + J_l3_x*t188 + J_l4_x*t189 + J_l5_x*t190 + J_q1_x*t191 + J_q2_x*t192  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t186 + J_l2_y*t187 + J_l3_y*t188 + J_l4_y*t189 + J_l5_y*t190 + t191 + t192  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t186 + J_l2_a*t187 + J_l3_a*t188 + J_l4_a*t189 + J_l5_a*t190  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t193 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t194 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t195 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t193 + Q_x_m1*t194 + Q_x_m2*t195  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t193  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t194  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t195  # M^-1, entry (2, 0)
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
