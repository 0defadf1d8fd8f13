#include "io/images.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <half.h>
#include <stb/stb_image_write.h>

// stb_easy_font is header-only with static functions, some of which we do not call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/error.h"

namespace dayflux {

namespace {

// ---------------------------------------------------------------------------------------------
// Checks shared by the writers.

void checkFloatImage(const FloatImage& image, const char* what) {
  if (image.width <= 0 || image.height <= 0)
    throw InternalError(std::string(what) + ": empty image (" + std::to_string(image.width) + " x " +
                        std::to_string(image.height) + ")");
  if (image.channels != 1 && image.channels != 3)
    throw InternalError(std::string(what) + ": " + std::to_string(image.channels) +
                        " channels, expected 1 or 3");
  const size_t n = size_t(image.width) * size_t(image.height);
  if (image.pixels.size() != n * size_t(image.channels))
    throw InternalError(std::string(what) + ": " + std::to_string(image.pixels.size()) +
                        " values for " + std::to_string(image.width) + " x " +
                        std::to_string(image.height) + " x " + std::to_string(image.channels));
  if (!image.valid.empty() && image.valid.size() != n)
    throw InternalError(std::string(what) + ": mask of " + std::to_string(image.valid.size()) +
                        " entries for " + std::to_string(n) + " pixels");
}

constexpr const char* kValidChannel = "valid";

// ---------------------------------------------------------------------------------------------
// Nice numbers.

// 10^k as the double nearest to it (division by an exact power of ten rounds correctly).
double pow10i(int k) {
  double p = 1;
  for (int i = 0; i < std::abs(k); ++i) p *= 10;
  return k >= 0 ? p : 1 / p;
}

// The decade exponent k with 10^k <= v < 10^(k+1), v > 0.
int decadeBelow(double v) {
  int k = int(std::floor(std::log10(v)));
  if (pow10i(k) > v) --k;
  if (pow10i(k + 1) <= v) ++k;
  return k;
}

// A 1-2-5 step m * 10^e; ticks i * m * 10^e computed so decimal ticks are the nearest doubles.
struct NiceStep {
  int m = 1;
  int e = 0;
  double value() const { return tick(1); }
  double tick(long long i) const {
    const double im = double(i) * double(m);
    return e >= 0 ? im * pow10i(e) : im / pow10i(-e);
  }
  int decimals() const { return std::max(0, -e); }
};

// The 1-2-5 step nearest (in ratio) to `raw` (Heckbert's rounding: 1.5, 3, 7).
NiceStep niceStep(double raw) {
  NiceStep s;
  if (!(raw > 0) || !std::isfinite(raw)) return s;
  s.e = decadeBelow(raw);
  const double f = raw / pow10i(s.e);
  if (f < 1.5) s.m = 1;
  else if (f < 3) s.m = 2;
  else if (f < 7) s.m = 5;
  else {
    s.m = 1;
    ++s.e;
  }
  return s;
}

constexpr int kTargetIntervals = 6;
constexpr double kTickEps = 1e-9;

NiceStep stepFor(double lo, double hi) { return niceStep((hi - lo) / kTargetIntervals); }

std::vector<double> ticksOf(const NiceStep& step, double lo, double hi) {
  std::vector<double> ticks;
  const double s = step.value();
  const auto first = (long long)std::ceil(lo / s - kTickEps);
  const auto last = (long long)std::floor(hi / s + kTickEps);
  for (long long i = first; i <= last && ticks.size() < 1000; ++i) ticks.push_back(step.tick(i));
  return ticks;
}

// ---------------------------------------------------------------------------------------------
// Drawing.

struct Canvas {
  RgbaImage image;
  Canvas(int w, int h, Rgb8 background) {
    image.width = w;
    image.height = h;
    image.rgba.resize(size_t(w) * size_t(h) * 4);
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
      image.rgba[4 * i + 0] = background.r;
      image.rgba[4 * i + 1] = background.g;
      image.rgba[4 * i + 2] = background.b;
      image.rgba[4 * i + 3] = 255;
    }
  }
  void set(int x, int y, Rgb8 c) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    uint8_t* p = &image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = 255;
  }
  Rgb8 get(int x, int y) const {
    const uint8_t* p = &image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
    return {p[0], p[1], p[2]};
  }
  void fill(int x0, int y0, int w, int h, Rgb8 c) {
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) set(x, y, c);
  }
  void frame(int x0, int y0, int w, int h, Rgb8 c) {  // one pixel outside the rectangle
    fill(x0 - 1, y0 - 1, w + 2, 1, c);
    fill(x0 - 1, y0 + h, w + 2, 1, c);
    fill(x0 - 1, y0, 1, h, c);
    fill(x0 + w, y0, 1, h, c);
  }
};

constexpr Rgb8 kWhite{255, 255, 255};
constexpr Rgb8 kInk{30, 30, 30};
constexpr Rgb8 kFrame{90, 90, 90};
constexpr Rgb8 kNoDataLight{200, 200, 200};
constexpr Rgb8 kNoDataDark{150, 150, 150};

