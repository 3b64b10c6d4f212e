#include "common/log.h"

#include <sys/resource.h>

#include "common/file_limit.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

// The issue: an actor named "a\n<forged line>" or with terminal escapes
// wrote them into the learner's log.
TEST(LogSafeTest, ControlCharactersAreShownNotWritten) {
  EXPECT_EQ(LogSafe("actor-1"), "actor-1");
  EXPECT_EQ(LogSafe("a\n2026-12-13T14:55:01.123Z learner: forged"),
            "a\\x0a2026-12-13T14:55:01.123Z learner: forged");
  EXPECT_EQ(LogSafe("\x1b[2Jred\x7f"), "\\x1b[2Jred\\x7f");
  EXPECT_EQ(LogSafe(std::string("nul\0", 4)), "nul\\x00");
  // C1 controls in UTF-8 (a CSI, U+009B) go; other UTF-8 stays.
  EXPECT_EQ(LogSafe("\xc2\x9b"
                    "31m caf\xc3\xa9"),
            "\\x9b31m caf\xc3\xa9");
}

TEST(FileLimitTest, TheSoftLimitIsRaisedToTheHardOne) {
  const int raised = RaiseOpenFileLimit();
  EXPECT_EQ(raised, OpenFileLimit());
  struct rlimit limit;
  ASSERT_EQ(getrlimit(RLIMIT_NOFILE, &limit), 0);
  if (limit.rlim_max != RLIM_INFINITY) {
    EXPECT_EQ(limit.rlim_cur, limit.rlim_max);
  }
}

}  // namespace
}  // namespace ponder
