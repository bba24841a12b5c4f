// The tables generated from Requests.ri: every request survives the writer and the reader in
// both encodings, and the categories, blocks, scopes and views say what RISpec says.
#include <gtest/gtest.h>

#include "renderer/rib/ArgumentViews.h"
#include "renderer/rib/RibWriter.h"
#include "renderer/rib/Signature.h"
#include "tests/rib/RecordingHandler.h"

namespace ribfarm::rib {
namespace {

using testing::parse;

std::vector<RequestId> allRequests() {
  std::vector<RequestId> ids;
  for (int k = 0; k < kRequestCount; ++k) ids.push_back(RequestId(k));
  return ids;
}

// A request of the first form of its signature, each slot holding a value of its kind.
Request sampleRequest(RequestId id) {
  Request r;
  r.id = id;
  for (const Slot& slot : signatureOf(id).forms.front().slots) {
    switch (slot.kind) {
      case SlotKind::Float: r.args.emplace_back(1.5f); break;
      case SlotKind::Int: r.args.emplace_back(int32_t(2)); break;
      case SlotKind::String: r.args.emplace_back(std::string("name")); break;
      case SlotKind::Handle: r.args.emplace_back(int32_t(3)); break;
      case SlotKind::FloatArray: r.args.emplace_back(FloatArray(size_t(slot.fixedCount ? slot.fixedCount : 3), 0.25f)); break;
      case SlotKind::IntArray: r.args.emplace_back(IntArray{1, 0}); break;
      case SlotKind::StringArray: r.args.emplace_back(StringArray{"a", "b"}); break;
      case SlotKind::Basis: r.args.emplace_back(std::string("bezier")); break;
      case SlotKind::Params: break;
    }
  }
  if (id == RequestId::Declare) r.args = {std::string("Kd"), std::string("uniform float")};
  return r;
}

std::string write(const std::vector<Request>& requests, RibEncoding encoding) {
  std::string out;
  RibWriter w([&](const char* d, size_t n) { out.append(d, n); return true; }, {encoding});
  for (const Request& r : requests) w.request(r);
  EXPECT_TRUE(w.close());
  return out;
}

TEST(RequestTable, EveryRequestRoundTripsThroughWriterAndReader) {
  std::vector<Request> requests;
  for (RequestId id : allRequests()) requests.push_back(sampleRequest(id));
  for (RibEncoding encoding : {RibEncoding::Ascii, RibEncoding::Binary}) {
    auto read = parse(write(requests, encoding));
    EXPECT_TRUE(read.ok) << ::testing::PrintToString(read.messages());
    ASSERT_EQ(read.requests.size(), requests.size());
    for (size_t k = 0; k < requests.size(); ++k)
      EXPECT_TRUE(read.requests[k].sameAs(requests[k])) << requests[k].name() << (encoding == RibEncoding::Ascii ? " (ASCII)" : " (binary)");
  }
}

TEST(RequestTable, NamesFindTheirIds) {
  for (RequestId id : allRequests()) EXPECT_EQ(findRequest(requestName(id)), id) << requestName(id);
  EXPECT_EQ(findRequest("Spheres"), std::nullopt);
}

TEST(RequestTable, BlocksPairABeginWithItsEnd) {
  int blocks = 0;
  for (RequestId id : allRequests()) {
    std::string_view name = requestName(id);
    if (opensBlock(id)) {
      ++blocks;
      const RequestId end = blockPartner(id);
      EXPECT_TRUE(closesBlock(end)) << name;
      EXPECT_EQ(blockPartner(end), id) << name;
      EXPECT_TRUE(name.ends_with("Begin")) << name;
      EXPECT_EQ(std::string(requestName(end)), std::string(name.substr(0, name.size() - 5)) + "End");
    } else if (!closesBlock(id)) {
      EXPECT_EQ(blockPartner(id), id) << name;
    }
    EXPECT_FALSE(opensBlock(id) && closesBlock(id)) << name;
  }
  EXPECT_EQ(blocks, 10);  // Frame World Attribute Transform Solid Object Motion Archive If Resource
}

TEST(RequestTable, CategoriesFollowRISpec) {
  EXPECT_EQ(requestCategory(RequestId::Format), RequestCategory::Option);
  EXPECT_EQ(requestCategory(RequestId::Surface), RequestCategory::Attribute);
  EXPECT_EQ(requestCategory(RequestId::Basis), RequestCategory::Attribute);
  EXPECT_EQ(requestCategory(RequestId::Rotate), RequestCategory::Transform);
  EXPECT_EQ(requestCategory(RequestId::Procedural), RequestCategory::Primitive);
  EXPECT_EQ(requestCategory(RequestId::MakeShadow), RequestCategory::Texture);
  EXPECT_EQ(requestCategory(RequestId::Resource), RequestCategory::Resource);
  EXPECT_EQ(requestCategory(RequestId::WorldBegin), RequestCategory::Block);
  EXPECT_EQ(primitiveFamily(RequestId::Torus), PrimitiveFamily::Quadric);
  EXPECT_EQ(primitiveFamily(RequestId::PatchMesh), PrimitiveFamily::Patch);
  EXPECT_EQ(primitiveFamily(RequestId::Geometry), PrimitiveFamily::None);
}

TEST(RequestTable, PredicatesAgreeWithTheCategories) {
  int options = 0, primitives = 0;
  for (RequestId id : allRequests()) {
    const RequestCategory category = requestCategory(id);
    std::string_view name = requestName(id);
    if (isPrimitive(id)) {
      ++primitives;
      EXPECT_EQ(category, RequestCategory::Primitive) << name;
      EXPECT_TRUE(allowedInMotion(id)) << name;
      EXPECT_TRUE(signatureOf(id).forms.front().hasParams()) << name << " carries vertex data in its parameters";
    }
    if (category == RequestCategory::Option) {
      ++options;
      EXPECT_EQ(requestScope(id), RequestScope::OutsideWorld) << name;
    }
    if (category == RequestCategory::Primitive) EXPECT_EQ(requestScope(id), RequestScope::World) << name;
    if (allowedInMotion(id)) EXPECT_TRUE(isPrimitive(id) || category == RequestCategory::Transform) << name;
    if (opensBlock(id) || closesBlock(id)) EXPECT_EQ(category, RequestCategory::Block) << name;
  }
  EXPECT_EQ(options, 22);
  EXPECT_EQ(primitives, 18);
  EXPECT_EQ(requestScope(RequestId::ElseIf), RequestScope::If);
  EXPECT_EQ(requestScope(RequestId::Else), RequestScope::If);
}

TEST(RequestTable, FileArgumentsNameWhatTheRequestReads) {
  auto roles = [](RequestId id) {
    std::vector<std::pair<int, FileRole>> out;
    for (const FileArgument& f : fileArguments(id)) out.emplace_back(f.slot, f.role);
    return out;
  };
  using Roles = std::vector<std::pair<int, FileRole>>;
  EXPECT_EQ(roles(RequestId::Surface), (Roles{{0, FileRole::Shader}}));
  EXPECT_EQ(roles(RequestId::ReadArchive), (Roles{{0, FileRole::Archive}}));
  EXPECT_EQ(roles(RequestId::MakeTexture), (Roles{{0, FileRole::TextureRead}, {1, FileRole::TextureMade}}));
  EXPECT_EQ(roles(RequestId::MakeCubeFaceEnvironment).size(), 7u);
  EXPECT_TRUE(roles(RequestId::Sphere).empty());
  for (RequestId id : allRequests())
    for (const FileArgument& f : fileArguments(id))
      EXPECT_EQ(signatureOf(id).forms.front().slots.at(f.slot).kind, SlotKind::String) << requestName(id);
}

TEST(RequestTable, ValueSetsCheckStringArguments) {
  ASSERT_EQ(valueSets(RequestId::Projection).size(), 1u);
  const ValueSet& projection = valueSets(RequestId::Projection)[0];
  EXPECT_EQ(projection.what, "projection");
  EXPECT_TRUE(projection.emptyAllowed);
  EXPECT_EQ(std::vector<std::string_view>(projection.values.begin(), projection.values.end()),
            (std::vector<std::string_view>{"perspective", "orthographic", "null"}));
  for (RequestId id : allRequests())
    for (const ValueSet& set : valueSets(id))
      EXPECT_EQ(signatureOf(id).forms.front().slots.at(set.slot).kind, SlotKind::String) << requestName(id);
}

TEST(RequestTable, ViewsNameTheArgumentsAsRISpecDoes) {
  auto read = parse(
      "Sphere 2 -1 1.5 360\n"
      "NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0.25 0.75 \"Pw\" [0 0 0 1 1 0 0 1 0 1 0 1 1 1 0 1]\n"
      "DepthOfField\n"
      "SubdivisionMesh \"loop\" [3] [0 1 2] \"P\" [0 0 0 1 0 0 0 1 0]\n"
      "LightSource \"spotlight\" \"key\"\n");
  ASSERT_TRUE(read.ok) << ::testing::PrintToString(read.messages());
  ASSERT_EQ(read.requests.size(), 5u);
  const auto sphere = read.requests[0].arg<SphereArgs>();
  EXPECT_EQ(sphere.radius(), 2);
  EXPECT_EQ(sphere.zmin(), -1);
  EXPECT_EQ(sphere.zmax(), 1.5f);
  EXPECT_EQ(sphere.thetamax(), 360);
  const auto patch = read.requests[1].arg<NuPatchArgs>();
  EXPECT_EQ(patch.nv(), 2);
  EXPECT_EQ(patch.vknot(), (FloatArray{0, 0, 1, 1}));
  EXPECT_EQ(patch.vmin(), 0.25f);
  EXPECT_EQ(patch.vmax(), 0.75f);
  EXPECT_FALSE(read.requests[2].arg<DepthOfFieldArgs>().full());
  const auto mesh = read.requests[3].arg<SubdivisionMeshArgs>();
  EXPECT_FALSE(mesh.full());
  EXPECT_EQ(mesh.scheme(), "loop");
  EXPECT_EQ(mesh.vertices(), (IntArray{0, 1, 2}));
  const auto light = read.requests[4].arg<LightSourceArgs>();
  EXPECT_EQ(light.name(), "spotlight");
  EXPECT_EQ(std::get<std::string>(light.light()), "key");
}

}  // namespace
}  // namespace ribfarm::rib
