#pragma once
// A time-varying symmetric traceless tensor field on the floor grid.
//
// Each frame stores, per cell, the anisotropic part of T (eq. 2 of the paper):
//   T = [t11 t12; t12 -t11],  t11 = mu cos 2theta,  t12 = mu sin 2theta,
// sampled at the cell centres of `grid`. The major eigenvector points along
// angle theta = atan2(t12, t11) / 2. Frame k holds the field at time times[k]
// (seconds of simulated robot time). A key frame is a field with one frame;
// an interpolated sequence T^t_0..T^t_K has K+1 frames.

#include <string>
#include <vector>

#include "core/grid2d.h"

namespace ts {

struct TensorFrame {
  std::vector<float> t11;  // row-major, grid.size() values
  std::vector<float> t12;  // row-major, grid.size() values
};

struct TensorField {
  GridGeometry grid;
  std::vector<double> times;        // one per frame, seconds
  std::vector<TensorFrame> frames;  // 1..N frames
  std::string provenance;           // tool and parameters that made it

  std::size_t frame_count() const { return frames.size(); }

  // Makes `count` frames of zeros on `geometry`, at times 0, 1, 2, ...
  static TensorField zeros(const GridGeometry& geometry, std::size_t count);

  // Throws ts::Error(source, ...) unless every frame has grid.size() values
  // per channel, times.size() == frames.size() >= 1, the grid is non-empty,
  // the resolution is positive and the times are finite and non-decreasing.
  void validate(const std::string& source) const;
};

}  // namespace ts
