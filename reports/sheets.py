"""Picture sheets: the paper's Fig. 6 panels for one scene, and the gallery of each method's
worst frames with ground truth and prediction drawn over the image."""

import matplotlib.image as mpimg
import matplotlib.patches as mpatches
import numpy as np
from matplotlib.path import Path

import style
from sheets_inputs import PANEL_STAGES


def panel_sheet(panels, title, path):
    """Six stage panels in a 2x3 sheet with captions."""
    fig = style.figure(style.SIZE_PANELS)
    axes = fig.subplots(2, 3)
    for ax, (stage, caption) in zip(axes.flat, PANEL_STAGES):
        ax.imshow(mpimg.imread(panels[stage]))
        ax.set_title(caption, fontsize=11, fontweight="normal")
        ax.set_axis_off()
    fig.suptitle(title)
    fig.subplots_adjust(left=0.01, right=0.99, top=0.9, bottom=0.01, wspace=0.04,
                        hspace=0.12)
    style.save_png(fig, path)


# --- gallery ------------------------------------------------------------------------

def _ring_path(rings):
    """A matplotlib Path of one polygon (outer ring + holes), holes reversed against the
    outer ring so that the non-zero fill rule leaves them empty whatever their stored
    orientation."""
    vertices, codes = [], []
    outer_sign = None
    for ring in rings:
        pts = np.asarray(ring, float)
        if len(pts) > 1 and np.allclose(pts[0], pts[-1]):
            pts = pts[:-1]
        if len(pts) < 3:
            continue
        x, y = pts[:, 0], pts[:, 1]
        sign = np.sign(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
        if outer_sign is None:
            outer_sign = sign
        elif sign == outer_sign:
            pts = pts[::-1]
        vertices.extend(pts.tolist() + [pts[0].tolist()])
        codes.extend([Path.MOVETO] + [Path.LINETO] * (len(pts) - 1) + [Path.CLOSEPOLY])
    return Path(vertices, codes) if vertices else None


def _draw_multipolygon(ax, multipolygon, face, edge, alpha, linestyle="-", linewidth=1.2):
    for polygon in multipolygon:
        p = _ring_path(polygon)
        if p is None:
            continue
        ax.add_patch(mpatches.PathPatch(p, facecolor=face, edgecolor="none", alpha=alpha))
        ax.add_patch(mpatches.PathPatch(p, facecolor="none", edgecolor=edge,
                                        linewidth=linewidth, linestyle=linestyle))


def _caption(row):
    where = "default suite" if row["sweep"] == "none" else \
        f"{row['sweep']} = {row['sweep_value']:g}"
    return f"{row['scene']}  ·  {where}  ·  IoU {row['mean_iou']:.2f}"


def gallery(method, entries, rows_count, color, path):
    """Worst frames of one method: per row the image with ground truth (filled by class)
    and with the predicted regions (filled by the class of the ground-truth object each
    matched, hatched grey when unmatched; ground-truth outlines dashed)."""
    size = style.gallery_size(rows_count)
    fig = style.figure(size)
    top = 1.0 - style.GALLERY_HEADER / size[1]
    fig.suptitle(f"Worst frames: {style.method_label(method)}", y=1.0 - 22.0 / size[1],
                 color=color)
    shown = ["floor", "wall", "door", "ceiling"]
    if any(o["class"] not in shown for _, (_, gt, _, _) in entries for o in gt["objects"]):
        shown.append("other")
    handles = [mpatches.Patch(color=style.CLASS_COLORS[c], label=c, alpha=0.7)
               for c in shown]
    handles.append(mpatches.Patch(facecolor="#DDDDDD", edgecolor="#555555", hatch="//",
                                  label="region matched to no object"))
    fig.legend(handles=handles, loc="upper center", ncol=len(handles), frameon=False,
               bbox_to_anchor=(0.5, 1.0 - 38.0 / size[1]))
    grid = fig.subplots(rows_count, 2, squeeze=False)
    fig.subplots_adjust(left=0.01, right=0.99, top=top, bottom=0.01, wspace=0.03,
                        hspace=0.16)
    for r in range(rows_count):
        ax_gt, ax_pred = grid[r]
        for ax in (ax_gt, ax_pred):
            ax.set_axis_off()
        if r >= len(entries):
            if r == len(entries):
                ax_gt.text(0.5, 0.5, "no further scene", ha="center", va="center",
                           color="#777777", transform=ax_gt.transAxes)
            continue
        row, (image, gt, seg, matched) = entries[r]
        pixels = mpimg.imread(image)
        for ax in (ax_gt, ax_pred):
            ax.imshow(pixels, extent=(-0.5, gt["width"] - 0.5, gt["height"] - 0.5, -0.5))
            ax.set_xlim(-0.5, gt["width"] - 0.5)
            ax.set_ylim(gt["height"] - 0.5, -0.5)
        for obj in sorted(gt["objects"], key=lambda o: o["id"]):
            c = style.CLASS_COLORS.get(obj["class"], style.CLASS_COLORS["other"])
            _draw_multipolygon(ax_gt, obj["polygons"], c, "white", 0.45)
        if seg is None:
            ax_pred.text(0.5, 0.5, "no segmentation file", ha="center", va="center",
                         transform=ax_pred.transAxes, color="white")
        else:
            for region in sorted(seg["regions"], key=lambda g: g["id"]):
                cls = matched.get(region["id"])
                if cls is None:
                    for polygon in region["polygons"]:
                        p = _ring_path(polygon)
                        if p is not None:
                            ax_pred.add_patch(mpatches.PathPatch(
                                p, facecolor="#DDDDDD", edgecolor="#555555", alpha=0.6,
                                hatch="//", linewidth=1.0))
                else:
                    _draw_multipolygon(ax_pred, region["polygons"],
                                       style.CLASS_COLORS.get(cls, "#BBBBBB"), "black", 0.45)
            for obj in gt["objects"]:
                for polygon in obj["polygons"]:
                    p = _ring_path(polygon)
                    if p is not None:
                        ax_pred.add_patch(mpatches.PathPatch(
                            p, facecolor="none", edgecolor="white", linewidth=1.0,
                            linestyle=(0, (4, 3))))
        ax_gt.set_title(_caption(row), fontsize=10, loc="left")
        n_regions = len(seg["regions"]) if seg else 0
        ax_pred.set_title(f"prediction: {n_regions} regions (ground truth dashed)",
                          fontsize=10, fontweight="normal", loc="left")
    style.save_png(fig, path)
