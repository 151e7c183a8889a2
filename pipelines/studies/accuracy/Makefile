# Accuracy against time (issue 8, first part): sweeps the knobs that trade accuracy for time and
# records, per run, wall time, peak memory and the error against a reference.
#
#   make -j2                     the default sweep, into out/ (the full sweep: one command; about
#                                25 min on the otherwise idle 2-core machine of 2026-12-19, one thread
#                                per run; 50 min on 2026-12-13, loaded and with two OpenMP threads per
#                                run oversubscribing the cores)
#   make -j2 QUICK=1             a small version (1k, 2k, 4k discs, 2 creep cases; 2 min 38 s from
#                                scratch on 2026-12-19; 8 min 46 s on 2026-12-21 under a load of 10,
#                                2 min 19 s of CPU); it writes the same out/ files (out/config.txt notes
#                                the settings, and a change gathers out/runs.csv again)
#   make -j2 PARTICLES="1000 4000 16000 45000 180000"   adds the 180k cell to the extrapolation
#                                (not run yet: 180k at 1e-2 took 13 min idle on 2026-12-12)
#   make -j2 PARTICLES="1000 4000 16000" RKC_EXTRA=45000:1e-2 FIT_TOLERANCE=1e-2 HEUN_RUNS="1000:1e-2 1000:1e-3"
#       SEED_PARTICLES="4000 16000" all ensemble
#                                the reduced sweep of 2026-12-21 (docs/accuracy.md): the 45k cell at
#                                the main job's step tolerance only, the extrapolation from the runs
#                                at that tolerance (43 min under a load of 8-13, 10 min of CPU)
#   make -j2 seeds              the packing scatter: the cell at SEED_PARTICLES (4k 16k 45k) on SEEDS
#                                (1..4) at SEED_TOLERANCE (1e-3): out/seed_scatter.txt (12 min idle)
#   make -j2 ensemble            the same runs as seed ensembles (ensemble.sh): the mean over the seeds
#                                per size, and the error of each mean and each single run against the
#                                finest ensemble's mean: out/ensemble.txt, out/ensemble_finest.txt
#                                (with SEED_PARTICLES="... 180000" SEEDS_180000="1 2": 2 x 15 min)
#   make -j2 REFERENCE=out/ensemble_finest.txt   the sweep's TBC errors against that mean instead of
#                                their own extrapolation
#   make clean
#
# What runs:
#   case tbc_cell       the TBC reference cell of the main job, `make -C pipelines/tbc reference-cell`
#                       (docs/conventions.md case 3, all four effects, mirror conditions, the 10 h
#                       reference cycle), with the main job's model: every variable of
#                       pipelines/tbc/defaults.mk (graded packing GRADING, creep stress and rotation,
#                       probe radius and fit, ...; the same file pipelines/tbc/Makefile reads, so the
#                       study follows its defaults; a 1k run's probes agree with make reference-cell's
#                       to 1e-13, 2026-12-21), through run_case.sh: every
#                       PARTICLES x TOLERANCES (and RKC_EXTRA, N:TOL pairs) with the RKC creep
#                       integrator (route implicit-rkc), and
#                       HEUN_RUNS with Heun's (route implicit-heun). Measured (measure.sh) at the cycle
#                       points A (end of heating) and D (back at 25 degC): the probes P1..P6 (sigma_xx
#                       as the main job's report gives it: recovered by a least-squares fit over the
#                       particles of the probe's layer; PROBE_RADIUS, PROBE_FIT_RADIUS), the
#                       WINDOWS (sigma_xx averaged over fixed boxes of one layer where the interior
#                       extremes sit) and the interior layer means (a fixed EDGE_MARGIN).
#                       Why windows, not the per-layer extremes of issue 8: the extreme of a per-particle
#                       field is the extreme of its packing noise and grows with the particle count
#                       (the BC max at D 1.11 / 1.34 / 1.82 / 1.98 GPa at 4k / 16k / 45k / 180k), so it
#                       has no converged value; a mean over a box of fixed physical size converges.
#                       Error (errors.awk): against the converged values, estimated by Richardson
#                       extrapolation in the mean particle radius r from the RKC runs at the tightest
#                       tolerance (q = q* + c r^p, one p fitted to all probes and windows by least
#                       squares), so the finest run carries its own size error; with 4 or more sizes the
#                       extrapolation from the finest 3 gives the reference's uncertainty.
#                       (FIT_TOLERANCE: the runs at that tolerance instead of the tightest.)
#   case tbc_cell_nogrowth, tbc_cell_nogrowth_vs_fem
#                       the FEM's variant (no oxide growth: FEM_CREEP_EFFECTS of defaults.mk; the rest
#                       the main job's) at FEM_PARTICLES x FEM_TOLERANCE (the main job's step
#                       tolerance), the runs `make -C pipelines/tbc fem-compare` makes for creep-stress,
#                       reported against the FEM's probes (FEM_OUT: pipelines/fem, made there when
#                       missing) by post report --fem. Errors against their own extrapolation
#                       (out/reference_fem.txt) as for tbc_cell, and against the FEM (error_fem: the
#                       report's fem.worst, the largest |ours - FEM| of sigma_xx and sigma_yy over
#                       P1..P6 over the FEM's largest |value| at A and at D, the larger of the two; the
#                       FEM has probes only, no windows). The _vs_fem rows carry error_fem as their
#                       error, so that the plot shows both. out/fem_table.md: post fem-table over them
#                       (every probe, A to D). The main variant grows the TGO, which the FEM does not:
#                       it has no FEM error.
#   case tensile_*, shear, relaxation
#                       the creep checks of pipelines/validation as a sweep: effects_validation study
#                       CASE particles=N tolerance=T for CREEP_CASES x CREEP_PARTICLES x
#                       CREEP_TOLERANCES (implicit, RKC); error: the case's max relative error of the
#                       gauge creep strain against theory (it includes the lattice's own discretisation
#                       error, which does not fall with the step). The same with the creep-accuracy
#                       model (route halo) for CREEP_HALO_CASES x CREEP_HALO_PARTICLES x CREEP_TOLERANCES.
#   explicit route      EXPLICIT_RUNS (CASE:N:STEP_TOL:RELAX_TOL, at EXPLICIT_OUTPUTS output times;
#                       60 discs: 250 discs at 10 outputs did not finish in 300 s): the same creep cases with every
#                       increment relaxed by dynamic relaxation (effects_validation study route=explicit,
#                       the equilibrium of simulate's [solver] type = "explicit" with effects) to the
#                       relaxation residual RELAX_TOL, against the implicit run of the same N, step
#                       tolerance and outputs; and case elastic_tension: simulate --elastic-check at
#                       ELASTIC_PARTICLES, dynamic relaxation to 1e-8 against the implicit solve, error
#                       of E against the target. (The TBC cell through the explicit route is not run:
#                       at 1k discs one elastic relaxation takes 3e4-1e5 steps, and the cycle has
#                       ~150 increments of several stages each.)
# Outputs: out/runs.csv (one row per run, columns in gather.sh), out/reference.txt (the extrapolated
# values and fitted orders), out/pareto.png (post pareto: error against wall time, log-log, one marker
# per route), out/table.md (recommended settings per accuracy class, convergence orders, the creep
# sweep), out/reference_fem.txt (the FEM variant's extrapolation), out/fem_table.md / .json (post
# fem-table), out/fem_converged.txt (the FEM variant's extrapolated and finest probe values against
# the FEM, fem_converged.sh), out/model.txt (the model variables: a change packs and runs again), out/runs/<name>/
# (one folder per TBC run), out/creep/ (one JSON per creep run).
#
# Variables: BIN (the tools), PARTICLES, TOLERANCES (creep step tolerances, loosest first),
# RKC_EXTRA (N:TOL pairs), HEUN_RUNS (N:TOL pairs), ELASTIC_PARTICLES, FIT_TOLERANCE, FEM_PARTICLES,
# FEM_TOLERANCE, FEM_OUT, the model variables of pipelines/tbc/defaults.mk (PROBE_RADIUS, GRADING,
# CREEP_STRESS, ...: give one to study another model; probe_min_count / window_min_count in runs.csv:
# the fewest particles behind a value; P6 at D holds few: the top coat there has turned to oxide), EDGE_MARGIN (m),
# WINDOWS (name:layer:x0,y0,x1,y1 in um), CREEP_CASES, CREEP_PARTICLES, CREEP_TOLERANCES,
# CREEP_HALO_CASES, CREEP_HALO_PARTICLES,
# EXPLICIT_RUNS, SEED, KEEP_RESULTS=1 (keep each run's results.h5, 150 MB at 45k; measure.sh needs
# it to measure again without a rerun).
# Timings are wall seconds of pack + simulate; runs side by side under make -j share the cores.
ROOT := $(abspath ../../..)
BIN  ?= $(ROOT)/build/bin
SEED ?= 1
EDGE_MARGIN ?= 2e-6
WINDOWS ?= BC_valley:BC:5,9.9,7,11.9 BC_peak_l:BC:0,19.5,1.5,21.5 BC_peak_r:BC:10.5,19.5,12,21.5 \
  TGO_valley:TGO:5,10.5,7,12.5 TGO_valley_top:TGO:5,15.8,7,17.8 TGO_peak_l:TGO:0,20.5,1.5,22.5 TGO_peak_r:TGO:10.5,20.5,12,22.5 \
  TC_valley:TC:5,17.5,7,19.5 TC_flank_l:TC:2,22,4,24 TC_flank_r:TC:8,22,10,24
