// SPIR-V -> glint's register form (see translate.h). Every SPIR-V value is flattened to scalar
// registers of 8 lanes; composites, swizzles, extracts, bitcasts and loads from read-only memory
// (inputs, uniforms) only rename registers, so they cost nothing at run time. Vector and matrix
// operations become one scalar-lane instruction per component.
#include "glsl/translate.h"

#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

#include <algorithm>
#include <bit>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

namespace glint::glsl {
namespace {

struct Unsupported {
  std::string what;
};

[[noreturn]] void fail(const std::string& what) { throw Unsupported{what}; }

struct Type {
  spv::Op op = spv::OpNop;
  uint32_t elem = 0;   // vector/matrix/array element, pointer pointee, sampled image's image
  uint32_t count = 0;  // vector components, matrix columns, array length
  std::vector<uint32_t> members;
  bool isSigned = false;
  uint32_t width = 32;
  spv::StorageClass storage = spv::StorageClassMax;
  spv::Dim dim = spv::Dim2D;
  bool depth = false, arrayed = false, multisampled = false;
};

struct Decorations {
  Builtin builtin = Builtin::None;
  int location = -1, binding = -1;
  bool flat = false, noPerspective = false, block = false;
  bool patch = false;
  // Uniform-block layout (explicit std140 blocks carry these; shared and packed blocks do not).
  int offset = -1, arrayStride = -1, matrixStride = -1;
  bool rowMajor = false;
};

// Where a value lies in a uniform block's buffer: its base alignment and size in bytes.
struct BufferLayout {
  uint32_t align = 4, size = 4;
};

// Where a uniform leaf lies in its block's buffer (block < 0: the default block).
struct BufferPlace {
  int block = -1;
  uint32_t offset = 0;
  bool rowMajor = false;
  int matrixStride = -1;
};

uint32_t roundUp(uint32_t v, uint32_t to) { return (v + to - 1) / to * to; }

struct Val {
  std::vector<Reg> regs;
  int slot = -1;  // opaque handles: sampler slot
};

struct Ptr {
  uint32_t var = 0;
  uint32_t offset = 0;
  Reg dynamic = kNoReg;  // int lanes added to offset
  uint32_t type = 0;     // pointee type
  int slot = -1;         // samplers: slot of this element
};

struct Var {
  Reg base = 0;
  uint32_t size = 0;
  bool readOnly = false;
  int slotBase = -1;
  uint32_t type = 0;
};

struct Inst {
  spv::Op op;
  const uint32_t* w;  // w[0] is the opcode word
  uint32_t n;
  uint32_t operator[](uint32_t i) const { return w[i]; }
};

Builtin builtinFromSpirv(uint32_t b) {
  switch (spv::BuiltIn(b)) {
    case spv::BuiltInPosition: return Builtin::Position;
    case spv::BuiltInPointSize: return Builtin::PointSize;
    case spv::BuiltInClipDistance: return Builtin::ClipDistance;
    case spv::BuiltInVertexId: case spv::BuiltInVertexIndex: return Builtin::VertexId;
    case spv::BuiltInInstanceId: case spv::BuiltInInstanceIndex: return Builtin::InstanceId;
    case spv::BuiltInFragCoord: return Builtin::FragCoord;
    case spv::BuiltInFrontFacing: return Builtin::FrontFacing;
    case spv::BuiltInPointCoord: return Builtin::PointCoord;
    case spv::BuiltInPrimitiveId: return Builtin::PrimitiveId;
    case spv::BuiltInFragDepth: return Builtin::FragDepth;
    case spv::BuiltInHelperInvocation: return Builtin::HelperInvocation;
    case spv::BuiltInInvocationId: return Builtin::InvocationId;
    case spv::BuiltInTessCoord: return Builtin::TessCoord;
    case spv::BuiltInTessLevelOuter: return Builtin::TessLevelOuter;
    case spv::BuiltInTessLevelInner: return Builtin::TessLevelInner;
    case spv::BuiltInPatchVertices: return Builtin::PatchVertices;
    default: return Builtin::None;  // e.g. CullDistance: accepted, ignored
  }
}

std::string literalString(const uint32_t* w, uint32_t words) {
  std::string s(reinterpret_cast<const char*>(w), words * 4);
  s.resize(std::strlen(s.c_str()));
  return s;
}

uint32_t floatBits(float f) { return std::bit_cast<uint32_t>(f); }

void fuseProducts(Executable& x);
void reuseRegisters(Executable& x);

class Translator {
 public:
  Translator(const std::vector<uint32_t>& spirv, Executable& out) : words_(spirv), x_(out) {}

  void run() {
    if (words_.size() < 5 || words_[0] != spv::MagicNumber) fail("not a SPIR-V module");
    for (size_t i = 5; i < words_.size();) {
      const uint32_t n = words_[i] >> 16;
      if (n == 0 || i + n > words_.size()) fail("malformed SPIR-V");
      insts_.push_back(Inst{spv::Op(words_[i] & 0xffff), &words_[i], n});
      i += n;
    }
    collectGlobals();
    translateEntryPoint();
    x_.registerCount = nextReg_;
    fuseProducts(x_);
    reuseRegisters(x_);
  }

 private:
  // ---- registers and emission ------------------------------------------------------------------
  Reg newReg() { return nextReg_++; }
  Reg constant(uint32_t bits) {
    auto it = constantRegs_.find(bits);
    if (it != constantRegs_.end()) return it->second;
    const Reg r = newReg();
    constantRegs_[bits] = r;
    x_.constants.push_back({r, bits});
    return r;
  }
  Reg constF(float f) { return constant(floatBits(f)); }
  Reg constI(int32_t i) { return constant(uint32_t(i)); }
  Reg emit(Op op, Reg a = kNoReg, Reg b = kNoReg, Reg c = kNoReg) {
    const Reg d = newReg();
    x_.code.push_back(Instr{op, d, a, b, c});
    return d;
  }
  void emitTo(Op op, Reg d, Reg a, Reg b = kNoReg, Reg c = kNoReg) { x_.code.push_back(Instr{op, d, a, b, c}); }

  // ---- types -----------------------------------------------------------------------------------
  const Type& type(uint32_t id) const {
    auto it = types_.find(id);
    if (it == types_.end()) fail("unknown type %" + std::to_string(id));
    return it->second;
  }
  uint32_t sizeOf(uint32_t t) const {
    const Type& ty = type(t);
    switch (ty.op) {
      case spv::OpTypeBool: case spv::OpTypeInt: case spv::OpTypeFloat: return 1;
      case spv::OpTypeVector: case spv::OpTypeMatrix: case spv::OpTypeArray: return ty.count * sizeOf(ty.elem);
      case spv::OpTypeStruct: {
        uint32_t s = 0;
        for (uint32_t m : ty.members) s += sizeOf(m);
        return s;
      }
      case spv::OpTypeImage: case spv::OpTypeSampledImage: case spv::OpTypeSampler: return 0;
      case spv::OpTypeRuntimeArray: fail("runtime-sized arrays");
      default: fail("type with opcode " + std::to_string(int(ty.op)));
    }
  }
  uint32_t memberOffset(uint32_t structType, uint32_t member) const {
    const Type& ty = type(structType);
    uint32_t s = 0;
    for (uint32_t i = 0; i < member; ++i) s += sizeOf(ty.members[i]);
    return s;
  }
  void kindsOf(uint32_t t, std::vector<ScalarKind>& out) const {
    const Type& ty = type(t);
    switch (ty.op) {
      case spv::OpTypeBool: out.push_back(ScalarKind::Bool); break;
      case spv::OpTypeInt: out.push_back(ty.isSigned ? ScalarKind::Int : ScalarKind::UInt); break;
      case spv::OpTypeFloat: out.push_back(ScalarKind::Float); break;
      case spv::OpTypeVector: case spv::OpTypeMatrix: case spv::OpTypeArray:
        for (uint32_t i = 0; i < ty.count; ++i) kindsOf(ty.elem, out);
        break;
      case spv::OpTypeStruct:
        for (uint32_t m : ty.members) kindsOf(m, out);
        break;
      default: break;
    }
  }
  bool isOpaque(uint32_t t) const {
    const Type& ty = type(t);
    if (ty.op == spv::OpTypeArray) return isOpaque(ty.elem);
    return ty.op == spv::OpTypeSampledImage || ty.op == spv::OpTypeImage || ty.op == spv::OpTypeSampler;
  }
  uint32_t arrayLength(uint32_t lengthId) const {
    auto it = scalarConstants_.find(lengthId);
    if (it == scalarConstants_.end()) fail("array length is not a constant");
    return it->second;
  }
  uint32_t componentType(uint32_t t) const {
    const Type& ty = type(t);
    return ty.op == spv::OpTypeVector ? ty.elem : t;
  }
  bool isFloatType(uint32_t t) const { return type(componentType(t)).op == spv::OpTypeFloat; }

  // ---- values ----------------------------------------------------------------------------------
  const Val& val(uint32_t id) const {
    auto it = vals_.find(id);
    if (it == vals_.end()) fail("value %" + std::to_string(id) + " used before its definition");
    return it->second;
  }
  Reg comp(uint32_t id, uint32_t i) const {
    const Val& v = val(id);
    if (v.regs.empty()) fail("opaque value used as a number");
    return v.regs[std::min<size_t>(i, v.regs.size() - 1)];
  }
  void define(uint32_t id, std::vector<Reg> regs) { vals_[id] = Val{std::move(regs), -1}; }

  // ---- globals ---------------------------------------------------------------------------------
  void collectGlobals() {
    for (const Inst& in : insts_) {
      switch (in.op) {
        case spv::OpCapability: {
          const auto cap = spv::Capability(in[1]);
          if (cap == spv::CapabilityFloat64 || cap == spv::CapabilityInt64) fail("double precision and 64-bit integers");
          break;
        }
        case spv::OpExtInstImport:
          if (literalString(&in.w[2], in.n - 2) != "GLSL.std.450") fail("extended instruction set " + literalString(&in.w[2], in.n - 2));
          glslSet_ = in[1];
          break;
        case spv::OpEntryPoint:
          if (entryPoint_ != 0) fail("more than one entry point");
          entryPoint_ = in[2];
          model_ = spv::ExecutionModel(in[1]);
          if (model_ != spv::ExecutionModelVertex && model_ != spv::ExecutionModelFragment && !isArrayedStage(model_))
            fail("shader stages other than vertex, tessellation, geometry and fragment");
          break;
        case spv::OpExecutionMode: executionMode(in); break;
        case spv::OpName: names_[in[1]] = literalString(&in.w[2], in.n - 2); break;
        case spv::OpMemberName: memberNames_[{in[1], in[2]}] = literalString(&in.w[3], in.n - 3); break;
        case spv::OpDecorate: decorate(decorations_[in[1]], in, 2); break;
        case spv::OpMemberDecorate: decorate(memberDecorations_[{in[1], in[2]}], in, 3); break;
        default: break;
      }
    }
    // Types and constants, then uniforms (one contiguous register run), then other variables.
    for (const Inst& in : insts_) defineTypeOrConstant(in);
    x_.uniformBase = nextReg_;
    for (const Inst& in : insts_)
      if (in.op == spv::OpVariable && isUniformStorage(spv::StorageClass(in[3]))) defineGlobalVariable(in);
    for (const Inst& in : insts_)
      if (in.op == spv::OpVariable && !isUniformStorage(spv::StorageClass(in[3])) && spv::StorageClass(in[3]) != spv::StorageClassFunction)
        defineGlobalVariable(in);
  }

