// The simulation library's machine code (label "objects": it reads the built archive with nm and
// objdump, which sanitizers cannot improve). Bit-identical results on every x86-64 CPU need:
// - no call into a libm function that glibc dispatches by CPU feature (sin, cos, atan2, exp,
//   log, pow, ... have FMA and AVX2 variants): the simulation uses sim/det_math.hpp instead;
// - no ERFA function that calls them (eraEpv00, eraMoon98: sim/ephemeris/solar_system_series.hpp
//   replaces them). The ERFA functions the library may use compute with arithmetic, floor and
//   fmod only (calendar and time-scale conversions, the Earth rotation angle);
// - no fused multiply-add instruction: the build's -ffp-contract=off forbids contraction, but
//   GCC 12's SLP vectorizer contracted the AVX-512 gravity kernel anyway (sim/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string output_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe.get()) != nullptr) out += buffer;
  return out;
}

const std::set<std::string> kDispatchedLibm = {
    "sin",   "cos",   "tan",   "sincos", "asin", "acos",    "atan",  "atan2", "sinh", "cosh",  "tanh",
    "asinh", "acosh", "atanh", "exp",    "exp2", "exp10",   "expm1", "log",   "log2", "log10", "log1p",
    "pow",   "cbrt",  "hypot", "sinf",   "cosf", "sincosf", "expf",  "exp2f", "logf", "log2f", "powf"};
// eraTaiutc, eraTttai and eraUtctai are calendar and leap-second arithmetic (no transcendental
// function). eraBp00 turns the constant frame-bias angles (below 1e-7 rad) into a matrix, once,
// for EME2000 trajectory files only: it is not on the integration's path.
const std::set<std::string> kAllowedErfa = {"eraCal2jd", "eraJd2cal", "eraDtf2d",  "eraD2dtf", "eraEra00",
                                            "eraTaiutc", "eraTttai",  "eraUtctai", "eraBp00"};

// The forbidden undefined symbols in `nm --undefined-only` output (names as nm prints them,
// with or without a @GLIBC version).
std::set<std::string> forbidden_references(const std::string& nm_output) {
  std::set<std::string> found;
  std::istringstream in(nm_output);
  std::string line;
  const std::regex undefined(R"(^\s*U\s+([A-Za-z0-9_]+)(@.*)?$)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (!std::regex_match(line, m, undefined)) continue;
    const std::string name = m[1];
    if (kDispatchedLibm.count(name) != 0) found.insert(name);
    if (name.rfind("era", 0) == 0 && kAllowedErfa.count(name) == 0) found.insert(name);
  }
  return found;
}

std::size_t fma_instructions(const std::string& disassembly) {
  const std::regex fma(R"(\bv?f(n)?m(add|sub|addsub|subadd)(132|213|231)[ps][sd]\b)");
  return static_cast<std::size_t>(
      std::distance(std::sregex_iterator(disassembly.begin(), disassembly.end(), fma), std::sregex_iterator()));
}

TEST(SimObjects, NoDispatchedLibmOrErfaSeriesReferences) {
  const std::string nm = output_of("nm --undefined-only '" FORMFLIGHT_SIM_LIBRARY "' 2>/dev/null");
  ASSERT_NE(nm.find(" U "), std::string::npos) << "nm gave no output for " FORMFLIGHT_SIM_LIBRARY;
  std::string names;
  for (const auto& n : forbidden_references(nm)) names += n + " ";
  EXPECT_EQ(names, "") << "the simulation library calls functions whose bits depend on the CPU";
}

TEST(SimObjects, NoFusedMultiplyAdd) {
  const std::string code = output_of("objdump -d --no-show-raw-insn '" FORMFLIGHT_SIM_LIBRARY "' 2>/dev/null");
  ASSERT_GT(code.size(), 10000u) << "objdump gave no disassembly";
  EXPECT_EQ(fma_instructions(code), 0u);
}

// Designed to fail: the checks see a libm call, a series of ERFA and an FMA in text that has them.
TEST(SimObjects, ChecksSeeWhatTheyLookFor) {
  const std::string nm =
      "foo.o:\n                 U atan2\n                 U eraEpv00\n                 U eraJd2cal\n"
      "                 U pow@GLIBC_2.29\n                 U sqrt\n";
  EXPECT_EQ(forbidden_references(nm), (std::set<std::string>{"atan2", "eraEpv00", "pow"}));
  EXPECT_EQ(fma_instructions("  1d39:\tvfmsubadd132pd %xmm1,%xmm0,%xmm14\n  1d40:\tvmulpd %xmm1,%xmm2,%xmm3\n"
                             "  1d44:\tvfnmadd231sd %xmm1,%xmm2,%xmm3\n"),
            2u);
}

}  // namespace