QUICK ?=
ifeq ($(QUICK),1)
PARTICLES  ?= 1000 2000 4000
TOLERANCES ?= 3e-2 1e-2 1e-3 1e-4
RKC_EXTRA  ?=
HEUN_RUNS  ?= 1000:1e-2 1000:1e-3
ELASTIC_PARTICLES ?= 1000
CREEP_CASES ?= tensile_constant shear
CREEP_PARTICLES ?= 250 1000
CREEP_HALO_CASES ?= tensile_constant shear
CREEP_HALO_PARTICLES ?= 1000
CREEP_TOLERANCES ?= 1e-2 1e-3 1e-4
EXPLICIT_RUNS ?= tensile_constant:60:1e-2:1e-3
EXPLICIT_OUTPUTS ?= 2
else
PARTICLES  ?= 1000 4000 16000 45000
TOLERANCES ?= 3e-2 1e-2 1e-3 1e-4
RKC_EXTRA  ?=
HEUN_RUNS  ?= 1000:1e-2 1000:1e-3 4000:1e-2 4000:1e-3 16000:1e-2
ELASTIC_PARTICLES ?= 1000 4000
CREEP_CASES ?= tensile_constant tensile_linear tensile_cyclic tensile_n3 tensile_n5 shear relaxation
CREEP_PARTICLES ?= 250 1000 4000
CREEP_TOLERANCES ?= 1e-2 1e-3 1e-4
CREEP_HALO_CASES ?= $(CREEP_CASES)
CREEP_HALO_PARTICLES ?= 1000 4000 16000
EXPLICIT_RUNS ?= tensile_constant:60:1e-2:1e-2 tensile_constant:60:1e-2:1e-3 tensile_constant:60:1e-2:1e-4 shear:60:1e-2:1e-3
EXPLICIT_OUTPUTS ?= 2
endif
# The main job's model (pipelines/tbc/defaults.mk, the file pipelines/tbc/Makefile reads: graded
# packing, creep law, probe size, ...), passed to every run's scene (make_scene.sh reads them from
# the environment) and to pack. STEP_TOLERANCE there is the main job's setting (MAIN_TOLERANCE), the
# step tolerance of the FEM runs; each sweep run gives its own.
include $(ROOT)/pipelines/tbc/defaults.mk
export MODEL_VARIABLES $(MODEL_VARIABLES)
MAIN_TOLERANCE := $(STEP_TOLERANCE)
# The finite-element reference (pipelines/fem, no oxide growth, creep, the main job's PLANE): the
# runs of FEM_PARTICLES at FEM_TOLERANCE with the FEM's effects (FEM_CREEP_EFFECTS) and everything
# else of the main job, reported against its probes (post report --fem).
FEM_PARTICLES ?= $(PARTICLES)
FEM_TOLERANCE ?= $(MAIN_TOLERANCE)
FEM_OUT       ?= $(ROOT)/pipelines/fem/out
FEM_PROBES    := $(FEM_OUT)/creep$(if $(filter strain,$(PLANE)),-strain,)/fem_probes.json
export OPENBLAS_NUM_THREADS ?= 1
# One OpenMP thread per run as well: make -j2 runs two at a time on the two cores, and the bond
# kernel's threads (from 32,768 bonds on: 16k discs and more) would oversubscribe them, with
# libgomp's spinning waits making a run several times slower (scripts/run-tests.sh says the same).
export OMP_NUM_THREADS ?= 1
export OMP_WAIT_POLICY ?= passive

