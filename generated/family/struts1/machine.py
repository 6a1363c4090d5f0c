"""The machine description: the names and widths of the emitted kernels.

Emitted by ``derive/codegen/emit.py`` from ``derive/codegen/description.py`` (the derivation's
symbols, its position analysis and the catalog of kernels): do not edit; run ``make generate``.
Plain Python literals, no imports.

Template: derive/codegen/backends/numba/package.py
"""

#: The machine the kernels were derived for: 'paper' (MODEL.md), or 'struts<n>' (the family's
#: machines with n struts, anchors and platform points in theta).
MACHINE = "struts1"

#: Joint (actuator) coordinates in the kernels' row order.
JOINTS = ("q1", "q2", "l1")

#: The slider positions among JOINTS.
SLIDERS = ("q1", "q2")

#: The strut lengths among JOINTS.
STRUTS = ("l1",)

#: len(JOINTS).
N_JOINTS = 3

#: Platform pose coordinates p, in row order.
POSE = ("x", "y", "alpha")

#: len(POSE).
N_POSE = 3

#: External wrench on the platform at A (f_ext), in row order.
WRENCH = ("Fx", "Fy", "Mz")

#: The links A-D_i, in the order of SLIDERS (link i holds slider i).
LINKS = ("link1", "link2")

#: The link angles (beta_sc: sin, cos of each, in this order).
BETA = ("beta1", "beta2")

#: The strut angles (phi_sc: sin, cos of each, in this order).
PHI = ("phi1",)

#: For each strut, its upper joint, what that joint rides on and its lower joint (on the platform).
STRUT_ATTACHMENTS = {"l1": {"upper": "E1", "anchor": "theta", "lower": "B1"}}

#: Order of the parameter vector theta every kernel takes.
PARAMETERS = (
    "l0", "L1", "L2", "h", "H", "d", "I21", "I22", "IN", "m11", "m12", "m21", "m22", "mN", "E0",
    "SA", "k", "g", "k_slider", "k_link", "on11", "on12", "a1x", "a1y", "b1x", "b1y", "l11", "l12",
    "m31", "m41", "I31", "I41",
)

#: The rows of each batched input and of the activity weights w.
INPUT_ROWS = {
    "p": ("x", "y", "alpha"),
    "pdot": ("xd", "yd", "alphad"),
    "pddot": ("xdd", "ydd", "alphadd"),
    "f_ext": ("Fx", "Fy", "Mz"),
    "tau": ("tau1", "tau2", "tau3"),
    "w": ("w1", "w2", "w3"),
}

#: The kernels' argument name of an input where it differs from the name here; an output <name> is
#: the argument out_<name>.
ARGUMENTS = {"pdot": "pd", "pddot": "pdd", "f_ext": "fext"}

#: Outputs of dtype int8 (every other array is float64).
INT8_OUTPUTS = ("code",)

