// The Device: glint's pipeline driver.
//
// Front end (at draw time, on every core for large draws): the draw's elements are split into
// chunks at primitive boundaries; each chunk fetches and shades its vertices, assembles
// primitives, runs the geometry shader, clips, sets up and bins them into per-tile lists of its
// own. The vertex stage stores each vertex's clip code and window coordinates once, so unclipped
// triangles go from the clip-code test straight to setup (GL_TRIANGLES in one fused loop). The chunks' lists are then spliced in chunk order, so the per-tile command order is the
// draw order whatever the thread timing.
// Back end (at flush): tiles are rasterized and shaded in parallel, each by one thread, in
// command order. Output is therefore identical for any thread count.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <vector>

#include "core/arena.h"
#include "core/thread_pool.h"
#include "glint/pipeline.h"
#include "pipeline/assembly.h"
#include "pipeline/binner.h"
#include "pipeline/clipper.h"
#include "pipeline/fragment_ops.h"
#include "pipeline/observer.h"
#include "pipeline/raster.h"
#include "pipeline/setup.h"
#include "pipeline/tessellation.h"
#include "pipeline/vertex.h"
#include "pipeline/vertex_processing.h"

namespace glint {

using namespace pipeline;

namespace {

constexpr uint32_t kRestartMarker = 0xffffffffu;
// A vertex id no buffer reaches, so robust access fetches zeros for it.
constexpr uint32_t kPastEndVertex = 0xfffffffeu;

// first + element (or index + baseVertex) outside the 32-bit id range names no vertex of any
// buffer: it must read zeros (robust access), not wrap around to vertex 0 or collide with the
// restart marker.
uint32_t vertexIdOrPastEnd(int64_t id) { return id >= 0 && id < int64_t(kPastEndVertex) ? uint32_t(id) : kPastEndVertex; }
// Below this many elements a draw's front end runs on the calling thread alone.
constexpr uint32_t kParallelFrontEndElements = 6144;
// Large draws are cut into up to this many chunks per thread, of at least kMinChunkElements:
// with more chunks than threads, a thread that is held up (other load, a denser chunk) leaves
// less of the draw to wait for.
constexpr size_t kChunksPerThread = 8;
constexpr uint32_t kMinChunkElements = 3072;

struct ClearPayload {
  ClearRequest request;
  int x0, y0, x1, y1;
};

// Primitive types whose element runs can be cut into independent chunks, and the granularity.
struct ChunkRule {
  bool splittable;
  uint32_t step;     // chunk starts are multiples of this
  uint32_t overlap;  // elements shared with the previous chunk
};
ChunkRule chunkRule(Primitive p) {
  switch (p) {
    case Primitive::Points: return {true, 1, 0};
    case Primitive::Lines: return {true, 2, 0};
    case Primitive::Triangles: return {true, 3, 0};
    case Primitive::Quads: return {true, 4, 0};
    case Primitive::TriangleStrip: return {true, 2, 2};
    case Primitive::QuadStrip: return {true, 2, 2};
    default: return {false, 1, 0};
  }
}

// Element -> vertex id for elements [begin, begin + count) of typed index data, into slots;
// restart indices become kRestartMarker. Returns whether any restart occurred; minId/maxId get
// the range of the ids. Indices past the end of the data read as 0 (robust access).
template <class T>
bool readIndices(const IndexInput& in, size_t begin, uint32_t count, uint32_t* slots, uint32_t& minId,
                 uint32_t& maxId) {
  const size_t available = in.data ? in.sizeBytes / sizeof(T) : 0;
  const size_t inBounds = begin >= available ? 0 : std::min<size_t>(count, available - begin);
  const auto* src = static_cast<const uint8_t*>(in.data) + begin * sizeof(T);
  uint32_t lo = minId, hi = maxId;
  bool anyRestart = false;
  if (!in.primitiveRestart && in.baseVertex == 0) {
    // The common case: ids are the indices (the two largest 32-bit values name no vertex).
    for (size_t i = 0; i < inBounds; ++i) {
      T index;
      std::memcpy(&index, src + i * sizeof(T), sizeof(T));
      uint32_t id = uint32_t(index);
      if constexpr (sizeof(T) == 4) id = std::min(id, kPastEndVertex);
      slots[i] = id;
      lo = std::min(lo, id);
      hi = std::max(hi, id);
    }
  } else {
    for (size_t i = 0; i < inBounds; ++i) {
      T index;
      std::memcpy(&index, src + i * sizeof(T), sizeof(T));
      if (in.primitiveRestart && uint32_t(index) == in.restartIndex) {
        slots[i] = kRestartMarker;
        anyRestart = true;
        continue;
      }
      const uint32_t id = vertexIdOrPastEnd(int64_t(index) + in.baseVertex);
      slots[i] = id;
      lo = std::min(lo, id);
      hi = std::max(hi, id);
    }
  }
  for (size_t i = inBounds; i < count; ++i) {
    if (in.primitiveRestart && in.restartIndex == 0) {
      slots[i] = kRestartMarker;
      anyRestart = true;
      continue;
    }
    const uint32_t id = vertexIdOrPastEnd(in.baseVertex);
    slots[i] = id;
    lo = std::min(lo, id);
    hi = std::max(hi, id);
  }
  minId = lo;
  maxId = hi;
  return anyRestart;
}

}  // namespace

struct Device::Impl {
  explicit Impl(int threads) : pool(threads), arenas(size_t(pool.threadCount())), counters(size_t(pool.threadCount())) {
    chunks.resize(size_t(pool.threadCount()) * kChunksPerThread);
  }

