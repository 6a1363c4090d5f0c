"""The compliant elements of the stiffness model: their elongation rows and compliances; the consistent mass of its coordinates.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements MODEL.md, Stiffness, Vibration and A family of machines (with Eqs. 1-8).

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
def stiffness_elements(p, theta, out_rows, out_compliance):
    """Per element (the drives of sliders 1, 2, links 1, 2, then the struts), the row of its first-order elongation in z = (dx, dy, d_alpha, s1, s2) (m/m, m/rad) and its compliance (m/N; 0 if rigid): the equilibrium of the stiffness model is solved from them per sample.

    Operations per sample of the emitted expressions: 51 additions, 66 multiplications, 9 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_rows : (35, N) float64, written: element rows, row-major (element, z)
    out_compliance : (7, N) float64, written: element compliances (m/N)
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
        # Eq. 2
        t9 = (0.5)*d
        sb1 = (t9 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t9 + x)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t9 + on12*t9  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t9 + on22*t9  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t9 + on32*t9  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t10 = 1.0/l1
        sphi1 = -BE1_x*t10  # sin(phi_1)
        cphi1 = BE1_y*t10  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t11 = 1.0/l2
        sphi2 = -BE2_x*t11  # sin(phi_2)
        cphi2 = BE2_y*t11  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t12 = 1.0/l3
        sphi3 = -BE3_x*t12  # sin(phi_3)
        cphi3 = BE3_y*t12  # cos(phi_3)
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
        c_slider = 1.0/k_slider  # drive compliance 1/k_slider (m/N)
        c_link = 1.0/k_link  # link compliance 1/k_link (m/N)
        t13 = 1.0/k
        t14 = 1.0/(E0*SA)
        c_strut1 = l1*t14 + t13  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        c_strut2 = l2*t14 + t13  # compliance of strut 2 and its joint, l_2/(E0 SA) + 1/k (m/N)
        c_strut3 = l3*t14 + t13  # compliance of strut 3 and its joint, l_3/(E0 SA) + 1/k (m/N)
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
        out_compliance[0, i] = c_slider
        out_compliance[1, i] = c_slider
        out_compliance[2, i] = c_link
        out_compliance[3, i] = c_link
        out_compliance[4, i] = c_strut1
        out_compliance[5, i] = c_strut2
        out_compliance[6, i] = c_strut3


