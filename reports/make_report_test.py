#!/usr/bin/python3
"""Tests of reports/: the reader, the aggregations, and make_report.py end to end on the
synthetic fixtures of reports/testdata/ (see make_fixtures.py there).

    /usr/bin/python3 reports/make_report_test.py [TestCase ...]

ctest runs each TestCase as reports/make_report_test.<TestCase> (label unit).
"""

import base64
import csv
import html.parser
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import findings  # noqa: E402
import labels  # noqa: E402
import lineseg_results  # noqa: E402
import sheets_inputs  # noqa: E402
import summary  # noqa: E402

SCRIPT = os.path.join(HERE, "make_report.py")
TESTDATA = os.path.join(HERE, "testdata")
PANELS = os.path.join(TESTDATA, "panels")
GROWTH = os.path.join(TESTDATA, "growth.json")

# What the fixtures must produce: every sweep axis of lineseg.results/3 is in them, three
# methods, gallery of 4 frames. Sizes are the design sizes of style.py, written out here
# so that a change of layout that changes a size is a deliberate change of this table.
GALLERY_ROWS = 4
EXPECTED_PNGS = dict(
    [(f"iou_{axis}.png", (1200, 860)) for axis in lineseg_results.SWEEPS] +
    [("iou_overview.png", (1600, 820)), ("line_recall.png", (1600, 820)), ("fps.png", (1000, 620)),
     ("timing_stages.png", (1200, 760)), ("fig6_panels.png", (1200, 700)),
     ("partition_growth.png", (1000, 620)),
     ("oracle_stages.png", (1200, 860)), ("loss_parts.png", (1200, 760)),
     ("class_iou_sweeps.png", (1600, 820)), ("class_confusion.png", (3 * 420, 400 + 60))] +
    [(f"gallery_{m}.png", (840, 90 + 330 * GALLERY_ROWS))
     for m in ("paper", "issa", "felzenszwalb")])


def run_report(results, out, *extra, env_extra=None, drop_mplconfig=False):
    env = dict(os.environ)
    if drop_mplconfig:
        env.pop("MPLCONFIGDIR", None)
    env.update(env_extra or {})
    return subprocess.run([sys.executable, SCRIPT, "--results", results, "--out", out,
                           "--quiet", *extra], capture_output=True, text=True, env=env,
                          timeout=300)


class _TagBalance(html.parser.HTMLParser):
    """Records every start/end tag mismatch of a page (void elements excepted)."""
    VOID = {"meta", "img", "br", "hr", "link", "input"}

    def __init__(self):
        super().__init__()
        self.stack, self.errors = [], []

    def handle_starttag(self, tag, attrs):
        if tag not in self.VOID:
            self.stack.append((tag, self.getpos()))

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1][0] != tag:
            self.errors.append(f"</{tag}> at line {self.getpos()[0]} closes "
                               f"{self.stack[-1] if self.stack else 'nothing'}")
        else:
            self.stack.pop()