  // Scratch of one front-end chunk; reused across draws.
  struct Chunk {
    ShadedVertices vertices;
    ShadedVertices gsVertices;
    ShadedVertices tessVertices;  // one patch's tessellated vertices (tessellation.h)
    PatchScratch patch;
    std::vector<uint32_t> ids;         // vertex ids to shade
    std::vector<uint32_t> slots;       // element -> vertex slot, or kRestartMarker
    std::vector<uint8_t> edgeFlags;    // per slot
    Clipper clipper;
    PrimitiveSetup setup;
    std::vector<Bin> localBins;
    std::vector<int> touchedTiles;
    Bin* bins = nullptr;  // where binning goes: the frame's bins or localBins
    Arena* arena = nullptr;
    uint64_t verticesShaded = 0, primitivesAssembled = 0, primitivesClipped = 0, binned = 0;
    double vertexSeconds = 0.0, primitiveSeconds = 0.0;  // detailed statistics only
    const DrawContext* draw = nullptr;
    PrimitiveCapture* capture = nullptr;  // DrawCall::capture
    bool discard = false;                 // primitives go no further than the capture
    // Binning needs the tile grid.
    int tilesX = 0, tilesY = 0;
    bool local = false;
  };

  ThreadPool pool;
  std::vector<Arena> arenas;
  std::vector<RasterCounters> counters;
  std::vector<Chunk> chunks;
  Framebuffer* pending = nullptr;
  int pendingWidth = 0, pendingHeight = 0;
  int tilesX = 0, tilesY = 0;
  std::vector<Bin> bins;
  Statistics stats;
  Observer* observer = nullptr;
  bool detailedStatistics = false;
  uint32_t observedDraws = 0;
  // The draw being run: its capture and whether its primitives are discarded after it.
  PrimitiveCapture* drawCapture = nullptr;
  bool drawDiscard = false;
  std::mutex mutex;  // Device is used from one thread at a time; this guards against misuse only

  void beginFrame(Framebuffer* target) {
    pending = target;
    pendingWidth = target->width();
    pendingHeight = target->height();
    tilesX = (pendingWidth + kTileSize - 1) / kTileSize;
    tilesY = (pendingHeight + kTileSize - 1) / kTileSize;
    bins.assign(size_t(tilesX) * size_t(tilesY), Bin{});
  }

  void ensureTarget(Framebuffer* target) {
    if (pending && (pending != target || target->width() != pendingWidth || target->height() != pendingHeight))
      flush();
    if (!pending) beginFrame(target);
  }

  static void binPrimitive(void* user, const RasterPrimitive* prim) {
    auto* chunk = static_cast<Chunk*>(user);
    const int tx0 = prim->minX / kTileSize, tx1 = prim->maxX / kTileSize;
    const int ty0 = prim->minY / kTileSize, ty1 = prim->maxY / kTileSize;
    for (int ty = ty0; ty <= ty1; ++ty) {
      for (int tx = tx0; tx <= tx1; ++tx) {
        if (prim->kind == PrimitiveKind::Line && !lineTouchesTile(*prim, tx, ty)) continue;
        const int tile = ty * chunk->tilesX + tx;
        Bin& bin = chunk->bins[tile];
        if (chunk->local && bin.empty()) chunk->touchedTiles.push_back(tile);
        bin.push(*chunk->arena, TileCommand{TileCommand::kPrimitive, prim});
        ++chunk->binned;
      }
    }
  }

  // Whether a line's covered band can reach a tile (skips the empty tiles of long diagonals).
  static bool lineTouchesTile(const RasterPrimitive& p, int tx, int ty) {
    float m0 = float(p.xMajor ? tx : ty) * kTileSize, m1 = m0 + kTileSize;
    float n0 = float(p.xMajor ? ty : tx) * kTileSize, n1 = n0 + kTileSize;
    float a = p.minorOrigin + p.minorSlope * m0, b = p.minorOrigin + p.minorSlope * m1;
    float lo = std::min(a, b) - p.halfWidth - 1.5f, hi = std::max(a, b) + p.halfWidth + 1.5f;
    return hi >= n0 && lo <= n1;
  }

