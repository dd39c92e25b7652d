#include "cellmap/kit/image_io.hpp"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "cellmap/error.hpp"

namespace cellmap::kit {

std::vector<unsigned char> read_file_bytes(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw Error(what + ": cannot open");
  const auto size = static_cast<std::size_t>(in.tellg());
  std::vector<unsigned char> bytes(size);
  in.seekg(0);
  if (size && !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    throw Error(what + ": read failed");
  return bytes;
}

namespace {

// Netpbm header: magic, then three integers separated by whitespace and #-comments, then one whitespace byte.
struct PgmHeader {
  ImageSize size;
  int maxval = 0;
  std::size_t data_offset = 0;
};

PgmHeader parse_pgm_header(const unsigned char* d, std::size_t n, const std::string& what) {
  if (n < 2 || d[0] != 'P' || d[1] != '5') throw Error(what + ": not a binary PGM (magic is not P5)");
  std::size_t i = 2;
  long values[3] = {0, 0, 0};
  const char* names[3] = {"width", "height", "maxval"};
  for (int k = 0; k < 3; ++k) {
    for (;;) {
      while (i < n && std::isspace(d[i])) ++i;
      if (i < n && d[i] == '#') {
        while (i < n && d[i] != '\n') ++i;
        continue;
      }
      break;
    }
    if (i >= n || !std::isdigit(d[i])) throw Error(fmt::format("{}: PGM header: {} missing", what, names[k]));
    long v = 0;
    while (i < n && std::isdigit(d[i])) {
      v = v * 10 + (d[i] - '0');
      if (v > 1000000) throw Error(fmt::format("{}: PGM header: {} too large", what, names[k]));
      ++i;
    }
    values[k] = v;
  }
  if (i >= n || !std::isspace(d[i])) throw Error(what + ": PGM header: no whitespace after maxval");
  PgmHeader h;
  h.size = {static_cast<int>(values[0]), static_cast<int>(values[1])};
  h.maxval = static_cast<int>(values[2]);
  h.data_offset = i + 1;
  if (h.size.width <= 0 || h.size.height <= 0)
    throw Error(fmt::format("{}: PGM header: size {}x{}", what, h.size.width, h.size.height));
  if (h.maxval <= 0 || h.maxval > 65535) throw Error(fmt::format("{}: PGM header: maxval {}", what, h.maxval));
  return h;
}

}  // namespace

ImageSize decode_pgm(const unsigned char* d, std::size_t n, const std::string& what, std::vector<std::uint16_t>& out,
                     ImageSize expect) {
  const PgmHeader h = parse_pgm_header(d, n, what);
  check_depth_image(h.size, what, expect, false);
  const std::size_t pixels = static_cast<std::size_t>(h.size.width) * h.size.height;
  const std::size_t bytes_per = h.maxval > 255 ? 2 : 1;
  const std::size_t have = n - h.data_offset;
  if (have < pixels * bytes_per)
    throw Error(fmt::format("{}: truncated: {} of {} pixel bytes ({}x{}, maxval {})", what, have, pixels * bytes_per,
                            h.size.width, h.size.height, h.maxval));
  out.resize(pixels);
  const unsigned char* p = d + h.data_offset;
  if (bytes_per == 2) {
    for (std::size_t i = 0; i < pixels; ++i)
      out[i] = static_cast<std::uint16_t>((p[2 * i] << 8) | p[2 * i + 1]);
  } else {
    for (std::size_t i = 0; i < pixels; ++i) out[i] = p[i];
  }
  return {h.size.width, h.size.height, h.maxval};
}

// The first `bytes` of a file (fewer when it is shorter): enough for a header, so a size is checked before the
// pixels are read.
static std::vector<unsigned char> file_head(const std::filesystem::path& file, const std::string& what, std::size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(what + ": cannot open");
  std::vector<unsigned char> head(bytes);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

ImageSize pgm_size(const std::filesystem::path& file, const std::string& what) {
  const auto head = file_head(file, what, 512);
  return parse_pgm_header(head.data(), head.size(), what).size;
}

namespace {

struct PngSource {
  const unsigned char* data;
  std::size_t size;
  std::size_t pos;
  char error[256];
};

void png_error_fn(png_structp png, png_const_charp msg) {
  auto* src = static_cast<PngSource*>(png_get_error_ptr(png));
  std::snprintf(src->error, sizeof(src->error), "%s", msg);
  png_longjmp(png, 1);
}
void png_warning_fn(png_structp, png_const_charp) {}

void png_read_fn(png_structp png, png_bytep out, png_size_t len) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (src->pos + len > src->size) png_error(png, "truncated (file ends inside the image data)");
  std::memcpy(out, src->data + src->pos, len);
  src->pos += len;
}

bool png_pixels_supported(PngPixels want, int colour, int depth) {
  if (want == PngPixels::bgra8_words) return colour == PNG_COLOR_TYPE_RGB_ALPHA && depth == 8;
  return colour == PNG_COLOR_TYPE_GRAY && (depth == 16 || depth == 8);
}

bool little_endian() {
  const std::uint16_t one = 1;
  return *reinterpret_cast<const unsigned char*>(&one) == 1;
}

// libpng reports errors by longjmp: nothing in this frame may need a destructor, so the caller owns all memory.
// Returns 0 on success, 1 on a libpng error, 2 on an unsupported format (message in src->error).
int png_decode_raw(PngSource* src, bool header_only, PngPixels want, int* w, int* h, int* depth, int* colour,
                   std::uint16_t* pixels, std::size_t capacity) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, src, png_error_fn, png_warning_fn);
  if (!png) return 1;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return 1;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return 1;
  }
  png_set_read_fn(png, src, png_read_fn);
  png_read_info(png, info);
  *w = static_cast<int>(png_get_image_width(png, info));
  *h = static_cast<int>(png_get_image_height(png, info));
  *depth = png_get_bit_depth(png, info);
  *colour = png_get_color_type(png, info);
  if (header_only || !pixels) {
    png_destroy_read_struct(&png, &info, nullptr);
    return 0;
  }
  const std::size_t words_per_pixel = want == PngPixels::bgra8_words ? 2 : 1;
  if (!png_pixels_supported(want, *colour, *depth) ||
      static_cast<std::size_t>(*w) * static_cast<std::size_t>(*h) * words_per_pixel > capacity) {
    png_destroy_read_struct(&png, &info, nullptr);
    return 2;
  }
  if (want == PngPixels::bgra8_words) {
    png_set_bgr(png);
  } else if (*depth == 16) {
    if (little_endian()) png_set_swap(png);
  } else {
    png_set_expand_16(png);  // widens 8-bit grey to 16 bits, v -> v * 257
  }
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  for (int pass = passes; pass > 0; --pass)
    for (int y = 0; y < *h; ++y)
      png_read_row(png, reinterpret_cast<png_bytep>(pixels + static_cast<std::size_t>(y) * *w * words_per_pixel),
                   nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return 0;
}

// Deflate encodes a run of at most 258 bytes in at least 2 bits: no zlib stream expands more than 1032-fold.
constexpr double kDeflateMaxRatio = 1032;

// A header whose pixels the file cannot hold even at deflate's largest ratio is refused before any allocation
// (a 100000 x 100000 header over a few hundred bytes asked for 20 GB).
void check_png_fits(int w, int h, int depth, int colour, std::uintmax_t file_bytes, const std::string& what) {
  const int samples = colour == PNG_COLOR_TYPE_RGB_ALPHA ? 4 : colour == PNG_COLOR_TYPE_RGB ? 3
                      : colour == PNG_COLOR_TYPE_GRAY_ALPHA ? 2 : 1;
  const double bytes = static_cast<double>(w) * h * samples * std::max(depth, 8) / 8;
  if (bytes > kDeflateMaxRatio * static_cast<double>(file_bytes))
    throw Error(fmt::format("{}: PNG header says {}x{} ({:.0f} bytes of pixels), more than its {} bytes can hold "
                            "(deflate expands at most 1032:1): a damaged or forged header",
                            what, w, h, bytes, file_bytes));
}

}  // namespace

