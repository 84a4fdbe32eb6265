# The map stage of the pipeline as Make rules: logged scans -> OctoMap ->
# floor map -> picture, one target per file, so `make -j2` works and a
# parameter can be changed for one stage (e.g. make ROBOT_HEIGHT=1.2).
#
#   make -C examples/map_pipeline            # on the repo's ICL-NUIM frames
#   make -C examples/map_pipeline SCANS=/path/to/tum_rgbd_folder UP_AXIS=+z
#
# Tools are taken from build/bin (scripts/build makes them).

ROOT       ?= $(abspath ../..)
BIN        ?= $(ROOT)/build/bin
SCANS      ?= $(ROOT)/tests/data/real/icl_nuim_5
INTRINSICS ?= $(ROOT)/data/cameras/icl-nuim.json
UP_AXIS    ?= +y
RESOLUTION ?= 0.05
STRIDE     ?= 2
FLOOR_Z    ?= -1.4
ROBOT_HEIGHT ?= 1.2
OUT        ?= out

all: $(OUT)/floor.png $(OUT)/info.json

$(OUT):
	mkdir -p $@

$(OUT)/map.ot: | $(OUT)
	$(BIN)/map-build $(SCANS) --intrinsics $(INTRINSICS) --up-axis $(UP_AXIS) \
	  --resolution $(RESOLUTION) --stride $(STRIDE) -o $@ > $(OUT)/map_build.json

$(OUT)/floor.yaml: $(OUT)/map.ot
	$(BIN)/map-project $< --floor-z $(FLOOR_Z) --robot-height $(ROBOT_HEIGHT) \
	  --resolution $(RESOLUTION) -o $@ > $(OUT)/map_project.json

$(OUT)/floor.png: $(OUT)/floor.yaml
	$(BIN)/render $< -o $@

$(OUT)/info.json: $(OUT)/map.ot $(OUT)/floor.yaml
	$(BIN)/info $^ > $@

clean:
	rm -rf $(OUT)

.PHONY: all clean
