"""The report's charts: IoU and line recall against each lighting axis, frames per second,
and the per-stage timing (the paper's Table I, measured). Each function draws one PNG from
results.csv rows and returns nothing; sizes come from style.py."""

import math

import matplotlib.lines as mlines
import matplotlib.patches as mpatches
import numpy as np
from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

import style
import summary
from labels import AXES, AXIS_TITLES, PAPER_TABLE_I_MS, STAGE_LABELS, format_value
from lineseg_results import ALL_CLASS, CLASSES, LOSS_PARTS, STAGES

def _setup_x(ax, axis, values, min_gap=0.08):
    """x axis of a sweep: log or linear scale, a tick at every swept value."""
    meta = AXES[axis]
    values = sorted(values)
    if meta["log"]:
        ax.set_xscale("log")
        ax.xaxis.set_minor_locator(NullLocator())
    if "categories" in meta:
        ax.set_xlim(-0.4, 1.4)
    elif len(values) > 1 and not meta["log"]:
        pad = 0.05 * (values[-1] - values[0])
        ax.set_xlim(values[0] - pad, values[-1] + pad)
    elif len(values) > 1:
        ax.set_xlim(values[0] / 1.15, values[-1] * 1.15)
    ax.xaxis.set_major_locator(FixedLocator(values))
    labelled = _spaced(values, meta["log"], min_gap)
    ax.xaxis.set_major_formatter(FuncFormatter(
        lambda v, _: format_value(v, axis) if v in labelled else ""))


def _spaced(values, log, min_gap=0.08):
    """The values that get a tick label: the smallest and the largest, and in between,
    from the large end down, every value at least min_gap of the axis span away from the
    previous labelled one, so crowded small values (noise 0, 0.01, 0.02) do not overprint.
    Every value keeps its tick mark."""
    if len(values) < 2:
        return set(values)
    pos = {v: (math.log(v) if log else v) for v in values}
    span = (max(pos.values()) - min(pos.values())) or 1.0
    smallest = min(values)
    keep = [max(values)]
    for v in sorted(values, reverse=True)[1:-1]:
        if (pos[keep[-1]] - pos[v]) / span >= min_gap and \
                (pos[v] - pos[smallest]) / span >= min_gap:
            keep.append(v)
    keep.append(smallest)
    return set(keep)


def _band(ax, series, color, label, categorical_offset=None):
    """Median line with markers and an interquartile band; series = {x: [values]}. On a
    categorical axis (sun off/on) the band between categories would mean nothing: there
    the spread is a whisker, the method's points shifted by categorical_offset."""
    if not series:
        return False
    xs = sorted(series)
    q = np.array([summary.quartiles(series[x]) for x in xs])
    if categorical_offset is None:
        ax.fill_between(xs, q[:, 0], q[:, 2], color=color, alpha=0.18, linewidth=0)
        ax.plot(xs, q[:, 1], color=color, marker="o", label=label)
    else:
        shifted = np.asarray(xs) + categorical_offset
        ax.errorbar(shifted, q[:, 1], yerr=[q[:, 1] - q[:, 0], q[:, 2] - q[:, 1]],
                    color=color, marker="o", capsize=5, linewidth=1.2, linestyle=":",
                    label=label)
    return True


def _offset(axis, index, count):
    """x shift of method index on a categorical axis, None on a numeric one."""
    if "categories" not in AXES[axis]:
        return None
    return (index - (count - 1) / 2.0) * 0.08


def _method_handles(methods, colors):
    """Legend entries: one per method, then the meaning of the spread."""
    handles = [mlines.Line2D([], [], color=colors[m], marker="o", label=style.method_label(m))
               for m in methods]
    handles.append(mpatches.Patch(color="#555555", alpha=0.18,
                                  label="band or whisker: interquartile range over "
                                        "scenes and seeds"))
    return handles