  static bool isUniformStorage(spv::StorageClass s) { return s == spv::StorageClassUniformConstant || s == spv::StorageClassUniform; }

  void decorate(Decorations& d, const Inst& in, uint32_t at) {
    switch (spv::Decoration(in[at])) {
      case spv::DecorationBuiltIn: d.builtin = builtinFromSpirv(in[at + 1]); break;
      case spv::DecorationLocation: d.location = int(in[at + 1]); break;
      case spv::DecorationBinding: d.binding = int(in[at + 1]); break;
      case spv::DecorationFlat: d.flat = true; break;
      case spv::DecorationNoPerspective: d.noPerspective = true; break;
      case spv::DecorationBlock: case spv::DecorationBufferBlock: d.block = true; break;
      case spv::DecorationPatch: d.patch = true; break;
      case spv::DecorationOffset: d.offset = int(in[at + 1]); break;
      case spv::DecorationArrayStride: d.arrayStride = int(in[at + 1]); break;
      case spv::DecorationMatrixStride: d.matrixStride = int(in[at + 1]); break;
      case spv::DecorationRowMajor: d.rowMajor = true; break;
      default: break;
    }
  }

  void defineTypeOrConstant(const Inst& in) {
    switch (in.op) {
      case spv::OpConstant: case spv::OpSpecConstant: case spv::OpConstantTrue: case spv::OpConstantFalse:
      case spv::OpSpecConstantTrue: case spv::OpSpecConstantFalse: case spv::OpConstantComposite:
      case spv::OpSpecConstantComposite: case spv::OpConstantNull: case spv::OpUndef:
        valueTypes_[in[2]] = in[1];
        break;
      default: break;
    }
    Type t;
    t.op = in.op;
    switch (in.op) {
      case spv::OpTypeVoid: case spv::OpTypeBool: case spv::OpTypeSampler: case spv::OpTypeFunction:
        types_[in[1]] = t;
        break;
      case spv::OpTypeInt:
        t.width = in[2];
        t.isSigned = in[3] != 0;
        if (t.width != 32) fail("integers of " + std::to_string(t.width) + " bits");
        types_[in[1]] = t;
        break;
      case spv::OpTypeFloat:
        t.width = in[2];
        if (t.width != 32) fail("floats of " + std::to_string(t.width) + " bits");
        types_[in[1]] = t;
        break;
      case spv::OpTypeVector: case spv::OpTypeMatrix:
        t.elem = in[2];
        t.count = in[3];
        types_[in[1]] = t;
        break;
      case spv::OpTypeArray:
        t.elem = in[2];
        t.count = arrayLength(in[3]);
        types_[in[1]] = t;
        break;
      case spv::OpTypeRuntimeArray:
        t.elem = in[2];
        types_[in[1]] = t;
        break;
      case spv::OpTypeStruct:
        t.members.assign(&in.w[2], &in.w[in.n]);
        types_[in[1]] = t;
        break;
      case spv::OpTypePointer:
        t.storage = spv::StorageClass(in[2]);
        t.elem = in[3];
        types_[in[1]] = t;
        break;
      case spv::OpTypeImage:
        t.elem = in[2];
        t.dim = spv::Dim(in[3]);
        t.depth = in[4] == 1;
        t.arrayed = in[5] != 0;
        t.multisampled = in[6] != 0;
        types_[in[1]] = t;
        break;
      case spv::OpTypeSampledImage:
        t.elem = in[2];
        types_[in[1]] = t;
        break;
      case spv::OpConstant: case spv::OpSpecConstant:
        scalarConstants_[in[2]] = in[3];
        define(in[2], {constant(in[3])});
        break;
      case spv::OpConstantTrue: case spv::OpSpecConstantTrue: define(in[2], {constant(0xffffffffu)}); break;
      case spv::OpConstantFalse: case spv::OpSpecConstantFalse: define(in[2], {constant(0)}); break;
      case spv::OpConstantComposite: case spv::OpSpecConstantComposite: {
        std::vector<Reg> regs;
        for (uint32_t i = 3; i < in.n; ++i) {
          const Val& c = val(in[i]);
          regs.insert(regs.end(), c.regs.begin(), c.regs.end());
        }
        define(in[2], std::move(regs));
        break;
      }
      case spv::OpConstantNull: case spv::OpUndef: {
        const uint32_t n = isOpaque(in[1]) ? 0 : sizeOf(in[1]);
        define(in[2], std::vector<Reg>(n, constant(0)));
        break;
      }
      case spv::OpSpecConstantOp: fail("specialization constant operations");
      default: break;
    }
  }

  // Slots of a sampler variable (one per array element), named as GL names them.
  void defineSamplers(uint32_t t, const std::string& name, int binding, Var& v) {
    const Type& ty = type(t);
    if (ty.op == spv::OpTypeArray) {
      for (uint32_t i = 0; i < ty.count; ++i) defineSamplers(ty.elem, name + "[" + std::to_string(i) + "]", binding < 0 ? -1 : binding + int(i), v);
      return;
    }
    const Type& image = type(ty.op == spv::OpTypeSampledImage ? ty.elem : t);
    SamplerVar s;
    s.name = name;
    switch (image.dim) {
      case spv::Dim1D: s.dim = image.arrayed ? TextureType::k1DArray : TextureType::k1D; break;
      case spv::Dim2D: s.dim = image.arrayed ? TextureType::k2DArray : TextureType::k2D; break;
      case spv::DimRect: s.dim = TextureType::kRect; break;
      case spv::Dim3D: s.dim = TextureType::k3D; break;
      case spv::DimCube: s.dim = TextureType::kCube; break;
      case spv::DimBuffer: s.dim = TextureType::kBuffer; break;
      default: fail("sampler dimension " + std::to_string(int(image.dim)));
    }
    if (image.arrayed && image.dim != spv::Dim1D && image.dim != spv::Dim2D) fail("cube map arrays");
    if (image.multisampled) fail("multisample textures");
    s.shadow = image.depth;
    s.unit = binding < 0 ? 0 : binding;
    if (v.slotBase < 0) v.slotBase = int(x_.samplers.size());
    x_.samplers.push_back(s);
  }

  // The std140 layout (GL 3.1 section 2.11.4, "Standard Uniform Block Layout") of type `t`,
  // with the module's Offset / ArrayStride decorations where it has them. Shared and packed
  // blocks are laid out as std140 too (as Mesa does), so every block has one layout.
  BufferLayout bufferLayout(uint32_t t, bool rowMajor) const {
    const Type& ty = type(t);
    switch (ty.op) {
      case spv::OpTypeVector: return {ty.count == 2 ? 8u : 16u, 4 * ty.count};
      case spv::OpTypeMatrix: return {16u, 16u * (rowMajor ? type(ty.elem).count : ty.count)};
      case spv::OpTypeArray: return {std::max(bufferLayout(ty.elem, rowMajor).align, 16u), ty.count * arrayStride(t, rowMajor)};
      case spv::OpTypeStruct: {
        uint32_t align = 16, end = 0;
        for (uint32_t m = 0; m < ty.members.size(); ++m) {
          const BufferLayout ml = bufferLayout(ty.members[m], memberRowMajor(t, m));
          end = memberBufferOffset(t, m) + ml.size;
          align = std::max(align, ml.align);
        }
        return {align, roundUp(end, align)};
      }
      default: return {4u, 4u};
    }
  }
  uint32_t arrayStride(uint32_t arrayType, bool rowMajor) const {
    auto it = decorations_.find(arrayType);
    if (it != decorations_.end() && it->second.arrayStride >= 0) return uint32_t(it->second.arrayStride);
    const BufferLayout e = bufferLayout(type(arrayType).elem, rowMajor);
    return roundUp(e.size, std::max(e.align, 16u));
  }
  bool memberRowMajor(uint32_t structType, uint32_t m) const {
    auto it = memberDecorations_.find({structType, m});
    return it != memberDecorations_.end() && it->second.rowMajor;
  }
  uint32_t memberBufferOffset(uint32_t structType, uint32_t member) const {
    const Type& ty = type(structType);
    uint32_t offset = 0;
    for (uint32_t m = 0; m <= member; ++m) {
      auto it = memberDecorations_.find({structType, m});
      const BufferLayout ml = bufferLayout(ty.members[m], memberRowMajor(structType, m));
      const uint32_t at = it != memberDecorations_.end() && it->second.offset >= 0 ? uint32_t(it->second.offset) : roundUp(offset, ml.align);
      if (m == member) return at;
      offset = at + ml.size;
    }
    return offset;
  }

  void enumerateUniforms(uint32_t t, const std::string& name, uint32_t offset, BufferPlace place = {}) {
    const Type& ty = type(t);
    if (ty.op == spv::OpTypeStruct) {
      for (uint32_t m = 0; m < ty.members.size(); ++m) {
        auto it = memberNames_.find({t, m});
        const std::string member = it != memberNames_.end() ? it->second : std::to_string(m);
        BufferPlace mp = place;
        if (place.block >= 0) {
          auto md = memberDecorations_.find({t, m});
          mp.offset = place.offset + memberBufferOffset(t, m);
          mp.rowMajor = memberRowMajor(t, m);
          mp.matrixStride = md != memberDecorations_.end() ? md->second.matrixStride : -1;
        }
        enumerateUniforms(ty.members[m], name.empty() ? member : name + "." + member, offset + memberOffset(t, m), mp);
      }
      return;
    }
    if (ty.op == spv::OpTypeArray && type(ty.elem).op == spv::OpTypeStruct) {
      const uint32_t es = sizeOf(ty.elem);
      const uint32_t stride = place.block >= 0 ? arrayStride(t, place.rowMajor) : 0;
      for (uint32_t i = 0; i < ty.count; ++i) {
        BufferPlace ep = place;
        ep.offset = place.offset + i * stride;
        enumerateUniforms(ty.elem, name + "[" + std::to_string(i) + "]", offset + i * es, ep);
      }
      return;
    }
    UniformVar u;
    u.name = name;
    u.offset = offset;
    u.count = ty.op == spv::OpTypeArray ? ty.count : 1;
    u.size = sizeOf(t) / u.count;
    std::vector<ScalarKind> kinds;
    kindsOf(t, kinds);
    u.kind = kinds.empty() ? ScalarKind::Float : kinds[0];
    const Type& leaf = ty.op == spv::OpTypeArray ? type(ty.elem) : ty;
    if (leaf.op == spv::OpTypeMatrix) u.columns = leaf.count;
    if (place.block >= 0) {
      u.block = place.block;
      u.blockOffset = place.offset;
      u.arrayStride = ty.op == spv::OpTypeArray ? arrayStride(t, place.rowMajor) : 0;
      if (leaf.op == spv::OpTypeMatrix) {
        u.rowMajor = place.rowMajor;
        u.matrixStride = place.matrixStride >= 0 ? uint32_t(place.matrixStride) : 16u;
      }
    }
    x_.uniforms.push_back(u);
  }

