"""The compliant elements of the stiffness model: their elongation rows and compliances; the consistent mass of its coordinates.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements MODEL.md, Stiffness, Vibration and A family of machines (with Eqs. 1-8).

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
def stiffness_elements(p, theta, out_rows, out_compliance):
    """Per element (the drives of sliders 1, 2, links 1, 2, then the struts), the row of its first-order elongation in z = (dx, dy, d_alpha, s1, s2) (m/m, m/rad) and its compliance (m/N; 0 if rigid): the equilibrium of the stiffness model is solved from them per sample.

    Operations per sample of the emitted expressions: 96 additions, 126 multiplications, 12 divisions, 8 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (92,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_rows : (50, N) float64, written: element rows, row-major (element, z)
    out_compliance : (10, N) float64, written: element compliances (m/N)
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
    on61 = theta[80]
    on62 = theta[81]
    a6x = theta[82]
    a6y = theta[83]
    b6x = theta[84]
    b6y = theta[85]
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
        t15 = b6x*ca
        rB6_x = -b6y*sa + t15  # R b_6: B_6 - A in the base frame (m)
        t16 = b6x*sa
        t17 = b6y*ca
        rB6_y = t16 + t17  # R b_6: B_6 - A in the base frame (m)
        B6_x = rB6_x + x  # position of strut 6's platform joint B_6 (m)
        B6_y = rB6_y + y  # position of strut 6's platform joint B_6 (m)
        # Eq. 2
        t18 = (0.5)*d
        sb1 = (t18 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t18 + x)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t18 + on12*t18  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t18 + on22*t18  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t18 + on32*t18  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t18 + on42*t18  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t18 + on52*t18  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        E6_x = a6x - on61*t18 + on62*t18  # upper joint E_6 of strut 6 (m)
        E6_y = a6y + on61*q1 + on62*q2  # upper joint E_6 of strut 6 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t19 = 1.0/l1
        sphi1 = -BE1_x*t19  # sin(phi_1)
        cphi1 = BE1_y*t19  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t20 = 1.0/l2
        sphi2 = -BE2_x*t20  # sin(phi_2)
        cphi2 = BE2_y*t20  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t21 = 1.0/l3
        sphi3 = -BE3_x*t21  # sin(phi_3)
        cphi3 = BE3_y*t21  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t22 = 1.0/l4
        sphi4 = -BE4_x*t22  # sin(phi_4)
        cphi4 = BE4_y*t22  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t23 = 1.0/l5
        sphi5 = -BE5_x*t23  # sin(phi_5)
        cphi5 = BE5_y*t23  # cos(phi_5)
        BE6_x = -B6_x + E6_x  # E_6 - B6 (m)
        BE6_y = -B6_y + E6_y  # E_6 - B6 (m)
        # Eqs. 6-8
        l6 = math.sqrt((BE6_x*BE6_x) + (BE6_y*BE6_y))  # strut 6 length (m)
        # Eq. 3
        t24 = 1.0/l6
        sphi6 = -BE6_x*t24  # sin(phi_6)
        cphi6 = BE6_y*t24  # cos(phi_6)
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
        a_strut6_0 = sphi6  # d elongation of strut6 / d z_0
        a_strut6_1 = -cphi6  # d elongation of strut6 / d z_1
        a_strut6_2 = b6y*cphi6*sa - cphi6*t15 - sphi6*t16 - sphi6*t17  # d elongation of strut6 / d z_2
        a_strut6_3 = cphi6*on61  # d elongation of strut6 / d z_3
        a_strut6_4 = cphi6*on62  # d elongation of strut6 / d z_4
        c_slider = 1.0/k_slider  # drive compliance 1/k_slider (m/N)
        c_link = 1.0/k_link  # link compliance 1/k_link (m/N)
        t25 = 1.0/k
        t26 = 1.0/(E0*SA)
        c_strut1 = l1*t26 + t25  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        c_strut2 = l2*t26 + t25  # compliance of strut 2 and its joint, l_2/(E0 SA) + 1/k (m/N)
        c_strut3 = l3*t26 + t25  # compliance of strut 3 and its joint, l_3/(E0 SA) + 1/k (m/N)
        c_strut4 = l4*t26 + t25  # compliance of strut 4 and its joint, l_4/(E0 SA) + 1/k (m/N)
        c_strut5 = l5*t26 + t25  # compliance of strut 5 and its joint, l_5/(E0 SA) + 1/k (m/N)
        c_strut6 = l6*t26 + t25  # compliance of strut 6 and its joint, l_6/(E0 SA) + 1/k (m/N)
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
        out_rows[45, i] = a_strut6_0
        out_rows[46, i] = a_strut6_1
        out_rows[47, i] = a_strut6_2
        out_rows[48, i] = a_strut6_3
        out_rows[49, i] = a_strut6_4
        out_compliance[0, i] = c_slider
        out_compliance[1, i] = c_slider
        out_compliance[2, i] = c_link
        out_compliance[3, i] = c_link
        out_compliance[4, i] = c_strut1
        out_compliance[5, i] = c_strut2
        out_compliance[6, i] = c_strut3
        out_compliance[7, i] = c_strut4
        out_compliance[8, i] = c_strut5
        out_compliance[9, i] = c_strut6


@njit(parallel=True, cache=True, error_model="numpy")
def elastic_mass(p, theta, out_M):
    """The consistent mass matrix of the elastic model in z = (dx, dy, d_alpha, s1, s2) (kg, kg m, kg m^2): every moving body's kinetic energy for the motion of z, each body on its pivot (MODEL.md, Vibration).

    Operations per sample of the emitted expressions: 468 additions, 757 multiplications, 22 divisions, 8 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (92,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        t10 = b6x*ca - b6y*sa
        rB6_x = t10  # R b_6: B_6 - A in the base frame (m)
        t11 = b6x*sa + b6y*ca
        rB6_y = t11  # R b_6: B_6 - A in the base frame (m)
        B6_x = rB6_x + x  # position of strut 6's platform joint B_6 (m)
        B6_y = rB6_y + y  # position of strut 6's platform joint B_6 (m)
        # Eq. 2
        t12 = (0.5)*d
        sb1 = (t12 + x)/L1  # sin(beta_1)
        t13 = (sb1*sb1)
        cb1 = math.sqrt(1.0 - t13)  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t12 + x)/L2  # sin(beta_2)
        t14 = (sb2*sb2)
        cb2 = math.sqrt(1.0 - t14)  # cos(beta_2) > 0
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
        E5_x = a5x - on51*t12 + on52*t12  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        E6_x = a6x - on61*t12 + on62*t12  # upper joint E_6 of strut 6 (m)
        E6_y = a6y + on61*q1 + on62*q2  # upper joint E_6 of strut 6 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        t15 = (BE1_x*BE1_x)
        t16 = (BE1_y*BE1_y)
        l1 = math.sqrt(t15 + t16)  # strut 1 length (m)
        # Eq. 3
        t17 = 1.0/l1
        sphi1 = -BE1_x*t17  # sin(phi_1)
        cphi1 = BE1_y*t17  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        t18 = (BE2_x*BE2_x)
        t19 = (BE2_y*BE2_y)
        l2 = math.sqrt(t18 + t19)  # strut 2 length (m)
        # Eq. 3
        t20 = 1.0/l2
        sphi2 = -BE2_x*t20  # sin(phi_2)
        cphi2 = BE2_y*t20  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        t21 = (BE3_x*BE3_x)
        t22 = (BE3_y*BE3_y)
        l3 = math.sqrt(t21 + t22)  # strut 3 length (m)
        # Eq. 3
        t23 = 1.0/l3
        sphi3 = -BE3_x*t23  # sin(phi_3)
        cphi3 = BE3_y*t23  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        t24 = (BE4_x*BE4_x)
        t25 = (BE4_y*BE4_y)
        l4 = math.sqrt(t24 + t25)  # strut 4 length (m)
        # Eq. 3
        t26 = 1.0/l4
        sphi4 = -BE4_x*t26  # sin(phi_4)
        cphi4 = BE4_y*t26  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        t27 = (BE5_x*BE5_x)
        t28 = (BE5_y*BE5_y)
        l5 = math.sqrt(t27 + t28)  # strut 5 length (m)
        # Eq. 3
        t29 = 1.0/l5
        sphi5 = -BE5_x*t29  # sin(phi_5)
        cphi5 = BE5_y*t29  # cos(phi_5)
        BE6_x = -B6_x + E6_x  # E_6 - B6 (m)
        BE6_y = -B6_y + E6_y  # E_6 - B6 (m)
        # Eqs. 6-8
        t30 = (BE6_x*BE6_x)
        t31 = (BE6_y*BE6_y)
        l6 = math.sqrt(t30 + t31)  # strut 6 length (m)
        # Eq. 3
        t32 = 1.0/l6
        sphi6 = -BE6_x*t32  # sin(phi_6)
        cphi6 = BE6_y*t32  # cos(phi_6)
        # vibration
        t33 = I21/(L1*L1)
        t34 = I22/(L2*L2)
        t35 = 1.0/(l1*l1*l1*l1)
        t36 = t16*t35
        t37 = 1.0/(l2*l2*l2*l2)
        t38 = t19*t37
        t39 = 1.0/(l3*l3*l3*l3)
        t40 = t22*t39
        t41 = 1.0/(l4*l4*l4*l4)
        t42 = t25*t41
        t43 = 1.0/(l5*l5*l5*l5)
        t44 = t28*t43
        t45 = 1.0/(l6*l6*l6*l6)
        t46 = t31*t45
        t47 = 1.0/(l1*l1)
        t48 = BE1_y*t47
        t49 = l12*m41
        t50 = 1.0/(l2*l2)
        t51 = BE2_y*t50
        t52 = l22*m42
        t53 = 1.0/(l3*l3)
        t54 = BE3_y*t53
        t55 = l32*m43
        t56 = 1.0/(l4*l4)
        t57 = BE4_y*t56
        t58 = l42*m44
        t59 = 1.0/(l5*l5)
        t60 = BE5_y*t59
        t61 = l52*m45
        t62 = 1.0/(l6*l6)
        t63 = BE6_y*t62
        t64 = l62*m46
        t65 = m41 + m42 + m43 + m44 + m45 + m46 + mN
        Mz_dx_dx = I31*t36 + I32*t38 + I33*t40 + I34*t42 + I35*t44 + I36*t46 + I41*t36 + I42*t38 + I43*t40 + I44*t42 + I45*t44 + I46*t46 + (cb1*cb1)*t33 + (cb2*cb2)*t34 - cphi1*t48*t49 - cphi2*t51*t52 - cphi3*t54*t55 - cphi4*t57*t58 - cphi5*t60*t61 - cphi6*t63*t64 + t65  # consistent mass of z, (dx, dx)
        t66 = (0.5)*l12
        t67 = cphi1*t66
        t68 = t47*t67
        t69 = BE1_x*t68
        t70 = sphi1*t66
        t71 = (0.5)*l22
        t72 = cphi2*t71
        t73 = t50*t72
        t74 = BE2_x*t73
        t75 = sphi2*t71
        t76 = (0.5)*l32
        t77 = cphi3*t76
        t78 = t53*t77
        t79 = BE3_x*t78
        t80 = sphi3*t76
        t81 = (0.5)*l42
        t82 = cphi4*t81
        t83 = t56*t82
        t84 = BE4_x*t83
        t85 = sphi4*t81
        t86 = (0.5)*l52
        t87 = cphi5*t86
        t88 = t59*t87
        t89 = BE5_x*t88
        t90 = sphi5*t86
        t91 = (0.5)*l62
        t92 = cphi6*t91
        t93 = t62*t92
        t94 = BE6_x*t93
        t95 = sphi6*t91
        t96 = BE1_y*t35
        t97 = BE1_x*t96
        t98 = I31*t97
        t99 = I41*t97
        t100 = BE2_y*t37
        t101 = BE2_x*t100
        t102 = I32*t101
        t103 = I42*t101
        t104 = BE3_y*t39
        t105 = BE3_x*t104
        t106 = I33*t105
        t107 = I43*t105
        t108 = BE4_y*t41
        t109 = BE4_x*t108
        t110 = I34*t109
        t111 = I44*t109
        t112 = BE5_y*t43
        t113 = BE5_x*t112
        t114 = I35*t113
        t115 = I45*t113
        t116 = BE6_y*t45
        t117 = BE6_x*t116
        t118 = I36*t117
        t119 = I46*t117
        t120 = cb1*sb1
        t121 = -t120*t33
        t122 = cb2*sb2
        t123 = -t122*t34
        Mz_dx_dy = m41*(-t48*t70 + t69) + m42*(-t51*t75 + t74) + m43*(-t54*t80 + t79) + m44*(-t57*t85 + t84) + m45*(-t60*t90 + t89) + m46*(-t63*t95 + t94) - t102 - t103 - t106 - t107 - t110 - t111 - t114 - t115 - t118 - t119 - t121 - t123 - t98 - t99  # consistent mass of z, (dx, dy)
        t124 = -t1
        t125 = t47*(-t0*t70 - t124*t67)
        t126 = -BE1_x*t0 - BE1_y*t1
        t127 = -t3
        t128 = t50*(-t127*t72 - t2*t75)
        t129 = -BE2_x*t2 - BE2_y*t3
        t130 = -t5
        t131 = t53*(-t130*t77 - t4*t80)
        t132 = -BE3_x*t4 - BE3_y*t5
        t133 = -t7
        t134 = t56*(-t133*t82 - t6*t85)
        t135 = -BE4_x*t6 - BE4_y*t7
        t136 = -t9
        t137 = t59*(-t136*t87 - t8*t90)
        t138 = -BE5_x*t8 - BE5_y*t9
        t139 = -t11
        t140 = t62*(-t10*t95 - t139*t92)
        t141 = -BE6_x*t10 - BE6_y*t11
        t142 = (0.5)*l0*mN
        t143 = t126*t96
        t144 = t100*t129
        t145 = t104*t132
        t146 = t108*t135
        t147 = t112*t138
        t148 = t116*t141
        Mz_dx_d_alpha = I31*t143 + I32*t144 + I33*t145 + I34*t146 + I35*t147 + I36*t148 + I41*t143 + I42*t144 + I43*t145 + I44*t146 + I45*t147 + I46*t148 - ca*t142 + m41*t124 + m41*(BE1_y*t125 - t126*t68) + m42*t127 + m42*(BE2_y*t128 - t129*t73) + m43*t130 + m43*(BE3_y*t131 - t132*t78) + m44*t133 + m44*(BE4_y*t134 - t135*t83) + m45*t136 + m45*(BE5_y*t137 - t138*t88) + m46*t139 + m46*(BE6_y*t140 - t141*t93)  # consistent mass of z, (dx, d_alpha)
        t149 = (0.5)*m31
        t150 = on11*t149
        t151 = l11*sphi1
        t152 = t151*t48
        t153 = (0.5)*m32
        t154 = on21*t153
        t155 = l21*sphi2
        t156 = t155*t51
        t157 = (0.5)*m33
        t158 = on31*t157
        t159 = l31*sphi3
        t160 = t159*t54
        t161 = (0.5)*m34
        t162 = on41*t161
        t163 = l41*sphi4
        t164 = t163*t57
        t165 = (0.5)*m35
        t166 = on51*t165
        t167 = l51*sphi5
        t168 = t167*t60
        t169 = (0.5)*m36
        t170 = on61*t169
        t171 = l61*sphi6
        t172 = t171*t63
        t173 = m41*t69
        t174 = m42*t74
        t175 = m43*t79
        t176 = m44*t84
        t177 = m45*t89
        t178 = m46*t94
        Mz_dx_s1 = (0.5)*m21*t120 - on11*t173 + on11*t98 + on11*t99 + on21*t102 + on21*t103 - on21*t174 + on31*t106 + on31*t107 - on31*t175 + on41*t110 + on41*t111 - on41*t176 + on51*t114 + on51*t115 - on51*t177 + on61*t118 + on61*t119 - on61*t178 + t121 + t150*t152 + t154*t156 + t158*t160 + t162*t164 + t166*t168 + t170*t172  # consistent mass of z, (dx, s1)
        t179 = on12*t149
        t180 = on22*t153
        t181 = on32*t157
        t182 = on42*t161
        t183 = on52*t165
        t184 = on62*t169
        Mz_dx_s2 = (0.5)*m22*t122 - on12*t173 + on12*t98 + on12*t99 + on22*t102 + on22*t103 - on22*t174 + on32*t106 + on32*t107 - on32*t175 + on42*t110 + on42*t111 - on42*t176 + on52*t114 + on52*t115 - on52*t177 + on62*t118 + on62*t119 - on62*t178 + t123 + t152*t179 + t156*t180 + t160*t181 + t164*t182 + t168*t183 + t172*t184  # consistent mass of z, (dx, s2)
        t185 = t13*t33
        t186 = t14*t34
        t187 = t15*t35
        t188 = I31*t187
        t189 = t18*t37
        t190 = I32*t189
        t191 = t21*t39
        t192 = I33*t191
        t193 = t24*t41
        t194 = I34*t193
        t195 = t27*t43
        t196 = I35*t195
        t197 = t30*t45
        t198 = I36*t197
        t199 = I41*t187
        t200 = I42*t189
        t201 = I43*t191
        t202 = I44*t193
        t203 = I45*t195
        t204 = I46*t197
        t205 = BE1_x*t47
        t206 = sphi1*t205
        t207 = BE2_x*t50
        t208 = sphi2*t207
        t209 = BE3_x*t53
        t210 = sphi3*t209
        t211 = BE4_x*t56
        t212 = sphi4*t211
        t213 = BE5_x*t59
        t214 = sphi5*t213
        t215 = BE6_x*t62
        t216 = sphi6*t215
        Mz_dy_dy = t185 + t186 + t188 + t190 + t192 + t194 + t196 + t198 + t199 + t200 + t201 + t202 + t203 + t204 + t206*t49 + t208*t52 + t210*t55 + t212*t58 + t214*t61 + t216*t64 + t65  # consistent mass of z, (dy, dy)
        t217 = BE1_x*t125
        t218 = t126*t47
        t219 = BE2_x*t128
        t220 = t129*t50
        t221 = BE3_x*t131
        t222 = t132*t53
        t223 = BE4_x*t134
        t224 = t135*t56
        t225 = BE5_x*t137
        t226 = t138*t59
        t227 = BE6_x*t140
        t228 = t141*t62
        t229 = BE1_x*t126*t35
        t230 = I31*t229
        t231 = I41*t229
        t232 = BE2_x*t129*t37
        t233 = I32*t232
        t234 = I42*t232
        t235 = BE3_x*t132*t39
        t236 = I33*t235
        t237 = I43*t235
        t238 = BE4_x*t135*t41
        t239 = I34*t238
        t240 = I44*t238
        t241 = BE5_x*t138*t43
        t242 = I35*t241
        t243 = I45*t241
        t244 = BE6_x*t141*t45
        t245 = I36*t244
        t246 = I46*t244
        Mz_dy_d_alpha = m41*t0 + m41*(-t217 - t218*t70) + m42*t2 + m42*(-t219 - t220*t75) + m43*t4 + m43*(-t221 - t222*t80) + m44*t6 + m44*(-t223 - t224*t85) + m45*t8 + m45*(-t225 - t226*t90) + m46*t10 + m46*(-t227 - t228*t95) - sa*t142 - t230 - t231 - t233 - t234 - t236 - t237 - t239 - t240 - t242 - t243 - t245 - t246  # consistent mass of z, (dy, d_alpha)
        t247 = l11*t206
        t248 = m41*t205*t70
        t249 = l21*t208
        t250 = m42*t207*t75
        t251 = l31*t210
        t252 = m43*t209*t80
        t253 = l41*t212
        t254 = m44*t211*t85
        t255 = l51*t214
        t256 = m45*t213*t90
        t257 = l61*t216
        t258 = m46*t215*t95
        Mz_dy_s1 = (0.5)*m21*t13 - on11*t188 - on11*t199 - on11*t248 - on21*t190 - on21*t200 - on21*t250 - on31*t192 - on31*t201 - on31*t252 - on41*t194 - on41*t202 - on41*t254 - on51*t196 - on51*t203 - on51*t256 - on61*t198 - on61*t204 - on61*t258 - t150*t247 - t154*t249 - t158*t251 - t162*t253 - t166*t255 - t170*t257 - t185  # consistent mass of z, (dy, s1)
        Mz_dy_s2 = (0.5)*m22*t14 - on12*t188 - on12*t199 - on12*t248 - on22*t190 - on22*t200 - on22*t250 - on32*t192 - on32*t201 - on32*t252 - on42*t194 - on42*t202 - on42*t254 - on52*t196 - on52*t203 - on52*t256 - on62*t198 - on62*t204 - on62*t258 - t179*t247 - t180*t249 - t181*t251 - t182*t253 - t183*t255 - t184*t257 - t186  # consistent mass of z, (dy, s2)
        t259 = (t126*t126)*t35
        t260 = (t129*t129)*t37
        t261 = (t132*t132)*t39
        t262 = (t135*t135)*t41
        t263 = (t138*t138)*t43
        t264 = (t141*t141)*t45
        Mz_d_alpha_d_alpha = I31*t259 + I32*t260 + I33*t261 + I34*t262 + I35*t263 + I36*t264 + I41*t259 + I42*t260 + I43*t261 + I44*t262 + I45*t263 + I46*t264 + IN + 2.0*m41*t125*t126 + m41*((t0*t0) + (t124*t124)) + 2.0*m42*t128*t129 + m42*((t127*t127) + (t2*t2)) + 2.0*m43*t131*t132 + m43*((t130*t130) + (t4*t4)) + 2.0*m44*t134*t135 + m44*((t133*t133) + (t6*t6)) + 2.0*m45*t137*t138 + m45*((t136*t136) + (t8*t8)) + 2.0*m46*t140*t141 + m46*((t10*t10) + (t139*t139))  # consistent mass of z, (d_alpha, d_alpha)
        t265 = m41*t217
        t266 = m42*t219
        t267 = m43*t221
        t268 = m44*t223
        t269 = m45*t225
        t270 = m46*t227
        t271 = t151*t218
        t272 = t155*t220
        t273 = t159*t222
        t274 = t163*t224
        t275 = t167*t226
        t276 = t171*t228
        Mz_d_alpha_s1 = on11*t230 + on11*t231 + on11*t265 + on21*t233 + on21*t234 + on21*t266 + on31*t236 + on31*t237 + on31*t267 + on41*t239 + on41*t240 + on41*t268 + on51*t242 + on51*t243 + on51*t269 + on61*t245 + on61*t246 + on61*t270 + t150*t271 + t154*t272 + t158*t273 + t162*t274 + t166*t275 + t170*t276  # consistent mass of z, (d_alpha, s1)
        Mz_d_alpha_s2 = on12*t230 + on12*t231 + on12*t265 + on22*t233 + on22*t234 + on22*t266 + on32*t236 + on32*t237 + on32*t267 + on42*t239 + on42*t240 + on42*t268 + on52*t242 + on52*t243 + on52*t269 + on62*t245 + on62*t246 + on62*t270 + t179*t271 + t180*t272 + t181*t273 + t182*t274 + t183*t275 + t184*t276  # consistent mass of z, (d_alpha, s2)
        t277 = (on11*on11)
        t278 = m31*t277
        t279 = (on21*on21)
        t280 = m32*t279
        t281 = (on31*on31)
        t282 = m33*t281
        t283 = (on41*on41)
        t284 = m34*t283
        t285 = (on51*on51)
        t286 = m35*t285
        t287 = (on61*on61)
        t288 = m36*t287
        Mz_s1_s1 = m11 - m21*t13 + m21 + t185 + t188*t277 + t190*t279 + t192*t281 + t194*t283 + t196*t285 + t198*t287 + t199*t277 + t200*t279 + t201*t281 + t202*t283 + t203*t285 + t204*t287 + t247*t278 + t249*t280 + t251*t282 + t253*t284 + t255*t286 + t257*t288 + t278 + t280 + t282 + t284 + t286 + t288  # consistent mass of z, (s1, s1)
        t289 = on11*on12
        t290 = m31*t289
        t291 = on21*on22
        t292 = m32*t291
        t293 = on31*on32
        t294 = m33*t293
        t295 = on41*on42
        t296 = m34*t295
        t297 = on51*on52
        t298 = m35*t297
        t299 = on61*on62
        t300 = m36*t299
        Mz_s1_s2 = t188*t289 + t190*t291 + t192*t293 + t194*t295 + t196*t297 + t198*t299 + t199*t289 + t200*t291 + t201*t293 + t202*t295 + t203*t297 + t204*t299 + t247*t290 + t249*t292 + t251*t294 + t253*t296 + t255*t298 + t257*t300 + t290 + t292 + t294 + t296 + t298 + t300  # consistent mass of z, (s1, s2)
        t301 = (on12*on12)
        t302 = m31*t301
        t303 = (on22*on22)
        t304 = m32*t303
        t305 = (on32*on32)
        t306 = m33*t305
        t307 = (on42*on42)
        t308 = m34*t307
        t309 = (on52*on52)
        t310 = m35*t309
        t311 = (on62*on62)
        t312 = m36*t311
        Mz_s2_s2 = m12 - m22*t14 + m22 + t186 + t188*t301 + t190*t303 + t192*t305 + t194*t307 + t196*t309 + t198*t311 + t199*t301 + t200*t303 + t201*t305 + t202*t307 + t203*t309 + t204*t311 + t247*t302 + t249*t304 + t251*t306 + t253*t308 + t255*t310 + t257*t312 + t302 + t304 + t306 + t308 + t310 + t312  # consistent mass of z, (s2, s2)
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
