"""Accuracy of one chain against another, and what the compiler made of a kernel's loop."""

from __future__ import annotations

import re

import numpy as np

from .baselines import OUTPUT_NAMES


def compare(a, b):
    """``a`` against the reference ``b``, both ``(7, N)`` rows of :data:`OUTPUT_NAMES`.

    Returns (max over rows of max |a - b| / max |b|, elementwise max |a - b| / |b|, |b| there
    relative to its row's max, that row's name).
    """
    diff = np.abs(a - b)
    scale = np.abs(b).max(axis=1)
    normwise = float((diff.max(axis=1) / scale).max())
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(b != 0, diff / np.abs(b), np.where(diff == 0, 0.0, np.inf))
    r, i = np.unravel_index(np.argmax(rel), rel.shape)
    return normwise, float(rel[r, i]), float(abs(b[r, i]) / scale[r]), OUTPUT_NAMES[r]


_ARITH = r"(?:add|sub|mul|div|sqrt|max|min|v?fn?m(?:add|sub)\d*)"


def instruction_mix(dispatcher, args):
    """What the compiler made of ``dispatcher``'s loop: arithmetic instructions by register
    width (machine code), vector width and transcendental or power calls (LLVM IR).

    Cached code cannot be inspected, so the Python function is compiled again with the same
    options, without the cache.
    """
    import numba

    opts = {k: v for k, v in dispatcher.targetoptions.items() if k not in ("cache", "nopython")}
    fresh = numba.njit(**opts)(dispatcher.py_func)
    fresh(*args)
    asm = fresh.inspect_asm(fresh.signatures[0])
    ir = fresh.inspect_llvm(fresh.signatures[0])

    def count(pat):
        return len(re.findall(pat, asm, flags=re.M))

    # the arithmetic's vectors (an interleaved group of loads or stores, or a few fused
    # operations on one, can be wider: 5 x 8)
    lanes = [int(k) for k in re.findall(r"= f(?:add|sub|mul|div) (?:\w+ )*<(\d+) x double>", ir)]
    libm = re.findall(
        r"call[^@\n]*@(?:llvm\.)?((?:sin|cos|tan|pow|exp|log|atan2?|asin|acos)"
        r"(?:\.v\d+f64|\.f64)?)\(",
        ir,
    )
    return {
        "vector width": max(set(lanes), key=lanes.count) if lanes else 1,  # the most common
        "libm": ", ".join(f"{libm.count(f)} {f}" for f in sorted(set(libm))) or "none",
        "div/sqrt packed": count(r"^\s+v(?:div|sqrt)pd\s"),
        "div/sqrt scalar": count(r"^\s+v(?:div|sqrt)sd\s"),
        "zmm (8 lanes)": count(rf"^\s+v{_ARITH}pd\s+.*%zmm"),
        "ymm (4 lanes)": count(rf"^\s+v{_ARITH}pd\s+.*%ymm"),
        "xmm (2 lanes)": count(rf"^\s+v{_ARITH}pd\s+.*%xmm"),
        "scalar": count(rf"^\s+v{_ARITH}sd\s"),
        "calls": count(r"^\s+call"),
        # how interleaved loads and stores (the row kernels' records) were vectorized
        "shuffles": count(r"^\s+v(?:perm[it]2pd|permpd|shufpd|unpck[lh]pd|shuff64x2)\s"),
        "gathers": count(r"^\s+v(?:gather|scatter)\w+\s"),
        "parallel": bool(opts.get("parallel")),
    }
