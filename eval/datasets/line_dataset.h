#pragma once
// Datasets of photographs with hand-marked line segments, York Urban style: a folder of
// NAME.jpg (or .jpeg / .png) images, each with NAME.lines beside it holding one segment a
// line, "x0 y0 x1 y1" (whitespace separated, in pixels, pixel centres at integers as in
// core/geometry.h). Blank lines and lines starting with '#' are skipped.
//
//   P. Denis, J. H. Elder, F. J. Estrada, "Efficient Edge-Based Methods for Estimating
//   Manhattan Frames in Urban Imagery", ECCV 2008 (the York Urban Line Segment Database).

#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace lineseg {

struct LineDatasetImage {
  std::string name;                   // NAME, the file stem
  std::filesystem::path image_path;   // DIR/NAME.jpg
  std::filesystem::path lines_path;   // DIR/NAME.lines
  std::vector<LineSegment> lines;     // ground truth, in file order
};

// Parses one .lines file; throws Error naming the file, the line number and the text
// when a line does not hold exactly four finite numbers.
std::vector<LineSegment> ReadLinesFile(const std::filesystem::path& path);

// Every image of `dir` with its ground truth, sorted by name. Throws Error naming the file
// when `dir` is not a folder or holds no image, an image lacks its .lines, a .lines lacks
// its image, or a .lines is malformed.
std::vector<LineDatasetImage> ReadLineDataset(const std::filesystem::path& dir);

}  // namespace lineseg
