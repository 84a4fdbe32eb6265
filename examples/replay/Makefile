# Replays an explore --log-steps folder with the individual tools: every
# logged time step is rebuilt from the logged scans, one make target per
# file, so that `make -j2` runs independent stages at once and a parameter
# of one stage can be changed (e.g. `make ... ADVECT_FLAGS=--dock-distance=0.8`)
# to see what that stage would have done.
#
#   make -f examples/replay/Makefile LOG=run_log OUT=replay [BIN=build/bin] -j2
#
# Per step (docs/design.md §1):
#   map-build --until -> map-project -> field-build -> topo-simplify ->
#   field-interp -> topo-extract -> info-gain -> per sub-step route-plan and
#   path-advect (--transit for the sub-steps explore drove a geodesic,
#   TRANSIT_*; --skeleton for skeleton routing, SKELETON_*; --reference-yaw
#   where explore turned round, REFYAW_*) -> the path the robot ran ->
#   traj-opt. MODE_* names each sub-step's motion mode (for reading only).
# The clock (the times of the steps and sub-steps), the robot's pose at
# every sub-step and the run's options come from LOG/steps.mk, which
# explore writes. compare.sh (beside this file) compares OUT with LOG.

LOG ?= $(error give LOG=<the explore --log-steps folder>)
OUT ?= replay
HERE := $(dir $(lastword $(MAKEFILE_LIST)))
BIN ?= $(abspath $(HERE)../../build/bin)

include $(LOG)/steps.mk

# A run stopped by SIGINT/SIGTERM (explore exited 130/143, run.json says
# "interrupted") is not a result: replaying it fails unless asked for.
ALLOW_INTERRUPTED ?= 0
ifeq ($(INTERRUPTED)$(ALLOW_INTERRUPTED),10)
$(error $(LOG) is the log of an interrupted explore run (steps.mk: INTERRUPTED := 1); replay it anyway with ALLOW_INTERRUPTED=1)
endif

# Extra options per stage (empty: the options explore used). They come
# after the stage flags explore was given (steps.mk *_STAGE_FLAGS), and the
# last value of a repeated option wins, so FIELD_BUILD_FLAGS=--ds=0.3
# overrides a logged --ds.
MAP_BUILD_FLAGS ?=
MAP_PROJECT_FLAGS ?=
FIELD_BUILD_FLAGS ?=
SIMPLIFY_FLAGS ?=
INTERP_FLAGS ?=
TOPO_FLAGS ?=
GAIN_FLAGS ?=
ROUTE_FLAGS ?=
ADVECT_FLAGS ?=
TRAJ_FLAGS ?=

Q := > /dev/null
comma := ,
empty :=
space := $(empty) $(empty)
ifeq ($(FIXED_CAMERA),1)
  TRAJ_FLAGS += --fixed-camera
endif
ifeq ($(SMOOTHING),0)
  TRAJ_FLAGS += --no-smoothing
endif
ifeq ($(UNKNOWN_BLOCKS),0)
  PATH_FLAGS += --drive-into-unknown
endif
ifneq ($(START_ZONE),)
  PATH_FLAGS += --start-zone $(START_ZONE)
endif

# $(call sub_rules,STEP,S): route plan and pathline of sub-step S.
define sub_rules
$(OUT)/$(1)/route_$(2).json: $(OUT)/$(1)/topo.json $(OUT)/$(1)/floor.yaml
	$(BIN)/route-plan $$< --map $(OUT)/$(1)/floor.yaml --robot $(ROBOT) \
	  --pose $(POSE_$(1)_$(2)) --stop-gain $(STOP_GAIN) \
	  $(if $(HARVESTED_$(1)_$(2)),--harvested $(HARVESTED_$(1)_$(2)) \
	    --harvested-radius $(HARVESTED_RADIUS)) $(ROUTE_FLAGS) \
	  -o $$@ $(Q)
