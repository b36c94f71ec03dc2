#pragma once
// One fuzz target = one file fuzz/targets/NAME.cpp of the form
//
//   #include "fuzz/fuzz_target.hpp"
//   FORMFLIGHT_FUZZ_TARGET(NAME) { ...use `input` (std::string_view)...; }
//
// with a seed corpus in fuzz/corpus/NAME/ (or a folder named in fuzz/CMakeLists.txt) and a
// dictionary fuzz/dictionaries/NAME.dict. The body returns normally for every input it rejects
// cleanly (the parser's own error type); anything else (another exception, a crash, a sanitizer
// finding) is a bug. The same file is compiled two ways (fuzz/CMakeLists.txt):
//  * with FORMFLIGHT_LIBFUZZER (clang, -DFORMFLIGHT_FUZZ=ON): the body is LLVMFuzzerTestOneInput
//    of the executable fuzz_NAME;
//  * otherwise: the body is registered by name, and test_fuzz_regressions (default test label)
//    runs it on every file of fuzz/regressions/NAME/ (crashers found earlier) and of the corpus.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace ff::fuzz {

using TargetFunction = void (*)(std::string_view input);

inline std::map<std::string, TargetFunction>& targets() {
  static std::map<std::string, TargetFunction> registry;
  return registry;
}

inline bool register_target(const char* name, TargetFunction f) {
  targets()[name] = f;
  return true;
}

}  // namespace ff::fuzz

#ifdef FORMFLIGHT_LIBFUZZER
#define FORMFLIGHT_FUZZ_TARGET(name)                                                  \
  static void fuzz_one_##name(std::string_view input);                                \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    fuzz_one_##name(std::string_view(reinterpret_cast<const char*>(data), size));     \
    return 0;                                                                         \
  }                                                                                   \
  static void fuzz_one_##name(std::string_view input)
#else
#define FORMFLIGHT_FUZZ_TARGET(name)                                                                               \
  static void fuzz_one_##name(std::string_view input);                                                             \
  [[maybe_unused]] static const bool fuzz_registered_##name = ::ff::fuzz::register_target(#name, fuzz_one_##name); \
  static void fuzz_one_##name(std::string_view input)
#endif
