"""The position-controlled stiffness model: Cartesian compliance, deflection and forces.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements MODEL.md, Stiffness (with Eqs. 1-49).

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
def compliance(p, theta, w, out_C, out_cond):
    """Cartesian compliance C (3x3, row-major flat) at A in (x, y, alpha): dp = C w for a wrench w = (Fx, Fy, Mz) the springs take up (m/N, 1/N, rad/(N m)); 0 along rigid directions. Plus the Frobenius condition number of J_a^T J_a.

    Operations per sample of the emitted expressions: 157 additions, 282 multiplications, 18 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_C : (9, N) float64, written: C row-major
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    E0 = theta[32]
    SA = theta[33]
    k = theta[34]
    k_slider = theta[36]
    k_link = theta[37]
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = -x
        B_x = -l0*sa - t0  # position of B (m)
        B_y = ca*l0 + y  # position of B (m)
        # Eq. 2
        t1 = (0.5)*d
        sb1 = (t1 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t0 - t1)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t1  # E_1 - B (m)
        t2 = -B_y + h
        BE1_y = q1 + t2  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t3 = 1.0/l1
        sphi1 = -BE1_x*t3  # sin(phi_1)
        cphi1 = BE1_y*t3  # cos(phi_1)
        BE2_x = -B_x + t1  # E_2 - B (m)
        BE2_y = q2 + t2  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t4 = 1.0/l2
        sphi2 = -BE2_x*t4  # sin(phi_2)
        cphi2 = BE2_y*t4  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t5 = 1.0/l3
        sphi3 = -BE3_x*t5  # sin(phi_3)
        cphi3 = BE3_y*t5  # cos(phi_3)
        # Eq. 15
        t6 = sb1/cb1
        J_q1_x = -t6  # dq1/dx (m/m)
        t7 = sb2/cb2
        J_q2_x = -t7  # dq2/dx (m/m)
        J_l1_x = -cphi1*t6 + sphi1  # dl1/dx (m/m)
        J_l1_a = l0*(-ca*sphi1 + cphi1*sa)  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t7 + sphi2  # dl2/dx (m/m)
        J_l2_a = l0*(-ca*sphi2 + cphi2*sa)  # dl2/dalpha (m/rad)
        J_l3_y = -cphi3  # dl3/dy (m/m)
        J_l3_a = l0*(-ca*sphi3 + cphi3*sa)  # dl3/dalpha (m/rad)
        # min-norm
        t8 = (J_l1_x*J_l1_x)
        t9 = (J_l2_x*J_l2_x)
        t10 = (sphi3*sphi3)
        N00 = (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2 + t10*w5 + t8*w3 + t9*w4  # J_a^T J_a, entry (0, 0)
        t11 = sphi3*w5
        N01 = J_l3_y*t11 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        t12 = J_l1_a*J_l1_x
        t13 = J_l2_a*J_l2_x
        N02 = J_l3_a*t11 + t12*w3 + t13*w4  # J_a^T J_a, entry (0, 2)
        t14 = (J_l3_y*J_l3_y)
        N11 = t14*w5 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t15 = J_l3_a*J_l3_y
        N12 = t15*w5  # J_a^T J_a, entry (1, 2)
        t16 = (J_l1_a*J_l1_a)
        t17 = (J_l2_a*J_l2_a)
        t18 = (J_l3_a*J_l3_a)
        N22 = t16*w3 + t17*w4 + t18*w5  # J_a^T J_a, entry (2, 2)
        t19 = (N12*N12)
        t20 = N11*N22 - t19
        t21 = -N01*N22 + N02*N12
        t22 = N01*N12 - N02*N11
        detN = N00*t20 + N01*t21 + N02*t22  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t20  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t21  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t22  # (J_a^T J_a)^-1, entry (0, 2)
        t23 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t23)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t24 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t24)  # (J_a^T J_a)^-1, entry (2, 2)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t19 + 2.0*t23 + 2.0*t24)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # stiffness
        c_slider = 1.0/k_slider  # compliance of a slider drive 1/k_slider (m/N), 0 if rigid
        c_link = 1.0/k_link  # compliance of a link 1/k_link (m/N), 0 if rigid
        t25 = 1.0/k
        t26 = 1.0/(E0*SA)
        c_strut1 = l1*t26 + t25  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        c_strut2 = l2*t26 + t25  # compliance of strut 2 and its joint, l_2/(E0 SA) + 1/k (m/N)
        c_strut3 = l3*t26 + t25  # compliance of strut 3 and its joint, l_3/(E0 SA) + 1/k (m/N)
        t27 = c_link/(cb1*cb1)
        Cq1_uu = c_slider + t27  # chain 1 compliance, slider port (m/N)
        Cq1_ur = cphi1*t27  # chain 1 compliance, slider-strut coupling (m/N)
        Cq1_rr = c_strut1 + (cphi1*cphi1)*t27  # chain 1 compliance, strut port (m/N)
        kr1 = w3/Cq1_rr  # strut 1 port stiffness (N/m), 0 if absent
        t28 = c_link/(cb2*cb2)
        Cq2_uu = c_slider + t28  # chain 2 compliance, slider port (m/N)
        Cq2_ur = cphi2*t28  # chain 2 compliance, slider-strut coupling (m/N)
        Cq2_rr = c_strut2 + (cphi2*cphi2)*t28  # chain 2 compliance, strut port (m/N)
        kr2 = w4/Cq2_rr  # strut 2 port stiffness (N/m), 0 if absent
        kr3 = w5/c_strut3  # strut 3 port stiffness (N/m), 0 if absent
        Ks00 = kr1*t8 + kr2*t9 + kr3*t10  # strut stiffness K_s, entry (0, 0)
        t29 = kr3*sphi3
        Ks01 = J_l3_y*t29  # strut stiffness K_s, entry (0, 1)
        Ks02 = J_l3_a*t29 + kr1*t12 + kr2*t13  # strut stiffness K_s, entry (0, 2)
        Ks11 = kr3*t14  # strut stiffness K_s, entry (1, 1)
        Ks12 = kr3*t15  # strut stiffness K_s, entry (1, 2)
        Ks22 = kr1*t16 + kr2*t17 + kr3*t18  # strut stiffness K_s, entry (2, 2)
        t30 = Cq1_ur*kr1
        G1_x = w1*(-J_l1_x*t30 + J_q1_x)  # slider 1 port row, strut 1 eliminated
        G1_y = w1  # slider 1 port row, strut 1 eliminated
        G1_a = -J_l1_a*t30*w1  # slider 1 port row, strut 1 eliminated
        passive_q1 = 1.0 - w1  # 1 if slider 1 is passive
        dq1 = passive_q1 + w1*(-(Cq1_ur*Cq1_ur)*kr1 + Cq1_uu)  # slider 1 port compliance after strut 1 (m/N); 1 if passive
        t31 = Cq2_ur*kr2
        G2_x = w2*(-J_l2_x*t31 + J_q2_x)  # slider 2 port row, strut 2 eliminated
        G2_y = w2  # slider 2 port row, strut 2 eliminated
        G2_a = -J_l2_a*t31*w2  # slider 2 port row, strut 2 eliminated
        passive_q2 = 1.0 - w2  # 1 if slider 2 is passive
        dq2 = passive_q2 + w2*(-(Cq2_ur*Cq2_ur)*kr2 + Cq2_uu)  # slider 2 port compliance after strut 2 (m/N); 1 if passive
        adjKs00 = Ks11*Ks22 - (Ks12*Ks12)  # adjugate of K_s, entry (0, 0)
        adjKs01 = -Ks01*Ks22 + Ks02*Ks12  # adjugate of K_s, entry (0, 1)
        adjKs02 = Ks01*Ks12 - Ks02*Ks11  # adjugate of K_s, entry (0, 2)
        adjKs11 = Ks00*Ks22 - (Ks02*Ks02)  # adjugate of K_s, entry (1, 1)
        adjKs12 = -Ks00*Ks12 + Ks01*Ks02  # adjugate of K_s, entry (1, 2)
        adjKs22 = Ks00*Ks11 - (Ks01*Ks01)  # adjugate of K_s, entry (2, 2)
        detKs = Ks00*adjKs00 + Ks01*adjKs01 + Ks02*adjKs02  # det K_s
        nG_x = -G1_a*G2_y + G1_y*G2_a  # u x v of the slider rows
        nG_y = G1_a*G2_x - G1_x*G2_a  # u x v of the slider rows
        nG_a = G1_x*G2_y - G1_y*G2_x  # u x v of the slider rows
        t32 = -G1_a*Ks11 + G1_y*Ks12
        t33 = -G1_a*Ks12 + G1_y*Ks22
        Xu00 = -G1_a*t32 + G1_y*t33  # [u]x K_s [u]x^T, entry (0, 0)
        t34 = G1_a*Ks01
        t35 = G1_y*Ks02 - t34
        Xu01 = G1_a*t35 - G1_x*t33  # [u]x K_s [u]x^T, entry (0, 1)
        Xu02 = G1_x*t32 - G1_y*t35  # [u]x K_s [u]x^T, entry (0, 2)
        t36 = G1_a*Ks00 - G1_x*Ks02
        Xu11 = G1_a*t36 - G1_x*(G1_a*Ks02 - G1_x*Ks22)  # [u]x K_s [u]x^T, entry (1, 1)
        Xu12 = G1_x*(-G1_x*Ks12 + t34) - G1_y*t36  # [u]x K_s [u]x^T, entry (1, 2)
        Xu22 = G1_x*(G1_x*Ks11 - G1_y*Ks01) - G1_y*(G1_x*Ks01 - G1_y*Ks00)  # [u]x K_s [u]x^T, entry (2, 2)
        t37 = -G2_a*Ks11 + G2_y*Ks12
        t38 = -G2_a*Ks12 + G2_y*Ks22
        Xv00 = -G2_a*t37 + G2_y*t38  # [v]x K_s [v]x^T, entry (0, 0)
        t39 = G2_a*Ks01
        t40 = G2_y*Ks02 - t39
        Xv01 = G2_a*t40 - G2_x*t38  # [v]x K_s [v]x^T, entry (0, 1)
        Xv02 = G2_x*t37 - G2_y*t40  # [v]x K_s [v]x^T, entry (0, 2)
        t41 = G2_a*Ks00 - G2_x*Ks02
        Xv11 = G2_a*t41 - G2_x*(G2_a*Ks02 - G2_x*Ks22)  # [v]x K_s [v]x^T, entry (1, 1)
        Xv12 = G2_x*(-G2_x*Ks12 + t39) - G2_y*t41  # [v]x K_s [v]x^T, entry (1, 2)
        Xv22 = G2_x*(G2_x*Ks11 - G2_y*Ks01) - G2_y*(G2_x*Ks01 - G2_y*Ks00)  # [v]x K_s [v]x^T, entry (2, 2)
        t42 = dq1*dq2
        Cnum00 = Xu00*dq2 + Xv00*dq1 + adjKs00*t42 + (nG_x*nG_x)  # Delta C, numerator of the compliance, entry (0, 0)
        Cnum01 = Xu01*dq2 + Xv01*dq1 + adjKs01*t42 + nG_x*nG_y  # Delta C, numerator of the compliance, entry (0, 1)
        Cnum02 = Xu02*dq2 + Xv02*dq1 + adjKs02*t42 + nG_a*nG_x  # Delta C, numerator of the compliance, entry (0, 2)
        Cnum11 = Xu11*dq2 + Xv11*dq1 + adjKs11*t42 + (nG_y*nG_y)  # Delta C, numerator of the compliance, entry (1, 1)
        Cnum12 = Xu12*dq2 + Xv12*dq1 + adjKs12*t42 + nG_a*nG_y  # Delta C, numerator of the compliance, entry (1, 2)
        Cnum22 = Xu22*dq2 + Xv22*dq1 + adjKs22*t42 + (nG_a*nG_a)  # Delta C, numerator of the compliance, entry (2, 2)
        Delta = detKs*t42 + dq1*(G2_a*(G2_a*adjKs22 + G2_x*adjKs02 + G2_y*adjKs12) + G2_x*(G2_a*adjKs02 + G2_x*adjKs00 + G2_y*adjKs01) + G2_y*(G2_a*adjKs12 + G2_x*adjKs01 + G2_y*adjKs11)) + dq2*(G1_a*(G1_a*adjKs22 + G1_x*adjKs02 + G1_y*adjKs12) + G1_x*(G1_a*adjKs02 + G1_x*adjKs00 + G1_y*adjKs01) + G1_y*(G1_a*adjKs12 + G1_x*adjKs01 + G1_y*adjKs11)) + nG_a*(Ks02*nG_x + Ks12*nG_y + Ks22*nG_a) + nG_x*(Ks00*nG_x + Ks01*nG_y + Ks02*nG_a) + nG_y*(Ks01*nG_x + Ks11*nG_y + Ks12*nG_a)  # Delta >= 0, zero where the platform has a free direction
        inv_Delta = 1.0/Delta  # 1 / Delta
        C00 = Cnum00*inv_Delta  # Cartesian compliance C, entry (0, 0)
        C01 = Cnum01*inv_Delta  # Cartesian compliance C, entry (0, 1)
        C02 = Cnum02*inv_Delta  # Cartesian compliance C, entry (0, 2)
        C11 = Cnum11*inv_Delta  # Cartesian compliance C, entry (1, 1)
        C12 = Cnum12*inv_Delta  # Cartesian compliance C, entry (1, 2)
        C22 = Cnum22*inv_Delta  # Cartesian compliance C, entry (2, 2)
        # outputs
        out_C[0, i] = C00
        out_C[1, i] = C01
        out_C[2, i] = C02
        out_C[3, i] = C01
        out_C[4, i] = C11
        out_C[5, i] = C12
        out_C[6, i] = C02
        out_C[7, i] = C12
        out_C[8, i] = C22
        out_cond[0, i] = cond_N


