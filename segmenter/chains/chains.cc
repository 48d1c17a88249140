#include "segmenter/chains/chains.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "core/binary_image.h"
#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {

namespace {

// Steps in the order a one-point chain tries them: E, SE, S, SW, W, NW, N, NE.
constexpr int kStepX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kStepY[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr int kMaxSpan = 50;

// Squared distance of p from the closed segment [a, b].
double SquaredDistanceToSegment(const cv::Point& p, const cv::Point& a, const cv::Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double px = p.x - a.x, py = p.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? (px * dx + py * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = px - t * dx, ey = py - t * dy;
  return ex * ex + ey * ey;
}

// Unit step vectors for the direction scores.
constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kUnitX[8] = {1, kInvSqrt2, 0, -kInvSqrt2, -1, -kInvSqrt2, 0, kInvSqrt2};
constexpr double kUnitY[8] = {0, kInvSqrt2, 1, kInvSqrt2, 0, -kInvSqrt2, -1, -kInvSqrt2};

// The string height squared (no square root on the hot path).
double SquaredStringHeight(const cv::Point* points, int count) {
  double worst = 0.0;
  for (int i = 1; i + 1 < count; ++i) {
    worst = std::max(worst, SquaredDistanceToSegment(points[i], points[0], points[count - 1]));
  }
  return worst;
}

// The step index d (kStepX[d], kStepY[d]) from a to its 8-neighbour b.
int StepIndex(const cv::Point& a, const cv::Point& b) {
  static constexpr int kIndex[3][3] = {{5, 4, 3}, {6, -1, 2}, {7, 0, 1}};  // [dx + 1][dy + 1]
  return kIndex[b.x - a.x + 1][b.y - a.y + 1];
}

// Spans up to this many points cache their string-height decisions (8^(span - 1) entries).
constexpr int kMaxCachedSpan = 6;

// Follows and removes the chains of a padded 0/1 buffer.
//
// Two tables make the growth step cheap without changing a single decision:
//  * order_: for every possible r = p - q (|r.x|, |r.y| <= span - 1, as the chain is
//    8-connected), the eight steps sorted by decreasing score kUnit[d] . r, ties by
//    increasing d. The first set neighbour in that order is the argmax of the score with
//    the lowest d among equals, i.e. what comparing the scores of the set neighbours gives.
//  * breaks_: the string height of a window depends only on the differences of its points
//    (every term of SquaredDistanceToSegment is a difference from the window's first
//    point), so on its span - 1 steps. The decision "h > max_string_height_px" is cached
//    per step sequence (8^(span - 1) entries, filled on first use by the same function),
//    for spans up to kMaxCachedSpan; longer spans compute it every time.
class ChainFollower {
 public:
  ChainFollower(const cv::Mat& thinned, const ChainOptions& options)
      : options_(options), span_(options.curvature_span_points), stride_(thinned.cols + 2) {
    buffer_.assign(static_cast<size_t>(stride_) * (thinned.rows + 2), 0);
    AppendNonZero(thinned, [](int x, int y) { return cv::Point(x, y); }, &pixels_);
    for (const cv::Point& p : pixels_) buffer_[Index(p.x, p.y)] = 1;
    for (int d = 0; d < 8; ++d) offset_[d] = kStepY[d] * stride_ + kStepX[d];
    // Scores of the steps for every r, in the expression the direction rule is written in.
    const int reach = span_ - 1;
    order_width_ = 2 * reach + 1;
    order_.resize(static_cast<size_t>(order_width_) * order_width_);
    for (int ry = -reach; ry <= reach; ++ry) {
      for (int rx = -reach; rx <= reach; ++rx) {
        std::array<uint8_t, 8>& order = order_[(ry + reach) * order_width_ + rx + reach];
        double score[8];
        for (int d = 0; d < 8; ++d) {
          order[d] = static_cast<uint8_t>(d);
          score[d] = kUnitX[d] * static_cast<double>(rx) + kUnitY[d] * static_cast<double>(ry);
        }
        std::stable_sort(order.begin(), order.end(),
                         [&score](uint8_t a, uint8_t b) { return score[a] > score[b]; });
      }
    }
    if (span_ <= kMaxCachedSpan) breaks_.assign(size_t{1} << (3 * (span_ - 1)), -1);
    window_.resize(span_);
  }

  std::vector<PointChain> Run() {
    // End pixels first (exactly one neighbour), then everything left, in raster order
    // (pixels_ is in raster order).
    std::vector<cv::Point> ends;
    for (const cv::Point& p : pixels_) {
      const uint8_t* b = buffer_.data() + Index(p.x, p.y);
      const int neighbours = b[-stride_ - 1] + b[-stride_] + b[-stride_ + 1] + b[-1] + b[1] +
                             b[stride_ - 1] + b[stride_] + b[stride_ + 1];
      if (neighbours == 1) ends.push_back(p);
    }
    for (const cv::Point& p : ends) StartFrom(p);
    for (const cv::Point& p : pixels_) StartFrom(p);
    return std::move(chains_);
  }

 private:
  int Index(int x, int y) const { return (y + 1) * stride_ + x + 1; }

  // Point k counted from the front end of the chain being grown (backward_ holds the
  // points in front of the start, nearest first; forward_ the start and after).
  const cv::Point& FromFront(int k) const {
    const int nb = static_cast<int>(backward_.size());
    return k < nb ? backward_[nb - 1 - k] : forward_[k - nb];
  }
  const cv::Point& FromBack(int k) const {
    const int nf = static_cast<int>(forward_.size());
    return k < nf ? forward_[nf - 1 - k] : backward_[k - nf];
  }

  // Grows a chain from `seed` (if still set), then the chains that its curvature breaks
  // started.
  void StartFrom(const cv::Point& seed) {
    if (!buffer_[Index(seed.x, seed.y)]) return;
    pending_.push_back(seed);
    while (!pending_.empty()) {
      const cv::Point s = pending_.back();
      pending_.pop_back();
      if (!buffer_[Index(s.x, s.y)]) continue;
      buffer_[Index(s.x, s.y)] = 0;
      forward_.assign(1, s);
      backward_.clear();
      Grow(/*at_back=*/true);
      Grow(/*at_back=*/false);
      const int size = static_cast<int>(forward_.size() + backward_.size());
      if (size >= options_.min_length_points) {
        PointChain chain;
        chain.points.reserve(size);
        chain.points.assign(backward_.rbegin(), backward_.rend());
        chain.points.insert(chain.points.end(), forward_.begin(), forward_.end());
        chains_.push_back(std::move(chain));
      }
    }
  }

  // tail_: the last points of the growing end in a ring, Tail(k) the point k steps back
  // from the end.
  const cv::Point& Tail(int k) const { return tail_[(tail_head_ - k) & (kRing - 1)]; }
  void PushTail(const cv::Point& p) { tail_[++tail_head_ & (kRing - 1)] = p; }

  // Whether appending `candidate` lifts the string height of the window (Tail(span - 2),
  // ..., Tail(0), candidate) above the threshold. `steps` codes the window's steps, the
  // k-th (from window point k to k + 1) in bits 3k..3k+2.
  bool Breaks(const cv::Point& candidate, uint32_t steps) {
    int8_t* cached = breaks_.empty() ? nullptr : &breaks_[steps];
    if (cached && *cached >= 0) return *cached;
    for (int k = 0; k + 1 < span_; ++k) window_[k] = Tail(span_ - 2 - k);
    window_[span_ - 1] = candidate;
    const bool breaks = SquaredStringHeight(window_.data(), span_) > max_h2_;
    if (cached) *cached = breaks;
    return breaks;
  }

  // Extends one end of the chain until no neighbour is left or the string height passes
  // its threshold (the rejected candidate is queued as the start of the next chain).
  void Grow(bool at_back) {
    const int span = span_;
    const int reach = span - 1;
    std::vector<cv::Point>& grown = at_back ? forward_ : backward_;
    int size = static_cast<int>(forward_.size() + backward_.size());
    // Tail(k) for k < min(size, span): the chain point k steps back from the growing end.
    const int tail_size = std::min(size, span);
    for (int k = tail_size - 1; k >= 0; --k) PushTail(at_back ? FromBack(k) : FromFront(k));
    // recent: the steps into Tail(j) from Tail(j + 1), j = 0..span - 3, the step into
    // Tail(j) in bits 3 (span - 3 - j) (oldest lowest), so the window's code is
    // recent | candidate step << 3 (span - 2). Only kept when breaks_ is used.
    const bool coded = !breaks_.empty();
    uint32_t recent = 0;
    if (coded) {
      for (int j = 0; j + 1 < tail_size && j <= span - 3; ++j) {
        recent |= static_cast<uint32_t>(StepIndex(Tail(j + 1), Tail(j))) << (3 * (span - 3 - j));
      }
    }
    while (true) {
      const cv::Point p = Tail(0);
      const int back = std::min(size - 1, reach);
      const cv::Point& q = Tail(back);
      const uint8_t* order = order_[(p.y - q.y + reach) * order_width_ + p.x - q.x + reach].data();
      const int i = Index(p.x, p.y);
      int best = -1;
      for (int k = 0; k < 8; ++k) {
        // A one-point chain (back == 0) takes the first set neighbour in step order.
        const int d = back == 0 ? k : order[k];
        if (buffer_[i + offset_[d]]) {
          best = d;
          break;
        }
      }
      if (best < 0) return;
      const cv::Point c(p.x + kStepX[best], p.y + kStepY[best]);
      if (size >= span - 1 &&
          Breaks(c, coded ? recent | static_cast<uint32_t>(best) << (3 * (span - 2)) : 0)) {
        pending_.push_back(c);
        return;
      }
      buffer_[i + offset_[best]] = 0;
      grown.push_back(c);
      ++size;
      if (coded) recent = (recent >> 3) | static_cast<uint32_t>(best) << (3 * (span - 3));
      PushTail(c);
    }
  }

  const ChainOptions options_;
  const int span_;
  const double max_h2_ = options_.max_string_height_px * options_.max_string_height_px;
  const int stride_;
  int offset_[8];
  std::vector<uint8_t> buffer_;
  std::vector<cv::Point> pixels_;  // the edge pixels in raster order
  std::vector<cv::Point> forward_, backward_;
  std::vector<cv::Point> pending_;
  std::vector<PointChain> chains_;
  int order_width_ = 0;
  std::vector<std::array<uint8_t, 8>> order_;  // see the class comment
  std::vector<int8_t> breaks_;                 // -1 unknown, 0 / 1 cached decision
  static constexpr int kRing = 64;             // a power of two > kMaxSpan
  cv::Point tail_[kRing];
  int tail_head_ = 0;
  std::vector<cv::Point> window_;
};

}  // namespace

bool ChainOptions::Check(std::string* error) const {
  LINESEG_OPTION_IN("chains", curvature_span_points, 3, kMaxSpan);
  LINESEG_OPTION_IN_OPEN_BELOW("chains", max_string_height_px, 0.0, 10.0);
  LINESEG_OPTION_IN("chains", min_length_points, 2, 100000);
  return true;
}

double StringHeight(const cv::Point* points, int count) {
  return count <= 2 ? 0.0 : std::sqrt(SquaredStringHeight(points, count));
}

std::vector<PointChain> FindPointChains(const cv::Mat& thinned, const ChainOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (thinned.empty() || thinned.type() != CV_8UC1) {
    throw Error("chains: expected a non-empty CV_8UC1 binary image, got type " +
                std::to_string(thinned.type()));
  }
  ChainFollower follower(thinned, options);
  return follower.Run();
}

}  // namespace lineseg