  // One chunk of a draw: elements [begin, end) of the draw.
  void runChunk(Chunk& c, const DrawCall& call, const DrawContext* draw, const VertexShadingJob& job,
                uint32_t begin, uint32_t end, uint32_t firstPrimitiveId) {
    const Program& program = *call.program;
    const uint32_t count = end - begin;
    const VertexLayout& layout = c.vertices.layout();

    // Element -> vertex id, then decide how to shade: densely over the id range (vertex reuse),
    // or once per element when the ids are sparse.
    c.slots.resize(count);
    uint32_t minId = 0xffffffffu, maxId = 0;
    bool anyRestart = false;
    if (call.indices) {
      switch (call.indices->type) {
        case IndexType::UInt8: anyRestart = readIndices<uint8_t>(*call.indices, begin, count, c.slots.data(), minId, maxId); break;
        case IndexType::UInt16: anyRestart = readIndices<uint16_t>(*call.indices, begin, count, c.slots.data(), minId, maxId); break;
        case IndexType::UInt32: anyRestart = readIndices<uint32_t>(*call.indices, begin, count, c.slots.data(), minId, maxId); break;
      }
    } else {
      for (uint32_t i = 0; i < count; ++i) {
        const uint32_t id = vertexIdOrPastEnd(int64_t(call.first) + begin + i);
        c.slots[i] = id;
        minId = std::min(minId, id);
        maxId = std::max(maxId, id);
      }
    }
    if (minId > maxId) return;
    const uint64_t span = uint64_t(maxId) - minId + 1;
    const bool dense = span <= uint64_t(count) * 2 + 64;
    if (dense) {
      c.ids.resize(size_t(span));
      for (uint64_t i = 0; i < span; ++i) c.ids[size_t(i)] = minId + uint32_t(i);
      for (uint32_t i = 0; i < count; ++i)
        if (c.slots[i] != kRestartMarker) c.slots[i] -= minId;
    } else {
      c.ids.clear();
      for (uint32_t i = 0; i < count; ++i) {
        if (c.slots[i] == kRestartMarker) continue;
        c.ids.push_back(c.slots[i]);
        c.slots[i] = uint32_t(c.ids.size() - 1);
      }
    }
    c.vertices.resize(c.ids.size(), true);
    c.edgeFlags.resize(c.ids.size());
    using Clock = std::chrono::steady_clock;
    const Clock::time_point shadeStart = detailedStatistics ? Clock::now() : Clock::time_point{};
    shadeVertices(job, c.ids.data(), c.ids.size(), c.vertices, 0, c.edgeFlags.data());
    c.verticesShaded += c.ids.size();
    const Clock::time_point primitivesStart = detailedStatistics ? Clock::now() : Clock::time_point{};
    if (detailedStatistics) c.vertexSeconds += std::chrono::duration<double>(primitivesStart - shadeStart).count();
    c.draw = draw;
    (void)layout;
    (void)anyRestart;

    c.setup.begin(draw, c.arena, c.vertices.layout(), &Impl::binPrimitive, &c);
    c.clipper.configure(c.vertices.layout(), job.guardBand);
    if (call.primitive == Primitive::Patches) {
      runPatches(c, call, *draw, job, count, firstPrimitiveId);
      if (detailedStatistics) c.primitiveSeconds += std::chrono::duration<double>(Clock::now() - primitivesStart).count();
      return;
    }

    if (call.primitive == Primitive::Triangles && !anyRestart && !program.geometry && !draw->observer && !c.capture &&
        !c.discard) {
      independentTriangles(c, firstPrimitiveId, count);
      if (detailedStatistics) c.primitiveSeconds += std::chrono::duration<double>(Clock::now() - primitivesStart).count();
      return;
    }

    // Runs between restart markers.
    uint32_t primitiveId = firstPrimitiveId;
    uint32_t runStart = 0;
    for (uint32_t i = 0; i <= count; ++i) {
      if (i < count && c.slots[i] != kRestartMarker) continue;
      const uint32_t runLength = i - runStart;
      if (runLength > 0) {
        const uint32_t* slots = c.slots.data() + runStart;
        float stippleCarry = 0.0f;
        assemble(call.primitive, runLength, primitiveId, draw->state.raster.provokingVertex,
                 [&](size_t k) { return slots[k]; },
                 [&](const AssembledPrimitive& p) {
                   ++c.primitivesAssembled;
                   if (program.geometry)
                     runGeometryShader(c, *draw, p);
                   else
                     processPrimitive(c, c.vertices, p, c.edgeFlags.data(), stippleCarry, call.primitive);
                 });
        primitiveId += primitiveCount(call.primitive, runLength);
      }
      runStart = i + 1;
    }
    if (detailedStatistics) c.primitiveSeconds += std::chrono::duration<double>(Clock::now() - primitivesStart).count();
  }

