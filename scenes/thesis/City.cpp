#include "scenes/thesis/City.h"

#include <algorithm>
#include <random>

#include <ri.h>

namespace ribfarm::thesis {
namespace {

// Tessellation cells: monuments fine, rooms coarse, for the thesis's polygon density.
constexpr float kCell = 2.4f, kRoomCell = 3.8f;

// A stepped pyramid: `tiers` sloped tiers (talud) each set back from the one below, a
// stairway up the front through every tier, and a temple on the top platform.
void addPyramid(City& city, float cx, float cy, float base, float height, int tiers, Facing front) {
  float tierHeight = height / float(tiers);
  float setback = base * 0.32f / float(tiers);  // how much each tier steps in on each side
  float slope = tierHeight * 0.25f;             // the talud's inward lean
  float half = base / 2;
  for (int t = 0; t < tiers; ++t) {
    Mesh tier;
    float h0 = tierHeight * float(t), h1 = h0 + tierHeight;
    float b = half - setback * float(t);
    addFrustum(tier, {cx - b, cy - b, cx + b, cy + b}, {cx - b + slope, cy - b + slope, cx + b - slope, cy + b - slope}, h0, h1,
               kCell);
    city.meshes.push_back(std::move(tier));
  }
  // The stairway: one flight per tier, climbing the tier's front face.
  float stairWidth = base * 0.16f;
  for (int t = 0; t < tiers; ++t) {
    Mesh flight;
    float h0 = tierHeight * float(t);
    float b = half - setback * float(t);
    Vec3 foot;
    switch (front) {
      case Facing::South: foot = {cx, cy - b - slope * 1.5f, h0}; break;
      case Facing::North: foot = {cx, cy + b + slope * 1.5f, h0}; break;
      case Facing::East: foot = {cx + b + slope * 1.5f, cy, h0}; break;
      case Facing::West: foot = {cx - b - slope * 1.5f, cy, h0}; break;
    }
    int steps = std::max(4, int(tierHeight / 0.3f));
    addStairs(flight, foot, stairWidth, slope * 2.5f + setback * 0.5f, tierHeight, steps, front);
    city.meshes.push_back(std::move(flight));
  }
  // The temple: walls (a box), a flat roof slab and a roof comb.
  float top = half - setback * float(tiers - 1) - slope;
  float temple = top * 0.55f;
  Mesh walls, roof, comb;
  addFrustum(walls, {cx - temple, cy - temple, cx + temple, cy + temple}, {cx - temple, cy - temple, cx + temple, cy + temple}, height,
             height + tierHeight * 0.8f, kCell);
  float eave = temple * 1.12f;
  float roof0 = height + tierHeight * 0.8f;
  addFrustum(roof, {cx - eave, cy - eave, cx + eave, cy + eave}, {cx - eave * 0.9f, cy - eave * 0.9f, cx + eave * 0.9f, cy + eave * 0.9f},
             roof0, roof0 + tierHeight * 0.25f, kCell);
  addFrustum(comb, {cx - temple * 0.6f, cy - 0.8f, cx + temple * 0.6f, cy + 0.8f}, {cx - temple * 0.5f, cy - 0.6f, cx + temple * 0.5f, cy + 0.6f},
             roof0 + tierHeight * 0.25f, roof0 + tierHeight * 0.75f, kCell);
  walls.material = Material::Brick;
  city.meshes.push_back(std::move(walls));
  city.meshes.push_back(std::move(roof));
  city.meshes.push_back(std::move(comb));
  city.pyramids.push_back({{cx - half, cy - half, cx + half, cy + half}, height});
}

// A talud-tablero platform along the avenue: a low sloped base, an upright panel, a stair.
void addPlatform(City& city, float cx, float cy, float sx, float sy, float height, Facing front) {
  Mesh talud, tablero, flight;
  float lean = height * 0.3f;
  addFrustum(talud, {cx - sx, cy - sy, cx + sx, cy + sy}, {cx - sx + lean, cy - sy + lean, cx + sx - lean, cy + sy - lean}, 0, height * 0.5f,
             kCell);
  Rect panel{cx - sx + lean * 0.8f, cy - sy + lean * 0.8f, cx + sx - lean * 0.8f, cy + sy - lean * 0.8f};
  addFrustum(tablero, panel, panel, height * 0.5f, height, kCell);
  Vec3 foot = front == Facing::East ? Vec3{cx + sx + lean, cy, 0} : Vec3{cx - sx - lean, cy, 0};
  addStairs(flight, foot, std::min(sx, sy) * 0.6f, lean * 2, height, std::max(4, int(height / 0.3f)), front);
  city.meshes.push_back(std::move(talud));
  city.meshes.push_back(std::move(tablero));
  city.meshes.push_back(std::move(flight));
}

// A straight wall segment between two points on the ground.
void addWall(City& city, Vec3 a, Vec3 b, float thickness, float height) {
  Mesh wall;
  Rect r{std::min(a.x, b.x) - thickness / 2, std::min(a.y, b.y) - thickness / 2, std::max(a.x, b.x) + thickness / 2,
         std::max(a.y, b.y) + thickness / 2};
  addFrustum(wall, r, {r.x0 + 0.1f, r.y0 + 0.1f, r.x1 - 0.1f, r.y1 - 0.1f}, 0, height, kCell);
  city.meshes.push_back(std::move(wall));
}

}  // namespace

int64_t City::polygonCount() const {
  int64_t n = 1;  // the ground plane
  for (const Mesh& m : meshes) n += int64_t(m.faceSizes.size());
  return n;
}

int64_t City::vertexCount() const {
  int64_t n = 4;
  for (const Mesh& m : meshes) n += m.vertexCount();
  return n;
}

City buildCity(uint32_t seed) {
  City city;
  std::mt19937 random(seed);
  auto uniform = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(random); };

