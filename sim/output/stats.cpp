#include "output/stats.hpp"

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace rs {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw std::runtime_error(what + " " + path + ": " +
                           std::error_code(err, std::generic_category()).message());
}

}  // namespace

void write_json(const std::string& path, const nlohmann::json& value, int indent) {
  // Serialise first: if dump() throws, no file has been created.
  const std::string text =
      value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";

  // stdio rather than iostreams, because it reports failures through errno.
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) fail("cannot write", path, errno);
  // EIO stands in should the C library fail without setting errno, so a
  // failure is never mistaken for success.
  int err = 0;
  if (std::fwrite(text.data(), 1, text.size(), f) != text.size()) err = errno ? errno : EIO;
  // fclose flushes, so a full disk may only show up here.
  if (std::fclose(f) != 0 && err == 0) err = errno ? errno : EIO;
  if (err != 0) {
    std::remove(path.c_str());
    fail("cannot write", path, err);
  }
}

void to_json(nlohmann::json& j, const DiffSummary& s) {
  j = nlohmann::json{
      {"width", s.width},
      {"height", s.height},
      {"identical", s.identical()},
      {"differing_pixels", s.differing_pixels},
      {"color_differing", s.color_differing},
      {"depth_differing", s.depth_differing},
      {"id_differing", s.id_differing},
      {"max_channel_diff", s.max_channel_diff},
      {"max_depth_diff", s.max_depth_diff},
  };
  // The first difference only means something when there is one.
  if (!s.identical()) {
    j["first"] = {
        {"x", s.first_x},
        {"y", s.first_y},
        {"color_a", s.first_color_a},
        {"color_b", s.first_color_b},
        {"depth_a", s.first_depth_a},
        {"depth_b", s.first_depth_b},
        {"id_a", s.first_id_a},
        {"id_b", s.first_id_b},
    };
  }
}

std::function<bool(const std::string&)> files_of_earlier_run(const std::filesystem::path& dir,
                                                              const std::string& manifest,
                                                              std::set<std::string> names) {
  try {
    std::ifstream in(dir / manifest);
    if (in) {
      const nlohmann::json j = nlohmann::json::parse(in);
      for (const auto& f : j.at("files")) names.insert(f.get<std::string>());
    }
  } catch (const std::exception&) {
    // an unreadable manifest lists nothing
  }
  return [names](const std::string& n) { return names.count(n) > 0; };
}

}  // namespace rs
