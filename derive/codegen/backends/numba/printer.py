"""The printer of the kernels' scalar code: SymPy expressions as Python that Numba compiles to
straight-line arithmetic, with no ``pow`` call and no library sin or cos in the loop."""

from sympy.printing.pycode import PythonCodePrinter


class KernelPrinter(PythonCodePrinter):
    """Scalar Python for Numba.

    - ``x**n`` (integer n) as a product, ``(x*x*x)``, and ``1.0/(x*x)`` for n < 0;
    - ``x**(n/2)`` as ``x**(n//2)`` times one square root: ``(x*math.sqrt(x))`` for n = 3;
    - ``x**(n/4)`` as ``x**(n//4)`` times ``x**(1/4) = math.sqrt(math.sqrt(x))`` or
      ``x**(3/4) = math.sqrt(x*math.sqrt(x))``;
    - a negative power of either kind as ``1.0/`` the positive one;
    - sin and cos as ``_sin``, ``_cos``, the emitted modules' branch-free polynomials;
    - integers and rationals as float literals.

    A power printed as a product of several factors is parenthesized, so it stays one factor as
    the denominator of a quotient (``y/(x*math.sqrt(x))``).
    """

    def _print_Pow(self, expr, rational=False):
        b, e = expr.base, expr.exp
        if not (e.is_Rational and e.q in (1, 2, 4)):
            return super()._print_Pow(expr, rational)
        whole, rest = divmod(abs(int(e.p)), int(e.q))  # |e| = whole + rest / q
        base = self.parenthesize(b, 100)
        factors = [base] * whole
        if rest:
            root = f"math.sqrt({self._print(b)})"
            if e.q == 4:
                root = f"math.sqrt({root})" if rest == 1 else f"math.sqrt({base}*{root})"
            factors.append(root)
        if not factors:
            return "1.0"
        prod = "*".join(factors)
        if len(factors) > 1:
            prod = f"({prod})"
        return prod if e > 0 else f"1.0/{prod}"

    def _print_sin(self, expr):
        return f"_sin({self._print(expr.args[0])})"

    def _print_cos(self, expr):
        return f"_cos({self._print(expr.args[0])})"

    def _print_Rational(self, expr):
        return repr(float(expr))

    def _print_Integer(self, expr):
        return repr(float(expr))

    def _print_Float(self, expr):
        return repr(float(expr))


_PRINTER = KernelPrinter({"fully_qualified_modules": True, "standard": "python3"})


def code(expr) -> str:
    """``expr`` as one line of kernel code."""
    return _PRINTER.doprint(expr)
