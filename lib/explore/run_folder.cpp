#include "explore/run_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/parse.h"

namespace ts {

namespace {

namespace fs = std::filesystem;

std::string without_trailing_slashes(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// mkdtemp with the usual 0777 & ~umask permissions (mkdtemp makes 0700).
std::string make_temp(const std::string& tmpl, const std::string& target) {
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data()))
    throw Error(target, std::string("cannot create a folder beside it: ") +
                            std::strerror(errno));
  const mode_t mask = umask(0);
  umask(mask);
  chmod(buf.data(), 0777 & ~mask);
  return buf.data();
}

}  // namespace

RunFolder::RunFolder(std::string folder, bool force, std::string marker)
    : folder_(without_trailing_slashes(std::move(folder))) {
  if (folder_.empty()) throw Error("-o", "no output folder given");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(folder_, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st))
      throw Error(folder_, "exists and is not a folder");
    if (!fs::is_empty(folder_, ec)) {
      if (!force)
        throw Error(folder_,
                    "output folder exists and is not empty (use --force to "
                    "replace it)");
      if (!fs::exists(folder_ + "/" + marker, ec))
        throw Error(folder_, "exists and holds no " + marker +
                                 ": not a folder this tool wrote, so it is "
                                 "not replaced");
    }
  }
  const std::string parent = parent_path(folder_);
  if (!fs::is_directory(parent, ec))
    throw Error(folder_, "the parent " + parent +
                             (fs::exists(parent, ec) ? " is not a folder"
                                                     : " does not exist"));
  temp_ =
      make_temp(parent + "/." + base_name(folder_) + ".tmp.XXXXXX", folder_);
}

RunFolder::~RunFolder() {
  if (committed_ || temp_.empty()) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

void RunFolder::commit() {
  if (committed_) return;
  std::error_code ec;
  std::string old;
  if (fs::exists(fs::symlink_status(folder_, ec))) {
    // An empty folder is simply replaced; a non-empty one (checked in the
    // constructor) is moved aside so that the rename cannot fail halfway.
    if (fs::is_empty(folder_, ec)) {
      if (rmdir(folder_.c_str()) != 0)
        throw Error(folder_, std::string("cannot replace the empty folder: ") +
                                 std::strerror(errno));
    } else {
      old = make_temp(
          parent_path(folder_) + "/." + base_name(folder_) + ".old.XXXXXX",
          folder_);
      rmdir(old.c_str());
      if (std::rename(folder_.c_str(), old.c_str()) != 0)
        throw Error(folder_, std::string("cannot move the old folder aside: ") +
                                 std::strerror(errno));
    }
  }
  if (std::rename(temp_.c_str(), folder_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    if (!old.empty()) std::rename(old.c_str(), folder_.c_str());
    throw Error(folder_,
                "cannot rename the finished folder into place: " + why);
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace ts
