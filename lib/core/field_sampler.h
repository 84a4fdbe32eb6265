#pragma once
// Continuous evaluation T(p, t) of a time-varying tensor field, for the inner
// loops of path advection and topology extraction (§4.2: "bilinear in space,
// linear in time").
//
// Space: bilinear interpolation between the four nearest cell CENTRES (the
// samples of a .tfield sit at origin + (i + 0.5, j + 0.5) * resolution).
// A point outside the rectangle spanned by the outermost cell centres is
// first clamped onto it, so the field is continued constantly along the
// normal of the border (the outer half cell and everything beyond takes the
// border values). A grid of one cell along an axis is constant along it.
// Time: linear interpolation between the two frames whose times bracket t;
// t before the first / after the last frame time takes the first / last
// frame. Between two frames with equal times the later one wins. A NaN
// coordinate or time is treated like -infinity (first cell / first frame).
//
// Cost: a binary search over the frame times, then 16 float loads and a few
// multiply-adds; no allocation, no virtual call. The sampler keeps a pointer
// to the field, which must outlive it and must not change size.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "core/tensor_field.h"

namespace ts {

class FieldSampler {
 public:
  // Validates `field` (TensorField::validate, error naming `source`).
  explicit FieldSampler(const TensorField& field,
                        const std::string& source = "");

  // (t11, t12) at world point p (metres, floor frame) and time t (seconds).
  Eigen::Vector2d tensor(const Eigen::Vector2d& p, double t) const {
    std::size_t k0, k1;
    double wt;
    bracket(t, k0, k1, wt);
    Corners c;
    corners(p, c);
    const Eigen::Vector2d v0 = blend(field_->frames[k0], c);
    if (k1 == k0 || wt == 0.0) return v0;
    const Eigen::Vector2d v1 = blend(field_->frames[k1], c);
    return v0 + wt * (v1 - v0);
  }

  // (t11, t12) of frame `frame` (index, not time) at world point p.
  Eigen::Vector2d tensor_in_frame(const Eigen::Vector2d& p,
                                  std::size_t frame) const {
    Corners c;
    corners(p, c);
    return blend(field_->frames[frame], c);
  }

  // Unit major eigenvector (cos theta, sin theta) of T(p, t), theta =
  // atan2(t12, t11) / 2 taken in (-pi/2, pi/2] (a line field has no sign;
  // this picks the representative with x > 0, or (0, 1)). The zero vector
  // where T(p, t) = 0 exactly (a degenerate point: no direction).
  Eigen::Vector2d major_direction(const Eigen::Vector2d& p, double t) const {
    return major_eigenvector(tensor(p, t));
  }

  // The direction rule above for one tensor (t11, t12). Uses the eigenvector
  // (t11 + mu, t12) or (|t12|, +-(mu - t11)), whichever has no cancellation,
  // instead of a half-angle atan2.
  static Eigen::Vector2d major_eigenvector(const Eigen::Vector2d& t) {
    const double mu = std::sqrt(t.x() * t.x() + t.y() * t.y());
    if (mu == 0.0) return Eigen::Vector2d::Zero();
    Eigen::Vector2d v;
    if (t.x() >= 0.0)
      v = Eigen::Vector2d(t.x() + mu, t.y());
    else
      v = Eigen::Vector2d(std::abs(t.y()),
                          t.y() < 0.0 ? t.x() - mu : mu - t.x());
    return v / v.norm();
  }

  double start_time() const { return field_->times.front(); }
  double end_time() const { return field_->times.back(); }
  const TensorField& field() const { return *field_; }

 private:
  // The four cell indices and bilinear weights of a point.
  struct Corners {
    std::size_t i00, i10, i01, i11;
    double fx, fy;
  };

  void corners(const Eigen::Vector2d& p, Corners& c) const {
    // Continuous index of the cell centres: centre (i, j) at (i, j), clamped
    // to [0, width - 1] x [0, height - 1] (written so that NaN maps to 0).
    const double gx =
        std::min(max_x_, std::max(0.0, (p.x() - ox_) * inv_res_ - 0.5));
    const double gy =
        std::min(max_y_, std::max(0.0, (p.y() - oy_) * inv_res_ - 0.5));
    // The lower corner; at the far border the last interval with weight 1.
    const int i0 = std::min(static_cast<int>(gx), last_i_);
    const int j0 = std::min(static_cast<int>(gy), last_j_);
    c.fx = gx - i0;
    c.fy = gy - j0;
    const std::size_t row0 = static_cast<std::size_t>(j0) * width_;
    const std::size_t row1 = row0 + step_y_;
    c.i00 = row0 + static_cast<std::size_t>(i0);
    c.i10 = c.i00 + step_x_;
    c.i01 = row1 + static_cast<std::size_t>(i0);
    c.i11 = c.i01 + step_x_;
  }

  static Eigen::Vector2d blend(const TensorFrame& f, const Corners& c) {
    const double w00 = (1.0 - c.fx) * (1.0 - c.fy), w10 = c.fx * (1.0 - c.fy);
    const double w01 = (1.0 - c.fx) * c.fy, w11 = c.fx * c.fy;
    return {w00 * f.t11[c.i00] + w10 * f.t11[c.i10] + w01 * f.t11[c.i01] +
                w11 * f.t11[c.i11],
            w00 * f.t12[c.i00] + w10 * f.t12[c.i10] + w01 * f.t12[c.i01] +
                w11 * f.t12[c.i11]};
  }

  // Frames k0 <= k1 and the weight of k1 for time t.
  void bracket(double t, std::size_t& k0, std::size_t& k1, double& w) const {
    const std::vector<double>& times = field_->times;
    if (!(t > times.front())) {  // also NaN: the first frame
      k0 = k1 = 0;
      w = 0.0;
      return;
    }
    if (t >= times.back()) {
      k0 = k1 = times.size() - 1;
      w = 0.0;
      return;
    }
    // times[k0] <= t < times[k1], so the interval has positive length.
    k1 = static_cast<std::size_t>(
        std::upper_bound(times.begin(), times.end(), t) - times.begin());
    k0 = k1 - 1;
    w = (t - times[k0]) / (times[k1] - times[k0]);
  }

  const TensorField* field_;
  double ox_, oy_, inv_res_;
  double max_x_, max_y_;  // width - 1, height - 1 (centre index range)
  int last_i_, last_j_;   // largest lower-corner index
  std::size_t width_;
  std::size_t step_x_, step_y_;  // 1 / width, or 0 on a one-cell axis
};

}  // namespace ts
