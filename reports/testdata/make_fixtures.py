#!/usr/bin/python3
"""Writes the synthetic fixtures in reports/testdata/ (run by hand; the outputs are committed).

    /usr/bin/python3 reports/testdata/make_fixtures.py reports/testdata

The numbers are made up but shaped like a real evaluation, so that every plot and table of
the report has something to show and the tests have known answers:
  * 4 scenes (2 hand-written, 2 procedural seeds) x 3 methods (paper, issa, felzenszwalb)
    x the default suite (sweep=none) and every illumination sweep of lineseg.results/1;
  * each method's IoU per class follows a smooth model of the lighting axis plus seeded
    jitter: the paper's method loses doors in the dark and with strong noise, ISSA loses
    more under over-exposure, felzenszwalb (colour only) suffers from gloss and shadows;
  * felzenszwalb has no lines (empty line metrics) and no per-stage timing;
  * the default-suite frames (sweep=none) carry the oracle columns, as `lineseg report`
    writes them: ceilings that close a fixed share of each stage's headroom above the
    result (none for felzenszwalb, which has no faces) and loss parts that sum to
    1 - mean_iou; drawn from their own seeded generator, so the other numbers are those
    of the schema-1 fixtures;
  * frames/<scene>/ holds image.png, gt.json and one segmentation JSON per method (shared
    by all lighting variants of the scene, a fixture simplification), panels/ six PNGs in
    the form `lineseg segment --stages` writes them.
Only the standard library and numpy are used; PNGs are written by a small encoder here.
"""

import csv
import json
import math
import os
import random
import struct
import sys
import zlib

import numpy as np

SCHEMA = "lineseg.results/3"
W, H = 384, 288
SEED = 20261214  # fixed seed of every jitter below

SCENES = ("plain_corridor", "doors_open", "random_7_0", "random_7_1")
METHODS = ("felzenszwalb", "issa", "paper")
CLASSES = ("floor", "wall", "door", "ceiling")
SWEEP_VALUES = {
    "exposure": (0.1, 0.2, 0.5, 1.0, 2.0, 4.0),
    "color_temperature": (2500, 4000, 5500, 7000, 9000),
    "lamps": (1, 2, 3, 4, 6),
    "lamp_intensity": (0.25, 0.5, 1.0, 2.0, 4.0),
    "sun": (0, 1),
    "sun_intensity": (0.5, 1.0, 2.0, 4.0),
    "floor_gloss": (0.0, 0.25, 0.5, 0.75, 1.0),
    "noise": (0.0, 0.01, 0.02, 0.05, 0.1),
}
DEFAULT_LIGHTING = {"exposure": 1.0, "color_temperature_k": 4000.0, "lamp_count": 3,
                    "lamp_intensity": 1.0, "sun_enabled": 0, "sun_intensity": 0.0,
                    "floor_gloss": 0.2, "shot_noise": 0.005, "read_noise": 0.002}
BASE_IOU = {  # method -> class -> IoU under ordinary light
    "paper": {"floor": 0.93, "wall": 0.89, "door": 0.86, "ceiling": 0.90},
    "issa": {"floor": 0.88, "wall": 0.82, "door": 0.74, "ceiling": 0.85},
    "felzenszwalb": {"floor": 0.80, "wall": 0.70, "door": 0.55, "ceiling": 0.78},
}
BASE_LINES = {"paper": (0.92, 0.81), "issa": (0.86, 0.74), "felzenszwalb": (None, None)}
STAGE_MS = {  # method -> stage -> median ms at 384x288 (None: the method has no such stage)
    "paper": {"preprocess": 0.31, "edges": 0.62, "lines": 0.48, "intersections": 0.21,
              "polygons": 0.34, "homogeneity": 0.42, "merge": 0.09},
    "issa": {"preprocess": 0.35, "edges": 0.64, "lines": 1.90, "intersections": None,
             "polygons": None, "homogeneity": None, "merge": 1.40},
    "felzenszwalb": None,
}
FELZ_TOTAL_MS = 9.5


