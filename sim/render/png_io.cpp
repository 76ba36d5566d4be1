#include "sim/render/png_io.hpp"

#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

namespace bipednav::sim::render {
namespace {

// libpng reports errors by longjmp; these helpers keep only trivially destructible state in the
// frames that call setjmp and return false on any libpng error.
bool WriteRows(std::FILE* file, int width, int height, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReader() {
    if (png != nullptr) png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
  }
};

// Reads the header and sets the RGB8 transforms; fills width/height.
bool ReadHeader(PngReader* r, std::FILE* file, png_uint_32* width, png_uint_32* height) {
  if (setjmp(png_jmpbuf(r->png))) return false;
  png_init_io(r->png, file);
  png_read_info(r->png, r->info);
  const png_byte color = png_get_color_type(r->png, r->info);
  if (png_get_bit_depth(r->png, r->info) == 16) png_set_strip_16(r->png);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(r->png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) {
    png_set_expand_gray_1_2_4_to_8(r->png);
    png_set_gray_to_rgb(r->png);
  }
  if (color & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(r->png);
  if (png_get_valid(r->png, r->info, PNG_INFO_tRNS)) png_set_strip_alpha(r->png);
  png_set_interlace_handling(r->png);
  png_read_update_info(r->png, r->info);
  *width = png_get_image_width(r->png, r->info);
  *height = png_get_image_height(r->png, r->info);
  return png_get_rowbytes(r->png, r->info) == static_cast<png_size_t>(*width) * 3;
}

bool ReadBody(PngReader* r, png_bytep* rows) {
  if (setjmp(png_jmpbuf(r->png))) return false;
  png_read_image(r->png, rows);
  png_read_end(r->png, nullptr);
  return true;
}

}  // namespace

Result<bool> WritePng(const std::string& path, const RgbImage& image) {
  if (image.empty() || image.data.size() != image.ByteSize()) {
    return MakeError("WritePng: empty or inconsistent image for " + path);
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.data.data() + static_cast<std::size_t>(y) * image.width * 3);
  }
  // Atomic: written next to the target, then renamed over it, so a reader never sees half a file
  // and a failed write leaves any previous file untouched.
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (file == nullptr) return MakeError("WritePng: cannot open " + path + " for writing");
  const bool ok = WriteRows(file, image.width, image.height, rows.data());
  const bool closed = std::fclose(file) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    return MakeError("WritePng: libpng failed writing " + path);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return MakeError("WritePng: cannot move the image into place at " + path);
  }
  return true;
}

Result<RgbImage> ReadPng(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return MakeError("ReadPng: cannot open " + path);
  PngReader reader;
  reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (reader.png != nullptr) reader.info = png_create_info_struct(reader.png);
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  RgbImage image;
  bool ok = reader.info != nullptr && ReadHeader(&reader, file, &width, &height) && width > 0 &&
            height > 0;
  if (ok) {
    image = RgbImage(static_cast<int>(width), static_cast<int>(height));
    std::vector<png_bytep> rows(height);
    for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.data.data() + y * width * 3;
    ok = ReadBody(&reader, rows.data());
  }
  std::fclose(file);
  if (!ok) return MakeError("ReadPng: " + path + " is not a readable PNG");
  return image;
}

}  // namespace bipednav::sim::render
