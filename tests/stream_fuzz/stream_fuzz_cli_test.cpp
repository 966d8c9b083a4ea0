// `rastersim fuzz` as a user runs it: the CI's campaigns over fixed seeds
// (at least 10^6 triangles in the front-end profile's two shards together
// and 10^7 fragments in the mixed one, every stream agreeing), the
// self-check's difference found, shrunk and written as a triangle file, and
// bad usage refused before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "host/triangle_file.hpp"
#include "../cli_run.hpp"
#include "../test_files.hpp"

namespace rs::test {
namespace {

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in, nullptr, false);
}

// A campaign's figures, also printed for the CI log (its time is the report's).
nlohmann::json campaign(const std::string& args, const TempDir& dir) {
  const std::string out = dir.file("out");
  const Cmd r = rastersim("fuzz " + args + " --out " + q(out), 3000);
  EXPECT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = read_json(std::filesystem::path(out) / "fuzz.json");
  if (!j.is_object()) {
    ADD_FAILURE() << "no fuzz.json: " << r.out;
    return {};
  }
  std::printf("rastersim fuzz %s: %s triangles, %s fragments, %s beats compared in %.1f s\n", args.c_str(),
              j["triangles"].dump().c_str(), j["fragments"].dump().c_str(), j["beats_compared"].dump().c_str(),
              j["seconds"].get<double>());
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_TRUE(j["failures"].empty()) << j["failures"].dump(2);
  return j;
}

// The CI's campaigns. The front end's is two shards of one campaign, each a
// test of its own so that they run side by side; together they must reach
// 10^6 triangles, each its half.
constexpr const char* kFrontEnd = "--seed 1 --streams 60 --profile front-end --triangles 10000";

TEST(FuzzCampaign, FrontEndShard1Of2) {
  TempDir dir;
  const auto j = campaign(std::string(kFrontEnd) + " --shard 1/2", dir);
  EXPECT_GE(j.value("triangles", 0ull), 500000ull);
}

TEST(FuzzCampaign, FrontEndShard2Of2) {
  TempDir dir;
  const auto j = campaign(std::string(kFrontEnd) + " --shard 2/2", dir);
  EXPECT_GE(j.value("triangles", 0ull), 500000ull);
}

TEST(FuzzCampaign, MixedTenMillionFragments) {
  TempDir dir;
  const auto j = campaign("--seed 1 --streams 300", dir);
  EXPECT_GE(j.value("fragments", 0ull), 10000000ull);
}

TEST(FuzzCli, SelfCheckIsFoundShrunkAndWritten) {
  TempDir dir;
  const std::string out = dir.file("out");
  const Cmd r = rastersim("fuzz --seed 5 --streams 12 --draws 4 --triangles 16 --max-side 128 --self-check --out " +
                          q(out));
  ASSERT_EQ(r.code, 3) << r.out;
  const nlohmann::json j = read_json(std::filesystem::path(out) / "fuzz.json");
  ASSERT_TRUE(j.is_object()) << r.out;
  ASSERT_FALSE(j["failures"].empty());
  for (const auto& f : j["failures"]) {
    EXPECT_TRUE(f["fails_alone"].get<bool>());
    EXPECT_NE(f["failure"].get<std::string>().find("rs_clipper -> rs_viewport"), std::string::npos) << f.dump();
    const auto& s = f["shrunk"];
    EXPECT_LE(s["triangles"].get<int>(), 3) << f.dump();
    EXPECT_FALSE(s["failure"].get<std::string>().empty()) << "the shrunk stream still fails";
    const ClipStream back = read_triangle_file((std::filesystem::path(out) / s["file"].get<std::string>()).string());
    EXPECT_EQ(back.tris.size(), s["triangles"].get<size_t>());
    // Its reproduction, stream alone, finds the same.
    const Cmd again = rastersim(f["reproduce"].get<std::string>().substr(std::string("rastersim ").size()) +
                                " --no-shrink --out " + q(dir.file("again")));
    EXPECT_EQ(again.code, 3) << again.out;
  }
  EXPECT_NE(r.out.find("shrunk to"), std::string::npos) << r.out;
}

TEST(FuzzCli, BadUsageIsRefusedBeforeAnyRun) {
  TempDir dir;
  const std::string out = " --out " + q(dir.file("out"));
  for (const char* bad : {"--shard 0/2", "--shard 3/2", "--shard 1/0", "--shard x", "--shard 1/2/3",
                          "--streams 0", "--streams 1e3", "--seed -1", "--seed 18446744073709551616",
                          "--stream 10 --streams 10", "--profile back-end", "--max-side 4097", "--draws nan"}) {
    const Cmd r = rastersim(std::string("fuzz ") + bad + out, 30);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out"))) << bad;
  }
  // An --out that is a file is refused, and stays as it was.
  const std::string file = write_file(dir.file("a_file"), "mine");
  const Cmd r = rastersim("fuzz --streams 1 --out " + q(file), 30);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_EQ(read_file(file), "mine");
}

}  // namespace
}  // namespace rs::test
