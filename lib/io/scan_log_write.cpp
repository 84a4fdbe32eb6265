#include "io/scan_log_write.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "io/camera_intrinsics.h"
#include "io/tum_trajectory.h"

namespace ts {

namespace {

namespace fs = std::filesystem;

std::string strip_slashes(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A fresh folder named after `tmpl` ("...XXXXXX") with the usual 0777 & ~umask
// permissions (mkdtemp makes it 0700).
std::string make_temp_folder(const std::string& tmpl,
                             const std::string& target) {
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data()))
    throw Error(target, std::string("cannot create a temporary folder: ") +
                            std::strerror(errno));
  const mode_t mask = umask(0);
  umask(mask);
  chmod(buf.data(), 0777 & ~mask);
  return buf.data();
}

// Throws unless `folder` is absent, an empty folder, or (with replace) a
// TUM RGB-D scan folder. Returns true when it exists and is not empty.
bool check_destination(const std::string& folder, bool replace) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(folder, ec);
  if (!fs::exists(st)) return false;
  if (!fs::is_directory(st)) throw Error(folder, "exists and is not a folder");
  if (fs::is_empty(folder, ec)) return false;
  if (!replace)
    throw Error(folder,
                "output folder exists and is not empty (use --force to "
                "replace a previous scan folder)");
  if (!fs::is_regular_file(folder + "/depth.txt", ec))
    throw Error(folder,
                "output folder is not empty and holds no depth.txt; refusing "
                "to replace a folder that is not a scan folder");
  return true;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw Error(path, "write failed (disk full?)");
}

}  // namespace

std::string tum_timestamp(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6f", seconds);
  return buf;
}

void check_scan_folder_destination(const std::string& folder_in, bool replace) {
  const std::string folder = strip_slashes(folder_in);
  if (folder.empty()) throw Error("", "empty output folder name");
  const std::string parent = parent_path(folder);
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw Error(folder, "the folder '" + parent + "' does not exist");
  check_destination(folder, replace);
}

TumRgbdWriter::TumRgbdWriter(std::string folder,
                             const CameraIntrinsics& intrinsics, bool replace,
                             std::vector<std::string> comment)
    : folder_(strip_slashes(std::move(folder))),
      intrinsics_(intrinsics),
      replace_(replace),
      comment_(std::move(comment)) {
  check_scan_folder_destination(folder_, replace_);
  const std::string parent = parent_path(folder_);
  temp_ = make_temp_folder(parent + "/." + base_name(folder_) + ".tmp.XXXXXX",
                           folder_);
  if (mkdir((temp_ + "/depth").c_str(), 0777) != 0) {
    const std::string why = std::strerror(errno);
    std::error_code ec;
    fs::remove_all(temp_, ec);
    throw Error(folder_, "cannot create the depth/ folder: " + why);
  }
}

TumRgbdWriter::~TumRgbdWriter() {
  if (!committed_ && !temp_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

void TumRgbdWriter::add(double time, const Pose3D& camera_to_world,
                        const DepthImage& depth) {
  if (committed_) throw Error(folder_, "frame added after commit");
  if (!std::isfinite(time))
    throw Error(folder_, "frame timestamp is not finite");
  if (!times_.empty() && !(time >= times_.back() + 1e-6))
    throw Error(folder_, "frame timestamps must increase by at least 1e-6 s (" +
                             tum_timestamp(times_.back()) + " then " +
                             tum_timestamp(time) + ")");
  if (depth.width != intrinsics_.width || depth.height != intrinsics_.height)
    throw Error(folder_, "frame of " + std::to_string(depth.width) + "x" +
                             std::to_string(depth.height) +
                             " pixels, the intrinsics say " +
                             std::to_string(intrinsics_.width) + "x" +
                             std::to_string(intrinsics_.height));
  const std::string path = temp_ + "/depth/" + tum_timestamp(time) + ".png";
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  write_depth_png(out, depth);
  out.close();
  if (!out) throw Error(path, "write failed (disk full?)");
  times_.push_back(time);
  poses_.push_back({time, camera_to_world});
}

void TumRgbdWriter::commit() {
  if (committed_) throw Error(folder_, "committed twice");
  std::ostringstream index;
  index << "# depth maps\n";
  for (const std::string& line : comment_) index << "# " << line << '\n';
  index << "# timestamp filename\n";
  for (double t : times_)
    index << tum_timestamp(t) << " depth/" << tum_timestamp(t) << ".png\n";
  write_text(temp_ + "/depth.txt", index.str());
  {
    std::ostringstream truth;
    std::vector<std::string> head = {
        "ground truth trajectory "
        "(camera-to-world)"};
    head.insert(head.end(), comment_.begin(), comment_.end());
    head.push_back("timestamp tx ty tz qx qy qz qw");
    write_tum(truth, poses_, head);
    write_text(temp_ + "/groundtruth.txt", truth.str());
  }
  {
    std::ostringstream json;
    write_intrinsics(json, intrinsics_);
    write_text(temp_ + "/intrinsics.json", json.str());
  }

  // Into place: an absent or empty destination is replaced by rename(2)
  // directly; a previous scan folder (replace) is first moved aside, then
  // removed once the new one is in place.
  const bool occupied = check_destination(folder_, replace_);
  std::string aside;
  if (occupied) {
    aside = make_temp_folder(
        parent_path(folder_) + "/." + base_name(folder_) + ".old.XXXXXX",
        folder_);
    if (std::rename(folder_.c_str(), aside.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      std::error_code ec;
      fs::remove(aside, ec);
      throw Error(folder_, "cannot move the previous folder aside: " + why);
    }
  }
  if (std::rename(temp_.c_str(), folder_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    if (!aside.empty()) std::rename(aside.c_str(), folder_.c_str());
    throw Error(folder_,
                "cannot rename the finished folder into place: " + why);
  }
  committed_ = true;
  if (!aside.empty()) {
    std::error_code ec;
    fs::remove_all(aside, ec);
  }
}

}  // namespace ts
