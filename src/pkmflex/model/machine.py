"""The machine's description, as derive/ emits it: joint names, struts and widths.

Every name and width the runtime uses comes from here (the emitted ``generated/machine.py``),
so that no module writes the joint count out.
"""

from __future__ import annotations

#: Joint coordinates in the kernels' row order: the sliders q1, q2 and the struts l1, l2, l3.
JOINTS = ("q1", "q2", "l1", "l2", "l3")
