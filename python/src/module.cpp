// ulc._ulc: the extension module behind the `ulc` Python package (docs/python.md).

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "python/src/bindings.hpp"
#include "ulc/params/yaml_fields.hpp"

namespace ulc::python {

CanFrame make_frame(std::uint32_t can_id, const py::bytes& data) {
  const std::string bytes = data;
  if (bytes.size() > 8) {
    throw py::value_error("frame 0x" + py::str("{:03X}").format(can_id).cast<std::string>() + ": " +
                          std::to_string(bytes.size()) + " data bytes, allowed 0..8");
  }
  if (can_id > 0x7FF) {
    throw py::value_error("can_id " + std::to_string(can_id) + " is not an 11-bit identifier (allowed 0..0x7FF)");
  }
  CanFrame f;
  f.id = can_id;
  f.len = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = static_cast<std::uint8_t>(bytes[i]);
  return f;
}

py::bytes payload(const CanFrame& frame) {
  const std::size_t n = frame.len > 8 ? 8 : frame.len;
  return {reinterpret_cast<const char*>(frame.data.data()), n};
}

namespace {

int module_anchor = 0;  // an object of this shared object: dladdr names the file it is in

/// <directory of _ulc.so>/../../params when it exists (the installed package:
/// <prefix>/share/ulc/python/ulc/_ulc.so next to <prefix>/share/ulc/params), else "".
std::string installed_params_dir() {
  Dl_info info{};
  if (dladdr(&module_anchor, &info) == 0 || info.dli_fname == nullptr) return {};
  namespace fs = std::filesystem;
  const fs::path params = fs::path(info.dli_fname).parent_path() / ".." / ".." / "params";
  std::error_code ec;
  if (!fs::is_directory(params, ec)) return {};
  return params.lexically_normal().string();
}

}  // namespace

const char* default_params_dir() noexcept {
  const char* env = std::getenv("ULC_PARAMS_DIR");  // NOLINT(concurrency-mt-unsafe): read-only
  if (env != nullptr && *env != '\0') return env;
  // Looked up once, at the first call (the module's place does not change while it is loaded).
  static const std::string installed = [] {
    try {
      return installed_params_dir();
    } catch (...) {  // std::bad_alloc: then the source tree's
      return std::string();
    }
  }();
  return installed.empty() ? ULC_PARAMS_DIR : installed.c_str();
}

}  // namespace ulc::python

PYBIND11_MODULE(_ulc, m) {
  m.doc() = "ULC (Universal Lat/Lon Controller) bindings: codec, controller, virtual Pacifica, "
            "scenario runner. Use the `ulc` package; docs/python.md.";
  // A bad parameter file or override names the field, its value and its range: ValueError.
  pybind11::register_exception<ulc::params::ParamError>(m, "ParamError", PyExc_ValueError);
  m.def("default_params_dir", &ulc::python::default_params_dir,
        "$ULC_PARAMS_DIR; else the installed params/ next to the installed package "
        "(<prefix>/share/ulc/params); else the repository's params/ the extension was built from.");
  ulc::python::bind_dbw(m);
  ulc::python::bind_core(m);
  ulc::python::bind_sim(m);
  ulc::python::bind_run(m);
}
