#include <catch2/catch.hpp>

#include "calibration/error.hpp"
#include "calibration/runner/command_simulator.hpp"
#include "calibration/runner/runner.hpp"
#include "calibration/runner/testing/test_simulators.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <thread>

using namespace ricecal::calibration;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Scripts {
  fs::path dir = testing::fresh_test_dir("command");
  ~Scripts() { fs::remove_all(dir); }
  // An executable script file with this body.
  std::string write(const std::string& name, const std::string& body) const {
    const fs::path p = dir / name;
    std::ofstream(p) << body;
    ::chmod(p.c_str(), 0755);
    return p.string();
  }
  json spec(const std::string& script, double timeout = 20) const {
    return {{"command", {script, "{input}", "{output}", "{seed}"}},
            {"timeout_s", timeout},
            {"work_dir", (dir / "work").string()}};
  }
  bool work_dir_empty() const { return !fs::exists(dir / "work") || fs::is_empty(dir / "work"); }
};

// Echoes x * 2 + seed, and passes an extra key through as detail.
const char* kGood = R"(#!/usr/bin/env python3
import json, sys
run = json.load(open(sys.argv[1]))
x = run["settings"]["x"]
json.dump({"responses": {"y": 2 * x + run["seed"], "seed_arg": int(sys.argv[3])}, "note": "hello"}, open(sys.argv[2], "w"))
)";

RunOutput run_once(const json& spec, const json& settings = {{"x", 1.5}}, std::uint64_t seed = 7) {
  return make_command_simulator(spec)->run(settings, seed);
}

std::string spec_error(const json& spec) {
  try {
    make_command_simulator(spec);
  } catch (const Error& e) {
    return e.id() + " " + e.location() + ": " + e.message();
  }
  return "no error";
}

bool process_alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
}

}  // namespace

TEST_CASE("a command simulator's input file is whole JSON, and a setting that is NaN is not run",
          "[calibration][runner]") {
  Scripts s;
  // The program copies its input to the output's detail: what it read is what was written.
  const char* echo = R"(#!/usr/bin/env python3
import json, sys
run = json.load(open(sys.argv[1]))
json.dump({"responses": {"y": 1.0}, "input": run}, open(sys.argv[2], "w"))
)";
  const json spec = s.spec(s.write("echo.py", echo));
  const RunOutput good = run_once(spec, {{"x", 1.5}, {"name", "a"}});
  INFO(good.error);
  REQUIRE(good.ok);
  CHECK(good.detail["input"] == json{{"seed", 7}, {"settings", {{"name", "a"}, {"x", 1.5}}}});
  const RunOutput bad = run_once(spec, {{"x", std::nan("")}});
  CHECK_FALSE(bad.ok);
  CHECK_THAT(bad.error, Catch::Contains("was not run: its input would hold NaN at /settings/x"));
  CHECK(s.work_dir_empty());
}

TEST_CASE("a command simulator runs the program on the settings and reads its responses", "[calibration][runner]") {
  Scripts s;
  const RunOutput out = run_once(s.spec(s.write("good.py", kGood)));
  INFO(out.error);
  REQUIRE(out.ok);
  CHECK(out.responses["y"].get<double>() == 10.0);
  CHECK(out.responses["seed_arg"].get<int>() == 7);  // {seed} was substituted
  CHECK(out.detail == json{{"note", "hello"}});
  CHECK(out.seconds > 0);
  CHECK(s.work_dir_empty());  // the run's folder is gone
}

TEST_CASE("the worked example wraps a python program", "[calibration][runner]") {
  const std::string root = RICECAL_SOURCE_DIR;
  const json settings = json::parse(std::ifstream(root + "/calibration/runner/examples/beam_bending_settings.json"));
  const auto work = testing::fresh_test_dir("example");
  const json spec = {
      {"command", {"python3", root + "/calibration/runner/examples/beam_bending.py", "{input}", "{output}"}},
      {"timeout_s", 60},
      {"work_dir", work.string()}};
  const RunOutput out = make_simulator(spec)->run(settings, 1);  // through the one factory
  INFO(out.error);
  REQUIRE(out.ok);
  // 48 E I d / L^3 with I = pi D^4 / 64, within the example's 1 % scatter (4 sd).
  const double I = 3.14159265358979 * std::pow(0.004, 4) / 64, F = 48 * 2e9 * I * 0.001 / std::pow(0.05, 3);
  CHECK(out.responses["peak_force_N"].get<double>() == Approx(F).epsilon(0.04));
  CHECK(out.detail["curve_m_N"].size() == 11);
  const RunOutput bad = make_simulator(spec)->run(json::object(), 1);
  CHECK_FALSE(bad.ok);
  CHECK(bad.error.find("exited with code 2") != std::string::npos);
  CHECK(bad.error.find("the settings have no \"beam\" block") != std::string::npos);
  CHECK(fs::is_empty(work));
  fs::remove_all(work);
}

