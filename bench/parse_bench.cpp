// RIB parse throughput and peak memory on a generated file dominated by PointsPolygons
// arrays, as ASCII and as binary, single thread.
//   bench_parse [--size-mb 100] [--dir DIR] [--repeat 3]
// Each measurement runs in a child process so its peak RSS is the reader's alone. The
// baseline row reads the same file in the same chunks and only counts its newlines: the cost
// of getting the bytes, against which the parse is a ratio.
#include <CLI/CLI.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

#include "renderer/rib/RibReader.h"
#include "renderer/rib/RibWriter.h"

namespace rib = ribfarm::rib;
namespace fs = std::filesystem;

namespace {

// Counts what it is given, so the optimiser cannot drop the parse.
struct CountingHandler : rib::RequestHandler {
  size_t requests = 0, values = 0;
  void request(const rib::Request& r) override {
    ++requests;
    for (const auto& p : r.params) values += p.size();
  }
};

void appendFloat(std::string& out, float v) {
  char tmp[32];
  auto [end, ec] = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, 6);
  out.append(tmp, end);
}

// Writes meshes shaped like exporter output: a grid of quads per PointsPolygons with "P",
// "N" and "st", numbers printed to 6 significant digits, until `bytes` are written.
void generateAscii(const fs::path& path, size_t bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + path.string());
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> jitter(-0.01f, 0.01f);
  size_t written = 0;
  std::string out = "##RenderMan RIB\nFormat 640 480 1\nProjection \"perspective\" \"fov\" 40\nWorldBegin\n";
  const int n = 40;  // 40x40 vertices, 39x39 quads per mesh
  for (int mesh = 0; written + out.size() < bytes; ++mesh) {
    out += "AttributeBegin\nAttribute \"identifier\" \"name\" \"mesh" + std::to_string(mesh) + "\"\nPointsPolygons [";
    for (int q = 0; q < (n - 1) * (n - 1); ++q) out += "4 ";
    out += "]\n[";
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        int a = j * n + i;
        out += std::to_string(a) + ' ' + std::to_string(a + 1) + ' ' + std::to_string(a + n + 1) + ' ' + std::to_string(a + n) + ' ';
      }
    out += "]\n\"P\" [";
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        appendFloat(out, float(i) / n + float(mesh) + jitter(rng)); out += ' ';
        appendFloat(out, float(j) / n + jitter(rng)); out += ' ';
        appendFloat(out, 0.5f * std::sin(float(i + j) * 0.1f) + jitter(rng)); out += ' ';
      }
    out += "]\n\"N\" [";
    for (int k = 0; k < n * n; ++k) {
      appendFloat(out, 0.1f * jitter(rng)); out += ' ';
      appendFloat(out, 0.2f + jitter(rng)); out += ' ';
      appendFloat(out, 0.97f + jitter(rng)); out += ' ';
    }
    out += "]\n\"st\" [";
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        appendFloat(out, float(i) / (n - 1)); out += ' ';
        appendFloat(out, float(j) / (n - 1)); out += ' ';
      }
    out += "]\nAttributeEnd\n";
    if (out.size() > (1 << 20)) {
      std::fwrite(out.data(), 1, out.size(), f);
      written += out.size();
      out.clear();
    }
  }
  out += "WorldEnd\n";
  std::fwrite(out.data(), 1, out.size(), f);
  std::fclose(f);
}

void convertToBinary(const fs::path& ascii, const fs::path& binary) {
  std::FILE* f = std::fopen(binary.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + binary.string());
  {
    rib::RibWriter writer(rib::fileSink(f), {rib::RibEncoding::Binary, false, false});
    rib::RibReader reader(writer);
    if (!reader.readFile(ascii.string())) throw std::runtime_error("generated file did not parse");
  }
  std::fclose(f);
}

struct Result {
  double seconds = 0;
  long maxRssKb = 0;
  size_t requests = 0, values = 0;
};

// Reads the file in the reader's chunk size, counting newlines: the floor under any parse.
size_t scanOnly(const fs::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return 0;
  std::vector<char> buf(256 * 1024);
  size_t lines = 0, n;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) lines += size_t(std::count(buf.data(), buf.data() + n, '\n'));
  std::fclose(f);
  return lines;
}

// Parses `path` `repeat` times in a child process (or only scans it, for the baseline);
// returns the best time and the child's peak RSS.
Result measure(const fs::path& path, int repeat, bool parse = true) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    Result r;
    r.seconds = 1e30;
    for (int k = 0; k < repeat; ++k) {
      CountingHandler h;
      auto t0 = std::chrono::steady_clock::now();
      bool ok = true;
      if (parse) {
        rib::RibReader reader(h);
        ok = reader.readFile(path.string());
      } else {
        h.values = scanOnly(path);
      }
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!ok) _exit(2);
      r.seconds = std::min(r.seconds, s);
      r.requests = h.requests;
      r.values = h.values;
    }
    if (write(fds[1], &r, sizeof r) != sizeof r) _exit(3);
    _exit(0);
  }
  close(fds[1]);
  Result r;
  if (read(fds[0], &r, sizeof r) != sizeof r) throw std::runtime_error("benchmark child failed on " + path.string());
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.maxRssKb = usage.ru_maxrss;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"RIB parse throughput and peak memory"};
  size_t sizeMb = 100;
  std::string dir = (fs::temp_directory_path() / "ribfarm-bench").string();
  int repeat = 3;
  app.add_option("--size-mb", sizeMb, "size of the generated ASCII file");
  app.add_option("--dir", dir, "where the generated files are kept between runs");
  app.add_option("--repeat", repeat, "parses per measurement; the best is reported");
  CLI11_PARSE(app, argc, argv);

  fs::create_directories(dir);
  fs::path ascii = fs::path(dir) / ("points_polygons_" + std::to_string(sizeMb) + "mb.rib");
  fs::path binary = fs::path(dir) / ("points_polygons_" + std::to_string(sizeMb) + "mb.ribb");
  if (!fs::exists(ascii)) generateAscii(ascii, sizeMb << 20);
  if (!fs::exists(binary)) convertToBinary(ascii, binary);

  std::printf("%-12s %10s %9s %10s %10s %12s %14s\n", "encoding", "MB", "seconds", "MB/s", "peak MB", "values", "vs baseline");
  for (const auto& [name, path] : {std::pair{"ascii", ascii}, std::pair{"binary", binary}}) {
    Result base = measure(path, repeat, false);
    Result r = measure(path, repeat);
    double mb = double(fs::file_size(path)) / 1e6;
    std::printf("%-12s %10.1f %9.3f %10.1f %10.1f %12s %14s\n", (std::string(name) + "-read").c_str(), mb, base.seconds,
                mb / base.seconds, double(base.maxRssKb) / 1024.0, "-", "1.00");
    std::printf("%-12s %10.1f %9.3f %10.1f %10.1f %12zu %13.2fx\n", name, mb, r.seconds, mb / r.seconds,
                double(r.maxRssKb) / 1024.0, r.values, r.seconds / base.seconds);
  }
  return 0;
}
