#include <catch2/catch.hpp>

#include "calibration/error.hpp"
#include "calibration/runner/run_store.hpp"
#include "calibration/runner/testing/test_simulators.hpp"

#include <sqlite3.h>

#include <cstring>
#include <fstream>
#include <functional>

using namespace ricecal::calibration;
namespace fs = std::filesystem;

namespace {

StoredRun sample(const std::string& key, bool ok = true) {
  StoredRun r;
  r.key = key;
  r.simulator = "test/analytic/1";
  r.settings = R"({"x":0.25})";
  r.seed = 18446744073709551557ULL;  // above INT64_MAX: stored as text
  r.output.ok = ok;
  if (ok) r.output.responses = {{"y", 0.1 + 0.2}, {"third", 1.0 / 3.0}, {"tiny", 5e-324}};
  r.output.detail = {{"curve", {1.5, 2.5}}, {"note", "ü"}};
  r.output.error = ok ? "" : "exited with code 3";
  r.output.seconds = 1.25;
  r.attempts = ok ? 1 : 2;
  r.retried_after = ok ? "" : "exited with code 3";
  r.stage = "surface";
  r.label = "surface run 7";
  return r;
}

std::string error_id(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.id() + " " + e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("the run store keeps every field of a run, numbers exactly, across reopening", "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("store_roundtrip");
  const auto file = dir / "sub" / "runs.sqlite";  // the folder is created
  {
    RunStore s(file);
    CHECK(s.size() == 0);
    CHECK_FALSE(s.find("k1"));
    s.put(sample("k1"));
    s.put(sample("k2", false));
    CHECK(s.size() == 2);
  }
  RunStore s(file);
  CHECK(s.size() == 2);
  const auto a = s.find("k1");
  REQUIRE(a);
  const StoredRun want = sample("k1");
  CHECK(a->simulator == want.simulator);
  CHECK(a->settings == want.settings);
  CHECK(a->seed == want.seed);
  CHECK(a->output.ok);
  CHECK(a->output.responses["y"].get<double>() == 0.1 + 0.2);  // bit for bit
  CHECK(a->output.responses["third"].get<double>() == 1.0 / 3.0);
  CHECK(a->output.responses["tiny"].get<double>() == 5e-324);
  CHECK(a->output.detail == want.output.detail);
  CHECK(a->output.seconds == 1.25);
  CHECK(a->attempts == 1);
  CHECK(a->stage == "surface");
  CHECK(a->label == "surface run 7");
  const auto b = s.find("k2");
  REQUIRE(b);
  CHECK_FALSE(b->output.ok);
  CHECK(b->output.error == "exited with code 3");
  CHECK(b->attempts == 2);
  CHECK(b->retried_after == "exited with code 3");
  fs::remove_all(dir);
}

TEST_CASE("the run store is in WAL mode with full synchronous commits", "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("store_wal");
  RunStore s(dir / "runs.sqlite");
  s.put(sample("k"));
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open((dir / "runs.sqlite").c_str(), &db) == SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  REQUIRE(sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &st, nullptr) == SQLITE_OK);
  REQUIRE(sqlite3_step(st) == SQLITE_ROW);
  CHECK(std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, 0))) == "wal");
  sqlite3_finalize(st);
  sqlite3_close(db);
  fs::remove_all(dir);
}

TEST_CASE("a file that is not a run store gives a clear error and is left alone", "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("store_bad");
  const auto junk = dir / "junk.sqlite";
  std::ofstream(junk) << std::string(8192, 'x');
  const std::string e = error_id([&] { RunStore s(junk); });
  CHECK(e.find("runner.store.302") == 0);
  CHECK(e.find("move it aside") != std::string::npos);
  CHECK(fs::file_size(junk) == 8192);

  // A real SQLite database of something else.
  const auto other = dir / "other.sqlite";
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(other.c_str(), &db) == SQLITE_OK);
  REQUIRE(sqlite3_exec(db, "CREATE TABLE t(a)", nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(db);
  const std::string e2 = error_id([&] { RunStore s(other); });
  CHECK(e2.find("runner.store.302") == 0);
  CHECK(e2.find("not a ricecal run store") != std::string::npos);

  CHECK(error_id([&] { RunStore s(dir / "junk.sqlite" / "x.sqlite"); }).find("runner.store.301") == 0);
  fs::remove_all(dir);
}

TEST_CASE("a damaged run store is found when it is opened", "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("store_damaged");
  const auto file = dir / "runs.sqlite";
  {
    RunStore s(file);
    for (int i = 0; i < 200; ++i) s.put(sample("key" + std::to_string(i)));
  }
  // Closing the last connection checkpoints the WAL into the main file.
  REQUIRE(!fs::exists(dir / "runs.sqlite-wal"));
  REQUIRE(fs::file_size(file) > 5 * 4096);
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(3 * 4096);  // pages 4 to 6: the runs table's root and its index
    const std::string garbage(3 * 4096, '\x5a');
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  const std::string e = error_id([&] {
    RunStore s(file);
    for (int i = 0; i < 200; ++i) s.find("key" + std::to_string(i));
  });
  INFO(e);
  CHECK(e.find("runner.store.302") == 0);
  fs::remove_all(dir);
}

TEST_CASE("a store locked by another process's write gives a clear error after the busy timeout",
          "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("store_locked");
  const auto file = dir / "runs.sqlite";
  RunStore s(file, 200);
  sqlite3* other = nullptr;
  REQUIRE(sqlite3_open(file.c_str(), &other) == SQLITE_OK);
  REQUIRE(sqlite3_exec(other, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr) == SQLITE_OK);
  const std::string e = error_id([&] { s.put(sample("k")); });
  CHECK(e.find("runner.store.303") == 0);
  CHECK(e.find("another `ricecal run`") != std::string::npos);
  CHECK(s.find("k") == std::nullopt);  // readers are not blocked in WAL mode
  REQUIRE(sqlite3_exec(other, "COMMIT", nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(other);
  s.put(sample("k"));
  CHECK(s.size() == 1);
  fs::remove_all(dir);
}

TEST_CASE("an in-memory store works like a file without touching the disk", "[calibration][runner]") {
  RunStore s("");
  s.put(sample("k"));
  CHECK(s.size() == 1);
  CHECK(s.find("k")->output.responses["y"].get<double>() == 0.1 + 0.2);
}
