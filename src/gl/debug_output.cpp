// The drop-in's inspection outputs (see debug_output.h): a PixelTrace attached to the context's
// Device, framebuffer dumps and statistics, written at the end of each frame.
#include "gl/debug_output.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

#include "gl/context.h"
#include "inspect/dump.h"
#include "inspect/pixel_trace.h"
#include "inspect/statistics.h"

namespace glint::gl {

namespace {

// Frames of all contexts of the process, so dump names never collide.
std::atomic<int> framesEnded{0};

// Trace output shared by the contexts: the file is truncated once, at the first write.
std::mutex traceMutex;
FILE* traceFile = nullptr;
bool traceFileFailed = false;

void writeTrace(const std::string& text, const char* path) {
  std::lock_guard lock(traceMutex);
  FILE* out = stderr;
  if (path && *path) {
    if (!traceFile && !traceFileFailed) {
      traceFile = std::fopen(path, "w");
      if (!traceFile) {
        traceFileFailed = true;
        std::fprintf(stderr, "glint: GLINT_TRACE_FILE: cannot open '%s'; tracing to stderr\n", path);
      }
    }
    if (traceFile) out = traceFile;
  }
  std::fputs(text.c_str(), out);
  std::fflush(out);
}

class EnvironmentDebugOutput final : public DebugOutput {
 public:
  bool trace = false;
  int traceX = 0, traceY = 0;
  std::string traceFilePath;
  std::string dumpDirectory;
  bool stats = false;

  void attach(GlContext& c) override {
    if (stats) c.device->setDetailedStatistics(true);
    if (!trace) return;
    // A new default framebuffer gets a new trace (the trace follows one framebuffer: FBO
    // passes drawn on the way are not part of the pixel's history).
    if (!pixelTrace_ || traced_ != c.defaultFramebuffer.get()) {
      traced_ = c.defaultFramebuffer.get();
      pixelTrace_ = std::make_unique<inspect::PixelTrace>(traceX, traceY, traced_);
    }
    c.device->setObserver(pixelTrace_.get());
  }

  void endFrame(GlContext& c, bool explicitEnd) override {
    flushRendering(c);
    const Statistics& s = c.device->statistics();
    if (!explicitEnd && s.drawCalls == 0) return;
    const int frame = ++framesEnded;
    char header[64];
    std::snprintf(header, sizeof header, "glint: frame %d\n", frame);
    if (trace && pixelTrace_) {
      std::string text = header;
      if (traced_)
        text += inspect::formatTrace(*pixelTrace_, traced_);
      else
        text += "no framebuffer bound\n";
      writeTrace(text, traceFilePath.c_str());
      pixelTrace_->clear();
      c.device->setObserver(pixelTrace_.get());  // draw numbers restart with the frame
    }
    if (!dumpDirectory.empty() && c.defaultFramebuffer) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%04d", frame);
      auto written = inspect::dumpFramebuffer(*c.defaultFramebuffer, dumpDirectory + name);
      if (!written) std::fprintf(stderr, "glint: GLINT_DUMP: %s\n", written.error().toString().c_str());
    }
    if (stats) {
      std::string text = header + inspect::formatStatistics(s, 1);
      std::fputs(text.c_str(), stderr);
      std::fflush(stderr);
    }
    c.samplesPassedBeforeReset += s.pixelsWritten;  // occlusion queries span frames
    c.device->resetStatistics();
  }

 private:
  std::unique_ptr<inspect::PixelTrace> pixelTrace_;
  const glint::Framebuffer* traced_ = nullptr;
};

const char* environment(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

}  // namespace

std::unique_ptr<DebugOutput> createDebugOutput() {
  const char* pixel = environment("GLINT_TRACE_PIXEL");
  const char* dump = environment("GLINT_DUMP");
  const char* stats = environment("GLINT_STATS");
  if (!pixel && !dump && !stats) return nullptr;
  auto out = std::make_unique<EnvironmentDebugOutput>();
  if (pixel) {
    int x = 0, y = 0;
    char comma = 0, extra = 0;
    if (std::sscanf(pixel, "%d%c%d%c", &x, &comma, &y, &extra) == 3 && comma == ',' && x >= 0 && y >= 0) {
      out->trace = true;
      out->traceX = x;
      out->traceY = y;
      if (const char* file = environment("GLINT_TRACE_FILE")) out->traceFilePath = file;
    } else {
      std::fprintf(stderr, "glint: GLINT_TRACE_PIXEL: expected X,Y (window coordinates, y up), got '%s'; not tracing\n",
                   pixel);
    }
  }
  if (dump) out->dumpDirectory = dump;
  out->stats = stats && std::string(stats) != "0";
  if (!out->trace && out->dumpDirectory.empty() && !out->stats) return nullptr;
  return out;
}

}  // namespace glint::gl
