#pragma once
// The sky dome as the thesis's BovedaCeleste class writes it: a hemisphere of radius 2000
// carrying the atmosphere shader, whose shader space is moved onto the camera (so altitude
// in the shader is height above the eye) and turned to the camera's heading; the dome casts
// no shadows. Clouds are spheres with the `nubes` surface drifting through `movimiento`.
#include "scenes/thesis/Camara.h"

namespace ribfarm::thesis {

// thesis: `cielo` as listed (analytic); trapezoid: `cielo_trapecio` (the adaptive
// trapezoid) with the dome's steps; trapezoid-listing: `cielo_trapecio` with the listing's own
// step defaults (iniciointegral, finintegral, k, incrementomin, incrementomax left unset);
// corrected: `cielo` with "model" "exact" (the exact, stable optical depth).
enum class SkyModel { Thesis, Trapezoid, Corrected, TrapezoidListing };

void emitSkyDome(const Camara& camera, SkyModel model, const float domeColor[3]);

// Four cloud spheres high over the site; frame `index` shifts their noise by `movimiento`.
void emitClouds(int index);

}  // namespace ribfarm::thesis