RUN_DIR := out/runs
rkc_name  = tbc-rkc-n$(1)-t$(2)
heun_name = tbc-heun-n$(1)-t$(2)
fem_name  = tbc-fem-n$(1)-t$(2)
RKC_RUNS  := $(foreach n,$(PARTICLES),$(foreach t,$(TOLERANCES),$(call rkc_name,$(n),$(t)))) \
             $(foreach r,$(RKC_EXTRA),$(call rkc_name,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r)))))
FEM_RUNS  := $(foreach n,$(FEM_PARTICLES),$(call fem_name,$(n),$(FEM_TOLERANCE)))
HEUN_NAMES := $(foreach r,$(HEUN_RUNS),$(call heun_name,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r)))))
REPORTS := $(foreach r,$(RKC_RUNS) $(HEUN_NAMES) $(FEM_RUNS),$(RUN_DIR)/$(r)/report.json)
MEASURES := $(REPORTS:report.json=measures.txt)
ELASTIC := $(foreach n,$(ELASTIC_PARTICLES),out/elastic/n$(n).json)
CREEP := $(foreach c,$(CREEP_CASES),$(foreach n,$(CREEP_PARTICLES),$(foreach t,$(CREEP_TOLERANCES),out/creep/$(c)-implicit-n$(n)-t$(t).json)))
# the same cases with the creep-accuracy model (route "halo": implicit, RKC, the halo-smoothed
# stress on Laguerre cells ending at the load centres; docs/effects.md, "Creep accuracy")
CREEP += $(foreach c,$(CREEP_HALO_CASES),$(foreach n,$(CREEP_HALO_PARTICLES),$(foreach t,$(CREEP_TOLERANCES),out/creep/$(c)-halo-n$(n)-t$(t).json)))
ex_w = $(word $(2),$(subst :, ,$(1)))
EXPLICIT := $(foreach r,$(EXPLICIT_RUNS),out/creep/$(call ex_w,$(r),1)-explicit-n$(call ex_w,$(r),2)-t$(call ex_w,$(r),3)-r$(call ex_w,$(r),4)-o$(EXPLICIT_OUTPUTS).json)
# the implicit run of each explicit one (same case, packing, step tolerance, output times)
TWINS := $(sort $(foreach r,$(EXPLICIT_RUNS),out/creep/$(call ex_w,$(r),1)-implicit-n$(call ex_w,$(r),2)-t$(call ex_w,$(r),3)-o$(EXPLICIT_OUTPUTS).json))

