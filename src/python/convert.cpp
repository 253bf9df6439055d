#include "python/convert.h"

#include <cmath>
#include <sstream>

namespace paperfold::python {
namespace {
// Both types live in the module's state for the life of the interpreter (pybind11's own pattern for
// exception types: the objects are leaked on purpose, as the module is never unloaded).
PyObject* error_type = nullptr;
PyObject* warning_type = nullptr;

std::string shape_text(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s << (k ? ", " : "") << a.shape(k);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

py::array_t<double, py::array::c_style | py::array::forcecast> checked(const py::handle& value, const char* what, int columns) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!a) raise_error("bad_shape", std::string(what) + " must be an array of numbers of shape (n, " + std::to_string(columns) + ")");
  if (a.ndim() != 2 || a.shape(1) != columns)
    raise_error("bad_shape", std::string(what) + " must have shape (n, " + std::to_string(columns) + "), not " + shape_text(a));
  return a;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

void register_error_types(py::module_& m) {
  error_type = PyErr_NewExceptionWithDoc("paperfold.Error",
                                         "Bad input, with the CLI's message \"[code]: text\"; .code is the code.",
                                         PyExc_ValueError, nullptr);
  warning_type = PyErr_NewExceptionWithDoc("paperfold.Warning", "A warning of the fold, \"[code]: text\".",
                                           PyExc_UserWarning, nullptr);
  m.add_object("Error", py::handle(error_type));
  m.add_object("Warning", py::handle(warning_type));
}

void raise_error(const std::vector<Message>& messages) {
  std::string text;
  for (const auto& m : messages) {
    if (!text.empty()) text += '\n';
    text.append("[").append(m.code).append("]: ").append(m.text);
  }
  py::object e = py::handle(error_type)(text);
  e.attr("code") = messages.empty() ? std::string("internal") : messages.front().code;
  PyErr_SetObject(error_type, e.ptr());
  throw py::error_already_set();
}

void raise_error(const std::string& code, const std::string& text) {
  raise_error(std::vector<Message>{{Message::Severity::Error, code, text, -1}});
}

void warn(const std::vector<Message>& messages) {
  for (const auto& m : messages) {
    const std::string text = "[" + m.code + "]: " + m.text;
    if (PyErr_WarnEx(warning_type, text.c_str(), 1) < 0) throw py::error_already_set();
  }
}

std::vector<Vec2> points2(const py::handle& value, const char* what) {
  auto a = checked(value, what, 2);
  auto r = a.unchecked<2>();
  std::vector<Vec2> out(size_t(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[size_t(i)] = Vec2(r(i, 0), r(i, 1));
  return out;
}

std::vector<Vec3> points3(const py::handle& value, const char* what) {
  auto a = checked(value, what, 3);
  auto r = a.unchecked<2>();
  std::vector<Vec3> out(size_t(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[size_t(i)] = Vec3(r(i, 0), r(i, 1), r(i, 2));
  return out;
}

py::array_t<double> array_of(const std::vector<Vec2>& points) {
  py::array_t<double> a({py::ssize_t(points.size()), py::ssize_t(2)});
  auto w = a.mutable_unchecked<2>();
  for (size_t i = 0; i < points.size(); ++i) w(py::ssize_t(i), 0) = points[i].x(), w(py::ssize_t(i), 1) = points[i].y();
  return a;
}

py::array_t<double> array_of(const std::vector<Vec3>& points) {
  py::array_t<double> a({py::ssize_t(points.size()), py::ssize_t(3)});
  auto w = a.mutable_unchecked<2>();
  for (size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) w(py::ssize_t(i), k) = points[i][k];
  return a;
}

FoldOptions options_from(const FoldOptions& base, const py::kwargs& options) {
  FoldOptions o = base;
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    const OptionField* f = find_option_field(name);
    if (!f) raise_error("bad_option", "unknown option " + name);
    if (f->type == OptionField::Type::Bool) {
      if (!py::isinstance<py::bool_>(value)) raise_error("bad_option", name + " takes True or False, not " + std::string(py::repr(value)));
      *f->as_bool(o) = value.cast<bool>();
      continue;
    }
    if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)))
      raise_error("bad_option", name + " takes a number, not " + std::string(py::repr(value)));
    const double d = value.cast<double>();
    if (std::string bad = set_option_number(*f, d, name, number_text(d), o); !bad.empty()) raise_error("bad_option", bad);
  }
  if (std::string bad = validate_options(o); !bad.empty()) raise_error("bad_option", bad);
  return o;
}

py::dict options_dict(const FoldOptions& options) {
  FoldOptions o = options;
  py::dict d;
  for (const auto& f : fold_option_fields()) {
    if (f.type == OptionField::Type::Bool) d[f.name] = *f.as_bool(o);
    else if (f.as_double) d[f.name] = *f.as_double(o);
    else d[f.name] = *f.as_int(o);
  }
  return d;
}

}  // namespace paperfold::python
