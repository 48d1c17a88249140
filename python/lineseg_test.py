#!/usr/bin/python3
"""Tests of the Python module `lineseg` (python/lineseg_module.cc).

Run: PYTHONPATH=build/release/python /usr/bin/python3 python/lineseg_test.py [TestCase]
(ctest runs one TestCase per test: python/lineseg_test.<TestCase>).
"""
import sys
import unittest

import numpy as np

import lineseg

# A dark door (x 60..99, y 30..119, touching the bottom) in a light wall, 160 x 120, RGB.
# The wall's luma (142) is inside the exposure band [90, 160] of the lineseg method.
WALL_RGB = (150, 140, 130)
DOOR_RGB = (120, 70, 50)


def door_image():
    image = np.empty((120, 160, 3), np.uint8)
    image[:] = WALL_RGB
    image[30:120, 60:100] = DOOR_RGB
    return image


def luma(rgb):
    return 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2]


class SegmentTest(unittest.TestCase):
    def test_door_and_wall_are_two_regions_with_their_areas_and_colours(self):
        s = lineseg.segment(door_image())
        self.assertEqual((s.width, s.height), (160, 120))
        self.assertGreaterEqual(len(s.regions), 2)
        self.assertEqual(s.labels.shape, (120, 160))
        self.assertEqual(s.labels.dtype, np.int32)
        door, wall = s.labels[75, 80], s.labels[60, 20]
        self.assertNotEqual(door, wall)
        self.assertGreaterEqual(min(door, wall), 0)
        by_id = {r.id: r for r in s.regions}
        # The door's region: its 40 x 90 pixels up to its outline, its colour.
        self.assertLess(abs(np.count_nonzero(s.labels == door) - 40 * 90), 2 * (40 + 90))
        self.assertLess(abs(by_id[door].area - 40 * 90), 2 * (40 + 90))
        self.assertLess(abs(by_id[door].mean_yuv[0] - luma(DOOR_RGB)), 3)
        for got, want in zip(by_id[door].mean_rgb, DOOR_RGB):
            self.assertLess(abs(got - want), 4)
        # Polygons: lists of rings [outer, *holes], N x 2 arrays inside the image.
        for r in s.regions:
            for polygon in r.polygons:
                for ring in polygon:
                    self.assertEqual(ring.ndim, 2)
                    self.assertEqual(ring.shape[1], 2)
                    self.assertTrue(np.all(ring >= -0.5 - 1e-9))
                    self.assertTrue(np.all(ring[:, 0] <= 159.5 + 1e-9))
        self.assertGreater(s.timing_ms["total"], 0)
        self.assertEqual(s.params["merge"]["rule"], "evidence")

    def test_lines_are_float32_rows_and_detect_lines_gives_the_same(self):
        s = lineseg.segment(door_image())
        self.assertEqual(s.lines.dtype, np.float32)
        self.assertEqual(s.lines.shape[1], 4)
        self.assertGreaterEqual(len(s.lines), 3)  # the door's two sides and its top
        # The door's top edge lies between rows 29 and 30: a long horizontal segment there.
        horizontal = [l for l in s.lines if abs(l[1] - l[3]) < 1 and abs(l[1] - 29.5) < 1.5]
        self.assertTrue(horizontal, s.lines)
        np.testing.assert_array_equal(lineseg.detect_lines(door_image()), s.lines)


class ImageTest(unittest.TestCase):
    def reference(self):
        return lineseg.segment(door_image()).labels

    def test_bgr_grey_float_and_strided_images(self):
        ref = self.reference()
        rgb = door_image()
        np.testing.assert_array_equal(lineseg.segment(rgb[:, :, ::-1], rgb=False).labels, ref)
        # A view with a row stride (a crop of a wider image) and a flipped view.
        wide = np.zeros((120, 200, 3), np.uint8)
        wide[:, 20:180] = rgb
        np.testing.assert_array_equal(lineseg.segment(wide[:, 20:180]).labels, ref)
        flipped = np.ascontiguousarray(rgb[::-1])
        np.testing.assert_array_equal(lineseg.segment(flipped[::-1]).labels, ref)
        # Floats in [0, 1] (matplotlib's imread of a PNG) and 16 bit: the same regions.
        for image in (rgb.astype(np.float32) / 255, rgb.astype(np.uint16) * 257):
            labels = lineseg.segment(image).labels
            self.assertEqual(labels[75, 80] != labels[60, 20], True)
            self.assertLess(np.count_nonzero(labels != ref), 0.01 * ref.size)
        grey = lineseg.segment(rgb.mean(axis=2).astype(np.uint8))
        self.assertNotEqual(grey.labels[75, 80], grey.labels[60, 20])

    def test_bad_images_are_refused_by_name(self):
        with self.assertRaisesRegex(TypeError, "dtype"):
            lineseg.segment(np.zeros((10, 10), np.int64))
        with self.assertRaisesRegex(ValueError, "channels"):
            lineseg.segment(np.zeros((10, 10, 2), np.uint8))
        with self.assertRaisesRegex(ValueError, "dimensions"):
            lineseg.segment(np.zeros(10, np.uint8))
        with self.assertRaisesRegex(ValueError, "empty"):
            lineseg.segment(np.zeros((0, 10), np.uint8))


class OptionsTest(unittest.TestCase):
    def test_keyword_dict_and_nested_dict_options_are_the_same(self):
        a = lineseg.default_options(edges__high_threshold=900, merge__rule="paper")
        b = lineseg.default_options(options={"edges.high_threshold": 900, "merge.rule": "paper"})
        c = lineseg.default_options(options={"edges": {"high_threshold": 900},
                                             "merge": {"rule": "paper"}})
        self.assertEqual(a, b)
        self.assertEqual(a, c)
        self.assertEqual(a["edges"]["high_threshold"], 900)
        self.assertEqual(lineseg.default_options()["merge"]["rule"], "evidence")
        self.assertEqual(lineseg.default_options("paper")["merge"]["rule"], "paper")
        s = lineseg.segment(door_image(), method="paper", fit__min_length_px=np.float64(20))
        self.assertEqual(s.params["fit"]["min_length_px"], 20)
        self.assertEqual(s.params["merge"]["rule"], "paper")

    def test_bad_options_name_the_option(self):
        self.assertTrue(issubclass(lineseg.Error, ValueError))
        with self.assertRaisesRegex(lineseg.Error, "no_such_option"):
            lineseg.segment(door_image(), edges__no_such_option=1)
        with self.assertRaisesRegex(lineseg.Error, "nosection"):
            lineseg.segment(door_image(), nosection__x=1)
        with self.assertRaisesRegex(lineseg.Error, "max_megapixels"):
            lineseg.default_options(pipeline__max_megapixels=1000)
        with self.assertRaisesRegex(lineseg.Error, "unknown method 'watershed'"):
            lineseg.segment(door_image(), method="watershed")
        with self.assertRaisesRegex(lineseg.Error, "section.option"):
            lineseg.segment(door_image(), threshold=3)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1] + sys.argv[1:], verbosity=2)
