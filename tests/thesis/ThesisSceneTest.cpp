// The thesis scene generator: its RIB checks clean, the city is in the thesis's size class,
// the frames read the archive, and the camera, sun, dome and clouds are as the thesis has them.
#include <cmath>
#include <fstream>

#include "tests/thesis/ThesisTestSupport.h"

namespace ribfarm::thesis::test {
namespace {

using rib::Request;
using rib::RequestId;

class ThesisSceneTest : public ThesisTest {
 protected:
  static std::vector<std::vector<Request>> frames(const Requests& rib) { return framesOf(rib); }
};

// Directions of frame requests as toward-sun vectors (luzdia's sol is where light travels).
std::vector<std::array<double, 3>> towardSun(const std::vector<std::vector<Request>>& frames) {
  std::vector<std::array<double, 3>> out;
  for (const auto& f : frames) {
    const Request* light = findNamed<rib::LightSourceArgs>(f, "luzdia");
    if (!light || !light->param("sol") || !light->param("sol")->floats()) {
      ADD_FAILURE() << "a frame without luzdia's sol";
      continue;
    }
    const auto& sol = *light->param("sol")->floats();
    out.push_back({-sol[0], -sol[1], -sol[2]});
  }
  return out;
}

TEST_F(ThesisSceneTest, CityIsInTheThesisSizeClass) {
  SceneSummary s = write({});
  Requests city = readRib(s.archivePath);
  EXPECT_TRUE(city.diagnostics.empty()) << city.diagnostics.front().format();
  int64_t meshes = 0, polygons = 0, vertices = 0;
  for (const Request& r : city.all) {
    if (r.id == RequestId::PointsPolygons) {
      ++meshes;
      polygons += int64_t(r.arg<rib::PointsPolygonsArgs>().nvertices().size());
      vertices += int64_t(r.param("P")->floats()->size() / 3);
    } else if (r.id == RequestId::Polygon) {
      polygons += 1;
      vertices += int64_t(r.param("P")->floats()->size() / 3);
    }
  }
  EXPECT_EQ(meshes, s.meshes);
  EXPECT_EQ(polygons, s.polygons);
  EXPECT_EQ(vertices, s.vertices);
  // The thesis: 87,006 polygons in 546 meshes, 56,585 vertices.
  EXPECT_NEAR(double(polygons), 87006, 87006 * 0.1);
  EXPECT_NEAR(double(meshes), 546, 546 * 0.1);
  EXPECT_NEAR(double(vertices), 56585, 56585 * 0.15);
}

TEST_F(ThesisSceneTest, CityIsTheSameForTheSameSeed) {
  City a = buildCity(7), b = buildCity(7), c = buildCity(8);
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t i = 0; i < a.meshes.size(); ++i) EXPECT_EQ(a.meshes[i].P, b.meshes[i].P) << "mesh " << i;
  EXPECT_NE(a.meshes.back().P, c.meshes.back().P);
}

// Bad usage exits 2, as every program's (docs/operations.md), not CLI11's own 105 or 109.
TEST_F(ThesisSceneTest, BadUsageExitsTwo) {
  const std::string program = RIBFARM_BINARY_DIR "/scenes/thesis/thesis-scene -o '" + dir_.string() + "'";
  auto [status, text] = runShell(program + " --frames 0");
  EXPECT_EQ(status, 2) << text;
  EXPECT_NE(text.find("--frames: Value 0 not in range 1 to 100000"), std::string::npos) << text;
  EXPECT_EQ(runShell(program + " --no-such-option").first, 2);
}

TEST_F(ThesisSceneTest, RibtoolChecksTheAnimationAndItsArchiveClean) {
  SceneSummary s = write({.frames = 4});
  std::string check = std::string(RIBFARM_BINARY_DIR "/client/ribtool/ribtool check '") + s.animationPath + "'";
  auto [status, text] = runShell(check);
  EXPECT_EQ(status, 0) << text;
  EXPECT_NE(text.find("thesis.rib: 0 errors, 0 warnings"), std::string::npos) << text;
  // ribtool check takes ReadArchive as a reference, not expanding it; the archive is checked
  // as a frame sees it, inside a world block (alone its geometry is outside any world).
  std::string inWorld = (dir_ / "city-in-world.rib").string();
  auto checkArchive = [&] {
    std::ofstream(inWorld) << "WorldBegin\n" << std::ifstream(s.archivePath).rdbuf() << "WorldEnd\n";
    return runShell(std::string(RIBFARM_BINARY_DIR "/client/ribtool/ribtool check '") + inWorld + "'");
  };
  auto [archiveStatus, archiveText] = checkArchive();
  EXPECT_EQ(archiveStatus, 0) << archiveText;
  EXPECT_NE(archiveText.find("city-in-world.rib: 0 errors, 0 warnings"), std::string::npos) << archiveText;
  // The same check does see a broken mesh.
  std::ofstream(s.archivePath, std::ios::app) << "PointsPolygons [3] [0 1 2] \"P\" [0 0 0 1 0 0]\n";
  auto [badStatus, badText] = checkArchive();
  EXPECT_NE(badStatus, 0);
  EXPECT_NE(badText.find("PointsPolygons"), std::string::npos) << badText;
}

TEST_F(ThesisSceneTest, GroundAndDomeCastNoShadowsTheBuildingsDo) {
  SceneSummary s = write({.frames = 1});
  for (const std::string& path : {s.archivePath, s.animationPath}) {
    Requests rib = readRib(path);
    std::vector<std::string> castsShadows{"opaque"};  // per attribute block
    int ground = 0, meshes = 0, dome = 0;
    for (const Request& r : rib.all) {
      if (r.id == RequestId::AttributeBegin) castsShadows.push_back(castsShadows.back());
      if (r.id == RequestId::AttributeEnd) castsShadows.pop_back();
      if (r.id == RequestId::Attribute && r.arg<rib::AttributeArgs>().name() == "render" && r.param("casts_shadows")) {
        castsShadows.back() = r.param("casts_shadows")->strings()->at(0);
      }
      if (r.id == RequestId::Polygon) {
        ++ground;
        EXPECT_EQ(castsShadows.back(), "none") << "the ground plane";
      }
      if (r.id == RequestId::PointsPolygons) {
        ++meshes;
        EXPECT_NE(castsShadows.back(), "none") << "a building";
      }
      if (r.id == RequestId::Sphere && r.arg<rib::SphereArgs>().radius() == 2000) {
        ++dome;
        EXPECT_EQ(castsShadows.back(), "none") << "the sky dome";
      }
    }
    if (path == s.archivePath) {
      EXPECT_EQ(ground, 1);
      EXPECT_GT(meshes, 500);
    } else {
      EXPECT_EQ(dome, 1);
    }
  }
}

TEST_F(ThesisSceneTest, EveryFrameReadsTheArchive) {
  SceneSummary s = write({.frames = 48});
  Requests rib = readRib(s.animationPath);
  auto f = frames(rib);
  ASSERT_EQ(f.size(), 48u);
  for (size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(f[i].front().arg<rib::FrameBeginArgs>().frame(), int(i) + 1);
    int archives = 0;
    for (const Request& r : f[i]) {
      if (r.id == RequestId::ReadArchive) {
        ++archives;
        EXPECT_EQ(r.arg<rib::ReadArchiveArgs>().name(), "city.rib");
      }
      EXPECT_NE(r.id, RequestId::PointsPolygons) << "frame " << i + 1 << " has geometry of its own";
    }
    EXPECT_EQ(archives, 1) << "frame " << i + 1;
  }
  // The dynamic part is all that repeats: the 48 frames together are a small fraction of the city.
  EXPECT_LT(std::filesystem::file_size(s.animationPath), std::filesystem::file_size(s.archivePath) / 10);
  const Request* fps = findNamed<rib::OptionArgs>(rib.all, "user");
  ASSERT_TRUE(fps);
  EXPECT_EQ(fps->param("fps")->floats()->at(0), 24.f);
}

TEST_F(ThesisSceneTest, FrameOptionsAreTheThesis) {
  SceneSummary s = write({.frames = 2});
  auto f = frames(readRib(s.animationPath));
  ASSERT_EQ(f.size(), 2u);
  const Request* format = find(f[0], RequestId::Format);
  ASSERT_TRUE(format);
  EXPECT_EQ(format->arg<rib::FormatArgs>().xresolution(), 600);
  EXPECT_EQ(format->arg<rib::FormatArgs>().yresolution(), 400);
  const Request* samples = find(f[0], RequestId::PixelSamples);
  ASSERT_TRUE(samples);
  EXPECT_EQ(samples->arg<rib::PixelSamplesArgs>().xsamples(), 1.f);
  EXPECT_EQ(samples->arg<rib::PixelSamplesArgs>().ysamples(), 1.f);
  // Shadows are turned on right before the sun, after the ambient light.
  size_t shadowsOn = 0, sun = 0, ambient = 0;
  for (size_t i = 0; i < f[0].size(); ++i) {
    const Request& r = f[0][i];
    if (r.id == RequestId::Attribute && r.arg<rib::AttributeArgs>().name() == "light") {
      EXPECT_EQ(r.param("shadows")->strings()->at(0), "on");
      shadowsOn = i;
    }
    if (r.id == RequestId::LightSource) (r.arg<rib::LightSourceArgs>().name() == "luzdia" ? sun : ambient) = i;
  }
  EXPECT_LT(ambient, shadowsOn);
  EXPECT_EQ(shadowsOn + 1, sun);
  const Request* display = find(f[1], RequestId::Display);
  ASSERT_TRUE(display);
  EXPECT_EQ(display->arg<rib::DisplayArgs>().name(), "thesis.0002.tif");
}

TEST_F(ThesisSceneTest, CameraLooksWhereTheCamaraSays) {
  SceneSummary s = write({.frames = 1});
  auto f = frames(readRib(s.animationPath));
  state::Matrix4 toCamera = worldToCamera(f.at(0));
  Camara camera = thesisCamera();
  Vec3 p = camera.position(), d = camera.direction();
  state::Point3 eye = toCamera.transformPoint({p.x, p.y, p.z});
  EXPECT_NEAR(eye.x, 0, 1e-3);
  EXPECT_NEAR(eye.y, 0, 1e-3);
  EXPECT_NEAR(eye.z, 0, 1e-3);
  double length = std::sqrt(double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z);
  state::Point3 ahead = toCamera.transformPoint({p.x + d.x / length, p.y + d.y / length, p.z + d.z / length});
  EXPECT_NEAR(ahead.x, 0, 1e-4);
  EXPECT_NEAR(ahead.y, 0, 1e-4);
  EXPECT_NEAR(ahead.z, 1, 1e-4);
  // World up is up on the screen: a point above the eye has camera y > 0.
  EXPECT_GT(toCamera.transformPoint({p.x, p.y, p.z + 1}).y, 0.9);
}

TEST_F(ThesisSceneTest, SunMovesFromSunriseToSunsetAndWarmsAtTheEnds) {
  SceneSummary s = write({.frames = 13});
  auto f = frames(readRib(s.animationPath));
  auto sun = towardSun(f);
  ASSERT_EQ(sun.size(), 13u);
  auto angle = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::acos(std::clamp(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], -1.0, 1.0));
  };
  for (size_t i = 1; i < sun.size(); ++i) {
    // Along one path: ever farther from the sunrise direction, east to west.
    EXPECT_GT(angle(sun[0], sun[i]), angle(sun[0], sun[i - 1])) << "frame " << i + 1;
    EXPECT_LT(sun[i][0], sun[i - 1][0]) << "frame " << i + 1;
    // A straight path: every direction in the plane of the first and last.
    std::array<double, 3> n = {sun[0][1] * sun[12][2] - sun[0][2] * sun[12][1], sun[0][2] * sun[12][0] - sun[0][0] * sun[12][2],
                               sun[0][0] * sun[12][1] - sun[0][1] * sun[12][0]};
    EXPECT_NEAR(n[0] * sun[i][0] + n[1] * sun[i][1] + n[2] * sun[i][2], 0, 1e-5) << "frame " << i + 1;
  }
  // Rising to noon, then setting; above the horizon throughout.
  for (size_t i = 0; i < sun.size(); ++i) {
    EXPECT_GT(sun[i][2], 0.1) << "frame " << i + 1;
    if (i > 0 && i <= 6) {
      EXPECT_GT(sun[i][2], sun[i - 1][2]) << "frame " << i + 1;
    } else if (i > 6) {
      EXPECT_LT(sun[i][2], sun[i - 1][2]) << "frame " << i + 1;
    }
  }
  EXPECT_GT(sun[6][2], 0.97);
  // Light and dome warmer (more red than blue) at dawn and dusk than at noon.
  auto color = [&](size_t frame, RequestId id, const char* name) {
    for (const Request& r : f[frame]) {
      if (r.id == id && id == RequestId::LightSource && r.arg<rib::LightSourceArgs>().name() == "luzdia")
        return *r.param("lightcolor")->floats();
      if (r.id == id && id == RequestId::Color && name == nullptr) return r.arg<rib::ColorArgs>().color();
    }
    ADD_FAILURE() << "no colour in frame " << frame + 1;
    return rib::FloatArray{0, 0, 0};
  };
  for (RequestId id : {RequestId::LightSource, RequestId::Color}) {
    auto warmth = [&](size_t frame) {
      auto c = color(frame, id, id == RequestId::LightSource ? "luzdia" : nullptr);
      return c[0] / c[2];
    };
    EXPECT_GT(warmth(0), warmth(6) * 1.3);
    EXPECT_GT(warmth(12), warmth(6) * 1.3);
  }
  auto noonDome = color(6, RequestId::Color, nullptr);
  EXPECT_NEAR(noonDome[0], 0.2, 1e-6);
  EXPECT_NEAR(noonDome[2], 0.2, 1e-6);
}

