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
# `make -j` safe (docs/tools.md, "Parallel make"): one rule per file, grouped targets (&:) where one
# command makes several, one rule and one log per post product (log.post-vtk, log.post-map-A,
# log.post-map-A_tc, .., log.post-plot, log.post-plot_tc, log.post-temperature; their seconds in
# post-seconds/, summed into post.json), no phony prerequisite: a second `make` runs nothing. The map
# targets follow from CYCLES (points A..D, or A1..D1, A2.. as make_scene.sh names them); each map
# reads its time from <run>/points. The scene's variables are kept in <run>/scene.env (rewritten at
# parse time only when they change).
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
# sxx_{A,B,C,D}_tc.png (maps of sigma_xx, whole cell and top-coat zoom), with bond_failure in
# EFFECTS also cracks_{A,B,C,D}.png (sigma_xx with the broken bonds drawn over it), sxx_probes.png,
# sxx_probes_tc.png, temperature.png (histories), post.json (post's time: the sum of post-seconds/*),
# report.json and report.md (post report; docs/formats.md "Report"), scene.env, points, zoom, one log
# per stage and per post product. sem also labels.png,
# labels.json, labels_interfaces.csv, labels_overlay.png.
BIN        ?= ../../build/bin
PARTICLES  ?= 45000
SEED       ?= 1
IMAGE      ?= ../../data/sem/synthetic_tbc.png
PIXEL_SIZE ?= 5e-8
OUT        ?=
# The model's defaults (GRADING, EDGES, EFFECTS, PLANE, SOLVER, SYMMETRY, RIGHT, DWELL, CYCLES,
# PROBE_RADIUS, PROBE_FIT_RADIUS, STEP_TOLERANCE, CREEP_*, HEAT_FRAMES, DWELL_FRAMES, the FEM's
# effects): one file, which pipelines/studies/accuracy reads too.
include $(dir $(lastword $(MAKEFILE_LIST)))defaults.mk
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

