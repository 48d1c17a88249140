#include "segmenter/manhattan/manhattan.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "core/option_checks.h"
#include "core/timer.h"

namespace lineseg {

Eigen::Matrix3d CameraIntrinsics::Matrix() const {
  Eigen::Matrix3d k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

bool ManhattanOptions::Check(std::string* error) const {
  LINESEG_OPTION_RULE("manhattan", (fx == 0 && fy == 0) || (fx > 0 && fy > 0),
                      "fx and fy both positive (or both 0: unknown intrinsics)");
  LINESEG_OPTION_IN("manhattan", cx, -1e6, 1e6);
  LINESEG_OPTION_IN("manhattan", cy, -1e6, 1e6);
  LINESEG_OPTION_IN_OPEN_BELOW("manhattan", fallback_fov_deg, 1.0, 179.0);
  LINESEG_OPTION_IN_OPEN_BELOW("manhattan", inlier_angle_deg, 0.0, 20.0);
  LINESEG_OPTION_GE("manhattan", min_length_px, 0.0);
  LINESEG_OPTION_IN("manhattan", seed_segments, 3, 200);
  LINESEG_OPTION_IN("manhattan", search_segments, 10, 100000);
  LINESEG_OPTION_IN("manhattan", max_first_directions, 1, 100);
  LINESEG_OPTION_IN_OPEN_BELOW("manhattan", circle_bin_deg, 0.0, 10.0);
  LINESEG_OPTION_IN("manhattan", refine_iterations, 0, 20);
  LINESEG_OPTION_IN("manhattan", min_segments, 3, 1000);
  return true;
}

void ManhattanOptions::CheckAgainstImage(int width, int height) const {
  if (!(fx > 0 && fy > 0)) return;
  auto refuse = [&](const char* name, double value, int size) {
    std::ostringstream e;
    e << "manhattan." << name << " = " << value << " (principal point) is far outside the "
      << width << "x" << height << " image: must lie in [" << -size << ", " << 2 * size
      << "]";
    throw Error(e.str());
  };
  if (!(cx >= -width && cx <= 2.0 * width)) refuse("cx", cx, width);
  if (!(cy >= -height && cy <= 2.0 * height)) refuse("cy", cy, height);
}

double DirectionAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c)) * 180.0 / M_PI;
}

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kDeg = M_PI / 180.0;

// One segment as the stage sees it.
struct Seg {
  Vec2 mid;        // midpoint [px]
  Vec2 dir;        // unit direction
  double length;   // [px]
  Vec3 normal;     // interpretation plane n_i (unit)
  Vec3 line;       // image line through the endpoints in centred, focal-normalised
                   // coordinates (x - c) / f (unit), for the focal estimate
  int index;       // position in the input
};

struct Intrinsics {
  double fx, fy, cx, cy;
};

// sin^2 theta_i(d): the angle between the segment and the line from its midpoint to K d
// (no square root: the score and the assignment need only sin^2).
inline double Sin2Theta(const Seg& g, const Vec3& d, const Intrinsics& k) {
  const double ux = k.fx * d.x() + (k.cx - g.mid.x()) * d.z();
  const double uy = k.fy * d.y() + (k.cy - g.mid.y()) * d.z();
  const double norm2 = ux * ux + uy * uy;
  if (norm2 < 1e-24) return 1.0;
  const double cross = g.dir.x() * uy - g.dir.y() * ux;
  return cross * cross / norm2;
}

