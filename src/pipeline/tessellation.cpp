// The tessellation stage (see tessellation.h).
#include "pipeline/tessellation.h"

#include <algorithm>
#include <cstring>

namespace glint::pipeline {

void toGeometryVertex(const float* v, const VertexLayout& layout, GeometryVertex& out) {
  out.position = Vec4(v[0], v[1], v[2], v[3]);
  out.pointSize = v[VertexLayout::kPointSize];
  for (int i = 0; i < layout.clipDistanceCount; ++i) out.clipDistance[i] = v[VertexLayout::kClipDistance + i];
  std::memcpy(out.varyings, v + layout.varyingOffset(), sizeof(float) * size_t(layout.varyingCount));
}

bool tessellatePatch(const PatchJob& job, const ShadedVertices& in, const uint32_t* slots, uint32_t primitiveId,
                     PatchScratch& s, ShadedVertices& out) {
  const Program& program = *job.program;
  const VertexLayout& layout = in.layout();
  out.reset(layout);
  s.input.resize(size_t(job.patchVertices));
  for (int k = 0; k < job.patchVertices; ++k) toGeometryVertex(in.vertex(slots[k]), layout, s.input[size_t(k)]);

  TessLevels levels = job.defaultLevels;
  const std::vector<GeometryVertex>* controlPoints = &s.input;
  std::fill(std::begin(s.patch), std::end(s.patch), 0.0f);
  if (program.tessControl) {
    s.control.assign(size_t(program.tessControl->outputVertices()), GeometryVertex{});
    TessControlOutput tco;
    tco.vertices = std::span<GeometryVertex>(s.control);
    tco.levels = levels;
    program.tessControl->run(std::span<const GeometryVertex>(s.input), primitiveId, tco);
    levels = tco.levels;
    std::copy(std::begin(tco.patch), std::end(tco.patch), std::begin(s.patch));
    controlPoints = &s.control;
  }

  const TessEvaluationShader& tes = *program.tessEvaluation;
  if (!tessellate(tes.layout(), levels, s.generated)) {
    ++s.patchesCulled;
    return false;
  }

  TessEvaluationInput tei;
  tei.primitiveId = primitiveId;
  tei.controlPoints = std::span<const GeometryVertex>(*controlPoints);
  tei.patch = s.patch;
  tei.levels = levels;
  const size_t count = s.generated.coords.size();
  out.resize(count);
  VertexOutput vo;
  for (size_t start = 0; start < count; start += simd::kLanes) {
    const int n = int(std::min<size_t>(simd::kLanes, count - start));
    float u[simd::kLanes] = {}, v[simd::kLanes] = {}, w[simd::kLanes] = {};
    for (int lane = 0; lane < n; ++lane) {
      const Vec3& c = s.generated.coords[start + size_t(lane)];
      u[lane] = c.x;
      v[lane] = c.y;
      w[lane] = c.z;
    }
    tei.tessCoord = Vec3v(simd::Float::load(u), simd::Float::load(v), simd::Float::load(w));
    tei.active = n == simd::kLanes ? simd::Mask::all() : simd::Mask::firstLanes(n);
    vo.position = Vec4v(simd::Float(0.0f), simd::Float(0.0f), simd::Float(0.0f), simd::Float(1.0f));
    vo.pointSize = simd::Float(1.0f);
    tes.run(tei, vo);
    float lanes[4][simd::kLanes], size[simd::kLanes], clip[kMaxClipDistances][simd::kLanes];
    for (int c = 0; c < 4; ++c) vo.position[c].store(lanes[c]);
    vo.pointSize.store(size);
    for (int i = 0; i < layout.clipDistanceCount; ++i) vo.clipDistance[i].store(clip[i]);
    float varyings[kMaxVaryings][simd::kLanes];
    for (int i = 0; i < layout.varyingCount; ++i) vo.varyings[i].store(varyings[i]);
    for (int lane = 0; lane < n; ++lane) {
      const size_t slot = start + size_t(lane);
      float* dst = out.vertex(slot);
      for (int c = 0; c < 4; ++c) dst[c] = lanes[c][lane];
      dst[VertexLayout::kPointSize] = size[lane];
      for (int i = 0; i < layout.clipDistanceCount; ++i) dst[VertexLayout::kClipDistance + i] = clip[i][lane];
      float* var = dst + layout.varyingOffset();
      for (int i = 0; i < layout.varyingCount; ++i) var[i] = varyings[i][lane];
      out.code(slot) = computeClipCode(dst, layout, job.guardBand, job.clipPlanes);
    }
  }
  return true;
}

}  // namespace glint::pipeline
