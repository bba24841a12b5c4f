#pragma once
// How occlusion() and indirectdiffuse() gather light, as BMRT's and Pixie's scenes ask for it:
// Option and Attribute "indirect" (BMRT), Attribute "irradiance" and "trace" (Pixie). Names
// whose meaning is this renderer's are read; those read but not honoured (finite-element
// radiosity) are warned about once each, by name.
#include <string>

#include "renderer/rib/Diagnostics.h"
#include "renderer/state/Attributes.h"
#include "renderer/state/Options.h"

namespace ribfarm::shading {

struct GatherSettings {
  // Above zero: calls on camera rays interpolate from the frame's irradiance cache where its
  // error estimate is below this (BMRT's and Pixie's "maxerror"); zero: every call traces.
  float maxError = 0;
  int samples = 0;            // rays a call takes when it names none ("nsamples"; 0: the builtin's 16)
  int maxDiffuseDepth = 1;    // gathers nested deeper than this see nothing (Pixie's "maxdiffusedepth")
  float maxPixelDistance = 20;  // a record's radius at most this many pixels (BMRT's "maxpixeldist")
  bool gradients = true;  // the cache's lookups use its records' gradients ("gradients", this renderer's)
  // The irradiance cache files this object's records come from before the frame's pre-pass
  // and go to after it (IrradianceCacheFile.h); empty: none. BMRT's Option "indirect"
  // "seedfile" and "savefile", or Pixie's Attribute "irradiance" "handle" with "filemode"
  // "r", "w" or "rw".
  std::string seedFile, saveFile;
};

// The frame's defaults, from Option "indirect"; warns about the options not honoured.
GatherSettings frameGatherSettings(const state::Options& o, const rib::DiagnosticSink& sink);
// An object's, from its attributes over the frame's; warns (through `sink`, about `primitive`)
// about the attributes not honoured.
GatherSettings objectGatherSettings(const state::Attributes& a, const GatherSettings& frame, const rib::Request& primitive,
                                    const rib::DiagnosticSink& sink);

}  // namespace ribfarm::shading
