#include "doe/design_by_name.hpp"

#include <catch2/catch.hpp>

#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

namespace {
DesignSpec spec(std::string type, std::size_t k) {
  DesignSpec s;
  s.type = std::move(type);
  for (std::size_t i = 0; i < k; ++i) s.factors.push_back({"x" + std::to_string(i + 1), "mm", 0.0, 1.0});
  return s;
}
}  // namespace

TEST_CASE("Every design name makes its design with the documented default centre points", "[doe]") {
  CHECK(design_names() == std::vector<std::string_view>{"bbd", "ccd", "factorial", "fractional", "pb"});
  const Design bbd = make_design(spec("bbd", 3));
  CHECK(bbd.kind == "box_behnken");
  CHECK(bbd.runs() == 17);  // 12 + 5 centre points
  const Design ccd = make_design(spec("ccd", 3));
  CHECK(ccd.kind == "central_composite");
  CHECK(ccd.runs() == 20);                                            // 8 + 6 + 6
  CHECK(ccd.coded.col(0).maxCoeff() == Approx(std::pow(8.0, 0.25)));  // rotatable by default
  CHECK(make_design(spec("factorial", 3)).runs() == 8);
  DesignSpec frac = spec("fractional", 4);
  frac.generators = {"D=ABC"};
  CHECK(make_design(frac).runs() == 8);
  DesignSpec pb = spec("pb", 5);
  pb.runs = 20;
  pb.centre_points = 2;
  CHECK(make_design(pb).runs() == 22);
}

TEST_CASE("A named design takes alpha by name or number, and a seed for its run order", "[doe]") {
  DesignSpec s = spec("ccd", 2);
  s.alpha = "face";
  CHECK(make_design(s).coded.col(0).maxCoeff() == 1.0);
  s.alpha = "1.5";
  CHECK(make_design(s).coded.col(0).maxCoeff() == 1.5);
  s.seed = 7;
  const Design a = make_design(s), b = make_design(s);
  CHECK(a.run_order == b.run_order);
  CHECK(a.run_order.size() == a.runs());
}

TEST_CASE("Bad design specs name the field: type, alpha, factor range, factor count", "[doe]") {
  std::string what;
  CHECK(error_id([&] { make_design(spec("taguchi", 3)); }, &what) == "doe.design.118");
  CHECK_THAT(what, Catch::Contains("[doe.design.118] type: \"taguchi\" is not a design; use one of bbd, ccd"));
  DesignSpec s = spec("ccd", 2);
  for (const char* bad : {"wide", "-1", "0", "1.5x", ""}) {
    s.alpha = bad;
    INFO(bad);
    CHECK(error_id([&] { make_design(s); }, &what) == "doe.design.115");
    CHECK_THAT(what, Catch::StartsWith("[doe.design.115] alpha:"));
  }
  DesignSpec r = spec("bbd", 3);
  r.factors[1].high = -1.0;
  CHECK(error_id([&] { make_design(r); }, &what) == "doe.coding.101");
  CHECK_THAT(what, Catch::Contains("factor x2/high: high -1 must be greater than low 0"));
  CHECK(error_id([&] { make_design(spec("bbd", 2)); }) == "doe.design.111");
}
