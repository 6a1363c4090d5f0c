"""``python -m pkmflex``: the ``pkmflex`` command (:mod:`pkmflex.cli`)."""

import sys

from .cli import main

sys.exit(main())
