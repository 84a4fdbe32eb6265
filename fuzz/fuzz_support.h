#pragma once
// Shared by the libFuzzer harnesses of fuzz/ (docs/fuzzing.md). A harness
// hands the input to one reader: ts::Error (the reader refusing bad input
// with a message) is the expected outcome for garbage; any other exception
// is a finding and aborts, as do crashes, sanitizer reports, time-outs and
// allocations over libFuzzer's limits.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <typeinfo>

#include "core/error.h"

namespace ts::fuzz {

inline std::string as_string(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `read`; ts::Error passes (its message must be one non-empty line, as
// every tool prints it), everything else aborts with the exception's type.
template <typename Read>
void expect_clean(Read&& read) {
  try {
    read();
  } catch (const ts::Error& e) {
    const std::string m = e.message();
    if (m.empty() || m.find('\n') != std::string::npos) {
      std::fprintf(stderr, "fuzz: finding: ts::Error message not one line: '%s'\n",
                   m.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: finding: %s escaped the reader: %s\n",
                 typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: finding: a non-std exception escaped\n");
    std::abort();
  }
}

// One scratch folder per harness process (under $TMPDIR or /tmp), for the
// readers that take only paths; removed at exit.
class ScratchDir {
 public:
  static const std::string& path() {
    static ScratchDir dir;
    return dir.path_;
  }
  // Writes `bytes` to <scratch>/<name> (name may hold one folder level that
  // exists) and returns its path.
  static std::string write(const std::string& name, const std::string& bytes) {
    const std::string p = path() + "/" + name;
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
      std::abort();
    }
    return p;
  }

 private:
  ScratchDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/ts-fuzz-XXXXXX";
    if (!mkdtemp(templ.data())) {
      std::perror("fuzz: mkdtemp");
      std::abort();
    }
    path_ = templ;
  }
  ~ScratchDir() {
    const std::string cmd = "rm -rf '" + path_ + "'";
    if (std::system(cmd.c_str()) != 0) {
    }
  }
  std::string path_;
};

}  // namespace ts::fuzz

// A harness whose reader takes a stream: TS_FUZZ_STREAM(read_tum(in, src)).
#define TS_FUZZ_STREAM(call)                                             \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,        \
                                        std::size_t size) {              \
    std::istringstream in(::ts::fuzz::as_string(data, size));            \
    const std::string src = "fuzz input";                                \
    ::ts::fuzz::expect_clean([&] { (void)(call); });                     \
    return 0;                                                            \
  }
