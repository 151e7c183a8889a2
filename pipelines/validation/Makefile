# Elastic validation of the beam lattice (issue 3): a fresh 4,000-disc packing (seed 21, not one of
# the calibration's seeds 1-3), calibrated with data/calibration/rcp_s0.3.json to E = 183 GPa,
# nu = 0.25 (plane stress); uniform tension, pure shear and explicit-vs-implicit.
#   make -C pipelines/validation elastic   ->  out/elastic.json
# BIN defaults to the project's build/bin; override with BIN=/path/to/bin.
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../..)
BIN ?= $(ROOT)/build/bin
OUT := out
CAL := $(ROOT)/data/calibration/rcp_s0.3.json

.PHONY: elastic clean
elastic: $(OUT)/elastic.json

$(OUT)/packing.h5:
	mkdir -p $(OUT)
	$(BIN)/pack --width 1e-5 --height 1e-5 --particles 4000 --seed 21 -q -o $@

$(OUT)/elastic.json: $(OUT)/packing.h5 $(CAL)
	$(BIN)/simulate --elastic-check $(OUT)/packing.h5 --calibration $(CAL) --E 183e9 --nu 0.25 -o $@

clean:
	rm -rf $(OUT)

# Thermal expansion and creep checks (issue 4): targets `thermal` and `creep`, in effects.mk.
-include effects.mk
