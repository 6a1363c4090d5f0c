"""The compliant elements of the stiffness model: their elongation rows and compliances; the consistent mass of its coordinates.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements MODEL.md, Stiffness, Vibration and A family of machines (with Eqs. 1-8).

Template: derive/codegen/backends/numba/kernel_module.py
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42', 'on31', 'on32', 'a3x', 'a3y', 'b3x', 'b3y', 'l31', 'l32', 'm33', 'm43', 'I33', 'I43', 'on41', 'on42', 'a4x', 'a4y', 'b4x', 'b4y', 'l41', 'l42', 'm34', 'm44', 'I34', 'I44')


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

    Operations per sample of the emitted expressions: 66 additions, 86 multiplications, 10 divisions, 6 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (68,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_rows : (40, N) float64, written: element rows, row-major (element, z)
    out_compliance : (8, N) float64, written: element compliances (m/N)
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
    on21 = theta[32]
    on22 = theta[33]
    a2x = theta[34]
    a2y = theta[35]
    b2x = theta[36]
    b2y = theta[37]
    on31 = theta[44]
    on32 = theta[45]
    a3x = theta[46]
    a3y = theta[47]
    b3x = theta[48]
    b3y = theta[49]
    on41 = theta[56]
    on42 = theta[57]
    a4x = theta[58]
    a4y = theta[59]
    b4x = theta[60]
    b4y = theta[61]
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
        t3 = b2x*ca
        rB2_x = -b2y*sa + t3  # R b_2: B_2 - A in the base frame (m)
        t4 = b2x*sa
        t5 = b2y*ca
        rB2_y = t4 + t5  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
        t6 = b3x*ca
        rB3_x = -b3y*sa + t6  # R b_3: B_3 - A in the base frame (m)
        t7 = b3x*sa
        t8 = b3y*ca
        rB3_y = t7 + t8  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        t9 = b4x*ca
        rB4_x = -b4y*sa + t9  # R b_4: B_4 - A in the base frame (m)
        t10 = b4x*sa
        t11 = b4y*ca
        rB4_y = t10 + t11  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
        # Eq. 2
        t12 = (0.5)*d
        sb1 = (t12 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t12 + x)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t12 + on12*t12  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t12 + on22*t12  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t12 + on32*t12  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t12 + on42*t12  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t13 = 1.0/l1
        sphi1 = -BE1_x*t13  # sin(phi_1)
        cphi1 = BE1_y*t13  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t14 = 1.0/l2
        sphi2 = -BE2_x*t14  # sin(phi_2)
        cphi2 = BE2_y*t14  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t15 = 1.0/l3
        sphi3 = -BE3_x*t15  # sin(phi_3)
        cphi3 = BE3_y*t15  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t16 = 1.0/l4
        sphi4 = -BE4_x*t16  # sin(phi_4)
        cphi4 = BE4_y*t16  # cos(phi_4)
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
        a_strut2_0 = sphi2  # d elongation of strut2 / d z_0
        a_strut2_1 = -cphi2  # d elongation of strut2 / d z_1
        a_strut2_2 = b2y*cphi2*sa - cphi2*t3 - sphi2*t4 - sphi2*t5  # d elongation of strut2 / d z_2
        a_strut2_3 = cphi2*on21  # d elongation of strut2 / d z_3
        a_strut2_4 = cphi2*on22  # d elongation of strut2 / d z_4
        a_strut3_0 = sphi3  # d elongation of strut3 / d z_0
        a_strut3_1 = -cphi3  # d elongation of strut3 / d z_1
        a_strut3_2 = b3y*cphi3*sa - cphi3*t6 - sphi3*t7 - sphi3*t8  # d elongation of strut3 / d z_2
        a_strut3_3 = cphi3*on31  # d elongation of strut3 / d z_3
        a_strut3_4 = cphi3*on32  # d elongation of strut3 / d z_4
        a_strut4_0 = sphi4  # d elongation of strut4 / d z_0
        a_strut4_1 = -cphi4  # d elongation of strut4 / d z_1
        a_strut4_2 = b4y*cphi4*sa - cphi4*t9 - sphi4*t10 - sphi4*t11  # d elongation of strut4 / d z_2
        a_strut4_3 = cphi4*on41  # d elongation of strut4 / d z_3
        a_strut4_4 = cphi4*on42  # d elongation of strut4 / d z_4
        c_slider = 1.0/k_slider  # drive compliance 1/k_slider (m/N)
        c_link = 1.0/k_link  # link compliance 1/k_link (m/N)
        t17 = 1.0/k
        t18 = 1.0/(E0*SA)
        c_strut1 = l1*t18 + t17  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        c_strut2 = l2*t18 + t17  # compliance of strut 2 and its joint, l_2/(E0 SA) + 1/k (m/N)
        c_strut3 = l3*t18 + t17  # compliance of strut 3 and its joint, l_3/(E0 SA) + 1/k (m/N)
        c_strut4 = l4*t18 + t17  # compliance of strut 4 and its joint, l_4/(E0 SA) + 1/k (m/N)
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
        out_rows[25, i] = a_strut2_0
        out_rows[26, i] = a_strut2_1
        out_rows[27, i] = a_strut2_2
        out_rows[28, i] = a_strut2_3
        out_rows[29, i] = a_strut2_4
        out_rows[30, i] = a_strut3_0
        out_rows[31, i] = a_strut3_1
        out_rows[32, i] = a_strut3_2
        out_rows[33, i] = a_strut3_3
        out_rows[34, i] = a_strut3_4
        out_rows[35, i] = a_strut4_0
        out_rows[36, i] = a_strut4_1
        out_rows[37, i] = a_strut4_2
        out_rows[38, i] = a_strut4_3
        out_rows[39, i] = a_strut4_4
        out_compliance[0, i] = c_slider
        out_compliance[1, i] = c_slider
        out_compliance[2, i] = c_link
        out_compliance[3, i] = c_link
        out_compliance[4, i] = c_strut1
        out_compliance[5, i] = c_strut2
        out_compliance[6, i] = c_strut3
        out_compliance[7, i] = c_strut4


@njit(parallel=True, cache=True, error_model="numpy")
def elastic_mass(p, theta, out_M):
    """The consistent mass matrix of the elastic model in z = (dx, dy, d_alpha, s1, s2) (kg, kg m, kg m^2): every moving body's kinetic energy for the motion of z, each body on its pivot (MODEL.md, Vibration).

    Operations per sample of the emitted expressions: 318 additions, 515 multiplications, 16 divisions, 6 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (68,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        t2 = b2x*ca - b2y*sa
        rB2_x = t2  # R b_2: B_2 - A in the base frame (m)
        t3 = b2x*sa + b2y*ca
        rB2_y = t3  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
        t4 = b3x*ca - b3y*sa
        rB3_x = t4  # R b_3: B_3 - A in the base frame (m)
        t5 = b3x*sa + b3y*ca
        rB3_y = t5  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        t6 = b4x*ca - b4y*sa
        rB4_x = t6  # R b_4: B_4 - A in the base frame (m)
        t7 = b4x*sa + b4y*ca
        rB4_y = t7  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
        # Eq. 2
        t8 = (0.5)*d
        sb1 = (t8 + x)/L1  # sin(beta_1)
        t9 = (sb1*sb1)
        cb1 = math.sqrt(1.0 - t9)  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t8 + x)/L2  # sin(beta_2)
        t10 = (sb2*sb2)
        cb2 = math.sqrt(1.0 - t10)  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t8 + on12*t8  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t8 + on22*t8  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t8 + on32*t8  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t8 + on42*t8  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        t11 = (BE1_x*BE1_x)
        t12 = (BE1_y*BE1_y)
        l1 = math.sqrt(t11 + t12)  # strut 1 length (m)
        # Eq. 3
        t13 = 1.0/l1
        sphi1 = -BE1_x*t13  # sin(phi_1)
        cphi1 = BE1_y*t13  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        t14 = (BE2_x*BE2_x)
        t15 = (BE2_y*BE2_y)
        l2 = math.sqrt(t14 + t15)  # strut 2 length (m)
        # Eq. 3
        t16 = 1.0/l2
        sphi2 = -BE2_x*t16  # sin(phi_2)
        cphi2 = BE2_y*t16  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        t17 = (BE3_x*BE3_x)
        t18 = (BE3_y*BE3_y)
        l3 = math.sqrt(t17 + t18)  # strut 3 length (m)
        # Eq. 3
        t19 = 1.0/l3
        sphi3 = -BE3_x*t19  # sin(phi_3)
        cphi3 = BE3_y*t19  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        t20 = (BE4_x*BE4_x)
        t21 = (BE4_y*BE4_y)
        l4 = math.sqrt(t20 + t21)  # strut 4 length (m)
        # Eq. 3
        t22 = 1.0/l4
        sphi4 = -BE4_x*t22  # sin(phi_4)
        cphi4 = BE4_y*t22  # cos(phi_4)
        # vibration
        t23 = I21/(L1*L1)
        t24 = I22/(L2*L2)
        t25 = 1.0/(l1*l1*l1*l1)
        t26 = t12*t25
        t27 = 1.0/(l2*l2*l2*l2)
        t28 = t15*t27
        t29 = 1.0/(l3*l3*l3*l3)
        t30 = t18*t29
        t31 = 1.0/(l4*l4*l4*l4)
        t32 = t21*t31
        t33 = 1.0/(l1*l1)
        t34 = BE1_y*t33
        t35 = l12*m41
        t36 = 1.0/(l2*l2)
        t37 = BE2_y*t36
        t38 = l22*m42
        t39 = 1.0/(l3*l3)
        t40 = BE3_y*t39
        t41 = l32*m43
        t42 = 1.0/(l4*l4)
        t43 = BE4_y*t42
        t44 = l42*m44
        t45 = m41 + m42 + m43 + m44 + mN
        Mz_dx_dx = I31*t26 + I32*t28 + I33*t30 + I34*t32 + I41*t26 + I42*t28 + I43*t30 + I44*t32 + (cb1*cb1)*t23 + (cb2*cb2)*t24 - cphi1*t34*t35 - cphi2*t37*t38 - cphi3*t40*t41 - cphi4*t43*t44 + t45  # consistent mass of z, (dx, dx)
        t46 = (0.5)*l12
        t47 = cphi1*t46
        t48 = t33*t47
        t49 = BE1_x*t48
        t50 = sphi1*t46
        t51 = (0.5)*l22
        t52 = cphi2*t51
        t53 = t36*t52
        t54 = BE2_x*t53
        t55 = sphi2*t51
        t56 = (0.5)*l32
        t57 = cphi3*t56
        t58 = t39*t57
        t59 = BE3_x*t58
        t60 = sphi3*t56
        t61 = (0.5)*l42
        t62 = cphi4*t61
        t63 = t42*t62
        t64 = BE4_x*t63
        t65 = sphi4*t61
        t66 = BE1_y*t25
        t67 = BE1_x*t66
        t68 = I31*t67
        t69 = I41*t67
        t70 = BE2_y*t27
        t71 = BE2_x*t70
        t72 = I32*t71
        t73 = I42*t71
        t74 = BE3_y*t29
        t75 = BE3_x*t74
        t76 = I33*t75
        t77 = I43*t75
        t78 = BE4_y*t31
        t79 = BE4_x*t78
        t80 = I34*t79
        t81 = I44*t79
        t82 = cb1*sb1
        t83 = -t23*t82
        t84 = cb2*sb2
        t85 = -t24*t84
        Mz_dx_dy = m41*(-t34*t50 + t49) + m42*(-t37*t55 + t54) + m43*(-t40*t60 + t59) + m44*(-t43*t65 + t64) - t68 - t69 - t72 - t73 - t76 - t77 - t80 - t81 - t83 - t85  # consistent mass of z, (dx, dy)
        t86 = -t1
        t87 = t33*(-t0*t50 - t47*t86)
        t88 = -BE1_x*t0 - BE1_y*t1
        t89 = -t3
        t90 = t36*(-t2*t55 - t52*t89)
        t91 = -BE2_x*t2 - BE2_y*t3
        t92 = -t5
        t93 = t39*(-t4*t60 - t57*t92)
        t94 = -BE3_x*t4 - BE3_y*t5
        t95 = -t7
        t96 = t42*(-t6*t65 - t62*t95)
        t97 = -BE4_x*t6 - BE4_y*t7
        t98 = (0.5)*l0*mN
        t99 = t66*t88
        t100 = t70*t91
        t101 = t74*t94
        t102 = t78*t97
        Mz_dx_d_alpha = I31*t99 + I32*t100 + I33*t101 + I34*t102 + I41*t99 + I42*t100 + I43*t101 + I44*t102 - ca*t98 + m41*t86 + m41*(BE1_y*t87 - t48*t88) + m42*t89 + m42*(BE2_y*t90 - t53*t91) + m43*t92 + m43*(BE3_y*t93 - t58*t94) + m44*t95 + m44*(BE4_y*t96 - t63*t97)  # consistent mass of z, (dx, d_alpha)
        t103 = (0.5)*m31
        t104 = on11*t103
        t105 = l11*sphi1
        t106 = t105*t34
        t107 = (0.5)*m32
        t108 = on21*t107
        t109 = l21*sphi2
        t110 = t109*t37
        t111 = (0.5)*m33
        t112 = on31*t111
        t113 = l31*sphi3
        t114 = t113*t40
        t115 = (0.5)*m34
        t116 = on41*t115
        t117 = l41*sphi4
        t118 = t117*t43
        t119 = m41*t49
        t120 = m42*t54
        t121 = m43*t59
        t122 = m44*t64
        Mz_dx_s1 = (0.5)*m21*t82 - on11*t119 + on11*t68 + on11*t69 - on21*t120 + on21*t72 + on21*t73 - on31*t121 + on31*t76 + on31*t77 - on41*t122 + on41*t80 + on41*t81 + t104*t106 + t108*t110 + t112*t114 + t116*t118 + t83  # consistent mass of z, (dx, s1)
        t123 = on12*t103
        t124 = on22*t107
        t125 = on32*t111
        t126 = on42*t115
        Mz_dx_s2 = (0.5)*m22*t84 - on12*t119 + on12*t68 + on12*t69 - on22*t120 + on22*t72 + on22*t73 - on32*t121 + on32*t76 + on32*t77 - on42*t122 + on42*t80 + on42*t81 + t106*t123 + t110*t124 + t114*t125 + t118*t126 + t85  # consistent mass of z, (dx, s2)
        t127 = t23*t9
        t128 = t10*t24
        t129 = t11*t25
        t130 = I31*t129
        t131 = t14*t27
        t132 = I32*t131
        t133 = t17*t29
        t134 = I33*t133
        t135 = t20*t31
        t136 = I34*t135
        t137 = I41*t129
        t138 = I42*t131
        t139 = I43*t133
        t140 = I44*t135
        t141 = BE1_x*t33
        t142 = sphi1*t141
        t143 = BE2_x*t36
        t144 = sphi2*t143
        t145 = BE3_x*t39
        t146 = sphi3*t145
        t147 = BE4_x*t42
        t148 = sphi4*t147
        Mz_dy_dy = t127 + t128 + t130 + t132 + t134 + t136 + t137 + t138 + t139 + t140 + t142*t35 + t144*t38 + t146*t41 + t148*t44 + t45  # consistent mass of z, (dy, dy)
        t149 = BE1_x*t87
        t150 = t33*t88
        t151 = BE2_x*t90
        t152 = t36*t91
        t153 = BE3_x*t93
        t154 = t39*t94
        t155 = BE4_x*t96
        t156 = t42*t97
        t157 = BE1_x*t25*t88
        t158 = I31*t157
        t159 = I41*t157
        t160 = BE2_x*t27*t91
        t161 = I32*t160
        t162 = I42*t160
        t163 = BE3_x*t29*t94
        t164 = I33*t163
        t165 = I43*t163
        t166 = BE4_x*t31*t97
        t167 = I34*t166
        t168 = I44*t166
        Mz_dy_d_alpha = m41*t0 + m41*(-t149 - t150*t50) + m42*t2 + m42*(-t151 - t152*t55) + m43*t4 + m43*(-t153 - t154*t60) + m44*t6 + m44*(-t155 - t156*t65) - sa*t98 - t158 - t159 - t161 - t162 - t164 - t165 - t167 - t168  # consistent mass of z, (dy, d_alpha)
        t169 = l11*t142
        t170 = m41*t141*t50
        t171 = l21*t144
        t172 = m42*t143*t55
        t173 = l31*t146
        t174 = m43*t145*t60
        t175 = l41*t148
        t176 = m44*t147*t65
        Mz_dy_s1 = (0.5)*m21*t9 - on11*t130 - on11*t137 - on11*t170 - on21*t132 - on21*t138 - on21*t172 - on31*t134 - on31*t139 - on31*t174 - on41*t136 - on41*t140 - on41*t176 - t104*t169 - t108*t171 - t112*t173 - t116*t175 - t127  # consistent mass of z, (dy, s1)
        Mz_dy_s2 = (0.5)*m22*t10 - on12*t130 - on12*t137 - on12*t170 - on22*t132 - on22*t138 - on22*t172 - on32*t134 - on32*t139 - on32*t174 - on42*t136 - on42*t140 - on42*t176 - t123*t169 - t124*t171 - t125*t173 - t126*t175 - t128  # consistent mass of z, (dy, s2)
        t177 = t25*(t88*t88)
        t178 = t27*(t91*t91)
        t179 = t29*(t94*t94)
        t180 = t31*(t97*t97)
        Mz_d_alpha_d_alpha = I31*t177 + I32*t178 + I33*t179 + I34*t180 + I41*t177 + I42*t178 + I43*t179 + I44*t180 + IN + 2.0*m41*t87*t88 + m41*((t0*t0) + (t86*t86)) + 2.0*m42*t90*t91 + m42*((t2*t2) + (t89*t89)) + 2.0*m43*t93*t94 + m43*((t4*t4) + (t92*t92)) + 2.0*m44*t96*t97 + m44*((t6*t6) + (t95*t95))  # consistent mass of z, (d_alpha, d_alpha)
        t181 = m41*t149
        t182 = m42*t151
        t183 = m43*t153
        t184 = m44*t155
        t185 = t105*t150
        t186 = t109*t152
        t187 = t113*t154
        t188 = t117*t156
        Mz_d_alpha_s1 = on11*t158 + on11*t159 + on11*t181 + on21*t161 + on21*t162 + on21*t182 + on31*t164 + on31*t165 + on31*t183 + on41*t167 + on41*t168 + on41*t184 + t104*t185 + t108*t186 + t112*t187 + t116*t188  # consistent mass of z, (d_alpha, s1)
        Mz_d_alpha_s2 = on12*t158 + on12*t159 + on12*t181 + on22*t161 + on22*t162 + on22*t182 + on32*t164 + on32*t165 + on32*t183 + on42*t167 + on42*t168 + on42*t184 + t123*t185 + t124*t186 + t125*t187 + t126*t188  # consistent mass of z, (d_alpha, s2)
        t189 = (on11*on11)
        t190 = m31*t189
        t191 = (on21*on21)
        t192 = m32*t191
        t193 = (on31*on31)
        t194 = m33*t193
        t195 = (on41*on41)
        t196 = m34*t195
        Mz_s1_s1 = m11 - m21*t9 + m21 + t127 + t130*t189 + t132*t191 + t134*t193 + t136*t195 + t137*t189 + t138*t191 + t139*t193 + t140*t195 + t169*t190 + t171*t192 + t173*t194 + t175*t196 + t190 + t192 + t194 + t196  # consistent mass of z, (s1, s1)
        t197 = on11*on12
        t198 = m31*t197
        t199 = on21*on22
        t200 = m32*t199
        t201 = on31*on32
        t202 = m33*t201
        t203 = on41*on42
        t204 = m34*t203
        Mz_s1_s2 = t130*t197 + t132*t199 + t134*t201 + t136*t203 + t137*t197 + t138*t199 + t139*t201 + t140*t203 + t169*t198 + t171*t200 + t173*t202 + t175*t204 + t198 + t200 + t202 + t204  # consistent mass of z, (s1, s2)
        t205 = (on12*on12)
        t206 = m31*t205
        t207 = (on22*on22)
        t208 = m32*t207
        t209 = (on32*on32)
        t210 = m33*t209
        t211 = (on42*on42)
        t212 = m34*t211
        Mz_s2_s2 = m12 - m22*t10 + m22 + t128 + t130*t205 + t132*t207 + t134*t209 + t136*t211 + t137*t205 + t138*t207 + t139*t209 + t140*t211 + t169*t206 + t171*t208 + t173*t210 + t175*t212 + t206 + t208 + t210 + t212  # consistent mass of z, (s2, s2)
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