// Hatching of "no data", continuous across the picture (picture coordinates).
Rgb8 noDataColour(int x, int y) { return (x + y) % 8 < 2 ? kNoDataDark : kNoDataLight; }

// stb_easy_font glyphs: capitals and digits are 7 units high, descenders reach 9, lines are 12.
constexpr int kCapHeight = 7;
constexpr int kLineHeight = 12;
// A space between two digits (thousands separator) is half as wide as a normal one.
constexpr int kThinSpace = 3;

bool isDigit(char c) { return c >= '0' && c <= '9'; }

bool thinSpaceAt(const std::string& s, size_t i) {
  return s[i] == ' ' && i > 0 && i + 1 < s.size() && isDigit(s[i - 1]) && isDigit(s[i + 1]);
}

// Draws `s` with its top-left at (x, y), each font unit `scale` pixels; returns the advance.
int drawText(Canvas* canvas, int x, int y, const std::string& s, int scale, Rgb8 colour) {
  int pen = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (thinSpaceAt(s, i)) {
      pen += kThinSpace;
      continue;
    }
    char one[2] = {s[i] >= 32 && s[i] <= 126 ? s[i] : '?', 0};
    if (canvas) {
      alignas(16) char buffer[4096];
      const int quads = stb_easy_font_print(0, 0, one, nullptr, buffer, sizeof buffer);
      for (int q = 0; q < quads; ++q) {
        float v0[2], v2[2];  // vertices 0 and 2 are opposite corners of the axis-aligned quad
        std::memcpy(v0, buffer + q * 64, sizeof v0);
        std::memcpy(v2, buffer + q * 64 + 32, sizeof v2);
        const int qx0 = int(std::lround(v0[0])), qy0 = int(std::lround(v0[1]));
        const int qx1 = int(std::lround(v2[0])), qy1 = int(std::lround(v2[1]));
        canvas->fill(x + (pen + qx0) * scale, y + qy0 * scale, (qx1 - qx0) * scale,
                     (qy1 - qy0) * scale, colour);
      }
    }
    pen += stb_easy_font_width(one);
  }
  return pen * scale;
}

int textWidth(const std::string& s, int scale) {
  // The last glyph's advance includes one unit of spacing that is not ink.
  return s.empty() ? 0 : drawText(nullptr, 0, 0, s, scale, kInk) - scale;
}

// ---------------------------------------------------------------------------------------------
// The colour map: viridis (van der Walt & Smith, matplotlib, CC0), 33 evenly spaced samples of
// the published 256-entry table, as sRGB in [0, 1]; linear interpolation between them stays
// within 2 levels of the full table.
constexpr std::array<std::array<double, 3>, 33> kViridis = {{
    {0.26700, 0.00487, 0.32942}, {0.27699, 0.05015, 0.37554}, {0.28230, 0.09462, 0.41702},
    {0.28290, 0.13545, 0.45303}, {0.27892, 0.17488, 0.48297}, {0.27079, 0.21332, 0.50664},
    {0.25927, 0.25067, 0.52438}, {0.24537, 0.28670, 0.53697}, {0.23022, 0.32130, 0.54549},
    {0.21484, 0.35447, 0.55103}, {0.20000, 0.38638, 0.55453}, {0.18613, 0.41726, 0.55668},
    {0.17330, 0.44739, 0.55785}, {0.16127, 0.47704, 0.55813}, {0.14967, 0.50644, 0.55733},
    {0.13842, 0.53577, 0.55509}, {0.12815, 0.56511, 0.55089}, {0.12087, 0.59447, 0.54416},
    {0.12032, 0.62377, 0.53431}, {0.13096, 0.65286, 0.52082}, {0.15538, 0.68154, 0.50324},
    {0.19297, 0.70956, 0.48123}, {0.24147, 0.73663, 0.45454}, {0.29864, 0.76244, 0.42302},
    {0.36286, 0.78670, 0.38659}, {0.43299, 0.80906, 0.34527}, {0.50809, 0.82923, 0.29922},
    {0.58727, 0.84698, 0.24887}, {0.66936, 0.86222, 0.19544}, {0.75287, 0.87509, 0.14265},
    {0.83591, 0.88611, 0.10246}, {0.91655, 0.89613, 0.10082}, {0.99325, 0.90616, 0.14394},
}};

// Black on the light part of the map, white on the dark part.
Rgb8 contrastingLine(Rgb8 under) {
  const double luma = 0.299 * under.r + 0.587 * under.g + 0.114 * under.b;
  return luma > 120 ? Rgb8{0, 0, 0} : Rgb8{255, 255, 255};
}

// ---------------------------------------------------------------------------------------------
// Statistics and the scale.

struct DataStats {
  size_t count = 0;
  double min = 0, max = 0, mean = 0;
  size_t positive = 0;
  double min_positive = 0, max_positive = 0;
  size_t invalid = 0;
};

bool usable(const FloatImage& data, int x, int y) {
  return data.isValid(x, y) && std::isfinite(data.at(x, y));
}

