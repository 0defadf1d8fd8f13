#pragma once
// Pictures of results (README.md, Results): float images as OpenEXR, and false-colour
// isolux pictures with a legend as PNG, for a lighting designer to show a client.
//
//  - writeExr / readExr: float32 OpenEXR, exact round trip (ZIP compression, lossless).
//  - falseColour: data (one channel) -> RGBA picture with colour bar, "nice" tick values, unit,
//    min / mean / max / uniformity of the valid data and optional isolux contour lines.
//  - writePng: RGBA -> PNG (stb_image_write), with text chunks (the legend's statistics); readPngText
//    reads them back. Same input gives the same bytes.
//  - linearToSrgb8: the standard sRGB transfer function, for tone mapping.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace dayflux {

// A float image, row-major, row 0 at the TOP. pixels.size() == width * height * channels,
// channels interleaved. `valid`, when not empty, has one entry per pixel (width * height):
// 0 marks "no data" (e.g. a grid point off the floor); empty means every pixel is valid.
struct FloatImage {
  int width = 0, height = 0;
  int channels = 1;  // 1 or 3
  std::vector<float> pixels;
  std::vector<uint8_t> valid;

  float at(int x, int y, int c = 0) const {
    return pixels[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c)];
  }
  bool isValid(int x, int y) const {
    return valid.empty() || valid[size_t(y) * size_t(width) + size_t(x)] != 0;
  }
};

using ImageMetadata = std::vector<std::pair<std::string, std::string>>;

// Writes `image` to `path` as OpenEXR, 32-bit float, ZIP compression (lossless, so the values
// read back are bit for bit those written, NaN and infinities included).
//  - channels 1: one channel named `channel` (e.g. "Y", "illuminance"); 3: "R", "G", "B"
//    (`channel` is then ignored).
//  - a non-empty `valid` mask is written as an extra HALF channel "valid" (1 data, 0 no data);
//    the values of invalid pixels are written as they are, so fill them (e.g. with 0 or NaN)
//    first if a plain viewer should show them as such.
//  - `metadata`: string attributes in the header, e.g. {"units", "lux"}. A name clashing with a
//    standard attribute of another type is an error.
// Throws InternalError when the image is malformed or the file cannot be written.
void writeExr(const std::string& path, const FloatImage& image, const std::string& channel,
              const ImageMetadata& metadata = {});

struct ExrContents {
  FloatImage image;
  std::string channel;     // the name of a single channel; empty for "R","G","B"
  ImageMetadata metadata;  // every string attribute of the header, sorted by name
};
// Reads a file with either R, G, B channels or exactly one channel (plus an optional "valid"
// mask channel); any pixel type is converted to float. Throws InputError (naming `path`) when
// the file is missing, is not OpenEXR or has another channel layout.
ExrContents readExr(const std::string& path);

struct FalseColourOptions {
  enum class Scale { Linear, Log };
  Scale scale = Scale::Linear;
  // The range the colour bar spans; NaN: automatic.
  //  - linear: from 0 (or a nice value below a negative minimum) to the first nice tick at or
  //    above the data maximum, so the bar always covers the data and both ends are labelled.
  //  - log: from the decade at or below the smallest positive value to the decade at or above
  //    the maximum, at most 6 decades (a few near-zero values do not squash the picture).
  // Values outside the range take the colour of the nearer end (the legend says so). On a log
  // scale zero and negative values are below any range: they take the bottom colour, and the
  // legend notes "< MIN shown as MIN". A fixed log minimum must be positive.
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  std::string unit = "lux";
  std::string title;  // drawn above the picture when not empty
  // Contour (isolux) lines where the data crosses a level: the legend's tick values strictly
  // inside the range, or `contour_levels` when that is not empty (e.g. {300, 500}); each level
  // is also marked across the colour bar.
  bool contours = false;
  std::vector<double> contour_levels;
  // Each contour line carries its value once, in a small white box on the line, where one fits
  // inside the data clear of the other labels.
  bool contour_labels = true;
  // Each data pixel becomes a pixel_scale x pixel_scale block (nearest neighbour: every block
  // shows its grid point's exact value, the colour of which is the bar's colour at that value).
  // Contour lines are traced on the bilinear interpolation between the block centres, so they
  // run smoothly between grid points instead of stepping along block edges. 0 (the default):
  // automatic, the largest factor that keeps the longer side at most 480 pixels, at least 1 (so
  // a 20 x 12 sensor grid becomes 480 x 288, and a rendered 800 x 600 view stays as it is).
  int pixel_scale = 0;
};

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // row-major, row 0 at the top, 4 bytes per pixel
  // PNG text chunks (tEXt), written in this order after the header: keywords of 1..79
  // printable Latin-1 characters, texts without NUL. falseColour puts its legend's statistics
  // here so that what a picture's legend says can be read back (readPngText).
  ImageMetadata text;
};

