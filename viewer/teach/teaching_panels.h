#pragma once
// What teaching mode draws: the hemicube panel (the unfolded item buffer, the delta form factors
// as a heat map, and the numbers they make), the projection panel (the plane's item buffer and
// its numbers), and in the scene the hemicube at its eye, outlines of the chosen element and the
// shooting patch, and the projection plane with the beam's edges.
#include <string>
#include <vector>

#include "scene/mesh.h"
#include "viewer/overlay.h"
#include "viewer/teach/hemicube_probe.h"
#include "viewer/teach/projection_probe.h"

namespace dayflux::viewer {

struct PanelPictures {
  unsigned first = 0, second = 0;  // textures
  std::string first_caption, second_caption;
  int first_width = 0, first_height = 0, second_width = 0, second_height = 0;
};

// A panel at the bottom left: up to two pictures with captions, then lines of text beside them.
void drawPanel(Overlay& o, int frame_height, const std::string& title, const PanelPictures& pictures,
               const std::vector<std::string>& lines);

// A half cube of edge `size` (m) at the probe's eye, oriented like its faces.
void drawHemicubeFrame(Overlay& o, const HemicubeProbe& probe, double size, Rgba colour);
void drawElementOutline(Overlay& o, const Mesh& mesh, uint32_t element, Rgba colour);
void drawPatchOutline(Overlay& o, const Mesh& mesh, uint32_t patch, Rgba colour);
// The plane's rectangle, a few of its cell rows, and the beam's edges through the scene.
void drawProjectionPlane(Overlay& o, const ProjectionProbe& probe, Rgba colour);

// The name a surface has in the glTF (the node or mesh name), for captions.
std::string surfaceLabel(const std::string& surface_name);

}  // namespace dayflux::viewer
