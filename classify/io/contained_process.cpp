#include "classify/io/contained_process.h"

#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>

#include "classify/error.h"

#if defined(__SANITIZE_ADDRESS__)
#define TFWB_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TFWB_SANITIZED 1
#endif
#endif
#ifdef TFWB_SANITIZED
#include <sanitizer/common_interface_defs.h>
#endif

namespace tfwb {
namespace {

// Writes all of `text` to `fd` (a pipe), as much as it takes.
void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

std::string read_all(int fd) {
  std::string text;
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return text;
    text.append(chunk, static_cast<std::size_t>(n));
  }
}

constexpr int kOutOfMemoryExit = 86;  // a failed allocation in the child

// The data segment the process has now (VmData of /proc/self/status), bytes; 0 when unknown.
std::size_t data_segment_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmData:") {
      std::size_t kib = 0;
      status >> kib;
      return kib * 1024;
    }
    status.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0;
}

// The child may allocate `allowance` bytes more than it inherited; a failed operator new ends it
// there, so that a library that catches std::bad_alloc cannot go on as if the file were short.
void bound_memory(std::size_t allowance) {
  const std::size_t have = data_segment_bytes();
  if (have == 0) return;
  rlimit limit{};
  if (::getrlimit(RLIMIT_DATA, &limit) != 0) return;
  const rlim_t wanted = have > std::numeric_limits<rlim_t>::max() - allowance ? RLIM_INFINITY : rlim_t(have + allowance);
  if (limit.rlim_max != RLIM_INFINITY && wanted > limit.rlim_max) return;
  limit.rlim_cur = wanted;
  ::setrlimit(RLIMIT_DATA, &limit);
  std::set_new_handler([] { ::_exit(kOutOfMemoryExit); });
}

[[noreturn]] void run_child(int fd, const std::function<void()>& work, std::size_t allowance) {
  // A crash in the child ends the child, by its signal: the handlers the caller installed for
  // itself (a fuzzer's crash reports, a sanitizer's) are not the child's to run.
  for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGALRM, SIGXFSZ}) std::signal(sig, SIG_DFL);
#ifdef TFWB_SANITIZED
  __sanitizer_set_death_callback(nullptr);  // a sanitizer's report (out of memory under the bound) ends it too
#endif
  if (allowance > 0) bound_memory(allowance);
  int code = 0;
  try {
    work();
  } catch (const std::bad_alloc&) {
    ::_exit(kOutOfMemoryExit);
  } catch (const std::exception& e) {
    write_all(fd, e.what());
    code = 1;
  } catch (...) {
    write_all(fd, "an exception that is not a std::exception");
    code = 1;
  }
  ::close(fd);
  ::_exit(code);
}

}  // namespace

std::string ContainedEnd::how_it_ended() const {
  if (out_of_memory) return "more memory than the " + std::to_string(allowance >> 20) + " MiB allowed";
  if (signal != 0) {
    const char* name = ::strsignal(signal);
    return "signal " + std::to_string(signal) + (name ? " (" + std::string(name) + ")" : std::string());
  }
  return "exit status " + std::to_string(exit_code);
}

ContainedEnd run_contained(const std::function<void()>& work, std::size_t memory_allowance) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error("", "", std::string("cannot make a pipe for a contained read: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]), ::close(fds[1]);
    throw Error("", "", std::string("cannot start a process for a contained read: ") + std::strerror(err));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], work, memory_allowance);
  }
  ::close(fds[1]);
  ContainedEnd end;
  end.allowance = memory_allowance;
  end.thrown = read_all(fds[0]);  // until the child closes its end, by exiting or dying
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error("", "", std::string("cannot wait for a contained read: ") + std::strerror(errno));
  }
  if (WIFSIGNALED(status)) {
    end.signal = WTERMSIG(status);
  } else if (WIFEXITED(status)) {
    end.exit_code = WEXITSTATUS(status);
    end.out_of_memory = memory_allowance > 0 && end.exit_code == kOutOfMemoryExit;
    end.completed = end.exit_code == 0 || (end.exit_code == 1 && !end.thrown.empty());
  }
  if (!end.completed) end.thrown.clear();
  return end;
}

void require_contained_reads(std::size_t count, const std::function<std::string(std::size_t)>& file_of,
                             const std::string& reader, const std::string& what, std::size_t memory_allowance,
                             const std::function<void(std::size_t)>& work) {
  if (count == 0) return;
  SharedBuffer shared(sizeof(std::size_t));
  auto* at = reinterpret_cast<volatile std::size_t*>(shared.bytes().data());
  const ContainedEnd end = run_contained([&] {
    for (std::size_t i = 0; i < count; ++i) {
      *at = i;
      try {
        work(i);
      } catch (const std::bad_alloc&) {
        throw;
      } catch (...) {
        // the caller's own read of item i says what is wrong with it
      }
    }
  }, memory_allowance);
  if (!end.completed)
    throw Error(file_of(*at), "", reader + " stopped while reading " + what + " (" + end.how_it_ended() + "): the file is damaged");
}

SharedBuffer::SharedBuffer(std::size_t bytes) : size_(bytes) {
  if (bytes == 0) return;
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED)
    throw Error("", "", "cannot map " + std::to_string(bytes) + " bytes of shared memory: " + std::strerror(errno));
  data_ = static_cast<std::byte*>(p);
}

SharedBuffer::~SharedBuffer() {
  if (data_) ::munmap(data_, size_);
}

}  // namespace tfwb