def sweep_iou(rows, axis, methods, colors, path):
    """IoU per class (2x2 panels) against one lighting axis, one line + band per method."""
    fig = style.figure(style.SIZE_SWEEP_IOU)
    axes = fig.subplots(2, 2, sharex=True, sharey=True)
    values = sorted({r["sweep_value"] for r in rows if r["sweep"] == axis})
    n_frames = {}
    for ax, cls in zip(axes.flat, CLASSES):
        drawn = False
        for i, method in enumerate(methods):
            series = summary.by_sweep_value(rows, method, cls, "mean_iou", axis)
            drawn |= _band(ax, series, colors[method], style.method_label(method),
                           _offset(axis, i, len(methods)))
            for v, vals in series.items():
                n_frames[v] = max(n_frames.get(v, 0), len(vals))
        ax.set_title(cls)
        ax.set_ylim(0.0, 1.02)
        _setup_x(ax, axis, values)
        if not drawn:
            ax.text(0.5, 0.5, f"no {cls} objects in this sweep", transform=ax.transAxes,
                    ha="center", va="center", color="#777777")
    for ax in axes[:, 0]:
        ax.set_ylabel("mean IoU with ground truth")
    for ax in axes[1, :]:
        ax.set_xlabel(AXES[axis]["label"])
    frames = max(n_frames.values()) if n_frames else 0
    spread = ("one frame per value" if frames == 1
              else f"median over {frames} frames per value")
    fig.suptitle(f"{AXIS_TITLES[axis]}: region IoU per class  ({spread})")
    fig.legend(handles=_method_handles(methods, colors), loc="upper center",
               bbox_to_anchor=(0.5, 0.955), ncol=min(4, len(methods) + 1), frameon=False)
    fig.subplots_adjust(left=0.07, right=0.98, top=0.83, bottom=0.08, hspace=0.22,
                        wspace=0.06)
    style.save_png(fig, path)


def _axis_grid(rows, axes_list, methods, colors, path, shown, draw, ylabel, title,
               missing_note, spread=True):
    """One value against every lighting axis, 2x4 panels: draw(ax, axis, shown) plots the
    methods `shown` on one axis's panel; `spread` says whether they show a band."""
    fig = style.figure(style.SIZE_AXIS_GRID)
    grid = fig.subplots(2, 4, sharey=True)
    for i, ax in enumerate(grid.flat):
        if i >= len(axes_list):
            ax.set_visible(False)
            continue
        axis = axes_list[i]
        values = sorted({r["sweep_value"] for r in rows if r["sweep"] == axis})
        draw(ax, axis, shown)
        ax.set_title(AXIS_TITLES[axis])
        ax.set_xlabel(AXES[axis]["label"].replace(" (", "\n("), fontsize=10)
        ax.set_ylim(0.0, 1.02)
        _setup_x(ax, axis, values, min_gap=0.14)
    for ax in grid[:, 0]:
        ax.set_ylabel(ylabel)
    without = [m for m in methods if m not in shown]
    fig.suptitle(title)
    handles = _method_handles(shown, colors)
    if not spread:
        handles = handles[:-1]
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.95),
               ncol=min(4, len(handles)), frameon=False)
    if without:
        fig.text(0.99, 0.005, missing_note + ", ".join(style.method_label(m) for m in without),
                 ha="right", va="bottom", fontsize=9, color="#666666")
    fig.subplots_adjust(left=0.05, right=0.99, top=0.82, bottom=0.12, hspace=0.55,
                        wspace=0.08)
    style.save_png(fig, path)


def _metric_grid(rows, axes_list, methods, colors, path, metric, ylabel, title,
                 missing_note):
    """One metric of the class=all rows against every lighting axis: median and IQR."""
    def draw(ax, axis, shown):
        for j, method in enumerate(shown):
            _band(ax, summary.by_sweep_value(rows, method, ALL_CLASS, metric, axis),
                  colors[method], style.method_label(method), _offset(axis, j, len(shown)))
    shown = [m for m in methods if summary.metric_values(rows, m, ALL_CLASS, metric)]
    _axis_grid(rows, axes_list, methods, colors, path, shown, draw, ylabel, title,
               missing_note)


def iou_overview(rows, axes_list, methods, colors, path):
    """Mean IoU over all objects against every lighting axis: robustness at a glance."""
    _metric_grid(rows, axes_list, methods, colors, path, "mean_iou",
               "mean IoU, all objects",
               "Robustness at a glance: mean IoU over all objects against each lighting "
               "axis", "no regions: ")


def line_recall(rows, axes_list, methods, colors, path):
    """Line recall (length-based, 2 px / 5 deg) against every lighting axis, 2x4 panels."""
    _metric_grid(rows, axes_list, methods, colors, path, "line_recall", "line recall",
               "Line recall against each lighting axis  (ground-truth length within 2 px "
               "and 5° of a detected segment)", "no lines: ")


