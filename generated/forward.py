"""Forward dynamics: the platform accelerations that given actuator forces produce.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-43 and 50, solved for pddot.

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
def forward_dynamics(p, pd, tau, fext, theta, w, out_pdd, out_cond_M):
    """Platform acceleration pddot (m/s^2, m/s^2, rad/s^2) from the actuator forces tau (N; inactive ones do not act) and the external wrench at A: pddot = M^-1 (J^T W tau + Q_ext - C - G), with M, C + G the inverse dynamics' own (Eqs. 1-43, 50); plus the Frobenius condition number of M.

    Operations per sample of the emitted expressions: 320 additions, 527 multiplications, 13 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    tau : (5, N) float64, rows (tau1, tau2, tau3, tau4, tau5)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_pdd : (3, N) float64, written: pddot = (xdd, ydd, alphadd)
    out_cond_M : (1, N) float64, written: condF(M) >= cond2(M)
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
        # Eq. 29
        t12 = 1.0/cb1
        t13 = t12*t3
        bdd1_m0 = t13  # d2 beta_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t14 = sb1*t12
        t15 = -t14
        qdd1_m0 = t15  # slider 1 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 29
        t16 = 1.0/cb2
        t17 = t16*t6
        bdd2_m0 = t17  # d2 beta_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 27
        t18 = sb2*t16
        t19 = -t18
        qdd2_m0 = t19  # slider 2 acceleration (m/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        t20 = cphi1*t9
        t21 = sphi1*t9
        phidd1_m0 = -qdd1_m0*t21 + t20  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t22 = cphi2*t10
        t23 = sphi2*t10
        phidd2_m0 = -qdd2_m0*t23 + t22  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        t24 = cphi3*t11
        phidd3_m0 = t24  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m0 = -m11*qdd1_m0  # inertial force on slider1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        F_slider2_y_m0 = -m12*qdd2_m0  # inertial force on slider2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 34-35
        t25 = (0.5)*L1*sb1
        F_link1_y_m0 = -m21*(bdd1_m0*t25 + qdd1_m0)  # inertial force on link1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t26 = m21*t25
        M_link1_m0 = -I21*bdd1_m0 - qdd1_m0*t26  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t27 = (0.5)*L2*sb2
        F_link2_y_m0 = -m22*(bdd2_m0*t27 + qdd2_m0)  # inertial force on link2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t28 = m22*t27
        M_link2_m0 = -I22*bdd2_m0 - qdd2_m0*t28  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 36-37
        t29 = (0.5)*phidd1_m0
        t30 = l11*sphi1
        F_upper1_y_m0 = -m31*(qdd1_m0 + t29*t30)  # inertial force on upper1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t31 = (0.5)*t30
        t32 = m31*t31
        M_upper1_m0 = -I31*phidd1_m0 - qdd1_m0*t32  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t33 = (0.5)*phidd2_m0
        t34 = l21*sphi2
        F_upper2_y_m0 = -m32*(qdd2_m0 + t33*t34)  # inertial force on upper2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t35 = (0.5)*t34
        t36 = m32*t35
        M_upper2_m0 = -I32*phidd2_m0 - qdd2_m0*t36  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_upper3_m0 = -I33*phidd3_m0  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 38-39
        t37 = cphi1*l12
        F_lower1_x_m0 = -m41*(-t29*t37 + 1.0)  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t38 = l12*sphi1
        F_lower1_y_m0 = m41*t29*t38  # inertial force on lower1 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower1_m0 = -I41*phidd1_m0 + (0.5)*cphi1*l12*m41  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t39 = cphi2*l22
        F_lower2_x_m0 = -m42*(-t33*t39 + 1.0)  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t40 = l22*sphi2
        F_lower2_y_m0 = m42*t33*t40  # inertial force on lower2 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower2_m0 = -I42*phidd2_m0 + (0.5)*cphi2*l22*m42  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        t41 = (0.5)*l32
        t42 = cphi3*t41
        F_lower3_x_m0 = -m43*(-phidd3_m0*t42 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t43 = sphi3*t41
        F_lower3_y_m0 = m43*phidd3_m0*t43  # inertial force on lower3 (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        M_lower3_m0 = -I43*phidd3_m0 + (0.5)*cphi3*l32*m43  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eqs. 40-41
        t44 = -mN
        F_platform_x_m0 = t44  # inertial force on platform (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t45 = (0.5)*mN
        t46 = t2*t45
        M_platform_m0 = t46  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 43
        t47 = t9*(cphi1 + sphi1*t14)
        t48 = t10*(cphi2 + sphi2*t18)
        Q_x_m0 = F_link1_y_m0*sb1*t12 + F_link2_y_m0*sb2*t16 - F_lower1_x_m0 - F_lower2_x_m0 - F_lower3_x_m0 - F_platform_x_m0 + F_slider1_y_m0*sb1*t12 + F_slider2_y_m0*sb2*t16 + F_upper1_y_m0*sb1*t12 + F_upper2_y_m0*sb2*t16 - M_link1_m0*t13 - M_link2_m0*t17 - M_lower1_m0*t47 - M_lower2_m0*t48 - M_lower3_m0*t24 - M_upper1_m0*t47 - M_upper2_m0*t48 - M_upper3_m0*t24  # generalized force on x (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t49 = sphi3*t11
        Q_y_m0 = -F_link1_y_m0 - F_link2_y_m0 - F_lower1_y_m0 - F_lower2_y_m0 - F_lower3_y_m0 - F_slider1_y_m0 - F_slider2_y_m0 - F_upper1_y_m0 - F_upper2_y_m0 - M_lower3_m0*t49 - M_upper3_m0*t49  # generalized force on y (N), at pdot = 0, pddot = (1, 0, 0), g = 0
        t50 = l0*t9*(ca*cphi1 + sa*sphi1)
        t51 = l0*t10*(ca*cphi2 + sa*sphi2)
        t52 = l0*t11*(ca*cphi3 + sa*sphi3)
        Q_alpha_m0 = F_lower1_x_m0*t2 + F_lower1_y_m0*t1 + F_lower2_x_m0*t2 + F_lower2_y_m0*t1 + F_lower3_x_m0*t2 + F_lower3_y_m0*t1 + M_lower1_m0*t50 + M_lower2_m0*t51 + M_lower3_m0*t52 - M_platform_m0 + M_upper1_m0*t50 + M_upper2_m0*t51 + M_upper3_m0*t52  # generalized force on alpha (N m), at pdot = 0, pddot = (1, 0, 0), g = 0
        # Eq. 30
        phidd3_m1 = t49  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 32-33
        F_slider1_y_m1 = -m11  # inertial force on slider1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_slider2_y_m1 = -m12  # inertial force on slider2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 34-35
        F_link1_y_m1 = -m21  # inertial force on link1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link1_m1 = -t26  # inertial moment on link1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_link2_y_m1 = -m22  # inertial force on link2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_link2_m1 = -t28  # inertial moment on link2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 36-37
        F_upper1_y_m1 = -m31  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper1_m1 = -t32  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_upper2_y_m1 = -m32  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper2_m1 = -t36  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_upper3_m1 = -I33*phidd3_m1  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 38-39
        F_lower1_y_m1 = -m41  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower1_m1 = (0.5)*m41*t38  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower2_y_m1 = -m42  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower2_m1 = (0.5)*m42*t40  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_x_m1 = m43*phidd3_m1*t42  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        F_lower3_y_m1 = -m43*(-phidd3_m1*t43 + 1.0)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        M_lower3_m1 = -I43*phidd3_m1 + (0.5)*l32*m43*sphi3  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eqs. 40-41
        F_platform_y_m1 = t44  # inertial force on platform (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        t53 = t1*t45
        M_platform_m1 = t53  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 43
        Q_x_m1 = F_link1_y_m1*sb1*t12 + F_link2_y_m1*sb2*t16 - F_lower3_x_m1 + F_slider1_y_m1*sb1*t12 + F_slider2_y_m1*sb2*t16 + F_upper1_y_m1*sb1*t12 + F_upper2_y_m1*sb2*t16 - M_link1_m1*t13 - M_link2_m1*t17 - M_lower1_m1*t47 - M_lower2_m1*t48 - M_lower3_m1*t24 - M_upper1_m1*t47 - M_upper2_m1*t48 - M_upper3_m1*t24  # generalized force on x (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_y_m1 = -F_link1_y_m1 - F_link2_y_m1 - F_lower1_y_m1 - F_lower2_y_m1 - F_lower3_y_m1 - F_platform_y_m1 - F_slider1_y_m1 - F_slider2_y_m1 - F_upper1_y_m1 - F_upper2_y_m1 - M_lower3_m1*t49 - M_upper3_m1*t49  # generalized force on y (N), at pdot = 0, pddot = (0, 1, 0), g = 0
        Q_alpha_m1 = F_lower1_y_m1*t1 + F_lower2_y_m1*t1 + F_lower3_x_m1*t2 + F_lower3_y_m1*t1 + M_lower1_m1*t50 + M_lower2_m1*t51 + M_lower3_m1*t52 - M_platform_m1 + M_upper1_m1*t50 + M_upper2_m1*t51 + M_upper3_m1*t52  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 1, 0), g = 0
        # Eq. 26
        aB_x_m2 = -t2  # acceleration of B (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        aB_y_m2 = -t1  # acceleration of B (m/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 30
        phidd1_m2 = aB_x_m2*t20 + aB_y_m2*t21  # d2 phi_1/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd2_m2 = aB_x_m2*t22 + aB_y_m2*t23  # d2 phi_2/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        phidd3_m2 = aB_x_m2*t24 + aB_y_m2*t49  # d2 phi_3/dt2 (rad/s^2), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 36-37
        F_upper1_y_m2 = -phidd1_m2*t32  # inertial force on upper1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper1_m2 = -I31*phidd1_m2  # inertial moment on upper1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_upper2_y_m2 = -phidd2_m2*t36  # inertial force on upper2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper2_m2 = -I32*phidd2_m2  # inertial moment on upper2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_upper3_m2 = -I33*phidd3_m2  # inertial moment on upper3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 38-39
        t54 = (0.5)*phidd1_m2
        F_lower1_x_m2 = -m41*(aB_x_m2 - t37*t54)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower1_y_m2 = -m41*(aB_y_m2 - t38*t54)  # inertial force on lower1 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        t55 = (0.5)*aB_x_m2
        t56 = (0.5)*aB_y_m2
        M_lower1_m2 = -I41*phidd1_m2 - m41*(-t37*t55 - t38*t56)  # inertial moment on lower1 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        t57 = (0.5)*phidd2_m2
        F_lower2_x_m2 = -m42*(aB_x_m2 - t39*t57)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower2_y_m2 = -m42*(aB_y_m2 - t40*t57)  # inertial force on lower2 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower2_m2 = -I42*phidd2_m2 - m42*(-t39*t55 - t40*t56)  # inertial moment on lower2 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_x_m2 = -m43*(aB_x_m2 - phidd3_m2*t42)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_lower3_y_m2 = -m43*(aB_y_m2 - phidd3_m2*t43)  # inertial force on lower3 (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_lower3_m2 = -I43*phidd3_m2 - m43*(-aB_x_m2*t42 - aB_y_m2*t43)  # inertial moment on lower3 about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eqs. 40-41
        F_platform_x_m2 = t46  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        F_platform_y_m2 = t53  # inertial force on platform (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        M_platform_m2 = -IN  # inertial moment on platform about its pivot (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 43
        Q_x_m2 = -F_lower1_x_m2 - F_lower2_x_m2 - F_lower3_x_m2 - F_platform_x_m2 + F_upper1_y_m2*sb1*t12 + F_upper2_y_m2*sb2*t16 - M_lower1_m2*t47 - M_lower2_m2*t48 - M_lower3_m2*t24 - M_upper1_m2*t47 - M_upper2_m2*t48 - M_upper3_m2*t24  # generalized force on x (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_y_m2 = -F_lower1_y_m2 - F_lower2_y_m2 - F_lower3_y_m2 - F_platform_y_m2 - F_upper1_y_m2 - F_upper2_y_m2 - M_lower3_m2*t49 - M_upper3_m2*t49  # generalized force on y (N), at pdot = 0, pddot = (0, 0, 1), g = 0
        Q_alpha_m2 = F_lower1_x_m2*t2 + F_lower1_y_m2*t1 + F_lower2_x_m2*t2 + F_lower2_y_m2*t1 + F_lower3_x_m2*t2 + F_lower3_y_m2*t1 + M_lower1_m2*t50 + M_lower2_m2*t51 + M_lower3_m2*t52 - M_platform_m2 + M_upper1_m2*t50 + M_upper2_m2*t51 + M_upper3_m2*t52  # generalized force on alpha (N m), at pdot = 0, pddot = (0, 0, 1), g = 0
        # Eq. 9
        vB_x = -alphad*t2 + xd  # velocity of B (m/s)
        vB_y = -alphad*t1 + yd  # velocity of B (m/s)
        # Eq. 10
        t58 = sb1*xd
        t59 = cb1*yd - t58
        qd1 = t12*t59  # slider 1 rate (m/s)
        # Eq. 11
        bd1 = t13*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t60 = sb2*xd
        t61 = cb2*yd - t60
        qd2 = t16*t61  # slider 2 rate (m/s)
        # Eq. 11
        bd2 = t17*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t62 = sphi1*vB_x
        ld1 = cphi1*qd1 - cphi1*vB_y + t62  # strut 1 stretch rate (m/s)
        # Eq. 13
        t63 = cphi1*vB_x - qd1*sphi1 + sphi1*vB_y
        phid1 = t63*t9  # d phi_1/dt (rad/s)
        # Eq. 12
        t64 = sphi2*vB_x
        ld2 = cphi2*qd2 - cphi2*vB_y + t64  # strut 2 stretch rate (m/s)
        # Eq. 13
        t65 = cphi2*vB_x - qd2*sphi2 + sphi2*vB_y
        phid2 = t10*t65  # d phi_2/dt (rad/s)
        # Eq. 12
        ld3 = -cphi3*vB_y + sphi3*vB_x  # strut 3 stretch rate (m/s)
        # Eq. 13
        t66 = cphi3*vB_x + sphi3*vB_y
        phid3 = t11*t66  # d phi_3/dt (rad/s)
        # Eq. 26
        t67 = (alphad*alphad)
        t68 = t1*t67
        aB_x_h = t68  # acceleration of B (m/s^2), at pddot = 0
        t69 = t2*t67
        aB_y_h = -t69  # acceleration of B (m/s^2), at pddot = 0
        # Eq. 29
        t70 = 1.0/(cb1*cb1)
        bdd1_h = bd1*t3*t58*t70  # d2 beta_1/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd1_h = -bd1*sb1*(t12*yd - t59*t70) - bd1*xd  # slider 1 acceleration (m/s^2), at pddot = 0
        # Eq. 29
        t71 = 1.0/(cb2*cb2)
        bdd2_h = bd2*t6*t60*t71  # d2 beta_2/dt2 (rad/s^2), at pddot = 0
        # Eq. 27
        qdd2_h = -bd2*sb2*(t16*yd - t61*t71) - bd2*xd  # slider 2 acceleration (m/s^2), at pddot = 0
        # Eq. 30
        t72 = -vB_y
        phidd1_h = aB_x_h*t20 + aB_y_h*t21 + phid1*t20*(-qd1 - t72) - phid1*t62*t9 - qdd1_h*t21 - ld1*t63/(l1*l1)  # d2 phi_1/dt2 (rad/s^2), at pddot = 0
        phidd2_h = aB_x_h*t22 + aB_y_h*t23 - phid2*t10*t64 + phid2*t22*(-qd2 - t72) - qdd2_h*t23 - ld2*t65/(l2*l2)  # d2 phi_2/dt2 (rad/s^2), at pddot = 0
        phidd3_h = aB_x_h*t24 + aB_y_h*t49 + phid3*t24*vB_y - phid3*t49*vB_x - ld3*t66/(l3*l3)  # d2 phi_3/dt2 (rad/s^2), at pddot = 0
        # Eqs. 32-33
        t73 = g + qdd1_h
        F_slider1_y_h = -m11*t73  # inertial force on slider1 (N), at pddot = 0
        t74 = g + qdd2_h
        F_slider2_y_h = -m12*t74  # inertial force on slider2 (N), at pddot = 0
        # Eqs. 34-35
        F_link1_y_h = -m21*((0.5)*(bd1*bd1)*t5 + bdd1_h*t25 + t73)  # inertial force on link1 (N), at pddot = 0
        M_link1_h = -I21*bdd1_h - t26*t73  # inertial moment on link1 about its pivot (N m), at pddot = 0
        F_link2_y_h = -m22*((0.5)*(bd2*bd2)*t7 + bdd2_h*t27 + t74)  # inertial force on link2 (N), at pddot = 0
        M_link2_h = -I22*bdd2_h - t28*t74  # inertial moment on link2 about its pivot (N m), at pddot = 0
        # Eqs. 36-37
        t75 = (0.5)*(phid1*phid1)
        F_upper1_y_h = -m31*(cphi1*l11*t75 + phidd1_h*t31 + t73)  # inertial force on upper1 (N), at pddot = 0
        M_upper1_h = -I31*phidd1_h - t32*t73  # inertial moment on upper1 about its pivot (N m), at pddot = 0
        t76 = (0.5)*(phid2*phid2)
        F_upper2_y_h = -m32*(cphi2*l21*t76 + phidd2_h*t35 + t74)  # inertial force on upper2 (N), at pddot = 0
        M_upper2_h = -I32*phidd2_h - t36*t74  # inertial moment on upper2 about its pivot (N m), at pddot = 0
        M_upper3_h = -I33*phidd3_h - 0.5*g*l31*m33*sphi3  # inertial moment on upper3 about its pivot (N m), at pddot = 0
        # Eqs. 38-39
        t77 = (0.5)*phidd1_h
        F_lower1_x_h = -m41*(aB_x_h - t37*t77 + t38*t75)  # inertial force on lower1 (N), at pddot = 0
        t78 = aB_y_h + g
        F_lower1_y_h = -m41*(-t37*t75 - t38*t77 + t78)  # inertial force on lower1 (N), at pddot = 0
        t79 = (0.5)*aB_x_h
        t80 = (0.5)*t78
        M_lower1_h = -I41*phidd1_h - m41*(-t37*t79 - t38*t80)  # inertial moment on lower1 about its pivot (N m), at pddot = 0
        t81 = (0.5)*phidd2_h
        F_lower2_x_h = -m42*(aB_x_h - t39*t81 + t40*t76)  # inertial force on lower2 (N), at pddot = 0
        F_lower2_y_h = -m42*(-t39*t76 - t40*t81 + t78)  # inertial force on lower2 (N), at pddot = 0
        M_lower2_h = -I42*phidd2_h - m42*(-t39*t79 - t40*t80)  # inertial moment on lower2 about its pivot (N m), at pddot = 0
        t82 = (phid3*phid3)
        F_lower3_x_h = -m43*(aB_x_h - phidd3_h*t42 + t43*t82)  # inertial force on lower3 (N), at pddot = 0
        F_lower3_y_h = -m43*(-phidd3_h*t43 - t42*t82 + t78)  # inertial force on lower3 (N), at pddot = 0
        M_lower3_h = -I43*phidd3_h - m43*(-aB_x_h*t42 - t43*t78)  # inertial moment on lower3 about its pivot (N m), at pddot = 0
        # Eqs. 40-41
        F_platform_x_h = -t45*t68  # inertial force on platform (N), at pddot = 0
        F_platform_y_h = -mN*(g - 0.5*t69)  # inertial force on platform (N), at pddot = 0
        M_platform_h = g*t53  # inertial moment on platform about its pivot (N m), at pddot = 0
        # Eq. 43
        Q_x_h = F_link1_y_h*sb1*t12 + F_link2_y_h*sb2*t16 - F_lower1_x_h - F_lower2_x_h - F_lower3_x_h - F_platform_x_h + F_slider1_y_h*sb1*t12 + F_slider2_y_h*sb2*t16 + F_upper1_y_h*sb1*t12 + F_upper2_y_h*sb2*t16 - M_link1_h*t13 - M_link2_h*t17 - M_lower1_h*t47 - M_lower2_h*t48 - M_lower3_h*t24 - M_upper1_h*t47 - M_upper2_h*t48 - M_upper3_h*t24  # generalized force on x (N), at pddot = 0
        Q_y_h = -F_link1_y_h - F_link2_y_h - F_lower1_y_h - F_lower2_y_h - F_lower3_y_h - F_platform_y_h - F_slider1_y_h - F_slider2_y_h - F_upper1_y_h - F_upper2_y_h - M_lower3_h*t49 - M_upper3_h*t49  # generalized force on y (N), at pddot = 0
        Q_alpha_h = F_lower1_x_h*t2 + F_lower1_y_h*t1 + F_lower2_x_h*t2 + F_lower2_y_h*t1 + F_lower3_x_h*t2 + F_lower3_y_h*t1 + M_lower1_h*t50 + M_lower2_h*t51 + M_lower3_h*t52 - M_platform_h + M_upper1_h*t50 + M_upper2_h*t51 + M_upper3_h*t52  # generalized force on alpha (N m), at pddot = 0
        # Eq. 15
        J_q1_x = t15  # dq1/dx (m/m)
        J_q2_x = t19  # dq2/dx (m/m)
        J_l1_x = -cphi1*t14 + sphi1  # dl1/dx (m/m)
        J_l1_a = l0*(-ca*sphi1 + cphi1*sa)  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t18 + sphi2  # dl2/dx (m/m)
        J_l2_a = l0*(-ca*sphi2 + cphi2*sa)  # dl2/dalpha (m/rad)
        J_l3_y = -cphi3  # dl3/dy (m/m)
        J_l3_a = l0*(-ca*sphi3 + cphi3*sa)  # dl3/dalpha (m/rad)
        # Eqs. 43, 50 for pddot
        t83 = tau3*w3
        t84 = tau4*w4
        t85 = tau1*w1
        t86 = tau2*w2
        t87 = tau5*w5
        Qa_x = J_l1_x*t83 + J_l2_x*t84 + J_q1_x*t85 + J_q2_x*t86 + sphi3*t87  # generalized force of the actuators on x, J^T W tau (N)
        Qa_y = J_l3_y*t87 + t85 + t86  # generalized force of the actuators on y, J^T W tau (N)
        Qa_alpha = J_l1_a*t83 + J_l2_a*t84 + J_l3_a*t87  # generalized force of the actuators on alpha, J^T W tau (N m)
        rhs_x = Fx - Q_x_h + Qa_x  # J^T W tau + Q_ext - C - G on x (N)
        rhs_y = Fy - Q_y_h + Qa_y  # J^T W tau + Q_ext - C - G on y (N)
        rhs_alpha = Mz - Q_alpha_h + Qa_alpha  # J^T W tau + Q_ext - C - G on alpha (N m)
        t88 = -Q_alpha_m1*Q_y_m2 + Q_alpha_m2*Q_y_m1
        t89 = Q_alpha_m0*Q_y_m2 - Q_alpha_m2*Q_y_m0
        t90 = -Q_alpha_m0*Q_y_m1 + Q_alpha_m1*Q_y_m0
        detM = Q_x_m0*t88 + Q_x_m1*t89 + Q_x_m2*t90  # det(M)
        inv_detM = 1.0/detM  # 1 / det(M)
        Minv00 = inv_detM*t88  # M^-1, entry (0, 0)
        Minv01 = inv_detM*(Q_alpha_m1*Q_x_m2 - Q_alpha_m2*Q_x_m1)  # M^-1, entry (0, 1)
        Minv02 = inv_detM*(Q_x_m1*Q_y_m2 - Q_x_m2*Q_y_m1)  # M^-1, entry (0, 2)
        Minv10 = inv_detM*t89  # M^-1, entry (1, 0)
        Minv11 = inv_detM*(-Q_alpha_m0*Q_x_m2 + Q_alpha_m2*Q_x_m0)  # M^-1, entry (1, 1)
        Minv12 = inv_detM*(-Q_x_m0*Q_y_m2 + Q_x_m2*Q_y_m0)  # M^-1, entry (1, 2)
        Minv20 = inv_detM*t90  # M^-1, entry (2, 0)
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
