// Replays inputs through the fuzz target without libFuzzer (built with the normal compiler,
// run by ctest): every file given, or every file in the directories given, as fuzz inputs
// (first byte: the target). `--scenarios DIR` and `--campaigns DIR` take the .yaml files of
// DIR as plain scenario or campaign texts (the target byte is prepended). Exits non-zero on
// the first input that throws anything but the expected rejections (a crash or a sanitizer
// report ends the process by itself).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::pair<std::filesystem::path, std::string>> files;  // path, prefix byte
  for (int i = 1; i < argc; ++i) {
    std::string prefix;
    std::string arg = argv[i];
    if ((arg == "--scenarios" || arg == "--campaigns") && i + 1 < argc) {
      prefix = std::string(1, arg == "--scenarios" ? '\0' : '\2');
      arg = argv[++i];
    }
    const std::filesystem::path p(arg);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> in_dir;
      for (const auto& e : std::filesystem::recursive_directory_iterator(p)) {
        if (e.is_regular_file() && (prefix.empty() || e.path().extension() == ".yaml"))
          in_dir.push_back(e.path());
      }
      std::sort(in_dir.begin(), in_dir.end());
      for (const auto& f : in_dir) files.emplace_back(f, prefix);
    } else {
      files.emplace_back(p, prefix);
    }
  }
  for (const auto& [f, prefix] : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes = prefix + std::string((std::istreambuf_iterator<char>(in)),
                                                   std::istreambuf_iterator<char>());
    try {
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: uncaught %s\n", f.string().c_str(), e.what());
      return 1;
    }
  }
  std::printf("%zu inputs replayed\n", files.size());
  return files.empty() ? 1 : 0;
}
