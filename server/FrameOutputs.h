#pragma once
// What decides a frame's image files: its options (Format, CropWindow, Display, Exposure,
// Quantize, Imager), read from the frame's RIB with everything inside its world skipped, so
// the coordinator knows them without reading geometry or archives.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "renderer/state/FrameScene.h"

namespace ribfarm::server {

// The frame's scene with options only; nullptr when the RIB holds no frame.
std::shared_ptr<const state::FrameScene> frameOutputs(const std::string& rib, const std::string& sourceName);

// An error text when a Display of `frame` would be written outside the output directory
// (an absolute name, or one with ".."); nullopt when every display stays inside.
// `rib`: the frame's RIB, where an added display ("+name") is named with its '+'.
std::optional<std::string> displayOutsideOutput(const state::FrameScene& frame, std::string_view rib = {});

// The frame rate the scene asks its video to play at: Option "ribfarm" "fps", else Option
// "user" "fps" (what scenes/thesis writes); nullopt when neither gives a positive number.
std::optional<double> videoFrameRate(const state::FrameScene& frame);

}  // namespace ribfarm::server