$(OUT)/$(1)/path_$(2).tum: $(OUT)/$(1)/seq.tfield $(OUT)/$(1)/floor.yaml \
    $(OUT)/$(1)/route_$(2).json
	$(BIN)/path-advect $$< --map $(OUT)/$(1)/floor.yaml --robot $(ROBOT) \
	  --pose $(POSE_$(1)_$(2)) --start-frame $(2) --speed $(ROBOT_SPEED) \
	  --step $(ADVECT_STEP) \
	  $(if $(filter 1,$(ROUTED_$(1)_$(2))),--route $(OUT)/$(1)/route_$(2).json) \
	  $(if $(filter 1,$(TRANSIT_$(1)_$(2))),--transit --target $(TARGET_$(1)_$(2)) \
	    --arrive-distance $(ARRIVE_DISTANCE)) \
	  $(if $(filter 1,$(SKELETON_$(1)_$(2))),--skeleton --topology $(OUT)/$(1)/topo.json \
	    --route $(OUT)/$(1)/route_$(2).json --target $(TARGET_$(1)_$(2)) \
	    --skeleton-weight $(SKELETON_WEIGHT) --skeleton-band $(SKELETON_BAND) \
	    --arrive-distance $(ARRIVE_DISTANCE)) \
	  $(if $(REFYAW_$(1)_$(2)),--reference-yaw $(REFYAW_$(1)_$(2))) \
	  --events $(OUT)/$(1)/events_$(2).json $(PATH_FLAGS) $(ADVECT_STAGE_FLAGS) $(ADVECT_FLAGS) \
	  -o $$@ $(Q)
$(OUT)/$(1)/events_$(2).json: $(OUT)/$(1)/path_$(2).tum
endef

# $(call step_rules,STEP): every file of one time step.
define step_rules
STEP_FILES += $(OUT)/$(1)/map.ot $(OUT)/$(1)/floor.yaml \
  $(OUT)/$(1)/key_raw.tfield $(OUT)/$(1)/key.tfield $(OUT)/$(1)/seq.tfield \
  $(OUT)/$(1)/topo_raw.json $(OUT)/$(1)/topo.json \
  $(foreach s,$(SUBS_$(1)),$(OUT)/$(1)/route_$(s).json) \
  $(if $(filter 0,$(TERMINATED_$(1))),$(OUT)/$(1)/camera.tum)
$(OUT)/$(1)/map.ot: $(LOG)/scans/depth.txt
	@mkdir -p $$(@D)
	$(BIN)/map-build $(LOG)/scans --until $(UNTIL_$(1)) \
	  --stride $(MAP_STRIDE) $(MAP_BUILD_STAGE_FLAGS) $(MAP_BUILD_FLAGS) -o $$@ $(Q)
$(OUT)/$(1)/floor.yaml: $(OUT)/$(1)/map.ot
	$(BIN)/map-project $$< --robot-height $(ROBOT_HEIGHT) \
	  $(MAP_PROJECT_FLAGS) -o $$@ $(Q)
$(OUT)/$(1)/key_raw.tfield: $(OUT)/$(1)/floor.yaml
	$(BIN)/field-build $$< --time $(KEY_TIME_$(1)) $(FIELD_BUILD_STAGE_FLAGS) $(FIELD_BUILD_FLAGS) \
	  -o $$@ $(Q)
$(OUT)/$(1)/key.tfield: $(OUT)/$(1)/key_raw.tfield $(OUT)/$(1)/floor.yaml \
    $(if $(PREV_$(1)),$(OUT)/$(PREV_$(1))/topo.json)
	$(call simplify,$$<,$(OUT)/$(1)/floor.yaml,$(if $(PREV_$(1)),$(OUT)/$(PREV_$(1))/topo.json),$$@)
