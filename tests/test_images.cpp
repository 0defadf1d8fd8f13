#include <doctest/doctest.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/images.h"
#include "support.h"

using namespace dayflux;

namespace {

Rgb8 pixel(const RgbaImage& img, int x, int y) {
  const uint8_t* p = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
  return {p[0], p[1], p[2]};
}

int colourDistance(Rgb8 a, Rgb8 b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

// The colour the bar shows at picture row y (its middle column).
Rgb8 barColour(const RgbaImage& img, const FalseColourLayout& l, int y) {
  return pixel(img, l.bar_x + l.bar_width / 2, y);
}

// A data pixel's colour (its block's top-left picture pixel).
Rgb8 dataColour(const RgbaImage& img, const FalseColourLayout& l, int x, int y) {
  return pixel(img, l.data_x + x * l.pixel_scale, l.data_y + y * l.pixel_scale);
}

// Largest colour step between neighbouring bar rows: how far apart two values one row apart are.
int barStep(const RgbaImage& img, const FalseColourLayout& l) {
  int step = 0;
  for (int y = l.bar_y + 1; y < l.bar_y + l.bar_height; ++y)
    step = std::max(step, colourDistance(barColour(img, l, y), barColour(img, l, y - 1)));
  return step;
}

FloatImage singleChannel(int w, int h, std::vector<float> values) {
  FloatImage img;
  img.width = w;
  img.height = h;
  img.channels = 1;
  img.pixels = std::move(values);
  return img;
}

// Values that exercise every corner of float32: tiny, denormal, huge, signed zero, inf, NaN.
std::vector<float> awkwardFloats(size_t n) {
  const std::vector<float> special = {0.0f,
                                      -0.0f,
                                      1.0f,
                                      -1.0f,
                                      1e-30f,
                                      std::numeric_limits<float>::denorm_min(),
                                      std::numeric_limits<float>::min(),
                                      std::numeric_limits<float>::max(),
                                      -std::numeric_limits<float>::max(),
                                      std::numeric_limits<float>::infinity(),
                                      -std::numeric_limits<float>::infinity(),
                                      std::numeric_limits<float>::quiet_NaN(),
                                      3.14159265f,
                                      123456.789f,
                                      0.1f,
                                      1e38f};
  std::vector<float> v(n);
  for (size_t i = 0; i < n; ++i)
    v[i] = i < special.size() ? special[i] : float(std::sin(double(i)) * std::pow(10.0, double(i % 20) - 10));
  return v;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// OpenEXR

TEST_CASE("images: OpenEXR single channel round trip is bit-exact, with metadata") {
  test::TempDir dir("exr1");
  const std::string path = (dir.path() / "e.exr").string();
  FloatImage img = singleChannel(7, 5, awkwardFloats(35));
  writeExr(path, img, "illuminance", {{"units", "lux"}, {"comments", "dayflux test"}});
  const ExrContents back = readExr(path);
  CHECK(back.image.width == 7);
  CHECK(back.image.height == 5);
  CHECK(back.image.channels == 1);
  CHECK(back.channel == "illuminance");
  CHECK(sameBits(back.image.pixels, img.pixels));
  CHECK(back.image.valid.empty());
  // Sorted by name.
  const ImageMetadata expected = {{"comments", "dayflux test"}, {"units", "lux"}};
  CHECK(back.metadata == expected);
}

TEST_CASE("images: OpenEXR RGB round trip is bit-exact and keeps the valid mask") {
  test::TempDir dir("exr3");
  const std::string path = (dir.path() / "rgb.exr").string();
  FloatImage img;
  img.width = 4;
  img.height = 3;
  img.channels = 3;
  img.pixels = awkwardFloats(36);
  img.valid = {1, 1, 0, 1, 0, 1, 1, 1, 1, 1, 1, 0};
  writeExr(path, img, "ignored", {{"units", "cd/m2"}});
  const ExrContents back = readExr(path);
  CHECK(back.channel.empty());
  CHECK(back.image.channels == 3);
  CHECK(sameBits(back.image.pixels, img.pixels));
  CHECK(back.image.valid == img.valid);
  REQUIRE(back.metadata.size() == 1);
  CHECK(back.metadata[0] == std::pair<std::string, std::string>{"units", "cd/m2"});
  // Row 0 is the top: pixel (1, 0) is the second value triple.
  CHECK(back.image.at(1, 0, 0) == img.pixels[3]);
}

TEST_CASE("images: OpenEXR writes the same bytes twice") {
  test::TempDir dir("exrdet");
  FloatImage img = singleChannel(16, 9, awkwardFloats(144));
  writeExr((dir.path() / "a.exr").string(), img, "Y", {{"units", "lux"}});
  writeExr((dir.path() / "b.exr").string(), img, "Y", {{"units", "lux"}});
  CHECK(test::readFile(dir.path() / "a.exr") == test::readFile(dir.path() / "b.exr"));
}

TEST_CASE("images: OpenEXR errors") {
  test::TempDir dir("exrerr");
  FloatImage img = singleChannel(2, 2, {1, 2, 3, 4});
  CHECK_THROWS_AS(writeExr((dir.path() / "no" / "such" / "x.exr").string(), img, "Y"), InternalError);
  CHECK_THROWS_AS(writeExr((dir.path() / "x.exr").string(), singleChannel(2, 2, {1, 2, 3}), "Y"),
                  InternalError);
  CHECK_THROWS_AS(writeExr((dir.path() / "x.exr").string(), img, ""), InternalError);
  CHECK_THROWS_AS(readExr((dir.path() / "missing.exr").string()), InputError);
  test::writeFile(dir.path() / "bad.exr", "not an image");
  CHECK_THROWS_AS(readExr((dir.path() / "bad.exr").string()), InputError);
  try {
    readExr((dir.path() / "bad.exr").string());
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("bad.exr") != std::string::npos);
  }
}

// ---------------------------------------------------------------------------------------------
// Numbers

TEST_CASE("images: linear ticks are 1-2-5 steps") {
  using V = std::vector<double>;
  CHECK(linearTicks(0, 1000) == V{0, 200, 400, 600, 800, 1000});
  CHECK(linearTicks(0, 500) == V{0, 100, 200, 300, 400, 500});
  CHECK(linearTicks(0, 300) == V{0, 50, 100, 150, 200, 250, 300});
  CHECK(linearTicks(0, 2000) == V{0, 500, 1000, 1500, 2000});
  CHECK(linearTicks(0, 1) == V{0, 0.2, 0.4, 0.6, 0.8, 1});  // exact decimals, not 0.6000000000000001
  CHECK(linearTicks(0, 0.05) == V{0, 0.01, 0.02, 0.03, 0.04, 0.05});
  CHECK(linearTicks(-10, 10) == V{-10, -5, 0, 5, 10});
  CHECK(linearTicks(0, 1500) == V{0, 200, 400, 600, 800, 1000, 1200, 1400});
  CHECK(linearTicks(120, 980) == V{200, 300, 400, 500, 600, 700, 800, 900});  // step 860 / 6 -> 100
  CHECK(linearTicks(0, 100000) == V{0, 20000, 40000, 60000, 80000, 100000});
  CHECK(linearTickStep(0, 7) == 1);
}

TEST_CASE("images: log ticks are decades") {
  using V = std::vector<double>;
  CHECK(logTicks(1, 10000) == V{1, 10, 100, 1000, 10000});
  CHECK(logTicks(0.01, 100) == V{0.01, 0.1, 1, 10, 100});
  CHECK(logTicks(5, 50000) == V{10, 100, 1000, 10000});
  // Narrow ranges get 2 and 5 as well.
  CHECK(logTicks(10, 1000) == V{10, 20, 50, 100, 200, 500, 1000});
  CHECK(logTicks(100, 1000) == V{100, 200, 500, 1000});
  // Very wide ranges thin out to at most 9 labels: 19 decades -> every third.
  CHECK(logTicks(1e-6, 1e12) == V{1e-6, 1e-3, 1, 1e3, 1e6, 1e9, 1e12});
  CHECK(logTicks(1, 1e9) == V{1, 100, 1e4, 1e6, 1e8});  // 10 decades -> exponents divisible by 2
}

TEST_CASE("images: numbers are readable") {
  CHECK(formatNumber(1500, 0) == "1 500");
  CHECK(formatNumber(250, 0) == "250");
  CHECK(formatNumber(0.5, 1) == "0.5");
  CHECK(formatNumber(100000, 0) == "100 000");
  CHECK(formatNumber(-1234567, 0) == "-1 234 567");
  CHECK(formatNumber(-0.0001, 2) == "0.00");
  CHECK(formatNumber(2.5e7, 0) == "2.5e7");
  CHECK(formatNumber(5e-5, 5) == "5e-5");
  CHECK(formatTick(0.02) == "0.02");
  CHECK(formatTick(1000) == "1 000");
  CHECK(formatTick(0.5) == "0.5");
  CHECK(formatStatistic(1234.6) == "1 235");
  CHECK(formatStatistic(45.67) == "45.7");
  CHECK(formatStatistic(4.567) == "4.57");
  CHECK(formatStatistic(0.04567) == "0.0457");
  CHECK(formatStatistic(0) == "0");
}

TEST_CASE("images: sRGB transfer function") {
  CHECK(linearToSrgb8(0) == 0);
  CHECK(linearToSrgb8(1) == 255);
  CHECK(linearToSrgb8(0.5) == 188);
  CHECK(linearToSrgb8(-1) == 0);
  CHECK(linearToSrgb8(7) == 255);
  CHECK(linearToSrgb8(std::nan("")) == 0);
  // Both pieces meet at 0.0031308 (12.92 * 0.0031308 * 255 = 10.3).
  CHECK(linearToSrgb8(0.0031308) == 10);
  CHECK(linearToSrgb8(0.0031307) == 10);
  CHECK(linearToSrgb8(0.0031309) == 10);
  CHECK(linearToSrgb8(0.001) == 3);  // linear part: 12.92 * 0.001 * 255 = 3.29
  CHECK(linearToSrgb8(0.2) == 124);  // power part: 1.055 * 0.2^(1/2.4) - 0.055 = 0.4845
  for (int i = 1; i <= 1000; ++i) CHECK(linearToSrgb8(i / 1000.0) >= linearToSrgb8((i - 1) / 1000.0));
}

TEST_CASE("images: colour map is viridis and ordered dark to light") {
  CHECK(colourMap(0) == Rgb8{68, 1, 84});
  CHECK(colourMap(1) == Rgb8{253, 231, 37});
  CHECK(colourDistance(colourMap(0.5), Rgb8{33, 145, 140}) <= 1);
  double last = -1;
  for (int i = 0; i <= 100; ++i) {
    const Rgb8 c = colourMap(i / 100.0);
    const double luma = 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
    CHECK(luma > last);
    last = luma;
  }
}

// ---------------------------------------------------------------------------------------------
// False colour

TEST_CASE("images: false colour picture has the data, a legend and the data's colours") {
  // 20 x 12 grid of illuminances 30..1230 lux.
  FloatImage data = singleChannel(20, 12, std::vector<float>(240));
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 20; ++x) data.pixels[size_t(y) * 20 + size_t(x)] = float(30 + 60 * x + 7 * y);
  FalseColourOptions o;
  o.pixel_scale = 8;
  FalseColourLayout l;
  const RgbaImage img = falseColour(data, o, &l);
  REQUIRE(img.rgba.size() == size_t(img.width) * size_t(img.height) * 4);
  CHECK(l.pixel_scale == 8);
  CHECK(l.data_width == 160);
  CHECK(l.data_height == 96);
  CHECK(img.width > l.data_x + l.data_width + l.bar_width);  // legend to the right
  CHECK(l.bar_x > l.data_x + l.data_width);
  CHECK(img.height >= l.data_y + l.data_height);
  CHECK(img.height >= l.bar_y + l.bar_height);
  // Automatic range: 0 .. the first nice tick above the maximum, 1-2-5 ticks.
  CHECK(l.min == 0);
  CHECK(l.max == 1400);
  CHECK(l.ticks == std::vector<double>{0, 200, 400, 600, 800, 1000, 1200, 1400});
  CHECK(l.barRow(l.max) == l.bar_y);
  CHECK(l.barRow(l.min) == l.bar_y + l.bar_height - 1);
  // Each data pixel has the colour the bar shows at its value.
  const int tolerance = barStep(img, l) + 1;
  CHECK(tolerance <= 4);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 20; ++x) {
      const double v = data.at(x, y);
      CHECK(colourDistance(dataColour(img, l, x, y), barColour(img, l, l.barRow(v))) <= tolerance);
    }
  // The whole block has the one colour (nearest-neighbour upscaling).
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i)
      CHECK(pixel(img, l.data_x + 3 * 8 + i, l.data_y + 5 * 8 + j) == dataColour(img, l, 3, 5));
  CHECK(l.min <= 30);
  CHECK(l.max >= 30 + 60 * 19 + 7 * 11);
  // Every tick has a label: dark text beside the bar at its row.
  const Rgb8 ink{30, 30, 30};
  for (double t : l.ticks) {
    const int row = l.barRow(t);
    bool found = false;
    for (int y = row - 7; y <= row + 7; ++y)
      for (int x = l.bar_x + l.bar_width + 8; x < img.width; ++x) found = found || pixel(img, x, y) == ink;
    CHECK_MESSAGE(found, "tick ", t);
  }
  // Deterministic.
  CHECK(falseColour(data, o).rgba == img.rgba);
  // Automatic upscaling: the longer side becomes at most 480 pixels.
  o.pixel_scale = 0;
  falseColour(data, o, &l);
  CHECK(l.pixel_scale == 24);
  CHECK(l.data_width == 480);
  falseColour(singleChannel(800, 1, std::vector<float>(800, 1.0f)), o, &l);
  CHECK(l.pixel_scale == 1);
}

