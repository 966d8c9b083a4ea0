// stats.json writing.
#include "output/stats.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "../test_files.hpp"

namespace rs {
namespace {

using test::lstat_of;
using test::names_in;
using test::read_file;
using test::write_file;

TEST(Stats, WritesPrettyJsonThatParsesBack) {
  test::TempDir tmp;
  const nlohmann::json j = {{"cycles", 123456789012ull}, {"scene", "cube"}, {"ok", true},
                            {"per_stage", {{"setup", 1}, {"raster", 2}}}};
  const std::string path = tmp.file("stats.json");
  write_json(path, j);
  const std::string text = read_file(path);
  EXPECT_EQ(nlohmann::json::parse(text), j);
  EXPECT_NE(text.find("\n  \"cycles\": 123456789012"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(Stats, InvalidUtf8DoesNotFailTheRun) {
  test::TempDir tmp;
  const std::string path = tmp.file("stats.json");
  write_json(path, {{"name", std::string("bad \xff byte")}});
  EXPECT_NO_THROW(nlohmann::json::parse(read_file(path)));
}

TEST(Stats, FailureNamesThePathAndReason) {
  test::TempDir tmp;
  const std::string path = tmp.file("missing/stats.json");
  try {
    write_json(path, nlohmann::json::object());
    FAIL() << "write into a missing directory succeeded";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
  }
}

TEST(Stats, DiffSummaryConvertsToJson) {
  DiffSummary s;
  s.width = 4;
  s.height = 2;
  nlohmann::json same = s;
  EXPECT_TRUE(same["identical"].get<bool>());
  EXPECT_FALSE(same.contains("first"));

  s.differing_pixels = 2;
  s.id_differing = 1;
  s.first_x = 3;
  s.first_y = 1;
  s.first_id_a = 7;
  s.first_id_b = 0xFFFFFFF0u;
  nlohmann::json j = s;
  EXPECT_FALSE(j["identical"].get<bool>());
  EXPECT_EQ(j["differing_pixels"], 2);
  EXPECT_EQ(j["first"]["x"], 3);
  EXPECT_EQ(j["first"]["y"], 1);
  EXPECT_EQ(j["first"]["id_b"].get<uint32_t>(), 0xFFFFFFF0u);
}

}  // namespace
}  // namespace rs
