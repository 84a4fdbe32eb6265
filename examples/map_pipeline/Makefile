# The map stage of the pipeline as Make rules: logged scans -> OctoMap ->
# floor map -> picture, one target per file, so `make -j2` works and a
# parameter can be changed for one stage (e.g. make ROBOT_HEIGHT=1.2).
#
#   make -C examples/map_pipeline            # on the repo's ICL-NUIM frames
#   make -C examples/map_pipeline SCANS=/path/to/rgbd_dataset_freiburg2_pioneer_slam2 \
#        CAMERA=tum-fr2 UP_AXIS=+z
#
# CAMERA is a built-in camera profile (kinect-v1, tum-fr1, tum-fr2, tum-fr3,
# icl-nuim) or a .json file. FLOOR=auto estimates the floor (map-project
# --floor auto: height, tilt and spread in $(OUT)/map_project.json);
# FLOOR=<z> uses a known floor height instead.
#
# Tools are taken from build/bin (scripts/build makes them).

ROOT       ?= $(abspath ../..)
BIN        ?= $(ROOT)/build/bin
SCANS      ?= $(ROOT)/tests/data/real/icl_nuim_5
CAMERA     ?= icl-nuim
UP_AXIS    ?= +y
RESOLUTION ?= 0.05
STRIDE     ?= 2
FLOOR      ?= auto
ROBOT_HEIGHT ?= 1.2
OUT        ?= out
MAP_BUILD_FLAGS ?=

all: $(OUT)/floor.png $(OUT)/info.json

$(OUT):
	mkdir -p $@

$(OUT)/map.ot: | $(OUT)
	$(BIN)/map-build $(SCANS) --camera $(CAMERA) --up-axis $(UP_AXIS) \
	  --resolution $(RESOLUTION) --stride $(STRIDE) $(MAP_BUILD_FLAGS) \
	  -o $@ > $(OUT)/map_build.json

$(OUT)/floor.yaml: $(OUT)/map.ot
	$(BIN)/map-project $< $(if $(filter auto,$(FLOOR)),--floor auto,--floor-z $(FLOOR)) \
	  --robot-height $(ROBOT_HEIGHT) \
	  --resolution $(RESOLUTION) -o $@ > $(OUT)/map_project.json

$(OUT)/floor.png: $(OUT)/floor.yaml
	$(BIN)/render $< -o $@

$(OUT)/info.json: $(OUT)/map.ot $(OUT)/floor.yaml
	$(BIN)/info $^ > $@

clean:
	rm -rf $(OUT)

.PHONY: all clean
