"""The full per-sample chain in one pass.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49 and the minimum-norm force distribution.

Template: derive/codegen/backends/numba/kernel_module.py
Template: derive/codegen/backends/numba/family_pose_checks.py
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


#: Reason codes (those of ``pkmflex.engine.poses.REASONS``).
_NONFINITE, _ALPHA_RANGE, _UNREACHABLE, _ZERO_STRUT, _OFF_COLUMN, _BAD_RESULT, _TELESCOPIC = (
    1, 2, 3, 4, 5, 7, 8,
)  # fmt: skip


@njit(cache=True, error_model="numpy")
def pose_codes(P, q, cos_beta, lim, code):
    """Reason codes of the pose checks over a chunk of columns, in place.

    Parameters
    ----------
    P : (3, m) poses; q : (2 + n, m) joint coordinates q1, q2, l1, ..., ln (m);
    cos_beta : (2, m)
    lim : float64, the limits of ``machine.POSE_LIMITS`` (n struts)
    code : (m,) int8, 0 where no earlier check failed; written
    """
    n = q.shape[0] - 2
    top = lim[4]
    for j in range(P.shape[1]):
        x, alpha, q1, q2 = P[0, j], P[2, j], q[0, j], q[1, j]
        reach = (x > lim[0]) & (x < lim[1]) & (cos_beta[0, j] > 0.0)
        reach &= cos_beta[1, j] > 0.0
        finite, length, tele = True, True, True
        for k in range(n):
            length_k = q[2 + k, j]
            finite &= length_k < np.inf
            length &= length_k > lim[3]
            tele &= (length_k >= lim[6 + k]) & (length_k <= lim[6 + n + k])
        column = (lim[5] == 0.0) | ((q1 >= 0.0) & (q1 <= top) & (q2 >= 0.0) & (q2 <= top))
        # the first failing check gives the reason
        r = _TELESCOPIC if not tele else 0
        r = _OFF_COLUMN if not column else r
        r = _ZERO_STRUT if not length else r
        r = _BAD_RESULT if not finite else r
        r = _UNREACHABLE if not reach else r
        r = _ALPHA_RANGE if not (abs(alpha) <= lim[2]) else r
        code[j] = code[j] if code[j] != 0 else r


@njit(parallel=True, cache=True, error_model="numpy")
def full_chain(p, pd, pdd, fext, theta, w, out_tau, out_d_alpha, out_cond):
    """Inverse kinematics, Jacobian, generalized force Q, minimum-norm actuator forces tau (N) and angular deformation d_alpha (rad) in one pass, plus the Frobenius condition number of J_a^T J_a (>= cond2(J_a)^2).

    Operations per sample of the emitted expressions: 144 additions, 243 multiplications, 11 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (3,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_tau : (3, N) float64, written: tau1..tau3 (N), 0 for inactive actuators
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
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
    E0 = theta[14]
    SA = theta[15]
    k = theta[16]
    g = theta[17]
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
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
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
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        # Eq. 2
        t0 = 1.0/L1
        t1 = (0.5)*d
        sb1 = t0*(t1 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t2 = L1*cb1
        q1 = t2 + y  # slider 1 position (m)
        # Eq. 2
        t3 = 1.0/L2
        sb2 = t3*(-t1 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t4 = L2*cb2
        q2 = t4 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t1 + on12*t1  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t5 = 1.0/l1
        sphi1 = -BE1_x*t5  # sin(phi_1)
        cphi1 = BE1_y*t5  # cos(phi_1)
        # Eq. 9
        vB1_x = -alphad*rB1_y + xd  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        # Eq. 10
        t6 = 1.0/cb1
        t7 = sb1*xd
        t8 = cb1*yd - t7
        qd1 = t6*t8  # slider 1 rate (m/s)
        # Eq. 11
        t9 = t0*t6
        bd1 = t9*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t10 = 1.0/cb2
        t11 = sb2*xd
        t12 = cb2*yd - t11
        qd2 = t10*t12  # slider 2 rate (m/s)
        # Eq. 11
        t13 = t10*t3
        bd2 = t13*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 15
        t14 = sb1*t6
        J_q1_x = -t14  # dq1/dx (m/m)
        t15 = sb2*t10
        J_q2_x = -t15  # dq2/dx (m/m)
        t16 = on11*t14 + on12*t15
        J_l1_x = -cphi1*t16 + sphi1  # dl1/dx (m/m)
        t17 = on11 + on12
        t18 = t17 - 1.0
        J_l1_y = cphi1*t18  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        # Eq. 26
        t19 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t19 + xdd  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t19 + ydd  # acceleration of B1 (m/s^2)
        # Eq. 29
        t20 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t20*t7 + t9*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t21 = -ydd
        qdd1 = -bd1*sb1*(-t20*t8 + t6*yd) - bd1*xd - t14*xdd - t21  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t22 = 1.0/(cb2*cb2)
        bdd2 = bd2*t11*t22*t3 + t13*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t10*yd - t12*t22) - bd2*xd - t15*xdd - t21  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        # Eq. 30
        t23 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t23)  # d2 phi_1/dt2 (rad/s^2)
        # Eqs. 32-33
        t24 = g + qdd1
        F_slider1_y = -m11*t24  # inertial force on slider1 (N)
        t25 = g + qdd2
        F_slider2_y = -m12*t25  # inertial force on slider2 (N)
        # Eqs. 34-35
        t26 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t26 + t24)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t24*t26  # inertial moment on link1 about its pivot (N m)
        t27 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t27 + t25)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t25*t27  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t28 = (0.5)*(phid1*phid1)
        t29 = l11*t28
        t30 = (0.5)*l11
        t31 = phidd1*sphi1
        t32 = aE1_y + g
        F_upper1_y = -m31*(cphi1*t29 + t30*t31 + t32)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t30*t32  # inertial moment on upper1 about its pivot (N m)
        # Eqs. 38-39
        t33 = l12*t28
        t34 = (0.5)*l12
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t34 + sphi1*t33)  # inertial force on lower1 (N)
        t35 = aB1_y + g
        F_lower1_y = -m41*(-cphi1*t33 - t31*t34 + t35)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-sphi1*t34*t35 - t23*t34)  # inertial moment on lower1 about its pivot (N m)
        # Eqs. 40-41
        t36 = (0.5)*l0
        t37 = sa*t36
        t38 = ca*t36
        F_platform_x = -mN*(-alphadd*t38 + t19*t37 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t37 + g - t19*t38 - t21)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t37*(g + ydd) - t38*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t39 = t5*(M_lower1 + M_upper1)
        Q_x = F_link1_y*t14 + F_link2_y*t15 - F_lower1_x - F_platform_x + F_slider1_y*t14 + F_slider2_y*t15 + F_upper1_y*t16 - M_link1*t9 - M_link2*t13 - t39*(cphi1 + sphi1*t16)  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t17 + sphi1*t18*t39  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x - M_platform - t39*(-cphi1*rB1_y + rB1_x*sphi1)  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t40 = J_l1_x*w3
        N01 = J_l1_y*t40 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t40  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + w1 + w2  # J_a^T J_a, entry (1, 1)
        N12 = J_l1_a*J_l1_y*w3  # J_a^T J_a, entry (1, 2)
        N22 = (J_l1_a*J_l1_a)*w3  # J_a^T J_a, entry (2, 2)
        t41 = (N12*N12)
        t42 = N11*N22 - t41
        t43 = -N01*N22 + N02*N12
        t44 = N01*N12 - N02*N11
        detN = N00*t42 + N01*t43 + N02*t44  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t42  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t43  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t44  # (J_a^T J_a)^-1, entry (0, 2)
        t45 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t45)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t46 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t46)  # (J_a^T J_a)^-1, entry (2, 2)
        t47 = -Fx + Q_x
        t48 = -Fy + Q_y
        t49 = -Mz + Q_alpha
        lam0 = Ninv00*t47 + Ninv01*t48 + Ninv02*t49  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t47 + Ninv11*t48 + Ninv12*t49  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t47 + Ninv12*t48 + Ninv22*t49  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t41 + 2.0*t45 + 2.0*t46)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 45
        t50 = cphi1*g
        fs_upper1 = m31*(-aE1_y*cphi1 - t29 - t50)  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(aB1_x*sphi1 - aB1_y*cphi1 + t33 - t50)  # m41 s_1.(g - a_l) (N)
        u1 = ((0.5)*fs_lower1*l12 - fs_upper1*t30 - l1*tau3)/(E0*SA)  # axial deformation of strut 1 (m)
        # Eq. 48
        uJ1 = (-fs_lower1 - fs_upper1)/k  # deformation of joint 1 (m)
        # Eq. 49
        d_alpha = (u1 + uJ1)/J_l1_a  # angular deformation of the platform (rad)
        # outputs
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_d_alpha[0, i] = d_alpha
        out_cond[0, i] = cond_N