DataStats statsOf(const FloatImage& data) {
  DataStats s;
  double sum = 0;
  for (int y = 0; y < data.height; ++y)
    for (int x = 0; x < data.width; ++x) {
      if (!usable(data, x, y)) {
        ++s.invalid;
        continue;
      }
      const double v = data.at(x, y);
      s.min = s.count ? std::min(s.min, v) : v;
      s.max = s.count ? std::max(s.max, v) : v;
      sum += v;
      ++s.count;
      if (v > 0) {
        s.min_positive = s.positive ? std::min(s.min_positive, v) : v;
        s.max_positive = s.positive ? std::max(s.max_positive, v) : v;
        ++s.positive;
      }
    }
  if (s.count) s.mean = sum / double(s.count);
  return s;
}

struct Scale {
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<double> ticks;
  int decimals = -1;  // linear: the step's decimals for every label; -1: per tick (log)
};

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Scale chooseScale(const DataStats& st, const FalseColourOptions& o) {
  Scale sc;
  const bool fixedMin = !std::isnan(o.min), fixedMax = !std::isnan(o.max);
  if ((fixedMin && !std::isfinite(o.min)) || (fixedMax && !std::isfinite(o.max)))
    throw InputError("false-colour scale: the range must be finite");
  if (fixedMin && fixedMax && !(o.min < o.max))
    throw InputError("false-colour scale: minimum " + fmt(o.min) + " is not below maximum " +
                     fmt(o.max));
  if (o.scale == FalseColourOptions::Scale::Linear) {
    double lo = fixedMin ? o.min : (st.count ? std::min(0.0, st.min) : 0.0);
    double hi = fixedMax ? o.max : (st.count ? st.max : 1.0);
    if (hi <= lo) {  // constant data (all zero without daylight), or a fixed end beyond the data
      if (!fixedMax) hi = lo + std::max(1.0, std::abs(lo));
      else lo = hi - std::max(1.0, std::abs(hi));
    }
    const NiceStep step = stepFor(lo, hi);
    const double s = step.value();
    if (!fixedMin) lo = step.tick((long long)std::floor(lo / s + kTickEps));
    if (!fixedMax) hi = step.tick((long long)std::ceil(hi / s - kTickEps));
    if (hi <= lo) hi = lo + s;
    sc.lo = lo;
    sc.hi = hi;
    sc.ticks = ticksOf(step, lo, hi);
    sc.decimals = step.decimals();
    return sc;
  }
  sc.log = true;
  if ((fixedMin && o.min <= 0) || (fixedMax && o.max <= 0))
    throw InputError("false-colour scale: a log scale needs a positive range, not " +
                     (fixedMin ? fmt(o.min) : std::string("auto")) + " .. " +
                     (fixedMax ? fmt(o.max) : std::string("auto")));
  double lo = fixedMin ? o.min : (st.positive ? pow10i(decadeBelow(st.min_positive)) : 1.0);
  double hi = fixedMax ? o.max : 10.0;
  if (!fixedMax && st.positive) {
    const int k = decadeBelow(st.max_positive);
    hi = pow10i(k) == st.max_positive ? st.max_positive : pow10i(k + 1);
  }
  if (hi <= lo) {
    if (fixedMin) hi = pow10i(decadeBelow(lo) + 1);
    else lo = pow10i(decadeBelow(hi) - (pow10i(decadeBelow(hi)) == hi ? 1 : 0));
  }
  // At most 6 decades when automatic: a few near-zero values must not squash the picture.
  constexpr int kMaxDecades = 6;
  if (!fixedMin && hi / lo > pow10i(kMaxDecades) * (1 + kTickEps))
    lo = pow10i(decadeBelow(hi) - kMaxDecades + (pow10i(decadeBelow(hi)) == hi ? 0 : 1));
  sc.lo = lo;
  sc.hi = hi;
  sc.ticks = logTicks(lo, hi);
  return sc;
}

std::string tickLabel(const Scale& sc, double v) {
  return sc.decimals >= 0 ? formatNumber(v, sc.decimals) : formatTick(v);
}

// ---------------------------------------------------------------------------------------------
// Contours on the bilinear interpolation between block centres, at picture resolution.

std::vector<float> interpolatedField(const FloatImage& data, int s) {
  const int W = data.width * s, H = data.height * s;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> f(size_t(W) * size_t(H), nan);
  for (int Y = 0; Y < H; ++Y)
    for (int X = 0; X < W; ++X) {
      if (!usable(data, X / s, Y / s)) continue;
      if (s == 1) {
        f[size_t(Y) * size_t(W) + size_t(X)] = data.at(X, Y);
        continue;
      }
      const double u = (X + 0.5) / s - 0.5, v = (Y + 0.5) / s - 0.5;
      const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
      const double fx = u - x0, fy = v - y0;
      double sum = 0, weight = 0;
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          const int cx = std::clamp(x0 + i, 0, data.width - 1);
          const int cy = std::clamp(y0 + j, 0, data.height - 1);
          if (!usable(data, cx, cy)) continue;
          const double w = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
          sum += w * data.at(cx, cy);
          weight += w;
        }
      f[size_t(Y) * size_t(W) + size_t(X)] =
          weight > 0 ? float(sum / weight) : data.at(X / s, Y / s);
    }
  return f;
}

