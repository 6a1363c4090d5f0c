"""The paper audit: the printed equations and their comparison with the derivation.

- :mod:`derive.audit.printed`  the paper's equations as printed, typos included
- :mod:`derive.audit.compare`  printed against derived: ``paper_audit.json`` and ``AUDIT.md``
"""