def lighting_for(sweep, value):
    light = dict(DEFAULT_LIGHTING)
    key = {"exposure": "exposure", "color_temperature": "color_temperature_k",
           "lamps": "lamp_count", "lamp_intensity": "lamp_intensity", "sun": "sun_enabled",
           "sun_intensity": "sun_intensity", "floor_gloss": "floor_gloss",
           "noise": "shot_noise"}.get(sweep)
    if key:
        light[key] = int(value) if key in ("lamp_count", "sun_enabled") else float(value)
    if sweep == "sun_intensity":
        light["sun_enabled"] = 1
    if sweep == "sun" and value:
        light["sun_intensity"] = 1.0
    return light


def penalty(method, cls, sweep, value):
    """How much IoU a frame loses against ordinary light (the fixture's made-up physics)."""
    dark_weak = {"paper": 0.35, "issa": 0.45, "felzenszwalb": 0.30}[method]
    if sweep == "exposure":
        log = math.log2(value)
        over = {"paper": 0.05, "issa": 0.10, "felzenszwalb": 0.07}[method]
        p = dark_weak * max(0.0, -log - 1.0) ** 1.5 / 2.3 + over * max(0.0, log) ** 2
    elif sweep == "color_temperature":
        p = (0.02 if method != "felzenszwalb" else 0.08) * abs(value - 5000) / 4000
    elif sweep == "lamps":
        p = 0.10 * max(0, 3 - value) / 2
    elif sweep == "lamp_intensity":
        p = 0.12 * abs(math.log2(value)) / 2
    elif sweep == "sun":
        p = value * {"paper": 0.05, "issa": 0.08, "felzenszwalb": 0.18}[method]
    elif sweep == "sun_intensity":
        p = {"paper": 0.03, "issa": 0.05, "felzenszwalb": 0.10}[method] * value
    elif sweep == "floor_gloss":
        p = value * {"paper": 0.10, "issa": 0.14, "felzenszwalb": 0.25}[method]
        if cls != "floor":
            p *= 0.2
    elif sweep == "noise":
        p = value * {"paper": 2.5, "issa": 3.5, "felzenszwalb": 1.2}[method]
    else:
        p = 0.0
    if cls == "door":
        p *= 1.5
    return p


def clamp01(x):
    return min(1.0, max(0.0, x))


def fmt(x):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    if isinstance(x, int):
        return str(x)
    return f"{x:.4g}"


ORACLE_SEED = SEED + 1
SEMANTIC_SEED = SEED + 2
# method -> share of the headroom above the previous stage that each ceiling adds:
# (kept faces over the result, detected lines over kept faces, ground-truth lines over
# detected lines).
ORACLE_HEADROOM = {"paper": (0.55, 0.45, 0.8), "issa": (0.5, 0.6, 0.85)}
LOSS_WEIGHTS = (0.3, 0.3, 0.25, 0.15)  # holes, fragments, absorbed, spill


def oracle_cells(rng, method, sweep, mean_iou):
    """The 7 oracle cells of one row: 3 ceilings and 4 loss parts."""
    if sweep != "none" or math.isnan(mean_iou):
        return [math.nan] * 7
    ceilings = [math.nan] * 3
    if method in ORACLE_HEADROOM:
        kept_share, detected_share, gt_share = ORACLE_HEADROOM[method]
        kept = mean_iou + (1 - mean_iou) * kept_share
        detected = kept + (1 - kept) * detected_share
        ceilings = [detected + (1 - detected) * gt_share, detected, kept]
    weights = [w * math.exp(rng.gauss(0.0, 0.2)) for w in LOSS_WEIGHTS]
    loss = [(1 - mean_iou) * w / sum(weights) for w in weights]
    return ceilings + loss


