// glsl::Program (include/glint/glsl.h): compiles through front_end.cpp and translate.cpp, links
// the two stages' interfaces (attribute locations, varyings by name, fragment outputs), holds
// uniform values and texture bindings, and adapts each Executable to glint's VertexShader /
// FragmentShader interface: load the block's inputs into a per-thread register file, execute,
// store the outputs.
#include "glint/glsl.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <charconv>
#include <cstring>
#include <optional>
#include <tuple>

#include "glsl/execute.h"
#include "glsl/front_end.h"
#include "glsl/translate.h"

namespace glint::glsl {
namespace {

using simd::Float;
using simd::Int;

std::atomic<uint64_t> nextSerial{1};

// One scalar register the linker connects to a pipeline slot (attribute component, varying).
struct Link {
  Reg reg;
  int slot;
  ScalarKind kind;
  int backSlot = -1;  // fragment gl_Color / gl_SecondaryColor: the back colour's slot, if written
};

// A tessellation or geometry stage's per-vertex register run, element i at reg + i * stride,
// and the GeometryVertex field it is loaded from or stored to (see readSource).
struct VertexLink {
  Reg reg;
  uint32_t stride;
  int vertices;
  int source;
  ScalarKind kind;
};

struct StageState {
  Executable exe;
  uint64_t serial = nextSerial++;
  uint64_t version = 1;  // bumped on every uniform or binding change
  std::vector<SlotBinding> slots;
  std::vector<Link> inputs;   // vertex: slot = attribute * 4 + component; fragment: varying index
  std::vector<Link> outputs;  // vertex: varying index; fragment: color * 4 + component
  // Tessellation and geometry stages: per-vertex arrays, and patch values (TessControlOutput::patch).
  std::vector<VertexLink> vertexInputs, vertexOutputs;
  std::vector<Link> patchInputs, patchOutputs;
  bool twoSidedColor = false;  // fragment: back-facing fragments read Link::backSlot
  std::array<Vec4, kMaxClipDistances> clipPlanes{};  // vertex: eye-space planes for gl_ClipVertex
};

// A register file per thread and stage, refreshed when the stage's uniforms change.
// It holds `stride` blocks laid out [register][block] (see execute.h): 1 for the per-vertex and
// per-primitive stages and lone fragment blocks, kMaxBlocks for fragment spans.
struct ThreadRegisters {
  uint64_t serial = 0, version = 0;
  uint32_t stride = 1;
  std::vector<Float> regs;
};

// Only the first `blocks` columns are reset for the run (a small triangle's span is 1 or 2).
Float* registersFor(const StageState& s, uint32_t stride = 1, uint32_t blocks = 1) {
  thread_local std::vector<ThreadRegisters> files;
  ThreadRegisters* file = nullptr;
  for (ThreadRegisters& f : files)
    if (f.serial == s.serial && f.stride == stride) file = &f;
  if (!file) {
    if (files.size() >= 16) files.erase(files.begin());
    files.push_back(ThreadRegisters{s.serial, 0, stride, {}});
    file = &files.back();
  }
  if (file->version != s.version) {
    file->regs.assign(size_t(std::max<uint32_t>(s.exe.registerCount, 1)) * stride, Float(0.0f));
    Float* r = file->regs.data();
    for (auto [reg, bits] : s.exe.constants)
      std::fill_n(r + size_t(reg) * stride, stride, simd::bitcastToFloat(Int(int32_t(bits))));
    for (size_t k = 0; k < s.exe.uniformValues.size(); ++k)
      std::fill_n(r + (s.exe.uniformBase + k) * stride, stride, simd::bitcastToFloat(Int(int32_t(s.exe.uniformValues[k]))));
    file->version = s.version;
  }
  Float* r = file->regs.data();
  for (auto [begin, end] : s.exe.clearRanges) {
    if (blocks == stride) std::fill(r + size_t(begin) * stride, r + size_t(end) * stride, Float(0.0f));
    else
      for (Reg g = begin; g < end; ++g) std::fill_n(r + size_t(g) * stride, blocks, Float(0.0f));
  }
  for (const EdgeCopy& c : s.exe.initCopies) std::copy_n(r + size_t(c.src) * stride, blocks, r + size_t(c.dst) * stride);
  return r;
}

Float toRegister(Float v, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return v;
    case ScalarKind::Int: case ScalarKind::UInt: return simd::bitcastToFloat(simd::toInt(v));
    case ScalarKind::Bool: return simd::bitcastToFloat(simd::notEqual(v, Float(0.0f)).bits);
  }
  return v;
}
Float fromRegister(Float v, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return v;
    case ScalarKind::Int: return simd::toFloat(simd::bitcastToInt(v));
    case ScalarKind::UInt: {
      Float r;
      for (int i = 0; i < simd::kLanes; ++i) r.set(i, float(uint32_t(simd::bitcastToInt(v)[i])));
      return r;
    }
    case ScalarKind::Bool: return simd::select(simd::Mask(simd::bitcastToInt(v)), Float(1.0f), Float(0.0f));
  }
  return v;
}

const InterfaceVar* findBuiltin(const std::vector<InterfaceVar>& vars, Builtin b) {
  for (const InterfaceVar& v : vars)
    if (v.builtin == b) return &v;
  return nullptr;
}

class GlslVertexShader final : public VertexShader {
 public:
  explicit GlslVertexShader(const StageState& s) : s_(s) {
    position_ = findBuiltin(s.exe.outputs, Builtin::Position);
    pointSize_ = findBuiltin(s.exe.outputs, Builtin::PointSize);
    clip_ = findBuiltin(s.exe.outputs, Builtin::ClipDistance);
    clipVertex_ = nullptr;
    for (const InterfaceVar& v : s.exe.outputs)
      if (v.builtin == Builtin::None && v.name == "gl_ClipVertex" && v.kinds.size() == 4) clipVertex_ = &v;
    vertexId_ = findBuiltin(s.exe.inputs, Builtin::VertexId);
    instanceId_ = findBuiltin(s.exe.inputs, Builtin::InstanceId);
  }
  void run(const VertexInput& in, VertexOutput& out) const override {
    Float* r = registersFor(s_);
    for (const Link& l : s_.inputs) r[l.reg] = toRegister(in.attributes[l.slot / 4][l.slot % 4], l.kind);
    if (vertexId_) r[vertexId_->base] = simd::bitcastToFloat(in.vertexId);
    if (instanceId_) r[instanceId_->base] = simd::bitcastToFloat(Int(in.instanceId));
    execute(s_.exe, r, s_.slots.data(), simd::Mask::all());
    if (position_)
      for (int i = 0; i < 4; ++i) out.position[i] = r[position_->base + i];
    out.pointSize = pointSize_ ? r[pointSize_->base] : Float(1.0f);
    if (clip_) {
      for (size_t i = 0; i < clip_->kinds.size() && i < kMaxClipDistances; ++i) out.clipDistance[i] = r[clip_->base + i];
    } else if (clipVertex_) {
      // GL 2.1 section 2.12 / GLSL 1.20 section 7.1: with gl_ClipVertex written, user clip
      // planes (eye space) clip against it; distance i = plane_i . gl_ClipVertex.
      const Float* v = r + clipVertex_->base;
      for (int i = 0; i < kMaxClipDistances; ++i) {
        const Vec4& p = s_.clipPlanes[size_t(i)];
        out.clipDistance[i] = Float(p.x) * v[0] + Float(p.y) * v[1] + Float(p.z) * v[2] + Float(p.w) * v[3];
      }
    }
    for (const Link& l : s_.outputs) out.varyings[l.slot] = fromRegister(r[l.reg], l.kind);
  }

 private:
  const StageState& s_;
  const InterfaceVar *position_, *pointSize_, *clip_, *clipVertex_, *vertexId_, *instanceId_;
};

class GlslFragmentShader final : public FragmentShader {
 public:
  explicit GlslFragmentShader(const StageState& s) : s_(s) {
    fragCoord_ = findBuiltin(s.exe.inputs, Builtin::FragCoord);
    frontFacing_ = findBuiltin(s.exe.inputs, Builtin::FrontFacing);
    pointCoord_ = findBuiltin(s.exe.inputs, Builtin::PointCoord);
    primitiveId_ = findBuiltin(s.exe.inputs, Builtin::PrimitiveId);
    helper_ = findBuiltin(s.exe.inputs, Builtin::HelperInvocation);
    depth_ = findBuiltin(s.exe.outputs, Builtin::FragDepth);
  }
  void run(const FragmentInput& in, FragmentOutput& out) const override { runBlocks(&in, &out, 1); }