def fps(rows, methods, colors, path):
    """Frames per second per method over every frame: bar = median, whisker = IQR."""
    fig = style.figure(style.SIZE_FPS)
    ax = fig.subplots()
    xs = np.arange(len(methods))
    top = 0.0
    for x, method in zip(xs, methods):
        values = summary.fps_values(rows, method)
        if not values:
            continue
        q25, med, q75 = summary.quartiles(values)
        ax.bar(x, med, width=0.6, color=colors[method], zorder=2)
        ax.errorbar(x, med, yerr=[[med - q25], [q75 - med]], color="#222222", capsize=8,
                    linewidth=1.5, zorder=3)
        ax.annotate(f"{med:.0f} fps\n({1000.0 / med:.2f} ms)", (x, q75),
                    textcoords="offset points", xytext=(0, 6), ha="center", va="bottom",
                    fontsize=10)
        top = max(top, q75)
    paper_fps = 1000.0 / PAPER_TABLE_I_MS["total"]
    ax.axhline(paper_fps, color=style.REFERENCE_COLOR, linestyle="--", linewidth=1.5,
               zorder=1, label=f"paper's own figure: {paper_fps:.1f} fps (Table I, 384×288, "
                               f"2.6 GHz)")
    ax.legend(loc="upper left", frameon=False)
    n = len(summary.frame_rows(rows, methods[0])) if methods else 0
    ax.set_xticks(xs, [style.method_label(m) for m in methods])
    ax.set_ylabel("frames per second (1000 / median ms per frame)")
    ax.set_ylim(0.0, max(top, paper_fps) * 1.25 + 1.0)
    ax.set_xlim(-0.6, len(methods) - 0.4)
    ax.set_title(f"Segmentation speed per method  (bar: median, whisker: interquartile "
                 f"range over {n} frames)", fontsize=12)
    ax.grid(axis="x", visible=False)
    fig.subplots_adjust(left=0.09, right=0.98, top=0.9, bottom=0.09)
    style.save_png(fig, path)


def timing(rows, methods, colors, path):
    """Per-stage median time (the paper's Table I, measured) for every method that reports
    stages, grouped per stage, beside the paper's own Table I; log time axis, since the
    paper's homogeneity test alone is 51 ms."""
    staged = [m for m in methods
              if any(k != "total" for k in summary.stage_medians(rows, m))]
    unstaged = [m for m in methods if m not in staged]
    fig = style.figure(style.SIZE_TIMING)
    ax = fig.subplots()
    rows_order = list(STAGES) + ["total"]
    groups = [("published Table I (384×288, 2.6 GHz)", PAPER_TABLE_I_MS,
               style.REFERENCE_COLOR, "//")]
    groups += [(style.method_label(m), summary.stage_medians(rows, m), colors[m], None)
               for m in staged]
    groups += [(style.method_label(m) + " (total only)", summary.stage_medians(rows, m),
                colors[m], None) for m in unstaged]
    height = 0.8 / len(groups)
    ys = np.arange(len(rows_order))[::-1].astype(float)
    ys[-1] -= 0.35  # set "total" a little apart from the stages
    for g, (label, values, color, hatch) in enumerate(groups):
        offsets = ys + 0.4 - height * (g + 0.5)
        widths = [values.get(stage, math.nan) for stage in rows_order]
        ax.barh(offsets, widths, height=height * 0.92, color=color, hatch=hatch,
                edgecolor="white" if hatch else color, linewidth=0, label=label, zorder=2)
        for y, w in zip(offsets, widths):
            if not math.isnan(w):
                ax.text(w * 1.06, y, f"{w:.3g}", va="center", ha="left", fontsize=8,
                        color="#333333")
    ax.set_xscale("log")
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.set_yticks(ys, [STAGE_LABELS[s] for s in rows_order])
    ax.axhline(ys[-1] + 0.6, color="#BBBBBB", linewidth=1)
    ax.set_xlabel("median time per frame (ms, log scale)")
    ax.grid(axis="y", visible=False)
    finite = [v for _, values, _, _ in groups for v in values.values() if v > 0]
    ax.set_xlim(min(finite) / 2.0, max(finite) * 4.0)
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=len(groups),
              frameon=False)
    fig.suptitle("Time per pipeline stage (the paper's Table I, measured on this machine)")
    fig.subplots_adjust(left=0.2, right=0.98, top=0.88, bottom=0.08)
    style.save_png(fig, path)


ORACLE_STAGE_LABELS = ("ground-truth\nlines, all faces", "detected\nlines, all faces",
                       "faces kept\nby stage 8", "actual\nresult")