# Region classes: each class's semantic IoU sits this much above the method's mean matched
# IoU of the class (a wall cut in two still has every pixel classed wall).
SEMANTIC_LIFT = {"paper": 0.12, "issa": 0.08, "felzenszwalb": 0.05}
SEMANTIC_CLASSES = ("floor", "ceiling", "wall", "door", "other")


def semantic_cells(rng, method, per_class, doors_iou):
    """({class: (I, U)} for CLASSES, door (tp, fp, fn), the results.json "semantic"
    object) of one frame and method, consistent with each other: the confusion row of a
    class holds I on its diagonal and spreads the rest over the other classes and none."""
    cells, gt_area, predicted = {}, {}, {}
    confusion = {g: {p: 0.0 for p in SEMANTIC_CLASSES + ("none",)} for g in SEMANTIC_CLASSES}
    for cls in SEMANTIC_CLASSES:
        area = float(rng.randint(4000, 40000)) if cls in per_class else 1500.0
        ious = per_class.get(cls, [0.5])
        iou = clamp01(sum(ious) / len(ious) + SEMANTIC_LIFT[method] + rng.gauss(0.0, 0.02))
        pred = area * (1.0 + rng.uniform(-0.1, 0.1))
        inter = min(area, pred, iou * (area + pred) / (1.0 + iou))
        cells[cls] = (inter, area + pred - inter)
        gt_area[cls], predicted[cls] = area, pred
        confusion[cls][cls] = inter
        others = [p for p in SEMANTIC_CLASSES + ("none",) if p != cls]
        weights = [rng.uniform(0.2, 1.0) for _ in others]
        for p, w in zip(others, weights):
            confusion[cls][p] = (area - inter) * w / sum(weights)
    tp = sum(1 for i in doors_iou if i >= 0.5)
    fp = rng.randint(0, 1)
    door = (tp, fp, len(doors_iou) - tp)
    semantic = {"confusion": {g: {p: round(v, 3) for p, v in row.items()}
                              for g, row in confusion.items()},
                "gt_area": {c: round(v, 3) for c, v in gt_area.items()},
                "predicted_area": {c: round(v, 3) for c, v in predicted.items()},
                "doors": {"tp": door[0], "fp": door[1], "fn": door[2]}}
    return cells, door, semantic


def frames():
    yield ("none", 0.0)
    for sweep, values in SWEEP_VALUES.items():
        for value in values:
            yield (sweep, float(value))


