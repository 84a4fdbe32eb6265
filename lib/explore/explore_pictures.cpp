#include "explore/explore_pictures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "map/render_map.h"

namespace ts {

namespace {

// Canvas pixels -> an OpenCV image (RGB byte order kept) and back.
cv::Mat to_mat(const RgbImage& image) {
  cv::Mat m(image.height, image.width, CV_8UC3);
  std::copy(image.rgb.begin(), image.rgb.end(), m.data);
  return m;
}

RgbImage from_mat(const cv::Mat& m) {
  RgbImage image;
  image.width = m.cols;
  image.height = m.rows;
  image.rgb.assign(m.data, m.data + m.total() * 3);
  return image;
}

// Gain in [0, 1] -> blue (none left) ... red (much to gain), RGB order.
cv::Scalar gain_colour(double gain) {
  const double g = std::clamp(gain, 0.0, 1.0);
  return cv::Scalar(255 * g, 60 + 80 * (1 - std::abs(2 * g - 1)),
                    255 * (1 - g));
}

cv::Point pixel(const Canvas& canvas, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = canvas.world_to_pixel(p);
  return cv::Point(static_cast<int>(std::floor(q.x())),
                   static_cast<int>(std::floor(q.y())));
}

}  // namespace

std::vector<std::uint8_t> summary_picture(
    const FloorMap& map, const TensorField& field, const TopologyGraph& graph,
    const std::vector<StampedPose>& path, const std::vector<MotionMode>& modes) {
  Canvas canvas(field.grid, auto_scale(field.grid), kUnknownColour);
  draw_floor_map_resampled(canvas, map);
  draw_tensor_field(canvas, field, field.frame_count() - 1);
  draw_topology(canvas, graph);
  cv::Mat m = to_mat(canvas.image());
  const int width = std::max(2, m.cols / 300);
  // Edges with gains drawn again in their gain colour, over the plain ones.
  for (const TopoEdge& e : graph.edges) {
    if (e.mean_gain < 0.0 || e.polyline.size() < 2) continue;
    std::vector<cv::Point> line;
    for (const Eigen::Vector2d& p : e.polyline)
      line.push_back(pixel(canvas, p));
    cv::polylines(m, line, false, gain_colour(e.mean_gain), width, cv::LINE_AA);
  }
  if (!path.empty()) {
    // The path coloured by the motion mode of each segment (its end pose's
    // mode), with a legend of the modes (RGB, as the canvas).
    const auto colour = [](MotionMode mode) {
      switch (mode) {
        case MotionMode::kField: return cv::Scalar(0, 120, 40);
        case MotionMode::kRouted: return cv::Scalar(0, 90, 230);
        case MotionMode::kSkeleton: return cv::Scalar(190, 0, 190);
        case MotionMode::kGeodesic: return cv::Scalar(255, 140, 0);
        case MotionMode::kFrontier: return cv::Scalar(220, 0, 0);
        case MotionMode::kWait: return cv::Scalar(90, 90, 90);
      }
      return cv::Scalar(0, 0, 0);
    };
    std::vector<cv::Point> line;
    for (const StampedPose& p : path)
      line.push_back(pixel(canvas, p.pose.translation.head<2>()));
    for (std::size_t k = 1; k < line.size(); ++k) {
      const MotionMode mode =
          k < modes.size() ? modes[k] : MotionMode::kField;
      cv::line(m, line[k - 1], line[k], colour(mode), width, cv::LINE_AA);
    }
    cv::circle(m, line.front(), 3 * width, cv::Scalar(0, 120, 40), cv::FILLED);
    cv::circle(m, line.back(), 3 * width, cv::Scalar(200, 0, 0), cv::FILLED);
    if (!modes.empty()) {
      int y = 8 * width;
      for (MotionMode mode : {MotionMode::kField, MotionMode::kRouted,
                              MotionMode::kSkeleton, MotionMode::kGeodesic,
                              MotionMode::kFrontier}) {
        cv::line(m, cv::Point(6 * width, y), cv::Point(16 * width, y),
                 colour(mode), width, cv::LINE_AA);
        cv::putText(m, to_string(mode), cv::Point(18 * width, y + 2 * width),
                    cv::FONT_HERSHEY_SIMPLEX, 0.2 * width, colour(mode),
                    std::max(1, width / 2), cv::LINE_AA);
        y += 7 * width;
      }
    }
  }
  return encode_png(from_mat(m));
}

std::vector<std::uint8_t> coverage_picture(
    const std::vector<TimelineRow>& rows) {
  const int w = 800, h = 420, left = 70, right = 70, top = 30, bottom = 50;
  cv::Mat m(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar axis(0, 0, 0), cov_colour(20, 110, 220),
      ent_colour(220, 80, 20);
  const int pw = w - left - right, ph = h - top - bottom;
  cv::rectangle(m, cv::Point(left, top), cv::Point(left + pw, top + ph), axis);
  double t_max = 1.0;
  for (const TimelineRow& r : rows) t_max = std::max(t_max, r.time_s);
  const double e0 = rows.empty() ? 0.0 : rows.front().entropy_bits;
  const auto to_px = [&](double t, double v) {
    return cv::Point(left + static_cast<int>(std::lround(pw * t / t_max)),
                     top + static_cast<int>(std::lround(
                               ph * (1.0 - std::clamp(v, 0.0, 1.0)))));
  };
  for (int k = 0; k <= 4; ++k) {  // value grid lines every 0.25
    const int y = top + ph * k / 4;
    cv::line(m, cv::Point(left, y), cv::Point(left + pw, y),
             cv::Scalar(225, 225, 225));
    char label[16];
    std::snprintf(label, sizeof label, "%.2f", 1.0 - 0.25 * k);
    cv::putText(m, label, cv::Point(left - 50, y + 5), cv::FONT_HERSHEY_SIMPLEX,
                0.45, cov_colour, 1, cv::LINE_AA);
    cv::putText(m, label, cv::Point(left + pw + 8, y + 5),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, ent_colour, 1, cv::LINE_AA);
  }
  char label[64];
  std::snprintf(label, sizeof label, "simulated time (s), 0 .. %.0f", t_max);
  cv::putText(m, label, cv::Point(left + pw / 2 - 110, h - 15),
              cv::FONT_HERSHEY_SIMPLEX, 0.5, axis, 1, cv::LINE_AA);
  cv::putText(m, "coverage", cv::Point(left + 10, top - 10),
              cv::FONT_HERSHEY_SIMPLEX, 0.55, cov_colour, 1, cv::LINE_AA);
  cv::putText(m, "entropy / initial entropy",
              cv::Point(left + pw - 230, top - 10), cv::FONT_HERSHEY_SIMPLEX,
              0.55, ent_colour, 1, cv::LINE_AA);
  std::vector<cv::Point> cov, ent;
  for (const TimelineRow& r : rows) {
    if (r.coverage >= 0.0) cov.push_back(to_px(r.time_s, r.coverage));
    if (e0 > 0.0) ent.push_back(to_px(r.time_s, r.entropy_bits / e0));
  }
  if (cov.size() > 1) cv::polylines(m, cov, false, cov_colour, 2, cv::LINE_AA);
  if (ent.size() > 1) cv::polylines(m, ent, false, ent_colour, 2, cv::LINE_AA);
  return encode_png(from_mat(m));
}

}  // namespace ts
