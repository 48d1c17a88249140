#!/usr/bin/python3
"""lineseg report: plots and one self-contained HTML page from an evaluation's results.

    /usr/bin/python3 reports/make_report.py --results EVAL_DIR --out REPORT_DIR
        [--panels PANEL_DIR | --panels EDGES THINNED LINES INTERSECTIONS FACES OBJECTS]
        [--panels-title TEXT] [--gallery N] [--frames-root DIR] [--methods a,b,...]
        [--title TEXT] [--york YORK_DIR] [--growth GROWTH.json] [--quiet]

Reads only EVAL_DIR/results.csv and EVAL_DIR/results.json (schema lineseg.results/1, see
eval/RESULTS_SCHEMA.md) and, for the Fig. 6 sheet and the gallery, the stage panels and
the image/gt.json/segmentation files that results.json names. Writes REPORT_DIR/plots/*.png
and REPORT_DIR/index.html (every plot embedded), each atomically, and prints the path of
index.html. All inputs are read and checked before anything is written: on a file of
another schema, a malformed or missing file, the message names the file and the exit
code is 2. Arguments are documented in reports/README.md.
"""

import argparse
import base64
import importlib.util
import math
import os
import re
import json
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

EXIT_BAD_INPUT = 2            # an input file of another schema, malformed or missing
EXIT_NO_PYTHON_PACKAGES = 3   # the interpreter lacks matplotlib, numpy or jinja2

# Checked before anything imports them: the `python3` first on PATH may be another
# interpreter without Debian's packages.
_MISSING = [m for m in ("matplotlib", "numpy", "jinja2") if importlib.util.find_spec(m) is None]
if _MISSING:
    print(f"lineseg report: error: {sys.executable} lacks {', '.join(_MISSING)}; run the "
          f"report with /usr/bin/python3 (Debian's python3-matplotlib, python3-numpy, "
          f"python3-jinja2)", file=sys.stderr)
    sys.exit(EXIT_NO_PYTHON_PACKAGES)

import findings  # noqa: E402
import labels  # noqa: E402
import lineseg_results  # noqa: E402
import sheets_inputs  # noqa: E402
import summary  # noqa: E402
from lineseg_results import SchemaError  # noqa: E402


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="make_report.py",
        description="Plots and index.html from lineseg eval results (lineseg.results/3).")
    parser.add_argument("--results", required=True, metavar="DIR",
                        help="folder holding results.csv and results.json of lineseg eval")
    parser.add_argument("--out", required=True, metavar="DIR",
                        help="report folder: index.html and plots/*.png are written here")
    parser.add_argument("--panels", nargs="+", metavar="PATH",
                        help="Fig. 6 stage panels of one scene from `lineseg segment "
                             "--stages`: their folder, or six PNGs in the order edges, "
                             "thinned+chains, lines, intersections, faces, objects")
    parser.add_argument("--panels-title", metavar="TEXT",
                        help="heading of the Fig. 6 sheet (default: names the folder)")
    parser.add_argument("--gallery", type=int, default=4, metavar="N",
                        help="worst frames per method in the gallery (default 4, 0 = none)")
    parser.add_argument("--frames-root", metavar="DIR",
                        help="folder the image/gt/segmentation paths of results.json are "
                             "relative to (default: --results)")
    parser.add_argument("--methods", metavar="A,B",
                        help="methods to show, in this order (default: results.json order)")
    parser.add_argument("--title", default="lineseg report", help="page title")
    parser.add_argument("--growth", metavar="FILE",
                        help="lineseg.growth/1 of `lineseg bench --growth --out FILE`: adds the "
                             "plot of partition time against the number of segments")
    parser.add_argument("--york", metavar="DIR",
                        help="the real-photograph section written by `lineseg report --york`: "
                             "DIR/york.json and the overlays it names (default: the section "
                             "says it was not run)")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")
    args = parser.parse_args(argv)
    if args.gallery < 0 or args.gallery > 12:
        parser.error(f"--gallery {args.gallery}: expected 0..12 frames per method")
    return args


def fail(message):
    print(f"lineseg report: error: {message}", file=sys.stderr)
    return EXIT_BAD_INPUT


