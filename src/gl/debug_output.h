// Inspection for programs on the drop-in, switched on by environment variables read when a
// context is created (docs/INSPECTION.md):
//   GLINT_TRACE_PIXEL=X,Y  pixel history of window pixel (X, Y) (GL's coordinates, y up) of the
//                          OSMesa buffer, per frame, as `glint trace` prints it: to stderr, or
//   GLINT_TRACE_FILE=PATH  to this file (created at the first frame, appended to after);
//   GLINT_DUMP=DIR         each frame's colour, depth and stencil buffers as PNGs,
//                          DIR/frame_NNNN_{color,depth,stencil,stencil_view}.png (inspect/dump.h);
//   GLINT_STATS=1          per-frame pipeline statistics (inspect/statistics.h) to stderr.
// A frame ends at every glFinish and glFlush, and when the context is released or destroyed
// with drawing done since the last frame; frames are numbered from 1 per process.
// With none of the variables set, createDebugOutput returns null and nothing else runs: the
// drawing path never looks at any of this (osmesa.cpp calls endFrame at frame ends only).
// Owned by the OSMesa context (osmesa.cpp).
#pragma once

#include <memory>

namespace glint::gl {

struct GlContext;

class DebugOutput {
 public:
  virtual ~DebugOutput() = default;
  // After the context's Device exists; and whenever the default framebuffer is (re)created.
  virtual void attach(GlContext& c) = 0;
  // At a frame end; `explicitEnd`: glFinish / glFlush (else a release, which ends a frame only
  // when something was drawn since the last one). Flushes the context's rendering.
  virtual void endFrame(GlContext& c, bool explicitEnd) = 0;
};

// Null when no inspection variable is set (or inspection is not built in).
std::unique_ptr<DebugOutput> createDebugOutput();

}  // namespace glint::gl