.PHONY: all clean seeds ensemble
all: out/runs.csv out/pareto.png out/table.md out/fem_table.md $(if $(FEM_RUNS),out/fem_converged.txt)

# the sweep's settings: a change (QUICK=1 and back, other PARTICLES, ...) gathers out/runs.csv again.
# Compared at parse time and rewritten only when they differ (no phony prerequisite: an unchanged
# sweep reruns nothing).
CONFIG = $(REFERENCE) | $(FIT_TOLERANCE) | $(PARTICLES) | $(TOLERANCES) | $(RKC_EXTRA) | $(FEM_PARTICLES) | $(FEM_TOLERANCE) | $(HEUN_RUNS) | $(ELASTIC_PARTICLES) | $(CREEP_CASES) | $(CREEP_PARTICLES) | $(CREEP_TOLERANCES) | $(CREEP_HALO_CASES) | $(CREEP_HALO_PARTICLES) | $(EXPLICIT_RUNS) | $(EXPLICIT_OUTPUTS) | $(PROBE_RADIUS) | $(EDGE_MARGIN) | $(WINDOWS)
differ = $(subst $(1),,$(2))$(subst $(2),,$(1))
ifneq ($(wildcard out/config.txt),)
  ifneq ($(call differ,$(strip $(file <out/config.txt)),$(strip $(CONFIG))),)
    $(file >out/config.txt,$(CONFIG))
  endif