  // A span of blocks goes through the interpreter together, kMaxBlocks at a time.
  void runBlocks(const FragmentInput* in, FragmentOutput* out, int count) const override {
    for (int first = 0; first < count; first += int(kMaxBlocks))
      runSpan(in + first, out + first, uint32_t(std::min(count - first, int(kMaxBlocks))));
  }

 private:
  void runSpan(const FragmentInput* in, FragmentOutput* out, uint32_t n) const {
    // A lone block (small triangles) runs in a one-block file, which takes the interpreter's
    // compile-time single-block path; spans use a kMaxBlocks-wide file.
    const uint32_t stride = n == 1 ? 1 : kMaxBlocks;
    Float* r = registersFor(s_, stride, n);
    auto at = [&](Reg g, uint32_t k) -> Float& { return r[size_t(g) * stride + k]; };
    // Varyings link by link, each over the span's blocks (the link's kind and slot decoded
    // once per span); float varyings without a back colour are plain copies.
    for (const Link& l : s_.inputs) {
      Float* d = r + size_t(l.reg) * stride;
      if (l.kind == ScalarKind::Float && (!s_.twoSidedColor || l.backSlot < 0)) {
        for (uint32_t k = 0; k < n; ++k) d[k] = in[k].varyings[l.slot];
        continue;
      }
      for (uint32_t k = 0; k < n; ++k) {
        // GL 2.1 section 2.15.3 (VERTEX_PROGRAM_TWO_SIDE): back-facing primitives read the back colours.
        const bool back = s_.twoSidedColor && !in[k].frontFacing;
        d[k] = toRegister(in[k].varyings[back && l.backSlot >= 0 ? l.backSlot : l.slot], l.kind);
      }
    }
    for (uint32_t k = 0; k < n; ++k) {
      const FragmentInput& f = in[k];
      if (fragCoord_)
        for (int i = 0; i < 4; ++i) at(fragCoord_->base + i, k) = f.fragCoord[i];
      if (frontFacing_) at(frontFacing_->base, k) = simd::bitcastToFloat(Int(f.frontFacing ? -1 : 0));
      if (pointCoord_) {
        at(pointCoord_->base, k) = f.pointCoord.x;
        at(pointCoord_->base + 1, k) = f.pointCoord.y;
      }
      if (primitiveId_) at(primitiveId_->base, k) = simd::bitcastToFloat(Int(int32_t(f.primitiveId)));
      if (helper_) at(helper_->base, k) = simd::bitcastToFloat((~f.coverage).bits);
    }
    // Helper lanes run too, so derivatives see whole quads.
    simd::Mask initial[kMaxBlocks], killed[kMaxBlocks];
    std::fill_n(initial, n, simd::Mask::all());
    execute(s_.exe, r, stride, n, s_.slots.data(), initial, killed);
    for (const Link& l : s_.outputs) {
      const Float* v = r + size_t(l.reg) * stride;
      const int color = l.slot / 4, component = l.slot % 4;
      if (l.kind == ScalarKind::Float) {
        for (uint32_t k = 0; k < n; ++k) out[k].color[color][component] = v[k];
      } else {
        for (uint32_t k = 0; k < n; ++k) out[k].color[color][component] = fromRegister(v[k], l.kind);
      }
    }
    for (uint32_t k = 0; k < n; ++k) {
      if (depth_) out[k].depth = at(depth_->base, k);
      if (s_.exe.usesDiscard) out[k].discard(killed[k]);
    }
  }

  const StageState& s_;
  const InterfaceVar *fragCoord_, *frontFacing_, *pointCoord_, *primitiveId_, *helper_, *depth_;
};

// ---- tessellation and geometry stages ---------------------------------------------------------
// Their per-vertex inputs (gl_in[], user arrays) come from GeometryVertex fields, broadcast to
// every lane; a VertexLink names the field: a varying slot (>= 0) or a fixed field (below).
constexpr int kSourcePointSize = -5;
int positionSource(int c) { return -1 - c; }
int clipSource(int i) { return -6 - i; }

float readSource(const GeometryVertex& v, int source) {
  if (source >= 0) return v.varyings[source];
  if (source >= -4) return v.position[-1 - source];
  if (source == kSourcePointSize) return v.pointSize;
  return v.clipDistance[-6 - source];
}
void writeSource(GeometryVertex& v, int source, float value) {
  if (source >= 0) v.varyings[source] = value;
  else if (source >= -4) v.position[-1 - source] = value;
  else if (source == kSourcePointSize) v.pointSize = value;
  else v.clipDistance[-6 - source] = value;
}

void loadVertexInputs(const StageState& s, std::span<const GeometryVertex> in, Float* r) {
  for (const VertexLink& l : s.vertexInputs)
    for (int i = 0; i < l.vertices && i < int(in.size()); ++i)
      r[l.reg + uint32_t(i) * l.stride] = toRegister(Float(readSource(in[size_t(i)], l.source)), l.kind);
}

void setInt(Float* r, const InterfaceVar* v, Int value) {
  if (v) r[v->base] = simd::bitcastToFloat(value);
}

// Patch outputs of a tessellation control shader start as this NaN pattern, so after a run the
// lanes (invocations) that wrote one can be told apart from those that did not.
constexpr int32_t kUnwritten = 0x7fa5a5a5;

// The highest lane of `v` holding a written value, or -1.
int writtenLane(Float v) {
  const Int bits = simd::bitcastToInt(v);
  for (int lane = simd::kLanes - 1; lane >= 0; --lane)
    if (bits[lane] != kUnwritten) return lane;
  return -1;
}

class GlslGeometryShader final : public GeometryShader {
 public:
  explicit GlslGeometryShader(const StageState& s) : s_(s) {
    position_ = findBuiltin(s.exe.outputs, Builtin::Position);
    pointSize_ = findBuiltin(s.exe.outputs, Builtin::PointSize);
    clip_ = findBuiltin(s.exe.outputs, Builtin::ClipDistance);
    primitiveId_ = findBuiltin(s.exe.inputs, Builtin::PrimitiveId);
    invocationId_ = findBuiltin(s.exe.inputs, Builtin::InvocationId);
  }
  // One primitive per run, in lane 0: emitted vertices must come out in the shader's order.
  void run(std::span<const GeometryVertex> in, uint32_t primitiveId, GeometryEmitter& out) const override {
    Sink sink(*this, out);
    for (int invocation = 0; invocation < std::max(s_.exe.invocations, 1); ++invocation) {
      Float* r = registersFor(s_);
      loadVertexInputs(s_, in, r);
      setInt(r, primitiveId_, Int(int32_t(primitiveId)));
      setInt(r, invocationId_, Int(invocation));
      execute(s_.exe, r, s_.slots.data(), simd::Mask::firstLanes(1), &sink);
      out.endPrimitive();
    }
  }
  Primitive outputType() const override { return s_.exe.geometryOutput; }
  int maxVertices() const override { return s_.exe.outputVertices * std::max(s_.exe.invocations, 1); }

 private:
  class Sink final : public StageSink {
   public:
    Sink(const GlslGeometryShader& gs, GeometryEmitter& out) : gs_(gs), out_(out) {}
    void emitVertex(const Float* r, simd::Mask lanes) override {
      if (!lanes[0]) return;
      GeometryVertex v{};
      v.position = Vec4(0.0f, 0.0f, 0.0f, 1.0f);
      if (gs_.position_)
        for (int c = 0; c < 4; ++c) v.position[c] = r[gs_.position_->base + uint32_t(c)][0];
      v.pointSize = gs_.pointSize_ ? r[gs_.pointSize_->base][0] : 1.0f;
      if (gs_.clip_)
        for (size_t i = 0; i < gs_.clip_->kinds.size() && i < kMaxClipDistances; ++i) v.clipDistance[i] = r[gs_.clip_->base + i][0];
      for (const Link& l : gs_.s_.outputs) v.varyings[l.slot] = fromRegister(r[l.reg], l.kind)[0];
      out_.emitVertex(v);
    }
    void endPrimitive(simd::Mask lanes) override {
      if (lanes[0]) out_.endPrimitive();
    }
    void barrier(Float*) override {}

