#include "renderer/render/StaticGeometryCache.h"

#include <sodium.h>

#include <fstream>

#include "renderer/geometry/BlobbyField.h"
#include "renderer/render/EmbreeDevice.h"
#include "renderer/rib/RibWriter.h"

namespace ribfarm::render {
namespace {

// Adds the contents of the file `name` (with its size, or a mark of its absence) to the hash:
// a frame rendered again after a file changed under the same name builds anew.
template <typename Add>
void addFileContents(const std::string& name, Add&& add) {
  std::ifstream in(name, std::ios::binary);
  uint64_t size = 0;
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof chunk);
    const std::streamsize got = in.gcount();
    add(chunk, size_t(got));
    size += uint64_t(got);
  }
  const uint8_t readable = in.eof() ? 1 : 0;  // read to its end
  add(&readable, 1);
  add(&size, sizeof size);
}

}  // namespace

CachedGeometry::~CachedGeometry() {
  if (scene) rtcReleaseScene(scene);
}

GeometryKey geometryKey(std::span<const state::Primitive* const> group, const geometry::Tessellation& tessellation) {
  crypto_generichash_state h;
  crypto_generichash_init(&h, nullptr, 0, sizeof(GeometryKey));
  auto add = [&](const void* data, size_t size) {
    crypto_generichash_update(&h, static_cast<const unsigned char*>(data), size);
  };
  rib::WriterOptions binary;
  binary.encoding = rib::RibEncoding::Binary;
  rib::RibWriter writer(
      [&](const char* data, size_t size) {
        add(data, size);
        return true;
      },
      binary);
  for (const state::Primitive* p : group) {
    using rib::RequestId;
    const RequestId id = p->request.id;
    if (id == RequestId::Patch || id == RequestId::PatchMesh || id == RequestId::NuPatch || id == RequestId::SubdivisionMesh ||
        id == RequestId::Blobby)
      add(tessellation.worldToCamera().elements().data(), 16 * sizeof(double));
    writer.request(p->request);
    writer.flush();
    if (id == RequestId::Blobby) {  // its repelling planes read depth maps: their contents too
      std::string error;
      if (const std::optional<geometry::BlobbyField> field = geometry::BlobbyField::parse(p->request, error))
        for (const std::string& name : field->groundNames()) addFileContents(name, add);
    }
    add(p->objectToWorld.first().elements().data(), 16 * sizeof(double));
    const state::Attributes& a = *p->attributes;
    add(a.color.data(), a.color.size() * sizeof(float));
    add(a.opacity.data(), a.opacity.size() * sizeof(float));
    for (const state::CubicBasis* b : {&a.uBasis, &a.vBasis}) {
      add(b->matrix.data(), sizeof(b->matrix));
      add(&b->step, sizeof(b->step));
    }
    for (const rib::Request& trim : a.trimCurves) writer.request(trim);
    writer.flush();
  }
  GeometryKey key;
  crypto_generichash_final(&h, reinterpret_cast<unsigned char*>(key.data()), sizeof(key));
  return key;
}

StaticGeometryCache& StaticGeometryCache::process() {
  static StaticGeometryCache cache;
  return cache;
}

std::shared_ptr<const CachedGeometry> StaticGeometryCache::get(RTCDevice device,
                                                               std::span<const state::Primitive* const> group,
                                                               const geometry::Tessellation& tessellation,
                                                               const rib::DiagnosticSink& sink, bool* built) {
  const GeometryKey key = geometryKey(group, tessellation);
  std::lock_guard lock(mutex_);  // concurrent frames wait for one build instead of each building
  for (auto it = entries_.begin(); it != entries_.end(); ++it)
    if (it->first == key) {
      entries_.splice(entries_.begin(), entries_, it);
      ++counts_.reuses;
      if (built) *built = false;
      return it->second;
    }
  auto g = std::make_shared<CachedGeometry>();
  g->scene = newScene(device);
  g->requests.reserve(group.size());  // stable addresses: the shapes point into them
  for (size_t k = 0; k < group.size(); ++k) {
    g->requests.push_back(group[k]->request);
    auto shape = geometry::makeShape(g->requests.back(), *group[k]->attributes, sink, tessellation.placed(group[k]->objectToWorld.first()));
    if (!shape) continue;
    unsigned id = shape->attach(device, g->scene, group[k]->objectToWorld.first());
    if (id == RTC_INVALID_GEOMETRY_ID) continue;
    if (g->shapes.size() <= id) {
      g->shapes.resize(id + 1);
      g->primitive.resize(id + 1);
    }
    g->shapes[id] = std::move(shape);
    g->primitive[id] = k;
  }
  rtcCommitScene(g->scene);
  entries_.emplace_front(key, g);
  if (entries_.size() > kCapacity) entries_.pop_back();
  ++counts_.builds;
  if (built) *built = true;
  return g;
}

StaticGeometryCache::Counts StaticGeometryCache::counts() {
  std::lock_guard lock(mutex_);
  return counts_;
}

}  // namespace ribfarm::render
