#pragma once
// The project's one exception type. Library code throws ts::Error; every tool's
// main() catches it at its single error boundary and prints
//   <tool>: error: <file>: <what is wrong>
// on one line of stderr, then exits with status 1.

#include <stdexcept>
#include <string>

namespace ts {

class Error : public std::runtime_error {
 public:
  // file: the file (or folder, or option) the problem is about; may be empty.
  // what: one sentence, no trailing newline, saying what is wrong.
  Error(std::string file, const std::string& what)
      : std::runtime_error(what), file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  // "<file>: <what>" or just "<what>" when no file is attached. Newlines in
  // the message are folded into spaces so the error stays on one line.
  std::string message() const;

 private:
  std::string file_;
};

}  // namespace ts