// Marks the pixels on the high side of each crossing of `level` (4-neighbourhood); with
// `thick` also those on the low side, for a two-pixel line.
void markContour(const std::vector<float>& f, int W, int H, double level, bool thick,
                 std::vector<uint8_t>* mark) {
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (int Y = 0; Y < H; ++Y)
    for (int X = 0; X < W; ++X) {
      const float v = f[size_t(Y) * size_t(W) + size_t(X)];
      if (std::isnan(v)) continue;
      const bool high = v >= level;
      if (!high && !thick) continue;
      for (int k = 0; k < 4; ++k) {
        const int x = X + dx[k], y = Y + dy[k];
        if (x < 0 || y < 0 || x >= W || y >= H) continue;
        const float n = f[size_t(y) * size_t(W) + size_t(x)];
        if (std::isnan(n)) continue;
        if (high != (n >= level)) {
          (*mark)[size_t(Y) * size_t(W) + size_t(X)] = 1;
          break;
        }
      }
    }
}

}  // namespace

// =============================================================================================
// OpenEXR

void writeExr(const std::string& path, const FloatImage& image, const std::string& channel,
              const ImageMetadata& metadata) {
  checkFloatImage(image, ("OpenEXR " + path).c_str());
  if (image.channels == 1 && (channel.empty() || channel == kValidChannel))
    throw InternalError("OpenEXR " + path + ": bad channel name \"" + channel + "\"");
  const std::vector<std::string> names =
      image.channels == 1 ? std::vector<std::string>{channel}
                          : std::vector<std::string>{"R", "G", "B"};
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const auto& [name, value] : metadata) header.insert(name, Imf::StringAttribute(value));
    Imf::FrameBuffer frame;
    const size_t xStride = sizeof(float) * size_t(image.channels);
    const size_t yStride = xStride * size_t(image.width);
    char* base = reinterpret_cast<char*>(const_cast<float*>(image.pixels.data()));
    for (size_t c = 0; c < names.size(); ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride, yStride));
    }
    std::vector<half> mask;
    if (!image.valid.empty()) {
      mask.reserve(image.valid.size());
      for (uint8_t v : image.valid) mask.push_back(half(v ? 1.0f : 0.0f));
      header.channels().insert(kValidChannel, Imf::Channel(Imf::HALF));
      frame.insert(kValidChannel,
                   Imf::Slice(Imf::HALF, reinterpret_cast<char*>(mask.data()), sizeof(half),
                              sizeof(half) * size_t(image.width)));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw InternalError("cannot write OpenEXR " + path + ": " + e.what());
  }
}

ExrContents readExr(const std::string& path) {
  ExrContents out;
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i dw = header.dataWindow();
    const long long w = (long long)dw.max.x - dw.min.x + 1, h = (long long)dw.max.y - dw.min.y + 1;
    if (w <= 0 || h <= 0 || w * h > (1LL << 30))
      throw InputError(path, "", "unsupported OpenEXR data window " + std::to_string(w) + " x " +
                                     std::to_string(h));
    std::vector<std::string> names;
    bool hasMask = false;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
      if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
        throw InputError(path, it.name(), "subsampled OpenEXR channels are not supported");
      if (std::string(it.name()) == kValidChannel) hasMask = true;
      else names.push_back(it.name());
    }
    std::vector<std::string> wanted;
    if (names.size() == 1) {
      wanted = names;
      out.channel = names[0];
    } else if (names.size() == 3 && std::find(names.begin(), names.end(), "R") != names.end() &&
               std::find(names.begin(), names.end(), "G") != names.end() &&
               std::find(names.begin(), names.end(), "B") != names.end()) {
      wanted = {"R", "G", "B"};
    } else {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InputError(path, "",
                       "expected OpenEXR channels R, G, B or a single channel, found " +
                           (list.empty() ? std::string("none") : list));
    }
    FloatImage& img = out.image;
    img.width = int(w);
    img.height = int(h);
    img.channels = int(wanted.size());
    img.pixels.assign(size_t(w * h) * wanted.size(), 0.0f);
    Imf::FrameBuffer frame;
    const size_t xStride = sizeof(float) * wanted.size();
    const size_t yStride = xStride * size_t(w);
    for (size_t c = 0; c < wanted.size(); ++c)
      frame.insert(wanted[c], Imf::Slice::Make(Imf::FLOAT, img.pixels.data() + c, dw, xStride,
                                               yStride));
    std::vector<float> mask;
    if (hasMask) {
      mask.assign(size_t(w * h), 1.0f);
      frame.insert(kValidChannel, Imf::Slice::Make(Imf::FLOAT, mask.data(), dw, sizeof(float),
                                                   sizeof(float) * size_t(w)));
    }
    file.setFrameBuffer(frame);
    file.readPixels(dw.min.y, dw.max.y);
    if (hasMask) {
      img.valid.resize(mask.size());
      for (size_t i = 0; i < mask.size(); ++i) img.valid[i] = mask[i] != 0.0f ? 1 : 0;
    }
    for (auto it = header.begin(); it != header.end(); ++it)
      if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
        out.metadata.emplace_back(it.name(), s->value());
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("cannot read OpenEXR: ") + e.what());
  }
  return out;
}

