#!/usr/bin/python3
"""Checks the output of `lineseg report --quick` (ctest cli/report_quick runs the report
first, then this; see cli/CMakeLists.txt).

    /usr/bin/python3 cli/report_test.py REPORT_DIR

What is checked, from the contracts rather than from a previous run:
- eval/results.csv starts with the schema line and the header of eval/RESULTS_SCHEMA.md,
  and has rows for every method of the run, the plain suite and every sweep axis, the sun
  axes on scenes with windows only;
- the sun-on frames differ from the sun-off frames (the sun reaches the image);
- eval/results.json names the software, with a non-empty GL_RENDERER;
- every PNG that reports/README.md promises for this run exists in plots/, is a complete PNG
  (signature, IHDR, IEND) of the size in reports/README.md's table, and index.html
  embeds it (data-file="plots/<name>");
- index.html names no machine path, opens with the findings (its winner recomputed from
  results.csv), names commit, date, CPU and GL renderer in Software, and has the
  real-photograph section (York line table and overlays when run with --york, else a
  note that it was not run).
"""

import csv
import html
import json
import os
import re
import struct
import sys
import unittest

REPORT = None  # set from argv

METHODS = ["lineseg", "paper", "issa", "felzenszwalb", "meanshift"]
SWEEPS = ["exposure", "color_temperature", "lamps", "lamp_intensity", "sun", "sun_intensity",
          "floor_gloss", "noise"]
SUN_AXES = ("sun", "sun_intensity")
GALLERY_ROWS = 4  # lineseg report's default --gallery
# eval/RESULTS_SCHEMA.md, "results.csv", in its order.
HEADER = ("sweep,sweep_value,scene,method,class,n_objects,n_excluded,mean_iou,covering,"
          "recall_50,over_seg,under_seg,line_recall,line_precision,line_f,n_regions,n_lines,"
          "ms_total,ms_preprocess,ms_edges,ms_lines,ms_intersections,ms_polygons,"
          "ms_homogeneity,ms_merge,exposure,color_temperature_k,lamp_count,lamp_intensity,"
          "sun_enabled,sun_intensity,floor_gloss,shot_noise,read_noise,oracle_gt_lines,"
          "oracle_detected_lines,oracle_kept_faces,loss_holes,loss_fragments,loss_absorbed,"
          "loss_spill,sem_intersection,sem_union,door_tp,door_fp,door_fn")
# reports/README.md, "What it draws": file -> (width, height).
EXPECTED_PNGS = dict(
    [(f"iou_{axis}.png", (1200, 860)) for axis in SWEEPS] +
    [("iou_overview.png", (1600, 820)), ("line_recall.png", (1600, 820)),
     ("fps.png", (1000, 620)), ("timing_stages.png", (1200, 760)),
     ("fig6_panels.png", (1200, 700)), ("oracle_stages.png", (1200, 860)),
     ("loss_parts.png", (1200, 760))] +
    [(f"gallery_{m}.png", (840, 90 + 330 * GALLERY_ROWS)) for m in METHODS])


def scene_windows(path):
    with open(path) as f:
        return json.load(f).get("geometry", {}).get("windows", [])


