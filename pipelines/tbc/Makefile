# The main job: the TBC thermal cycle, chained by Make (files are the interfaces).
#
# Two entry geometries:
#   make sem              the default SEM image (data/sem) -> sem2mesh -> pack
#   make reference-cell   the analytic reference cell (conventions.md, reference case 3) -> pack
# `make` (all) runs both. Today the chain stops after pack: simulate and post join it as they land
# (issues 3, 4, 6, 7).
#
# Variables: PARTICLES (discs), SEED, IMAGE and PIXEL_SIZE (sem entry), OUT (output folder name;
# defaults sem and reference-cell), BIN (the tools).
#   make sem PARTICLES=4000 OUT=small
#
# Outputs in out/<name>/: labels.png + labels.json + labels_overlay.png (sem), packing.h5
# (docs/formats.md), packing.vtp (ParaView), one summary JSON and one log per stage.
BIN        ?= ../../build/bin
PARTICLES  ?= 45000
SEED       ?= 1
IMAGE      ?= ../../data/sem/synthetic_tbc.png
PIXEL_SIZE ?= 5e-8
OUT        ?=
SEM_DIR    := out/$(or $(OUT),sem)
CELL_DIR   := out/$(or $(OUT),reference-cell)

# Run a tool with its stderr kept in a log, shown on failure.
run = $(1) 2> $(2) || (cat $(2); exit 1); cat $(2)

.PHONY: all sem reference-cell clean
all: sem reference-cell
sem: $(SEM_DIR)/packing.h5
reference-cell: $(CELL_DIR)/packing.h5

$(SEM_DIR)/labels.png: $(IMAGE) $(BIN)/sem2mesh
	@mkdir -p $(@D)
	@$(call run,$(BIN)/sem2mesh $(IMAGE) --pixel-size $(PIXEL_SIZE) -o $@,$(@D)/log.sem2mesh)

$(SEM_DIR)/packing.h5: $(SEM_DIR)/labels.png $(BIN)/pack
	@$(call run,$(BIN)/pack --mask-meta $(SEM_DIR)/labels.json --particles $(PARTICLES) --seed $(SEED) -o $@ \
	  --vtp $(@D)/packing.vtp --summary $(@D)/pack.json,$(@D)/log.pack)

$(CELL_DIR)/packing.h5: $(BIN)/pack
	@mkdir -p $(@D)
	@$(call run,$(BIN)/pack --reference-cell --particles $(PARTICLES) --seed $(SEED) -o $@ \
	  --vtp $(@D)/packing.vtp --summary $(@D)/pack.json,$(@D)/log.pack)

clean:
	rm -rf out
