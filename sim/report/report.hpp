// rastersim report NAME ...: reports that sweep the pipeline's knobs and
// write a Markdown report with tables, CSV files and PNG plots.
#pragma once

namespace rs::report {

// argv[1] is "report", argv[2] the report's name. Returns the exit code.
int report_main(int argc, char** argv);

// rastersim report error-vs-runtime (argv[0] is the report's name).
int error_vs_runtime(int argc, char** argv);

// rastersim report stability (argv[0] is the report's name): exits 0 when
// every case passes, 3 when RTL and model differ, 6 when a case fails its bound.
int stability(int argc, char** argv);

// rastersim report cycles (argv[0] is the report's name): exits 0, 3 when
// RTL and model differ, 6 when a saving costs cycles or changes the frame.
int cycles(int argc, char** argv);

}  // namespace rs::report
