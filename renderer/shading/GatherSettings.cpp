#include "renderer/shading/GatherSettings.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ribfarm::shading {
namespace {

std::optional<float> number(const rib::Parameter& p) {
  float v = 0;
  if (p.floats() && !p.floats()->empty()) v = p.floats()->front();
  else if (p.ints() && !p.ints()->empty()) v = float(p.ints()->front());
  else return std::nullopt;
  return std::isfinite(v) ? std::optional(v) : std::nullopt;
}

// Sets s from one parameter of the category `category` ("indirect", "irradiance", "trace");
// false when the name is not one this renderer honours.
bool apply(const std::string& category, const rib::Parameter& p, GatherSettings& s) {
  const std::optional<float> v = number(p);
  if (category == "trace") {
    if (p.name != "maxdiffusedepth") return true;  // Attribute "trace" names read elsewhere or not gathering
    if (v) s.maxDiffuseDepth = std::clamp(int(*v), 0, 16);
    return true;
  }
  if (p.name == "maxerror") {
    if (v) s.maxError = std::max(0.f, *v);
    return true;
  }
  if (category == "indirect" && (p.name == "seedfile" || p.name == "savefile")) {
    if (p.strings() && !p.strings()->empty()) (p.name == "seedfile" ? s.seedFile : s.saveFile) = p.strings()->front();
    return true;
  }
  if (p.name == "gradients") {
    if (v) s.gradients = *v != 0;
    return true;
  }
  if (category == "indirect" && p.name == "nsamples") {
    if (v) s.samples = std::clamp(int(*v), 0, 1024);
    return true;
  }
  if (category == "indirect" && p.name == "maxpixeldist") {
    if (v && *v > 0) s.maxPixelDistance = *v;
    return true;
  }
  return false;
}

std::string why(const std::string& category) {
  if (category == "radiosity") return "finite-element radiosity is not computed (indirectdiffuse() and the indirect light gather by Monte Carlo)";
  return "this renderer has no such setting";
}

const std::string* text(const rib::Parameter& p) { return p.strings() && !p.strings()->empty() ? &p.strings()->front() : nullptr; }

}  // namespace

GatherSettings frameGatherSettings(const state::Options& o, const rib::DiagnosticSink& sink) {
  GatherSettings s;
  for (const auto& [category, params] : o.options) {
    if (category != "indirect" && category != "radiosity") continue;
    for (const rib::Parameter& p : params)
      if (category == "radiosity" || !apply(category, p, s))
        rib::report(sink, {}, "Option", rib::ErrorCode::Unimplement, rib::Severity::Warning,
                    "Option \"" + category + "\" \"" + p.name + "\" is read but not honoured: " + why(category));
  }
  return s;
}

GatherSettings objectGatherSettings(const state::Attributes& a, const GatherSettings& frame, const rib::Request& primitive,
                                    const rib::DiagnosticSink& sink) {
  GatherSettings s = frame;
  const std::string *handle = nullptr, *mode = nullptr;  // Pixie's cache file, and what is done with it
  for (const auto& [category, params] : a.attributes) {
    if (category != "indirect" && category != "irradiance" && category != "trace" && category != "radiosity") continue;
    for (const rib::Parameter& p : params) {
      if (category == "irradiance" && (p.name == "handle" || p.name == "filemode")) {
        (p.name == "handle" ? handle : mode) = text(p);
        continue;
      }
      if (category == "radiosity" || !apply(category, p, s))
        rib::report(sink, primitive, rib::ErrorCode::Unimplement, rib::Severity::Warning,
                    "Attribute \"" + category + "\" \"" + p.name + "\" is read but not honoured: " + why(category));
    }
  }
  if (mode && mode->find_first_not_of("rw") != std::string::npos)
    rib::report(sink, primitive, rib::ErrorCode::BadToken, rib::Severity::Warning,
                "Attribute \"irradiance\" \"filemode\" \"" + *mode + "\" is neither \"r\", \"w\" nor \"rw\": its letters r and w are used");
  // A handle without a file mode names a cache in memory alone, as in Pixie.
  if (handle && !handle->empty() && mode) {
    if (mode->find('r') != std::string::npos) s.seedFile = *handle;
    if (mode->find('w') != std::string::npos) s.saveFile = *handle;
  }
  return s;
}

}  // namespace ribfarm::shading
