#include "core/png_encode.h"

#include <libdeflate.h>

#include <cstring>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace lineseg {
namespace {

void PutU32(uint32_t v, std::string* out) {
  const char b[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                     static_cast<char>(v >> 8), static_cast<char>(v)};
  out->append(b, 4);
}

// Appends one chunk: length, type, data, CRC-32 of type and data (PNG spec section 5.3).
void PutChunk(const char type[4], const std::string& data, std::string* out) {
  PutU32(static_cast<uint32_t>(data.size()), out);
  const size_t start = out->size();
  out->append(type, 4);
  out->append(data);
  PutU32(libdeflate_crc32(0, out->data() + start, out->size() - start), out);
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

std::string EncodePng(const cv::Mat& image, int level) {
  const int depth = image.depth(), channels = image.channels();
  if (image.empty() || (depth != CV_8U && depth != CV_16U) ||
      (channels != 1 && channels != 3 && channels != 4)) {
    throw Error("EncodePng: expected a non-empty 8 or 16 bit image of 1, 3 or 4 channels");
  }
  if (level < 0 || level > 12) throw Error("EncodePng: level must be in 0..12");
  const int w = image.cols, h = image.rows;
  const int bytes_per_sample = depth == CV_16U ? 2 : 1;
  const size_t bpp = static_cast<size_t>(channels) * bytes_per_sample;  // bytes per pixel
  const size_t row_bytes = bpp * w;

  // Scanlines in PNG order (RGB, RGBA, grey; 16-bit samples big-endian), each after its
  // filter byte. Filter "Up" (2) on every row but the first: one subtraction per byte, and
  // on rendered frames within 1% of libpng's adaptive choice in size.
  cv::Mat rgb;
  if (channels == 3) cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
  else if (channels == 4) cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGBA);
  else rgb = image;
  std::string raw((row_bytes + 1) * h, '\0');
  std::string current(row_bytes, '\0');
  for (int j = 0; j < h; ++j) {
    const uint8_t* in = rgb.ptr<uint8_t>(j);
    uint8_t* cur = reinterpret_cast<uint8_t*>(current.data());
    if (bytes_per_sample == 2) {
      for (size_t k = 0; k < row_bytes; k += 2) {
        cur[k] = in[k + 1];
        cur[k + 1] = in[k];
      }
    } else {
      std::memcpy(cur, in, row_bytes);
    }
    uint8_t* out = reinterpret_cast<uint8_t*>(raw.data()) + (row_bytes + 1) * j;
    if (j == 0) {
      out[0] = 0;
      std::memcpy(out + 1, cur, row_bytes);
    } else {
      // Up: minus the byte above, in PNG order (16-bit samples swapped as in this row).
      const uint8_t* up = rgb.ptr<uint8_t>(j - 1);
      out[0] = 2;
      if (bytes_per_sample == 2) {
        for (size_t k = 0; k < row_bytes; k += 2) {
          out[1 + k] = static_cast<uint8_t>(cur[k] - up[k + 1]);
          out[2 + k] = static_cast<uint8_t>(cur[k + 1] - up[k]);
        }
      } else {
        for (size_t k = 0; k < row_bytes; ++k) out[1 + k] = static_cast<uint8_t>(cur[k] - up[k]);
      }
    }
  }

  thread_local std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor;
  thread_local int compressor_level = -1;
  if (!compressor || compressor_level != level) {
    compressor.reset(libdeflate_alloc_compressor(level));
    compressor_level = level;
    if (!compressor) throw Error("EncodePng: cannot allocate a compressor");
  }
  std::string idat(libdeflate_zlib_compress_bound(compressor.get(), raw.size()), '\0');
  const size_t n =
      libdeflate_zlib_compress(compressor.get(), raw.data(), raw.size(), idat.data(), idat.size());
  if (n == 0) throw Error("EncodePng: compression failed");
  idat.resize(n);

  std::string ihdr;
  PutU32(static_cast<uint32_t>(w), &ihdr);
  PutU32(static_cast<uint32_t>(h), &ihdr);
  const char colour_type = channels == 1 ? 0 : channels == 3 ? 2 : 6;
  const char rest[5] = {static_cast<char>(8 * bytes_per_sample), colour_type, 0, 0, 0};
  ihdr.append(rest, 5);
  std::string png("\x89PNG\r\n\x1a\n", 8);
  PutChunk("IHDR", ihdr, &png);
  PutChunk("IDAT", idat, &png);
  PutChunk("IEND", "", &png);
  return png;
}

}  // namespace lineseg
