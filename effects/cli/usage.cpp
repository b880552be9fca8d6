#include "effects/cli/usage.hpp"

#include <cstdio>
#include <vector>

#include "core/integrator.hpp"
#include "systems/reference/accuracy_method.hpp"
#include "systems/reference/accuracy_study.hpp"
#include "systems/reference/reference_problems.hpp"

namespace plume::cli {
namespace {

std::string problem_names() {
  std::string out;
  for (const ReferenceProblem& p : reference_problems()) {
    if (!out.empty()) out += ", ";
    out += p.name;
  }
  return out;
}

// Wrapped to the help text's column.
std::string method_names() {
  std::string out, line;
  for (const AccuracyMethod& m : accuracy_methods()) {
    if (line.size() + m.name.size() + 2 > 58) {
      out += line + ",\n                     ";
      line.clear();
    } else if (!line.empty()) {
      line += ", ";
    }
    line += m.name;
  }
  return out + line;
}

// "0.1,0.05,...".
std::string listed(const std::vector<double>& values) {
  std::string out;
  char text[32];
  for (double v : values) {
    std::snprintf(text, sizeof text, "%g", v);
    if (!out.empty()) out += ',';
    out += text;
  }
  return out;
}

}  // namespace

std::string usage_text() {
  return "Usage: plume simulate SCENE [options]\n"
         "       plume check SCENE\n"
         "       plume effects\n"
         "       plume accuracy [--problem NAME|all] [--method NAME|all] [--dt LIST] [--tol LIST]\n"
         "                      [--t-end T] [--tableau FILE.json] [--repeats N] [--csv FILE]\n"
         "                      [--plot FILE.png]\n"
         "       plume render [SCENE] [--out DIR] [--frames N | --duration S] [--fps F] [--size WxH]\n"
         "                    [--video FILE.mp4] [--contact-sheet FILE.png] [--threads T] [--seed S]\n"
         "                    [--force] [--springs] [--quality draft|final] [--frame-range A-B[xS]]\n"
         "                    [--resume FILE] [--checkpoint FILE] [--from-cache DIR] [--motion-blur N]\n"
         "       plume help | --help\n"
         "       plume --version\n"
         "\n"
         "simulate steps the effects of a scene file (JSON) and reports on them: a summary\n"
         "with each effect's live count and each phase's time, or what --hash and --dump ask for.\n"
         "check validates a scene and prints what simulate would build and step.\n"
         "effects lists the effect presets and their parameters with defaults.\n"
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
         "  --report-every K   at steps 0, K, 2K, ... print per effect the largest spring stretch\n"
         "                     (length / rest length), the mechanical energy and whether every\n"
         "                     position and velocity is finite\n"
         "  --cache DIR        write a particle cache of every effect: DIR/<effect>.<frame>.vdb\n"
         "                     (position, velocity, colour, alpha, size, age, id) at frames\n"
         "                     0, 1, 2, ... of --cache-every steps each\n"
         "  --cache-format F   vdb (OpenVDB points, Houdini; the default), ply (binary PLY,\n"
         "                     Blender) or vtk (VTK XML .vtp and a .pvd index, ParaView)\n"
         "  --cache-every K    steps per cached frame (default: one frame of the scene's fps)\n"
         "  --checkpoint FILE  write the whole state after the run, and on SIGTERM, SIGINT or\n"
         "                     SIGHUP at the next step boundary (then exit status 4)\n"
         "  --checkpoint-every K  with --checkpoint, rewrite it every K steps too\n"
         "  --resume FILE      continue the checkpoint FILE of the same scene and options:\n"
         "                     --steps N more steps (default: to the scene's end); with --cache,\n"
         "                     frames already on disk are kept\n"
         "\n"
         "render draws a scene off-screen (OSMesa point sprites) frame by frame into\n"
         "DIR/frame_0000.png, ...; with no SCENE, the built-in showcase (scenes/showcase.json).\n"
         "Existing files are not overwritten unless --force is given.\n"
         "  --out DIR          folder for the PNG frames (default frames)\n"
         "  --frames N         frames to render (default: the scene's duration or steps)\n"
         "  --duration S       seconds of scene time to render, instead of --frames\n"
         "  --fps F            frames per second of scene time (scene \"fps\")\n"
         "  --size WxH         image size in pixels (default 1280x720)\n"
         "  --video FILE.mp4   also encode an H.264 MP4 with the ffmpeg program\n"
         "  --contact-sheet FILE.png  a grid of 12 evenly spaced frames in one image\n"
         "  --threads T        worker threads, 0 for all cores (scene \"threads\")\n"
         "  --seed S           seed of the random numbers (scene \"seed\")\n"
         "  --force            overwrite existing frames, video and contact sheet\n"
         "  --springs          draw the springs of cloth and jello as lines over their surfaces\n"
         "  --quality Q        final (default): a float target, bloom and a filmic tone map;\n"
         "                     draft: 8-bit, light clipped at 1, no bloom, for quick previews\n"
         "  --motion-blur N    each frame the mean of N samples, the scene simulated 1/N of a\n"
         "                     frame before each (1 to 64; 1, the default, is no blur): costs\n"
         "                     N draws a frame\n"
         "  --frame-range A-B  render frames A to B of the clip only (A-BxS: every S-th), each\n"
         "                     the same PNG as in the whole clip; frames before A are simulated,\n"
         "                     not drawn\n"
         "  --resume FILE      start from a checkpoint at the end of a frame before A\n"
         "  --checkpoint FILE  write the state after the last frame, for the next range's --resume,\n"
         "                     and on SIGTERM or SIGINT at the next frame boundary, keeping the\n"
         "                     frames drawn (status 4)\n"
         "  --from-cache DIR   draw the frames from a plume simulate --cache DIR --cache-format ply\n"
         "                     run of the same scene, simulating nothing; each frame the same PNG\n"
         "                     (its cache frames must fall on the render's: --cache-every a\n"
         "                     divisor of the steps per frame)\n"
         "\n"
         "accuracy integrates reference problems with exact solutions and measures each\n"
         "method's max-norm error at t_end, its steps, rejected steps, derivative\n"
         "evaluations and time, and fits its order of convergence. Lists are comma-separated.\n"
         "  --problem NAMES    " + problem_names() + " (default all)\n"
         "  --method NAMES     " + method_names() + "\n"
         "                     (default all; bs32, dopri54 and odeint_dopri5 adapt their steps)\n"
         "  --dt LIST          fixed steps, rounded to end on t_end (default " + listed(StudyPlan{}.steps) + ")\n"
         "  --tol LIST         adaptive tolerances, absolute = relative (default " + listed(StudyPlan{}.tolerances) + ")\n"
         "  --t-end T          end time for every problem (default: each problem's own)\n"
         "  --tableau FILE     add a Butcher tableau {\"name\", \"c\", \"a\", \"b\", \"b_hat\"} as a method\n"
         "                     (and NAME_adaptive where it has b_hat)\n"
         "  --repeats N        time each run as the median of N (default " + std::to_string(StudyPlan{}.repeats) + ")\n"
         "  --csv FILE         write problem,method,dt,tol,steps,rejected,f_evals,error,seconds,stable\n"
         "  --plot FILE.png    draw the work-precision diagram (error against time) with gnuplot\n"
         "\n"
         "Exit status: 0 success, 1 runtime failure, 2 bad usage or bad input (a bad checkpoint\n"
         "included), 3 a simulation the numerical guard stopped, 4 a simulation stopped by a\n"
         "signal after writing its --checkpoint, 128 + n stopped by signal n.\n";
}

std::string version_text() { return "plume " PLUME_VERSION "\n"; }

}  // namespace plume::cli
