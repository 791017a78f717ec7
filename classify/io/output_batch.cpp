// OutputBatch: temporaries beside the destinations, renamed together at the end (output_batch.h).
#include "classify/io/output_batch.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

#include "classify/error.h"
#include "classify/io/byte_io.h"

namespace tfwb {
namespace {

namespace fs = std::filesystem;

// ".NAME.tmpN" in the destination's folder, so that the rename never crosses file systems.
fs::path temporary_beside(const fs::path& path, const char* kind) {
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::random_device rd;
  std::string name(".");
  name.append(path.filename().string()).append(kind).append(std::to_string(rd()));
  return folder / name;
}

}  // namespace

OutputBatch::~OutputBatch() {
  if (committed_) return;
  for (const Staged& s : staged_) std::remove(s.temporary.c_str());
}

void OutputBatch::stage(const fs::path& path, std::span<const std::byte> data) {
  stage_with(path, [&](const fs::path& temporary) { write_file_atomic(temporary, data); });
}

void OutputBatch::stage(const fs::path& path, const std::string& text) {
  stage(path, std::span(reinterpret_cast<const std::byte*>(text.data()), text.size()));
}

void OutputBatch::stage_with(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  const fs::path temporary = temporary_beside(path, ".tmp");
  staged_.push_back({path, temporary});  // removed with the batch, even when `write` fails half-way
  try {
    write(temporary);
  } catch (const Error& e) {
    throw Error(path.string(), e.position(), e.message());  // the destination, not the temporary
  }
}

void OutputBatch::commit() {
  // Each destination that exists is first linked aside, so that a later rename's failure can put
  // it back; a file system without hard links loses only that undo.
  std::vector<fs::path> backups(staged_.size());
  const auto discard_backups = [&] {
    for (const fs::path& b : backups)
      if (!b.empty()) std::remove(b.c_str());
  };
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    std::error_code ec;
    if (!fs::exists(staged_[i].destination, ec)) continue;
    backups[i] = temporary_beside(staged_[i].destination, ".old");
    if (::link(staged_[i].destination.c_str(), backups[i].c_str()) != 0) backups[i].clear();
  }
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    std::error_code ec;
    fs::rename(staged_[i].temporary, staged_[i].destination, ec);
    if (!ec) continue;
    for (std::size_t j = 0; j < i; ++j) {  // undo the renames done so far
      if (!backups[j].empty()) fs::rename(backups[j], staged_[j].destination, ec);
      else std::remove(staged_[j].destination.c_str());
    }
    for (std::size_t j = i; j < staged_.size(); ++j) std::remove(staged_[j].temporary.c_str());
    committed_ = true;  // nothing left to remove
    discard_backups();
    throw Error(staged_[i].destination.string(), "",
                "cannot replace the file: " + ec.message() + "; no output of this command was written");
  }
  committed_ = true;
  discard_backups();
}

}  // namespace tfwb
