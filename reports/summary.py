"""Aggregations of results.csv rows shared by the plots and the HTML tables (numpy only).

Conventions, stated once:
  * a frame is one (sweep, sweep_value, scene); every method is scored on the same frames;
  * a class metric of a frame counts only when the frame has at least one scored object of
    that class (n_objects > 0) and the value is not empty;
  * spreads are over the frames of one sweep value (scenes and seeds): the median is the
    line, the interquartile range (25th..75th percentile) the band;
  * frames per second of a frame = 1000 / ms_total (the median total time of its repeats).
"""

import math

import numpy as np

from lineseg_results import (ALL_CLASS, CLASSES, LOSS_PARTS, NO_SWEEP, ORACLE_CEILINGS,
                             STAGES, SWEEPS)


def methods_of(rows):
    return sorted({r["method"] for r in rows})


def sweeps_of(rows):
    """Sweep axes present in the rows, in the schema's order."""
    present = {r["sweep"] for r in rows}
    return [s for s in SWEEPS if s in present]


def swept_scenes(rows):
    """[(axis, [scenes swept on it, sorted])] for the sweep axes present, in the schema's
    order: each axis runs on the scenes it changes (cli/report_command.cc), so they differ
    between axes."""
    scenes = {}
    for r in rows:
        if r["sweep"] != NO_SWEEP:
            scenes.setdefault(r["sweep"], set()).add(r["scene"])
    return [(s, sorted(scenes[s])) for s in SWEEPS if s in scenes]


def frame_rows(rows, method, sweep=None):
    """The class=all row of every frame of a method (one per frame), optionally one sweep."""
    return [r for r in rows if r["method"] == method and r["class"] == ALL_CLASS
            and (sweep is None or r["sweep"] == sweep)]


def _valid(value):
    return not (isinstance(value, float) and math.isnan(value))


def metric_values(rows, method, cls, metric, sweep=None):
    """Values of a metric over frames (class rows with objects; empty cells skipped)."""
    out = []
    for r in rows:
        if r["method"] != method or r["class"] != cls:
            continue
        if sweep is not None and r["sweep"] != sweep:
            continue
        if cls != ALL_CLASS and metric in ("mean_iou", "covering", "recall_50") \
                and r["n_objects"] == 0:
            continue
        if _valid(r[metric]):
            out.append(r[metric])
    return out


def by_sweep_value(rows, method, cls, metric, sweep):
    """{sweep_value: [metric over the frames at that value]} for one sweep axis."""
    out = {}
    for r in rows:
        if r["method"] != method or r["class"] != cls or r["sweep"] != sweep:
            continue
        if cls != ALL_CLASS and r["n_objects"] == 0:
            continue
        if _valid(r[metric]):
            out.setdefault(r["sweep_value"], []).append(r[metric])
    return dict(sorted(out.items()))


def quartiles(values):
    """(25th percentile, median, 75th percentile) of a non-empty list."""
    q = np.percentile(np.asarray(values, float), [25.0, 50.0, 75.0])
    return float(q[0]), float(q[1]), float(q[2])


def fps_values(rows, method, sweep=None):
    return [1000.0 / r["ms_total"] for r in frame_rows(rows, method, sweep)
            if r["ms_total"] > 0]


def stage_medians(rows, method):
    """{stage: median ms over frames} for the stages the method reports (others omitted),
    plus "total"."""
    frames = frame_rows(rows, method)
    out = {}
    for stage in STAGES:
        values = [r["ms_" + stage] for r in frames if _valid(r["ms_" + stage])]
        if values:
            out[stage] = float(np.median(values))
    totals = [r["ms_total"] for r in frames]
    if totals:
        out["total"] = float(np.median(totals))
    return out


def _mean(values):
    return float(np.mean(values)) if values else math.nan