TEST_F(ThesisSceneTest, DomeCarriesTheChosenSkyModel) {
  struct Case {
    SkyModel model;
    const char* shader;
    const char* model_;
  };
  for (Case c : {Case{SkyModel::Thesis, "cielo", nullptr}, Case{SkyModel::Trapezoid, "cielo_trapecio", nullptr},
                 Case{SkyModel::Corrected, "cielo", "exact"}, Case{SkyModel::TrapezoidListing, "cielo_trapecio", nullptr}}) {
    SceneSummary s = write({.frames = 1, .sky = c.model});
    auto f = frames(readRib(s.animationPath));
    const Request* atmosphere = find(f.at(0), RequestId::Atmosphere);
    ASSERT_TRUE(atmosphere);
    EXPECT_EQ(atmosphere->arg<rib::AtmosphereArgs>().name(), c.shader);
    EXPECT_EQ(atmosphere->param("densidad")->floats()->at(0), 50.f);
    EXPECT_EQ(atmosphere->param("decremento")->floats()->at(0), 200.f);
    if (c.model == SkyModel::Trapezoid) {
      EXPECT_EQ(atmosphere->param("finintegral")->floats()->at(0), 20.f);
      EXPECT_EQ(atmosphere->param("incrementomin")->floats()->at(0), 0.001f);
    }
    if (c.model == SkyModel::TrapezoidListing)  // the listing's own step rule: its defaults
      for (const char* step : {"iniciointegral", "finintegral", "k", "incrementomin", "incrementomax"}) EXPECT_FALSE(atmosphere->param(step)) << step;
    const rib::Parameter* model = atmosphere->param("model");
    if (c.model_) {
      ASSERT_TRUE(model);
      EXPECT_EQ(model->strings()->at(0), c.model_);
    } else {
      EXPECT_FALSE(model);
    }
    // The hemisphere as the thesis's listing writes it: zmin = radius > zmax = 0.
    const Request* dome = find(f[0], RequestId::Sphere);
    ASSERT_TRUE(dome);
    EXPECT_EQ(dome->args, (std::vector<rib::Arg>{2000.f, 2000.f, 0.f, 360.f}));
  }
}