   private:
    const GlslGeometryShader& gs_;
    GeometryEmitter& out_;
  };

  const StageState& s_;
  const InterfaceVar *position_, *pointSize_, *clip_, *primitiveId_, *invocationId_;
};

class GlslTessControlShader final : public TessControlShader {
 public:
  explicit GlslTessControlShader(const StageState& s) : s_(s) {
    invocationId_ = findBuiltin(s.exe.inputs, Builtin::InvocationId);
    primitiveId_ = findBuiltin(s.exe.inputs, Builtin::PrimitiveId);
    patchVertices_ = findBuiltin(s.exe.inputs, Builtin::PatchVertices);
    for (const Link& l : s.patchOutputs) patchRegs_.push_back(l.reg);
    if (const InterfaceVar* o = findBuiltin(s.exe.outputs, Builtin::TessLevelOuter))
      for (int k = 0; k < 4 && k < int(o->kinds.size()); ++k) outer_[k] = o->base + uint32_t(k);
    if (const InterfaceVar* i = findBuiltin(s.exe.outputs, Builtin::TessLevelInner))
      for (int k = 0; k < 2 && k < int(i->kinds.size()); ++k) inner_[k] = i->base + uint32_t(k);
    for (Reg reg : outer_) if (reg != kNoReg) patchRegs_.push_back(reg);
    for (Reg reg : inner_) if (reg != kNoReg) patchRegs_.push_back(reg);
  }
  // The patch's invocations run as lanes, 8 at a time.
  void run(std::span<const GeometryVertex> in, uint32_t primitiveId, TessControlOutput& out) const override {
    const int n = int(out.vertices.size());
    for (int first = 0; first < n; first += simd::kLanes) {
      const int lanes = std::min(simd::kLanes, n - first);
      Float* r = registersFor(s_);
      loadVertexInputs(s_, in, r);
      setInt(r, invocationId_, Int::iota() + Int(first));
      setInt(r, primitiveId_, Int(int32_t(primitiveId)));
      setInt(r, patchVertices_, Int(int32_t(in.size())));
      for (Reg reg : patchRegs_) r[reg] = simd::bitcastToFloat(Int(kUnwritten));
      Sink sink(*this, first, lanes);
      execute(s_.exe, r, s_.slots.data(), simd::Mask::firstLanes(lanes), &sink);
      // Invocation i wrote its own control point's outputs, in its own lane.
      for (const VertexLink& l : s_.vertexOutputs)
        for (int i = first; i < first + lanes && i < l.vertices; ++i)
          writeSource(out.vertices[size_t(i)], l.source, fromRegister(r[l.reg + uint32_t(i) * l.stride], l.kind)[i - first]);
      for (const Link& l : s_.patchOutputs)
        if (const int lane = writtenLane(r[l.reg]); lane >= 0) out.patch[l.slot] = fromRegister(r[l.reg], l.kind)[lane];
      for (int k = 0; k < 4; ++k)
        if (outer_[k] != kNoReg)
          if (const int lane = writtenLane(r[outer_[k]]); lane >= 0) out.levels.outer[k] = r[outer_[k]][lane];
      for (int k = 0; k < 2; ++k)
        if (inner_[k] != kNoReg)
          if (const int lane = writtenLane(r[inner_[k]]); lane >= 0) out.levels.inner[k] = r[inner_[k]][lane];
    }
  }
  int outputVertices() const override { return std::clamp(s_.exe.outputVertices, 1, kMaxPatchVertices); }

 private:
  // barrier(): every invocation sees the per-vertex and patch outputs the others wrote before it.
  class Sink final : public StageSink {
   public:
    Sink(const GlslTessControlShader& tcs, int first, int lanes) : tcs_(tcs), first_(first), lanes_(lanes) {}
    void emitVertex(const Float*, simd::Mask) override {}
    void endPrimitive(simd::Mask) override {}
    void barrier(Float* r) override {
      for (const VertexLink& l : tcs_.s_.vertexOutputs)
        for (int i = first_; i < first_ + lanes_ && i < l.vertices; ++i) {
          Float& v = r[l.reg + uint32_t(i) * l.stride];
          v = Float(v[i - first_]);
        }
      for (Reg reg : tcs_.patchRegs_)
        if (const int lane = writtenLane(r[reg]); lane >= 0) r[reg] = Float(r[reg][lane]);
    }

   private:
    const GlslTessControlShader& tcs_;
    int first_, lanes_;
  };

  const StageState& s_;
  const InterfaceVar *invocationId_, *primitiveId_, *patchVertices_;
  Reg outer_[4] = {kNoReg, kNoReg, kNoReg, kNoReg}, inner_[2] = {kNoReg, kNoReg};
  std::vector<Reg> patchRegs_;
};

class GlslTessEvaluationShader final : public TessEvaluationShader {
 public:
  explicit GlslTessEvaluationShader(const StageState& s) : s_(s) {
    position_ = findBuiltin(s.exe.outputs, Builtin::Position);
    pointSize_ = findBuiltin(s.exe.outputs, Builtin::PointSize);
    clip_ = findBuiltin(s.exe.outputs, Builtin::ClipDistance);
    tessCoord_ = findBuiltin(s.exe.inputs, Builtin::TessCoord);
    outer_ = findBuiltin(s.exe.inputs, Builtin::TessLevelOuter);
    inner_ = findBuiltin(s.exe.inputs, Builtin::TessLevelInner);
    primitiveId_ = findBuiltin(s.exe.inputs, Builtin::PrimitiveId);
    patchVertices_ = findBuiltin(s.exe.inputs, Builtin::PatchVertices);
  }
  void run(const TessEvaluationInput& in, VertexOutput& out) const override {
    Float* r = registersFor(s_);
    loadVertexInputs(s_, in.controlPoints, r);
    for (const Link& l : s_.patchInputs) r[l.reg] = toRegister(Float(in.patch[l.slot]), l.kind);
    if (tessCoord_)
      for (int c = 0; c < 3 && c < int(tessCoord_->kinds.size()); ++c) r[tessCoord_->base + uint32_t(c)] = in.tessCoord[c];
    if (outer_)
      for (int k = 0; k < 4 && k < int(outer_->kinds.size()); ++k) r[outer_->base + uint32_t(k)] = Float(in.levels.outer[k]);
    if (inner_)
      for (int k = 0; k < 2 && k < int(inner_->kinds.size()); ++k) r[inner_->base + uint32_t(k)] = Float(in.levels.inner[k]);
    setInt(r, primitiveId_, Int(int32_t(in.primitiveId)));
    setInt(r, patchVertices_, Int(int32_t(in.controlPoints.size())));
    execute(s_.exe, r, s_.slots.data(), in.active);
    if (position_)
      for (int i = 0; i < 4; ++i) out.position[i] = r[position_->base + uint32_t(i)];
    out.pointSize = pointSize_ ? r[pointSize_->base] : Float(1.0f);
    if (clip_)
      for (size_t i = 0; i < clip_->kinds.size() && i < kMaxClipDistances; ++i) out.clipDistance[i] = r[clip_->base + i];
    for (const Link& l : s_.outputs) out.varyings[l.slot] = fromRegister(r[l.reg], l.kind);
  }
  TessLayout layout() const override { return s_.exe.tessLayout; }

 private:
  const StageState& s_;
  const InterfaceVar *position_, *pointSize_, *clip_, *tessCoord_, *outer_, *inner_, *primitiveId_, *patchVertices_;
};

// Producer output matching a consumer input: by name, else by location.
const InterfaceVar* matchOutput(const std::vector<InterfaceVar>& outputs, const InterfaceVar& in, bool arrayed, bool patch) {
  const InterfaceVar* byLocation = nullptr;
  for (const InterfaceVar& o : outputs) {
    if (o.builtin != Builtin::None || (o.vertices > 0) != arrayed || o.patch != patch) continue;
    if (o.name == in.name) return &o;
    if (in.location >= 0 && o.location == in.location) byLocation = &o;
  }
  return byLocation;
}

// The GLSL version recorded by OpSource (SPIR-V 1.x section 3.32.2: language, version), or
// `fallback` for SPIR-V without one (a module given as SPIR-V).
int spirvSourceVersion(const std::vector<uint32_t>& words, int fallback) {
  constexpr uint32_t kOpSource = 3;
  for (size_t i = 5; i < words.size();) {
    const uint32_t count = words[i] >> 16;
    if (count == 0) break;
    if ((words[i] & 0xffff) == kOpSource && count >= 3) return int(words[i + 2]);
    i += count;
  }
  return fallback;
}