  // The main pyramid closes the north end of the plaza; a second one stands to the west.
  addPyramid(city, 0, 150, 130, 48, 5, Facing::South);
  addPyramid(city, -230, 40, 86, 30, 4, Facing::East);
  // The plaza: a raised floor with smaller pyramids at its corners.
  Mesh plaza;
  addFrustum(plaza, {-110, -60, 110, 70}, {-109, -59, 109, 69}, 0, 0.6f, 11.f);
  city.meshes.push_back(std::move(plaza));
  addPyramid(city, -85, -35, 26, 9, 3, Facing::East);
  addPyramid(city, 85, -35, 26, 9, 3, Facing::West);
  addPyramid(city, 85, 45, 22, 8, 3, Facing::West);
  // Platforms along both sides of the avenue running south from the plaza.
  for (int i = 0; i < 7; ++i) {
    float y = -100 - 45 * float(i);
    addPlatform(city, -75, y, uniform(12, 16), uniform(14, 18), uniform(4, 7), Facing::East);
    addPlatform(city, 75, y, uniform(12, 16), uniform(14, 18), uniform(4, 7), Facing::West);
  }
  // Walls enclosing the plaza, in segments with gaps for the avenue.
  addWall(city, {-120, -70, 0}, {-25, -70, 0}, 2, 3);
  addWall(city, {25, -70, 0}, {120, -70, 0}, 2, 3);
  addWall(city, {-120, -70, 0}, {-120, 80, 0}, 2, 3);
  addWall(city, {120, -70, 0}, {120, 80, 0}, 2, 3);
  // Altars in the plaza: small square platforms in two rows.
  for (int i = 0; i < 10; ++i) {
    float x = -60 + 30 * float(i % 5), y = i < 5 ? -20.f : 25.f;
    float a = uniform(3, 5), h = uniform(1.5f, 2.5f);
    Mesh altar;
    addFrustum(altar, {x - a, y - a, x + a, y + a}, {x - a + 0.4f, y - a + 0.4f, x + a - 0.4f, y + a - 0.4f}, 0.6f, 0.6f + h, kRoomCell);
    city.meshes.push_back(std::move(altar));
  }
  // Compounds east and west of the avenue on a jittered grid: three rooms around a patio
  // open to the south.
  for (int gx = 0; gx < 8; ++gx) {
    for (int gy = 0; gy < 9; ++gy) {
      for (float side : {-1.f, 1.f}) {
        float x = side * (150 + 34 * float(gx)) + uniform(-3, 3);
        float y = -420 + 40 * float(gy) + uniform(-3, 3);
        if (std::abs(x + 230) < 70 && std::abs(y - 40) < 70) continue;  // the west pyramid stands there
        float half = uniform(11, 14), depth = uniform(3.5f, 5);
        Material material = uniform(0, 1) < 0.08f ? Material::BlueMarble : Material::Stucco;
        const Rect rooms[3] = {{x - half, y + half - depth, x + half, y + half},
                               {x - half, y - half, x - half + depth, y + half - depth},
                               {x + half - depth, y - half, x + half, y + half - depth}};
        for (const Rect& r : rooms) {
          float h = uniform(2.5f, 4.5f);
          Mesh room;
          room.material = material;
          addFrustum(room, r, {r.x0 + 0.15f, r.y0 + 0.15f, r.x1 - 0.15f, r.y1 - 0.15f}, 0, h, kRoomCell);
          city.meshes.push_back(std::move(room));
        }
      }
    }
  }
  return city;
}

void emitCity(const City& city) {
  RiAttributeBegin();
  RtString none = const_cast<char*>("none");
  // The ground casts no shadow (nothing lies below it), as in the thesis "to speed up the image".
  RiAttribute("render", "uniform string casts_shadows", &none, RI_NULL);
  RiSurface("matte", RI_NULL);
  RtColor earth = {0.45f, 0.38f, 0.28f};
  RiColor(earth);
  float g = city.groundHalfSize;
  RtPoint ground[4] = {{-g, -g, 0}, {g, -g, 0}, {g, g, 0}, {-g, g, 0}};
  RiPolygon(4, RI_P, ground, RI_NULL);
  RiAttributeEnd();

  RtColor stucco = {0.85f, 0.8f, 0.72f};
  RiColor(stucco);
  Material current = Material::Stucco;
  RiSurface("matte", RI_NULL);
  for (const Mesh& m : city.meshes) {
    if (m.material != current) {
      current = m.material;
      switch (current) {
        case Material::Stucco: RiSurface("matte", RI_NULL); break;
        case Material::Brick: RiSurface("ladrillo", RI_NULL); break;
        case Material::BlueMarble: RiSurface("marmol_azul", RI_NULL); break;
      }
    }
    RiPointsPolygons(RtInt(m.faceSizes.size()), const_cast<RtInt*>(m.faceSizes.data()), const_cast<RtInt*>(m.indices.data()), RI_P,
                     const_cast<RtFloat*>(m.P.data()), RI_NULL);
  }
}

}  // namespace ribfarm::thesis
