// PNG dumps of a framebuffer's attachments for debugging (the GL drop-in's GLINT_DUMP). Each file
// decodes back to the stored values: colour as stored (RGBA8), depth as a 16-bit grey PNG of the
// raw window depth (0 black, 1 white; grey / 65535 is the depth within 2^-16), stencil as an
// 8-bit grey PNG whose grey level is the stencil value; a false-colour stencil image with a
// legend (the `stencil` debug view) is written beside it for people. Rows are written top-down
// (PNG order) from the bottom-up framebuffer.
#pragma once

#include <string>

#include "glint/framebuffer.h"
#include "io/error.h"

namespace glint::inspect {

// Writes PREFIX_color.png, PREFIX_depth.png, PREFIX_stencil.png and PREFIX_stencil_view.png for
// the attachments present.
io::Result<void> dumpFramebuffer(const Framebuffer& target, const std::string& prefix);

}  // namespace glint::inspect
