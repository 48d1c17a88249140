#include "segmenter/thinning/thinning.h"

#include <vector>

#include "core/binary_image.h"
#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {

namespace {

// Bit masks of the directions (see the header).
constexpr uint8_t kE = 1 << 0, kNE = 1 << 1, kN = 1 << 2, kNW = 1 << 3, kW = 1 << 4,
                  kSW = 1 << 5, kS = 1 << 6, kSE = 1 << 7;

// One family of elements applied in turn: hits[code] has bit k set when element k hits a
// pixel with that neighbourhood code (at most 8 elements).
struct Family {
  int size = 0;
  std::array<uint8_t, 256> hits{};
};

template <size_t N>
Family MakeFamily(const std::array<NeighbourhoodElement, N>& elements) {
  static_assert(N <= 8);
  Family family;
  family.size = static_cast<int>(N);
  for (int code = 0; code < 256; ++code) {
    for (size_t k = 0; k < N; ++k) {
      if (elements[k].Hits(static_cast<uint8_t>(code))) family.hits[code] |= 1u << k;
    }
  }
  return family;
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
    AppendNonZero(
        edges, [this](int x, int y) { return (y + 1) * stride_ + x + 1; }, &foreground_);
    for (const int i : foreground_) buffer_[i] = 1;
    const int dx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    const int dy[8] = {0, -1, -1, -1, 0, 1, 1, 1};
    for (int d = 0; d < 8; ++d) offset_[d] = dy[d] * stride_ + dx[d];
    for (const int i : foreground_) codes_[i] = NeighbourhoodCode(buffer_.data() + i, stride_);
  }

  // Starts a family's candidates: the pixels that some element of the family hits now.
  // A pixel no element hits can only become a hit when its code changes, and then the
  // removal that changed it lists it again.
  void Seed(int index, const Family& family) {
    pending_[index].clear();
    for (const int i : foreground_) {
      if (family.hits[codes_[i]]) pending_[index].push_back(i);
    }
  }

  // Applies the family's elements in turn until a full sequence removes nothing, visiting
  // only pixels whose code changed; returns the number of pixels removed.
  //
  // Element k of a sequence tests the candidates of that sequence (the pixels listed at
  // its start and those whose code changed during elements 0..k-1) with the codes they
  // have when k is applied. Each candidate is filed, when listed and again whenever its
  // code changes, under the later elements its code hits (candidates_[k]); element k
  // then tests only candidates_[k], rechecking the code, which finds the same hits as
  // testing every candidate against every element.
  int RunFamily(int index, const Family& family) {
    current_.clear();
    current_.swap(pending_[index]);
    int total = 0;
    while (!current_.empty()) {
      next_.clear();
      for (const int i : current_) {
        if (buffer_[i]) File(i, family, 0);
      }
      int removed = 0;
      for (int k = 0; k < family.size; ++k) {
        hits_.clear();
        for (const int i : candidates_[k]) {
          if (buffer_[i] && (family.hits[codes_[i]] >> k & 1)) hits_.push_back(i);
        }
        candidates_[k].clear();
        for (const int i : hits_) {
          if (!buffer_[i]) continue;  // listed twice
          ++removed;
          buffer_[i] = 0;
          for (int d = 0; d < 8; ++d) {
            const int j = i + offset_[d];
            // j sees i in the opposite direction.
            codes_[j] &= static_cast<uint8_t>(~(1u << ((d + 4) & 7)));
            if (!buffer_[j]) continue;
            File(j, family, k + 1);  // later elements of this sequence
            next_.push_back(j);      // earlier elements, in the next sequence
            pending_[1 - index].push_back(j);
          }
        }
      }
      total += removed;
      if (removed == 0) break;
      current_.swap(next_);
    }
    return total;
  }

  // The thinned map: 255 where the padded buffer still holds a pixel.
  cv::Mat Result(cv::Size size) const {
    cv::Mat thinned(size, CV_8UC1);
    for (int y = 0; y < size.height; ++y) {
      const uint8_t* in = buffer_.data() + (y + 1) * stride_ + 1;
      uint8_t* out = thinned.ptr<uint8_t>(y);
      for (int x = 0; x < size.width; ++x) out[x] = static_cast<uint8_t>(in[x] * 255);
    }
    return thinned;
  }

 private:
  // Lists pixel i for the elements k >= from of `family` that hit its current code.
  void File(int i, const Family& family, int from) {
    unsigned elements = family.hits[codes_[i]] >> from;
    for (int k = from; elements != 0; ++k, elements >>= 1) {
      if (elements & 1) candidates_[k].push_back(i);
    }
  }

  const int stride_;
  int offset_[8];
  std::vector<uint8_t> buffer_;
  std::vector<uint8_t> codes_;
  std::vector<int> foreground_;
  std::vector<int> pending_[2];  // per family: 0 = Golay L, 1 = staircase
  std::vector<int> current_, next_, hits_;
  std::vector<int> candidates_[8];  // per element of the running family
};

}  // namespace

bool ThinningOptions::Check(std::string* error) const {
  LINESEG_OPTION_GE("thinning", max_rounds, 1);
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
  static const Family kGolay = MakeFamily(GolayLElements());
  static const Family kStaircase = MakeFamily(StaircaseElements());

  // Work on a copy with a one-pixel background frame, so every pixel has 8 neighbours.
  Thinner thinner(edges);
  thinner.Seed(0, kGolay);
  thinner.Seed(1, kStaircase);
  for (int round = 0; round < options.max_rounds; ++round) {
    thinner.RunFamily(0, kGolay);
    if (!options.remove_staircase) break;
    // Both families are stable when the staircase pass removes nothing (L was stable
    // just before it); otherwise its removals may have created new L hits.
    if (thinner.RunFamily(1, kStaircase) == 0) break;
  }
  return thinner.Result(edges.size());
}

}  // namespace lineseg
