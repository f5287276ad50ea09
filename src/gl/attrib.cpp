// glPushAttrib / glPopAttrib (GL 1.5 section 6.1.14, Tables 6.5-6.33 give each state's group)
// and glPushClientAttrib / glPopClientAttrib. A push copies the whole server state; a pop restores
// only the groups in the pushed mask. GL_ENABLE_BIT restores every capability through the same
// table glEnable uses; GL_TEXTURE_BIT also restores the parameters of the bound textures.
#include "gl/draw.h"
#include "gl/pixel_buffers.h"
#include "gl/state.h"

using namespace glint::gl;

namespace {

struct EnableSnapshot {
  std::vector<std::pair<GLenum, bool>> caps;
  uint16_t map1 = 0, map2 = 0;
  bool autoNormal = false;
  std::array<std::array<bool, kTexTargetCount>, kMaxTextureUnits> tex{};
  std::array<std::array<bool, 4>, kMaxTextureUnits> gen{};
};

}  // namespace

GLINT_GL_API void GLAPIENTRY glPushAttrib(GLbitfield mask) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (int(c.attribStack.size()) >= kMaxAttribStackDepth) return setError(c, GL_STACK_OVERFLOW);
    SavedAttribs saved;
    saved.mask = mask;
    saved.state = c.s;
    saved.transfer = c.pixels.transfer;
    saved.zoomX = c.pixels.zoomX;
    saved.zoomY = c.pixels.zoomY;
    saved.raster = c.pixels.raster;
    saved.accumClear = c.pixels.accum.clearValue;
    saved.eval = c.eval;
    if (mask & GL_TEXTURE_BIT)
      for (auto& unit : c.s.texture.unit)
        for (auto& t : unit.bound) {
          saved.textureParams.push_back({t, t->sampler});
          saved.textureExtra.push_back({t, t->priority, t->depthTextureMode, t->compareMode, t->compareFunc});
          saved.textureGenerateMipmap.push_back({t, t->generateMipmap});
        }
    c.attribStack.push_back(std::move(saved));
  });
}