@njit(parallel=True, cache=True, error_model="numpy")
def deformation_chain(p, pd, pdd, fext, theta, w, out_tau, out_u, out_u_joint, out_U, out_d_alpha, out_cond):
    """As ``full_chain``, with the strut deformations u_i (m, Eq. 45), the joint deformations u^J_i (m, Eq. 48) and the compatibility U_i (m/rad, Eq. 44) under the minimum-norm forces, in one pass.

    Operations per sample of the emitted expressions: 144 additions, 243 multiplications, 11 divisions, 5 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (32,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (3,) float64, actuator activity weights (1 active, 0 inactive), joint order
    out_tau : (3, N) float64, written: tau1..tau3 (N), 0 for inactive actuators
    out_u : (1, N) float64, written: u1..u1 (m)
    out_u_joint : (1, N) float64, written: uJ1..uJ1 (m)
    out_U : (1, N) float64, written: U1..U1 (m/rad)
    out_d_alpha : (1, N) float64, written: d_alpha (rad)
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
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
    E0 = theta[14]
    SA = theta[15]
    k = theta[16]
    g = theta[17]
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
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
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
        rB1_x = b1x*ca - b1y*sa  # R b_1: B_1 - A in the base frame (m)
        rB1_y = b1x*sa + b1y*ca  # R b_1: B_1 - A in the base frame (m)
        B1_x = rB1_x + x  # position of strut 1's platform joint B_1 (m)
        B1_y = rB1_y + y  # position of strut 1's platform joint B_1 (m)
        # Eq. 2
        t0 = 1.0/L1
        t1 = (0.5)*d
        sb1 = t0*(t1 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t2 = L1*cb1
        q1 = t2 + y  # slider 1 position (m)
        # Eq. 2
        t3 = 1.0/L2
        sb2 = t3*(-t1 + x)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t4 = L2*cb2
        q2 = t4 + y  # slider 2 position (m)
        # Eq. 3
        E1_x = a1x - on11*t1 + on12*t1  # upper joint E_1 of strut 1 (m)
        E1_y = a1y + on11*q1 + on12*q2  # upper joint E_1 of strut 1 (m)
        BE1_x = -B1_x + E1_x  # E_1 - B1 (m)
        BE1_y = -B1_y + E1_y  # E_1 - B1 (m)
        # Eqs. 6-8
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t5 = 1.0/l1
        sphi1 = -BE1_x*t5  # sin(phi_1)
        cphi1 = BE1_y*t5  # cos(phi_1)
        # Eq. 9
        vB1_x = -alphad*rB1_y + xd  # velocity of B1 (m/s)
        vB1_y = alphad*rB1_x + yd  # velocity of B1 (m/s)
        # Eq. 10
        t6 = 1.0/cb1
        t7 = sb1*xd
        t8 = cb1*yd - t7
        qd1 = t6*t8  # slider 1 rate (m/s)
        # Eq. 11
        t9 = t0*t6
        bd1 = t9*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t10 = 1.0/cb2
        t11 = sb2*xd
        t12 = cb2*yd - t11
        qd2 = t10*t12  # slider 2 rate (m/s)
        # Eq. 11
        t13 = t10*t3
        bd2 = t13*xd  # d beta_2/dt (rad/s)
        # Eq. 9
        vE1_y = on11*qd1 + on12*qd2  # rate of E_1 (m/s)
        # Eq. 12
        ld1 = -cphi1*vB1_y + cphi1*vE1_y + sphi1*vB1_x  # strut 1 stretch rate (m/s)
        # Eq. 13
        phid1 = t5*(cphi1*vB1_x + sphi1*vB1_y - sphi1*vE1_y)  # d phi_1/dt (rad/s)
        # Eq. 15
        t14 = sb1*t6
        J_q1_x = -t14  # dq1/dx (m/m)
        t15 = sb2*t10
        J_q2_x = -t15  # dq2/dx (m/m)
        t16 = on11*t14 + on12*t15
        J_l1_x = -cphi1*t16 + sphi1  # dl1/dx (m/m)
        t17 = on11 + on12
        t18 = t17 - 1.0
        J_l1_y = cphi1*t18  # dl1/dy (m/m)
        J_l1_a = -cphi1*rB1_x - rB1_y*sphi1  # dl1/dalpha (m/rad)
        # Eq. 26
        t19 = (alphad*alphad)
        aB1_x = -alphadd*rB1_y - rB1_x*t19 + xdd  # acceleration of B1 (m/s^2)
        aB1_y = alphadd*rB1_x - rB1_y*t19 + ydd  # acceleration of B1 (m/s^2)
        # Eq. 29
        t20 = 1.0/(cb1*cb1)
        bdd1 = bd1*t0*t20*t7 + t9*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        t21 = -ydd
        qdd1 = -bd1*sb1*(-t20*t8 + t6*yd) - bd1*xd - t14*xdd - t21  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t22 = 1.0/(cb2*cb2)
        bdd2 = bd2*t11*t22*t3 + t13*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t10*yd - t12*t22) - bd2*xd - t15*xdd - t21  # slider 2 acceleration (m/s^2)
        # Eq. 31
        aE1_y = on11*qdd1 + on12*qdd2  # acceleration of E_1 (m/s^2)
        # Eq. 30
        t23 = aB1_x*cphi1
        phidd1 = t5*(-2.0*ld1*phid1 + sphi1*(aB1_y - aE1_y) + t23)  # d2 phi_1/dt2 (rad/s^2)
        # Eqs. 32-33
        t24 = g + qdd1
        F_slider1_y = -m11*t24  # inertial force on slider1 (N)
        t25 = g + qdd2
        F_slider2_y = -m12*t25  # inertial force on slider2 (N)
        # Eqs. 34-35
        t26 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t2 + bdd1*t26 + t24)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t24*t26  # inertial moment on link1 about its pivot (N m)
        t27 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t4 + bdd2*t27 + t25)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t25*t27  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t28 = (0.5)*(phid1*phid1)
        t29 = l11*t28
        t30 = (0.5)*l11
        t31 = phidd1*sphi1
        t32 = aE1_y + g
        F_upper1_y = -m31*(cphi1*t29 + t30*t31 + t32)  # inertial force on upper1 (N)
        M_upper1 = -I31*phidd1 - m31*sphi1*t30*t32  # inertial moment on upper1 about its pivot (N m)
        # Eqs. 38-39
        t33 = l12*t28
        t34 = (0.5)*l12
        F_lower1_x = -m41*(aB1_x - cphi1*phidd1*t34 + sphi1*t33)  # inertial force on lower1 (N)
        t35 = aB1_y + g
        F_lower1_y = -m41*(-cphi1*t33 - t31*t34 + t35)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-sphi1*t34*t35 - t23*t34)  # inertial moment on lower1 about its pivot (N m)
        # Eqs. 40-41
        t36 = (0.5)*l0
        t37 = sa*t36
        t38 = ca*t36
        F_platform_x = -mN*(-alphadd*t38 + t19*t37 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(-alphadd*t37 + g - t19*t38 - t21)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-t37*(g + ydd) - t38*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t39 = t5*(M_lower1 + M_upper1)
        Q_x = F_link1_y*t14 + F_link2_y*t15 - F_lower1_x - F_platform_x + F_slider1_y*t14 + F_slider2_y*t15 + F_upper1_y*t16 - M_link1*t9 - M_link2*t13 - t39*(cphi1 + sphi1*t16)  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y*t17 + sphi1*t18*t39  # generalized force on y (N)
        Q_alpha = F_lower1_x*rB1_y - F_lower1_y*rB1_x - M_platform - t39*(-cphi1*rB1_y + rB1_x*sphi1)  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2  # J_a^T J_a, entry (0, 0)
        t40 = J_l1_x*w3
        N01 = J_l1_y*t40 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        N02 = J_l1_a*t40  # J_a^T J_a, entry (0, 2)
        N11 = (J_l1_y*J_l1_y)*w3 + w1 + w2  # J_a^T J_a, entry (1, 1)
        N12 = J_l1_a*J_l1_y*w3  # J_a^T J_a, entry (1, 2)
        N22 = (J_l1_a*J_l1_a)*w3  # J_a^T J_a, entry (2, 2)
        t41 = (N12*N12)
        t42 = N11*N22 - t41
        t43 = -N01*N22 + N02*N12
        t44 = N01*N12 - N02*N11
        detN = N00*t42 + N01*t43 + N02*t44  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t42  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t43  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t44  # (J_a^T J_a)^-1, entry (0, 2)
        t45 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t45)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t46 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t46)  # (J_a^T J_a)^-1, entry (2, 2)
        t47 = -Fx + Q_x
        t48 = -Fy + Q_y
        t49 = -Mz + Q_alpha
        lam0 = Ninv00*t47 + Ninv01*t48 + Ninv02*t49  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t47 + Ninv11*t48 + Ninv12*t49  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t47 + Ninv12*t48 + Ninv22*t49  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0 + J_l1_y*lam1)  # force of actuator l1 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t41 + 2.0*t45 + 2.0*t46)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 45
        t50 = cphi1*g
        fs_upper1 = m31*(-aE1_y*cphi1 - t29 - t50)  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(aB1_x*sphi1 - aB1_y*cphi1 + t33 - t50)  # m41 s_1.(g - a_l) (N)
        u1 = ((0.5)*fs_lower1*l12 - fs_upper1*t30 - l1*tau3)/(E0*SA)  # axial deformation of strut 1 (m)
        # Eq. 48
        uJ1 = (-fs_lower1 - fs_upper1)/k  # deformation of joint 1 (m)
        # Eq. 49
        d_alpha = (u1 + uJ1)/J_l1_a  # angular deformation of the platform (rad)
        # outputs
        out_tau[0, i] = tau1
        out_tau[1, i] = tau2
        out_tau[2, i] = tau3
        out_u[0, i] = u1
        out_u_joint[0, i] = uJ1
        out_U[0, i] = J_l1_a
        out_d_alpha[0, i] = d_alpha
        out_cond[0, i] = cond_N
