"""Workspace maps and design sweeps: the full chain with the payload sensitivities.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49, the minimum-norm force distribution and its exact slopes with respect to a horizontal force at A.

Template: derive/codegen/backends/numba/kernel_module.py
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'l11', 'l21', 'l31', 'l12', 'l22', 'l32', 'I21', 'I22', 'I31', 'I32', 'I33', 'I41', 'I42', 'I43', 'IN', 'm11', 'm12', 'm21', 'm22', 'm31', 'm32', 'm33', 'm41', 'm42', 'm43', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link')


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

    Operations per sample of the emitted expressions: 244 additions, 442 multiplications, 16 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_q : (5, N) float64, written: joint coordinates q1, q2, l1, l2, l3 (m)
    out_cb : (2, N) float64, written: cos(beta_1), cos(beta_2)
    out_tau : (5, N) float64, written: tau1..tau5 (N), 0 for inactive actuators
    out_tau_fx : (5, N) float64, written: d tau_j / d Fx for a force Fx at A (N/N)
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
    out_d_alpha_fx : (1, N) float64, written: d d_alpha / d Fx for a force Fx at A (rad/N)
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    l11 = theta[6]
    l21 = theta[7]
    l31 = theta[8]
    l12 = theta[9]
    l22 = theta[10]
    l32 = theta[11]
    I21 = theta[12]
    I22 = theta[13]
    I31 = theta[14]
    I32 = theta[15]
    I33 = theta[16]
    I41 = theta[17]
    I42 = theta[18]
    I43 = theta[19]
    IN = theta[20]
    m11 = theta[21]
    m12 = theta[22]
    m21 = theta[23]
    m22 = theta[24]
    m31 = theta[25]
    m32 = theta[26]
    m33 = theta[27]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    mN = theta[31]
    E0 = theta[32]
    SA = theta[33]
    k = theta[34]
    g = theta[35]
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
        xdd = pdd[0, i]
        ydd = pdd[1, i]
        alphadd = pdd[2, i]
        Fx = fext[0, i]
        Fy = fext[1, i]
        Mz = fext[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = -x
        t1 = l0*sa
        B_x = -t0 - t1  # position of B (m)
        t2 = ca*l0
        B_y = t2 + y  # position of B (m)
        # Eq. 2
        t3 = 1.0/L1
        t4 = (0.5)*d
        sb1 = t3*(t4 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t5 = L1*cb1
        q1 = t5 + y  # slider 1 position (m)
        # Eq. 2
        t6 = 1.0/L2
        sb2 = t6*(-t0 - t4)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t7 = L2*cb2
        q2 = t7 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t4  # E_1 - B (m)
        t8 = -B_y + h
        BE1_y = q1 + t8  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B_x + t4  # E_2 - B (m)
        BE2_y = q2 + t8  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t11 = 1.0/l3
        sphi3 = -BE3_x*t11  # sin(phi_3)
        cphi3 = BE3_y*t11  # cos(phi_3)
        # Eq. 9
        vB_x = -alphad*t2 + xd  # velocity of B (m/s)
        vB_y = -alphad*t1 + yd  # velocity of B (m/s)
        # Eq. 10
        t12 = 1.0/cb1
        t13 = sb1*xd
        t14 = cb1*yd - t13
        qd1 = t12*t14  # slider 1 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd1 = t15*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t16 = 1.0/cb2
        t17 = sb2*xd
        t18 = cb2*yd - t17
        qd2 = t16*t18  # slider 2 rate (m/s)
        # Eq. 11
        t19 = t16*t6
        bd2 = t19*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t20 = sphi1*vB_x
        ld1 = cphi1*qd1 - cphi1*vB_y + t20  # strut 1 stretch rate (m/s)
        # Eq. 13
        t21 = cphi1*vB_x - qd1*sphi1 + sphi1*vB_y
        phid1 = t21*t9  # d phi_1/dt (rad/s)
        # Eq. 12
        t22 = sphi2*vB_x
        ld2 = cphi2*qd2 - cphi2*vB_y + t22  # strut 2 stretch rate (m/s)
        # Eq. 13
        t23 = cphi2*vB_x - qd2*sphi2 + sphi2*vB_y
        phid2 = t10*t23  # d phi_2/dt (rad/s)
        # Eq. 12
        t24 = cphi3*vB_y
        ld3 = sphi3*vB_x - t24  # strut 3 stretch rate (m/s)
        # Eq. 13
        t25 = cphi3*vB_x + sphi3*vB_y
        phid3 = t11*t25  # d phi_3/dt (rad/s)
        # Eq. 15
        t26 = sb1*t12
        J_q1_x = -t26  # dq1/dx (m/m)
        t27 = sb2*t16
        J_q2_x = -t27  # dq2/dx (m/m)
        J_l1_x = -cphi1*t26 + sphi1  # dl1/dx (m/m)
        J_l1_a = l0*(-ca*sphi1 + cphi1*sa)  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t27 + sphi2  # dl2/dx (m/m)
        J_l2_a = l0*(-ca*sphi2 + cphi2*sa)  # dl2/dalpha (m/rad)
        J_l3_y = -cphi3  # dl3/dy (m/m)
        J_l3_a = l0*(-ca*sphi3 + cphi3*sa)  # dl3/dalpha (m/rad)
        # Eq. 26
        t28 = (alphad*alphad)
        t29 = t1*t28
        t30 = alphadd*t2
        aB_x = t29 - t30 + xdd  # acceleration of B (m/s^2)
        t31 = -ydd
        t32 = alphadd*t1
        t33 = t2*t28
        aB_y = -t31 - t32 - t33  # acceleration of B (m/s^2)
        # Eq. 29
        t34 = 1.0/(cb1*cb1)
        bdd1 = bd1*t13*t3*t34 + t15*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t12*yd - t14*t34) - bd1*xd - t26*xdd - t31  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t35 = 1.0/(cb2*cb2)
        bdd2 = bd2*t17*t35*t6 + t19*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t16*yd - t18*t35) - bd2*xd - t27*xdd - t31  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t36 = cphi1*t9
        t37 = sphi1*t9
        t38 = -vB_y
        phidd1 = aB_x*t36 + aB_y*t37 - phid1*t20*t9 + phid1*t36*(-qd1 - t38) - qdd1*t37 - ld1*t21/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t39 = cphi2*t10
        t40 = sphi2*t10
        phidd2 = aB_x*t39 + aB_y*t40 - phid2*t10*t22 + phid2*t39*(-qd2 - t38) - qdd2*t40 - ld2*t23/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t41 = cphi3*t11
        t42 = sphi3*t11
        t43 = phid3*t11
        phidd3 = aB_x*t41 + aB_y*t42 - sphi3*t43*vB_x + t24*t43 - ld3*t25/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eqs. 32-33
        t44 = g + qdd1
        F_slider1_y = -m11*t44  # inertial force on slider1 (N)
        t45 = g + qdd2
        F_slider2_y = -m12*t45  # inertial force on slider2 (N)
        # Eqs. 34-35
        t46 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t5 + bdd1*t46 + t44)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t44*t46  # inertial moment on link1 about its pivot (N m)
        t47 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t7 + bdd2*t47 + t45)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t45*t47  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t48 = (0.5)*l11
        t49 = (phid1*phid1)
        t50 = cphi1*t49
        t51 = phidd1*sphi1
        t52 = t48*t50 + t48*t51
        F_upper1_y = -m31*(t44 + t52)  # inertial force on upper1 (N)
        t53 = sphi1*t48
        M_upper1 = -I31*phidd1 - m31*t44*t53  # inertial moment on upper1 about its pivot (N m)
        t54 = (0.5)*l21
        t55 = (phid2*phid2)
        t56 = cphi2*t55
        t57 = phidd2*sphi2
        t58 = t54*t56 + t54*t57
        F_upper2_y = -m32*(t45 + t58)  # inertial force on upper2 (N)
        t59 = sphi2*t54
        M_upper2 = -I32*phidd2 - m32*t45*t59  # inertial moment on upper2 about its pivot (N m)
        t60 = (0.5)*l31
        t61 = sphi3*t60
        M_upper3 = -I33*phidd3 - g*m33*t61  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t62 = (0.5)*l12
        t63 = sphi1*t62
        t64 = cphi1*t62
        t65 = aB_x - phidd1*t64 + t49*t63
        F_lower1_x = -m41*t65  # inertial force on lower1 (N)
        t66 = t50*t62
        t67 = t51*t62
        t68 = aB_y + g
        F_lower1_y = -m41*(-t66 - t67 + t68)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB_x*t64 - t63*t68)  # inertial moment on lower1 about its pivot (N m)
        t69 = (0.5)*l22
        t70 = sphi2*t69
        t71 = cphi2*t69
        t72 = aB_x - phidd2*t71 + t55*t70
        F_lower2_x = -m42*t72  # inertial force on lower2 (N)
        t73 = t56*t69
        t74 = t57*t69
        F_lower2_y = -m42*(t68 - t73 - t74)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB_x*t71 - t68*t70)  # inertial moment on lower2 about its pivot (N m)
        t75 = (phid3*phid3)
        t76 = (0.5)*l32
        t77 = t75*t76
        t78 = phidd3*t76
        t79 = aB_x - cphi3*t78 + sphi3*t77
        F_lower3_x = -m43*t79  # inertial force on lower3 (N)
        t80 = cphi3*t77
        t81 = sphi3*t78
        F_lower3_y = -m43*(t68 - t80 - t81)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB_x*cphi3*t76 - sphi3*t68*t76)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        F_platform_x = -mN*((0.5)*t29 - 0.5*t30 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(g - t31 - 0.5*t32 - 0.5*t33)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-0.5*t1*(g + ydd) - 0.5*t2*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t82 = t9*(cphi1 + sphi1*t26)
        t83 = t10*(cphi2 + sphi2*t27)
        Q_x = F_link1_y*sb1*t12 + F_link2_y*sb2*t16 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t12 + F_slider2_y*sb2*t16 + F_upper1_y*sb1*t12 + F_upper2_y*sb2*t16 - M_link1*t15 - M_link2*t19 - M_lower1*t82 - M_lower2*t83 - M_lower3*t41 - M_upper1*t82 - M_upper2*t83 - M_upper3*t41  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y - F_upper2_y - M_lower3*t42 - M_upper3*t42  # generalized force on y (N)
        t84 = l0*t9*(ca*cphi1 + sa*sphi1)
        t85 = l0*t10*(ca*cphi2 + sa*sphi2)
        t86 = l0*t11*(ca*cphi3 + sa*sphi3)
        Q_alpha = F_lower1_x*t2 + F_lower1_y*t1 + F_lower2_x*t2 + F_lower2_y*t1 + F_lower3_x*t2 + F_lower3_y*t1 + M_lower1*t84 + M_lower2*t85 + M_lower3*t86 - M_platform + M_upper1*t84 + M_upper2*t85 + M_upper3*t86  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2 + (sphi3*sphi3)*w5  # J_a^T J_a, entry (0, 0)
        t87 = J_q1_x*w1
        t88 = J_q2_x*w2
        t89 = sphi3*w5
        N01 = J_l3_y*t89 + t87 + t88  # J_a^T J_a, entry (0, 1)
        t90 = J_l1_a*w3
        t91 = J_l2_a*w4
        N02 = J_l1_x*t90 + J_l2_x*t91 + J_l3_a*t89  # J_a^T J_a, entry (0, 2)
        N11 = (J_l3_y*J_l3_y)*w5 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t92 = J_l3_a*w5
        N12 = J_l3_y*t92  # J_a^T J_a, entry (1, 2)
        t93 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5
        N22 = t93  # J_a^T J_a, entry (2, 2)
        t94 = (N12*N12)
        t95 = N11*N22 - t94
        t96 = -N01*N22 + N02*N12
        t97 = N01*N12 - N02*N11
        detN = N00*t95 + N01*t96 + N02*t97  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t95  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t96  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t97  # (J_a^T J_a)^-1, entry (0, 2)
        t98 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t98)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t99 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t99)  # (J_a^T J_a)^-1, entry (2, 2)
        t100 = -Fx + Q_x
        t101 = -Fy + Q_y
        t102 = -Mz + Q_alpha
        lam0 = Ninv00*t100 + Ninv01*t101 + Ninv02*t102  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t100 + Ninv11*t101 + Ninv12*t102  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t100 + Ninv12*t101 + Ninv22*t102  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_y*lam1 + lam0*sphi3)  # force of actuator l3 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t94 + 2.0*t98 + 2.0*t99)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 46
        a_upper1_x = cphi1*phidd1*t48 - t49*t53  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = qdd1 + t52  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        a_lower1_x = t65  # acceleration of the centre of lower part 1 (m/s^2)
        t103 = -aB_y
        a_lower1_y = -t103 - t66 - t67  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        t104 = 1.0/(E0*SA)
        u1 = t104*((0.5)*fs_lower1*l12 - fs_upper1*t48 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t105 = 1.0/k
        uJ1 = t105*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        a_upper2_x = cphi2*phidd2*t54 - t55*t59  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = qdd2 + t58  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        a_lower2_x = t72  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = -t103 - t73 - t74  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        u2 = t104*((0.5)*fs_lower2*l22 - fs_upper2*t54 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t105*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        t106 = cphi3*t60
        a_upper3_x = phidd3*t106 - t61*t75  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = phidd3*t61 + t106*t75  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        a_lower3_x = t79  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = -t103 - t80 - t81  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        u3 = t104*((0.5)*fs_lower3*l32 - fs_upper3*t60 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t105*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 49
        t107 = 1.0/t93
        d_alpha = t107*(t90*(u1 + uJ1) + t91*(u2 + uJ2) + t92*(u3 + uJ3))  # angular deformation of the platform (rad)
        # payload
        tau1_fx = -Ninv00*t87 - Ninv01*w1  # d tau_q1 / d Fx, force at A (N/N)
        tau2_fx = -Ninv00*t88 - Ninv01*w2  # d tau_q2 / d Fx, force at A (N/N)
        tau3_fx = -J_l1_x*Ninv00*w3 - Ninv02*t90  # d tau_l1 / d Fx, force at A (N/N)
        tau4_fx = -J_l2_x*Ninv00*w4 - Ninv02*t91  # d tau_l2 / d Fx, force at A (N/N)
        tau5_fx = -J_l3_y*Ninv01*w5 - Ninv00*t89 - Ninv02*t92  # d tau_l3 / d Fx, force at A (N/N)
        t108 = t104*t107
        d_alpha_fx = -l1*t108*t90*tau3_fx - l2*t108*t91*tau4_fx - l3*t108*t92*tau5_fx  # d d_alpha / d Fx, force at A (rad/N)
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_q[3, i] = l2
        out_q[4, i] = l3
        out_cb[0, i] = cb1
        out_cb[1, i] = cb2
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau[4, i] = tau5
        out_tau_fx[0, i] = tau1_fx
        out_tau_fx[1, i] = tau2_fx
        out_tau_fx[2, i] = tau3_fx
        out_tau_fx[3, i] = tau4_fx
        out_tau_fx[4, i] = tau5_fx
        out_d_alpha[0, i] = d_alpha
        out_d_alpha_fx[0, i] = d_alpha_fx
        out_cond[0, i] = cond_N
