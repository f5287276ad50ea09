// Debug views (see views.h).
#include "inspect/views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace glint::inspect {

using pipeline::FragmentBlock;
using pipeline::RemovedPrimitive;

namespace {

constexpr const char* kViewNames[] = {"color",   "depth", "stencil",   "overdraw", "normals",
                                      "uv",      "mip",   "triangles", "culled",   "early-z"};

std::string format(const char* fmt, double a) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, a);
  return buffer;
}

// Legend box in the top-left corner: a dark translucent panel sized to its lines.
struct Legend {
  io::Image8& image;
  int scale;
  int x = 4, y = 4, width = 0, height = 0;
  struct Line {
    std::string text;
    std::optional<Rgb> swatch;
    bool gradient = false;  // a heat bar instead of text
    std::vector<Rgb> stops;
  };
  std::vector<Line> lines;

  void text(std::string t) { lines.push_back({std::move(t), std::nullopt, false, {}}); }
  void swatch(Rgb c, std::string t) { lines.push_back({std::move(t), c, false, {}}); }
  void bar(std::vector<Rgb> stops, std::string t) { lines.push_back({std::move(t), std::nullopt, true, std::move(stops)}); }

  void draw() {
    const int line = kLineAdvance * scale, sw = kGlyphHeight * scale, barWidth = 64 * scale;
    for (const Line& l : lines) {
      int w = textWidth(l.text, scale) + (l.swatch ? sw + 4 * scale : 0) + (l.gradient ? barWidth + 4 * scale : 0);
      width = std::max(width, w);
    }
    width += 8 * scale;
    height = int(lines.size()) * line + 6 * scale;
    shadeRect(image, x, y, width, height, Rgb{0, 0, 0}, 0.7f);
    int cy = y + 4 * scale;
    for (const Line& l : lines) {
      int cx = x + 4 * scale;
      if (l.swatch) {
        fillRect(image, cx, cy, sw, sw, *l.swatch);
        cx += sw + 4 * scale;
      }
      if (l.gradient) {
        for (int i = 0; i < barWidth; ++i) {
          const float t = float(i) / float(barWidth - 1) * float(l.stops.size() - 1);
          const int k = std::min(int(t), int(l.stops.size()) - 2);
          const float f = t - float(k);
          const Rgb a = l.stops[size_t(k)], b = l.stops[size_t(k + 1)];
          fillRect(image, cx + i, cy, 1, sw,
                   Rgb{uint8_t(a.r + (b.r - a.r) * f), uint8_t(a.g + (b.g - a.g) * f), uint8_t(a.b + (b.b - a.b) * f)});
        }
        cx += barWidth + 4 * scale;
      }
      drawText(image, cx, cy, l.text, Rgb{255, 255, 255}, scale);
      cy += line;
    }
  }
};

io::Image8 blankImage(int width, int height, Rgb color) {
  io::Image8 image;
  image.width = width;
  image.height = height;
  image.rgba.assign(size_t(width) * size_t(height) * 4, 255);
  fillRect(image, 0, 0, width, height, color);
  return image;
}

// Window y (up) to image row (down).
int rowOf(int height, int y) { return height - 1 - y; }

float readDepth(const Image& depth, int x, int y) {
  if (depth.format() == Format::Depth24) return float(std::min(depth.row<uint32_t>(y)[x], 16777215u)) / 16777215.0f;
  return depth.row<float>(y)[x];
}

std::vector<Rgb> heatStops() {
  return {{0, 0, 0}, {0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}, {255, 255, 255}};
}

}  // namespace

const char* viewName(View view) { return kViewNames[int(view)]; }

std::optional<View> parseView(std::string_view name) {
  for (View v : kAllViews)
    if (name == viewName(v)) return v;
  if (name == "earlyz" || name == "early_z") return View::EarlyZ;
  if (name == "colour") return View::Color;
  return std::nullopt;
}

std::string viewNameList() {
  std::string s;
  for (View v : kAllViews) s += std::string(s.empty() ? "" : ", ") + viewName(v);
  return s;
}

bool viewNeedsRecorder(View view) {
  return view == View::Overdraw || view == View::Triangles || view == View::Culled || view == View::EarlyZ;
}

render::DebugShading viewShading(View view) {
  switch (view) {
    case View::Normals: return render::DebugShading::Normals;
    case View::Uv: return render::DebugShading::Uv;
    case View::Mip: return render::DebugShading::MipLevel;
    default: return render::DebugShading::None;
  }
}

