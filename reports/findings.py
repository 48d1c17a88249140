"""The findings paragraph at the top of the report, computed from the numbers (numpy only).

Every sentence is derived from the same aggregations as the tables below it (summary.py):
  * who wins IoU: per class and over all objects, the method with the highest mean IoU on
    the default suite (sweep none), and its margin over the runner-up;
  * who is fastest: the highest median fps over every frame, and its ratio to the next;
  * where each method breaks: over the lighting sweeps, the axis with the largest drop of
    the median IoU from its best to its worst value (summary.breaking_points), named with
    both values and the IoU at each.
Nothing here is written by hand: change the results and the paragraph changes.
"""

import math

import labels
import summary
from lineseg_results import ALL_CLASS, CLASSES


def _ok(value):
    return value is not None and not (isinstance(value, float) and math.isnan(value))


def _ranked(table, key):
    """[(value, method)] of the methods with a value for `key`, best first (ties by name)."""
    return sorted(((r[key], r["method"]) for r in table if _ok(r[key])),
                  key=lambda vm: (-vm[0], vm[1]))


def iou_sentences(rows, methods, label):
    table = summary.default_suite_table(rows, methods)
    frames = max((r["frames"] for r in table), default=0)
    if not frames:
        table = summary.sweeps_table(rows, methods)
        frames = max((r["frames"] for r in table), default=0)
        where = f"over the {frames} sweep frames"
    else:
        where = f"on the default suite ({frames} frames)"
    out = []
    ranked = _ranked(table, "iou_" + ALL_CLASS)
    if not ranked:
        return out
    best, best_method = ranked[0]
    text = (f"Best mean IoU over all objects {where}: {label(best_method)}, {best:.2f}")
    if len(ranked) > 1:
        second, second_method = ranked[1]
        text += (f", {best - second:.2f} above {label(second_method)} ({second:.2f})")
    out.append(text + ".")
    per_class = []
    for cls in CLASSES:
        r = _ranked(table, "iou_" + cls)
        if not r:
            continue
        part = f"{cls} {label(r[0][1])} ({r[0][0]:.2f}"
        if len(r) > 1:
            part += f", +{r[0][0] - r[1][0]:.2f} over {label(r[1][1])}"
        per_class.append(part + ")")
    if per_class:
        out.append("Per class the winner is: " + "; ".join(per_class) + ".")
    return out


def speed_sentence(rows, methods, label):
    fps = []
    for m in methods:
        values = summary.fps_values(rows, m)
        if values:
            fps.append((float(summary.quartiles(values)[1]), m))
    fps.sort(key=lambda vm: (-vm[0], vm[1]))
    if not fps:
        return []
    text = f"Fastest: {label(fps[0][1])} at {fps[0][0]:.0f} frames per second (median over every frame)"
    if len(fps) > 1 and fps[1][0] > 0:
        text += (f", {fps[0][0] / fps[1][0]:.1f}× {label(fps[1][1])} ({fps[1][0]:.0f} fps)")
    slowest = fps[-1]
    if len(fps) > 2:
        text += f"; slowest {label(slowest[1])} ({slowest[0]:.0f} fps)"
    return [text + "."]


def breaking_sentences(rows, methods, label):
    points = summary.breaking_points(rows, methods)
    out = []
    for m in methods:
        mine = [b for b in points if b["method"] == m]
        if not mine:
            continue
        worst = max(mine, key=lambda b: (b["drop"], b["sweep"]))
        axis = labels.AXIS_TITLES[worst["sweep"]].lower()
        if worst["drop"] < 0.02:
            out.append(f"{label(m)} holds up on every lighting axis (median IoU changes by at "
                       f"most {worst['drop']:.2f}).")
            continue
        out.append(
            f"{label(m)} breaks most under {axis}: median IoU "
            f"{worst['best_iou']:.2f} at {labels.format_value(worst['best_value'], worst['sweep'])}"
            f", {worst['worst_iou']:.2f} at "
            f"{labels.format_value(worst['worst_value'], worst['sweep'])} "
            f"(−{worst['drop']:.2f}); it holds 90% of its best at "
            f"{labels.format_values(worst['holds'], worst['values'], worst['sweep'])}.")
    return out


def findings(rows, methods, label=str):
    """The sentences of the findings paragraph, in order: IoU, speed, breaking points."""
    return (iou_sentences(rows, methods, label) + speed_sentence(rows, methods, label)
            + breaking_sentences(rows, methods, label))
