"""Workspace maps and design sweeps: the full chain with the payload sensitivities.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49, the minimum-norm force distribution and its exact slopes with respect to a horizontal force at A.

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
def design_chain(p, pd, pdd, fext, theta, w, out_q, out_cb, out_tau, out_tau_fx, out_d_alpha, out_d_alpha_fx, out_cond):
    """As ``full_chain``, with the joint coordinates q (m), cos(beta_i) and the exact slopes of tau (N/N) and d_alpha (rad/N) per unit horizontal force Fx at A (tau and d_alpha are affine in Fx), in one pass: everything a workspace map point or a sample of a design sweep needs.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (3,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_q : (3, N) float64, written: joint coordinates q1, q2, l1 (m)
    out_cb : (2, N) float64, written: cos(beta_1), cos(beta_2)
    out_tau : (3, N) float64, written: tau1..tau3 (N), 0 for inactive actuators
    out_tau_fx : (3, N) float64, written: d tau_j / d Fx for a force Fx at A (N/N)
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
        xdd = pdd[0, i]
        ydd = pdd[1, i]
        alphadd = pdd[2, i]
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
        # Eq. 9
        vB1_x = -alphad*t3 - alphad*t4 + xd  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        # Eq. 10
        t12 = 1.0/cb1
        t13 = sb1*xd
        t14 = cb1*yd - t13
        qd1 = t12*t14  # slider 1 rate (m/s)
        # Eq. 11
        t15 = t12*t6
        bd1 = t15*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t16 = 1.0/cb2
        t17 = sb2*xd
        t18 = cb2*yd - t17
        qd2 = t16*t18  # slider 2 rate (m/s)
        # Eq. 11
        t19 = t16*t9
        bd2 = t19*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        # Eq. 12
        t20 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t20  # strut 1 stretch rate (m/s)
        # Eq. 13
        t21 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t11*t21  # d phi_1/dt (rad/s)
        # Eq. 15
        t22 = sb1*t12
        J_q1_x = -t22  # dq1/dx (m/m)
        t23 = sb2*t16
        J_q2_x = -t23  # dq2/dx (m/m)
        t24 = on11*t22 + on12*t23
        J_l1_x = -cphi1*t24 + sphi1  # dl1/dx (m/m)
        t25 = on11 + on12
        t26 = t25 - 1.0
        J_l1_y = cphi1*t26  # dl1/dy (m/m)
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        # Eq. 26
        t27 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t27 + t1*t27 + xdd  # acceleration of B1 (m/s^2)
        t28 = -ydd
        aB1_y = alphadd*t2 - t27*t3 - t27*t4 - t28  # acceleration of B1 (m/s^2)
        # Eq. 29
        t29 = 1.0/(cb1*cb1)
        bdd1 = bd1*t13*t29*t6 + t15*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t12*yd - t14*t29) - bd1*xd - t22*xdd - t28  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t30 = 1.0/(cb2*cb2)
        bdd2 = bd2*t17*t30*t9 + t19*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t16*yd - t18*t30) - bd2*xd - t23*xdd - t28  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t31 = cphi1*t11
        t32 = sphi1*t11
        t33 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t31 + aB1_y*t32 - phid1*t11*t20 + phid1*t31*(vB1_y - vE1_y) - t32*t33 - ld1*t21/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t33  # acceleration of E_1 (m/s^2)
        # Eqs. 32-33
        t34 = g + qdd1
        F_slider1_y = -m11*t34  # inertial force on slider1 (N)
        t35 = g + qdd2
        F_slider2_y = -m12*t35  # inertial force on slider2 (N)
        # Eqs. 34-35
        t36 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t8 + bdd1*t36 + t34)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t34*t36  # inertial moment on link1 about its pivot (N m)
        t37 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t10 + bdd2*t37 + t35)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t35*t37  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t38 = aE1_y + g
        t39 = (0.5)*l11
        t40 = (phid1*phid1)
        t41 = cphi1*t40
        t42 = phidd1*sphi1
        t43 = t39*t41 + t39*t42
        F_upper1_y = -m31*(t38 + t43)  # inertial force on upper1 (N)
        t44 = sphi1*t39
        M_upper1 = -I31*phidd1 - m31*t38*t44  # inertial moment on upper1 about its pivot (N m)
        # Eqs. 38-39
        t45 = (0.5)*l12
        t46 = sphi1*t45
        t47 = cphi1*t45
        t48 = aB1_x - phidd1*t47 + t40*t46
        F_lower1_x = -m41*t48  # inertial force on lower1 (N)
        t49 = t41*t45
        t50 = t42*t45
        t51 = aB1_y + g
        F_lower1_y = -m41*(-t49 - t50 + t51)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB1_x*t47 - t46*t51)  # inertial moment on lower1 about its pivot (N m)
        # Eqs. 40-41
        t52 = (0.5)*l0
        t53 = sa*t52
        t54 = ca*t52
        F_platform_x = -mN*(-alphadd*t54 + t27*t53 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t53 + g - t27*t54 - t28)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t53*(g + ydd) - t54*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t55 = t11*(cphi1 + sphi1*t24)
        Q_x = F_link1_y*sb1*t12 + F_link2_y*sb2*t16 - F_lower1_x - F_platform_x + F_slider1_y*sb1*t12 + F_slider2_y*sb2*t16 + F_upper1_y*t24 - M_link1*t15 - M_link2*t19 - M_lower1*t55 - M_upper1*t55  # generalized force on x (N)
        t56 = -t26*t32
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t25 - M_lower1*t56 - M_upper1*t56  # generalized force on y (N)
        t57 = t11*(-cphi1*t5 + sphi1*t2)
        Q_alpha = F_lower1_x*t5 - F_lower1_y*t2 - M_lower1*t57 - M_platform - M_upper1*t57  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t58 = J_q1_x*w1
        t59 = J_q2_x*w2
        t60 = J_l1_x*w3
        N01 = J_l1_y*t60 + t58 + t59  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t60  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t61 = J_l1_a*w3
        N12 = J_l1_y*t61  # J_a^T J_a, entry (1, 2)
        N22 = (J_l1_a*J_l1_a)*w3  # J_a^T J_a, entry (2, 2)
        t62 = (N12*N12)
        t63 = N11*N22 - t62
        t64 = -N01*N22 + N02*N12
        t65 = N01*N12 - N02*N11
        detN = N00*t63 + N01*t64 + N02*t65  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t63  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t64  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t65  # (J_a^T J_a)^-1, entry (0, 2)
        t66 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t66)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t67 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t67)  # (J_a^T J_a)^-1, entry (2, 2)
        t68 = -Fx + Q_x
        t69 = -Fy + Q_y
        t70 = -Mz + Q_alpha
        lam0 = Ninv00*t68 + Ninv01*t69 + Ninv02*t70  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t68 + Ninv11*t69 + Ninv12*t70  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t68 + Ninv12*t69 + Ninv22*t70  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t62 + 2.0*t66 + 2.0*t67)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 46
        a_upper1_x = cphi1*phidd1*t39 - t40*t44  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = aE1_y + t43  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        a_lower1_x = t48  # acceleration of the centre of lower part 1 (m/s^2)
        a_lower1_y = aB1_y - t49 - t50  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        t71 = 1.0/(E0*SA)
        u1 = t71*((0.5)*fs_lower1*l12 - fs_upper1*t39 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        uJ1 = (-fs_lower1 - fs_upper1)/k  # deformation of joint 1 (m)
        # Eq. 49
        t72 = 1.0/J_l1_a
        d_alpha = t72*(u1 + uJ1)  # angular deformation of the platform (rad)
        # payload
        tau1_fx = -Ninv00*t58 - Ninv01*w1  # d tau_q1 / d Fx, force at A (N/N)
        tau2_fx = -Ninv00*t59 - Ninv01*w2  # d tau_q2 / d Fx, force at A (N/N)
        tau3_fx = -J_l1_y*Ninv01*w3 - Ninv00*t60 - Ninv02*t61  # d tau_l1 / d Fx, force at A (N/N)
        d_alpha_fx = -l1*t71*t72*tau3_fx  # d d_alpha / d Fx, force at A (rad/N)
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_cb[0, i] = cb1
        out_cb[1, i] = cb2
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau_fx[0, i] = tau1_fx
        out_tau_fx[1, i] = tau2_fx
        out_tau_fx[2, i] = tau3_fx
        out_d_alpha[0, i] = d_alpha
        out_d_alpha_fx[0, i] = d_alpha_fx
        out_cond[0, i] = cond_N