def make_results(out):
    rng = random.Random(SEED)
    oracle_rng = random.Random(ORACLE_SEED)
    header = ["sweep", "sweep_value", "scene", "method", "class", "n_objects", "n_excluded",
              "mean_iou", "covering", "recall_50", "over_seg", "under_seg", "line_recall",
              "line_precision", "line_f", "n_regions", "n_lines", "ms_total"] + \
             ["ms_" + s for s in STAGE_MS["paper"]] + list(DEFAULT_LIGHTING) + \
             ["oracle_gt_lines", "oracle_detected_lines", "oracle_kept_faces", "loss_holes",
              "loss_fragments", "loss_absorbed", "loss_spill"] + \
             ["sem_intersection", "sem_union", "door_tp", "door_fp", "door_fn"]
    semantic_rng = random.Random(SEMANTIC_SEED)
    rows, json_frames = [], []
    for sweep, value in frames():
        for scene in SCENES:
            light = lighting_for(sweep, value)
            frame = {"scene": scene, "sweep": sweep, "sweep_value": value,
                     "lighting": light, "image": f"frames/{scene}/image.png",
                     "gt": f"frames/{scene}/gt.json", "methods": {}}
            for method in METHODS:
                per_class, objects = {c: [] for c in CLASSES}, []
                for index, (cls, _) in enumerate(corridor(scene)):
                    iou = clamp01(BASE_IOU[method][cls] - penalty(method, cls, sweep, value)
                                  + rng.gauss(0.0, 0.03))
                    per_class[cls].append(iou)
                    # Object ids are gt.json's; region ids the index in the segmentation
                    # file (felzenszwalb has no region for the last door, see make_frames).
                    missed = method == "felzenszwalb" and index == len(corridor(scene)) - 1
                    objects.append({"id": index + 1, "class": cls,
                                    "area": rng.randint(800, 30000),
                                    "iou": 0.0 if missed else round(iou, 3),
                                    "matched_region": -1 if missed else index})
                    if missed:
                        per_class[cls][-1] = 0.0
                recall, precision = BASE_LINES[method]
                if recall is not None:
                    drop = penalty(method, "wall", sweep, value) * 0.8
                    recall = clamp01(recall - drop + rng.gauss(0.0, 0.015))
                    precision = clamp01(precision - drop * 0.6 + rng.gauss(0.0, 0.015))
                    line_f = 2 * recall * precision / (recall + precision)
                    n_lines = int(60 * recall + rng.randint(0, 8))
                else:
                    recall = precision = line_f = math.nan
                    n_lines = 0
                jitter = math.exp(rng.gauss(0.0, 0.08))
                if STAGE_MS[method] is None:
                    stage_ms = {s: math.nan for s in STAGE_MS["paper"]}
                    total = FELZ_TOTAL_MS * jitter
                else:
                    stage_ms = {s: (math.nan if v is None else v * jitter * math.exp(
                        rng.gauss(0.0, 0.05))) for s, v in STAGE_MS[method].items()}
                    total = sum(v for v in stage_ms.values() if not math.isnan(v)) * 1.03
                n_regions = int(7 + rng.randint(0, 6))
                sem_cells, door_counts, semantic = semantic_cells(
                    semantic_rng, method, {c: v for c, v in per_class.items() if v},
                    per_class["door"])
                classes_json = {}
                all_ious = [i for c in CLASSES for i in per_class[c]]
                for cls in CLASSES + ("all",):
                    ious = all_ious if cls == "all" else per_class[cls]
                    metrics = {
                        "n_objects": len(ious), "n_excluded": rng.randint(0, 1),
                        "mean_iou": sum(ious) / len(ious),
                        "covering": clamp01(sum(ious) / len(ious) + 0.02),
                        "recall_50": sum(1 for i in ious if i >= 0.5) / len(ious),
                        "over_seg": 1.0 + rng.uniform(0.0, 0.6),
                        "under_seg": 1.0 + rng.uniform(0.0, 0.3)}
                    classes_json[cls] = {k: round(v, 4) for k, v in metrics.items()}
                    oracle = oracle_cells(oracle_rng, method, sweep, metrics["mean_iou"])
                    rows.append([sweep, fmt(value), scene, method, cls, metrics["n_objects"],
                                 metrics["n_excluded"]] +
                                [fmt(metrics[k]) for k in ("mean_iou", "covering",
                                                           "recall_50", "over_seg",
                                                           "under_seg")] +
                                [fmt(recall), fmt(precision), fmt(line_f), n_regions,
                                 n_lines, fmt(total)] +
                                [fmt(stage_ms[s]) for s in STAGE_MS["paper"]] +
                                [fmt(light[k]) for k in DEFAULT_LIGHTING] +
                                [fmt(v) for v in oracle] +
                                ([fmt(sem_cells[cls][0]), fmt(sem_cells[cls][1])]
                                 if cls != "all" else ["", ""]) +
                                (list(door_counts) if cls == "door" else ["", "", ""]))
                timing = {s: round(v, 4) for s, v in stage_ms.items() if not math.isnan(v)}
                timing["total"] = round(total, 4)
                lines = ({} if math.isnan(recall) else
                         {"recall": round(recall, 4), "precision": round(precision, 4),
                          "f": round(line_f, 4)})
                frame["methods"][method] = {
                    "objects": objects, "classes": classes_json, "lines": lines,
                    "timing_ms": timing, "segmentation": f"frames/{scene}/{method}.json",
                    "semantic": semantic}
            json_frames.append(frame)
    rows.sort(key=lambda r: (r[0], float(r[1]), r[2], r[3], r[4]))
    with open(os.path.join(out, "results.csv"), "w", newline="") as handle:
        handle.write(f"# schema={SCHEMA}\n")
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(header)
        writer.writerows(rows)
    results = {
        "schema": SCHEMA, "suite": "testdata (synthetic fixture)", "methods": ["paper", "issa", "felzenszwalb"],
        "params": {
            "paper": {"canny_low": 40, "canny_high": 120, "min_chain_px": 12,
                      "string_height_px": 1.5, "fit": "total_least_squares",
                      "homogeneity_threshold": 0.6, "merge_yuv_distance": 12.0},
            "issa": {"canny_low": 40, "canny_high": 120, "min_line_px": 20,
                     "merge_color_distance": 18.0},
            "felzenszwalb": {"sigma": 0.8, "k": 300, "min_size": 200}},
        "software": {"lineseg": "0.1.0 (fixture)", "opencv": "4.6.0", "eigen": "3.4.0",
                     "openimageio": "2.4.7", "mesa": "22.3.6",
                     "gl_renderer": "llvmpipe (LLVM 15.0.6, 256 bits)",
                     "compiler": "g++ 12.2.0", "cpu": "fixture CPU, 2 cores"},
        "frames": json_frames}
    with open(os.path.join(out, "results.json"), "w") as handle:
        json.dump(results, handle, sort_keys=True, separators=(",", ":"))
        handle.write("\n")


