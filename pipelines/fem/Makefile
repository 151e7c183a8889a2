# The finite-element reference of the analytic TBC cell (docs/conventions.md, reference case 3;
# issue 7). post fem-deck writes a CalculiX deck, ccx runs it, post fem-probes extracts the probe
# histories; a mesh refinement (post fem-convergence) shows that the probe values are converged. No
# TGO growth: the finite-element reference is the no-growth variant. Method and results:
# docs/fem_reference.md.
#
#   make                  creep + elastic probes at SIZE, and both refinement studies
#   make creep            out/creep/fem_probes.json          (thermal expansion + Norton creep)
#   make elastic          out/elastic/fem_probes.json        (creep off: every stress back to 0 at D)
#   make convergence      out/{creep,elastic}/convergence.json
#   make timestep         out/creep/timestep.json: CETOL/RAMP against CETOL_FINE/RAMP_FINE at TSIZE
#   make PLANE=strain     the same in plane strain (out/creep-strain, out/elastic-strain)
#
# Variables: BIN (tools), CCX (CalculiX), THREADS (ccx threads), MATERIALS, SIZE (element size of the
# main result, m), SIZES / CREEP_SIZES (refinement meshes, m), CETOL and RAMP (creep time control),
# ELEMENT (quad8r, quad8, quad4), GRADING (rows towards the interfaces), OUT (output folder).
# `make -j2 THREADS=1` runs two ccx at once (better use of 2 cores than one ccx on 2 threads).
BIN         ?= ../../build/bin
CCX         ?= ccx
THREADS     ?= 2
MATERIALS   ?= ../../data/materials/tbc_paper.toml
PLANE       ?= stress
ELEMENT     ?= quad8r
SIZE        ?= 5e-7
SIZES       ?= 1e-6 5e-7 2.5e-7 1.25e-7
GRADING     ?= 0.75
CREEP_SIZES ?= 1e-6 5e-7 2.5e-7
CETOL       ?= 1e-4
RAMP        ?= 10
CETOL_FINE  ?= 1e-5
RAMP_FINE   ?= 2
TSIZE       ?= 1e-6
OUT         ?= out
# Probes P1..P6, and two far from the interfaces (valley column, deep in the BC and high in the TC)
# for the flat-trilayer estimate.
PROBES      ?= reference,FBC:6e-6:2e-6,FTC:6e-6:34e-6
SUFFIX      := $(if $(filter strain,$(PLANE)),-strain,)
CREEP_DIR   := $(OUT)/creep$(SUFFIX)
ELASTIC_DIR := $(OUT)/elastic$(SUFFIX)
DECK_FLAGS  := --reference-cell --materials $(MATERIALS) --plane $(PLANE) --element $(ELEMENT) --grading $(GRADING) \
               --probes $(PROBES)

# Run a command with its stderr kept in a log, shown (and the recipe failed) on failure.
run = $(1) 2> $(2) || { cat $(2); exit 1; }; cat $(2)

.PHONY: all creep elastic convergence timestep clean
all: creep elastic convergence timestep
creep: $(CREEP_DIR)/fem_probes.json
elastic: $(ELASTIC_DIR)/fem_probes.json
convergence: $(CREEP_DIR)/convergence.json $(ELASTIC_DIR)/convergence.json
timestep: $(CREEP_DIR)/timestep.json

# A deck is rewritten when the materials file changes, not when post is rebuilt or flags change
# (a creep run takes minutes): after changing libs/fem or a variable, `make clean` (or OUT=) first.
$(ELASTIC_DIR)/h%/cell.inp: $(MATERIALS) | $(BIN)/post
	@mkdir -p $(@D)
	@$(call run,$(BIN)/post fem-deck $(DECK_FLAGS) --element-size $* --no-creep -o $@,$(@D)/log.post-deck)

$(CREEP_DIR)/h%/cell.inp: $(MATERIALS) | $(BIN)/post
	@mkdir -p $(@D)
	@$(call run,$(BIN)/post fem-deck $(DECK_FLAGS) --element-size $* --cetol $(CETOL) --ramp-increment $(RAMP) -o $@,$(@D)/log.post-deck)

$(CREEP_DIR)-timestep/h%/cell.inp: $(MATERIALS) | $(BIN)/post
	@mkdir -p $(@D)
	@$(call run,$(BIN)/post fem-deck $(DECK_FLAGS) --element-size $* --cetol $(CETOL_FINE) --ramp-increment $(RAMP_FINE) -o $@,$(@D)/log.post-deck)

# ccx writes cell.dat (and .frd, .sta, .cvg) beside the deck; the run time goes to ccx_seconds (one
# rule for both: a pattern rule with several targets is grouped; `make -j` safe).
%/cell.dat %/ccx_seconds: %/cell.inp
	@echo "ccx: $< ($(THREADS) threads)"
	@cd $(@D) && start=$$(date +%s%N) && OMP_NUM_THREADS=$(THREADS) $(CCX) cell > log.ccx 2>&1 \
	  && grep -q "Job finished" log.ccx && ! grep -q "ERROR" log.ccx \
	  && awk -v a=$$start -v b=$$(date +%s%N) 'BEGIN { print (b - a) / 1e9 }' > ccx_seconds \
	  || (tail -30 log.ccx; rm -f cell.dat; exit 1)

%/fem_probes.json: %/cell.dat $(BIN)/post
	@$(call run,$(BIN)/post fem-probes $< --probes $(PROBES) --seconds-file $(@D)/ccx_seconds -o $@,$(@D)/log.post-probes)

$(CREEP_DIR)/fem_probes.json: $(CREEP_DIR)/h$(SIZE)/fem_probes.json
	cp $< $@
$(ELASTIC_DIR)/fem_probes.json: $(ELASTIC_DIR)/h$(SIZE)/fem_probes.json
	cp $< $@

$(CREEP_DIR)/convergence.json: $(foreach s,$(CREEP_SIZES),$(CREEP_DIR)/h$(s)/fem_probes.json)
	@$(call run,$(BIN)/post fem-convergence $^ -o $@,$(@D)/log.post-convergence)
$(ELASTIC_DIR)/convergence.json: $(foreach s,$(SIZES),$(ELASTIC_DIR)/h$(s)/fem_probes.json)
	@$(call run,$(BIN)/post fem-convergence $^ -o $@,$(@D)/log.post-convergence)

$(CREEP_DIR)/timestep.json: $(CREEP_DIR)/h$(TSIZE)/fem_probes.json $(CREEP_DIR)-timestep/h$(TSIZE)/fem_probes.json
	@$(call run,$(BIN)/post fem-convergence --by cetol $^ -o $@,$(@D)/log.post-timestep)

# Keep the decks and .dat files (intermediate files of pattern chains would be deleted).
.SECONDARY:

clean:
	rm -rf $(OUT)
