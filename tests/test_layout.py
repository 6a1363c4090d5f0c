"""The copies between the users' rows and the kernels' columns, and the row views, against NumPy.

``layout.gather`` and ``layout.scatter`` copy a chunk each way and give the samples holding a
NaN or an inf a reason code, but only those without one yet; ``scatter`` writes -0.0 as 0.0.
Checked on chunks in the middle of a batch, for the widths the kernels use, for an input of one
row repeated along the chunk and for a non-contiguous input.
"""

import numpy as np
import pytest

from pkmflex.engine import layout

FLAG = 7


def _batch(n, k, seed):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(n, k))
    a[5, min(1, k - 1)] = np.nan
    a[9, k - 1] = np.inf
    a[12, 0] = -np.inf
    a[14] = -0.0
    return a


def _codes(m, seed):
    code = np.zeros(m, dtype=np.int8)
    code[np.random.default_rng(seed).integers(0, m, 5)] = 3  # reasons given earlier
    return code


@pytest.mark.parametrize("k", [1, 3, 5, 15])
def test_gather_copies_rows_into_columns_and_marks_what_is_not_finite(k):
    n, lo, m = 40, 4, 20
    a = _batch(n, k, seed=k)
    for given in (a, np.asfortranarray(a), a[:1].copy()):
        out = np.full((k, m), 99.0)
        code = _codes(m, seed=1)
        want_code = code.copy()
        rows = given[:1].repeat(m, axis=0) if given.shape[0] == 1 else given[lo : lo + m]
        bad = ~np.isfinite(rows).all(axis=1)
        want_code[bad & (want_code == 0)] = FLAG
        layout.gather(given, lo, out, code, FLAG)
        np.testing.assert_array_equal(out, rows.T)
        np.testing.assert_array_equal(code, want_code)
    assert (code == FLAG).sum() == 0  # the single row is finite


@pytest.mark.parametrize("k", sorted({1, 3, 5, 15, 21, *layout.UNROLLED_WIDTHS}))
def test_scatter_copies_columns_into_rows_without_negative_zeros(k):
    n, lo, m = 40, 6, 20
    buf = np.ascontiguousarray(_batch(m, k, seed=10 + k).T)
    out = np.full((n, k), 99.0)
    code = _codes(m, seed=2)
    want_code = code.copy()
    bad = ~np.isfinite(buf).all(axis=0)
    want_code[bad & (want_code == 0)] = FLAG
    layout.scatter(buf, out, lo, code, FLAG)
    np.testing.assert_array_equal(out[lo : lo + m], buf.T)
    assert not np.signbit(out[lo + 14]).any()  # -0.0 written as 0.0
    assert (out[:lo] == 99.0).all() and (out[lo + m :] == 99.0).all()
    np.testing.assert_array_equal(code, want_code)
    assert (code == FLAG).sum() >= 2  # some of the three non-finite samples had no reason


def test_mark_nonfinite_marks_only_samples_without_a_reason():
    buf = np.ones((2, 30))
    code = _codes(30, seed=3)
    layout.mark_nonfinite(buf, code, FLAG)
    assert (code == FLAG).sum() == 0
    buf[0, 4], buf[1, 8] = np.nan, -np.inf
    before = code.copy()
    layout.mark_nonfinite(buf, code, FLAG)
    want = before.copy()
    for j in (4, 8):
        want[j] = FLAG if before[j] == 0 else before[j]
    np.testing.assert_array_equal(code, want)


def test_scatter_unrolls_the_widths_of_the_machine_description():
    """scatter has unrolled copies for the kernels' most frequent output widths (a run-time
    width is 3-5x slower there); they are a constant of layout.py, for Numba's cache: it must
    cover the description's (one value, the pose, the struts, the joints)."""
    from pkmflex.model import machine

    missing = {1, machine.N_POSE, machine.N_STRUTS, machine.N_JOINTS} - set(layout.UNROLLED_WIDTHS)
    assert not missing, f"add copies for the widths {missing} to layout.scatter, UNROLLED_WIDTHS"


@pytest.mark.parametrize("k", [1, 3, 5, 7, 21])
def test_records_view_the_rows_in_place(k):
    """A record view is the same memory: field r of record j is a[j, r], and a write through the
    view is a write into the rows."""
    a = _batch(40, k, seed=4)[10:30]  # rows of a larger batch: C-contiguous, offset
    v = layout.records(a)
    assert v.shape == (20,) and np.shares_memory(v, a)
    fields = [v] if k == 1 else [v[f"f{r}"] for r in range(k)]
    for r, f in enumerate(fields):
        np.testing.assert_array_equal(f, a[:, r])
    fields[-1][3] = 123.0
    assert a[3, k - 1] == 123.0


def test_mark_rows_first_invalid_marks_and_finds_the_first_code():
    """Over a tuple of row arrays of different widths: every sample with a non-finite value in
    any of them and no reason yet is marked, and the first sample with any code is returned."""
    m = 30
    arrays = tuple(np.random.default_rng(k).normal(size=(m, k)) for k in (5, 1, 3))
    arrays[0][17, 4] = np.nan
    arrays[1][11, 0] = -np.inf
    arrays[2][25, 1] = np.inf
    code = np.zeros(m, dtype=np.int8)
    code[25] = 3  # a reason given earlier stays
    want = code.copy()
    want[[11, 17]] = FLAG
    assert layout.mark_rows_first_invalid(arrays, code, FLAG) == 11
    np.testing.assert_array_equal(code, want)
    clean = tuple(np.ones((m, k)) for k in (5, 1, 3))
    code = np.zeros(m, dtype=np.int8)
    assert layout.mark_rows_first_invalid(clean, code, FLAG) == -1
    assert not code.any()
    code[29] = 2
    assert layout.mark_rows_first_invalid(clean, code, FLAG) == 29
