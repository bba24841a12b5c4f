#include "renderer/state/Options.h"

namespace ribfarm::state {

float Options::effectiveFrameAspectRatio() const {
  if (frameAspectRatio > 0) return frameAspectRatio;
  return float(xResolution) * pixelAspectRatio / float(yResolution);
}

std::array<float, 4> Options::effectiveScreenWindow() const {
  if (explicitScreenWindow) return screenWindow;
  float a = effectiveFrameAspectRatio();
  if (a >= 1) return {-a, a, -1, 1};
  return {-1, 1, -1 / a, 1 / a};
}

}  // namespace ribfarm::state
