#include "client/ri/RiContext.h"

#include "client/ri/RiError.h"
#include "renderer/rib/ArgumentViews.h"

namespace ribfarm::ri {
namespace {

using rib::RequestId;

std::string name(RequestId id) { return std::string(rib::requestName(id)); }

rib::WriterOptions writerOptions(OutputOptions o) {
  rib::WriterOptions w;
  w.encoding = o.encoding;
  return w;  // gzip is RibOutput's job (see RiOutput.h)
}

}  // namespace

Context::Context(const std::string& name, OutputOptions options)
    : out_(std::make_unique<RibOutput>(name, options.gzip)), writer_(out_->sink(), writerOptions(options)) {
  writer_.comment("RenderMan RIB", true, {});
  writer_.request(rib::Request{RequestId::version, {3.04f}, {}, {}});
}

void Context::checkNesting(const rib::Request& r) {
  if (rib::closesBlock(r.id)) {
    const RequestId opener = rib::blockPartner(r.id);
    if (blocks_.empty()) throw RiError(RIE_NESTING, RIE_ERROR, "no " + name(opener) + " block to end");
    if (blocks_.back().opener != opener)
      throw RiError(RIE_NESTING, RIE_ERROR, "the innermost open block is " + name(blocks_.back().opener) + ", not " + name(opener));
  }
  if (rib::requestScope(r.id) == rib::RequestScope::If && (blocks_.empty() || blocks_.back().opener != RequestId::IfBegin))
    throw RiError(RIE_NESTING, RIE_ERROR, "not inside an IfBegin block");
}

void Context::write(const rib::Request& r) {
  checkNesting(r);
  if (rib::closesBlock(r.id)) {
    const Block& b = blocks_.back();
    // Attributes are saved by attribute, world and frame blocks; options by frames only.
    if (b.opener == RequestId::AttributeBegin || b.opener == RequestId::WorldBegin) state_.basis = b.saved.basis;
    if (b.opener == RequestId::FrameBegin) state_ = b.saved;
    blocks_.pop_back();
  }
  if (rib::opensBlock(r.id)) blocks_.push_back({r.id, state_});
  if (r.id == RequestId::Basis) {
    const auto basis = r.arg<rib::BasisArgs>();
    state_.basis = {basis.ustep(), basis.vstep()};
  }
  if (r.id == RequestId::ColorSamples) state_.colorComponents = int(r.arg<rib::ColorSamplesArgs>().nRGB().size() / 3);
  writer_.request(r);
  // A finished world or frame goes out at once, so a renderer reading a pipe can start on it.
  if (r.id == RequestId::WorldEnd || r.id == RequestId::FrameEnd) {
    writer_.flush();
    out_->flush();
  }
  throwIfWriteFailed();
}

void Context::comment(std::string_view text, bool structure) {
  size_t start = 0;
  while (true) {
    size_t nl = text.find('\n', start);
    writer_.comment(text.substr(start, nl == std::string_view::npos ? nl : nl - start), structure, {});
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  throwIfWriteFailed();
}

void Context::verbatim(std::string_view text) {
  writer_.flush();
  out_->write(text.data(), text.size());
  throwIfWriteFailed();
}

void Context::end() {
  bool ok = writer_.close();
  ok = out_->close() && ok;
  if (!ok && !out_->refusal().empty()) throw RiError(RIE_SYSTEM, RIE_SEVERE, out_->refusal());
  if (!ok && !writeFailureReported_) throw RiError(RIE_SYSTEM, RIE_SEVERE, "could not write all of the RIB output");
  if (!blocks_.empty())
    throw RiError(RIE_NESTING, RIE_WARNING, std::to_string(blocks_.size()) + " block(s) left open, the innermost " + name(blocks_.back().opener));
}

void Context::throwIfWriteFailed() {
  if (writeFailureReported_ || !(writer_.failed() || out_->failed())) return;
  writeFailureReported_ = true;
  throw RiError(RIE_SYSTEM, RIE_SEVERE, "cannot write the RIB output (disk full or closed pipe?)");
}

int32_t Context::light(RtLightHandle handle) const {
  auto n = reinterpret_cast<intptr_t>(handle);
  if (n < 1 || n > lights_) throw RiError(RIE_BADHANDLE, RIE_ERROR, "not a light handle of this context");
  return int32_t(n);
}

int32_t Context::object(RtObjectHandle handle) const {
  auto n = reinterpret_cast<intptr_t>(handle);
  if (n < 1 || n > objects_) throw RiError(RIE_BADHANDLE, RIE_ERROR, "not an object handle of this context");
  return int32_t(n);
}

}  // namespace ribfarm::ri
