// Runs an Executable on one or several blocks of 8 lanes: one instruction over all lanes of all
// blocks at a time, with an execution mask per basic block for divergent control flow. Called by
// program.cpp's shader adapters after they have loaded inputs into the register file.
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

// The most blocks one execute() call runs at once.
inline constexpr uint32_t kMaxBlocks = 16;

// Executes `x` on n <= kMaxBlocks blocks at once, each instruction over all of them before the
// next (one dispatch per instruction per call, not per block). The register file is laid out
// [register][block]: register g of block k is regs[g * stride + k], k < n <= stride. Block k
// starts with the lanes initial[k]; killed[k] receives the lanes of block k that executed a
// discard. A StageSink needs n == 1.
void execute(const Executable& x, simd::Float* regs, uint32_t stride, uint32_t n, const SlotBinding* slots,
             const simd::Mask* initial, simd::Mask* killed, StageSink* sink = nullptr);

}  // namespace glint::glsl
