"""Look and byte-determinism shared by every plot of the report.

Import this module before pyplot (it selects the Agg backend). Every figure is created with
a fixed size in inches and saved at DPI, never with bbox_inches="tight", so a figure's
pixel size is known in advance (tests check it). PNGs carry no metadata at all (no
"Software" key, no date), and SVG ids are salted with a constant, so the same data give the
same bytes.
"""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)

DPI = 100  # pixels per inch of every saved figure

# Pixel size (width, height) of each plot family = figsize * DPI.
SIZE_SWEEP_IOU = (1200, 860)
SIZE_AXIS_GRID = (1600, 820)     # one metric against every axis, 2x4
SIZE_FPS = (1000, 620)
SIZE_GROWTH = (1000, 620)
SIZE_TIMING = (1200, 760)
SIZE_PANELS = (1200, 700)
SIZE_ORACLE = (1200, 860)        # where the IoU is lost, stage by stage, 2x2 classes
SIZE_LOSS = (1200, 760)          # the loss decomposition of the actual result, 2x2 classes
GALLERY_WIDTH = 840
GALLERY_ROW_HEIGHT = 330   # one worst frame: ground truth | prediction
GALLERY_HEADER = 90        # title and legend


def gallery_size(rows):
    return (GALLERY_WIDTH, GALLERY_HEADER + GALLERY_ROW_HEIGHT * rows)


# Methods keep one colour in every plot (Okabe-Ito palette, safe for colour-blind readers).
_KNOWN_METHOD_COLORS = {
    "lineseg": "#D55E00",       # vermillion
    "paper": "#0072B2",         # blue
    "issa": "#E69F00",          # orange
    "felzenszwalb": "#009E73",  # bluish green
    "meanshift": "#CC79A7",     # reddish purple
}
_EXTRA_COLORS = ("#56B4E9", "#8C564B", "#F0E442", "#000000", "#7F7F7F")
METHOD_LABELS = {"lineseg": "lineseg (evidence merge)", "paper": "paper (lines + polygons)", "issa": "ISSA",
                 "felzenszwalb": "Felzenszwalb", "meanshift": "mean shift"}

# The parts of 1 - IoU in the loss plot (eval/oracle/oracle.h), light to dark.
LOSS_COLORS = {"loss_holes": "#F2F2F2", "loss_fragments": "#C7C7C7",
               "loss_absorbed": "#8E8E8E", "loss_spill": "#4D4D4D"}

# Reference bars (the paper's own numbers) are drawn hatched in this grey.
REFERENCE_COLOR = "#9A9A9A"

# Ground-truth classes in overlays (deliberately unlike the method colours).
CLASS_COLORS = {"floor": "#E6AB02", "wall": "#66A61E", "door": "#E7298A",
                "ceiling": "#7570B3", "other": "#BBBBBB"}


def method_colors(methods):
    """{method: colour} for every method of one report: known methods keep their colour,
    the others take the extra colours in sorted order, so a method's colour depends only on
    the set of methods of the report, never on plot order."""
    colors = {}
    extra = iter(_EXTRA_COLORS)
    for method in sorted(methods):
        if method in _KNOWN_METHOD_COLORS:
            colors[method] = _KNOWN_METHOD_COLORS[method]
    for method in sorted(methods):
        if method not in colors:
            colors[method] = next(extra, "#444444")
    return colors


def method_label(method):
    return METHOD_LABELS.get(method, method)


def setup():
    """rcParams of every figure: readable fonts, light grid, deterministic output."""
    matplotlib.rcParams.update({
        "svg.hashsalt": "lineseg-report",
        "font.family": "DejaVu Sans",
        "font.size": 11,
        "axes.titlesize": 12,
        "axes.titleweight": "bold",
        "axes.labelsize": 11,
        "xtick.labelsize": 10,
        "ytick.labelsize": 10,
        "legend.fontsize": 10,
        "figure.titlesize": 14,
        "figure.titleweight": "bold",
        "axes.grid": True,
        "grid.color": "#DDDDDD",
        "grid.linewidth": 0.8,
        "axes.axisbelow": True,
        "axes.spines.top": False,
        "axes.spines.right": False,
        "lines.linewidth": 2.0,
        "lines.markersize": 5,
        "figure.dpi": DPI,
        "savefig.dpi": DPI,
        "image.interpolation": "nearest",
    })


def figure(size_px, **kwargs):
    """A new figure of exactly size_px = (width, height) pixels when saved."""
    # Matplotlib truncates inches * dpi to whole pixels: a hundredth of a pixel more keeps
    # 8.2 in * 100 from becoming 819.99999 -> 819.
    return plt.figure(figsize=((size_px[0] + 0.01) / DPI, (size_px[1] + 0.01) / DPI),
                      dpi=DPI, **kwargs)


def save_png(fig, path):
    """Writes the figure atomically (temporary name, then rename) and closes it."""
    tmp = path + ".tmp"
    fig.savefig(tmp, format="png", dpi=DPI, metadata={"Software": None})
    plt.close(fig)
    os.replace(tmp, path)
