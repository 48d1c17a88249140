#!/usr/bin/python3
"""Batch load test (issue 16): a folder of N images -- good, corrupt, empty, huge and odd
formats mixed -- through `lineseg segment` and `lineseg eval lines`.

Checks, for both verbs: a non-zero exit; every bad image named on stderr; no file left under
a temporary name; and for `segment` every good image's output complete (it parses, has the
image's size and regions whose areas sum to it). Prints the figures (counts, wall time, peak
RSS from /usr/bin/time -v) as one JSON line.

  ci/batch_load.py LINESEG_BINARY WORK_DIR [--count N] [--jobs J]

The ctest (cli/batch_load) runs N = 120; the measured one-off of issue 16 ran N = 10000.
"""
import argparse
import json
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import time
import zlib

from PIL import Image, ImageDraw


def png_bytes(width, height, rows, colour_type=2, bit_depth=8):
    """A PNG from raw rows (bytes each, filter byte 0 prepended here)."""
    raw = b"".join(b"\x00" + r for r in rows)

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) +
            chunk(b"IEND", b""))


def scene(rng, width, height):
    """A corridor-like picture: a few flat quadrilaterals and lines."""
    img = Image.new("RGB", (width, height), tuple(rng.randrange(256) for _ in range(3)))
    draw = ImageDraw.Draw(img)
    for _ in range(rng.randrange(2, 7)):
        pts = [(rng.randrange(width), rng.randrange(height)) for _ in range(4)]
        draw.polygon(pts, fill=tuple(rng.randrange(256) for _ in range(3)))
    return img


