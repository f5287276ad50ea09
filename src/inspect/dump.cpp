// Framebuffer dumps (see dump.h).
#include "inspect/dump.h"

#include <algorithm>

#include "inspect/views.h"
#include "io/png.h"
#include "render/scene_renderer.h"

namespace glint::inspect {

io::Result<void> dumpFramebuffer(const Framebuffer& target, const std::string& prefix) {
  const int w = target.width(), h = target.height();
  if (target.color(0)) {
    auto r = io::writePng(prefix + "_color.png", render::readColor(target));
    if (!r) return r;
  }
  if (const Image* d = target.depth()) {
    io::ImageF image;
    image.width = w;
    image.height = h;
    image.rgba.assign(size_t(w) * size_t(h) * 4, 1.0f);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float z = d->format() == Format::Depth24 ? float(double(std::min(d->row<uint32_t>(y)[x], 16777215u)) / 16777215.0)
                                                       : std::clamp(d->row<float>(y)[x], 0.0f, 1.0f);
        float* p = &image.rgba[(size_t(h - 1 - y) * size_t(w) + size_t(x)) * 4];
        p[0] = p[1] = p[2] = z;
      }
    auto r = io::writePng(prefix + "_depth.png", image);
    if (!r) return r;
  }
  if (const Image* s = target.stencil()) {
    io::Image8 image;
    image.width = w;
    image.height = h;
    image.rgba.assign(size_t(w) * size_t(h) * 4, 255);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        uint8_t* p = &image.rgba[(size_t(h - 1 - y) * size_t(w) + size_t(x)) * 4];
        p[0] = p[1] = p[2] = s->row<uint8_t>(y)[x];
      }
    auto r = io::writePng(prefix + "_stencil.png", image);
    if (!r) return r;
    r = io::writePng(prefix + "_stencil_view.png", composeView(View::Stencil, target, nullptr, {}, true));
    if (!r) return r;
  }
  return {};
}

}  // namespace glint::inspect
