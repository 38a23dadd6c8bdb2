#pragma once
// A scene: everything a run needs to know, read from a TOML file and validated before anything
// is allocated. Every key is declared once, in the binding table in scene.cpp (key path, field,
// allowed range or choices, units, help); parsing, --set overrides, validation, to_toml() and
// the key reference are all driven by that table, so adding a key is one line there plus the
// member here. Defaults are the member initialisers below (the table reads them from Scene{}).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fvpm/errors.hpp"

namespace fvpm {

// Every message is one line: "SOURCE: key 'fluid.mu' = -1: must be >= 0 [Pa s]".
struct SceneError : InputError {
  using InputError::InputError;
};

struct Scene {
  std::string source;  // file name (or "<text>"), for messages only: not part of the scene

  struct Run {
    std::string name = "run";
    double t_end = 1.0;       // [s]
    double cfl = 0.4;
    int rk_stages = 2;        // 2 | 3
    long max_steps = 100000000;
    int threads = 0;          // 0 = OpenMP default
    bool operator==(const Run&) const = default;
  } run;

  struct Fluid {
    double rho0 = 1.0;   // [kg/m^3]
    double c0 = 10.0;    // [m/s]
    double gamma = 7.0;  // Tait exponent
    double mu = 0.0;     // [Pa s]
    double sigma = 1.0;  // [N/m]
    bool operator==(const Fluid&) const = default;
  } fluid;

  struct Kernel {
    double R_over_dx = 1.0;  // support radius / lattice spacing, in [0.75, 3]
    bool operator==(const Kernel&) const = default;
  } kernel;

  // Particle transport (shifting.hpp): 0 = Lagrangian, x_dot = u.
  struct Transport {
    double shift_speed = 0.0;  // [m/s]
    bool operator==(const Transport&) const = default;
  } transport;

  struct Ausm {
    double M_inf = 0.05;
    double K_p = 0.25;
    double K_u = 0.75;
    double sigma_p = 1.0;
    bool operator==(const Ausm&) const = default;
  } ausm;

  struct Drop {
    std::string shape = "square";  // square | circle | rectangle
    double L = 1.0;                // [m] side of the square, diameter of the circle, width of the rectangle
    double height = 0.0;           // [m] height of the rectangle (a bath); 0 = L
    int L_over_dx = 25;            // 4..400
    double centre_x = 0, centre_y = 0;  // [m]
    double jitter = 0.0;           // fraction of dx, [0, 0.45]
    unsigned seed = 1;
    // >= 0: the drop rests on wall `on_wall` (index into walls): the lattice is laid in the wall's
    // frame, centres at (k + 1/2) dx from the wall, the base centred on the foot point of
    // (centre_x, centre_y) on the wall (the centre's distance from the wall is not used).
    // -1: free drop centred at (centre_x, centre_y).
    int on_wall = -1;
    // Graded resolution of a drop on a wall (0 levels = uniform): level k = 1..coarsen_levels
    // replaces each aligned 2^k x 2^k block of lattice cells whose near edge lies farther than
    // coarsen_beyond 2^(k-1) from the body's axis (measured along the wall) by one particle of
    // spacing 2^k dx (setup.cpp make_drop_lattice). The time step stays that of the finest particles.
    // Blocks align with the lattice's first cell: a half bath on a symmetry line through the axis
    // (the impact case) is graded symmetrically; a whole bath only if the axis lies on a block edge.
    int coarsen_levels = 0;
    double coarsen_beyond = 0;  // [m]
    bool operator==(const Drop&) const = default;
  } drop;

  // Start from an earlier run's final.csv instead of a lattice, optionally deformed (paper eq. 21).
  struct Initial {
    std::string from;               // path of a final.csv; empty: the [drop] lattice
    std::string deform = "none";    // none | ellipse
    double e = 0.55;                // eq. (21) parameter, phi = e pi, in (0, 1)
    bool zero_velocity = true;      // start at rest
    bool operator==(const Initial&) const = default;
  } initial;

  struct Gravity {
    double g_x = 0, g_y = 0;  // [m/s^2]
    bool operator==(const Gravity&) const = default;
  } gravity;

  // One rigid disc (the cylinder of the impact case, docs/method.md 4.2); radius 0 = no body.
  struct Body {
    double radius = 0;                   // [m]
    double centre_x = 0, centre_y = 0;   // [m] initial centre
    double velocity_x = 0, velocity_y = 0;  // [m/s] initial (or prescribed) velocity
    double density = 0;                  // [kg/m^3] rho_s; 0 = prescribed motion
    std::string motion = "vertical";     // vertical | free (translation; no rotation)
    double theta_e = 90;                 // [deg] equilibrium contact angle on the body
    bool operator==(const Body&) const = default;
  } body;