TEST_CASE("each way an external program can fail is a failed run with a precise reason", "[calibration][runner]") {
  Scripts s;
  struct Case {
    const char* name;
    const char* body;
    const char* reason;
  };
  const Case cases[] = {
      {"exit3.sh", "#!/bin/bash\necho progress\necho 'line 1' >&2\necho 'boom: the mesh is missing' >&2\nexit 3\n",
       "exited with code 3; stderr ends:\n    line 1\n    boom: the mesh is missing"},
      {"segv.sh", "#!/bin/bash\nkill -SEGV $$\n", "was killed by signal 11 (SIGSEGV)"},
      {"silent.sh", "#!/bin/bash\necho 'done, I think'\nexit 0\n",
       "exited with code 0 but wrote no output file ({output} was "},
      {"nan.py",
       "#!/usr/bin/env python3\nimport json,sys\njson.dump({'responses': {'y': float('nan')}}, "
       "open(sys.argv[2],'w'))\n",
       "wrote an output file that is not valid JSON: [runner.command.401] "},
      {"string.sh", "#!/bin/bash\necho '{\"responses\": {\"y\": \"1.5\"}}' > \"$2\"\n",
       "wrote response \"y\" is a string, not a number"},
      {"huge.sh", "#!/bin/bash\necho '{\"responses\": {\"y\": 1e999}}' > \"$2\"\n", "1e999 is too large for a double"},
      {"noresp.sh", "#!/bin/bash\necho '[1, 2]' > \"$2\"\n", "wrote an output file without a \"responses\" object"},
      {"empty.sh", "#!/bin/bash\necho '{\"responses\": {}}' > \"$2\"\n", "wrote the simulator returned no responses"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const RunOutput out = run_once(s.spec(s.write(c.name, c.body)));
    INFO(out.error);
    CHECK_FALSE(out.ok);
    CHECK(out.responses.empty());
    CHECK(out.error.find(c.reason) != std::string::npos);
    CHECK(out.error.find(std::string("`") + c.name + "` ") == 0);
  }
  CHECK(s.work_dir_empty());
}

TEST_CASE("a timed-out program is killed with everything it started", "[calibration][runner]") {
  Scripts s;
  const std::string pidfile = (s.dir / "bg.pid").string();
  const std::string script =
      s.write("slow.sh", "#!/bin/bash\nsleep 30 &\necho $! > " + pidfile + "\necho 'still working' >&2\nwait\n");
  const auto t0 = std::chrono::steady_clock::now();
  const RunOutput out = run_once(s.spec(script, 0.5));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK_FALSE(out.ok);
  CHECK(out.error.find(
            "timed out after 0.5 s (timeout_s; its process group was killed); stderr ends:\n    still working") !=
        std::string::npos);
  CHECK(secs < 5);
  pid_t bg = 0;
  std::ifstream(pidfile) >> bg;
  REQUIRE(bg > 0);
  for (int i = 0; i < 100 && process_alive(bg); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  CHECK_FALSE(process_alive(bg));
}

TEST_CASE("a command simulator's identity follows its arguments, version and script content", "[calibration][runner]") {
  Scripts s;
  const std::string script = s.write("sim.sh", "#!/bin/bash\necho v1\n");
  const std::string id = make_command_simulator(s.spec(script))->identity();
  CHECK(id.find("command/1 ") == 0);
  CHECK(id.find("sim.sh") != std::string::npos);
  json other = s.spec(script, 99);
  other["name"] = "renamed";
  other["work_dir"] = "/tmp/elsewhere";
  CHECK(make_command_simulator(other)->identity() == id);  // none of these change a result
  other["version"] = "2";
  CHECK(make_command_simulator(other)->identity() != id);
  json more_args = s.spec(script);
  more_args["command"].push_back("--fast");
  CHECK(make_command_simulator(more_args)->identity() != id);
  s.write("sim.sh", "#!/bin/bash\necho v2\n");  // an edited script is a new simulator
  CHECK(make_command_simulator(s.spec(script))->identity() != id);
}

TEST_CASE("a malformed command spec names the key and the fix", "[calibration][runner]") {
  Scripts s;
  const std::string script = s.write("ok.sh", "#!/bin/bash\n");
  json unknown = s.spec(script);
  unknown["timeout"] = 5;
  CHECK(spec_error(unknown).find("study.schema.101 /simulator/timeout: unknown key") == 0);
  CHECK(spec_error({{"command", json::array()}}).find("study.schema.103 /simulator/command: must be a non-empty") == 0);
  CHECK(spec_error({{"command", {script, 3}}}).find("study.schema.103 /simulator/command/1: must be a string") == 0);
  CHECK(spec_error({{"command", {script}}, {"timeout_s", 0}}).find("study.schema.104 /simulator/timeout_s") == 0);
  CHECK(spec_error({{"command", {"no-such-program-xyz"}}}) ==
        "study.schema.104 /simulator/command/0: \"no-such-program-xyz\" is not an executable file on PATH; give the "
        "program's path (and make it executable: chmod +x)");
  std::ofstream(s.dir / "plain.sh") << "#!/bin/bash\n";
  CHECK(spec_error({{"command", {(s.dir / "plain.sh").string()}}}).find("is not an executable file;") !=
        std::string::npos);
  CHECK(spec_error({{"command", {script}}, {"settings", 1}}).find("study.schema.103 /simulator/settings") == 0);
}

TEST_CASE("a failing program is retried once by the runner and stored as failed", "[calibration][runner]") {
  Scripts s;
  const std::string counter = (s.dir / "attempts").string();
  const std::string script =
      s.write("fails.sh", "#!/bin/bash\necho x >> " + counter + "\necho 'no licence' >&2\nexit 1\n");
  RunnerOptions o;
  o.jobs = 1;
  o.progress = false;
  o.store = s.dir / "out" / "runs.sqlite";
  json spec = {{"command", {script, "{input}", "{output}"}}};  // per-run folders go beside the store
  std::vector<RunRequest> rq = {{spec, {{"x", 1}}, 1, "run 1"}};
  {
    Runner r(o);
    const auto res = r.run(rq, "screening");
    CHECK_FALSE(res[0].output.ok);
    CHECK(res[0].attempts == 2);
    CHECK(res[0].output.error.find("exited with code 1; stderr ends:\n    no licence (twice)") != std::string::npos);
  }
  Runner again(o);
  CHECK(again.run(rq, "screening")[0].from_store);
  std::ifstream in(counter);
  int lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  CHECK(lines == 2);
  CHECK(fs::is_empty(s.dir / "out" / "run-tmp"));
}

TEST_CASE("a second SIGINT ends ricecal at once and kills the programs in flight", "[calibration][runner]") {
  Scripts s;
  const std::string pids = (s.dir / "pids").string();
  const json spec = {{"command", {"/bin/sh", "-c", "echo $$ >> " + pids + "; exec sleep 30"}},
                     {"work_dir", (s.dir / "work").string()}};
  std::vector<RunRequest> rq = {{spec, json::object(), 1, "run 1"}, {spec, json::object(), 2, "run 2"}};
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    try {
      RunnerOptions o;
      o.jobs = 2;
      o.progress = false;
      Runner r(o);
      r.run(rq, "screening");
    } catch (...) {
    }
    ::_exit(0);
  }
  std::vector<pid_t> started;
  for (int i = 0; i < 500 && started.size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    started.clear();
    std::ifstream in(pids);
    for (pid_t p; in >> p;) started.push_back(p);
  }
  REQUIRE(started.size() == 2);
  const auto t0 = std::chrono::steady_clock::now();
  ::kill(child, SIGINT);  // the first waits for the runs in flight (30 s)...
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(child, SIGINT);  // ...the second does not
  int status = 0;
  ::waitpid(child, &status, 0);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 5);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
  for (pid_t p : started) {
    for (int i = 0; i < 100 && process_alive(p); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    CHECK_FALSE(process_alive(p));
  }
}
