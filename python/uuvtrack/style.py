"""One look per controller, the same in every figure: colour AND line style.

Colours are from the Okabe-Ito colour-blind safe palette; the line styles alone tell the
curves apart when printed in black and white.
"""
from dataclasses import dataclass, replace

DESIRED = "desired"


@dataclass(frozen=True)
class LineStyle:
    """Keyword arguments for ``Axes.plot`` plus the legend label."""

    label: str
    color: str
    linestyle: object
    linewidth: float

    def plot_kwargs(self) -> dict:
        """The style as ``Axes.plot`` keyword arguments (without the label)."""
        return {"color": self.color, "linestyle": self.linestyle, "linewidth": self.linewidth}


KNOWN = {
    "fdo-ntsmc": LineStyle("FDO-NTSMC", "#0072B2", "solid", 1.6),
    "ntsmc": LineStyle("NTSMC", "#D55E00", (0, (6, 2)), 1.4),
    "bsmc": LineStyle("BSMC", "#009E73", (0, (7, 2, 1.5, 2)), 1.4),
    DESIRED: LineStyle("desired", "#000000", (0, (1.5, 1.5)), 1.6),
}

# Further controllers, in order of first appearance.
EXTRA_COLORS = ["#CC79A7", "#E69F00", "#56B4E9", "#882255", "#999933", "#6a3d9a"]
EXTRA_LINESTYLES = [(0, (3, 1, 1, 1, 1, 1)), (0, (10, 3)), (0, (1, 3)),
                    (0, (5, 1, 1, 1)), (0, (2, 2, 6, 2))]

LIMIT = LineStyle("actuator limit", "#777777", (0, (4, 3)), 0.9)
STEP_WINDOW_COLOR = "#bbbbbb"


def styles_for(names: list, labels=None) -> dict:
    """A LineStyle for every controller name in ``names`` (known ones keep their fixed look),
    labelled ``labels[name]`` where given, else by its fixed label or its name."""
    styles = {}
    extra = 0
    for name in names:
        if name in KNOWN:
            look = KNOWN[name]
        else:
            look = LineStyle(name, EXTRA_COLORS[extra % len(EXTRA_COLORS)],
                             EXTRA_LINESTYLES[extra % len(EXTRA_LINESTYLES)], 1.4)
            extra += 1
        label = (labels or {}).get(name)
        styles[name] = replace(look, label=label) if label else look
    return styles