  // A uniform block variable (or an array of them, GLSL 1.50 section 4.3.7): one
  // Executable::uniformBlocks entry per element, its members named "Block.member" (or "member"
  // without an instance name), as GL names them for every element.
  void defineUniformBlock(uint32_t varId, uint32_t varType, uint32_t offset) {
    const Type& ty = type(varType);
    const bool array = ty.op == spv::OpTypeArray;
    const uint32_t blockType = array ? ty.elem : varType;
    const std::string blockName = names_.count(blockType) ? names_[blockType] : std::string();
    const bool instanceNamed = names_.count(varId) && !names_[varId].empty();
    const std::string prefix = instanceNamed ? blockName : std::string();
    const Decorations& d = decorations_[varId];
    const uint32_t elements = array ? ty.count : 1;
    for (uint32_t i = 0; i < elements; ++i) {
      UniformBlockVar b;
      b.name = array ? blockName + "[" + std::to_string(i) + "]" : blockName;
      // glslang decorates blocks without layout(binding) with Binding 0, so 0 reads as "none":
      // every element then starts at binding 0, as GL's default; an explicit N gives N + i.
      b.binding = d.binding > 0 ? d.binding + int(i) : -1;
      b.dataSize = bufferLayout(blockType, false).size;
      BufferPlace place;
      place.block = int(x_.uniformBlocks.size());
      x_.uniformBlocks.push_back(b);
      enumerateUniforms(blockType, prefix, offset + i * sizeOf(blockType), place);
    }
  }

  void defineGlobalVariable(const Inst& in) {
    const uint32_t id = in[2];
    const Type& ptr = type(in[1]);
    const auto storage = spv::StorageClass(in[3]);
    Var v;
    v.type = ptr.elem;
    const std::string name = names_.count(id) ? names_[id] : std::string();
    const Decorations& d = decorations_[id];
    if (storage == spv::StorageClassUniformConstant && isOpaque(v.type)) {
      defineSamplers(v.type, name, d.binding, v);
      vars_[id] = v;
      return;
    }
    if (storage != spv::StorageClassUniformConstant && storage != spv::StorageClassUniform && storage != spv::StorageClassInput &&
        storage != spv::StorageClassOutput && storage != spv::StorageClassPrivate)
      fail("variables in storage class " + std::to_string(int(storage)));
    v.size = sizeOf(v.type);
    v.base = nextReg_;
    nextReg_ += v.size;
    if (isUniformStorage(storage)) {
      v.readOnly = true;
      const uint32_t offset = v.base - x_.uniformBase;
      x_.uniformValues.resize(offset + v.size, 0);
      const Type& vt = type(v.type);
      const uint32_t blockType = vt.op == spv::OpTypeArray ? vt.elem : v.type;
      if (storage == spv::StorageClassUniform && decorations_[blockType].block)
        defineUniformBlock(id, v.type, offset);
      else
        enumerateUniforms(v.type, name, offset);
    } else if (storage == spv::StorageClassInput) {
      v.readOnly = true;
      if (isPerVertexArray(id, storage, v.type))
        definePerVertexInterface(id, name, v, x_.inputs);
      else
        defineInterface(id, name, v, x_.inputs);
    } else {
      if (storage == spv::StorageClassOutput && isPerVertexArray(id, storage, v.type))
        definePerVertexInterface(id, name, v, x_.outputs);
      else if (storage == spv::StorageClassOutput)
        defineInterface(id, name, v, x_.outputs);
      x_.clearRanges.push_back({v.base, v.base + v.size});
      if (in.n > 4) initialize(v.base, in[4]);
    }
    vars_[id] = v;
  }

  void initialize(Reg base, uint32_t valueId) {
    const Val& init = val(valueId);
    for (size_t i = 0; i < init.regs.size(); ++i) x_.initCopies.push_back({init.regs[i], Reg(base + i)});
  }

  void defineInterface(uint32_t id, const std::string& name, const Var& v, std::vector<InterfaceVar>& list) {
    const Type& ty = type(v.type);
    const Decorations& d = decorations_[id];
    bool memberBuiltins = false;
    if (ty.op == spv::OpTypeStruct)
      for (uint32_t m = 0; m < ty.members.size(); ++m) memberBuiltins |= memberDecorations_[{v.type, m}].builtin != Builtin::None;
    if (ty.op == spv::OpTypeStruct && (d.block || decorations_[v.type].block || memberBuiltins)) {
      const std::string blockName = names_.count(v.type) ? names_[v.type] : name;
      for (uint32_t m = 0; m < ty.members.size(); ++m) {
        const Decorations& md = memberDecorations_[{v.type, m}];
        InterfaceVar iv;
        auto it = memberNames_.find({v.type, m});
        iv.name = blockName + "." + (it != memberNames_.end() ? it->second : std::to_string(m));
        iv.builtin = md.builtin;
        iv.patch = d.patch || md.patch;
        iv.location = md.location;
        iv.interpolation = md.flat || d.flat ? Interpolation::Flat
                           : md.noPerspective || d.noPerspective ? Interpolation::NoPerspective
                                                                 : Interpolation::Smooth;
        iv.base = v.base + memberOffset(v.type, m);
        kindsOf(ty.members[m], iv.kinds);
        if (iv.builtin == Builtin::None && it != memberNames_.end() && it->second.rfind("gl_", 0) == 0) continue;
        list.push_back(std::move(iv));
      }
      return;
    }
    InterfaceVar iv;
    iv.name = name;
    iv.builtin = d.builtin;
    iv.patch = d.patch;
    if (iv.builtin == Builtin::None && name == "gl_FragColor") iv.builtin = Builtin::FragColor;
    if (iv.builtin == Builtin::None && name == "gl_FragData") iv.builtin = Builtin::FragData;
    iv.location = d.location;
    iv.interpolation = d.flat ? Interpolation::Flat : d.noPerspective ? Interpolation::NoPerspective : Interpolation::Smooth;
    iv.base = v.base;
    kindsOf(v.type, iv.kinds);
    if (ty.op == spv::OpTypeMatrix) iv.columns = int(ty.count);
    if (ty.op == spv::OpTypeArray) iv.columns = int(ty.count * (type(ty.elem).op == spv::OpTypeMatrix ? type(ty.elem).count : 1));
    list.push_back(std::move(iv));
  }

  // ---- tessellation and geometry stages -----------------------------------------------------------
  static bool isArrayedStage(spv::ExecutionModel m) {
    return m == spv::ExecutionModelTessellationControl || m == spv::ExecutionModelTessellationEvaluation ||
           m == spv::ExecutionModelGeometry;
  }

  void executionMode(const Inst& in) {
    if (in[1] != entryPoint_) return;
    switch (spv::ExecutionMode(in[2])) {
      case spv::ExecutionModeTriangles:
        // Geometry input `triangles` and tessellation domain `triangles` share the mode.
        x_.geometryInput = Primitive::Triangles;
        x_.tessLayout.domain = TessDomain::Triangles;
        x_.hasTessDomain = true;
        break;
      case spv::ExecutionModeQuads:
        x_.tessLayout.domain = TessDomain::Quads;
        x_.hasTessDomain = true;
        break;
      case spv::ExecutionModeIsolines:
        x_.tessLayout.domain = TessDomain::Isolines;
        x_.hasTessDomain = true;
        break;
      case spv::ExecutionModeSpacingEqual: x_.tessLayout.spacing = TessSpacing::Equal; break;
      case spv::ExecutionModeSpacingFractionalEven: x_.tessLayout.spacing = TessSpacing::FractionalEven; break;
      case spv::ExecutionModeSpacingFractionalOdd: x_.tessLayout.spacing = TessSpacing::FractionalOdd; break;
      case spv::ExecutionModeVertexOrderCw: x_.tessLayout.clockwise = true; break;
      case spv::ExecutionModeVertexOrderCcw: x_.tessLayout.clockwise = false; break;
      case spv::ExecutionModePointMode: x_.tessLayout.pointMode = true; break;
      case spv::ExecutionModeOutputVertices: x_.outputVertices = int(in[3]); break;
      case spv::ExecutionModeInvocations: x_.invocations = int(in[3]); break;
      case spv::ExecutionModeInputPoints: x_.geometryInput = Primitive::Points; break;
      case spv::ExecutionModeInputLines: x_.geometryInput = Primitive::Lines; break;
      case spv::ExecutionModeInputLinesAdjacency: case spv::ExecutionModeInputTrianglesAdjacency:
        fail("geometry shader inputs with adjacency");
      case spv::ExecutionModeOutputPoints: x_.geometryOutput = Primitive::Points; break;
      case spv::ExecutionModeOutputLineStrip: x_.geometryOutput = Primitive::LineStrip; break;
      case spv::ExecutionModeOutputTriangleStrip: x_.geometryOutput = Primitive::TriangleStrip; break;
      default: break;
    }
  }

  // gl_in[], a tessellation control shader's per-vertex outputs, and the user arrays beside them:
  // arrays over the patch's or primitive's vertices (section 11.1.2.1 / 11.3.4.4).
  bool isPerVertexArray(uint32_t id, spv::StorageClass storage, uint32_t t) {
    if (!isArrayedStage(model_)) return false;
    if (storage == spv::StorageClassOutput && model_ != spv::ExecutionModelTessellationControl) return false;
    const Decorations& d = decorations_[id];
    return !d.patch && d.builtin == Builtin::None && type(t).op == spv::OpTypeArray;
  }

  void definePerVertexInterface(uint32_t id, const std::string& name, const Var& v, std::vector<InterfaceVar>& list) {
    const Type& array = type(v.type);
    const uint32_t elem = array.elem;
    const Type& et = type(elem);
    const Decorations& d = decorations_[id];
    auto interpolationOf = [](const Decorations& a, const Decorations& b) {
      return a.flat || b.flat ? Interpolation::Flat : a.noPerspective || b.noPerspective ? Interpolation::NoPerspective : Interpolation::Smooth;
    };
    bool memberBuiltins = false;
    if (et.op == spv::OpTypeStruct)
      for (uint32_t m = 0; m < et.members.size(); ++m) memberBuiltins |= memberDecorations_[{elem, m}].builtin != Builtin::None;
    if (et.op == spv::OpTypeStruct && (decorations_[elem].block || memberBuiltins)) {
      const std::string blockName = names_.count(elem) ? names_[elem] : name;
      for (uint32_t m = 0; m < et.members.size(); ++m) {
        const Decorations& md = memberDecorations_[{elem, m}];
        auto it = memberNames_.find({elem, m});
        if (md.builtin == Builtin::None && it != memberNames_.end() && it->second.rfind("gl_", 0) == 0) continue;
        InterfaceVar iv;
        iv.name = blockName + "." + (it != memberNames_.end() ? it->second : std::to_string(m));
        iv.builtin = md.builtin;
        iv.location = md.location;
        iv.interpolation = interpolationOf(md, d);
        iv.base = v.base + memberOffset(elem, m);
        kindsOf(et.members[m], iv.kinds);
        iv.vertices = int(array.count);
        iv.stride = sizeOf(elem);
        list.push_back(std::move(iv));
      }
      return;
    }
    InterfaceVar iv;
    iv.name = name;
    iv.location = d.location;
    iv.interpolation = interpolationOf(d, d);
    iv.base = v.base;
    kindsOf(elem, iv.kinds);
    iv.vertices = int(array.count);
    iv.stride = sizeOf(elem);
    list.push_back(std::move(iv));
  }

