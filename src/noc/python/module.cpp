// The Python module `noc`: read, bake and save packs, infer their textures, exact SDFs and text,
// over noc::noc. noc's errors become noc.Error (a RuntimeError) with the library's message and
// its kind ("file not found", "missing glyph", ...) as .kind.
#include "noc/python/bindings.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/version.hpp"

PYBIND11_MODULE(noc, m) {
    namespace py = pybind11;
    m.doc() = "noc: fonts baked into neural outline caches, their SDF textures and text";
    m.attr("__version__") = noc::kVersion;
    static py::exception<noc::Error> error(m, "Error", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const noc::Error& e) {
            py::object instance = py::handle(error.ptr())(e.what()); // an instance of noc.Error
            instance.attr("kind") = noc::error_kind_name(e.kind());
            PyErr_SetObject(error.ptr(), instance.ptr());
        }
    });
    noc::python::bind_pack(m);
    noc::python::bind_work(m);
}
