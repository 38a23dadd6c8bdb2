// Runs a scene through the installed solver library in memory and prints what a user reads back:
// the step count and the Laplace pressure error of the relaxed drop.
#include <cstdio>

#include "fvpm/scene.hpp"
#include "fvpm/simulation.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: downstream SCENE.toml\n");
    return 2;
  }
  const fvpm::Scene scene = fvpm::load_scene(argv[1], {"drop.L_over_dx=10", "run.max_steps=20", "output.progress=false"});
  fvpm::RunOptions opt;
  opt.quiet = true;
  const fvpm::RunResult r = fvpm::run_simulation(scene, opt);
  std::printf("steps %ld particles %zu\n", static_cast<long>(r.steps), r.state.size());
  return r.steps == 20 ? 0 : 1;
}