// =============================================================================================
// Numbers and ticks

double linearTickStep(double lo, double hi) { return stepFor(lo, hi).value(); }

std::vector<double> linearTicks(double lo, double hi) {
  if (!(hi > lo)) return {};
  return ticksOf(stepFor(lo, hi), lo, hi);
}

std::vector<double> logTicks(double lo, double hi) {
  std::vector<double> ticks;
  if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi)) return ticks;
  const auto inside = [&](double v) { return v >= lo * (1 - kTickEps) && v <= hi * (1 + kTickEps); };
  const int kLo = decadeBelow(lo), kHi = decadeBelow(hi);
  if (std::log10(hi / lo) < 3 - kTickEps) {
    for (int k = kLo; k <= kHi; ++k)
      for (int m : {1, 2, 5}) {
        const double v = k >= 0 ? m * pow10i(k) : m / pow10i(-k);
        if (inside(v)) ticks.push_back(v);
      }
    return ticks;
  }
  std::vector<int> decades;
  for (int k = kLo; k <= kHi; ++k)
    if (inside(pow10i(k))) decades.push_back(k);
  // Too many decades: those whose exponent is a multiple of the smallest stride that leaves at
  // most 9 labels.
  constexpr size_t kMaxLabels = 9;
  for (int stride = 1;; ++stride) {
    ticks.clear();
    for (int k : decades)
      if (k % stride == 0) ticks.push_back(pow10i(k));
    if (ticks.size() <= kMaxLabels) return ticks;
  }
}

std::string formatNumber(double value, int decimals) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  const double a = std::abs(value);
  char buf[64];
  if (a >= 1e7 || (a != 0 && a < 1e-4)) {
    std::snprintf(buf, sizeof buf, "%.2e", value);  // d.dde[+-]XX
    std::string s = buf;
    const size_t epos = s.find('e');
    std::string mantissa = s.substr(0, epos);
    const int exponent = std::atoi(s.c_str() + epos + 1);
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
    return mantissa + "e" + std::to_string(exponent);
  }
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 12), value);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // no -0
  const size_t start = s[0] == '-' ? 1 : 0;
  const size_t end = std::min(s.find('.'), s.size());
  for (size_t i = end; i > start + 3; i -= 3) s.insert(i - 3, 1, ' ');
  return s;
}

std::string formatTick(double value) {
  int decimals = 0;
  const double a = std::abs(value);
  while (decimals < 12) {
    const double scaled = a * pow10i(decimals);
    if (std::abs(scaled - std::round(scaled)) <= 1e-6 * std::max(1.0, scaled)) break;
    ++decimals;
  }
  return formatNumber(value, decimals);
}

std::string formatStatistic(double value) {
  const double a = std::abs(value);
  int decimals = 0;
  if (a == 0 || a >= 100) decimals = 0;
  else if (a >= 10) decimals = 1;
  else if (a >= 1) decimals = 2;
  else decimals = 2 - decadeBelow(a);
  return formatNumber(value, decimals);
}

// =============================================================================================
// Colours

uint8_t linearToSrgb8(double linear) {
  if (!(linear > 0)) return 0;  // also NaN
  if (linear >= 1) return 255;
  const double v = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255));
}

Rgb8 colourMap(double t) {
  if (!(t > 0)) t = 0;  // also NaN
  if (t > 1) t = 1;
  const double x = t * double(kViridis.size() - 1);
  const size_t i = std::min(size_t(x), kViridis.size() - 2);
  const double f = x - double(i);
  uint8_t c[3];
  for (int k = 0; k < 3; ++k) {
    const double v = kViridis[i][size_t(k)] * (1 - f) + kViridis[i + 1][size_t(k)] * f;
    c[k] = uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  }
  return {c[0], c[1], c[2]};
}

// =============================================================================================
// Layout

double FalseColourLayout::scalePosition(double value) const {
  double t;
  if (log) t = value > 0 ? (std::log10(value) - std::log10(min)) / (std::log10(max) - std::log10(min)) : 0.0;
  else t = (value - min) / (max - min);
  if (!(t > 0)) return 0;  // also NaN
  return std::min(t, 1.0);
}

int FalseColourLayout::barRow(double value) const {
  const double t = scalePosition(value);
  return bar_y + int(std::lround((1 - t) * (bar_height - 1)));
}

