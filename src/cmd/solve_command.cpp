#include "cmd/solve_command.h"

#include <cstdio>

#include "cmd/estimate.h"
#include "io/output_files.h"
#include "io/glare_outputs.h"
#include "io/mesh_glb.h"
#include "io/results.h"
#include "io/view_outputs.h"

namespace dayflux::cli {

void announceLongRun(const std::optional<RunEstimate>& estimate, Progress& progress) {
  if (estimate && estimate->seconds > kAnnounceSeconds) progress.message(describeEstimate(*estimate));
}

void printWarnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

int runSolveCommand(const SolveCommand& command) {
  Progress progress(command.quiet);
  // The output directory is checked first: a typo there should not cost a whole solve.
  OutputFiles out(command.out_dir);
  // The forecast reads the model once more; a quiet run would not show it, so it skips that.
  if (!command.quiet) announceLongRun(estimateSolve(command.request), progress);
  SolveRequest request = command.request;
  for (const ViewCamera& v : extraViews(command.views)) request.viewpoints.push_back({v.position, v.direction});
  const SolveResult result = runSolve(request, progress);
  if (!result.sensors.empty()) out.write("sensors.csv", sensorsCsv(result));
  const auto views = viewsOf(result.scene, extraViews(command.views), command.images.view_width);
  GlbInfo glb;
  out.write("mesh.glb", meshGlb(result, GlbOptions{}, &glb));
  progress.begin("glare", double(views.size()));
  const std::vector<ViewGlare> glare = evaluateViewGlare(command.request, result, views, command.glare);
  progress.end(std::to_string(glare.size()) + " views");
  progress.begin("pictures");
  auto images = writeImages(command.request, result, views, command.images, out);
  if (command.images.enabled) {
    const auto glare_images = writeGlareImages(glare, out);
    images.insert(images.end(), glare_images.begin(), glare_images.end());
  }
  progress.end(std::to_string(images.size()) + " files");
  auto summary = summaryJson(command.request, result);
  if (!glare.empty()) summary["glare"] = glareJson(glare, command.glare);
  images.insert(images.begin(), "mesh.glb");
  summary["files"] = images;
  summary["mesh_glb"] = {{"exposure", glb.exposure}, {"vertices", glb.vertices},
                         {"triangles", glb.triangles}};
  out.write("summary.json", summary.dump(2) + "\n");
  out.commit();
  // Warnings are part of the result, not progress: --quiet does not hide them.
  printWarnings(result.warnings);
  for (const ViewGlare& g : glare) {
    std::printf("%s: DGP %.3f (%s), vertical illuminance %.0f lx%s\n", g.name.c_str(), g.result.dgp,
                std::string(glare::glareClassName(g.result.cls)).c_str(), g.result.ev,
                g.sun_in_view ? ", the sun in view" : "");
  }
  if (!command.quiet) {
    std::fprintf(stderr, "done in %.2fs: %zu elements, %zu sensors -> %s\n", result.total_seconds,
                 result.mesh.elements.size(), result.sensors.size(), command.out_dir.c_str());
  }
  return 0;
}

}  // namespace dayflux::cli
