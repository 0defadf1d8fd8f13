#pragma once
// Glare over the year: for each view, each occupied hour's 180-degree fisheye from the view
// coefficients of the sets in use (view_coefficients.h), the sun's disc a source of its true size
// where the eye sees it, and its DGP (glare/glare.h) with evalglare's source detection, the
// low-light correction on by default (as dcglare applies it). Twice per hour where the model has
// operable shades: all open, and as LM-83's rule drew them that hour. From the hours: hours per
// DGP class, and EN 17037's glare criterion (en17037.h) over the occupied hours.
#include <array>
#include <string>
#include <vector>

#include "annual/en17037.h"
#include "annual/shade_sets.h"
#include "annual/view_coefficients.h"
#include "glare/glare.h"

namespace dayflux::annual {

struct AnnualGlareOptions {
  glare::GlareOptions glare = [] {
    glare::GlareOptions o;
    o.low_light = true;
    return o;
  }();
  int fisheye_size = 128;   // pixels across the hourly fisheyes
  bool simplified = false;  // also DGPs = 6.22e-5 Ev + 0.184 (Ev alone: blind to the sun's disc)
};

struct HourGlare {
  float ev = 0;   // lx
  float dgp = 0;  // with the low-light correction when asked
  // Of the DGP before it was rounded to float (0.45 as a float lies below 0.45).
  glare::GlareClass cls = glare::GlareClass::Imperceptible;
};

// One shade state's year for one view.
struct GlareYearSummary {
  std::array<int64_t, 4> hours_per_class{};  // glare::GlareClass order, over the occupied hours
  en17037::GlareCriterion en17037;
};

struct ViewGlareYear {
  std::string view;
  // Per weather record; meaningful where occupied. `lm83` equals `open` without operable shades.
  std::vector<HourGlare> open, lm83;
  std::vector<float> simplified;  // DGPs per record (shades open), when asked
  std::vector<bool> occupied;
  int64_t sun_in_view_hours = 0;  // occupied hours with the sun's disc seen (shades open)
  GlareYearSummary open_summary, lm83_summary;
};

class GlareYear {
 public:
  GlareYear(const Scene& scene, const std::vector<CoefficientSet>& sets, const AnnualGlareOptions& options,
            size_t records);
  bool empty() const { return views_.empty(); }
  // `closed`: LM-83's choice for the hour (ShadeChoice::closed bits over operableGroups).
  void addHour(size_t record, bool occupied, const HourOutside& hour, uint32_t closed);
  // Occupied hours at once, evaluated on up to `threads` threads; the same as adding each
  // (every hour writes only its own record). The outsides' pointers must stay valid until it
  // returns.
  struct OccupiedHour {
    size_t record = 0;
    uint32_t closed = 0;
    HourOutside outside;
  };
  void addHours(const std::vector<OccupiedHour>& hours, int threads);
  void addDarkHour(size_t record, bool occupied);
  std::vector<ViewGlareYear> result() const;

 private:
  HourGlare evaluate(size_t view, const HourOutside& hour, uint32_t closed, bool* sun_seen) const;
  const Scene& scene_;
  const std::vector<CoefficientSet>& sets_;
  AnnualGlareOptions options_;
  std::vector<int> operable_;
  std::vector<ViewGlareYear> views_;
};

// Whether set `set` is part of the room's light when the operable groups whose bits are set in
// `closed` (operableGroups' order) have their shades closed and the others open.
bool setInUse(const Scene& scene, const CoefficientSet& set, const std::vector<int>& operable, uint32_t closed);

}  // namespace dayflux::annual
