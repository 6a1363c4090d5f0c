"""The compliant elements of the stiffness model: their elongation rows and compliances; the consistent mass of its coordinates.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements MODEL.md, Stiffness, Vibration and A family of machines (with Eqs. 1-8).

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
def stiffness_elements(p, theta, out_rows, out_compliance):
    """Per element (the drives of sliders 1, 2, links 1, 2, then the struts), the row of its first-order elongation in z = (dx, dy, d_alpha, s1, s2) (m/m, m/rad) and its compliance (m/N; 0 if rigid): the equilibrium of the stiffness model is solved from them per sample.

    Operations per sample of the emitted expressions: 81 additions, 106 multiplications, 11 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_rows : (45, N) float64, written: element rows, row-major (element, z)
    out_compliance : (9, N) float64, written: element compliances (m/N)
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
    on51 = theta[68]
    on52 = theta[69]
    a5x = theta[70]
    a5y = theta[71]
    b5x = theta[72]
    b5y = theta[73]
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
        t12 = b5x*ca
        rB5_x = -b5y*sa + t12  # R b_5: B_5 - A in the base frame (m)
        t13 = b5x*sa
        t14 = b5y*ca
        rB5_y = t13 + t14  # R b_5: B_5 - A in the base frame (m)
        B5_x = rB5_x + x  # position of strut 5's platform joint B_5 (m)
        B5_y = rB5_y + y  # position of strut 5's platform joint B_5 (m)
        # Eq. 2
        t15 = (0.5)*d
        sb1 = (t15 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t15 + x)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t15 + on12*t15  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t15 + on22*t15  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t15 + on32*t15  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t15 + on42*t15  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t15 + on52*t15  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t16 = 1.0/l1
        sphi1 = -BE1_x*t16  # sin(phi_1)
        cphi1 = BE1_y*t16  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t17 = 1.0/l2
        sphi2 = -BE2_x*t17  # sin(phi_2)
        cphi2 = BE2_y*t17  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t18 = 1.0/l3
        sphi3 = -BE3_x*t18  # sin(phi_3)
        cphi3 = BE3_y*t18  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t19 = 1.0/l4
        sphi4 = -BE4_x*t19  # sin(phi_4)
        cphi4 = BE4_y*t19  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t20 = 1.0/l5
        sphi5 = -BE5_x*t20  # sin(phi_5)
        cphi5 = BE5_y*t20  # cos(phi_5)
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
        a_strut5_0 = sphi5  # d elongation of strut5 / d z_0
        a_strut5_1 = -cphi5  # d elongation of strut5 / d z_1
        a_strut5_2 = b5y*cphi5*sa - cphi5*t12 - sphi5*t13 - sphi5*t14  # d elongation of strut5 / d z_2
        a_strut5_3 = cphi5*on51  # d elongation of strut5 / d z_3
        a_strut5_4 = cphi5*on52  # d elongation of strut5 / d z_4
        c_slider = 1.0/k_slider  # drive compliance 1/k_slider (m/N)
        c_link = 1.0/k_link  # link compliance 1/k_link (m/N)
        t21 = 1.0/k
        t22 = 1.0/(E0*SA)
        c_strut1 = l1*t22 + t21  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        c_strut2 = l2*t22 + t21  # compliance of strut 2 and its joint, l_2/(E0 SA) + 1/k (m/N)
        c_strut3 = l3*t22 + t21  # compliance of strut 3 and its joint, l_3/(E0 SA) + 1/k (m/N)
        c_strut4 = l4*t22 + t21  # compliance of strut 4 and its joint, l_4/(E0 SA) + 1/k (m/N)
        c_strut5 = l5*t22 + t21  # compliance of strut 5 and its joint, l_5/(E0 SA) + 1/k (m/N)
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
        out_rows[40, i] = a_strut5_0
        out_rows[41, i] = a_strut5_1
        out_rows[42, i] = a_strut5_2
        out_rows[43, i] = a_strut5_3
        out_rows[44, i] = a_strut5_4
        out_compliance[0, i] = c_slider
        out_compliance[1, i] = c_slider
        out_compliance[2, i] = c_link
        out_compliance[3, i] = c_link
        out_compliance[4, i] = c_strut1
        out_compliance[5, i] = c_strut2
        out_compliance[6, i] = c_strut3
        out_compliance[7, i] = c_strut4
        out_compliance[8, i] = c_strut5


