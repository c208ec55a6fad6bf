// `limbmpc render` writes a real PNG through EGL/Mesa.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/run_command.hpp"

namespace limbmpc {
namespace {

TEST(CliRender, WritesAPngOfTheRequestedSize) {
  testing::TempDir dir;
  const std::string out = (dir / "leg.png").string();
  const auto r = testing::run_limbmpc("render --q 0.4,0.1 --time 0.2 --width 320 --height 240 --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = testing::read_text(out);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR: width and height, big-endian, at bytes 16..23.
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 320u);
  EXPECT_EQ(be32(20), 240u);
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
}

TEST(CliRender, BadArgumentsExitTwo) {
  EXPECT_EQ(testing::run_limbmpc("render --q 0.4 --out /tmp/x.png").exit_code, 2);
  EXPECT_EQ(testing::run_limbmpc("render").exit_code, 2);
}

}  // namespace
}  // namespace limbmpc