ifneq ($(and $(OUT),$(filter fem-compare,$(MAKECMDGOALS)),$(filter reference-cell all,$(MAKECMDGOALS))),)
  $(error OUT=$(OUT) names one run's folder: make reference-cell and fem-compare in two calls)
endif

# `make -j` safety: every file has one rule; a command that makes several files is one grouped rule
# (&:, GNU make 4.3); every map, plot and the ParaView series is a rule of its own with its own log;
# no phony prerequisite (the scene's variables are compared at parse time, below).
.SECONDEXPANSION:
.PHONY: all sem reference-cell fem-compare clean
all: sem reference-cell
sem: $(SEM_DIR)/report.json
reference-cell: $(CELL_DIR)/report.json

# The run folders of this call and, for each, its geometry, effects, plane and report name: the
# fem-compare configurations take their effects and plane from their names (below).
fem_kind   = $(word 1,$(subst -, ,$(1)))
fem_plane  = $(word 2,$(subst -, ,$(1)))
fem_effects = $(if $(filter creep,$(call fem_kind,$(1))),$(FEM_CREEP_EFFECTS),$(FEM_ELASTIC_EFFECTS))
is_fem      = $(filter $(FEM_DIR)/%,$(1))
run_effects = $(if $(call is_fem,$(1)),$(call fem_effects,$(notdir $(1))),$(EFFECTS))
run_plane   = $(if $(call is_fem,$(1)),$(call fem_plane,$(notdir $(1))),$(PLANE))
run_name    = $(if $(call is_fem,$(1)),$(notdir $(FEM_DIR))/$(notdir $(1)),$(notdir $(1)))
run_geometry = $(if $(filter $(SEM_DIR),$(1)),sem,reference-cell)
RUN_DIRS   := $(sort $(SEM_DIR) $(filter-out $(FEM_DIR),$(CELL_DIR)) $(foreach c,$(FEM_CASES),$(FEM_DIR)/$(c)))

# --- geometry and packing (sem2mesh and pack each write several files: grouped targets)
$(SEM_DIR)/labels.png $(SEM_DIR)/labels.json $(SEM_DIR)/labels_interfaces.csv $(SEM_DIR)/labels_overlay.png &: $(IMAGE) $(BIN)/sem2mesh
	@mkdir -p $(@D)
	@$(call run,$(BIN)/sem2mesh $(IMAGE) --pixel-size $(PIXEL_SIZE) -o $(SEM_DIR)/labels.png,$(@D)/log.sem2mesh)

$(SEM_DIR)/packing.h5 $(SEM_DIR)/packing.vtp $(SEM_DIR)/pack.json &: $(SEM_DIR)/labels.png $(BIN)/pack
	@$(call run,$(BIN)/pack --mask-meta $(SEM_DIR)/labels.json --particles $(PARTICLES) --seed $(SEED) --edges $(EDGES) $(if $(GRADING),--grading $(GRADING),) \
	  -o $(SEM_DIR)/packing.h5 --vtp $(SEM_DIR)/packing.vtp --summary $(SEM_DIR)/pack.json,$(@D)/log.pack)

# The reference cell's packing (out/reference-cell, and fem-compare's one packing of all its runs).
define pack_cell
$(1)/packing.h5 $(1)/packing.vtp $(1)/pack.json &: $$(BIN)/pack
	@mkdir -p $(1)
	@$$(call run,$$(BIN)/pack --reference-cell --particles $$(PARTICLES) --seed $$(SEED) --edges $$(EDGES) $$(if $$(GRADING),--grading $$(GRADING),) \
	  -o $(1)/packing.h5 --vtp $(1)/packing.vtp --summary $(1)/pack.json,$(1)/log.pack)
endef
$(foreach d,$(sort $(CELL_DIR) $(FEM_DIR)),$(eval $(call pack_cell,$(d))))

# --- scene: make_scene.sh writes scene.toml, run.json, points and zoom (one grouped rule). What it
# reads from this Makefile is kept in <run>/scene.env: compared here, at parse time, with the
# variables of this call and rewritten only when they differ, so a changed variable reruns the scene
# and simulate, and an unchanged one reruns nothing (`make -q` exits 0). The rule touches scene.toml
# (make_scene.sh itself replaces it only when its text changes), so that make sees it up to date.
SCENE_TEMPLATE := $(ROOT)/data/scenes/tbc_cycle.toml.in
scene_env = ROOT=$(ROOT) EFFECTS=$(call run_effects,$(1)) PLANE=$(call run_plane,$(1)) SOLVER=$(SOLVER) SYMMETRY=$(SYMMETRY) RIGHT=$(RIGHT) \
            DWELL=$(DWELL) PROBE_RADIUS=$(PROBE_RADIUS) PROBE_FIT_RADIUS=$(PROBE_FIT_RADIUS) STEP_TOLERANCE=$(STEP_TOLERANCE) HEAT_FRAMES=$(HEAT_FRAMES) \
            DWELL_FRAMES=$(DWELL_FRAMES) PARTICLES=$(PARTICLES) SEED=$(SEED) EDGES=$(EDGES) GRADING=$(GRADING) CREEP_STRESS=$(CREEP_STRESS) \
            CREEP_CALIBRATION=$(CREEP_CALIBRATION) CREEP_ROTATION=$(CREEP_ROTATION) CYCLES=$(CYCLES) \
            DIR=$(1) GEOMETRY=$(call run_geometry,$(1)) NAME=$(call run_name,$(1))
differ = $(subst $(1),,$(2))$(subst $(2),,$(1))
$(foreach d,$(RUN_DIRS),$(if $(wildcard $(d)/scene.env),$(if $(call differ,$(strip $(file <$(d)/scene.env)),$(strip $(call scene_env,$(d)))),\
  $(file >$(d)/scene.env,$(call scene_env,$(d))))))
define scene
$(1)/scene.env:
	@mkdir -p $(1) && printf '%s\n' '$$(call scene_env,$(1))' > $$@
$(1)/scene.toml $(1)/run.json $(1)/points $(1)/zoom &: $(1)/scene.env $(1)/packing.h5 $(1)/pack.json make_scene.sh $$(SCENE_TEMPLATE) \
  $(if $(filter sem,$(call run_geometry,$(1))),$(1)/labels.json)
	@$$(call scene_env,$(1)) bash make_scene.sh && touch $(1)/scene.toml
endef
$(foreach d,$(RUN_DIRS),$(eval $(call scene,$(d))))

# --- simulate (simulate.json beside results.h5; a new run invalidates the report)
# Threads per run: the cores shared out among make's jobs (-jN: nproc / N; -j alone: one each; no
# -j: all), unless OPENBLAS_NUM_THREADS / OMP_NUM_THREADS are set. Otherwise two runs under make -j2
# on two cores would each start a BLAS thread per core. (MAKEFLAGS names -jN only in recipes.)
thread_env = jobs=$$(echo " $$MAKEFLAGS " | sed -n 's/.* -j\([0-9][0-9]*\) .*/\1/p'); \
  case " $$MAKEFLAGS " in *" -j "*) jobs=$$(nproc);; esac; \
  t=$$(( $$(nproc) / $${jobs:-1} )); [ "$$t" -ge 1 ] || t=1; \
  export OPENBLAS_NUM_THREADS=$${OPENBLAS_NUM_THREADS:-$$t} OMP_NUM_THREADS=$${OMP_NUM_THREADS:-$$t};