  // ---- the entry point ---------------------------------------------------------------------------
  struct BlockInfo {
    uint32_t label;
    std::vector<Inst> body;  // everything after OpLabel, the terminator last
    uint32_t merge = 0, continueTarget = 0;
  };

  void translateEntryPoint() {
    if (entryPoint_ == 0) fail("no entry point");
    std::vector<BlockInfo> blocks;
    bool inEntry = false, sawFunction = false;
    for (const Inst& in : insts_) {
      if (in.op == spv::OpFunction) {
        inEntry = in[2] == entryPoint_;
        if (!inEntry) sawFunction = true;
        continue;
      }
      if (!inEntry) continue;
      if (in.op == spv::OpFunctionEnd) break;
      if (in.op == spv::OpLabel) {
        blocks.push_back(BlockInfo{in[1], {}, 0, 0});
        continue;
      }
      if (blocks.empty()) continue;
      if (in.op == spv::OpSelectionMerge) blocks.back().merge = in[1];
      if (in.op == spv::OpLoopMerge) {
        blocks.back().merge = in[1];
        blocks.back().continueTarget = in[2];
      }
      blocks.back().body.push_back(in);
    }
    (void)sawFunction;
    if (blocks.empty()) fail("entry point without a body");
    std::unordered_map<uint32_t, size_t> byLabel;
    for (size_t i = 0; i < blocks.size(); ++i) byLabel[blocks[i].label] = i;

    // Structured order: a reverse post-order that visits each construct's merge block (and a
    // loop's continue target) before its body, so bodies come first and merges after them.
    std::vector<size_t> post;
    std::vector<uint8_t> seen(blocks.size(), 0);
    std::function<void(size_t)> visit = [&](size_t b) {
      seen[b] = 1;
      const BlockInfo& bi = blocks[b];
      std::vector<uint32_t> next;
      if (bi.merge) next.push_back(bi.merge);
      if (bi.continueTarget) next.push_back(bi.continueTarget);
      const Inst& t = bi.body.back();
      if (t.op == spv::OpBranch) next.push_back(t[1]);
      if (t.op == spv::OpBranchConditional) {
        next.push_back(t[3]);
        next.push_back(t[2]);
      }
      if (t.op == spv::OpSwitch) {
        for (uint32_t i = t.n - 1; i >= 4; i -= 2) next.push_back(t[i]);
        next.push_back(t[2]);
      }
      for (uint32_t l : next) {
        auto it = byLabel.find(l);
        if (it == byLabel.end()) fail("branch to an unknown block");
        if (!seen[it->second]) visit(it->second);
      }
      post.push_back(b);
    };
    visit(0);
    std::vector<size_t> order(post.rbegin(), post.rend());
    std::unordered_map<uint32_t, uint32_t> blockIndex;
    for (size_t i = 0; i < order.size(); ++i) blockIndex[blocks[order[i]].label] = uint32_t(i);

    // Phi results get their registers up front: edges copy into them.
    for (size_t b : order)
      for (const Inst& in : blocks[b].body)
        if (in.op == spv::OpPhi) {
          std::vector<Reg> regs(sizeOf(in[1]));
          for (Reg& r : regs) r = newReg();
          define(in[2], std::move(regs));
        }

    x_.blocks.resize(order.size());
    for (size_t i = 0; i < order.size(); ++i) {
      const BlockInfo& bi = blocks[order[i]];
      Block& out = x_.blocks[i];
      out.begin = uint32_t(x_.code.size());
      for (size_t k = 0; k + 1 < bi.body.size(); ++k) translate(bi.body[k]);
      out.end = uint32_t(x_.code.size());
      const Inst& t = bi.body.back();
      auto edgeTo = [&](uint32_t label, int32_t caseValue = 0) {
        Edge e;
        e.target = blockIndex.at(label);
        e.caseValue = caseValue;
        e.copyBegin = uint32_t(x_.edgeCopies.size());
        addPhiCopies(bi.label, blocks[order[e.target]]);
        e.copyEnd = uint32_t(x_.edgeCopies.size());
        return e;
      };
      switch (t.op) {
        case spv::OpBranch:
          out.terminator = Terminator::Branch;
          out.edges.push_back(edgeTo(t[1]));
          break;
        case spv::OpBranchConditional:
          out.terminator = Terminator::CondBranch;
          out.condition = comp(t[1], 0);
          out.edges.push_back(edgeTo(t[2]));
          out.edges.push_back(edgeTo(t[3]));
          break;
        case spv::OpSwitch:
          out.terminator = Terminator::Switch;
          out.condition = comp(t[1], 0);
          out.edges.push_back(edgeTo(t[2]));
          for (uint32_t k = 3; k + 1 < t.n; k += 2) out.edges.push_back(edgeTo(t[k + 1], int32_t(t[k])));
          break;
        case spv::OpReturn: out.terminator = Terminator::Return; break;
        case spv::OpKill: case spv::OpTerminateInvocation:
          out.terminator = Terminator::Kill;
          x_.usesDiscard = true;
          break;
        case spv::OpUnreachable: out.terminator = Terminator::Unreachable; break;
        case spv::OpReturnValue: fail("return with a value from the entry point");
        default: fail("block terminator " + std::to_string(int(t.op)));
      }
    }
  }

  // Copies for the phis of `target` along the edge from block `from`. When an incoming value
  // lives in a register another phi of the same block writes (a swap), all values go through
  // temporaries first.
  void addPhiCopies(uint32_t from, const BlockInfo& target) {
    std::vector<EdgeCopy> copies;
    for (const Inst& in : target.body) {
      if (in.op != spv::OpPhi) continue;
      for (uint32_t k = 3; k + 1 < in.n; k += 2) {
        if (in[k + 1] != from) continue;
        const Val& src = val(in[k]);
        const Val& dst = val(in[2]);
        for (size_t c = 0; c < dst.regs.size(); ++c) copies.push_back({src.regs[std::min(c, src.regs.size() - 1)], dst.regs[c]});
      }
    }
    std::set<Reg> dsts;
    for (const EdgeCopy& c : copies) dsts.insert(c.dst);
    bool clash = false;
    for (const EdgeCopy& c : copies) clash |= dsts.count(c.src) && c.src != c.dst;
    if (!clash) {
      for (const EdgeCopy& c : copies)
        if (c.src != c.dst) x_.edgeCopies.push_back(c);
      return;
    }
    std::vector<Reg> temps;
    for (const EdgeCopy& c : copies) {
      temps.push_back(newReg());
      x_.edgeCopies.push_back({c.src, temps.back()});
    }
    for (size_t i = 0; i < copies.size(); ++i) x_.edgeCopies.push_back({temps[i], copies[i].dst});
  }

  // ---- instructions ----------------------------------------------------------------------------
  // Component-wise: one instruction per component; operands with one component broadcast.
  void componentwise(const Inst& in, Op op, uint32_t operands) {
    const uint32_t n = sizeOf(in[1]);
    std::vector<Reg> regs(n);
    for (uint32_t i = 0; i < n; ++i)
      regs[i] = emit(op, comp(in[3], i), operands > 1 ? comp(in[4], i) : kNoReg, operands > 2 ? comp(in[5], i) : kNoReg);
    define(in[2], std::move(regs));
  }
  void componentwiseExt(const Inst& in, Op op, uint32_t operands) {
    const uint32_t n = sizeOf(in[1]);
    std::vector<Reg> regs(n);
    for (uint32_t i = 0; i < n; ++i)
      regs[i] = emit(op, comp(in[5], i), operands > 1 ? comp(in[6], i) : kNoReg, operands > 2 ? comp(in[7], i) : kNoReg);
    define(in[2], std::move(regs));
  }

  Reg dot(const std::vector<Reg>& a, const std::vector<Reg>& b) {
    if (a.size() == 1) return emit(Op::FMul, a[0], b[0]);
    const uint32_t list = uint32_t(x_.lists.size());
    x_.lists.insert(x_.lists.end(), a.begin(), a.end());
    x_.lists.insert(x_.lists.end(), b.begin(), b.begin() + ptrdiff_t(a.size()));
    return emit(Op::Dot, list, Reg(a.size()));
  }
  std::vector<Reg> regsOf(uint32_t id) const { return val(id).regs; }
  // Column c of a matrix value with `rows` rows.
  static std::vector<Reg> column(const std::vector<Reg>& m, uint32_t rows, uint32_t c) {
    return std::vector<Reg>(m.begin() + c * rows, m.begin() + (c + 1) * rows);
  }
  uint32_t rowsOf(uint32_t matrixType) const { return type(type(matrixType).elem).count; }

  Ptr pointer(uint32_t id) const {
    auto it = ptrs_.find(id);
    if (it != ptrs_.end()) return it->second;
    auto v = vars_.find(id);
    if (v == vars_.end()) fail("pointer %" + std::to_string(id) + " is not a variable");
    return Ptr{id, 0, kNoReg, v->second.type, v->second.slotBase};
  }

  void accessChain(const Inst& in) {
    Ptr p = pointer(in[3]);
    for (uint32_t k = 4; k < in.n; ++k) {
      const Type& ty = type(p.type);
      const uint32_t index = in[k];
      auto c = scalarConstants_.find(index);
      if (ty.op == spv::OpTypeStruct) {
        if (c == scalarConstants_.end()) fail("dynamic struct member index");
        p.offset += memberOffset(p.type, c->second);
        p.type = ty.members[c->second];
        continue;
      }
      if (ty.op != spv::OpTypeArray && ty.op != spv::OpTypeVector && ty.op != spv::OpTypeMatrix) fail("access chain into a non-composite");
      const uint32_t elemSize = isOpaque(ty.elem) ? 0 : sizeOf(ty.elem);
      if (c != scalarConstants_.end()) {
        p.offset += c->second * elemSize;
        if (p.slot >= 0) p.slot += int(c->second);
      } else {
        if (p.slot >= 0) fail("dynamic indexing of sampler arrays");
        const Reg scaled = elemSize == 1 ? comp(index, 0) : emit(Op::IMul, comp(index, 0), constI(int32_t(elemSize)));
        p.dynamic = p.dynamic == kNoReg ? scaled : emit(Op::IAdd, p.dynamic, scaled);
      }
      p.type = ty.elem;
    }
    ptrs_[in[2]] = p;
  }

  void load(const Inst& in) {
    const Ptr p = pointer(in[3]);
    const Var& v = vars_.at(p.var);
    if (isOpaque(p.type)) {
      vals_[in[2]] = Val{{}, p.slot};
      return;
    }
    const uint32_t n = sizeOf(in[1]);
    std::vector<Reg> regs(n);
    for (uint32_t i = 0; i < n; ++i) {
      const Reg src = v.base + p.offset + i;
      if (p.dynamic != kNoReg) {
        regs[i] = emit(Op::Gather, p.dynamic, src, v.size - (p.offset + i));
      } else {
        // Read-only memory never changes during a run: the loaded value is its register.
        regs[i] = v.readOnly ? src : emit(Op::Copy, src);
      }
    }
    define(in[2], std::move(regs));
  }

  void store(uint32_t pointerId, uint32_t valueId) {
    const Ptr p = pointer(pointerId);
    const Var& v = vars_.at(p.var);
    if (v.readOnly) fail("store to read-only memory");
    const Val& value = val(valueId);
    for (uint32_t i = 0; i < value.regs.size(); ++i) {
      const Reg dst = v.base + p.offset + i;
      if (p.dynamic != kNoReg)
        x_.code.push_back(Instr{Op::Scatter, value.regs[i], p.dynamic, dst, v.size - (p.offset + i)});
      else
        emitTo(Op::Copy, dst, value.regs[i]);
    }
  }

