#include "support/test_support.h"

#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace ts::testing {

TempDir::TempDir() {
  const char* base = std::getenv("TMPDIR");
  std::string tmpl =
      std::string(base && *base ? base : "/tmp") + "/tensorscan_test.XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
  path_ = buf.data();
}

TempDir::~TempDir() {
  run("chmod -R u+w " + quote(path_) + " 2>/dev/null; rm -rf " + quote(path_));
}

std::string data_path(const std::string& relative) {
  return std::string(TS_TEST_DATA_DIR) + "/" + relative;
}
std::string tool_path(const std::string& tool) {
  return std::string(TS_TEST_BIN_DIR) + "/" + tool;
}
std::string source_path(const std::string& relative) {
  return std::string(TS_TEST_SOURCE_DIR) + "/" + relative;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

CommandResult run(const std::string& command) {
  char out_tmpl[] = "/tmp/ts_out.XXXXXX";
  char err_tmpl[] = "/tmp/ts_err.XXXXXX";
  const int fo = mkstemp(out_tmpl);
  const int fe = mkstemp(err_tmpl);
  close(fo);
  close(fe);
  const std::string full =
      "(" + command + ") >" + out_tmpl + " 2>" + err_tmpl + " </dev/null";
  const int raw = std::system(full.c_str());
  CommandResult r;
  if (raw == -1) {
    r.status = -1;
  } else if (WIFEXITED(raw)) {
    r.status = WEXITSTATUS(raw);
  } else if (WIFSIGNALED(raw)) {
    r.status = 128 + WTERMSIG(raw);
  }
  r.out = read_file(out_tmpl);
  r.err = read_file(err_tmpl);
  std::remove(out_tmpl);
  std::remove(err_tmpl);
  return r;
}

CommandResult run_tool(const std::string& tool, const std::string& args) {
  return run(quote(tool_path(tool)) + " " + args);
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

std::vector<std::string> list_dir(const std::string& path) {
  std::vector<std::string> names;
  if (DIR* d = opendir(path.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") names.push_back(n);
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace ts::testing