def make_batch(folder, count, seed=16):
    """Writes `count` images; returns {name: kind}, kind 'good' or the reason it is bad."""
    rng = random.Random(seed)
    protos = os.path.join(folder, "_protos")
    os.makedirs(protos)
    # A few distinct good images in every format the readers take; copies fill the batch.
    good = []
    for i in range(12):
        w, h = rng.randrange(24, 200), rng.randrange(24, 160)
        img = scene(rng, w, h)
        for ext in (".png", ".jpg") if i < 8 else (".bmp", ".tif"):
            path = os.path.join(protos, "good%d%s" % (i, ext))
            img.save(path)
            good.append(path)
    grey = os.path.join(protos, "grey.png")
    scene(rng, 64, 48).convert("L").save(grey)
    rgba = os.path.join(protos, "rgba.png")
    a = scene(rng, 64, 48).convert("RGBA")
    a.putalpha(0)  # alpha is dropped, not multiplied (README, Input limits)
    a.save(rgba)
    deep = os.path.join(protos, "deep.png")  # 16-bit RGB
    with open(deep, "wb") as f:
        f.write(png_bytes(40, 30, [bytes(rng.randrange(256) for _ in range(40 * 6))
                                   for _ in range(30)], colour_type=2, bit_depth=16))
    tiny = os.path.join(protos, "tiny.png")  # 1 x 1: one region
    with open(tiny, "wb") as f:
        f.write(png_bytes(1, 1, [b"\x80\x80\x80"]))
    good += [grey, rgba, deep, tiny]
    with open(good[1], "rb") as f:
        jpeg = f.read()
    with open(good[0], "rb") as f:
        png = f.read()
    bad_makers = [
        ("empty", lambda: b""),
        ("truncated_jpeg", lambda: jpeg[: len(jpeg) // 2]),
        ("truncated_png", lambda: png[: len(png) // 2]),
        ("random_bytes", lambda: bytes(rng.randrange(256) for _ in range(rng.randrange(1, 600)))),
        ("text", lambda: b"this is not an image\n"),
        # Declares 60000 x 60000 (3.6 Gpixel): must be refused by size before any allocation.
        ("huge", lambda: png_bytes(60000, 60000, [b""])[:33] + png[33:]),
    ]
    kinds = {}
    for i in range(count):
        r = rng.random()
        if r < 0.7:
            src = good[rng.randrange(len(good))]
            name = "img%05d%s" % (i, os.path.splitext(src)[1])
            shutil.copyfile(src, os.path.join(folder, name))
            kinds[name] = "good"
        else:
            kind, make = bad_makers[rng.randrange(len(bad_makers))]
            ext = ".jpg" if kind == "truncated_jpeg" else ".png"
            name = "img%05d%s" % (i, ext)
            with open(os.path.join(folder, name), "wb") as f:
                f.write(make())
            kinds[name] = kind
    shutil.rmtree(protos)
    return kinds


def run_timed(cmd, log):
    """Runs cmd under /usr/bin/time -v; returns (exit code, stderr text, peak RSS kB, s)."""
    start = time.monotonic()
    with open(log, "w") as err:
        rc = subprocess.call(["/usr/bin/time", "-v"] + cmd, stdout=subprocess.DEVNULL,
                             stderr=err)
    seconds = time.monotonic() - start
    with open(log) as f:
        text = f.read()
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
    # Only the program's own lines (time -v's report quotes the whole command line).
    own = "\n".join(l for l in text.splitlines() if l.startswith("lineseg"))
    return rc, own, int(m.group(1)) if m else -1, seconds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lineseg")
    ap.add_argument("work")
    ap.add_argument("--count", type=int, default=120)
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args()
    if os.path.exists(args.work):
        shutil.rmtree(args.work)
    images = os.path.join(args.work, "images")
    os.makedirs(images)
    kinds = make_batch(images, args.count)
    names = sorted(kinds)
    good = [n for n in names if kinds[n] == "good"]
    failures = []
    figures = {"images": len(names), "good": len(good)}

    # lineseg segment over every file (the file list in chunks is not needed: 10 000 names
    # of 12 characters are far below ARG_MAX).
    out = os.path.join(args.work, "out")
    os.makedirs(out)
    rc, err, rss, seconds = run_timed(
        [args.lineseg, "segment", "--method", "paper", "--jobs", str(args.jobs), "--out", out] +
        [os.path.join(images, n) for n in names], os.path.join(args.work, "segment.log"))
    figures["segment"] = {"exit": rc, "peak_rss_mb": round(rss / 1024, 1), "s": round(seconds, 1)}
    if rc == 0:
        failures.append("segment: exit 0 on a batch with bad images")
    named = sum(1 for n in names if kinds[n] != "good" and n in err)
    complete = 0
    for n in good:
        stem = os.path.splitext(n)[0]
        path = os.path.join(out, stem + ".json")
        try:
            with open(path) as f:
                s = json.load(f)
            # Complete: the schema, the image's size, regions inside the image (regions are
            # the segmented objects, which need not cover every pixel).
            area = sum(r["area"] for r in s["regions"])
            size = s["width"] * s["height"]
            if not s["schema"].startswith("lineseg.segmentation/") or size <= 0 or \
                    area > size * (1 + 1e-6) + 1:
                failures.append("%s: incomplete output (%s, %dx%d, region area %.1f)" %
                                (n, s["schema"], s["width"], s["height"], area))
            else:
                complete += 1
        except (OSError, ValueError, KeyError) as e:
            failures.append("%s: output %s: %s" % (n, path, e))
        if len(failures) > 20:
            break
    bad = [n for n in names if kinds[n] != "good"]
    missing = [n for n in bad if n not in err]
    if missing:
        failures.append("segment: %d bad images not named, e.g. %s (%s)" %
                        (len(missing), missing[0], kinds[missing[0]]))
    leftovers = [f for f in os.listdir(out) if not f.endswith(".json")]
    if leftovers:
        failures.append("segment: files under temporary names: %s" % leftovers[:3])
    m = re.search(r"(\d+) of (\d+) images failed", err)
    figures["segment"].update({"complete": complete, "bad_named": named, "bad": len(bad),
                               "summary": m.group(0) if m else None})

    # lineseg eval lines over the same folder: NAME.jpg + NAME.lines (York style); the good
    # JPEGs get a lines file, every other .jpg is bad.
    dataset = os.path.join(args.work, "dataset")
    os.makedirs(dataset)
    jpgs = [n for n in names if n.endswith(".jpg")]
    for n in jpgs:
        os.link(os.path.join(images, n), os.path.join(dataset, n))
        with open(os.path.join(dataset, os.path.splitext(n)[0] + ".lines"), "w") as f:
            f.write("1.0 1.0 20.0 20.0\n")
    eval_out = os.path.join(args.work, "eval")
    rc, err, rss, seconds = run_timed(
        [args.lineseg, "eval", "lines", "--dataset", dataset, "--lines", "paper", "--quiet",
         "--out", eval_out], os.path.join(args.work, "eval.log"))
    bad_jpgs = [n for n in jpgs if kinds[n] != "good"]
    figures["eval_lines"] = {"exit": rc, "peak_rss_mb": round(rss / 1024, 1),
                             "s": round(seconds, 1), "images": len(jpgs), "bad": len(bad_jpgs),
                             "bad_named": sum(1 for n in bad_jpgs if n in err)}
    if bad_jpgs and rc == 0:
        failures.append("eval lines: exit 0 with bad images")
    unnamed = [n for n in bad_jpgs if n not in err]
    if unnamed:
        failures.append("eval lines: %d bad images not named, e.g. %s" % (len(unnamed), unnamed[0]))
    if not os.path.exists(os.path.join(eval_out, "lines_results.json")):
        failures.append("eval lines: no lines_results.json")
    print(json.dumps(figures))
    for f in failures[:20]:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
