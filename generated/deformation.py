"""Flexible deformation of the struts and joints.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 44-49 (with Eqs. 1-31).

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
def deformation(p, pd, pdd, tau, theta, w, out_u, out_u_joint, out_U, out_d_alpha):
    """Strut deformations u_i (m, Eq. 45), joint deformations u^J_i (m, Eq. 48), compatibility U_i (m/rad, Eq. 44) and the least-squares angular deformation d_alpha (rad, Eq. 49) over the active struts, for given actuator forces tau.

    Operations per sample of the emitted expressions: 110 additions, 206 multiplications, 15 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    tau : (5, N) float64, rows (tau1, tau2, tau3, tau4, tau5)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_u : (3, N) float64, written: u1..u3 (m)
    out_u_joint : (3, N) float64, written: uJ1..uJ3 (m)
    out_U : (3, N) float64, written: U1..U3 (m/rad)
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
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
    m31 = theta[25]
    m32 = theta[26]
    m33 = theta[27]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    E0 = theta[32]
    SA = theta[33]
    k = theta[34]
    g = theta[35]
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
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        t5 = 1.0/L2
        sb2 = t5*(-t0 - t4)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t4  # E_1 - B (m)
        t6 = -B_y + h
        BE1_y = q1 + t6  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t7 = 1.0/l1
        sphi1 = -BE1_x*t7  # sin(phi_1)
        cphi1 = BE1_y*t7  # cos(phi_1)
        BE2_x = -B_x + t4  # E_2 - B (m)
        BE2_y = q2 + t6  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t8 = 1.0/l2
        sphi2 = -BE2_x*t8  # sin(phi_2)
        cphi2 = BE2_y*t8  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t9 = 1.0/l3
        sphi3 = -BE3_x*t9  # sin(phi_3)
        cphi3 = BE3_y*t9  # cos(phi_3)
        # Eq. 9
        vB_x = -alphad*t2 + xd  # velocity of B (m/s)
        vB_y = -alphad*t1 + yd  # velocity of B (m/s)
        # Eq. 10
        t10 = 1.0/cb1
        t11 = cb1*yd - sb1*xd
        qd1 = t10*t11  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t10*t3*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t12 = 1.0/cb2
        t13 = cb2*yd - sb2*xd
        qd2 = t12*t13  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t12*t5*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t14 = sphi1*vB_x
        ld1 = cphi1*qd1 - cphi1*vB_y + t14  # strut 1 stretch rate (m/s)
        # Eq. 13
        t15 = cphi1*vB_x - qd1*sphi1 + sphi1*vB_y
        phid1 = t15*t7  # d phi_1/dt (rad/s)
        # Eq. 12
        t16 = sphi2*vB_x
        ld2 = cphi2*qd2 - cphi2*vB_y + t16  # strut 2 stretch rate (m/s)
        # Eq. 13
        t17 = cphi2*vB_x - qd2*sphi2 + sphi2*vB_y
        phid2 = t17*t8  # d phi_2/dt (rad/s)
        # Eq. 12
        t18 = cphi3*vB_y
        ld3 = sphi3*vB_x - t18  # strut 3 stretch rate (m/s)
        # Eq. 13
        t19 = cphi3*vB_x + sphi3*vB_y
        phid3 = t19*t9  # d phi_3/dt (rad/s)
        # Eq. 15
        J_l1_a = l0*(-ca*sphi1 + cphi1*sa)  # dl1/dalpha (m/rad)
        J_l2_a = l0*(-ca*sphi2 + cphi2*sa)  # dl2/dalpha (m/rad)
        J_l3_a = l0*(-ca*sphi3 + cphi3*sa)  # dl3/dalpha (m/rad)
        # Eq. 26
        t20 = (alphad*alphad)
        aB_x = -alphadd*t2 + t1*t20 + xdd  # acceleration of B (m/s^2)
        t21 = -ydd
        aB_y = -alphadd*t1 - t2*t20 - t21  # acceleration of B (m/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t10*yd - t11/(cb1*cb1)) - bd1*xd - sb1*t10*xdd - t21  # slider 1 acceleration (m/s^2)
        qdd2 = -bd2*sb2*(t12*yd - t13/(cb2*cb2)) - bd2*xd - sb2*t12*xdd - t21  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t22 = cphi1*t7
        t23 = sphi1*t7
        t24 = -vB_y
        phidd1 = aB_x*t22 + aB_y*t23 - phid1*t14*t7 + phid1*t22*(-qd1 - t24) - qdd1*t23 - ld1*t15/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t25 = cphi2*t8
        t26 = sphi2*t8
        phidd2 = aB_x*t25 + aB_y*t26 - phid2*t16*t8 + phid2*t25*(-qd2 - t24) - qdd2*t26 - ld2*t17/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t27 = phid3*t9
        phidd3 = aB_x*cphi3*t9 + aB_y*sphi3*t9 - sphi3*t27*vB_x + t18*t27 - ld3*t19/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eq. 46
        t28 = (0.5)*l11
        t29 = cphi1*t28
        t30 = (phid1*phid1)
        t31 = sphi1*t28
        a_upper1_x = phidd1*t29 - t30*t31  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = phidd1*t31 + qdd1 + t29*t30  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        t32 = (0.5)*l12
        t33 = t30*t32
        t34 = phidd1*t32
        a_lower1_x = aB_x - cphi1*t34 + sphi1*t33  # acceleration of the centre of lower part 1 (m/s^2)
        t35 = -aB_y
        a_lower1_y = -cphi1*t33 - sphi1*t34 - t35  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        t36 = 1.0/(E0*SA)
        u1 = t36*((0.5)*fs_lower1*l12 - fs_upper1*t28 - l1*tau3)  # axial deformation of strut 1 (m)
        # Eq. 48
        t37 = 1.0/k
        uJ1 = t37*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        t38 = (0.5)*l21
        t39 = cphi2*t38
        t40 = (phid2*phid2)
        t41 = sphi2*t38
        a_upper2_x = phidd2*t39 - t40*t41  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = phidd2*t41 + qdd2 + t39*t40  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        t42 = (0.5)*l22
        t43 = t40*t42
        t44 = phidd2*t42
        a_lower2_x = aB_x - cphi2*t44 + sphi2*t43  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = -cphi2*t43 - sphi2*t44 - t35  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        u2 = t36*((0.5)*fs_lower2*l22 - fs_upper2*t38 - l2*tau4)  # axial deformation of strut 2 (m)
        # Eq. 48
        uJ2 = t37*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        t45 = (0.5)*l31
        t46 = cphi3*t45
        t47 = (phid3*phid3)
        t48 = sphi3*t45
        a_upper3_x = phidd3*t46 - t47*t48  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = phidd3*t48 + t46*t47  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        t49 = (0.5)*l32
        t50 = t47*t49
        t51 = phidd3*t49
        a_lower3_x = aB_x - cphi3*t51 + sphi3*t50  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = -cphi3*t50 - sphi3*t51 - t35  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        u3 = t36*((0.5)*fs_lower3*l32 - fs_upper3*t45 - l3*tau5)  # axial deformation of strut 3 (m)
        # Eq. 48
        uJ3 = t37*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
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
