// `dayflux annual` from the outside: its files, and its refusals.
#include <doctest/doctest.h>

#include <array>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "support.h"

using dayflux::test::readFile;
using dayflux::test::runDayflux;
using dayflux::test::TempDir;
using dayflux::test::writeFile;

namespace {
const std::string kRoom = std::string(DAYFLUX_TEST_DATA) + "/scenes/window-box.gltf";
const std::string kEpw = std::string(DAYFLUX_EXAMPLES) + "/weather/dayflux-synthetic.epw";
}  // namespace

TEST_CASE("cli: an annual run writes per-sensor metrics and the spatial summary") {
  TempDir out("annual");
  const auto r = runDayflux({"annual", kRoom, "--epw", kEpw, "--grid", "0.8:0.5", "--element-size",
                             "0.25", "--out", out.path().string(), "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  std::istringstream csv(readFile(out.path() / "annual.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line.rfind("x,y,z,dx,dy,dz,da_pct,cda_pct,", 0) == 0);
  size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  const auto summary = nlohmann::json::parse(readFile(out.path() / "summary.json"));
  CHECK(summary["metrics"]["sensors"].get<size_t>() == rows);
  CHECK(summary["hours"]["occupied"].get<int>() == 3650);
  const double sda = summary["metrics"]["sda_300_50_pct"];
  CHECK(sda >= 0);
  CHECK(sda <= 100);
  CHECK(summary["coefficients"]["sky_patches"] == 145);
  CHECK(std::filesystem::file_size(out.path() / "grid-da.png") > 100);
}

TEST_CASE("cli: annual refuses what it cannot use, naming it") {
  TempDir out("annual-bad");
  auto refused = [&](std::vector<std::string> args, const std::string& mention) {
    args.insert(args.begin(), "annual");
    args.push_back("--out");
    args.push_back(out.path().string());
    args.push_back("--quiet");
    const auto r = runDayflux(args);
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(mention) != std::string::npos);
    CHECK(std::filesystem::is_empty(out.path()));
  };
  refused({kRoom, "--grid", "0.8:0.5"}, "--epw");
  refused({kRoom, "--epw", kEpw, "--grid", "0.8:0.5", "--sky", "cie:12"}, "--sky");
  refused({kRoom, "--epw", kEpw}, "sensors");
  refused({kRoom, "--epw", std::string(DAYFLUX_TEST_DATA) + "/epw/bad-hour.epw", "--grid", "0.8:0.5"},
          "bad-hour.epw");
  refused({kRoom, "--epw", kEpw, "--grid", "0.8:0.5", "--occupancy", "18-8"}, "--occupancy");
}

namespace {

struct AnnualRows {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  size_t column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    FAIL("no column " << name);
    return 0;
  }
};


AnnualRows readAnnualCsv(const std::filesystem::path& path) {
  AnnualRows t;
  std::istringstream in(readFile(path));
  std::string line;
  std::getline(in, line);
  t.header = dayflux::test::csvFields(line);
  while (std::getline(in, line)) t.rows.push_back(dayflux::test::csvFields(line));
  return t;
}

struct AnnualRun {
  dayflux::test::RunResult run;
  nlohmann::json summary;
  AnnualRows csv;
};

AnnualRun annualOf(const TempDir& dir, const std::string& name, std::vector<std::string> extra) {
  std::vector<std::string> args{"annual", kRoom, "--epw", kEpw, "--grid", "0.8:0.5:0.5", "--element-size", "0.25",
                                "--out", (dir.path() / name).string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  AnnualRun a;
  a.run = runDayflux(args);
  if (a.run.status != 0) return a;
  a.summary = nlohmann::json::parse(readFile(dir.path() / name / "summary.json"));
  a.csv = readAnnualCsv(dir.path() / name / "annual.csv");
  return a;
}

}  // namespace

