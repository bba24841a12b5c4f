#pragma once
// The scalar field of a Blobby request (RISpec 3.2, PRMan application note 31): a program of
// instructions, each a primitive field (constant 1000, ellipsoid 1001, segment 1002,
// repelling plane 1003) or an operator over earlier instructions' values (add 0, multiply 1,
// max 2, min 3, subtract 4, divide 5, negate 6, identity 7); the last instruction's value is
// the field, and the surface is where it equals kThreshold.
//
// An ellipsoid is the unit sphere placed by its matrix, a segment the points within `radius`
// of a line segment placed likewise; inside, each contributes the blend (1 - r^2)^3 of its
// normalised distance r, which is 1 at the centre and falls smoothly to 0 at r = 1, so a lone
// blob's surface lies at r = 1/2, where the blend is 27/64 (Aqsis, the other renderer with
// Blobby, draws the same level).
//
// A repelling ground plane (1003) reads the ground from a depth map (DepthMap.h): a point's
// height z above the ground is the depth the map recorded where the point projects less the
// point's own depth, both along the map camera's view axis (the map looks down on the ground).
// Its field is the repulsion of PRMan application note 31, (D bump(z/C) - B/z)(1 - ease(z/A)):
// 0 from the cut-off height A up, a bulge of height D peaking at z = C, and -B/z towards the
// ground (z clamped to 1e-6, so under the ground it is very negative). Where the point
// projects outside the map, or behind its camera, or onto no surface, there is no ground and
// the field is 0.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "renderer/core/Vector.h"
#include "renderer/geometry/DepthMap.h"
#include "renderer/rib/Request.h"
#include "renderer/state/Transform.h"

namespace ribfarm::geometry {

using core::Vec3f;

class BlobbyField {
 public:
  static constexpr float kThreshold = 27.f / 64;
  enum class Op : int {
    Add = 0, Multiply = 1, Max = 2, Min = 3, Subtract = 4, Divide = 5, Negate = 6, Identity = 7,
    Constant = 1000, Ellipsoid = 1001, Segment = 1002, RepellingPlane = 1003,
  };
  struct Instruction {
    Op op = Op::Constant;
    std::vector<int> operands;  // earlier instructions' indices (operators)
    float constant = 0;
    // Primitive fields: object space to the blob's unit space and back, and the segment's ends and radius.
    state::Matrix4 toUnit, toObject;
    bool vanishes = false;  // a singular matrix or zero radius: the blob has no field
    Vec3f a, b;
    float radius = 1;
    // The blob's box in object space (ellipsoids and segments; empty for the others).
    Vec3f lower, upper;
    bool bounded = false;
    int leaf = -1;  // the blob's number among the primitive fields, for vertex variables
    // Repelling planes: the depth map's name (its index among grounds_ once read) and A B C D.
    std::string groundName;
    int ground = -1;
    float cutoff = 0, sharpness = 0, bulgeAt = 0, bulge = 0;
  };

  // The program of `request`, or nullopt with `error` naming the instruction ("op 3 (code
  // index 7): ...") that is out of range.
  static std::optional<BlobbyField> parse(const rib::Request& request, std::string& error);

  float value(Vec3f p) const;
  // Towards increasing field (the surface's inside), by central differences of step h.
  Vec3f gradient(Vec3f p, float h) const;
  // Each primitive blob's own field at p, by leaf number.
  void leafValues(Vec3f p, std::vector<float>& out) const;
  // The union of the blobs' boxes (where the field may differ from its value far away).
  bool bounds(Vec3f& lower, Vec3f& upper) const;
  bool hasRepellingPlanes() const { return repelling_; }
  // Whether `other` (another motion sample) is the same program: the same instructions on the
  // same operands, the blobs placed and sized as they may be.
  bool sameProgram(const BlobbyField& other) const;
  // Point p near this field's surface carried to the same program at another motion sample:
  // each blob's motion (its unit space placed by `later`'s matrix, a segment's point kept at
  // its place along the segment and its distance in radii) applied to p and blended by the
  // blobs' fields at p, as a skinned mesh follows its bones. Where no blob reaches p, p.
  Vec3f carried(Vec3f p, const BlobbyField& later) const;
  // The names of the depth maps the repelling planes read, each once, in program order.
  std::vector<std::string> groundNames() const;
  // Reads the repelling planes' depth maps, each name once, for the blobs placed in the world
  // by objectToWorld; `refused` hears each map that cannot be read and why (its plane then
  // has no field).
  void readGrounds(const state::Matrix4& objectToWorld,
                   const std::function<void(const std::string& name, const std::string& why)>& refused);
  // The repulsion of a plane at height z above its ground (the application note's function).
  static float repulsion(float z, float A, float B, float C, float D);
  int leaves() const { return leaves_; }

 private:
  float primitive(const Instruction& in, Vec3f p) const;
  float repelling(const Instruction& in, Vec3f p) const;
  std::vector<Instruction> program_;
  std::vector<DepthMap> grounds_;
  state::Matrix4 objectToWorld_;
  int leaves_ = 0;
  bool repelling_ = false;
};

}  // namespace ribfarm::geometry
