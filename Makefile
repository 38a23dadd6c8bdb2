# Thin wrapper over CMake. Everything lands in build/.
BUILD ?= build
JOBS  ?= 2
CMAKE_FLAGS ?=

.PHONY: all deps configure build test verify regime regime-status report bench fuzz debug-compare docs clean

all: build

deps:
	@bash ci/install-deps --check || bash ci/install-deps

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# Unit tests plus the quick verification tier.
test: build
	@cd $(BUILD) && ctest --output-on-failure

# Full verification tier (~63 min on 2 cores; contact_angle ~29 min, vella_impact ~22 min): gates into
# build/verification/results.json, then the reports.
verify: build
	@status=0; $(BUILD)/fvpm_verify --tier full --out $(BUILD)/verification || status=$$?; \
	 bash reports/make-report $(BUILD)/verification $(BUILD)/reports || status=1; \
	 exit $$status

# The regime tier: the regime study (studies/regime/: the cylinder impact's critical F by
# bisection at R = 0.03 and W = 0.2, 0.36, 0.6, 1.0, the R = 0.2 bisections and bath-size check, the
# radius / resolution study and the R = 0.05 bisection; ~32 h of single-core solver time), plus the
# stability case's slow runs with its full tier (L/dx = 100, the impact's CFL scan; 20.5 min); gates
# into build/regime/results.json, figures into build/regime-report/. Stopped (Ctrl-C, SIGTERM) or
# killed, the same command continues every run from its checkpoint and reads back the finished ones.
# Where the solver runs go:
#   make regime                                       this machine, one run per core
#   make regime EXECUTOR="--executor slurm --partition P --time 2:00:00"   one Slurm job per run
# (fvpm_verify --help, "Solver processes"; studies/regime/README.md, "Running it").
EXECUTOR ?=
regime: build
	@status=0; $(BUILD)/fvpm_verify --tier regime $(EXECUTOR) --case regime --case stability --out $(BUILD)/regime || status=$$?; \
	 [ $$status -ge 128 ] && exit $$status; \
	 bash reports/make-report $(BUILD)/regime $(BUILD)/regime-report || status=1; \
	 exit $$status

# Where a running or stopped `make regime` stands: one line per solver run (verification/run-status).
regime-status:
	@bash verification/run-status $(BUILD)/regime $(BUILD)/fvpm

report:
	@bash reports/make-report $(BUILD)/verification $(BUILD)/reports

bench: build
	@mkdir -p $(BUILD)/bench
	@$(BUILD)/fvpm_bench --benchmark_out=$(BUILD)/bench/bench.json --benchmark_out_format=json \
	   --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# libFuzzer on the scene parser, the CSV readers and the checkpoint decoder (clang; not part of the
# tests). FUZZ_SECONDS per target.
FUZZ_SECONDS ?= 60
fuzz:
	@bash verification/fuzz/run-fuzz $(CURDIR) $(BUILD) $(FUZZ_SECONDS)

# Debug (-O0) against Release: the same short run, final.csv compared (ci/debug-vs-release; not in CI).
debug-compare: build
	@bash ci/debug-vs-release $(BUILD) $(BUILD)-debug

# docs/scenes.md from `fvpm keys` (docs/gen-scenes); commit the result.
docs: build
	@bash docs/gen-scenes $(BUILD)/fvpm > docs/scenes.md.tmp && mv docs/scenes.md.tmp docs/scenes.md

clean:
	@rm -rf $(BUILD) $(BUILD)-debug