TEST_CASE("images: a value on a bar row has exactly that row's colour") {
  FalseColourOptions o;
  o.min = 0;
  o.max = 1000;
  FloatImage data = singleChannel(8, 1, std::vector<float>(8, 0.0f));
  FalseColourLayout l;
  falseColour(data, o, &l);
  // Same size and range: the layout does not change with the values.
  for (int i = 0; i < 8; ++i) data.pixels[size_t(i)] = float(l.barValue(l.bar_y + 5 + 31 * i));
  FalseColourLayout l2;
  const RgbaImage img = falseColour(data, o, &l2);
  CHECK(l2.bar_y == l.bar_y);
  CHECK(l2.bar_height == l.bar_height);
  for (int i = 0; i < 8; ++i)
    CHECK(colourDistance(dataColour(img, l2, i, 0), barColour(img, l2, l.bar_y + 5 + 31 * i)) <= 1);
}

TEST_CASE("images: log scale covers the data and clamps zeros to the bottom") {
  FloatImage data = singleChannel(5, 2, {0, 3, 40, 500, 6000, 7e4f, 0.2f, 9, 80, 0});
  FalseColourOptions o;
  o.scale = FalseColourOptions::Scale::Log;
  o.pixel_scale = 4;
  FalseColourLayout l;
  const RgbaImage img = falseColour(data, o, &l);
  CHECK(l.log);
  CHECK(l.min == doctest::Approx(0.1).scale(0));
  CHECK(l.max == doctest::Approx(1e5).scale(0));
  CHECK(l.ticks == std::vector<double>{0.1, 1, 10, 100, 1000, 10000, 100000});
  const int tolerance = barStep(img, l) + 1;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 5; ++x) {
      const double v = data.at(x, y);
      const Rgb8 expect = v > 0 ? barColour(img, l, l.barRow(v))
                                : barColour(img, l, l.bar_y + l.bar_height - 1);
      CHECK(colourDistance(dataColour(img, l, x, y), expect) <= tolerance);
    }
  CHECK(dataColour(img, l, 0, 0) == colourMap(0));
  // Fixed log ranges must be positive.
  o.min = 0;
  CHECK_THROWS_AS(falseColour(data, o), InputError);
  o.min = 10;
  o.max = 5;
  CHECK_THROWS_AS(falseColour(data, o), InputError);
}

