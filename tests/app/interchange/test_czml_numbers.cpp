// The CZML writer's fast number texts against the general routines they stand for: a whole
// number of metres as the shortest round-trip text (std::to_chars), a velocity with 4 decimals
// as std::to_chars in fixed form, trailing zeros dropped. Millions of values, the exact halves
// and the values either side of them, zeros of both signs, and numbers whose exponent form is
// the shorter ("7e+06").
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <random>
#include <string>

#include "app/interchange/czml_numbers.hpp"

namespace {

std::string shortest(double x) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

std::string fixed4(double x) {
  char buffer[48];
  std::string text(buffer, std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, 4).ptr);
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text == "-0" ? "0" : text;
}

std::string metres_text(double x) {
  std::string out;
  ff::czml::append_metres(out, x);
  return out;
}

std::string fixed4_text(double x) {
  std::string out;
  ff::czml::append_fixed4(out, x);
  return out;
}

TEST(CzmlNumbers, WholeMetresAsTheShortestText) {
  for (const double x : {0.0, -0.0, 1.0, -1.0, 7e6, -7e6, 6378137.0, 6378130.0, 1e15, -123456789012345.0, 1e20})
    EXPECT_EQ(metres_text(x), shortest(x)) << x;
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> position(-5e7, 5e7);
  for (int n = 0; n < 2000000; ++n) {
    const double x = std::round(position(random));
    ASSERT_EQ(metres_text(x), shortest(x)) << x;
  }
}

TEST(CzmlNumbers, VelocitiesWithFourDecimals) {
  for (const double x : {0.0, -0.0, 0.00005, -0.00005, 0.00004999, 1.23455, -1.23455, 2.5e-5, 7500.0, -7612.34565, 1e-9,
                         -1e-9, 0.0001, 1e8, 3e9})
    EXPECT_EQ(fixed4_text(x), fixed4(x)) << x;
  std::mt19937_64 random(34);
  std::uniform_real_distribution<double> velocity(-9000.0, 9000.0);
  for (int n = 0; n < 2000000; ++n) {
    const double x = velocity(random);
    ASSERT_EQ(fixed4_text(x), fixed4(x)) << x;
    // A decimal half at the fifth place and its neighbours, where rounding is decided by the
    // double's exact value.
    const double half = (std::floor(x * 1e4) + 0.5) / 1e4;
    for (const double y : {half, std::nextafter(half, 0.0), std::nextafter(half, 1e9)})
      ASSERT_EQ(fixed4_text(y), fixed4(y)) << y;
  }
}

TEST(CzmlNumbers, TheReferenceTellsTheTextsApart) {
  // The comparison is live: a value off by one unit of the last place writes another text.
  EXPECT_NE(fixed4_text(1.2346), fixed4(1.2345));
  EXPECT_NE(metres_text(6378138.0), shortest(6378137.0));
}

}  // namespace
