#include "noc/runtime/errors.hpp"

namespace noc {

const char* error_kind_name(ErrorKind kind) {
    switch (kind) {
    case ErrorKind::InvalidArgument:
        return "invalid argument";
    case ErrorKind::FileNotFound:
        return "file not found";
    case ErrorKind::NotAFont:
        return "not a font";
    case ErrorKind::FaceIndex:
        return "face index out of range";
    case ErrorKind::MissingGlyph:
        return "missing glyph";
    case ErrorKind::FontData:
        return "font data error";
    case ErrorKind::OpenCL:
        return "OpenCL error";
    case ErrorKind::KernelBuild:
        return "kernel build failed";
    case ErrorKind::NoDevice:
        return "no OpenCL device";
    case ErrorKind::Image:
        return "image error";
    case ErrorKind::PackFormat:
        return "bad pack file";
    case ErrorKind::Io:
        return "I/O error";
    }
    return "error";
}

} // namespace noc
