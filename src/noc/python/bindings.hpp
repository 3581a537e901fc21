#pragma once
// The Python module's parts: devices opened once, packs held by Python, and the functions that
// do the work (bake, infer, exact SDF, text) with the GIL released.
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/runtime.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace noc::python {

namespace py = pybind11;

// An OpenCL device opened for the module's work; `lock` is held while it works, so threads
// that release the GIL take turns on its queue.
struct Device {
    explicit Device(const std::string& spec) : runtime(spec) {}
    Runtime runtime;
    std::mutex lock;
};

// The device for `spec` (None or "": $NOC_DEVICE, else the first GPU, else the first CPU),
// opened on first use and kept for the life of the process.
Device& device(const std::string& spec);

// A pack as Python holds it: shared with the renderers made from it.
struct Pack {
    std::shared_ptr<const NocPack> pack;
    std::string path; // the file it was read from ("" for a bake): a font may sit beside it
};

// A vector handed to NumPy without a copy: the array owns it.
template <class T>
py::array_t<T> to_array(std::vector<T>&& values, const std::vector<py::ssize_t>& shape) {
    auto* held = new std::vector<T>(std::move(values));
    py::capsule owner(held, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(shape, held->data(), owner);
}

// `path` unless it holds a NUL, which the C++ side would cut it at (Pack.save('a.png\0.nocpack')
// would write a.png): ValueError naming the argument.
inline const std::string& checked_path(const std::string& path, const char* what) {
    if (path.find('\0') != std::string::npos)
        throw py::value_error(std::string(what) + ": a path must not contain a NUL character");
    return path;
}

void bind_pack(py::module_& m);
void bind_work(py::module_& m);

} // namespace noc::python
