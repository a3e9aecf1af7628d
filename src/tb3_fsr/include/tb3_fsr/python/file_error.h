// For the Python bindings only (tb3_fsr.core, tb3_sim2d.core; no core header includes pybind11): a C++ error
// in an input file (tb3_fsr::FileError) raised as a Python exception that carries the file and the field.
#pragma once

#include <string>

#include <pybind11/pybind11.h>

#include "tb3_fsr/common/file_error.h"

namespace tb3_fsr::python {

// A new exception class `name` of module m (a RuntimeError) with attributes file and field (None by default,
// as when Python code raises it with a message only).
inline pybind11::object fileErrorClass(pybind11::module_& m, const char* name, const char* doc) {
  pybind11::object cls = pybind11::reinterpret_steal<pybind11::object>(
      PyErr_NewExceptionWithDoc((m.attr("__name__").cast<std::string>() + "." + name).c_str(), doc,
                                PyExc_RuntimeError, nullptr));
  if (!cls) throw pybind11::error_already_set();
  cls.attr("file") = pybind11::none();
  cls.attr("field") = pybind11::none();
  m.attr(name) = cls;
  return cls;
}

// Sets the Python error: an instance of `cls` with e's message, file and field (None without a field).
inline void setFileError(const pybind11::handle& cls, const FileError& e) {
  pybind11::object error = cls(e.what());
  error.attr("file") = e.file();
  error.attr("field") = e.field().empty() ? pybind11::object(pybind11::none()) : pybind11::str(e.field());
  PyErr_SetObject(cls.ptr(), error.ptr());
}

}  // namespace tb3_fsr::python
