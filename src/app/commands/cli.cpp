// The `haze` command line: its options (CLI11) and the dispatch to the commands. Split
// from main() so that the parser can be fuzzed without running a command.
#include "app/commands/cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "app/commands/commands.h"
#include "core/error.h"

namespace haze {

struct CommandLine::Impl {
  CLI::App app{"haze: a renderer for participating media by photon density estimation"};
  RenderArgs r;
  std::vector<std::string> defines, infoDefines, infoParams;
  std::string infoScene, infoIntegrator;
  bool infoStrict = false, pluginsMarkdown = false;
  DiffArgs diffArgs;
  MergeArgs mergeArgs;
  ConvertArgs convertArgs;
  SmokeArgs smokeArgs;
  CLI::App *render = nullptr, *info = nullptr, *diff = nullptr, *convert = nullptr,
           *smoke = nullptr, *plugins = nullptr, *merge = nullptr;
  Impl();
};

CommandLine::Impl::Impl() {
  app.require_subcommand(1);

  render = app.add_subcommand("render", "render a scene to an image");
  render->add_option("scene", r.scene, "scene file (Mitsuba 0.6 XML)")->required();
  render->add_option("-o,--output", r.outputs, "output image (.exr .pfm .hdr .png); repeatable")
      ->required();
  render->add_option("--spp", r.spp, "samples per pixel (overrides the sampler's sampleCount)");
  render->add_option("--time", r.time, "render in passes for this many seconds");
  render->add_option("--threads", r.threads, "worker threads (default: all cores)");
  render->add_option("--seed", r.seed, "random seed");
  render->add_option("--integrator", r.integrator, "replace the scene's integrator");
  render->add_option("-D", defines, "define $name for the scene file (name=value)");
  render->add_option("-P,--param", r.params,
                     "set an integrator parameter (name=value), replacing the scene's");
  render->add_option("--stats", r.statsFile, "write the summary as JSON");
  render->add_option("--max-memory", r.maxMemory,
                     "refuse renders estimated to need more (e.g. 4G, 512M; default: the "
                     "available memory less a margin)");
  render->add_option("--size", r.size,
                     "film size WIDTHxHEIGHT, replacing the scene's (a meter stays 1x1)");
  render->add_flag("-q,--quiet", r.quiet, "no progress or summary");
  render->add_flag("--strict", r.strict,
                   "parameters haze does not read are errors (default: warnings)");
  render->add_option("--checkpoint", r.checkpoint,
                     "write the render's state to this file every --checkpoint-every seconds "
                     "and at the end (atomically: a killed render loses at most one interval)");
  render->add_option("--checkpoint-every", r.checkpointEvery,
                     "seconds between checkpoints (default 300; 0: after every round)");
  render->add_option("--resume", r.resume,
                     "continue the render saved in this checkpoint (the same scene and "
                     "settings; it goes on checkpointing there unless --checkpoint says where)");
  render->add_option("--preview", r.preview,
                     "an image (.png .exr ...) rewritten at every checkpoint");
  render->add_flag("--mpi-photons", r.mpiPhotons,
                   "under MPI, the ranks trace each pass's photons together and split its "
                   "pixels (for passes of very many photons) instead of rendering a pass each");
  render->add_option("--passes", r.passes,
                     "render only the passes FIRST to FIRST+COUNT-1 (FIRST:COUNT), with the "
                     "seeds and radii of a whole render's; merge the parts with haze merge");

  info = app.add_subcommand("info", "print what a scene file loads");
  info->add_option("scene", infoScene, "scene file")->required();
  info->add_option("-D", infoDefines, "define $name (name=value)");
  info->add_option("--integrator", infoIntegrator, "replace the scene's integrator");
  info->add_option("-P,--param", infoParams, "set an integrator parameter (name=value)");
  info->add_flag("--strict", infoStrict, "parameters haze does not read are errors");

  plugins =
      app.add_subcommand("plugins", "list every Mitsuba plugin and parameter, with haze's status");
  plugins->add_flag("--markdown", pluginsMarkdown, "as the Markdown of docs/scene-format.md");

  diff = app.add_subcommand("diff", "compare an image with a reference (RMSE, relMSE, bias)");
  diff->add_option("image", diffArgs.image, "image to judge")->required();
  diff->add_option("reference", diffArgs.reference, "reference image of the same size")->required();
  diff->add_option("--mask", diffArgs.mask,
                   "image of the same size; only pixels with a channel > 0 count");
  diff->add_option("--json", diffArgs.jsonFile, "write the figures as JSON");
  diff->add_option("--error-image", diffArgs.errorImage,
                   "write a false-colour picture of each pixel's relative squared error (log "
                   "scale, 1e-4 black to 1 white)");
  merge = app.add_subcommand(
      "merge", "add partial renders of one scene (haze render --passes) into one image");
  merge
      ->add_option("parts", mergeArgs.inputs,
                   "the parts: .exr images haze wrote, or checkpoint files (bit-exact)")
      ->required();
  merge->add_option("-o,--output", mergeArgs.outputs, "merged image; repeatable")->required();
  merge->add_option("--checkpoint", mergeArgs.checkpoint,
                    "also write the merged render's checkpoint (parts given as checkpoints)");
  convert = app.add_subcommand("convert", "convert an image (e.g. .pfm or .exr to .png)");
  convert->add_option("input", convertArgs.input, "image to read")->required();
  convert->add_option("output", convertArgs.output, "image to write (.exr .pfm .hdr .png)")
      ->required();
  convert->add_option("--exposure", convertArgs.exposure, "scale by 2^EV first (default 0)");

  smoke = app.add_subcommand("smoke", "simulate a rising smoke plume into a .vol or .vdb grid");
  smoke->add_option("output", smokeArgs.output, "output .vol or .vdb file")->required();
  smoke->add_option("--res", smokeArgs.resolution, "cells across (8..256; default 48)");
  smoke->add_option("--steps", smokeArgs.steps, "simulation steps (default 110)");
  smoke->add_option("--seed", smokeArgs.seed, "the source's swirl");
}

CommandLine::CommandLine() : impl_(std::make_unique<Impl>()) {}
CommandLine::~CommandLine() = default;

std::optional<int> CommandLine::parse(int argc, const char* const* argv) {
  CLI::App& app = impl_->app;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "haze: %s\n", e.what());
    return 2;
  }
  return std::nullopt;
}

int CommandLine::run() {
  Impl& c = *impl_;
  try {
    if (*c.smoke) return runSmoke(c.smokeArgs);
    if (*c.render) {
      for (const auto& d : c.defines) addDefine(c.r.defines, d);
      return runRender(c.r);
    }
    if (*c.diff) return runDiff(c.diffArgs);
    if (*c.merge) return runMerge(c.mergeArgs);
    if (*c.convert) return runConvert(c.convertArgs);
    std::map<std::string, std::string> defs;
    for (const auto& d : c.infoDefines) addDefine(defs, d);
    if (*c.plugins) return runPlugins(c.pluginsMarkdown);
    return runInfo(c.infoScene, defs, c.infoIntegrator, c.infoParams, c.infoStrict);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haze: internal error: %s\n", e.what());
    return 1;
  }
}

}  // namespace haze
