// Decoding the PNG screenshots that headless Chromium writes, with zlib: 8-bit RGB or RGBA, not
// interlaced (what `chromium --screenshot` produces). Anything else is rejected with a message
// rather than guessed at, so a change in Chromium's output shows up as a clear test failure.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace tpn::browser {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, rows top to bottom (alpha dropped)

  [[nodiscard]] std::array<std::uint8_t, 3> At(int x, int y) const {
    const auto* p = &rgb[3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                              static_cast<std::size_t>(x))];
    return {p[0], p[1], p[2]};
  }
};

// The image in `path`. Throws std::runtime_error naming the path and the problem for a file that
// cannot be read, is not a PNG, fails a chunk CRC, has another bit depth, colour type or
// interlacing, or whose image data does not inflate to the expected size.
RgbImage ReadPng(const std::filesystem::path& path);

}  // namespace tpn::browser