  void functionVariable(const Inst& in) {
    Var v;
    v.type = type(in[1]).elem;
    if (isOpaque(v.type)) fail("local sampler variables");
    v.size = sizeOf(v.type);
    v.base = nextReg_;
    nextReg_ += v.size;
    x_.clearRanges.push_back({v.base, v.base + v.size});
    if (in.n > 4) initialize(v.base, in[4]);
    vars_[in[2]] = v;
  }

  void compositeExtract(const Inst& in) {
    uint32_t t = type_of(in[3]);
    uint32_t offset = 0;
    for (uint32_t k = 4; k < in.n; ++k) {
      const Type& ty = type(t);
      if (ty.op == spv::OpTypeStruct) {
        offset += memberOffset(t, in[k]);
        t = ty.members[in[k]];
      } else {
        offset += in[k] * sizeOf(ty.elem);
        t = ty.elem;
      }
    }
    const std::vector<Reg>& src = val(in[3]).regs;
    const uint32_t n = sizeOf(in[1]);
    define(in[2], std::vector<Reg>(src.begin() + offset, src.begin() + offset + n));
  }

  void compositeInsert(const Inst& in) {
    uint32_t t = in[1];
    uint32_t offset = 0;
    for (uint32_t k = 5; k < in.n; ++k) {
      const Type& ty = type(t);
      if (ty.op == spv::OpTypeStruct) {
        offset += memberOffset(t, in[k]);
        t = ty.members[in[k]];
      } else {
        offset += in[k] * sizeOf(ty.elem);
        t = ty.elem;
      }
    }
    std::vector<Reg> regs = val(in[4]).regs;
    const std::vector<Reg>& object = val(in[3]).regs;
    std::copy(object.begin(), object.end(), regs.begin() + offset);
    define(in[2], std::move(regs));
  }

  uint32_t type_of(uint32_t id) const {
    auto it = valueTypes_.find(id);
    if (it == valueTypes_.end()) fail("no type known for %" + std::to_string(id));
    return it->second;
  }

  void translate(const Inst& in) {
    // Remember result types (for composite extraction), for every instruction with a result.
    if (in.n > 2 && in.op != spv::OpStore && in.op != spv::OpSelectionMerge && in.op != spv::OpLoopMerge) valueTypes_[in[2]] = in[1];
    switch (in.op) {
      case spv::OpNop: case spv::OpLine: case spv::OpNoLine: case spv::OpSelectionMerge: case spv::OpLoopMerge:
      case spv::OpPhi:
        return;
      case spv::OpVariable: functionVariable(in); return;
      case spv::OpAccessChain: case spv::OpInBoundsAccessChain: accessChain(in); return;
      case spv::OpLoad: load(in); return;
      case spv::OpStore: store(in[1], in[2]); return;
      case spv::OpCopyMemory: {
        const Ptr src = pointer(in[2]);
        const uint32_t tmp = 0xfffffff0u;
        Inst fake = in;
        (void)fake;
        std::vector<Reg> regs;
        const Var& v = vars_.at(src.var);
        if (src.dynamic != kNoReg) fail("copying memory through a dynamic index");
        for (uint32_t i = 0; i < sizeOf(src.type); ++i) regs.push_back(emit(Op::Copy, v.base + src.offset + i));
        define(tmp, regs);
        store(in[1], tmp);
        return;
      }
      case spv::OpCopyObject: case spv::OpBitcast: case spv::OpUConvert: case spv::OpSConvert: case spv::OpFConvert:
        vals_[in[2]] = val(in[3]);
        return;
      case spv::OpSampledImage: case spv::OpImage: vals_[in[2]] = Val{{}, val(in[3]).slot}; return;
      case spv::OpUndef: define(in[2], std::vector<Reg>(sizeOf(in[1]), constant(0))); return;
      case spv::OpCompositeExtract: compositeExtract(in); return;
      case spv::OpCompositeInsert: compositeInsert(in); return;
      case spv::OpCompositeConstruct: {
        std::vector<Reg> regs;
        for (uint32_t k = 3; k < in.n; ++k) {
          const std::vector<Reg>& r = val(in[k]).regs;
          regs.insert(regs.end(), r.begin(), r.end());
        }
        define(in[2], std::move(regs));
        return;
      }
      case spv::OpVectorShuffle: {
        std::vector<Reg> all = val(in[3]).regs;
        const std::vector<Reg>& b = val(in[4]).regs;
        all.insert(all.end(), b.begin(), b.end());
        std::vector<Reg> regs;
        for (uint32_t k = 5; k < in.n; ++k) regs.push_back(in[k] == 0xffffffffu ? constant(0) : all.at(in[k]));
        define(in[2], std::move(regs));
        return;
      }
      case spv::OpVectorExtractDynamic: {
        const std::vector<Reg>& v = val(in[3]).regs;
        const Reg index = comp(in[4], 0);
        Reg r = v[0];
        for (size_t k = 1; k < v.size(); ++k) r = emit(Op::Select, emit(Op::IEq, index, constI(int32_t(k))), v[k], r);
        define(in[2], {r});
        return;
      }
      case spv::OpVectorInsertDynamic: {
        std::vector<Reg> v = val(in[3]).regs;
        const Reg value = comp(in[4], 0);
        const Reg index = comp(in[5], 0);
        for (size_t k = 0; k < v.size(); ++k) v[k] = emit(Op::Select, emit(Op::IEq, index, constI(int32_t(k))), value, v[k]);
        define(in[2], std::move(v));
        return;
      }
      case spv::OpTranspose: {
        const std::vector<Reg>& m = val(in[3]).regs;
        const uint32_t cols = type(in[1]).count, rows = rowsOf(in[1]);
        std::vector<Reg> regs(cols * rows);
        for (uint32_t c = 0; c < cols; ++c)
          for (uint32_t r = 0; r < rows; ++r) regs[c * rows + r] = m[r * cols + c];
        define(in[2], std::move(regs));
        return;
      }

      case spv::OpFAdd: componentwise(in, Op::FAdd, 2); return;
      case spv::OpFSub: componentwise(in, Op::FSub, 2); return;
      case spv::OpFMul: componentwise(in, Op::FMul, 2); return;
      case spv::OpFDiv: componentwise(in, Op::FDiv, 2); return;
      case spv::OpFNegate: componentwise(in, Op::FNeg, 1); return;
      case spv::OpFMod: componentwise(in, Op::FMod, 2); return;
      case spv::OpFRem: componentwise(in, Op::FRem, 2); return;
      case spv::OpIAdd: componentwise(in, Op::IAdd, 2); return;
      case spv::OpISub: componentwise(in, Op::ISub, 2); return;
      case spv::OpIMul: componentwise(in, Op::IMul, 2); return;
      case spv::OpSDiv: componentwise(in, Op::SDiv, 2); return;
      case spv::OpUDiv: componentwise(in, Op::UDiv, 2); return;
      case spv::OpSRem: componentwise(in, Op::SRem, 2); return;
      case spv::OpSMod: componentwise(in, Op::SMod, 2); return;
      case spv::OpUMod: componentwise(in, Op::UMod, 2); return;
      case spv::OpSNegate: componentwise(in, Op::INeg, 1); return;
      case spv::OpVectorTimesScalar: case spv::OpMatrixTimesScalar: componentwise(in, Op::FMul, 2); return;
      case spv::OpDot: define(in[2], {dot(regsOf(in[3]), regsOf(in[4]))}); return;
      case spv::OpMatrixTimesVector: {
        const std::vector<Reg> m = regsOf(in[3]), v = regsOf(in[4]);
        const uint32_t rows = sizeOf(in[1]), cols = uint32_t(v.size());
        std::vector<Reg> regs(rows);
        for (uint32_t r = 0; r < rows; ++r) {
          std::vector<Reg> row(cols);
          for (uint32_t c = 0; c < cols; ++c) row[c] = m[c * rows + r];
          regs[r] = dot(row, std::vector<Reg>(v.begin(), v.begin() + cols));
        }
        define(in[2], std::move(regs));
        return;
      }
      case spv::OpVectorTimesMatrix: {
        const std::vector<Reg> v = regsOf(in[3]), m = regsOf(in[4]);
        const uint32_t rows = uint32_t(v.size()), cols = sizeOf(in[1]);
        std::vector<Reg> regs(cols);
        for (uint32_t c = 0; c < cols; ++c) regs[c] = dot(v, column(m, rows, c));
        define(in[2], std::move(regs));
        return;
      }
      case spv::OpMatrixTimesMatrix: {
        const std::vector<Reg> a = regsOf(in[3]), b = regsOf(in[4]);
        const uint32_t rows = rowsOf(in[1]), cols = type(in[1]).count;
        const uint32_t inner = uint32_t(a.size()) / rows;
        std::vector<Reg> regs(rows * cols);
        for (uint32_t c = 0; c < cols; ++c)
          for (uint32_t r = 0; r < rows; ++r) {
            std::vector<Reg> row(inner);
            for (uint32_t k = 0; k < inner; ++k) row[k] = a[k * rows + r];
            regs[c * rows + r] = dot(row, column(b, inner, c));
          }
        define(in[2], std::move(regs));
        return;
      }
      case spv::OpOuterProduct: {
        const std::vector<Reg> a = regsOf(in[3]), b = regsOf(in[4]);
        std::vector<Reg> regs;
        for (Reg bc : b)
          for (Reg ar : a) regs.push_back(emit(Op::FMul, ar, bc));
        define(in[2], std::move(regs));
        return;
      }

      case spv::OpBitwiseAnd: case spv::OpLogicalAnd: componentwise(in, Op::And, 2); return;
      case spv::OpBitwiseOr: case spv::OpLogicalOr: componentwise(in, Op::Or, 2); return;
      case spv::OpBitwiseXor: case spv::OpLogicalNotEqual: componentwise(in, Op::Xor, 2); return;
      case spv::OpLogicalEqual: componentwise(in, Op::IEq, 2); return;
      case spv::OpNot: case spv::OpLogicalNot: componentwise(in, Op::Not, 1); return;
      case spv::OpShiftLeftLogical: componentwise(in, Op::Shl, 2); return;
      case spv::OpShiftRightArithmetic: componentwise(in, Op::ShrA, 2); return;
      case spv::OpShiftRightLogical: componentwise(in, Op::ShrL, 2); return;
      case spv::OpBitCount: componentwise(in, Op::BitCount, 1); return;
      case spv::OpAny: case spv::OpAll: {
        const std::vector<Reg>& v = val(in[3]).regs;
        Reg r = v[0];
        for (size_t k = 1; k < v.size(); ++k) r = emit(in.op == spv::OpAny ? Op::Or : Op::And, r, v[k]);
        define(in[2], {r});
        return;
      }
      case spv::OpSelect: componentwise(in, Op::Select, 3); return;
      case spv::OpIsNan: componentwise(in, Op::IsNan, 1); return;
      case spv::OpIsInf: componentwise(in, Op::IsInf, 1); return;

      case spv::OpIEqual: componentwise(in, Op::IEq, 2); return;
      case spv::OpINotEqual: componentwise(in, Op::INe, 2); return;
      case spv::OpSLessThan: componentwise(in, Op::SLt, 2); return;
      case spv::OpSLessThanEqual: componentwise(in, Op::SLe, 2); return;
      case spv::OpSGreaterThan: componentwise(in, Op::SGt, 2); return;
      case spv::OpSGreaterThanEqual: componentwise(in, Op::SGe, 2); return;
      case spv::OpULessThan: componentwise(in, Op::ULt, 2); return;
      case spv::OpULessThanEqual: componentwise(in, Op::ULe, 2); return;
      case spv::OpUGreaterThan: componentwise(in, Op::UGt, 2); return;
      case spv::OpUGreaterThanEqual: componentwise(in, Op::UGe, 2); return;
      case spv::OpFOrdEqual: case spv::OpFUnordEqual: componentwise(in, Op::FEq, 2); return;
      case spv::OpFOrdNotEqual: componentwise(in, Op::FNe, 2); return;
      case spv::OpFUnordNotEqual: componentwise(in, Op::FUnordNe, 2); return;
      case spv::OpFOrdLessThan: case spv::OpFUnordLessThan: componentwise(in, Op::FLt, 2); return;
      case spv::OpFOrdLessThanEqual: case spv::OpFUnordLessThanEqual: componentwise(in, Op::FLe, 2); return;
      case spv::OpFOrdGreaterThan: case spv::OpFUnordGreaterThan: componentwise(in, Op::FGt, 2); return;
      case spv::OpFOrdGreaterThanEqual: case spv::OpFUnordGreaterThanEqual: componentwise(in, Op::FGe, 2); return;

      case spv::OpConvertFToS: componentwise(in, Op::FToS, 1); return;
      case spv::OpConvertFToU: componentwise(in, Op::FToU, 1); return;
      case spv::OpConvertSToF: componentwise(in, Op::SToF, 1); return;
      case spv::OpConvertUToF: componentwise(in, Op::UToF, 1); return;

      case spv::OpDPdx: case spv::OpDPdxCoarse: derivative(in, Op::DPdx); return;
      case spv::OpDPdy: case spv::OpDPdyCoarse: derivative(in, Op::DPdy); return;
      case spv::OpDPdxFine: derivative(in, Op::DPdxFine); return;
      case spv::OpDPdyFine: derivative(in, Op::DPdyFine); return;
      case spv::OpFwidth: case spv::OpFwidthCoarse: derivative(in, Op::Fwidth); return;
      case spv::OpFwidthFine: derivative(in, Op::FwidthFine); return;

      case spv::OpImageSampleImplicitLod: case spv::OpImageSampleExplicitLod: case spv::OpImageSampleDrefImplicitLod:
      case spv::OpImageSampleDrefExplicitLod: case spv::OpImageSampleProjImplicitLod: case spv::OpImageSampleProjExplicitLod:
      case spv::OpImageSampleProjDrefImplicitLod: case spv::OpImageSampleProjDrefExplicitLod: case spv::OpImageFetch:
      case spv::OpImageQuerySizeLod: case spv::OpImageQuerySize:
        texture(in);
        return;
      case spv::OpExtInst:
        if (in[3] != glslSet_) fail("extended instruction from an unknown set");
        extended(in);
        return;
      case spv::OpEmitVertex: x_.code.push_back(Instr{Op::EmitVertex, kNoReg, kNoReg, kNoReg, kNoReg}); return;
      case spv::OpEndPrimitive: x_.code.push_back(Instr{Op::EndPrimitive, kNoReg, kNoReg, kNoReg, kNoReg}); return;
      case spv::OpControlBarrier:
        // barrier() in a tessellation control shader; elsewhere (compute) glint has nothing to sync.
        if (model_ == spv::ExecutionModelTessellationControl) x_.code.push_back(Instr{Op::Barrier, kNoReg, kNoReg, kNoReg, kNoReg});
        return;
      case spv::OpMemoryBarrier: return;
      case spv::OpEmitStreamVertex: case spv::OpEndStreamPrimitive: fail("geometry shader streams");
      case spv::OpFunctionCall: fail("function calls (recursion?) left after inlining");
      case spv::OpDemoteToHelperInvocation: fail("demote");
      default: fail("SPIR-V instruction " + std::to_string(int(in.op)));
    }
  }