#: Every emitted kernel: its module of generated/, its layout ('columns': (rows, N) arrays; 'rows':
#: (N, rows) arrays as records), its inputs (name, rows) and outputs (name, rows, shape per sample
#: in the runtime's result, the name of each row), in call order.
KERNELS = {
    "inverse_kinematics": {
        "module": "kinematics",
        "layout": "columns",
        "inputs": (("p", 3), ("theta", 32)),
        "outputs": (
            ("q", 3, (3,), ("q1", "q2", "l1")),
            ("beta_sc", 4, (4,), ("sin_beta1", "cos_beta1", "sin_beta2", "cos_beta2")),
            ("phi_sc", 2, (2,), ("sin_phi1", "cos_phi1")),
        ),
    },
    "jacobian": {
        "module": "kinematics",
        "layout": "columns",
        "inputs": (("p", 3), ("theta", 32)),
        "outputs": (
            (
                "J",
                9,
                (3, 3),
                (
                    "J[q1,x]", "J[q1,y]", "J[q1,alpha]", "J[q2,x]", "J[q2,y]", "J[q2,alpha]",
                    "J[l1,x]", "J[l1,y]", "J[l1,alpha]",
                ),
            ),
        ),
    },
    "generalized_forces": {
        "module": "dynamics",
        "layout": "columns",
        "inputs": (("p", 3), ("pdot", 3), ("pddot", 3), ("theta", 32)),
        "outputs": (("Q", 3, (3,), ("Q[x]", "Q[y]", "Q[alpha]")),),
    },
    "mass_matrix": {
        "module": "dynamics",
        "layout": "columns",
        "inputs": (("p", 3), ("theta", 32)),
        "outputs": (
            (
                "M",
                9,
                (3, 3),
                (
                    "M[x,x]", "M[x,y]", "M[x,alpha]", "M[y,x]", "M[y,y]", "M[y,alpha]",
                    "M[alpha,x]", "M[alpha,y]", "M[alpha,alpha]",
                ),
            ),
        ),
    },
    "bias_forces": {
        "module": "dynamics",
        "layout": "columns",
        "inputs": (("p", 3), ("pdot", 3), ("theta", 32)),
        "outputs": (("C", 3, (3,), ("C[x]", "C[y]", "C[alpha]")),),
    },
    "gravity_forces": {
        "module": "dynamics",
        "layout": "columns",
        "inputs": (("p", 3), ("theta", 32)),
        "outputs": (("G", 3, (3,), ("G[x]", "G[y]", "G[alpha]")),),
    },
    "deformation": {
        "module": "deformation",
        "layout": "columns",
        "inputs": (("p", 3), ("pdot", 3), ("pddot", 3), ("tau", 3), ("theta", 32), ("w", 3)),
        "outputs": (
            ("u", 1, (1,), ("u[l1]",)),
            ("u_joint", 1, (1,), ("u_joint[l1]",)),
            ("U", 1, (1,), ("U[l1]",)),
            ("d_alpha", 1, (), ("d_alpha",)),
        ),
    },
    "full_chain": {
        "module": "chain",
        "layout": "columns",
        "inputs": (("p", 3), ("pdot", 3), ("pddot", 3), ("f_ext", 3), ("theta", 32), ("w", 3)),
        "outputs": (
            ("tau", 3, (3,), ("tau[q1]", "tau[q2]", "tau[l1]")),
            ("d_alpha", 1, (), ("d_alpha",)),
            ("cond", 1, (), ("cond",)),
        ),
    },
    "deformation_chain": {
        "module": "chain",
        "layout": "columns",
        "inputs": (("p", 3), ("pdot", 3), ("pddot", 3), ("f_ext", 3), ("theta", 32), ("w", 3)),
        "outputs": (
            ("tau", 3, (3,), ("tau[q1]", "tau[q2]", "tau[l1]")),
            ("u", 1, (1,), ("u[l1]",)),
            ("u_joint", 1, (1,), ("u_joint[l1]",)),
            ("U", 1, (1,), ("U[l1]",)),
            ("d_alpha", 1, (), ("d_alpha",)),
            ("cond", 1, (), ("cond",)),
        ),
    },
    "design_chain": {
        "module": "design",
        "layout": "columns",
        "inputs": (("p", 3), ("pdot", 3), ("pddot", 3), ("f_ext", 3), ("theta", 32), ("w", 3)),
        "outputs": (
            ("q", 3, (3,), ("q1", "q2", "l1")),
            ("cb", 2, (2,), ("cos_beta1", "cos_beta2")),
            ("tau", 3, (3,), ("tau[q1]", "tau[q2]", "tau[l1]")),
            ("tau_fx", 3, (3,), ("tau_fx[q1]", "tau_fx[q2]", "tau_fx[l1]")),
            ("d_alpha", 1, (), ("d_alpha",)),
            ("d_alpha_fx", 1, (), ("d_alpha_fx",)),
            ("cond", 1, (), ("cond",)),
        ),
    },
    "forward_dynamics": {
        "module": "forward",
        "layout": "columns",
        "inputs": (("p", 3), ("pdot", 3), ("tau", 3), ("f_ext", 3), ("theta", 32), ("w", 3)),
        "outputs": (
            ("pdd", 3, (3,), ("pdd[x]", "pdd[y]", "pdd[alpha]")),
            ("cond_M", 1, (), ("cond_M",)),
        ),
    },
    "redundancy_chain": {
        "module": "redundancy",
        "layout": "columns",
        "inputs": (("p", 3), ("pdot", 3), ("pddot", 3), ("f_ext", 3), ("theta", 32), ("w", 3)),
        "outputs": (
            ("tau", 3, (3,), ("tau[q1]", "tau[q2]", "tau[l1]")),
            (
                "P",
                6,
                (6,),
                ("P[q1,q1]", "P[q1,q2]", "P[q1,l1]", "P[q2,q2]", "P[q2,l1]", "P[l1,l1]"),
            ),
            ("a0", 1, (), ("a0",)),
            ("b", 1, (1,), ("b[l1]",)),
            ("cond", 1, (), ("cond",)),
        ),
    },
    "stiffness_elements": {
        "module": "stiffness",
        "layout": "columns",
        "inputs": (("p", 3), ("theta", 32)),
        "outputs": (
            (
                "rows",
                25,
                (5, 5),
                (
                    "rows[drive1,dx]", "rows[drive1,dy]", "rows[drive1,d_alpha]",
                    "rows[drive1,s1]", "rows[drive1,s2]", "rows[drive2,dx]", "rows[drive2,dy]",
                    "rows[drive2,d_alpha]", "rows[drive2,s1]", "rows[drive2,s2]", "rows[link1,dx]",
                    "rows[link1,dy]", "rows[link1,d_alpha]", "rows[link1,s1]", "rows[link1,s2]",
                    "rows[link2,dx]", "rows[link2,dy]", "rows[link2,d_alpha]", "rows[link2,s1]",
                    "rows[link2,s2]", "rows[strut1,dx]", "rows[strut1,dy]", "rows[strut1,d_alpha]",
                    "rows[strut1,s1]", "rows[strut1,s2]",
                ),
            ),
            ("compliance", 5, (5,), ("drive1", "drive2", "link1", "link2", "strut1")),
        ),
    },
    "elastic_mass": {
        "module": "stiffness",
        "layout": "columns",
        "inputs": (("p", 3), ("theta", 32)),
        "outputs": (
            (
                "M",
                25,
                (5, 5),
                (
                    "M[dx,dx]", "M[dx,dy]", "M[dx,d_alpha]", "M[dx,s1]", "M[dx,s2]", "M[dy,dx]",
                    "M[dy,dy]", "M[dy,d_alpha]", "M[dy,s1]", "M[dy,s2]", "M[d_alpha,dx]",
                    "M[d_alpha,dy]", "M[d_alpha,d_alpha]", "M[d_alpha,s1]", "M[d_alpha,s2]",
                    "M[s1,dx]", "M[s1,dy]", "M[s1,d_alpha]", "M[s1,s1]", "M[s1,s2]", "M[s2,dx]",
                    "M[s2,dy]", "M[s2,d_alpha]", "M[s2,s1]", "M[s2,s2]",
                ),
            ),
        ),
    },
}

