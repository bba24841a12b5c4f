#include "renderer/render/EmbreeDevice.h"

#include <memory>

namespace ribfarm::render {

RTCDevice embreeDevice() {
  struct Owner {
    RTCDevice device = rtcNewDevice(nullptr);
    ~Owner() { rtcReleaseDevice(device); }
  };
  static const Owner owner;  // thread-safe initialisation; released at exit
  return owner.device;
}

RTCScene newScene(RTCDevice device) {
  RTCScene scene = rtcNewScene(device);
  if (scene) rtcSetSceneFlags(scene, RTC_SCENE_FLAG_COMPACT);
  return scene;
}

}  // namespace ribfarm::render