// A read input that the previous stage does not write: GLSL 1.10 / 1.20 (section 7.6: varyings
// read "must be written") and 4.20 on (section 4.3.4: inputs must match an output) make it a
// link error; 1.30-4.10 leave its value undefined. Mesa links exactly in 1.30-4.10, judged by the
// highest version among the program's shaders. Inputs never read are gone from the optimized
// SPIR-V, so they never reach the check (Mesa also looks only at used ones).
// A program whose modules carry no OpSource (SPIR-V given to the C++ API) has version 0: no rule,
// the input is undefined.
bool unwrittenInputIsError(int programVersion) {
  return programVersion > 0 && (programVersion < 130 || programVersion >= 420);
}

int compatibilityAttribute(const std::string& name) {
  if (name == "gl_Vertex") return 0;
  if (name == "gl_Normal") return 2;
  if (name == "gl_Color") return 3;
  if (name == "gl_SecondaryColor") return 4;
  if (name == "gl_FogCoord") return 5;
  if (name.rfind("gl_MultiTexCoord", 0) == 0 && name.size() == 17 && name[16] >= '0' && name[16] <= '7') return 8 + (name[16] - '0');
  return -1;
}

int optionLocation(const std::vector<std::pair<std::string, int>>& list, const std::string& name) {
  for (const auto& [n, l] : list)
    if (n == name) return l;
  return -1;
}

// "name" or "name[N]" -> (name, N).
std::pair<std::string_view, int> splitIndex(std::string_view name) {
  if (name.empty() || name.back() != ']') return {name, 0};
  const size_t open = name.rfind('[');
  if (open == std::string_view::npos) return {name, 0};
  int index = 0;
  const auto [p, ec] = std::from_chars(name.data() + open + 1, name.data() + name.size() - 1, index);
  if (ec != std::errc() || p != name.data() + name.size() - 1 || index < 0) return {name, -1};
  return {name.substr(0, open), index};
}

}  // namespace

struct Program::Impl {
  StageState vs, fs;
  std::unique_ptr<GlslVertexShader> vertexShader;
  std::unique_ptr<GlslFragmentShader> fragmentShader;
  glint::Program program;
  std::vector<std::pair<std::string, int>> attributes, fragData;
  SlotBinding units[kMaxTextureUnits];
  // Per stage and slot: a texture bound straight to the sampler by name.
  std::vector<std::optional<SlotBinding>> namedVs, namedFs;
  // Tessellation and geometry stages (absent ones keep an empty Executable).
  StageState tcs, tes, gs;
  std::unique_ptr<GlslTessControlShader> tessControlShader;
  std::unique_ptr<GlslTessEvaluationShader> tessEvaluationShader;
  std::unique_ptr<GlslGeometryShader> geometryShader;
  std::vector<std::optional<SlotBinding>> namedTcs, namedTes, namedGs;
  StageState* lastGeometry = &vs;  // the stage whose outputs the fragment shader reads
  int programVersion = 0;           // the highest #version of the stages (OpSource; 0: none), for the links

  std::array<StageState*, 5> stages() { return {&vs, &fs, &tcs, &tes, &gs}; }
  StageState& stage(Stage s) { return *stages()[size_t(s)]; }
  std::string linkPerVertex(StageState& producer, bool producerArrayed, StageState& consumer, const char* consumerName,
                            int& slots);
  std::string linkGeometryStages();

  void resolveSlots() {
    for (auto [stage, named] : {std::pair{&vs, &namedVs}, std::pair{&fs, &namedFs}, std::pair{&tcs, &namedTcs},
                                std::pair{&tes, &namedTes}, std::pair{&gs, &namedGs}}) {
      stage->slots.resize(stage->exe.samplers.size());
      for (size_t i = 0; i < stage->slots.size(); ++i) {
        const int unit = stage->exe.samplers[i].unit;
        stage->slots[i] = (*named)[i] ? *(*named)[i] : (unit >= 0 && unit < kMaxTextureUnits ? units[unit] : SlotBinding{});
      }
      ++stage->version;
    }
  }

  std::string link(const CompileOptions& options);
  std::string linkFeedback(const CompileOptions& options, int& slot);
  std::vector<FeedbackVarying> feedback;  // CompileOptions::feedbackVaryings as linked
};

std::string Program::Impl::link(const CompileOptions& options) {
  // Attributes: explicit binding, layout(location), the compatibility names, then the lowest free.
  uint32_t used = 0;
  std::vector<std::pair<const InterfaceVar*, int>> attrs;
  for (const InterfaceVar& v : vs.exe.inputs) {
    if (v.builtin != Builtin::None) continue;
    int loc = optionLocation(options.attributeLocations, v.name);
    if (loc < 0) loc = v.location;
    if (loc < 0) loc = compatibilityAttribute(v.name);
    attrs.push_back({&v, loc});
    if (loc >= 0)
      for (int c = 0; c < v.columns; ++c) used |= 1u << std::min(loc + c, 31);
  }
  for (auto& [v, loc] : attrs) {
    if (loc < 0) {
      for (int l = 0; l + v->columns <= kMaxAttributes && loc < 0; ++l) {
        bool free = true;
        for (int c = 0; c < v->columns; ++c) free &= !(used >> (l + c) & 1);
        if (free) loc = l;
      }
      if (loc < 0) return "link: too many vertex attributes";
      for (int c = 0; c < v->columns; ++c) used |= 1u << (loc + c);
    }
    if (loc + v->columns > kMaxAttributes) return "link: attribute '" + v->name + "' is beyond the last attribute location";
    attributes.push_back({v->name, loc});
    const int perColumn = int(v->kinds.size()) / v->columns;
    for (int c = 0; c < v->columns; ++c)
      for (int k = 0; k < perColumn && k < 4; ++k)
        vs.inputs.push_back(Link{Reg(v->base + c * perColumn + k), (loc + c) * 4 + k, v->kinds[size_t(c * perColumn + k)]});
    for (int c = 0; c < v->columns; ++c) program.attributeMask |= 1u << (loc + c);
  }

  // Varyings: fragment inputs matched by name to vertex outputs.
  int slot = 0;
  for (const InterfaceVar& in : fs.exe.inputs) {
    if (in.builtin != Builtin::None) continue;
    // Compatibility varyings (GLSL 1.20 section 7.6): the fragment stage's gl_Color and
    // gl_SecondaryColor read the vertex stage's front colours (glint has no two-sided colour
    // selection for programs); gl_TexCoord[] may be sized differently in the two stages.
    const bool compatibility = in.name.rfind("gl_", 0) == 0;
    const std::string source = in.name == "gl_Color" ? "gl_FrontColor" : in.name == "gl_SecondaryColor" ? "gl_FrontSecondaryColor" : in.name;
    const InterfaceVar* out = nullptr;
    for (const InterfaceVar& o : lastGeometry->exe.outputs)
      if (o.builtin == Builtin::None && o.name == source) out = &o;
    // An unwritten built-in varying is undefined (its registers stay 0). So is an unwritten
    // user varying, except where unwrittenInputIsError says otherwise.
    if (!out && (compatibility || !unwrittenInputIsError(programVersion))) continue;
    if (!out) return "link: fragment shader input '" + in.name + "' is not written by the vertex shader";
    if (out->kinds.size() != in.kinds.size() && !compatibility) return "link: varying '" + in.name + "' has different types in the two stages";
    // The back colours a vertex shader writes for two-sided colour (GLSL 1.20 section 7.6).
    const std::string backSource = in.name == "gl_Color" ? "gl_BackColor" : in.name == "gl_SecondaryColor" ? "gl_BackSecondaryColor" : "";
    const InterfaceVar* back = nullptr;
    if (!backSource.empty())
      for (const InterfaceVar& o : lastGeometry->exe.outputs)
        if (o.builtin == Builtin::None && o.name == backSource && o.kinds.size() == out->kinds.size()) back = &o;
    for (size_t k = 0; k < std::min(in.kinds.size(), out->kinds.size()); ++k) {
      if (slot + (back ? 1 : 0) >= kMaxVaryings) return "link: more than " + std::to_string(kMaxVaryings) + " varying components";
      const bool integer = in.kinds[k] != ScalarKind::Float;
      program.interpolation[slot] = integer ? Interpolation::Flat : in.interpolation;
      lastGeometry->outputs.push_back(Link{Reg(out->base + k), slot, out->kinds[k]});
      Link input{Reg(in.base + k), slot, in.kinds[k]};
      ++slot;
      if (back) {
        program.interpolation[slot] = program.interpolation[slot - 1];
        lastGeometry->outputs.push_back(Link{Reg(back->base + k), slot, back->kinds[k]});
        input.backSlot = slot++;
      }
      fs.inputs.push_back(input);
    }
  }
  if (std::string e = linkFeedback(options, slot); !e.empty()) return e;
  program.varyingCount = slot;

  // Fragment outputs.
  int colorCount = 0;
  uint32_t usedColors = 0;
  std::vector<std::pair<const InterfaceVar*, int>> outs;
  for (const InterfaceVar& v : fs.exe.outputs) {
    if (v.builtin == Builtin::FragDepth) {
      program.writesDepth = true;
      continue;
    }
    int loc = v.builtin == Builtin::FragColor || v.builtin == Builtin::FragData ? 0 : optionLocation(options.fragDataLocations, v.name);
    if (loc < 0) loc = v.location;
    outs.push_back({&v, loc});
    if (loc >= 0) usedColors |= 1u << std::min(loc, 31);
  }
  for (auto& [v, loc] : outs) {
    int vectors = std::max<int>(1, int(v->kinds.size() + 3) / 4);
    // glslang sizes gl_FragData by its default gl_MaxDrawBuffers (32); glint's draw buffers
    // (GL_MAX_DRAW_BUFFERS) are the first kMaxColorOutputs, the rest go nowhere.
    if (v->builtin == Builtin::FragData) vectors = std::min(vectors, kMaxColorOutputs);
    if (loc < 0) {
      for (int l = 0; l < kMaxColorOutputs && loc < 0; ++l)
        if (!(usedColors >> l & 1)) loc = l;
      if (loc < 0) return "link: too many fragment outputs";
      usedColors |= 1u << loc;
    }
    if (loc + vectors > kMaxColorOutputs) return "link: fragment output '" + v->name + "' is beyond the last colour output";
    fragData.push_back({v->name, loc});
    const int perVector = std::min<int>(4, int(v->kinds.size()));
    for (int e = 0; e < vectors; ++e)
      for (int k = 0; k < perVector; ++k)
        fs.outputs.push_back(Link{Reg(v->base + e * perVector + k), (loc + e) * 4 + k, v->kinds[size_t(e * perVector + k)]});
    colorCount = std::max(colorCount, loc + vectors);
  }
  program.colorOutputCount = std::max(colorCount, 1);
  program.mayDiscard = fs.exe.usesDiscard;
  return {};
}

