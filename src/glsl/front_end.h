// The GLSL front end: glslang parses and validates desktop GLSL 1.10-4.50 (compatibility rules,
// so gl_FragColor, texture2D and friends work), links the stage pair, and emits SPIR-V, which
// SPIRV-Tools' legalization and performance passes then simplify (inlining, scalar replacement,
// SSA, constant folding, dead code). Called by program.cpp; translate.cpp consumes the result.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glint::glsl {

struct FrontEndResult {
  bool ok = false;
  std::string log;
  std::vector<uint32_t> vertexSpirv, fragmentSpirv;
};

FrontEndResult compileToSpirv(std::string_view vertexSource, std::string_view fragmentSource);

// Any set of stages, indexed like glsl::Stage (vertex, fragment, tessellation control,
// tessellation evaluation, geometry). A stage with GLSL source is parsed and linked with the other
// GLSL stages; a stage given as SPIR-V (non-empty spirvIn) is only optimized; a stage with
// neither is absent.
inline constexpr int kStageCount = 5;
struct StagesResult {
  bool ok = false;
  std::string log;
  std::vector<uint32_t> spirv[kStageCount];
};
StagesResult compileStagesToSpirv(const std::string_view (&sources)[kStageCount],
                                  const std::vector<uint32_t> (&spirvIn)[kStageCount]);
// The same with further GLSL compilation units per stage (glslang links them into the stage).
StagesResult compileStagesToSpirv(const std::string_view (&sources)[kStageCount],
                                  const std::vector<std::string_view> (&moreSources)[kStageCount],
                                  const std::vector<uint32_t> (&spirvIn)[kStageCount]);

// SPIR-V as text, for diagnostics.
std::string disassemble(const std::vector<uint32_t>& spirv);

}  // namespace glint::glsl