TEST_CASE("cli: LM-83 with an operable shade: sDA no higher than without, ASE the same, the closed hours reported") {
  TempDir dir("annual-lm83");
  const auto rules = (dir.path() / "shade.json").string();
  writeFile(rules, R"({"rules": [{"object": "window", "shade": {"group": "south", "transmittance": 0.05, "reflectance": 0.6}}]})");
  const AnnualRun plain = annualOf(dir, "plain", {});
  const AnnualRun shaded = annualOf(dir, "shaded", {"--materials", rules});
  CAPTURE(plain.run.err);
  CAPTURE(shaded.run.err);
  REQUIRE(plain.run.status == 0);
  REQUIRE(shaded.run.status == 0);
  // Without shades the result says what it is not.
  const auto& p = plain.summary["lm83"];
  CHECK(p["operable_shading"] == false);
  CHECK(p["label"] == "sDA300/50% computed without operable shading");
  CHECK(plain.run.out.find("computed without operable shading") != std::string::npos);
  CHECK(p["sda_300_50_pct"].get<double>() == doctest::Approx(plain.summary["metrics"]["sda_300_50_pct"].get<double>()));
  // With the shade: LM-83's rule runs, the group's hours are reported, sDA can only fall.
  const auto& s = shaded.summary["lm83"];
  CHECK(s["operable_shading"] == true);
  CHECK(s["edition"] == "IES LM-83-12");
  REQUIRE(s["groups"].size() == 1);
  CHECK(s["groups"][0]["group"] == "south");
  const int64_t closed = s["groups"][0]["hours_closed"];
  CHECK(closed > 0);
  CHECK(closed <= 3650);
  CHECK(s["hours_any_closed"] == closed);
  CHECK(s["sda_300_50_pct"].get<double>() <= p["sda_300_50_pct"].get<double>());
  CHECK(s["sda_300_50_pct"].get<double>() < p["sda_300_50_pct"].get<double>());  // a 5 % shade in a sunny room
  CHECK(shaded.run.out.find("shade group 'south' closed " + std::to_string(closed)) != std::string::npos);
  // Shades open (the plain metrics) the shaded room is the plain room.
  CHECK(shaded.summary["metrics"]["sda_300_50_pct"] == plain.summary["metrics"]["sda_300_50_pct"]);
  // ASE is taken with the shades open: the same hours at every point; per point DA can only fall.
  const size_t ase = plain.csv.column("lm83_ase_hours"), da = plain.csv.column("lm83_da_pct");
  REQUIRE(plain.csv.rows.size() == shaded.csv.rows.size());
  for (size_t i = 0; i < plain.csv.rows.size(); ++i) {
    CAPTURE(i);
    CHECK(plain.csv.rows[i][ase] == shaded.csv.rows[i][ase]);
    CHECK(std::stod(shaded.csv.rows[i][da]) <= std::stod(plain.csv.rows[i][da]) + 1e-9);
  }
  CHECK(s["ase_1000_250h_pct"] == p["ase_1000_250h_pct"]);
  CHECK(s["ase_rule"] == "> 250 h");
  // The map of LM-83's DA only where shades were operated.
  CHECK(std::filesystem::file_size(dir.path() / "shaded" / "grid-lm83-da.png") > 100);
  CHECK(!std::filesystem::exists(dir.path() / "plain" / "grid-lm83-da.png"));
}

TEST_CASE("cli: LM-83's clock time: --dst names the rule in the output, a bad rule is refused") {
  TempDir dir("annual-dst");
  const AnnualRun us = annualOf(dir, "us", {"--dst", "us", "--dst-year", "2023"});
  CAPTURE(us.run.err);
  REQUIRE(us.run.status == 0);
  const std::string saving = us.summary["lm83"]["daylight_saving"];
  CHECK(saving.find("US rule") != std::string::npos);
  CHECK(saving.find("2023") != std::string::npos);
  CHECK(us.summary["lm83"]["occupied_hours"] == 3650);  // still ten clock hours a day
  for (const auto& d : us.summary["lm83"]["departures"]) CHECK(d.get<std::string>().find("standard time all year") == std::string::npos);
  const AnnualRun none = annualOf(dir, "none", {});
  REQUIRE(none.run.status == 0);
  bool said = false;
  for (const auto& d : none.summary["lm83"]["departures"]) said = said || d.get<std::string>().find("standard time all year") != std::string::npos;
  CHECK(said);
  // Clock time moves LM-83's summer hours an hour earlier in standard time: the hours at 300 lx
  // it counts change at points of the room, while the plain metrics (--occupancy, standard time)
  // stay as they were.
  const size_t lm83_da = us.csv.column("lm83_da_pct"), plain_da = us.csv.column("da_pct");
  REQUIRE(us.csv.rows.size() == none.csv.rows.size());
  size_t moved = 0;
  for (size_t i = 0; i < us.csv.rows.size(); ++i) {
    CHECK(us.csv.rows[i][plain_da] == none.csv.rows[i][plain_da]);
    moved += us.csv.rows[i][lm83_da] != none.csv.rows[i][lm83_da];
  }
  CHECK(moved * 2 > us.csv.rows.size());
  const AnnualRun bad = annualOf(dir, "bad", {"--dst", "mars"});
  CHECK(bad.run.status == 2);
  CHECK(bad.run.err.find("--dst") != std::string::npos);
}

