"""Planar vector helpers: the z component of the cross product and the rotation by +90 degrees."""

import sympy as sp

#: E = [[0, -1], [1, 0]]: rotation by +90 degrees (Eq. 9).
E90 = sp.Matrix([[0, -1], [1, 0]])


def cross(a, b):
    """z component of the planar cross product a x b."""
    return a[0] * b[1] - a[1] * b[0]


def rotate90(v):
    """E v: rotation of a planar vector by +90 degrees."""
    return E90 * v