@njit(parallel=True, cache=True, error_model="numpy")
def stiffness_matrix(p, theta, w, out_K):
    """Cartesian stiffness K = C^-1 (3x3, row-major flat; N/m, N, N m/rad), valid only without a rigid chain (an actuated slider with rigid drive and link).

    Operations per sample of the emitted expressions: 55 additions, 103 multiplications, 18 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_K : (9, N) float64, written: K row-major
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    E0 = theta[32]
    SA = theta[33]
    k = theta[34]
    k_slider = theta[36]
    k_link = theta[37]
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = -x
        B_x = -l0*sa - t0  # position of B (m)
        B_y = ca*l0 + y  # position of B (m)
        # Eq. 2
        t1 = (0.5)*d
        sb1 = (t1 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t0 - t1)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t1  # E_1 - B (m)
        t2 = -B_y + h
        BE1_y = q1 + t2  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t3 = 1.0/l1
        sphi1 = -BE1_x*t3  # sin(phi_1)
        cphi1 = BE1_y*t3  # cos(phi_1)
        BE2_x = -B_x + t1  # E_2 - B (m)
        BE2_y = q2 + t2  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t4 = 1.0/l2
        sphi2 = -BE2_x*t4  # sin(phi_2)
        cphi2 = BE2_y*t4  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t5 = 1.0/l3
        sphi3 = -BE3_x*t5  # sin(phi_3)
        cphi3 = BE3_y*t5  # cos(phi_3)
        # Eq. 15
        t6 = sb1/cb1
        J_q1_x = -t6  # dq1/dx (m/m)
        t7 = sb2/cb2
        J_q2_x = -t7  # dq2/dx (m/m)
        J_l1_x = -cphi1*t6 + sphi1  # dl1/dx (m/m)
        J_l1_a = l0*(-ca*sphi1 + cphi1*sa)  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t7 + sphi2  # dl2/dx (m/m)
        J_l2_a = l0*(-ca*sphi2 + cphi2*sa)  # dl2/dalpha (m/rad)
        J_l3_y = -cphi3  # dl3/dy (m/m)
        J_l3_a = l0*(-ca*sphi3 + cphi3*sa)  # dl3/dalpha (m/rad)
        # stiffness
        c_slider = 1.0/k_slider  # compliance of a slider drive 1/k_slider (m/N), 0 if rigid
        c_link = 1.0/k_link  # compliance of a link 1/k_link (m/N), 0 if rigid
        t8 = 1.0/k
        t9 = 1.0/(E0*SA)
        c_strut1 = l1*t9 + t8  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        c_strut2 = l2*t9 + t8  # compliance of strut 2 and its joint, l_2/(E0 SA) + 1/k (m/N)
        c_strut3 = l3*t9 + t8  # compliance of strut 3 and its joint, l_3/(E0 SA) + 1/k (m/N)
        t10 = c_link/(cb1*cb1)
        Cq1_uu = c_slider + t10  # chain 1 compliance, slider port (m/N)
        Cq1_ur = cphi1*t10  # chain 1 compliance, slider-strut coupling (m/N)
        Cq1_rr = c_strut1 + (cphi1*cphi1)*t10  # chain 1 compliance, strut port (m/N)
        kr1 = w3/Cq1_rr  # strut 1 port stiffness (N/m), 0 if absent
        t11 = c_link/(cb2*cb2)
        Cq2_uu = c_slider + t11  # chain 2 compliance, slider port (m/N)
        Cq2_ur = cphi2*t11  # chain 2 compliance, slider-strut coupling (m/N)
        Cq2_rr = c_strut2 + (cphi2*cphi2)*t11  # chain 2 compliance, strut port (m/N)
        kr2 = w4/Cq2_rr  # strut 2 port stiffness (N/m), 0 if absent
        kr3 = w5/c_strut3  # strut 3 port stiffness (N/m), 0 if absent
        Ks00 = (J_l1_x*J_l1_x)*kr1 + (J_l2_x*J_l2_x)*kr2 + kr3*(sphi3*sphi3)  # strut stiffness K_s, entry (0, 0)
        t12 = kr3*sphi3
        Ks01 = J_l3_y*t12  # strut stiffness K_s, entry (0, 1)
        t13 = J_l1_x*kr1
        t14 = J_l2_x*kr2
        Ks02 = J_l1_a*t13 + J_l2_a*t14 + J_l3_a*t12  # strut stiffness K_s, entry (0, 2)
        Ks11 = (J_l3_y*J_l3_y)*kr3  # strut stiffness K_s, entry (1, 1)
        Ks12 = J_l3_a*J_l3_y*kr3  # strut stiffness K_s, entry (1, 2)
        Ks22 = (J_l1_a*J_l1_a)*kr1 + (J_l2_a*J_l2_a)*kr2 + (J_l3_a*J_l3_a)*kr3  # strut stiffness K_s, entry (2, 2)
        G1_x = w1*(-Cq1_ur*t13 + J_q1_x)  # slider 1 port row, strut 1 eliminated
        G1_y = w1  # slider 1 port row, strut 1 eliminated
        G1_a = -Cq1_ur*J_l1_a*kr1*w1  # slider 1 port row, strut 1 eliminated
        passive_q1 = 1.0 - w1  # 1 if slider 1 is passive
        dq1 = passive_q1 + w1*(-(Cq1_ur*Cq1_ur)*kr1 + Cq1_uu)  # slider 1 port compliance after strut 1 (m/N); 1 if passive
        G2_x = w2*(-Cq2_ur*t14 + J_q2_x)  # slider 2 port row, strut 2 eliminated
        G2_y = w2  # slider 2 port row, strut 2 eliminated
        G2_a = -Cq2_ur*J_l2_a*kr2*w2  # slider 2 port row, strut 2 eliminated
        passive_q2 = 1.0 - w2  # 1 if slider 2 is passive
        dq2 = passive_q2 + w2*(-(Cq2_ur*Cq2_ur)*kr2 + Cq2_uu)  # slider 2 port compliance after strut 2 (m/N); 1 if passive
        t15 = 1.0/dq1
        t16 = 1.0/dq2
        t17 = G1_x*t15
        t18 = G2_x*t16
        t19 = G1_y*t17 + G2_y*t18 + Ks01
        t20 = G1_a*t17 + G2_a*t18 + Ks02
        t21 = G1_a*G1_y*t15 + G2_a*G2_y*t16 + Ks12
        # outputs
        out_K[0, i] = (G1_x*G1_x)*t15 + (G2_x*G2_x)*t16 + Ks00
        out_K[1, i] = t19
        out_K[2, i] = t20
        out_K[3, i] = t19
        out_K[4, i] = (G1_y*G1_y)*t15 + (G2_y*G2_y)*t16 + Ks11
        out_K[5, i] = t21
        out_K[6, i] = t20
        out_K[7, i] = t21
        out_K[8, i] = (G1_a*G1_a)*t15 + (G2_a*G2_a)*t16 + Ks22


@njit(parallel=True, cache=True, error_model="numpy")
def deflection(p, pd, pdd, fext, theta, w, out_dp, out_tau, out_link_force, out_slider_deviation, out_cond):
    """Platform displacement dp = C (Q_ext - Q) (m, m, rad) under the load the springs take up, the actuator forces, link tensions and slider deviations it needs, and the Frobenius condition number of J_a^T J_a.

    Operations per sample of the emitted expressions: 337 additions, 604 multiplications, 21 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_dp : (3, N) float64, written: dx, dy, d_alpha (m, m, rad)
    out_tau : (5, N) float64, written: tau1..tau5 (N), stiffness model, 0 for inactive actuators
    out_link_force : (2, N) float64, written: tensions of links 1, 2 (N)
    out_slider_deviation : (2, N) float64, written: slider deviations from the commanded positions (m)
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
    k_slider = theta[36]
    k_link = theta[37]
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
        F_upper1_y = -m31*(t44 + t48*t50 + t48*t51)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t44*t48  # inertial moment on upper1 about its pivot (N m)
        t52 = (0.5)*l21
        t53 = (phid2*phid2)
        t54 = cphi2*t53
        t55 = phidd2*sphi2
        F_upper2_y = -m32*(t45 + t52*t54 + t52*t55)  # inertial force on upper2 (N)
        M_upper2 = -I32*phidd2 - m32*sphi2*t45*t52  # inertial moment on upper2 about its pivot (N m)
        M_upper3 = -I33*phidd3 - 0.5*g*l31*m33*sphi3  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t56 = (0.5)*l12
        t57 = sphi1*t56
        t58 = cphi1*t56
        F_lower1_x = -m41*(aB_x - phidd1*t58 + t49*t57)  # inertial force on lower1 (N)
        t59 = aB_y + g
        F_lower1_y = -m41*(-t50*t56 - t51*t56 + t59)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB_x*t58 - t57*t59)  # inertial moment on lower1 about its pivot (N m)
        t60 = (0.5)*l22
        t61 = sphi2*t60
        t62 = cphi2*t60
        F_lower2_x = -m42*(aB_x - phidd2*t62 + t53*t61)  # inertial force on lower2 (N)
        F_lower2_y = -m42*(-t54*t60 - t55*t60 + t59)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB_x*t62 - t59*t61)  # inertial moment on lower2 about its pivot (N m)
        t63 = (0.5)*l32
        t64 = (phid3*phid3)*t63
        t65 = phidd3*t63
        F_lower3_x = -m43*(aB_x - cphi3*t65 + sphi3*t64)  # inertial force on lower3 (N)
        F_lower3_y = -m43*(-cphi3*t64 - sphi3*t65 + t59)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB_x*cphi3*t63 - sphi3*t59*t63)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        F_platform_x = -mN*((0.5)*t29 - 0.5*t30 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(g - t31 - 0.5*t32 - 0.5*t33)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-0.5*t1*(g + ydd) - 0.5*t2*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t66 = t9*(cphi1 + sphi1*t26)
        t67 = t10*(cphi2 + sphi2*t27)
        Q_x = F_link1_y*sb1*t12 + F_link2_y*sb2*t16 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t12 + F_slider2_y*sb2*t16 + F_upper1_y*sb1*t12 + F_upper2_y*sb2*t16 - M_link1*t15 - M_link2*t19 - M_lower1*t66 - M_lower2*t67 - M_lower3*t41 - M_upper1*t66 - M_upper2*t67 - M_upper3*t41  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y - F_upper2_y - M_lower3*t42 - M_upper3*t42  # generalized force on y (N)
        t68 = l0*t9*(ca*cphi1 + sa*sphi1)
        t69 = l0*t10*(ca*cphi2 + sa*sphi2)
        t70 = l0*t11*(ca*cphi3 + sa*sphi3)
        Q_alpha = F_lower1_x*t2 + F_lower1_y*t1 + F_lower2_x*t2 + F_lower2_y*t1 + F_lower3_x*t2 + F_lower3_y*t1 + M_lower1*t68 + M_lower2*t69 + M_lower3*t70 - M_platform + M_upper1*t68 + M_upper2*t69 + M_upper3*t70  # generalized force on alpha (N m)
        # min-norm
        t71 = (J_l1_x*J_l1_x)
        t72 = (J_l2_x*J_l2_x)
        t73 = (sphi3*sphi3)
        N00 = (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2 + t71*w3 + t72*w4 + t73*w5  # J_a^T J_a, entry (0, 0)
        t74 = sphi3*w5
        N01 = J_l3_y*t74 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        t75 = J_l1_a*J_l1_x
        t76 = J_l2_a*J_l2_x
        N02 = J_l3_a*t74 + t75*w3 + t76*w4  # J_a^T J_a, entry (0, 2)
        t77 = (J_l3_y*J_l3_y)
        N11 = t77*w5 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t78 = J_l3_a*J_l3_y
        N12 = t78*w5  # J_a^T J_a, entry (1, 2)
        t79 = (J_l1_a*J_l1_a)
        t80 = (J_l2_a*J_l2_a)
        t81 = (J_l3_a*J_l3_a)
        N22 = t79*w3 + t80*w4 + t81*w5  # J_a^T J_a, entry (2, 2)
        t82 = (N12*N12)
        t83 = N11*N22 - t82
        t84 = -N01*N22 + N02*N12
        t85 = N01*N12 - N02*N11
        detN = N00*t83 + N01*t84 + N02*t85  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t83  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t84  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t85  # (J_a^T J_a)^-1, entry (0, 2)
        t86 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t86)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t87 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t87)  # (J_a^T J_a)^-1, entry (2, 2)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t82 + 2.0*t86 + 2.0*t87)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # stiffness
        c_slider = 1.0/k_slider  # compliance of a slider drive 1/k_slider (m/N), 0 if rigid
        c_link = 1.0/k_link  # compliance of a link 1/k_link (m/N), 0 if rigid
        t88 = 1.0/k
        t89 = 1.0/(E0*SA)
        c_strut1 = l1*t89 + t88  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        c_strut2 = l2*t89 + t88  # compliance of strut 2 and its joint, l_2/(E0 SA) + 1/k (m/N)
        c_strut3 = l3*t89 + t88  # compliance of strut 3 and its joint, l_3/(E0 SA) + 1/k (m/N)
        t90 = c_link*t34
        Cq1_uu = c_slider + t90  # chain 1 compliance, slider port (m/N)
        Cq1_ur = cphi1*t90  # chain 1 compliance, slider-strut coupling (m/N)
        Cq1_rr = c_strut1 + (cphi1*cphi1)*t90  # chain 1 compliance, strut port (m/N)
        kr1 = w3/Cq1_rr  # strut 1 port stiffness (N/m), 0 if absent
        t91 = c_link*t35
        Cq2_uu = c_slider + t91  # chain 2 compliance, slider port (m/N)
        Cq2_ur = cphi2*t91  # chain 2 compliance, slider-strut coupling (m/N)
        Cq2_rr = c_strut2 + (cphi2*cphi2)*t91  # chain 2 compliance, strut port (m/N)
        kr2 = w4/Cq2_rr  # strut 2 port stiffness (N/m), 0 if absent
        kr3 = w5/c_strut3  # strut 3 port stiffness (N/m), 0 if absent
        Ks00 = kr1*t71 + kr2*t72 + kr3*t73  # strut stiffness K_s, entry (0, 0)
        t92 = kr3*sphi3
        Ks01 = J_l3_y*t92  # strut stiffness K_s, entry (0, 1)
        Ks02 = J_l3_a*t92 + kr1*t75 + kr2*t76  # strut stiffness K_s, entry (0, 2)
        Ks11 = kr3*t77  # strut stiffness K_s, entry (1, 1)
        Ks12 = kr3*t78  # strut stiffness K_s, entry (1, 2)
        Ks22 = kr1*t79 + kr2*t80 + kr3*t81  # strut stiffness K_s, entry (2, 2)
        t93 = Cq1_ur*kr1
        G1_x = w1*(-J_l1_x*t93 + J_q1_x)  # slider 1 port row, strut 1 eliminated
        G1_y = w1  # slider 1 port row, strut 1 eliminated
        G1_a = -J_l1_a*t93*w1  # slider 1 port row, strut 1 eliminated
        passive_q1 = 1.0 - w1  # 1 if slider 1 is passive
        dq1 = passive_q1 + w1*(-(Cq1_ur*Cq1_ur)*kr1 + Cq1_uu)  # slider 1 port compliance after strut 1 (m/N); 1 if passive
        t94 = Cq2_ur*kr2
        G2_x = w2*(-J_l2_x*t94 + J_q2_x)  # slider 2 port row, strut 2 eliminated
        G2_y = w2  # slider 2 port row, strut 2 eliminated
        G2_a = -J_l2_a*t94*w2  # slider 2 port row, strut 2 eliminated
        passive_q2 = 1.0 - w2  # 1 if slider 2 is passive
        dq2 = passive_q2 + w2*(-(Cq2_ur*Cq2_ur)*kr2 + Cq2_uu)  # slider 2 port compliance after strut 2 (m/N); 1 if passive
        adjKs00 = Ks11*Ks22 - (Ks12*Ks12)  # adjugate of K_s, entry (0, 0)
        adjKs01 = -Ks01*Ks22 + Ks02*Ks12  # adjugate of K_s, entry (0, 1)
        adjKs02 = Ks01*Ks12 - Ks02*Ks11  # adjugate of K_s, entry (0, 2)
        adjKs11 = Ks00*Ks22 - (Ks02*Ks02)  # adjugate of K_s, entry (1, 1)
        adjKs12 = -Ks00*Ks12 + Ks01*Ks02  # adjugate of K_s, entry (1, 2)
        adjKs22 = Ks00*Ks11 - (Ks01*Ks01)  # adjugate of K_s, entry (2, 2)
        detKs = Ks00*adjKs00 + Ks01*adjKs01 + Ks02*adjKs02  # det K_s
        nG_x = -G1_a*G2_y + G1_y*G2_a  # u x v of the slider rows
        nG_y = G1_a*G2_x - G1_x*G2_a  # u x v of the slider rows
        nG_a = G1_x*G2_y - G1_y*G2_x  # u x v of the slider rows
        t95 = -G1_a*Ks11 + G1_y*Ks12
        t96 = -G1_a*Ks12 + G1_y*Ks22
        Xu00 = -G1_a*t95 + G1_y*t96  # [u]x K_s [u]x^T, entry (0, 0)
        t97 = G1_a*Ks01
        t98 = G1_y*Ks02 - t97
        Xu01 = G1_a*t98 - G1_x*t96  # [u]x K_s [u]x^T, entry (0, 1)
        Xu02 = G1_x*t95 - G1_y*t98  # [u]x K_s [u]x^T, entry (0, 2)
        t99 = G1_a*Ks00 - G1_x*Ks02
        Xu11 = G1_a*t99 - G1_x*(G1_a*Ks02 - G1_x*Ks22)  # [u]x K_s [u]x^T, entry (1, 1)
        Xu12 = G1_x*(-G1_x*Ks12 + t97) - G1_y*t99  # [u]x K_s [u]x^T, entry (1, 2)
        Xu22 = G1_x*(G1_x*Ks11 - G1_y*Ks01) - G1_y*(G1_x*Ks01 - G1_y*Ks00)  # [u]x K_s [u]x^T, entry (2, 2)
        t100 = -G2_a*Ks11 + G2_y*Ks12
        t101 = -G2_a*Ks12 + G2_y*Ks22
        Xv00 = -G2_a*t100 + G2_y*t101  # [v]x K_s [v]x^T, entry (0, 0)
        t102 = G2_a*Ks01
        t103 = G2_y*Ks02 - t102
        Xv01 = G2_a*t103 - G2_x*t101  # [v]x K_s [v]x^T, entry (0, 1)
        Xv02 = G2_x*t100 - G2_y*t103  # [v]x K_s [v]x^T, entry (0, 2)
        t104 = G2_a*Ks00 - G2_x*Ks02
        Xv11 = G2_a*t104 - G2_x*(G2_a*Ks02 - G2_x*Ks22)  # [v]x K_s [v]x^T, entry (1, 1)
        Xv12 = G2_x*(-G2_x*Ks12 + t102) - G2_y*t104  # [v]x K_s [v]x^T, entry (1, 2)
        Xv22 = G2_x*(G2_x*Ks11 - G2_y*Ks01) - G2_y*(G2_x*Ks01 - G2_y*Ks00)  # [v]x K_s [v]x^T, entry (2, 2)
        t105 = dq1*dq2
        Cnum00 = Xu00*dq2 + Xv00*dq1 + adjKs00*t105 + (nG_x*nG_x)  # Delta C, numerator of the compliance, entry (0, 0)
        Cnum01 = Xu01*dq2 + Xv01*dq1 + adjKs01*t105 + nG_x*nG_y  # Delta C, numerator of the compliance, entry (0, 1)
        Cnum02 = Xu02*dq2 + Xv02*dq1 + adjKs02*t105 + nG_a*nG_x  # Delta C, numerator of the compliance, entry (0, 2)
        Cnum11 = Xu11*dq2 + Xv11*dq1 + adjKs11*t105 + (nG_y*nG_y)  # Delta C, numerator of the compliance, entry (1, 1)
        Cnum12 = Xu12*dq2 + Xv12*dq1 + adjKs12*t105 + nG_a*nG_y  # Delta C, numerator of the compliance, entry (1, 2)
        Cnum22 = Xu22*dq2 + Xv22*dq1 + adjKs22*t105 + (nG_a*nG_a)  # Delta C, numerator of the compliance, entry (2, 2)
        t106 = G2_a*adjKs22
        t107 = G2_x*adjKs02
        t108 = G2_y*adjKs12
        t109 = G2_a*adjKs02
        t110 = G2_x*adjKs00
        t111 = G2_y*adjKs01
        t112 = G2_a*adjKs12
        t113 = G2_x*adjKs01
        t114 = G2_y*adjKs11
        t115 = G1_a*adjKs22
        t116 = G1_x*adjKs02
        t117 = G1_y*adjKs12
        t118 = G1_a*adjKs02
        t119 = G1_x*adjKs00
        t120 = G1_y*adjKs01
        t121 = G1_a*adjKs12
        t122 = G1_x*adjKs01
        t123 = G1_y*adjKs11
        t124 = Ks02*nG_x + Ks12*nG_y + Ks22*nG_a
        t125 = Ks00*nG_x + Ks01*nG_y + Ks02*nG_a
        t126 = Ks01*nG_x + Ks11*nG_y + Ks12*nG_a
        Delta = detKs*t105 + dq1*(G2_a*(t106 + t107 + t108) + G2_x*(t109 + t110 + t111) + G2_y*(t112 + t113 + t114)) + dq2*(G1_a*(t115 + t116 + t117) + G1_x*(t118 + t119 + t120) + G1_y*(t121 + t122 + t123)) + nG_a*t124 + nG_x*t125 + nG_y*t126  # Delta >= 0, zero where the platform has a free direction
        inv_Delta = 1.0/Delta  # 1 / Delta
        C00 = Cnum00*inv_Delta  # Cartesian compliance C, entry (0, 0)
        C01 = Cnum01*inv_Delta  # Cartesian compliance C, entry (0, 1)
        C02 = Cnum02*inv_Delta  # Cartesian compliance C, entry (0, 2)
        C11 = Cnum11*inv_Delta  # Cartesian compliance C, entry (1, 1)
        C12 = Cnum12*inv_Delta  # Cartesian compliance C, entry (1, 2)
        C22 = Cnum22*inv_Delta  # Cartesian compliance C, entry (2, 2)
        Fq1_x = inv_Delta*(-G2_a*t126 + G2_y*t124 + dq2*t118 + dq2*t119 + dq2*t120)  # slider port 1: force per unit load x
        Fq1_y = inv_Delta*(G2_a*t125 - G2_x*t124 + dq2*t121 + dq2*t122 + dq2*t123)  # slider port 1: force per unit load y
        Fq1_a = inv_Delta*(G2_x*t126 - G2_y*t125 + dq2*t115 + dq2*t116 + dq2*t117)  # slider port 1: force per unit load a
        Fq2_x = inv_Delta*(G1_a*t126 - G1_y*t124 + dq1*t109 + dq1*t110 + dq1*t111)  # slider port 2: force per unit load x
        Fq2_y = inv_Delta*(-G1_a*t125 + G1_x*t124 + dq1*t112 + dq1*t113 + dq1*t114)  # slider port 2: force per unit load y
        Fq2_a = inv_Delta*(-G1_x*t126 + G1_y*t125 + dq1*t106 + dq1*t107 + dq1*t108)  # slider port 2: force per unit load a
        g_x = Fx - Q_x  # load the springs take up, Q_ext - Q (N)
        g_y = Fy - Q_y  # load the springs take up, Q_ext - Q (N)
        g_alpha = Mz - Q_alpha  # load the springs take up, Q_ext - Q (N m)
        dp_x = C00*g_x + C01*g_y + C02*g_alpha  # platform displacement dx (m)
        dp_y = C01*g_x + C11*g_y + C12*g_alpha  # platform displacement dy (m)
        dp_alpha = C02*g_x + C12*g_y + C22*g_alpha  # platform displacement dalpha (rad)
        fq1 = Fq1_a*g_alpha + Fq1_x*g_x + Fq1_y*g_y  # drive 1 tension (N), 0 if passive
        fq2 = Fq2_a*g_alpha + Fq2_x*g_x + Fq2_y*g_y  # drive 2 tension (N), 0 if passive
        fl1 = kr1*(-Cq1_ur*fq1 + J_l1_a*dp_alpha + J_l1_x*dp_x)  # strut 1 tension (N), 0 if absent
        fl2 = kr2*(-Cq2_ur*fq2 + J_l2_a*dp_alpha + J_l2_x*dp_x)  # strut 2 tension (N), 0 if absent
        fl3 = kr3*(J_l3_a*dp_alpha + J_l3_y*dp_y + dp_x*sphi3)  # strut 3 tension (N), 0 if absent
        tauK1 = -fq1  # force of actuator q1, stiffness model (N)
        tauK2 = -fq2  # force of actuator q2, stiffness model (N)
        tauK3 = -fl1  # force of actuator l1, stiffness model (N)
        tauK4 = -fl2  # force of actuator l2, stiffness model (N)
        tauK5 = -fl3  # force of actuator l3, stiffness model (N)
        T_link1 = t12*(-cphi1*fl1 - fq1)  # link 1 tension (N)
        s_dev1 = t12*(T_link1*c_link + cb1*dp_y - dp_x*sb1)  # slider 1 deviation from its commanded position (m)
        T_link2 = t16*(-cphi2*fl2 - fq2)  # link 2 tension (N)
        s_dev2 = t16*(T_link2*c_link + cb2*dp_y - dp_x*sb2)  # slider 2 deviation from its commanded position (m)
        # outputs
        out_dp[0, i] = dp_x
        out_dp[1, i] = dp_y
        out_dp[2, i] = dp_alpha
        out_tau[0, i] = tauK1
        out_tau[1, i] = tauK2
        out_tau[2, i] = tauK3
        out_tau[3, i] = tauK4
        out_tau[4, i] = tauK5
        out_link_force[0, i] = T_link1
        out_link_force[1, i] = T_link2
        out_slider_deviation[0, i] = s_dev1
        out_slider_deviation[1, i] = s_dev2
        out_cond[0, i] = cond_N


