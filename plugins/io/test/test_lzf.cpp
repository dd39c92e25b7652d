// Our LZF against PCL's (pcl::lzfCompress/lzfDecompress) in both directions.
#include <gtest/gtest.h>
#include <pcl/io/lzf.h>

#include <cstring>
#include <random>

#include "lzf.hpp"

using namespace cellmap::io;

namespace {

std::vector<std::vector<std::uint8_t>> inputs() {
  std::mt19937 rng(7);
  std::vector<std::vector<std::uint8_t>> v;
  v.push_back({});
  v.push_back({42});
  v.push_back(std::vector<std::uint8_t>(100000, 0));  // long runs: overlapping back-references
  std::vector<std::uint8_t> noise(70001);
  for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
  v.push_back(noise);
  std::vector<std::uint8_t> text;
  while (text.size() < 200000) {
    const std::string w = "word" + std::to_string(rng() % 300) + " ";
    text.insert(text.end(), w.begin(), w.end());
  }
  v.push_back(text);
  std::vector<std::uint8_t> floats(4 * 50000);
  for (std::size_t i = 0; i < 50000; ++i) {
    const float f = 1.0f + 0.001f * static_cast<float>(i % 977);
    std::memcpy(&floats[4 * i], &f, 4);
  }
  v.push_back(floats);
  return v;
}

}  // namespace

TEST(Lzf, RoundTripsAndInteroperatesWithPcl) {
  for (const auto& in : inputs()) {
    SCOPED_TRACE(in.size());
    std::vector<std::uint8_t> z;
    lzf_compress(in.data(), in.size(), z);
    std::vector<std::uint8_t> out(in.size());
    std::string err;
    ASSERT_EQ(lzf_decompress(z.data(), z.size(), out.data(), out.size(), err), static_cast<long>(in.size())) << err;
    EXPECT_EQ(out, in);
    if (in.empty()) continue;
    // PCL decompresses ours...
    std::vector<char> pout(in.size());
    ASSERT_EQ(pcl::lzfDecompress(z.data(), static_cast<unsigned>(z.size()), pout.data(),
                                 static_cast<unsigned>(pout.size())),
              in.size());
    EXPECT_EQ(0, std::memcmp(pout.data(), in.data(), in.size()));
    // ...and we decompress PCL's.
    std::vector<char> pz(in.size() * 2 + 64);
    const unsigned n = pcl::lzfCompress(in.data(), static_cast<unsigned>(in.size()), pz.data(),
                                        static_cast<unsigned>(pz.size()));
    ASSERT_GT(n, 0u);
    std::fill(out.begin(), out.end(), 0);
    ASSERT_EQ(lzf_decompress(reinterpret_cast<const std::uint8_t*>(pz.data()), n, out.data(), out.size(), err),
              static_cast<long>(in.size()));
    EXPECT_EQ(out, in);
  }
}

TEST(Lzf, CompressesRepetitiveData) {
  std::vector<std::uint8_t> zeros(100000, 0), z;
  lzf_compress(zeros.data(), zeros.size(), z);
  EXPECT_LT(z.size(), zeros.size() / 80);  // the format's longest match is 264 bytes in 2-3
}

TEST(Lzf, CorruptStreamsAreRejected) {
  std::string err;
  std::vector<std::uint8_t> out(16);
  const std::uint8_t backref_before_start[] = {0x20, 0x05};
  EXPECT_EQ(lzf_decompress(backref_before_start, 2, out.data(), out.size(), err), -1);
  EXPECT_NE(err.find("before the start"), std::string::npos) << err;
  const std::uint8_t cut_literal[] = {0x05, 'a', 'b'};
  EXPECT_EQ(lzf_decompress(cut_literal, 3, out.data(), out.size(), err), -1);
  const std::uint8_t too_long[] = {0x1f, 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a',
                                   'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a'};
  EXPECT_EQ(lzf_decompress(too_long, sizeof too_long, out.data(), out.size(), err), -1);
  EXPECT_NE(err.find("expands beyond"), std::string::npos) << err;
}
