"""The compliant elements of the stiffness model: their elongation rows and compliances; the consistent mass of its coordinates.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements MODEL.md, Stiffness, Vibration and A family of machines (with Eqs. 1-8).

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
def stiffness_elements(p, theta, out_rows, out_compliance):
    """Per element (the drives of sliders 1, 2, links 1, 2, then the struts), the row of its first-order elongation in z = (dx, dy, d_alpha, s1, s2) (m/m, m/rad) and its compliance (m/N; 0 if rigid): the equilibrium of the stiffness model is solved from them per sample.

    Operations per sample of the emitted expressions: 21 additions, 25 multiplications, 7 divisions, 3 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_rows : (25, N) float64, written: element rows, row-major (element, z)
    out_compliance : (5, N) float64, written: element compliances (m/N)
    """
    L1 = theta[1]
    L2 = theta[2]
    d = theta[5]
    E0 = theta[14]
    SA = theta[15]
    k = theta[16]
    k_slider = theta[18]
    k_link = theta[19]
    on11 = theta[20]
    on12 = theta[21]
    a1x = theta[22]
    a1y = theta[23]
    b1x = theta[24]
    b1y = theta[25]
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = b1x*ca
        rB1_x = -b1y*sa + t0  # R b_1: B_1 - A in the base frame (m)
        t1 = b1x*sa
        t2 = b1y*ca
        rB1_y = t1 + t2  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        # Eq. 2
        t3 = (0.5)*d
        sb1 = (t3 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t3 + x)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t3 + on12*t3  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t4 = 1.0/l1
        sphi1 = -BE1_x*t4  # sin(phi_1)
        cphi1 = BE1_y*t4  # cos(phi_1)
        # stiffness
        a_link1_0 = sb1  # d elongation of link1 / d z_0
        a_link1_1 = -cb1  # d elongation of link1 / d z_1
        a_link1_3 = cb1  # d elongation of link1 / d z_3
        a_link2_0 = sb2  # d elongation of link2 / d z_0
        a_link2_1 = -cb2  # d elongation of link2 / d z_1
        a_link2_4 = cb2  # d elongation of link2 / d z_4
        a_strut1_0 = sphi1  # d elongation of strut1 / d z_0
        a_strut1_1 = -cphi1  # d elongation of strut1 / d z_1
        a_strut1_2 = b1y*cphi1*sa - cphi1*t0 - sphi1*t1 - sphi1*t2  # d elongation of strut1 / d z_2
        a_strut1_3 = cphi1*on11  # d elongation of strut1 / d z_3
        a_strut1_4 = cphi1*on12  # d elongation of strut1 / d z_4
        c_slider = 1.0/k_slider  # drive compliance 1/k_slider (m/N)
        c_link = 1.0/k_link  # link compliance 1/k_link (m/N)
        c_strut1 = 1.0/k + l1/(E0*SA)  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        # outputs
        out_rows[0, i] = 0.0
        out_rows[1, i] = 0.0
        out_rows[2, i] = 0.0
        out_rows[3, i] = 1.0
        out_rows[4, i] = 0.0
        out_rows[5, i] = 0.0
        out_rows[6, i] = 0.0
        out_rows[7, i] = 0.0
        out_rows[8, i] = 0.0
        out_rows[9, i] = 1.0
        out_rows[10, i] = a_link1_0
        out_rows[11, i] = a_link1_1
        out_rows[12, i] = 0.0
        out_rows[13, i] = a_link1_3
        out_rows[14, i] = 0.0
        out_rows[15, i] = a_link2_0
        out_rows[16, i] = a_link2_1
        out_rows[17, i] = 0.0
        out_rows[18, i] = 0.0
        out_rows[19, i] = a_link2_4
        out_rows[20, i] = a_strut1_0
        out_rows[21, i] = a_strut1_1
        out_rows[22, i] = a_strut1_2
        out_rows[23, i] = a_strut1_3
        out_rows[24, i] = a_strut1_4
        out_compliance[0, i] = c_slider
        out_compliance[1, i] = c_slider
        out_compliance[2, i] = c_link
        out_compliance[3, i] = c_link
        out_compliance[4, i] = c_strut1


@njit(parallel=True, cache=True, error_model="numpy")
def elastic_mass(p, theta, out_M):
    """The consistent mass matrix of the elastic model in z = (dx, dy, d_alpha, s1, s2) (kg, kg m, kg m^2): every moving body's kinetic energy for the motion of z, each body on its pivot (MODEL.md, Vibration).

    Operations per sample of the emitted expressions: 93 additions, 152 multiplications, 7 divisions, 3 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_M : (25, N) float64, written: mass matrix of z, row-major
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
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = b1x*ca - b1y*sa
        rB1_x = t0  # R b_1: B_1 - A in the base frame (m)
        t1 = b1x*sa + b1y*ca
        rB1_y = t1  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        # Eq. 2
        t2 = (0.5)*d
        sb1 = (t2 + x)/L1  # sin(beta_1)
        t3 = (sb1*sb1)
        cb1 = math.sqrt(1.0 - t3)  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t2 + x)/L2  # sin(beta_2)
        t4 = (sb2*sb2)
        cb2 = math.sqrt(1.0 - t4)  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t2 + on12*t2  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        t5 = (BE1_x*BE1_x)
        t6 = (BE1_y*BE1_y)
        l1 = math.sqrt(t5 + t6)  # strut 1 length (m)
        # Eq. 3
        t7 = 1.0/l1
        sphi1 = -BE1_x*t7  # sin(phi_1)
        cphi1 = BE1_y*t7  # cos(phi_1)
        # vibration
        t8 = I21/(L1*L1)
        t9 = I22/(L2*L2)
        t10 = 1.0/(l1*l1*l1*l1)
        t11 = t10*t6
        t12 = 1.0/(l1*l1)
        t13 = BE1_y*t12
        t14 = l12*m41
        t15 = m41 + mN
        Mz_dx_dx = I31*t11 + I41*t11 + (cb1*cb1)*t8 + (cb2*cb2)*t9 - cphi1*t13*t14 + t15  # consistent mass of z, (dx, dx)
        t16 = (0.5)*l12
        t17 = cphi1*t16
        t18 = t12*t17
        t19 = BE1_x*t18
        t20 = sphi1*t16
        t21 = cb1*sb1
        t22 = t21*t8
        t23 = cb2*sb2
        t24 = t23*t9
        t25 = BE1_y*t10
        t26 = BE1_x*t25
        t27 = I31*t26
        t28 = I41*t26
        Mz_dx_dy = m41*(-t13*t20 + t19) + t22 + t24 - t27 - t28  # consistent mass of z, (dx, dy)
        t29 = -t1
        t30 = t12*(-t0*t20 - t17*t29)
        t31 = -BE1_x*t0 - BE1_y*t1
        t32 = (0.5)*l0*mN
        t33 = t25*t31
        Mz_dx_d_alpha = I31*t33 + I41*t33 - ca*t32 + m41*t29 + m41*(BE1_y*t30 - t18*t31)  # consistent mass of z, (dx, d_alpha)
        t34 = (0.5)*m31
        t35 = on11*t34
        t36 = l11*sphi1
        t37 = t13*t36
        t38 = m41*t19
        Mz_dx_s1 = (0.5)*m21*t21 + on11*t27 + on11*t28 - on11*t38 - t22 + t35*t37  # consistent mass of z, (dx, s1)
        t39 = on12*t34
        Mz_dx_s2 = (0.5)*m22*t23 + on12*t27 + on12*t28 - on12*t38 - t24 + t37*t39  # consistent mass of z, (dx, s2)
        t40 = t3*t8
        t41 = t4*t9
        t42 = t10*t5
        t43 = I31*t42
        t44 = I41*t42
        t45 = BE1_x*t12
        t46 = sphi1*t45
        Mz_dy_dy = t14*t46 + t15 + t40 + t41 + t43 + t44  # consistent mass of z, (dy, dy)
        t47 = BE1_x*t30
        t48 = t12*t31
        t49 = BE1_x*t10*t31
        t50 = I31*t49
        t51 = I41*t49
        Mz_dy_d_alpha = m41*t0 + m41*(-t20*t48 - t47) - sa*t32 - t50 - t51  # consistent mass of z, (dy, d_alpha)
        t52 = l11*t46
        t53 = m41*t20*t45
        Mz_dy_s1 = (0.5)*m21*t3 - on11*t43 - on11*t44 - on11*t53 - t35*t52 - t40  # consistent mass of z, (dy, s1)
        Mz_dy_s2 = (0.5)*m22*t4 - on12*t43 - on12*t44 - on12*t53 - t39*t52 - t41  # consistent mass of z, (dy, s2)
        t54 = t10*(t31*t31)
        Mz_d_alpha_d_alpha = I31*t54 + I41*t54 + IN + 2.0*m41*t30*t31 + m41*((t0*t0) + (t29*t29))  # consistent mass of z, (d_alpha, d_alpha)
        t55 = m41*t47
        t56 = t36*t48
        Mz_d_alpha_s1 = on11*t50 + on11*t51 + on11*t55 + t35*t56  # consistent mass of z, (d_alpha, s1)
        Mz_d_alpha_s2 = on12*t50 + on12*t51 + on12*t55 + t39*t56  # consistent mass of z, (d_alpha, s2)
        t57 = (on11*on11)
        t58 = m31*t57
        Mz_s1_s1 = m11 - m21*t3 + m21 + t40 + t43*t57 + t44*t57 + t52*t58 + t58  # consistent mass of z, (s1, s1)
        t59 = on11*on12
        t60 = m31*t59
        Mz_s1_s2 = t43*t59 + t44*t59 + t52*t60 + t60  # consistent mass of z, (s1, s2)
        t61 = (on12*on12)
        t62 = m31*t61
        Mz_s2_s2 = m12 - m22*t4 + m22 + t41 + t43*t61 + t44*t61 + t52*t62 + t62  # consistent mass of z, (s2, s2)
        # outputs
        out_M[0, i] = Mz_dx_dx
        out_M[1, i] = Mz_dx_dy
        out_M[2, i] = Mz_dx_d_alpha
        out_M[3, i] = Mz_dx_s1
        out_M[4, i] = Mz_dx_s2
        out_M[5, i] = Mz_dx_dy
        out_M[6, i] = Mz_dy_dy
        out_M[7, i] = Mz_dy_d_alpha
        out_M[8, i] = Mz_dy_s1
        out_M[9, i] = Mz_dy_s2
        out_M[10, i] = Mz_dx_d_alpha
        out_M[11, i] = Mz_dy_d_alpha
        out_M[12, i] = Mz_d_alpha_d_alpha
        out_M[13, i] = Mz_d_alpha_s1
        out_M[14, i] = Mz_d_alpha_s2
        out_M[15, i] = Mz_dx_s1
        out_M[16, i] = Mz_dy_s1
        out_M[17, i] = Mz_d_alpha_s1
        out_M[18, i] = Mz_s1_s1
        out_M[19, i] = Mz_s1_s2
        out_M[20, i] = Mz_dx_s2
        out_M[21, i] = Mz_dy_s2
        out_M[22, i] = Mz_d_alpha_s2
        out_M[23, i] = Mz_s1_s2
        out_M[24, i] = Mz_s2_s2
