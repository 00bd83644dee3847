// Issue #21, images: read_png (contact sheets read back by the gallery, studio screenshots) on
// hostile files. Seeded mutations of a real PNG (byte flips, truncations, forged IHDR sizes and
// chunk lengths, appended garbage) and non-files each give an image within the limits or a
// std::runtime_error naming the path: never a crash, a hang or an allocation the header forged.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

#include "render/image_io.h"

namespace fs = std::filesystem;
using namespace grove;

namespace {

fs::path temp_folder() {
  fs::path d = fs::temp_directory_path() / ("grove-image-hostile-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

void put_be32(std::string& s, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
}

// One outcome: an image of the size its bytes hold, or an error naming the file.
void expect_image_or_named_error(const fs::path& p, const std::string& what) {
  try {
    reward::Image img = render::read_png(p.string());
    EXPECT_GT(img.width, 0) << what;
    EXPECT_GT(img.height, 0) << what;
    EXPECT_LE(img.width, render::kMaxImageSide) << what;
    EXPECT_LE(img.height, render::kMaxImageSide) << what;
    EXPECT_EQ(img.rgb.size(), size_t(img.width) * img.height * 3) << what;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << what << ": " << e.what();
    EXPECT_LT(std::string(e.what()).size(), 1000u) << what;
  }
}

}  // namespace

TEST(ImageHostile, MutatedPngsDecodeOrFailNamingTheFile) {
  const fs::path dir = temp_folder();
  reward::Image src;
  src.width = 64;
  src.height = 48;
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x)
      for (int c = 0; c < 3; ++c) src.rgb.push_back(static_cast<uint8_t>((x * 4 + y * 5 + c * 70) & 0xff));
  const fs::path good = dir / "good.png";
  render::write_png(good.string(), src);
  const std::string png = slurp(good);
  ASSERT_GT(png.size(), 33u);
  reward::Image back = render::read_png(good.string());
  ASSERT_EQ(back.width, 64);
  ASSERT_EQ(back.rgb, src.rgb);  // lossless round trip: the reader is not refusing everything

  std::mt19937 rng(21);
  const fs::path p = dir / "mutant.png";
  int tried = 0, decoded = 0;
  for (int i = 0; i < 1500; ++i) {
    std::string m = png;
    switch (i % 6) {
      case 0:  // byte flips anywhere
        for (int k = 0, n = 1 + int(rng() % 8); k < n; ++k) m[rng() % m.size()] ^= static_cast<char>(1 + rng() % 255);
        break;
      case 1:  // truncation
        m.resize(rng() % m.size());
        break;
      case 2:  // forged IHDR width/height (CRC left stale, as an attacker would)
        put_be32(m, 16, static_cast<uint32_t>(rng()));
        put_be32(m, 20, static_cast<uint32_t>(rng() % 3 == 0 ? rng() : rng() % 70000));
        break;
      case 3:  // forged chunk length of IHDR or of the next chunk
        put_be32(m, rng() % 2 ? 8 : 33, static_cast<uint32_t>(rng()));
        break;
      case 4:  // appended garbage
        for (int k = 0, n = int(rng() % 4096); k < n; ++k) m.push_back(static_cast<char>(rng()));
        break;
      default:  // bytes inside the image data
        for (int k = 0; k < 32; ++k) m[33 + rng() % (m.size() - 33)] = static_cast<char>(rng());
        break;
    }
    spit(p, m);
    ++tried;
    try {
      reward::Image img = render::read_png(p.string());
      ++decoded;
      EXPECT_EQ(img.rgb.size(), size_t(img.width) * img.height * 3) << "mutation " << i;
      EXPECT_LE(static_cast<long long>(img.width) * img.height, render::kMaxImagePixels) << "mutation " << i;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << "mutation " << i << ": " << e.what();
    }
  }
  EXPECT_EQ(tried, 1500);
  EXPECT_LT(decoded, tried);  // the mutations reach the decoder's error paths
  std::cout << "[ image mutations ] " << tried << " tried, " << decoded << " decoded, " << (tried - decoded)
            << " refused with the file named\n";
  fs::remove_all(dir);
}

TEST(ImageHostile, ForgedHugeSizeIsRefusedBeforeDecoding) {
  const fs::path dir = temp_folder();
  reward::Image src{8, 8, std::vector<uint8_t>(8 * 8 * 3, 200)};
  const fs::path p = dir / "huge.png";
  render::write_png(p.string(), src);
  std::string m = slurp(p);
  put_be32(m, 16, 100000);
  put_be32(m, 20, 100000);  // 10^10 pixels: 30 GB if decoded
  spit(p, m);
  try {
    render::read_png(p.string());
    ADD_FAILURE() << "a forged 100000 x 100000 PNG was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("100000 x 100000"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(ImageHostile, NonFilesAndNonPngsAreRefused) {
  const fs::path dir = temp_folder();
  const fs::path fifo = dir / "fifo.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  spit(dir / "text.png", "this is text, not an image\n");
  spit(dir / "empty.png", "");
  for (const fs::path& p : {fs::path("/dev/zero"), fifo, dir, dir / "text.png", dir / "empty.png", dir / "missing.png"})
    expect_image_or_named_error(p, p.string());
  for (const fs::path& p : {fs::path("/dev/zero"), fifo, dir / "text.png"})
    EXPECT_THROW(render::read_png(p.string()), std::runtime_error) << p;
  fs::remove_all(dir);
}
