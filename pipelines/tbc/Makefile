# The main job: the TBC thermal cycle, chained by Make (files are the interfaces).
#
# Today this runs the packing stage of the reference cell (conventions.md, reference case 3);
# sem2mesh, simulate and post join as they land (issues 5, 3-4, 6, 7).
#
#   make                      # packing of the analytic reference cell, 45,000 discs
#   make PARTICLES=4000 SEED=2 OUT=small
#
# Outputs in out/$(OUT)/: packing.h5 (docs/formats.md), packing.vtp (ParaView), pack.json (summary),
# log.pack.
BIN       ?= ../../build/bin
PARTICLES ?= 45000
SEED      ?= 1
OUT       ?= reference-cell
DIR       := out/$(OUT)

.PHONY: all reference-cell clean
all: reference-cell
reference-cell: $(DIR)/packing.h5

$(DIR)/packing.h5: $(BIN)/pack Makefile
	@mkdir -p $(DIR)
	$(BIN)/pack --reference-cell --particles $(PARTICLES) --seed $(SEED) -o $@ \
	  --vtp $(DIR)/packing.vtp --summary $(DIR)/pack.json 2> $(DIR)/log.pack || (cat $(DIR)/log.pack; exit 1)
	@cat $(DIR)/log.pack

clean:
	rm -rf out