double FalseColourLayout::barValue(int y) const {
  const double t = bar_height > 1 ? 1 - double(y - bar_y) / (bar_height - 1) : 0.0;
  if (log) return std::pow(10.0, std::log10(min) + t * (std::log10(max) - std::log10(min)));
  return min + t * (max - min);
}

// =============================================================================================
// False colour

RgbaImage falseColour(const FloatImage& data, const FalseColourOptions& options,
                      FalseColourLayout* layoutOut) {
  if (data.width < 0 || data.height < 0) throw InternalError("falseColour: negative size");
  if (data.width > 0 && data.height > 0) checkFloatImage(data, "falseColour");
  if (data.channels != 1)
    throw InternalError("falseColour: " + std::to_string(data.channels) + " channels, expected 1");
  if (options.pixel_scale < 0)
    throw InternalError("falseColour: pixel_scale " + std::to_string(options.pixel_scale));

  const DataStats st = statsOf(data);
  const Scale sc = chooseScale(st, options);

  FalseColourLayout L;
  L.statistics.count = st.count;
  L.statistics.no_data = st.invalid;
  L.statistics.min = st.min;
  L.statistics.mean = st.mean;
  L.statistics.max = st.max;
  L.min = sc.lo;
  L.max = sc.hi;
  L.log = sc.log;
  L.ticks = sc.ticks;
  int s = options.pixel_scale;
  if (s == 0) s = std::max(1, 480 / std::max({data.width, data.height, 1}));
  L.pixel_scale = s;

  // Sizes. Text is drawn at 2x (titles 3x) so 7-unit digits are 14 pixels high.
  constexpr int kTextScale = 2, kTitle = 3, kMargin = 16, kGap = 28, kBarWidth = 28, kTickLen = 6;
  constexpr int kLine = kLineHeight * kTextScale;   // 24: one line of legend text
  constexpr int kCap = kCapHeight * kTextScale;     // 14: height of digits
  constexpr int kMinLabelPitch = kCap + 8;     // labels closer than this would touch
  const int W = data.width * s, H = data.height * s;

  int top = kMargin;
  if (!options.title.empty()) top += kLineHeight * kTitle + 4;
  L.data_x = kMargin;
  L.data_y = top;
  L.data_width = W;
  L.data_height = H;

  // The legend's text lines below the bar: statistics, then notes.
  struct Row {
    std::string name, value, unit;
  };
  std::vector<Row> stats;
  std::vector<std::string> notes;
  if (st.count) {
    stats.push_back({"min", formatStatistic(st.min), options.unit});
    stats.push_back({"mean", formatStatistic(st.mean), options.unit});
    stats.push_back({"max", formatStatistic(st.max), options.unit});
    if (st.min >= 0 && st.mean > 0) stats.push_back({"U0", formatNumber(st.min / st.mean, 2), ""});
  } else {
    notes.push_back("no valid data");
  }
  if (sc.log) notes.push_back("log scale");
  const std::string loText = tickLabel(sc, sc.lo), hiText = tickLabel(sc, sc.hi);
  if (st.count && (st.min < sc.lo || (sc.log && st.positive < st.count)))
    notes.push_back("< " + loText + " shown as " + loText);
  if (st.count && st.max > sc.hi) notes.push_back("> " + hiText + " shown as " + hiText);
  const bool showNoData = st.invalid > 0;

  const int legendX = L.data_x + W + kGap;
  L.bar_x = legendX;
  L.bar_y = top + kLine + 6;
  L.bar_width = kBarWidth;
  const int belowBar = 14 + kLine * int(stats.size() + notes.size() + (showNoData ? 1 : 0));
  L.bar_height = std::max(240, H - (L.bar_y - top) - belowBar);

  // Which ticks get labels: every k-th when they would crowd.
  size_t labelStride = 1;
  if (L.ticks.size() > 1) {
    int pitch = L.bar_height;
    for (size_t i = 1; i < L.ticks.size(); ++i)
      pitch = std::min(pitch, std::abs(L.barRow(L.ticks[i]) - L.barRow(L.ticks[i - 1])));
    while (labelStride < L.ticks.size() && int(labelStride) * pitch < kMinLabelPitch) ++labelStride;
  }
  const int labelX = L.bar_x + L.bar_width + kTickLen + 5;
  int legendRight = L.bar_x + L.bar_width + kTickLen;
  for (double t : L.ticks) legendRight = std::max(legendRight, labelX + textWidth(tickLabel(sc, t), kTextScale));
  legendRight = std::max(legendRight, legendX + textWidth(options.unit, kTextScale));
  int nameW = 0, valueW = 0;
  for (const Row& r : stats) {
    nameW = std::max(nameW, textWidth(r.name, kTextScale));
    valueW = std::max(valueW, textWidth(r.value, kTextScale));
  }
  const int space = textWidth("0", kTextScale);
  for (const Row& r : stats)
    legendRight = std::max(legendRight, legendX + nameW + space + valueW +
                                            (r.unit.empty() ? 0 : space + textWidth(r.unit, kTextScale)));
  for (const auto& n : notes) legendRight = std::max(legendRight, legendX + textWidth(n, kTextScale));
  const int swatchW = 28;
  if (showNoData)
    legendRight = std::max(legendRight, legendX + swatchW + space + textWidth("no data", kTextScale));

  const int legendBottom = L.bar_y + L.bar_height + belowBar;
  int width = legendRight + kMargin;
  if (!options.title.empty()) width = std::max(width, kMargin + textWidth(options.title, kTitle) + kMargin);
  const int height = std::max(top + H, legendBottom) + kMargin;

  Canvas c(width, height, kWhite);
  if (!options.title.empty()) drawText(&c, kMargin, kMargin, options.title, kTitle, kInk);

  // The data.
  for (int Y = 0; Y < H; ++Y)
    for (int X = 0; X < W; ++X) {
      const int px = L.data_x + X, py = L.data_y + Y;
      const int x = X / s, y = Y / s;
      c.set(px, py, usable(data, x, y) ? colourMap(L.scalePosition(data.at(x, y)))
                                       : noDataColour(px, py));
    }
  if (W > 0 && H > 0) c.frame(L.data_x, L.data_y, W, H, kFrame);

  // The colour bar: row y shows barValue(y), the same mapping as the data.
  for (int y = L.bar_y; y < L.bar_y + L.bar_height; ++y)
    c.fill(L.bar_x, y, L.bar_width, 1, colourMap(L.scalePosition(L.barValue(y))));
  c.frame(L.bar_x, L.bar_y, L.bar_width, L.bar_height, kFrame);
  drawText(&c, legendX, top, options.unit, kTextScale, kInk);

  // Contours, in the data and across the bar.
  if (options.contours) {
    std::vector<double> levels = options.contour_levels;
    if (levels.empty())
      for (double t : L.ticks)
        if (t > L.min && t < L.max) levels.push_back(t);
    std::sort(levels.begin(), levels.end());
    levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
    L.contour_levels = levels;
    if (W > 0 && H > 0 && !levels.empty()) {
      const std::vector<float> field = interpolatedField(data, s);
      std::vector<std::vector<int>> lines;  // per level: its pixels, in scan order
      for (double level : levels) {
        std::vector<uint8_t> mark(field.size(), 0);
        markContour(field, W, H, level, s >= 4, &mark);
        const Rgb8 line = contrastingLine(colourMap(L.scalePosition(level)));
        lines.emplace_back();
        for (int Y = 0; Y < H; ++Y)
          for (int X = 0; X < W; ++X)
            if (mark[size_t(Y) * size_t(W) + size_t(X)]) {
              c.set(L.data_x + X, L.data_y + Y, line);
              lines.back().push_back(Y * W + X);
            }
      }
      if (options.contour_labels) {
        // Each line gets its value once, in a white box centred on the line pixel nearest the
        // line's middle (in scan order) where the box fits inside the data and clear of the
        // other labels; a line with no such place stays unlabelled.
        struct Box {
          int x0, y0, x1, y1;
        };
        std::vector<Box> placed;
        constexpr int kPad = 4;
        for (size_t i = 0; i < levels.size(); ++i) {
          const std::vector<int>& px = lines[i];
          if (px.empty()) continue;
          const bool isTick = std::find(L.ticks.begin(), L.ticks.end(), levels[i]) != L.ticks.end();
          const std::string text = isTick ? tickLabel(sc, levels[i]) : formatTick(levels[i]);
          const int bw = textWidth(text, kTextScale) + 2 * kPad, bh = kCap + 2 * kPad;
          const int mx = px[px.size() / 2] % W, my = px[px.size() / 2] / W;
          long long bestD = -1;
          Box best{};
          for (int p : px) {
            const int X = p % W, Y = p / W;
            const Box b{X - bw / 2, Y - bh / 2, X - bw / 2 + bw, Y - bh / 2 + bh};
            if (b.x0 < 0 || b.y0 < 0 || b.x1 > W || b.y1 > H) continue;
            bool clear = true;
            for (const Box& o : placed)
              clear = clear && (b.x1 + kPad <= o.x0 || o.x1 + kPad <= b.x0 ||
                                b.y1 + kPad <= o.y0 || o.y1 + kPad <= b.y0);
            if (!clear) continue;
            const long long d = (long long)(X - mx) * (X - mx) + (long long)(Y - my) * (Y - my);
            if (bestD < 0 || d < bestD) {
              bestD = d;
              best = b;
            }
          }
          if (bestD < 0) continue;
          placed.push_back(best);
          c.fill(L.data_x + best.x0, L.data_y + best.y0, bw, bh, kWhite);
          drawText(&c, L.data_x + best.x0 + kPad, L.data_y + best.y0 + kPad, text, kTextScale, kInk);
        }
      }
    }
    for (double level : levels)
      if (level >= L.min && level <= L.max)
        c.fill(L.bar_x, L.barRow(level), L.bar_width, 1,
               contrastingLine(colourMap(L.scalePosition(level))));
  }

  // Ticks and their labels.
  for (size_t i = 0; i < L.ticks.size(); ++i) {
    const int row = L.barRow(L.ticks[i]);
    c.fill(L.bar_x + L.bar_width + 1, row, kTickLen - 1, 1, kInk);
    if (i % labelStride == 0)
      drawText(&c, labelX, row - kCap / 2, tickLabel(sc, L.ticks[i]), kTextScale, kInk);
  }

  // Statistics (values right-aligned), notes, the "no data" key.
  int y = L.bar_y + L.bar_height + 14;
  for (const Row& r : stats) {
    drawText(&c, legendX, y, r.name, kTextScale, kInk);
    const int valueRight = legendX + nameW + space + valueW;
    drawText(&c, valueRight - textWidth(r.value, kTextScale), y, r.value, kTextScale, kInk);
    if (!r.unit.empty()) drawText(&c, valueRight + space, y, r.unit, kTextScale, kInk);
    y += kLine;
  }
  for (const auto& n : notes) {
    drawText(&c, legendX, y, n, kTextScale, kInk);
    y += kLine;
  }
  if (showNoData) {
    for (int yy = y; yy < y + kCap; ++yy)
      for (int xx = legendX; xx < legendX + swatchW; ++xx) c.set(xx, yy, noDataColour(xx, yy));
    c.frame(legendX, y, swatchW, kCap, kFrame);
    drawText(&c, legendX + swatchW + space, y, "no data", kTextScale, kInk);
  }

  // What the legend says, to all digits, for whoever checks a picture against the tables.
  const auto exact = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  c.image.text = {{"dayflux:unit", options.unit},
                  {"dayflux:count", std::to_string(st.count)},
                  {"dayflux:no_data", std::to_string(st.invalid)}};
  if (st.count) {
    c.image.text.push_back({"dayflux:min", exact(st.min)});
    c.image.text.push_back({"dayflux:mean", exact(st.mean)});
    c.image.text.push_back({"dayflux:max", exact(st.max)});
  }

  if (layoutOut) *layoutOut = L;
  return std::move(c.image);
}

