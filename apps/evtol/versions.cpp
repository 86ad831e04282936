#include "versions.hpp"

#include <SuiteSparse_config.h>
#include <gmsh.h>
#include <vtkVersion.h>

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <fmt/format.h>
#include <spdlog/version.h>
#include <toml++/toml.h>

namespace evtol::app {

std::string dependency_versions() {
  int ss[3] = {0, 0, 0};
  SuiteSparse_version(ss);
  return fmt::format(
      "Eigen {}.{}.{}\nSuiteSparse {}.{}.{}\nfmt {}.{}.{}\nspdlog {}.{}.{}\nVTK {}\ngmsh {}\ntoml++ {}.{}.{}\nCLI11 {}\n",
      EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, ss[0], ss[1], ss[2], FMT_VERSION / 10000,
      FMT_VERSION / 100 % 100, FMT_VERSION % 100, SPDLOG_VER_MAJOR, SPDLOG_VER_MINOR, SPDLOG_VER_PATCH,
      vtkVersion::GetVTKVersion(), GMSH_API_VERSION, TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH, CLI11_VERSION);
}

}  // namespace evtol::app
