// A main() for the fuzz targets when they are built without libFuzzer (GCC, the normal build):
// runs every file named on the command line, or every file in a named directory, through
// LLVMFuzzerTestOneInput once. That makes the checked-in corpus a regression test of every
// build, sanitizers or not.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int a = 1; a < argc; ++a)
  {
    const fs::path path(argv[a]);
    if (fs::is_directory(path))
    {
      for (const auto& entry : fs::directory_iterator(path))
      {
        if (entry.is_regular_file())
        {
          files.push_back(entry.path());
        }
      }
    }
    else
    {
      files.push_back(path);
    }
  }
  for (const fs::path& file : files)
  {
    std::ifstream stream(file, std::ios::binary);
    if (!stream)
    {
      std::fprintf(stderr, "cannot read %s\n", file.c_str());
      return 1;
    }
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "running %s (%zu bytes)\n", file.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::fprintf(stderr, "%zu inputs passed\n", files.size());
  return 0;
}
