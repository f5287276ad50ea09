// Runs an Executable on one block of 8 lanes: one instruction over all lanes at a time, with an
// execution mask per basic block for divergent control flow. Called by program.cpp's shader
// adapters after they have loaded inputs into the register file.
#pragma once

#include "glint/simd.h"
#include "glint/texture.h"
#include "glsl/executable.h"

namespace glint::glsl {

// What a sampler slot samples at run time.
struct SlotBinding {
  const Texture* texture = nullptr;
  SamplerState sampler;
};

// Where the geometry and tessellation control stages' EmitVertex, EndPrimitive and barrier go
// (src/glsl/stages.cpp), with the register file and the lanes that execute them.
class StageSink {
 public:
  virtual void emitVertex(const simd::Float* regs, simd::Mask lanes) = 0;
  virtual void endPrimitive(simd::Mask lanes) = 0;
  virtual void barrier(simd::Float* regs) = 0;

 protected:
  ~StageSink() = default;
};

// Executes `x` on `regs` (registerCount registers, constants, uniforms and inputs loaded) for the
// lanes in `initial`. Returns the lanes that executed a discard.
simd::Mask execute(const Executable& x, simd::Float* regs, const SlotBinding* slots, simd::Mask initial,
                   StageSink* sink = nullptr);

}  // namespace glint::glsl
