#pragma once
// The check every model gets before it is solved (and `dayflux check` prints): what the model
// is, what is wrong with it, and what was done about it. What is unambiguous is fixed, and said
// (closed shells turned inside out); what is not is a warning, or an error that stops the run,
// each naming the surface or material and where it is.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace dayflux {

// A warning: what the model check found, and what it did about it. (What cannot be right, a
// value glTF forbids, is refused by the loader before the check runs.)
struct ModelProblem {
  std::string message;  // one line: what, where (node/material name, position), what to do
};

struct ModelReport {
  // What the model is.
  size_t interior_surfaces = 0, exterior_surfaces = 0, windows = 0, openings = 0;
  size_t luminous_surfaces = 0;
  size_t rooms = 0;        // closed shells of room surfaces that nothing encloses
  size_t open_groups = 0;  // other groups: open ones, and closed objects inside rooms
  size_t envelope_groups = 0;  // of the open groups, those checked for gaps (walls, floors...)
  glm::dvec3 bounds_low{0}, bounds_high{0};
  // The rooms' own bounds (interior surfaces, windows and openings), without the exterior: a
  // ground plane or a neighbouring block does not make a sensor 30 m away part of the rooms.
  glm::dvec3 rooms_low{0}, rooms_high{0};
  std::vector<ModelProblem> problems;

  void add(std::string message);
};

struct ModelCheckOptions {
  // Turn closed shells that face the wrong way round, and windows that face out of their room.
  bool fix_orientation = true;
};

// Checks `scene` and fixes what is unambiguous in place (the report says what). Materials with
// values glTF forbids are refused by the loader before this; what is found here is a warning.
ModelReport checkModel(Scene& scene, const ModelCheckOptions& options = {});

// The report as lines for a terminal: a summary of what the model is, then every problem.
std::vector<std::string> formatReport(const ModelReport& report);

}  // namespace dayflux