  // GL_TRIANGLES without restart, geometry shader or observer: assembly, trivial reject and
  // the unclipped path fused into one loop over the chunk's slots, in primitive order; what
  // needs clipping takes processPrimitive's path.
  void independentTriangles(Chunk& c, uint32_t firstPrimitiveId, uint32_t count) {
    const ShadedVertices& verts = c.vertices;
    const uint32_t* slots = c.slots.data();
    const RasterState& rs = c.draw->state.raster;
    // Edge flags only matter to polygon line and point modes.
    const bool needEdges = rs.frontMode != PolygonMode::Fill || rs.backMode != PolygonMode::Fill;
    const uint8_t* edgeFlags = c.edgeFlags.data();
    const bool windows = verts.hasWindow();
    const bool firstProvokes = rs.provokingVertex == ProvokingVertex::First;
    uint32_t primitiveId = firstPrimitiveId;
    float stippleCarry = 0.0f;
    for (uint32_t i = 0; i + 2 < count; i += 3, ++primitiveId) {
      const uint32_t a = slots[i], b = slots[i + 1], d = slots[i + 2];
      ++c.primitivesAssembled;
      const uint32_t c0 = verts.code(a), c1 = verts.code(b), c2 = verts.code(d);
      if ((c0 & c1 & c2) & (kViewVolumeBits | kClipW | kClipUser0 * 0xffu)) {
        ++c.setup.culled;
        continue;
      }
      if (((c0 | c1 | c2) & kMustClipBits) || !windows) {
        AssembledPrimitive p{{a, b, d}, 3, 7, firstProvokes ? a : d, primitiveId};
        processPrimitive(c, verts, p, edgeFlags, stippleCarry, Primitive::Triangles);
        continue;
      }
      const WindowVertex w[3] = {verts.window(a), verts.window(b), verts.window(d)};
      if (!windowValid(w[0]) || !windowValid(w[1]) || !windowValid(w[2])) continue;
      uint8_t edges = 7;
      if (needEdges) edges = uint8_t(edgeFlags[a] | edgeFlags[b] << 1 | edgeFlags[d] << 2);
      const float* v[3] = {verts.vertex(a), verts.vertex(b), verts.vertex(d)};
      c.setup.unclippedTriangle(v, w, edges, firstProvokes ? v[0] : v[2], primitiveId);
    }
  }

  // Hands one primitive to DrawCall::capture, as the last vertex-processing stage wrote it.
  static void capturePrimitive(Chunk& c, const ShadedVertices& verts, const AssembledPrimitive& p) {
    CapturedVertex v[3];
    const int offset = verts.layout().varyingOffset();
    for (int k = 0; k < p.vertexCount; ++k) {
      const float* src = verts.vertex(p.v[k]);
      v[k] = CapturedVertex{src, src + offset, src[VertexLayout::kPointSize]};
    }
    c.capture->capture(std::span<const CapturedVertex>(v, p.vertexCount));
  }

  // Clip, set up and bin one assembled primitive whose vertices live in `verts`. Every
  // primitive after vertex processing passes here (but for independentTriangles' fast path,
  // which draws with neither capture nor discard), so this is where transform feedback sees it.
  void processPrimitive(Chunk& c, const ShadedVertices& verts, const AssembledPrimitive& p, const uint8_t* edgeFlags,
                        float& stippleCarry, Primitive type) {
    if (c.capture) [[unlikely]]
      capturePrimitive(c, verts, p);
    if (c.discard) return;
    const uint32_t planesMask = kMustClipBits;
    if (p.vertexCount == 3) {
      const float* v[3] = {verts.vertex(p.v[0]), verts.vertex(p.v[1]), verts.vertex(p.v[2])};
      const uint32_t c0 = verts.code(p.v[0]), c1 = verts.code(p.v[1]), c2 = verts.code(p.v[2]);
      if ((c0 & c1 & c2) & (kViewVolumeBits | kClipW | kClipUser0 * 0xffu)) {
        ++c.setup.culled;
        if (c.draw->observer) [[unlikely]]
          c.draw->observer->primitiveRemoved(removedPrimitive(RemovedPrimitive::kOutsideClipVolume, *c.draw, p.primitiveId, v, 3));
        return;
      }
      uint8_t edges = p.edgeMask;
      if (edgeFlags) {
        for (int e = 0; e < 3; ++e)
          if (!edgeFlags[p.v[e]]) edges &= uint8_t(~(1u << e));
      }
      const float* provoking = verts.vertex(p.provoking);
      ClippedPolygon poly;
      const uint32_t orCode = (c0 | c1 | c2) & planesMask;
      if (!orCode && verts.hasWindow()) {
        // Window coordinates from the vertex stage: no division per primitive vertex.
        const WindowVertex w[3] = {verts.window(p.v[0]), verts.window(p.v[1]), verts.window(p.v[2])};
        if (!windowValid(w[0]) || !windowValid(w[1]) || !windowValid(w[2])) return;
        c.setup.unclippedTriangle(v, w, edges, provoking, p.primitiveId);
        return;
      }
      if (orCode) {
        ++c.primitivesClipped;
        if (c.draw->observer) [[unlikely]]
          c.draw->observer->primitiveRemoved(removedPrimitive(RemovedPrimitive::kClipped, *c.draw, p.primitiveId, v, 3));
        if (c.clipper.clipTriangle(v, edges, orCode, poly) < 3) return;
      } else {
        poly.count = 3;
        for (int i = 0; i < 3; ++i) {
          poly.v[i] = v[i];
          poly.edgeVisible[i] = (edges >> i) & 1;
        }
      }
      c.setup.polygon(poly, provoking, p.primitiveId);
    } else if (p.vertexCount == 2) {
      const uint32_t c0 = verts.code(p.v[0]), c1 = verts.code(p.v[1]);
      const float* a = verts.vertex(p.v[0]);
      const float* b = verts.vertex(p.v[1]);
      if ((c0 & c1) & (kViewVolumeBits | kClipW)) {
        // Invisible, but it still advances the stipple pattern of a strip; approximate as nothing.
        return;
      }
      const uint32_t orCode = (c0 | c1) & planesMask;
      if (orCode) {
        ++c.primitivesClipped;
        if (!c.clipper.clipLine(a, b, orCode, &a, &b)) return;
      }
      const bool strip = type == Primitive::LineStrip || type == Primitive::LineLoop;
      float advanced = c.setup.line(a, b, verts.vertex(p.provoking), p.primitiveId, strip ? stippleCarry : 0.0f,
                                    false, true, 0.0f);
      if (strip) stippleCarry += advanced;
    } else {
      const uint32_t code = verts.code(p.v[0]);
      // Points are clipped by their centre (section 2.12).
      if (code & (kViewVolumeBits | kClipW | (0xffu * kClipUser0))) return;
      c.setup.point(verts.vertex(p.v[0]), p.primitiveId, false, true, 0.0f);
    }
  }