// Transform feedback varyings (GL 3.3 section 2.15): each names an output of the last
// vertex-processing stage, or one element of an output array. Components the fragment shader
// already reads keep their slot; the others get slots after the fragment shader's (flat: no
// fragment reads them).
std::string Program::Impl::linkFeedback(const CompileOptions& options, int& slot) {
  for (const std::string& requested : options.feedbackVaryings) {
    FeedbackVarying f;
    if (requested == "gl_Position" || requested == "gl_PointSize") {
      const Builtin b = requested == "gl_Position" ? Builtin::Position : Builtin::PointSize;
      bool written = false;
      for (const InterfaceVar& o : lastGeometry->exe.outputs) written |= o.builtin == b;
      if (!written) return "link: transform feedback varying '" + requested + "' is not written by the last vertex-processing stage";
      f.source = b == Builtin::Position ? FeedbackVarying::Source::Position : FeedbackVarying::Source::PointSize;
      f.components = f.rows = b == Builtin::Position ? 4 : 1;
      feedback.push_back(f);
      continue;
    }
    std::string base = requested;
    int element = -1;
    if (const size_t bracket = requested.find('['); bracket != std::string::npos) {
      base = requested.substr(0, bracket);
      const std::string digits = requested.substr(bracket + 1, requested.size() - bracket - 2);
      if (requested.back() != ']' || digits.empty() || digits.size() > 6 ||
          digits.find_first_not_of("0123456789") != std::string::npos)
        return "link: transform feedback varying '" + requested + "' is not a variable or array element";
      element = std::stoi(digits);
    }
    const InterfaceVar* out = nullptr;
    for (const InterfaceVar& o : lastGeometry->exe.outputs)
      if (o.builtin == Builtin::None && o.vertices == 0 && !o.patch && o.name == base) out = &o;
    if (!out || out->kinds.empty())
      return "link: transform feedback varying '" + requested + "' is not an output of the last vertex-processing stage";
    // InterfaceVar::columns counts an array's elements times a matrix element's columns; a
    // float variable of 2..4 columns of 2..4 rows is taken for a matrix (an array of vectors
    // looks the same and is reported as one).
    const int total = int(out->kinds.size());
    const int columns = std::max(1, out->columns);
    const int rows = std::max(1, total / columns);
    const bool matrix = out->kinds[0] == ScalarKind::Float && columns >= 2 && columns <= 4 && rows >= 2 && rows <= 4;
    const bool array = !matrix && columns > 1;
    f.kind = out->kinds[0] == ScalarKind::Float ? ValueKind::Float : out->kinds[0] == ScalarKind::Int ? ValueKind::Int
           : out->kinds[0] == ScalarKind::UInt ? ValueKind::UInt : ValueKind::Bool;
    int first = 0, count = total;
    if (matrix) {
      f.columns = columns;
      f.rows = rows;
    } else if (array) {
      f.rows = rows;
      f.arraySize = columns;
    } else {
      f.rows = total;
    }
    if (element >= 0) {
      if (!array || element >= columns) return "link: transform feedback varying '" + requested + "' is outside its array";
      first = element * rows;
      count = rows;
      f.arraySize = 1;
    }
    f.components = count;
    for (int k = first; k < first + count; ++k) {
      const Reg reg = Reg(out->base + k);
      int found = -1;
      for (const Link& l : lastGeometry->outputs)
        if (l.reg == reg) found = l.slot;
      if (found < 0) {
        if (slot >= kMaxVaryings) return "link: more than " + std::to_string(kMaxVaryings) + " varying components";
        program.interpolation[slot] = Interpolation::Flat;
        lastGeometry->outputs.push_back(Link{reg, slot, out->kinds[size_t(k)]});
        found = slot++;
      }
      // Components of one varying must be consecutive slots for the capture to read them.
      if (k == first) f.slot = found;
      else if (found != f.slot + (k - first)) {
        f.slot = -1;
      }
    }
    if (f.slot < 0) {
      // Not consecutive (a fragment input reads part of it, or a back colour sits between): fresh
      // slots for the whole run.
      if (slot + count > kMaxVaryings) return "link: more than " + std::to_string(kMaxVaryings) + " varying components";
      f.slot = slot;
      for (int k = first; k < first + count; ++k) {
        program.interpolation[slot] = Interpolation::Flat;
        lastGeometry->outputs.push_back(Link{Reg(out->base + k), slot++, out->kinds[size_t(k)]});
      }
    }
    feedback.push_back(f);
  }
  return {};
}

