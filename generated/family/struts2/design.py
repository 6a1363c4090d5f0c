"""Workspace maps and design sweeps: the full chain with the payload sensitivities.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49, the minimum-norm force distribution and its exact slopes with respect to a horizontal force at A.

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
def design_chain(p, pd, pdd, fext, theta, w, out_q, out_cb, out_tau, out_tau_fx, out_d_alpha, out_d_alpha_fx, out_cond):
    """As ``full_chain``, with the joint coordinates q (m), cos(beta_i) and the exact slopes of tau (N/N) and d_alpha (rad/N) per unit horizontal force Fx at A (tau and d_alpha are affine in Fx), in one pass: everything a workspace map point or a sample of a design sweep needs.

    Operations per sample of the emitted expressions: 223 additions, 376 multiplications, 12 divisions, 6 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (44,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (4,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_q : (4, N) float64, written: joint coordinates q1, q2, l1, l2 (m)
    out_cb : (2, N) float64, written: cos(beta_1), cos(beta_2)
    out_tau : (4, N) float64, written: tau1..tau4 (N), 0 for inactive actuators
    out_tau_fx : (4, N) float64, written: d tau_j / d Fx for a force Fx at A (N/N)
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
    out_d_alpha_fx : (1, N) float64, written: d d_alpha / d Fx for a force Fx at A (rad/N)
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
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
    E0 = theta[14]
    SA = theta[15]
    k = theta[16]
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
        xdd = pdd[0, i]
        ydd = pdd[1, i]
        alphadd = pdd[2, i]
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
        # Eq. 9
        t7 = -xd
        vB1_x = -alphad*rB1_y - t7  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*rB2_y - t7  # velocity of B2 (m/s)
        vB2_y = alphad*rB2_x + yd  # velocity of B2 (m/s)
        # Eq. 10
        t8 = 1.0/cb1
        t9 = sb1*xd
        t10 = cb1*yd - t9
        qd1 = t10*t8  # slider 1 rate (m/s)
        # Eq. 11
        t11 = t0*t8
        bd1 = t11*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t12 = 1.0/cb2
        t13 = sb2*xd
        t14 = cb2*yd - t13
        qd2 = t12*t14  # slider 2 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd2 = t15*xd  # d beta_2/dt (rad/s)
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
        # Eq. 15
        t16 = sb1*t8
        J_q1_x = -t16  # dq1/dx (m/m)
        t17 = sb2*t12
        J_q2_x = -t17  # dq2/dx (m/m)
        t18 = on11*t16 + on12*t17
        J_l1_x = -cphi1*t18 + sphi1  # dl1/dx (m/m)
        t19 = on11 + on12
        t20 = t19 - 1.0
        J_l1_y = cphi1*t20  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        t21 = on21*t16 + on22*t17
        J_l2_x = -cphi2*t21 + sphi2  # dl2/dx (m/m)
        t22 = on21 + on22
        t23 = t22 - 1.0
        J_l2_y = cphi2*t23  # dl2/dy (m/m)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        # Eq. 26
        t24 = -xdd
        t25 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t25 - t24  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t25 + ydd  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*rB2_y - rB2_x*t25 - t24  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*rB2_x - rB2_y*t25 + ydd  # acceleration of B2 (m/s^2)
        # Eq. 29
        t26 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t26*t9 + t11*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t27 = -ydd
        qdd1 = -bd1*sb1*(-t10*t26 + t8*yd) - bd1*xd - t16*xdd - t27  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t28 = 1.0/(cb2*cb2)
        bdd2 = bd2*t13*t28*t3 + t15*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t12*yd - t14*t28) - bd2*xd - t17*xdd - t27  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        aE2_y = on21*qdd1 + on22*qdd2  # acceleration of E_2 (m/s^2)
        # Eq. 30
        t29 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t29)  # d2 phi_1/dt2 (rad/s^2)
        t30 = aB2_x*cphi2
        phidd2 = t6*(-2.0*ld2*phid2 + sphi2*(aB2_y - aE2_y) + t30)  # d2 phi_2/dt2 (rad/s^2)
        # Eqs. 32-33
        t31 = g + qdd1
        F_slider1_y = -m11*t31  # inertial force on slider1 (N)
        t32 = g + qdd2
        F_slider2_y = -m12*t32  # inertial force on slider2 (N)
        # Eqs. 34-35
        t33 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t33 + t31)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t31*t33  # inertial moment on link1 about its pivot (N m)
        t34 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t34 + t32)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t32*t34  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t35 = (0.5)*(phid1*phid1)
        t36 = l11*t35
        t37 = (0.5)*l11
        t38 = phidd1*sphi1
        t39 = aE1_y + g
        F_upper1_y = -m31*(cphi1*t36 + t37*t38 + t39)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t37*t39  # inertial moment on upper1 about its pivot (N m)
        t40 = (0.5)*(phid2*phid2)
        t41 = l21*t40
        t42 = (0.5)*l21
        t43 = phidd2*sphi2
        t44 = aE2_y + g
        F_upper2_y = -m32*(cphi2*t41 + t42*t43 + t44)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t42*t44  # inertial moment on upper2 about its pivot (N m)
        # Eqs. 38-39
        t45 = l12*t35
        t46 = (0.5)*l12
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t46 + sphi1*t45)  # inertial force on lower1 (N)
        t47 = aB1_y + g
        F_lower1_y = -m41*(-cphi1*t45 - t38*t46 + t47)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-sphi1*t46*t47 - t29*t46)  # inertial moment on lower1 about its pivot (N m)
        t48 = l22*t40
        t49 = (0.5)*l22
        F_lower2_x = -m42*(aB2_x - cphi2*phidd2*t49 + sphi2*t48)  # inertial force on lower2 (N)
        t50 = aB2_y + g
        F_lower2_y = -m42*(-cphi2*t48 - t43*t49 + t50)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-sphi2*t49*t50 - t30*t49)  # inertial moment on lower2 about its pivot (N m)
        # Eqs. 40-41
        t51 = (0.5)*l0
        t52 = sa*t51
        t53 = ca*t51
        F_platform_x = -mN*(-alphadd*t53 + t25*t52 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t52 + g - t25*t53 - t27)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t52*(g + ydd) - t53*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t54 = t5*(M_lower1 + M_upper1)
        t55 = t6*(M_lower2 + M_upper2)
        Q_x = F_link1_y*sb1*t8 + F_link2_y*sb2*t12 - F_lower1_x - F_lower2_x - F_platform_x + F_slider1_y*sb1*t8 + F_slider2_y*sb2*t12 + F_upper1_y*t18 + F_upper2_y*t21 - M_link1*t11 - M_link2*t15 - t54*(cphi1 + sphi1*t18) - t55*(cphi2 + sphi2*t21)  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t19 - F_upper2_y*t22 + sphi1*t20*t54 + sphi2*t23*t55  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x + F_lower2_x*rB2_y - F_lower2_y*rB2_x - M_platform - t54*(-cphi1*rB1_y + rB1_x*sphi1) - t55*(-cphi2*rB2_y + rB2_x*sphi2)  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t56 = J_q1_x*w1
        t57 = J_q2_x*w2
        t58 = J_l1_x*w3
        t59 = J_l2_x*w4
        N01 = J_l1_y*t58 + J_l2_y*t59 + t56 + t57  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t58 + J_l2_a*t59  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + (J_l2_y*J_l2_y)*w4 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t60 = J_l1_a*w3
        t61 = J_l2_a*w4
        N12 = J_l1_y*t60 + J_l2_y*t61  # J_a^T J_a, entry (1, 2)
        t62 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4
        N22 = t62  # J_a^T J_a, entry (2, 2)
        t63 = (N12*N12)
        t64 = N11*N22 - t63
        t65 = -N01*N22 + N02*N12
        t66 = N01*N12 - N02*N11
        detN = N00*t64 + N01*t65 + N02*t66  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t64  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t65  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t66  # (J_a^T J_a)^-1, entry (0, 2)
        t67 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t67)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t68 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t68)  # (J_a^T J_a)^-1, entry (2, 2)
        t69 = -Fx + Q_x
        t70 = -Fy + Q_y
        t71 = -Mz + Q_alpha
        lam0 = Ninv00*t69 + Ninv01*t70 + Ninv02*t71  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t69 + Ninv11*t70 + Ninv12*t71  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t69 + Ninv12*t70 + Ninv22*t71  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0 + J_l2_y*lam1)  # force of actuator l2 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t63 + 2.0*t67 + 2.0*t68)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 45
        t72 = cphi1*g
        fs_upper1 = m31*(-aE1_y*cphi1 - t36 - t72)  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(aB1_x*sphi1 - aB1_y*cphi1 + t45 - t72)  # m41 s_1.(g - a_l) (N)
        t73 = 1.0/(E0*SA)
        u1 = t73*((0.5)*fs_lower1*l12 - fs_upper1*t37 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t74 = 1.0/k
        uJ1 = t74*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 45
        t75 = cphi2*g
        fs_upper2 = m32*(-aE2_y*cphi2 - t41 - t75)  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(aB2_x*sphi2 - aB2_y*cphi2 + t48 - t75)  # m42 s_2.(g - a_l) (N)
        u2 = t73*((0.5)*fs_lower2*l22 - fs_upper2*t42 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t74*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 49
        t76 = 1.0/t62
        d_alpha = t76*(t60*(u1 + uJ1) + t61*(u2 + uJ2))  # angular deformation of the platform (rad)
        # payload
        tau1_fx = -Ninv00*t56 - Ninv01*w1  # d tau_q1 / d Fx, force at A (N/N)
        tau2_fx = -Ninv00*t57 - Ninv01*w2  # d tau_q2 / d Fx, force at A (N/N)
        tau3_fx = -J_l1_y*Ninv01*w3 - Ninv00*t58 - Ninv02*t60  # d tau_l1 / d Fx, force at A (N/N)
        tau4_fx = -J_l2_y*Ninv01*w4 - Ninv00*t59 - Ninv02*t61  # d tau_l2 / d Fx, force at A (N/N)
        t77 = t73*t76
        d_alpha_fx = -l1*t60*t77*tau3_fx - l2*t61*t77*tau4_fx  # d d_alpha / d Fx, force at A (rad/N)
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_q[3, i] = l2
        out_cb[0, i] = cb1
        out_cb[1, i] = cb2
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau_fx[0, i] = tau1_fx
        out_tau_fx[1, i] = tau2_fx
        out_tau_fx[2, i] = tau3_fx
        out_tau_fx[3, i] = tau4_fx
        out_d_alpha[0, i] = d_alpha
        out_d_alpha_fx[0, i] = d_alpha_fx
        out_cond[0, i] = cond_N
