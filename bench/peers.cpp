// bench_peers: ribrender against Pixie 2.2.6 (../shared/peers) on the same scenes in one run:
// every RIB of ../shared/ribs that both render, the thesis frame, and the shading language's
// step 7 scenes (docs/shading-language.md). Each scene renders in a folder of its own per
// renderer; one render of each first (it must succeed and write an image, or the scene is
// listed as not rendered by both), then the two alternated (A B A B), the median of N
// whole-process wall times and peak memory (wait4's resource usage), the ratio per scene and the
// geometric mean of the ratios. Without Pixie it prints ribrender's figures alone. It starts
// with ribrender's start-up: --help, the median of many runs.
//   bench_peers [--runs N] [--threads N] [--startup-runs N] [--only TEXT] [--markdown] [--keep] [--ribrender PATH]
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/support/ShaderScenes.h"
#include "bench/support/WholeProcess.h"
#include "scenes/thesis/ThesisScene.h"
#include "tests/support/PixiePeer.h"
#include "tests/support/ShellCommand.h"

namespace fs = std::filesystem;
using ribfarm::test::PixiePeer;

namespace {

using Run = ribfarm::bench::ProcessRun;
using ribfarm::bench::runProcess;

Run runShellCommand(const std::string& command) { return runProcess({"/bin/sh", "-c", command}); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

std::string quoted(const fs::path& p) {
  std::ostringstream s;
  s << p;
  return s.str();
}

// A scene: its RIB and the files beside it (shaders as .sl, archives, textures), copied into
// a folder per renderer.
struct Scene {
  std::string name;
  fs::path rib;                   // the scene's RIB, in its source folder
  std::vector<fs::path> shaders;  // .sl files both renderers get beside the RIB
};

// The newest image a render wrote in `dir` after `since`; empty when none.
fs::path newestImage(const fs::path& dir, fs::file_time_type since) {
  fs::path newest;
  fs::file_time_type when = since;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (!e.is_regular_file() || (ext != ".tif" && ext != ".tiff" && ext != ".exr" && ext != ".png")) continue;
    if (e.last_write_time() > when) when = e.last_write_time(), newest = e.path();
  }
  return newest;
}

// The scene's folder for one renderer: the RIB's folder's files and the scene's shaders.
fs::path prepare(const Scene& scene, const fs::path& dir) {
  fs::create_directories(dir);
  for (const fs::directory_entry& e : fs::directory_iterator(scene.rib.parent_path()))
    if (e.is_regular_file()) fs::copy_file(e.path(), dir / e.path().filename(), fs::copy_options::overwrite_existing);
  for (const fs::path& s : scene.shaders) fs::copy_file(s, dir / s.filename(), fs::copy_options::overwrite_existing);
  return dir / scene.rib.filename();
}

// One render, its output kept. A renderer that writes its image has rendered the scene, even
// when it reported errors on the way (requests it does not know): `why` is then its last line
// with the exit status; without an image it is why the scene is left out.
struct Probe {
  bool rendered = false;
  std::string why;
};

Probe probe(const std::string& command, const fs::path& dir) {
  const auto before = fs::file_time_type::clock::now() - std::chrono::seconds(1);
  auto [status, output] = ribfarm::test::runShell(command);
  std::string last = output;
  while (!last.empty() && last.back() == '\n') last.pop_back();
  last = last.substr(last.rfind('\n') == std::string::npos ? 0 : last.rfind('\n') + 1);
  const bool rendered = !newestImage(dir, before).empty();
  if (status == 0 && rendered) return {true, {}};
  return {rendered, (rendered ? "" : "no image; ") + std::string("exit ") + std::to_string(status) + ": " + last};
}

struct Figures {
  double seconds = 0, peakMB = 0;
};

Figures medianOf(const std::vector<Run>& runs) {
  std::vector<double> s, m;
  for (const Run& r : runs) s.push_back(r.seconds), m.push_back(r.peakMB);
  return {median(s), median(m)};
}

void startup(const std::string& ribrender, int runs) {
  std::vector<Run> help;
  for (int i = 0; i < runs; ++i) help.push_back(runProcess({ribrender, "--help"}));
  const Figures f = medianOf(help);
  std::printf("ribrender --help: %.1f ms, %.1f MB peak memory (median of %d whole processes)\n\n", f.seconds * 1000,
              f.peakMB, runs);
}

std::vector<Scene> scenes(const fs::path& work) {
  std::vector<Scene> list;
  const fs::path shared(RIBFARM_SHARED_DIR);
  const fs::path ribs = shared / "ribs";
  if (fs::is_directory(ribs)) {
    std::vector<fs::path> files;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(ribs))
      if (e.is_regular_file() && e.path().extension() == ".rib") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      Scene s{fs::relative(f, ribs).string(), f, {}};
      for (const fs::directory_entry& e : fs::directory_iterator(f.parent_path()))
        if (e.path().extension() == ".sl") s.shaders.push_back(e.path());
      list.push_back(s);
    }
  }
  // The thesis's own shaders (the sources Pixie's sdrc takes; nubes it does not, so no clouds).
  std::vector<fs::path> thesisShaders;
  if (fs::is_directory(shared / "thesis" / "shaders"))
    for (const fs::directory_entry& e : fs::directory_iterator(shared / "thesis" / "shaders"))
      if (e.path().extension() == ".sl" && e.path().stem() != "nubes") thesisShaders.push_back(e.path());
  std::sort(thesisShaders.begin(), thesisShaders.end());

  ribfarm::thesis::SceneOptions options;
  options.frames = 1;
  options.clouds = false;
  options.outputDir = (work / "source" / "thesis").string();
  options.dayStart = options.dayEnd = 0.5f;
  const auto thesis = ribfarm::thesis::writeThesisScene(options);
  list.push_back({"thesis frame (600x400, analytic sky)", thesis.animationPath, thesisShaders});

  auto step7 = [&](const std::string& name, const std::string& rib, bool usesThesis) {
    const fs::path dir = work / "source" / name;
    fs::create_directories(dir);
    std::ofstream(dir / "scene.rib") << "Display \"scene.tif\" \"file\" \"rgba\"\n" << rib;
    list.push_back({"step 7: " + name, dir / "scene.rib", usesThesis ? thesisShaders : std::vector<fs::path>{}});
  };
  using ribfarm::bench::objectScene;
  step7("plastic", objectScene(320, 240, "Surface \"plastic\" \"roughness\" 0.2"), false);
  step7("matte", objectScene(320, 240, "Surface \"matte\""), false);
  step7("metal", objectScene(320, 240, "Surface \"metal\" \"roughness\" 0.15"), false);
  if (!thesisShaders.empty()) {
    step7("ladrillo", objectScene(320, 240, "Surface \"ladrillo\""), true);
    step7("marmol_azul", objectScene(320, 240, "Surface \"marmol_azul\""), true);
    step7("cielo sky + luzdia", ribfarm::bench::skyScene(320, 240), true);
  }
  return list;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_peers: ribrender against Pixie on the same scenes, alternated"};
  int runs = 5, threads = 2, startupRuns = 21;
  std::string only;
  bool markdown = false;
  app.add_option("--runs", runs, "timed renders per renderer and scene; the median is reported")->check(CLI::PositiveNumber);
  app.add_option("-t,--threads", threads, "threads for both renderers")->check(CLI::PositiveNumber);
  app.add_option("--startup-runs", startupRuns, "runs of ribrender --help")->check(CLI::PositiveNumber);
  app.add_option("--only", only, "only the scenes whose name holds this text");
  app.add_flag("--markdown", markdown, "print the table as Markdown");
  bool keep = false;
  std::string ribrender = RIBFARM_RIBRENDER;
  app.add_option("--ribrender", ribrender, "the ribrender to time (another build's, to compare two)");
  app.add_flag("--keep", keep, "keep the scene folders and their images (to compare two builds' pixels)");
  CLI11_PARSE(app, argc, argv);

  startup(ribrender, startupRuns);
  const fs::path work = fs::temp_directory_path() / ("bench_peers_" + std::to_string(getpid()));
  fs::create_directories(work);
  std::optional<PixiePeer> pixie = PixiePeer::find(work);
  if (!pixie) std::printf("(no Pixie under %s/peers: ribrender alone)\n", RIBFARM_SHARED_DIR);
  std::printf("%ld cores, %d threads each, median of %d whole-process runs, the renderers alternated\n\n",
              sysconf(_SC_NPROCESSORS_ONLN), threads, runs);
  if (markdown) {
    std::printf("| scene | ribrender | Pixie | ratio | peak memory (ours / Pixie) |\n|---|---|---|---|---|\n");
  } else {
    std::printf("%-40s %10s %10s %7s %18s\n", "scene", "ribrender", "Pixie", "ratio", "peak MB ours/Pixie");
  }
  double logTime = 0, logMemory = 0;
  int compared = 0;
  std::vector<std::string> notBoth, withErrors;
  int index = 0;
  for (const Scene& scene : scenes(work)) {
    if (!only.empty() && scene.name.find(only) == std::string::npos) continue;
    const fs::path dir = work / std::to_string(index++);
    const fs::path ours = prepare(scene, dir / "ribrender");
    const std::string ourCommand = "cd " + quoted(ours.parent_path()) + " && exec " + quoted(fs::path(ribrender)) + " -t " +
                                   std::to_string(threads) + " " + quoted(ours.filename());
    const Probe ourProbe = probe(ourCommand, ours.parent_path());
    Probe theirProbe{true, {}};
    std::string theirCommand;
    if (ourProbe.rendered && pixie) {
      const fs::path theirs = prepare(scene, dir / "pixie");
      std::vector<fs::path> names;
      for (const fs::path& s : scene.shaders) names.push_back(s.filename());
      theirCommand = pixie->renderCommand(theirs, threads);
      if (!names.empty() && !pixie->compileAll(theirs.parent_path(), names))
        theirProbe = {false, "sdrc fails on its shaders"};
      else
        theirProbe = probe(theirCommand, theirs.parent_path());
    }
    if (!ourProbe.rendered || !theirProbe.rendered) {
      notBoth.push_back(scene.name + ": " + (ourProbe.rendered ? "Pixie: " + theirProbe.why : "ribrender: " + ourProbe.why));
      continue;
    }
    if (!ourProbe.why.empty()) withErrors.push_back(scene.name + ": ribrender: " + ourProbe.why);
    if (!theirProbe.why.empty()) withErrors.push_back(scene.name + ": Pixie: " + theirProbe.why);
    std::vector<Run> a, b;
    for (int r = 0; r < runs; ++r) {
      a.push_back(runShellCommand(ourCommand));
      if (pixie) b.push_back(runShellCommand(theirCommand));
    }
    const Figures fa = medianOf(a);
    if (!pixie) {
      std::printf(markdown ? "| %s | %.3f s | | | %.0f MB |\n" : "%-40s %9.3fs %28.0f\n", scene.name.c_str(), fa.seconds, fa.peakMB);
      continue;
    }
    const Figures fb = medianOf(b);
    const double ratio = fa.seconds / fb.seconds;
    logTime += std::log(ratio);
    logMemory += std::log(fa.peakMB / fb.peakMB);
    ++compared;
    if (markdown)
      std::printf("| %s | %.3f s | %.3f s | %.2f | %.0f / %.0f MB |\n", scene.name.c_str(), fa.seconds, fb.seconds, ratio,
                  fa.peakMB, fb.peakMB);
    else
      std::printf("%-40s %9.3fs %9.3fs %7.2f %9.0f /%5.0f\n", scene.name.c_str(), fa.seconds, fb.seconds, ratio, fa.peakMB,
                  fb.peakMB);
  }
  if (compared > 0)
    std::printf("\ngeometric mean over %d scenes: time ratio %.2f, peak memory ratio %.2f (ribrender / Pixie)\n", compared,
                std::exp(logTime / compared), std::exp(logMemory / compared));
  if (!withErrors.empty()) {
    std::printf("\nrendered, with errors reported:\n");
    for (const std::string& n : withErrors) std::printf("  %s\n", n.c_str());
  }
  if (!notBoth.empty()) {
    std::printf("\nnot rendered by both (left out):\n");
    for (const std::string& n : notBoth) std::printf("  %s\n", n.c_str());
  }
  if (keep)
    std::printf("\nscene folders kept in %s\n", work.c_str());
  else
    fs::remove_all(work);
  return 0;
}