  class GsEmitter final : public GeometryEmitter {
   public:
    GsEmitter(Impl& impl, Chunk& c, const DrawContext& draw, Primitive outType, int maxVertices, uint32_t primitiveId,
              const VertexShadingJob& job)
        : impl_(impl), c_(c), outType_(outType), maxVertices_(maxVertices), primitiveId_(primitiveId), job_(job),
          convention_(draw.state.raster.provokingVertex) {}
    void emitVertex(const GeometryVertex& v) override {
      if (emitted_ >= maxVertices_) return;
      ++emitted_;
      const VertexLayout& layout = c_.gsVertices.layout();
      size_t slot = c_.gsVertices.append();
      float* dst = c_.gsVertices.vertex(slot);
      dst[0] = v.position.x;
      dst[1] = v.position.y;
      dst[2] = v.position.z;
      dst[3] = v.position.w;
      dst[VertexLayout::kPointSize] = v.pointSize;
      for (int i = 0; i < layout.clipDistanceCount; ++i) dst[VertexLayout::kClipDistance + i] = v.clipDistance[i];
      std::memcpy(dst + layout.varyingOffset(), v.varyings, sizeof(float) * size_t(layout.varyingCount));
      c_.gsVertices.code(slot) = computeClipCode(dst, layout, job_.guardBand, job_.clipPlanes);
      strip_.push_back(uint32_t(slot));
    }
    void endPrimitive() override {
      float carry = 0.0f;
      assemble(outType_, strip_.size(), primitiveId_, convention_, [&](size_t k) { return strip_[k]; },
               [&](const AssembledPrimitive& p) {
                 impl_.processPrimitive(c_, c_.gsVertices, p, nullptr, carry, outType_);
               });
      strip_.clear();
    }

   private:
    Impl& impl_;
    Chunk& c_;
    Primitive outType_;
    int maxVertices_;
    uint32_t primitiveId_;
    const VertexShadingJob& job_;
    ProvokingVertex convention_;
    int emitted_ = 0;
    std::vector<uint32_t> strip_;
  };

  const VertexShadingJob* currentJob = nullptr;

  // `source` (default: the chunk's vertex-shaded vertices) holds the primitive's vertices.
  void runGeometryShader(Chunk& c, const DrawContext& draw, const AssembledPrimitive& p,
                         const ShadedVertices* source = nullptr) {
    const GeometryShader& gs = *draw.program->geometry;
    const ShadedVertices& verts = source ? *source : c.vertices;
    const VertexLayout& layout = verts.layout();
    GeometryVertex in[3];
    for (int k = 0; k < p.vertexCount; ++k) {
      const float* src = verts.vertex(p.v[k]);
      in[k].position = Vec4(src[0], src[1], src[2], src[3]);
      in[k].pointSize = src[VertexLayout::kPointSize];
      for (int i = 0; i < layout.clipDistanceCount; ++i) in[k].clipDistance[i] = src[VertexLayout::kClipDistance + i];
      std::memcpy(in[k].varyings, src + layout.varyingOffset(), sizeof(float) * size_t(layout.varyingCount));
    }
    // Flat shading's provoking vertex is the last (or, by the convention, first) vertex of each
    // output primitive.
    c.gsVertices.reset(layout);
    GsEmitter emitter(*this, c, draw, gs.outputType(), gs.maxVertices(), p.primitiveId, *currentJob);
    gs.run(std::span<const GeometryVertex>(in, size_t(p.vertexCount)), p.primitiveId, emitter);
    emitter.endPrimitive();
  }

