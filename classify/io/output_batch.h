#pragma once
// The outputs of one command, committed together or not at all: each is written to a temporary
// file beside its destination as it is staged, and commit() renames them all into place only once
// every one was written. A batch that goes away uncommitted (a failed write, any exception on the
// way) removes its temporaries and leaves every destination as it was; a rename that fails during
// commit puts back the destinations already replaced.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace tfwb {

class OutputBatch {
 public:
  OutputBatch() = default;
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  // Writes `data` (or `text`) to a temporary beside `path`. Throws Error(path, ...) on failure.
  void stage(const std::filesystem::path& path, std::span<const std::byte> data);
  void stage(const std::filesystem::path& path, const std::string& text);
  // For writers that take a path (PNG, PFM, CSV): `write` writes the temporary it is given.
  void stage_with(const std::filesystem::path& path, const std::function<void(const std::filesystem::path&)>& write);

  // Renames every temporary onto its destination. Throws Error naming the destination that could
  // not be replaced, after putting back those already replaced.
  void commit();

 private:
  struct Staged {
    std::filesystem::path destination, temporary;
  };
  std::vector<Staged> staged_;
  bool committed_ = false;
};

}  // namespace tfwb