def file_key(method):
    """A method name as a file-name part: lines:lsd -> lines_lsd."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", method)


class Inputs:
    """Everything the report reads, loaded and checked up front."""

    def __init__(self, args):
        self.rows, self.results = lineseg_results.read_results_dir(args.results)
        csv_methods = summary.methods_of(self.rows)
        listed = [m for m in self.results["methods"] if m in csv_methods]
        unlisted = [m for m in csv_methods if m not in self.results["methods"]]
        if unlisted:
            raise SchemaError(f"{os.path.join(args.results, 'results.csv')}: methods "
                              f"{', '.join(unlisted)} are not listed in results.json "
                              f"\"methods\" (files of two different runs?)")
        if args.methods:
            wanted = [m.strip() for m in args.methods.split(",") if m.strip()]
            unknown = [m for m in wanted if m not in csv_methods]
            if unknown:
                raise SchemaError(f"--methods: {', '.join(unknown)} not in the results "
                                  f"(they hold {', '.join(csv_methods)})")
            listed = wanted
            self.rows = [r for r in self.rows if r["method"] in wanted]
        self.methods = listed
        self.sweeps = summary.sweeps_of(self.rows)
        self.panels = None
        if args.panels:
            self.panels = sheets_inputs.resolve_panels(args.panels)
        self.gallery, self.gallery_note = {}, ""
        if args.gallery > 0:
            self._load_gallery(args)
        self.york = load_york(args.york) if args.york else None
        self.growth = load_growth(args.growth) if args.growth else None

    def _load_gallery(self, args):
        base = args.frames_root or args.results
        frames = {(f["scene"], f.get("sweep", "none"), float(f.get("sweep_value", 0.0))): f
                  for f in self.results["frames"]}
        if not any("image" in f and "gt" in f for f in frames.values()):
            self.gallery_note = ("results.json names no image/gt files for its frames, so "
                                 "the gallery of worst frames is left out.")
            return
        for method in self.methods:
            entries = []
            for row in summary.worst_frames(self.rows, method, args.gallery):
                key = (row["scene"], row["sweep"], row["sweep_value"])
                if key not in frames:
                    raise SchemaError(f"{os.path.join(args.results, 'results.json')}: no "
                                      f"frame for scene {key[0]}, {key[1]}={key[2]:g} that "
                                      f"results.csv holds")
                entries.append((row, sheets_inputs.load_gallery_frame(base, frames[key],
                                                                      method)))
            self.gallery[method] = entries


def load_json_of_schema(path, schema, what):
    """The JSON object in `path`; raises SchemaError naming the file and `what` it should
    hold when it cannot be read or its "schema" is not `schema`."""
    try:
        with open(path, encoding="utf-8") as handle:
            value = json.load(handle)
    except (OSError, ValueError) as error:
        raise SchemaError(f"{path}: cannot read {what}: {error}")
    if not isinstance(value, dict) or value.get("schema") != schema:
        found = value.get("schema") if isinstance(value, dict) else None
        raise SchemaError(f"{path}: schema {found!r}, expected {schema!r}")
    return value


def load_growth(path):
    """lineseg.growth/1 of `lineseg bench --growth`; raises SchemaError naming the file when
    it is missing, of another schema or without points."""
    growth = load_json_of_schema(path, "lineseg.growth/1", "the growth measurement")
    keys = ("segments", "full_ms", "kinetic_ms")
    if not growth.get("points") or any(k not in p for p in growth["points"] for k in keys):
        raise SchemaError(f"{path}: no points with {', '.join(keys)}")
    return growth


def load_york(york_dir):
    """york.json of `lineseg report --york` with each gallery entry's overlay as a data URI;
    raises SchemaError naming the file when it is missing or of another schema."""
    path = os.path.join(york_dir, "york.json")
    york = load_json_of_schema(path, "lineseg.report_york/1", "the real-photograph section")
    for entry in york.get("gallery", []):
        image = os.path.join(york_dir, entry["file"])
        if not os.path.isfile(image):
            raise SchemaError(f"{path}: gallery file {entry['file']} is missing")
        entry["uri"] = data_uri(image)
    return york


# An absolute path in a text shown on the page (a suite folder given by hand): replaced by
# its last part, so that the page names no machine path.
_ABSOLUTE_PATH = re.compile(r"(?<![\w.])/(?:[^\s/]+/)*[^\s/]*")


def without_paths(text):
    return _ABSOLUTE_PATH.sub(lambda m: m.group(0).rstrip("/").split("/")[-1] or "/", text)


def source_commit():
    """The commit of the checkout this script runs from (hash and commit date; not the
    subject, which may name paths), "(with uncommitted changes)" when
    its tracked files differ, or None when it does not run from a lineseg git checkout
    (an installed tree)."""
    here = os.path.realpath(HERE)

    def git(*args):
        result = subprocess.run(["git", "-C", here, *args], capture_output=True, text=True,
                                timeout=20, check=False)
        return result.stdout.strip() if result.returncode == 0 else None

    try:
        top = git("rev-parse", "--show-toplevel")
        if not top or os.path.realpath(os.path.join(top, "reports")) != here:
            return None
        commit = git("log", "-1", "--format=%H (committed %cI)")
        if not commit:
            return None
        if git("status", "--porcelain", "--untracked-files=no"):
            commit += " (with uncommitted changes)"
        return commit
    except (OSError, subprocess.SubprocessError):
        return None


def software_rows(software):
    """The Software table: commit, date, CPU and GL renderer first, then the rest sorted."""
    commit = source_commit()
    first = [("commit", commit or "not recorded (not run from a git checkout)"),
             ("date", software.get("date", "not recorded")),
             ("cpu", software.get("cpu", "not recorded")),
             ("gl_renderer", software.get("gl_renderer", "not recorded"))]
    rest = sorted((k, v) for k, v in software.items()
                  if k not in ("date", "cpu", "gl_renderer"))
    return [(k, without_paths(str(v))) for k, v in first + rest]


def data_uri(path):
    with open(path, "rb") as handle:
        return "data:image/png;base64," + base64.b64encode(handle.read()).decode("ascii")


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as handle:
        handle.write(text)
    os.replace(tmp, path)


def make_plots(inputs, args, plot_dir):
    """Draws every plot; returns [(section, file name, title, caption)] in page order."""
    import plots
    import sheets
    import style
    style.setup()
    colors = style.method_colors(inputs.methods)
    made = []

    def out(name):
        return os.path.join(plot_dir, name)

    if inputs.sweeps:
        plots.iou_overview(inputs.rows, inputs.sweeps, inputs.methods, colors,
                           out("iou_overview.png"))
        made.append(("sweeps", "iou_overview.png", "Robustness at a glance",
                     "Mean IoU over all scored objects of a frame against every lighting "
                     "axis. Line: median over the scenes and seeds at each value; band "
                     "(whiskers for sun off/on): interquartile range."))
    for axis in inputs.sweeps:
        name = f"iou_{axis}.png"
        plots.sweep_iou(inputs.rows, axis, inputs.methods, colors, out(name))
        made.append(("sweeps", name, f"IoU per class against {plots.AXIS_TITLES[axis].lower()}",
                     "Mean IoU of the one-to-one matched regions per ground-truth class, "
                     "against one lighting axis with everything else at its default. Line: "
                     "median over the scenes and seeds at each value; band: interquartile "
                     "range."))
    if inputs.sweeps:
        name = "line_recall.png"
        plots.line_recall(inputs.rows, inputs.sweeps, inputs.methods, colors, out(name))
        made.append(("sweeps", name, "Line recall against each lighting axis",
                     "Fraction of the ground-truth line length lying within 2 px of a "
                     "detected segment whose direction differs by at most 5°."))
    oracle = summary.oracle_table(inputs.rows, inputs.methods)
    if any(e["stages"] for m in oracle.values() for e in m.values()):
        plots.oracle_stages(oracle, inputs.methods, colors, out("oracle_stages.png"))
        made.append(("oracle", "oracle_stages.png", "Where the IoU is lost, stage by stage",
                     "Mean IoU per class on the default-suite frames when every decision "
                     "about a face is perfect (each face given to the ground-truth object "
                     "covering most of it): on the faces of the ground-truth lines, on the "
                     "faces of the method's own lines, on those of them stage 8 keeps; "
                     "then the method's result. Same one-to-one matching as every IoU here."))
    if oracle:
        plots.loss_parts(oracle, inputs.methods, colors, out("loss_parts.png"))
        made.append(("oracle", "loss_parts.png", "Where the result loses its IoU",
                     "Per class, the mean IoU of the result and the parts of 1 − IoU: object "
                     "pixels in no region (holes), in regions no object was matched to "
                     "(fragments), in a region matched to another object (absorbed), and "
                     "pixels of the matched region outside the object (spill)."))
    matrices = summary.confusion_matrices(inputs.results, inputs.methods)
    if matrices:
        plots.confusion(matrices, inputs.methods, out("class_confusion.png"))
        made.append(("classes", "class_confusion.png", "Confusion of region classes",
                     "Per method, the share of each ground-truth class's pixels (rows) that "
                     "lies in regions of each predicted class (columns) on the default-suite "
                     "frames; “none”: in no region, or in a region without a class."))
    if inputs.sweeps and any(summary.semantic_scores(inputs.rows, m) for m in inputs.methods):
        plots.semantic_sweeps(inputs.rows, inputs.sweeps, inputs.methods, colors,
                              out("class_iou_sweeps.png"))
        made.append(("classes", "class_iou_sweeps.png",
                     "Region classes against each lighting axis",
                     "Mean over floor, wall, door and ceiling of the class IoU (pixel "
                     "intersections and unions summed over the scenes at each value)."))
    plots.fps(inputs.rows, inputs.methods, colors, out("fps.png"))
    made.append(("speed", "fps.png", "Frames per second per method",
                 "1000 / median total segmentation time of each frame, over every frame "
                 "of the evaluation; the dashed line is the paper's 13 fps."))
    plots.timing(inputs.rows, inputs.methods, colors, out("timing_stages.png"))
    made.append(("speed", "timing_stages.png", "Time per stage (Table I, measured)",
                 "Median time of each pipeline stage over every frame, next to the paper's "
                 "Table I (384×288, 2.6 GHz). Methods without these stages show their "
                 "total only."))
    if inputs.growth:
        plots.growth(inputs.growth, out("partition_growth.png"))
        made.append(("speed", "partition_growth.png", "Partition time against segments",
                     "Stage 6 (the partition) and the faces of stage 7 on random segments of "
                     "10-60 px (`lineseg bench --growth`), median of the runs, log-log; the "
                     "exponents in the legend are least-squares slopes of log time against "
                     "log n (2: quadratic, 1: linear)."))
    if inputs.panels:
        title = args.panels_title or ("Fig. 6 stages: " + os.path.basename(
            os.path.normpath(os.path.dirname(inputs.panels["edges"]))))
        sheets.panel_sheet(inputs.panels, title, out("fig6_panels.png"))
        made.append(("stages", "fig6_panels.png", title,
                     "The panels `lineseg segment --stages` writes for one image, in the "
                     "layout of the paper's Fig. 6."))
    for method in inputs.methods:
        if method not in inputs.gallery:
            continue
        name = f"gallery_{file_key(method)}.png"
        sheets.gallery(method, inputs.gallery[method], args.gallery, colors[method],
                       out(name))
        made.append(("gallery", name, f"Worst frames: {style.method_label(method)}",
                     "Left: the image with the ground-truth objects filled by class. "
                     "Right: the predicted regions, filled with the class of the object "
                     "each was matched to; ground truth dashed."))
    return made, colors


def fmt(value, digits=3):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def timing_table(inputs):
    """Rows of the measured Table I: (stage label, paper's ms, [median ms per method])."""
    medians = {m: summary.stage_medians(inputs.rows, m) for m in inputs.methods}
    return [(labels.STAGE_LABELS[stage], labels.PAPER_TABLE_I_MS[stage],
             [medians[m].get(stage, math.nan) for m in inputs.methods])
            for stage in lineseg_results.STAGES + ("total",)]


def oracle_rows(inputs):
    """Rows of the "Where the IoU is lost" table: per method and class (plot order, then
    "all"), the four stages (NaN for a method without faces) and the four loss parts."""
    table = summary.oracle_table(inputs.rows, inputs.methods)
    rows = []
    for method in inputs.methods:
        for cls in lineseg_results.CLASSES + (lineseg_results.ALL_CLASS,):
            entry = table.get(method, {}).get(cls)
            if entry is None:
                continue
            stages = entry["stages"] or [math.nan] * 3 + [entry["mean_iou"]]
            rows.append({"method": method, "cls": cls, "frames": entry["frames"],
                         "stages": stages,
                         "loss": [entry["loss"][p] for p in lineseg_results.LOSS_PARTS]})
    return rows


def render_html(inputs, args, made, colors, plot_dir):
    import jinja2
    import style
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(os.path.join(HERE, "templates")),
        autoescape=jinja2.select_autoescape(["html", "j2"]),
        undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    env.filters["num"] = fmt
    env.filters["label"] = style.method_label
    figures = [{"section": s, "file": "plots/" + name, "title": t, "caption": c,
                "uri": data_uri(os.path.join(plot_dir, name)),
                "id": os.path.splitext(name)[0]} for s, name, t, c in made]
    software = inputs.results.get("software", {})
    params = inputs.results.get("params", {})
    context = {
        "title": args.title,
        "suite": without_paths(inputs.results.get("suite", "")),
        "findings": findings.findings(inputs.rows, inputs.methods, style.method_label),
        "york": inputs.york,
        "methods": inputs.methods,
        "colors": colors,
        "sweeps": inputs.sweeps,
        "swept_scenes": [(labels.AXIS_TITLES[axis], scenes)
                         for axis, scenes in summary.swept_scenes(inputs.rows)],
        "axes_left_out": [labels.AXIS_TITLES[axis] for axis in lineseg_results.SWEEPS
                          if axis not in inputs.sweeps],
        "figures": figures,
        "default_table": summary.default_suite_table(inputs.rows, inputs.methods),
        "sweeps_table": summary.sweeps_table(inputs.rows, inputs.methods),
        "breaking": [dict(b, axis=labels.AXIS_TITLES[b["sweep"]],
                          best=labels.format_value(b["best_value"], b["sweep"]),
                          worst=labels.format_value(b["worst_value"], b["sweep"]),
                          holds_text=labels.format_values(b["holds"], b["values"],
                                                          b["sweep"]))
                     for b in summary.breaking_points(inputs.rows, inputs.methods)],
        "timing": timing_table(inputs),
        "oracle_rows": oracle_rows(inputs),
        "semantic_rows": [{"method": m, "iou": sc["iou"], "doors": sc["doors"]}
                          for m, sc in summary.semantic_table(inputs.rows, inputs.methods)],
        "semantic_classes": summary.SEMANTIC_CLASSES,
        "classes": lineseg_results.CLASSES,
        "software": software_rows(software),
        "gl_renderer": software.get("gl_renderer", "not recorded"),
        "params": [(m, sorted(params[m].items()) if isinstance(params.get(m), dict) else [])
                   for m in inputs.methods if m in params],
        "gallery_note": inputs.gallery_note,
        "n_frames": len({(r["sweep"], r["sweep_value"], r["scene"]) for r in inputs.rows}),
        "n_scenes": len({r["scene"] for r in inputs.rows}),
        "schema": lineseg_results.SCHEMA,
    }
    return env.get_template("index.html.j2").render(**context)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        inputs = Inputs(args)
    except SchemaError as error:
        return fail(str(error))
    out_dir = os.path.abspath(args.out)
    plot_dir = os.path.join(out_dir, "plots")
    try:
        os.makedirs(plot_dir, exist_ok=True)
    except OSError as error:
        return fail(f"{args.out}: cannot create the report folder: {error.strerror}")
    own_mplconfig = None
    if not os.environ.get("MPLCONFIGDIR"):
        own_mplconfig = tempfile.mkdtemp(prefix=".mplconfig-", dir=out_dir)
        os.environ["MPLCONFIGDIR"] = own_mplconfig
    try:
        made, colors = make_plots(inputs, args, plot_dir)
        index = os.path.join(out_dir, "index.html")
        write_atomic(index, render_html(inputs, args, made, colors, plot_dir))
    finally:
        if own_mplconfig:
            shutil.rmtree(own_mplconfig, ignore_errors=True)
    if not args.quiet:
        print(index)
    return 0


if __name__ == "__main__":
    sys.exit(main())