TEST_F(ThesisSceneTest, CloudsDriftThroughMovimientoAndCanBeLeftOut) {
  SceneSummary s = write({.frames = 3});
  auto f = frames(readRib(s.animationPath));
  std::vector<rib::FloatArray> movimiento;
  for (const auto& frame : f) {
    int clouds = 0;
    for (const Request& r : frame) {
      if (r.id == RequestId::Surface && r.arg<rib::SurfaceArgs>().name() == "nubes") {
        if (clouds++ == 0) movimiento.push_back(*r.param("movimiento")->floats());
      }
    }
    EXPECT_EQ(clouds, 4);
  }
  ASSERT_EQ(movimiento.size(), 3u);
  EXPECT_NE(movimiento[0], movimiento[1]);
  EXPECT_NE(movimiento[1], movimiento[2]);

  SceneSummary clear = write({.frames = 1, .clouds = false});
  auto g = frames(readRib(clear.animationPath));
  EXPECT_FALSE(findNamed<rib::SurfaceArgs>(g.at(0), "nubes"));
}

TEST_F(ThesisSceneTest, GeneratorCommandPrintsTheCounts) {
  auto [status, text] = runShell(std::string(RIBFARM_BINARY_DIR "/scenes/thesis/thesis-scene -o '") + dir_.string() +
                            "' --frames 5 --fps 30 --sky trapezoid --no-clouds --resolution 120 80");
  ASSERT_EQ(status, 0) << text;
  EXPECT_NE(text.find("PointsPolygons meshes"), std::string::npos) << text;
  EXPECT_NE(text.find("5 frames at 30 fps, 120x80"), std::string::npos) << text;
  auto f = frames(readRib((dir_ / "thesis.rib").string()));
  EXPECT_EQ(f.size(), 5u);
  EXPECT_EQ(find(f.at(0), RequestId::Atmosphere)->arg<rib::AtmosphereArgs>().name(), "cielo_trapecio");
  EXPECT_NE(runShell(std::string(RIBFARM_BINARY_DIR "/scenes/thesis/thesis-scene --sky cloudy -o '") + dir_.string() + "'").first, 0);
}

}  // namespace
}  // namespace ribfarm::thesis::test