std::vector<Seg> PrepareSegments(const std::vector<LineSegment>& segments, const Intrinsics& k,
                                 double min_length_px) {
  std::vector<Seg> out;
  for (size_t i = 0; i < segments.size(); ++i) {
    const LineSegment& s = segments[i];
    const double length = s.Length();
    if (!(length >= min_length_px) || length <= 0) continue;
    Seg g;
    g.mid = 0.5 * (s.p0 + s.p1);
    g.dir = (s.p1 - s.p0) / length;
    g.length = length;
    const Vec3 a((s.p0.x() - k.cx) / k.fx, (s.p0.y() - k.cy) / k.fy, 1.0);
    const Vec3 b((s.p1.x() - k.cx) / k.fx, (s.p1.y() - k.cy) / k.fy, 1.0);
    g.normal = a.cross(b).normalized();
    g.line = g.normal;  // the same vector: the line of the normalised image points
    g.index = static_cast<int>(i);
    out.push_back(g);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Seg& a, const Seg& b) { return a.length > b.length; });
  return out;
}

// Kernel weight of one segment at sin^2 theta (0 outside tau): 1 - (sin theta / sin tau)^2.
inline double Kernel(double sin2_theta, double sin2_tau) {
  const double r2 = sin2_theta / sin2_tau;
  return r2 < 1.0 ? 1.0 - r2 : 0.0;
}

// The score of one direction over the first `count` segments.
double ScoreDirection(const std::vector<Seg>& segs, size_t count, const Vec3& d,
                      const Intrinsics& k, double sin2_tau) {
  double score = 0;
  for (size_t i = 0; i < count; ++i) {
    score += segs[i].length * Kernel(Sin2Theta(segs[i], d, k), sin2_tau);
  }
  return score;
}

// Best direction of each of the first `count` segments (-1 none), its sin^2 theta.
struct Assignment {
  std::vector<int> direction;
  std::vector<double> sin2_theta;
  double score = 0;
};

Assignment Assign(const std::vector<Seg>& segs, size_t count, const Mat3& r,
                  const Intrinsics& k, double sin2_tau) {
  Assignment a;
  a.direction.assign(count, -1);
  a.sin2_theta.assign(count, 1.0);
  const Vec3 d0 = r.col(0), d1 = r.col(1), d2 = r.col(2);
  for (size_t i = 0; i < count; ++i) {
    const double s[3] = {Sin2Theta(segs[i], d0, k), Sin2Theta(segs[i], d1, k),
                         Sin2Theta(segs[i], d2, k)};
    int best = -1;
    double best_sin2 = sin2_tau;
    for (int j = 0; j < 3; ++j) {
      if (s[j] < best_sin2) {
        best_sin2 = s[j];
        best = j;
      }
    }
    a.direction[i] = best;
    a.sin2_theta[i] = best_sin2;
    if (best >= 0) a.score += segs[i].length * Kernel(best_sin2, sin2_tau);
  }
  return a;
}

// Step 2 of the search: the second and third directions for a first direction v1.
Mat3 CompleteFrame(const std::vector<Seg>& segs, size_t count, const Vec3& v1,
                   const Intrinsics& k, double sin2_tau, double bin_deg) {
  // A basis (e1, e2) of the circle orthogonal to v1.
  int smallest = 0;  // the axis least aligned with v1
  for (int i = 1; i < 3; ++i)
    if (std::abs(v1[i]) < std::abs(v1[smallest])) smallest = i;
  const Vec3 e1 = v1.cross(Vec3::Unit(smallest)).normalized();
  const Vec3 e2 = v1.cross(e1);
  const int bins = std::max(4, static_cast<int>(std::lround(90.0 / bin_deg)));
  const double width = 90.0 / bins;
  std::vector<double> hist(bins, 0.0);
  for (size_t i = 0; i < count; ++i) {
    const Seg& g = segs[i];
    if (Sin2Theta(g, v1, k) < sin2_tau) continue;  // v1's own segment
    Vec3 c = g.normal.cross(v1);
    const double cn = c.norm();
    // |n x v1| = sin(n, v1): near 0 the segment's plane is the circle itself (no vote).
    if (cn < 0.05) continue;
    c /= cn;
    double phi = std::atan2(c.dot(e2), c.dot(e1)) / kDeg;  // (-180, 180]
    phi = std::fmod(phi + 360.0, 90.0);
    const int b = std::min(bins - 1, static_cast<int>(phi / width));
    hist[b] += g.length;
  }
  std::vector<double> smooth(bins);
  for (int b = 0; b < bins; ++b) {
    smooth[b] = hist[(b + bins - 1) % bins] + 2 * hist[b] + hist[(b + 1) % bins];
  }
  const int peak =
      static_cast<int>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
  // Weighted mean of the peak's bin centres (circular over 90 degrees).
  double sum_w = 0, sum_phi = 0;
  for (int o = -1; o <= 1; ++o) {
    const double w = hist[(peak + o + bins) % bins];
    sum_w += w;
    sum_phi += w * ((peak + o + 0.5) * width);
  }
  const double phi = (sum_w > 0 ? sum_phi / sum_w : (peak + 0.5) * width) * kDeg;
  Mat3 r;
  r.col(0) = v1;
  r.col(1) = (std::cos(phi) * e1 + std::sin(phi) * e2).normalized();
  r.col(2) = v1.cross(r.col(1)).normalized();
  return r;
}

