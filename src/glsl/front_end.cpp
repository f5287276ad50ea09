// glslang + SPIRV-Tools: GLSL source pair -> optimized SPIR-V per stage (see front_end.h).
#include "glsl/front_end.h"

#include "glint/glsl.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <mutex>
#include <unordered_map>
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
// ftransform() (GLSL 1.20 section 8.5) has no SPIR-V form in glslang (GlslangToSpv crashes on
// it): it is the fixed-function transform, gl_ModelViewProjectionMatrix * gl_Vertex. Replaced
// token-wise outside comments; line numbers are unchanged.
std::string rewriteFtransform(std::string_view source) {
  std::string out;
  out.reserve(source.size());
  const std::string_view name = "ftransform";
  size_t i = 0;
  while (i < source.size()) {
    if (source.compare(i, 2, "//") == 0) {
      const size_t end = std::min(source.find('\n', i), source.size());
      out.append(source.substr(i, end - i));
      i = end;
      continue;
    }
    if (source.compare(i, 2, "/*") == 0) {
      const size_t end = std::min(source.find("*/", i + 2), source.size() - 2) + 2;
      out.append(source.substr(i, end - i));
      i = end;
      continue;
    }
    const bool identStart = i == 0 || !(std::isalnum(static_cast<unsigned char>(source[i - 1])) || source[i - 1] == '_');
    if (identStart && source.compare(i, name.size(), name) == 0) {
      size_t j = i + name.size();
      while (j < source.size() && (source[j] == ' ' || source[j] == '\t')) ++j;
      if (j < source.size() && source[j] == '(') {
        size_t k = j + 1;
        while (k < source.size() && (source[k] == ' ' || source[k] == '\t')) ++k;
        if (k < source.size() && source[k] == ')') {
          out += "(gl_ModelViewProjectionMatrix * gl_Vertex)";
          i = k + 1;
          continue;
        }
      }
    }
    out += source[i++];
  }
  return out;
}

