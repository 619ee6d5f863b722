#pragma once

// Python classes of options structs from their one description
// (util/options_visit.h), after pycolmap: artis.FhdofOptions() with an
// attribute per field (docstring = the field's documentation, default = the
// struct's), enums as their names, nested structs as attributes of their own
// class, to_dict() / from_dict() with the keys of the JSON and YAML configs,
// and keyword construction FhdofOptions(grid_cols=32).

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "artis/util/options_json.h"
#include "bindings.h"

namespace artis::python {

/// JSON -> Python (objects as dicts; the strings "inf", "-inf", "nan" that
/// options JSON uses for such floats as Python floats).
py::object JsonToPy(const nlohmann::json& j);
/// Python (dict, list, str, bool, int, float; inf as float) -> JSON.
nlohmann::json PyToJson(const py::handle& o);

template <class F>
struct IsVector : std::false_type {};
template <class F>
struct IsVector<std::vector<F>> : std::true_type {};

/// The visitor that defines one property per field on a py::class_<Root>;
/// `Base` reaches the visited struct S from a Root (flat Nested("")).
template <class Root, class S, class Base>
class OptionsClassBinder {
 public:
  OptionsClassBinder(py::class_<Root>* cls, Base base)
      : cls_(cls), base_(std::move(base)) {}

  template <class A>
  void Field(const std::string& name, A access, const std::string& doc) {
    using F = util::FieldType<S, A>;
    auto ref = [base = base_, access](Root& r) -> F& {
      return std::invoke(access, base(r));
    };
    // Every type through its codec: enums as names, lists as lists, the
    // same strict checks as the configs (ValueError naming the field).
    using Codec = util::OptionCodec<F>;
    std::string full_doc = doc;
    if constexpr (util::HasEnumNames<F>::value) {
      full_doc += " (" + util::EnumNameList<F>(", ") + ")";
    }
    cls_->def_property(
        name.c_str(),
        [ref](Root& r) {
          py::object v = JsonToPy(Codec::ToJson(ref(r)));
          // Fixed-size fields (cv::Scalar, std::array) read as tuples.
          if constexpr (!IsVector<F>::value) {
            if (py::isinstance<py::list>(v)) return py::object(py::tuple(v));
          }
          return v;
        },
        [ref, name](Root& r, const py::object& v) {
          try {
            Codec::FromJson(PyToJson(v), &ref(r));
          } catch (const std::invalid_argument& e) {
            throw py::value_error(name + " = " +
                                  py::repr(v).cast<std::string>() + ": " +
                                  e.what());
          }
        },
        full_doc.c_str());
  }

  template <class A>
  void Nested(const std::string& name, A access, const std::string& = "") {
    using N = util::FieldType<S, A>;
    auto ref = [base = base_, access](Root& r) -> N& {
      return std::invoke(access, base(r));
    };
    if (name.empty()) {  // flat: the nested fields are the root's
      OptionsClassBinder<Root, N, decltype(ref)> inner(cls_, ref);
      N::Visit(inner);
      return;
    }
    cls_->def_property(
        name.c_str(),
        py::cpp_function([ref](Root& r) -> N& { return ref(r); },
                         py::return_value_policy::reference_internal),
        py::cpp_function([ref](Root& r, const N& v) { ref(r) = v; }),
        ("the " + name + " options").c_str());
  }

 private:
  py::class_<Root>* cls_;
  Base base_;
};

/// Binds T as class `name`; its nested structs must be bound before.
template <class T>
py::class_<T> BindOptionsClass(py::module_& m,
                               const char* name,
                               const char* doc) {
  py::class_<T> cls(m, name, doc);
  const std::string what = name;
  cls.def(py::init([what](const py::kwargs& kwargs) {
            T o;
            util::ApplyOptionsJson(PyToJson(kwargs), &o, what);
            return o;
          }),
          "Defaults, with the given fields (keyword = field name) set.");
  auto self = [](T& t) -> T& { return t; };
  OptionsClassBinder<T, T, decltype(self)> binder(&cls, self);
  T::Visit(binder);
  cls.def(
      "to_dict",
      [](const T& o) { return JsonToPy(util::OptionsToJson(o)); },
      "Every field as a nested dict (the keys of the JSON / YAML configs).");
  cls.def_static(
      "fields",
      [] {
        py::list out;
        for (const auto& leaf : util::OptionLeaves<T>()) {
          out.append(
              py::make_tuple(leaf.path, util::OptionTypeName(leaf), leaf.doc));
        }
        return out;
      },
      "Every field as (dotted path, type, documentation); type is int, "
      "float, bool, string, 'a|b|c' (the names of an enum) or '... list'.");
  cls.def(
      "to_json",
      [](const T& o) { return util::OptionsToJson(o).dump(); },
      "Every field as nested JSON text (what --config and the *_json "
      "arguments read).");
  cls.def_static(
      "from_dict",
      [what](const py::dict& d) {
        T o;
        util::ApplyOptionsJson(PyToJson(d), &o, what);
        return o;
      },
      py::arg("d"),
      "Defaults overlaid with a (partial, nested or dotted) dict; unknown "
      "keys, wrong types and bad enum names raise ValueError.");
  cls.def(
      "check",
      [](const T& o) {
        std::string why;
        const bool ok = o.Check(&why);
        return py::make_tuple(ok, why);
      },
      "(ok, why): whether the options are valid, and why not.");
  cls.def("__eq__", [](const T& a, const T& b) {
    return util::OptionsToJson(a) == util::OptionsToJson(b);
  });
  cls.def("__repr__", [what](const T& o) {
    return what + "(" + util::OptionsToJson(o).dump() + ")";
  });
  cls.def("__copy__", [](const T& o) { return T(o); });
  cls.def("__deepcopy__", [](const T& o, const py::dict&) { return T(o); });
  cls.def(py::pickle([](const T& o) { return util::OptionsToJson(o).dump(); },
                     [](const std::string& s) {
                       T o;
                       util::ApplyOptionsJsonText(s, &o, "pickle");
                       return o;
                     }));
  return cls;
}

}  // namespace artis::python
