#pragma once
// Separatrix tracing (topo-extract, §4.2, §6): from a degenerate point along
// one of its separatrix directions, an integral curve of the MAJOR
// eigenvector field of one frame, until it ends somewhere worth recording.
//
// Integration: classical RK4 in the floor frame with a fixed step h (metres)
// on the bilinear field of FieldSampler. A line field has no sign, so every
// stage's eigenvector is flipped to agree (positive dot product) with the
// direction of the previous step; the first step leaves the point straight
// along the separatrix angle (the field has no direction at the point).
//
// Ends, checked after every step, in this order:
//  - kObstacle: the point entered an occupied map cell;
//  - kUnknown: it entered an unknown map cell or left the map (an open
//    edge: it leads into unexplored space);
//  - kBorder: it left the field's grid;
//  - kDegeneratePoint: its last step (the segment, so no step jumps over a
//    point) came within the capture radius of another degenerate point, or
//    back within it of its own point after having been farther than twice
//    the radius from it; the polyline then ends exactly at that point;
//  - kLoop: it re-entered a field cell it had passed more than 4 cells of
//    arc earlier, heading the same way (within 45 degrees): a closed or
//    spiralling streamline;
//  - kZeroField: the field vanished (T = 0 exactly, no direction);
//  - kLengthLimit: the arc length reached the maximum.
// The polyline keeps about one step point every polyline_spacing cells of
// arc, and the first and last points; the length is measured along it.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/field_sampler.h"
#include "core/tensor_field.h"
#include "core/topology.h"
#include "topo/free_space.h"

namespace ts {

struct TraceOptions {
  // RK4 step h, in field cells: the key frames vary on the scale of sigma
  // (>= 5 cells at the defaults), and captures test whole steps.
  double step = 1.0;
  double capture_radius = 1.0;    // field cells
  double max_length = 0.0;        // metres; 0: 2 (width + height) cells
  double polyline_spacing = 1.0;  // field cells of arc between kept points

  // Throws ts::Error("--<option>", ...) unless 0 < step <= 2, 0 <
  // capture_radius <= 10, max_length >= 0, 0 < polyline_spacing <= 10.
  void validate() const;
};

struct SeparatrixTrace {
  std::vector<Eigen::Vector2d> polyline;  // metres, starting at the point
  double length = 0.0;                    // metres along the polyline
  EdgeEnd end = EdgeEnd::kLengthLimit;
  int to = -1;  // the captured point's id for kDegeneratePoint, else -1
};

class SeparatrixTracer {
 public:
  // Traces over frame `frame` of `field` (validated) among `points` (ids =
  // their indices) in `space`. All three must outlive the tracer. Throws
  // ts::Error("", ...) for a frame out of range or invalid options.
  SeparatrixTracer(const TensorField& field, std::size_t frame,
                   const std::vector<DegeneratePoint>& points,
                   const FreeSpace& space, const TraceOptions& options);

  // The separatrix leaving point `from` at angle `angle` (radians). Not
  // thread-safe: traces share the tracer's scratch grid of visited cells.
  SeparatrixTrace trace(int from, double angle) const;

 private:
  // The point within the capture radius of the step a -> b (nearest to the
  // segment; -1 if none), never `exclude`.
  int captured(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
               int exclude) const;

  FieldSampler sampler_;
  std::size_t frame_;
  const std::vector<DegeneratePoint>& points_;
  const FreeSpace& space_;
  TraceOptions options_;
  GridGeometry grid_;
  double h_ = 0.0, capture_ = 0.0, max_length_ = 0.0, spacing_ = 0.0;
  // Points bucketed in squares of side capture radius + step.
  int bucket_w_ = 0, bucket_h_ = 0;
  double bucket_size_ = 0.0;
  std::vector<std::vector<int>> buckets_;
  // Per field cell: the trace that last visited it, with the arc length
  // (metres) and direction of that visit (loop detection without clearing).
  struct Visit {
    int stamp = 0;
    float arc = 0.0f, dx = 0.0f, dy = 0.0f;
  };
  mutable std::vector<Visit> visits_;
  mutable int trace_count_ = 0;
};

}  // namespace ts
