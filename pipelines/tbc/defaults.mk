# The main job's model defaults: what `make -C pipelines/tbc reference-cell` runs unless told
# otherwise. Read by pipelines/tbc/Makefile (its head documents each variable) and by
# pipelines/studies/accuracy (whose runs are the main job's at other sizes and step tolerances), so
# that the two cannot drift apart. Every default is `?=`: a command-line or environment value wins.
# (Not here: PARTICLES, SEED, OUT, BIN, which each includer sets for itself.)
comma := ,
EDGES      ?= cut
GRADING    ?= 2,1e-6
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
# The finite-element reference's variants (pipelines/fem: no oxide growth): the effects of the
# runs compared with it, elastic (creep off) and with creep.
FEM_ELASTIC_EFFECTS := thermal_expansion,temperature_dependent_elasticity
FEM_CREEP_EFFECTS   := $(FEM_ELASTIC_EFFECTS)$(comma)norton_creep
# The variables the scene of a run is written from (make_scene.sh reads them from the environment).
MODEL_VARIABLES := EDGES GRADING EFFECTS PLANE SOLVER SYMMETRY RIGHT DWELL CYCLES PROBE_RADIUS PROBE_FIT_RADIUS \
                   STEP_TOLERANCE CREEP_STRESS CREEP_CALIBRATION CREEP_ROTATION HEAT_FRAMES DWELL_FRAMES
