// The demo subcommands: argument parsing and calls into src/techniques, no rendering logic.
//   glint demo NAME -o out.png [--size WxH] [--depth N] [--frame N] [--eta X] [--cubemap DIR]
//              [--view NAME] [--stats]
//   glint demo --list
//   glint fresnel-plot [--eta X] -o plot.png [--size WxH]
#include <cstdio>
#include <string>

#include "cli.h"
#include "glint/pipeline.h"
#include "inspect_cli.h"
#include "io/png.h"
#include "techniques/demos.h"

namespace glint::cli {

namespace {

struct DemoArguments {
  CLI::App* demo = nullptr;
  CLI::App* plot = nullptr;
  std::string name;
  std::string output = "out.png";
  std::string size;
  bool list = false;
  techniques::DemoOptions options;
  InspectOptions inspect;
  std::string plotOutput = "fresnel.png";
  std::string plotSize;
  float plotEta = 1.5f;
};

DemoArguments& arguments() {
  static DemoArguments a;
  return a;
}

int writeResult(const techniques::DemoResult& result, const std::string& output) {
  auto written = io::writePng(output, result.image);
  if (!written) return fail(written.error().toString());
  std::fputs(result.report.c_str(), stdout);
  std::printf("%s\n", output.c_str());
  return 0;
}

}  // namespace

void registerDemoCommands(CLI::App& app) {
  DemoArguments& a = arguments();
  a.demo = app.add_subcommand("demo", "Render a technique demo (reflection, refraction, Fresnel, shading, textures)");
  a.demo->add_option("NAME", a.name, "Demo name (see --list)");
  a.demo->add_flag("--list", a.list, "List the demos with a description of each");
  a.demo->add_option("-o,--output", a.output, "Output PNG path")->capture_default_str();
  a.demo->add_option("--size", a.size, "Image size WxH (default 1280x720)");
  a.demo->add_option("--depth", a.options.depth, "recursive-mirrors: recursion depth")->check(CLI::Range(0, 64))->capture_default_str();
  a.demo->add_option("--frame", a.options.frame, "dynamic-envmap: animation frame")->check(CLI::NonNegativeNumber)->capture_default_str();
  a.demo->add_option("--eta", a.options.eta, "fresnel: refractive index of the glass")->check(CLI::Range(1.0001, 10.0))->capture_default_str();
  a.demo->add_option("--cubemap", a.options.cubeMapDir, "envmap: directory with px.png nx.png py.png ny.png pz.png nz.png");
  addInspectOptions(a.demo, a.inspect);

  a.plot = app.add_subcommand("fresnel-plot", "Plot Fresnel reflectance (Rs, Rp, mean, Schlick, error) against incidence angle");
  a.plot->add_option("--eta", a.plotEta, "Relative index n2 / n1 (below 1: from the denser side, with TIR)")
      ->check(CLI::Range(0.1, 10.0))
      ->capture_default_str();
  a.plot->add_option("-o,--output", a.plotOutput, "Output PNG path")->capture_default_str();
  a.plot->add_option("--size", a.plotSize, "Image size WxH (default 1280x720)");
}

int runDemoCommands() {
  DemoArguments& a = arguments();
  if (a.demo && a.demo->parsed()) {
    if (a.list || a.name.empty()) {
      for (const techniques::DemoInfo& d : techniques::demoList()) std::printf("%-18s %s\n", d.name, d.description);
      return a.list ? 0 : fail("demo: give a NAME (listed above)");
    }
    if (!a.size.empty() && !parseSize(a.size, &a.options.width, &a.options.height))
      return fail("--size: expected WxH with 1 <= W, H <= " + std::to_string(scene::kMaxOutputSide) + ", got '" + a.size + "'");
    if (std::string e = checkInspectOptions(a.inspect); !e.empty()) return fail(e);
    Device device;
    auto result = runDemoInspected(a.name, a.options, device, a.inspect);
    if (!result) return fail(result.error().toString());
    const int status = writeResult(*result, a.output);
    if (status == 0) printInspectStatistics(device, a.inspect, 1);
    return status;
  }
  if (a.plot && a.plot->parsed()) {
    techniques::DemoOptions options;
    options.eta = a.plotEta;
    if (!a.plotSize.empty() && !parseSize(a.plotSize, &options.width, &options.height))
      return fail("--size: expected WxH, got '" + a.plotSize + "'");
    Device device;
    return writeResult(techniques::renderFresnelPlot(options, device), a.plotOutput);
  }
  return -1;
}

}  // namespace glint::cli
