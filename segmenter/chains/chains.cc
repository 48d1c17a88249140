#include "segmenter/chains/chains.h"

#include <algorithm>
#include <cmath>
#include <deque>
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

// Follows and removes the chains of a padded 0/1 buffer.
class ChainFollower {
 public:
  ChainFollower(const cv::Mat& thinned, const ChainOptions& options)
      : options_(options), width_(thinned.cols), stride_(thinned.cols + 2) {
    buffer_.assign(static_cast<size_t>(stride_) * (thinned.rows + 2), 0);
    for (int y = 0; y < thinned.rows; ++y) {
      const uint8_t* row = thinned.ptr<uint8_t>(y);
      uint8_t* out = buffer_.data() + Index(0, y);
      for (int x = 0; x < thinned.cols; ++x) out[x] = row[x] != 0;
    }
    for (int d = 0; d < 8; ++d) offset_[d] = kStepY[d] * stride_ + kStepX[d];
  }

  std::vector<PointChain> Run(const cv::Mat& thinned) {
    // End pixels first (exactly one neighbour), then everything left, in raster order.
    std::vector<cv::Point> ends;
    for (int y = 0; y < thinned.rows; ++y) {
      for (int x = 0; x < thinned.cols; ++x) {
        const int i = Index(x, y);
        if (!buffer_[i]) continue;
        int neighbours = 0;
        for (int d = 0; d < 8; ++d) neighbours += buffer_[i + offset_[d]];
        if (neighbours == 1) ends.emplace_back(x, y);
      }
    }
    for (const cv::Point& p : ends) StartFrom(p);
    for (int y = 0; y < thinned.rows; ++y) {
      for (int x = 0; x < thinned.cols; ++x) StartFrom(cv::Point(x, y));
    }
    return std::move(chains_);
  }

 private:
  int Index(int x, int y) const { return (y + 1) * stride_ + x + 1; }

  // Grows a chain from `seed` (if still set), then the chains that its curvature breaks
  // started.
  void StartFrom(const cv::Point& seed) {
    pending_.push_back(seed);
    while (!pending_.empty()) {
      const cv::Point s = pending_.back();
      pending_.pop_back();
      if (!buffer_[Index(s.x, s.y)]) continue;
      buffer_[Index(s.x, s.y)] = 0;
      std::deque<cv::Point> chain = {s};
      Grow(&chain, /*at_back=*/true);
      Grow(&chain, /*at_back=*/false);
      if (static_cast<int>(chain.size()) >= options_.min_length_points) {
        chains_.push_back(PointChain{std::vector<cv::Point>(chain.begin(), chain.end())});
      }
    }
  }

  // Extends one end of the chain until no neighbour is left or the string height passes
  // its threshold (the rejected candidate is queued as the start of the next chain).
  void Grow(std::deque<cv::Point>* chain, bool at_back) {
    const int span = options_.curvature_span_points;
    cv::Point window[kMaxSpan];
    while (true) {
      const int size = static_cast<int>(chain->size());
      const cv::Point p = at_back ? chain->back() : chain->front();
      const int back = std::min(size - 1, span - 1);
      const cv::Point q = at_back ? (*chain)[size - 1 - back] : (*chain)[back];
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
        const double score = (kStepX[d] * rx + kStepY[d] * ry) /
                             std::sqrt(double(kStepX[d] * kStepX[d] + kStepY[d] * kStepY[d]));
        if (score > best_score) {
          best_score = score;
          best = d;
        }
      }
      if (best < 0) return;
      const cv::Point c(p.x + kStepX[best], p.y + kStepY[best]);
      if (size >= span - 1) {
        for (int k = 0; k < span - 1; ++k) {
          window[k] = at_back ? (*chain)[size - span + 1 + k] : (*chain)[span - 2 - k];
        }
        window[span - 1] = c;
        if (StringHeight(window, span) > options_.max_string_height_px) {
          pending_.push_back(c);
          return;
        }
      }
      buffer_[i + offset_[best]] = 0;
      if (at_back) {
        chain->push_back(c);
      } else {
        chain->push_front(c);
      }
    }
  }

  const ChainOptions options_;
  const int width_;
  const int stride_;
  int offset_[8];
  std::vector<uint8_t> buffer_;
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
  if (count <= 2) return 0.0;
  double worst = 0.0;
  for (int i = 1; i + 1 < count; ++i) {
    worst = std::max(worst, SquaredDistanceToSegment(points[i], points[0], points[count - 1]));
  }
  return std::sqrt(worst);
}

std::vector<PointChain> FindPointChains(const cv::Mat& thinned, const ChainOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (thinned.empty() || thinned.type() != CV_8UC1) {
    throw Error("chains: expected a non-empty CV_8UC1 binary image, got type " +
                std::to_string(thinned.type()));
  }
  ChainFollower follower(thinned, options);
  return follower.Run(thinned);
}

}  // namespace lineseg
