"""Inputs of the picture sheets (Fig. 6 panels, gallery frames), found and checked before
anything is drawn. Standard library only: imported before matplotlib is configured."""

import os

from lineseg_results import SchemaError, read_gt, read_segmentation

# Fig. 6 stages in sheet order: (key, caption). Filenames are matched by these keywords
# (first matching rule wins, so "thinned_edges" is a thinning panel, not an edge panel).
PANEL_STAGES = (
    ("edges", "Canny edges  — Fig. 6 (II)"),
    ("thinned", "thinned edges + point chains"),
    ("lines", "fitted lines  — Fig. 6 (III)"),
    ("intersections", "line intersections  — Fig. 6 (IV)"),
    ("faces", "all convex faces  — Fig. 6 (V)"),
    ("objects", "objects after homogeneity + merge  — Fig. 6 (VI)"),
)
_PANEL_RULES = (("thinned", ("thin", "chain")), ("intersections", ("intersect",)),
                ("faces", ("face", "polygon")), ("objects", ("object", "region")),
                ("lines", ("line",)), ("edges", ("edge", "canny")))


def panel_stage(filename):
    """The Fig. 6 stage a panel file shows, from its name; None when it matches no stage."""
    stem = os.path.splitext(os.path.basename(filename))[0].lower()
    for stage, words in _PANEL_RULES:
        if any(w in stem for w in words):
            return stage
    return None


def resolve_panels(inputs):
    """{stage: file} from --panels: one folder (files matched by name) or six files in sheet
    order. Raises SchemaError naming what is missing or unreadable."""
    if len(inputs) == 1 and os.path.isdir(inputs[0]):
        folder = inputs[0]
        found = {}
        for name in sorted(os.listdir(folder)):
            if not name.lower().endswith(".png"):
                continue
            stage = panel_stage(name)
            if stage and stage not in found:
                found[stage] = os.path.join(folder, name)
        missing = [s for s, _ in PANEL_STAGES if s not in found]
        if missing:
            raise SchemaError(f"{folder}: no panel PNG for stage(s) {', '.join(missing)} "
                              f"(names must contain: edges, thinned/chains, lines, "
                              f"intersections, faces/polygons, objects/regions)")
    elif len(inputs) == len(PANEL_STAGES):
        found = {stage: path for (stage, _), path in zip(PANEL_STAGES, inputs)}
    else:
        raise SchemaError(f"--panels takes one folder or {len(PANEL_STAGES)} PNG files "
                          f"(edges, thinned, lines, intersections, faces, objects), got "
                          f"{len(inputs)}")
    for path in found.values():
        check_png(path)
    return found


def check_png(path):
    try:
        with open(path, "rb") as handle:
            head = handle.read(8)
    except OSError as error:
        raise SchemaError(f"{path}: cannot read image: {error.strerror}") from None
    if head != b"\x89PNG\r\n\x1a\n":
        raise SchemaError(f"{path}: not a PNG file")


def load_gallery_frame(base_dir, frame, method):
    """(image path, gt dict, segmentation dict or None, matched {region id: class}) of one
    frame of results.json, with paths relative to base_dir. Raises SchemaError."""
    if "image" not in frame or "gt" not in frame:
        raise SchemaError(f"results.json frame {frame['scene']} ({frame.get('sweep')}="
                          f"{frame.get('sweep_value')}) has no \"image\"/\"gt\" paths")
    image = os.path.join(base_dir, frame["image"])
    check_png(image)
    gt = read_gt(os.path.join(base_dir, frame["gt"]))
    entry = frame["methods"].get(method, {})
    seg = None
    if entry.get("segmentation"):
        seg = read_segmentation(os.path.join(base_dir, entry["segmentation"]))
    classes = {o["id"]: o["class"] for o in gt["objects"]}
    matched = {}
    for obj in entry.get("objects", []):
        region = obj.get("matched_region", -1)
        if region is not None and region >= 0:
            matched[region] = obj.get("class", classes.get(obj.get("id"), "other"))
    return image, gt, seg, matched


