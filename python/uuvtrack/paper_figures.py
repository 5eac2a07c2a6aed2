"""Which figure of the paper each uuvtrack figure reproduces.

Every condition of the paper has seven figures in the same order: condition 1 is
Figs. 2-8, condition 2 Figs. 9-15, condition 3 Figs. 16-22. The paper prints a caption under
eight of them only (PAPER_CAPTIONED); the others have none, so their captions here are
uuvtrack's own, not quotations.
"""
from dataclasses import dataclass
from pathlib import Path

from uuvtrack.output_folder import CONDITION_FOLDER

FIRST_PAPER_FIGURE = {1: 2, 2: 9, 3: 16}
#: The figures the paper prints a caption for ("Fig. 2 Tracking trajectory under condition 1",
#: ...); Figs. 3-7, 10, 12, 13 and 17-21 have none.
PAPER_CAPTIONED = frozenset({2, 8, 9, 11, 14, 15, 16, 22})


@dataclass(frozen=True)
class FigureSpec:
    """A figure uuvtrack draws: file stem, title, what it shows, and its place in the paper."""

    name: str
    title: str
    description: str
    paper_title: str

    @property
    def index(self) -> int:
        """Position within a condition's block of paper figures (0 = trajectory)."""
        return FIGURES.index(self)

    def paper_figure(self, condition) -> "int | None":
        """The paper's figure number for ``condition`` (1-3), None outside the paper."""
        first = FIRST_PAPER_FIGURE.get(condition)
        return None if first is None else first + self.index


FIGURES = [
    FigureSpec("fig-trajectory-3d", "Tracking trajectory (3D)",
               "3D path of every controller and the desired trajectory; markers show the "
               "start points, z (depth) grows downwards.",
               "Tracking trajectory"),
    FigureSpec("fig-pose", "Pose tracking",
               "Pose eta of every controller against the desired pose, one panel per DOF.",
               "Pose tracking"),
    FigureSpec("fig-pose-errors", "Pose tracking errors",
               "Pose tracking error eta - eta_d of every controller.",
               "Pose tracking errors"),
    FigureSpec("fig-control-inputs", "Control inputs",
               "Control force tau applied to the plant; dashed grey lines are the actuator "
               "limits when the scenario sets them.",
               "Control inputs"),
    FigureSpec("fig-velocities", "Velocity tracking",
               "Body-frame velocity nu of every controller against the desired velocity, one "
               "panel per DOF.",
               "Velocity tracking"),
    FigureSpec("fig-velocity-errors", "Velocity tracking errors",
               "Body-frame velocity error nu - nu_d of every controller.",
               "Velocity tracking errors"),
    FigureSpec("fig-disturbance-observer", "Disturbance and observer estimate",
               "True disturbance delta (the observer's truth delta_true, where a current, "
               "waves or a controller model other than the plant make them differ) against the "
               "finite-time disturbance observer's "
               "estimate z1 (controllers with an FDO); shaded: step disturbance windows.",
               "Underwater disturbance and observed values"),
]


def paper_caption(number, spec: FigureSpec, condition) -> "str | None":
    """The paper's caption of its Fig. ``number`` (``spec`` under ``condition``), or None when
    the paper prints no caption under that figure."""
    if number is None or number not in PAPER_CAPTIONED:
        return None
    return f"Fig. {number} {spec.paper_title} under condition {condition}"


def condition_of(folder: Path, scenario: dict) -> "int | None":
    """The paper's condition a run folder reproduces (from ``conditionN`` in its folder or
    scenario name), None when it is not one of the paper's conditions."""
    for name in (Path(folder).name, str(scenario.get("name", ""))):
        match = CONDITION_FOLDER.match(name)
        if match and int(match.group(1)) in FIRST_PAPER_FIGURE:
            return int(match.group(1))
    return None