@njit(parallel=True, cache=True, error_model="numpy")
def elastic_mass(p, theta, out_M):
    """The consistent mass matrix of the elastic model in z = (dx, dy, d_alpha, s1, s2) (kg, kg m, kg m^2): every moving body's kinetic energy for the motion of z, each body on its pivot (MODEL.md, Vibration).

    Operations per sample of the emitted expressions: 243 additions, 394 multiplications, 13 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (56,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eq. 2
        t6 = (0.5)*d
        sb1 = (t6 + x)/L1  # sin(beta_1)
        t7 = (sb1*sb1)
        cb1 = math.sqrt(1.0 - t7)  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t6 + x)/L2  # sin(beta_2)
        t8 = (sb2*sb2)
        cb2 = math.sqrt(1.0 - t8)  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t6 + on12*t6  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t6 + on22*t6  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t6 + on32*t6  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        t9 = (BE1_x*BE1_x)
        t10 = (BE1_y*BE1_y)
        l1 = math.sqrt(t10 + t9)  # strut 1 length (m)
        # Eq. 3
        t11 = 1.0/l1
        sphi1 = -BE1_x*t11  # sin(phi_1)
        cphi1 = BE1_y*t11  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        t12 = (BE2_x*BE2_x)
        t13 = (BE2_y*BE2_y)
        l2 = math.sqrt(t12 + t13)  # strut 2 length (m)
        # Eq. 3
        t14 = 1.0/l2
        sphi2 = -BE2_x*t14  # sin(phi_2)
        cphi2 = BE2_y*t14  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        t15 = (BE3_x*BE3_x)
        t16 = (BE3_y*BE3_y)
        l3 = math.sqrt(t15 + t16)  # strut 3 length (m)
        # Eq. 3
        t17 = 1.0/l3
        sphi3 = -BE3_x*t17  # sin(phi_3)
        cphi3 = BE3_y*t17  # cos(phi_3)
        # vibration
        t18 = I21/(L1*L1)
        t19 = I22/(L2*L2)
        t20 = 1.0/(l1*l1*l1*l1)
        t21 = t10*t20
        t22 = 1.0/(l2*l2*l2*l2)
        t23 = t13*t22
        t24 = 1.0/(l3*l3*l3*l3)
        t25 = t16*t24
        t26 = 1.0/(l1*l1)
        t27 = BE1_y*t26
        t28 = l12*m41
        t29 = 1.0/(l2*l2)
        t30 = BE2_y*t29
        t31 = l22*m42
        t32 = 1.0/(l3*l3)
        t33 = BE3_y*t32
        t34 = l32*m43
        t35 = m41 + m42 + m43 + mN
        Mz_dx_dx = I31*t21 + I32*t23 + I33*t25 + I41*t21 + I42*t23 + I43*t25 + (cb1*cb1)*t18 + (cb2*cb2)*t19 - cphi1*t27*t28 - cphi2*t30*t31 - cphi3*t33*t34 + t35  # consistent mass of z, (dx, dx)
        t36 = (0.5)*l12
        t37 = cphi1*t36
        t38 = t26*t37
        t39 = BE1_x*t38
        t40 = sphi1*t36
        t41 = (0.5)*l22
        t42 = cphi2*t41
        t43 = t29*t42
        t44 = BE2_x*t43
        t45 = sphi2*t41
        t46 = (0.5)*l32
        t47 = cphi3*t46
        t48 = t32*t47
        t49 = BE3_x*t48
        t50 = sphi3*t46
        t51 = BE1_y*t20
        t52 = BE1_x*t51
        t53 = I31*t52
        t54 = I41*t52
        t55 = BE2_y*t22
        t56 = BE2_x*t55
        t57 = I32*t56
        t58 = I42*t56
        t59 = BE3_y*t24
        t60 = BE3_x*t59
        t61 = I33*t60
        t62 = I43*t60
        t63 = cb1*sb1
        t64 = -t18*t63
        t65 = cb2*sb2
        t66 = -t19*t65
        Mz_dx_dy = m41*(-t27*t40 + t39) + m42*(-t30*t45 + t44) + m43*(-t33*t50 + t49) - t53 - t54 - t57 - t58 - t61 - t62 - t64 - t66  # consistent mass of z, (dx, dy)
        t67 = -t1
        t68 = t26*(-t0*t40 - t37*t67)
        t69 = -BE1_x*t0 - BE1_y*t1
        t70 = -t3
        t71 = t29*(-t2*t45 - t42*t70)
        t72 = -BE2_x*t2 - BE2_y*t3
        t73 = -t5
        t74 = t32*(-t4*t50 - t47*t73)
        t75 = -BE3_x*t4 - BE3_y*t5
        t76 = (0.5)*l0*mN
        t77 = t51*t69
        t78 = t55*t72
        t79 = t59*t75
        Mz_dx_d_alpha = I31*t77 + I32*t78 + I33*t79 + I41*t77 + I42*t78 + I43*t79 - ca*t76 + m41*t67 + m41*(BE1_y*t68 - t38*t69) + m42*t70 + m42*(BE2_y*t71 - t43*t72) + m43*t73 + m43*(BE3_y*t74 - t48*t75)  # consistent mass of z, (dx, d_alpha)
        t80 = (0.5)*m31
        t81 = on11*t80
        t82 = l11*sphi1
        t83 = t27*t82
        t84 = (0.5)*m32
        t85 = on21*t84
        t86 = l21*sphi2
        t87 = t30*t86
        t88 = (0.5)*m33
        t89 = on31*t88
        t90 = l31*sphi3
        t91 = t33*t90
        t92 = m41*t39
        t93 = m42*t44
        t94 = m43*t49
        Mz_dx_s1 = (0.5)*m21*t63 + on11*t53 + on11*t54 - on11*t92 + on21*t57 + on21*t58 - on21*t93 + on31*t61 + on31*t62 - on31*t94 + t64 + t81*t83 + t85*t87 + t89*t91  # consistent mass of z, (dx, s1)
        t95 = on12*t80
        t96 = on22*t84
        t97 = on32*t88
        Mz_dx_s2 = (0.5)*m22*t65 + on12*t53 + on12*t54 - on12*t92 + on22*t57 + on22*t58 - on22*t93 + on32*t61 + on32*t62 - on32*t94 + t66 + t83*t95 + t87*t96 + t91*t97  # consistent mass of z, (dx, s2)
        t98 = t18*t7
        t99 = t19*t8
        t100 = t20*t9
        t101 = I31*t100
        t102 = t12*t22
        t103 = I32*t102
        t104 = t15*t24
        t105 = I33*t104
        t106 = I41*t100
        t107 = I42*t102
        t108 = I43*t104
        t109 = BE1_x*t26
        t110 = sphi1*t109
        t111 = BE2_x*t29
        t112 = sphi2*t111
        t113 = BE3_x*t32
        t114 = sphi3*t113
        Mz_dy_dy = t101 + t103 + t105 + t106 + t107 + t108 + t110*t28 + t112*t31 + t114*t34 + t35 + t98 + t99  # consistent mass of z, (dy, dy)
        t115 = BE1_x*t68
        t116 = t26*t69
        t117 = BE2_x*t71
        t118 = t29*t72
        t119 = BE3_x*t74
        t120 = t32*t75
        t121 = BE1_x*t20*t69
        t122 = I31*t121
        t123 = I41*t121
        t124 = BE2_x*t22*t72
        t125 = I32*t124
        t126 = I42*t124
        t127 = BE3_x*t24*t75
        t128 = I33*t127
        t129 = I43*t127
        Mz_dy_d_alpha = m41*t0 + m41*(-t115 - t116*t40) + m42*t2 + m42*(-t117 - t118*t45) + m43*t4 + m43*(-t119 - t120*t50) - sa*t76 - t122 - t123 - t125 - t126 - t128 - t129  # consistent mass of z, (dy, d_alpha)
        t130 = l11*t110
        t131 = m41*t109*t40
        t132 = l21*t112
        t133 = m42*t111*t45
        t134 = l31*t114
        t135 = m43*t113*t50
        Mz_dy_s1 = (0.5)*m21*t7 - on11*t101 - on11*t106 - on11*t131 - on21*t103 - on21*t107 - on21*t133 - on31*t105 - on31*t108 - on31*t135 - t130*t81 - t132*t85 - t134*t89 - t98  # consistent mass of z, (dy, s1)
        Mz_dy_s2 = (0.5)*m22*t8 - on12*t101 - on12*t106 - on12*t131 - on22*t103 - on22*t107 - on22*t133 - on32*t105 - on32*t108 - on32*t135 - t130*t95 - t132*t96 - t134*t97 - t99  # consistent mass of z, (dy, s2)
        t136 = t20*(t69*t69)
        t137 = t22*(t72*t72)
        t138 = t24*(t75*t75)
        Mz_d_alpha_d_alpha = I31*t136 + I32*t137 + I33*t138 + I41*t136 + I42*t137 + I43*t138 + IN + 2.0*m41*t68*t69 + m41*((t0*t0) + (t67*t67)) + 2.0*m42*t71*t72 + m42*((t2*t2) + (t70*t70)) + 2.0*m43*t74*t75 + m43*((t4*t4) + (t73*t73))  # consistent mass of z, (d_alpha, d_alpha)
        t139 = m41*t115
        t140 = m42*t117
        t141 = m43*t119
        t142 = t116*t82
        t143 = t118*t86
        t144 = t120*t90
        Mz_d_alpha_s1 = on11*t122 + on11*t123 + on11*t139 + on21*t125 + on21*t126 + on21*t140 + on31*t128 + on31*t129 + on31*t141 + t142*t81 + t143*t85 + t144*t89  # consistent mass of z, (d_alpha, s1)
        Mz_d_alpha_s2 = on12*t122 + on12*t123 + on12*t139 + on22*t125 + on22*t126 + on22*t140 + on32*t128 + on32*t129 + on32*t141 + t142*t95 + t143*t96 + t144*t97  # consistent mass of z, (d_alpha, s2)
        t145 = (on11*on11)
        t146 = m31*t145
        t147 = (on21*on21)
        t148 = m32*t147
        t149 = (on31*on31)
        t150 = m33*t149
        Mz_s1_s1 = m11 - m21*t7 + m21 + t101*t145 + t103*t147 + t105*t149 + t106*t145 + t107*t147 + t108*t149 + t130*t146 + t132*t148 + t134*t150 + t146 + t148 + t150 + t98  # consistent mass of z, (s1, s1)
        t151 = on11*on12
        t152 = m31*t151
        t153 = on21*on22
        t154 = m32*t153
        t155 = on31*on32
        t156 = m33*t155
        Mz_s1_s2 = t101*t151 + t103*t153 + t105*t155 + t106*t151 + t107*t153 + t108*t155 + t130*t152 + t132*t154 + t134*t156 + t152 + t154 + t156  # consistent mass of z, (s1, s2)
        t157 = (on12*on12)
        t158 = m31*t157
        t159 = (on22*on22)
        t160 = m32*t159
        t161 = (on32*on32)
        t162 = m33*t161
        Mz_s2_s2 = m12 - m22*t8 + m22 + t101*t157 + t103*t159 + t105*t161 + t106*t157 + t107*t159 + t108*t161 + t130*t158 + t132*t160 + t134*t162 + t158 + t160 + t162 + t99  # consistent mass of z, (s2, s2)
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