# A run stopped by Ctrl-C / SIGTERM (or killed) left results.checkpoint.h5: continue it, unless the
# scene or the packing changed since (simulate refuses the resume; then the run starts afresh).
%/results.h5 %/simulate.json: %/scene.toml %/packing.h5 $(BIN)/simulate
	@echo "simulate: $*/scene.toml (log: $*/log.simulate)"
	@rm -f $*/report.json $*/report.md
	@$(thread_env) if [ -f $*/results.checkpoint.h5 ] && $(BIN)/simulate --resume $*/results.checkpoint.h5 --summary $*/simulate.json 2> $*/log.simulate; then \
	  cat $*/log.simulate; \
	else \
	  $(call run,$(BIN)/simulate $*/scene.toml -o $*/results.h5 --summary $*/simulate.json,$*/log.simulate); \
	fi

# --- post: one rule per product, each with its log <run>/log.post-<product> and its time in
# <run>/post-seconds/<product>; post.json (post's time: the sum of them) once all are there.
# The cycle points' names follow from CYCLES alone (A..D, or A1..D1, A2.. for several cycles, as
# make_scene.sh names them), so make knows the maps without reading <run>/points; each map reads
# its point's time from <run>/points when it runs (and fails, naming the point, if it is not there).
POINTS := $(if $(filter 1,$(CYCLES)),A B C D,$(foreach k,$(shell seq $(CYCLES)),A$(k) B$(k) C$(k) D$(k)))
# With bond_failure among the effects, a crack map per point too (sigma_xx with the broken bonds).
crack_maps = $(if $(filter bond_failure,$(subst $(comma), ,$(call run_effects,$(1)))),$(foreach n,$(POINTS),cracks_$(n).png))
MAPS   := $(foreach n,$(POINTS),sxx_$(n).png sxx_$(n)_tc.png)
# $(call post_step,RUN,PRODUCT,COMMAND)
post_step = mkdir -p $(1)/post-seconds && t0=$(now) && { $(call run,$(3),$(1)/log.post-$(2)); } && \
            awk -v a=$$t0 -v b=$(now) 'BEGIN { printf "%.3f\n", b - a }' > $(1)/post-seconds/$(2)
# The time of point $(2) in $(1)/points.
point_time = $$(tr ',' '\n' < $(1)/points | sed -n 's/^$(2)=//p' | grep . || { echo "$(1)/points: no cycle point $(2)" >&2; exit 1; })