TEST_CASE("images: values beyond a fixed range take the end colours") {
  FloatImage data = singleChannel(3, 1, {-50, 500, 5000});
  FalseColourOptions o;
  o.min = 0;
  o.max = 1000;
  FalseColourLayout l;
  const RgbaImage img = falseColour(data, o, &l);
  CHECK(l.ticks == std::vector<double>{0, 200, 400, 600, 800, 1000});
  CHECK(dataColour(img, l, 0, 0) == colourMap(0));
  CHECK(dataColour(img, l, 2, 0) == colourMap(1));
  // Only one end fixed: the other is automatic.
  o.max = std::nan("");
  o.min = 200;
  falseColour(data, o, &l);
  CHECK(l.min == 200);
  CHECK(l.max == 5000);  // step (5000 - 200) / 6 -> 1000
  CHECK(l.ticks == std::vector<double>{1000, 2000, 3000, 4000, 5000});
  o.min = std::nan("");
  o.max = 2000;
  falseColour(data, o, &l);
  CHECK(l.min == -500);  // step (2000 + 50) / 6 -> 500, rounded down below the data
  CHECK(l.max == 2000);
}

TEST_CASE("images: invalid pixels are neutral grey") {
  FloatImage data = singleChannel(4, 3, {100, 200, 300, 400, 500, 600, 700, 800, 900, 1000, 1100, 1200});
  data.valid = {1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1};
  data.pixels[0] = std::numeric_limits<float>::quiet_NaN();  // non-finite: no data too
  FalseColourOptions o;
  o.pixel_scale = 10;
  o.contours = true;
  FalseColourLayout l;
  const RgbaImage img = falseColour(data, o, &l);
  for (auto [x, y] : {std::pair{1, 1}, std::pair{2, 1}, std::pair{0, 0}})
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        const Rgb8 c = pixel(img, l.data_x + x * 10 + i, l.data_y + y * 10 + j);
        CHECK(c.r == c.g);
        CHECK(c.g == c.b);
        CHECK(c.r >= 120);
        CHECK(c.r <= 230);
      }
  // Valid pixels are not grey.
  const Rgb8 c = dataColour(img, l, 3, 2);
  CHECK((c.r != c.g || c.g != c.b));
}