  // Tessellation (tessellation.h): each run of patchVertices elements (restart markers start a
  // new run) is one patch; its generated primitives go on like assembled ones.
  void runPatches(Chunk& c, const DrawCall& call, const DrawContext& draw, const VertexShadingJob& job, uint32_t count,
                  uint32_t primitiveId) {
    PatchJob patchJob;
    patchJob.program = call.program;
    patchJob.patchVertices = call.patchVertices;
    patchJob.defaultLevels = call.patchDefaultLevels;
    patchJob.guardBand = job.guardBand;
    patchJob.clipPlanes = job.clipPlanes;
    const uint32_t n = uint32_t(call.patchVertices);
    uint32_t runStart = 0;
    // A geometry shader's gl_PrimitiveIDIn counts the primitives it is given (GLSL 4.50 section
    // 7.1.4), i.e. the tessellator's, not the patches; draws with a geometry shader run in one
    // chunk, so the count starts at the draw's first.
    uint32_t geometryPrimitiveId = primitiveId;
    for (uint32_t i = 0; i < count; ++i) {
      if (c.slots[i] == kRestartMarker) {
        runStart = i + 1;
        continue;
      }
      if (i + 1 - runStart < n) continue;
      const uint32_t* slots = c.slots.data() + i + 1 - n;
      runStart = i + 1;
      const uint32_t id = primitiveId++;
      if (!tessellatePatch(patchJob, c.vertices, slots, id, c.patch, c.tessVertices)) continue;
      const TessellatedPatch& t = c.patch.generated;
      const int per = t.verticesPerPrimitive;
      const Primitive type = per == 3 ? Primitive::Triangles : per == 2 ? Primitive::Lines : Primitive::Points;
      float carry = 0.0f;
      for (size_t k = 0; k + size_t(per) <= t.indices.size(); k += size_t(per)) {
        AssembledPrimitive p{};
        for (int e = 0; e < per; ++e) p.v[e] = t.indices[k + size_t(e)];
        p.vertexCount = uint8_t(per);
        p.edgeMask = 7;
        p.provoking = p.v[draw.state.raster.provokingVertex == ProvokingVertex::First ? 0 : per - 1];
        p.primitiveId = id;
        ++c.primitivesAssembled;
        if (call.program->geometry) {
          p.primitiveId = geometryPrimitiveId++;
          runGeometryShader(c, draw, p, &c.tessVertices);
        }
        else
          processPrimitive(c, c.tessVertices, p, nullptr, carry, type);
      }
    }
  }