// Per-vertex inputs of a tessellation or geometry stage from the previous stage's outputs
// (per-vertex arrays when producerArrayed: a tessellation control shader's), varying slots
// counted from 0; `slots` grows to the count used.
std::string Program::Impl::linkPerVertex(StageState& producer, bool producerArrayed, StageState& consumer,
                                         const char* consumerName, int& slots) {
  int slot = 0;
  for (const InterfaceVar& in : consumer.exe.inputs) {
    if (in.vertices == 0 || in.patch) continue;
    const int n = int(in.kinds.size());
    switch (in.builtin) {
      case Builtin::None: break;
      case Builtin::Position:
        for (int c = 0; c < 4 && c < n; ++c)
          consumer.vertexInputs.push_back(VertexLink{Reg(in.base + c), in.stride, in.vertices, positionSource(c), in.kinds[size_t(c)]});
        continue;
      case Builtin::PointSize:
        consumer.vertexInputs.push_back(VertexLink{in.base, in.stride, in.vertices, kSourcePointSize, ScalarKind::Float});
        continue;
      case Builtin::ClipDistance:
        for (int c = 0; c < n && c < kMaxClipDistances; ++c)
          consumer.vertexInputs.push_back(VertexLink{Reg(in.base + c), in.stride, in.vertices, clipSource(c), ScalarKind::Float});
        continue;
      default: continue;
    }
    const InterfaceVar* out = matchOutput(producer.exe.outputs, in, producerArrayed, false);
    // An input the previous stage does not write is undefined up to GLSL 4.10 (Mesa warns); its
    // registers are left as they are.
    if (!out && unwrittenInputIsError(programVersion))
      return std::string("link: ") + consumerName + " shader input '" + in.name + "' is not written by the previous stage";
    if (!out) continue;
    if (out->kinds.size() != in.kinds.size())
      return std::string("link: ") + consumerName + " shader input '" + in.name + "' has a different type in the previous stage";
    for (size_t k = 0; k < in.kinds.size(); ++k) {
      if (slot >= kMaxVaryings) return "link: more than " + std::to_string(kMaxVaryings) + " varying components";
      consumer.vertexInputs.push_back(VertexLink{Reg(in.base + k), in.stride, in.vertices, slot, in.kinds[k]});
      if (producerArrayed)
        producer.vertexOutputs.push_back(VertexLink{Reg(out->base + k), out->stride, out->vertices, slot, out->kinds[k]});
      else
        producer.outputs.push_back(Link{Reg(out->base + k), slot, out->kinds[k]});
      ++slot;
    }
  }
  slots = std::max(slots, slot);
  return {};
}

// vertex -> [tessellation control -> tessellation evaluation] -> [geometry]; the fragment
// interface is link()'s, from lastGeometry.
std::string Program::Impl::linkGeometryStages() {
  int slots = 0;
  const bool tessellation = !tes.exe.blocks.empty(), hasTcs = !tcs.exe.blocks.empty(), hasGs = !gs.exe.blocks.empty();
  StageState* previous = &vs;
  bool previousArrayed = false;
  if (hasTcs) {
    if (std::string e = linkPerVertex(vs, false, tcs, "tessellation control", slots); !e.empty()) return e;
    // The control points' built-in outputs (gl_out[].gl_Position, ...).
    for (const InterfaceVar& o : tcs.exe.outputs) {
      if (o.vertices == 0) continue;
      if (o.builtin == Builtin::Position)
        for (int c = 0; c < 4 && c < int(o.kinds.size()); ++c)
          tcs.vertexOutputs.push_back(VertexLink{Reg(o.base + c), o.stride, o.vertices, positionSource(c), ScalarKind::Float});
      if (o.builtin == Builtin::PointSize)
        tcs.vertexOutputs.push_back(VertexLink{o.base, o.stride, o.vertices, kSourcePointSize, ScalarKind::Float});
      if (o.builtin == Builtin::ClipDistance)
        for (int c = 0; c < int(o.kinds.size()) && c < kMaxClipDistances; ++c)
          tcs.vertexOutputs.push_back(VertexLink{Reg(o.base + c), o.stride, o.vertices, clipSource(c), ScalarKind::Float});
    }
    previous = &tcs;
    previousArrayed = true;
  }
  if (tessellation) {
    if (std::string e = linkPerVertex(*previous, previousArrayed, tes, "tessellation evaluation", slots); !e.empty()) return e;
    int patchSlot = 0;
    for (const InterfaceVar& in : tes.exe.inputs) {
      if (!in.patch || in.builtin != Builtin::None) continue;
      const InterfaceVar* out = hasTcs ? matchOutput(tcs.exe.outputs, in, false, true) : nullptr;
      if (!out) return "link: tessellation evaluation shader patch input '" + in.name + "' is not written by a tessellation control shader";
      if (out->kinds.size() != in.kinds.size()) return "link: patch varying '" + in.name + "' has different types in two stages";
      for (size_t k = 0; k < in.kinds.size(); ++k) {
        if (patchSlot >= kMaxPatchVaryings) return "link: more than " + std::to_string(kMaxPatchVaryings) + " patch varying components";
        tes.patchInputs.push_back(Link{Reg(in.base + k), patchSlot, in.kinds[k]});
        tcs.patchOutputs.push_back(Link{Reg(out->base + k), patchSlot, out->kinds[k]});
        ++patchSlot;
      }
    }
    previous = &tes;
    previousArrayed = false;
  }
  if (hasGs) {
    if (std::string e = linkPerVertex(*previous, previousArrayed, gs, "geometry", slots); !e.empty()) return e;
    previous = &gs;
  }
  lastGeometry = previous;
  program.varyingCount = std::max(program.varyingCount, slots);
  return {};
}

CompileResult Program::compile(const ShaderStages& stages, const CompileOptions& options) {
  CompileResult result;
  // Indexed like Stage.
  const ShaderSource* sources[kStageCount] = {&stages.vertex, &stages.fragment, &stages.tessControl, &stages.tessEvaluation,
                                              &stages.geometry};
  static constexpr const char* kNames[kStageCount] = {"vertex", "fragment", "tessellation control", "tessellation evaluation",
                                                      "geometry"};
  std::string_view glsl[kStageCount];
  std::vector<std::string_view> moreGlsl[kStageCount];
  std::vector<uint32_t> spirv[kStageCount];
  bool present[kStageCount];
  for (int s = 0; s < kStageCount; ++s) {
    glsl[s] = sources[s]->glsl;
    moreGlsl[s] = sources[s]->moreGlsl;
    spirv[s].assign(sources[s]->spirv.begin(), sources[s]->spirv.end());
    present[s] = !glsl[s].empty() || !spirv[s].empty();
  }
  if (!present[0] || !present[1]) {
    result.log = "link: a program needs a vertex and a fragment shader\n";
    return result;
  }
  if (present[2] && !present[3]) {
    result.log = "link: a tessellation control shader needs a tessellation evaluation shader\n";
    return result;
  }
  StagesResult compiled = compileStagesToSpirv(glsl, moreGlsl, spirv);
  result.log = compiled.log;
  if (!compiled.ok) return result;
  auto impl = std::make_unique<Impl>();
  for (int s = 0; s < kStageCount; ++s) {
    if (!present[s]) continue;
    StageState& stage = impl->stage(Stage(s));
    const std::string error = translateSpirv(compiled.spirv[s], stage.exe);
    if (!error.empty()) {
      result.log += std::string(kNames[s]) + " shader: not supported by glint: " + error + "\n";
      return result;
    }
    stage.exe.disassembly = disassemble(compiled.spirv[s]);
  }
  if (present[3] && !impl->tes.exe.hasTessDomain) {
    result.log += "tessellation evaluation shader: no input primitive (triangles, quads or isolines) declared\n";
    return result;
  }
  impl->program.attributeMask = 0;
  for (int s = 0; s < kStageCount; ++s)
    if (present[s]) impl->programVersion = std::max(impl->programVersion, spirvSourceVersion(compiled.spirv[s], 0));
  std::string error = impl->linkGeometryStages();
  if (error.empty()) {
    const int chained = impl->program.varyingCount;
    error = impl->link(options);
    impl->program.varyingCount = std::max(impl->program.varyingCount, chained);
  }
  if (!error.empty()) {
    result.log += error + "\n";
    return result;
  }
  impl->namedVs.resize(impl->vs.exe.samplers.size());
  impl->namedFs.resize(impl->fs.exe.samplers.size());
  impl->namedTcs.resize(impl->tcs.exe.samplers.size());
  impl->namedTes.resize(impl->tes.exe.samplers.size());
  impl->namedGs.resize(impl->gs.exe.samplers.size());
  impl->resolveSlots();
  impl->vertexShader = std::make_unique<GlslVertexShader>(impl->vs);
  impl->fragmentShader = std::make_unique<GlslFragmentShader>(impl->fs);
  impl->program.vertex = impl->vertexShader.get();
  impl->program.fragment = impl->fragmentShader.get();
  if (present[2]) {
    impl->tessControlShader = std::make_unique<GlslTessControlShader>(impl->tcs);
    impl->program.tessControl = impl->tessControlShader.get();
  }
  if (present[3]) {
    impl->tessEvaluationShader = std::make_unique<GlslTessEvaluationShader>(impl->tes);
    impl->program.tessEvaluation = impl->tessEvaluationShader.get();
  }
  if (present[4]) {
    impl->geometryShader = std::make_unique<GlslGeometryShader>(impl->gs);
    impl->program.geometry = impl->geometryShader.get();
  }
  result.program.reset(new Program(std::move(impl)));
  return result;
}

