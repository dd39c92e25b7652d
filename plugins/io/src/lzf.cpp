#include "lzf.hpp"

#include <cstring>
#include <fmt/format.h>

namespace cellmap::io {

long lzf_decompress(const std::uint8_t* in, std::size_t in_len, std::uint8_t* out, std::size_t out_len,
                    std::string& error) {
  const std::uint8_t* ip = in;
  const std::uint8_t* const in_end = in + in_len;
  std::uint8_t* op = out;
  std::uint8_t* const out_end = out + out_len;
  while (ip < in_end) {
    unsigned ctrl = *ip++;
    if (ctrl < 32) {
      const std::size_t run = ctrl + 1;
      if (static_cast<std::size_t>(in_end - ip) < run) {
        error = fmt::format("LZF literal run of {} bytes cut off at compressed byte {}", run, ip - in);
        return -1;
      }
      if (static_cast<std::size_t>(out_end - op) < run) {
        error = fmt::format("LZF data expands beyond the {} bytes the header gives", out_len);
        return -1;
      }
      std::memcpy(op, ip, run);
      op += run;
      ip += run;
    } else {
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_end) { error = "LZF length byte cut off"; return -1; }
        len += *ip++;
      }
      if (ip >= in_end) { error = "LZF back-reference cut off"; return -1; }
      const std::size_t dist = ((ctrl & 0x1fu) << 8) + *ip++ + 1;
      len += 2;
      if (dist > static_cast<std::size_t>(op - out)) {
        error = fmt::format("LZF back-reference {} bytes before the start of the data", dist);
        return -1;
      }
      if (static_cast<std::size_t>(out_end - op) < len) {
        error = fmt::format("LZF data expands beyond the {} bytes the header gives", out_len);
        return -1;
      }
      const std::uint8_t* ref = op - dist;
      if (dist >= len) {
        std::memcpy(op, ref, len);
        op += len;
      } else {
        // Overlapping copy repeats the last `dist` bytes: it must run forwards byte by byte.
        for (std::size_t k = 0; k < len; ++k) *op++ = *ref++;
      }
    }
  }
  return static_cast<long>(op - out);
}

namespace {
constexpr int kHashBits = 15;
inline std::uint32_t hash3(const std::uint8_t* p) {
  const std::uint32_t v = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
  return (v * 2654435761u) >> (32 - kHashBits);
}
}  // namespace

std::size_t lzf_compress(const std::uint8_t* in, std::size_t n, std::vector<std::uint8_t>& out) {
  const std::size_t start = out.size();
  out.reserve(start + n + n / 32 + 16);
  std::vector<std::uint32_t> table(std::size_t(1) << kHashBits, 0xffffffffu);
  constexpr std::size_t kMaxDist = 8192, kMaxLen = 264;

  std::size_t ctrl_pos = out.size();
  out.push_back(0);
  unsigned lit = 0;
  auto literal = [&](std::uint8_t b) {
    out.push_back(b);
    if (++lit == 32) {
      out[ctrl_pos] = 31;
      lit = 0;
      ctrl_pos = out.size();
      out.push_back(0);
    }
  };

  std::size_t i = 0;
  while (i + 2 < n) {
    const std::uint32_t h = hash3(in + i);
    const std::uint32_t ref = table[h];
    table[h] = static_cast<std::uint32_t>(i);
    if (ref != 0xffffffffu && i - ref <= kMaxDist && std::memcmp(in + ref, in + i, 3) == 0) {
      const std::size_t max_len = std::min(kMaxLen, n - i);
      std::size_t len = 3;
      while (len < max_len && in[ref + len] == in[i + len]) ++len;
      if (lit) out[ctrl_pos] = static_cast<std::uint8_t>(lit - 1);
      else out.pop_back();
      const std::size_t off = i - ref - 1;
      const std::size_t l = len - 2;
      if (l < 7) {
        out.push_back(static_cast<std::uint8_t>((l << 5) | (off >> 8)));
      } else {
        out.push_back(static_cast<std::uint8_t>((7u << 5) | (off >> 8)));
        out.push_back(static_cast<std::uint8_t>(l - 7));
      }
      out.push_back(static_cast<std::uint8_t>(off & 0xff));
      const std::size_t end = i + len;
      for (std::size_t k = i + 1; k < end && k + 2 < n; ++k) table[hash3(in + k)] = static_cast<std::uint32_t>(k);
      i = end;
      lit = 0;
      ctrl_pos = out.size();
      out.push_back(0);
    } else {
      literal(in[i++]);
    }
  }
  while (i < n) literal(in[i++]);
  if (lit) out[ctrl_pos] = static_cast<std::uint8_t>(lit - 1);
  else out.pop_back();
  return out.size() - start;
}

}  // namespace cellmap::io