endif
out/config.txt:
	@mkdir -p $(@D); echo '$(CONFIG)' > $@
# the model (the main job's variables): a change packs and runs everything again
MODEL = $(foreach v,$(MODEL_VARIABLES),$(v)=$($(v)))
ifneq ($(wildcard out/model.txt),)
  ifneq ($(call differ,$(strip $(file <out/model.txt)),$(strip $(MODEL))),)
    $(file >out/model.txt,$(MODEL))
  endif
endif
out/model.txt:
	@mkdir -p $(@D); echo '$(MODEL)' > $@

# --- packings, one per particle count (shared by the runs; their seconds count in each run's)
# (pack as pipelines/tbc packs the reference cell: --edges, --grading from the model)
PACK_MODEL = --edges $(EDGES) $(if $(GRADING),--grading $(GRADING),)
out/packings/n%/packing.h5 out/packings/n%/pack.json: out/model.txt | $(BIN)/pack
	@mkdir -p $(@D)
	$(BIN)/pack --reference-cell --particles $* --seed $(SEED) $(PACK_MODEL) -q -o $(@D)/packing.h5 --summary $(@D)/pack.json 2> $(@D)/log.pack \
	  || { cat $(@D)/log.pack; exit 1; }

# --- TBC runs: name tbc-<integrator>-n<N>-t<TOL>. run_case.sh writes report.json and measures.txt
# (one grouped rule). After a change of measure.sh only, a run whose results.h5 was kept
# (KEEP_RESULTS=1) is measured again without a rerun; else the case is run again.
define tbc_run
$(RUN_DIR)/$(1)/report.json $(RUN_DIR)/$(1)/measures.txt &: out/packings/n$(3)/packing.h5 out/model.txt run_case.sh measure.sh $(6) | $(BIN)/simulate
	@d=$(RUN_DIR)/$(1); if [ -f $$$$d/results.h5 ] && [ $$$$d/report.json -nt out/packings/n$(3)/packing.h5 ] && [ $$$$d/report.json -nt run_case.sh ]; then \
	  DIR=$$$$d BIN=$(BIN) WINDOWS="$(WINDOWS)" bash measure.sh && touch $$$$d/report.json $$$$d/measures.txt; \
	else DIR=$$$$d PACKING=out/packings/n$(3)/packing.h5 BIN=$(BIN) ROOT=$(ROOT) STEP_TOLERANCE=$(4) $(if $(5),EFFECTS=$(5)) FEM=$(6) \
	  INTEGRATOR=$(2) EDGE_MARGIN=$(EDGE_MARGIN) WINDOWS="$(WINDOWS)" PARTICLES=$(3) SEED=$(SEED) KEEP_RESULTS=$(KEEP_RESULTS) bash run_case.sh; fi
