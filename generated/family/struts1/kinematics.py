"""Position and velocity analysis: inverse kinematics and Jacobian.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-15.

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
def inverse_kinematics(p, theta, out_q, out_beta_sc, out_phi_sc):
    """Joint coordinates q = (q1, q2, l1) (m) and the sines and cosines of the link angles beta_i and strut angles phi_i from the pose (Eqs. 1-8).

    Operations per sample of the emitted expressions: 17 additions, 17 multiplications, 3 divisions, 3 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_q : (3, N) float64, written: joint coordinates (m)
    out_beta_sc : (4, N) float64, written: sin, cos of beta_1, beta_2
    out_phi_sc : (2, N) float64, written: sin, cos of phi_1..phi_1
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
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t1 = 1.0/l1
        sphi1 = -BE1_x*t1  # sin(phi_1)
        cphi1 = BE1_y*t1  # cos(phi_1)
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_beta_sc[0, i] = sb1
        out_beta_sc[1, i] = cb1
        out_beta_sc[2, i] = sb2
        out_beta_sc[3, i] = cb2
        out_phi_sc[0, i] = sphi1
        out_phi_sc[1, i] = cphi1


@njit(parallel=True, cache=True, error_model="numpy")
def jacobian(p, theta, out_J):
    """Jacobian J (3x3, row-major flat) with qdot = J pdot (Eqs. 9-15).

    Operations per sample of the emitted expressions: 22 additions, 23 multiplications, 5 divisions, 3 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_J : (9, N) float64, written: J row-major, rows q1, q2, l1; columns x, y, alpha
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
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t1 = 1.0/l1
        sphi1 = -BE1_x*t1  # sin(phi_1)
        cphi1 = BE1_y*t1  # cos(phi_1)
        # Eq. 15
        t2 = sb1/cb1
        J_q1_x = -t2  # dq1/dx (m/m)
        t3 = sb2/cb2
        J_q2_x = -t3  # dq2/dx (m/m)
        J_l1_x = -cphi1*(on11*t2 + on12*t3) + sphi1  # dl1/dx (m/m)
        J_l1_y = cphi1*(on11 + on12 - 1.0)  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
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
