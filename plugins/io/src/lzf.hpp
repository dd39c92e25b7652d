#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cellmap::io {

// LZF (Marc Lehmann's format, as PCD binary_compressed uses it). A control byte below 32 starts a run of
// ctrl+1 literals; otherwise its top 3 bits are the match length minus 2 (7: one more length byte follows)
// and its low 5 bits with the next byte the distance minus 1 (up to 8192 back).

// Decompresses exactly into out[0, out_len). Returns the bytes produced, or -1 with `error` set when the
// stream is corrupt (reference before the start, output overflow, cut-off control).
long lzf_decompress(const std::uint8_t* in, std::size_t in_len, std::uint8_t* out, std::size_t out_len,
                    std::string& error);

// Appends the compressed form of in[0, n) to `out`; returns the compressed size.
std::size_t lzf_compress(const std::uint8_t* in, std::size_t n, std::vector<std::uint8_t>& out);

}  // namespace cellmap::io
