#include "harness/cfl_scan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "fvpm/physics.hpp"
#include "fvpm/probe_body_watch.hpp"
#include "fvpm/simulation.hpp"

namespace fvpm::verify {

double CflScan::unstable_min() const {
  double u = std::numeric_limits<double>::infinity();
  for (const CflProbe& p : probes)
    if (!p.stable) u = std::min(u, p.cfl);
  return u;
}

double CflScan::stable_max() const {
  const double u = unstable_min();
  double s = 0;
  for (const CflProbe& p : probes)
    if (p.stable && p.cfl < u) s = std::max(s, p.cfl);
  return s;
}

CflProbe cfl_probe(const std::string& name, const Scene& base, double cfl) {
  Scene s = base;
  s.run.cfl = cfl;
  CflProbe p;
  p.cfl = cfl;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    RunOptions opt;  // in memory: only the outcome matters
    opt.quiet = true;
    const RunResult r = run_simulation(s, opt);
    p.steps = r.steps;
    p.t_final = r.t_final;
    p.outcome = body_outcome(r);
    p.stable = true;
  } catch (const InstabilityError& e) {
    p.diagnosis = e.what();
  }
  p.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string ended = !p.stable ? ": " + p.diagnosis
                            : s.body.radius > 0 ? ", " + p.outcome + " at t = " + std::to_string(p.t_final) + " s"
                                                : "";
  std::printf("  stability: CFL scan %s: CFL %.4f %s (%.1f s)%s\n", name.c_str(), cfl, p.stable ? "stable" : "UNSTABLE",
              p.wall_seconds, ended.c_str());
  std::fflush(stdout);
  return p;
}

CflScan scan_cfl(const std::string& name, const Scene& base, double margin, double cfl_max, int rounds,
                 const std::vector<CflProbe>& done) {
  CflScan scan{name, base.run.cfl, done};
  for (double c : {base.run.cfl, margin * base.run.cfl, cfl_max})
    if (std::none_of(done.begin(), done.end(), [c](const CflProbe& p) { return std::abs(p.cfl - c) <= 1e-12 * c; }))
      scan.probes.push_back(cfl_probe(name, base, c));
  for (int k = 0; k < rounds && scan.unstable_min() <= cfl_max; ++k) {
    const double lo = scan.stable_max(), hi = scan.unstable_min();
    if (lo <= 0) break;  // the default itself is unstable: nothing to bisect
    scan.probes.push_back(cfl_probe(name, base, 0.5 * (lo + hi)));
  }
  return scan;
}

}  // namespace fvpm::verify
