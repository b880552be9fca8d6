#include "effects/cli/usage.hpp"

#include "core/integrator.hpp"

namespace plume::cli {

std::string usage_text() {
  return "Usage: plume simulate SCENE [options]\n"
         "       plume help | --help\n"
         "       plume --version\n"
         "\n"
         "simulate steps the effects of a scene file (JSON) and reports on them: a short\n"
         "summary, or what --hash and --dump ask for.\n"
         "\n"
         "Options (each overrides the scene's setting):\n"
         "  --steps N          number of steps (scene \"steps\", default 240)\n"
         "  --threads T        worker threads, 0 for all cores (scene \"threads\")\n"
         "  --integrator NAME  one of " + integrator_names() + "\n"
         "  --dt S             step size in seconds (scene \"dt\", default 1/240)\n"
         "  --hash             print one line, state-hash: <16 hex digits>, of the final state\n"
         "  --dump FILE.csv    write the final state as CSV:\n"
         "                     step,time,effect,id,x,y,z,vx,vy,vz (id: the particle's serial)\n"
         "  --dump-every K     with --dump, write steps 0, K, 2K, ... and the last one\n"
         "\n"
         "Exit status: 0 success, 1 runtime failure, 2 bad usage or bad input.\n";
}

std::string version_text() { return "plume " PLUME_VERSION "\n"; }

}  // namespace plume::cli