TEST_CASE("cli: EN 17037: the daylight-factor method's level follows from annual.csv's daylight factors") {
  // The reference plane is the grid with its 0.5 m band along the walls left out; the level is
  // re-derived here from the per-point daylight factors and the targets the summary states.
  TempDir dir("annual-en17037");
  const AnnualRun a = annualOf(dir, "run", {});
  CAPTURE(a.run.err);
  REQUIRE(a.run.status == 0);
  const auto& e = a.summary["en17037"];
  CHECK(e["edition"] == "EN 17037:2018+A1:2021");
  CHECK(e["daylight_hours"] == 4380);
  const double median = e["median_diffuse_horizontal_lux"];
  CHECK(median > 0);
  REQUIRE(e["planes"].size() == 1);
  const auto& plane = e["planes"][0];
  const size_t df_col = a.csv.column("daylight_factor_pct");
  std::vector<double> df;
  for (const auto& row : a.csv.rows) df.push_back(std::stod(row[df_col]));
  CHECK(plane["points_counted"] == df.size());
  std::string highest = "not met";
  const char* names[] = {"minimum", "medium", "high"};
  const double targets[] = {300, 500, 750}, minimums[] = {100, 300, 500};
  for (int l = 0; l < 3; ++l) {
    CAPTURE(l);
    const double dt = 100 * targets[l] / median, dtm = 100 * minimums[l] / median;
    CHECK(e["daylight_factor_targets"][size_t(l)]["target_df_pct"].get<double>() == doctest::Approx(dt));
    size_t at_target = 0, at_minimum = 0;
    for (double d : df) {
      at_target += d >= dt;
      at_minimum += d >= dtm;
    }
    const bool met = 2 * at_target >= df.size() && 100 * at_minimum >= 95 * df.size();
    CHECK(plane["daylight_factor_method"]["levels"][size_t(l)]["met"] == met);
    if (met && highest == (l == 0 ? "not met" : names[l - 1])) highest = names[l];
  }
  CHECK(plane["daylight_factor_method"]["met"] == highest);
  CHECK(!e["not_confirmed"].empty());
  CHECK(a.run.out.find("EN 17037 daylight provision") != std::string::npos);
  // Exposure to sunlight: the south window of the box at 45 degrees north on 21 March, open to the
  // sky, sees the sun for most of the day (the hours themselves: tests/test_sunlight_exposure.cpp).
  const auto& sun = e["sunlight_exposure"];
  CHECK(sun["date"].get<std::string>().substr(4) == "-03-21");
  REQUIRE(sun["windows"].size() == 1);
  CHECK(sun["hours"].get<double>() > 4);
  CHECK(sun["met"] == "high");
  CHECK(a.run.out.find("EN 17037 exposure to sunlight, 03-21") != std::string::npos);
  const AnnualRun april = annualOf(dir, "april", {"--sunlight-date", "04-01"});
  CHECK(april.run.status == 2);
  CHECK(april.run.err.find("--sunlight-date") != std::string::npos);
}