CompileResult Program::compile(std::string_view vertexSource, std::string_view fragmentSource, const CompileOptions& options) {
  CompileResult result;
  FrontEndResult spirv = compileToSpirv(vertexSource, fragmentSource);
  result.log = spirv.log;
  if (!spirv.ok) return result;
  auto impl = std::make_unique<Impl>();
  for (auto [name, words, stage] : {std::tuple{"vertex", &spirv.vertexSpirv, &impl->vs}, std::tuple{"fragment", &spirv.fragmentSpirv, &impl->fs}}) {
    const std::string error = translateSpirv(*words, stage->exe);
    if (!error.empty()) {
      result.log += std::string(name) + " shader: not supported by glint: " + error + "\n";
      return result;
    }
    stage->exe.disassembly = disassemble(*words);
  }
  impl->program.attributeMask = 0;
  impl->programVersion = std::max(spirvSourceVersion(spirv.vertexSpirv, 0), spirvSourceVersion(spirv.fragmentSpirv, 0));
  const std::string error = impl->link(options);
  if (!error.empty()) {
    result.log += error + "\n";
    return result;
  }
  impl->namedVs.resize(impl->vs.exe.samplers.size());
  impl->namedFs.resize(impl->fs.exe.samplers.size());
  impl->resolveSlots();
  impl->vertexShader = std::make_unique<GlslVertexShader>(impl->vs);
  impl->fragmentShader = std::make_unique<GlslFragmentShader>(impl->fs);
  impl->program.vertex = impl->vertexShader.get();
  impl->program.fragment = impl->fragmentShader.get();
  result.program.reset(new Program(std::move(impl)));
  return result;
}

Program::Program(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Program::~Program() = default;

const glint::Program& Program::program() const { return impl_->program; }

StageLayouts Program::stageLayouts() const {
  StageLayouts l;
  l.geometry = impl_->program.geometry != nullptr;
  l.tessControl = impl_->program.tessControl != nullptr;
  l.tessEvaluation = impl_->program.tessEvaluation != nullptr;
  l.geometryInput = impl_->gs.exe.geometryInput;
  l.geometryOutput = impl_->gs.exe.geometryOutput;
  l.geometryMaxVertices = impl_->gs.exe.outputVertices;
  l.geometryInvocations = std::max(impl_->gs.exe.invocations, 1);
  l.tessControlOutputVertices = impl_->tcs.exe.outputVertices;
  l.tess = impl_->tes.exe.tessLayout;
  return l;
}

namespace {

// Writes `count` scalars through `convert` into the uniform named `name`; false when absent or
// too long.
template <class Convert>
bool writeUniform(Executable& x, std::string_view name, size_t count, Convert convert) {
  auto [base, index] = splitIndex(name);
  for (const UniformVar& u : x.uniforms) {
    int element = -1;
    if (u.name == name) element = 0;
    else if (index >= 0 && u.name == base && u.count > 1) element = index;
    if (element < 0) continue;
    if (uint32_t(element) >= u.count || count > size_t(u.count - uint32_t(element)) * u.size) return false;
    for (size_t k = 0; k < count; ++k) x.uniformValues[u.offset + uint32_t(element) * u.size + k] = convert(k, u.kind);
    return true;
  }
  return false;
}

uint32_t fromFloat(float f, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return std::bit_cast<uint32_t>(f);
    case ScalarKind::Int: return uint32_t(int32_t(f));
    case ScalarKind::UInt: return f <= 0.0f ? 0u : uint32_t(f);
    case ScalarKind::Bool: return f != 0.0f ? 0xffffffffu : 0u;
  }
  return 0;
}
uint32_t fromInt(int32_t i, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return std::bit_cast<uint32_t>(float(i));
    case ScalarKind::Int: case ScalarKind::UInt: return uint32_t(i);
    case ScalarKind::Bool: return i != 0 ? 0xffffffffu : 0u;
  }
  return 0;
}

// Sampler slots named `name` ("tex", "texs[2]", "texs" for element 0).
std::vector<size_t> samplerSlots(const Executable& x, std::string_view name) {
  std::vector<size_t> slots;
  for (size_t i = 0; i < x.samplers.size(); ++i)
    if (x.samplers[i].name == name || x.samplers[i].name == std::string(name) + "[0]") slots.push_back(i);
  return slots;
}

}  // namespace

bool Program::setUniform(std::string_view name, std::span<const float> values) {
  bool found = false;
  for (StageState* s : impl_->stages()) {
    if (writeUniform(s->exe, name, values.size(), [&](size_t k, ScalarKind kind) { return fromFloat(values[k], kind); })) {
      ++s->version;
      found = true;
    }
  }
  return found;
}

bool Program::setUniform(std::string_view name, std::span<const int32_t> values) {
  bool found = false;
  for (StageState* s : impl_->stages()) {
    // Sampler uniforms hold texture units; an array's elements follow its first.
    const std::vector<size_t> slots = samplerSlots(s->exe, name);
    if (!slots.empty()) {
      const size_t first = slots.front();
      if (values.empty() || first + values.size() > s->exe.samplers.size()) continue;
      for (size_t k = 0; k < values.size(); ++k) s->exe.samplers[first + k].unit = values[k];
      found = true;
      continue;
    }
    if (writeUniform(s->exe, name, values.size(), [&](size_t k, ScalarKind kind) { return fromInt(values[k], kind); })) {
      ++s->version;
      found = true;
    }
  }
  if (found) impl_->resolveSlots();
  return found;
}

bool Program::setUniform(std::string_view name, const Mat4& m) { return setUniform(name, std::span<const float>(m.data(), 16)); }

bool Program::hasUniform(std::string_view name) const {
  for (const StageState* s : impl_->stages()) {
    if (!samplerSlots(s->exe, name).empty()) return true;
    auto [base, index] = splitIndex(name);
    for (const UniformVar& u : s->exe.uniforms)
      if (u.name == name || (index >= 0 && u.name == base && uint32_t(index) < u.count)) return true;
  }
  return false;
}

bool Program::bindTexture(int unit, const Texture* texture, const SamplerState& sampler) {
  if (unit < 0 || unit >= kMaxTextureUnits) return false;
  impl_->units[unit] = SlotBinding{texture, sampler};
  impl_->resolveSlots();
  return true;
}

bool Program::bindTexture(std::string_view samplerName, const Texture* texture, const SamplerState& sampler) {
  bool found = false;
  for (auto [s, named] : {std::pair{&impl_->vs, &impl_->namedVs}, std::pair{&impl_->fs, &impl_->namedFs},
                          std::pair{&impl_->tcs, &impl_->namedTcs}, std::pair{&impl_->tes, &impl_->namedTes},
                          std::pair{&impl_->gs, &impl_->namedGs}})
    for (size_t slot : samplerSlots(s->exe, samplerName)) {
      (*named)[slot] = SlotBinding{texture, sampler};
      found = true;
    }
  if (found) impl_->resolveSlots();
  return found;
}

int Program::attributeLocation(std::string_view name) const {
  for (const auto& [n, l] : impl_->attributes)
    if (n == name) return l;
  return -1;
}

int Program::fragDataLocation(std::string_view name) const {
  for (const auto& [n, l] : impl_->fragData)
    if (n == name) return l;
  return -1;
}

std::string Program::disassembly(Stage stage) const {
  return impl_->stage(stage).exe.disassembly;
}

size_t Program::instructionCount(Stage stage) const {
  return impl_->stage(stage).exe.code.size();
}

}  // namespace glint::glsl

