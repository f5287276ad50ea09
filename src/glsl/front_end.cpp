// glslang + SPIRV-Tools: GLSL source pair -> optimized SPIR-V per stage (see front_end.h).
#include "glsl/front_end.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <memory>
#include <mutex>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

namespace glint::glsl {
namespace {

// glslang's process-wide tables are built once and never torn down (FinalizeProcess would race
// with other compiling threads).
void initializeGlslang() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

std::mutex& glslangMutex() {
  static std::mutex m;
  return m;
}

// Plain GLSL parsing (no SPIR-V client) keeps the desktop rules of the shader's own #version,
// including the compatibility profile's built-ins; GlslangToSpv still walks the validated tree.
bool parseStage(glslang::TShader& shader, std::string_view source, const char* stageName, std::string& log) {
  const char* text = source.data();
  const int length = int(source.size());
  shader.setStringsWithLengths(&text, &length, 1);
  const EShLanguage stage = shader.getStage();
  shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientNone, 0);
  const bool ok = shader.parse(GetDefaultResources(), 110, ENoProfile, false, false, EShMsgDefault);
  const std::string info = shader.getInfoLog();
  if (!info.empty()) log += std::string(stageName) + " shader:\n" + info;
  return ok;
}

bool optimize(std::vector<uint32_t>& spirv, std::string& log) {
  // Desktop GLSL without a SPIR-V target leaves the header's version word at 0; the tree uses
  // nothing beyond SPIR-V 1.0.
  spirv[1] = 0x00010000u;
  spvtools::Optimizer optimizer(SPV_ENV_UNIVERSAL_1_0);
  std::string messages;
  optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* m) {
    if (level <= SPV_MSG_ERROR) messages += std::string("optimizer: ") + m + "\n";
  });
  optimizer.RegisterLegalizationPasses();
  optimizer.RegisterPerformancePasses();
  // Loose (non-block) uniforms are valid GL SPIR-V but not Vulkan's; glint's translator checks
  // what it needs itself.
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);
  std::vector<uint32_t> out;
  if (!optimizer.Run(spirv.data(), spirv.size(), &out, options)) {
    log += messages.empty() ? std::string("optimizer: failed\n") : messages;
    return false;
  }
  spirv = std::move(out);
  return true;
}

}  // namespace

FrontEndResult compileToSpirv(std::string_view vertexSource, std::string_view fragmentSource) {
  initializeGlslang();
  std::lock_guard lock(glslangMutex());
  FrontEndResult result;
  auto vs = std::make_unique<glslang::TShader>(EShLangVertex);
  auto fs = std::make_unique<glslang::TShader>(EShLangFragment);
  const bool vsOk = parseStage(*vs, vertexSource, "vertex", result.log);
  const bool fsOk = parseStage(*fs, fragmentSource, "fragment", result.log);
  if (!vsOk || !fsOk) return result;
  glslang::TProgram program;
  program.addShader(vs.get());
  program.addShader(fs.get());
  if (!program.link(EShMsgDefault)) {
    result.log += std::string("link:\n") + program.getInfoLog();
    return result;
  }
  glslang::SpvOptions options;
  options.disableOptimizer = true;
  options.validate = false;
  for (auto [stage, out] : {std::pair{EShLangVertex, &result.vertexSpirv}, std::pair{EShLangFragment, &result.fragmentSpirv}}) {
    spv::SpvBuildLogger logger;
    glslang::GlslangToSpv(*program.getIntermediate(stage), *out, &logger, &options);
    const std::string messages = logger.getAllMessages();
    if (out->size() < 5) {
      result.log += "SPIR-V generation failed:\n" + messages;
      return result;
    }
    if (!optimize(*out, result.log)) return result;
  }
  result.ok = true;
  return result;
}

StagesResult compileStagesToSpirv(const std::string_view (&sources)[kStageCount],
                                  const std::vector<uint32_t> (&spirvIn)[kStageCount]) {
  static constexpr EShLanguage kLanguages[kStageCount] = {EShLangVertex, EShLangFragment, EShLangTessControl,
                                                         EShLangTessEvaluation, EShLangGeometry};
  static constexpr const char* kNames[kStageCount] = {"vertex", "fragment", "tessellation control",
                                                      "tessellation evaluation", "geometry"};
  initializeGlslang();
  std::lock_guard lock(glslangMutex());
  StagesResult result;
  std::unique_ptr<glslang::TShader> shaders[kStageCount];
  bool ok = true, anyGlsl = false;
  for (int s = 0; s < kStageCount; ++s) {
    if (!spirvIn[s].empty() || sources[s].empty()) continue;
    shaders[s] = std::make_unique<glslang::TShader>(kLanguages[s]);
    ok &= parseStage(*shaders[s], sources[s], kNames[s], result.log);
    anyGlsl = true;
  }
  if (!ok) return result;
  glslang::TProgram program;
  if (anyGlsl) {
    for (auto& shader : shaders)
      if (shader) program.addShader(shader.get());
    if (!program.link(EShMsgDefault)) {
      result.log += std::string("link:\n") + program.getInfoLog();
      return result;
    }
  }
  glslang::SpvOptions options;
  options.disableOptimizer = true;
  options.validate = false;
  for (int s = 0; s < kStageCount; ++s) {
    std::vector<uint32_t>& out = result.spirv[s];
    if (!spirvIn[s].empty()) {
      out = spirvIn[s];
      if (out.size() < 5) {
        result.log += std::string(kNames[s]) + " shader: SPIR-V module too short\n";
        return result;
      }
    } else if (shaders[s]) {
      spv::SpvBuildLogger logger;
      glslang::GlslangToSpv(*program.getIntermediate(kLanguages[s]), out, &logger, &options);
      if (out.size() < 5) {
        result.log += "SPIR-V generation failed:\n" + logger.getAllMessages();
        return result;
      }
    } else {
      continue;
    }
    if (!optimize(out, result.log)) return result;
  }
  result.ok = true;
  return result;
}

std::string disassemble(const std::vector<uint32_t>& spirv) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_0);
  std::string text;
  tools.Disassemble(spirv, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT);
  return text;
}

}  // namespace glint::glsl
