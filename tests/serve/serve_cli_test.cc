// `ponder serve`'s command line: its own --bind (the learner's flag of that
// name is another), with its own help text and loopback default.
#include <filesystem>
#include <fstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(ServeCliTest, ItsHelpShowsItsOwnBindAndTheLearnersStaysItsOwn) {
  const std::string dir = FreshDir("serve_help");
  const PonderResult serve = RunPonder({"serve", "--help"}, dir);
  EXPECT_EQ(serve.exit_code, 0) << serve.output;
  EXPECT_THAT(serve.output, HasSubstr("--bind  HOST:PORT the page is served"));
  EXPECT_THAT(serve.output, HasSubstr("default: 127.0.0.1:8080"));
  EXPECT_THAT(serve.output, Not(HasSubstr("actors")));
  const PonderResult learner = RunPonder({"learner", "--help"}, dir);
  EXPECT_THAT(learner.output, HasSubstr("default: tcp://127.0.0.1:5555"));
  EXPECT_THAT(learner.output, Not(HasSubstr("ponder serve")));
  const PonderResult flags = RunPonder({"flags", "serve"}, dir);
  EXPECT_EQ(flags.output, "bind\n");
}

TEST(ServeCliTest, ItsBindIsReadInBothFormsAndRefusedWithoutAValue) {
  const std::string dir = FreshDir("serve_bind");
  std::ofstream(dir + "/config.json") << "{}";
  // The value is checked before anything is served: both forms reach it.
  for (const auto& given : {std::vector<std::string>{"--bind=nowhere:x"},
                            std::vector<std::string>{"--bind", "nowhere:x"},
                            std::vector<std::string>{"-bind=nowhere:x"}}) {
    std::vector<std::string> args = {"serve", dir};
    args.insert(args.end(), given.begin(), given.end());
    const PonderResult refused = RunPonder(args, dir);
    EXPECT_EQ(refused.exit_code, 2) << given[0];
    EXPECT_THAT(refused.output, HasSubstr("--bind")) << refused.output;
    EXPECT_THAT(refused.output, HasSubstr("nowhere:x")) << refused.output;
  }
  const PonderResult no_value = RunPonder({"serve", dir, "--bind"}, dir);
  EXPECT_EQ(no_value.exit_code, 2);
  EXPECT_THAT(no_value.output, HasSubstr("--bind needs a value"));
  const PonderResult foreign = RunPonder({"serve", dir, "--out=x"}, dir);
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_THAT(foreign.output,
              HasSubstr("unknown flag --out (accepted: --bind)"));
}

}  // namespace
}  // namespace ponder
