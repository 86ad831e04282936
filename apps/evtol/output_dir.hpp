#pragma once
// An output folder that never looks complete before it is: everything is written into a hidden
// sibling folder, renamed onto the requested name only by commit(). A run that fails or is
// interrupted leaves the previous results (if any) untouched and removes its partial folder.
// A folder that holds an earlier run's results is named in the log when the run starts.
#include <filesystem>

namespace evtol::app {

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path final_path);
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  ~OutputDir();

  /// Where to write a file while the run goes on (sub-folders are created on request).
  [[nodiscard]] std::filesystem::path file(const std::filesystem::path& relative) const;

  /// Moves the finished folder onto its final name, replacing an older result there.
  void commit();

  [[nodiscard]] const std::filesystem::path& final_path() const { return final_; }

  /// The folder being written (the hidden sibling until commit(), the final one after).
  [[nodiscard]] const std::filesystem::path& folder() const { return committed_ ? final_ : partial_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path partial_;
  bool committed_ = false;
};

}  // namespace evtol::app