GLINT_GL_API void GLAPIENTRY glPopAttrib(void) {
  listable([](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (c.attribStack.empty()) return setError(c, GL_STACK_UNDERFLOW);
    SavedAttribs saved = std::move(c.attribStack.back());
    c.attribStack.pop_back();
    GLbitfield m = saved.mask;
    ServerAttribs& s = c.s;
    const ServerAttribs& o = saved.state;
    // Capability flags that live inside groups are restored with their group; ENABLE_BIT restores
    // all of them afterwards from the saved copy.
    if (m & GL_CURRENT_BIT) {
      s.current = o.current;
      c.pixels.raster = saved.raster;
    }
    if (m & GL_POINT_BIT) s.point = o.point;
    if (m & GL_LINE_BIT) s.line = o.line;
    if (m & GL_POLYGON_BIT) s.polygon = o.polygon;
    if (m & GL_POLYGON_STIPPLE_BIT) s.polygonStipple = o.polygonStipple;
    if (m & GL_LIGHTING_BIT) s.lighting = o.lighting;
    if (m & GL_FOG_BIT) {
      bool colorSum = s.fog.colorSum;
      s.fog = o.fog;
      s.fog.colorSum = colorSum;
    }
    if (m & GL_TRANSFORM_BIT) s.transform = o.transform;
    if (m & GL_VIEWPORT_BIT) s.viewport = o.viewport;
    if (m & GL_SCISSOR_BIT) s.scissor = o.scissor;
    if (m & GL_COLOR_BUFFER_BIT) {
      s.colorBuffer = o.colorBuffer;
    }
    if (m & GL_DEPTH_BUFFER_BIT) s.depth = o.depth;
    if (m & GL_STENCIL_BUFFER_BIT) s.stencil = o.stencil;
    if (m & GL_ACCUM_BUFFER_BIT) c.pixels.accum.clearValue = saved.accumClear;
    if (m & GL_HINT_BIT) s.hint = o.hint;
    if (m & GL_MULTISAMPLE_BIT) s.multisample = o.multisample;
    if (m & GL_LIST_BIT) s.listBase = o.listBase;
    if (m & GL_PIXEL_MODE_BIT) {
      // The pixel maps belong to no attribute group (table 6.23: attribute "-"); the rest of
      // the transfer state is GL_PIXEL_MODE_BIT's.
      auto maps = std::move(c.pixels.transfer.maps);
      c.pixels.transfer = saved.transfer;
      c.pixels.transfer.maps = std::move(maps);
      c.pixels.zoomX = saved.zoomX;
      c.pixels.zoomY = saved.zoomY;
      s.readBuffer = o.readBuffer;
    }
    if (m & GL_EVAL_BIT) {
      c.eval.map1Enabled = saved.eval.map1Enabled;
      c.eval.map2Enabled = saved.eval.map2Enabled;
      c.eval.autoNormal = saved.eval.autoNormal;
      c.eval.grid1Un = saved.eval.grid1Un;
      c.eval.grid1U1 = saved.eval.grid1U1;
      c.eval.grid1U2 = saved.eval.grid1U2;
      c.eval.grid2Un = saved.eval.grid2Un;
      c.eval.grid2Vn = saved.eval.grid2Vn;
      c.eval.grid2U1 = saved.eval.grid2U1;
      c.eval.grid2U2 = saved.eval.grid2U2;
      c.eval.grid2V1 = saved.eval.grid2V1;
      c.eval.grid2V2 = saved.eval.grid2V2;
    }
    if (m & GL_TEXTURE_BIT) {
      flushRendering(c);
      s.texture = o.texture;
      for (auto& [t, sampler] : saved.textureParams) t->sampler = sampler;
      for (auto& [t, gm] : saved.textureGenerateMipmap) t->generateMipmap = gm;
      for (auto& [t, pr, dm, cm, cf] : saved.textureExtra) {
        t->priority = pr;
        t->depthTextureMode = dm;
        t->compareMode = cm;
        t->compareFunc = cf;
      }
    }
    if (m & GL_ENABLE_BIT) {
      // The enables of Table 6.5-6.33 flagged "enable": restored from the saved copy.
      ServerAttribs copy = o;
      GlContext& cc = c;
      int activeUnit = s.texture.activeUnit;
      for (GLenum cap : allCapabilities()) {
        std::swap(cc.s, copy);
        bool v = *capabilityFlag(cc, cap);
        std::swap(cc.s, copy);
        *capabilityFlag(cc, cap) = v;
      }
      for (int u = 0; u < kMaxTextureUnits; ++u) {
        s.texture.unit[u].enabled = o.texture.unit[u].enabled;
        for (int k = 0; k < 4; ++k) s.texture.unit[u].gen[k].enabled = o.texture.unit[u].gen[k].enabled;
      }
      s.texture.activeUnit = activeUnit;
      c.eval.map1Enabled = saved.eval.map1Enabled;
      c.eval.map2Enabled = saved.eval.map2Enabled;
      c.eval.autoNormal = saved.eval.autoNormal;
    }
  });
}

GLINT_GL_API void GLAPIENTRY glPushClientAttrib(GLbitfield mask) {
  immediate([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (int(c.clientAttribStack.size()) >= kMaxClientAttribStackDepth) return setError(c, GL_STACK_OVERFLOW);
    SavedClientAttribs saved;
    saved.mask = mask;
    saved.state = c.client;
    saved.pack = c.pixels.pack;
    saved.unpack = c.pixels.unpack;
    saved.packBuffer = pixelBuffers(c).pack;
    saved.unpackBuffer = pixelBuffers(c).unpack;
    c.clientAttribStack.push_back(std::move(saved));
  });
}

GLINT_GL_API void GLAPIENTRY glPopClientAttrib(void) {
  immediate([](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (c.clientAttribStack.empty()) return setError(c, GL_STACK_UNDERFLOW);
    SavedClientAttribs saved = std::move(c.clientAttribStack.back());
    c.clientAttribStack.pop_back();
    if (saved.mask & GL_CLIENT_PIXEL_STORE_BIT) {
      c.pixels.pack = saved.pack;
      c.pixels.unpack = saved.unpack;
      pixelBuffers(c).pack = saved.packBuffer;
      pixelBuffers(c).unpack = saved.unpackBuffer;
    }
    if (saved.mask & GL_CLIENT_VERTEX_ARRAY_BIT) c.client = saved.state;
  });
}