  // A vertical mirror line x = symmetry.x (mirror.hpp): the scene models the side x > symmetry.x
  // of a mirror-symmetric flow, the other side is the mirror image (ghost particles). A body must be
  // centred on the line and move along it; only its half on the modelled side is modelled. With
  // `horizontal` also the line y = symmetry.y: the scene models the quarter x > x, y > y of a
  // doubly symmetric free drop (no body, no walls, no gravity), and reports the whole drop.
  struct Symmetry {
    bool enabled = false;
    double x = 0;             // [m]
    bool horizontal = false;  // needs enabled
    double y = 0;             // [m]
    bool operator==(const Symmetry&) const = default;
  } symmetry;

  struct WallSpec {
    double point_x = 0, point_y = 0;   // [m]
    double normal_x = 0, normal_y = 1; // into the fluid; any non-zero length
    double theta_e = 90;               // [deg], (0, 180)
    std::string kind = "no_slip";      // no_slip | free_slip (solids.hpp WallKind)
    bool operator==(const WallSpec&) const = default;
  };
  std::vector<WallSpec> walls;  // TOML array of tables [[wall]]; keys wall.N.<name>

  struct Output {
    int history_every = 10;  // [steps]
    int snapshots = 0;       // number of snapshots, evenly spaced in time
    std::string snapshot_format = "vtp";  // vtp (ParaView, listed in run.pvd) | csv (for plotting)
    bool progress = true;
    bool operator==(const Output&) const = default;
  } output;

  // Case measurements (probe.hpp), each off unless the scene has its [probe.NAME] section, whose
  // presence sets `enabled`: their history.csv columns and summary.json entries (docs/outputs.md).
  struct Probes {
    struct RayleighKeys {  // t_star: t over the Rayleigh period of the drop at step 0
      bool enabled = false;
      bool operator==(const RayleighKeys&) const = default;
    } rayleigh;
    struct CapillaryScaleKeys {  // KE_star, u_star: kinetic energy and speed in capillary units
      bool enabled = false;
      bool operator==(const CapillaryScaleKeys&) const = default;
    } capillary_scale;
    struct AtRestKeys {  // end the run once KE_star has stayed below a threshold (probe_at_rest.hpp)
      bool enabled = false;
      double KE_star = 1e-12;  // [-] the threshold on KE / (sigma P)
      double hold = 1.0;       // [s] how long it must hold without a break
      bool operator==(const AtRestKeys&) const = default;
    } at_rest;
    struct LaplacePressureKeys {  // eps_p, p_spread: the pressure against sigma / R
      bool enabled = false;
      bool operator==(const LaplacePressureKeys&) const = default;
    } laplace_pressure;
    struct ContactAngleKeys {  // the angle of the drop on wall drop.on_wall (contact_angle.hpp)
      bool enabled = false;
      double exclusion = 2.0;  // [dx] circle-fit points nearer the wall are left out
      bool operator==(const ContactAngleKeys&) const = default;
    } contact_angle;
    struct BodyWatchKeys {  // float/sink outcome of a dynamic body under gravity (body_watch.hpp)
      bool enabled = false;
      double sink_depth = 0;  // [m] the body's top this far below the undisturbed surface: sunk
      bool operator==(const BodyWatchKeys&) const = default;
    } body_watch;
    bool operator==(const Probes&) const = default;
  } probe;

  // The resolved scene as TOML, every key with a "# help [units]" comment. Parses back to an
  // identical Scene. Does not contain `source`, so the same scene hashes the same from anywhere.
  std::string to_toml() const;
  // FNV-1a 64 of to_toml() with run.threads at its default: identifies the resolved scene (all that
  // sets the numbers) in output provenance and checkpoints.
  std::uint64_t scene_hash() const;

  // Compares the scene itself; `source` (where it was read from) is ignored.
  bool operator==(const Scene& o) const;
};

// Reads and validates a scene file, then applies "key=value" overrides in order, then runs the
// cross-field checks. Throws SceneError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});

// One "--set" override, e.g. "fluid.mu=0.01", "output.progress=false", "run.name=\"a b\"",
// "wall.0.theta_e=110". Index == walls.size() appends a default wall first. The value is
// parsed by the key's kind and range-checked; cross-field checks are left to validate_scene().
void apply_override(Scene& scene, const std::string& key_eq_value);

// Range checks of every key plus the cross-field checks (wall normals non-zero, lattice
// coverage under jitter). load_scene/parse_scene call it; call it after apply_override.
void validate_scene(const Scene& scene);

// One entry of the key reference (for `fvpm keys` and README).
struct SceneKeyInfo {
  std::string key;      // "fluid.mu", walls as "wall.N.theta_e"
  std::string kind;     // real | integer | bool | string
  std::string allowed;  // ">= 0", "(0, 1]", "square | circle", ...
  std::string units;    // "" if dimensionless
  std::string help;
  std::string default_value;  // as written in TOML
};
std::vector<SceneKeyInfo> scene_keys();
// The key reference as aligned text, one key a line.
std::string scene_reference();

// FNV-1a 64-bit hash and its 16-digit hex form.
std::uint64_t fnv1a64(std::string_view text);
std::string hash_hex(std::uint64_t h);

}  // namespace fvpm