  bool draw(const DrawCall& call) {
    if (!call.program || !call.program->vertex || !call.program->fragment || !call.state || !call.target) return false;
    // GL 4.6 section 10.1.15 / 11.2: patches need an evaluation shader, and an evaluation shader
    // draws nothing but patches.
    if ((call.primitive == Primitive::Patches) != (call.program->tessEvaluation != nullptr)) return false;
    if (call.primitive == Primitive::Patches) {
      if (call.patchVertices < 1 || call.patchVertices > kMaxPatchVertices) return false;
      if (call.program->tessControl &&
          (call.program->tessControl->outputVertices() < 1 || call.program->tessControl->outputVertices() > kMaxPatchVertices))
        return false;
    }
    if (!call.target->isComplete()) return false;
    const Program& program = *call.program;
    if (program.varyingCount < 0 || program.varyingCount > kMaxVaryings) return false;
    if (call.count == 0 || call.instanceCount <= 0) return true;
    ensureTarget(call.target);

    Arena& arena = arenas[0];
    auto* draw = arena.allocate<DrawContext>();
    new (draw) DrawContext();
    draw->program = call.program;
    draw->state = *call.state;
    draw->target = call.target;
    draw->varyingCount = program.varyingCount;
    draw->anyPerspective = false;
    for (int i = 0; i < program.varyingCount; ++i)
      if (program.interpolation[i] == Interpolation::Smooth) draw->anyPerspective = true;
    draw->earlyFragmentTests = !program.mayDiscard && !program.writesDepth && !call.state->alphaTest.enabled;
    draw->framebufferWidth = pendingWidth;
    draw->framebufferHeight = pendingHeight;
    draw->observer = observer;
    draw->instrumented = observer || detailedStatistics;
    draw->drawIndex = observedDraws++;
    if (observer) observer->drawBegin(call, *draw);
    draw->clipMinX = 0;
    draw->clipMinY = 0;
    draw->clipMaxX = pendingWidth - 1;
    draw->clipMaxY = pendingHeight - 1;
    const ScissorState& sc = call.state->scissor;
    if (sc.enabled) {
      draw->clipMinX = std::max(draw->clipMinX, sc.x);
      draw->clipMinY = std::max(draw->clipMinY, sc.y);
      draw->clipMaxX = std::min<int64_t>(draw->clipMaxX, int64_t(sc.x) + sc.width - 1);
      draw->clipMaxY = std::min<int64_t>(draw->clipMaxY, int64_t(sc.y) + sc.height - 1);
    }
    // A scissor rectangle outside the framebuffer draws nothing, but the primitives still reach
    // transform feedback.
    drawDiscard = call.rasterizerDiscard;
    drawCapture = call.capture;
    if (draw->clipMinX > draw->clipMaxX || draw->clipMinY > draw->clipMaxY) {
      if (!call.capture) return true;
      drawDiscard = true;
    }

    VertexShadingJob job;
    job.program = call.program;
    job.attributes = call.attributes;
    job.edgeFlagAttribute = call.edgeFlagAttribute;
    const Viewport& vp = call.state->viewport;
    auto band = [](float origin, float extent) {
      float half = extent * 0.5f;
      if (!(half > 0.0f)) return 1.0f;
      float centre = origin + half;
      return std::max((kGuardBandPixels - std::fabs(centre)) / half, 1e-3f);
    };
    job.guardBand.x = band(vp.x, vp.width);
    job.guardBand.y = band(vp.y, vp.height);
    job.clipPlanes.near = job.clipPlanes.far = !call.state->raster.depthClamp;
    job.clipPlanes.userMask = call.state->raster.clipDistanceMask;
    job.viewport = &call.state->viewport;
    currentJob = &job;

    VertexLayout layout;
    layout.varyingCount = program.varyingCount;
    layout.clipDistanceCount = 0;
    for (int i = 0; i < kMaxClipDistances; ++i)
      if (job.clipPlanes.userMask & (1u << i)) layout.clipDistanceCount = i + 1;

    const ChunkRule rule = chunkRule(call.primitive);
    const bool restart = call.indices && call.indices->primitiveRestart;
    const int threads = pool.threadCount();
    uint32_t chunkCount = 1;
    if (threads > 1 && rule.splittable && !restart && call.count >= kParallelFrontEndElements && !program.geometry &&
        !observer && !call.capture)
      chunkCount = uint32_t(std::clamp<size_t>(call.count / kMinChunkElements, 2, chunks.size()));

    for (int instance = 0; instance < call.instanceCount; ++instance) {
      job.instanceId = call.firstInstanceId + instance;
      ++stats.drawCalls;
      if (chunkCount == 1) {
        Chunk& c = chunks[0];
        prepareChunk(c, layout, &arena, bins.data(), false);
        runChunk(c, call, draw, job, 0, call.count, 0);
        collect(c);
        continue;
      }
      // Chunk boundaries on primitive boundaries; strips overlap by two elements and start on even
      // elements so every triangle keeps its winding.
      const uint32_t usable = call.count;
      uint64_t per = (uint64_t(usable) + chunkCount - 1) / chunkCount;
      per = (per + rule.step - 1) / rule.step * rule.step;
      std::vector<std::pair<uint32_t, uint32_t>> ranges;
      // 64-bit start: with counts near 2^32, start + per would wrap and the loop never end.
      for (uint64_t start = 0; start < usable; start += per) {
        uint32_t s = uint32_t(start >= rule.overlap && start > 0 ? start - rule.overlap : start);
        uint32_t e = uint32_t(std::min<uint64_t>(usable, start + per));
        if (e > s) ranges.push_back({s, e});
      }
      const int n = int(ranges.size());
      pool.parallelFor(n, [&](int index, int thread) {
        Chunk& c = chunks[size_t(index)];
        prepareChunk(c, layout, &arenas[size_t(thread)], nullptr, true);
        const uint32_t s = ranges[size_t(index)].first;
        uint32_t firstPrimitive = primitiveCount(call.primitive, s + rule.overlap) -
                                  (rule.overlap ? primitiveCount(call.primitive, rule.overlap) : 0);
        if (s == 0) firstPrimitive = 0;
        runChunk(c, call, draw, job, s, ranges[size_t(index)].second, firstPrimitive);
      });
      for (int index = 0; index < n; ++index) {
        Chunk& c = chunks[size_t(index)];
        for (int tile : c.touchedTiles) bins[size_t(tile)].splice(c.localBins[size_t(tile)]);
        c.touchedTiles.clear();
        collect(c);
      }
    }
    currentJob = nullptr;
    return true;
  }

  void prepareChunk(Chunk& c, const VertexLayout& layout, Arena* arena, Bin* frameBins, bool local) {
    c.vertices.reset(layout);
    c.capture = drawCapture;
    c.discard = drawDiscard;
    c.arena = arena;
    c.tilesX = tilesX;
    c.tilesY = tilesY;
    c.local = local;
    if (local) {
      if (c.localBins.size() != bins.size()) c.localBins.assign(bins.size(), Bin{});
      c.bins = c.localBins.data();
    } else {
      c.bins = frameBins;
    }
  }