@njit(parallel=True, cache=True, error_model="numpy")
def elastic_mass(p, theta, out_M):
    """The consistent mass matrix of the elastic model in z = (dx, dy, d_alpha, s1, s2) (kg, kg m, kg m^2): every moving body's kinetic energy for the motion of z, each body on its pivot (MODEL.md, Vibration).

    Operations per sample of the emitted expressions: 393 additions, 636 multiplications, 19 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        t8 = b5x*ca - b5y*sa
        rB5_x = t8  # R b_5: B_5 - A in the base frame (m)
        t9 = b5x*sa + b5y*ca
        rB5_y = t9  # R b_5: B_5 - A in the base frame (m)
        B5_x = rB5_x + x  # position of strut 5's platform joint B_5 (m)
        B5_y = rB5_y + y  # position of strut 5's platform joint B_5 (m)
        # Eq. 2
        t10 = (0.5)*d
        sb1 = (t10 + x)/L1  # sin(beta_1)
        t11 = (sb1*sb1)
        cb1 = math.sqrt(1.0 - t11)  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t10 + x)/L2  # sin(beta_2)
        t12 = (sb2*sb2)
        cb2 = math.sqrt(1.0 - t12)  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t10 + on12*t10  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t10 + on22*t10  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t10 + on32*t10  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t10 + on42*t10  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t10 + on52*t10  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        t13 = (BE1_x*BE1_x)
        t14 = (BE1_y*BE1_y)
        l1 = math.sqrt(t13 + t14)  # strut 1 length (m)
        # Eq. 3
        t15 = 1.0/l1
        sphi1 = -BE1_x*t15  # sin(phi_1)
        cphi1 = BE1_y*t15  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        t16 = (BE2_x*BE2_x)
        t17 = (BE2_y*BE2_y)
        l2 = math.sqrt(t16 + t17)  # strut 2 length (m)
        # Eq. 3
        t18 = 1.0/l2
        sphi2 = -BE2_x*t18  # sin(phi_2)
        cphi2 = BE2_y*t18  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        t19 = (BE3_x*BE3_x)
        t20 = (BE3_y*BE3_y)
        l3 = math.sqrt(t19 + t20)  # strut 3 length (m)
        # Eq. 3
        t21 = 1.0/l3
        sphi3 = -BE3_x*t21  # sin(phi_3)
        cphi3 = BE3_y*t21  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        t22 = (BE4_x*BE4_x)
        t23 = (BE4_y*BE4_y)
        l4 = math.sqrt(t22 + t23)  # strut 4 length (m)
        # Eq. 3
        t24 = 1.0/l4
        sphi4 = -BE4_x*t24  # sin(phi_4)
        cphi4 = BE4_y*t24  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        t25 = (BE5_x*BE5_x)
        t26 = (BE5_y*BE5_y)
        l5 = math.sqrt(t25 + t26)  # strut 5 length (m)
        # Eq. 3
        t27 = 1.0/l5
        sphi5 = -BE5_x*t27  # sin(phi_5)
        cphi5 = BE5_y*t27  # cos(phi_5)
        # vibration
        t28 = I21/(L1*L1)
        t29 = I22/(L2*L2)
        t30 = 1.0/(l1*l1*l1*l1)
        t31 = t14*t30
        t32 = 1.0/(l2*l2*l2*l2)
        t33 = t17*t32
        t34 = 1.0/(l3*l3*l3*l3)
        t35 = t20*t34
        t36 = 1.0/(l4*l4*l4*l4)
        t37 = t23*t36
        t38 = 1.0/(l5*l5*l5*l5)
        t39 = t26*t38
        t40 = 1.0/(l1*l1)
        t41 = BE1_y*t40
        t42 = l12*m41
        t43 = 1.0/(l2*l2)
        t44 = BE2_y*t43
        t45 = l22*m42
        t46 = 1.0/(l3*l3)
        t47 = BE3_y*t46
        t48 = l32*m43
        t49 = 1.0/(l4*l4)
        t50 = BE4_y*t49
        t51 = l42*m44
        t52 = 1.0/(l5*l5)
        t53 = BE5_y*t52
        t54 = l52*m45
        t55 = m41 + m42 + m43 + m44 + m45 + mN
        Mz_dx_dx = I31*t31 + I32*t33 + I33*t35 + I34*t37 + I35*t39 + I41*t31 + I42*t33 + I43*t35 + I44*t37 + I45*t39 + (cb1*cb1)*t28 + (cb2*cb2)*t29 - cphi1*t41*t42 - cphi2*t44*t45 - cphi3*t47*t48 - cphi4*t50*t51 - cphi5*t53*t54 + t55  # consistent mass of z, (dx, dx)
        t56 = (0.5)*l12
        t57 = cphi1*t56
        t58 = t40*t57
        t59 = BE1_x*t58
        t60 = sphi1*t56
        t61 = (0.5)*l22
        t62 = cphi2*t61
        t63 = t43*t62
        t64 = BE2_x*t63
        t65 = sphi2*t61
        t66 = (0.5)*l32
        t67 = cphi3*t66
        t68 = t46*t67
        t69 = BE3_x*t68
        t70 = sphi3*t66
        t71 = (0.5)*l42
        t72 = cphi4*t71
        t73 = t49*t72
        t74 = BE4_x*t73
        t75 = sphi4*t71
        t76 = (0.5)*l52
        t77 = cphi5*t76
        t78 = t52*t77
        t79 = BE5_x*t78
        t80 = sphi5*t76
        t81 = BE1_y*t30
        t82 = BE1_x*t81
        t83 = I31*t82
        t84 = I41*t82
        t85 = BE2_y*t32
        t86 = BE2_x*t85
        t87 = I32*t86
        t88 = I42*t86
        t89 = BE3_y*t34
        t90 = BE3_x*t89
        t91 = I33*t90
        t92 = I43*t90
        t93 = BE4_y*t36
        t94 = BE4_x*t93
        t95 = I34*t94
        t96 = I44*t94
        t97 = BE5_y*t38
        t98 = BE5_x*t97
        t99 = I35*t98
        t100 = I45*t98
        t101 = cb1*sb1
        t102 = -t101*t28
        t103 = cb2*sb2
        t104 = -t103*t29
        Mz_dx_dy = m41*(-t41*t60 + t59) + m42*(-t44*t65 + t64) + m43*(-t47*t70 + t69) + m44*(-t50*t75 + t74) + m45*(-t53*t80 + t79) - t100 - t102 - t104 - t83 - t84 - t87 - t88 - t91 - t92 - t95 - t96 - t99  # consistent mass of z, (dx, dy)
        t105 = -t1
        t106 = t40*(-t0*t60 - t105*t57)
        t107 = -BE1_x*t0 - BE1_y*t1
        t108 = -t3
        t109 = t43*(-t108*t62 - t2*t65)
        t110 = -BE2_x*t2 - BE2_y*t3
        t111 = -t5
        t112 = t46*(-t111*t67 - t4*t70)
        t113 = -BE3_x*t4 - BE3_y*t5
        t114 = -t7
        t115 = t49*(-t114*t72 - t6*t75)
        t116 = -BE4_x*t6 - BE4_y*t7
        t117 = -t9
        t118 = t52*(-t117*t77 - t8*t80)
        t119 = -BE5_x*t8 - BE5_y*t9
        t120 = (0.5)*l0*mN
        t121 = t107*t81
        t122 = t110*t85
        t123 = t113*t89
        t124 = t116*t93
        t125 = t119*t97
        Mz_dx_d_alpha = I31*t121 + I32*t122 + I33*t123 + I34*t124 + I35*t125 + I41*t121 + I42*t122 + I43*t123 + I44*t124 + I45*t125 - ca*t120 + m41*t105 + m41*(BE1_y*t106 - t107*t58) + m42*t108 + m42*(BE2_y*t109 - t110*t63) + m43*t111 + m43*(BE3_y*t112 - t113*t68) + m44*t114 + m44*(BE4_y*t115 - t116*t73) + m45*t117 + m45*(BE5_y*t118 - t119*t78)  # consistent mass of z, (dx, d_alpha)
        t126 = (0.5)*m31
        t127 = on11*t126
        t128 = l11*sphi1
        t129 = t128*t41
        t130 = (0.5)*m32
        t131 = on21*t130
        t132 = l21*sphi2
        t133 = t132*t44
        t134 = (0.5)*m33
        t135 = on31*t134
        t136 = l31*sphi3
        t137 = t136*t47
        t138 = (0.5)*m34
        t139 = on41*t138
        t140 = l41*sphi4
        t141 = t140*t50
        t142 = (0.5)*m35
        t143 = on51*t142
        t144 = l51*sphi5
        t145 = t144*t53
        t146 = m41*t59
        t147 = m42*t64
        t148 = m43*t69
        t149 = m44*t74
        t150 = m45*t79
        Mz_dx_s1 = (0.5)*m21*t101 - on11*t146 + on11*t83 + on11*t84 - on21*t147 + on21*t87 + on21*t88 - on31*t148 + on31*t91 + on31*t92 - on41*t149 + on41*t95 + on41*t96 + on51*t100 - on51*t150 + on51*t99 + t102 + t127*t129 + t131*t133 + t135*t137 + t139*t141 + t143*t145  # consistent mass of z, (dx, s1)
        t151 = on12*t126
        t152 = on22*t130
        t153 = on32*t134
        t154 = on42*t138
        t155 = on52*t142
        Mz_dx_s2 = (0.5)*m22*t103 - on12*t146 + on12*t83 + on12*t84 - on22*t147 + on22*t87 + on22*t88 - on32*t148 + on32*t91 + on32*t92 - on42*t149 + on42*t95 + on42*t96 + on52*t100 - on52*t150 + on52*t99 + t104 + t129*t151 + t133*t152 + t137*t153 + t141*t154 + t145*t155  # consistent mass of z, (dx, s2)
        t156 = t11*t28
        t157 = t12*t29
        t158 = t13*t30
        t159 = I31*t158
        t160 = t16*t32
        t161 = I32*t160
        t162 = t19*t34
        t163 = I33*t162
        t164 = t22*t36
        t165 = I34*t164
        t166 = t25*t38
        t167 = I35*t166
        t168 = I41*t158
        t169 = I42*t160
        t170 = I43*t162
        t171 = I44*t164
        t172 = I45*t166
        t173 = BE1_x*t40
        t174 = sphi1*t173
        t175 = BE2_x*t43
        t176 = sphi2*t175
        t177 = BE3_x*t46
        t178 = sphi3*t177
        t179 = BE4_x*t49
        t180 = sphi4*t179
        t181 = BE5_x*t52
        t182 = sphi5*t181
        Mz_dy_dy = t156 + t157 + t159 + t161 + t163 + t165 + t167 + t168 + t169 + t170 + t171 + t172 + t174*t42 + t176*t45 + t178*t48 + t180*t51 + t182*t54 + t55  # consistent mass of z, (dy, dy)
        t183 = BE1_x*t106
        t184 = t107*t40
        t185 = BE2_x*t109
        t186 = t110*t43
        t187 = BE3_x*t112
        t188 = t113*t46
        t189 = BE4_x*t115
        t190 = t116*t49
        t191 = BE5_x*t118
        t192 = t119*t52
        t193 = BE1_x*t107*t30
        t194 = I31*t193
        t195 = I41*t193
        t196 = BE2_x*t110*t32
        t197 = I32*t196
        t198 = I42*t196
        t199 = BE3_x*t113*t34
        t200 = I33*t199
        t201 = I43*t199
        t202 = BE4_x*t116*t36
        t203 = I34*t202
        t204 = I44*t202
        t205 = BE5_x*t119*t38
        t206 = I35*t205
        t207 = I45*t205
        Mz_dy_d_alpha = m41*t0 + m41*(-t183 - t184*t60) + m42*t2 + m42*(-t185 - t186*t65) + m43*t4 + m43*(-t187 - t188*t70) + m44*t6 + m44*(-t189 - t190*t75) + m45*t8 + m45*(-t191 - t192*t80) - sa*t120 - t194 - t195 - t197 - t198 - t200 - t201 - t203 - t204 - t206 - t207  # consistent mass of z, (dy, d_alpha)
        t208 = l11*t174
        t209 = m41*t173*t60
        t210 = l21*t176
        t211 = m42*t175*t65
        t212 = l31*t178
        t213 = m43*t177*t70
        t214 = l41*t180
        t215 = m44*t179*t75
        t216 = l51*t182
        t217 = m45*t181*t80
        Mz_dy_s1 = (0.5)*m21*t11 - on11*t159 - on11*t168 - on11*t209 - on21*t161 - on21*t169 - on21*t211 - on31*t163 - on31*t170 - on31*t213 - on41*t165 - on41*t171 - on41*t215 - on51*t167 - on51*t172 - on51*t217 - t127*t208 - t131*t210 - t135*t212 - t139*t214 - t143*t216 - t156  # consistent mass of z, (dy, s1)
        Mz_dy_s2 = (0.5)*m22*t12 - on12*t159 - on12*t168 - on12*t209 - on22*t161 - on22*t169 - on22*t211 - on32*t163 - on32*t170 - on32*t213 - on42*t165 - on42*t171 - on42*t215 - on52*t167 - on52*t172 - on52*t217 - t151*t208 - t152*t210 - t153*t212 - t154*t214 - t155*t216 - t157  # consistent mass of z, (dy, s2)
        t218 = (t107*t107)*t30
        t219 = (t110*t110)*t32
        t220 = (t113*t113)*t34
        t221 = (t116*t116)*t36
        t222 = (t119*t119)*t38
        Mz_d_alpha_d_alpha = I31*t218 + I32*t219 + I33*t220 + I34*t221 + I35*t222 + I41*t218 + I42*t219 + I43*t220 + I44*t221 + I45*t222 + IN + 2.0*m41*t106*t107 + m41*((t0*t0) + (t105*t105)) + 2.0*m42*t109*t110 + m42*((t108*t108) + (t2*t2)) + 2.0*m43*t112*t113 + m43*((t111*t111) + (t4*t4)) + 2.0*m44*t115*t116 + m44*((t114*t114) + (t6*t6)) + 2.0*m45*t118*t119 + m45*((t117*t117) + (t8*t8))  # consistent mass of z, (d_alpha, d_alpha)
        t223 = m41*t183
        t224 = m42*t185
        t225 = m43*t187
        t226 = m44*t189
        t227 = m45*t191
        t228 = t128*t184
        t229 = t132*t186
        t230 = t136*t188
        t231 = t140*t190
        t232 = t144*t192
        Mz_d_alpha_s1 = on11*t194 + on11*t195 + on11*t223 + on21*t197 + on21*t198 + on21*t224 + on31*t200 + on31*t201 + on31*t225 + on41*t203 + on41*t204 + on41*t226 + on51*t206 + on51*t207 + on51*t227 + t127*t228 + t131*t229 + t135*t230 + t139*t231 + t143*t232  # consistent mass of z, (d_alpha, s1)
        Mz_d_alpha_s2 = on12*t194 + on12*t195 + on12*t223 + on22*t197 + on22*t198 + on22*t224 + on32*t200 + on32*t201 + on32*t225 + on42*t203 + on42*t204 + on42*t226 + on52*t206 + on52*t207 + on52*t227 + t151*t228 + t152*t229 + t153*t230 + t154*t231 + t155*t232  # consistent mass of z, (d_alpha, s2)
        t233 = (on11*on11)
        t234 = m31*t233
        t235 = (on21*on21)
        t236 = m32*t235
        t237 = (on31*on31)
        t238 = m33*t237
        t239 = (on41*on41)
        t240 = m34*t239
        t241 = (on51*on51)
        t242 = m35*t241
        Mz_s1_s1 = m11 - m21*t11 + m21 + t156 + t159*t233 + t161*t235 + t163*t237 + t165*t239 + t167*t241 + t168*t233 + t169*t235 + t170*t237 + t171*t239 + t172*t241 + t208*t234 + t210*t236 + t212*t238 + t214*t240 + t216*t242 + t234 + t236 + t238 + t240 + t242  # consistent mass of z, (s1, s1)
        t243 = on11*on12
        t244 = m31*t243
        t245 = on21*on22
        t246 = m32*t245
        t247 = on31*on32
        t248 = m33*t247
        t249 = on41*on42
        t250 = m34*t249
        t251 = on51*on52
        t252 = m35*t251
        Mz_s1_s2 = t159*t243 + t161*t245 + t163*t247 + t165*t249 + t167*t251 + t168*t243 + t169*t245 + t170*t247 + t171*t249 + t172*t251 + t208*t244 + t210*t246 + t212*t248 + t214*t250 + t216*t252 + t244 + t246 + t248 + t250 + t252  # consistent mass of z, (s1, s2)
        t253 = (on12*on12)
        t254 = m31*t253
        t255 = (on22*on22)
        t256 = m32*t255
        t257 = (on32*on32)
        t258 = m33*t257
        t259 = (on42*on42)
        t260 = m34*t259
        t261 = (on52*on52)
        t262 = m35*t261
        Mz_s2_s2 = m12 - m22*t12 + m22 + t157 + t159*t253 + t161*t255 + t163*t257 + t165*t259 + t167*t261 + t168*t253 + t169*t255 + t170*t257 + t171*t259 + t172*t261 + t208*t254 + t210*t256 + t212*t258 + t214*t260 + t216*t262 + t254 + t256 + t258 + t260 + t262  # consistent mass of z, (s2, s2)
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
