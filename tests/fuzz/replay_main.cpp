// The fuzz targets outside a libFuzzer build (GCC, no -fsanitize=fuzzer): a
// main that runs LLVMFuzzerTestOneInput once on each file named, or on each
// file of each folder named, as libFuzzer does when given files. So the
// corpus and the regression inputs run as tests of every build, and under
// the sanitizers in RASTERSIM_SANITIZE's.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

int replay(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", p.c_str());
    return 1;
  }
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
  std::fprintf(stderr, "running %s (%zu bytes)\n", p.c_str(), bytes.size());
  (void)LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int inputs = 0, failed = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg = argv[i];
    if (std::filesystem::is_directory(arg)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(arg))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) failed += replay(f), ++inputs;
    } else {
      failed += replay(arg), ++inputs;
    }
  }
  std::fprintf(stderr, "%d inputs run, %d unreadable\n", inputs, failed);
  return failed || inputs == 0 ? 1 : 0;
}
