#pragma once
// Opening an input file for the path overloads of the readers in lib/io, with
// one wording for the errors every reader shares.

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "core/error.h"

namespace ts {

// Opens `path` for binary reading. Throws ts::Error(path, ...) when it does
// not exist, is a folder or cannot be read.
inline std::ifstream open_input(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw Error(
        path, std::string("cannot open for reading: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw Error(path, "is a folder, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(
        path, std::string("cannot open for reading: ") + std::strerror(errno));
  return in;
}

}  // namespace ts
