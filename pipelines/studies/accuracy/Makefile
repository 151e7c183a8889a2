# Accuracy against time (issue 8, first part): sweeps the knobs that trade accuracy for time and
# records, per run, wall time, peak memory and the error against a reference.
#
#   make -j2                     the default sweep (about 15-20 min on 2 cores), into out/
#   make -j2 QUICK=1             a small version (1k and 4k discs; under 3 min)
#   make -j2 PARTICLES="1000 4000 16000 45000 180000"   adds the 180k cell (the reference moves there)
#   make clean
#
# What runs:
#   case tbc_cell       the TBC reference cell of pipelines/tbc (conventions.md case 3, all four effects,
#                       mirror conditions, the 10 h reference cycle) through run_case.sh: every
#                       PARTICLES x TOLERANCES with the RKC creep integrator (route implicit-rkc), and
#                       HEUN_RUNS with Heun's (route implicit-heun). Error: against the finest run
#                       (the last of PARTICLES at the last of TOLERANCES), see gather.sh.
#   case tensile_*, shear, relaxation
#                       the creep checks of pipelines/validation (effects_validation creep, fixed at
#                       1,000 discs and step tolerance 1e-3: it has no options); error against theory.
#   case elastic_tension  simulate --elastic-check at ELASTIC_PARTICLES: the explicit dynamic
#                       relaxation route (residual 1e-8) against the implicit one, error of E against
#                       the target (the effects refuse the explicit solver, so this is the only case
#                       where both routes run).
# Outputs: out/runs.csv (one row per run, columns in gather.sh), out/pareto.png (post pareto: error
# against wall time, log-log, one marker per route), out/table.md (recommended settings per accuracy
# class and the measured convergence orders), out/runs/<name>/ (one folder per TBC run).
#
# Variables: BIN (the tools), PARTICLES, TOLERANCES (creep step tolerances, loosest first),
# HEUN_RUNS (N:TOL pairs), ELASTIC_PARTICLES, PROBE_RADIUS (m, the probes' averaging radius),
# SEED, KEEP_RESULTS=1 (keep each run's results.h5, 150 MB at 45k).
# Timings are wall seconds of pack + simulate; runs side by side under make -j share the cores.
ROOT := $(abspath ../../..)
BIN  ?= $(ROOT)/build/bin
SEED ?= 1
PROBE_RADIUS ?= 5e-7
QUICK ?=
ifeq ($(QUICK),1)
PARTICLES  ?= 1000 4000
TOLERANCES ?= 3e-2 1e-2 1e-3 1e-4
HEUN_RUNS  ?= 1000:1e-2 1000:1e-3
ELASTIC_PARTICLES ?= 1000
VALIDATION ?=
else
PARTICLES  ?= 1000 4000 16000 45000
TOLERANCES ?= 3e-2 1e-2 1e-3 1e-4
HEUN_RUNS  ?= 1000:1e-2 1000:1e-3 4000:1e-2 4000:1e-3 16000:1e-2
ELASTIC_PARTICLES ?= 1000 4000
VALIDATION ?= creep
endif
export OPENBLAS_NUM_THREADS ?= 1

RUN_DIR := out/runs
rkc_name  = tbc-rkc-n$(1)-t$(2)
heun_name = tbc-heun-n$(1)-t$(2)
RKC_RUNS  := $(foreach n,$(PARTICLES),$(foreach t,$(TOLERANCES),$(call rkc_name,$(n),$(t))))
HEUN_NAMES := $(foreach r,$(HEUN_RUNS),$(call heun_name,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r)))))
REPORTS := $(foreach r,$(RKC_RUNS) $(HEUN_NAMES),$(RUN_DIR)/$(r)/report.json)
REFERENCE := $(call rkc_name,$(lastword $(PARTICLES)),$(lastword $(TOLERANCES)))
ELASTIC := $(foreach n,$(ELASTIC_PARTICLES),out/elastic/n$(n).json)
CREEP := $(if $(filter creep,$(VALIDATION)),out/validation/creep.json,)

.PHONY: all clean
all: out/runs.csv out/pareto.png out/table.md

# --- packings, one per particle count (shared by the runs; their seconds count in each run's)
out/packings/n%/packing.h5: | $(BIN)/pack
	@mkdir -p $(@D)
	$(BIN)/pack --reference-cell --particles $* --seed $(SEED) -q -o $@ --summary $(@D)/pack.json 2> $(@D)/log.pack \
	  || { cat $(@D)/log.pack; exit 1; }

# --- TBC runs: name tbc-<integrator>-n<N>-t<TOL>
define tbc_run
$(RUN_DIR)/$(1)/report.json: out/packings/n$(3)/packing.h5 run_case.sh | $(BIN)/simulate
	@DIR=$(RUN_DIR)/$(1) PACKING=out/packings/n$(3)/packing.h5 BIN=$(BIN) ROOT=$(ROOT) STEP_TOLERANCE=$(4) \
	  INTEGRATOR=$(2) PROBE_RADIUS=$(PROBE_RADIUS) PARTICLES=$(3) SEED=$(SEED) KEEP_RESULTS=$(KEEP_RESULTS) bash run_case.sh
endef
$(foreach n,$(PARTICLES),$(foreach t,$(TOLERANCES),$(eval $(call tbc_run,$(call rkc_name,$(n),$(t)),rkc,$(n),$(t)))))
$(foreach r,$(HEUN_RUNS),$(eval $(call tbc_run,$(call heun_name,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r)))),heun,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r))))))

# --- theory references: creep checks (fixed options) and the elastic explicit/implicit check
out/validation/creep.json: | $(BIN)/effects_validation
	@mkdir -p $(@D)
	/usr/bin/time -f '%M %e' -o $(@D)/creep.time $(BIN)/effects_validation creep $@.tmp \
	  > $(@D)/log.creep 2>&1 || { cat $(@D)/log.creep; exit 1; }
	@mv $@.tmp $@

out/elastic/n%.json: | $(BIN)/pack $(BIN)/simulate
	@mkdir -p $(@D)
	$(BIN)/pack --width 1e-5 --height 1e-5 --particles $* --seed 21 -q -o $(@D)/packing-n$*.h5
	/usr/bin/time -f '%M %e' -o $(@D)/n$*.time $(BIN)/simulate -q \
	  --elastic-check $(@D)/packing-n$*.h5 --calibration $(ROOT)/data/calibration/rcp_s0.3.json --E 183e9 --nu 0.25 -o $@ \
	  2> $(@D)/log.n$* || { cat $(@D)/log.n$*; exit 1; }

# --- the table of all runs, the plot, the recommendations
out/runs.csv: $(REPORTS) $(ELASTIC) $(CREEP) gather.sh flatten_json.awk
	@REFERENCE=$(REFERENCE) RUNS="$(RKC_RUNS) $(HEUN_NAMES)" ELASTIC="$(ELASTIC)" CREEP="$(CREEP)" bash gather.sh > $@.tmp && mv $@.tmp $@
	@echo "runs: $@ ($$(($$(wc -l < $@) - 1)) rows)"

out/pareto.png: out/runs.csv | $(BIN)/post
	$(BIN)/post -q pareto $< --title "Accuracy against time: TBC cell (error vs the finest run, not drawn) and theory checks" -o $@

out/table.md: out/runs.csv recommend.sh
	@bash recommend.sh $< > $@.tmp && mv $@.tmp $@
	@cat $@

clean:
	rm -rf out