namespace glint::glsl {
namespace {

ValueKind valueKind(ScalarKind k) {
  switch (k) {
    case ScalarKind::Float: return ValueKind::Float;
    case ScalarKind::Int: return ValueKind::Int;
    case ScalarKind::UInt: return ValueKind::UInt;
    case ScalarKind::Bool: return ValueKind::Bool;
  }
  return ValueKind::Float;
}

// The scalars of uniform `name` (element index applied) in stage `x`, or null.
const uint32_t* uniformBits(const Executable& x, std::string_view name, size_t count, ScalarKind* kind) {
  auto [base, index] = splitIndex(name);
  for (const UniformVar& u : x.uniforms) {
    int element = -1;
    if (u.name == name) element = 0;
    else if (index >= 0 && u.name == base && u.count > 1) element = index;
    if (element < 0 || uint32_t(element) >= u.count) continue;
    if (count > size_t(u.count - uint32_t(element)) * u.size) return nullptr;
    *kind = u.kind;
    return &x.uniformValues[u.offset + uint32_t(element) * u.size];
  }
  return nullptr;
}

template <class T>
bool readUniform(const Program::Impl& impl, const Executable* const (&stages)[5], std::string_view name, std::span<T> values) {
  (void)impl;
  for (const Executable* x : stages) {
    ScalarKind kind;
    const uint32_t* bits = uniformBits(*x, name, values.size(), &kind);
    if (!bits) continue;
    for (size_t k = 0; k < values.size(); ++k) {
      const uint32_t b = bits[k];
      double v = 0.0;
      switch (kind) {
        case ScalarKind::Float: v = std::bit_cast<float>(b); break;
        case ScalarKind::Int: v = int32_t(b); break;
        case ScalarKind::UInt: v = b; break;
        case ScalarKind::Bool: v = b != 0 ? 1.0 : 0.0; break;
      }
      values[k] = T(v);
    }
    return true;
  }
  return false;
}

}  // namespace

bool Program::getUniform(std::string_view name, std::span<float> values) const {
  const Executable* const stages[5] = {&impl_->vs.exe, &impl_->fs.exe, &impl_->tcs.exe, &impl_->tes.exe, &impl_->gs.exe};
  return readUniform(*impl_, stages, name, values);
}

bool Program::getUniform(std::string_view name, std::span<int32_t> values) const {
  const Executable* const stages[5] = {&impl_->vs.exe, &impl_->fs.exe, &impl_->tcs.exe, &impl_->tes.exe, &impl_->gs.exe};
  for (const Executable* x : stages) {
    const std::vector<size_t> slots = samplerSlots(*x, name);
    if (!slots.empty()) {
      for (size_t k = 0; k < values.size() && slots.front() + k < x->samplers.size(); ++k) values[k] = x->samplers[slots.front() + k].unit;
      return true;
    }
  }
  return readUniform(*impl_, stages, name, values);
}

std::vector<ActiveUniformBlock> Program::uniformBlocks() const {
  std::vector<ActiveUniformBlock> list;
  const Executable* stages[5] = {&impl_->vs.exe, &impl_->fs.exe, &impl_->tcs.exe, &impl_->tes.exe, &impl_->gs.exe};
  const Stage kinds[5] = {Stage::Vertex, Stage::Fragment, Stage::TessControl, Stage::TessEvaluation, Stage::Geometry};
  for (int s = 0; s < 5; ++s)
    for (const UniformBlockVar& b : stages[s]->uniformBlocks) {
      auto it = std::find_if(list.begin(), list.end(), [&](const ActiveUniformBlock& a) { return a.name == b.name; });
      if (it == list.end()) {
        list.push_back(ActiveUniformBlock{b.name, b.binding, int(b.dataSize), 0});
        it = list.end() - 1;
      }
      it->dataSize = std::max(it->dataSize, int(b.dataSize));
      if (it->binding < 0) it->binding = b.binding;
      it->stages |= 1u << int(kinds[s]);
    }
  return list;
}

int Program::programBlockIndex(std::string_view name) const {
  const std::vector<ActiveUniformBlock> blocks = uniformBlocks();
  for (size_t i = 0; i < blocks.size(); ++i)
    if (blocks[i].name == name) return int(i);
  return -1;
}

void Program::setUniformBlock(int block, std::span<const uint8_t> data) {
  const std::vector<ActiveUniformBlock> blocks = uniformBlocks();
  if (block < 0 || size_t(block) >= blocks.size()) return;
  auto word = [&](size_t at) {
    uint32_t w = 0;
    if (at + 4 <= data.size()) std::memcpy(&w, data.data() + at, 4);
    return w;
  };
  for (StageState* s : impl_->stages()) {
    Executable& x = s->exe;
    bool changed = false;
    for (const UniformVar& u : x.uniforms) {
      if (u.block < 0 || x.uniformBlocks[size_t(u.block)].name != blocks[size_t(block)].name) continue;
      const uint32_t rows = u.size / u.columns;
      for (uint32_t e = 0; e < u.count; ++e)
        for (uint32_t col = 0; col < u.columns; ++col)
          for (uint32_t row = 0; row < rows; ++row) {
            // Column-major registers; a row-major matrix stores each row as one vector.
            size_t at = size_t(u.blockOffset) + size_t(e) * u.arrayStride;
            if (u.columns > 1) at += u.rowMajor ? size_t(row) * u.matrixStride + 4 * col : size_t(col) * u.matrixStride + 4 * row;
            else at += 4 * row;
            uint32_t bits = word(at);
            if (u.kind == ScalarKind::Bool) bits = bits != 0 ? 0xffffffffu : 0u;
            x.uniformValues[u.offset + e * u.size + col * rows + row] = bits;
          }
      changed = true;
    }
    if (changed) ++s->version;
  }
}

std::vector<ActiveUniform> Program::activeUniforms() const {
  std::vector<ActiveUniform> list;
  auto known = [&](const std::string& name) {
    for (const ActiveUniform& a : list)
      if (a.name == name) return true;
    return false;
  };
  // Every stage's, vertex and fragment first (as a two-stage program lists them).
  for (const Executable* x : {&impl_->vs.exe, &impl_->fs.exe, &impl_->tcs.exe, &impl_->tes.exe, &impl_->gs.exe}) {
    for (const UniformVar& u : x->uniforms) {
      if (known(u.name)) continue;
      ActiveUniform a;
      a.name = u.name;
      a.kind = valueKind(u.kind);
      a.columns = int(u.columns);
      a.rows = int(u.size / u.columns);
      a.arraySize = int(u.count);
      if (u.block >= 0) {
        a.block = programBlockIndex(x->uniformBlocks[size_t(u.block)].name);
        a.offset = int(u.blockOffset);
        a.arrayStride = int(u.arrayStride);
        a.matrixStride = int(u.matrixStride);
        a.rowMajor = u.rowMajor;
      }
      list.push_back(a);
    }
    // Sampler arrays are one slot per element: report "texs" once with its size.
    for (const SamplerVar& s : x->samplers) {
      auto [base, index] = splitIndex(s.name);
      const std::string name(base);
      bool merged = false;
      for (ActiveUniform& a : list)
        if (a.kind == ValueKind::Sampler && a.name == name && index > 0) {
          a.arraySize = std::max(a.arraySize, index + 1);
          merged = true;
        }
      if (merged || known(name)) continue;
      ActiveUniform a;
      a.name = name;
      a.kind = ValueKind::Sampler;
      a.samplerType = s.dim;
      a.shadow = s.shadow;
      a.arraySize = index + 1;
      list.push_back(a);
    }
  }
  return list;
}

std::vector<ActiveAttribute> Program::activeAttributes() const {
  std::vector<ActiveAttribute> list;
  for (const InterfaceVar& v : impl_->vs.exe.inputs) {
    if (v.builtin != Builtin::None) continue;
    ActiveAttribute a;
    a.name = v.name;
    a.kind = v.kinds.empty() ? ValueKind::Float : valueKind(v.kinds[0]);
    a.columns = v.columns;
    a.rows = std::max(1, int(v.kinds.size()) / std::max(1, v.columns));
    a.location = attributeLocation(v.name);
    list.push_back(a);
  }
  return list;
}

void Program::setTwoSidedColor(bool on) { impl_->fs.twoSidedColor = on; }
void Program::setClipPlanes(std::span<const Vec4> eyePlanes) {
  for (size_t i = 0; i < impl_->vs.clipPlanes.size(); ++i) impl_->vs.clipPlanes[i] = i < eyePlanes.size() ? eyePlanes[i] : Vec4(0.0f);
}
std::span<const Vec4> Program::clipPlanes() const { return impl_->vs.clipPlanes; }
bool Program::twoSidedColor() const { return impl_->fs.twoSidedColor; }

std::span<const FeedbackVarying> Program::feedbackVaryings() const { return impl_->feedback; }

int Program::samplerUnit(std::string_view name) const {
  for (const Executable* x : {&impl_->vs.exe, &impl_->fs.exe, &impl_->tcs.exe, &impl_->tes.exe, &impl_->gs.exe})
    for (size_t slot : samplerSlots(*x, name)) return x->samplers[slot].unit;
  return -1;
}

}  // namespace glint::glsl
