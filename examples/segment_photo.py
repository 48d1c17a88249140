#!/usr/bin/python3
"""Segment a photograph with lineseg and draw the result (notebook-style example).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/segment_photo.py PHOTO OUT.png

PHOTO: any image matplotlib reads (PNG, JPEG). OUT.png: the photograph with the detected
lines (left) and the regions filled with their mean colour and outlined (right).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.image
import matplotlib.pyplot as plt
from matplotlib.patches import Polygon as PolygonPatch

import lineseg

if len(sys.argv) != 3:
    sys.exit(__doc__)
photo, out = sys.argv[1], sys.argv[2]

# matplotlib gives H x W x 3 (RGB) uint8 for JPEG and float32 in [0, 1] for PNG: both work.
image = matplotlib.image.imread(photo)
s = lineseg.segment(image)  # the lineseg method; options e.g. merge__rule="paper"
print(f"{os.path.basename(photo)} {s.width}x{s.height}: {len(s.lines)} lines, "
      f"{len(s.regions)} regions, {s.timing_ms['total']:.0f} ms")

fig, (left, right) = plt.subplots(1, 2, figsize=(12, 12 * s.height / (2 * s.width) + 0.6))
left.imshow(image)
for x0, y0, x1, y1 in s.lines:
    left.plot([x0, x1], [y0, y1], color="yellow", linewidth=1.2)
left.set_title(f"{len(s.lines)} lines")

right.imshow(image, alpha=0.25)
for r in sorted(s.regions, key=lambda r: -r.area):
    colour = [c / 255 for c in r.mean_rgb]
    for polygon in r.polygons:  # [outer, *holes]: the outer ring is enough to draw
        right.add_patch(PolygonPatch(polygon[0], closed=True, facecolor=colour,
                                     edgecolor="red", linewidth=0.8))
right.set_title(f"{len(s.regions)} regions (mean colour)")
for ax in (left, right):
    ax.set_xlim(-0.5, s.width - 0.5)
    ax.set_ylim(s.height - 0.5, -0.5)
    ax.set_axis_off()
fig.tight_layout()
os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
fig.savefig(out, dpi=100)
print(f"wrote {out}")