TEST_CASE("images: contour lines lie where the data crosses the level") {
  // A ramp 0..1000 across 11 columns.
  FloatImage data = singleChannel(11, 6, std::vector<float>(66));
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 11; ++x) data.pixels[size_t(y) * 11 + size_t(x)] = float(100 * x);
  FalseColourOptions o;
  o.contour_levels = {500};
  o.contour_labels = false;
  o.pixel_scale = 1;
  const auto contourColumns = [&](const FalseColourOptions& with) {
    FalseColourOptions without = with;
    without.contours = false;
    FalseColourLayout l;
    const RgbaImage a = falseColour(data, with, &l);
    const RgbaImage b = falseColour(data, without);
    REQUIRE(a.width == b.width);
    std::vector<int> columns;
    for (int X = 0; X < l.data_width; ++X) {
      int count = 0;
      for (int Y = 0; Y < l.data_height; ++Y)
        count += !(pixel(a, l.data_x + X, l.data_y + Y) == pixel(b, l.data_x + X, l.data_y + Y));
      if (count) {
        CHECK(count == l.data_height);  // a straight line top to bottom
        columns.push_back(X);
      }
    }
    return columns;
  };
  o.contours = true;
  CHECK(contourColumns(o) == std::vector<int>{5});  // the middle column, which is 500
  // Default levels: the ticks inside the range (0, 200, ..., 1000 -> 200, 400, 600, 800).
  o.contour_levels.clear();
  CHECK(contourColumns(o) == std::vector<int>{2, 4, 6, 8});
  // Upscaled: smooth (interpolated) lines, two pixels wide, inside block 5.
  o.contour_levels = {500};
  o.pixel_scale = 8;
  const std::vector<int> wide = contourColumns(o);
  REQUIRE(wide.size() == 2);
  CHECK(wide == std::vector<int>{43, 44});  // 100 * ((X + 0.5) / 8 - 0.5) crosses 500 there
  CHECK(wide[0] / 8 == 5);
}

