#include "core/error.h"

namespace ts {

std::string Error::message() const {
  std::string text =
      file_.empty() ? std::string(what()) : file_ + ": " + what();
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace ts
