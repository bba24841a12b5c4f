#pragma once
// The options of a frame (RISpec 3.2 section 4.1): what is fixed for the whole image, set
// outside WorldBegin/WorldEnd. Defaults are the ones RISpec lists.
#include <array>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "renderer/state/ParamLists.h"
#include "renderer/state/Transform.h"

namespace ribfarm::state {

struct Display {
  std::string name, type, mode;
  rib::ParamList params;
};

struct Quantizer {
  int one = 0, min = 0, max = 0;
  float ditherAmplitude = 0;
};

// Camera "name": the camera as it stood when the request was made.
struct NamedCamera {
  std::string name;
  rib::ParamList params;
  TransformSamples worldToCamera;
};

struct ClippingPlane {
  std::array<float, 3> point, normal;
};

struct Options {
  int xResolution = 640, yResolution = 480;
  float pixelAspectRatio = 1;
  float frameAspectRatio = 0;                 // 0: derived from Format
  std::array<float, 4> screenWindow{};        // left right bottom top; unset when explicitScreenWindow is false
  bool explicitScreenWindow = false;
  std::array<float, 4> cropWindow{0, 1, 0, 1};  // xmin xmax ymin ymax
  ShaderCall projection{"orthographic", {}};
  float nearClip = kRiEpsilon, farClip = kRiInfinity;
  std::vector<ClippingPlane> clippingPlanes;
  float fStop = std::numeric_limits<float>::infinity(), focalLength = 0, focalDistance = 0;
  float shutterOpen = 0, shutterClose = 0;
  float pixelVariance = 0;
  float xSamples = 2, ySamples = 2;
  std::string pixelFilter = "gaussian";
  float filterXWidth = 2, filterYWidth = 2;
  float gain = 1, gamma = 1;
  ShaderCall imager;  // empty name: none
  std::map<std::string, Quantizer> quantizers{{"rgba", {255, 0, 255, 0.5f}}, {"z", {0, 0, 0, 0}}};
  std::vector<Display> displays;
  std::vector<ShaderCall> displayChannels;
  ShaderCall hider{"hidden", {}};
  int colorSamples = 3;
  std::vector<float> colorToRgb, rgbToColor;  // empty: plain RGB
  float relativeDetail = 1;
  NamedParamLists options;  // Option "name" ...
  std::vector<NamedCamera> cameras;

  // FrameAspectRatio, or the one Format implies.
  float effectiveFrameAspectRatio() const;
  // ScreenWindow, or the RISpec default: [-aspect, aspect] x [-1, 1] for wide frames,
  // [-1, 1] x [-1/aspect, 1/aspect] for tall ones.
  std::array<float, 4> effectiveScreenWindow() const;
};

}  // namespace ribfarm::state
