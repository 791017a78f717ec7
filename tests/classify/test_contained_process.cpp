// run_contained: work that returns, throws, aborts or crashes in a forked child, and what the
// caller learns of each; SharedBuffer carries the child's results back; require_contained_read
// turns a child's death into an Error naming the file.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "classify/error.h"
#include "classify/io/contained_process.h"
#include "support/expect_error.h"

using namespace tfwb;

TEST(ContainedProcess, WorkThatReturnsCompletes) {
  const ContainedEnd end = run_contained([] {});
  EXPECT_TRUE(end.completed);
  EXPECT_EQ(end.signal, 0);
  EXPECT_EQ(end.thrown, "");
}

TEST(ContainedProcess, WhatTheWorkThrowsComesBackAsText) {
  const ContainedEnd end = run_contained([] { throw Error("a.dcm", "Rows", "no rows"); });
  EXPECT_TRUE(end.completed);
  EXPECT_NE(end.thrown.find("no rows"), std::string::npos) << end.thrown;
}

TEST(ContainedProcess, AnAbortEndsTheChildNotTheCaller) {
  const ContainedEnd end = run_contained([] { std::abort(); });
  EXPECT_FALSE(end.completed);
  EXPECT_EQ(end.signal, SIGABRT);
  EXPECT_NE(end.how_it_ended().find("signal " + std::to_string(SIGABRT)), std::string::npos) << end.how_it_ended();
}

TEST(ContainedProcess, AnExitWithoutCompletingIsNotCompleted) {
  const ContainedEnd end = run_contained([] { std::_Exit(3); });
  EXPECT_FALSE(end.completed);
  EXPECT_EQ(end.signal, 0);
  EXPECT_EQ(end.exit_code, 3);
  EXPECT_EQ(end.how_it_ended(), "exit status 3");
}

TEST(ContainedProcess, TheChildWritesBackThroughASharedBufferOnly) {
  SharedBuffer shared(1 << 20);
  int ordinary = 0;
  const ContainedEnd end = run_contained([&] {
    std::memset(shared.bytes().data(), 0x5a, shared.bytes().size());
    ordinary = 1;  // the child's own copy
  });
  ASSERT_TRUE(end.completed);
  EXPECT_EQ(ordinary, 0);
  for (std::size_t i : {std::size_t{0}, shared.bytes().size() / 2, shared.bytes().size() - 1})
    EXPECT_EQ(shared.bytes()[i], std::byte{0x5a}) << i;
}

TEST(ContainedProcess, ReadsWhoseChildDiesAreAnErrorNamingTheFileItWasAt) {
  const auto file_of = [](std::size_t i) { return "scan/" + std::to_string(i) + ".dcm"; };
  int reached = 0;
  test::expect_error(
      [&] {
        require_contained_reads(5, file_of, "GDCM", "its header", 0, [&](std::size_t i) {
          ++reached;
          if (i == 3) std::abort();
        });
      },
      "scan/3.dcm", "GDCM stopped while reading its header (signal " + std::to_string(SIGABRT) + " (Aborted)): the file is damaged");
  EXPECT_EQ(reached, 0);  // the items ran in the child
  // Items that throw are the caller's to read again for real: the others still run, no Error.
  SharedBuffer seen(5);
  EXPECT_NO_THROW(require_contained_reads(5, file_of, "GDCM", "its header", 0, [&](std::size_t i) {
    seen.bytes()[i] = std::byte{1};
    if (i == 1) throw std::runtime_error("read later");
  }));
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(seen.bytes()[i], std::byte{1}) << i;
}

TEST(ContainedProcess, WorkThatAsksForMoreThanItsAllowanceEndsOutOfMemory) {
  // Caught or not by the work, the failed allocation ends the child: a library that catches
  // std::bad_alloc and goes on cannot make a damaged file look like a short one.
  const std::size_t allowance = std::size_t{64} << 20;
  const ContainedEnd end = run_contained(
      [] {
        try {
          std::vector<char> huge(std::size_t{1} << 30, 1);
          (void)huge;
        } catch (...) {
        }
      },
      allowance);
  EXPECT_FALSE(end.completed);
#ifdef __SANITIZE_ADDRESS__
  // AddressSanitizer's operator new does not throw when the allocation fails: it reports "allocator
  // is out of memory" and ends the process (abort_on_error: SIGABRT). The child is still ended.
  EXPECT_TRUE(end.out_of_memory || end.how_it_ended().find("signal") != std::string::npos) << end.how_it_ended();
#else
  EXPECT_TRUE(end.out_of_memory);
  EXPECT_EQ(end.how_it_ended(), "more memory than the 64 MiB allowed");
#endif
  // Within the allowance the same work completes.
  EXPECT_TRUE(run_contained([] { std::vector<char> some(std::size_t{16} << 20, 1); }, allowance).completed);
}