TEST_CASE("images: contour lines carry their values") {
  FloatImage data = singleChannel(11, 6, std::vector<float>(66));
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 11; ++x) data.pixels[size_t(y) * 11 + size_t(x)] = float(100 * x);
  FalseColourOptions o;
  o.contours = true;
  o.contour_levels = {500};
  o.pixel_scale = 8;
  FalseColourLayout l;
  const RgbaImage img = falseColour(data, o, &l);
  // A white label box with dark text, centred on the line: 100 * ((X + 0.5) / 8 - 0.5) crosses
  // 500 between columns 43 and 44.
  int white = 0, ink = 0, minX = 1 << 30, maxX = -1;
  for (int Y = 0; Y < l.data_height; ++Y)
    for (int X = 0; X < l.data_width; ++X) {
      const Rgb8 c = pixel(img, l.data_x + X, l.data_y + Y);
      if (c == Rgb8{255, 255, 255} || c == Rgb8{30, 30, 30}) {
        minX = std::min(minX, X);
        maxX = std::max(maxX, X);
      }
      white += c == Rgb8{255, 255, 255};
      ink += c == Rgb8{30, 30, 30};
    }
  CHECK(ink > 20);
  CHECK(white > ink);
  CHECK(minX < 43);
  CHECK(maxX > 44);
  CHECK(minX + maxX >= 2 * 42);
  CHECK(minX + maxX <= 2 * 45);
  // No room for a label on a tiny picture: the line stays unlabelled.
  o.pixel_scale = 1;
  const RgbaImage small = falseColour(data, o, &l);
  int labelPixels = 0;
  for (int Y = 0; Y < l.data_height; ++Y)
    for (int X = 0; X < l.data_width; ++X)
      labelPixels += pixel(small, l.data_x + X, l.data_y + Y) == Rgb8{30, 30, 30};
  CHECK(labelPixels == 0);
}