  void derivative(const Inst& in, Op op) {
    x_.usesDerivatives = true;
    componentwise(in, op, 1);
  }

  void texture(const Inst& in) {
    x_.usesDerivatives = true;
    TextureOp t;
    const int slot = val(in[3]).slot;
    if (slot < 0) fail("texture from a non-sampler value");
    t.slot = uint32_t(slot);
    const SamplerVar& s = x_.samplers[t.slot];
    t.dim = s.dim;
    t.shadow = s.shadow;
    uint32_t k = 5;
    switch (in.op) {
      case spv::OpImageSampleDrefImplicitLod: case spv::OpImageSampleDrefExplicitLod:
      case spv::OpImageSampleProjDrefImplicitLod: case spv::OpImageSampleProjDrefExplicitLod:
        t.dref = comp(in[5], 0);
        k = 6;
        break;
      default: break;
    }
    t.projective = in.op == spv::OpImageSampleProjImplicitLod || in.op == spv::OpImageSampleProjExplicitLod ||
                   in.op == spv::OpImageSampleProjDrefImplicitLod || in.op == spv::OpImageSampleProjDrefExplicitLod;
    const bool sizeQuery = in.op == spv::OpImageQuerySizeLod || in.op == spv::OpImageQuerySize;
    t.kind = in.op == spv::OpImageFetch ? TextureKind::Fetch : sizeQuery ? TextureKind::Size : TextureKind::Implicit;
    if (!sizeQuery) {
      const std::vector<Reg>& coords = val(in[4]).regs;
      t.coordCount = int(std::min<size_t>(coords.size(), 4));
      for (int i = 0; i < t.coordCount; ++i) t.coords[i] = coords[i];
    } else if (in.op == spv::OpImageQuerySizeLod) {
      t.lod = comp(in[4], 0);
    } else {
      t.lod = constI(0);
    }
    if (!sizeQuery && in.n > k) {
      const uint32_t mask = in[k++];
      if (mask & spv::ImageOperandsBiasMask) {
        t.kind = TextureKind::Bias;
        t.lod = comp(in[k++], 0);
      }
      if (mask & spv::ImageOperandsLodMask) {
        if (t.kind != TextureKind::Fetch) t.kind = TextureKind::Lod;
        t.lod = comp(in[k++], 0);
      }
      if (mask & spv::ImageOperandsGradMask) {
        t.kind = TextureKind::Grad;
        const std::vector<Reg>& dx = val(in[k++]).regs;
        const std::vector<Reg>& dy = val(in[k++]).regs;
        for (size_t i = 0; i < dx.size() && i < 3; ++i) t.ddx[i] = dx[i];
        for (size_t i = 0; i < dy.size() && i < 3; ++i) t.ddy[i] = dy[i];
      }
      if (mask & ~uint32_t(spv::ImageOperandsBiasMask | spv::ImageOperandsLodMask | spv::ImageOperandsGradMask))
        fail("texture offsets and other image operands");
    }
    if (t.kind == TextureKind::Fetch && t.lod == kNoReg) t.lod = constI(0);
    // Outside fragment shaders there are no quads to take derivatives from: implicit-LOD lookups
    // use the base level (GLSL 4.50 section 8.9).
    if (model_ != spv::ExecutionModelFragment && (t.kind == TextureKind::Implicit || t.kind == TextureKind::Bias)) {
      t.kind = TextureKind::Lod;
      if (t.lod == kNoReg) t.lod = constF(0.0f);
    }
    t.resultCount = int(sizeOf(in[1]));
    std::vector<Reg> regs;
    for (int i = 0; i < t.resultCount && i < 4; ++i) regs.push_back(t.result[i] = newReg());
    const uint32_t index = uint32_t(x_.textureOps.size());
    x_.textureOps.push_back(t);
    x_.code.push_back(Instr{Op::Texture, kNoReg, kNoReg, index, kNoReg});
    define(in[2], std::move(regs));
  }

