// PNG per ISO/IEC 15948 (W3C PNG, 2nd ed.): the chunks IHDR, IDAT…, IEND; the zlib stream of all
// IDATs inflates to one filter-type byte plus the raw bytes of each row; filters 0–4 (§9.2) are
// undone in place, Paeth as the standard's predictor.
#include "png_image.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace tpn::browser {
namespace {

std::uint32_t BigEndian32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

std::uint8_t Paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<std::uint8_t>(pa <= pb && pa <= pc ? a : (pb <= pc ? b : c));
}

// Undoes the filter of each row of `raw` (stride bytes plus the filter byte) in place.
void Unfilter(std::vector<std::uint8_t>& raw, std::size_t rows, std::size_t stride, std::size_t bpp,
              const std::string& where) {
  for (std::size_t y = 0; y < rows; ++y) {
    std::uint8_t* line = &raw[y * (stride + 1) + 1];
    const std::uint8_t* prev = y > 0 ? &raw[(y - 1) * (stride + 1) + 1] : nullptr;
    const std::uint8_t filter = line[-1];
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= bpp ? line[x - bpp] : 0;
      const int b = prev != nullptr ? prev[x] : 0;
      const int c = prev != nullptr && x >= bpp ? prev[x - bpp] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          break;
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4:
          predictor = Paeth(a, b, c);
          break;
        default:
          throw std::runtime_error(where + ": unknown row filter " + std::to_string(filter));
      }
      line[x] = static_cast<std::uint8_t>(line[x] + predictor);
    }
  }
}

}  // namespace

RgbImage ReadPng(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(where + ": cannot read");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || !std::equal(std::begin(kSignature), std::end(kSignature), bytes.begin()))
    throw std::runtime_error(where + ": not a PNG file");
  RgbImage image;
  std::size_t channels = 0;
  std::vector<std::uint8_t> compressed;
  for (std::size_t at = 8; at + 12 <= bytes.size();) {
    const std::uint32_t length = BigEndian32(&bytes[at]);
    if (at + 12 + length > bytes.size()) throw std::runtime_error(where + ": truncated chunk");
    const std::uint8_t* type = &bytes[at + 4];
    const std::uint8_t* data = type + 4;
    const auto crc = static_cast<std::uint32_t>(crc32(0L, type, length + 4));
    if (crc != BigEndian32(data + length)) throw std::runtime_error(where + ": chunk CRC mismatch");
    const std::string name(type, type + 4);
    if (name == "IHDR") {
      image.width = static_cast<int>(BigEndian32(data));
      image.height = static_cast<int>(BigEndian32(data + 4));
      const int depth = data[8], colour = data[9], interlace = data[12];
      if (depth != 8 || (colour != 2 && colour != 6) || interlace != 0)
        throw std::runtime_error(where + ": bit depth " + std::to_string(depth) + ", colour type " +
                                 std::to_string(colour) + ", interlace " +
                                 std::to_string(interlace) +
                                 "; expected 8-bit RGB or RGBA, not interlaced");
      channels = colour == 2 ? 3 : 4;
    } else if (name == "IDAT") {
      compressed.insert(compressed.end(), data, data + length);
    } else if (name == "IEND") {
      break;
    }
    at += 12 + length;
  }
  if (channels == 0 || image.width <= 0 || image.height <= 0)
    throw std::runtime_error(where + ": no valid IHDR chunk");
  const std::size_t stride = channels * static_cast<std::size_t>(image.width);
  const std::size_t rows = static_cast<std::size_t>(image.height);
  std::vector<std::uint8_t> raw((stride + 1) * rows);
  uLongf size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &size, compressed.data(), static_cast<uLong>(compressed.size())) !=
          Z_OK ||
      size != raw.size())
    throw std::runtime_error(where + ": image data does not inflate to " +
                             std::to_string(raw.size()) + " bytes");
  Unfilter(raw, rows, stride, channels, where);
  image.rgb.resize(3 * static_cast<std::size_t>(image.width) * rows);
  for (std::size_t y = 0; y < rows; ++y) {
    for (std::size_t x = 0; x < static_cast<std::size_t>(image.width); ++x) {
      const std::uint8_t* p = &raw[y * (stride + 1) + 1 + x * channels];
      std::uint8_t* q = &image.rgb[3 * (y * static_cast<std::size_t>(image.width) + x)];
      q[0] = p[0], q[1] = p[1], q[2] = p[2];
    }
  }
  return image;
}

}  // namespace tpn::browser