@njit(parallel=True, cache=True, error_model="numpy")
def weighted_deformation_chain(p, pd, pdd, fext, theta, w, out_tau, out_u, out_u_joint, out_U, out_d_alpha, out_cond):
    """As ``deformation_chain`` (minimum-norm forces, Eqs. 44-48), with the least squares of Eq. 49 weighted by the strut chain stiffnesses 1/(l_i/(E0 SA) + 1/k) (the force-controlled counterpart of the stiffness model).

    Operations per sample of the emitted expressions: 241 additions, 426 multiplications, 19 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_tau : (5, N) float64, written: tau1..tau5 (N), minimum norm
    out_u : (3, N) float64, written: u1..u3 (m)
    out_u_joint : (3, N) float64, written: uJ1..uJ3 (m)
    out_U : (3, N) float64, written: U1..U3 (m/rad)
    out_d_alpha : (1, N) float64, written: weighted d_alpha (rad)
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
        t87 = sphi3*w5
        N01 = J_l3_y*t87 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        t88 = J_l1_a*w3
        t89 = J_l2_a*w4
        N02 = J_l1_x*t88 + J_l2_x*t89 + J_l3_a*t87  # J_a^T J_a, entry (0, 2)
        N11 = (J_l3_y*J_l3_y)*w5 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t90 = J_l3_a*w5
        N12 = J_l3_y*t90  # J_a^T J_a, entry (1, 2)
        t91 = (J_l1_a*J_l1_a)*w3
        t92 = (J_l2_a*J_l2_a)*w4
        t93 = (J_l3_a*J_l3_a)*w5
        N22 = t91 + t92 + t93  # J_a^T J_a, entry (2, 2)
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
        # stiffness
        c_strut1 = l1*t104 + t105  # compliance of strut 1 and its joint, l_1/(E0 SA) + 1/k (m/N)
        c_strut2 = l2*t104 + t105  # compliance of strut 2 and its joint, l_2/(E0 SA) + 1/k (m/N)
        c_strut3 = l3*t104 + t105  # compliance of strut 3 and its joint, l_3/(E0 SA) + 1/k (m/N)
        # Eq. 49, weighted
        t107 = 1.0/c_strut1
        t108 = 1.0/c_strut2
        t109 = 1.0/c_strut3
        d_alpha_weighted = (t107*t88*(u1 + uJ1) + t108*t89*(u2 + uJ2) + t109*t90*(u3 + uJ3))/(t107*t91 + t108*t92 + t109*t93)  # angular deformation, least squares weighted by the strut chain stiffnesses (rad)
        # outputs
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_tau[3, i] = tau4
        out_tau[4, i] = tau5
        out_u[0, i] = u1
        out_u[1, i] = u2
        out_u[2, i] = u3
        out_u_joint[0, i] = uJ1
        out_u_joint[1, i] = uJ2
        out_u_joint[2, i] = uJ3
        out_U[0, i] = J_l1_a
        out_U[1, i] = J_l2_a
        out_U[2, i] = J_l3_a
        out_d_alpha[0, i] = d_alpha_weighted
        out_cond[0, i] = cond_N
