// SPDX-License-Identifier: GPL-3.0-or-later
// EncodePng with libpng: RGBA rows in, RGB or RGBA PNG out, into memory.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <string>
#include <vector>

#include "formats/image/internal.h"

namespace meshpress::formats::image {
namespace {

// libpng reports errors by longjmp to the setjmp in WriteRows. Between the two there are
// only C frames and this struct, so no destructor is skipped; the C++ work (growing the
// vector) happens in the callback, which turns an exception into png_error outside its
// catch block.
struct Sink {
  std::vector<std::uint8_t>* out;
  char error[128];  // a copy: libpng may format its message in a buffer of the failing frame
};

void Append(png_structp png, png_bytep data, png_size_t n) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  bool failed = false;
  try {
    sink->out->insert(sink->out->end(), data, data + n);
  } catch (...) {
    failed = true;
  }
  if (failed) png_error(png, "out of memory");
}

void Flush(png_structp) {}

void OnError(png_structp png, png_const_charp message) {
  Sink* sink = static_cast<Sink*>(png_get_error_ptr(png));
  std::snprintf(sink->error, sizeof sink->error, "%s", message != nullptr ? message : "failed");
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

// Writes the whole PNG; false (with sink.error set) when libpng fails. Every local is trivial
// and none is changed after setjmp.
bool WriteRows(png_structp png, png_infop info, const Pixels& p, bool opaque, Sink& sink) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &sink, &Append, &Flush);
  png_set_IHDR(png, info, p.width, p.height, 8, opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // zlib's default level: on the corpus textures level 9 took five times as long (1.6 s for
  // a 2048x2048 lightmap) for files 3-4 % smaller.
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  // RGB output from RGBA rows: libpng drops the fourth byte of every pixel.
  if (opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);
  const std::size_t row = std::size_t{p.width} * 4;
  for (std::uint32_t y = 0; y < p.height; ++y)
    png_write_row(png, const_cast<png_bytep>(p.rgba.data() + y * row));
  png_write_end(png, info);
  return true;
}

}  // namespace

Result<std::vector<std::uint8_t>> EncodePng(const Pixels& p) {
  if (p.width == 0 || p.height == 0)
    return InvalidInput("cannot encode an empty image (" + std::to_string(p.width) + "x" +
                        std::to_string(p.height) + ") as PNG");
  if (p.width > internal::kMaxDimension || p.height > internal::kMaxDimension)
    return InvalidInput("image of " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                        " pixels: a side is longer than " +
                        std::to_string(internal::kMaxDimension));
  if (p.rgba.size() != std::size_t{p.width} * p.height * 4)
    return InvalidInput("pixel buffer of " + std::to_string(p.rgba.size()) + " bytes for a " +
                        std::to_string(p.width) + "x" + std::to_string(p.height) + " RGBA image (" +
                        std::to_string(std::size_t{p.width} * p.height * 4) + " bytes)");
  bool opaque = true;
  for (std::size_t i = 3; i < p.rgba.size(); i += 4)
    if (p.rgba[i] != 255) {
      opaque = false;
      break;
    }

  std::vector<std::uint8_t> out;
  Sink sink{&out, "failed"};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, &OnError, &OnWarning);
  if (png == nullptr) return Status(ErrorCode::kProcessing, "libpng: cannot start a PNG");
  png_infop info = png_create_info_struct(png);
  const bool ok = info != nullptr && WriteRows(png, info, p, opaque, sink);
  png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
  if (!ok) return Status(ErrorCode::kProcessing, std::string("libpng: ") + sink.error);
  return out;
}

}  // namespace meshpress::formats::image