  void collect(Chunk& c) {
    stats.verticesShaded += c.verticesShaded;
    stats.primitivesAssembled += c.primitivesAssembled;
    stats.primitivesClipped += c.primitivesClipped;
    stats.primitivesCulled += c.setup.culled;
    stats.trianglesSetUp += c.setup.trianglesSetUp;
    stats.binnedCommands += c.binned;
    stats.vertexSeconds += c.vertexSeconds;
    stats.primitiveSeconds += c.primitiveSeconds;
    c.vertexSeconds = c.primitiveSeconds = 0.0;
    c.verticesShaded = c.primitivesAssembled = c.primitivesClipped = c.binned = 0;
    c.setup.culled = c.setup.trianglesSetUp = 0;
  }

  void clear(Framebuffer& target, const ClearRequest& request) {
    if (!target.isComplete()) return;
    ensureTarget(&target);
    int x0 = 0, y0 = 0, x1 = pendingWidth, y1 = pendingHeight;
    if (request.scissor.enabled) {
      x0 = std::max(x0, request.scissor.x);
      y0 = std::max(y0, request.scissor.y);
      x1 = int(std::min<int64_t>(x1, int64_t(request.scissor.x) + request.scissor.width));
      y1 = int(std::min<int64_t>(y1, int64_t(request.scissor.y) + request.scissor.height));
    }
    if (x0 >= x1 || y0 >= y1) return;
    auto* payload = arenas[0].allocate<ClearPayload>();
    new (payload) ClearPayload{request, x0, y0, x1, y1};
    for (int ty = y0 / kTileSize; ty <= (y1 - 1) / kTileSize; ++ty)
      for (int tx = x0 / kTileSize; tx <= (x1 - 1) / kTileSize; ++tx)
        bins[size_t(ty * tilesX + tx)].push(arenas[0], TileCommand{TileCommand::kClear, payload});
  }

  void flush() {
    if (!pending) return;
    Framebuffer* target = pending;
    const int w = pendingWidth, h = pendingHeight;
    const auto rasterStart = detailedStatistics ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    pool.parallelFor(tilesX * tilesY, [&](int tile, int thread) {
      const Bin& bin = bins[size_t(tile)];
      if (bin.empty()) return;
      const int tx = tile % tilesX, ty = tile / tilesX;
      const TileRect rect{tx * kTileSize, ty * kTileSize, std::min(w, (tx + 1) * kTileSize),
                          std::min(h, (ty + 1) * kTileSize)};
      // Counted on the stack, added to the thread's counters once per tile.
      RasterCounters counter;
      for (const BinBlock* block = bin.head; block; block = block->next) {
        for (int i = 0; i < block->count; ++i) {
          const TileCommand& cmd = block->commands[i];
          if (cmd.kind == TileCommand::kPrimitive) {
            rasterizePrimitive(*static_cast<const RasterPrimitive*>(cmd.payload), rect, counter);
          } else {
            const auto& clear = *static_cast<const ClearPayload*>(cmd.payload);
            clearRect(*target, clear.request, std::max(rect.x0, clear.x0), std::max(rect.y0, clear.y0),
                      std::min(rect.x1, clear.x1), std::min(rect.y1, clear.y1));
          }
        }
      }
      counters[size_t(thread)] += counter;
    });
    for (RasterCounters& c : counters) {
      stats.fragmentsRasterized += c.fragmentsRasterized;
      stats.fragmentsShaded += c.fragmentsShaded;
      stats.pixelsWritten += c.pixelsWritten;
      stats.fragmentsKilledStencil += c.killedStencil;
      stats.fragmentsKilledDepth += c.killedDepth;
      stats.fragmentsKilledEarly += c.killedEarly;
      stats.fragmentsDiscarded += c.discarded;
      stats.fragmentsKilledAlpha += c.killedAlpha;
      c = RasterCounters{};
    }
    if (detailedStatistics)
      stats.rasterSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - rasterStart).count();
    for (Arena& a : arenas) a.reset();
    for (Chunk& c : chunks) {
      for (Bin& b : c.localBins) b = Bin{};
      c.touchedTiles.clear();
    }
    bins.clear();
    pending = nullptr;
  }
};

Device::Device(int threadCount) : impl_(std::make_unique<Impl>(threadCount)) {}
Device::~Device() {
  if (impl_) impl_->flush();
}
int Device::threadCount() const { return impl_->pool.threadCount(); }
bool Device::draw(const DrawCall& call) { return impl_->draw(call); }
void Device::clear(Framebuffer& target, const ClearRequest& request) { impl_->clear(target, request); }
void Device::flush() { impl_->flush(); }
bool Device::hasPendingWork() const { return impl_->pending != nullptr; }
const Statistics& Device::statistics() const { return impl_->stats; }
void Device::resetStatistics() { impl_->stats = Statistics{}; }
void Device::setDetailedStatistics(bool on) {
  impl_->flush();
  impl_->detailedStatistics = on;
}
void Device::setObserver(pipeline::Observer* observer) {
  impl_->flush();
  impl_->observer = observer;
  impl_->observedDraws = 0;
}

}  // namespace glint
