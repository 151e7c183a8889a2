# The main job: the TBC thermal cycle, chained by Make (files are the interfaces; issue 7).
#
# Two entry geometries, each through pack -> simulate -> post into out/<name>/:
#   make sem              the default SEM image (data/sem) -> sem2mesh -> pack -> ...
#   make reference-cell   the analytic reference cell (docs/conventions.md case 3) -> pack -> ...
#   make fem-compare      the reference cell against the finite-element reference (pipelines/fem):
#                         four runs on one packing, elastic and creep (no TGO growth, the FEM's
#                         variant) in plane stress and plane strain (FEM_CASES), each with its
#                         report beside the FEM (out/fem-compare/<case>/report.md), and the table of
#                         all of them at every cycle point: out/fem-compare/report.md / report.json
#                         (post fem-table; docs/accuracy.md). The FEM runs when its probes are
#                         missing (`make -C ../fem creep|elastic [PLANE=strain]`, minutes each).
# `make` (all) runs sem and reference-cell.
#
# Variables:
#   GRADING   pack --grading RATIO[,WIDTH] (discs RATIO times finer at the interfaces, blending to the
#             far-field size over WIDTH m; docs/graded_packing.md), both entries: the reference cell's
#             analytic interfaces, the SEM mask's BC/TGO, TGO/TC and BC/TC pixel edges (pores are not
#             interfaces). Default 2,1e-6 (twice finer at the interfaces, over 1 um: the FEM table of
#             docs/accuracy.md); GRADING= (empty) the uniform packing
#   PARTICLES (45000), SEED (1), EDGES (cut | walls: pack --edges), OUT (output folder name;
#   defaults sem and reference-cell), BIN (the tools), IMAGE and PIXEL_SIZE (sem entry)
#   EFFECTS   comma list (docs/effects.md), default all four; EFFECTS=thermal_expansion is the
#             elastic-thermal variant (constant moduli); EFFECTS= (empty) no effect (no thermal load)
#   PLANE     stress | strain (the scene's plane key: lattice calibrated to E/(1-nu^2), nu/(1-nu))
#   SOLVER    implicit | explicit (the effects run with the implicit solver only)
#   SYMMETRY  bc type of the bottom and left edges: mirror (default, exact) | symmetry; RIGHT: the right edge's,
#             mirror_coupled with SYMMETRY=mirror, else coupled
#   CYCLES    thermal cycles (1 default; N > 1: the cycle repeated N times, points A1..D1, A2.., the report
#             per cycle; docs/thermal_cycles.md): make reference-cell PARTICLES=4000 CYCLES=3 OUT=cycles3
#   DWELL     dwell [s] (36000 = the reference cycle); PROBE_RADIUS [m] (2.5e-7; at least 2.5 mean disc radii); PROBE_FIT_RADIUS [m] (the
#             fit that recovers the probe values; empty: three probe radii, at least eight disc radii); STEP_TOLERANCE
#             (1e-2, the time loop's error per creep step); HEAT_FRAMES (10 per ramp), DWELL_FRAMES (20)
#   CREEP_STRESS halo (default: the creep law reads the halo-smoothed stress on Laguerre cells,
#             docs/effects.md) | zhou (the paper's: each particle's own Zhou stress)
#   CREEP_ROTATION compatible (default: the beams' stress-free end rotations follow the creep strain's
#             rotation, docs/effects.md) | none (the paper's eq. 8). The paper's creep model:
#             CREEP_STRESS=zhou CREEP_ROTATION=none; with GRADING= the paper's set-up as a whole
#   CREEP_CALIBRATION none (default) | uniform_states (norton_creep stress_calibration: each
#             particle's reading corrected on uniform states of its own layer, docs/effects.md)
#   FEM_CASES fem-compare's configurations, KIND-PLANE with KIND elastic | creep and PLANE stress | strain
#             (default all four); FEM_OUT the FEM's output folder (../fem/out); FEM_SIZE its element size
#             [m] when it has to run (empty: pipelines/fem's default, 0.5 um)
#   make reference-cell PARTICLES=3000 OUT=small
#   make reference-cell EFFECTS=thermal_expansion,temperature_dependent_elasticity,norton_creep OUT=nogrowth
#
# Outputs in out/<name>/: packing.h5 + packing.vtp + pack.json (pack), scene.toml + run.json (the
# scene written by make_scene.sh from data/scenes/tbc_cycle.toml.in), results.h5 + simulate.json
# (simulate), vtk/run.pvd (ParaView, one .vtp per frame), sxx_{A,B,C,D}.png and
# sxx_{A,B,C,D}_tc.png (maps of sigma_xx, whole cell and top-coat zoom), with bond_failure in the
# scene also cracks_{A,B,C,D}.png (sigma_xx with the broken bonds drawn over it), sxx_probes.png,
# sxx_probes_tc.png, temperature.png (histories), post.json (post's time), report.json and
# report.md (post report; docs/formats.md "Report"), one log per stage. sem also labels.png,
# labels.json, labels_interfaces.csv, labels_overlay.png.
BIN        ?= ../../build/bin
PARTICLES  ?= 45000
SEED       ?= 1
EDGES      ?= cut
GRADING    ?= 2,1e-6
IMAGE      ?= ../../data/sem/synthetic_tbc.png
PIXEL_SIZE ?= 5e-8
OUT        ?=
EFFECTS    ?= thermal_expansion,temperature_dependent_elasticity,norton_creep,tgo_growth
PLANE      ?= stress
SOLVER     ?= implicit
SYMMETRY   ?= mirror
RIGHT      ?= $(if $(filter mirror,$(SYMMETRY)),mirror_coupled,coupled)
DWELL      ?= 36000
CYCLES     ?= 1
PROBE_RADIUS   ?= 2.5e-7
PROBE_FIT_RADIUS ?=
STEP_TOLERANCE ?= 1e-2
CREEP_STRESS ?= halo
CREEP_CALIBRATION ?= none
CREEP_ROTATION ?= compatible
HEAT_FRAMES    ?= 10
DWELL_FRAMES   ?= 20
FEM_CASES  ?= elastic-stress creep-stress elastic-strain creep-strain
FEM_OUT    ?= ../fem/out
FEM_SIZE   ?=
# OUT names the folder of the one geometry asked for (sem or reference-cell / fem-compare).
SEM_DIR    := out/sem
CELL_DIR   := out/reference-cell
ifneq ($(OUT),)
  ifneq ($(filter sem,$(MAKECMDGOALS)),)
    ifneq ($(filter-out sem clean,$(MAKECMDGOALS)),)
      $(error OUT=$(OUT) names one run's folder: make sem and the reference cell in two calls)
    endif
    SEM_DIR := out/$(OUT)
  else
    CELL_DIR := out/$(OUT)
  endif
endif
# (fem-compare only: with `make sem OUT=x` its packing rule would take out/x/packing.h5 from the SEM rule.)
FEM_DIR    := $(if $(and $(OUT),$(filter fem-compare,$(MAKECMDGOALS))),out/$(OUT),out/fem-compare)
ALL_PROBES := P1,P2,P3,P4,P5,P6
TC_PROBES  := P5,P6
ROOT       := $(abspath ../..)

# Run a tool with its stderr kept in a log, shown (and the recipe failed) on failure.
run = $(1) 2> $(2) || { cat $(2); exit 1; }; cat $(2)
# Seconds since the epoch, to the nanosecond.
now = $$(date +%s.%N)

.PHONY: all sem reference-cell fem-compare clean FORCE
all: sem reference-cell
sem: $(SEM_DIR)/report.json
reference-cell: $(CELL_DIR)/report.json

# --- geometry and packing
$(SEM_DIR)/labels.png: $(IMAGE) $(BIN)/sem2mesh
	@mkdir -p $(@D)
	@$(call run,$(BIN)/sem2mesh $(IMAGE) --pixel-size $(PIXEL_SIZE) -o $@,$(@D)/log.sem2mesh)

$(SEM_DIR)/packing.h5: $(SEM_DIR)/labels.png $(BIN)/pack
	@$(call run,$(BIN)/pack --mask-meta $(SEM_DIR)/labels.json --particles $(PARTICLES) --seed $(SEED) --edges $(EDGES) $(if $(GRADING),--grading $(GRADING),) -o $@ \
	  --vtp $(@D)/packing.vtp --summary $(@D)/pack.json,$(@D)/log.pack)

$(sort $(CELL_DIR)/packing.h5 $(FEM_DIR)/packing.h5): $(BIN)/pack
	@mkdir -p $(@D)
	@$(call run,$(BIN)/pack --reference-cell --particles $(PARTICLES) --seed $(SEED) --edges $(EDGES) $(if $(GRADING),--grading $(GRADING),) -o $@ \
	  --vtp $(@D)/packing.vtp --summary $(@D)/pack.json,$(@D)/log.pack)

# --- scene: rewritten on every make, replaced only when its text changes (a variable changed)
SCENE_ENV = ROOT=$(ROOT) EFFECTS=$(EFFECTS) PLANE=$(PLANE) SOLVER=$(SOLVER) SYMMETRY=$(SYMMETRY) RIGHT=$(RIGHT) \
            DWELL=$(DWELL) PROBE_RADIUS=$(PROBE_RADIUS) PROBE_FIT_RADIUS=$(PROBE_FIT_RADIUS) STEP_TOLERANCE=$(STEP_TOLERANCE) HEAT_FRAMES=$(HEAT_FRAMES) \
            DWELL_FRAMES=$(DWELL_FRAMES) PARTICLES=$(PARTICLES) SEED=$(SEED) EDGES=$(EDGES) GRADING=$(GRADING) CREEP_STRESS=$(CREEP_STRESS) \
            CREEP_CALIBRATION=$(CREEP_CALIBRATION) CREEP_ROTATION=$(CREEP_ROTATION) CYCLES=$(CYCLES)
$(CELL_DIR)/scene.toml: $(CELL_DIR)/packing.h5 FORCE
	@$(SCENE_ENV) DIR=$(@D) GEOMETRY=reference-cell NAME=$(notdir $(@D)) bash make_scene.sh
$(SEM_DIR)/scene.toml: $(SEM_DIR)/packing.h5 FORCE
	@$(SCENE_ENV) DIR=$(@D) GEOMETRY=sem NAME=$(notdir $(@D)) bash make_scene.sh

# --- simulate (make_scene.sh touches scene.toml only when it changed)
# A run stopped by Ctrl-C / SIGTERM (or killed) left results.checkpoint.h5: continue it, unless the
# scene or the packing changed since (simulate refuses the resume; then the run starts afresh).
%/results.h5: %/scene.toml %/packing.h5 $(BIN)/simulate
	@echo "simulate: $*/scene.toml (log: $*/log.simulate)"
	@if [ -f $*/results.checkpoint.h5 ] && $(BIN)/simulate --resume $*/results.checkpoint.h5 --summary $*/simulate.json 2> $*/log.simulate; then \
	  cat $*/log.simulate; \
	else \
	  $(call run,$(BIN)/simulate $*/scene.toml -o $@ --summary $*/simulate.json,$*/log.simulate); \
	fi

# --- post: ParaView series, maps at A..D (whole and top-coat zoom), probe histories, the report
%/post.json: %/results.h5 $(BIN)/post
	@rm -f $*/report.json
	@mkdir -p $*/vtk
	@t0=$(now); \
	 $(call run,$(BIN)/post vtk $< --packing $*/packing.h5 -o $*/vtk/run.pvd,$*/log.post-vtk) && \
	 for p in $$(tr ',' ' ' < $*/points); do n=$${p%%=*}; t=$${p#*=}; \
	   $(call run,$(BIN)/post -q map $< --field sxx --frame time=$$t -o $*/sxx_$$n.png,$*/log.post-map) && \
	   $(call run,$(BIN)/post -q map $< --field sxx --frame time=$$t --zoom $$(cat $*/zoom) -o $*/sxx_$${n}_tc.png,$*/log.post-map) || exit 1; \
	   if grep -q '^\[effects\.bond_failure\]' $*/scene.toml; then \
	     $(call run,$(BIN)/post -q map $< --field sxx --frame time=$$t --cracks --packing $*/packing.h5 -o $*/cracks_$$n.png,$*/log.post-map) || exit 1; fi; \
	 done && \
	 $(call run,$(BIN)/post plot $< --probes $(ALL_PROBES) --field sxx --cycle $$(cat $*/points) -o $*/sxx_probes.png,$*/log.post-plot) && \
	 $(call run,$(BIN)/post plot $< --probes $(TC_PROBES) --field sxx --cycle $$(cat $*/points) -o $*/sxx_probes_tc.png,$*/log.post-plot) && \
	 { if $(BIN)/post -q plot $< --temperature --cycle $$(cat $*/points) -o $*/temperature.png 2> $*/log.post-temperature; then :; \
	   else echo "post: no temperature plot (the run has no temperature)"; fi; } && \
	 awk -v a=$$t0 -v b=$(now) 'BEGIN { printf "{\"seconds\": %.3f}\n", b - a }' > $@

REPORT = $(BIN)/post report $(1)/results.h5 $(if $(filter $(SEM_DIR),$(1)),--stage sem2mesh=$(1)/labels.json,) \
         --stage pack=$(1)/pack.json --stage simulate=$(1)/simulate.json --stage post=$(1)/post.json \
         --packing $(1)/packing.h5 --run $(1)/run.json --times $$(cat $(1)/points) --title "TBC thermal cycle: $(notdir $(1))" $(2) -o $(1)/report.json
%/report.json: %/post.json
	@$(call run,$(call REPORT,$*),$*/log.post-report)
	@echo "report: $*/report.md"

# --- the finite-element reference beside ours: one packing, a run per configuration KIND-PLANE (its
# effects and plane from the name; every other variable as given), its report with the FEM's probes
# of the same kind and plane, then the table of all of them.
fem_kind   = $(word 1,$(subst -, ,$(1)))
fem_plane  = $(word 2,$(subst -, ,$(1)))
fem_probes = $(FEM_OUT)/$(call fem_kind,$(1))$(if $(filter strain,$(call fem_plane,$(1))),-strain,)/fem_probes.json
fem_effects = thermal_expansion,temperature_dependent_elasticity$(if $(filter creep,$(call fem_kind,$(1))),$(comma)norton_creep,)
comma := ,
$(foreach c,$(FEM_CASES),$(if $(and $(filter elastic creep,$(call fem_kind,$(c))),$(filter stress strain,$(call fem_plane,$(c))),$(filter 2,$(words $(subst -, ,$(c))))),,\
  $(error FEM_CASES: '$(c)': expected KIND-PLANE with KIND elastic or creep and PLANE stress or strain)))

fem-compare: $(FEM_DIR)/report.json
$(FEM_DIR)/%/packing.h5: $(FEM_DIR)/packing.h5
	@mkdir -p $(@D) && cp $(<D)/pack.json $(@D)/pack.json && cp $< $@
$(FEM_DIR)/%/scene.toml: $(FEM_DIR)/%/packing.h5 FORCE
	@$(SCENE_ENV) EFFECTS=$(call fem_effects,$*) PLANE=$(call fem_plane,$*) DIR=$(@D) GEOMETRY=reference-cell \
	  NAME=$(notdir $(FEM_DIR))/$* bash make_scene.sh
# The FEM of one kind and plane (pipelines/fem), when its probes are missing; none of this
# Makefile's command-line variables pass down (GRADING and OUT mean other things there).
$(FEM_OUT)/%/fem_probes.json:
	env -u MAKEFLAGS -u MFLAGS -u GRADING -u OUT -u SIZE $(MAKE) -C ../fem $(firstword $(subst -, ,$*)) PLANE=$(if $(findstring -strain,$*),strain,stress) OUT=$(abspath $(FEM_OUT)) \
	  $(if $(FEM_SIZE),SIZE=$(FEM_SIZE),)
.SECONDEXPANSION:
$(FEM_DIR)/%/report.json: $(FEM_DIR)/%/post.json $$(call fem_probes,$$*)
	@$(call run,$(call REPORT,$(FEM_DIR)/$*,--fem $(call fem_probes,$*)),$(FEM_DIR)/$*/log.post-report)
$(FEM_DIR)/report.json $(FEM_DIR)/report.md &: $(foreach c,$(FEM_CASES),$(FEM_DIR)/$(c)/report.json) $(BIN)/post
	@$(call run,$(BIN)/post fem-table $(foreach c,$(FEM_CASES),$(c)=$(FEM_DIR)/$(c)/report.json) -o $(FEM_DIR)/report.json,$(FEM_DIR)/log.post-fem-table)
	@echo "the reference cell against the FEM: $(FEM_DIR)/report.md"

# --- ParaView screenshot of the reference cell at A: screenshot.py under pvpython, offscreen (xvfb-run
# without a display); skipped, exit 0, where there is no pvpython (scripts/install-deps.sh --with-paraview)
PVPYTHON ?= $(firstword $(shell command -v pvpython 2>/dev/null) $(wildcard /opt/tbc-paraview/bin/pvpython))
XVFB_RUN   = $(if $(DISPLAY),,$(shell command -v xvfb-run 2>/dev/null))
.PHONY: screenshot
ifeq ($(strip $(PVPYTHON)),)
screenshot:
	@echo "screenshot: skipped: no pvpython (scripts/install-deps.sh --with-paraview, or PVPYTHON=/path/to/pvpython)"
else
screenshot: $(CELL_DIR)/post.json
	@$(if $(XVFB_RUN),$(XVFB_RUN) -a) $(PVPYTHON) screenshot.py $(CELL_DIR)/vtk/run.pvd \
	  --time $$(tr ',' '\n' < $(CELL_DIR)/points | sed -n 's/^A1\{0,1\}=//p') -o $(CELL_DIR)/paraview_sxx_A.png
endif

FORCE:
# Keep the results and the scene (intermediate files of pattern chains would be deleted).
.SECONDARY:

clean:
	rm -rf out
