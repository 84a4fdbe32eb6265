#include "topo/separatrix.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace ts {

void TraceOptions::validate() const {
  if (!(step > 0.0 && step <= 2.0))
    throw Error("--step", "must be in (0, 2] cells");
  if (!(capture_radius > 0.0 && capture_radius <= 10.0))
    throw Error("--capture-radius", "must be in (0, 10] cells");
  if (!(max_length >= 0.0) || !std::isfinite(max_length))
    throw Error("--max-length", "must be a finite length >= 0 (0: automatic)");
  if (!(polyline_spacing > 0.0 && polyline_spacing <= 10.0))
    throw Error("--polyline-spacing", "must be in (0, 10] cells");
}

SeparatrixTracer::SeparatrixTracer(const TensorField& field, std::size_t frame,
                                   const std::vector<DegeneratePoint>& points,
                                   const FreeSpace& space,
                                   const TraceOptions& options)
    : sampler_(field),
      frame_(frame),
      points_(points),
      space_(space),
      options_(options),
      grid_(field.grid) {
  options.validate();
  if (frame >= field.frame_count())
    throw Error("", "frame " + std::to_string(frame) + " is out of range");
  const double res = grid_.resolution;
  h_ = options.step * res;
  capture_ = options.capture_radius * res;
  spacing_ = options.polyline_spacing * res;
  max_length_ = options.max_length > 0.0
                    ? options.max_length
                    : 2.0 * (grid_.width + grid_.height) * res;
  bucket_size_ = capture_ + h_;
  bucket_w_ = std::max(
      1, static_cast<int>(std::ceil(grid_.width * res / bucket_size_)));
  bucket_h_ = std::max(
      1, static_cast<int>(std::ceil(grid_.height * res / bucket_size_)));
  buckets_.resize(static_cast<std::size_t>(bucket_w_) * bucket_h_);
  visits_.assign(grid_.size(), Visit{});
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector2d g =
        (points[k].position - grid_.origin) / bucket_size_;
    const int bi =
        std::clamp(static_cast<int>(std::floor(g.x())), 0, bucket_w_ - 1);
    const int bj =
        std::clamp(static_cast<int>(std::floor(g.y())), 0, bucket_h_ - 1);
    buckets_[static_cast<std::size_t>(bj) * bucket_w_ + bi].push_back(
        static_cast<int>(k));
  }
}

int SeparatrixTracer::captured(const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b, int exclude) const {
  // Buckets are capture + step wide, so the 3 x 3 buckets around the
  // segment's middle hold every point within the capture radius of it.
  const Eigen::Vector2d g = (0.5 * (a + b) - grid_.origin) / bucket_size_;
  const int bi = static_cast<int>(std::floor(g.x()));
  const int bj = static_cast<int>(std::floor(g.y()));
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  int best = -1;
  double best_d = capture_;
  for (int j = bj - 1; j <= bj + 1; ++j) {
    if (j < 0 || j >= bucket_h_) continue;
    for (int i = bi - 1; i <= bi + 1; ++i) {
      if (i < 0 || i >= bucket_w_) continue;
      for (int k : buckets_[static_cast<std::size_t>(j) * bucket_w_ + i]) {
        if (k == exclude) continue;
        const Eigen::Vector2d& q = points_[k].position;
        const double t =
            l2 > 0.0 ? std::clamp((q - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
        const double d = (q - (a + t * ab)).norm();
        if (d < best_d || (d == best_d && best >= 0 && k < best)) {
          best_d = d;
          best = k;
        }
      }
    }
  }
  return best;
}

SeparatrixTrace SeparatrixTracer::trace(int from, double angle) const {
  SeparatrixTrace out;
  const Eigen::Vector2d start = points_.at(from).position;
  Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  Eigen::Vector2d p = start + h_ * d;
  Eigen::Vector2d prev = start;  // the previous point: capture by segment
  out.polyline.push_back(start);
  double arc = h_, since_kept = h_;
  bool left_home = false;  // farther than 2 capture radii from `from`
  const Eigen::Vector2d lo = grid_.origin, hi = grid_.max_corner();
  const double res = grid_.resolution;
  const double loop_arc = 4.0 * res;
  // Field cells visited by this trace (stamped with its number), with the
  // arc length and direction of the first visit.
  const int stamp = ++trace_count_;
  long last_cell = -1;

  auto direction = [&](const Eigen::Vector2d& q, const Eigen::Vector2d& ref) {
    Eigen::Vector2d e =
        FieldSampler::major_eigenvector(sampler_.tensor_in_frame(q, frame_));
    if (e.dot(ref) < 0.0) e = -e;
    return e;
  };
  auto finish = [&](EdgeEnd end) {
    out.end = end;
    if (out.polyline.back() != p) out.polyline.push_back(p);
  };

  for (;;) {
    // Where is p?
    const SpaceClass cls = space_.classify(p);
    if (cls == SpaceClass::kOccupied) {
      finish(EdgeEnd::kObstacle);
      break;
    }
    if (cls == SpaceClass::kUnknown) {
      finish(EdgeEnd::kUnknown);
      break;
    }
    if (!(p.x() >= lo.x() && p.y() >= lo.y() && p.x() < hi.x() &&
          p.y() < hi.y())) {
      finish(EdgeEnd::kBorder);
      break;
    }
    if (!left_home && (p - start).norm() > 2.0 * capture_) left_home = true;
    const int hit = captured(prev, p, left_home ? -1 : from);
    if (hit >= 0) {
      out.to = hit;
      out.end = EdgeEnd::kDegeneratePoint;
      if (out.polyline.back() != p) out.polyline.push_back(p);
      out.polyline.push_back(points_[hit].position);
      break;
    }
    const Eigen::Vector2i cell = grid_.world_to_cell(p);
    const long key = static_cast<long>(cell.y()) * grid_.width + cell.x();
    if (key != last_cell) {
      Visit& v = visits_[static_cast<std::size_t>(key)];
      if (v.stamp != stamp) {
        v = {stamp, static_cast<float>(arc), static_cast<float>(d.x()),
             static_cast<float>(d.y())};
      } else if (arc - v.arc > loop_arc &&
                 d.x() * v.dx + d.y() * v.dy > std::cos(M_PI / 4.0)) {
        finish(EdgeEnd::kLoop);
        break;
      }
      last_cell = key;
    }
    if (arc >= max_length_) {
      finish(EdgeEnd::kLengthLimit);
      break;
    }
    // RK4, every stage aligned with the previous step's direction.
    const Eigen::Vector2d k1 = direction(p, d);
    const Eigen::Vector2d k2 = direction(p + 0.5 * h_ * k1, d);
    const Eigen::Vector2d k3 = direction(p + 0.5 * h_ * k2, d);
    const Eigen::Vector2d k4 = direction(p + h_ * k3, d);
    const Eigen::Vector2d delta = (h_ / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    const double len = delta.norm();
    if (k1.isZero(0.0) || !(len > 0.0)) {
      finish(EdgeEnd::kZeroField);
      break;
    }
    if (since_kept + 0.5 * h_ >= spacing_) {  // steps are a little short of h
      out.polyline.push_back(p);
      since_kept = 0.0;
    }
    d = delta / len;
    prev = p;
    p += delta;
    arc += len;
    since_kept += len;
  }
  for (std::size_t k = 1; k < out.polyline.size(); ++k)
    out.length += (out.polyline[k] - out.polyline[k - 1]).norm();
  return out;
}

}  // namespace ts
