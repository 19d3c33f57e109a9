#include "fuzz_input.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace tpn::fuzz {
namespace {

std::filesystem::path& ScratchRoot() {
  static std::filesystem::path root;
  return root;
}

void RemoveScratch() {
  std::error_code ignored;
  std::filesystem::remove_all(ScratchRoot(), ignored);
}

// The folders of data/ that case and study files refer to, copied once.
std::filesystem::path MakeScratch() {
  std::filesystem::path& root = ScratchRoot();
  root = std::filesystem::temp_directory_path() / ("tpn-fuzz-" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  const std::filesystem::path data = std::filesystem::path(TPN_SOURCE_DIR) / "data";
  for (const char* folder : {"cases", "tires", "studies", "measurements", "textures"}) {
    std::filesystem::create_directories(root / folder);
    std::filesystem::copy(data / folder, root / folder, std::filesystem::copy_options::recursive);
  }
  std::atexit(RemoveScratch);
  return root;
}

}  // namespace

std::filesystem::path WriteScratchInput(std::string_view relative, const std::uint8_t* data,
                                        std::size_t size) {
  static const std::filesystem::path scratch = MakeScratch();
  std::filesystem::path path = scratch / relative;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  return path;
}

}  // namespace tpn::fuzz
