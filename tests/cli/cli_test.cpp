#include <gtest/gtest.h>
#include <unistd.h>

#include "run_command.hpp"

namespace {

using bi::test::runCli;

TEST(Cli, HelpListsCommandsAndExitsZero) {
  const auto result = runCli("--help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("bridgeinspect"), std::string::npos);
  EXPECT_NE(result.out.find("Exit codes"), std::string::npos);
}

TEST(Cli, VersionExitsZero) {
  const auto result = runCli("--version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("bridgeinspect"), std::string::npos);
}

TEST(Cli, UnknownCommandIsUsageErrorWithExitTwo) {
  const auto result = runCli("no-such-command");
  EXPECT_EQ(result.exit_code, 2);
}

TEST(Cli, NoCommandIsUsageErrorWithExitTwo) {
  const auto result = runCli("");
  EXPECT_EQ(result.exit_code, 2);
}

}  // namespace