TEST_CASE("images: PNG decodes back to the same pixels") {
  test::TempDir dir("png");
  FloatImage data = singleChannel(6, 4, std::vector<float>(24));
  for (size_t i = 0; i < 24; ++i) data.pixels[i] = float(i * i);
  data.valid.assign(24, 1);
  data.valid[7] = 0;
  FalseColourOptions o;
  o.title = "Test room, 21 June 12:00";
  o.contours = true;
  const RgbaImage img = falseColour(data, o);
  const std::string path = (dir.path() / "p.png").string();
  writePng(path, img);
  int w = 0, h = 0, n = 0;
  unsigned char* decoded = stbi_load(path.c_str(), &w, &h, &n, 4);
  REQUIRE(decoded != nullptr);
  CHECK(w == img.width);
  CHECK(h == img.height);
  CHECK(std::memcmp(decoded, img.rgba.data(), img.rgba.size()) == 0);
  stbi_image_free(decoded);
  // Same input, same bytes.
  writePng((dir.path() / "q.png").string(), falseColour(data, o));
  CHECK(test::readFile(path) == test::readFile(dir.path() / "q.png"));
  CHECK_THROWS_AS(writePng((dir.path() / "no" / "x.png").string(), img), InternalError);
  CHECK_THROWS_AS(writePng(path, RgbaImage{}), InternalError);
}

