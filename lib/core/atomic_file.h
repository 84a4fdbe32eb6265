#pragma once
// Atomic file output: write into a temporary file in the destination folder,
// then rename it over the destination. A tool that fails or is interrupted
// therefore never leaves a half-written output and never destroys its input.

#include <functional>
#include <memory>
#include <ostream>
#include <string>

namespace ts {

class AtomicFile {
 public:
  // Creates "<dir>/.<name>.tmp.XXXXXX" beside `path`. Throws ts::Error(path)
  // if the folder does not exist or is not writable.
  explicit AtomicFile(std::string path);
  // Removes the temporary file unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }

  // Flushes, checks for write errors, fsyncs and renames into place.
  // Throws ts::Error(path) on failure (the temporary file is removed).
  void commit();

 private:
  struct Impl;
  std::string path_;
  std::string temp_;
  std::unique_ptr<Impl> impl_;
  bool committed_ = false;
};

// Convenience: runs `write` on the stream of an AtomicFile and commits.
void write_atomic(const std::string& path,
                  const std::function<void(std::ostream&)>& write);

// The path a file inside a temporary output stands for once it is renamed
// into place: every component ".NAME.tmp.XXXXXX" (the temporary names of
// AtomicFile and of the output folders written as a whole) becomes NAME, so
// "run/.x.tmp.Ab12Cd/map.ot" -> "run/x/map.ot". Error messages name the
// output the user asked for, not the temporary file that failed.
std::string final_path(const std::string& path);

// Throws ts::Error(output) if `output` names the same existing file as any
// of `inputs` (a tool must never overwrite its input).
void check_not_input(const std::string& output,
                     const std::initializer_list<std::string>& inputs);

}  // namespace ts
