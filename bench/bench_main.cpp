// dayflux_bench: the speed of the item-buffer radiosity, measured, not asserted.
//
//   dayflux_bench hemicubes [--elements 1000,10000,50000] [--sizes 128,256,512]
//                           [--backends osmesa,egl] [--count N]
//       hemicubes per second (render + readback, and the CPU histogram with the hybrid step)
//   dayflux_bench solve [--elements ...] [--backends ...] [--repeat N]
//       progressive-refinement solve of a luminous-ceiling room to 1 % unshot
//   dayflux_bench pipeline SCENE [--repeat N] [dayflux solve options]
//       full solves of a scene, stage by stage: median, minimum and maximum of N runs (3)
//   dayflux_bench annual SCENE --epw FILE [--repeat N] [dayflux annual options]
//       a year of hours: daylight coefficients (by stage) and the hourly evaluation, N runs
//   dayflux_bench scaling SCENE [--epw FILE] [--elements 10000,20000,...] [dayflux options]
//       the scene meshed to each element count (by --element-size), solved (and, with --epw, run
//       for a year), each run in a process of its own so that its peak memory is its own
//
// Prints a table with the element counts and the peak resident memory. Every time is a median:
// of --count hemicubes (each from another element) in the hemicube mode, of --repeat N runs
// (default 3) in the others.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <functional>
#include <map>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "annual/annual_run.h"
#include "cmd/options.h"
#include "core/error.h"
#include "daylight/model_input.h"
#include "daylight/pipeline.h"
#include "radiosity/solver.h"
#include "scene/mesh.h"

using namespace dayflux;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

void rectangle(Scene& s, const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v, int m,
               const char* name) {
  Surface surface;
  surface.name = name;
  surface.material = m;
  surface.triangles.push_back({{o, o + u, o + u + v}});
  surface.triangles.push_back({{o, o + u + v, o + v}});
  s.surfaces.push_back(surface);
}

// A 6 x 4 x 3 m room lit by a luminous ceiling panel, with a desk.
Scene benchRoom() {
  Scene s;
  s.file = "<bench room>";
  Material wall, panel;
  wall.reflectance = glm::dvec3(0.6);
  panel.reflectance = glm::dvec3(0.8);
  panel.luminance = glm::dvec3(1500);
  s.materials = {wall, panel};
  const double W = 6, D = 4, H = 3;
  rectangle(s, {0, 0, 0}, {0, 0, D}, {W, 0, 0}, 0, "floor");
  rectangle(s, {0, H, 0}, {W, 0, 0}, {0, 0, D}, 0, "ceiling");
  rectangle(s, {0, 0, 0}, {0, H, 0}, {0, 0, D}, 0, "wall");
  rectangle(s, {W, 0, 0}, {0, 0, D}, {0, H, 0}, 0, "wall");
  rectangle(s, {0, 0, 0}, {W, 0, 0}, {0, H, 0}, 0, "wall");
  rectangle(s, {0, 0, D}, {0, H, 0}, {W, 0, 0}, 0, "wall");
  rectangle(s, {2.4, H - 0.02, 1.7}, {1.2, 0, 0}, {0, 0, 0.6}, 1, "panel");
  rectangle(s, {2, 0.75, 1.2}, {0, 0, 1.6}, {2, 0, 0}, 0, "desk top");
  return s;
}

// Element size giving about `target` elements in the bench room.
double sizeFor(const Scene& s, size_t target) {
  double size = 0.5;
  for (int i = 0; i < 40; ++i) {
    MeshOptions mo;
    mo.element_size = size;
    const size_t n = buildMesh(s, mo).elements.size();
    if (std::abs(double(n) - double(target)) < 0.05 * double(target)) break;
    size *= std::sqrt(double(n) / double(target));
  }
  return size;
}

struct Args {
  std::vector<size_t> elements{1000, 10000, 50000};
  std::vector<int> sizes{128, 256, 512};
  std::vector<std::string> backends{"osmesa", "egl"};
  int count = 40;   // hemicubes per configuration, each from another element
  int repeat = 3;   // solves per configuration
};

Args parse(int argc, char** argv, int first) {
  Args a;
  for (int i = first; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--elements") {
      a.elements.clear();
      for (auto& x : split(v)) a.elements.push_back(std::stoul(x));
    } else if (k == "--sizes") {
      a.sizes.clear();
      for (auto& x : split(v)) a.sizes.push_back(std::stoi(x));
    } else if (k == "--backends") {
      a.backends = split(v);
    } else if (k == "--count") {
      a.count = std::max(1, std::stoi(v));
    } else if (k == "--repeat") {
      a.repeat = std::max(1, std::stoi(v));
    } else {
      throw InputError("option " + k, "", "unknown bench option");
    }
  }
  return a;
}