$(OUT)/$(1)/seq.tfield: $(if $(PREV_$(1)),$(OUT)/$(PREV_$(1))/key.tfield,$(OUT)/$(1)/prev.tfield) \
    $(OUT)/$(1)/key.tfield
	$(BIN)/field-interp $$^ --sub-steps $(SUB_STEPS) --time-step $(TIME_STEP) \
	  --interp $(INTERP) $(INTERP_STAGE_FLAGS) $(INTERP_FLAGS) -o $$@ $(Q)
$(OUT)/$(1)/topo_raw.json: $(OUT)/$(1)/seq.tfield $(OUT)/$(1)/floor.yaml
	$(BIN)/topo-extract $$< --map $(OUT)/$(1)/floor.yaml $(TOPO_STAGE_FLAGS) $(TOPO_FLAGS) \
	  -o $$@ $(Q)
$(OUT)/$(1)/topo.json: $(OUT)/$(1)/map.ot $(OUT)/$(1)/topo_raw.json
	$(BIN)/info-gain $$^ --robot $(ROBOT) $(GAIN_FLAGS) -o $$@ $(Q)
$(foreach s,$(SUBS_$(1)),$(eval $(call sub_rules,$(1),$(s))))
$(OUT)/$(1)/path.tum: $(foreach s,$(SUBS_$(1)),$(OUT)/$(1)/path_$(s).tum)
	awk -v end=$(END_$(1)) \
	  -v ends=$(subst $(space),$(comma),$(strip $(foreach s,$(SUBS_$(1)),$(END_$(1)_$(s))))) \
	  -f $(HERE)ran_path.awk $$^ > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/$(1)/events.json: $(foreach s,$(SUBS_$(1)),$(OUT)/$(1)/events_$(s).json) \
    $(OUT)/$(1)/path.tum
	jq -s --argjson ends '[$(foreach s,$(SUBS_$(1)),$(END_$(1)_$(s)),)1e300]' \
	  -f $(HERE)ran_events.jq $(foreach s,$(SUBS_$(1)),$(OUT)/$(1)/events_$(s).json) \
	  > $$@.tmp
	mv $$@.tmp $$@
$(OUT)/$(1)/camera.tum: $(OUT)/$(1)/path.tum $(OUT)/$(1)/map.ot \
    $(OUT)/$(1)/events.json
	$(BIN)/traj-opt $$< --map $(OUT)/$(1)/map.ot --robot $(ROBOT) \
	  --events $(OUT)/$(1)/events.json --samples $(TRAJ_SAMPLES) \
	  --candidates $(TRAJ_CANDIDATES) $(TRAJ_STAGE_FLAGS) $(TRAJ_FLAGS) -o $$@ $(Q)
endef

# $(call simplify,IN,MAP,GAIN,OUT): topological control (or a copy).
ifeq ($(TOPO_CONTROL),1)
simplify = $(BIN)/topo-simplify $(1) --map $(2) --robot $(ROBOT) \
  $(if $(3),--gain $(3)) $(SIMPLIFY_STAGE_FLAGS) $(SIMPLIFY_FLAGS) -o $(4) $(Q)
else
simplify = cp $(1) $(4)
endif

# Step 0 has no previous key frame: its own, stamped FIRST_PREV_TIME.
$(OUT)/step_000/prev_raw.tfield: $(OUT)/step_000/floor.yaml
	$(BIN)/field-build $< --time $(FIRST_PREV_TIME) $(FIELD_BUILD_STAGE_FLAGS) $(FIELD_BUILD_FLAGS) \
	  -o $@ $(Q)
$(OUT)/step_000/prev.tfield: $(OUT)/step_000/prev_raw.tfield \
    $(OUT)/step_000/floor.yaml
	$(call simplify,$<,$(OUT)/step_000/floor.yaml,,$@)

$(foreach t,$(STEPS),$(eval $(call step_rules,$(t))))

all: $(STEP_FILES)
.DEFAULT_GOAL := all
.PHONY: all
.DELETE_ON_ERROR:
