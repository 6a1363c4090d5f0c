"""Position and velocity analysis: inverse kinematics and Jacobian.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-15.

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
def inverse_kinematics(p, theta, out_q, out_beta_sc, out_phi_sc):
    """Joint coordinates q = (q1, q2, l1, l2, l3) (m) and the sines and cosines of the link angles beta_i and strut angles phi_i from the pose (Eqs. 1-8).

    Operations per sample of the emitted expressions: 17 additions, 19 multiplications, 5 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_q : (5, N) float64, written: joint coordinates (m)
    out_beta_sc : (4, N) float64, written: sin, cos of beta_1, beta_2
    out_phi_sc : (6, N) float64, written: sin, cos of phi_1..phi_3
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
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
        # outputs
        out_q[0, i] = q1
        out_q[1, i] = q2
        out_q[2, i] = l1
        out_q[3, i] = l2
        out_q[4, i] = l3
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


@njit(parallel=True, cache=True, error_model="numpy")
def jacobian(p, theta, out_J):
    """Jacobian J (5x3, row-major flat) with qdot = J pdot (Eqs. 9-15).

    Operations per sample of the emitted expressions: 22 additions, 30 multiplications, 7 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    out_J : (15, N) float64, written: J row-major, rows q1, q2, l1, l2, l3; columns x, y, alpha
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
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
        # outputs
        out_J[0, i] = J_q1_x
        out_J[1, i] = 1.0
        out_J[2, i] = 0.0
        out_J[3, i] = J_q2_x
        out_J[4, i] = 1.0
        out_J[5, i] = 0.0
        out_J[6, i] = J_l1_x
        out_J[7, i] = 0.0
        out_J[8, i] = J_l1_a
        out_J[9, i] = J_l2_x
        out_J[10, i] = 0.0
        out_J[11, i] = J_l2_a
        out_J[12, i] = sphi3
        out_J[13, i] = J_l3_y
        out_J[14, i] = J_l3_a
