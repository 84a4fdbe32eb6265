// The topology layer of the render tool (declared in map/render_map.h):
// separatrices as polylines, wedges as filled circles, trisectors as filled
// triangles, drawn with OpenCV (anti-aliased, deterministic) over the
// picture below.

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "map/render_map.h"

namespace ts {
namespace {

cv::Scalar bgr(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

// Fixed-point pixel coordinates (4 fractional bits, OpenCV's `shift`).
constexpr int kShift = 4;
cv::Point fixed(const Canvas& canvas, const Eigen::Vector2d& p) {
  const Eigen::Vector2d px = canvas.world_to_pixel(p);
  return {static_cast<int>(std::lround(px.x() * (1 << kShift))),
          static_cast<int>(std::lround(px.y() * (1 << kShift)))};
}

// A polyline, solid or dashed (dash and gap `dash` pixels, along the arc).
void draw_polyline(cv::Mat& img, const Canvas& canvas,
                   const std::vector<Eigen::Vector2d>& line, const Rgb& colour,
                   int thickness, double dash) {
  if (line.size() < 2) return;
  if (dash <= 0.0) {
    for (std::size_t k = 1; k < line.size(); ++k)
      cv::line(img, fixed(canvas, line[k - 1]), fixed(canvas, line[k]),
               bgr(colour), thickness, cv::LINE_AA, kShift);
    return;
  }
  // Dashes [2 m dash, (2 m + 1) dash) of arc length (pixels) along the
  // whole polyline, so the pattern runs on across its vertices.
  std::vector<Eigen::Vector2d> px;
  std::vector<double> arc{0.0};
  for (const Eigen::Vector2d& p : line) {
    px.push_back(canvas.world_to_pixel(p));
    if (px.size() > 1)
      arc.push_back(arc.back() + (px.back() - px[px.size() - 2]).norm());
  }
  const double total = arc.back();
  auto at = [&](double a, std::size_t& seg) {  // point at arc length a
    while (seg + 2 < arc.size() && arc[seg + 1] < a) ++seg;
    const double len = arc[seg + 1] - arc[seg];
    const double t =
        len > 0.0 ? std::clamp((a - arc[seg]) / len, 0.0, 1.0) : 0.0;
    return Eigen::Vector2d(px[seg] + t * (px[seg + 1] - px[seg]));
  };
  auto to_fixed = [](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x() * (1 << kShift))),
                     static_cast<int>(std::lround(p.y() * (1 << kShift))));
  };
  std::size_t seg = 0;
  for (long m = 0; 2.0 * m * dash < total; ++m) {
    const double a0 = 2.0 * m * dash, a1 = std::min(total, a0 + dash);
    std::vector<cv::Point> dash_line{to_fixed(at(a0, seg))};
    std::size_t inner = seg;
    while (inner + 1 < arc.size() && arc[inner + 1] < a1)
      dash_line.push_back(to_fixed(px[++inner]));
    std::size_t seg1 = seg;
    dash_line.push_back(to_fixed(at(a1, seg1)));
    for (std::size_t k = 1; k < dash_line.size(); ++k)
      cv::line(img, dash_line[k - 1], dash_line[k], bgr(colour), thickness,
               cv::LINE_AA, kShift);
  }
}

}  // namespace

void draw_topology(Canvas& canvas, const TopologyGraph& graph) {
  const RgbImage& image = canvas.image();
  cv::Mat img(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(c.b, c.g, c.r);
    }
  // Sizes grow with the picture: a 512-pixel picture gets 2-pixel lines.
  const int side = std::max(image.width, image.height);
  const int thickness = std::max(1, side / 300);
  const double marker = std::max(4.0, side / 110.0);  // pixels
  const double dash = 3.0 * marker / 2.0;

  for (const MedialAxisPoint& m : graph.medial_axis) {
    const Eigen::Vector2d px = canvas.world_to_pixel(m.position);
    const int x = static_cast<int>(std::floor(px.x()));
    const int y = static_cast<int>(std::floor(px.y()));
    if (x >= 0 && y >= 0 && x < image.width && y < image.height)
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(
          kMedialAxisColour.b, kMedialAxisColour.g, kMedialAxisColour.r);
  }
  for (const TopoEdge& e : graph.edges) {
    if (e.end == EdgeEnd::kRepaired)
      draw_polyline(img, canvas, e.polyline, kRepairedEdgeColour, thickness,
                    dash);
    else if (e.open())
      draw_polyline(img, canvas, e.polyline, kOpenEdgeColour, thickness, dash);
    else
      draw_polyline(img, canvas, e.polyline, kSeparatrixColour, thickness, 0.0);
  }
  for (const DegeneratePoint& p : graph.points) {
    const Eigen::Vector2d c = canvas.world_to_pixel(p.position);
    if (p.type == DegenerateType::kTrisector) {
      // An upward triangle around the point.
      std::vector<cv::Point> tri;
      for (int k = 0; k < 3; ++k) {
        const double a = M_PI / 2.0 + k * 2.0 * M_PI / 3.0;
        const double r = 1.25 * marker;
        tri.emplace_back(static_cast<int>(std::lround(
                             (c.x() + r * std::cos(a)) * (1 << kShift))),
                         static_cast<int>(std::lround(
                             (c.y() - r * std::sin(a)) * (1 << kShift))));
      }
      cv::fillConvexPoly(img, tri, bgr(kTrisectorColour), cv::LINE_AA, kShift);
      cv::polylines(img, tri, true, cv::Scalar(0, 0, 0), 1, cv::LINE_AA,
                    kShift);
    } else if (p.type == DegenerateType::kSaddle) {
      const int r = static_cast<int>(std::lround(marker * (1 << kShift)));
      const cv::Point centre = fixed(canvas, p.position);
      const cv::Rect box(centre.x - r, centre.y - r, 2 * r, 2 * r);
      cv::rectangle(img, box, bgr(kSaddleColour), cv::FILLED, cv::LINE_AA,
                    kShift);
      cv::rectangle(img, box, cv::Scalar(0, 0, 0), 1, cv::LINE_AA, kShift);
    } else {
      const Rgb& fill = p.type == DegenerateType::kWedge    ? kWedgeColour
                        : p.type == DegenerateType::kSource ? kSourceColour
                        : p.type == DegenerateType::kSink   ? kSinkColour
                                                          : kHigherOrderColour;
      const cv::Point centre = fixed(canvas, p.position);
      const int r = static_cast<int>(std::lround(marker * (1 << kShift)));
      cv::circle(img, centre, r, bgr(fill), cv::FILLED, cv::LINE_AA, kShift);
      cv::circle(img, centre, r, cv::Scalar(0, 0, 0), 1, cv::LINE_AA, kShift);
    }
  }
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
      canvas.set_pixel(x, y, Rgb{v[2], v[1], v[0]});
    }
}

}  // namespace ts