Rgb heatColor(float t) {
  const auto stops = heatStops();
  t = std::clamp(t, 0.0f, 1.0f) * float(stops.size() - 1);
  const int k = std::min(int(t), int(stops.size()) - 2);
  const float f = t - float(k);
  const Rgb a = stops[size_t(k)], b = stops[size_t(k + 1)];
  return Rgb{uint8_t(a.r + (b.r - a.r) * f + 0.5f), uint8_t(a.g + (b.g - a.g) * f + 0.5f),
             uint8_t(a.b + (b.b - a.b) * f + 0.5f)};
}

Rgb mipLevelColor(int level) {
  static const Rgb kLevels[] = {{255, 64, 64}, {255, 160, 32}, {240, 240, 40}, {64, 220, 64}, {40, 220, 220},
                                {64, 96, 255}, {180, 64, 255}, {255, 96, 200}, {200, 200, 200}};
  return kLevels[std::clamp(level, 0, int(std::size(kLevels)) - 1)];
}

Rgb idColor(uint32_t a, uint32_t b) {
  uint32_t h = a * 0x9e3779b1u ^ (b + 0x7f4a7c15u) * 0x85ebca6bu;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  // Keep colours bright enough to tell from the black background.
  return Rgb{uint8_t(64 + (h & 0xbf)), uint8_t(64 + ((h >> 8) & 0xbf)), uint8_t(64 + ((h >> 16) & 0xbf))};
}

// ---------------------------------------------------------------------------------------------
// ViewRecorder

ViewRecorder::ViewRecorder(const Framebuffer& target)
    : target_(&target), width_(target.width()), height_(target.height()) {
  const size_t n = size_t(width_) * size_t(height_);
  rasterized_.assign(n, 0);
  earlyKilled_.assign(n, 0);
  lateKilled_.assign(n, 0);
  written_.assign(n, 0);
  writerDraw_.assign(n, 0);
  writerPrimitive_.assign(n, 0);
}

void ViewRecorder::fragmentBlock(FragmentBlock::Stage stage, const FragmentBlock& block) {
  if (stage != FragmentBlock::kDone || block.primitive->draw->target != target_) return;
  const uint32_t early = block.killedStencilEarly | block.killedDepthEarly;
  const uint32_t late = block.discarded | block.killedAlpha | block.killedStencilLate | block.killedDepthLate;
  auto bump = [](uint16_t& v) { v = uint16_t(std::min<int>(v + 1, 0xffff)); };
  for (int i = 0; i < simd::kLanes; ++i) {
    if (!((block.rasterized >> i) & 1)) continue;
    const int x = block.bx + simd::kLaneX[i], y = block.by + simd::kLaneY[i];
    if (x >= width_ || y >= height_) continue;
    const size_t k = index(x, y);
    bump(rasterized_[k]);
    if ((early >> i) & 1) bump(earlyKilled_[k]);
    if ((late >> i) & 1) bump(lateKilled_[k]);
    if ((block.written >> i) & 1) {
      bump(written_[k]);
      writerDraw_[k] = block.primitive->draw->drawIndex + 1;
      writerPrimitive_[k] = block.primitive->primitiveId;
    }
  }
}

void ViewRecorder::primitiveRemoved(const RemovedPrimitive& p) {
  if (p.draw->target != target_ || !p.projectable) return;
  Removed r{p.reason, p.vertexCount, {}, {}};
  for (int i = 0; i < p.vertexCount; ++i) {
    r.x[i] = p.window[i][0];
    r.y[i] = p.window[i][1];
  }
  removed_.push_back(r);
}

std::optional<std::pair<uint32_t, uint32_t>> ViewRecorder::writer(int x, int y) const {
  const size_t k = index(x, y);
  if (!writerDraw_[k]) return std::nullopt;
  return std::make_pair(writerDraw_[k] - 1, writerPrimitive_[k]);
}

// ---------------------------------------------------------------------------------------------
// Composition