// Gauss-Newton on the rotation (see the header), `rounds` times with reassignment.
Mat3 Refine(const std::vector<Seg>& segs, Mat3 r, const Intrinsics& k, double sin2_tau,
            int rounds) {
  for (int round = 0; round < rounds; ++round) {
    const Assignment a = Assign(segs, segs.size(), r, k, sin2_tau);
    for (int step = 0; step < 3; ++step) {
      Mat3 h = Mat3::Zero();
      Vec3 g = Vec3::Zero();
      for (size_t i = 0; i < segs.size(); ++i) {
        const int j = a.direction[i];
        if (j < 0) continue;
        const double kw = Kernel(a.sin2_theta[i], sin2_tau);
        const double w = segs[i].length * kw * kw;
        const Vec3 d = r.col(j);
        const double res = segs[i].normal.dot(d);
        const Vec3 jac = d.cross(segs[i].normal);
        h += w * jac * jac.transpose();
        g += w * res * jac;
      }
      const double trace = h.trace();
      if (trace <= 0) return r;
      // A rotation about a direction that alone has segments changes nothing: damp it.
      h += 1e-6 * trace * Mat3::Identity();
      const Vec3 omega = -h.ldlt().solve(g);
      const double angle = omega.norm();
      if (!(angle < 0.5)) break;  // a wild step: keep what we have
      if (angle > 1e-12) r = Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix() * r;
      if (angle < 1e-9) break;
    }
  }
  // Re-impose exact orthonormality (Procrustes: the closest rotation, signs kept).
  Eigen::JacobiSVD<Mat3> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 q = svd.matrixU() * svd.matrixV().transpose();
  return q;
}

struct Estimate {
  Mat3 r = Mat3::Identity();
  Assignment assignment;
  bool found = false;
};

