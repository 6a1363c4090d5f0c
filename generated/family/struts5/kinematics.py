"""Position and velocity analysis: inverse kinematics and Jacobian.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-15.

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
def inverse_kinematics(p, theta, out_q, out_beta_sc, out_phi_sc):
    """Joint coordinates q = (q1, q2, l1, l2, l3, l4, l5) (m) and the sines and cosines of the link angles beta_i and strut angles phi_i from the pose (Eqs. 1-8).

    Operations per sample of the emitted expressions: 61 additions, 65 multiplications, 7 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_q : (7, N) float64, written: joint coordinates (m)
    out_beta_sc : (4, N) float64, written: sin, cos of beta_1, beta_2
    out_phi_sc : (10, N) float64, written: sin, cos of phi_1..phi_5
    """
    L1 = theta[1]
    L2 = theta[2]
    d = theta[5]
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
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
        rB3_x = b3x*ca - b3y*sa  # R b_3: B_3 - A in the base frame (m)
        rB3_y = b3x*sa + b3y*ca  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        rB4_x = b4x*ca - b4y*sa  # R b_4: B_4 - A in the base frame (m)
        rB4_y = b4x*sa + b4y*ca  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
        rB5_x = b5x*ca - b5y*sa  # R b_5: B_5 - A in the base frame (m)
        rB5_y = b5x*sa + b5y*ca  # R b_5: B_5 - A in the base frame (m)
        B5_x = rB5_x + x  # position of strut 5's platform joint B_5 (m)
        B5_y = rB5_y + y  # position of strut 5's platform joint B_5 (m)
        # Eq. 2
        t0 = (0.5)*d
        sb1 = (t0 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t0 + x)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t0 + on12*t0  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t0 + on22*t0  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t0 + on32*t0  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t0 + on42*t0  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t0 + on52*t0  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t1 = 1.0/l1
        sphi1 = -BE1_x*t1  # sin(phi_1)
        cphi1 = BE1_y*t1  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t2 = 1.0/l2
        sphi2 = -BE2_x*t2  # sin(phi_2)
        cphi2 = BE2_y*t2  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t3 = 1.0/l3
        sphi3 = -BE3_x*t3  # sin(phi_3)
        cphi3 = BE3_y*t3  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t4 = 1.0/l4
        sphi4 = -BE4_x*t4  # sin(phi_4)
        cphi4 = BE4_y*t4  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t5 = 1.0/l5
        sphi5 = -BE5_x*t5  # sin(phi_5)
        cphi5 = BE5_y*t5  # cos(phi_5)
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_q[3, i] = l2
        out_q[4, i] = l3
        out_q[5, i] = l4
        out_q[6, i] = l5
        out_beta_sc[0, i] = sb1
        out_beta_sc[1, i] = cb1
        out_beta_sc[2, i] = sb2
        out_beta_sc[3, i] = cb2
        out_phi_sc[0, i] = sphi1
        out_phi_sc[1, i] = cphi1
        out_phi_sc[2, i] = sphi2
        out_phi_sc[3, i] = cphi2
        out_phi_sc[4, i] = sphi3
        out_phi_sc[5, i] = cphi3
        out_phi_sc[6, i] = sphi4
        out_phi_sc[7, i] = cphi4
        out_phi_sc[8, i] = sphi5
        out_phi_sc[9, i] = cphi5


@njit(parallel=True, cache=True, error_model="numpy")
def jacobian(p, theta, out_J):
    """Jacobian J (7x3, row-major flat) with qdot = J pdot (Eqs. 9-15).

    Operations per sample of the emitted expressions: 86 additions, 95 multiplications, 9 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (80,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_J : (21, N) float64, written: J row-major, rows q1, q2, l1, l2, l3, l4, l5; columns x, y, alpha
    """
    L1 = theta[1]
    L2 = theta[2]
    d = theta[5]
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
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        rB2_x = b2x*ca - b2y*sa  # R b_2: B_2 - A in the base frame (m)
        rB2_y = b2x*sa + b2y*ca  # R b_2: B_2 - A in the base frame (m)
        B2_x = rB2_x + x  # position of strut 2's platform joint B_2 (m)
        B2_y = rB2_y + y  # position of strut 2's platform joint B_2 (m)
        rB3_x = b3x*ca - b3y*sa  # R b_3: B_3 - A in the base frame (m)
        rB3_y = b3x*sa + b3y*ca  # R b_3: B_3 - A in the base frame (m)
        B3_x = rB3_x + x  # position of strut 3's platform joint B_3 (m)
        B3_y = rB3_y + y  # position of strut 3's platform joint B_3 (m)
        rB4_x = b4x*ca - b4y*sa  # R b_4: B_4 - A in the base frame (m)
        rB4_y = b4x*sa + b4y*ca  # R b_4: B_4 - A in the base frame (m)
        B4_x = rB4_x + x  # position of strut 4's platform joint B_4 (m)
        B4_y = rB4_y + y  # position of strut 4's platform joint B_4 (m)
        rB5_x = b5x*ca - b5y*sa  # R b_5: B_5 - A in the base frame (m)
        rB5_y = b5x*sa + b5y*ca  # R b_5: B_5 - A in the base frame (m)
        B5_x = rB5_x + x  # position of strut 5's platform joint B_5 (m)
        B5_y = rB5_y + y  # position of strut 5's platform joint B_5 (m)
        # Eq. 2
        t0 = (0.5)*d
        sb1 = (t0 + x)/L1  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        q1 = L1*cb1 + y  # slider 1 position (m)
        # Eq. 2
        sb2 = (-t0 + x)/L2  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        q2 = L2*cb2 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t0 + on12*t0  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        E2_x = a2x - on21*t0 + on22*t0  # upper joint E_2 of strut 2 (m)
        E2_y = a2y + on21*q1 + on22*q2  # upper joint E_2 of strut 2 (m)
        E3_x = a3x - on31*t0 + on32*t0  # upper joint E_3 of strut 3 (m)
        E3_y = a3y + on31*q1 + on32*q2  # upper joint E_3 of strut 3 (m)
        E4_x = a4x - on41*t0 + on42*t0  # upper joint E_4 of strut 4 (m)
        E4_y = a4y + on41*q1 + on42*q2  # upper joint E_4 of strut 4 (m)
        E5_x = a5x - on51*t0 + on52*t0  # upper joint E_5 of strut 5 (m)
        E5_y = a5y + on51*q1 + on52*q2  # upper joint E_5 of strut 5 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t1 = 1.0/l1
        sphi1 = -BE1_x*t1  # sin(phi_1)
        cphi1 = BE1_y*t1  # cos(phi_1)
        BE2_x = -B2_x + E2_x  # E_2 - B2 (m)
        BE2_y = -B2_y + E2_y  # E_2 - B2 (m)
        # Eqs. 6-8
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t2 = 1.0/l2
        sphi2 = -BE2_x*t2  # sin(phi_2)
        cphi2 = BE2_y*t2  # cos(phi_2)
        BE3_x = -B3_x + E3_x  # E_3 - B3 (m)
        BE3_y = -B3_y + E3_y  # E_3 - B3 (m)
        # Eqs. 6-8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t3 = 1.0/l3
        sphi3 = -BE3_x*t3  # sin(phi_3)
        cphi3 = BE3_y*t3  # cos(phi_3)
        BE4_x = -B4_x + E4_x  # E_4 - B4 (m)
        BE4_y = -B4_y + E4_y  # E_4 - B4 (m)
        # Eqs. 6-8
        l4 = math.sqrt((BE4_x*BE4_x) + (BE4_y*BE4_y))  # strut 4 length (m)
        # Eq. 3
        t4 = 1.0/l4
        sphi4 = -BE4_x*t4  # sin(phi_4)
        cphi4 = BE4_y*t4  # cos(phi_4)
        BE5_x = -B5_x + E5_x  # E_5 - B5 (m)
        BE5_y = -B5_y + E5_y  # E_5 - B5 (m)
        # Eqs. 6-8
        l5 = math.sqrt((BE5_x*BE5_x) + (BE5_y*BE5_y))  # strut 5 length (m)
        # Eq. 3
        t5 = 1.0/l5
        sphi5 = -BE5_x*t5  # sin(phi_5)
        cphi5 = BE5_y*t5  # cos(phi_5)
        # Eq. 15
        t6 = sb1/cb1
        J_q1_x = -t6  # dq1/dx (m/m)
        t7 = sb2/cb2
        J_q2_x = -t7  # dq2/dx (m/m)
        J_l1_x = -cphi1*(on11*t6 + on12*t7) + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*(on11 + on12 - 1.0)  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*(on21*t6 + on22*t7) + sphi2  # dl2/dx (m/m)
        J_l2_y = cphi2*(on21 + on22 - 1.0)  # dl2/dy (m/m)
        J_l2_a = -cphi2*rB2_x - rB2_y*sphi2  # dl2/dalpha (m/rad)
        J_l3_x = -cphi3*(on31*t6 + on32*t7) + sphi3  # dl3/dx (m/m)
        J_l3_y = cphi3*(on31 + on32 - 1.0)  # dl3/dy (m/m)
        J_l3_a = -cphi3*rB3_x - rB3_y*sphi3  # dl3/dalpha (m/rad)
        J_l4_x = -cphi4*(on41*t6 + on42*t7) + sphi4  # dl4/dx (m/m)
        J_l4_y = cphi4*(on41 + on42 - 1.0)  # dl4/dy (m/m)
        J_l4_a = -cphi4*rB4_x - rB4_y*sphi4  # dl4/dalpha (m/rad)
        J_l5_x = -cphi5*(on51*t6 + on52*t7) + sphi5  # dl5/dx (m/m)
        J_l5_y = cphi5*(on51 + on52 - 1.0)  # dl5/dy (m/m)
        J_l5_a = -cphi5*rB5_x - rB5_y*sphi5  # dl5/dalpha (m/rad)
        # outputs
        out_J[0, i] = J_q1_x
        out_J[1, i] = 1.0
        out_J[2, i] = 0.0
        out_J[3, i] = J_q2_x
        out_J[4, i] = 1.0
        out_J[5, i] = 0.0
        out_J[6, i] = J_l1_x
        out_J[7, i] = J_l1_y
        out_J[8, i] = J_l1_a
        out_J[9, i] = J_l2_x
        out_J[10, i] = J_l2_y
        out_J[11, i] = J_l2_a
        out_J[12, i] = J_l3_x
        out_J[13, i] = J_l3_y
        out_J[14, i] = J_l3_a
        out_J[15, i] = J_l4_x
        out_J[16, i] = J_l4_y
        out_J[17, i] = J_l4_a
        out_J[18, i] = J_l5_x
        out_J[19, i] = J_l5_y
        out_J[20, i] = J_l5_a