# --- images: a tiny deterministic PNG encoder and rasterizer ---------------------------

def write_png(path, rgb):
    """8-bit RGB numpy array (H, W, 3) -> PNG file, no metadata."""
    h, w, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].astype(np.uint8).tobytes() for y in range(h))

    def chunk(tag, data):
        return (struct.pack(">I", len(data)) + tag + data +
                struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as handle:
        handle.write(png)


def inside(ring, xs, ys):
    """Even-odd point-in-polygon test of pixel centres against an open ring."""
    result = np.zeros(xs.shape, bool)
    n = len(ring)
    for i in range(n):
        (x0, y0), (x1, y1) = ring[i], ring[(i + 1) % n]
        crosses = (y0 > ys) != (y1 > ys)
        with np.errstate(divide="ignore", invalid="ignore"):
            x_at = x0 + (ys - y0) * (x1 - x0) / (y1 - y0)
        result ^= crosses & (xs < x_at)
    return result


def fill(img, rings, color):
    ys, xs = np.mgrid[0:H, 0:W].astype(float)
    mask = np.zeros((H, W), bool)
    for ring in rings:
        mask ^= inside(ring, xs, ys)
    img[mask] = color


def draw_segment(img, x0, y0, x1, y1, color, width=1):
    n = int(max(abs(x1 - x0), abs(y1 - y0))) * 2 + 2
    for t in np.linspace(0.0, 1.0, n):
        x, y = int(round(x0 + t * (x1 - x0))), int(round(y0 + t * (y1 - y0)))
        r = width // 2
        img[max(0, y - r):min(H, y + r + 1), max(0, x - r):min(W, x + r + 1)] = color


def corridor(scene):
    """Ground-truth objects of a made-up corridor view: list of (class, MultiPolygon)."""
    k = SCENES.index(scene)
    bx0, bx1 = 150 + 8 * k, 240 - 4 * k
    by0, by1 = 100 + 3 * k, 175 - 2 * k

    def on_left(x):  # y of the left wall's top and bottom edge at column x
        t = x / bx0
        return (t * by0, H + t * (by1 - H))

    def on_right(x):
        t = (W - x) / (W - bx1)
        return (t * by0, H + t * (by1 - H))
    door_left = []
    for xa, xb in ((30, 80), (100, 125))[: 2 if scene != "random_7_1" else 1]:
        (ta, ba), (tb, bb) = on_left(xa), on_left(xb)
        door_left.append([(xa, ba), (xa, ba - 0.8 * (ba - ta)),
                          (xb, bb - 0.8 * (bb - tb)), (xb, bb)])
    left_wall = [[(0, 0), (bx0, by0), (bx0, by1), (0, H)]] + door_left
    objects = [
        ("floor", [[[(0, H), (bx0, by1), (bx1, by1), (W, H)]]]),
        ("ceiling", [[[(0, 0), (W, 0), (bx1, by0), (bx0, by0)]]]),
        ("wall", [left_wall]),
        ("wall", [[[(bx0, by0), (bx1, by0), (bx1, by1), (bx0, by1)]]]),
        ("wall", [[[(W, 0), (W, H), (bx1, by1), (bx1, by0)]]]),
    ] + [("door", [[ring]]) for ring in door_left]
    return objects


CLASS_RGB = {"floor": (150, 120, 90), "wall": (205, 200, 185), "door": (120, 70, 40),
             "ceiling": (235, 235, 230)}


def close(ring):
    return [[round(x, 2), round(y, 2)] for x, y in ring] + [[round(ring[0][0], 2),
                                                            round(ring[0][1], 2)]]


def signed_area(ring):
    return 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1]))


