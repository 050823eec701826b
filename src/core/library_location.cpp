#include "library_location.hpp"

#include <dlfcn.h>

#include <filesystem>

namespace colibri::internal {
namespace {
void Anchor() {}
}  // namespace

std::string LibraryDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&Anchor), &info) == 0 || !info.dli_fname) return "";
  std::error_code ec;
  const std::filesystem::path lib = std::filesystem::weakly_canonical(info.dli_fname, ec);
  if (ec) return "";
  return lib.parent_path().string();
}

}  // namespace colibri::internal
