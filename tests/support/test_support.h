#pragma once
// Helpers for the tests: a private temporary folder, the in-repo test data and
// the built tools, found through compile definitions (never the working dir).

#include <string>
#include <vector>

namespace ts::testing {

// A fresh folder under $TMPDIR (or /tmp), removed with its content on
// destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// "<source>/tests/data/<relative>", e.g. data_path("real/willow/x.yaml").
std::string data_path(const std::string& relative);
// "<build>/bin/<tool>".
std::string tool_path(const std::string& tool);
// "<source>/<relative>".
std::string source_path(const std::string& relative);

struct CommandResult {
  int status = -1;  // exit status (128 + signal if killed)
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs `command` through /bin/sh, capturing stdout and stderr.
CommandResult run(const std::string& command);
// Runs build/bin/<tool> with `args` (already shell-quoted where needed).
CommandResult run_tool(const std::string& tool, const std::string& args);

bool file_exists(const std::string& path);
std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& content);
// Names of the entries of a folder, sorted (hidden files included).
std::vector<std::string> list_dir(const std::string& path);
// Single-quotes a string for /bin/sh.
std::string quote(const std::string& s);

}  // namespace ts::testing
