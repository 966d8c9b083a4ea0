// What the report commands share: the --size and --out arguments, the
// files a run reads (which no output may replace), and numbers in the
// reports' tables.
#pragma once

#include <initializer_list>
#include <optional>
#include <set>
#include <string>

#include "host/clip_stream.hpp"
#include "host/scene_file.hpp"
#include "output/output_dir.hpp"

namespace rs {

// The files a run of scene file `path` reads: the file, and the texture
// images and OBJ meshes it names (taken from its folder, as instantiate()
// takes them).
InputFiles scene_file_inputs(const std::string& path, const SceneDesc& desc);
// The same for a scene file not read yet: what it names if it can be read,
// else the file alone (reading it fails later with its own message).
InputFiles scene_file_inputs(const std::string& path);
// The image files the textures of `stream` were read from (Texture::source
// "file PATH"), for the images a triangle file names; `role` as
// InputFiles::add takes it ("a texture image that in.tri names").
InputFiles texture_file_inputs(const ClipStream& stream, const std::string& role);

}  // namespace rs

namespace rs::report {

// --size WxH, each side in 1..4096; false (with the error on stderr) otherwise.
bool parse_viewport(const std::string& size, int& width, int& height);

// The report's folder, written all or nothing: `files` are the names a
// report of this kind writes (with report.json listing the rest), made in
// `out`; a folder holding one of `inputs` is refused. False (with the error
// on stderr) when the folder cannot be used.
bool open_report_dir(std::optional<OutputDir>& out, const std::string& out_dir, const std::set<std::string>& files,
                     bool overwrite, const InputFiles& inputs = {});

// v to `digits` significant digits ("inf" for infinity).
std::string fmt_num(double v, int digits = 4);

// A markdown table's head: the columns ("| a | b |", an item may hold several
// columns joined by " | ") and the rule below them ("| --- | --- |").
std::string md_table_head(std::initializer_list<std::string> columns);

}  // namespace rs::report
