#pragma once
// expect_error: runs a loader and checks the tfwb::Error it must throw: the file it names, its
// position (any, exactly this, or containing this) and a part of its message.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "classify/error.h"

namespace tfwb::test {

// What the Error's position must be.
struct ErrorPosition {
  enum class Match { Any, Exactly, Containing };
  Match match = Match::Any;
  std::string text;
};
inline ErrorPosition position_is(std::string text) { return {ErrorPosition::Match::Exactly, std::move(text)}; }
inline ErrorPosition position_containing(std::string text) {
  return {ErrorPosition::Match::Containing, std::move(text)};
}

inline void expect_error(const std::function<void()>& load, const std::string& file, const ErrorPosition& position,
                         const std::string& message_part) {
  try {
    load();
    ADD_FAILURE() << "expected an Error mentioning '" << message_part << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    if (position.match == ErrorPosition::Match::Exactly) {
      EXPECT_EQ(e.position(), position.text) << e.what();
    } else if (position.match == ErrorPosition::Match::Containing) {
      EXPECT_NE(e.position().find(position.text), std::string::npos) << "position: " << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
}

// Any position.
inline void expect_error(const std::function<void()>& load, const std::string& file, const std::string& message_part) {
  expect_error(load, file, ErrorPosition{}, message_part);
}

}  // namespace tfwb::test
