// is_identifier: the rule [A-Za-z0-9][A-Za-z0-9._-]{0,63} for names that become file names;
// quoted_for_message: names shown in messages with every unprintable byte escaped.

#include "uuvtrack/core/names.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace uuvtrack {
namespace {

TEST(Names, IdentifiersAreAccepted) {
  for (const std::string& name : std::vector<std::string>{"a", "Z", "7", "fdo-ntsmc", "bsmc_2",
                                                          "v1.2", "a..b", std::string(64, 'x')})
    EXPECT_TRUE(is_identifier(name)) << name;
}

TEST(Names, EverythingThatCouldLeaveTheFolderOrHideIsRefused) {
  for (const std::string& name : std::vector<std::string>{
           std::string(), std::string(65, 'x'), std::string("../x"), std::string("/abs"),
           std::string("a/b"), std::string(".hidden"), std::string("-flag"), std::string("_x"),
           std::string("a b"), std::string("a\nb"), std::string("bsmc\0", 5),
           std::string("caf\xc3\xa9"), std::string("a\\b"), std::string("."), std::string("..")})
    EXPECT_FALSE(is_identifier(name)) << quoted_for_message(name);
}

TEST(Names, MessagesShowUnprintableBytesEscaped) {
  EXPECT_EQ(quoted_for_message(std::string("a\nb\0c", 5)), "'a\\x0ab\\x00c'");
  EXPECT_EQ(quoted_for_message("x\\y"), "'x\\\\y'");
  EXPECT_EQ(quoted_for_message("\xff"), "'\\xff'");
  EXPECT_THROW(require_identifier("../x", "controller name"), std::invalid_argument);
  EXPECT_NO_THROW(require_identifier("bsmc", "controller name"));
}

}  // namespace
}  // namespace uuvtrack