io::Image8 composeView(View view, const Framebuffer& target, const ViewRecorder* recorder, const DepthMapping& depth,
                       bool legend) {
  const int w = target.width(), h = target.height();
  const int scale = std::max(w, h) >= 1000 ? 2 : 1;
  io::Image8 image;
  Legend key{image, scale, 4, 4, 0, 0, {}};
  key.text(std::string("VIEW: ") + viewName(view));
  auto counterImage = [&]() -> bool {
    if (recorder && recorder->width() == w && recorder->height() == h) return true;
    image = blankImage(w, h, Rgb{40, 0, 0});
    key.text("NO RECORDER ATTACHED");
    return false;
  };

  switch (view) {
    case View::Color: image = render::readColor(target); legend = false; break;
    case View::Depth: {
      image = blankImage(w, h, Rgb{0, 0, 64});
      const Image* d = target.depth();
      if (!d) {
        key.text("NO DEPTH BUFFER");
        break;
      }
      // Eye distance from window depth (depth range [0, 1]): inverse of the projection's z map.
      auto linear = [&](float z) {
        if (!depth.perspective) return depth.nearPlane + z * (depth.farPlane - depth.nearPlane);
        const float n = depth.nearPlane, f = depth.farPlane, ndc = 2.0f * z - 1.0f;
        return 2.0f * n * f / (f + n - ndc * (f - n));
      };
      float lo = 1e30f, hi = -1e30f;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const float z = readDepth(*d, x, y);
          if (z >= 1.0f) continue;
          lo = std::min(lo, linear(z));
          hi = std::max(hi, linear(z));
        }
      const float range = hi > lo ? hi - lo : 1.0f;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const float z = readDepth(*d, x, y);
          if (z >= 1.0f) continue;
          const uint8_t g = uint8_t(255.0f - 215.0f * (linear(z) - lo) / range + 0.5f);
          setPixel(image, x, rowOf(h, y), Rgb{g, g, g});
        }
      if (lo <= hi) {
        key.bar({{255, 255, 255}, {40, 40, 40}}, format("%.3g", lo) + " - " + format("%.3g", hi) +
                                                     (depth.perspective ? " (EYE DISTANCE)" : " (WINDOW Z)"));
      } else {
        key.text("NOTHING DRAWN");
      }
      key.swatch(Rgb{0, 0, 64}, "CLEARED (DEPTH 1)");
      break;
    }
    case View::Stencil: {
      image = blankImage(w, h, Rgb{0, 0, 0});
      const Image* s = target.stencil();
      if (!s) {
        key.text("NO STENCIL BUFFER");
        break;
      }
      std::map<int, uint64_t> counts;
      auto colorOf = [](int v) { return v == 0 ? Rgb{0, 0, 0} : idColor(uint32_t(v), 0x5e1u); };
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const int v = s->row<uint8_t>(y)[x];
          ++counts[v];
          setPixel(image, x, rowOf(h, y), colorOf(v));
        }
      int shown = 0;
      for (const auto& [value, count] : counts) {
        if (++shown > 10) {
          key.text(std::to_string(counts.size() - 10) + " MORE VALUES");
          break;
        }
        key.swatch(colorOf(value), std::to_string(value) + ": " + std::to_string(count) + " PIXELS");
      }
      break;
    }
    case View::Overdraw: {
      if (!counterImage()) break;
      image = blankImage(w, h, Rgb{0, 0, 0});
      int most = 0;
      uint64_t total = 0, covered = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const int n = recorder->overdraw(x, y);
          most = std::max(most, n);
          total += uint64_t(n);
          covered += n > 0;
        }
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          setPixel(image, x, rowOf(h, y), heatColor(most ? float(recorder->overdraw(x, y)) / float(most) : 0.0f));
      key.bar(heatStops(), "0 - " + std::to_string(most) + " FRAGMENTS PER PIXEL");
      key.text("MEAN OVER COVERED PIXELS " + format("%.2f", covered ? double(total) / double(covered) : 0.0));
      break;
    }
    case View::Triangles: {
      if (!counterImage()) break;
      image = blankImage(w, h, Rgb{0, 0, 0});
      std::map<std::pair<uint32_t, uint32_t>, int> seen;
      std::map<uint32_t, int> draws;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (auto id = recorder->writer(x, y)) {
            seen[*id] = 1;
            draws[id->first] = 1;
            setPixel(image, x, rowOf(h, y), idColor(id->first, id->second));
          }
      key.text(std::to_string(seen.size()) + " PRIMITIVES FROM " + std::to_string(draws.size()) + " DRAWS VISIBLE");
      key.text("COLOUR = HASH OF (DRAW, PRIMITIVE ID)");
      break;
    }
    case View::EarlyZ: {
      if (!counterImage()) break;
      image = blankImage(w, h, Rgb{0, 0, 0});
      uint64_t early = 0, late = 0, written = 0;
      auto level = [](int n) { return uint8_t(n ? std::min(255, 120 + 45 * (n - 1)) : 0); };
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const int e = recorder->earlyKilled(x, y), l = recorder->lateKilled(x, y), wr = recorder->written(x, y);
          early += uint64_t(e);
          late += uint64_t(l);
          written += uint64_t(wr);
          setPixel(image, x, rowOf(h, y), Rgb{level(l), level(wr), level(e)});
        }
      key.swatch(Rgb{0, 0, 255}, "SKIPPED SHADING (EARLY TEST): " + std::to_string(early));
      key.swatch(Rgb{255, 0, 0}, "SHADED, KILLED AFTER: " + std::to_string(late));
      key.swatch(Rgb{0, 255, 0}, "SHADED AND WRITTEN: " + std::to_string(written));
      key.text("BRIGHTER = MORE FRAGMENTS; MIXES ADD");
      break;
    }
    case View::Culled: {
      if (!counterImage()) break;
      image = render::readColor(target);
      for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
        const uint8_t g = uint8_t((image.rgba[i] * 30 + image.rgba[i + 1] * 59 + image.rgba[i + 2] * 11) / 250);
        image.rgba[i] = image.rgba[i + 1] = image.rgba[i + 2] = g;
      }
      const Rgb colors[] = {{255, 40, 40}, {255, 160, 0}, {255, 0, 255}, {255, 255, 0}};
      const char* names[] = {"CULLED (FACING)", "ZERO AREA", "OUTSIDE CLIP VOLUME", "CLIPPED (ORIGINAL OUTLINE)"};
      uint64_t counts[4] = {};
      for (const ViewRecorder::Removed& r : recorder->removed()) {
        ++counts[r.reason];
        for (int k = 0; k < r.vertexCount; ++k) {
          const int k1 = (k + 1) % r.vertexCount;
          drawLine(image, int(std::floor(r.x[k])), rowOf(h, int(std::floor(r.y[k]))), int(std::floor(r.x[k1])),
                   rowOf(h, int(std::floor(r.y[k1]))), colors[r.reason]);
        }
      }
      for (int i = 0; i < 4; ++i) key.swatch(colors[i], std::string(names[i]) + ": " + std::to_string(counts[i]));
      break;
    }
    case View::Normals:
      image = render::readColor(target);
      key.swatch(Rgb{255, 128, 128}, "+X");
      key.swatch(Rgb{128, 255, 128}, "+Y");
      key.swatch(Rgb{128, 128, 255}, "+Z  (WORLD NORMAL * 0.5 + 0.5)");
      break;
    case View::Uv:
      image = render::readColor(target);
      key.bar({{0, 0, 0}, {255, 0, 0}}, "U (FRACTION)");
      key.bar({{0, 0, 0}, {0, 255, 0}}, "V (FRACTION)");
      break;
    case View::Mip: {
      // The debug shader wrote (lambda / 16, textured, 0).
      image = render::readColor(target);
      int top = -1;
      for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
        if (image.rgba[i + 1] != 255 || image.rgba[i + 2] != 0) {
          const uint8_t g = uint8_t(image.rgba[i] / 3 + 20);
          image.rgba[i] = image.rgba[i + 1] = image.rgba[i + 2] = g;
          continue;
        }
        const float lambda = float(image.rgba[i]) / 255.0f * 16.0f;
        const int level = int(lambda);
        const float f = lambda - float(level);
        const Rgb a = mipLevelColor(level), b = mipLevelColor(level + 1);
        top = std::max(top, level + (f > 0.0f ? 1 : 0));
        image.rgba[i] = uint8_t(a.r + (b.r - a.r) * f);
        image.rgba[i + 1] = uint8_t(a.g + (b.g - a.g) * f);
        image.rgba[i + 2] = uint8_t(a.b + (b.b - a.b) * f);
      }
      for (int level = 0; level <= std::max(top, 0) && level < 9; ++level)
        key.swatch(mipLevelColor(level), "LEVEL " + std::to_string(level));
      key.swatch(Rgb{60, 60, 60}, "UNTEXTURED (GREY)");
      break;
    }
  }
  if (legend) key.draw();
  return image;
}

