#pragma once
// An output folder written as a whole (explore's run folder and step log):
// everything goes into a temporary folder "<parent>/.<name>.tmp.XXXXXX"
// beside the destination, which commit() renames into place. A run that
// fails or is killed therefore never leaves a half-written folder, and an
// existing folder is only replaced (with force) when it is one of ours.

#include <string>

namespace ts {

class RunFolder {
 public:
  // Checks the destination before any work: absent, an empty folder, or,
  // with `force`, a folder holding `marker` (a file every folder of this
  // kind has, e.g. "run.json"). Creates the temporary folder. Throws
  // ts::Error(folder, ...) when the destination exists (without force), is
  // not a folder, is not ours, or the parent is missing or not writable.
  RunFolder(std::string folder, bool force, std::string marker);
  // Removes the temporary folder unless commit() succeeded.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::string& folder() const { return folder_; }
  // The temporary folder the files go into until commit().
  const std::string& temp() const { return temp_; }
  std::string file(const std::string& name) const { return temp_ + "/" + name; }
  // Renames the temporary folder into place (an existing folder being
  // replaced is moved aside first and removed afterwards). Throws
  // ts::Error(folder, ...) on failure; the old folder then stays.
  void commit();

 private:
  std::string folder_;
  std::string temp_;
  bool committed_ = false;
};

}  // namespace ts