LOSS_LABELS = {"loss_holes": "holes (in no region)",
               "loss_fragments": "fragments (in unmatched regions)",
               "loss_absorbed": "absorbed (in another object's region)",
               "loss_spill": "spill (matched region outside the object)"}


def _class_panels(fig):
    axes = fig.subplots(2, 2, sharey=True)
    return list(zip(axes.flat, CLASSES)), axes


def oracle_stages(table, methods, colors, path):
    """Where the IoU is lost, per class: mean IoU when every per-face decision is perfect on
    the faces of the ground-truth lines, on the method's own faces, on the faces stage 8
    keeps, and the method's result, one line per method (eval/oracle/oracle.h). A method
    without faces (pixel regions) is a dashed level at its result."""
    fig = style.figure(style.SIZE_ORACLE)
    panels, axes = _class_panels(fig)
    xs = np.arange(len(ORACLE_STAGE_LABELS))
    frames = set()
    for ax, cls in panels:
        series = {}
        for method in methods:
            entry = table.get(method, {}).get(cls)
            if entry is None:
                continue
            frames.add(entry["frames"])
            label = style.method_label(method)
            if entry["stages"] is None:
                ax.axhline(entry["mean_iou"], color=colors[method], linestyle="--",
                           linewidth=1.5, label=f"{label}: result (pixel regions, no faces)")
            else:
                ax.plot(xs, entry["stages"], color=colors[method], marker="o", label=label)
                series[method] = entry["stages"]
        # At each stage the highest value is written above its point, the others below, so
        # that close or crossing curves keep readable labels.
        for i, x in enumerate(xs):
            ranked = sorted(series, key=lambda m: -series[m][i])
            for rank, method in enumerate(ranked):
                y = series[method][i]
                ax.annotate(f"{y:.2f}", (x, y), textcoords="offset points",
                            xytext=(0, 7 if rank == 0 else -15), ha="center", fontsize=9,
                            color=colors[method],
                            bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none",
                                      alpha=0.8))
        ax.set_title(cls)
        ax.set_ylim(0.0, 1.08)
        ax.set_xlim(-0.3, len(xs) - 0.7)
        ax.set_xticks(xs, ORACLE_STAGE_LABELS, fontsize=9)
        if not ax.lines:
            ax.text(0.5, 0.5, f"no {cls} objects with oracle values", transform=ax.transAxes,
                    ha="center", va="center", color="#777777")
    for ax in axes[:, 0]:
        ax.set_ylabel("mean IoU with ground truth")
    handles, labels_ = [], []
    for ax, _ in panels:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels_:
                handles.append(h)
                labels_.append(l)
    n = max(frames) if frames else 0
    fig.suptitle(f"Where the IoU is lost: each face given to the object covering most of it "
                 f"({n} frames)")
    # Three entries a row: five methods with the pixel baselines' reference lines do not fit
    # in one.
    fig.legend(handles, labels_, loc="upper center", bbox_to_anchor=(0.5, 0.955),
               ncol=min(3, max(1, len(handles))), frameon=False)
    fig.subplots_adjust(left=0.07, right=0.98, top=0.83, bottom=0.09, hspace=0.42,
                        wspace=0.06)
    style.save_png(fig, path)


def loss_parts(table, methods, colors, path):
    """The method's result per class as one bar of length 1: its mean IoU (method colour),
    then the parts of 1 - IoU (holes, fragments, absorbed, spill; eval/oracle/oracle.h)."""
    fig = style.figure(style.SIZE_LOSS)
    panels, axes = _class_panels(fig)
    shown = [m for m in methods if m in table]
    ys = np.arange(len(shown))[::-1]
    for ax, cls in panels:
        for y, method in zip(ys, shown):
            entry = table[method].get(cls)
            if entry is None:
                continue
            left = entry["mean_iou"]
            ax.barh(y, left, color=colors[method], height=0.6, zorder=2)
            ax.text(left / 2, y, f"IoU {left:.2f}", ha="center", va="center", fontsize=9,
                    color="white", zorder=3)
            for part in LOSS_PARTS:
                width = entry["loss"][part]
                ax.barh(y, width, left=left, color=style.LOSS_COLORS[part], height=0.6,
                        edgecolor="#777777", linewidth=0.5, zorder=2)
                if width >= 0.06:
                    ax.text(left + width / 2, y, f"{width:.2f}", ha="center", va="center",
                            fontsize=8, zorder=3,
                            color="white" if part in ("loss_absorbed", "loss_spill")
                            else "#222222")
                left += width
        ax.set_title(cls)
        ax.set_xlim(0.0, 1.0)
        ax.set_yticks(ys, [style.method_label(m) for m in shown])
        ax.grid(axis="y", visible=False)
    for ax in axes[1, :]:
        ax.set_xlabel("share of the object (sums to 1 per bar)")
    handles = [mpatches.Patch(facecolor=style.LOSS_COLORS[p], edgecolor="#777777",
                              label=LOSS_LABELS[p]) for p in LOSS_PARTS]
    fig.suptitle("Where the result loses its IoU: mean over the objects of each class")
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.95), ncol=2,
               frameon=False)
    fig.subplots_adjust(left=0.16, right=0.98, top=0.83, bottom=0.08, hspace=0.3,
                        wspace=0.08)
    style.save_png(fig, path)


