#pragma once
// The .tfield tensor-field format (docs/formats.md): a versioned text header,
// then the frames as little-endian float32, frame-major, channels t11 then
// t12, each channel row-major with the lowest grid row first. The .vfield
// vector-field format is the same layout with its own magic ("# VFIELD"),
// channels vx then vy, and exactly one frame.

#include <istream>
#include <ostream>
#include <string>

#include "core/tensor_field.h"
#include "core/vector_field.h"

namespace ts {

// Writes `field` (validated first). Throws ts::Error(source, ...) on invalid
// fields or a failed write; `source` names the file the stream goes to
// (e.g. AtomicFile::path()).
void write_tfield(std::ostream& out, const TensorField& field,
                  const std::string& source = "tfield output");
// Atomic write to `path` (temporary file + rename).
void write_tfield(const std::string& path, const TensorField& field);

// Reads a field; `source` names the stream in error messages. Checks the
// magic, the version, every header key, and that the payload holds exactly
// the bytes the header announces (no more, no less).
TensorField read_tfield(std::istream& in, const std::string& source);
TensorField read_tfield(const std::string& path);

// The .vfield counterparts (field-build --kind potential|gradient). A
// .vfield given to read_tfield, or a .tfield to read_vfield, is an error
// naming what the file is.
void write_vfield(std::ostream& out, const VectorField& field,
                  const std::string& source = "vfield output");
void write_vfield(const std::string& path, const VectorField& field);
VectorField read_vfield(std::istream& in, const std::string& source);
VectorField read_vfield(const std::string& path);

}  // namespace ts
