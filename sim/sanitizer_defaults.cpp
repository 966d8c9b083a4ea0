// The sanitizers' default options, linked into every program of a
// RASTERSIM_SANITIZE build (CMakeLists.txt), so that a test fails on any
// report whoever starts the program (ctest, a test that runs rastersim as a
// child process, a developer). ASAN_OPTIONS and UBSAN_OPTIONS still override
// them.
//
// Exit code 70 (EX_SOFTWARE, an internal error): rastersim's own codes are 0,
// 1 (a bad input or a failed run) and 2 (bad usage), and a test that expects 1
// must not take a sanitizer's report for the error it provoked.

extern "C" {

// The first report ends the run; leaks are reported at exit.
const char* __asan_default_options() { return "halt_on_error=1:detect_leaks=1:exitcode=70"; }

// -fno-sanitize-recover=all already makes every check fatal; the stack shows
// where the undefined operation happened.
const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1:exitcode=70"; }

// LeakSanitizer's exit code when a leak is found.
const char* __lsan_default_options() { return "exitcode=70"; }

// What libraries keep on purpose until the process ends: fontconfig's
// configuration and font caches (cairo's text in PLplot's plots) and libltdl's
// handles of the PLplot drivers it opened.
const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\nleak:libltdl.so\n"; }

}