def summary_table(rows, methods, sweep_filter):
    """One summary row per method over the frames selected by sweep_filter(sweep):
    mean IoU per class and over all objects, line recall/precision/F (means over frames),
    median fps and the number of frames."""
    table = []
    for method in methods:
        selected = [r for r in rows if sweep_filter(r["sweep"])]
        entry = {"method": method}
        for cls in CLASSES + (ALL_CLASS,):
            entry["iou_" + cls] = _mean(metric_values(selected, method, cls, "mean_iou"))
        for metric in ("line_recall", "line_precision", "line_f"):
            entry[metric] = _mean(metric_values(selected, method, ALL_CLASS, metric))
        fps = fps_values(selected, method)
        entry["fps"] = float(np.median(fps)) if fps else math.nan
        entry["frames"] = len(frame_rows(selected, method))
        table.append(entry)
    return table


def default_suite_table(rows, methods):
    return summary_table(rows, methods, lambda sweep: sweep == NO_SWEEP)


def sweeps_table(rows, methods):
    return summary_table(rows, methods, lambda sweep: sweep != NO_SWEEP)


HOLDS_FRACTION = 0.9  # a method "holds up" at a value where it keeps 90% of its best IoU


def breaking_points(rows, methods):
    """Per sweep axis and method: the median IoU over all objects at each value, its best
    and its worst value, and the values where it holds up (median IoU at least
    HOLDS_FRACTION of its best). This is the table that says where a method holds up and
    where it breaks under each lighting axis."""
    out = []
    for sweep in sweeps_of(rows):
        for method in methods:
            series = by_sweep_value(rows, method, ALL_CLASS, "mean_iou", sweep)
            if not series:
                continue
            medians = {v: float(np.median(vals)) for v, vals in series.items()}
            worst = min(medians, key=lambda v: (medians[v], v))
            best = max(medians, key=lambda v: (medians[v], -v))
            out.append({"sweep": sweep, "method": method, "best_value": best,
                        "best_iou": medians[best], "worst_value": worst,
                        "worst_iou": medians[worst],
                        "drop": medians[best] - medians[worst],
                        "holds": [v for v in sorted(medians)
                                  if medians[v] >= HOLDS_FRACTION * medians[best]],
                        "values": sorted(medians)})
    return out


def worst_frames(rows, method, count):
    """The count worst frames of a method by mean IoU over all objects, at most one per
    scene (its worst lighting), worst first; ties broken by frame key so the choice is
    deterministic. Returns the class=all rows."""
    frames = sorted(frame_rows(rows, method),
                    key=lambda r: (r["mean_iou"] if _valid(r["mean_iou"]) else -1.0,
                                   r["scene"], r["sweep"], r["sweep_value"]))
    chosen, scenes = [], set()
    for r in frames:
        if r["scene"] in scenes:
            continue
        scenes.add(r["scene"])
        chosen.append(r)
        if len(chosen) == count:
            break
    return chosen


# The stages of the oracle table, from the faces of the ground-truth lines to the method's
# result (eval/README.md, "Where the IoU is lost").
ORACLE_STAGES = ORACLE_CEILINGS + ("mean_iou",)


def oracle_table(rows, methods):
    """Where the IoU is lost, on the default-suite frames (sweep none): per method and class
    (CLASSES and "all"), over the frames where the class has objects and the oracle ran,
    {"frames": n, "stages": [mean of each ORACLE_STAGES] or None for a method without
    faces, "loss": {part: mean} of LOSS_PARTS}. The stages are averaged over the same
    frames, so they are comparable; the loss parts and 1 - mean IoU too. Methods or classes
    without oracle values are absent."""
    out = {}
    for method in methods:
        for cls in CLASSES + (ALL_CLASS,):
            selected = [r for r in rows if r["method"] == method and r["class"] == cls
                        and r["sweep"] == NO_SWEEP and r["n_objects"] > 0
                        and _valid(r["loss_holes"])]
            if not selected:
                continue
            with_faces = [r for r in selected if _valid(r["oracle_gt_lines"])]
            entry = {"frames": len(selected), "stages": None,
                     "loss": {p: _mean([r[p] for r in selected]) for p in LOSS_PARTS},
                     "mean_iou": _mean([r["mean_iou"] for r in selected])}
            if len(with_faces) == len(selected):
                entry["stages"] = [_mean([r[s] for r in selected]) for s in ORACLE_STAGES]
            out.setdefault(method, {})[cls] = entry
    return out


