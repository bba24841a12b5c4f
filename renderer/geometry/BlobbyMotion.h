#pragma once
// A deforming Blobby's later motion samples. Each sample's iso-surface has a topology of its
// own, and Embree blurs one mesh between time steps; so the first sample's mesh is carried to
// each later sample by the blobs' own motion (BlobbyField::carried: every vertex follows the
// blobs that reach it, blended by their fields), and the samples share its faces. Blobs that
// move rigidly carry their surface exactly; where blobs part or merge between samples the
// neck is carried, not cut again.
#include <memory>
#include <optional>

#include "renderer/geometry/Shape.h"

namespace ribfarm::geometry {

// The iso-surface mesh `mesh` (a PointsPolygons request, makeBlobby's for `firstRequest`)
// carried to `sample`, a later motion sample; nullopt when the samples' programs differ.
std::optional<rib::Request> carriedBlobbyMesh(const rib::Request& mesh, const rib::Request& firstRequest,
                                              const rib::Request& sample);

// The shape of `sample` (a later motion sample of `firstRequest`, whose shape is `first`, the
// mesh makeBlobby made), or nullptr when `first` is no such mesh or the samples' programs
// differ (the caller renders the first sample and warns).
std::unique_ptr<Shape> carriedBlobby(const Shape& first, const rib::Request& firstRequest, const rib::Request& sample,
                                     const state::Attributes& attributes, const rib::DiagnosticSink& sink);

}  // namespace ribfarm::geometry
