"""Forward dynamics: the platform accelerations that given actuator forces produce.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-43 and 50, solved for pddot.

Template: derive/codegen/backends/numba/kernel_module.py
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42', 'on31', 'on32', 'a3x', 'a3y', 'b3x', 'b3y', 'l31', 'l32', 'm33', 'm43', 'I33', 'I43', 'on41', 'on42', 'a4x', 'a4y', 'b4x', 'b4y', 'l41', 'l42', 'm34', 'm44', 'I34', 'I44', 'on51', 'on52', 'a5x', 'a5y', 'b5x', 'b5y', 'l51', 'l52', 'm35', 'm45', 'I35', 'I45', 'on61', 'on62', 'a6x', 'a6y', 'b6x', 'b6y', 'l61', 'l62', 'm36', 'm46', 'I36', 'I46')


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
    tau : (8, N) float64, rows (tau1, tau2, tau3, tau4, tau5, tau6, tau7, tau8)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (92,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (8,) float64, actuator activity weights (1 active, 0 inactive), joint order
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
    on61 = theta[80]
    on62 = theta[81]
    a6x = theta[82]
    a6y = theta[83]
    b6x = theta[84]
    b6y = theta[85]
    l61 = theta[86]
    l62 = theta[87]
    m36 = theta[88]
    m46 = theta[89]
    I36 = theta[90]
    I46 = theta[91]
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    w6 = w[5]
    w7 = w[6]
    w8 = w[7]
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
        tau8 = tau[7, i]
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
        t30 = b6x*ca
        t31 = b6y*sa
        t32 = t30 - t31
        B6_x = t32 + x  # position of strut 6's platform joint B_6 (m)
        t33 = b6x*sa
        t34 = b6y*ca
        t35 = t33 + t34
        B6_y = t35 + y  # position of strut 6's platform joint B_6 (m)
        # Eq. 2
        t36 = 1.0/L1
        t37 = (0.5)*d
        sb1 = t36*(t37 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t38 = L1*cb1
        q1 = t38 + y  # slider 1 position (m)
        # Eq. 2
        t39 = 1.0/L2
        sb2 = t39*(-t37 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t40 = L2*cb2
        q2 = t40 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t37 + on12*t37  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t37 + on22*t37  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t37 + on32*t37  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t37 + on42*t37  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t37 + on52*t37  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        E6_x = a6x - on61*t37 + on62*t37  # upper joint E_6 of strut 6 (m)
        E6_y = a6y + on61*q1 + on62*q2  # upper joint E_6 of strut 6 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t41 = 1.0/l1
        sphi1 = -BE1_x*t41  # sin(phi_1)
        cphi1 = BE1_y*t41  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t42 = 1.0/l2
        sphi2 = -BE2_x*t42  # sin(phi_2)
        cphi2 = BE2_y*t42  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t43 = 1.0/l3
        sphi3 = -BE3_x*t43  # sin(phi_3)
        cphi3 = BE3_y*t43  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t44 = 1.0/l4
        sphi4 = -BE4_x*t44  # sin(phi_4)
        cphi4 = BE4_y*t44  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t45 = 1.0/l5
        sphi5 = -BE5_x*t45  # sin(phi_5)
        cphi5 = BE5_y*t45  # cos(phi_5)
        BE6_x = -B6_x + E6_x  # E_6 - B6 (m)
        BE6_y = -B6_y + E6_y  # E_6 - B6 (m)
        # Eqs. 6-8
        l6 = math.sqrt((BE6_x*BE6_x) + (BE6_y*BE6_y))  # strut 6 length (m)
        # Eq. 3
        t46 = 1.0/l6
        sphi6 = -BE6_x*t46  # sin(phi_6)
        cphi6 = BE6_y*t46  # cos(phi_6)
        # Eq. 29
        t47 = 1.0/cb1
        t48 = t36*t47
        bdd1_m0 = t48  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t49 = sb1*t47
        t50 = -t49
        qdd1_m0 = t50  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t51 = 1.0/cb2
        t52 = t39*t51
        bdd2_m0 = t52  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t53 = sb2*t51
        t54 = -t53
        qdd2_m0 = t54  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t55 = cphi1*t41
        t56 = on11*qdd1_m0 + on12*qdd2_m0
        t57 = sphi1*t41
        phidd1_m0 = t55 - t56*t57  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t58 = cphi2*t42
        t59 = on21*qdd1_m0 + on22*qdd2_m0
        t60 = sphi2*t42
        phidd2_m0 = t58 - t59*t60  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t61 = cphi3*t43
        t62 = on31*qdd1_m0 + on32*qdd2_m0
        t63 = sphi3*t43
        phidd3_m0 = t61 - t62*t63  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t64 = cphi4*t44
        t65 = on41*qdd1_m0 + on42*qdd2_m0
        t66 = sphi4*t44
        phidd4_m0 = t64 - t65*t66  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t67 = cphi5*t45
        t68 = on51*qdd1_m0 + on52*qdd2_m0
        t69 = sphi5*t45
        phidd5_m0 = t67 - t68*t69  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t70 = cphi6*t46
        t71 = on61*qdd1_m0 + on62*qdd2_m0
        t72 = sphi6*t46
        phidd6_m0 = t70 - t71*t72  # d2 phi_6/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 31
        aE1_y_m0 = t56  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE2_y_m0 = t59  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE3_y_m0 = t62  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE4_y_m0 = t65  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE5_y_m0 = t68  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        aE6_y_m0 = t71  # acceleration of E_6 (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t73 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t73 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t74 = m21*t73
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t74  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t75 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t75 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t76 = m22*t75
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t76  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t77 = (0.5)*phidd1_m0
        t78 = l11*sphi1
        F_upper1_y_m0 = -m31*(aE1_y_m0 + t77*t78)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t79 = (0.5)*t78
        t80 = m31*t79
        M_upper1_m0 = -I31*phidd1_m0 - aE1_y_m0*t80  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t81 = (0.5)*phidd2_m0
        t82 = l21*sphi2
        F_upper2_y_m0 = -m32*(aE2_y_m0 + t81*t82)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t83 = (0.5)*t82
        t84 = m32*t83
        M_upper2_m0 = -I32*phidd2_m0 - aE2_y_m0*t84  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t85 = (0.5)*phidd3_m0
        t86 = l31*sphi3
        F_upper3_y_m0 = -m33*(aE3_y_m0 + t85*t86)  # inertial force on upper3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t87 = (0.5)*t86
        t88 = m33*t87
        M_upper3_m0 = -I33*phidd3_m0 - aE3_y_m0*t88  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t89 = (0.5)*phidd4_m0
        t90 = l41*sphi4
        F_upper4_y_m0 = -m34*(aE4_y_m0 + t89*t90)  # inertial force on upper4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t91 = (0.5)*t90
        t92 = m34*t91
        M_upper4_m0 = -I34*phidd4_m0 - aE4_y_m0*t92  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t93 = (0.5)*phidd5_m0
        t94 = l51*sphi5
        F_upper5_y_m0 = -m35*(aE5_y_m0 + t93*t94)  # inertial force on upper5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t95 = (0.5)*t94
        t96 = m35*t95
        M_upper5_m0 = -I35*phidd5_m0 - aE5_y_m0*t96  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t97 = (0.5)*phidd6_m0
        t98 = l61*sphi6
        F_upper6_y_m0 = -m36*(aE6_y_m0 + t97*t98)  # inertial force on upper6 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t99 = (0.5)*t98
        t100 = m36*t99
        M_upper6_m0 = -I36*phidd6_m0 - aE6_y_m0*t100  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t101 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t101*t77 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t102 = l12*sphi1
        F_lower1_y_m0 = m41*t102*t77  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t103 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t103*t81 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t104 = l22*sphi2
        F_lower2_y_m0 = m42*t104*t81  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t105 = cphi3*l32
        F_lower3_x_m0 = -m43*(-t105*t85 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t106 = l32*sphi3
        F_lower3_y_m0 = m43*t106*t85  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t107 = cphi4*l42
        F_lower4_x_m0 = -m44*(-t107*t89 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t108 = l42*sphi4
        F_lower4_y_m0 = m44*t108*t89  # inertial force on lower4 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower4_m0 = -I44*phidd4_m0 + (0.5)*cphi4*l42*m44  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t109 = cphi5*l52
        F_lower5_x_m0 = -m45*(-t109*t93 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t110 = l52*sphi5
        F_lower5_y_m0 = m45*t110*t93  # inertial force on lower5 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower5_m0 = -I45*phidd5_m0 + (0.5)*cphi5*l52*m45  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t111 = cphi6*l62
        F_lower6_x_m0 = -m46*(-t111*t97 + 1.0)  # inertial force on lower6 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t112 = l62*sphi6
        F_lower6_y_m0 = m46*t112*t97  # inertial force on lower6 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower6_m0 = -I46*phidd6_m0 + (0.5)*cphi6*l62*m46  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t113 = -mN
        F_platform_x_m0 = t113  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t114 = (0.5)*l0*mN
        t115 = ca*t114
        M_platform_m0 = t115  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t116 = on11*t49 + on12*t53
        t117 = on21*t49 + on22*t53
        t118 = on31*t49 + on32*t53
        t119 = on41*t49 + on42*t53
        t120 = on51*t49 + on52*t53
        t121 = on61*t49 + on62*t53
        t122 = t41*(cphi1 + sphi1*t116)
        t123 = t42*(cphi2 + sphi2*t117)
        t124 = t43*(cphi3 + sphi3*t118)
        t125 = t44*(cphi4 + sphi4*t119)
        t126 = t45*(cphi5 + sphi5*t120)
        t127 = t46*(cphi6 + sphi6*t121)
        Q_x_m0 = F_link1_y_m0*sb1*t47 + F_link2_y_m0*sb2*t51 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_lower4_x_m0 - F_lower5_x_m0 - F_lower6_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t47 + F_slider2_y_m0*sb2*t51 + F_upper1_y_m0*t116 + F_upper2_y_m0*t117 + F_upper3_y_m0*t118 + F_upper4_y_m0*t119 + F_upper5_y_m0*t120 + F_upper6_y_m0*t121 - M_link1_m0*t48 - M_link2_m0*t52 - M_lower1_m0*t122 - M_lower2_m0*t123 - M_lower3_m0*t124 - M_lower4_m0*t125 - M_lower5_m0*t126 - M_lower6_m0*t127 - M_upper1_m0*t122 - M_upper2_m0*t123 - M_upper3_m0*t124 - M_upper4_m0*t125 - M_upper5_m0*t126 - M_upper6_m0*t127  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t128 = on11 + on12
        t129 = on21 + on22
        t130 = on31 + on32
        t131 = on41 + on42
        t132 = on51 + on52
        t133 = on61 + on62
        t134 = t128 - 1.0
        t135 = -t134*t57
        t136 = t129 - 1.0
        t137 = -t136*t60
        t138 = t130 - 1.0
        t139 = -t138*t63
        t140 = t131 - 1.0
        t141 = -t140*t66
        t142 = t132 - 1.0
        t143 = -t142*t69
        t144 = t133 - 1.0
        t145 = -t144*t72
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_lower4_y_m0 - F_lower5_y_m0 - F_lower6_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0*t128 - F_upper2_y_m0*t129 - F_upper3_y_m0*t130 - F_upper4_y_m0*t131 - F_upper5_y_m0*t132 - F_upper6_y_m0*t133 - M_lower1_m0*t135 - M_lower2_m0*t137 - M_lower3_m0*t139 - M_lower4_m0*t141 - M_lower5_m0*t143 - M_lower6_m0*t145 - M_upper1_m0*t135 - M_upper2_m0*t137 - M_upper3_m0*t139 - M_upper4_m0*t141 - M_upper5_m0*t143 - M_upper6_m0*t145  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t146 = t41*(-cphi1*t5 + sphi1*t2)
        t147 = t42*(-cphi2*t11 + sphi2*t8)
        t148 = t43*(-cphi3*t17 + sphi3*t14)
        t149 = t44*(-cphi4*t23 + sphi4*t20)
        t150 = t45*(-cphi5*t29 + sphi5*t26)
        t151 = t46*(-cphi6*t35 + sphi6*t32)
        Q_alpha_m0 = F_lower1_x_m0*t5 - F_lower1_y_m0*t2 + F_lower2_x_m0*t11 - F_lower2_y_m0*t8 + F_lower3_x_m0*t17 - F_lower3_y_m0*t14 + F_lower4_x_m0*t23 - F_lower4_y_m0*t20 + F_lower5_x_m0*t29 - F_lower5_y_m0*t26 + F_lower6_x_m0*t35 - F_lower6_y_m0*t32 - M_lower1_m0*t146 - M_lower2_m0*t147 - M_lower3_m0*t148 - M_lower4_m0*t149 - M_lower5_m0*t150 - M_lower6_m0*t151 - M_platform_m0 - M_upper1_m0*t146 - M_upper2_m0*t147 - M_upper3_m0*t148 - M_upper4_m0*t149 - M_upper5_m0*t150 - M_upper6_m0*t151  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd1_m1 = sphi1*t41 - t128*t57  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd2_m1 = sphi2*t42 - t129*t60  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd3_m1 = sphi3*t43 - t130*t63  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd4_m1 = sphi4*t44 - t131*t66  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd5_m1 = sphi5*t45 - t132*t69  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        phidd6_m1 = sphi6*t46 - t133*t72  # d2 phi_6/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 31
        aE1_y_m1 = t128  # acceleration of E_1 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE2_y_m1 = t129  # acceleration of E_2 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE3_y_m1 = t130  # acceleration of E_3 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE4_y_m1 = t131  # acceleration of E_4 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE5_y_m1 = t132  # acceleration of E_5 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        aE6_y_m1 = t133  # acceleration of E_6 (m/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t74  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t76  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        t152 = (0.5)*phidd1_m1
        F_upper1_y_m1 = -m31*(aE1_y_m1 + t152*t78)  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -I31*phidd1_m1 - aE1_y_m1*t80  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t153 = (0.5)*phidd2_m1
        F_upper2_y_m1 = -m32*(aE2_y_m1 + t153*t82)  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -I32*phidd2_m1 - aE2_y_m1*t84  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t154 = (0.5)*phidd3_m1
        F_upper3_y_m1 = -m33*(aE3_y_m1 + t154*t86)  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1 - aE3_y_m1*t88  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t155 = (0.5)*phidd4_m1
        F_upper4_y_m1 = -m34*(aE4_y_m1 + t155*t90)  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper4_m1 = -I34*phidd4_m1 - aE4_y_m1*t92  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t156 = (0.5)*phidd5_m1
        F_upper5_y_m1 = -m35*(aE5_y_m1 + t156*t94)  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper5_m1 = -I35*phidd5_m1 - aE5_y_m1*t96  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        t157 = (0.5)*phidd6_m1
        F_upper6_y_m1 = -m36*(aE6_y_m1 + t157*t98)  # inertial force on upper6 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper6_m1 = -I36*phidd6_m1 - aE6_y_m1*t100  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_x_m1 = (0.5)*m41*phidd1_m1*t101  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower1_y_m1 = -m41*(-t102*t152 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = -I41*phidd1_m1 + (0.5)*l12*m41*sphi1  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_x_m1 = (0.5)*m42*phidd2_m1*t103  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42*(-t104*t153 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = -I42*phidd2_m1 + (0.5)*l22*m42*sphi2  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = (0.5)*m43*phidd3_m1*t105  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-t106*t154 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_x_m1 = (0.5)*m44*phidd4_m1*t107  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower4_y_m1 = -m44*(-t108*t155 + 1.0)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower4_m1 = -I44*phidd4_m1 + (0.5)*l42*m44*sphi4  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_x_m1 = (0.5)*m45*phidd5_m1*t109  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower5_y_m1 = -m45*(-t110*t156 + 1.0)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower5_m1 = -I45*phidd5_m1 + (0.5)*l52*m45*sphi5  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower6_x_m1 = (0.5)*m46*phidd6_m1*t111  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower6_y_m1 = -m46*(-t112*t157 + 1.0)  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower6_m1 = -I46*phidd6_m1 + (0.5)*l62*m46*sphi6  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t113  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t158 = sa*t114
        M_platform_m1 = t158  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t47 + F_link2_y_m1*sb2*t51 - F_lower1_x_m1 - F_lower2_x_m1 - F_lower3_x_m1 - F_lower4_x_m1 - F_lower5_x_m1 - F_lower6_x_m1 + F_slider1_y_m1*sb1*t47 + F_slider2_y_m1*sb2*t51 + F_upper1_y_m1*t116 + F_upper2_y_m1*t117 + F_upper3_y_m1*t118 + F_upper4_y_m1*t119 + F_upper5_y_m1*t120 + F_upper6_y_m1*t121 - M_link1_m1*t48 - M_link2_m1*t52 - M_lower1_m1*t122 - M_lower2_m1*t123 - M_lower3_m1*t124 - M_lower4_m1*t125 - M_lower5_m1*t126 - M_lower6_m1*t127 - M_upper1_m1*t122 - M_upper2_m1*t123 - M_upper3_m1*t124 - M_upper4_m1*t125 - M_upper5_m1*t126 - M_upper6_m1*t127  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_lower4_y_m1 - F_lower5_y_m1 - F_lower6_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1*t128 - F_upper2_y_m1*t129 - F_upper3_y_m1*t130 - F_upper4_y_m1*t131 - F_upper5_y_m1*t132 - F_upper6_y_m1*t133 - M_lower1_m1*t135 - M_lower2_m1*t137 - M_lower3_m1*t139 - M_lower4_m1*t141 - M_lower5_m1*t143 - M_lower6_m1*t145 - M_upper1_m1*t135 - M_upper2_m1*t137 - M_upper3_m1*t139 - M_upper4_m1*t141 - M_upper5_m1*t143 - M_upper6_m1*t145  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_x_m1*t5 - F_lower1_y_m1*t2 + F_lower2_x_m1*t11 - F_lower2_y_m1*t8 + F_lower3_x_m1*t17 - F_lower3_y_m1*t14 + F_lower4_x_m1*t23 - F_lower4_y_m1*t20 + F_lower5_x_m1*t29 - F_lower5_y_m1*t26 + F_lower6_x_m1*t35 - F_lower6_y_m1*t32 - M_lower1_m1*t146 - M_lower2_m1*t147 - M_lower3_m1*t148 - M_lower4_m1*t149 - M_lower5_m1*t150 - M_lower6_m1*t151 - M_platform_m1 - M_upper1_m1*t146 - M_upper2_m1*t147 - M_upper3_m1*t148 - M_upper4_m1*t149 - M_upper5_m1*t150 - M_upper6_m1*t151  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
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
        aB6_x_m2 = -t35  # acceleration of B6 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB6_y_m2 = t32  # acceleration of B6 (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB1_x_m2*t55 + aB1_y_m2*t57  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB2_x_m2*t58 + aB2_y_m2*t60  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB3_x_m2*t61 + aB3_y_m2*t63  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd4_m2 = aB4_x_m2*t64 + aB4_y_m2*t66  # d2 phi_4/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd5_m2 = aB5_x_m2*t67 + aB5_y_m2*t69  # d2 phi_5/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd6_m2 = aB6_x_m2*t70 + aB6_y_m2*t72  # d2 phi_6/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        t159 = (0.5)*phidd1_m2
        F_upper1_y_m2 = -m31*t159*t78  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t160 = (0.5)*phidd2_m2
        F_upper2_y_m2 = -m32*t160*t82  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t161 = (0.5)*phidd3_m2
        F_upper3_y_m2 = -m33*t161*t86  # inertial force on upper3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t162 = (0.5)*phidd4_m2
        F_upper4_y_m2 = -m34*t162*t90  # inertial force on upper4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper4_m2 = -I34*phidd4_m2  # inertial moment on upper4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t163 = (0.5)*phidd5_m2
        F_upper5_y_m2 = -m35*t163*t94  # inertial force on upper5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper5_m2 = -I35*phidd5_m2  # inertial moment on upper5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t164 = (0.5)*phidd6_m2
        F_upper6_y_m2 = -m36*t164*t98  # inertial force on upper6 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper6_m2 = -I36*phidd6_m2  # inertial moment on upper6 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        F_lower1_x_m2 = -m41*(aB1_x_m2 - t101*t159)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB1_y_m2 - t102*t159)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t165 = (0.5)*t101
        t166 = (0.5)*t102
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-aB1_x_m2*t165 - aB1_y_m2*t166)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_x_m2 = -m42*(aB2_x_m2 - t103*t160)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB2_y_m2 - t104*t160)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t167 = (0.5)*t103
        t168 = (0.5)*t104
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-aB2_x_m2*t167 - aB2_y_m2*t168)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB3_x_m2 - t105*t161)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB3_y_m2 - t106*t161)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t169 = (0.5)*t105
        t170 = (0.5)*t106
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-aB3_x_m2*t169 - aB3_y_m2*t170)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_x_m2 = -m44*(aB4_x_m2 - t107*t162)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower4_y_m2 = -m44*(aB4_y_m2 - t108*t162)  # inertial force on lower4 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t171 = (0.5)*t107
        t172 = (0.5)*t108
        M_lower4_m2 = -I44*phidd4_m2 - m44*(-aB4_x_m2*t171 - aB4_y_m2*t172)  # inertial moment on lower4 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_x_m2 = -m45*(aB5_x_m2 - t109*t163)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower5_y_m2 = -m45*(aB5_y_m2 - t110*t163)  # inertial force on lower5 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t173 = (0.5)*t109
        t174 = (0.5)*t110
        M_lower5_m2 = -I45*phidd5_m2 - m45*(-aB5_x_m2*t173 - aB5_y_m2*t174)  # inertial moment on lower5 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower6_x_m2 = -m46*(aB6_x_m2 - t111*t164)  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower6_y_m2 = -m46*(aB6_y_m2 - t112*t164)  # inertial force on lower6 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t175 = (0.5)*t111
        t176 = (0.5)*t112
        M_lower6_m2 = -I46*phidd6_m2 - m46*(-aB6_x_m2*t175 - aB6_y_m2*t176)  # inertial moment on lower6 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t115  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t158  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_lower4_x_m2 - F_lower5_x_m2 - F_lower6_x_m2 - F_platform_x_m2 + F_upper1_y_m2*t116 + F_upper2_y_m2*t117 + F_upper3_y_m2*t118 + F_upper4_y_m2*t119 + F_upper5_y_m2*t120 + F_upper6_y_m2*t121 - M_lower1_m2*t122 - M_lower2_m2*t123 - M_lower3_m2*t124 - M_lower4_m2*t125 - M_lower5_m2*t126 - M_lower6_m2*t127 - M_upper1_m2*t122 - M_upper2_m2*t123 - M_upper3_m2*t124 - M_upper4_m2*t125 - M_upper5_m2*t126 - M_upper6_m2*t127  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_lower4_y_m2 - F_lower5_y_m2 - F_lower6_y_m2 - F_platform_y_m2 - F_upper1_y_m2*t128 - F_upper2_y_m2*t129 - F_upper3_y_m2*t130 - F_upper4_y_m2*t131 - F_upper5_y_m2*t132 - F_upper6_y_m2*t133 - M_lower1_m2*t135 - M_lower2_m2*t137 - M_lower3_m2*t139 - M_lower4_m2*t141 - M_lower5_m2*t143 - M_lower6_m2*t145 - M_upper1_m2*t135 - M_upper2_m2*t137 - M_upper3_m2*t139 - M_upper4_m2*t141 - M_upper5_m2*t143 - M_upper6_m2*t145  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t5 - F_lower1_y_m2*t2 + F_lower2_x_m2*t11 - F_lower2_y_m2*t8 + F_lower3_x_m2*t17 - F_lower3_y_m2*t14 + F_lower4_x_m2*t23 - F_lower4_y_m2*t20 + F_lower5_x_m2*t29 - F_lower5_y_m2*t26 + F_lower6_x_m2*t35 - F_lower6_y_m2*t32 - M_lower1_m2*t146 - M_lower2_m2*t147 - M_lower3_m2*t148 - M_lower4_m2*t149 - M_lower5_m2*t150 - M_lower6_m2*t151 - M_platform_m2 - M_upper1_m2*t146 - M_upper2_m2*t147 - M_upper3_m2*t148 - M_upper4_m2*t149 - M_upper5_m2*t150 - M_upper6_m2*t151  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        t177 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t177  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t177  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t177  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        vB4_x = -alphad*t21 - alphad*t22 - t177  # velocity of B4 (m/s)
        vB4_y = alphad*t18 - alphad*t19 + yd  # velocity of B4 (m/s)
        vB5_x = -alphad*t27 - alphad*t28 - t177  # velocity of B5 (m/s)
        vB5_y = alphad*t24 - alphad*t25 + yd  # velocity of B5 (m/s)
        vB6_x = -alphad*t33 - alphad*t34 - t177  # velocity of B6 (m/s)
        vB6_y = alphad*t30 - alphad*t31 + yd  # velocity of B6 (m/s)
        # Eq. 10
        t178 = sb1*xd
        t179 = cb1*yd - t178
        qd1 = t179*t47  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t48*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t180 = sb2*xd
        t181 = cb2*yd - t180
        qd2 = t181*t51  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t52*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        vE4_y = on41*qd1 + on42*qd2  # rate of E_4 (m/s)
        vE5_y = on51*qd1 + on52*qd2  # rate of E_5 (m/s)
        vE6_y = on61*qd1 + on62*qd2  # rate of E_6 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        t182 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t182*t41  # d phi_1/dt (rad/s)
        # Eq. 12
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + sphi2*vB2_x  # strut 2 stretch rate (m/s)
        # Eq. 13
        t183 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t183*t42  # d phi_2/dt (rad/s)
        # Eq. 12
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + sphi3*vB3_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        t184 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t184*t43  # d phi_3/dt (rad/s)
        # Eq. 12
        ld4 = -cphi4*vB4_y + cphi4*vE4_y + sphi4*vB4_x  # strut 4 stretch rate (m/s)
        # Eq. 13
        t185 = cphi4*vB4_x + sphi4*vB4_y - sphi4*vE4_y
        phid4 = t185*t44  # d phi_4/dt (rad/s)
        # Eq. 12
        ld5 = -cphi5*vB5_y + cphi5*vE5_y + sphi5*vB5_x  # strut 5 stretch rate (m/s)
        # Eq. 13
        t186 = cphi5*vB5_x + sphi5*vB5_y - sphi5*vE5_y
        phid5 = t186*t45  # d phi_5/dt (rad/s)
        # Eq. 12
        ld6 = -cphi6*vB6_y + cphi6*vE6_y + sphi6*vB6_x  # strut 6 stretch rate (m/s)
        # Eq. 13
        t187 = cphi6*vB6_x + sphi6*vB6_y - sphi6*vE6_y
        phid6 = t187*t46  # d phi_6/dt (rad/s)
        # Eq. 26
        t188 = (alphad*alphad)
        aB1_x_h = b1y*sa*t188 - t0*t188  # acceleration of B1 (m/s^2), at pddot = 0
        aB1_y_h = -t188*t3 - t188*t4  # acceleration of B1 (m/s^2), at pddot = 0
        aB2_x_h = b2y*sa*t188 - t188*t6  # acceleration of B2 (m/s^2), at pddot = 0
        aB2_y_h = -t10*t188 - t188*t9  # acceleration of B2 (m/s^2), at pddot = 0
        aB3_x_h = b3y*sa*t188 - t12*t188  # acceleration of B3 (m/s^2), at pddot = 0
        aB3_y_h = -t15*t188 - t16*t188  # acceleration of B3 (m/s^2), at pddot = 0
        aB4_x_h = b4y*sa*t188 - t18*t188  # acceleration of B4 (m/s^2), at pddot = 0
        aB4_y_h = -t188*t21 - t188*t22  # acceleration of B4 (m/s^2), at pddot = 0
        aB5_x_h = b5y*sa*t188 - t188*t24  # acceleration of B5 (m/s^2), at pddot = 0
        aB5_y_h = -t188*t27 - t188*t28  # acceleration of B5 (m/s^2), at pddot = 0
        aB6_x_h = b6y*sa*t188 - t188*t30  # acceleration of B6 (m/s^2), at pddot = 0
        aB6_y_h = -t188*t33 - t188*t34  # acceleration of B6 (m/s^2), at pddot = 0
        # Eq. 29
        t189 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t178*t189*t36  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(-t179*t189 + t47*yd) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t190 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t180*t190*t39  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(-t181*t190 + t51*yd) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 30
        t191 = on11*qdd1_h + on12*qdd2_h
        phidd1_h = aB1_x_h*t55 + aB1_y_h*t57 + phid1*t55*(vB1_y - vE1_y) - phid1*t57*vB1_x - t191*t57 - ld1*t182/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        t192 = on21*qdd1_h + on22*qdd2_h
        phidd2_h = aB2_x_h*t58 + aB2_y_h*t60 + phid2*t58*(vB2_y - vE2_y) - phid2*t60*vB2_x - t192*t60 - ld2*t183/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        t193 = on31*qdd1_h + on32*qdd2_h
        phidd3_h = aB3_x_h*t61 + aB3_y_h*t63 + phid3*t61*(vB3_y - vE3_y) - phid3*t63*vB3_x - t193*t63 - ld3*t184/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0
        t194 = on41*qdd1_h + on42*qdd2_h
        phidd4_h = aB4_x_h*t64 + aB4_y_h*t66 + phid4*t64*(vB4_y - vE4_y) - phid4*t66*vB4_x - t194*t66 - ld4*t185/(l4*l4)  # d2 phi_4/dt2 (rad/s^2), at pddot = 0
        t195 = on51*qdd1_h + on52*qdd2_h
        phidd5_h = aB5_x_h*t67 + aB5_y_h*t69 + phid5*t67*(vB5_y - vE5_y) - phid5*t69*vB5_x - t195*t69 - ld5*t186/(l5*l5)  # d2 phi_5/dt2 (rad/s^2), at pddot = 0
        t196 = on61*qdd1_h + on62*qdd2_h
        phidd6_h = aB6_x_h*t70 + aB6_y_h*t72 + phid6*t70*(vB6_y - vE6_y) - phid6*t72*vB6_x - t196*t72 - ld6*t187/(l6*l6)  # d2 phi_6/dt2 (rad/s^2), at pddot = 0
        # Eq. 31
        aE1_y_h = t191  # acceleration of E_1 (m/s^2), at pddot = 0
        aE2_y_h = t192  # acceleration of E_2 (m/s^2), at pddot = 0
        aE3_y_h = t193  # acceleration of E_3 (m/s^2), at pddot = 0
        aE4_y_h = t194  # acceleration of E_4 (m/s^2), at pddot = 0
        aE5_y_h = t195  # acceleration of E_5 (m/s^2), at pddot = 0
        aE6_y_h = t196  # acceleration of E_6 (m/s^2), at pddot = 0
        # Eqs. 32-33
        t197 = g + qdd1_h
        F_slider1_y_h = -m11*t197  # inertial force on slider1 (N), at pddot = 0
        t198 = g + qdd2_h
        F_slider2_y_h = -m12*t198  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t38 + bdd1_h*t73 + t197)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t197*t74  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t40 + bdd2_h*t75 + t198)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t198*t76  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t199 = (phid1*phid1)
        t200 = aE1_y_h + g
        F_upper1_y_h = -m31*((0.5)*cphi1*l11*t199 + phidd1_h*t79 + t200)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t200*t80  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t201 = (phid2*phid2)
        t202 = aE2_y_h + g
        F_upper2_y_h = -m32*((0.5)*cphi2*l21*t201 + phidd2_h*t83 + t202)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t202*t84  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        t203 = (phid3*phid3)
        t204 = aE3_y_h + g
        F_upper3_y_h = -m33*((0.5)*cphi3*l31*t203 + phidd3_h*t87 + t204)  # inertial force on upper3 (N), at pddot = 0
        M_upper3_h = -I33*phidd3_h - t204*t88  # inertial moment on upper3 about its pivot (N m), at pddot = 0
        t205 = (phid4*phid4)
        t206 = aE4_y_h + g
        F_upper4_y_h = -m34*((0.5)*cphi4*l41*t205 + phidd4_h*t91 + t206)  # inertial force on upper4 (N), at pddot = 0
        M_upper4_h = -I34*phidd4_h - t206*t92  # inertial moment on upper4 about its pivot (N m), at pddot = 0
        t207 = (phid5*phid5)
        t208 = aE5_y_h + g
        F_upper5_y_h = -m35*((0.5)*cphi5*l51*t207 + phidd5_h*t95 + t208)  # inertial force on upper5 (N), at pddot = 0
        M_upper5_h = -I35*phidd5_h - t208*t96  # inertial moment on upper5 about its pivot (N m), at pddot = 0
        t209 = (phid6*phid6)
        t210 = aE6_y_h + g
        F_upper6_y_h = -m36*((0.5)*cphi6*l61*t209 + phidd6_h*t99 + t210)  # inertial force on upper6 (N), at pddot = 0
        M_upper6_h = -I36*phidd6_h - t100*t210  # inertial moment on upper6 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        F_lower1_x_h = -m41*(aB1_x_h - phidd1_h*t165 + t166*t199)  # inertial force on lower1 (N), at pddot = 0
        t211 = aB1_y_h + g
        F_lower1_y_h = -m41*(-phidd1_h*t166 - t165*t199 + t211)  # inertial force on lower1 (N), at pddot = 0
        M_lower1_h = -I41*phidd1_h - m41*(-aB1_x_h*t165 - t166*t211)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        F_lower2_x_h = -m42*(aB2_x_h - phidd2_h*t167 + t168*t201)  # inertial force on lower2 (N), at pddot = 0
        t212 = aB2_y_h + g
        F_lower2_y_h = -m42*(-phidd2_h*t168 - t167*t201 + t212)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-aB2_x_h*t167 - t168*t212)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        F_lower3_x_h = -m43*(aB3_x_h - phidd3_h*t169 + t170*t203)  # inertial force on lower3 (N), at pddot = 0
        t213 = aB3_y_h + g
        F_lower3_y_h = -m43*(-phidd3_h*t170 - t169*t203 + t213)  # inertial force on lower3 (N), at pddot = 0
        M_lower3_h = -I43*phidd3_h - m43*(-aB3_x_h*t169 - t170*t213)  # inertial moment on lower3 about its pivot (N m), at pddot = 0
        F_lower4_x_h = -m44*(aB4_x_h - phidd4_h*t171 + t172*t205)  # inertial force on lower4 (N), at pddot = 0
        t214 = aB4_y_h + g
        F_lower4_y_h = -m44*(-phidd4_h*t172 - t171*t205 + t214)  # inertial force on lower4 (N), at pddot = 0
        M_lower4_h = -I44*phidd4_h - m44*(-aB4_x_h*t171 - t172*t214)  # inertial moment on lower4 about its pivot (N m), at pddot = 0
        F_lower5_x_h = -m45*(aB5_x_h - phidd5_h*t173 + t174*t207)  # inertial force on lower5 (N), at pddot = 0
        t215 = aB5_y_h + g
        F_lower5_y_h = -m45*(-phidd5_h*t174 - t173*t207 + t215)  # inertial force on lower5 (N), at pddot = 0
        M_lower5_h = -I45*phidd5_h - m45*(-aB5_x_h*t173 - t174*t215)  # inertial moment on lower5 about its pivot (N m), at pddot = 0
        F_lower6_x_h = -m46*(aB6_x_h - phidd6_h*t175 + t176*t209)  # inertial force on lower6 (N), at pddot = 0
        t216 = aB6_y_h + g
        F_lower6_y_h = -m46*(-phidd6_h*t176 - t175*t209 + t216)  # inertial force on lower6 (N), at pddot = 0
        M_lower6_h = -I46*phidd6_h - m46*(-aB6_x_h*t175 - t176*t216)  # inertial moment on lower6 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t158*t188  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(-0.5*ca*l0*t188 + g)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t158  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        Q_x_h = F_link1_y_h*sb1*t47 + F_link2_y_h*sb2*t51 - F_lower1_x_h - F_lower2_x_h - F_lower3_x_h - F_lower4_x_h - F_lower5_x_h - F_lower6_x_h - F_platform_x_h + F_slider1_y_h*sb1*t47 + F_slider2_y_h*sb2*t51 + F_upper1_y_h*t116 + F_upper2_y_h*t117 + F_upper3_y_h*t118 + F_upper4_y_h*t119 + F_upper5_y_h*t120 + F_upper6_y_h*t121 - M_link1_h*t48 - M_link2_h*t52 - M_lower1_h*t122 - M_lower2_h*t123 - M_lower3_h*t124 - M_lower4_h*t125 - M_lower5_h*t126 - M_lower6_h*t127 - M_upper1_h*t122 - M_upper2_h*t123 - M_upper3_h*t124 - M_upper4_h*t125 - M_upper5_h*t126 - M_upper6_h*t127  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_lower3_y_h - F_lower4_y_h - F_lower5_y_h - F_lower6_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h*t128 - F_upper2_y_h*t129 - F_upper3_y_h*t130 - F_upper4_y_h*t131 - F_upper5_y_h*t132 - F_upper6_y_h*t133 - M_lower1_h*t135 - M_lower2_h*t137 - M_lower3_h*t139 - M_lower4_h*t141 - M_lower5_h*t143 - M_lower6_h*t145 - M_upper1_h*t135 - M_upper2_h*t137 - M_upper3_h*t139 - M_upper4_h*t141 - M_upper5_h*t143 - M_upper6_h*t145  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*t5 - F_lower1_y_h*t2 + F_lower2_x_h*t11 - F_lower2_y_h*t8 + F_lower3_x_h*t17 - F_lower3_y_h*t14 + F_lower4_x_h*t23 - F_lower4_y_h*t20 + F_lower5_x_h*t29 - F_lower5_y_h*t26 + F_lower6_x_h*t35 - F_lower6_y_h*t32 - M_lower1_h*t146 - M_lower2_h*t147 - M_lower3_h*t148 - M_lower4_h*t149 - M_lower5_h*t150 - M_lower6_h*t151 - M_platform_h - M_upper1_h*t146 - M_upper2_h*t147 - M_upper3_h*t148 - M_upper4_h*t149 - M_upper5_h*t150 - M_upper6_h*t151  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t50  # dq1/dx (m/m)
        J_q2_x = t54  # dq2/dx (m/m)
        J_l1_x = -cphi1*t116 + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*t134  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t117 + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*t136  # dl2/dy (m/m)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        J_l3_x = -cphi3*t118 + sphi3  # dl3/dx (m/m)
        J_l3_y = cphi3*t138  # dl3/dy (m/m)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        J_l4_x = -cphi4*t119 + sphi4  # dl4/dx (m/m)
        J_l4_y = cphi4*t140  # dl4/dy (m/m)
        J_l4_a = -cphi4*t20 - sphi4*t23  # dl4/dalpha (m/rad)
        J_l5_x = -cphi5*t120 + sphi5  # dl5/dx (m/m)
        J_l5_y = cphi5*t142  # dl5/dy (m/m)
        J_l5_a = -cphi5*t26 - sphi5*t29  # dl5/dalpha (m/rad)
        J_l6_x = -cphi6*t121 + sphi6  # dl6/dx (m/m)
        J_l6_y = cphi6*t144  # dl6/dy (m/m)
        J_l6_a = -cphi6*t32 - sphi6*t35  # dl6/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t217 = tau3*w3
        t218 = tau4*w4
        t219 = tau5*w5
        t220 = tau6*w6
        t221 = tau7*w7
        t222 = tau8*w8
        t223 = tau1*w1
        t224 = tau2*w2
        Qa_x = J_l1_x*t217 + J_l2_x*t218 + J_l3_x*t219 + J_l4_x*t220 + J_l5_x*t221 + J_l6_x*t222 + J_q1_x*t223 + J_q2_x*t224  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l1_y*t217 + J_l2_y*t218 + J_l3_y*t219 + J_l4_y*t220 + J_l5_y*t221 + J_l6_y*t222 + t223 + t224  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t217 + J_l2_a*t218 + J_l3_a*t219 + J_l4_a*t220 + J_l5_a*t221 + J_l6_a*t222  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t225 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t226 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t227 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t225 + Q_x_m1*t226 + Q_x_m2*t227  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t225  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t226  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t227  # M^-1, entry (2, 0)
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
