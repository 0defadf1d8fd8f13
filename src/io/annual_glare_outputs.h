#pragma once
// The annual run's glare (annual/annual_glare.h): glare.csv (every occupied hour's vertical
// illuminance, DGP and class per view, shades open and as LM-83's rule drew them), its block of
// summary.json, its lines of the compliance table, and a picture of each view's year (day by
// hour, DGP in false colour, the classes' limits as contours).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "annual/annual_run.h"
#include "io/output_files.h"
#include "io/view_outputs.h"

namespace dayflux {

std::string glareCsv(const annual::AnnualRequest& request, const annual::AnnualResult& result);
nlohmann::ordered_json annualGlareJson(const annual::AnnualRequest& request, const annual::AnnualResult& result);
std::vector<std::string> glareComplianceLines(const annual::AnnualResult& result);
// view-<name>-dgp-year.png per view; returns the file names.
std::vector<std::string> writeGlareYearImages(const annual::AnnualResult& result, const ImageOptions& options,
                                              OutputFiles& out);

}  // namespace dayflux