#: The slots of the pose checks' limit vector lim, in order.
POSE_LIMITS = (
    "x_min",  # 0: d/2 - L2: x above it (link 2 within reach)
    "x_max",  # 1: L1 - d/2: x below it (link 1 within reach)
    "alpha_max",  # 2: |alpha| at most this (rad)
    "strut_min",  # 3: every strut longer than this (m)
    "column_top",  # 4: H - h: the top of a slider's range (m), with the column check
    "columns",  # 5: 1.0 with the column check (q1, q2 in [0, H - h]), 0.0 without
    "l1_lo",  # 6: max(l11, l12): l1 at least this (m), -inf unchecked
    "l1_hi",  # 7: l11 + l12: l1 at most this (m), inf unchecked
    "cond_max",  # 8: sqrt(cond) above it is flagged to confirm (inf: no check)
    "d_alpha_max",  # 9: |d_alpha| above it leaves the small-deformation model (rad)
    "l1_inv_scale",  # 10: 1 / max(l11, l12) (1/m), the scale of l1's strain
    "strain_max",  # 11: a strain bound above it leaves the small-deformation model
)

#: The reason codes the pose checks write; TO_CONFIRM is no reason.
REASON_CODES = {
    "NONFINITE": 1,
    "ALPHA_RANGE": 2,
    "UNREACHABLE": 3,
    "ZERO_STRUT": 4,
    "OFF_COLUMN": 5,
    "BAD_RESULT": 7,
    "TELESCOPIC": 8,
    "TO_CONFIRM": -1,
}
