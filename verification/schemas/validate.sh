#!/usr/bin/env bash
# The documented output schemas (docs/schemas/) hold for real outputs: summary.json of short runs
# that between them write every optional part (a drop on a wall, a body with gravity and the
# float/sink classifier, a restart, sigma = 0 and its null diagnostics), and results.json of
# `fvpm_verify --tier quick --case beta_closure`. Documents that break the schema must fail it,
# and fields the schemas do not name must pass (readers ignore them).
# Usage: validate.sh FVPM_BINARY SOURCE_DIR [FVPM_VERIFY_BINARY]  (default: fvpm_verify beside fvpm)
# Needs Python 3 with jsonschema (Debian: python3-jsonschema); without it the test is skipped (77).
set -u
fvpm=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); src=$(cd "$2" && pwd)
verify=${3:-$(dirname "$fvpm")/fvpm_verify}
python=${PYTHON:-python3}
if ! "$python" -c 'import jsonschema; jsonschema.Draft202012Validator' 2>/dev/null; then
  echo "SKIP: $python has no jsonschema with draft 2020-12 (Debian: apt-get install python3-jsonschema)"
  exit 77
fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
run() {  # run NAME SCENE ARGS...: a short run into $tmp/NAME
  local name=$1 scene=$2; shift 2
  if ! "$fvpm" run "$scene" --quiet --out "$tmp/$name" "$@" >"$tmp/$name.log" 2>&1; then
    echo "FAIL run $name:"; sed 's/^/  /' "$tmp/$name.log"; fail=1
  fi
}
laplace=$src/verification/cases/laplace/laplace.toml
run drop "$laplace" --set drop.L_over_dx=10 --set run.max_steps=30
run no_sigma "$laplace" --set drop.L_over_dx=10 --set run.max_steps=5 --set fluid.sigma=0
run on_wall "$src/examples/drop_on_wall.toml" --set run.max_steps=30
run impact "$src/examples/cylinder_impact.toml" --set run.max_steps=30
run restart "$laplace" --set drop.L_over_dx=10 --set run.max_steps=20 --checkpoint-every 10
run restart "$laplace" --set drop.L_over_dx=10 --set run.max_steps=20 --restart "$tmp/restart/checkpoint.bin"
if ! "$verify" --tier quick --case beta_closure --out "$tmp/verify" >"$tmp/verify.log" 2>&1; then
  echo "FAIL fvpm_verify --tier quick --case beta_closure:"; sed 's/^/  /' "$tmp/verify.log"; fail=1
fi

"$python" - "$src/docs/schemas" "$tmp" <<'PY' || fail=1
import copy, json, sys
from jsonschema import Draft202012Validator

schemas, tmp = sys.argv[1], sys.argv[2]
failures = 0
checks = 0

def load(path):
    with open(path) as f:
        return json.load(f)

def validator(name):
    schema = load(f"{schemas}/{name}")
    Draft202012Validator.check_schema(schema)  # the schema itself is valid draft 2020-12
    return Draft202012Validator(schema)

def expect(ok, what):
    global failures, checks
    checks += 1
    if not ok:
        failures += 1
        print(f"FAIL {what}")

def valid(v, doc, what):
    errors = sorted(v.iter_errors(doc), key=lambda e: list(e.path))
    for e in errors[:5]:
        print(f"  {what}: {'/'.join(map(str, e.path))}: {e.message}")
    expect(not errors, f"{what} does not match its schema")

def invalid(v, doc, what):
    expect(not v.is_valid(doc), f"{what} is accepted by the schema")

summary = validator("summary.schema.json")
results = validator("results.schema.json")

runs = {name: load(f"{tmp}/{name}/summary.json") for name in ("drop", "no_sigma", "on_wall", "impact", "restart")}
for name, doc in runs.items():
    valid(summary, doc, f"{name}/summary.json")
# Every optional part is exercised by some run.
expect("contact_angle" in runs["on_wall"]["final"] and "min_wall_distance" in runs["on_wall"]["final"],
       "on_wall/summary.json lacks final.contact_angle or final.min_wall_distance")
expect(all(k in runs["impact"] for k in ("body", "hydrostatic_datum", "impact")),
       "impact/summary.json lacks body, hydrostatic_datum or impact")
expect("restart" in runs["restart"], "restart/summary.json lacks restart")
expect(runs["no_sigma"]["final"]["KE_star"] is None, "no_sigma/summary.json: KE_star (KE / 0) is not null")

gates = load(f"{tmp}/verify/results.json")
valid(results, gates, "verify/results.json")
expect(len(gates) > 0 and all(g["case"] == "beta_closure" and g["tier"] == "quick" for g in gates),
       "verify/results.json: no beta_closure gates of the quick tier")
ran = {"case": "x", "gate": "ran", "value": None, "op": "", "threshold": None, "pass": False,
       "why": "an exception", "source": "harness", "tier": "quick", "revision": "0123456789ab",
       "source_hash": "0123456789abcdef", "build": "GCC 12.2.0 -O2 Release", "scenes": {}}
valid(results, [ran], "a failed 'ran' gate")

# Fields the schemas do not name are allowed everywhere.
doc = copy.deepcopy(runs["impact"])
doc["new_key"] = 1; doc["final"]["new_key"] = [1]; doc["timers"]["new_phase"] = 0.1; doc["impact"]["new_key"] = "x"
valid(summary, doc, "summary.json with added fields")
valid(results, [dict(gates[0], new_key={"a": 1})], "results.json with an added field")

# Broken documents fail.
def broken(doc, change):
    d = copy.deepcopy(doc)
    change(d)
    return d
base = runs["on_wall"]
for what, change in [
    ("summary.json without steps", lambda d: d.pop("steps")),
    ("summary.json with particles a string", lambda d: d.update(particles="100")),
    ("summary.json with a short scene hash", lambda d: d["scene"].update(hash="85bd")),
    ("summary.json with stop_reason 'done'", lambda d: d.update(stop_reason="done")),
    ("summary.json with a 3-component momentum", lambda d: d["final"].update(momentum=[0, 0, 0])),
    ("summary.json with a negative timer", lambda d: d["timers"].update(geometry=-1.0)),
    ("summary.json with contact_angle.fit_points 1.5", lambda d: d["final"]["contact_angle"].update(fit_points=1.5)),
    ("summary.json without final.mass", lambda d: d["final"].pop("mass")),
]:
    invalid(summary, broken(base, change), what)
invalid(summary, broken(runs["impact"], lambda d: d["impact"].update(outcome="sank")), "impact outcome 'sank'")
g = gates[0]
for what, bad in [
    ("a gate without tier", {k: v for k, v in g.items() if k != "tier"}),
    ("a gate with pass 'yes'", dict(g, **{"pass": "yes"})),
    ("a gate with op '=<'", dict(g, op="=<")),
    ("a gate with tier 'fast'", dict(g, tier="fast")),
    ("a passing gate with a null value", dict(g, value=None, **{"pass": True})),
    ("a gate with value a string", dict(g, value="1e-12")),
]:
    invalid(results, [bad], what)
invalid(results, g, "a gate that is not in an array")

print(f"schemas: {checks - failures} of {checks} checks passed")
sys.exit(1 if failures else 0)
PY
[ "$fail" -eq 0 ] && echo "schemas: all passed" || echo "schemas: FAILED"
exit "$fail"
