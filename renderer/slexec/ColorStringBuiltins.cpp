// RISpec 3.2 sections 15.3-15.5: colour components and colour spaces, matrices, strings.
#include <cmath>
#include <cstdio>
#include <regex.h>

#include <fmt/format.h>

#include "renderer/slexec/BuiltinAdapter.h"
#include "renderer/slexec/BuiltinOperations.h"
#include "renderer/slexec/ColorSpaces.h"

namespace ribfarm::slexec {
namespace {

float component(Vec3f c, float i) {
  int k = std::clamp(int(i), 0, 2);
  return c[k];
}
void setComponent(Vec3f* c, float i, float v) {
  int k = std::clamp(int(i), 0, 2);
  (k == 0 ? c->x : k == 1 ? c->y : c->z) = v;
}

// ctransform(to, c) from RGB; ctransform(from, to, c) between two colour spaces.
void runColorTransform(Exec& x, const Instruction& in, Mask m) {
  const bool two = in.args.size() == 3;
  const ColorSpace from = two ? colorSpaceNamed(x.str(in.args[0])).value_or(ColorSpace::Rgb) : ColorSpace::Rgb;
  const ColorSpace to = colorSpaceNamed(x.str(in.args[two ? 1 : 0])).value_or(ColorSpace::Rgb);
  const int value = in.args[two ? 2 : 1];
  forResult(x, in, m, [&](int lane) { x.setV(in.dst, lane, fromRgb(to, toRgb(from, x.v(value, lane)))); });
}

float matrixComponent(const Matrix16& m, float r, float c) {
  return m.m[size_t(std::clamp(int(r), 0, 3) * 4 + std::clamp(int(c), 0, 3))];
}

Matrix16 times(const Matrix16& a, const state::Matrix4& b) { return Matrix16::of(b * a.toMatrix4()); }

// The shading language's format: %f %d %i %g %e (floats), %s (strings), %c %p %v %n (triples,
// "a b c"), %m (a matrix), %% (a percent sign).
// The longest string a shader makes: concat(s, s) in a loop would otherwise double it until
// the worker runs out of memory.
constexpr size_t kMaxStringLength = size_t(1) << 16;
// The most lines printf writes for one shader in a process: a printf in a loop must not flood
// a worker's log. The next one says so, once.
constexpr int kMaxPrintedLines = 1000;

std::string bounded(std::string s) {
  if (s.size() > kMaxStringLength) s.resize(kMaxStringLength);
  return s;
}

std::string formatted(Exec& x, const Instruction& in, int lane, size_t first) {
  const std::string& f = x.str(in.args[first]);
  std::string out;
  size_t arg = first + 1;
  for (size_t i = 0; i < f.size() && out.size() <= kMaxStringLength; ++i) {
    if (f[i] != '%' || i + 1 >= f.size()) {
      out += f[i];
      continue;
    }
    // Skip flags, width and precision: the values print in the shortest exact form.
    size_t j = i + 1;
    while (j < f.size() && (std::isdigit(static_cast<unsigned char>(f[j])) || f[j] == '.' || f[j] == '-' || f[j] == '+')) ++j;
    if (j >= f.size()) break;
    const char conv = f[j];
    i = j;
    if (conv == '%') {
      out += '%';
      continue;
    }
    if (arg >= in.args.size()) {
      out += "<missing>";
      continue;
    }
    const int s = in.args[arg++];
    const Slot& slot = x.slot(s);
    if (slot.basic == BasicType::String) {
      out += x.str(s);
      continue;
    }
    const float* v = x.at(s, lane);
    for (int k = 0; k < slot.floats; ++k) out += fmt::format("{}{}", k ? " " : "", v[k]);
  }
  return bounded(std::move(out));
}

void runPrintf(Exec& x, const Instruction& in, Mask m) {
  forEachLane(m, [&](int lane) {
    if (x.program->printedLines.load() > kMaxPrintedLines) return;
    const int line = x.program->printedLines.fetch_add(1);
    if (line < kMaxPrintedLines) std::fputs(formatted(x, in, lane, 0).c_str(), stdout);
    else if (line == kMaxPrintedLines)
      std::fprintf(stderr, "ribfarm: shader \"%s\" printed %d lines; its further printf output is not shown\n",
                   x.program->name.c_str(), kMaxPrintedLines);
  });
}

// warning() and error(): formatted as printf is, to the RIB line that bound the shader.
template <rib::Severity severity>
void runMessage(Exec& x, const Instruction& in, Mask m) {
  if (!x.instance || !x.instance->messages) return;
  forEachLane(m, [&](int lane) { x.instance->messages->report(severity, formatted(x, in, lane, 0)); });
}

void runFormat(Exec& x, const Instruction& in, Mask m) { x.setStr(in.dst, formatted(x, in, firstLane(m), 0)); }

void runConcat(Exec& x, const Instruction& in, Mask) {
  std::string s;
  for (int a : in.args) {
    s += x.str(a);
    if (s.size() > kMaxStringLength) break;
  }
  x.setStr(in.dst, bounded(std::move(s)));
}

// match(pattern, subject): 1 when the regular expression (POSIX extended) finds a match. The C
// library's matcher: std::regex recurses per character and a long subject overflows the stack.
void runMatch(Exec& x, const Instruction& in, Mask m) {
  float found = 0;
  regex_t pattern;
  if (regcomp(&pattern, x.str(in.args[0]).c_str(), REG_EXTENDED | REG_NOSUB) == 0) {
    found = regexec(&pattern, x.str(in.args[1]).c_str(), 0, nullptr, 0) == 0 ? 1.f : 0.f;
    regfree(&pattern);
  }  // a malformed pattern matches nothing
  forResult(x, in, m, [&](int lane) { x.setF(in.dst, lane, found); });
}

}  // namespace

std::vector<BuiltinEntry> colorAndStringBuiltins() {
  return {
      {"float comp(color, float)", lanewise<component>},
      {"void setcomp(output color, float, float)", lanewise<setComponent>},
      {"color ctransform(string, color)", runColorTransform},
      {"color ctransform(string, string, color)", runColorTransform},
      {"float comp(matrix, float, float)", lanewise<matrixComponent>},
      {"void setcomp(output matrix, float, float, float)", lanewise<+[](float* m, float r, float c, float v) {
         m[std::clamp(int(r), 0, 3) * 4 + std::clamp(int(c), 0, 3)] = v;
       }>},
      {"float determinant(matrix)", lanewise<+[](Matrix16 m) {
         const state::Matrix4 M = m.toMatrix4();
         // Laplace expansion along the first row of the 4x4.
         double det = 0;
         for (int c = 0; c < 4; ++c) {
           double minor[9];
           int k = 0;
           for (int r = 1; r < 4; ++r)
             for (int cc = 0; cc < 4; ++cc)
               if (cc != c) minor[k++] = M(r, cc);
           double d3 = minor[0] * (minor[4] * minor[8] - minor[5] * minor[7]) - minor[1] * (minor[3] * minor[8] - minor[5] * minor[6]) +
                       minor[2] * (minor[3] * minor[7] - minor[4] * minor[6]);
           det += (c % 2 ? -1 : 1) * M(0, c) * d3;
         }
         return float(det);
       }>},
      {"matrix translate(matrix, vector)", lanewise<+[](Matrix16 m, Vec3f t) { return times(m, state::translateMatrix(t.x, t.y, t.z)); }>},
      {"matrix rotate(matrix, float, vector)", lanewise<+[](Matrix16 m, float angle, Vec3f axis) {
         return times(m, state::rotateMatrix(double(angle) * 180 / 3.14159265358979, axis.x, axis.y, axis.z));
       }>},
      {"matrix scale(matrix, point)", lanewise<+[](Matrix16 m, Vec3f s) { return times(m, state::scaleMatrix(s.x, s.y, s.z)); }>},
      {"string concat(string, string, ...)", runConcat},
      {"void printf(string, any, ...)", runPrintf},
      {"void warning(string, any, ...)", runMessage<rib::Severity::Warning>},
      {"void error(string, any, ...)", runMessage<rib::Severity::Error>},
      {"string format(string, any, ...)", runFormat},
      {"float match(string, string)", runMatch},
  };
}

}  // namespace ribfarm::slexec
