#include "report/common.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "output/stats.hpp"

namespace rs {

namespace {

// A path in a scene file, from the file's folder unless absolute (as
// instantiate() resolves it).
std::string from_folder(const std::string& base, const std::string& file) {
  const std::filesystem::path p(file);
  return base.empty() || p.is_absolute() ? file : (std::filesystem::path(base) / p).string();
}

}  // namespace

InputFiles scene_file_inputs(const std::string& path, const SceneDesc& desc) {
  InputFiles in;
  in.add(path, "the --scene file this run reads");
  for (const TextureDesc& t : desc.textures)
    if (t.kind == TextureDesc::Kind::File) in.add(from_folder(desc.base_dir, t.file), "a texture image that the scene file " + path + " names");
  for (const ObjectDesc& o : desc.objects)
    if (o.geometry.kind == GeometryDesc::Kind::Mesh)
      in.add(from_folder(desc.base_dir, o.geometry.mesh.file), "a mesh that the scene file " + path + " names");
  return in;
}

InputFiles scene_file_inputs(const std::string& path) {
  try {
    return scene_file_inputs(path, load_scene_file(path));
  } catch (const std::exception&) {
    InputFiles in;
    in.add(path, "the --scene file this run reads");
    return in;
  }
}

InputFiles texture_file_inputs(const ClipStream& stream, const std::string& role) {
  InputFiles in;
  for (const auto& t : stream.textures) {
    if (!t || t->source.rfind("file ", 0) != 0) continue;
    std::string file = t->source.substr(5);
    const size_t lv = file.rfind(" levels=");
    if (lv != std::string::npos && lv + 8 < file.size() &&
        file.find_first_not_of("0123456789", lv + 8) == std::string::npos)
      file.resize(lv);
    in.add(file, role);
  }
  return in;
}

}  // namespace rs

namespace rs::report {

bool parse_viewport(const std::string& size, int& width, int& height) {
  char x = 0;
  std::istringstream in(size);
  if (!(in >> width >> x >> height) || x != 'x' || !in.eof() || width < 1 || height < 1 || width > 4096 ||
      height > 4096) {
    std::cerr << "rastersim: error: --size " << size << ": want WxH with each side in 1..4096\n";
    return false;
  }
  return true;
}

bool open_report_dir(std::optional<OutputDir>& out, const std::string& out_dir, const std::set<std::string>& files,
                     bool overwrite, const InputFiles& inputs) {
  namespace fs = std::filesystem;
  try {
    out.emplace(out_dir, files_of_earlier_run(fs::absolute(out_dir).lexically_normal(), "report.json", files),
                overwrite, inputs);
    return true;
  } catch (const OutputPathError& e) {
    std::cerr << "rastersim: error: --out " << out_dir << ": " << e.what() << "\n";
    return false;
  }
}

std::string md_table_head(std::initializer_list<std::string> columns) {
  std::string head = "|", rule = "|";
  for (const std::string& c : columns) {
    head += " " + c + " |";
    rule += " --- |";
    for (size_t i = c.find(" | "); i != std::string::npos; i = c.find(" | ", i + 1)) rule += " --- |";
  }
  return head + "\n" + rule + "\n";
}

std::string fmt_num(double v, int digits) {
  if (std::isinf(v)) return "inf";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace rs::report