def png_size(path):
    """(width, height) of a complete PNG; raises AssertionError otherwise."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG signature"
    assert data[12:16] == b"IHDR", f"{path}: first chunk is not IHDR"
    assert data[-12:-8] == b"\x00\x00\x00\x00" and data[-8:-4] == b"IEND", \
        f"{path}: no IEND at the end (truncated?)"
    return struct.unpack(">II", data[16:24])


class ReportQuickTest(unittest.TestCase):
    def test_csv_schema_and_rows(self):
        path = os.path.join(REPORT, "eval", "results.csv")
        with open(path, newline="") as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[0], "# schema=lineseg.results/3")
        self.assertEqual(lines[1], HEADER)
        rows = list(csv.DictReader(lines[1:]))
        self.assertEqual({r["method"] for r in rows}, set(METHODS))
        self.assertEqual({r["sweep"] for r in rows}, set(SWEEPS + ["none"]))
        # --quick: the first 2 scene files of scenes/ (sorted by name) plain and on the axes
        # that act on every scene; the sun axes on scenes with windows instead.
        scenes = sorted(os.path.splitext(n)[0] for n in os.listdir(SCENES)
                        if n.endswith(".json"))[:2]
        self.assertEqual({r["scene"] for r in rows if r["sweep"] not in SUN_AXES},
                         set(scenes))
        sun_scenes = {r["scene"] for r in rows if r["sweep"] in SUN_AXES}
        self.assertTrue(sun_scenes, "no sun sweep frames")
        for scene in sorted(sun_scenes):
            with self.subTest(scene=scene):
                self.assertTrue(scene_windows(os.path.join(SCENES, scene + ".json")),
                                f"the sun is swept on {scene}, which has no window")

    def test_sun_sweep_changes_the_image(self):
        # The frames of sun off and on differ where the sun falls: a flat sun curve must
        # come from the method, not from an image the sun never reached. Threshold: the
        # sun changes 8.6% of the pixels of scenes/sunlight.json by more than 20 levels.
        import numpy as np
        from matplotlib import image
        frames = os.path.join(REPORT, "frames")
        # The scenes this report swept (the frames folder may also hold frames of earlier
        # runs into the same --out, which the report reuses or ignores).
        with open(os.path.join(REPORT, "eval", "results.csv"), newline="") as f:
            rows = list(csv.DictReader(f.read().splitlines()[1:]))
        for scene in sorted({r["scene"] for r in rows if r["sweep"] == "sun"}):
            with self.subTest(scene=scene):
                off, on = (image.imread(os.path.join(frames, f"sun_{v}", scene, "image.png"))
                           for v in (0, 1))
                changed = np.mean(np.abs(on - off).max(axis=2) > 20 / 255)
                self.assertGreater(changed, 0.03, f"{scene}: sun on changes "
                                                  f"{changed:.1%} of the pixels")

    def test_software_names_renderer(self):
        with open(os.path.join(REPORT, "eval", "results.json")) as f:
            software = json.load(f)["software"]
        for key in ("lineseg", "opencv", "gl_renderer"):
            self.assertTrue(software.get(key), f"software.{key} missing or empty: {software}")

    def test_every_png_real_and_referenced(self):
        with open(os.path.join(REPORT, "index.html"), encoding="utf-8") as f:
            page = f.read()
        plots = os.path.join(REPORT, "plots")
        for name, size in sorted(EXPECTED_PNGS.items()):
            with self.subTest(png=name):
                path = os.path.join(plots, name)
                self.assertTrue(os.path.isfile(path), f"{path} missing")
                self.assertEqual(png_size(path), size, name)
                self.assertIn(f'data-file="plots/{name}"', page)

    def test_records_stream_behind_the_results(self):
        # Issue 15: one record per (frame, method) in eval/records.jsonl, the summary of
        # results.json summed from them, and the frames the gallery shows named with their
        # files (re-rendered after the evaluation).
        with open(os.path.join(REPORT, "eval", "results.json")) as f:
            results = json.load(f)
        with open(os.path.join(REPORT, "eval", "records.jsonl")) as f:
            records = [json.loads(line) for line in f]
        frames = results["frames"]
        self.assertEqual(len(records), len(frames) * len(METHODS))
        self.assertEqual(len({(r["index"], r["method"]) for r in records}), len(records))
        self.assertTrue(all(r["schema"] == "lineseg.record/1" for r in records))
        for m in METHODS:
            self.assertEqual(results["summary"][m]["frames"], len(frames), m)
            with_segmentation = [f for f in frames if "segmentation" in f["methods"][m]]
            self.assertEqual(len(with_segmentation), GALLERY_ROWS, m)
            for f in with_segmentation:
                for key in ("image", "gt"):
                    self.assertTrue(os.path.isfile(os.path.join(REPORT, "eval", f[key])), f[key])

    def page(self):
        with open(os.path.join(REPORT, "index.html"), encoding="utf-8") as f:
            return f.read()

    def test_no_machine_paths(self):
        # The embedded PNGs are base64, whose alphabet spells "/tmp" by chance: left out.
        page = re.sub(r"data:image/png;base64,[A-Za-z0-9+/=]+", "data:", self.page())
        for prefix in ("/work", "/tmp", "/home", "/root", os.path.abspath(REPORT)):
            self.assertNotIn(prefix, page, f"index.html names a machine path ({prefix})")

    def test_findings_computed_from_the_numbers(self):
        page = self.page()
        match = re.search(r'<p class="findings">(.*?)</p>', page, re.S)
        self.assertTrue(match, "no findings paragraph")
        text = html.unescape(match.group(1))
        self.assertLess(page.index('id="findings"'), page.index('id="summary"'),
                        "the findings come first")
        # The winner it names is the method with the highest mean IoU over all objects on
        # the default suite in results.csv (recomputed here from the rows).
        with open(os.path.join(REPORT, "eval", "results.csv"), newline="") as f:
            rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))
                    if r["sweep"] == "none" and r["class"] == "all" and r["mean_iou"] != ""]
        iou = {}
        for r in rows:
            iou.setdefault(r["method"], []).append(float(r["mean_iou"]))
        means = {m: sum(v) / len(v) for m, v in iou.items()}
        winner = max(sorted(means), key=lambda m: means[m])
        labels = {"lineseg": "lineseg", "paper": "paper", "issa": "ISSA",
                  "felzenszwalb": "Felzenszwalb", "meanshift": "mean shift"}
        self.assertRegex(text, r"Best mean IoU over all objects on the default suite "
                               r"\(\d+ frames\): ([^,]+), (\d\.\d\d)")
        named, value = re.search(r"default suite \(\d+ frames\): ([^,]+), (\d\.\d\d)",
                                 text).groups()
        self.assertIn(labels.get(winner, winner).split()[0], named, text)
        self.assertAlmostEqual(float(value), means[winner], delta=0.006)
        self.assertIn("Fastest:", text)
        self.assertIn("breaks most under", text)

    def test_software_names_commit_date_cpu_renderer(self):
        page = self.page()
        section = page[page.index('id="software"'):]
        for key in ("commit", "date", "cpu", "gl_renderer"):
            self.assertIn(f"<code>{key}</code>", section)
        with open(os.path.join(REPORT, "eval", "results.json")) as f:
            software = json.load(f)["software"]
        self.assertRegex(software["date"], r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$")
        self.assertIn(html.escape(software["gl_renderer"]), section)
        self.assertIn(html.escape(software["cpu"]), section)

    def test_real_photograph_section(self):
        page = self.page()
        section = page[page.index('id="york"'):page.index('id="params"')]
        york = os.path.join(REPORT, "york", "york.json")
        if not os.path.isfile(york):
            self.assertIn("Not run", section)
            return
        with open(york) as f:
            data = json.load(f)
        self.assertEqual(data["schema"], "lineseg.report_york/1")
        self.assertNotIn("/", data["dataset"])
        for source in ("paper", "issa", "lsd", "edlines", "fld", "houghp"):
            self.assertIn(f'<td class="name">{source}</td>', section)
        self.assertGreater(len(data["gallery"]), 0)
        self.assertEqual(section.count('<img src="data:image/png;base64,'), len(data["gallery"]))
        for entry in data["gallery"]:
            w, h = png_size(os.path.join(REPORT, "york", entry["file"]))
            self.assertEqual((w, h), (entry["width"], entry["height"]), entry["file"])

    def test_panels_written(self):
        for name in ("edges", "chains", "lines", "intersections", "faces", "objects"):
            path = os.path.join(REPORT, "panels", name + ".png")
            with self.subTest(panel=name):
                w, h = png_size(path)
                self.assertGreater(w * h, 0)


if __name__ == "__main__":
    REPORT, SCENES = sys.argv[1], sys.argv[2]
    unittest.main(argv=sys.argv[:1] + sys.argv[3:], verbosity=2)