%/vtk/run.pvd: %/results.h5 %/packing.h5 $(BIN)/post
	@mkdir -p $(@D)
	@$(call post_step,$*,vtk,$(BIN)/post vtk $< --packing $*/packing.h5 -o $@)
define map_rules
%/sxx_$(1).png: %/results.h5 %/points $$(BIN)/post
	@$$(call post_step,$$*,map-$(1),$$(BIN)/post -q map $$< --field sxx --frame time=$$(call point_time,$$*,$(1)) -o $$@)
%/sxx_$(1)_tc.png: %/results.h5 %/points %/zoom $$(BIN)/post
	@$$(call post_step,$$*,map-$(1)_tc,$$(BIN)/post -q map $$< --field sxx --frame time=$$(call point_time,$$*,$(1)) --zoom $$$$(cat $$*/zoom) -o $$@)
%/cracks_$(1).png: %/results.h5 %/points %/packing.h5 $$(BIN)/post
	@$$(call post_step,$$*,cracks-$(1),$$(BIN)/post -q map $$< --field sxx --frame time=$$(call point_time,$$*,$(1)) --cracks --packing $$*/packing.h5 -o $$@)
endef
$(foreach n,$(POINTS),$(eval $(call map_rules,$(n))))
%/sxx_probes.png: %/results.h5 %/points $(BIN)/post
	@$(call post_step,$*,plot,$(BIN)/post plot $< --probes $(ALL_PROBES) --field sxx --cycle $$(cat $*/points) -o $@)
%/sxx_probes_tc.png: %/results.h5 %/points $(BIN)/post
	@$(call post_step,$*,plot_tc,$(BIN)/post plot $< --probes $(TC_PROBES) --field sxx --cycle $$(cat $*/points) -o $@)
# A run without effects (EFFECTS=) has no temperature, and no temperature.png.
%/temperature.png: %/results.h5 %/points $(BIN)/post
	@$(call post_step,$*,temperature,$(BIN)/post -q plot $< --temperature --cycle $$(cat $*/points) -o $@)
%/post.json: %/vtk/run.pvd %/sxx_probes.png %/sxx_probes_tc.png $(foreach m,$(MAPS),%/$(m)) $$(if $$(call run_effects,$$*),$$*/temperature.png) \
             $$(foreach m,$$(call crack_maps,$$*),$$*/$$(m))
	@cat $*/post-seconds/* | awk '{ s += $$1 } END { printf "{\"seconds\": %.3f}\n", s }' > $@

# Every product of every run named explicitly (no recipe here: the pattern rules above and below give
# it), so none is an intermediate file: one that is missing is made again, and none is deleted.
define products
$(1)/results.h5 $(1)/simulate.json: $(1)/scene.toml
$(1)/vtk/run.pvd $(1)/sxx_probes.png $(1)/sxx_probes_tc.png $(1)/temperature.png $(foreach m,$(MAPS) $(call crack_maps,$(1)),$(1)/$(m)): $(1)/results.h5
$(1)/post.json: $(1)/vtk/run.pvd
$(1)/report.json $(1)/report.md: $(1)/post.json
endef
$(foreach d,$(RUN_DIRS),$(eval $(call products,$(d))))

REPORT = $(BIN)/post report $(1)/results.h5 $(if $(filter $(SEM_DIR),$(1)),--stage sem2mesh=$(1)/labels.json,) \
         --stage pack=$(1)/pack.json --stage simulate=$(1)/simulate.json --stage post=$(1)/post.json \
         --packing $(1)/packing.h5 --run $(1)/run.json --times $$(cat $(1)/points) --title "TBC thermal cycle: $(notdir $(1))" $(2) -o $(1)/report.json
%/report.json %/report.md: %/post.json
	@$(call run,$(call REPORT,$*),$*/log.post-report)
	@echo "report: $*/report.md"

