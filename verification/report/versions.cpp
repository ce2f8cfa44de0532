// library_versions() (declared in provenance.hpp): kept apart because it is the one file
// that includes every library's version header.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <H5public.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include <nlohmann/json.hpp>
#include <openssl/opensslv.h>
#include <png.h>
#include <toml++/toml.h>

#if __has_include(<IpoptConfig.h>)
#include <IpoptConfig.h>
#elif __has_include(<coin/IpoptConfig.h>)
#include <coin/IpoptConfig.h>
#endif
#if __has_include(<ginac/version.h>)
#include <ginac/version.h>
#endif

#include "report/provenance.hpp"

namespace mpo::report {
namespace {

std::string dotted(long major, long minor, long patch) {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

std::string hdf5_version() {
  unsigned major = 0, minor = 0, release = 0;
  if (H5get_libversion(&major, &minor, &release) < 0) return "unknown";
  return dotted(major, minor, release);
}

std::string freetype_version() {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) return "unknown";
  FT_Int major = 0, minor = 0, patch = 0;
  FT_Library_Version(library, &major, &minor, &patch);
  FT_Done_FreeType(library);
  return dotted(major, minor, patch);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> library_versions() {
  std::vector<std::pair<std::string, std::string>> v;
#if defined(__clang__)
  v.emplace_back("compiler", std::string("clang ") + __VERSION__);
#else
  v.emplace_back("compiler", std::string("gcc ") + __VERSION__);
#endif
  v.emplace_back("C++ standard", std::to_string(__cplusplus));
  v.emplace_back("CMake (build)", MPO_REPORT_CMAKE_VERSION);
  v.emplace_back("Eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION));
  v.emplace_back("HDF5", hdf5_version());
#ifdef IPOPT_VERSION
  v.emplace_back("Ipopt (headers)", IPOPT_VERSION);
#else
  v.emplace_back("Ipopt (headers)", "unknown");
#endif
#ifdef GINACLIB_MAJOR_VERSION
  v.emplace_back("GiNaC (headers)", dotted(GINACLIB_MAJOR_VERSION, GINACLIB_MINOR_VERSION, GINACLIB_MICRO_VERSION));
#else
  v.emplace_back("GiNaC (headers)", "unknown");
#endif
  v.emplace_back("FreeType", freetype_version());
  v.emplace_back("libpng", png_get_libpng_ver(nullptr));
  v.emplace_back("nlohmann json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH));
  v.emplace_back("toml++", dotted(TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH));
  v.emplace_back("OpenSSL (headers)", OPENSSL_VERSION_TEXT);
  return v;
}

}  // namespace mpo::report
