#pragma once
// Exceptions thrown at noc's library boundaries. Each carries a kind (so callers and tests can
// tell a missing file from a missing glyph) and a message naming what failed and where.
#include "noc/export/noc_base_export.h"

#include <stdexcept>
#include <string>

namespace noc {

enum class ErrorKind {
    InvalidArgument, // a parameter out of range (sizes, counts, options)
    FileNotFound,    // an input path that does not exist or cannot be read
    NotAFont,        // FreeType cannot parse the file as a font
    FaceIndex,       // the face index is out of range for the font file
    MissingGlyph,    // the font has no glyph for the requested character
    FontData,        // FreeType failed on data inside a valid font
    OpenCL,          // an OpenCL call returned an error
    KernelBuild,     // an OpenCL program failed to build (message holds the build log)
    NoDevice,        // no OpenCL device, or none matching the selection
    Image,           // reading or writing an image failed
    PackFormat,      // a .nocpack file that is truncated, corrupt, hostile or of another version
    Io,              // other file-system errors
};

NOC_BASE_EXPORT const char* error_kind_name(ErrorKind kind);

class NOC_BASE_EXPORT Error : public std::runtime_error {
  public:
    Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
    ErrorKind kind() const noexcept { return kind_; }

  private:
    ErrorKind kind_;
};

} // namespace noc
