#pragma once
// Running third-party parsing in a child process, so that an abort or a crash inside it becomes
// an error naming the file instead of ending tfwb. Debian's GDCM is built with assertions, and a
// damaged DICOM file can reach one of them; the DICOM reader runs GDCM's part of each read here.
// The child is a fork of the caller: it sees the caller's memory as it was, writes back only
// through a SharedBuffer mapped before the call, and ends with _exit (no destructors, no atexit).
#include <cstddef>
#include <functional>
#include <span>
#include <string>

namespace tfwb {

struct ContainedEnd {
  bool completed = false;      // the work returned, or threw (`thrown` says what)
  bool out_of_memory = false;  // the work asked for more than the memory it was allowed
  int signal = 0;              // the signal that ended the child, 0 when none did
  int exit_code = 0;           // the child's exit status when it exited
  std::size_t allowance = 0;   // the memory the work was allowed, bytes (0: no bound)
  std::string thrown;          // what() of what the work threw, "" when it returned
  // "signal 6 (Aborted)", "more memory than the 288 MiB allowed" or "exit status 3": how a
  // child that did not complete ended.
  std::string how_it_ended() const;
};

// Runs `work` in a forked child and waits for it. With a `memory_allowance`, the child may
// allocate that many bytes beyond what it inherits (RLIMIT_DATA), and a failed allocation ends it
// at once (before the library can catch it and go on), as out_of_memory. A child that cannot be
// made is an Error (errno's text), as is a failure to wait for it.
ContainedEnd run_contained(const std::function<void()>& work, std::size_t memory_allowance = 0);

// Runs work(0) .. work(count - 1) in order in one contained child, for reading files with the
// library `reader` ("GDCM"), allowed `memory_allowance` bytes; what an item throws is ignored
// there (the caller reads it again for real). When the child ends without completing (a signal:
// an assertion or a crash inside the library; or more memory than allowed), throws
// Error(file_of(i), "", "GDCM stopped while reading its header (signal 6 (Aborted)): the file is
// damaged") for the item i it was at.
void require_contained_reads(std::size_t count, const std::function<std::string(std::size_t)>& file_of,
                             const std::string& reader, const std::string& what, std::size_t memory_allowance,
                             const std::function<void(std::size_t)>& work);

// Memory shared between the caller and the children it forks afterwards (an anonymous shared
// mapping, zero-filled), for what a contained piece of work hands back.
class SharedBuffer {
 public:
  explicit SharedBuffer(std::size_t bytes);
  ~SharedBuffer();
  SharedBuffer(const SharedBuffer&) = delete;
  SharedBuffer& operator=(const SharedBuffer&) = delete;
  std::span<std::byte> bytes() const { return {data_, size_}; }

 private:
  std::byte* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace tfwb
