#pragma once
// The camera as the thesis's Camara class places it: from a position and a view direction,
// two rotations (about x, then y) and a translation, on top of a 90-degree turn that makes
// the z-up world y-up (Annex 5, camara.C). Position and direction are given here in the
// z-up world; the thesis's own (y-up) values are (x, z, -y) of these.
#include "scenes/thesis/MeshBuilder.h"

namespace ribfarm::thesis {

class Camara {
 public:
  Camara(Vec3 position, Vec3 direction);
  // Writes the camera transform (before WorldBegin): Identity, the two rotations, the
  // translation and the turn to y-up.
  void place() const;

  Vec3 position() const { return position_; }
  Vec3 direction() const { return direction_; }
  float rotationX() const { return rotx_; }  // degrees, as the thesis's DameRotacionX
  float rotationY() const { return roty_; }

 private:
  Vec3 position_, direction_;
  float rotx_ = 0, roty_ = 0;
};

}  // namespace ribfarm::thesis