// The statistics a false-colour legend shows: of the valid, finite pixels; the others are "no
// data" and left out.
struct LegendStatistics {
  size_t count = 0;
  size_t no_data = 0;
  double min = 0, mean = 0, max = 0;  // 0 when count is 0
};

// Where falseColour put things, and the scale it used (for tests and callers that annotate).
struct FalseColourLayout {
  int data_x = 0, data_y = 0, data_width = 0, data_height = 0;  // picture of the data
  int pixel_scale = 1;
  int bar_x = 0, bar_y = 0, bar_width = 0, bar_height = 0;  // colour bar; its top row is max
  double min = 0, max = 1;
  bool log = false;
  std::vector<double> ticks;           // tick values, ascending (each marked and, unless they
                                       // crowd, labelled; crowded: every k-th from the bottom)
  std::vector<double> contour_levels;  // levels contour lines were drawn for (empty: none)
  LegendStatistics statistics;

  // Position of `value` along the scale, 0 at min and 1 at max, clamped to [0, 1].
  double scalePosition(double value) const;
  // The picture row of the bar that shows `value` (values outside the range: the end rows).
  int barRow(double value) const;
  // The value the bar shows at picture row y (bar_y <= y < bar_y + bar_height).
  double barValue(int y) const;
};

// A false-colour picture of `data` (channels == 1): the data on the left, the legend on the
// right on a white background with dark text: the unit, the colour bar with tick marks and
// values, then min / mean / max (and U0 = min / mean when the data is non-negative) of the
// valid pixels. Invalid and non-finite pixels are "no data": neutral grey with darker grey
// hatching, and the legend then shows a "no data" key, and they are left out of the statistics
// and the automatic range. The picture's text chunks hold the statistics to all digits:
// "dayflux:unit", "dayflux:count", "dayflux:no_data" and, when count > 0, "dayflux:min",
// "dayflux:mean", "dayflux:max". Throws InputError for an unusable fixed range (min >= max, or a
// log minimum <= 0) and InternalError for a malformed image.
RgbaImage falseColour(const FloatImage& data, const FalseColourOptions& options,
                      FalseColourLayout* layout = nullptr);

// Writes `image` as an 8-bit RGBA PNG, with its text chunks. Throws InternalError when it
// cannot (or a text chunk's keyword is not one PNG allows).
void writePng(const std::string& path, const RgbaImage& image);
// The tEXt chunks of a PNG file, in file order. Throws InputError (naming `path`) when the file
// is missing or not a PNG.
ImageMetadata readPngText(const std::string& path);

// The standard sRGB OETF: linear in [0, 1] (clamped; NaN -> 0) -> 8-bit sRGB, rounded to
// nearest. Multiply by an exposure first for tone mapping.
uint8_t linearToSrgb8(double linear);

// --- building blocks, exposed for tests -------------------------------------------------------

// The colour map (viridis, perceptually uniform, dark blue-violet -> teal -> green -> yellow) at
// t in [0, 1] (clamped), as 8-bit sRGB.
struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};
Rgb8 colourMap(double t);

// Ticks for a linear scale over [lo, hi]: every multiple of a 1-2-5 step (1, 2, 5, 10, 20, ...)
// inside the range, the step chosen for about 6 intervals. Values are the nearest doubles to the
// decimal ticks (0.6, not 0.6000000000000001).
std::vector<double> linearTicks(double lo, double hi);
// The step linearTicks uses for [lo, hi].
double linearTickStep(double lo, double hi);
// Ticks for a log scale over [lo, hi] (0 < lo < hi): the decades inside the range; when the
// range spans fewer than 3 decades also 2 and 5 times each decade (10, 20, 50, 100, ...); when
// there would be more than 9, only the decades whose exponent is a multiple of 2 (or 3, ...).
std::vector<double> logTicks(double lo, double hi);

// Numbers as the legend writes them: `decimals` digits after the point, thousands grouped with a
// space ("1 500", "12 000", "0.25"), no "-0"; magnitudes from 1e7 up or non-zero ones below 1e-4
// in exponent form ("2e7", "5e-5").
std::string formatNumber(double value, int decimals);
// Log tick label: as many decimals as the value's last significant digit needs (250 -> "250",
// 0.02 -> "0.02", 1500 -> "1 500"). Linear tick labels all have the step's decimals instead
// (0.5, 1.0, 1.5), so a column of them lines up.
std::string formatTick(double value);
// Statistics: at least 3 significant digits, no decimals from 100 up (1234.5 -> "1 235",
// 45.67 -> "45.7", 0.04567 -> "0.0457").
std::string formatStatistic(double value);

}  // namespace dayflux
