// Coverage of the verilated models, collected across every model a process builds.
//
// In a build with RASTERSIM_COVERAGE (a Verilator --coverage build: line, branch, toggle and
// the RTL's named cover points), each owner of a verilated model (CoreSim, the unit benches'
// Units) hands its context to harvest() before the model goes. The counts add up per model
// name in the process, and at exit each model's points counted are one file,
// $RASTERSIM_COVERAGE_DIR/<model>-<pid>.dat, in Verilator's coverage format (what
// `verilator_coverage` merges and reports; ./run.sh coverage), and the first process to get
// there writes every point of the model, counted or not, to <model>-all.dat. One file a
// process, however many models it built: a campaign that builds thousands stays a few files.
//
// Without RASTERSIM_COVERAGE_DIR in the environment nothing is collected or written.
#pragma once

#include <string>

namespace rs::coverage {

// The folder the files go to, or empty: coverage is not collected.
const std::string& dir();

// A scratch file for one model's counts (in dir()), unique in the process.
std::string scratch_file(const std::string& model);

// Adds the points of `file` (as Verilator's VerilatedCovContext::write writes them) to the
// process's totals for `model`, and removes it. A file that cannot be read is reported on
// stderr once and skipped: coverage never ends a run.
void absorb(const std::string& model, const std::string& file);

// One point of a coverage file, `C '<key>' <count>`: its key and count; false for another line.
bool parse_point(const std::string& line, std::string& key, unsigned long long& count);

// Writes the files now and empties the totals (what the exit handler does; for the tests).
void write_now();

// The context's counts added to the process's totals, then zeroed (so that a model restarted
// and harvested again counts each clock once). Ctx is VerilatedContext: the template keeps
// Verilator's coverage header out of the builds without coverage.
template <typename Ctx>
void harvest(Ctx& ctx, const std::string& model) {
  if (dir().empty()) return;
  const std::string file = scratch_file(model);
  ctx.coveragep()->write(file.c_str());
  ctx.coveragep()->zero();
  absorb(model, file);
}

}  // namespace rs::coverage