TEST_CASE("images: the legend's statistics leave out no data, and the PNG's text holds them") {
  test::TempDir dir("pngtext");
  // A dark point (a sensor in a cabinet, 0 lux) is marked no data: it must move neither the
  // minimum nor the mean, nor the automatic range.
  FloatImage data = singleChannel(3, 2, {100, 200, 0, 300, 400, std::numeric_limits<float>::quiet_NaN()});
  data.valid = {1, 1, 0, 1, 1, 1};
  FalseColourOptions o;
  o.unit = "lux";
  FalseColourLayout l;
  const RgbaImage img = falseColour(data, o, &l);
  CHECK(l.statistics.count == 4);
  CHECK(l.statistics.no_data == 2);
  CHECK(l.statistics.min == 100);
  CHECK(l.statistics.mean == 250);
  CHECK(l.statistics.max == 400);
  const std::string path = (dir.path() / "legend.png").string();
  writePng(path, img);
  const ImageMetadata expected = {{"dayflux:unit", "lux"},  {"dayflux:count", "4"},
                                  {"dayflux:no_data", "2"}, {"dayflux:min", "100"},
                                  {"dayflux:mean", "250"},  {"dayflux:max", "400"}};
  CHECK(readPngText(path) == expected);
  // The text chunks leave the picture as it was.
  int w = 0, h = 0, n = 0;
  unsigned char* decoded = stbi_load(path.c_str(), &w, &h, &n, 4);
  REQUIRE(decoded != nullptr);
  CHECK(std::memcmp(decoded, img.rgba.data(), img.rgba.size()) == 0);
  stbi_image_free(decoded);
  // Nothing valid: no numbers, only the counts.
  data.valid.assign(6, 0);
  const RgbaImage none = falseColour(data, o);
  writePng(path, none);
  CHECK(readPngText(path).size() == 3);
  RgbaImage bad = img;
  bad.text = {{"", "empty keyword"}};
  CHECK_THROWS_AS(writePng(path, bad), InternalError);
  CHECK_THROWS_AS(readPngText((dir.path() / "missing.png").string()), InputError);
}

TEST_CASE("images: false colour edge cases") {
  FalseColourOptions o;
  // No valid data at all: still a picture with a legend.
  FloatImage data = singleChannel(3, 2, std::vector<float>(6, 5.0f));
  data.valid.assign(6, 0);
  FalseColourLayout l;
  const RgbaImage img = falseColour(data, o, &l);
  CHECK(img.width > 0);
  CHECK(l.min == 0);
  CHECK(l.max == 1);
  // All zero (no daylight): 0 .. 1, everything the bottom colour.
  FloatImage zero = singleChannel(3, 2, std::vector<float>(6, 0.0f));
  const RgbaImage dark = falseColour(zero, o, &l);
  CHECK(l.min == 0);
  CHECK(l.max == 1);
  CHECK(dataColour(dark, l, 2, 1) == colourMap(0));
  // Constant data.
  data.valid.clear();
  falseColour(data, o, &l);
  CHECK(l.min == 0);
  CHECK(l.max >= 5);
  // Bad fixed range, bad images.
  o.min = 10;
  o.max = 10;
  CHECK_THROWS_AS(falseColour(data, o), InputError);
  o = {};
  FloatImage rgb = data;
  rgb.channels = 3;
  rgb.pixels.resize(18);
  CHECK_THROWS_AS(falseColour(rgb, o), InternalError);
  CHECK_THROWS_AS(falseColour(singleChannel(3, 2, {1, 2}), o), InternalError);
}
