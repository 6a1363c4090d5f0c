"""The compliant elements of the stiffness model: their elongation rows and compliances; the consistent mass of its coordinates.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements MODEL.md, Stiffness, Vibration and A family of machines (with Eqs. 1-8).

Template: derive/codegen/backends/numba/kernel_module.py
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'I21', 'I22', 'IN', 'm11', 'm12', 'm21', 'm22', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link', 'on11', 'on12', 'a1x', 'a1y', 'b1x', 'b1y', 'l11', 'l12', 'm31', 'm41', 'I31', 'I41', 'on21', 'on22', 'a2x', 'a2y', 'b2x', 'b2y', 'l21', 'l22', 'm32', 'm42', 'I32', 'I42')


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

    Operations per sample of the emitted expressions: 36 additions, 46 multiplications, 8 divisions, 4 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (44,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_rows : (30, N) float64, written: element rows, row-major (element, z)
    out_compliance : (6, N) float64, written: element compliances (m/N)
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
        # Eq. 2
        t6 = (0.5)*d
        sb1 = (t6 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t6 + x)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t6 + on12*t6  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t6 + on22*t6  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t7 = 1.0/l1
        sphi1 = -BE1_x*t7  # sin(phi_1)
        cphi1 = BE1_y*t7  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t8 = 1.0/l2
        sphi2 = -BE2_x*t8  # sin(phi_2)
        cphi2 = BE2_y*t8  # cos(phi_2)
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
        c_slider = 1.0/k_slider  # drive compliance 1/k_slider (m/N)
        c_link = 1.0/k_link  # link compliance 1/k_link (m/N)
        t9 = 1.0/k
        t10 = 1.0/(E0*SA)
        c_strut1 = l1*t10 + t9  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        c_strut2 = l2*t10 + t9  # compliance of strut 2 and its joint, l_2/(E0 SA) + 1/k (m/N)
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
        out_compliance[0, i] = c_slider
        out_compliance[1, i] = c_slider
        out_compliance[2, i] = c_link
        out_compliance[3, i] = c_link
        out_compliance[4, i] = c_strut1
        out_compliance[5, i] = c_strut2


@njit(parallel=True, cache=True, error_model="numpy")
def elastic_mass(p, theta, out_M):
    """The consistent mass matrix of the elastic model in z = (dx, dy, d_alpha, s1, s2) (kg, kg m, kg m^2): every moving body's kinetic energy for the motion of z, each body on its pivot (MODEL.md, Vibration).

    Operations per sample of the emitted expressions: 168 additions, 273 multiplications, 10 divisions, 4 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (44,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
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
        # Eq. 2
        t4 = (0.5)*d
        sb1 = (t4 + x)/L1  # sin(beta_1)
        t5 = (sb1*sb1)
        cb1 = math.sqrt(1.0 - t5)  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t4 + x)/L2  # sin(beta_2)
        t6 = (sb2*sb2)
        cb2 = math.sqrt(1.0 - t6)  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t4 + on12*t4  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t4 + on22*t4  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        t7 = (BE1_x*BE1_x)
        t8 = (BE1_y*BE1_y)
        l1 = math.sqrt(t7 + t8)  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        t10 = (BE2_x*BE2_x)
        t11 = (BE2_y*BE2_y)
        l2 = math.sqrt(t10 + t11)  # strut 2 length (m)
        # Eq. 3
        t12 = 1.0/l2
        sphi2 = -BE2_x*t12  # sin(phi_2)
        cphi2 = BE2_y*t12  # cos(phi_2)
        # vibration
        t13 = I21/(L1*L1)
        t14 = I22/(L2*L2)
        t15 = 1.0/(l1*l1*l1*l1)
        t16 = t15*t8
        t17 = 1.0/(l2*l2*l2*l2)
        t18 = t11*t17
        t19 = 1.0/(l1*l1)
        t20 = BE1_y*t19
        t21 = l12*m41
        t22 = 1.0/(l2*l2)
        t23 = BE2_y*t22
        t24 = l22*m42
        t25 = m41 + m42 + mN
        Mz_dx_dx = I31*t16 + I32*t18 + I41*t16 + I42*t18 + (cb1*cb1)*t13 + (cb2*cb2)*t14 - cphi1*t20*t21 - cphi2*t23*t24 + t25  # consistent mass of z, (dx, dx)
        t26 = (0.5)*l12
        t27 = cphi1*t26
        t28 = t19*t27
        t29 = BE1_x*t28
        t30 = sphi1*t26
        t31 = (0.5)*l22
        t32 = cphi2*t31
        t33 = t22*t32
        t34 = BE2_x*t33
        t35 = sphi2*t31
        t36 = BE1_y*t15
        t37 = BE1_x*t36
        t38 = I31*t37
        t39 = I41*t37
        t40 = BE2_y*t17
        t41 = BE2_x*t40
        t42 = I32*t41
        t43 = I42*t41
        t44 = cb1*sb1
        t45 = -t13*t44
        t46 = cb2*sb2
        t47 = -t14*t46
        Mz_dx_dy = m41*(-t20*t30 + t29) + m42*(-t23*t35 + t34) - t38 - t39 - t42 - t43 - t45 - t47  # consistent mass of z, (dx, dy)
        t48 = -t1
        t49 = t19*(-t0*t30 - t27*t48)
        t50 = -BE1_x*t0 - BE1_y*t1
        t51 = -t3
        t52 = t22*(-t2*t35 - t32*t51)
        t53 = -BE2_x*t2 - BE2_y*t3
        t54 = (0.5)*l0*mN
        t55 = t36*t50
        t56 = t40*t53
        Mz_dx_d_alpha = I31*t55 + I32*t56 + I41*t55 + I42*t56 - ca*t54 + m41*t48 + m41*(BE1_y*t49 - t28*t50) + m42*t51 + m42*(BE2_y*t52 - t33*t53)  # consistent mass of z, (dx, d_alpha)
        t57 = (0.5)*m31
        t58 = on11*t57
        t59 = l11*sphi1
        t60 = t20*t59
        t61 = (0.5)*m32
        t62 = on21*t61
        t63 = l21*sphi2
        t64 = t23*t63
        t65 = m41*t29
        t66 = m42*t34
        Mz_dx_s1 = (0.5)*m21*t44 + on11*t38 + on11*t39 - on11*t65 + on21*t42 + on21*t43 - on21*t66 + t45 + t58*t60 + t62*t64  # consistent mass of z, (dx, s1)
        t67 = on12*t57
        t68 = on22*t61
        Mz_dx_s2 = (0.5)*m22*t46 + on12*t38 + on12*t39 - on12*t65 + on22*t42 + on22*t43 - on22*t66 + t47 + t60*t67 + t64*t68  # consistent mass of z, (dx, s2)
        t69 = t13*t5
        t70 = t14*t6
        t71 = t15*t7
        t72 = I31*t71
        t73 = t10*t17
        t74 = I32*t73
        t75 = I41*t71
        t76 = I42*t73
        t77 = BE1_x*t19
        t78 = sphi1*t77
        t79 = BE2_x*t22
        t80 = sphi2*t79
        Mz_dy_dy = t21*t78 + t24*t80 + t25 + t69 + t70 + t72 + t74 + t75 + t76  # consistent mass of z, (dy, dy)
        t81 = BE1_x*t49
        t82 = t19*t50
        t83 = BE2_x*t52
        t84 = t22*t53
        t85 = BE1_x*t15*t50
        t86 = I31*t85
        t87 = I41*t85
        t88 = BE2_x*t17*t53
        t89 = I32*t88
        t90 = I42*t88
        Mz_dy_d_alpha = m41*t0 + m41*(-t30*t82 - t81) + m42*t2 + m42*(-t35*t84 - t83) - sa*t54 - t86 - t87 - t89 - t90  # consistent mass of z, (dy, d_alpha)
        t91 = l11*t78
        t92 = m41*t30*t77
        t93 = l21*t80
        t94 = m42*t35*t79
        Mz_dy_s1 = (0.5)*m21*t5 - on11*t72 - on11*t75 - on11*t92 - on21*t74 - on21*t76 - on21*t94 - t58*t91 - t62*t93 - t69  # consistent mass of z, (dy, s1)
        Mz_dy_s2 = (0.5)*m22*t6 - on12*t72 - on12*t75 - on12*t92 - on22*t74 - on22*t76 - on22*t94 - t67*t91 - t68*t93 - t70  # consistent mass of z, (dy, s2)
        t95 = t15*(t50*t50)
        t96 = t17*(t53*t53)
        Mz_d_alpha_d_alpha = I31*t95 + I32*t96 + I41*t95 + I42*t96 + IN + 2.0*m41*t49*t50 + m41*((t0*t0) + (t48*t48)) + 2.0*m42*t52*t53 + m42*((t2*t2) + (t51*t51))  # consistent mass of z, (d_alpha, d_alpha)
        t97 = m41*t81
        t98 = m42*t83
        t99 = t59*t82
        t100 = t63*t84
        Mz_d_alpha_s1 = on11*t86 + on11*t87 + on11*t97 + on21*t89 + on21*t90 + on21*t98 + t100*t62 + t58*t99  # consistent mass of z, (d_alpha, s1)
        Mz_d_alpha_s2 = on12*t86 + on12*t87 + on12*t97 + on22*t89 + on22*t90 + on22*t98 + t100*t68 + t67*t99  # consistent mass of z, (d_alpha, s2)
        t101 = (on11*on11)
        t102 = m31*t101
        t103 = (on21*on21)
        t104 = m32*t103
        Mz_s1_s1 = m11 - m21*t5 + m21 + t101*t72 + t101*t75 + t102*t91 + t102 + t103*t74 + t103*t76 + t104*t93 + t104 + t69  # consistent mass of z, (s1, s1)
        t105 = on11*on12
        t106 = m31*t105
        t107 = on21*on22
        t108 = m32*t107
        Mz_s1_s2 = t105*t72 + t105*t75 + t106*t91 + t106 + t107*t74 + t107*t76 + t108*t93 + t108  # consistent mass of z, (s1, s2)
        t109 = (on12*on12)
        t110 = m31*t109
        t111 = (on22*on22)
        t112 = m32*t111
        Mz_s2_s2 = m12 - m22*t6 + m22 + t109*t72 + t109*t75 + t110*t91 + t110 + t111*t74 + t111*t76 + t112*t93 + t112 + t70  # consistent mass of z, (s2, s2)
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
