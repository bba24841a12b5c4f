#include "scenes/thesis/Camara.h"

#include <cmath>
#include <numbers>

#include <ri.h>

namespace ribfarm::thesis {

Camara::Camara(Vec3 position, Vec3 direction) : position_(position), direction_(direction) {
  // ColocaZ on the thesis's y-up direction (x, z, -y): roty turns the view about the
  // vertical, rotx tilts it up or down.
  double dx = direction.x, dy = direction.z, dz = -direction.y;
  if (dx == 0 && dy == 0 && dz == 0) return;
  double toDegrees = 180 / std::numbers::pi;
  double proyxz = std::sqrt(dx * dx + dz * dz);
  double roty = proyxz == 0 ? (dy < 0 ? 180 : 0) : toDegrees * std::acos(dz / proyxz);
  double proyyz = std::sqrt(dy * dy + proyxz * proyxz);
  double rotx = toDegrees * std::acos(proyxz / proyyz);
  if (dy <= 0) rotx = -rotx;
  if (dx > 0) roty = -roty;
  rotx_ = float(rotx);
  roty_ = float(roty);
}

void Camara::place() const {
  RiIdentity();
  RiRotate(rotx_, 1, 0, 0);
  RiRotate(roty_, 0, 1, 0);
  // The thesis's translation is in its y-up space: (x, z, -y) of the world position.
  RiTranslate(-position_.x, -position_.z, position_.y);
  RiRotate(90, -1, 0, 0);
}

}  // namespace ribfarm::thesis