  void extended(const Inst& in) {
    const auto e = GLSLstd450(in[4]);
    auto a = [&](uint32_t k) { return regsOf(in[5 + k]); };
    switch (e) {
      case GLSLstd450Round: componentwiseExt(in, Op::Round, 1); return;
      case GLSLstd450RoundEven: componentwiseExt(in, Op::RoundEven, 1); return;
      case GLSLstd450Trunc: componentwiseExt(in, Op::Trunc, 1); return;
      case GLSLstd450FAbs: componentwiseExt(in, Op::FAbs, 1); return;
      case GLSLstd450SAbs: componentwiseExt(in, Op::SAbs, 1); return;
      case GLSLstd450FSign: componentwiseExt(in, Op::FSign, 1); return;
      case GLSLstd450SSign: componentwiseExt(in, Op::SSign, 1); return;
      case GLSLstd450Floor: componentwiseExt(in, Op::Floor, 1); return;
      case GLSLstd450Ceil: componentwiseExt(in, Op::Ceil, 1); return;
      case GLSLstd450Fract: componentwiseExt(in, Op::Fract, 1); return;
      case GLSLstd450Radians: case GLSLstd450Degrees: {
        const Reg k = constF(e == GLSLstd450Radians ? 0.017453292519943295f : 57.29577951308232f);
        std::vector<Reg> regs;
        for (Reg r : a(0)) regs.push_back(emit(Op::FMul, r, k));
        define(in[2], std::move(regs));
        return;
      }
      case GLSLstd450Sin: componentwiseExt(in, Op::Sin, 1); return;
      case GLSLstd450Cos: componentwiseExt(in, Op::Cos, 1); return;
      case GLSLstd450Tan: componentwiseExt(in, Op::Tan, 1); return;
      case GLSLstd450Asin: componentwiseExt(in, Op::Asin, 1); return;
      case GLSLstd450Acos: componentwiseExt(in, Op::Acos, 1); return;
      case GLSLstd450Atan: componentwiseExt(in, Op::Atan, 1); return;
      case GLSLstd450Sinh: componentwiseExt(in, Op::Sinh, 1); return;
      case GLSLstd450Cosh: componentwiseExt(in, Op::Cosh, 1); return;
      case GLSLstd450Tanh: componentwiseExt(in, Op::Tanh, 1); return;
      case GLSLstd450Asinh: componentwiseExt(in, Op::Asinh, 1); return;
      case GLSLstd450Acosh: componentwiseExt(in, Op::Acosh, 1); return;
      case GLSLstd450Atanh: componentwiseExt(in, Op::Atanh, 1); return;
      case GLSLstd450Atan2: componentwiseExt(in, Op::Atan2, 2); return;
      case GLSLstd450Pow: componentwiseExt(in, Op::Pow, 2); return;
      case GLSLstd450Exp: componentwiseExt(in, Op::Exp, 1); return;
      case GLSLstd450Log: componentwiseExt(in, Op::Log, 1); return;
      case GLSLstd450Exp2: componentwiseExt(in, Op::Exp2, 1); return;
      case GLSLstd450Log2: componentwiseExt(in, Op::Log2, 1); return;
      case GLSLstd450Sqrt: componentwiseExt(in, Op::Sqrt, 1); return;
      case GLSLstd450InverseSqrt: componentwiseExt(in, Op::InverseSqrt, 1); return;
      case GLSLstd450FMin: case GLSLstd450NMin: componentwiseExt(in, Op::FMin, 2); return;
      case GLSLstd450FMax: case GLSLstd450NMax: componentwiseExt(in, Op::FMax, 2); return;
      case GLSLstd450SMin: componentwiseExt(in, Op::SMin, 2); return;
      case GLSLstd450SMax: componentwiseExt(in, Op::SMax, 2); return;
      case GLSLstd450UMin: componentwiseExt(in, Op::UMin, 2); return;
      case GLSLstd450UMax: componentwiseExt(in, Op::UMax, 2); return;
      case GLSLstd450FClamp: case GLSLstd450NClamp: componentwiseExt(in, Op::FClamp, 3); return;
      case GLSLstd450SClamp: componentwiseExt(in, Op::SClamp, 3); return;
      case GLSLstd450UClamp: componentwiseExt(in, Op::UClamp, 3); return;
      case GLSLstd450FMix: componentwiseExt(in, Op::FMix, 3); return;
      case GLSLstd450Step: componentwiseExt(in, Op::Step, 2); return;
      case GLSLstd450SmoothStep: componentwiseExt(in, Op::SmoothStep, 3); return;
      case GLSLstd450Fma: componentwiseExt(in, Op::FFma, 3); return;
      case GLSLstd450Length: define(in[2], {emit(Op::Sqrt, dot(a(0), a(0)))}); return;
      case GLSLstd450Distance: {
        std::vector<Reg> d;
        const std::vector<Reg> p = a(0), q = a(1);
        for (size_t i = 0; i < p.size(); ++i) d.push_back(emit(Op::FSub, p[i], q[i]));
        define(in[2], {emit(Op::Sqrt, dot(d, d))});
        return;
      }
      case GLSLstd450Normalize: {
        const std::vector<Reg> v = a(0);
        std::vector<Reg> regs;
        if (v.size() == 1) {
          const Reg inv = emit(Op::InverseSqrt, dot(v, v));
          regs.push_back(emit(Op::FMul, v[0], inv));
        } else {
          const uint32_t list = uint32_t(x_.lists.size());
          x_.lists.insert(x_.lists.end(), v.begin(), v.end());
          for (size_t i = 0; i < v.size(); ++i) {
            regs.push_back(newReg());
            x_.lists.push_back(regs.back());
          }
          x_.code.push_back(Instr{Op::Normalize, kNoReg, list, Reg(v.size()), kNoReg});
        }
        define(in[2], std::move(regs));
        return;
      }
      case GLSLstd450Cross: {
        const std::vector<Reg> p = a(0), q = a(1);
        auto c = [&](int i, int j) { return emit(Op::FSub, emit(Op::FMul, p[i], q[j]), emit(Op::FMul, p[j], q[i])); };
        define(in[2], {c(1, 2), c(2, 0), c(0, 1)});
        return;
      }
      case GLSLstd450FaceForward: {  // dot(Nref, I) < 0 ? N : -N
        const std::vector<Reg> n = a(0), i = a(1), nref = a(2);
        const Reg neg = emit(Op::FLt, dot(nref, i), constF(0.0f));
        std::vector<Reg> regs;
        for (Reg r : n) regs.push_back(emit(Op::Select, neg, r, emit(Op::FNeg, r)));
        define(in[2], std::move(regs));
        return;
      }
      case GLSLstd450Reflect: {  // I - 2 dot(N, I) N
        const std::vector<Reg> i = a(0), n = a(1);
        const Reg d2 = emit(Op::FMul, dot(n, i), constF(2.0f));
        std::vector<Reg> regs;
        for (size_t k = 0; k < i.size(); ++k) regs.push_back(emit(Op::FSub, i[k], emit(Op::FMul, d2, n[k])));
        define(in[2], std::move(regs));
        return;
      }
      case GLSLstd450Refract: {
        // k = 1 - eta^2 (1 - dot(N,I)^2); k < 0 ? 0 : eta I - (eta dot(N,I) + sqrt(k)) N
        const std::vector<Reg> i = a(0), n = a(1);
        const Reg eta = a(2)[0];
        const Reg d = dot(n, i);
        const Reg one = constF(1.0f);
        const Reg k = emit(Op::FSub, one, emit(Op::FMul, emit(Op::FMul, eta, eta), emit(Op::FSub, one, emit(Op::FMul, d, d))));
        const Reg negative = emit(Op::FLt, k, constF(0.0f));
        const Reg f = emit(Op::FFma, eta, d, emit(Op::Sqrt, emit(Op::FMax, k, constF(0.0f))));
        std::vector<Reg> regs;
        for (size_t c = 0; c < i.size(); ++c)
          regs.push_back(emit(Op::Select, negative, constF(0.0f), emit(Op::FSub, emit(Op::FMul, eta, i[c]), emit(Op::FMul, f, n[c]))));
        define(in[2], std::move(regs));
        return;
      }
      case GLSLstd450Determinant: define(in[2], {determinant(a(0), type(type_of(in[5])).count)}); return;
      case GLSLstd450MatrixInverse: define(in[2], inverse(a(0), type(in[1]).count)); return;
      case GLSLstd450Ldexp: {
        std::vector<Reg> regs;
        const std::vector<Reg> x = a(0), e2 = a(1);
        for (size_t k = 0; k < x.size(); ++k) regs.push_back(emit(Op::FMul, x[k], emit(Op::Exp2, emit(Op::SToF, e2[std::min(k, e2.size() - 1)]))));
        define(in[2], std::move(regs));
        return;
      }
      case GLSLstd450ModfStruct: {
        const std::vector<Reg> x = a(0);
        std::vector<Reg> frac, whole;
        for (Reg r : x) {
          whole.push_back(emit(Op::Trunc, r));
          frac.push_back(emit(Op::FSub, r, whole.back()));
        }
        frac.insert(frac.end(), whole.begin(), whole.end());
        define(in[2], std::move(frac));
        return;
      }
      case GLSLstd450Modf: {
        const std::vector<Reg> x = a(0);
        std::vector<Reg> frac, whole;
        for (Reg r : x) {
          whole.push_back(emit(Op::Trunc, r));
          frac.push_back(emit(Op::FSub, r, whole.back()));
        }
        const uint32_t tmp = 0xfffffff1u;
        define(tmp, whole);
        store(in[6], tmp);
        define(in[2], std::move(frac));
        return;
      }
      default: fail("GLSL.std.450 function " + std::to_string(int(e)));
    }
  }

  Reg det2(Reg a, Reg b, Reg c, Reg d) { return emit(Op::FSub, emit(Op::FMul, a, d), emit(Op::FMul, b, c)); }
  // m is column-major: element (row r, column c) is m[c * n + r].
  Reg determinant(const std::vector<Reg>& m, uint32_t n) {
    auto at = [&](uint32_t r, uint32_t c) { return m[c * n + r]; };
    if (n == 2) return det2(at(0, 0), at(0, 1), at(1, 0), at(1, 1));
    if (n == 3) {
      Reg s = emit(Op::FMul, at(0, 0), det2(at(1, 1), at(1, 2), at(2, 1), at(2, 2)));
      s = emit(Op::FSub, s, emit(Op::FMul, at(0, 1), det2(at(1, 0), at(1, 2), at(2, 0), at(2, 2))));
      return emit(Op::FFma, at(0, 2), det2(at(1, 0), at(1, 1), at(2, 0), at(2, 1)), s);
    }
    // 4x4: Laplace expansion along the first row.
    Reg s = constF(0.0f);
    for (uint32_t c = 0; c < 4; ++c) {
      std::vector<Reg> minor;
      for (uint32_t cc = 0; cc < 4; ++cc)
        if (cc != c)
          for (uint32_t r = 1; r < 4; ++r) minor.push_back(at(r, cc));
      const Reg d = emit(Op::FMul, at(0, c), determinant(minor, 3));
      s = emit(c % 2 ? Op::FSub : Op::FAdd, s, d);
    }
    return s;
  }
  std::vector<Reg> inverse(const std::vector<Reg>& m, uint32_t n) {
    if (n == 4) {
      const uint32_t list = uint32_t(x_.lists.size());
      x_.lists.insert(x_.lists.end(), m.begin(), m.end());
      std::vector<Reg> out(16);
      for (Reg& r : out) {
        r = newReg();
        x_.lists.push_back(r);
      }
      x_.code.push_back(Instr{Op::Inverse4, kNoReg, list, kNoReg, kNoReg});
      return out;
    }
    auto at = [&](uint32_t r, uint32_t c) { return m[c * n + r]; };
    const Reg invDet = emit(Op::FDiv, constF(1.0f), determinant(m, n));
    std::vector<Reg> out(n * n);
    if (n == 2) {
      out[0] = emit(Op::FMul, at(1, 1), invDet);
      out[1] = emit(Op::FMul, emit(Op::FNeg, at(1, 0)), invDet);
      out[2] = emit(Op::FMul, emit(Op::FNeg, at(0, 1)), invDet);
      out[3] = emit(Op::FMul, at(0, 0), invDet);
      return out;
    }
    // 3x3: inverse(r, c) = cofactor(c, r) / det.
    for (uint32_t r = 0; r < 3; ++r)
      for (uint32_t c = 0; c < 3; ++c) {
        const uint32_t r0 = (c + 1) % 3, r1 = (c + 2) % 3, c0 = (r + 1) % 3, c1 = (r + 2) % 3;
        out[c * 3 + r] = emit(Op::FMul, det2(at(r0, c0), at(r0, c1), at(r1, c0), at(r1, c1)), invDet);
      }
    return out;
  }

