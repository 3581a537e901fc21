// The extension noc._noc, which the package noc re-exports: read, bake, refine, edit, convert
// and save packs, infer their textures, exact SDFs, atlases and text, over noc::noc. noc's errors
// become noc.Error (a RuntimeError) with the library's message and its kind ("file not found",
// "missing glyph", ...) as .kind; a progress callable's True, noc.Cancelled (kind "cancelled").
#include "noc/python/bindings.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/version.hpp"

PYBIND11_MODULE(_noc, m) {
    namespace py = pybind11;
    m.doc() = "noc: fonts baked into neural outline caches, their SDF textures, atlases and text";
    m.attr("__version__") = noc::kVersion;
    static py::exception<noc::Error> error(m, "Error", PyExc_RuntimeError);
    static py::exception<noc::python::Cancelled> cancelled(m, "Cancelled", error.ptr());
    py::register_exception_translator([](std::exception_ptr p) {
        auto raise = [](const py::object& type, const char* message, const char* kind) {
            py::object instance = type(message); // an instance of noc.Error
            instance.attr("kind") = kind;
            PyErr_SetObject(type.ptr(), instance.ptr());
        };
        try {
            if (p) std::rethrow_exception(p);
        } catch (const noc::Error& e) {
            raise(error, e.what(), noc::error_kind_name(e.kind()));
        } catch (const noc::python::Cancelled& e) {
            raise(cancelled, e.what(), "cancelled");
        }
    });
    noc::python::bind_pack(m);
    noc::python::bind_work(m);
    noc::python::bind_devices(m);
    noc::python::bind_feedback(m);
    noc::python::bind_atlas(m);
}
