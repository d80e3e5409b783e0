#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "codecs/codecs.h"

namespace hoverlab {
namespace {

constexpr const char* kModuleFile = "libhoverlab_opencv_codecs.so";
constexpr const char* kEntry = "hoverlab_codec_module";

const CodecModule* Load() {
  namespace fs = std::filesystem;
  std::error_code ignored;
  const fs::path beside_executable = fs::read_symlink("/proc/self/exe", ignored).parent_path() / kModuleFile;
  std::string tried;
  for (const fs::path& file : {beside_executable, fs::path(HOVERLAB_CODECS_MODULE_PATH)}) {
    if (!fs::exists(file)) {
      tried += (tried.empty() ? "" : ", ") + file.string();
      continue;
    }
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: its objects outlive any caller
    if (handle == nullptr) throw std::runtime_error(file.string() + ": cannot load the codec module: " + dlerror());
    using Entry = const CodecModule* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, kEntry));
    if (entry == nullptr) throw std::runtime_error(file.string() + ": no " + kEntry + " in the codec module");
    return entry();
  }
  throw std::runtime_error(std::string("the codec module ") + kModuleFile + " is missing (looked for " + tried +
                           "); rebuild hoverlab");
}

}  // namespace

const CodecModule& Codecs() {
  static const CodecModule* module = Load();
  return *module;
}

}  // namespace hoverlab
