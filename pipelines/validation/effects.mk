# Validation targets of the effects (issue 4), included by pipelines/validation/Makefile.
#   make -C pipelines/validation creep    -> out/creep.json   (tensile_constant, tensile_linear,
#        tensile_cyclic, shear, tensile_n3, tensile_n5, relaxation, and bending, bending_n3:
#        max_rel_error, _x, _y, histories; the patch-test configuration at 1000 discs, described in
#        `configuration` (docs/effects.md "Patch test of the creep law"); calibrated_4000, paper_model,
#        paper_model_other_stress_volume, halo_cells_1000/4000: the other configurations' errors; ~50 s)
#   make -C pipelines/validation thermal  -> out/thermal.json (free_expansion_rel_error,
#        clamped_stress_rel_error, bimetal_rel_error)
#   make -C pipelines/validation fracture -> out/fracture.json (dcb_mode_I: a double-cantilever beam
#        along a cohesive interface, bond_failure, mode I, 2000 discs of a random packing: peak load
#        against the corrected beam theory, tolerance 10 %, pass; the initial compliance against the
#        theory's; G from the secant compliance while the crack grows; the load-opening curve; ~2 min),
#        out/fracture_modes.json (dcb_mode_II_seed11/12, dcb_mixed_seed11/12/13: the same DCB with
#        both arms' ends moved up together, pure mode II, and with the top arm's end alone moved,
#        G_II / G = 0.37; peak load against the corrected beam theory with Benzeggagh-Kenane,
#        tolerance 10 %; ~15 min) and
#        out/fracture_sent.json (sent_4000_seed31/32/33, sent_16000_seed31/32: a single-edge-notched
#        strip, a/W = 0.4, brittle bonds with G_c, uniform traction with free rotation: failure stress
#        against LEFM with Tada's F(a/W), tolerance 10 %; size_objectivity: the mean at 16,000 against
#        that at 4,000 discs, tolerance 10 %; the notch's elastic release energy against LEFM; about
#        1.5 h on one core)
# Until `simulate` runs these scenes, they are run by build/bin/effects_validation (source:
# libs/effects/validation/), built on demand in BUILD: the folder above $(BIN) when the Makefile
# sets BIN (its default $(ROOT)/build/bin), else ../../build. The results depend on the binary's
# file (no phony prerequisite): a second `make creep` reruns nothing; after a change of
# libs/effects, `cmake --build build` first (the newer binary reruns the checks).
ifdef BIN
BUILD ?= $(BIN)/..
else
BUILD ?= ../../build
endif
EFFECTS_VALIDATION := $(BUILD)/bin/effects_validation

.PHONY: creep thermal fracture
creep: out/creep.json
thermal: out/thermal.json
fracture: out/fracture.json out/fracture_modes.json out/fracture_sent.json

# Built when it is missing.
$(EFFECTS_VALIDATION):
	cmake --build $(BUILD) --target effects_validation

out/creep.json: $(EFFECTS_VALIDATION)
	@mkdir -p out
	$(EFFECTS_VALIDATION) creep $@.tmp > out/log.creep 2>&1 && mv $@.tmp $@

out/thermal.json: $(EFFECTS_VALIDATION)
	@mkdir -p out
	$(EFFECTS_VALIDATION) thermal $@.tmp > out/log.thermal 2>&1 && mv $@.tmp $@

out/fracture.json: $(EFFECTS_VALIDATION)
	@mkdir -p out
	$(EFFECTS_VALIDATION) fracture $@.tmp > out/log.fracture 2>&1 && mv $@.tmp $@
	@grep 'DCB mode I' out/log.fracture

out/fracture_modes.json: $(EFFECTS_VALIDATION)
	@mkdir -p out
	$(EFFECTS_VALIDATION) fracture-modes $@.tmp > out/log.fracture_modes 2>&1 && mv $@.tmp $@
	@grep 'DCB mode' out/log.fracture_modes

out/fracture_sent.json: $(EFFECTS_VALIDATION)
	@mkdir -p out
	$(EFFECTS_VALIDATION) fracture-sent $@.tmp > out/log.fracture_sent 2>&1 && mv $@.tmp $@
	@grep 'SENT' out/log.fracture_sent