bool parseStage(glslang::TShader& shader, std::string_view original, const char* stageName, std::string& log) {
  const std::string source = rewriteFtransform(original);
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

// Sets the Unroll hint on every loop that does not ask for DontUnroll (SPIR-V 1.0 section
// 3.23, Loop Control); returns whether there was one to hint. SPIRV-Tools' full unroller, in its
// performance passes, unrolls only hinted loops, and only those with a constant trip count.
bool hintLoopUnroll(std::vector<uint32_t>& spirv) {
  constexpr uint32_t kOpLoopMerge = 246, kUnroll = 0x1, kDontUnroll = 0x2;
  bool any = false;
  for (size_t i = 5; i < spirv.size();) {
    const uint32_t words = spirv[i] >> 16;
    if (words == 0) break;
    if ((spirv[i] & 0xffffu) == kOpLoopMerge && words >= 4 && i + 3 < spirv.size() && !(spirv[i + 3] & kDontUnroll)) {
      spirv[i + 3] |= kUnroll;
      any = true;
    }
    i += words;
  }
  return any;
}

// Whether unrolling the loops of `rolled` (the optimized program without hints) stays cheap to
// try: the unroller copies a loop body once per trip before glint can judge the size, so a long
// or deeply nested loop would cost seconds of compile time only to be thrown away. A loop's trip
// count is bounded here by the largest integer constant any integer comparison reads (a loop
// without one has no constant trip count and is not unrolled), nested loops by that bound to
// the power of the number of loops.
bool unrollIsCheap(const std::vector<uint32_t>& rolled) {
  constexpr uint32_t kOpConstant = 43, kOpLoopMerge = 246, kOpIEqual = 170, kOpSLessThanEqual = 179;
  constexpr double kMaxCopies = 1024.0;
  std::unordered_map<uint32_t, int64_t> constants;
  int loops = 0;
  int64_t bound = 1;
  for (size_t i = 5; i < rolled.size();) {
    const uint32_t words = rolled[i] >> 16, op = rolled[i] & 0xffffu;
    if (words == 0 || i + words > rolled.size()) return false;
    if (op == kOpConstant && words == 4) constants[rolled[i + 2]] = int32_t(rolled[i + 3]);
    if (op == kOpLoopMerge) ++loops;
    if (op >= kOpIEqual && op <= kOpSLessThanEqual && words == 5)
      for (int k = 3; k < 5; ++k) {
        auto it = constants.find(rolled[i + k]);
        if (it != constants.end()) bound = std::max(bound, it->second < 0 ? -it->second : it->second);
      }
    i += words;
  }
  return std::pow(double(bound), double(loops)) <= kMaxCopies;
}

bool runOptimizer(const std::vector<uint32_t>& spirv, std::vector<uint32_t>& out, std::string& log) {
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
  if (!optimizer.Run(spirv.data(), spirv.size(), &out, options)) {
    log += messages.empty() ? std::string("optimizer: failed\n") : messages;
    return false;
  }
  return true;
}

bool optimize(std::vector<uint32_t>& spirv, std::string& log) {
  // Desktop GLSL without a SPIR-V target leaves the header's version word at 0; the tree uses
  // nothing beyond SPIR-V 1.0.
  spirv[1] = 0x00010000u;
  std::vector<uint32_t> out;
  if (!runOptimizer(spirv, out, log)) return false;
  // Loops with a constant trip count are unrolled in full when the program stays small: the
  // interpreter then pays no scheduler, phi copies or indexed reads per iteration, and the
  // fusions work across the former iterations. A long loop would only grow the program (and
  // its register file), so past kMaxGrowth times the rolled size the rolled program is kept.
  constexpr size_t kMaxGrowth = 6, kMaxWords = 1u << 16;
  std::vector<uint32_t> hinted = spirv, unrolled;
  std::string ignored;
  if (unrollIsCheap(out) && hintLoopUnroll(hinted) && runOptimizer(hinted, unrolled, ignored) && unrolled.size() <= kMaxGrowth * out.size() &&
      unrolled.size() <= kMaxWords)
    out = std::move(unrolled);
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

StageCheck checkStage(Stage stage, std::string_view source) {
  initializeGlslang();
  std::lock_guard lock(glslangMutex());
  static constexpr EShLanguage kLanguages[kStageCount] = {EShLangVertex, EShLangFragment, EShLangTessControl,
                                                         EShLangTessEvaluation, EShLangGeometry};
  glslang::TShader shader(kLanguages[int(stage)]);
  StageCheck result;
  const std::string rewritten = rewriteFtransform(source);
  const char* text = rewritten.data();
  const int length = int(rewritten.size());
  shader.setStringsWithLengths(&text, &length, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, shader.getStage(), glslang::EShClientNone, 0);
  result.ok = shader.parse(GetDefaultResources(), 110, ENoProfile, false, false, EShMsgDefault);
  result.log = shader.getInfoLog();
  return result;
}

StagesResult compileStagesToSpirv(const std::string_view (&sources)[kStageCount],
                                  const std::vector<uint32_t> (&spirvIn)[kStageCount]) {
  const std::vector<std::string_view> none[kStageCount];
  return compileStagesToSpirv(sources, none, spirvIn);
}

StagesResult compileStagesToSpirv(const std::string_view (&sources)[kStageCount],
                                  const std::vector<std::string_view> (&moreSources)[kStageCount],
                                  const std::vector<uint32_t> (&spirvIn)[kStageCount]) {
  static constexpr EShLanguage kLanguages[kStageCount] = {EShLangVertex, EShLangFragment, EShLangTessControl,
                                                         EShLangTessEvaluation, EShLangGeometry};
  static constexpr const char* kNames[kStageCount] = {"vertex", "fragment", "tessellation control",
                                                      "tessellation evaluation", "geometry"};
  initializeGlslang();
  std::lock_guard lock(glslangMutex());
  StagesResult result;
  std::unique_ptr<glslang::TShader> shaders[kStageCount];
  std::vector<std::unique_ptr<glslang::TShader>> moreShaders;
  bool ok = true, anyGlsl = false;
  for (int s = 0; s < kStageCount; ++s) {
    if (!spirvIn[s].empty() || sources[s].empty()) continue;
    shaders[s] = std::make_unique<glslang::TShader>(kLanguages[s]);
    ok &= parseStage(*shaders[s], sources[s], kNames[s], result.log);
    anyGlsl = true;
    for (std::string_view more : moreSources[s]) {
      moreShaders.push_back(std::make_unique<glslang::TShader>(kLanguages[s]));
      ok &= parseStage(*moreShaders.back(), more, kNames[s], result.log);
    }
  }
  if (!ok) return result;
  glslang::TProgram program;
  if (anyGlsl) {
    // glslang merges the compilation units of one stage (TProgram::linkStage), resolving calls
    // across them by signature; getIntermediate(stage) is then the merged tree.
    for (auto& shader : shaders)
      if (shader) program.addShader(shader.get());
    for (auto& shader : moreShaders) program.addShader(shader.get());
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
