"""The paper's study, the top layer: Sections 4.1 and 4.2 run for the cases none, one and two,
their summary and verdicts, the studies beside them (the stiffness model, the force
distributions) and every figure, and the settings and consistency checks they rest on
(re-exported from :mod:`pkmflex.model.study` and :mod:`pkmflex.engine.consistency`)."""

from ..engine.consistency import (
    consistency_findings,
    joint_coordinates,
    own_findings,
    warn_findings,
)
from ..model.study import CASES, PAPER_END, PAPER_START, STUDY, PaperStudy, reference_path
from .figures import distribution_figures, paper_figures, stiffness_figures
from .run import (
    MIN_SAMPLES_PER_PHASE,
    most_common,
    not_conclusive,
    reproduce,
    run,
    setup_text,
    summary,
    summary_markdown,
    verdicts,
)

__all__ = [
    "CASES",
    "MIN_SAMPLES_PER_PHASE",
    "PAPER_END",
    "PAPER_START",
    "STUDY",
    "PaperStudy",
    "consistency_findings",
    "own_findings",
    "distribution_figures",
    "joint_coordinates",
    "most_common",
    "not_conclusive",
    "paper_figures",
    "reference_path",
    "reproduce",
    "run",
    "setup_text",
    "stiffness_figures",
    "summary",
    "summary_markdown",
    "verdicts",
    "warn_findings",
]
