// The `fvpm` command. Exit codes (fvpm/errors.hpp): 0 ok, 2 bad input (scene, cloud, checkpoint,
// arguments), 3 a path that cannot be read or written, 4 unstable run, 5 stopped at the wall-time
// limit, 128 + N stopped by signal N, 1 an internal error (a bug).
#include <omp.h>

#include <cmath>
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cmd_check.hpp"
#include "cmd_run.hpp"
#include "failure.hpp"
#include "fvpm/errors.hpp"
#include "fvpm/checkpoint.hpp"
#include "fvpm/cloud_io.hpp"
#include "fvpm/geometry.hpp"
#include "fvpm/neighbours.hpp"
#include "fvpm/output.hpp"
#include "fvpm/run_info.hpp"
#include "fvpm/scene.hpp"
#include "fvpm/solids.hpp"

namespace {

using fvpm::exit_bad_input;
using fvpm::exit_ok;

// Bad command-line values; reported like bad file content (exit 2).
struct ArgError : fvpm::InputError {
  using fvpm::InputError::InputError;
};

std::vector<double> numbers(const std::string& option, const std::string& text, std::size_t count,
                            const char* form) {
  std::vector<double> v;
  std::size_t start = 0;
  for (;;) {
    const auto comma = text.find(',', start);
    const std::string f = text.substr(start, comma == std::string::npos ? comma : comma - start);
    std::size_t used = 0;
    double d = 0;
    try {
      d = std::stod(f, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != f.size() || !std::isfinite(d))
      throw ArgError(fmt::format("{} '{}': '{}' is not a finite number (expected {})", option, text, f, form));
    v.push_back(d);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != count)
    throw ArgError(fmt::format("{} '{}': {} numbers, expected {} ({})", option, text, v.size(), count, form));
  return v;
}

std::string g17(double d) { return fmt::format("{:.17g}", d); }

int cmd_info() {
  std::cout << fvpm::describe(fvpm::run_info());
  std::cout << fmt::format("OpenMP max threads: {} (processors: {})\n", omp_get_max_threads(), omp_get_num_procs());
  return exit_ok;
}

// Validates a checkpoint file and says what it holds (the scene hash to compare with `fvpm check`).
int cmd_checkpoint(const std::string& path) {
  try {
    const fvpm::Checkpoint c = fvpm::load_checkpoint(path);
    const fvpm::RunState& r = c.run;
    std::cout << fmt::format("{}: format {}, scene_hash {}, step {}, t {:.17g} s, {} particles, {} history rows, "
                             "{} snapshots\n",
                             path, fvpm::checkpoint_format_version, fvpm::hash_hex(c.scene_hash), r.step, r.t,
                             r.s.size(), r.history.size(), r.snapshots.size());
    return exit_ok;
  } catch (...) {
    return report_failure("checkpoint", path);
  }
}

int cmd_keys() {
  std::cout << fvpm::scene_reference();
  return exit_ok;
}

// --wall and --disc values as solids.
fvpm::Solids solids_of(const std::vector<std::string>& wall_args, const std::vector<std::string>& disc_args) {
  fvpm::Solids solids;
  for (const auto& w : wall_args) {
    const auto v = numbers("--wall", w, 4, "px,py,nx,ny");
    const fvpm::Vec2 n(v[2], v[3]);
    if (n.norm() == 0.0) throw ArgError(fmt::format("--wall '{}': normal must be non-zero", w));
    fvpm::Wall wall;
    wall.point = fvpm::Vec2(v[0], v[1]);
    wall.normal = n / n.norm();  // the geometry wants a unit normal
    solids.walls.push_back(wall);
  }
  for (const auto& d : disc_args) {
    const auto v = numbers("--disc", d, 3, "cx,cy,r");
    if (!(v[2] > 0)) throw ArgError(fmt::format("--disc '{}': radius must be > 0", d));
    fvpm::Disc disc;
    disc.centre = fvpm::Vec2(v[0], v[1]);
    disc.radius = v[2];
    solids.discs.push_back(disc);
  }
  return solids;
}

// The geometry table of a cloud: one row a particle, the totals as footer lines. Refuses a result
// that is not finite (a cloud whose scales overflow the arithmetic).
fvpm::CsvTable geometry_table(const fvpm::Cloud& c, const fvpm::Solids& solids, const std::string& cloud_path,
                              const std::string& argv_text) {
  fvpm::NeighbourList nbr;
  fvpm::Geometry g;
  fvpm::build_neighbours(c.x, c.y, c.R, nbr);
  fvpm::compute_geometry(c.x, c.y, c.R, solids, nbr, g);

  using K = fvpm::CsvTable::Kind;
  fvpm::CsvTable t;
  for (const auto& line : fvpm::provenance_lines(fvpm::run_info())) t.comment(line);
  t.comment("command: " + argv_text);
  t.comment(fmt::format("cloud: {} ({} particles)", cloud_path, c.size()));
  t.column("i", K::integer).column("x").column("y").column("R").column("V").column("Ex").column("Ey");
  t.column("sum_beta_x").column("sum_beta_y").column("free_surface", K::integer);
  t.column("solid_beta_x").column("solid_beta_y");

  const int N = static_cast<int>(c.size());
  const bool have_faces = static_cast<int>(g.solid_face_offset.size()) == N + 1;
  std::vector<fvpm::Vec2> solid_total(static_cast<std::size_t>(solids.count()), fvpm::Vec2::Zero());
  double volume = 0.0, closure = 0.0;
  for (int i = 0; i < N; ++i) {
    fvpm::Vec2 sb = fvpm::Vec2::Zero(), sf = fvpm::Vec2::Zero();
    for (int s = nbr.offset[i]; s < nbr.offset[i + 1]; ++s) sb += g.beta[s];
    if (have_faces)
      for (int f = g.solid_face_offset[i]; f < g.solid_face_offset[i + 1]; ++f) {
        sf += g.solid_faces[f].beta;
        solid_total[g.solid_faces[f].solid] += g.solid_faces[f].beta;
      }
    const double row[] = {double(i), c.x[i], c.y[i], c.R[i], g.V[i], g.E[i].x(), g.E[i].y(), sb.x(), sb.y(),
                          double(g.free_surface[i]), sf.x(), sf.y()};
    for (double v : row)
      if (!std::isfinite(v))
        throw fvpm::GeometryError(fmt::format("particle {} at ({}, {}), R = {}: its geometry is not finite (the "
                                              "cloud's lengths overflow the arithmetic)", i, c.x[i], c.y[i], c.R[i]));
    volume += g.V[i];
    // Closure sum_j beta_ij + sum_b beta_ib + E_i = 0 holds exactly; its residual is the check.
    closure = std::max(closure, (sb + sf + g.E[i]).norm());
    t.row(std::vector<double>(std::begin(row), std::end(row)));
  }
  t.footer("total_volume: " + g17(volume));
  for (std::size_t w = 0; w < solids.walls.size(); ++w)
    t.footer(fmt::format("wall.{}.total_beta: {},{}", w, g17(solid_total[w].x()), g17(solid_total[w].y())));
  for (std::size_t d = 0; d < solids.discs.size(); ++d) {
    const auto& b = solid_total[solids.walls.size() + d];
    t.footer(fmt::format("disc.{}.total_beta: {},{}", d, g17(b.x()), g17(b.y())));
  }
  t.footer("max_closure_residual: " + g17(closure));
  return t;
}

// Geometry of a given cloud: for checking compute_geometry against other codes or by hand.
int cmd_geometry(const std::string& cloud_path, const std::vector<std::string>& wall_args,
                 const std::vector<std::string>& disc_args, const std::string& out_path, const std::string& argv_text) {
  try {
    const fvpm::Solids solids = solids_of(wall_args, disc_args);
    const fvpm::Cloud c = fvpm::load_cloud_csv(cloud_path);
    fvpm::write_file_atomic(out_path, geometry_table(c, solids, cloud_path, argv_text).str());
    return exit_ok;
  } catch (...) {
    return report_failure("geometry", cloud_path);
  }
}

// A repeatable option taking one value per flag, so a positional after it stays positional.
void add_repeatable(CLI::App* cmd, const char* name, std::vector<std::string>& values, const char* help) {
  cmd->add_option(name, values, help)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

// The subcommands and the values their options fill.
struct Commands {
  CLI::App *info, *check, *keys, *checkpoint, *geometry, *run;
  std::string scene_path;
  std::vector<std::string> sets;
  std::string checkpoint_path;
  std::string cloud_path, out_path;
  std::vector<std::string> walls, discs;
  RunArgs run_args;
};

void add_geometry(CLI::App& app, Commands& c) {
  c.geometry = app.add_subcommand("geometry", "exact FVPM geometry of a particle cloud (CSV x,y,R)");
  c.geometry->add_option("cloud", c.cloud_path, "CSV with header; columns x, y, R in any order")->required();
  add_repeatable(c.geometry, "--wall", c.walls, "half-plane wall px,py,nx,ny (normal into the fluid; repeatable)");
  add_repeatable(c.geometry, "--disc", c.discs, "rigid disc cx,cy,r (repeatable)");
  c.geometry->add_option("--out", c.out_path, "output CSV")->required();
}

void add_run(CLI::App& app, Commands& c) {
  RunArgs& r = c.run_args;
  c.run = app.add_subcommand("run", "run a scene; outputs go to --out");
  c.run->add_option("scene", r.scene, "scene file (TOML)")->required();
  add_repeatable(c.run, "--set", r.sets, "override a key, e.g. --set drop.L_over_dx=50 (repeatable)");
  c.run->add_option("--out", r.out, "output folder")->required();
  c.run->add_flag("--quiet", r.quiet, "no progress line or timer table");
  c.run->add_option("--checkpoint-every", r.checkpoint_every, "write OUT/checkpoint.bin every N steps")
      ->check(CLI::PositiveNumber);
  c.run->add_option("--restart", r.restart, "continue from this checkpoint (of the same resolved scene)");
  c.run->add_option("--walltime", r.walltime, "stop with a checkpoint before this many wall-clock seconds (exit 5)")
      ->check(CLI::PositiveNumber);
  c.run->footer(
      "Exit codes: 0 done; 1 internal error (a bug); 2 bad input (scene, --set, cloud, checkpoint, arguments,\n"
      "a start the solver refuses; nothing written); 3 a path that cannot be read or written, or no memory;\n"
      "4 unstable; 5 stopped before --walltime; 130 SIGINT, 143 SIGTERM (128 + signal). On 5 and on a signal\n"
      "the step in progress is finished, OUT/checkpoint.bin and the outputs so far are written; continue\n"
      "with --restart OUT/checkpoint.bin. docs/outputs.md, \"Exit codes\".");
}

void add_commands(CLI::App& app, Commands& c) {
  app.require_subcommand(1);
  c.info = app.add_subcommand("info", "build and run information");
  c.check = app.add_subcommand("check", "validate a scene, print it resolved (TOML) with its cost estimate");
  c.check->add_option("scene", c.scene_path, "scene file (TOML)")->required();
  add_repeatable(c.check, "--set", c.sets, "override a key, e.g. --set fluid.mu=0.01 (repeatable)");
  c.check->footer(
      "Builds the initial state and its first stage as `fvpm run` would, and ends the TOML with '#' lines:\n"
      "the scene hash and an estimate (particles, first dt and its limit, steps, wall time). Exit codes: 0\n"
      "valid; 2 bad input (the scene, particles inside a solid, a bad initial.from cloud, an absurd time\n"
      "step); 3 a file that cannot be read; 4 unstable at the first stage.");
  c.keys = app.add_subcommand("keys", "list every scene key with its range, units and default");
  c.checkpoint = app.add_subcommand("checkpoint", "validate a checkpoint file and print what it holds");
  c.checkpoint->add_option("file", c.checkpoint_path, "checkpoint file (fvpm run --checkpoint-every, --walltime)")
      ->required();
  add_geometry(app, c);
  add_run(app, c);
}

int dispatch(const Commands& c, int argc, char** argv) {
  if (*c.info) return cmd_info();
  if (*c.check) return cmd_check(c.scene_path, c.sets);
  if (*c.keys) return cmd_keys();
  if (*c.checkpoint) return cmd_checkpoint(c.checkpoint_path);
  if (*c.geometry) {
    std::string argv_text;
    for (int k = 0; k < argc; ++k) argv_text += (k ? " " : "") + std::string(argv[k]);
    return cmd_geometry(c.cloud_path, c.walls, c.discs, c.out_path, argv_text);
  }
  if (*c.run) {
    RunArgs args = c.run_args;
    args.restart_given = c.run->count("--restart") > 0;
    return cmd_run(args);
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fvpm: 2D finite volume particle method with surface tension"};
  Commands commands;
  add_commands(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? exit_ok : exit_bad_input;
  }
  try {
    return dispatch(commands, argc, argv);
  } catch (...) {
    return report_failure("", "");
  }
}