// Steps 1-3 of the search, then refinement, for fixed intrinsics.
Estimate EstimateWithIntrinsics(const std::vector<Seg>& segs, const Intrinsics& k,
                                const ManhattanOptions& options) {
  const double sin_tau = std::sin(options.inlier_angle_deg * kDeg);
  const double sin2_tau = sin_tau * sin_tau;
  const int seeds = std::min<int>(options.seed_segments, static_cast<int>(segs.size()));
  // Hypotheses are scored on the longest segments only; the refinement uses all.
  const size_t search = std::min<size_t>(options.search_segments, segs.size());
  std::vector<std::pair<double, Vec3>> firsts;
  firsts.reserve(seeds * (seeds - 1) / 2);
  for (int a = 0; a < seeds; ++a) {
    for (int b = a + 1; b < seeds; ++b) {
      Vec3 v = segs[a].normal.cross(segs[b].normal);
      const double norm = v.norm();
      if (norm < 1e-9) continue;
      v /= norm;
      firsts.emplace_back(ScoreDirection(segs, search, v, k, sin2_tau), v);
    }
  }
  std::sort(firsts.begin(), firsts.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  const double min_separation = std::cos(2.0 * kDeg);
  std::vector<Vec3> kept;
  for (const auto& [score, v] : firsts) {
    if (static_cast<int>(kept.size()) >= options.max_first_directions) break;
    bool near = false;
    for (const Vec3& u : kept) near = near || std::abs(u.dot(v)) > min_separation;
    if (!near) kept.push_back(v);
  }
  Estimate best;
  double best_score = -1;
  for (const Vec3& v1 : kept) {
    const Mat3 r = CompleteFrame(segs, search, v1, k, sin2_tau, options.circle_bin_deg);
    const Assignment a = Assign(segs, search, r, k, sin2_tau);
    if (a.score > best_score) {
      best_score = a.score;
      best.r = r;
      best.found = true;
    }
  }
  if (!best.found) return best;
  best.r = Refine(segs, best.r, k, sin2_tau, options.refine_iterations);
  best.assignment = Assign(segs, segs.size(), best.r, k, sin2_tau);
  return best;
}

// The orthogonality focal estimate from the assigned segments (header), or 0.
double FocalFromOrthogonality(const std::vector<Seg>& segs, const Assignment& a, double f,
                              int width) {
  std::vector<Vec2> points;
  std::vector<double> weights;
  for (int j = 0; j < 3; ++j) {
    Mat3 m = Mat3::Zero();
    double w = 0;
    int n = 0;
    for (size_t i = 0; i < segs.size(); ++i) {
      if (a.direction[i] != j) continue;
      m += segs[i].length * segs[i].line * segs[i].line.transpose();
      w += segs[i].length;
      ++n;
    }
    if (n < 2) continue;
    Eigen::SelfAdjointEigenSolver<Mat3> eig(m);
    const Vec3 v = eig.eigenvectors().col(0);  // smallest eigenvalue first
    if (std::abs(v.z()) < 1e-12) continue;
    const Vec2 p(v.x() / v.z(), v.y() / v.z());  // (x - c) / f
    if (p.norm() > 10.0) continue;                // beyond 10 focal lengths: not finite
    points.push_back(p);
    weights.push_back(w);
  }
  std::vector<std::pair<double, double>> estimates;  // (f, weight)
  for (size_t a_i = 0; a_i < points.size(); ++a_i) {
    for (size_t b_i = a_i + 1; b_i < points.size(); ++b_i) {
      const double dot = points[a_i].dot(points[b_i]);
      if (dot >= 0) continue;
      const double f_new = f * std::sqrt(-dot);
      if (f_new < 0.2 * width || f_new > 20.0 * width) continue;
      estimates.emplace_back(f_new, std::min(weights[a_i], weights[b_i]));
    }
  }
  if (estimates.empty()) return 0;
  std::sort(estimates.begin(), estimates.end());
  double total = 0;
  for (const auto& e : estimates) total += e.second;
  double acc = 0;
  for (const auto& e : estimates) {
    acc += e.second;
    if (acc >= 0.5 * total) return e.first;
  }
  return estimates.back().first;
}

// Order and signs of the output (header).
Mat3 Canonical(const Mat3& r) {
  int vertical = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(r(1, j)) > std::abs(r(1, vertical))) vertical = j;
  int depth = -1;
  for (int j = 0; j < 3; ++j) {
    if (j == vertical) continue;
    if (depth < 0 || std::abs(r(2, j)) > std::abs(r(2, depth))) depth = j;
  }
  Mat3 out;
  out.col(0) = r(1, vertical) < 0 ? Vec3(-r.col(vertical)) : Vec3(r.col(vertical));
  out.col(1) = r(2, depth) < 0 ? Vec3(-r.col(depth)) : Vec3(r.col(depth));
  out.col(2) = out.col(0).cross(out.col(1)).normalized();
  return out;
}

