#include "io/scan_log.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/camera_intrinsics.h"
#include "io/depth_image.h"
#include "io/open_input.h"
#include "io/point_cloud.h"
#include "io/tum_trajectory.h"

namespace ts {

namespace {

namespace fs = std::filesystem;

bool is_file(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}
bool is_folder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

struct IndexLine {
  double time = 0.0;
  std::string file;  // relative to the folder, as written
};

// depth.txt / clouds.txt: "timestamp file" per line, '#' comments.
std::vector<IndexLine> read_index(const std::string& path) {
  std::ifstream in = open_input(path);
  std::vector<IndexLine> lines;
  for_each_record(
      in, path, 2, "timestamp file",
      [&](const std::vector<std::string>& tok, const std::string& where) {
        lines.push_back(
            {parse_double(tok[0], path, where + " timestamp"), tok[1]});
      });
  return lines;
}

// The association of TUM's associate.py: every pair of a frame and a pose
// whose timestamps differ by less than `tolerance` is a candidate; candidates
// are taken in order of increasing difference, each frame and each pose at
// most once. Returns, per frame, the index of its pose or -1.
std::vector<long> associate(const std::vector<double>& frames,
                            const std::vector<double>& poses,
                            double tolerance) {
  std::vector<std::size_t> order(poses.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
      order.begin(), order.end(),
      [&](std::size_t a, std::size_t b) { return poses[a] < poses[b]; });
  std::vector<double> sorted(poses.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = poses[order[k]];

  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    auto it =
        std::lower_bound(sorted.begin(), sorted.end(), frames[f] - tolerance);
    for (; it != sorted.end() && *it < frames[f] + tolerance; ++it) {
      const double d = std::abs(*it - frames[f]);
      if (d < tolerance)
        candidates.emplace_back(
            d, f, order[static_cast<std::size_t>(it - sorted.begin())]);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<long> match(frames.size(), -1);
  std::vector<bool> pose_used(poses.size(), false);
  for (const auto& [d, f, p] : candidates) {
    if (match[f] >= 0 || pose_used[p]) continue;
    match[f] = static_cast<long>(p);
    pose_used[p] = true;
  }
  return match;
}

// A frame before pairing: its time (seconds) and file.
struct NamedFrame {
  double time = 0.0;
  std::string file;
};

// `frames` associated with the TUM trajectory <folder>/groundtruth.txt.
std::vector<ScanEntry> with_groundtruth(const std::string& folder,
                                        const std::vector<NamedFrame>& frames,
                                        double tolerance) {
  const std::vector<StampedPose> truth = read_tum(folder + "/groundtruth.txt");
  std::vector<double> frame_times, pose_times;
  for (const NamedFrame& f : frames) frame_times.push_back(f.time);
  for (const StampedPose& p : truth) pose_times.push_back(p.time);
  const std::vector<long> match = associate(frame_times, pose_times, tolerance);
  std::vector<ScanEntry> entries;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    ScanEntry e;
    e.time = frames[k].time;
    e.file = frames[k].file;
    if (match[k] >= 0) {
      e.has_pose = true;
      e.camera_to_world = truth[static_cast<std::size_t>(match[k])].pose;
    } else {
      e.skip_reason = "no pose in groundtruth.txt within " +
                      format_double(tolerance) + " s";
    }
    entries.push_back(e);
  }
  return entries;
}

// Entries of an index file associated with groundtruth.txt.
std::vector<ScanEntry> associated_entries(const std::string& folder,
                                          const std::string& index_name,
                                          double tolerance) {
  std::vector<NamedFrame> frames;
  for (const IndexLine& l : read_index(folder + "/" + index_name))
    frames.push_back(
        {l.time, resolve_beside(folder + "/" + index_name, l.file)});
  return with_groundtruth(folder, frames, tolerance);
}

// The depth images of `folder`/depth named <number>.<ext> (ext one of
// .png, .pgm, .tif, .tiff), sorted by number. `numbered` tells whether
// every name is a whole number >= 0 (frame numbers) rather than a decimal
// timestamp. Other files are ignored with a warning; two files with the same
// number are an error (which one is meant cannot be told).
std::vector<NamedFrame> named_frames(const std::string& folder,
                                     bool& numbered) {
  const std::string dir = folder + "/depth";
  std::vector<NamedFrame> frames;
  std::vector<std::string> stems;
  numbered = true;
  std::vector<fs::path> items;
  for (const auto& item : fs::directory_iterator(dir))
    items.push_back(item.path());
  std::sort(items.begin(), items.end());  // deterministic warnings
  for (const fs::path& item : items) {
    const std::string name = item.filename().string();
    const std::string ext = item.extension().string();
    const std::string stem = name.substr(0, name.size() - ext.size());
    DepthFormat format;
    // A whole number ("42", "000042") or a decimal timestamp
    // ("1305031102.175304"): digits with at most one point.
    const bool digits_only =
        !stem.empty() &&
        std::all_of(stem.begin(), stem.end(),
                    [](unsigned char c) { return std::isdigit(c); });
    const bool number =
        !stem.empty() && std::isdigit(static_cast<unsigned char>(stem[0])) &&
        std::count(stem.begin(), stem.end(), '.') <= 1 &&
        std::all_of(stem.begin(), stem.end(), [](unsigned char c) {
          return std::isdigit(c) || c == '.';
        });
    const double t = number ? std::strtod(stem.c_str(), nullptr) : 0.0;
    if (!depth_format_for_path(name, format) || !number) {
      log_warning(dir + "/" + name +
                  ": not a depth frame named <number>.png|pgm|tif|tiff, "
                  "ignored");
      continue;
    }
    numbered = numbered && digits_only;
    frames.push_back({t, dir + "/" + name});
  }
  std::stable_sort(
      frames.begin(), frames.end(),
      [](const NamedFrame& a, const NamedFrame& b) { return a.time < b.time; });
  for (std::size_t k = 1; k < frames.size(); ++k)
    if (frames[k].time == frames[k - 1].time)
      throw Error(frames[k].file, "has the same frame number as " +
                                      frames[k - 1].file +
                                      "; keep one file per frame");
  return frames;
}

// Layout 2: depth/<number>.<ext> and pose.txt, one "tx ty tz qx qy qz qw"
// line per frame. The pose list must match a frame list: either one pose
// per frame in the order of the names (numbers or timestamps), or, for
// numbered frames 1..max, one pose per number (line n for frame n, so a
// removed frame leaves its line unused). Any other count is an error: the
// pairing would be a guess.
std::vector<ScanEntry> simple_entries(const std::string& folder) {
  const std::string pose_path = folder + "/pose.txt";
  std::vector<Pose3D> poses;
  {
    std::ifstream in = open_input(pose_path);
    for_each_record(
        in, pose_path, 7, "tx ty tz qx qy qz qw",
        [&](const std::vector<std::string>& tok, const std::string& where) {
          std::array<double, 7> v;
          for (int k = 0; k < 7; ++k)
            v[k] = parse_double(tok[k], pose_path, where);
          poses.push_back(pose_from_tum_values(v, pose_path, where));
        });
  }
  bool numbered = true;
  const std::vector<NamedFrame> frames = named_frames(folder, numbered);
  if (frames.empty())
    throw Error(folder + "/depth",
                "holds no depth frame named <number>.png, .pgm, .tif or "
                ".tiff");
  const double last = frames.back().time;
  const bool by_number = numbered && frames.front().time >= 1.0 &&
                         poses.size() != frames.size() &&
                         static_cast<double>(poses.size()) == last;
  if (poses.size() != frames.size() && !by_number) {
    std::ostringstream why;
    why << "holds " << poses.size() << " poses, but depth/ holds "
        << frames.size() << " frames";
    if (numbered)
      why << " numbered " << format_double(frames.front().time) << " to "
          << format_double(last);
    why << ": the pose list matches no frame list (expected one pose per "
           "frame"
        << (numbered ? ", or one per number 1.." + format_double(last) : "")
        << ")";
    throw Error(pose_path, why.str());
  }
  std::vector<ScanEntry> entries;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    ScanEntry e;
    e.time = frames[k].time;
    e.file = frames[k].file;
    e.has_pose = true;
    e.camera_to_world =
        poses[by_number ? static_cast<std::size_t>(frames[k].time) - 1 : k];
    entries.push_back(e);
  }
  return entries;
}

// Layout 4: depth/<timestamp>.<ext> and groundtruth.txt without depth.txt:
// the frame times come from the names and are associated with the
// groundtruth poses as in layout 1.
std::vector<ScanEntry> stamped_entries(const std::string& folder,
                                       double tolerance) {
  bool numbered = true;
  const std::vector<NamedFrame> frames = named_frames(folder, numbered);
  if (frames.empty())
    throw Error(folder + "/depth",
                "holds no depth frame named <timestamp>.png, .pgm, .tif or "
                ".tiff (and there is no depth.txt)");
  return with_groundtruth(folder, frames, tolerance);
}

}  // namespace

ScanLog ScanLog::open(const std::string& folder_in,
                      const ScanLogOptions& options) {
  std::string folder = folder_in;
  while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
  if (!is_folder(folder)) {
    std::error_code ec;
    throw Error(folder, fs::exists(folder, ec)
                            ? "is not a folder (expected a scan folder)"
                            : "scan folder does not exist");
  }
  if (!(options.association_tolerance >= 0.0))
    throw Error(folder, "the association tolerance must be >= 0 seconds");
  const bool depth_txt = is_file(folder + "/depth.txt");
  const bool clouds_txt = is_file(folder + "/clouds.txt");
  const bool truth = is_file(folder + "/groundtruth.txt");
  const bool depth_dir = is_folder(folder + "/depth");
  const bool simple = is_file(folder + "/pose.txt") && depth_dir;

  ScanLog log;
  log.folder_ = folder;
  if (depth_txt && clouds_txt)
    throw Error(folder,
                "holds both depth.txt and clouds.txt; keep one layout "
                "per folder");
  if (depth_txt && truth) {
    log.layout_ = ScanLayout::kTumRgbd;
  } else if (clouds_txt && truth) {
    log.layout_ = ScanLayout::kPointClouds;
  } else if (simple) {
    log.layout_ = ScanLayout::kSimple;
  } else if (depth_dir && truth && !depth_txt) {
    log.layout_ = ScanLayout::kStampedFiles;
  } else {
    throw Error(folder,
                "matches no scan layout: expected depth.txt + "
                "groundtruth.txt + depth/ (TUM RGB-D), depth/ + pose.txt, "
                "depth/<timestamp> files + groundtruth.txt, or clouds.txt + "
                "groundtruth.txt");
  }

  const std::string json = folder + "/intrinsics.json";
  if (options.intrinsics)
    log.intrinsics_ = options.intrinsics;
  else if (is_file(json))
    log.intrinsics_ = read_intrinsics(json);
  if (log.layout_ != ScanLayout::kPointClouds && !log.intrinsics_)
    throw Error(folder,
                "no camera intrinsics for the depth images: the "
                "folder has no intrinsics.json and none were given");

  switch (log.layout_) {
    case ScanLayout::kTumRgbd:
      log.entries_ = associated_entries(folder, "depth.txt",
                                        options.association_tolerance);
      break;
    case ScanLayout::kPointClouds:
      log.entries_ = associated_entries(folder, "clouds.txt",
                                        options.association_tolerance);
      break;
    case ScanLayout::kSimple:
      log.entries_ = simple_entries(folder);
      break;
    case ScanLayout::kStampedFiles:
      log.entries_ = stamped_entries(folder, options.association_tolerance);
      break;
  }
  std::stable_sort(
      log.entries_.begin(), log.entries_.end(),
      [](const ScanEntry& a, const ScanEntry& b) { return a.time < b.time; });
  return log;
}

const CameraIntrinsics& ScanLog::intrinsics() const {
  if (!intrinsics_)
    throw Error(folder_,
                "no camera intrinsics (no intrinsics.json and none "
                "were given)");
  return *intrinsics_;
}

std::vector<Eigen::Vector3f> ScanLog::load_points(std::size_t index,
                                                  int stride) const {
  if (index >= entries_.size())
    throw Error(folder_, "frame index " + std::to_string(index) +
                             " out of range (" +
                             std::to_string(entries_.size()) + " frames)");
  if (stride < 1) throw Error(folder_, "the pixel stride must be >= 1");
  const ScanEntry& entry = entries_[index];
  std::vector<Eigen::Vector3f> points;
  if (layout_ == ScanLayout::kPointClouds) {
    const PointList cloud = read_point_cloud(entry.file);
    for (std::size_t k = 0; k < cloud.size();
         k += static_cast<std::size_t>(stride))
      points.push_back(cloud[k]);
    return points;
  }
  return depth_points(read_depth_image(entry.file), intrinsics(), stride,
                      entry.file);
}

std::vector<Eigen::Vector3f> depth_points(const DepthImage& image,
                                          const CameraIntrinsics& cam,
                                          int stride,
                                          const std::string& source) {
  if (stride < 1) throw Error(source, "the pixel stride must be >= 1");
  if (image.width != cam.width || image.height != cam.height)
    throw Error(source, "is " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) +
                            " pixels, the camera intrinsics say " +
                            std::to_string(cam.width) + "x" +
                            std::to_string(cam.height));
  std::vector<Eigen::Vector3f> points;
  if (image.pixels() != static_cast<std::size_t>(image.width) *
                            static_cast<std::size_t>(image.height))
    throw Error(source, "depth image of " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + " pixels holds " +
                            std::to_string(image.pixels()) + " values");
  points.reserve(image.pixels() / (static_cast<std::size_t>(stride) *
                                   static_cast<std::size_t>(stride)));
  for (int v = 0; v < image.height; v += stride) {
    const std::size_t row = static_cast<std::size_t>(v) * image.width;
    for (int u = 0; u < image.width; u += stride) {
      // metres; 0 = no measurement (raw 0, or a float 0 / NaN / inf)
      const double z = image.depth_m(row + u, cam.depth_scale);
      if (z == 0.0 || z < cam.min_range) continue;
      points.push_back(cam.backproject(u, v, z).cast<float>());
    }
  }
  return points;
}

}  // namespace ts
