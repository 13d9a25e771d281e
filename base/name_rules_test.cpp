#include "base/name_rules.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <string>

using ricecal::is_identifier;
using ricecal::name_problem;

TEST_CASE("Identifiers are letters, digits and _, not starting with a digit", "[base]") {
  CHECK(is_identifier("x1"));
  CHECK(is_identifier("_a_B9"));
  CHECK(is_identifier(std::string(64, 'a')));
  CHECK_FALSE(is_identifier(""));
  CHECK_FALSE(is_identifier("1x"));
  CHECK_FALSE(is_identifier("a,b"));
  CHECK_FALSE(is_identifier("a\nb"));
  CHECK_FALSE(is_identifier("a b"));
  CHECK_FALSE(is_identifier("a\"b"));
  CHECK_FALSE(is_identifier("\xC3\xA9t\xC3\xA9"));
  CHECK_FALSE(is_identifier(std::string(65, 'a')));
}

TEST_CASE("Name problems say where and quote a short, printable name", "[base]") {
  CHECK(name_problem("a,b").find("',' at character 2") != std::string::npos);
  CHECK(name_problem("a\nb").find("byte \\x0A at character 2") != std::string::npos);
  CHECK(name_problem("9a").find("starts with '9'") != std::string::npos);
  // A 300 000-character name is refused at once, quoted cut to 40 characters.
  const std::string huge(300000, 'a');
  const std::string p = name_problem(huge);
  CHECK(p.find("300000 characters") != std::string::npos);
  CHECK(p.size() < 200);
}
