#include "segmenter/thinning/thinning.h"

#include <vector>

#include "core/error.h"

namespace lineseg {

namespace {

// Bit masks of the directions (see the header).
constexpr uint8_t kE = 1 << 0, kNE = 1 << 1, kN = 1 << 2, kNW = 1 << 3, kW = 1 << 4,
                  kSW = 1 << 5, kS = 1 << 6, kSE = 1 << 7;

using Table = std::array<bool, 256>;

Table MakeTable(const NeighbourhoodElement& element) {
  Table table{};
  for (int code = 0; code < 256; ++code) table[code] = element.Hits(static_cast<uint8_t>(code));
  return table;
}

// One parallel hit-or-miss pass of one element over the foreground list; returns the
// number of pixels removed. `hits` is scratch space.
int ApplyElement(const Table& table, int stride, const std::vector<int>& foreground,
                 uint8_t* buffer, std::vector<int>* hits) {
  hits->clear();
  for (const int i : foreground) {
    const uint8_t* p = buffer + i;
    if (*p && table[NeighbourhoodCode(p, stride)]) hits->push_back(i);
  }
  for (const int i : *hits) buffer[i] = 0;
  return static_cast<int>(hits->size());
}

// Applies the elements in turn until a full sequence removes nothing; returns the number
// of pixels removed.
template <size_t N>
int ThinUntilStable(const std::array<Table, N>& tables, int stride, std::vector<int>* foreground,
                    uint8_t* buffer, std::vector<int>* hits) {
  int total = 0;
  while (true) {
    int removed = 0;
    for (const Table& table : tables) removed += ApplyElement(table, stride, *foreground, buffer, hits);
    if (removed == 0) return total;
    total += removed;
    // Drop the removed pixels from the list so later passes skip them.
    size_t kept = 0;
    for (const int i : *foreground) {
      if (buffer[i]) (*foreground)[kept++] = i;
    }
    foreground->resize(kept);
  }
}

}  // namespace

bool ThinningOptions::Check(std::string* error) const {
  if (max_rounds < 1) {
    if (error) *error = "thinning.max_rounds = " + std::to_string(max_rounds) + " must be >= 1";
    return false;
  }
  return true;
}

NeighbourhoodElement NeighbourhoodElement::Rotated(int k) const {
  k = ((k % 8) + 8) % 8;
  auto rotl = [k](uint8_t m) {
    return static_cast<uint8_t>(((m << k) | (m >> ((8 - k) % 8))) & 0xff);
  };
  return {rotl(foreground), rotl(background)};
}

std::array<NeighbourhoodElement, 8> GolayLElements() {
  //  L0:  0 0 0
  //       . 1 .
  //       1 1 1
  const NeighbourhoodElement l0{static_cast<uint8_t>(kSW | kS | kSE),
                                static_cast<uint8_t>(kNW | kN | kNE)};
  std::array<NeighbourhoodElement, 8> elements;
  for (int k = 0; k < 8; ++k) elements[k] = l0.Rotated(k);
  return elements;
}

std::array<NeighbourhoodElement, 4> StaircaseElements() {
  //  D0:  . 1 .
  //       1 1 0
  //       . 0 0
  const NeighbourhoodElement d0{static_cast<uint8_t>(kN | kW),
                                static_cast<uint8_t>(kE | kS | kSE)};
  std::array<NeighbourhoodElement, 4> elements;
  for (int k = 0; k < 4; ++k) elements[k] = d0.Rotated(2 * k);
  return elements;
}

cv::Mat ThinEdges(const cv::Mat& edges, const ThinningOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (edges.empty() || edges.type() != CV_8UC1) {
    throw Error("thinning: expected a non-empty CV_8UC1 binary image, got type " +
                std::to_string(edges.type()));
  }
  static const std::array<Table, 8> kGolayTables = [] {
    std::array<Table, 8> t;
    const auto e = GolayLElements();
    for (int k = 0; k < 8; ++k) t[k] = MakeTable(e[k]);
    return t;
  }();
  static const std::array<Table, 4> kStaircaseTables = [] {
    std::array<Table, 4> t;
    const auto e = StaircaseElements();
    for (int k = 0; k < 4; ++k) t[k] = MakeTable(e[k]);
    return t;
  }();

  // Work on a copy with a one-pixel background frame, so every pixel has 8 neighbours.
  const int stride = edges.cols + 2;
  std::vector<uint8_t> buffer(static_cast<size_t>(stride) * (edges.rows + 2), 0);
  std::vector<int> foreground;
  for (int y = 0; y < edges.rows; ++y) {
    const uint8_t* row = edges.ptr<uint8_t>(y);
    uint8_t* out = buffer.data() + (y + 1) * stride + 1;
    for (int x = 0; x < edges.cols; ++x) {
      if (row[x]) {
        out[x] = 1;
        foreground.push_back((y + 1) * stride + x + 1);
      }
    }
  }

  std::vector<int> hits;
  for (int round = 0; round < options.max_rounds; ++round) {
    ThinUntilStable(kGolayTables, stride, &foreground, buffer.data(), &hits);
    if (!options.remove_staircase) break;
    // Both families are stable when the staircase pass removes nothing (L was stable
    // just before it); otherwise its removals may have created new L hits.
    if (ThinUntilStable(kStaircaseTables, stride, &foreground, buffer.data(), &hits) == 0) break;
  }

  cv::Mat thinned(edges.size(), CV_8UC1, cv::Scalar(0));
  for (const int i : foreground) {
    if (buffer[i]) thinned.at<uint8_t>(i / stride - 1, i % stride - 1) = 255;
  }
  return thinned;
}

}  // namespace lineseg