  const std::vector<uint32_t>& words_;
  Executable& x_;
  std::vector<Inst> insts_;
  Reg nextReg_ = 0;
  uint32_t glslSet_ = 0, entryPoint_ = 0;
  spv::ExecutionModel model_ = spv::ExecutionModelVertex;
  std::unordered_map<uint32_t, Type> types_;
  std::unordered_map<uint32_t, uint32_t> scalarConstants_;
  std::unordered_map<uint32_t, uint32_t> constantRegs_;
  std::unordered_map<uint32_t, Val> vals_;
  std::unordered_map<uint32_t, uint32_t> valueTypes_;
  std::unordered_map<uint32_t, Ptr> ptrs_;
  std::unordered_map<uint32_t, Var> vars_;
  std::unordered_map<uint32_t, std::string> names_;
  std::map<std::pair<uint32_t, uint32_t>, std::string> memberNames_;
  std::unordered_map<uint32_t, Decorations> decorations_;
  std::map<std::pair<uint32_t, uint32_t>, Decorations> memberDecorations_;
};

// ---- fusing products into their one reader ---------------------------------------------------
// An FMul whose result is read once, by an FAdd, FSub or Fract later in the same basic block
// with neither factor rewritten in between, becomes part of that reader (FFma, FMulSub, FSubMul,
// FractMul; the addend of an FFma: a two-component Dot): one instruction, one register round
// trip and one dispatch fewer. The fused op
// computes the product first and rounds it, so results are bit-identical to the pair's.

// Registers read by anything but an ordinary operand, or written by more than one place: never
// fused. Ordinary operand reads are counted in `reads`, definitions in `writes`. With
// `listOperands`, Dot's and Normalize's list entries count as ordinary reads (and Normalize's
// results as writes) instead of being pinned: reuseRegisters renames them.
void countRegisterUse(const Executable& x, std::vector<uint32_t>& reads, std::vector<uint32_t>& writes, std::vector<uint8_t>& pinned,
                      bool listOperands = false) {
  const size_t n = x.registerCount;
  reads.assign(n, 0);
  writes.assign(n, 0);
  pinned.assign(n, 0);
  auto pin = [&](Reg r) {
    if (r < n) pinned[r] = 1;
  };
  auto pinRange = [&](Reg begin, size_t count) {
    for (size_t i = 0; i < count; ++i) pin(Reg(begin + i));
  };
  auto read = [&](Reg r) {
    if (r < n) ++reads[r];
  };
  for (const Instr& in : x.code) {
    switch (in.op) {
      case Op::Gather:
        read(in.a);
        pinRange(in.b, in.c);
        ++writes[in.dst];
        break;
      case Op::Scatter:
        read(in.a);
        pin(in.dst);
        pinRange(in.b, in.c);
        break;
      case Op::Texture: {
        const TextureOp& t = x.textureOps[in.b];
        for (Reg r : t.coords) pin(r);
        for (Reg r : t.ddx) pin(r);
        for (Reg r : t.ddy) pin(r);
        pin(t.dref);
        pin(t.lod);
        for (Reg r : t.result) pin(r);
        break;
      }
      case Op::Inverse4: for (int e = 0; e < 32; ++e) pin(x.lists[in.a + e]); break;
      case Op::Dot:
        for (uint32_t e = 0; e < 2 * in.b; ++e) listOperands ? read(x.lists[in.a + e]) : pin(x.lists[in.a + e]);
        ++writes[in.dst];
        break;
      case Op::Normalize:
        for (uint32_t e = 0; e < 2 * in.b; ++e) {
          const Reg r = x.lists[in.a + e];
          if (!listOperands) pin(r);
          else if (e < in.b) read(r);
          else if (r < n) ++writes[r];
        }
        break;
      case Op::EmitVertex: case Op::EndPrimitive: case Op::Barrier: break;
      default:
        read(in.a);
        read(in.b);
        read(in.c);
        if (in.dst < n) ++writes[in.dst];
        break;
    }
  }
  for (const EdgeCopy& c : x.edgeCopies) pin(c.src), pin(c.dst);
  for (const EdgeCopy& c : x.initCopies) pin(c.src), pin(c.dst);
  for (const Block& b : x.blocks) pin(b.condition);
  for (auto [begin, end] : x.clearRanges) pinRange(begin, end - begin);
  for (const auto* list : {&x.inputs, &x.outputs})
    for (const InterfaceVar& v : *list)
      pinRange(v.base, v.vertices > 0 ? size_t(v.vertices) * std::max<size_t>(v.stride, v.kinds.size()) : v.kinds.size());
}

void fuseProducts(Executable& x) {
  for (const Instr& in : x.code)
    if (in.op == Op::EmitVertex || in.op == Op::Barrier) return;  // they read the whole file
  std::vector<uint32_t> reads, writes;
  std::vector<uint8_t> pinned;
  countRegisterUse(x, reads, writes, pinned);
  std::vector<uint8_t> dead(x.code.size(), 0);
  // How far a product may travel to its reader (a bound on the scan, not on correctness).
  constexpr uint32_t kReach = 24;
  for (const Block& b : x.blocks) {
    for (uint32_t i = b.begin; i < b.end; ++i) {
      const Instr mul = x.code[i];
      if (mul.op != Op::FMul || mul.dst >= reads.size() || reads[mul.dst] != 1 || writes[mul.dst] != 1 || pinned[mul.dst]) continue;
      for (uint32_t j = i + 1; j < b.end && j <= i + kReach; ++j) {
        Instr& use = x.code[j];
        const bool readsProduct = use.a == mul.dst || use.b == mul.dst || use.c == mul.dst;
        if (readsProduct) {
          const Reg other = use.a == mul.dst ? use.b : use.a;
          if (use.op == Op::FAdd) use = Instr{Op::FFma, use.dst, mul.a, mul.b, other};
          else if (use.op == Op::FSub && use.a == mul.dst) use = Instr{Op::FMulSub, use.dst, mul.a, mul.b, use.b};
          else if (use.op == Op::FSub) use = Instr{Op::FSubMul, use.dst, mul.a, mul.b, use.a};
          else if (use.op == Op::Fract) use = Instr{Op::FractMul, use.dst, mul.a, mul.b, kNoReg};
          else if (use.op == Op::FFma && use.c == mul.dst && use.a != mul.dst && use.b != mul.dst) {
            // a b + (x y) is a two-component Dot of (x, a) and (y, b): Dot adds the second
            // product to the first, each rounded, exactly as this pair does.
            const Reg list = Reg(x.lists.size());
            for (Reg r : {mul.a, use.a, mul.b, use.b}) {
              x.lists.push_back(r);
              if (r < pinned.size()) pinned[r] = 1;
            }
            use = Instr{Op::Dot, use.dst, list, 2, kNoReg};
          } else break;
          dead[i] = 1;
          break;
        }
        // The factors must still hold their values at the reader: stop at any write to them,
        // and at instructions that write registers other than dst.
        const Op op = use.op;
        if (op == Op::Scatter || op == Op::Texture || op == Op::Inverse4 || op == Op::Normalize) break;
        if (use.dst == mul.a || use.dst == mul.b) break;
      }
    }
  }
  // Drop the fused products; newIndex[i] is where old instruction i (or the next kept one) went.
  std::vector<Instr> code;
  std::vector<uint32_t> newIndex(x.code.size() + 1);
  code.reserve(x.code.size());
  for (size_t i = 0; i < x.code.size(); ++i) {
    newIndex[i] = uint32_t(code.size());
    if (!dead[i]) code.push_back(x.code[i]);
  }
  newIndex[x.code.size()] = uint32_t(code.size());
  for (Block& b : x.blocks) {
    b.begin = newIndex[b.begin];
    b.end = newIndex[b.end];
  }
  x.code = std::move(code);
}

// ---- reusing the registers of temporaries ------------------------------------------------------
// Every SPIR-V value has its own register, so a span's register file (registers x 16 blocks x
// 32 bytes) outgrows the L1 cache once loops are unrolled. A temporary - written once, read only
// later in the same basic block, not pinned - lives within one run of its block, so temporaries
// share a pool of slots, reused from block to block and freed after their last read (the
// smallest free slot first, so the touched part of the file stays small). A slot freed by an
// instruction's operands is not handed to that instruction's own results, so no instruction
// ever reads a register it writes that it did not before.

// Calls read(reg&) for each register an instruction reads as a value and write(reg&) for each it
// defines, except the operands countRegisterUse pins (regions, texture and Inverse4 operands).
template <class Read, class Write>
void visitOperands(Instr& in, std::vector<Reg>& lists, bool& listsDone, Read read, Write write) {
  switch (in.op) {
    case Op::Gather: read(in.a); write(in.dst); break;
    case Op::Scatter: read(in.a); break;
    case Op::Texture: case Op::Inverse4: case Op::EmitVertex: case Op::EndPrimitive: case Op::Barrier: break;
    case Op::Dot:
      if (!listsDone)
        for (uint32_t e = 0; e < 2 * in.b; ++e) read(lists[in.a + e]);
      write(in.dst);
      break;
    case Op::Normalize:
      if (!listsDone) {
        for (uint32_t e = 0; e < in.b; ++e) read(lists[in.a + e]);
        for (uint32_t e = 0; e < in.b; ++e) write(lists[in.a + in.b + e]);
      }
      break;
    default:
      read(in.a);
      read(in.b);
      read(in.c);
      write(in.dst);
      break;
  }
}

void reuseRegisters(Executable& x) {
  for (const Instr& in : x.code)
    if (in.op == Op::EmitVertex || in.op == Op::Barrier) return;  // they read the whole file
  const size_t n = x.registerCount;
  std::vector<uint32_t> reads, writes;
  std::vector<uint8_t> pinned;
  countRegisterUse(x, reads, writes, pinned, true);
  // Where each register is defined and last read (instruction indices), and whether every read
  // follows the definition in the same block.
  constexpr uint32_t kNowhere = 0xffffffffu;
  std::vector<uint32_t> blockOf(x.code.size(), kNowhere), defAt(n, kNowhere), lastRead(n, kNowhere);
  std::vector<uint8_t> local(n, 1);
  for (size_t b = 0; b < x.blocks.size(); ++b)
    for (uint32_t pc = x.blocks[b].begin; pc < x.blocks[b].end; ++pc) blockOf[pc] = uint32_t(b);
  for (uint32_t pc = 0; pc < x.code.size(); ++pc) {
    Instr in = x.code[pc];
    bool listsDone = false;
    visitOperands(
        in, x.lists, listsDone,
        [&](Reg& r) {
          if (r >= n) return;
          if (defAt[r] == kNowhere || blockOf[defAt[r]] != blockOf[pc] || defAt[r] >= pc) local[r] = 0;
          lastRead[r] = pc;
        },
        [&](Reg& r) {
          if (r < n) defAt[r] = pc;
        });
  }
  auto temporary = [&](Reg r) {
    return r < n && !pinned[r] && writes[r] == 1 && local[r] && defAt[r] != kNowhere && blockOf[defAt[r]] != kNowhere;
  };
  // Slots are temporaries' own registers; all of them are free at the start of every block.
  std::vector<Reg> rename(n);
  for (size_t r = 0; r < n; ++r) rename[r] = Reg(r);
  std::vector<Reg> slots;
  for (const Block& b : x.blocks) {
    std::set<Reg> free(slots.begin(), slots.end());
    for (uint32_t pc = b.begin; pc < b.end; ++pc) {
      Instr in = x.code[pc];
      bool listsDone = false;
      std::vector<Reg> released;
      visitOperands(
          in, x.lists, listsDone,
          [&](Reg& r) {
            if (temporary(r) && lastRead[r] == pc) released.push_back(rename[r]);
          },
          [&](Reg& r) {
            if (!temporary(r) || defAt[r] != pc) return;
            if (free.empty()) {
              slots.push_back(r);
            } else {
              rename[r] = *free.begin();
              free.erase(free.begin());
            }
            if (lastRead[r] == kNowhere) released.push_back(rename[r]);
          });
      free.insert(released.begin(), released.end());
    }
  }
  // Every register field is renamed once (a list shared by two instructions only once).
  std::vector<uint8_t> listRenamed(x.lists.size(), 0);
  for (Instr& in : x.code) {
    const bool isList = in.op == Op::Dot || in.op == Op::Normalize;
    bool listsDone = isList && listRenamed[in.a];
    auto apply = [&](Reg& r) {
      if (r < n) r = rename[r];
    };
    visitOperands(in, x.lists, listsDone, apply, apply);
    if (isList) listRenamed[in.a] = 1;
  }
}

}  // namespace

std::string translateSpirv(const std::vector<uint32_t>& spirv, Executable& out) {
  try {
    Translator(spirv, out).run();
  } catch (const Unsupported& u) {
    return u.what;
  } catch (const std::out_of_range&) {
    return "malformed SPIR-V (an id or index out of range)";
  }
  return {};
}

}  // namespace glint::glsl