ImageSize decode_png(const unsigned char* data, std::size_t size, const std::string& what,
                     std::vector<std::uint16_t>& out, PngPixels pixels, ImageSize expect) {
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) throw Error(what + ": not a PNG (bad signature)");
  PngSource src{data, size, 0, {0}};
  int w = 0, h = 0, depth = 0, colour = 0;
  if (png_decode_raw(&src, true, pixels, &w, &h, &depth, &colour, nullptr, 0) != 0)
    throw Error(fmt::format("{}: corrupt PNG: {}", what, src.error));
  if (!png_pixels_supported(pixels, colour, depth))
    throw Error(fmt::format("{}: expected {}, got colour type {} with {} bits", what,
                            pixels == PngPixels::bgra8_words ? "an 8-bit BGRA PNG" : "a greyscale 16-bit depth PNG",
                            colour, depth));
  check_depth_image({w, h}, what, expect, false);
  check_png_fits(w, h, depth, colour, size, what);
  out.assign(static_cast<std::size_t>(w) * h * (pixels == PngPixels::bgra8_words ? 2 : 1), 0);
  src = PngSource{data, size, 0, {0}};
  if (png_decode_raw(&src, false, pixels, &w, &h, &depth, &colour, out.data(), out.size()) != 0)
    throw Error(fmt::format("{}: corrupt PNG: {}", what, src.error));
  if (pixels == PngPixels::bgra8_words && !little_endian())
    for (auto& v : out) v = static_cast<std::uint16_t>((v >> 8) | (v << 8));
  return {w, h, (1 << depth) - 1};
}

namespace {

void png_write_fn(png_structp png, png_bytep data, png_size_t len) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + len);
}
void png_flush_fn(png_structp) {}

// As png_decode_raw: no destructor may live in this frame (longjmp); the caller owns `out` and the rows.
bool png_encode_raw(std::vector<unsigned char>* out, int w, int h, int filter, const unsigned char* bytes,
                    char* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    std::snprintf(error, 64, "libpng could not write the image");
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, png_write_fn, png_flush_fn);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filter);
  png_write_info(png, info);
  png_set_bgr(png);
  for (int y = 0; y < h; ++y)
    png_write_row(png, const_cast<png_bytep>(bytes + static_cast<std::size_t>(y) * w * 4));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::vector<unsigned char> encode_png_bgra8_words(int width, int height, const std::uint16_t* words, int filter) {
  const std::size_t n = static_cast<std::size_t>(width) * height * 2;
  std::vector<unsigned char> bytes(n * 2);
  for (std::size_t i = 0; i < n; ++i) {
    bytes[2 * i] = static_cast<unsigned char>(words[i] & 0xff);
    bytes[2 * i + 1] = static_cast<unsigned char>(words[i] >> 8);
  }
  std::vector<unsigned char> out;
  out.reserve(n);
  char error[64] = "libpng could not start";
  if (!png_encode_raw(&out, width, height, filter, bytes.data(), error)) throw Error(std::string("PNG: ") + error);
  return out;
}

ImageSize png_size(const std::filesystem::path& file, const std::string& what) {
  auto head = file_head(file, what, 4096);
  if (head.size() < 8 || png_sig_cmp(head.data(), 0, 8) != 0) throw Error(what + ": not a PNG (bad signature)");
  PngSource src{head.data(), head.size(), 0, {0}};
  int w = 0, h = 0, depth = 0, colour = 0;
  if (png_decode_raw(&src, true, PngPixels::grey, &w, &h, &depth, &colour, nullptr, 0) != 0)
    throw Error(fmt::format("{}: corrupt PNG: {}", what, src.error));
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  check_png_fits(w, h, depth, colour, ec ? head.size() : bytes, what);
  return {w, h};
}

void check_depth_image(const ImageSize& got, const std::string& what, ImageSize expect, bool sixteen_bit) {
  if (expect.width && (got.width != expect.width || got.height != expect.height))
    throw Error(fmt::format("{}: image is {}x{}, expected {}x{}", what, got.width, got.height, expect.width,
                            expect.height));
  if (sixteen_bit && got.maxval <= 255)
    throw Error(fmt::format("{}: an 8-bit image (maxval {}), not a 16-bit depth frame (maxval 65535)", what,
                            got.maxval));
}

void load_depth_image(const std::filesystem::path& file, const std::string& what, ImageSize expect,
                      std::vector<std::uint16_t>& out, bool sixteen_bit) {
  const auto bytes = read_file_bytes(file, what);
  const std::string ext = file.extension().string();
  ImageSize got;
  if (ext == ".png" || ext == ".PNG") got = decode_png(bytes.data(), bytes.size(), what, out, PngPixels::grey, expect);
  else got = decode_pgm(bytes.data(), bytes.size(), what, out, expect);
  check_depth_image(got, what, expect, sixteen_bit);
}

std::vector<unsigned char> encode_pgm16(int width, int height, const std::vector<std::uint16_t>& pixels) {
  const std::string head = fmt::format("P5\n{} {}\n65535\n", width, height);
  std::vector<unsigned char> out(head.begin(), head.end());
  out.reserve(head.size() + pixels.size() * 2);
  for (auto v : pixels) {
    out.push_back(static_cast<unsigned char>(v >> 8));
    out.push_back(static_cast<unsigned char>(v & 0xFF));
  }
  return out;
}

void write_pgm16(const std::filesystem::path& file, int width, int height, const std::vector<std::uint16_t>& pixels) {
  const auto bytes = encode_pgm16(width, height, pixels);
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(file.string() + ": write failed");
}

void write_png16(const std::filesystem::path& file, int width, int height, const std::vector<std::uint16_t>& pixels) {
  png_image img;
  std::memset(&img, 0, sizeof(img));
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(width);
  img.height = static_cast<png_uint_32>(height);
  img.format = PNG_FORMAT_LINEAR_Y;  // 16-bit linear grey, written without gamma changes
  if (!png_image_write_to_file(&img, file.c_str(), 0, pixels.data(), 0, nullptr))
    throw Error(file.string() + ": PNG write failed: " + img.message);
}

}  // namespace cellmap::kit