# Region classes (eval/metrics/semantic_metrics.h): the semantic IoU of a set of frames is
# sum sem_intersection / sum sem_union over its class rows, never a mean of per-frame
# ratios; the door counts are summed the same way.
SEMANTIC_CLASSES = ("floor", "wall", "door", "ceiling")


def _ratio(num, den):
    return num / den if den > 0 else math.nan


def semantic_scores(rows, method, sweep=NO_SWEEP, sweep_value=None):
    """{"iou": {class: sum I / sum U}, "doors": {"tp", "fp", "fn", "precision", "recall",
    "f1"}} over the frames of one sweep (and value), or None when the method has no class
    scores there (it labelled no region, or the results predate schema 3)."""
    selected = [r for r in rows if r["method"] == method and r["sweep"] == sweep
                and (sweep_value is None or r["sweep_value"] == sweep_value)]
    scored = [r for r in selected if _valid(r["sem_union"])]
    if not scored:
        return None
    iou = {}
    for cls in SEMANTIC_CLASSES:
        inter = sum(r["sem_intersection"] for r in scored if r["class"] == cls)
        union = sum(r["sem_union"] for r in scored if r["class"] == cls)
        iou[cls] = _ratio(inter, union)
    doors = {k: int(sum(r["door_" + k] for r in scored if r["class"] == "door"))
             for k in ("tp", "fp", "fn")}
    tp, fp, fn = doors["tp"], doors["fp"], doors["fn"]
    doors.update(precision=_ratio(tp, tp + fp), recall=_ratio(tp, tp + fn),
                 f1=_ratio(2 * tp, 2 * tp + fp + fn))
    return {"iou": iou, "doors": doors}


def semantic_table(rows, methods):
    """Per method the class scores on the default-suite frames, [(method, scores)] for the
    methods that have them."""
    out = []
    for method in methods:
        scores = semantic_scores(rows, method)
        if scores is not None:
            out.append((method, scores))
    return out


def semantic_by_sweep_value(rows, method, axis):
    """[(sweep value, mean over SEMANTIC_CLASSES of the class IoU)] along one lighting axis,
    the IoU of each class summed over the scenes at that value; classes absent there are
    left out of the mean."""
    values = sorted({r["sweep_value"] for r in rows if r["sweep"] == axis})
    out = []
    for v in values:
        scores = semantic_scores(rows, method, axis, v)
        if scores is None:
            continue
        present = [x for x in scores["iou"].values() if _valid(x)]
        if present:
            out.append((v, sum(present) / len(present)))
    return out


# Rows and columns of the confusion matrix, in the order the plots show them.
CONFUSION_ROWS = SEMANTIC_CLASSES + ("other",)
CONFUSION_COLUMNS = CONFUSION_ROWS + ("none",)


def confusion_matrices(results, methods):
    """Per method the confusion matrix summed over the default-suite frames of results.json
    ({method: (CONFUSION_ROWS, CONFUSION_COLUMNS, matrix of px^2)}), for the methods with
    class scores."""
    out = {}
    for frame in results.get("frames", []):
        if frame.get("sweep", NO_SWEEP) != NO_SWEEP:
            continue
        for method in methods:
            semantic = frame.get("methods", {}).get(method, {}).get("semantic")
            if not semantic:
                continue
            confusion = semantic["confusion"]
            if method not in out:
                out[method] = (CONFUSION_ROWS, CONFUSION_COLUMNS,
                               np.zeros((len(CONFUSION_ROWS), len(CONFUSION_COLUMNS))))
            rows_, cols_, matrix = out[method]
            for i, g in enumerate(rows_):
                for j, p in enumerate(cols_):
                    matrix[i, j] += float(confusion.get(g, {}).get(p, 0.0))
    return out
