// What the Python module shares between its bindings: numpy arrays to and from the engine's vectors,
// keyword options to FoldOptions (by the names of fold_option_fields(), range-checked as the CLI does),
// and paperfold.Error, raised with the CLI's "[code]: text" message.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "core/sheet/options.h"
#include "core/sheet/types.h"

namespace paperfold::python {
namespace py = pybind11;

// paperfold.Error (a ValueError) and paperfold.Warning (a UserWarning), made once in the module init.
void register_error_types(py::module_& m);
// Raises paperfold.Error with message "[code]: text" (one line per message) and `.code` the first code.
[[noreturn]] void raise_error(const std::vector<Message>& messages);
[[noreturn]] void raise_error(const std::string& code, const std::string& text);
// Issues each message as a paperfold.Warning, "[code]: text".
void warn(const std::vector<Message>& messages);

// An array-like of shape (n, 2) or (n, 3), checked ("pattern must have shape (n, 2), not (4, 3)").
std::vector<Vec2> points2(const py::handle& value, const char* what);
std::vector<Vec3> points3(const py::handle& value, const char* what);
py::array_t<double> array_of(const std::vector<Vec2>& points);
py::array_t<double> array_of(const std::vector<Vec3>& points);

// `base` with each keyword applied; unknown names, wrong types and out-of-range values raise
// paperfold.Error [bad_option].
FoldOptions options_from(const FoldOptions& base, const py::kwargs& options);
py::dict options_dict(const FoldOptions& options);

}  // namespace paperfold::python
