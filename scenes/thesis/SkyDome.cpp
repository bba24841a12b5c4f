#include "scenes/thesis/SkyDome.h"

#include <ri.h>

namespace ribfarm::thesis {
namespace {

constexpr float kDomeRadius = 2000;
// The thesis's net tilt of shader space about x (its -rotx then rotx + 5, Annex 5): it lifts
// the horizon in the shader a little, "the larger the rotation the more uniform the blue".
constexpr float kHorizonTilt = 5;

}  // namespace

void emitSkyDome(const Camara& camera, SkyModel model, const float domeColor[3]) {
  RiAttributeBegin();
  RiTransformBegin();
  Vec3 eye = camera.position();
  RiTranslate(eye.x, eye.y, eye.z);
  RiRotate(-camera.rotationY(), 0, 0, 1);
  RiRotate(kHorizonTilt, 1, 0, 0);
  // The dome's values in the thesis (BovedaCeleste and its main program).
  RtFloat densidad = 50, decremento = 200, k = 70, iluminacion = 1;
  RtFloat iniciointegral = 0, finintegral = 20, incrementomax = 0.5f, incrementomin = 0.001f;
  switch (model) {
    case SkyModel::Thesis:
      RiAtmosphere("cielo", "uniform float densidad", &densidad, "uniform float decremento", &decremento, "uniform float k", &k,
                   "uniform float iluminacion", &iluminacion, RI_NULL);
      break;
    case SkyModel::Corrected: {
      RtString exact = const_cast<char*>("exact");
      RiAtmosphere("cielo", "uniform float densidad", &densidad, "uniform float decremento", &decremento, "uniform float k", &k,
                   "uniform float iluminacion", &iluminacion, "uniform string model", &exact, RI_NULL);
      break;
    }
    case SkyModel::Trapezoid:
      RiAtmosphere("cielo_trapecio", "uniform float densidad", &densidad, "uniform float decremento", &decremento,
                   "uniform float iniciointegral", &iniciointegral, "uniform float finintegral", &finintegral, "uniform float k", &k,
                   "uniform float incrementomax", &incrementomax, "uniform float incrementomin", &incrementomin,
                   "uniform float iluminacion", &iluminacion, RI_NULL);
      break;
    case SkyModel::TrapezoidListing:
      RiAtmosphere("cielo_trapecio", "uniform float densidad", &densidad, "uniform float decremento", &decremento,
                   "uniform float iluminacion", &iluminacion, RI_NULL);
      break;
  }
  RiTransformEnd();
  RtColor color = {domeColor[0], domeColor[1], domeColor[2]};
  RiColor(color);
  RtString none = const_cast<char*>("none");
  RiAttribute("render", "uniform string casts_shadows", &none, RI_NULL);
  // zmin = radius, zmax = 0, as the thesis's listing passes them: the upper hemisphere.
  RiSphere(kDomeRadius, kDomeRadius, 0, 360, RI_NULL);
  RiAttributeEnd();
}

void emitClouds(int index) {
  struct Cloud {
    float x, y, z, radius;
  };
  // North of the site, in the camera's view, 250-380 m up.
  const Cloud clouds[] = {{-420, 650, 300, 70}, {-60, 820, 380, 90}, {300, 700, 260, 60}, {620, 900, 340, 80}};
  // nubes marches 20 units in object space: a sphere of radius 10 scaled to the cloud's size.
  constexpr float kObjectRadius = 10;
  int n = 0;
  for (const Cloud& c : clouds) {
    RiAttributeBegin();
    RtString none = const_cast<char*>("none");
    RiAttribute("render", "uniform string casts_shadows", &none, RI_NULL);
    // Each cloud drifts its own way through the noise, a little each frame.
    RtPoint movimiento = {0.1f + 0.04f * float(index), 0.1f + 0.015f * float(index) * float(n % 2 ? 1 : -1), 0.1f + 0.01f * float(index)};
    RiSurface("nubes", "uniform point movimiento", movimiento, RI_NULL);
    RiTranslate(c.x, c.y, c.z);
    float s = c.radius / kObjectRadius;
    RiScale(s, s, s * 0.45f);
    RiSphere(kObjectRadius, -kObjectRadius, kObjectRadius, 360, RI_NULL);
    RiAttributeEnd();
    ++n;
  }
}

}  // namespace ribfarm::thesis