// Positions of the three canonical columns among the estimate's columns.
std::array<int, 3> ColumnMap(const Mat3& from, const Mat3& to) {
  std::array<int, 3> map{};
  for (int j = 0; j < 3; ++j) {
    int best = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(from.col(j).dot(to.col(c))) > std::abs(from.col(j).dot(to.col(best))))
        best = c;
    map[j] = best;
  }
  return map;
}

}  // namespace

ManhattanResult EstimateManhattanFrame(const std::vector<LineSegment>& segments, int width,
                                       int height, const ManhattanOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (width <= 0 || height <= 0) throw Error("EstimateManhattanFrame: empty image");
  options.CheckAgainstImage(width, height);
  const auto start = SteadyClock::now();
  ManhattanResult result;
  result.segment_direction.assign(segments.size(), -1);

  const bool known = options.fx > 0 && options.fy > 0;
  Intrinsics k{options.fx, options.fy, options.cx, options.cy};
  std::string focal_source = "given";
  if (!known) {
    const double f = 0.5 * width / std::tan(0.5 * options.fallback_fov_deg * kDeg);
    const bool centre_given = options.cx != 0 || options.cy != 0;
    k = {f, f, centre_given ? options.cx : 0.5 * (width - 1),
         centre_given ? options.cy : 0.5 * (height - 1)};
    focal_source = "fallback";
  }

  std::vector<Seg> segs = PrepareSegments(segments, k, options.min_length_px);
  if (static_cast<int>(segs.size()) < options.min_segments) {
    std::ostringstream w;
    w << "only " << segs.size() << " segments of at least " << options.min_length_px
      << " px (need " << options.min_segments << "): no Manhattan frame";
    result.warning = w.str();
    result.ms = MsSince(start);
    return result;
  }
  Estimate est = EstimateWithIntrinsics(segs, k, options);
  if (!known && options.estimate_focal && est.found) {
    bool observed = false;
    for (int round = 0; round < 8; ++round) {
      const double f_new = FocalFromOrthogonality(segs, est.assignment, k.fx, width);
      if (f_new <= 0) break;
      observed = true;
      const bool converged = std::abs(f_new - k.fx) < 1e-3 * k.fx;
      k.fx = k.fy = f_new;
      segs = PrepareSegments(segments, k, options.min_length_px);
      est = EstimateWithIntrinsics(segs, k, options);
      if (converged || !est.found) break;
    }
    if (observed) {
      focal_source = "estimated";
    } else {
      std::ostringstream w;
      w << "focal length not observable (fewer than two finite orthogonal vanishing "
           "points): assumed a horizontal field of view of "
        << options.fallback_fov_deg << " deg";
      result.warning = w.str();
    }
  }
  if (!est.found || est.assignment.score <= 0) {
    result.warning = "no pair of segments gives a vanishing direction: no Manhattan frame";
    result.ms = MsSince(start);
    return result;
  }

  ManhattanFrame frame;
  frame.K << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
  const Mat3 canonical = Canonical(est.r);
  const std::array<int, 3> map = ColumnMap(est.r, canonical);
  for (int j = 0; j < 3; ++j) {
    const Vec3 d = canonical.col(j);
    frame.directions[j] = d;
    if (std::abs(d.z()) >= 1e-4) {
      const Vec3 v = frame.K * d;
      frame.image_points[j] = Vec2(v.x() / v.z(), v.y() / v.z());
    }
  }
  const Vec3 l = frame.K.inverse().transpose() * canonical.col(0);
  const double ab = l.x() * l.x() + l.y() * l.y();
  if (ab >= 1e-12 * l.squaredNorm()) frame.horizon = l / std::sqrt(ab);
  for (size_t i = 0; i < segs.size(); ++i) {
    const int j = est.assignment.direction[i];
    if (j < 0) continue;
    result.segment_direction[segs[i].index] = map[j];
    ++frame.segments_per_direction[map[j]];
  }
  frame.focal_source = focal_source;
  frame.score = est.assignment.score;
  result.frame = frame;
  result.ms = MsSince(start);
  return result;
}

}  // namespace lineseg