# --- the finite-element reference beside ours: one packing, a run per configuration KIND-PLANE (its
# effects and plane from the name; every other variable as given), its report with the FEM's probes
# of the same kind and plane, then the table of all of them.
fem_probes = $(FEM_OUT)/$(call fem_kind,$(1))$(if $(filter strain,$(call fem_plane,$(1))),-strain,)/fem_probes.json
$(foreach c,$(FEM_CASES),$(if $(and $(filter elastic creep,$(call fem_kind,$(c))),$(filter stress strain,$(call fem_plane,$(c))),$(filter 2,$(words $(subst -, ,$(c))))),,\
  $(error FEM_CASES: '$(c)': expected KIND-PLANE with KIND elastic or creep and PLANE stress or strain)))

fem-compare: $(FEM_DIR)/report.json
$(FEM_DIR)/%/packing.h5 $(FEM_DIR)/%/pack.json: $(FEM_DIR)/packing.h5 $(FEM_DIR)/pack.json
	@mkdir -p $(@D) && cp $(FEM_DIR)/pack.json $(@D)/pack.json && cp $(FEM_DIR)/packing.h5 $(@D)/packing.h5
# The FEM of one kind and plane (pipelines/fem), when its probes are missing; none of this
# Makefile's command-line variables pass down (GRADING and OUT mean other things there).
$(FEM_OUT)/%/fem_probes.json:
	env -u MAKEFLAGS -u MFLAGS -u GRADING -u OUT -u SIZE $(MAKE) -C ../fem $(firstword $(subst -, ,$*)) PLANE=$(if $(findstring -strain,$*),strain,stress) OUT=$(abspath $(FEM_OUT)) \
	  $(if $(FEM_SIZE),SIZE=$(FEM_SIZE),)
$(FEM_DIR)/%/report.json $(FEM_DIR)/%/report.md: $(FEM_DIR)/%/post.json $$(call fem_probes,$$*)
	@$(call run,$(call REPORT,$(FEM_DIR)/$*,--fem $(call fem_probes,$*)),$(FEM_DIR)/$*/log.post-report)
$(FEM_DIR)/report.json $(FEM_DIR)/report.md &: $(foreach c,$(FEM_CASES),$(FEM_DIR)/$(c)/report.json) $(BIN)/post
	@$(call run,$(BIN)/post fem-table $(foreach c,$(FEM_CASES),$(c)=$(FEM_DIR)/$(c)/report.json) -o $(FEM_DIR)/report.json,$(FEM_DIR)/log.post-fem-table)
	@echo "the reference cell against the FEM: $(FEM_DIR)/report.md"

# --- ParaView screenshot of the reference cell at A: screenshot.py under pvpython, offscreen (a private
# Xvfb without a display: scripts/xvfb-exec.sh); skipped, exit 0, where there is no pvpython
# (scripts/install-deps.sh --with-paraview)
PVPYTHON ?= $(firstword $(shell command -v pvpython 2>/dev/null) $(wildcard /opt/tbc-paraview/bin/pvpython))
XVFB_EXEC  = $(if $(DISPLAY),,../../scripts/xvfb-exec.sh)
.PHONY: screenshot
ifeq ($(strip $(PVPYTHON)),)
screenshot:
	@echo "screenshot: skipped: no pvpython (scripts/install-deps.sh --with-paraview, or PVPYTHON=/path/to/pvpython)"
else
screenshot: $(CELL_DIR)/post.json
	@$(XVFB_EXEC) $(PVPYTHON) screenshot.py $(CELL_DIR)/vtk/run.pvd \
	  --time $$(tr ',' '\n' < $(CELL_DIR)/points | sed -n 's/^A1\{0,1\}=//p') -o $(CELL_DIR)/paraview_sxx_A.png
endif

# The FEM's probes and fem-compare's copies of the packing are made by pattern rules: keep them.
.SECONDARY: $(foreach c,$(FEM_CASES),$(call fem_probes,$(c)) $(FEM_DIR)/$(c)/packing.h5 $(FEM_DIR)/$(c)/pack.json)

clean:
	rm -rf out
