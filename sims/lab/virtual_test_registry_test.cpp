#include "sims/lab/virtual_test.hpp"

#include "sims/error.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <thread>
#include <vector>

using namespace ricecal::sims;
using nlohmann::json;

TEST_CASE("The virtual tests are listed once each, alphabetically, with their default settings", "[sims]") {
  std::string last;
  for (const auto& t : virtual_tests()) {
    CHECK(std::string(t.name) > last);
    last = t.name;
    const json d = t.defaults();
    CHECK(d.at("test") == t.name);
    for (const char* block : {"plant", "bonds", "materials", "contacts", "run"}) CHECK(d.contains(block));
    if (t.block[0]) CHECK(d.contains(t.block));
  }
  CHECK(find_virtual_test("bending") != nullptr);
  CHECK(find_virtual_test("bend") == nullptr);
}

TEST_CASE("Unknown tests, unknown top-level keys and a mismatched test name are refused with their path", "[sims]") {
  CHECK_THROWS_WITH(run_virtual_test("bend", json::object()),
                    Catch::Contains("unknown test 'bend'") && Catch::Contains("bending"));
  CHECK_THROWS_WITH(run_virtual_test("plant", json::parse(R"({"plnat": {}})")),
                    Catch::Contains("/plnat") && Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(run_virtual_test("plant", json::parse(R"({"test": "bending"})")),
                    Catch::Contains("sims.settings.104"));
  CHECK_THROWS_WITH(run_virtual_test("bending", json::parse(R"({"bending": {"span_m": 0.2}})")),
                    Catch::Contains("/bending/span_m") && Catch::Contains("exceeds sample length"));
  CHECK_THROWS_WITH(run_virtual_test("threshing", json::parse(R"({"threshing": {"release_angle_deg": -10}})")),
                    Catch::Contains("/threshing/release_angle_deg"));
  CHECK_THROWS_WITH(run_virtual_test("plant", json::parse(R"({"plant": {"primary_stalk": {"rings": 600}}})")),
                    Catch::Contains("/plant/primary_stalk/rings"));
}

TEST_CASE("The plant test reports the article's counts", "[sims]") {
  const json r = run_virtual_test("plant", json::object()).at("responses");
  CHECK(r.at("parts").at("primary_stalk").at("bodies") == 607);
  CHECK(r.at("parts").at("rachis").at("spheres") == 42);
  CHECK(r.at("bonds_per_class").at("primary_stalks") == 606 * 13);
}

TEST_CASE("derive-bonds prints the Table A7 comparison", "[sims]") {
  const json r = run_virtual_test("derive-bonds", json::object());
  CHECK(r.at("responses").at("rows").size() == 10);
  CHECK(r.at("table").get<std::string>().find("Verdicts") != std::string::npos);
}

TEST_CASE("Runs in several threads at once give the serial results and curves", "[sims]") {
  const json settings = json::parse(R"({"tensile": {"structure": "rachis"}, "run": {"density_scale": 1e6}})");
  auto strip = [](json r) {
    r["responses"].erase("timing");
    return r;
  };
  const json serial = strip(run_virtual_test("tensile", settings));
  REQUIRE(serial.at("curve").at("force_N").size() > 10);
  CHECK(serial.at("curve").at("displacement_m").size() == serial.at("curve").at("force_N").size());
  std::vector<json> parallel(4);
  std::vector<std::thread> threads;
  for (auto& out : parallel) threads.emplace_back([&] { out = strip(run_virtual_test("tensile", settings)); });
  for (auto& t : threads) t.join();
  for (const auto& out : parallel) CHECK(out == serial);
}

TEST_CASE("A progress observer sees the run advance to its end and does not change the result", "[sims]") {
  const json settings = json::parse(R"({"tensile": {"structure": "rachis"}, "run": {"density_scale": 1e6}})");
  double last = -1, total = 0;
  bool monotone = true;
  const json watched = run_virtual_test("tensile", settings, [&](const Progress& p) {
    monotone = monotone && p.done >= last;
    last = p.done, total = p.total;
  });
  CHECK(monotone);
  CHECK(total > 0);
  CHECK(last > 0);
  CHECK(watched.at("responses").at("stiffness_N_m") ==
        run_virtual_test("tensile", settings).at("responses").at("stiffness_N_m"));
}