// ---------------------------------------------------------------------------------------------
// Frames

ViewCapture::ViewCapture(View view, Device& device, const Framebuffer& target)
    : view_(view), device_(device), target_(target) {
  if (viewNeedsRecorder(view)) {
    recorder_ = std::make_unique<ViewRecorder>(target);
    device_.setObserver(recorder_.get());
    attached_ = true;
  }
}

ViewCapture::~ViewCapture() {
  if (attached_) device_.setObserver(nullptr);
}

io::Image8 ViewCapture::finish(const DepthMapping& depth, bool legend) {
  device_.flush();
  if (attached_) {
    device_.setObserver(nullptr);
    attached_ = false;
  }
  return composeView(view_, target_, recorder_.get(), depth, legend);
}

io::Image8 renderSceneView(render::SceneRenderer& renderer, Device& device, Framebuffer& target,
                           const render::CameraView& camera, View view, bool legend) {
  ViewCapture capture(view, device, target);
  const render::DebugShading before = renderer.debugShading();
  renderer.setDebugShading(viewShading(view));
  renderer.render(device, target, camera);
  renderer.setDebugShading(before);
  return capture.finish(depthMappingOf(renderer.scene().camera), legend);
}

DepthMapping depthMappingOf(const scene::Camera& camera) {
  DepthMapping m;
  m.perspective = camera.projection == scene::Projection::Perspective;
  m.nearPlane = camera.nearPlane;
  m.farPlane = camera.farPlane;
  return m;
}

}  // namespace glint::inspect
