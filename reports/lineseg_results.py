"""Reader for the evaluation results that `lineseg eval` writes (schema lineseg.results/3;
files of lineseg.results/1 and /2 are still read, their missing columns as NaN).

The contract is eval/RESULTS_SCHEMA.md. This module is the only place in reports/ that
opens results files: it checks the schema line and the header of results.csv and the
"schema" field of results.json, converts every cell to its documented type, and raises
SchemaError naming the file (and the line and column where it applies) on anything else.
It needs only the standard library, so it can be tested and reused without matplotlib.
"""

import csv
import json
import math
import os

SCHEMA = "lineseg.results/3"
# Older schemas this reader still accepts. /1 lacks the oracle columns (ORACLE_COLUMNS),
# /1 and /2 the semantic columns (SEMANTIC_COLUMNS); missing columns read as NaN.
OLDER_SCHEMAS = ("lineseg.results/1", "lineseg.results/2")
GT_SCHEMA = "lineseg.gt/1"
SEGMENTATION_SCHEMA = "lineseg.segmentation/2"

CLASSES = ("floor", "wall", "door", "ceiling")  # scored classes, in the order plots show them
ALL_CLASS = "all"                                 # row over every scored object of a frame
SWEEPS = ("exposure", "color_temperature", "lamps", "lamp_intensity", "sun",
          "sun_intensity", "floor_gloss", "noise")
NO_SWEEP = "none"

# Per-stage timing columns, in pipeline order (the paper's Table I rows).
STAGES = ("preprocess", "edges", "lines", "intersections", "polygons", "homogeneity", "merge")

# (column, type) in the order the schema lists them. Types: str, int, float; "float?" may be
# empty (a method without that stage, or a metric of a class with no object in the frame)
# and reads as NaN.
COLUMNS = (
    ("sweep", "str"), ("sweep_value", "float"), ("scene", "str"), ("method", "str"),
    ("class", "str"), ("n_objects", "int"), ("n_excluded", "int"),
    ("mean_iou", "float?"), ("covering", "float?"), ("recall_50", "float?"),
    ("over_seg", "float?"), ("under_seg", "float?"),
    ("line_recall", "float?"), ("line_precision", "float?"), ("line_f", "float?"),
    ("n_regions", "int"), ("n_lines", "int"), ("ms_total", "float"),
) + tuple(("ms_" + s, "float?") for s in STAGES) + (
    ("exposure", "float"), ("color_temperature_k", "float"), ("lamp_count", "int"),
    ("lamp_intensity", "float"), ("sun_enabled", "int"), ("sun_intensity", "float"),
    ("floor_gloss", "float"), ("shot_noise", "float"), ("read_noise", "float"),
)
# Where the IoU is lost (eval/RESULTS_SCHEMA.md, "Oracle"), new in lineseg.results/2:
# empty when the run had no --oracle, or (the ceilings) for a method without arrangement.
ORACLE_CEILINGS = ("oracle_gt_lines", "oracle_detected_lines", "oracle_kept_faces")
LOSS_PARTS = ("loss_holes", "loss_fragments", "loss_absorbed", "loss_spill")
ORACLE_COLUMNS = tuple((c, "float?") for c in ORACLE_CEILINGS + LOSS_PARTS)
# Region classes (eval/RESULTS_SCHEMA.md, "Semantic"), new in lineseg.results/3: the
# class's pixel intersection and union [px^2] (empty on "all" rows and for a method that
# labelled no region) and, on door rows, the door detection counts.
SEMANTIC_COLUMNS = (("sem_intersection", "float?"), ("sem_union", "float?"),
                    ("door_tp", "float?"), ("door_fp", "float?"), ("door_fn", "float?"))
COLUMNS_V1 = COLUMNS
COLUMNS_V2 = COLUMNS_V1 + ORACLE_COLUMNS
COLUMNS = COLUMNS_V2 + SEMANTIC_COLUMNS
COLUMN_NAMES = tuple(name for name, _ in COLUMNS)
COLUMNS_OF_SCHEMA = {SCHEMA: COLUMNS, "lineseg.results/2": COLUMNS_V2,
                     "lineseg.results/1": COLUMNS_V1}


class SchemaError(Exception):
    """A results file that does not follow lineseg.results/3 (or a gt/segmentation file
    that does not follow its schema). The message names the file and what was expected."""


def _schema_line(path, first_line):
    text = first_line.strip()
    if not text.startswith("#") or "schema=" not in text:
        raise SchemaError(
            f"{path}: first line must be '# schema={SCHEMA}', found {first_line.strip()!r} "
            f"(not a lineseg results CSV?)")
    found = text.split("schema=", 1)[1].strip()
    if found != SCHEMA and found not in OLDER_SCHEMAS:
        raise SchemaError(f"{path}: schema is '{found}', expected '{SCHEMA}' "
                          f"(written by another version of lineseg eval?)")
    return found


def _convert(path, line_no, column, kind, text):
    if kind == "str":
        if text == "":
            raise SchemaError(f"{path}:{line_no}: column '{column}' is empty")
        return text
    if kind == "float?" and text in ("", "nan", "NaN"):
        return math.nan
    try:
        if kind == "int":
            return int(text)
        value = float(text)
    except ValueError:
        expected = "an integer" if kind == "int" else "a number"
        raise SchemaError(f"{path}:{line_no}: column '{column}' is {text!r}, expected "
                          f"{expected}") from None
    if not math.isfinite(value):
        raise SchemaError(f"{path}:{line_no}: column '{column}' is {text!r}, expected a "
                          f"finite number")
    return value