def png_info(path):
    """(width, height) of a PNG after checking its signature, every chunk's CRC, and that
    its image data inflate to exactly height rows of the declared width: a real, complete
    PNG, not just a file named .png."""
    with open(path, "rb") as handle:
        data = handle.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise AssertionError(f"{path}: no PNG signature")
    pos, idat, header, chunks = 8, b"", None, []
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        tag = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(tag + body) & 0xFFFFFFFF != crc:
            raise AssertionError(f"{path}: bad CRC in chunk {tag!r}")
        chunks.append(tag)
        if tag == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif tag == b"IDAT":
            idat += body
        pos += 12 + length
    if header is None or chunks[-1] != b"IEND":
        raise AssertionError(f"{path}: missing IHDR or IEND")
    width, height, depth, color_type = header[:4]
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[color_type]
    expected = height * (1 + width * channels * depth // 8)
    if len(zlib.decompress(idat)) != expected:
        raise AssertionError(f"{path}: image data do not fill {width}x{height}")
    forbidden = [t for t in chunks if t in (b"tEXt", b"iTXt", b"zTXt", b"tIME")]
    if forbidden:
        raise AssertionError(f"{path}: metadata chunks {forbidden} (not deterministic)")
    return width, height


class ReportOutputTest(unittest.TestCase):
    """make_report.py on the fixtures: every plot, real PNGs of the design size, embedded
    in index.html, and the same bytes on a second run."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="lineseg_report_test_")
        cls.out = os.path.join(cls.tmp, "a")
        cls.first = run_report(TESTDATA, cls.out, "--panels", PANELS, "--gallery",
                             str(GALLERY_ROWS), "--growth", GROWTH)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_runs_cleanly(self):
        self.assertEqual(self.first.returncode, 0, self.first.stderr)
        self.assertEqual(self.first.stdout, "", "--quiet must print nothing")

    def test_every_expected_png_is_a_real_png_of_its_size(self):
        plot_dir = os.path.join(self.out, "plots")
        written = sorted(n for n in os.listdir(plot_dir))
        self.assertEqual(written, sorted(EXPECTED_PNGS), "plots written != plots expected")
        for name, size in sorted(EXPECTED_PNGS.items()):
            with self.subTest(png=name):
                self.assertEqual(png_info(os.path.join(plot_dir, name)), size)

    def test_index_embeds_each_png_and_nothing_external(self):
        with open(os.path.join(self.out, "index.html"), encoding="utf-8") as handle:
            html = handle.read()
        images = {name: data for data, name in re.findall(
            r'<img src="data:image/png;base64,([A-Za-z0-9+/=]+)" data-file="plots/([^"]+)"',
            html)}
        self.assertEqual(sorted(images), sorted(EXPECTED_PNGS))
        for name in EXPECTED_PNGS:
            with open(os.path.join(self.out, "plots", name), "rb") as handle:
                self.assertEqual(base64.b64decode(images[name]), handle.read(),
                                 f"embedded {name} differs from plots/{name}")
        self.assertNotRegex(html, r'(src|href)="(https?:)?//', "external asset referenced")
        self.assertNotIn("<script", html)
        self.assertNotIn("<link", html)

    def test_index_is_well_formed(self):
        with open(os.path.join(self.out, "index.html"), encoding="utf-8") as handle:
            checker = _TagBalance()
            checker.feed(handle.read())
        self.assertEqual(checker.errors, [])
        self.assertEqual(checker.stack, [], "unclosed tags")

    def test_index_shows_tables_software_and_parameters(self):
        with open(os.path.join(self.out, "index.html"), encoding="utf-8") as handle:
            html = handle.read()
        self.assertIn("GL_RENDERER = llvmpipe (LLVM 15.0.6, 256 bits)", html)
        for text in ("homogeneity_threshold", "min_size", "opencv", "4.6.0",
                     "Default suite", "All illumination sweeps", "75.121", "51.221",
                     "Where the IoU is lost"):
            self.assertIn(text, html)
        # The default-suite row of felzenszwalb has no lines: shown as a dash, not 'nan'.
        self.assertNotRegex(html, r">\s*nan\s*<")

    def test_same_data_give_identical_bytes(self):
        out_b = os.path.join(self.tmp, "b")
        second = run_report(TESTDATA, out_b, "--panels", PANELS, "--gallery",
                            str(GALLERY_ROWS), "--growth", GROWTH, drop_mplconfig=True)
        self.assertEqual(second.returncode, 0, second.stderr)
        for name in sorted(EXPECTED_PNGS) + ["../index.html"]:
            with self.subTest(file=name):
                with open(os.path.join(self.out, "plots", name), "rb") as a, \
                        open(os.path.join(out_b, "plots", name), "rb") as b:
                    self.assertEqual(a.read(), b.read(), f"{name} differs between runs")
        # Without MPLCONFIGDIR the script uses a temporary folder under --out and removes it.
        self.assertEqual(sorted(os.listdir(out_b)), ["index.html", "plots"])


class BadInputTest(unittest.TestCase):
    """Files of another schema or shape: a message naming the file, exit code 2, and
    nothing written."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="lineseg_report_bad_")
        self.results = os.path.join(self.tmp, "results")
        os.makedirs(self.results)
        for name in ("results.csv", "results.json"):
            shutil.copy(os.path.join(TESTDATA, name), self.results)
        self.csv = os.path.join(self.results, "results.csv")
        self.out = os.path.join(self.tmp, "out")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def rewrite_csv(self, edit):
        with open(self.csv, encoding="utf-8") as handle:
            lines = handle.read().split("\n")
        with open(self.csv, "w", encoding="utf-8") as handle:
            handle.write("\n".join(edit(lines)))

    def set_json_schema(self, schema):
        """Rewrites the schema field of the copied results.json; returns its path."""
        path = os.path.join(self.results, "results.json")
        with open(path, encoding="utf-8") as handle:
            text = handle.read()
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(text.replace(f'"schema":"{lineseg_results.SCHEMA}"',
                                      f'"schema":"{schema}"'))
        return path

    def assert_refused(self, *needles):
        run = run_report(self.results, self.out, "--gallery", "0")
        self.assertEqual(run.returncode, 2, run.stderr)
        for needle in needles:
            self.assertIn(needle, run.stderr)
        self.assertFalse(os.path.exists(self.out), "a refused run must write nothing")

    def test_csv_of_another_schema(self):
        self.rewrite_csv(lambda lines: ["# schema=lineseg.results/9"] + lines[1:])
        self.assert_refused(self.csv, "'lineseg.results/9'", "'lineseg.results/3'")

    def test_csv_without_schema_line(self):
        self.rewrite_csv(lambda lines: lines[1:])
        self.assert_refused(self.csv, "first line must be '# schema=lineseg.results/3'")

    def test_schema_1_files_are_still_read_without_the_oracle(self):
        # A schema-1 results.csv is the fixture without its 7 oracle columns.
        def as_schema_1(lines):
            rows = list(csv.reader(lines[1:]))
            k = rows[0].index("oracle_gt_lines")
            return ["# schema=lineseg.results/1"] + [",".join(r[:k]) for r in rows if r]
        self.rewrite_csv(as_schema_1)
        self.set_json_schema("lineseg.results/1")
        rows = lineseg_results.read_csv(self.csv)
        self.assertTrue(all(math.isnan(r["loss_spill"]) for r in rows))
        run = run_report(self.results, self.out, "--gallery", "0")
        self.assertEqual(run.returncode, 0, run.stderr)
        plots = os.listdir(os.path.join(self.out, "plots"))
        self.assertNotIn("oracle_stages.png", plots)
        self.assertNotIn("loss_parts.png", plots)

    def test_schema_2_files_are_still_read_without_the_classes(self):
        # A schema-2 results.csv is the fixture without its 5 semantic columns.
        def as_schema_2(lines):
            rows = list(csv.reader(lines[1:]))
            k = rows[0].index("sem_intersection")
            return ["# schema=lineseg.results/2"] + [",".join(r[:k]) for r in rows if r]
        self.rewrite_csv(as_schema_2)
        self.set_json_schema("lineseg.results/2")
        rows = lineseg_results.read_csv(self.csv)
        self.assertTrue(all(math.isnan(r["sem_union"]) for r in rows))
        self.assertFalse(any(math.isnan(r["loss_spill"]) for r in rows
                             if r["sweep"] == "none"))
        run = run_report(self.results, self.out, "--gallery", "0")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertNotIn("class_iou_sweeps.png", os.listdir(os.path.join(self.out, "plots")))

    def test_schema_1_header_with_oracle_columns(self):
        self.rewrite_csv(lambda lines: ["# schema=lineseg.results/1"] + lines[1:])
        self.assert_refused(self.csv, "header does not match lineseg.results/1",
                            "unexpected oracle_gt_lines")

    def test_csv_header_missing_a_column(self):
        def drop_line_f(lines):
            rows = list(csv.reader(lines[1:]))
            k = rows[0].index("line_f")
            return [lines[0]] + [",".join(r[:k] + r[k + 1:]) for r in rows if r]
        self.rewrite_csv(drop_line_f)
        self.assert_refused(self.csv, "missing line_f")

    def test_csv_cell_of_wrong_type(self):
        def spoil_first_row(lines):
            header, row = next(csv.reader(lines[1:2])), next(csv.reader(lines[2:3]))
            row[header.index("n_objects")] = "seven"
            return lines[:2] + [",".join(row)] + lines[3:]
        self.rewrite_csv(spoil_first_row)
        self.assert_refused(f"{self.csv}:3:", "'n_objects' is 'seven', expected an integer")

    def test_json_of_another_schema(self):
        path = self.set_json_schema("lineseg.results/0")
        self.assert_refused(path, '"lineseg.results/0"', '"lineseg.results/3"')

    def test_growth_of_another_schema_or_without_points(self):
        for name, body, needle in (("g9.json", {"schema": "lineseg.growth/9", "points": []},
                                    "'lineseg.growth/9'"),
                                   ("g1.json", {"schema": "lineseg.growth/1", "points": []},
                                    "no points")):
            with self.subTest(file=name):
                path = os.path.join(self.tmp, name)
                with open(path, "w", encoding="utf-8") as handle:
                    json.dump(body, handle)
                run = run_report(self.results, self.out, "--gallery", "0", "--growth", path)
                self.assertEqual(run.returncode, 2, run.stderr)
                self.assertIn(name, run.stderr)
                self.assertIn(needle, run.stderr)
                self.assertFalse(os.path.exists(self.out), "a refused run must write nothing")

    def test_missing_results_folder(self):
        shutil.rmtree(self.results)
        self.assert_refused(self.csv, "cannot read results CSV")

    def test_panels_folder_without_a_stage(self):
        panels = os.path.join(self.tmp, "panels")
        shutil.copytree(PANELS, panels)
        os.remove(os.path.join(panels, "stage4_intersections.png"))
        run = run_report(self.results, self.out, "--panels", panels, "--gallery", "0")
        self.assertEqual(run.returncode, 2)
        self.assertIn("no panel PNG for stage(s) intersections", run.stderr)
        self.assertFalse(os.path.exists(self.out))


def write_csv(path, rows):
    """A results.csv from partial rows (column -> value); unspecified cells get neutral
    defaults, so each test states only the values its known answer depends on."""
    defaults = {name: ("" if kind == "float?" else "0" if kind != "str" else "x")
                for name, kind in lineseg_results.COLUMNS}
    defaults.update({"sweep": "none", "class": "all", "ms_total": "2", "n_objects": "1"})
    with open(path, "w", newline="", encoding="utf-8") as handle:
        handle.write(f"# schema={lineseg_results.SCHEMA}\n")
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(lineseg_results.COLUMN_NAMES)
        for row in rows:
            full = dict(defaults, **{k: str(v) for k, v in row.items()})
            writer.writerow([full[c] for c in lineseg_results.COLUMN_NAMES])


class SummaryKnownAnswerTest(unittest.TestCase):
    """The aggregations behind the tables and the plots, on hand-made rows."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="lineseg_summary_")
        self.path = os.path.join(self.tmp, "results.csv")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def read(self, rows):
        write_csv(self.path, rows)
        return lineseg_results.read_csv(self.path)

    def test_class_means_skip_frames_without_that_class(self):
        rows = self.read([
            {"scene": "a", "method": "paper", "class": "door", "mean_iou": 0.8},
            {"scene": "b", "method": "paper", "class": "door", "mean_iou": 0.6},
            # Scene c has no door: its empty door cell must not count as 0.
            {"scene": "c", "method": "paper", "class": "door", "n_objects": 0},
            {"scene": "a", "method": "paper", "mean_iou": 0.9, "ms_total": 4},
            {"scene": "b", "method": "paper", "mean_iou": 0.7, "ms_total": 5},
            {"scene": "c", "method": "paper", "mean_iou": 0.5, "ms_total": 2},
        ])
        (entry,) = summary.default_suite_table(rows, ["paper"])
        self.assertAlmostEqual(entry["iou_door"], 0.7, places=12)
        self.assertAlmostEqual(entry["iou_all"], 0.7, places=12)
        self.assertEqual(entry["frames"], 3)
        # fps per frame 250, 200, 500 -> median 250.
        self.assertAlmostEqual(entry["fps"], 250.0, places=9)

    def test_findings_name_winner_fastest_and_breaking_axis(self):
        rows = self.read(
            [{"scene": s, "method": m, "mean_iou": iou, "ms_total": ms}
             for m, ious, ms in (("paper", (0.8, 0.6), 10), ("issa", (0.5, 0.5), 5))
             for s, iou in zip("ab", ious)] +
            [{"scene": s, "method": m, "class": "door", "mean_iou": iou}
             for m, iou in (("paper", 0.3), ("issa", 0.4)) for s in "ab"] +
            [{"sweep": "noise", "sweep_value": v, "scene": "a", "method": m, "mean_iou": iou,
              "ms_total": 5}
             for m, series in (("paper", ((0.0, 0.7), (0.05, 0.2))),
                               ("issa", ((0.0, 0.5), (0.05, 0.49))))
             for v, iou in series])
        text = " ".join(findings.findings(rows, ["paper", "issa"]))
        # IoU over all objects on the default suite: paper 0.70, issa 0.50.
        self.assertIn("default suite (2 frames): paper, 0.70, 0.20 above issa (0.50)", text)
        self.assertIn("door issa (0.40, +0.10 over paper)", text)
        # fps: issa 200 (every frame 5 ms), paper: median of 100, 100, 200, 200 = 150.
        self.assertIn("Fastest: issa at 200 frames per second", text)
        self.assertIn("1.3× paper (150 fps)", text)
        self.assertIn("paper breaks most under sensor noise: median IoU 0.70 at 0, 0.20 at "
                      "0.05 (−0.50)", text)
        self.assertIn("issa holds up on every lighting axis", text)

    def test_sweep_series_and_breaking_point(self):
        rows = self.read(
            [{"sweep": "exposure", "sweep_value": v, "scene": s, "method": "issa",
              "mean_iou": iou}
             for v, ious in ((0.1, (0.1, 0.3, 0.2)), (1.0, (0.9, 0.8, 0.7)))
             for s, iou in zip("abc", ious)])
        series = summary.by_sweep_value(rows, "issa", "all", "mean_iou", "exposure")
        self.assertEqual(sorted(series), [0.1, 1.0])
        for got, want in zip(summary.quartiles(series[0.1]), (0.15, 0.2, 0.25)):
            self.assertAlmostEqual(got, want, places=12)
        (point,) = summary.breaking_points(rows, ["issa"])
        self.assertEqual((point["best_value"], point["worst_value"]), (1.0, 0.1))
        self.assertAlmostEqual(point["drop"], 0.6, places=12)
        self.assertEqual(point["holds"], [1.0])  # 0.2 < 0.9 * 0.8

    def test_swept_scenes_per_axis(self):
        # The sun swept on a windowed scene only, exposure on two others; plain rows and
        # the scene order of the file do not matter.
        rows = self.read([
            {"sweep": "sun", "sweep_value": 1.0, "scene": "sunlight", "method": "paper"},
            {"sweep": "exposure", "sweep_value": 0.1, "scene": "dim", "method": "paper"},
            {"sweep": "exposure", "sweep_value": 0.1, "scene": "cluttered",
             "method": "paper"},
            {"sweep": "sun", "sweep_value": 0.0, "scene": "sunlight", "method": "issa"},
            {"scene": "plain", "method": "paper"},
        ])
        self.assertEqual(summary.swept_scenes(rows),
                         [("exposure", ["cluttered", "dim"]), ("sun", ["sunlight"])])

    def test_value_ranges_as_text(self):
        values = [0.1, 0.2, 0.5, 1.0, 2.0, 4.0]
        self.assertEqual(labels.format_values([0.5, 1.0, 2.0], values, "exposure"),
                         "0.5× – 2×")
        self.assertEqual(labels.format_values([0.1, 1.0, 2.0], values, "exposure"),
                         "0.1×, 1× – 2×")
        self.assertEqual(labels.format_values(values, values, "exposure"), "all values")
        self.assertEqual(labels.format_values([0.0], [0.0, 1.0], "sun"), "off")

    def test_worst_frames_one_per_scene_worst_first(self):
        rows = self.read([
            {"sweep": "noise", "sweep_value": 0.1, "scene": "a", "method": "paper",
             "mean_iou": 0.2},
            {"sweep": "noise", "sweep_value": 0.05, "scene": "a", "method": "paper",
             "mean_iou": 0.3},
            {"scene": "b", "method": "paper", "mean_iou": 0.4},
            {"scene": "c", "method": "paper", "mean_iou": 0.9},
        ])
        worst = summary.worst_frames(rows, "paper", 2)
        self.assertEqual([(r["scene"], r["sweep_value"]) for r in worst],
                         [("a", 0.1), ("b", 0.0)])

    def test_stage_medians_omit_stages_a_method_lacks(self):
        rows = self.read([{"scene": s, "method": "issa", "ms_edges": e, "ms_total": t}
                          for s, e, t in (("a", 1.0, 3.0), ("b", 3.0, 5.0),
                                          ("c", 2.0, 4.0))])
        self.assertEqual(summary.stage_medians(rows, "issa"), {"edges": 2.0, "total": 4.0})

    def test_semantic_iou_sums_intersections_and_unions_over_frames(self):
        def row(scene, cls, inter, union, doors=None, **extra):
            r = {"scene": scene, "method": "paper", "class": cls,
                 "sem_intersection": inter, "sem_union": union}
            if doors:
                r.update(door_tp=doors[0], door_fp=doors[1], door_fn=doors[2])
            r.update(extra)
            return r
        rows = self.read([
            row("a", "wall", 50.0, 100.0), row("b", "wall", 900.0, 1000.0),
            row("a", "door", 10.0, 40.0, (1, 0, 1)), row("b", "door", 30.0, 40.0, (2, 1, 0)),
            # A swept frame does not count on the default suite.
            row("a", "wall", 0.0, 500.0, sweep="noise", sweep_value=0.05),
            # A method without classes: no scores.
            {"scene": "a", "method": "issa", "class": "wall"},
        ])
        scores = summary.semantic_scores(rows, "paper")
        # Summed, not the mean of per-frame ratios (0.5 and 0.9 would give 0.7).
        self.assertAlmostEqual(scores["iou"]["wall"], 950.0 / 1100.0)
        self.assertAlmostEqual(scores["iou"]["door"], 40.0 / 80.0)
        self.assertTrue(math.isnan(scores["iou"]["floor"]))
        self.assertEqual((scores["doors"]["tp"], scores["doors"]["fp"], scores["doors"]["fn"]),
                         (3, 1, 1))
        self.assertAlmostEqual(scores["doors"]["f1"], 6.0 / 8.0)
        self.assertIsNone(summary.semantic_scores(rows, "issa"))
        self.assertAlmostEqual(summary.semantic_scores(rows, "paper", "noise")["iou"]["wall"],
                               0.0)

    def test_oracle_table_means_each_stage_over_the_same_frames(self):
        def door(scene, gt, det, kept, iou, loss, **extra):
            row = {"scene": scene, "method": "paper", "class": "door", "mean_iou": iou,
                   "oracle_gt_lines": gt, "oracle_detected_lines": det,
                   "oracle_kept_faces": kept}
            row.update(zip(lineseg_results.LOSS_PARTS, loss))
            row.update(extra)
            return row
        rows = self.read([
            door("a", 0.9, 0.8, 0.6, 0.4, (0.1, 0.2, 0.2, 0.1)),
            door("b", 1.0, 0.9, 0.5, 0.3, (0.3, 0.1, 0.2, 0.1)),
            # No door in c; a swept frame: neither counts.
            door("c", 0.0, 0.0, 0.0, 0.0, (1, 0, 0, 0), n_objects=0),
            door("a", 0.0, 0.0, 0.0, 0.0, (1, 0, 0, 0), sweep="exposure", sweep_value=2),
            # A method without faces: its loss parts, no stages.
            {"scene": "a", "method": "felzenszwalb", "class": "door", "mean_iou": 0.5,
             **dict(zip(lineseg_results.LOSS_PARTS, (0.2, 0.1, 0.1, 0.1)))},
            # A run without --oracle: absent.
            {"scene": "a", "method": "issa", "class": "door", "mean_iou": 0.5},
        ])
        table = summary.oracle_table(rows, ["paper", "felzenszwalb", "issa"])
        self.assertEqual(sorted(table), ["felzenszwalb", "paper"])
        paper = table["paper"]["door"]
        self.assertEqual(paper["frames"], 2)
        for got, want in zip(paper["stages"], (0.95, 0.85, 0.55, 0.35)):
            self.assertAlmostEqual(got, want)
        self.assertAlmostEqual(paper["loss"]["loss_holes"], 0.2)
        self.assertAlmostEqual(paper["loss"]["loss_fragments"], 0.15)
        self.assertIsNone(table["felzenszwalb"]["door"]["stages"])
        self.assertAlmostEqual(table["felzenszwalb"]["door"]["mean_iou"], 0.5)


def write_minimal_json(results_dir, methods, frames):
    """results.json without the optional fields: frames are (scene, sweep, value)."""
    with open(os.path.join(results_dir, "results.json"), "w") as handle:
        json.dump({"schema": lineseg_results.SCHEMA, "suite": "minimal", "methods": methods,
                   "params": {}, "software": {},
                   "frames": [{"scene": s, "sweep": w, "sweep_value": v, "methods": {}}
                              for s, w, v in frames]}, handle)


class MinimalInputTest(unittest.TestCase):
    """A default-suite-only run (no sweeps, no image paths, no panels) with a `lines:<src>`
    method: only the plots that data support, and the page says what is left out."""

    def test_default_suite_only(self):
        with tempfile.TemporaryDirectory() as tmp:
            results = os.path.join(tmp, "eval")
            os.makedirs(results)
            write_csv(os.path.join(results, "results.csv"),
                      [{"scene": s, "method": m, "mean_iou": iou, "line_recall": 0.9,
                        "ms_total": 3.0, "ms_edges": 1.0}
                       for s in ("a", "b") for m, iou in (("paper", 0.9),
                                                          ("lines:lsd", 0.5))])
            write_minimal_json(results, ["paper", "lines:lsd"],
                               [("a", "none", 0), ("b", "none", 0)])
            out = os.path.join(tmp, "report")
            run = run_report(results, out)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertEqual(sorted(os.listdir(os.path.join(out, "plots"))),
                             ["fps.png", "timing_stages.png"])
            self.assertEqual(png_info(os.path.join(out, "plots", "fps.png")), (1000, 620))
            with open(os.path.join(out, "index.html"), encoding="utf-8") as handle:
                html = handle.read()
            self.assertIn("names no image/gt files", html)
            self.assertIn("GL_RENDERER = not recorded", html)
            self.assertIn("lines:lsd", html)

    def test_axes_without_frames_are_named(self):
        # Only an exposure sweep (as when no scene of a suite lets the sun in and the
        # other axes were not run): the page lists the scenes it swept and names the
        # axes it has no frames for.
        with tempfile.TemporaryDirectory() as tmp:
            results = os.path.join(tmp, "eval")
            os.makedirs(results)
            frames = [("a", "exposure", v) for v in (0.5, 2.0)]
            write_csv(os.path.join(results, "results.csv"),
                      [{"sweep": w, "sweep_value": v, "scene": s, "method": "paper",
                        "mean_iou": 0.5, "ms_total": 3.0} for s, w, v in frames])
            write_minimal_json(results, ["paper"], frames)
            out = os.path.join(tmp, "report")
            run = run_report(results, out)
            self.assertEqual(run.returncode, 0, run.stderr)
            with open(os.path.join(out, "index.html"), encoding="utf-8") as handle:
                html = handle.read()
            self.assertRegex(html, r"<td class=\"name\">Exposure</td><td class=\"name\">a</td>")
            left_out = re.search(r"Not swept \(no scene of these results for them\):\s*([^.]*)\.",
                                 html)
            self.assertIsNotNone(left_out, "no note on the axes left out")
            self.assertEqual(left_out.group(1).split(", "),
                             [labels.AXIS_TITLES[a] for a in lineseg_results.SWEEPS
                              if a != "exposure"])


class ReaderAndNamesTest(unittest.TestCase):
    def test_fixture_reads_with_every_sweep_and_class(self):
        rows, results = lineseg_results.read_results_dir(TESTDATA)
        self.assertEqual(summary.sweeps_of(rows), list(lineseg_results.SWEEPS))
        self.assertEqual({r["class"] for r in rows},
                         set(lineseg_results.CLASSES) | {"all"})
        self.assertEqual(results["software"]["gl_renderer"][:8], "llvmpipe")

    def test_fixtures_are_what_make_fixtures_writes(self):
        # The committed fixtures are generated, never hand-edited: regenerating them into a
        # temporary folder must give the same bytes.
        with tempfile.TemporaryDirectory() as tmp:
            subprocess.run([sys.executable, os.path.join(TESTDATA, "make_fixtures.py"), tmp],
                           check=True, timeout=120)
            for folder, _, files in os.walk(tmp):
                for name in files:
                    made = os.path.join(folder, name)
                    committed = os.path.join(TESTDATA, os.path.relpath(made, tmp))
                    with self.subTest(file=os.path.relpath(made, tmp)):
                        with open(made, "rb") as a, open(committed, "rb") as b:
                            self.assertEqual(a.read(), b.read())

    def test_unknown_class_named_with_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "results.csv")
            write_csv(path, [{"scene": "a", "method": "paper", "class": "window"}])
            with self.assertRaisesRegex(lineseg_results.SchemaError,
                                        re.escape(path) + r":3: class 'window'"):
                lineseg_results.read_csv(path)

    def test_panel_names_map_to_stages(self):
        cases = {"edges.png": "edges", "canny.png": "edges",
                 "thinned_edges.png": "thinned", "chains.png": "thinned",
                 "lines.png": "lines", "line_intersections.png": "intersections",
                 "faces.png": "faces", "polygons.png": "faces",
                 "objects.png": "objects", "regions_over_image.png": "objects",
                 "image.png": None}
        for name, stage in cases.items():
            with self.subTest(name=name):
                self.assertEqual(sheets_inputs.panel_stage(name), stage)


if __name__ == "__main__":
    unittest.main(verbosity=2)