endef

$(foreach n,$(PARTICLES),$(foreach t,$(TOLERANCES),$(eval $(call tbc_run,$(call rkc_name,$(n),$(t)),rkc,$(n),$(t)))))
$(foreach r,$(filter-out $(foreach n,$(PARTICLES),$(foreach t,$(TOLERANCES),$(n):$(t))),$(RKC_EXTRA)),\
  $(eval $(call tbc_run,$(call rkc_name,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r)))),rkc,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r))))))
$(foreach n,$(FEM_PARTICLES),$(eval $(call tbc_run,$(call fem_name,$(n),$(FEM_TOLERANCE)),rkc,$(n),$(FEM_TOLERANCE),$(FEM_CREEP_EFFECTS),$(FEM_PROBES))))
# The FEM's probes, when missing (pipelines/fem, about 5-17 min of CalculiX); none of this
# Makefile's variables pass down (GRADING and OUT mean other things there).
$(FEM_PROBES):
	env -u MAKEFLAGS -u MFLAGS -u GRADING -u OUT -u SIZE $(MAKE) -C $(ROOT)/pipelines/fem creep PLANE=$(PLANE) OUT=$(abspath $(FEM_OUT))
.SECONDARY: $(FEM_PROBES)
$(foreach r,$(HEUN_RUNS),$(eval $(call tbc_run,$(call heun_name,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r)))),heun,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r))))))