TEST_CASE("cli: annual glare: every occupied hour of each view, its Ev the sensor's at the eye, its shades LM-83's") {
  // A sensor at the first view's eye, facing as it looks: the view's Ev each hour is that
  // sensor's illuminance (hourly.csv), read by the sensor's own hemicube. The window has an
  // operable blind: the view's LM-83 columns differ exactly in the hours LM-83 closed it.
  TempDir out("annual-glare");
  const auto pts = out.path() / "eye.pts";
  const auto rules = out.path() / "blind.json";
  writeFile(pts, "1.5 1.0 3.0 0 0 1\n");
  writeFile(rules, R"({"rules": [{"object": "window", "shade": {"group": "blind", "transmittance": 0.05, "reflectance": 0.6}}]})");
  const auto dir = out.path() / "run";
  const auto r = runDayflux({"annual", kRoom, "--epw", kEpw, "--sensors", pts.string(), "--element-size", "0.5",
                             "--materials", rules.string(), "--view", "1.5,1.0,3.0:0,0,1:60", "--view",
                             "1.5,1.0,3.0:0,0,-1:60", "--glare-fisheye", "64", "--glare-simplified", "--hourly",
                             "--threads", "3", "--out", dir.string(), "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  std::map<std::string, double> sensor_lux;  // "month,day,hour" -> lux at the eye
  {
    std::istringstream hourly(readFile(dir / "hourly.csv"));
    std::string line;
    std::getline(hourly, line);
    while (std::getline(hourly, line)) {
      const auto f = dayflux::test::csvFields(line);
      REQUIRE(f.size() == 4);
      sensor_lux[f[0] + "," + f[1] + "," + f[2]] = std::stod(f[3]);
    }
  }
  const auto summary = nlohmann::json::parse(readFile(dir / "summary.json"));
  std::istringstream csv(readFile(dir / "glare.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "view,month,day,hour,ev_lux,dgp,class,ev_lux_lm83,dgp_lm83,class_lm83,dgps_simplified");
  std::map<std::string, int> rows, switched;
  std::map<std::string, std::map<std::string, int>> classes, classes_lm83;
  std::map<std::string, std::array<int, 3>> above_lm83;
  bool first = true;
  int dark = 0, compared = 0;
  while (std::getline(csv, line)) {
    const auto f = dayflux::test::csvFields(line);
    REQUIRE(f.size() == 11);
    const std::string& view = f[0];
    if (first) {
      CHECK(view == "view 1");
      CHECK(f[1] + "," + f[2] + "," + f[3] == "1,1,9");  // 08:00-09:00 on 1 January
      first = false;
    }
    ++rows[view];
    ++classes[view][f[6]];
    ++classes_lm83[view][f[9]];
    const double hour = std::stod(f[3]), ev = std::stod(f[4]), dgp = std::stod(f[5]), ev_lm83 = std::stod(f[7]),
                 dgp_lm83 = std::stod(f[8]);
    CHECK(hour >= 9);  // 08:00-18:00: EPW hours 9 .. 18
    CHECK(hour <= 18);
    CHECK(dgp_lm83 <= dgp + 1e-4);  // the blind drawn never adds glare here
    switched[view] += ev_lm83 != ev;
    const double thresholds[] = {0.45, 0.40, 0.35};
    for (int l = 0; l < 3; ++l) above_lm83[view][size_t(l)] += dgp_lm83 > thresholds[l];
    // DGPs, Ev alone, capped like DGP.
    CHECK(std::abs(std::stod(f[10]) - std::min(1.0, 6.22e-5 * ev + 0.184)) <= 1e-4);
    if (ev == 0) {
      ++dark;
      CHECK(f[5] == "0.0029");  // 0.159 x the low-light factor at 0 lx, 0.017986
    }
    if (view == "view 1") {
      const double e = sensor_lux.at(f[1] + "," + f[2] + "," + f[3]);
      if (e > 50) {
        CHECK(ev == doctest::Approx(e).epsilon(0.025));
        ++compared;
      }
    }
  }
  CHECK(dark > 0);
  CHECK(compared > 3000);
  CHECK(rows["view 1"] == 3650);
  CHECK(rows["view 2"] == 3650);
  const auto& views = summary["glare"]["views"];
  REQUIRE(views.size() == 2);
  for (const auto& v : views) {
    const std::string name = v["view"];
    CAPTURE(name);
    CHECK(v["occupied_hours"] == 3650);
    // The summary's tallies are glare.csv's, class by class, for both shade states.
    for (const char* c : {"imperceptible", "perceptible", "disturbing", "intolerable"}) {
      CHECK(v["shades_open"]["hours_per_class"][c].get<int>() == classes[name][c]);
      CHECK(v["shades_lm83"]["hours_per_class"][c].get<int>() == classes_lm83[name][c]);
    }
    // EN 17037's shares from the CSV's rounded DGP: within an hour or two of the year's.
    const char* keys[] = {"0.45", "0.40", "0.35"};
    for (int l = 0; l < 3; ++l) {
      const double pct = v["shades_lm83"]["en17037_glare"]["pct_hours_dgp_above"][keys[l]];
      CHECK(std::abs(pct - 100.0 * above_lm83[name][size_t(l)] / 3650) <= 100.0 * 2 / 3650);
    }
  }
  // Facing the window, every hour the blind was closed changes the view; the sun is seen some
  // hours. Facing away, never.
  REQUIRE(summary["lm83"]["groups"].size() == 1);
  const int closed_hours = summary["lm83"]["groups"][0]["hours_closed"];
  CHECK(closed_hours > 0);
  CHECK(switched["view 1"] == closed_hours);
  CHECK(views[0]["sun_in_view_hours"].get<int>() > 0);
  CHECK(views[1]["sun_in_view_hours"].get<int>() == 0);
  CHECK(summary["glare"]["low_light_correction"] == true);
  CHECK(summary["glare"]["fisheye_pixels"] == 64);
  CHECK(r.out.find("EN 17037 glare, view 'view 1':") != std::string::npos);
  CHECK(std::filesystem::file_size(dir / "view-view-1-dgp-year.png") > 100);

  // On one thread (the coefficients drawn on one context, the hours' glare in one batch after
  // another) every result file is the same to the byte.
  const auto single = out.path() / "single";
  const auto r1 = runDayflux({"annual", kRoom, "--epw", kEpw, "--sensors", pts.string(), "--element-size", "0.5",
                              "--materials", rules.string(), "--view", "1.5,1.0,3.0:0,0,1:60", "--view",
                              "1.5,1.0,3.0:0,0,-1:60", "--glare-fisheye", "64", "--glare-simplified", "--hourly",
                              "--threads", "1", "--out", single.string(), "--quiet"});
  REQUIRE(r1.status == 0);
  for (const char* file : {"glare.csv", "annual.csv", "hourly.csv"}) {
    CAPTURE(file);
    CHECK(readFile(single / file) == readFile(dir / file));
  }
}

TEST_CASE("cli: annual glare options: the low-light correction off, a source threshold, refusals") {
  TempDir out("annual-glare-options");
  const auto dir = out.path() / "run";
  const auto r = runDayflux({"annual", kRoom, "--epw", kEpw, "--grid", "0.8:1.0", "--element-size", "0.5", "--view",
                             "1.5,1.0,3.0:0,0,1:60", "--glare-fisheye", "32", "--no-glare-low-light",
                             "--glare-threshold", "500", "--out", dir.string(), "--quiet"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto summary = nlohmann::json::parse(readFile(dir / "summary.json"));
  CHECK(summary["glare"]["low_light_correction"] == false);
  CHECK(summary["glare"]["source_threshold"] == "500 cd/m2");
  CHECK(summary["glare"]["fisheye_pixels"] == 32);
  const std::string csv = readFile(dir / "glare.csv");
  CHECK(csv.find(",0.0,0.1590,imperceptible,") != std::string::npos);  // a dark hour: DGP's constant alone
  CHECK(csv.find(",0.0,0.0029,") == std::string::npos);

  const auto bad_dir = out.path() / "bad";
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--glare-fisheye", "8"},
                                              std::vector<std::string>{"--glare-fisheye", "big"},
                                              std::vector<std::string>{"--view", "1,1:0,0,1:60"}}) {
    std::vector<std::string> args{"annual", kRoom, "--epw", kEpw, "--grid", "0.8:1.0"};
    args.insert(args.end(), bad.begin(), bad.end());
    args.insert(args.end(), {"--out", bad_dir.string(), "--quiet"});
    const auto refused = runDayflux(args);
    CAPTURE(refused.err);
    CHECK(refused.status == 2);
    CHECK(refused.err.find(bad[0]) != std::string::npos);
    CHECK(!std::filesystem::exists(bad_dir));
  }
}
