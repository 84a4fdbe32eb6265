# One planning step of the paper's loop (Algorithm 1, one time step) from
# real logged scans, one Make target per file so that every intermediate can
# be inspected with `info` and `render`, and one stage re-run with other
# parameters (e.g. make ROUTE_FLAGS=--stop-gain=0.05):
#
#   scans -> map-build --level -> map-project --floor auto -> field-build
#   (T^t and its stand-in T^{t-1}) -> topo-extract -> info-gain ->
#   topo-simplify (§4.3, with the gains) -> field-interp -> topo-extract ->
#   info-gain -> route-plan -> path-advect -> traj-opt
#
#   make -C examples/logged_step                 # the repo's ICL-NUIM frames
#   make -C examples/logged_step LOG=/path/to/rgbd_dataset_freiburg2_pioneer_slam2 \
#        CAMERA=tum-fr2 UP_AXIS=+z POSE=x,y,yaw
#
# The map stage is examples/map_pipeline (included), run with map-build
# --level so that the floor lies at z = 0 of the floor frame (the frame every
# later stage assumes). As in explore's first time step, the previous key
# frame T^{t-1} is the new key frame's own field stamped one time step
# earlier. POSE is the robot's pose in the floor frame (m, m, rad): the
# default is a free point of the ICL-NUIM living room's floor, clear of its
# furniture by more than the robot radius; give your own for another LOG.
# route-plan's branch is given to path-advect only when the route has one
# (it may terminate instead). Tools are taken from build/bin.

LOG        ?= $(abspath ../..)/tests/data/real/icl_nuim_5
SCANS      := $(LOG)
MAP_BUILD_FLAGS := --level
POSE       ?= 1.0,0.5,0
ROBOT      ?= fetch
SUB_STEPS  ?= 10
TIME_STEP  ?= 4
START_FRAME ?= 5
ROUTE_FLAGS ?=
ADVECT_FLAGS ?=
TRAJ_FLAGS ?=

include $(dir $(lastword $(MAKEFILE_LIST)))../map_pipeline/Makefile

.DEFAULT_GOAL := step

STEP_FILES := prev.tfield key.tfield topo_raw.json topo_raw_gain.json \
  key_simplified.tfield simplify.json seq.tfield topo.json topo_gain.json \
  route.json path.tum events.json camera.tum traj_opt.json
step: $(addprefix $(OUT)/,$(STEP_FILES)) $(OUT)/step_info.json $(OUT)/field.png

$(OUT)/prev.tfield: $(OUT)/floor.yaml
	$(BIN)/field-build $< --time 0 -o $@ > /dev/null
$(OUT)/key.tfield: $(OUT)/floor.yaml
	$(BIN)/field-build $< --time $(TIME_STEP) -o $@ > /dev/null
# The raw key frame's topology and gains: what the dead-end rule of
# topo-simplify looks at.
$(OUT)/topo_raw.json: $(OUT)/key.tfield $(OUT)/floor.yaml
	$(BIN)/topo-extract $< --map $(OUT)/floor.yaml -o $@ > /dev/null
$(OUT)/topo_raw_gain.json: $(OUT)/map.ot $(OUT)/topo_raw.json
	$(BIN)/info-gain $^ --robot $(ROBOT) -o $@ > /dev/null
$(OUT)/key_simplified.tfield: $(OUT)/key.tfield $(OUT)/floor.yaml $(OUT)/topo_raw_gain.json
	$(BIN)/topo-simplify $< --map $(OUT)/floor.yaml --gain $(OUT)/topo_raw_gain.json \
	  --robot $(ROBOT) --report $(OUT)/simplify.json -o $@ > /dev/null
$(OUT)/simplify.json: $(OUT)/key_simplified.tfield
$(OUT)/seq.tfield: $(OUT)/prev.tfield $(OUT)/key_simplified.tfield
	$(BIN)/field-interp $^ --sub-steps $(SUB_STEPS) --time-step $(TIME_STEP) \
	  -o $@ > /dev/null
$(OUT)/topo.json: $(OUT)/seq.tfield $(OUT)/floor.yaml
	$(BIN)/topo-extract $< --map $(OUT)/floor.yaml -o $@ > /dev/null
$(OUT)/topo_gain.json: $(OUT)/map.ot $(OUT)/topo.json
	$(BIN)/info-gain $^ --robot $(ROBOT) -o $@ > /dev/null
$(OUT)/route.json: $(OUT)/topo_gain.json $(OUT)/floor.yaml
	$(BIN)/route-plan $< --map $(OUT)/floor.yaml --robot $(ROBOT) --pose $(POSE) \
	  $(ROUTE_FLAGS) -o $@ > /dev/null
$(OUT)/path.tum: $(OUT)/seq.tfield $(OUT)/floor.yaml $(OUT)/route.json
	route=$$(jq -e '(.terminate | not) and .branch >= 0' $(OUT)/route.json \
	  > /dev/null && echo "--route $(OUT)/route.json"); \
	$(BIN)/path-advect $< --map $(OUT)/floor.yaml --robot $(ROBOT) --pose $(POSE) \
	  --start-frame $(START_FRAME) $$route --events $(OUT)/events.json \
	  $(ADVECT_FLAGS) -o $@ > /dev/null
$(OUT)/events.json: $(OUT)/path.tum
$(OUT)/camera.tum: $(OUT)/path.tum $(OUT)/map.ot
	$(BIN)/traj-opt $< --map $(OUT)/map.ot --robot $(ROBOT) --events $(OUT)/events.json \
	  --report $(OUT)/traj_opt.json $(TRAJ_FLAGS) -o $@ > /dev/null
$(OUT)/traj_opt.json: $(OUT)/camera.tum
$(OUT)/step_info.json: $(addprefix $(OUT)/,$(STEP_FILES))
	$(BIN)/info $(filter-out %.json,$^) $(OUT)/topo_gain.json $(OUT)/route.json \
	  $(OUT)/events.json > $@
$(OUT)/field.png: $(OUT)/key_simplified.tfield $(OUT)/topo.json
	$(BIN)/render $(OUT)/floor.yaml $^ -o $@ > /dev/null

.PHONY: step
