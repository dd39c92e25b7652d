#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cellmap::kit {

struct ImageSize {
  int width = 0;
  int height = 0;
  int maxval = 0;  // largest sample the file can hold: PGM's maxval, PNG's 2^bit_depth - 1; 0 when not decoded
};

// The whole file; throws Error naming `what` when it cannot be read.
std::vector<unsigned char> read_file_bytes(const std::filesystem::path& file, const std::string& what);

// Both decoders check the header before they allocate a pixel: its size against `expect` (when non-zero: the ray
// table's or the intrinsics' size, "image is WxH, expected WxH") and against the bytes `data` holds, so a header
// claiming 10^10 pixels over a few bytes is one line, not an out-of-memory death.

// Binary PGM (P5). maxval above 255 means two bytes per sample, big-endian (the Netpbm rule, and what
// StreamRecorder writes); maxval up to 255 is widened. Throws Error "`what`: ..." for a bad header or short data.
ImageSize decode_pgm(const unsigned char* data, std::size_t size, const std::string& what,
                     std::vector<std::uint16_t>& out, ImageSize expect = {});

// What a PNG's pixels are read as.
enum class PngPixels {
  grey,         // 16-bit greyscale (8-bit greyscale is widened): one sample per pixel
  bgra8_words,  // 8-bit BGRA whose bytes are little-endian uint16 words, two per pixel (hl2ss's depth payload)
};

// A PNG through libpng. Throws Error "`what`: ..." when corrupt or not of the colour type `pixels` asks for, and
// when the header's size is more than the file's bytes can hold at deflate's largest ratio (1032:1).
// bgra8_words: `out` holds 2 * width * height words, the image's bytes in B, G, R, A order read two at a time.
ImageSize decode_png(const unsigned char* data, std::size_t size, const std::string& what,
                     std::vector<std::uint16_t>& out, PngPixels pixels = PngPixels::grey, ImageSize expect = {});
// The inverse of decode_png's bgra8_words: a width x height BGRA8 PNG of 2 * width * height words. `filter` is
// libpng's filter set (PNG_FILTER_PAETH, PNG_ALL_FILTERS, ...).
std::vector<unsigned char> encode_png_bgra8_words(int width, int height, const std::uint16_t* words, int filter);
// Only the header: size of the image, for readers that must know it before loading any frame; checked against
// the file's size as decode_png does.
ImageSize png_size(const std::filesystem::path& file, const std::string& what);
ImageSize pgm_size(const std::filesystem::path& file, const std::string& what);

// Decodes by extension (.png or .pgm) into `out`; checks the size against `expect` when it is non-zero, and
// (`sixteen_bit`) refuses an 8-bit image: a greyscale picture, not a depth frame.
void load_depth_image(const std::filesystem::path& file, const std::string& what, ImageSize expect,
                      std::vector<std::uint16_t>& out, bool sixteen_bit = false);
// Error "`what`: ..." when the decoded image is not `expect` in size or (`sixteen_bit`) holds 8-bit samples.
void check_depth_image(const ImageSize& got, const std::string& what, ImageSize expect, bool sixteen_bit);

// Writers, for tests, benchmarks and synthetic recordings.
std::vector<unsigned char> encode_pgm16(int width, int height, const std::vector<std::uint16_t>& pixels);
void write_pgm16(const std::filesystem::path& file, int width, int height, const std::vector<std::uint16_t>& pixels);
void write_png16(const std::filesystem::path& file, int width, int height, const std::vector<std::uint16_t>& pixels);

}  // namespace cellmap::kit
