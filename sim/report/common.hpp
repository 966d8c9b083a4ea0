// What the report commands share: the --size and --out arguments, and
// numbers in the reports' tables.
#pragma once

#include <initializer_list>
#include <optional>
#include <set>
#include <string>

#include "output/output_dir.hpp"

namespace rs::report {

// --size WxH, each side in 1..4096; false (with the error on stderr) otherwise.
bool parse_viewport(const std::string& size, int& width, int& height);

// The report's folder, written all or nothing: `files` are the names a
// report of this kind writes (with report.json listing the rest), made in
// `out`. False (with the error on stderr) when the folder cannot be used.
bool open_report_dir(std::optional<OutputDir>& out, const std::string& out_dir, const std::set<std::string>& files,
                     bool overwrite);

// v to `digits` significant digits ("inf" for infinity).
std::string fmt_num(double v, int digits = 4);

// A markdown table's head: the columns ("| a | b |", an item may hold several
// columns joined by " | ") and the rule below them ("| --- | --- |").
std::string md_table_head(std::initializer_list<std::string> columns);

}  // namespace rs::report
