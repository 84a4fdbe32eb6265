# The JSON summaries of every artifact that the info tool prints (and that
# map-project, field-build and field-interp print of their outputs):
# summaries, not file formats, so they live beside io, which holds the
# readers and writers only.
ts_module(info
  SOURCES artifact_info.cpp
  PUBLIC ts_core ts_io
  PRIVATE ${OCTOMAP_LIBRARIES} nlohmann_json::nlohmann_json)