def oriented(polygon):
    """Outer ring with positive signed area, holes negative (core/geometry.h)."""
    rings = []
    for i, ring in enumerate(polygon):
        want_positive = i == 0
        rings.append(ring if (signed_area(ring) > 0) == want_positive else ring[::-1])
    return rings


def make_frames(out):
    rng = np.random.default_rng(SEED)
    for scene in SCENES:
        folder = os.path.join(out, "frames", scene)
        os.makedirs(folder, exist_ok=True)
        objects = corridor(scene)
        img = np.zeros((H, W, 3), np.uint8)
        for cls, mpoly in objects:
            for polygon in mpoly:
                fill(img, polygon, CLASS_RGB[cls])
        shade = np.round(np.linspace(0.75, 1.05, H) * 16) / 16  # banded: compresses well
        write_png(os.path.join(folder, "image.png"),
                  np.clip(img * shade[:, None, None], 0, 255).astype(np.uint8))
        gt = {"schema": "lineseg.gt/1", "width": W, "height": H,
              "lighting": DEFAULT_LIGHTING,
              "objects": [{"id": i + 1, "class": cls,
                           "polygons": [[close(r) for r in oriented(p)] for p in mpoly],
                           "area": 0.0} for i, (cls, mpoly) in enumerate(objects)],
              "lines": []}
        with open(os.path.join(folder, "gt.json"), "w") as handle:
            json.dump(gt, handle, indent=1)
        for m, method in enumerate(METHODS):
            # Prediction: every vertex moved by a method-dependent amount; felzenszwalb
            # misses the last door.
            amount = {"paper": 2.0, "issa": 5.0, "felzenszwalb": 9.0}[method]
            regions = []
            for i, (cls, mpoly) in enumerate(objects):
                if method == "felzenszwalb" and cls == "door" and i == len(objects) - 1:
                    continue
                polygons = []
                for polygon in mpoly:
                    rings = [[(x + rng.normal(0, amount), y + rng.normal(0, amount))
                              for x, y in ring] for ring in polygon]
                    polygons.append([close(r) for r in oriented(rings)])
                regions.append({"id": len(regions), "polygons": polygons,
                                "mean_yuv": [128, 128, 128], "area": 0.0, "faces": 1,
                                "neighbours": []})
            seg = {"schema": "lineseg.segmentation/1", "image": "image.png", "width": W,
                   "height": H, "method": method, "params": {}, "lines": [],
                   "regions": regions, "timing_ms": {"total": 1.0}}
            with open(os.path.join(folder, f"{method}.json"), "w") as handle:
                json.dump(seg, handle, indent=1)


