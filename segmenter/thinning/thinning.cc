#include "segmenter/thinning/thinning.h"

#include <vector>

#include "core/binary_image.h"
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

// The thinning state: a padded 0/1 image, every foreground pixel's neighbourhood code
// (kept up to date as pixels are removed, so a hit test is one table lookup), and for
// each family of elements the pixels whose code changed since that family was last
// stable (only those can hit again).
class Thinner {
 public:
  Thinner(const cv::Mat& edges) : stride_(edges.cols + 2) {
    const size_t size = static_cast<size_t>(stride_) * (edges.rows + 2);
    buffer_.assign(size, 0);
    codes_.assign(size, 0);
    ForEachNonZero(edges, [this](int x, int y) {
      const int i = (y + 1) * stride_ + x + 1;
      buffer_[i] = 1;
      foreground_.push_back(i);
    });
    const int dx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    const int dy[8] = {0, -1, -1, -1, 0, 1, 1, 1};
    for (int d = 0; d < 8; ++d) offset_[d] = dy[d] * stride_ + dx[d];
    for (const int i : foreground_) codes_[i] = NeighbourhoodCode(buffer_.data() + i, stride_);
  }

  // Starts a family's candidates: the pixels that some element of the family hits now.
  // A pixel no element hits can only become a hit when its code changes, and then the
  // removal that changed it lists it again.
  template <size_t N>
  void Seed(int family, const std::array<Table, N>& tables) {
    Table any{};
    for (const Table& t : tables) {
      for (int code = 0; code < 256; ++code) any[code] = any[code] || t[code];
    }
    pending_[family].clear();
    for (const int i : foreground_) {
      if (any[codes_[i]]) pending_[family].push_back(i);
    }
  }

  // Applies the family's elements in turn until a full sequence removes nothing, visiting
  // only pixels whose code changed; returns the number of pixels removed.
  template <size_t N>
  int RunFamily(int family, const std::array<Table, N>& tables) {
    std::vector<int> current;
    current.swap(pending_[family]);
    std::vector<int> next;
    int total = 0;
    while (!current.empty()) {
      int removed = 0;
      for (const Table& table : tables) {
        hits_.clear();
        for (const int i : current) {
          if (buffer_[i] && table[codes_[i]]) hits_.push_back(i);
        }
        for (const int i : hits_) {
          if (!buffer_[i]) continue;  // listed twice
          ++removed;
          buffer_[i] = 0;
          for (int d = 0; d < 8; ++d) {
            const int j = i + offset_[d];
            // j sees i in the opposite direction.
            codes_[j] &= static_cast<uint8_t>(~(1u << ((d + 4) & 7)));
            if (!buffer_[j]) continue;
            current.push_back(j);  // later elements of this sequence
            next.push_back(j);     // earlier elements, in the next sequence
            for (int f = 0; f < 2; ++f) {
              if (f != family) pending_[f].push_back(j);
            }
          }
        }
      }
      total += removed;
      if (removed == 0) break;
      current.swap(next);
      next.clear();
    }
    return total;
  }

  cv::Mat Result(cv::Size size) const {
    cv::Mat thinned(size, CV_8UC1, cv::Scalar(0));
    for (const int i : foreground_) {
      if (buffer_[i]) thinned.at<uint8_t>(i / stride_ - 1, i % stride_ - 1) = 255;
    }
    return thinned;
  }

 private:
  const int stride_;
  int offset_[8];
  std::vector<uint8_t> buffer_;
  std::vector<uint8_t> codes_;
  std::vector<int> foreground_;
  std::vector<int> pending_[2];  // per family: 0 = Golay L, 1 = staircase
  std::vector<int> hits_;
};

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
  Thinner thinner(edges);
  thinner.Seed(0, kGolayTables);
  thinner.Seed(1, kStaircaseTables);
  for (int round = 0; round < options.max_rounds; ++round) {
    thinner.RunFamily(0, kGolayTables);
    if (!options.remove_staircase) break;
    // Both families are stable when the staircase pass removes nothing (L was stable
    // just before it); otherwise its removals may have created new L hits.
    if (thinner.RunFamily(1, kStaircaseTables) == 0) break;
  }
  return thinner.Result(edges.size());
}

}  // namespace lineseg
