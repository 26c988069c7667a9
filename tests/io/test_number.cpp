// Number text: decimals and rationals keep their text; bad text is rejected.
#include <catch2/catch.hpp>

#include "ics/io/error.hpp"
#include "ics/io/number.hpp"

using namespace ics::io;

TEST_CASE("decimals and rationals parse and keep their text", "[number]") {
  CHECK(parse_number("0.1", "f").value == 0.1);
  CHECK(parse_number("0.1", "f").text == "0.1");
  CHECK(parse_number("-2.5e-3", "f").value == -2.5e-3);
  CHECK(parse_number("1/3", "f").value == Approx(1.0 / 3));
  CHECK(parse_number("1/3", "f").text == "1/3");
  CHECK(parse_number("7", "f").value == 7);
  CHECK(parse_number("0.1000000000000000000001", "f").text == "0.1000000000000000000001");
}

TEST_CASE("bad numbers are rejected naming the field", "[number]") {
  for (const char* bad : {"", "abc", "1..2", "nan", "inf", "0x10", "1e", "--1", "1/0", "1/0.0", "1/", "/2", "1e999"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_number(bad, "polygon[0][1]"), InputError);
  }
  try {
    parse_number("abc", "polygon[0][1]");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("polygon[0][1]: "));
  }
  CHECK_THROWS_AS(parse_number(std::string(5000, '1'), "x"), InputError);
}
