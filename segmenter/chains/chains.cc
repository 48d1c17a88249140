#include "segmenter/chains/chains.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"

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

// Follows and removes the chains of a padded 0/1 buffer.
class ChainFollower {
 public:
  ChainFollower(const cv::Mat& thinned, const ChainOptions& options)
      : options_(options), stride_(thinned.cols + 2) {
    buffer_.assign(static_cast<size_t>(stride_) * (thinned.rows + 2), 0);
    for (int y = 0; y < thinned.rows; ++y) {
      const uint8_t* row = thinned.ptr<uint8_t>(y);
      uint8_t* out = buffer_.data() + Index(0, y);
      for (int x = 0; x < thinned.cols; ++x) {
        if (row[x]) {
          out[x] = 1;
          pixels_.emplace_back(x, y);
        }
      }
    }
    for (int d = 0; d < 8; ++d) offset_[d] = kStepY[d] * stride_ + kStepX[d];
  }

  std::vector<PointChain> Run() {
    // End pixels first (exactly one neighbour), then everything left, in raster order
    // (pixels_ is in raster order).
    std::vector<cv::Point> ends;
    for (const cv::Point& p : pixels_) {
      const int i = Index(p.x, p.y);
      int neighbours = 0;
      for (int d = 0; d < 8; ++d) neighbours += buffer_[i + offset_[d]];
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

  // Extends one end of the chain until no neighbour is left or the string height passes
  // its threshold (the rejected candidate is queued as the start of the next chain).
  void Grow(bool at_back) {
    const int span = options_.curvature_span_points;
    std::vector<cv::Point>& grown = at_back ? forward_ : backward_;
    cv::Point window[kMaxSpan];
    while (true) {
      const int size = static_cast<int>(forward_.size() + backward_.size());
      const cv::Point p = at_back ? FromBack(0) : FromFront(0);
      const int back = std::min(size - 1, span - 1);
      const cv::Point q = at_back ? FromBack(back) : FromFront(back);
      const double rx = p.x - q.x, ry = p.y - q.y;
      const int i = Index(p.x, p.y);
      int best = -1;
      double best_score = -std::numeric_limits<double>::infinity();
      for (int d = 0; d < 8; ++d) {
        if (!buffer_[i + offset_[d]]) continue;
        if (back == 0) {
          best = d;
          break;
        }
        const double score = kUnitX[d] * rx + kUnitY[d] * ry;
        if (score > best_score) {
          best_score = score;
          best = d;
        }
      }
      if (best < 0) return;
      const cv::Point c(p.x + kStepX[best], p.y + kStepY[best]);
      if (size >= span - 1) {
        // The window in order along the chain, ending at the candidate.
        for (int k = 0; k < span - 1; ++k) {
          window[k] = at_back ? FromBack(span - 2 - k) : FromFront(span - 2 - k);
        }
        window[span - 1] = c;
        if (SquaredStringHeight(window, span) > max_h2_) {
          pending_.push_back(c);
          return;
        }
      }
      buffer_[i + offset_[best]] = 0;
      grown.push_back(c);
    }
  }

  const ChainOptions options_;
  const double max_h2_ = options_.max_string_height_px * options_.max_string_height_px;
  const int stride_;
  int offset_[8];
  std::vector<uint8_t> buffer_;
  std::vector<cv::Point> pixels_;  // the edge pixels in raster order
  std::vector<cv::Point> forward_, backward_;
  std::vector<cv::Point> pending_;
  std::vector<PointChain> chains_;
};

}  // namespace

bool ChainOptions::Check(std::string* error) const {
  std::ostringstream s;
  if (curvature_span_points < 3 || curvature_span_points > kMaxSpan) {
    s << "chains.curvature_span_points = " << curvature_span_points << " is outside [3, "
      << kMaxSpan << "]";
  } else if (!(max_string_height_px > 0.0 && max_string_height_px <= 10.0)) {
    s << "chains.max_string_height_px = " << max_string_height_px << " is outside (0, 10]";
  } else if (min_length_points < 2 || min_length_points > 100000) {
    s << "chains.min_length_points = " << min_length_points << " is outside [2, 100000]";
  } else {
    return true;
  }
  if (error) *error = s.str();
  return false;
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
