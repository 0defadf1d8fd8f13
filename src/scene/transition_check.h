#pragma once
// Windows and openings must face the room (docs/scene-conventions.md, section 11): flux crosses
// them from their back to their front. A transition surface modelled the other way round would
// shoot the sky's light out of the building and gather the room's. This finds them by looking
// along the surface's normal both ways: the front should meet the interior, the back the outside.
#include <string>
#include <vector>

#include "scene/scene.h"

namespace dayflux {

// Turns every transition surface whose back, not front, faces the interior (the rays from its
// back meet clearly more interior surfaces than those from its front), and returns one warning
// per surface turned.
std::vector<std::string> orientTransitions(Scene& scene);

}  // namespace dayflux
