// glint's own form of a translated shader: a register-based instruction list over 8-lane values,
// grouped into basic blocks in structured order, plus the tables that connect registers to the
// pipeline (attributes, varyings, built-ins, uniforms, samplers).
// Produced by translate.cpp from optimized SPIR-V; run by execute.cpp on one simd block at a time;
// linked and fed by program.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "glint/pipeline.h"

namespace glint::glsl {

// A register holds 8 lanes of 32 bits: float, int32, uint32 or a bool mask (0 / all ones).
using Reg = uint32_t;
inline constexpr Reg kNoReg = 0xffffffffu;

enum class Op : uint8_t {
  Copy,
  // float
  FAdd, FSub, FMul, FDiv, FNeg, FMod, FRem, FFma, FMin, FMax, FClamp, FMix, Step, SmoothStep,
  FAbs, FSign, Floor, Ceil, Trunc, Round, RoundEven, Fract, Sqrt, InverseSqrt,
  Exp, Exp2, Log, Log2, Pow, Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Sinh, Cosh, Tanh, Asinh, Acosh, Atanh,
  IsNan, IsInf,
  // int (two's complement lanes)
  IAdd, ISub, IMul, SDiv, UDiv, SRem, SMod, UMod, INeg, SAbs, SSign, SMin, SMax, UMin, UMax, SClamp, UClamp,
  And, Or, Xor, Not, Shl, ShrA, ShrL, BitCount,
  // comparisons produce masks
  FEq, FNe, FLt, FLe, FGt, FGe, FUnordNe,
  IEq, INe, SLt, SLe, SGt, SGe, ULt, ULe, UGt, UGe,
  Select,  // dst = a ? b : c
  // conversions
  FToS, FToU, SToF, UToF,
  // derivatives over the 2x2 quads (all lanes take part)
  DPdx, DPdy, DPdxFine, DPdyFine, Fwidth, FwidthFine,
  // memory with a per-lane offset: a = offset register (int lanes), b = region base, c = region size
  Gather,   // dst = reg[b + clamp(a)]
  Scatter,  // reg[b + clamp(a)] = dst (dst names the source value here)
  // ops with operand lists in Executable::lists (a = first list index)
  Texture,   // b = index into Executable::textureOps
  Inverse4,  // list: 16 source regs, 16 destination regs (column-major)
  // dst = dot(list[0..b), list[b..2b)) for b >= 2 components, computed as FMul then FFma in
  // component order (so it rounds exactly like that sequence): dot, length, normalize and every
  // matrix product row. One instruction instead of b, with no intermediate registers.
  Dot,
  // list[b..2b) = normalize(list[0..b)) for b >= 2 components: the Dot above, then 1 / sqrt,
  // then one multiply per component, rounding exactly like those instructions one by one.
  Normalize,
  // Fused by translate.cpp from an FMul whose only reader follows it in the same block (the
  // product rounds on its own first, so each rounds exactly like the two instructions):
  //   FFma (above) for the FAdd of a product, and
  FMulSub,   // dst = a * b - c
  FSubMul,   // dst = c - a * b
  FractMul,  // dst = fract(a * b) (the fract(sin(x) * k) of hash functions)
  // geometry and tessellation control stages: handed to execute()'s StageSink
  EmitVertex, EndPrimitive, Barrier,
};

struct Instr {
  Op op;
  Reg dst, a, b, c;
};

// A phi copy on a CFG edge: dst = src for the lanes taking the edge.
struct EdgeCopy {
  Reg src, dst;
};

struct Edge {
  uint32_t target;              // block index
  uint32_t copyBegin, copyEnd;  // into Executable::edgeCopies
  int32_t caseValue = 0;        // switch edges
};

enum class Terminator : uint8_t { Branch, CondBranch, Switch, Return, Kill, Unreachable };

struct Block {
  uint32_t begin = 0, end = 0;  // instructions
  Terminator terminator = Terminator::Return;
  Reg condition = kNoReg;  // CondBranch: edges[0] when set, edges[1] otherwise; Switch: the selector
  std::vector<Edge> edges;  // Switch: edges[0] is the default
};

enum class TextureKind : uint8_t { Implicit, Bias, Lod, Grad, Fetch, Size };

struct TextureOp {
  uint32_t slot;  // sampler slot
  TextureKind kind;
  TextureType dim;
  bool shadow = false;
  bool projective = false;
  int coordCount = 0;      // components in coords (before projection)
  Reg coords[4] = {kNoReg, kNoReg, kNoReg, kNoReg};
  Reg dref = kNoReg;
  Reg lod = kNoReg;  // bias, lod, or fetch level
  Reg ddx[3] = {kNoReg, kNoReg, kNoReg}, ddy[3] = {kNoReg, kNoReg, kNoReg};
  int resultCount = 4;
  Reg result[4] = {kNoReg, kNoReg, kNoReg, kNoReg};
};

enum class ScalarKind : uint8_t { Float, Int, UInt, Bool };

enum class Builtin : uint8_t {
  None, Position, PointSize, ClipDistance, VertexId, InstanceId, FragCoord, FrontFacing, PointCoord,
  PrimitiveId, FragDepth, FragColor, FragData, HelperInvocation,
  InvocationId, TessCoord, TessLevelOuter, TessLevelInner, PatchVertices,
};

// One input or output of a stage: a run of scalar registers.
struct InterfaceVar {
  std::string name;  // variable name, "Block.member" for interface-block members
  Builtin builtin = Builtin::None;
  int location = -1;
  Interpolation interpolation = Interpolation::Smooth;
  Reg base = 0;
  std::vector<ScalarKind> kinds;  // one per scalar component
  int columns = 1;                // vertex attributes: locations a matrix or array takes
  // Per-vertex arrays of the tessellation and geometry stages (gl_in[], tcs_out[]): element i
  // starts at base + i * stride; kinds describe one element. 0 for everything else.
  int vertices = 0;
  uint32_t stride = 0;
  bool patch = false;  // `patch` qualified (tessellation control outputs, evaluation inputs)
};

// A uniform leaf (scalar, vector or matrix, or an array of those) with its GLSL name.
struct UniformVar {
  std::string name;  // "a", "s.f", "arr[2].f", "Block.member"
  uint32_t offset;   // into Executable::uniformValues (scalars)
  uint32_t size;     // scalars of one element
  uint32_t count;    // array elements (1 for non-arrays)
  ScalarKind kind;
  uint32_t columns = 1;  // matrices: columns (size / columns scalars each)
  // Members of a uniform block (GL 3.1 section 2.11.4): the block (index into
  // Executable::uniformBlocks) and where element 0 lies in the block's buffer, in bytes; -1 and 0
  // for default-block uniforms.
  int block = -1;
  uint32_t blockOffset = 0, arrayStride = 0, matrixStride = 0;
  bool rowMajor = false;
};

// A uniform block of one stage ("B", or "B[1]" for an element of an array of blocks).
struct UniformBlockVar {
  std::string name;
  int binding = -1;       // layout(binding = N), else -1
  uint32_t dataSize = 0;  // bytes of buffer the block reads (std140 size when no Offset decorations)
};

struct SamplerVar {
  std::string name;  // "tex", "texs[1]"
  TextureType dim;
  bool shadow;
  int unit = 0;  // default binding (layout(binding) or 0)
};

struct Executable {
  std::vector<Instr> code;
  std::vector<Block> blocks;
  std::vector<EdgeCopy> edgeCopies;
  std::vector<Reg> lists;
  std::vector<TextureOp> textureOps;
  uint32_t registerCount = 0;
  // Constant registers and their bits, broadcast to every lane.
  std::vector<std::pair<Reg, uint32_t>> constants;
  // Registers [uniformBase, uniformBase + uniformValues.size()) hold uniforms, broadcast.
  Reg uniformBase = 0;
  std::vector<uint32_t> uniformValues;
  std::vector<UniformVar> uniforms;
  std::vector<UniformBlockVar> uniformBlocks;
  std::vector<SamplerVar> samplers;
  // Register ranges cleared before every run (outputs, private and function variables), and the
  // initializer copies done after clearing.
  std::vector<std::pair<Reg, Reg>> clearRanges;
  std::vector<EdgeCopy> initCopies;
  std::vector<InterfaceVar> inputs, outputs;
  bool usesDiscard = false;
  bool usesDerivatives = false;
  // Execution modes of the tessellation and geometry stages (src/glsl/stages.h).
  int outputVertices = 0;  // tessellation control: layout(vertices); geometry: max_vertices
  TessLayout tessLayout;    // tessellation evaluation (or control) input layout
  bool hasTessDomain = false;
  Primitive geometryInput = Primitive::Triangles;       // Points, Lines or Triangles
  Primitive geometryOutput = Primitive::TriangleStrip;  // Points, LineStrip or TriangleStrip
  int invocations = 1;
  std::string disassembly;
};

}  // namespace glint::glsl
