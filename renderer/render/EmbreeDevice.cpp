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

}  // namespace ribfarm::render
