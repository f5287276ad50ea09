// The fixed-function fragment kernel: GL 1.5 sections 3.8.13 (texture environments and COMBINE),
// 3.9 (colour sum) and 3.10 (fog) on blocks of 8 fragments.
// Consumes the varyings the vertex kernel of the same shape writes (FfVaryingLayout) and
// FfFragmentUniforms (textures, samplers, environment colours, fog); produces color[0].
// Built by FixedFunctionCache (ff_cache.cpp) once per shape; run by the pipeline via FfFragmentShader.
#include <algorithm>
#include <cmath>

#include "gl/ff_program.h"
#include "texture/sample_blocks.h"

namespace glint::gl {

namespace {

using simd::Float;

Vec3v splat(const Vec3& v) { return {Float(v.x), Float(v.y), Float(v.z)}; }
Vec4v splat(const Vec4& v) { return {Float(v.x), Float(v.y), Float(v.z), Float(v.w)}; }

Vec4v load(const Float* varyings, int first) { return {varyings[first], varyings[first + 1], varyings[first + 2], varyings[first + 3]}; }

// Component by component: the generic indexed Vec4v loops make GCC spill lanes through the stack.
Float clamp01(Float c) { return simd::min(simd::max(c, Float(0.0f)), Float(1.0f)); }
Vec4v clamp01(const Vec4v& c) { return {clamp01(c.x), clamp01(c.y), clamp01(c.z), clamp01(c.w)}; }

bool hasColor(FfBaseFormat f) { return f != FfBaseFormat::Alpha; }
bool hasAlpha(FfBaseFormat f) {
  return f == FfBaseFormat::Alpha || f == FfBaseFormat::LuminanceAlpha || f == FfBaseFormat::Intensity || f == FfBaseFormat::Rgba;
}

Vec4v combineSource(FfCombineSource source, const FfCombineInputs& in) {
  switch (source) {
    case FfCombineSource::Texture: return *in.texture;
    case FfCombineSource::Constant: return splat(in.constant);
    case FfCombineSource::PrimaryColor: return *in.primary;
    case FfCombineSource::Previous: return *in.previous;
    case FfCombineSource::Zero: return Vec4v(Float(0.0f));
    case FfCombineSource::One: return Vec4v(Float(1.0f));
    default: break;
  }
  int unit = int(source) - int(FfCombineSource::Texture0);
  return in.texels[unit];
}

Vec3v rgbOperand(FfCombineOperand op, const Vec4v& v) {
  switch (op) {
    case FfCombineOperand::SrcColor: return v.xyz();
    case FfCombineOperand::OneMinusSrcColor: return Vec3v(Float(1.0f)) - v.xyz();
    case FfCombineOperand::SrcAlpha: return Vec3v(v.w);
    case FfCombineOperand::OneMinusSrcAlpha: return Vec3v(Float(1.0f) - v.w);
  }
  return v.xyz();
}

// Alpha operands are SRC_ALPHA or ONE_MINUS_SRC_ALPHA (Table 3.27); GL rejects the colour ones.
Float alphaOperand(FfCombineOperand op, const Vec4v& v) {
  return op == FfCombineOperand::OneMinusSrcAlpha || op == FfCombineOperand::OneMinusSrcColor ? Float(1.0f) - v.w : v.w;
}

int argumentCount(FfCombineFunc f) {
  switch (f) {
    case FfCombineFunc::Replace: return 1;
    case FfCombineFunc::Interpolate: return 3;
    default: return 2;
  }
}

// Table 3.26, for one channel type (Vec3v for RGB, Float for alpha).
template <class T>
T combineFunction(FfCombineFunc f, const T* a) {
  switch (f) {
    case FfCombineFunc::Replace: return a[0];
    case FfCombineFunc::Modulate: return a[0] * a[1];
    case FfCombineFunc::Add: return a[0] + a[1];
    case FfCombineFunc::AddSigned: return a[0] + a[1] - T(Float(0.5f));
    case FfCombineFunc::Interpolate: return a[0] * a[2] + a[1] * (T(Float(1.0f)) - a[2]);
    case FfCombineFunc::Subtract: return a[0] - a[1];
    case FfCombineFunc::Dot3Rgb:
    case FfCombineFunc::Dot3Rgba: break;  // handled by the caller (RGB only)
  }
  return a[0];
}

}  // namespace

namespace {

// Tables 3.24 and 3.25 for one mode, decided at compile time (ffTexEnv dispatches to these).
template <FfTexEnvMode kMode>
Vec4v texEnvOf(FfBaseFormat format, const Vec4v& cf, const Vec4v& cs, const Vec4& cc) {
  const bool color = hasColor(format), alpha = hasAlpha(format);
  const bool intensity = format == FfBaseFormat::Intensity;
  const Vec3v one(Float(1.0f));
  Vec3v c = cf.xyz();
  Float a = cf.w;
  if constexpr (kMode == FfTexEnvMode::Replace) {
    if (color) c = cs.xyz();
    if (alpha) a = cs.w;
  } else if constexpr (kMode == FfTexEnvMode::Modulate) {
    if (color) c = cf.xyz() * cs.xyz();
    if (alpha) a = cf.w * cs.w;
  } else if constexpr (kMode == FfTexEnvMode::Decal) {
    // Defined for RGB and RGBA only (Table 3.24); other formats leave the fragment unchanged.
    if (format == FfBaseFormat::Rgb) c = cs.xyz();
    if (format == FfBaseFormat::Rgba) c = cf.xyz() * (Float(1.0f) - cs.w) + cs.xyz() * cs.w;
  } else if constexpr (kMode == FfTexEnvMode::Blend) {
    if (color) c = cf.xyz() * (one - cs.xyz()) + splat(cc.xyz()) * cs.xyz();
    if (alpha) a = intensity ? cf.w * (Float(1.0f) - cs.w) + Float(cc.w) * cs.w : cf.w * cs.w;
  } else if constexpr (kMode == FfTexEnvMode::Add) {
    if (color) c = cf.xyz() + cs.xyz();
    if (alpha) a = intensity ? cf.w + cs.w : cf.w * cs.w;
  }
  return clamp01(Vec4v(c, a));
}

}  // namespace

Vec4v ffTexEnv(FfTexEnvMode mode, FfBaseFormat format, const Vec4v& cf, const Vec4v& cs, const Vec4& cc) {
  switch (mode) {
    case FfTexEnvMode::Replace: return texEnvOf<FfTexEnvMode::Replace>(format, cf, cs, cc);
    case FfTexEnvMode::Modulate: return texEnvOf<FfTexEnvMode::Modulate>(format, cf, cs, cc);
    case FfTexEnvMode::Decal: return texEnvOf<FfTexEnvMode::Decal>(format, cf, cs, cc);
    case FfTexEnvMode::Blend: return texEnvOf<FfTexEnvMode::Blend>(format, cf, cs, cc);
    case FfTexEnvMode::Add: return texEnvOf<FfTexEnvMode::Add>(format, cf, cs, cc);
    case FfTexEnvMode::Combine: break;
  }
  return clamp01(cf);
}

Vec4v ffCombine(const FfUnitKey& unit, const FfCombineInputs& in, float rgbScale, float alphaScale) {
  auto rgbFunc = FfCombineFunc(unit.combineRgb);
  auto alphaFunc = FfCombineFunc(unit.combineAlpha);
  Vec3v rgbArgs[3];
  int rgbCount = rgbFunc == FfCombineFunc::Dot3Rgb || rgbFunc == FfCombineFunc::Dot3Rgba ? 2 : argumentCount(rgbFunc);
  for (int i = 0; i < rgbCount; ++i)
    rgbArgs[i] = rgbOperand(FfCombineOperand(unit.operandRgb[i]), combineSource(FfCombineSource(unit.sourceRgb[i]), in));

  Vec3v rgb;
  Float alpha;
  bool dot3 = rgbFunc == FfCombineFunc::Dot3Rgb || rgbFunc == FfCombineFunc::Dot3Rgba;
  if (dot3) {
    // 4 ((r0 - 1/2)(r1 - 1/2) + (g0 - 1/2)(g1 - 1/2) + (b0 - 1/2)(b1 - 1/2)) in every channel.
    Vec3v half(Float(0.5f));
    Float d = Float(4.0f) * dot(rgbArgs[0] - half, rgbArgs[1] - half);
    rgb = Vec3v(d);
    alpha = d;
  } else {
    rgb = combineFunction(rgbFunc, rgbArgs);
  }
  if (rgbFunc == FfCombineFunc::Dot3Rgba) {
    // The dot product goes to alpha too and COMBINE_ALPHA is ignored; like Mesa, RGB_SCALE
    // scales all four.
    alpha = alpha * Float(rgbScale);
  } else {
    Float alphaArgs[3];
    int alphaCount = argumentCount(alphaFunc);
    bool alphaDot3 = alphaFunc == FfCombineFunc::Dot3Rgb || alphaFunc == FfCombineFunc::Dot3Rgba;
    for (int i = 0; i < (alphaDot3 ? 1 : alphaCount); ++i)
      alphaArgs[i] = alphaOperand(FfCombineOperand(unit.operandAlpha[i]), combineSource(FfCombineSource(unit.sourceAlpha[i]), in));
    alpha = combineFunction(alphaFunc, alphaArgs) * Float(alphaScale);
  }
  rgb = rgb * Float(rgbScale);
  return clamp01(Vec4v(rgb, alpha));
}

simd::Float ffFogFactor(FfFogMode mode, const FfFragmentUniforms& u, simd::Float c) {
  Float f;
  switch (mode) {
    case FfFogMode::Linear: f = (Float(u.fogEnd) - c) * Float(u.fogInverseRange); break;
    case FfFogMode::Exp: f = simd::exp(-(Float(u.fogDensity) * c)); break;
    case FfFogMode::Exp2: {
      Float dc = Float(u.fogDensity) * c;
      f = simd::exp(-(dc * dc));
      break;
    }
  }
  return clamp(f, Float(0.0f), Float(1.0f));
}

FfFragmentKernel::FfFragmentKernel(const FfShapeKey& key) : key_(key.fragment), layout_(ffVaryingLayout(key)) {
  for (int u = 0; u < kFfMaxTextureUnits; ++u)
    if (FfTextureTarget(key_.units[u].target) != FfTextureTarget::None) units_[unitCount_++] = u;
  passThrough_ = unitCount_ == 0 && !key_.colorSum && !key_.fog;
  plan_ = passThrough_ ? Plan::PassThrough : Plan::General;
  // Section 3.8.13 leaves a reference to a disabled unit undefined; read a defined value.
  for (int j = 0; j < unitCount_; ++j) {
    const FfUnitKey& uk = key_.units[units_[j]];
    if (FfTexEnvMode(uk.envMode) != FfTexEnvMode::Combine) continue;
    for (int a = 0; a < 3; ++a)
      for (uint8_t source : {uk.sourceRgb[a], uk.sourceAlpha[a]}) {
        int n = int(source) - int(FfCombineSource::Texture0);
        if (n >= 0 && n < kFfMaxTextureUnits && FfTextureTarget(key_.units[n].target) == FfTextureTarget::None)
          blankUnits_ |= 1u << n;
      }
  }
  if (unitCount_ == 1 && !key_.colorSum && !key_.fog) {
    const FfUnitKey& uk = key_.units[units_[0]];
    if (FfTextureTarget(uk.target) != FfTextureTarget::Cube && !uk.shadow && !uk.coordReplace &&
        FfTexEnvMode(uk.envMode) != FfTexEnvMode::Combine)
      plan_ = Plan::SingleUnit;
  }
}

void FfFragmentKernel::run(const FfFragmentUniforms& u, const FragmentInput& in, FragmentOutput& out) const {
  // No texture, colour sum or fog: the colour is the interpolated primary colour. Kept apart from
  // the general path so it pays for none of that path's stack frame.
  if (passThrough_) {
    const Float* v = in.varyings + (key_.twoSide && !in.frontFacing ? layout_.backColor : layout_.frontColor);
    out.color[0] = Vec4v(v[0], v[1], v[2], v[3]);
    return;
  }
  if (plan_ == Plan::SingleUnit) return runBlocks(u, &in, &out, 1);
  runGeneral(u, in, out);
}

void FfFragmentKernel::runBlocks(const FfFragmentUniforms& u, const FragmentInput* in, FragmentOutput* out, int count) const {
  switch (plan_) {
    case Plan::PassThrough:
      for (int i = 0; i < count; ++i) {
        const Float* v = in[i].varyings + (key_.twoSide && !in[i].frontFacing ? layout_.backColor : layout_.frontColor);
        out[i].color[0] = Vec4v(v[0], v[1], v[2], v[3]);
      }
      return;
    case Plan::SingleUnit:
      switch (FfTexEnvMode(key_.units[units_[0]].envMode)) {
        case FfTexEnvMode::Replace: return runSingleUnit<FfTexEnvMode::Replace>(u, in, out, count);
        case FfTexEnvMode::Modulate: return runSingleUnit<FfTexEnvMode::Modulate>(u, in, out, count);
        case FfTexEnvMode::Decal: return runSingleUnit<FfTexEnvMode::Decal>(u, in, out, count);
        case FfTexEnvMode::Blend: return runSingleUnit<FfTexEnvMode::Blend>(u, in, out, count);
        case FfTexEnvMode::Add: return runSingleUnit<FfTexEnvMode::Add>(u, in, out, count);
        case FfTexEnvMode::Combine: break;
      }
      break;
    case Plan::General: break;
  }
  for (int i = 0; i < count; ++i) runGeneral(u, in[i], out[i]);
}

// runGeneral's arithmetic for one enabled non-cube, non-shadow unit with a non-COMBINE
// environment and no colour sum, fog or point-sprite coordinates, except that RGBA8 bilinear
// filtering runs at SamplePrecision::Unorm8Weights (within 3/255 of sample(), about llvmpipe's
// precision; the result goes to an 8-bit framebuffer).
// A span of blocks at a time: their coordinates, then one sampleBlocks call for all of them
// (the texture-dependent decisions once per span), then the environment.
template <FfTexEnvMode kMode>
void FfFragmentKernel::runSingleUnit(const FfFragmentUniforms& u, const FragmentInput* in, FragmentOutput* out, int count) const {
  const int unit = units_[0];
  const FfUnitUniforms& uu = u.units[unit];
  const FfBaseFormat format = FfBaseFormat(key_.units[unit].baseFormat);
  const Float lodBias(uu.lodBias);
  constexpr int kSpan = 8;
  Vec3v coords[kSpan];
  Vec4v texels[kSpan];
  for (int first = 0; first < count; first += kSpan) {
    const int n = std::min(kSpan, count - first);
    for (int i = 0; i < n; ++i) {
      const Vec4v tc = load(in[first + i].varyings, layout_.texCoord[unit]);
      if (simd::all(simd::equal(tc.w, Float(1.0f)))) {
        coords[i] = tc.xyz();
      } else {
        Float invQ = Float(1.0f) / tc.w;
        coords[i] = Vec3v(tc.x * invQ, tc.y * invQ, tc.z * invQ);
      }
    }
    sampleBlocks(*uu.texture, uu.sampler, coords, lodBias, texels, n, SamplePrecision::Unorm8Weights);
    for (int i = 0; i < n; ++i) {
      const FragmentInput& fi = in[first + i];
      const Vec4v primary = load(fi.varyings, key_.twoSide && !fi.frontFacing ? layout_.backColor : layout_.frontColor);
      out[first + i].color[0] = texEnvOf<kMode>(format, primary, texels[i], uu.envColor);
    }
  }
}

void FfFragmentKernel::runGeneral(const FfFragmentUniforms& u, const FragmentInput& in, FragmentOutput& out) const {
  const FfFragmentKey& k = key_;
  const Float* v = in.varyings;
  // Two-sided lighting: back-facing primitives take the back colours (section 2.14.1).
  const bool back = k.twoSide && !in.frontFacing;
  Vec4v primary = load(v, back ? layout_.backColor : layout_.frontColor);

  // Sample every enabled unit first: with GL_TEXTUREn sources any unit may read any texel.
  Vec4v texels[kFfMaxTextureUnits];
  for (uint32_t blank = blankUnits_; blank; blank &= blank - 1)
    texels[__builtin_ctz(blank)] = Vec4v(Float(0.0f), Float(0.0f), Float(0.0f), Float(1.0f));
  for (int j = 0; j < unitCount_; ++j) {
    int unit = units_[j];
    const FfUnitKey& uk = k.units[unit];
    const FfUnitUniforms& uu = u.units[unit];
    Vec4v tc = load(v, layout_.texCoord[unit]);
    if (uk.coordReplace) tc = Vec4v(in.pointCoord.x, in.pointCoord.y, Float(0.0f), Float(1.0f));
    Vec3v coords;
    if (FfTextureTarget(uk.target) == FfTextureTarget::Cube) {
      coords = tc.xyz();  // a direction: the division by q cannot change it
    } else if (simd::all(simd::equal(tc.w, Float(1.0f)))) {
      coords = tc.xyz();  // q = 1, the usual case: s / 1 = s exactly, so skip the division
    } else {
      Float invQ = Float(1.0f) / tc.w;
      coords = Vec3v(tc.x * invQ, tc.y * invQ, tc.z * invQ);
    }
    texels[unit] = uk.shadow ? sampleShadow(*uu.texture, uu.sampler, coords, coords.z)
                             : sample(*uu.texture, uu.sampler, coords, Float(uu.lodBias));
  }

  // Section 3.8.13: each enabled unit in order transforms the previous unit's colour.
  Vec4v color = primary;
  for (int j = 0; j < unitCount_; ++j) {
    int unit = units_[j];
    const FfUnitKey& uk = k.units[unit];
    const FfUnitUniforms& uu = u.units[unit];
    if (FfTexEnvMode(uk.envMode) == FfTexEnvMode::Combine) {
      FfCombineInputs inputs{&texels[unit], texels, &primary, &color, uu.envColor};
      color = ffCombine(uk, inputs, uu.rgbScale, uu.alphaScale);
    } else {
      color = ffTexEnv(FfTexEnvMode(uk.envMode), FfBaseFormat(uk.baseFormat), color, texels[unit], uu.envColor);
    }
  }

  // Section 3.9: the secondary colour's RGB is added (its alpha is not).
  if (k.colorSum) {
    Vec4v secondary = load(v, back ? layout_.backSecondary : layout_.frontSecondary);
    color = clamp01(Vec4v(color.xyz() + secondary.xyz(), color.w));
  }

  // Section 3.10: C = f C_r + (1 - f) C_f on RGB; alpha is unchanged.
  if (k.fog) {
    Float f = ffFogFactor(FfFogMode(k.fog - 1), u, v[layout_.fogCoord]);
    Vec3v fogColor = splat(u.fogColor.xyz());
    color = Vec4v(color.xyz() * f + fogColor * (Float(1.0f) - f), color.w);
  }
  out.color[0] = color;
}

}  // namespace glint::gl