def read_csv(path):
    """Rows of DIR/results.csv as dicts {column: typed value}, in file order.

    Raises SchemaError for a missing file, another schema, a header that differs from the
    schema's columns, or a cell that is not of its column's type or allowed values."""
    path = os.fspath(path)
    try:
        handle = open(path, newline="", encoding="utf-8")
    except OSError as error:
        raise SchemaError(f"{path}: cannot read results CSV: {error.strerror}") from None
    with handle:
        first = handle.readline()
        if first == "":
            raise SchemaError(f"{path}: file is empty, expected '# schema={SCHEMA}' and a "
                              f"header")
        schema = _schema_line(path, first)
        column_names = tuple(name for name, _ in COLUMNS_OF_SCHEMA[schema])
        reader = csv.reader(handle)
        header = next(reader, None)
        if header is None:
            raise SchemaError(f"{path}: no header line after the schema line")
        header = [h.strip() for h in header]
        missing = [c for c in column_names if c not in header]
        unexpected = [c for c in header if c not in column_names]
        if missing or unexpected or len(header) != len(set(header)):
            parts = []
            if missing:
                parts.append("missing " + ", ".join(missing))
            if unexpected:
                parts.append("unexpected " + ", ".join(unexpected))
            if len(header) != len(set(header)):
                parts.append("duplicated columns")
            raise SchemaError(f"{path}:2: header does not match {schema}: "
                              + "; ".join(parts))
        kinds = dict(COLUMNS)
        rows = []
        for index, cells in enumerate(reader):
            line_no = index + 3
            if not cells:
                continue
            if len(cells) != len(header):
                raise SchemaError(f"{path}:{line_no}: {len(cells)} cells, expected "
                                  f"{len(header)} (one per header column)")
            row = {col: _convert(path, line_no, col, kinds[col], cell.strip())
                   for col, cell in zip(header, cells)}
            for col, _ in ORACLE_COLUMNS + SEMANTIC_COLUMNS:
                row.setdefault(col, math.nan)
            if row["class"] not in CLASSES + (ALL_CLASS,):
                raise SchemaError(f"{path}:{line_no}: class '{row['class']}' is not one of "
                                  + ", ".join(CLASSES + (ALL_CLASS,)))
            if row["sweep"] not in SWEEPS + (NO_SWEEP,):
                raise SchemaError(f"{path}:{line_no}: sweep '{row['sweep']}' is not one of "
                                  + ", ".join((NO_SWEEP,) + SWEEPS))
            rows.append(row)
    if not rows:
        raise SchemaError(f"{path}: no result rows after the header")
    return rows


def _load_json(path, what):
    path = os.fspath(path)
    try:
        with open(path, encoding="utf-8") as handle:
            return json.load(handle)
    except OSError as error:
        raise SchemaError(f"{path}: cannot read {what}: {error.strerror}") from None
    except json.JSONDecodeError as error:
        raise SchemaError(f"{path}:{error.lineno}: malformed JSON in {what}: "
                          f"{error.msg}") from None


def _check_schema_field(path, data, expected, older=()):
    if not isinstance(data, dict):
        raise SchemaError(f"{path}: top level is a {type(data).__name__}, expected an "
                          f"object with \"schema\": \"{expected}\"")
    found = data.get("schema")
    if found != expected and found not in older:
        raise SchemaError(f"{path}: schema is {json.dumps(found)}, expected "
                          f"\"{expected}\"")


def read_json(path):
    """DIR/results.json as a dict, after checking its schema and top-level shape."""
    data = _load_json(path, "results JSON")
    _check_schema_field(path, data, SCHEMA, OLDER_SCHEMAS)
    for key, kind in (("methods", list), ("frames", list)):
        if not isinstance(data.get(key), kind):
            raise SchemaError(f"{path}: field \"{key}\" must be a {kind.__name__}")
    for key in ("params", "software"):
        if not isinstance(data.get(key, {}), dict):
            raise SchemaError(f"{path}: field \"{key}\" must be an object")
    for i, frame in enumerate(data["frames"]):
        if not isinstance(frame, dict) or not isinstance(frame.get("methods"), dict) \
                or "scene" not in frame:
            raise SchemaError(f"{path}: frames[{i}] must be an object with \"scene\" and "
                              f"\"methods\"")
    return data


def _read_image_json(path, what, schema, list_field, older=()):
    """A per-image JSON (gt or segmentation): schema checked, width/height positive
    integers, list_field a list."""
    data = _load_json(path, what)
    _check_schema_field(path, data, schema, older)
    for key in ("width", "height"):
        if not isinstance(data.get(key), int) or data[key] <= 0:
            raise SchemaError(f"{path}: field \"{key}\" must be a positive integer")
    if not isinstance(data.get(list_field), list):
        raise SchemaError(f"{path}: field \"{list_field}\" must be a list")
    return data


def read_gt(path):
    """A gt.json (lineseg.gt/1) as a dict: width, height, objects with class and polygons."""
    return _read_image_json(path, "ground truth", GT_SCHEMA, "objects")


def read_segmentation(path):
    """A segmentation JSON (lineseg.segmentation/2, or /1 without the Manhattan frame) as a
    dict: regions with polygons, lines."""
    return _read_image_json(path, "segmentation", SEGMENTATION_SCHEMA, "regions",
                            ("lineseg.segmentation/1",))


def read_results_dir(directory):
    """(rows of results.csv, dict of results.json) of one evaluation output folder."""
    directory = os.fspath(directory)
    return (read_csv(os.path.join(directory, "results.csv")),
            read_json(os.path.join(directory, "results.json")))