def semantic_sweeps(rows, axes_list, methods, colors, path):
    """Semantic IoU (mean over the four classes of sum I / sum U) against every lighting
    axis, 2x4 panels, one line per method (sums over the scenes have no spread)."""
    def draw(ax, axis, shown):
        for method in shown:
            series = summary.semantic_by_sweep_value(rows, method, axis)
            if series:
                xs, ys = zip(*series)
                ax.plot(xs, ys, color=colors[method], marker="o",
                        label=style.method_label(method))
    shown = [m for m in methods if summary.semantic_scores(rows, m) is not None]
    _axis_grid(rows, axes_list, methods, colors, path, shown, draw, "class IoU, mean of 4",
               "Region classes against each lighting axis: pixel IoU per class (summed "
               "over scenes), mean of floor, wall, door, ceiling", "no classes: ",
               spread=False)


def confusion(matrices, methods, path):
    """One row-normalised confusion matrix per method (ground truth rows, predicted class
    columns; each row sums to 1 over the object's pixels)."""
    shown = [m for m in methods if m in matrices]
    cols = min(3, len(shown))
    nrows = (len(shown) + cols - 1) // cols
    fig = style.figure((420 * cols, 400 * nrows + 60))
    axes = list(np.atleast_1d(fig.subplots(nrows, cols)).flat)
    for ax in axes:
        ax.set_visible(False)
    for ax, method in zip(axes, shown):
        row_names, col_names, matrix = matrices[method]
        totals = matrix.sum(axis=1, keepdims=True)
        share = np.divide(matrix, totals, out=np.zeros_like(matrix), where=totals > 0)
        ax.set_visible(True)
        ax.imshow(share, vmin=0.0, vmax=1.0, cmap="Blues")
        ax.grid(False)
        for i in range(share.shape[0]):
            for j in range(share.shape[1]):
                ax.text(j, i, f"{share[i, j]:.2f}", ha="center", va="center", fontsize=8,
                        color="white" if share[i, j] > 0.6 else "black")
        ax.set_xticks(range(len(col_names)), col_names, rotation=45, ha="right", fontsize=9)
        ax.set_yticks(range(len(row_names)), row_names, fontsize=9)
        ax.set_title(style.method_label(method))
        ax.set_xlabel("predicted class", fontsize=9)
        ax.set_ylabel("ground truth", fontsize=9)
    fig.suptitle("Confusion of region classes (share of each ground-truth class's pixels)")
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    style.save_png(fig, path)


def growth(result, path):
    """Stage 6 + faces against the number of random segments, both partitions, log-log, with
    the fitted exponents (`lineseg bench --growth`, lineseg.growth/1)."""
    fig = style.figure(style.SIZE_GROWTH)
    ax = fig.subplots()
    points = result["points"]
    for key, label, exponent, color in (
            ("full", "full arrangement (every line across the image)", result["full_exponent"],
             "#c0392b"),
            ("kinetic", f"kinetic partition, K = {result['kinetic_hits']}",
             result["kinetic_exponent"], "#2471a3")):
        xs = [p["segments"] for p in points if p[f"{key}_ms"] > 0]
        ys = [p[f"{key}_ms"] for p in points if p[f"{key}_ms"] > 0]
        if xs:
            ax.plot(xs, ys, marker="o", color=color, linewidth=2,
                    label=f"{label}: time ~ n^{exponent:.2f}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("random segments n (10-60 px)")
    ax.set_ylabel("stage 6 + faces, median ms")
    ax.legend(loc="upper left", frameon=False)
    ax.set_title(f"Partition time against the number of segments  "
                 f"({result['width']}×{result['height']}, one thread)", fontsize=12)
    style.save_png(fig, path)
