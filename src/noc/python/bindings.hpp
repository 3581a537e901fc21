#pragma once
// The Python module's parts: devices opened once, packs held by Python, and the functions that
// do the work (bake, infer, exact SDF, text) with the GIL released.
#include "noc/pack/nocpack.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/runtime/runtime.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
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

// noc.Cancelled (a noc.Error of kind "cancelled"): a progress callable returned True.
struct Cancelled : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A Python progress callable (None: none) that library work running with the GIL released
// reports to: each report taken with the GIL held. A true return stops the work with Cancelled;
// an exception stops it too and is kept, to be raised again (raise_kept) once the work has
// unwound and the GIL is held again. Make it before the GIL is released, so that it outlives
// the work and is destroyed with the GIL held.
class PythonProgress {
  public:
    explicit PythonProgress(std::optional<py::function> fn) : fn_(std::move(fn)) {}
    explicit operator bool() const { return fn_.has_value(); }
    // Called by the work (GIL released); `where` ends Cancelled's message.
    template <class Report> void report(const Report& r, const std::string& where) {
        py::gil_scoped_acquire hold;
        bool stop = false;
        try {
            stop = py::bool_((*fn_)(py::cast(r)));
        } catch (py::error_already_set& e) {
            kept_ = std::make_unique<py::error_already_set>(std::move(e));
            throw Stopped{};
        }
        if (stop) throw Cancelled("cancelled by the progress callback " + where);
    }
    // Runs `work` with the GIL released and this callable's reports; raises a kept exception.
    template <class Work> auto run(Work&& work) {
        try {
            py::gil_scoped_release release;
            return work();
        } catch (const Stopped&) {
            throw std::move(*kept_);
        }
    }

  private:
    struct Stopped {};
    std::optional<py::function> fn_;
    std::unique_ptr<py::error_already_set> kept_;
};

// device= of a call: None or "" for the default.
std::string spec_of(const std::optional<std::string>& device);
inline Device& device_of(const std::optional<std::string>& d) {
    return device(spec_of(d));
}
// The library's bake (and refine) progress reported to `progress` (empty when it holds none).
BakeProgressFn bake_progress(PythonProgress& progress);

void bind_pack(py::module_& m);
void bind_work(py::module_& m);
void bind_devices(py::module_& m);
void bind_feedback(py::module_& m);
void bind_atlas(py::module_& m);

} // namespace noc::python