# --- creep sweep against theory: effects_validation study, one JSON per run (name:
# CASE-ROUTE-nN-tTOL[-rRELAX][-oOUTPUTS]; outputs: the number of output times, default 10; each ends
# a creep step, and the explicit route relaxes at every one)
out/creep/%.json: | $(BIN)/effects_validation
	@mkdir -p $(@D)
	@set -e; n='$*'; c=$${n%%-*}; rest=$${n#*-}; route=$${rest%%-*}; rest=$${rest#*-n}; N=$${rest%%-t*}; rest=$${rest#*-t}; \
	  outs=10; case $$rest in *-o*) outs=$${rest##*-o}; rest=$${rest%-o*} ;; esac; \
	  tol=$${rest%%-r*}; rt=1e-8; case $$rest in *-r*) rt=$${rest#*-r} ;; esac; \
	  model=""; if [ "$$route" = halo ]; then route=implicit; model="stress_smoothing=halo stress_volume=laguerre centre_sides=1"; fi; \
	  /usr/bin/time -f '%M %e' -o $(@D)/$*.time $(BIN)/effects_validation study $$c particles=$$N tolerance=$$tol route=$$route \
	    relaxation_tolerance=$$rt outputs=$$outs $$model json=$@.tmp > $(@D)/log.$* 2>&1 || { cat $(@D)/log.$*; exit 1; }; \
	  mv $@.tmp $@; echo "creep: $* $$(awk '{ print $$2 " s" }' $(@D)/$*.time)"

out/elastic/n%.json out/elastic/packing-n%.h5 out/elastic/n%.time: | $(BIN)/pack $(BIN)/simulate
	@mkdir -p $(@D)
	$(BIN)/pack --width 1e-5 --height 1e-5 --particles $* --seed 21 -q -o $(@D)/packing-n$*.h5
	/usr/bin/time -f '%M %e' -o $(@D)/n$*.time $(BIN)/simulate -q \
	  --elastic-check $(@D)/packing-n$*.h5 --calibration $(ROOT)/data/calibration/rcp_s0.3.json --E 183e9 --nu 0.25 -o $(@D)/n$*.json \
	  2> $(@D)/log.n$* || { cat $(@D)/log.n$*; exit 1; }

# --- the table of all runs, the plot, the recommendations
# REFERENCE=FILE: the TBC runs' errors against a given reference ("ref key value" lines, e.g.
# out/ensemble_finest.txt of make ensemble) instead of the extrapolation from the sweep's own runs
REFERENCE ?=
# FIT_TOLERANCE=T: the extrapolation fits the RKC runs at step tolerance T (default: the tightest of
# the sweep), e.g. the main job's 1e-2 where only that tolerance reaches the finest size (RKC_EXTRA)
FIT_TOLERANCE ?=
# (with a REFERENCE, the seed ensembles of out/ensemble.txt join the table and the plot as routes
# implicit-rkc-mean-of-K)
ENSEMBLE ?= $(if $(REFERENCE),$(wildcard out/ensemble.txt))
out/runs.csv out/reference.txt out/reference_fem.txt &: $(MEASURES) $(ELASTIC) $(CREEP) $(TWINS) $(EXPLICIT) gather.sh errors.awk out/config.txt $(REFERENCE) $(ENSEMBLE)
	@FIT_TOLERANCE=$(FIT_TOLERANCE) RUNS="$(RKC_RUNS) $(HEUN_NAMES)" FEM_RUNS="$(FEM_RUNS)" REF_OUT_FEM=out/reference_fem.txt ELASTIC="$(ELASTIC)" CREEP="$(CREEP) $(TWINS) $(EXPLICIT)" REF_OUT=out/reference.txt \
	  REF_IN="$(REFERENCE)" ENSEMBLE="$(ENSEMBLE)" ENSEMBLE_TOLERANCE=$(SEED_TOLERANCE) bash gather.sh > out/runs.csv.tmp && mv out/runs.csv.tmp out/runs.csv
	@echo "runs: out/runs.csv ($$(($$(wc -l < out/runs.csv) - 1)) rows)"

out/pareto.png: out/runs.csv | $(BIN)/post
	$(BIN)/post -q pareto $< --title "Accuracy against time: TBC cell vs $(if $(REFERENCE),the finest seed-ensemble mean,extrapolation) and vs FEM (no growth)$(if $(CREEP),$(comma) creep vs theory)" -o $@

out/table.md: out/runs.csv recommend.sh
	@bash recommend.sh $< > $@.tmp && mv $@.tmp $@
	@cat $@

# does the lattice converge onto the FEM? The FEM variant's extrapolated probe values and its finest
# run (the last of FEM_PARTICLES) against the FEM's probes (fem_converged.sh)
out/fem_converged.txt: out/reference_fem.txt $(RUN_DIR)/$(lastword $(FEM_RUNS))/measures.txt $(FEM_PROBES) fem_converged.sh
	@REF_FEM=out/reference_fem.txt FINEST=$(RUN_DIR)/$(lastword $(FEM_RUNS))/measures.txt FEM_PROBES=$(FEM_PROBES) bash fem_converged.sh > $@.tmp && mv $@.tmp $@
	@echo "the converged lattice against the FEM: $@"; grep '^worst' $@

# the FEM runs side by side against the FEM (post fem-table: every probe, A to D)
out/fem_table.md out/fem_table.json &: $(foreach r,$(FEM_RUNS),$(RUN_DIR)/$(r)/report.json) | $(BIN)/post
	$(BIN)/post -q fem-table $(foreach r,$(FEM_RUNS),$(r)=$(RUN_DIR)/$(r)/report.json) -o out/fem_table.json 2> out/log.fem-table || { cat out/log.fem-table; exit 1; }

# --- packing scatter (make seeds): the cell at SEED_PARTICLES on each of SEEDS, step tolerance
# SEED_TOLERANCE; out/seed_scatter.txt gives, per size, the largest standard deviation over the seeds
# of a probe or window value (normalised as the errors are): what a single packing can resolve.
SEEDS ?= 1 2 3 4
SEED_PARTICLES ?= 4000 16000 45000
SEED_TOLERANCE ?= 1e-3
seed_name = tbc-rkc-n$(1)-t$(SEED_TOLERANCE)-s$(2)
# SEEDS_<N> (e.g. SEEDS_180000="1 2") gives one size its own seeds
seeds_of = $(or $(SEEDS_$(1)),$(SEEDS))
SEED_RUNS := $(foreach n,$(SEED_PARTICLES),$(foreach s,$(call seeds_of,$(n)),$(call seed_name,$(n),$(s))))
out/seeds/packings/n%/packing.h5 out/seeds/packings/n%/pack.json: out/model.txt | $(BIN)/pack
	@mkdir -p $(@D)
	$(BIN)/pack --reference-cell --particles $(word 1,$(subst -s, ,$*)) --seed $(word 2,$(subst -s, ,$*)) $(PACK_MODEL) -q -o $(@D)/packing.h5 \
	  --summary $(@D)/pack.json 2> $(@D)/log.pack || { cat $(@D)/log.pack; exit 1; }
define seed_run
out/seeds/$(call seed_name,$(1),$(2))/measures.txt: out/seeds/packings/n$(1)-s$(2)/packing.h5 out/model.txt run_case.sh measure.sh | $(BIN)/simulate
	@DIR=out/seeds/$(call seed_name,$(1),$(2)) PACKING=$$< BIN=$(BIN) ROOT=$(ROOT) STEP_TOLERANCE=$(SEED_TOLERANCE) \
	  INTEGRATOR=rkc EDGE_MARGIN=$(EDGE_MARGIN) WINDOWS="$(WINDOWS)" PARTICLES=$(1) SEED=$(2) bash run_case.sh
endef
$(foreach n,$(SEED_PARTICLES),$(foreach s,$(call seeds_of,$(n)),$(eval $(call seed_run,$(n),$(s)))))
out/seed_scatter.txt out/seeds/manifest.txt out/seeds/long.txt &: $(foreach r,$(SEED_RUNS),out/seeds/$(r)/measures.txt) seed_scatter.awk
	@for r in $(SEED_RUNS); do echo "$$r $$(echo $$r | sed 's/.*-n\([0-9]*\)-.*/\1/') $${r##*-s}"; done > out/seeds/manifest.txt
	@for r in $(SEED_RUNS); do awk -v r=$$r '{ print r, $$1, $$2 }' out/seeds/$$r/measures.txt; done > out/seeds/long.txt
	@awk -f seed_scatter.awk out/seeds/manifest.txt out/seeds/long.txt | sort -k2n > out/seed_scatter.txt.tmp \
	  && mv out/seed_scatter.txt.tmp out/seed_scatter.txt
	@cat out/seed_scatter.txt
seeds: out/seed_scatter.txt

# --- seed ensembles (make ensemble): the same seed runs averaged per size (ensemble.sh), and the
# error of each mean and of each single seed run against the finest ensemble's mean:
# out/ensemble.txt, out/ensemble_finest.txt (that mean, for REFERENCE=), out/ensemble_reference.txt.
out/ensemble.txt out/ensemble_reference.txt out/ensemble_finest.txt &: $(foreach r,$(SEED_RUNS),out/seeds/$(r)/measures.txt) ensemble.sh errors.awk
	@RUNS="$(SEED_RUNS)" REF_OUT=out/ensemble_reference.txt FINEST_OUT=out/ensemble_finest.txt bash ensemble.sh > out/ensemble.txt.tmp && mv out/ensemble.txt.tmp out/ensemble.txt
	@cat out/ensemble.txt
ensemble: out/ensemble.txt out/seed_scatter.txt

clean:
	rm -rf out
