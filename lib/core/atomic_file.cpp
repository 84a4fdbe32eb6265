#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/error.h"
#include "core/parse.h"

namespace ts {

struct AtomicFile::Impl {
  std::ofstream out;
};

namespace {
std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), impl_(std::make_unique<Impl>()) {
  if (path_.empty()) throw Error("", "empty output path");
  const std::string dir = parent_path(path_);
  struct stat st {};
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw Error(path_, "output folder '" + dir + "' does not exist");
  if (stat(path_.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw Error(path_, "output is a folder, not a file");
  std::string tmpl = dir + "/." + base_name(path_) + ".tmp.XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0)
    throw Error(path_, std::string("cannot create a file in '") + dir +
                           "': " + std::strerror(errno));
  // mkstemp makes the file 0600; give outputs the usual 0666 & ~umask.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  temp_ = buf.data();
  impl_->out.open(temp_, std::ios::binary | std::ios::trunc);
  if (!impl_->out) {
    std::remove(temp_.c_str());
    throw Error(path_, "cannot open a temporary output file");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    impl_->out.close();
    std::remove(temp_.c_str());
  }
}

std::ostream& AtomicFile::stream() { return impl_->out; }

void AtomicFile::commit() {
  impl_->out.flush();
  const bool ok = static_cast<bool>(impl_->out);
  impl_->out.close();
  if (!ok || impl_->out.fail()) {
    std::remove(temp_.c_str());
    committed_ = true;
    throw Error(path_, "write failed (disk full?)");
  }
  const int fd = open(temp_.c_str(), O_RDONLY);
  if (fd >= 0) {
    fsync(fd);
    close(fd);
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_.c_str());
    committed_ = true;
    throw Error(path_, "cannot rename the output into place: " + reason);
  }
  committed_ = true;
}

void write_atomic(const std::string& path,
                  const std::function<void(std::ostream&)>& write) {
  AtomicFile file(path);
  write(file.stream());
  file.commit();
}

std::string final_path(const std::string& path) {
  static const std::string kTmp = ".tmp.";
  constexpr std::size_t kSuffix = 6;  // the XXXXXX of mkstemp/mkdtemp
  std::string out;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    std::string part = path.substr(start, end - start);
    const std::size_t n = part.size();
    if (n > 1 + kTmp.size() + kSuffix && part[0] == '.' &&
        part.compare(n - kSuffix - kTmp.size(), kTmp.size(), kTmp) == 0)
      part = part.substr(1, n - 1 - kTmp.size() - kSuffix);
    out += part;
    if (end == path.size()) break;
    out += '/';
    start = end + 1;
  }
  return out;
}

void check_not_input(const std::string& output,
                     const std::initializer_list<std::string>& inputs) {
  struct stat so {};
  if (stat(output.c_str(), &so) != 0) return;  // output does not exist yet
  for (const std::string& in : inputs) {
    struct stat si {};
    if (!in.empty() && stat(in.c_str(), &si) == 0 && si.st_dev == so.st_dev &&
        si.st_ino == so.st_ino)
      throw Error(output, "output would overwrite the input '" + in + "'");
  }
}

}  // namespace ts