// =============================================================================================
// PNG

namespace {

uint32_t crc32(const std::string& bytes) {
  uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

void appendBigEndian(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += char((v >> shift) & 0xffu);
}

uint32_t bigEndianAt(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

// length, type, data, CRC of type and data
std::string pngChunk(const std::string& type, const std::string& data) {
  std::string out;
  appendBigEndian(out, uint32_t(data.size()));
  out += type + data;
  appendBigEndian(out, crc32(type + data));
  return out;
}

constexpr const char kPngSignature[] = "\x89PNG\r\n\x1a\n";

}  // namespace

void writePng(const std::string& path, const RgbaImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
    throw InternalError("PNG " + path + ": malformed image " + std::to_string(image.width) + " x " +
                        std::to_string(image.height) + " with " + std::to_string(image.rgba.size()) +
                        " bytes");
  std::string png;
  const auto append = [](void* context, void* bytes, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(bytes), size_t(size));
  };
  if (!stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4))
    throw InternalError("cannot encode PNG " + path);
  // stb writes no text chunks: they go in after the header (the signature and IHDR).
  constexpr size_t kAfterHeader = 8 + 12 + 13;
  if (!image.text.empty()) {
    if (png.size() < kAfterHeader || png.compare(12, 4, "IHDR") != 0)
      throw InternalError("PNG " + path + ": unexpected encoder output");
    std::string chunks;
    for (const auto& [keyword, text] : image.text) {
      const bool printable = std::all_of(keyword.begin(), keyword.end(), [](char ch) {
        const auto u = static_cast<unsigned char>(ch);
        return u >= 32 && u != 127;
      });
      if (keyword.empty() || keyword.size() > 79 || !printable || keyword.front() == ' ' ||
          keyword.back() == ' ' || text.find('\0') != std::string::npos)
        throw InternalError("PNG " + path + ": text keyword '" + keyword + "' is not allowed");
      chunks += pngChunk("tEXt", keyword + std::string(1, '\0') + text);
    }
    png.insert(kAfterHeader, chunks);
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out.write(png.data(), std::streamsize(png.size()));
  if (out) out.close();
  if (!out) throw InternalError("cannot write PNG " + path + ": " + std::strerror(errno));
}

ImageMetadata readPngText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be read");
  const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (png.compare(0, 8, std::string(kPngSignature, 8)) != 0) throw InputError(path, "", "not a PNG file");
  ImageMetadata text;
  for (size_t at = 8; at + 12 <= png.size();) {
    const size_t length = bigEndianAt(png, at);
    if (length > png.size() - at - 12) throw InputError(path, "", "truncated PNG chunk");
    const std::string type = png.substr(at + 4, 4);
    if (type == "tEXt") {
      const std::string data = png.substr(at + 8, length);
      const size_t nul = data.find('\0');
      if (nul != std::string::npos) text.push_back({data.substr(0, nul), data.substr(nul + 1)});
    }
    if (type == "IEND") break;
    at += 12 + length;
  }
  return text;
}

}  // namespace dayflux
