#include "renderer/geometry/BlobbyField.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/geometry/VectorTransforms.h"
#include "renderer/rib/ArgumentViews.h"

namespace ribfarm::geometry {
namespace {

// The smooth blend of a blob at squared normalised distance r2: 1 at the centre, 0 from r = 1.
float blend(float r2) {
  if (!(r2 < 1)) return 0;
  const float f = 1 - r2;
  return f * f * f;
}

// The object-space box of the unit-space box [lo, hi] placed by `toObject`.
void placedBox(const state::Matrix4& toObject, Vec3f lo, Vec3f hi, Vec3f& lower, Vec3f& upper) {
  const float inf = std::numeric_limits<float>::infinity();
  lower = {inf, inf, inf};
  upper = -lower;
  for (int k = 0; k < 8; ++k) {
    Vec3f c = transformPoint(toObject, {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
    lower = {std::fmin(lower.x, c.x), std::fmin(lower.y, c.y), std::fmin(lower.z, c.z)};
    upper = {std::fmax(upper.x, c.x), std::fmax(upper.y, c.y), std::fmax(upper.z, c.z)};
  }
}

}  // namespace

std::optional<BlobbyField> BlobbyField::parse(const rib::Request& request, std::string& error) {
  const auto args = request.arg<rib::BlobbyArgs>();
  const rib::IntArray& code = args.code();
  const rib::FloatArray& floats = args.flt();
  const rib::StringArray& strings = args.str();
  BlobbyField field;
  size_t at = 0;
  auto fail = [&](size_t op, size_t index, const std::string& why) {
    error = "op " + std::to_string(op) + " (code index " + std::to_string(index) + "): " + why;
    return std::nullopt;
  };
  while (at < code.size()) {
    const size_t number = field.program_.size(), start = at;
    Instruction in;
    const int opcode = code[at++];
    auto operand = [&](int& out) {
      if (at >= code.size()) return false;
      out = code[at++];
      return true;
    };
    auto floatBlock = [&](size_t count, int& index) {
      return operand(index) && index >= 0 && size_t(index) + count <= floats.size();
    };
    switch (opcode) {
      case int(Op::Constant): {
        int index = 0;
        if (!floatBlock(1, index)) return fail(number, start, "constant needs the index of a float within the float array");
        in.op = Op::Constant;
        in.constant = std::isfinite(floats[size_t(index)]) ? floats[size_t(index)] : 0.f;
        break;
      }
      case int(Op::Ellipsoid):
      case int(Op::Segment): {
        const bool segment = opcode == int(Op::Segment);
        const size_t count = segment ? 23 : 16;
        int index = 0;
        if (!floatBlock(count, index))
          return fail(number, start, std::string(segment ? "segment" : "ellipsoid") + " needs the index of " +
                                         std::to_string(count) + " floats within the float array");
        const float* f = floats.data() + index;
        in.op = segment ? Op::Segment : Op::Ellipsoid;
        const float* m = segment ? f + 7 : f;
        const state::Matrix4 toObject = state::Matrix4::fromFloats(m);
        bool finiteMatrix = std::all_of(m, m + 16, [](float x) { return std::isfinite(x); });
        if (segment) {
          in.a = {f[0], f[1], f[2]};
          in.b = {f[3], f[4], f[5]};
          in.radius = f[6];
        }
        auto inverse = finiteMatrix ? toObject.inverse() : std::nullopt;
        in.vanishes = !inverse || !(in.radius > 0) || !std::isfinite(in.radius) || !finite(in.a) || !finite(in.b);
        if (!in.vanishes) {
          in.toUnit = *inverse;
          in.toObject = toObject;
          Vec3f r{in.radius, in.radius, in.radius};
          Vec3f lo = segment ? Vec3f{std::fmin(in.a.x, in.b.x), std::fmin(in.a.y, in.b.y), std::fmin(in.a.z, in.b.z)} - r
                             : Vec3f{-1, -1, -1};
          Vec3f hi = segment ? Vec3f{std::fmax(in.a.x, in.b.x), std::fmax(in.a.y, in.b.y), std::fmax(in.a.z, in.b.z)} + r
                             : Vec3f{1, 1, 1};
          placedBox(toObject, lo, hi, in.lower, in.upper);
          in.bounded = finite(in.lower) && finite(in.upper);
          in.vanishes = !in.bounded;
        }
        in.leaf = field.leaves_++;
        break;
      }
      case int(Op::RepellingPlane): {
        int name = 0, index = 0;
        if (!operand(name) || name < 0 || size_t(name) >= strings.size())
          return fail(number, start, "repelling plane needs the index of its depth map within the string array");
        if (!floatBlock(4, index)) return fail(number, start, "repelling plane needs the index of 4 floats within the float array");
        in.op = Op::RepellingPlane;
        const float* f = floats.data() + index;
        in.groundName = strings[size_t(name)];
        in.cutoff = f[0], in.sharpness = f[1], in.bulgeAt = f[2], in.bulge = f[3];
        // Parameters that are not finite, or a cut-off at or below the ground: no field.
        in.vanishes = !std::all_of(f, f + 4, [](float x) { return std::isfinite(x); }) || !(in.cutoff > 0);
        in.leaf = field.leaves_++;
        field.repelling_ = true;
        break;
      }
      case int(Op::Add):
      case int(Op::Multiply):
      case int(Op::Max):
      case int(Op::Min):
      case int(Op::Subtract):
      case int(Op::Divide):
      case int(Op::Negate):
      case int(Op::Identity): {
        in.op = Op(opcode);
        int count = opcode <= int(Op::Min) ? -1 : opcode <= int(Op::Divide) ? 2 : 1;
        if (count < 0 && (!operand(count) || count < 1))
          return fail(number, start, "operator " + std::to_string(opcode) + " needs a positive operand count");
        for (int k = 0; k < count; ++k) {
          int operandIndex = 0;
          if (!operand(operandIndex))
            return fail(number, start, "operator " + std::to_string(opcode) + " needs " + std::to_string(count) +
                                           " operands; the code array ends after " + std::to_string(k));
          if (operandIndex < 0 || size_t(operandIndex) >= number)
            return fail(number, start, "operand " + std::to_string(operandIndex) + " is not an earlier instruction (0 to " +
                                           std::to_string(int(number) - 1) + ")");
          in.operands.push_back(operandIndex);
        }
        break;
      }
      default:
        return fail(number, start, "unknown op code " + std::to_string(opcode) +
                                       " (0-7 operators, 1000-1003 primitive fields)");
    }
    field.program_.push_back(std::move(in));
  }
  if (field.program_.empty()) {
    error = "the code array is empty";
    return std::nullopt;
  }
  return field;
}

bool BlobbyField::sameProgram(const BlobbyField& other) const {
  if (other.program_.size() != program_.size()) return false;
  for (size_t k = 0; k < program_.size(); ++k)
    if (other.program_[k].op != program_[k].op || other.program_[k].operands != program_[k].operands) return false;
  return true;
}

Vec3f BlobbyField::carried(Vec3f p, const BlobbyField& later) const {
  Vec3f sum{};
  float total = 0;
  for (size_t k = 0; k < program_.size() && k < later.program_.size(); ++k) {
    const Instruction &in = program_[k], &to = later.program_[k];
    if ((in.op != Op::Ellipsoid && in.op != Op::Segment) || to.op != in.op || to.vanishes) continue;
    const float weight = primitive(in, p);
    if (!(weight > 0)) continue;
    Vec3f u = transformPoint(in.toUnit, p);
    if (in.op == Op::Segment) {
      const Vec3f axis = in.b - in.a;
      const float length2 = dot(axis, axis);
      const float s = length2 > 0 ? std::clamp(dot(u - in.a, axis) / length2, 0.f, 1.f) : 0.f;
      u = to.a + (to.b - to.a) * s + (u - (in.a + axis * s)) * (to.radius / in.radius);
    }
    sum += transformPoint(to.toObject, u) * weight;
    total += weight;
  }
  const Vec3f out = total > 0 ? sum / total : p;
  return finite(out) ? out : p;
}

std::vector<std::string> BlobbyField::groundNames() const {
  std::vector<std::string> names;
  for (const Instruction& in : program_)
    if (in.op == Op::RepellingPlane && !in.vanishes && std::find(names.begin(), names.end(), in.groundName) == names.end())
      names.push_back(in.groundName);
  return names;
}

void BlobbyField::readGrounds(const state::Matrix4& objectToWorld,
                              const std::function<void(const std::string& name, const std::string& why)>& refused) {
  objectToWorld_ = objectToWorld;
  std::vector<std::string> names;  // of grounds_, in order
  std::vector<std::string> unread;
  for (Instruction& in : program_) {
    if (in.op != Op::RepellingPlane || in.vanishes) continue;
    if (auto known = std::find(names.begin(), names.end(), in.groundName); known != names.end()) {
      in.ground = int(known - names.begin());
      continue;
    }
    if (std::find(unread.begin(), unread.end(), in.groundName) != unread.end()) continue;
    std::string why;
    std::optional<DepthMap> map = DepthMap::read(in.groundName, why);
    if (!map) {
      unread.push_back(in.groundName);
      refused(in.groundName, why);
      continue;
    }
    in.ground = int(grounds_.size());
    names.push_back(in.groundName);
    grounds_.push_back(std::move(*map));
  }
}

float BlobbyField::repulsion(float z, float A, float B, float C, float D) {
  if (!(z < A)) return 0;
  z = std::fmax(z, 1e-6f);
  // bump: the lowest-degree polynomial with bump(0) = 0, bump(1) = 1, bump(2) = 0 and first and
  // second derivatives 0 at 0 and 2; ease: smoothstep from 0 to 1.
  auto bump = [](float r) { return r <= 0 || r >= 2 ? 0.f : (((6 - r) * r - 12) * r + 8) * r * r * r; };
  const float e = z / A, ease = e * e * (3 - 2 * e);
  const float bulge = C > 0 ? D * bump(z / C) : 0.f;
  return (bulge - B / z) * (1 - ease);
}

float BlobbyField::repelling(const Instruction& in, Vec3f p) const {
  if (in.ground < 0) return 0;
  const DepthMap& map = grounds_[size_t(in.ground)];
  const DepthMap::Projected at = map.project(transformPoint(objectToWorld_, p));
  if (!at.inFront) return 0;
  const std::optional<float> ground = map.interpolated(at.x, at.y);
  if (!ground || !std::isfinite(*ground)) return 0;
  return repulsion(*ground - at.z, in.cutoff, in.sharpness, in.bulgeAt, in.bulge);
}

float BlobbyField::primitive(const Instruction& in, Vec3f p) const {
  if (in.vanishes) return 0;
  if (in.op == Op::RepellingPlane) return repelling(in, p);
  if (p.x < in.lower.x || p.y < in.lower.y || p.z < in.lower.z || p.x > in.upper.x || p.y > in.upper.y || p.z > in.upper.z)
    return 0;
  const Vec3f u = transformPoint(in.toUnit, p);
  if (in.op == Op::Ellipsoid) return blend(dot(u, u));
  const Vec3f axis = in.b - in.a;
  const float length2 = dot(axis, axis);
  const float s = length2 > 0 ? std::clamp(dot(u - in.a, axis) / length2, 0.f, 1.f) : 0.f;
  const Vec3f d = u - (in.a + axis * s);
  return blend(dot(d, d) / (in.radius * in.radius));
}

float BlobbyField::value(Vec3f p) const {
  thread_local std::vector<float> values;
  values.resize(program_.size());
  for (size_t i = 0; i < program_.size(); ++i) {
    const Instruction& in = program_[i];
    auto arg = [&](size_t k) { return values[size_t(in.operands[k])]; };
    float v = 0;
    switch (in.op) {
      case Op::Constant: v = in.constant; break;
      case Op::Ellipsoid:
      case Op::Segment:
      case Op::RepellingPlane: v = primitive(in, p); break;
      case Op::Add:
        for (size_t k = 0; k < in.operands.size(); ++k) v += arg(k);
        break;
      case Op::Multiply:
        v = 1;
        for (size_t k = 0; k < in.operands.size(); ++k) v *= arg(k);
        break;
      case Op::Max:
        v = arg(0);
        for (size_t k = 1; k < in.operands.size(); ++k) v = std::fmax(v, arg(k));
        break;
      case Op::Min:
        v = arg(0);
        for (size_t k = 1; k < in.operands.size(); ++k) v = std::fmin(v, arg(k));
        break;
      case Op::Subtract: v = arg(0) - arg(1); break;
      case Op::Divide: v = arg(1) != 0 ? arg(0) / arg(1) : 0.f; break;  // no infinity from a vanishing divisor
      case Op::Negate: v = -arg(0); break;
      case Op::Identity: v = arg(0); break;
    }
    values[i] = std::isfinite(v) ? v : 0.f;
  }
  return values.back();
}

Vec3f BlobbyField::gradient(Vec3f p, float h) const {
  auto d = [&](Vec3f e) { return (value(p + e) - value(p - e)) / (2 * h); };
  return {d({h, 0, 0}), d({0, h, 0}), d({0, 0, h})};
}

void BlobbyField::leafValues(Vec3f p, std::vector<float>& out) const {
  out.assign(size_t(leaves_), 0.f);
  for (const Instruction& in : program_)
    if (in.leaf >= 0) out[size_t(in.leaf)] = primitive(in, p);
}

bool BlobbyField::bounds(Vec3f& lower, Vec3f& upper) const {
  bool any = false;
  for (const Instruction& in : program_) {
    if (!in.bounded) continue;
    lower = any ? Vec3f{std::fmin(lower.x, in.lower.x), std::fmin(lower.y, in.lower.y), std::fmin(lower.z, in.lower.z)} : in.lower;
    upper = any ? Vec3f{std::fmax(upper.x, in.upper.x), std::fmax(upper.y, in.upper.y), std::fmax(upper.z, in.upper.z)} : in.upper;
    any = true;
  }
  return any;
}

}  // namespace ribfarm::geometry
