"""What the figure scripts share: method colours and saving a figure for a paper."""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# SVG text stays text: a reader (or a test) can search it, an editor can change it.
matplotlib.rcParams["svg.fonttype"] = "none"

COLORS = {"neatm": "#1f77b4", "neat": "#ff7f0e"}
ORDER = ["neatm", "neat"]
FORMATS = ("png", "svg", "pdf")
DPI = 300


def save_figure(fig, out, name):
    """OUT/NAME.png (300 dpi), .svg and .pdf, each written under a temporary name and renamed
    (a failed save leaves no half-written figure). Returns the paths."""
    paths = []
    for ext in FORMATS:
        path = os.path.join(out, f"{name}.{ext}")
        tmp = os.path.join(out, f".{name}.{ext}.tmp.{os.getpid()}")
        try:
            fig.savefig(tmp, format=ext, dpi=DPI, bbox_inches="tight")
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise
        paths.append(path)
    plt.close(fig)
    return paths
