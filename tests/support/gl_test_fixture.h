#pragma once
// One offscreen OSMesa context per test suite, current for all its tests: the fixture every
// GL test derives from (`class MyTest : public test::GlContextTest {}`).
#include <gtest/gtest.h>

#include <memory>

#include "render/gl/gl_context.h"

namespace tfwb::test {

class GlContextTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = create_osmesa_context(); }
  static void TearDownTestSuite() { context_.reset(); }
  static GlContext& context() { return *context_; }

 private:
  static inline std::unique_ptr<GlContext> context_;
};

}  // namespace tfwb::test