// The back-end's context, or null (with a line saying why) where it does not work here.
std::unique_ptr<gl::Context> contextOrNull(const std::string& backend) {
  try {
    return gl::createOffscreenContext(gl::parseBackend(backend));
  } catch (const InternalError& e) {
    std::printf("%-8s unavailable: %s\n", backend.c_str(), e.what());
    return nullptr;
  }
}

int benchHemicubes(const Args& a) {
  std::printf("%-8s %-22s %9s %6s %12s %12s %12s\n", "backend", "renderer", "elements", "N",
              "render ms", "integrate ms", "hemicubes/s");
  const Scene scene = benchRoom();
  for (const auto& b : a.backends) {
    const std::unique_ptr<gl::Context> ctx = contextOrNull(b);
    if (!ctx) continue;
    for (size_t target : a.elements) {
      MeshOptions mo;
      mo.element_size = sizeFor(scene, target);
      const Mesh mesh = buildMesh(scene, mo);
      ItemScene items(*ctx, scene, mesh);
      for (int n : a.sizes) {
        HemicubeLayout layout(n);
        HemicubeIntegrator integrator(layout, items, HybridOptions{});
        std::vector<uint32_t> ids;
        std::vector<double> render, integrate;
        for (int k = 0; k < a.count; ++k) {
          const Element& e = mesh.elements[(size_t(k) * 7919) % mesh.elements.size()];
          const Frame f = Frame::fromNormal(e.normal);
          const glm::dvec3 eye = e.centroid + items.eyeOffset() * f.n;
          Stopwatch t;
          items.renderHemicube(layout, eye, f, DrawSet{}, ids);
          render.push_back(t.seconds());
          t.restart();
          integrator.integrate(ids, eye, f, kAllRoles, nullptr);
          integrate.push_back(t.seconds());
        }
        std::printf("%-8s %-22.22s %9zu %6d %12.2f %12.2f %12.1f\n", b.c_str(),
                    ctx->info().renderer.c_str(), mesh.elements.size(), n, 1e3 * median(render),
                    1e3 * median(integrate), 1.0 / (median(render) + median(integrate)));
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

int benchSolve(const Args& a) {
  std::printf("%-8s %9s %8s %6s %8s %10s %10s\n", "backend", "elements", "patches", "N", "shots",
              "solve s", "shots/s");
  const Scene scene = benchRoom();
  for (const auto& b : a.backends) {
    const std::unique_ptr<gl::Context> ctx = contextOrNull(b);
    if (!ctx) continue;
    for (size_t target : a.elements) {
      MeshOptions mo;
      mo.element_size = sizeFor(scene, target);
      const Mesh mesh = buildMesh(scene, mo);
      ItemScene items(*ctx, scene, mesh);
      for (int n : a.sizes) {
        SolverOptions so;
        so.hemicube = n;
        std::vector<double> seconds;
        size_t shots = 0;
        for (int k = 0; k < a.repeat; ++k) {
          RadiositySolver solver(items, kAllRoles, DrawSet{}, so);
          solver.addEmission();
          const SolverStats s = solver.solve();
          seconds.push_back(s.seconds);
          shots = s.shots;
        }
        const double t = median(seconds);
        std::printf("%-8s %9zu %8zu %6d %8zu %10.2f %10.1f\n", b.c_str(), mesh.elements.size(),
                    mesh.patches.size(), n, shots, t, double(shots) / t);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

// The command line of `dayflux COMMAND` from the benchmark's own arguments after its mode, with
// an --out of its own unless one is given.
cli::Parsed parseCommand(const char* command, int argc, char** argv, const char* out) {
  std::vector<std::string> args{command};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  if (std::find(args.begin(), args.end(), "--out") == args.end()) {
    args.push_back("--out");
    args.push_back(out);
  }
  return cli::parseArguments(args);
}

// `--repeat N` (default 3) is the benchmark's own: removed from the arguments passed on.
int takeRepeat(int& argc, char** argv) {
  int repeat = 3;
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::string(argv[i]) != "--repeat") continue;
    repeat = std::max(1, std::atoi(argv[i + 1]));
    for (int k = i; k + 2 < argc; ++k) argv[k] = argv[k + 2];
    argc -= 2;
    break;
  }
  return repeat;
}

// Peak resident memory of this process so far, MiB.
double peakMiB() {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

// Stage timings of repeated runs, in first-seen order, and their medians.
struct StageTable {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> seconds;
  void add(const std::string& name, double s) {
    if (!seconds.count(name)) names.push_back(name);
    seconds[name].push_back(s);
  }
  void print(const char* title, int repeat) const {
    std::printf("%-36s %10s %10s %10s   (%d runs)\n", title, "median s", "min s", "max s", repeat);
    for (const auto& n : names) {
      const auto& v = seconds.at(n);
      std::printf("%-36s %10.3f %10.3f %10.3f\n", n.c_str(), median(v),
                  *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
    }
  }
};

int benchPipeline(int argc, char** argv) {
  const int repeat = takeRepeat(argc, argv);
  const auto parsed = parseCommand("solve", argc, argv, "/tmp/dayflux-bench-out");
  Progress progress(true);
  StageTable table;
  SolveResult r;
  for (int k = 0; k < repeat; ++k) {
    r = runSolve(parsed.solve.request, progress);
    for (const auto& t : r.timings) table.add(t.name, t.seconds);
    table.add("total", r.total_seconds);
  }
  std::printf("scene %s\nrenderer %s (%s)\nelements %zu (interior %zu, exterior %zu, window %zu, "
              "opening %zu), patches %zu, sensors %zu\n",
              parsed.solve.request.scene_path.c_str(), r.gl.renderer.c_str(), r.gl.backend.c_str(),
              r.mesh.elements.size(), r.mesh.count(Role::Interior), r.mesh.count(Role::Exterior),
              r.mesh.count(Role::Window), r.mesh.count(Role::Opening), r.mesh.patches.size(),
              r.sensors.size());
  table.print("stage", repeat);
  std::printf("exterior shots %zu, interior shots %zu (residual %.2f %%), projections %zu, "
              "window elements %zu, peak memory %.0f MiB\n",
              r.exterior.shots, r.interior.shots,
              r.interior.injected > 0 ? 100 * r.interior.unshot / r.interior.injected : 0.0,
              r.projections, r.window_elements, peakMiB());
  return 0;
}

int benchAnnual(int argc, char** argv) {
  const int repeat = takeRepeat(argc, argv);
  const auto parsed = parseCommand("annual", argc, argv, "/tmp/dayflux-bench-annual");
  Progress progress(true);
  StageTable table;
  annual::AnnualResult r;
  for (int k = 0; k < repeat; ++k) {
    r = annual::runAnnual(parsed.annual.request, progress);
    for (const auto& t : r.coefficients.timings) table.add("coefficients: " + t.name, t.seconds);
    for (size_t i = 0; r.sets.size() > 1 && i < r.sets.size(); ++i) {
      table.add("coefficient set: " + r.set_labels[i], r.set_seconds[i]);
      for (const auto& t : r.sets[i].coefficients.timings) table.add("  " + r.set_labels[i] + ": " + t.name, t.seconds);
    }
    table.add("coefficients (total)", r.coefficient_seconds);
    table.add("hourly evaluation (8760 h)", r.hourly_seconds);
    if (!r.glare.empty()) table.add("  of which glare (" + std::to_string(r.glare.size()) + " views)", r.glare_seconds);
    table.add("total", r.total_seconds);
  }
  const auto& c = r.coefficients;
  std::printf("scene %s, weather %s\nrenderer %s (%s)\n", parsed.annual.request.solve.scene_path.c_str(),
              parsed.annual.request.epw_path.c_str(), c.gl.renderer.c_str(), c.gl.backend.c_str());
  std::printf("elements %zu (window %zu), sensors %zu, sky patches %zu, sun bins %zu, daylit hours %lld\n",
              c.elements, c.window_elements, r.sensors.size(), c.patches.size(), c.sun_bins.size(),
              (long long)r.daylit_hours);
  table.print("stage", repeat);
  std::printf("sDA300/50%% %.1f %%, ASE1000,250h %.1f %%, peak memory %.0f MiB\n", r.sda, r.ase,
              peakMiB());
  std::printf("%s %.1f %% (%zu coefficient sets)\n", annual::sdaLabel(r.lm83).c_str(), r.lm83.sda, r.sets.size());
  return 0;
}

// `--elements a,b,c` for the scaling mode: removed from the arguments passed on.
std::vector<size_t> takeElements(int& argc, char** argv) {
  std::vector<size_t> out{10000, 20000, 50000, 100000, 200000};
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::string(argv[i]) != "--elements") continue;
    out.clear();
    for (const auto& e : split(argv[i + 1])) out.push_back(size_t(std::max(1L, std::atol(e.c_str()))));
    for (int k = i; k + 2 < argc; ++k) argv[k] = argv[k + 2];
    argc -= 2;
    break;
  }
  return out;
}

std::string stagesLine(const std::vector<StageTime>& stages, const char* prefix = "") {
  std::string line;
  char buf[96];
  for (const auto& t : stages) {
    std::snprintf(buf, sizeof buf, "%s%s%s %.2f", line.empty() ? "" : ", ", prefix, t.name.c_str(), t.seconds);
    line += buf;
  }
  return line;
}

// Runs `work` in a child process (its own GL context, its own peak memory) and prints its line
// with that peak: the child writes the line to a pipe, the parent reads the child's usage.
void inChild(const std::function<std::string()>& work) {
  int fds[2];
  if (pipe(fds) != 0) throw InternalError("dayflux_bench: pipe failed");
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid < 0) throw InternalError("dayflux_bench: fork failed");
  if (pid == 0) {
    close(fds[0]);
    std::string line;
    int status = 0;
    try {
      line = work();
    } catch (const std::exception& e) {
      line = std::string("failed: ") + e.what();
      status = 1;
    }
    const ssize_t written = write(fds[1], line.data(), line.size());
    _exit(written == ssize_t(line.size()) ? status : 1);
  }
  close(fds[1]);
  std::string line;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) line.append(buf, size_t(n));
  close(fds[0]);
  int status = 0;
  struct rusage u {};
  wait4(pid, &status, 0, &u);
  std::printf("%s  peak %.0f MiB%s\n", line.c_str(), double(u.ru_maxrss) / 1024.0,
              WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "" : "  (FAILED)");
  std::fflush(stdout);
}

int benchScaling(int argc, char** argv) {
  const std::vector<size_t> targets = takeElements(argc, argv);
  bool annual_run = false;
  for (int i = 2; i < argc; ++i) annual_run = annual_run || std::string(argv[i]) == "--epw";
  const auto solve = parseCommand(annual_run ? "annual" : "solve", argc, argv, "/tmp/dayflux-bench-scaling");
  const SolveRequest base = annual_run ? solve.annual.request.solve : solve.solve.request;
  const Scene scene = loadModelForRun(base);
  std::printf("scaling: scene %s%s\n", base.scene_path.c_str(), annual_run ? ", solve and annual" : ", solve");
  for (size_t target : targets) {
    const double size = sizeFor(scene, target);
    inChild([&] {
      SolveRequest q = base;
      q.mesh.element_size = size;
      if (annual_run) q.daylight = sky::DaylightSpec{};  // the point solve under the default sky
      Progress quiet(true);
      const SolveResult r = runSolve(q, quiet);
      char head[160];
      std::snprintf(head, sizeof head, "%7zu elements (size %.3f m) solve  %7.2f s: ", r.mesh.elements.size(), size,
                    r.total_seconds);
      return std::string(head) + stagesLine(r.timings);
    });
    if (!annual_run) continue;
    inChild([&] {
      annual::AnnualRequest q = solve.annual.request;
      q.solve.mesh.element_size = size;
      Progress quiet(true);
      const annual::AnnualResult r = annual::runAnnual(q, quiet);
      char head[200];
      std::snprintf(head, sizeof head, "%7zu elements (size %.3f m) annual %7.2f s (coefficients %.2f, hours %.2f): ",
                    r.coefficients.elements, size, r.total_seconds, r.coefficient_seconds, r.hourly_seconds);
      return std::string(head) + stagesLine(r.coefficients.timings);
    });
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "hemicubes") return benchHemicubes(parse(argc, argv, 2));
    if (what == "solve") return benchSolve(parse(argc, argv, 2));
    if (what == "pipeline" && argc > 2) return benchPipeline(argc, argv);
    if (what == "annual" && argc > 2) return benchAnnual(argc, argv);
    if (what == "scaling" && argc > 2) return benchScaling(argc, argv);
    std::fprintf(stderr, "usage: dayflux_bench hemicubes|solve [options] | pipeline SCENE [options] | annual SCENE --epw FILE "
                         "[options] | scaling SCENE [--epw FILE] [--elements N,...] [options]\n");
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "dayflux_bench: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dayflux_bench: %s\n", e.what());
    return 1;
  }
}