def make_panels(out):
    """Six stage panels of the first scene, as `lineseg segment --stages` would write."""
    folder = os.path.join(out, "panels")
    os.makedirs(folder, exist_ok=True)
    objects = corridor(SCENES[0])
    edges = []
    for _, mpoly in objects:
        for polygon in mpoly:
            for ring in polygon:
                edges += [(ring[i], ring[(i + 1) % len(ring)]) for i in range(len(ring))]
    edges = sorted({tuple(sorted(e)) for e in edges})
    edges = [e for e in edges if not all(p[0] in (0, W) or p[1] in (0, H) for p in e)]
    rng = np.random.default_rng(SEED + 1)
    black = np.zeros((H, W, 3), np.uint8)
    img = black.copy()
    for (x0, y0), (x1, y1) in edges:
        draw_segment(img, x0, y0, x1, y1, (255, 255, 255))
    write_png(os.path.join(folder, "stage1_edges.png"), img)
    img = black.copy()
    for (x0, y0), (x1, y1) in edges:
        draw_segment(img, x0, y0, x1, y1, tuple(int(c) for c in rng.integers(80, 255, 3)))
    write_png(os.path.join(folder, "stage2_thinned_chains.png"), img)
    img = np.full((H, W, 3), 255, np.uint8)
    for (x0, y0), (x1, y1) in edges:
        draw_segment(img, x0, y0, x1, y1, (220, 30, 30), width=2)
    write_png(os.path.join(folder, "stage3_lines.png"), img)
    img = np.full((H, W, 3), 255, np.uint8)
    for (x0, y0), (x1, y1) in edges:
        draw_segment(img, x0, y0, x1, y1, (170, 170, 170))
    for (x0, y0), (x1, y1) in edges:
        for x, y in ((x0, y0), (x1, y1)):
            x, y = int(min(W - 3, max(2, x))), int(min(H - 3, max(2, y)))
            img[y - 2:y + 3, x - 2:x + 3] = (0, 90, 220)
    write_png(os.path.join(folder, "stage4_intersections.png"), img)
    img = np.zeros((H, W, 3), np.uint8)
    for _, mpoly in objects:
        for polygon in mpoly:
            fill(img, polygon, tuple(int(c) for c in rng.integers(40, 255, 3)))
    write_png(os.path.join(folder, "stage5_faces.png"), img)
    img = np.zeros((H, W, 3), np.uint8)
    for cls, mpoly in objects:
        for polygon in mpoly:
            fill(img, polygon, CLASS_RGB[cls])
    write_png(os.path.join(folder, "stage6_objects.png"), img)


def make_growth(out):
    """growth.json: lineseg.growth/1 as `lineseg bench --growth --out` writes it, with the
    full arrangement quadratic and the kinetic partition linear in the segments (the full
    one left out past 1000 segments, as the bench does)."""
    points = []
    for n in (10, 20, 50, 100, 200, 500, 1000, 2000):
        full = 0.0 if n > 1000 else round(0.002 * n * n, 4)
        points.append({"full_faces": 0 if n > 1000 else n * n // 4, "full_ms": full,
                       "kinetic_faces": 5 * n, "kinetic_ms": round(0.05 * n, 4),
                       "segments": n})
    growth = {"full_exponent": 2.0, "height": 480, "kinetic_exponent": 1.0, "kinetic_hits": 2,
              "points": points, "schema": "lineseg.growth/1", "width": 640}
    with open(os.path.join(out, "growth.json"), "w", encoding="utf-8") as handle:
        json.dump(growth, handle, indent=4, sort_keys=True)
        handle.write("\n")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    make_results(out)
    make_growth(out)
    make_frames(out)
    make_panels(out)


if __name__ == "__main__":
    main()
