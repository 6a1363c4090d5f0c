"""Flexible deformation of the struts and joints.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 44-49 (with Eqs. 1-31).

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
def deformation(p, pd, pdd, tau, theta, w, out_u, out_u_joint, out_U, out_d_alpha):
    """Strut deformations u_i (m, Eq. 45), joint deformations u^J_i (m, Eq. 48), compatibility U_i (m/rad, Eq. 44) and the least-squares angular deformation d_alpha (rad, Eq. 49) over the active struts, for given actuator forces tau.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    tau : (5, N) float64, rows (tau1, tau2, tau3, tau4, tau5)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_u : (3, N) float64, written: u1..u3 (m)
    out_u_joint : (3, N) float64, written: uJ1..uJ3 (m)
    out_U : (3, N) float64, written: U1..U3 (m/rad)
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
    """
    L1 = theta[1]
    L2 = theta[2]
    d = theta[5]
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
        tau3 = tau[2, i]
        tau4 = tau[3, i]
        tau5 = tau[4, i]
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
        # Eq. 2
        t18 = 1.0/L1
        t19 = (0.5)*d
        sb1 = t18*(t19 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t20 = 1.0/L2
        sb2 = t20*(-t19 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t19 + on12*t19  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t19 + on22*t19  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t19 + on32*t19  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t21 = 1.0/l1
        sphi1 = -BE1_x*t21  # sin(phi_1)
        cphi1 = BE1_y*t21  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t22 = 1.0/l2
        sphi2 = -BE2_x*t22  # sin(phi_2)
        cphi2 = BE2_y*t22  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t23 = 1.0/l3
        sphi3 = -BE3_x*t23  # sin(phi_3)
        cphi3 = BE3_y*t23  # cos(phi_3)
        # Eq. 9
        t24 = -xd
        vB1_x = -alphad*t3 - alphad*t4 - t24  # velocity of B1 (m/s)
        vB1_y = alphad*t0 - alphad*t1 + yd  # velocity of B1 (m/s)
        vB2_x = -alphad*t10 - alphad*t9 - t24  # velocity of B2 (m/s)
        vB2_y = alphad*t6 - alphad*t7 + yd  # velocity of B2 (m/s)
        vB3_x = -alphad*t15 - alphad*t16 - t24  # velocity of B3 (m/s)
        vB3_y = alphad*t12 - alphad*t13 + yd  # velocity of B3 (m/s)
        # Eq. 10
        t25 = 1.0/cb1
        t26 = cb1*yd - sb1*xd
        qd1 = t25*t26  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t18*t25*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t27 = 1.0/cb2
        t28 = cb2*yd - sb2*xd
        qd2 = t27*t28  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t20*t27*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        vE2_y = on21*qd1 + on22*qd2  # rate of E_2 (m/s)
        vE3_y = on31*qd1 + on32*qd2  # rate of E_3 (m/s)
        # Eq. 12
        t29 = sphi1*vB1_x
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + t29  # strut 1 stretch rate (m/s)
        # Eq. 13
        t30 = cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y
        phid1 = t21*t30  # d phi_1/dt (rad/s)
        # Eq. 12
        t31 = sphi2*vB2_x
        ld2 = -cphi2*vB2_y + cphi2*vE2_y + t31  # strut 2 stretch rate (m/s)
        # Eq. 13
        t32 = cphi2*vB2_x + sphi2*vB2_y - sphi2*vE2_y
        phid2 = t22*t32  # d phi_2/dt (rad/s)
        # Eq. 12
        t33 = sphi3*vB3_x
        ld3 = -cphi3*vB3_y + cphi3*vE3_y + t33  # strut 3 stretch rate (m/s)
        # Eq. 13
        t34 = cphi3*vB3_x + sphi3*vB3_y - sphi3*vE3_y
        phid3 = t23*t34  # d phi_3/dt (rad/s)
        # Eq. 15
        J_l1_a = -cphi1*t2 - sphi1*t5  # dl1/dalpha (m/rad)
        J_l2_a = -cphi2*t8 - sphi2*t11  # dl2/dalpha (m/rad)
        J_l3_a = -cphi3*t14 - sphi3*t17  # dl3/dalpha (m/rad)
        # Eq. 26
        t35 = (alphad*alphad)
        aB1_x = -alphadd*t5 - t0*t35 + t1*t35 + xdd  # acceleration of B1 (m/s^2)
        t36 = -ydd
        aB1_y = alphadd*t2 - t3*t35 - t35*t4 - t36  # acceleration of B1 (m/s^2)
        aB2_x = -alphadd*t11 - t35*t6 + t35*t7 + xdd  # acceleration of B2 (m/s^2)
        aB2_y = alphadd*t8 - t10*t35 - t35*t9 - t36  # acceleration of B2 (m/s^2)
        aB3_x = -alphadd*t17 - t12*t35 + t13*t35 + xdd  # acceleration of B3 (m/s^2)
        aB3_y = alphadd*t14 - t15*t35 - t16*t35 - t36  # acceleration of B3 (m/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t25*yd - t26/(cb1*cb1)) - bd1*xd - sb1*t25*xdd - t36  # slider 1 acceleration (m/s^2)
        qdd2 = -bd2*sb2*(t27*yd - t28/(cb2*cb2)) - bd2*xd - sb2*t27*xdd - t36  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t37 = cphi1*t21
        t38 = sphi1*t21
        t39 = on11*qdd1 + on12*qdd2
        phidd1 = aB1_x*t37 + aB1_y*t38 - phid1*t21*t29 + phid1*t37*(vB1_y - vE1_y) - t38*t39 - ld1*t30/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t40 = cphi2*t22
        t41 = sphi2*t22
        t42 = on21*qdd1 + on22*qdd2
        phidd2 = aB2_x*t40 + aB2_y*t41 - phid2*t22*t31 + phid2*t40*(vB2_y - vE2_y) - t41*t42 - ld2*t32/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t43 = cphi3*t23
        t44 = sphi3*t23
        t45 = on31*qdd1 + on32*qdd2
        phidd3 = aB3_x*t43 + aB3_y*t44 - phid3*t23*t33 + phid3*t43*(vB3_y - vE3_y) - t44*t45 - ld3*t34/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eq. 31
        aE1_y = t39  # acceleration of E_1 (m/s^2)
        aE2_y = t42  # acceleration of E_2 (m/s^2)
        aE3_y = t45  # acceleration of E_3 (m/s^2)
        # Eq. 46
        t46 = (0.5)*l11
        t47 = cphi1*t46
        t48 = (phid1*phid1)
        t49 = sphi1*t46
        a_upper1_x = phidd1*t47 - t48*t49  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = aE1_y + phidd1*t49 + t47*t48  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        t50 = (0.5)*l12
        t51 = t48*t50
        t52 = phidd1*t50
        a_lower1_x = aB1_x - cphi1*t52 + sphi1*t51  # acceleration of the centre of lower part 1 (m/s^2)
        a_lower1_y = aB1_y - cphi1*t51 - sphi1*t52  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        t53 = 1.0/(E0*SA)
        u1 = t53*((0.5)*fs_lower1*l12 - fs_upper1*t46 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t54 = 1.0/k
        uJ1 = t54*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        t55 = (0.5)*l21
        t56 = cphi2*t55
        t57 = (phid2*phid2)
        t58 = sphi2*t55
        a_upper2_x = phidd2*t56 - t57*t58  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = aE2_y + phidd2*t58 + t56*t57  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        t59 = (0.5)*l22
        t60 = t57*t59
        t61 = phidd2*t59
        a_lower2_x = aB2_x - cphi2*t61 + sphi2*t60  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = aB2_y - cphi2*t60 - sphi2*t61  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        u2 = t53*((0.5)*fs_lower2*l22 - fs_upper2*t55 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t54*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        t62 = (0.5)*l31
        t63 = cphi3*t62
        t64 = (phid3*phid3)
        t65 = sphi3*t62
        a_upper3_x = phidd3*t63 - t64*t65  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = aE3_y + phidd3*t65 + t63*t64  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        t66 = (0.5)*l32
        t67 = t64*t66
        t68 = phidd3*t66
        a_lower3_x = aB3_x - cphi3*t68 + sphi3*t67  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = aB3_y - cphi3*t67 - sphi3*t68  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        u3 = t53*((0.5)*fs_lower3*l32 - fs_upper3*t62 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t54*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # Eq. 49
        d_alpha = (J_l1_a*w3*(u1 + uJ1) + J_l2_a*w4*(u2 + uJ2) + J_l3_a*w5*(u3 + uJ3))/((J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5)  # angular deformation of the platform (rad)
        # outputs
        out_u[0, i] = u1
        out_u[1, i] = u2
        out_u[2, i] = u3
        out_u_joint[0, i] = uJ1
        out_u_joint[1, i] = uJ2
        out_u_joint[2, i] = uJ3
        out_U[0, i] = J_l1_a
        out_U[1, i] = J_l2_a
        out_U[2, i] = J_l3_a
        out_d_alpha[0, i] = d_alpha
