"""Parameter sets the value tests run on, beside Table 1.

``ASYMMETRIC`` changes every field of Table 1 by its own factor, so that no two fields are
equal (left differs from right, every strut from every other) and ``g``, ``E0``, ``SA``, ``k``
differ from the defaults: a model that uses ``L1`` for ``L2``, ``I21`` for ``I22``, strut 1's
parts for strut 3's or a literal 9.8 for ``g`` gives other numbers here. It is physically
consistent: every inertia about its pivot is above the parallel-axis bound ``m r^2``, every
strut spans the paper's path within its two parts, and the sliders stay on their columns, so
it has no consistency finding. Its workspace contains the default box of
:func:`pkmflex.random_states`.
"""

import pkmflex as pf

TABLE_1 = pf.Parameters.paper()

ASYMMETRIC = pf.Parameters(
    l0=0.27,
    L1=1.23,
    L2=1.07,
    h=0.29,
    H=3.1,
    d=1.13,
    l11=1.04,
    l21=0.96,
    l31=1.9,
    l12=0.55,
    l22=0.47,
    l32=0.62,
    I21=112.3,
    I22=97.1,
    I31=23.9,
    I32=19.4,
    I33=81.7,
    I41=4.41,
    I42=3.93,
    I43=5.06,
    IN=10.87,
    m11=126.0,
    m12=113.0,
    m21=230.0,
    m22=205.0,
    m31=63.0,
    m32=57.0,
    m33=66.0,
    m41=21.0,
    m42=18.5,
    m43=23.0,
    mN=143.0,
    E0=1.93e11,
    SA=1.62e-3,
    k=7.3e7,
    g=9.81,
)

#: name -> parameter set, for ``pytest.mark.parametrize``.
SETS = {"table1": TABLE_1, "asymmetric": ASYMMETRIC}
