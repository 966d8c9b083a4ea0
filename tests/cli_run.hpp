// Running a program as a user does, for the tests of the command line:
// shell quoting, and the output and exit code of a command run through popen.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace rs::test {

// `s` as one word for /bin/sh.
inline std::string q(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

struct Cmd {
  int code = -1;    // exit status, or 128 + the signal that ended it
  std::string out;  // stdout and stderr
};

// Reads a command started with popen to its end.
inline Cmd finish(FILE* p) {
  Cmd r;
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  return r;
}

// Runs `exe args` with stdout and stderr into one pipe.
inline Cmd run_program(const std::string& exe, const std::string& args) {
  return finish(::popen((q(exe) + " " + args + " 2>&1").c_str(), "r"));
}

// `exe args` killed after `limit_s` seconds if still running (exit 137
// then): a run that blocks on a FIFO, reads a device without end or works on
// a value it should have refused fails instead of hanging the suite.
inline Cmd run_limited(const std::string& exe, const std::string& args, int limit_s) {
  return run_program("timeout", "-s KILL " + std::to_string(limit_s) + " " + q(exe) + " " + args);
}

// The tests that run rastersim itself (tests/frames, tests/report) have its
// path from CMake as RASTERSIM_EXE.
#ifdef RASTERSIM_EXE
// `rastersim args`, ended after limit_s seconds as run_limited() ends a run.
inline Cmd rastersim(const std::string& args, int limit_s = 120) { return run_limited(RASTERSIM_EXE, args, limit_s); }
#endif

}  // namespace rs::test
