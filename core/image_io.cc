#include "core/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <fstream>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/error.h"
#include "core/file_io.h"
#include "core/png_encode.h"

namespace lineseg {

namespace fs = std::filesystem;

namespace {

// True when a JPEG file's entropy-coded data ends without its EOI marker (FF D9) after the
// last start of scan (FF DA): libjpeg only warns on that ("premature end of JPEG file") and
// fills the missing rows, so OpenImageIO reports no error (a 1.8 KB JPEG cut in half was
// read without a word: ci/batch_load.py). Files ending in EOI (nearly all) cost one seek.
bool JpegTruncated(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[2] = {0, 0};
  if (!in.read(head, 2) || static_cast<unsigned char>(head[0]) != 0xFF ||
      static_cast<unsigned char>(head[1]) != 0xD8) {
    return false;  // not a JPEG: the decoder decides
  }
  in.seekg(-2, std::ios::end);
  char tail[2] = {0, 0};
  if (in.read(tail, 2) && static_cast<unsigned char>(tail[0]) == 0xFF &&
      static_cast<unsigned char>(tail[1]) == 0xD9) {
    return false;
  }
  // Trailing bytes after EOI (some cameras append data): look for EOI after the last SOS.
  in.clear();
  in.seekg(0, std::ios::beg);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t sos = bytes.rfind("\xFF\xDA");
  if (sos == std::string::npos) return true;  // no scan at all
  return bytes.find("\xFF\xD9", sos) == std::string::npos;
}

}  // namespace

cv::Mat ReadImage(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("image not found: " + path.string());
  if (fs::is_directory(path, ec)) {
    throw Error("expected an image file, found a folder: " + path.string());
  }
  // Alpha is read as stored (unassociated), so that dropping it leaves the colours as they
  // are; OpenImageIO would otherwise premultiply them by alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) {
    throw Error("cannot read image " + path.string() + ": " + OIIO::geterror());
  }
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, c = spec.nchannels;
  if (w <= 0 || h <= 0 || c <= 0) throw Error("image " + path.string() + " is empty");
  if (static_cast<double>(w) * h > kMaxImagePixels) {
    const long limit_mp = static_cast<long>(kMaxImagePixels / 1e6);
    throw Error("image " + path.string() + " is " + std::to_string(w) + "x" + std::to_string(h) +
                ", above the input limit of " + std::to_string(limit_mp) + " megapixels");
  }
  if (c > kMaxImageChannels) {
    throw Error("image " + path.string() + " has " + std::to_string(c) +
                " channels, above the limit of " + std::to_string(kMaxImageChannels));
  }
  const bool wide = spec.format.size() > 1;
  OIIO::TypeDesc type = wide ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  cv::Mat raw(h, w, CV_MAKETYPE(wide ? CV_16U : CV_8U, c));
  // A truncated or corrupt file may decode "successfully" with an error recorded (libjpeg
  // fills the missing rows): has_error() catches that too.
  const bool read = in->read_image(0, 0, 0, c, type, raw.data);
  const std::string error = in->geterror();
  if (!read || !error.empty()) {
    throw Error("cannot decode image " + path.string() + ": " +
                (error.empty() ? std::string("unknown decoder error") : error.substr(0, 300)));
  }
  in->close();
  if (JpegTruncated(path)) {
    throw Error("cannot decode image " + path.string() +
                ": the JPEG data ends before its end marker (truncated file)");
  }
  cv::Mat out;
  switch (c) {
    case 1: out = raw; break;
    case 2: cv::extractChannel(raw, out, 0); break;
    case 3: cv::cvtColor(raw, out, cv::COLOR_RGB2BGR); break;
    case 4: cv::cvtColor(raw, out, cv::COLOR_RGBA2BGRA); break;
    default: {
      // More than 4 channels: keep the first three as colour.
      std::vector<cv::Mat> planes;
      cv::split(raw, planes);
      planes.resize(3);
      cv::merge(planes, out);
      cv::cvtColor(out, out, cv::COLOR_RGB2BGR);
    }
  }
  return out;
}

cv::Mat ToBgr8(const cv::Mat& image) {
  cv::Mat eight;
  if (image.depth() == CV_8U) {
    eight = image;
  } else if (image.depth() == CV_16U) {
    image.convertTo(eight, CV_8U, 255.0 / 65535.0);
  } else {
    image.convertTo(eight, CV_8U, 255.0);
  }
  cv::Mat out;
  switch (eight.channels()) {
    case 1: cv::cvtColor(eight, out, cv::COLOR_GRAY2BGR); break;
    case 3: out = eight; break;
    case 4: cv::cvtColor(eight, out, cv::COLOR_BGRA2BGR); break;
    default: throw Error("unsupported channel count " + std::to_string(eight.channels()));
  }
  return out;
}

void WriteImage(const fs::path& path, const cv::Mat& image, int jpeg_quality) {
  if (image.empty()) throw Error("refusing to write an empty image to " + path.string());
  if (image.depth() != CV_8U && image.depth() != CV_16U) {
    throw Error("WriteImage: only 8 and 16 bit images are written (" + path.string() + ")");
  }
  EnsureWritableDirectory(path.parent_path());
  if (LowercaseExtension(path) == ".png" && image.channels() != 2) {
    // PNG through libdeflate (core/png_encode.h): the same samples as OIIO's encoder wrote,
    // a fraction of the time (issue 15, bench/render_parts_bench "files").
    WriteFileAtomic(path, EncodePng(image.isContinuous() ? image : image.clone()));
    return;
  }
  cv::Mat rgb;
  switch (image.channels()) {
    case 1: rgb = image; break;
    case 3: cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGBA); break;
    default: throw Error("WriteImage: unsupported channel count for " + path.string());
  }
  if (!rgb.isContinuous()) rgb = rgb.clone();
  const OIIO::TypeDesc type =
      image.depth() == CV_16U ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(rgb.cols, rgb.rows, rgb.channels(), type);
  spec.attribute("CompressionQuality", jpeg_quality);
  spec.attribute("Software", "lineseg");
  // Colours as given (unassociated alpha), as ReadImage reads them back.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  // Encoded into memory, then written by WriteFileAtomic (temporary name, every write
  // checked, then renamed): a full disk fails the call instead of leaving a truncated file.
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  auto out = OIIO::ImageOutput::create(path.string(), &proxy);
  if (!out || !out->supports("ioproxy")) {
    throw Error("cannot write image " + path.string() + ": no in-memory encoder for " +
                path.extension().string() + " (" + OIIO::geterror() + ")");
  }
  if (!out->open(path.string(), spec) || !out->write_image(type, rgb.data) || !out->close()) {
    throw Error("cannot encode image " + path.string() + ": " + out->geterror());
  }
  out.reset();
  WriteFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace lineseg
