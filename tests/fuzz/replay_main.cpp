// The main() of a fuzz target's replay (CTest fuzz_replay.<target>), in every build, without
// libFuzzer: each input file named on the command line, or found in a folder named there (in
// name order), goes once through the target's LLVMFuzzerTestOneInput. A folder that does not
// exist has nothing to replay (tests/fuzz/regressions/<target>/ until the target's first
// finding). A crash, a sanitizer report or an exception the target lets escape ends the process,
// so the test fails; the input that did it is the last one named on the output.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs_of(const fs::path& arg) {
  std::vector<fs::path> files;
  if (fs::is_directory(arg)) {
    for (const fs::directory_entry& e : fs::directory_iterator(arg)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
  } else if (fs::exists(arg)) {
    files.push_back(arg);
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t replayed = 0;
  for (int a = 1; a < argc; ++a) {
    const std::vector<fs::path> files = inputs_of(argv[a]);
    for (const fs::path& file : files) {
      std::printf("replay %s\n", file.c_str());
      std::fflush(stdout);
      std::ifstream in(file, std::ios::binary);
      if (!in) {
        std::fprintf(stderr, "cannot read %s\n", file.c_str());
        return 1;
      }
      const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++replayed;
    }
    std::printf("%s: %zu inputs\n", argv[a], files.size());
  }
  std::printf("replayed %zu inputs\n", replayed);
  return 0;
}
