// SPDX-License-Identifier: GPL-3.0-or-later
// main() of every test program that reads the corpus (tests/CMakeLists.txt): without the
// corpus it runs nothing and says so in gtest's words, so that ctest counts each of its tests
// as skipped (gtest_discover_tests' SKIP_REGULAR_EXPRESSION) instead of failing them one by
// one, or passing suites over the corpus files with nothing to check.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/test_util.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Test discovery lists the tests whatever the corpus.
  if (!::testing::GTEST_FLAG(list_tests) && !meshpress::testing::HaveCorpus()) {
    std::printf(
        "[  SKIPPED ] the corpus is not at %s: no test of this program runs (put ../shared "
        "beside the checkout, or set MESHPRESS_CORPUS)\n",
        meshpress::testing::CorpusDir().string().c_str());
    return 0;
  }
  return RUN_ALL_TESTS();
}
