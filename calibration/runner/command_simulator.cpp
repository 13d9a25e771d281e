#include "calibration/runner/command_simulator.hpp"

#include "base/atomic_file.hpp"
#include "base/finite.hpp"
#include "base/json_text.hpp"
#include "calibration/error.hpp"
#include "calibration/runner/detail/child_process.hpp"
#include "calibration/runner/detail/execute.hpp"
#include "calibration/runner/run_key.hpp"

#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ricecal::calibration {
namespace {

namespace fs = std::filesystem;
using detail::ChildOutcome;

constexpr double kDefaultTimeout = 3600;
constexpr int kTailLines = 12;
constexpr std::size_t kTailBytes = 4096;

// The last lines of a log file, indented, with bytes that are not UTF-8
// replaced (the text goes into the store and into JSON reports).
std::string tail_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0));
  const std::size_t from = size > kTailBytes ? size - kTailBytes : 0;
  in.seekg(static_cast<std::streamoff>(from));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::vector<std::string> lines;
  std::istringstream ss(text);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  if (from > 0 && !lines.empty()) lines.erase(lines.begin());  // cut mid-line
  const std::size_t first = lines.size() > kTailLines ? lines.size() - kTailLines : 0;
  std::string out;
  for (std::size_t i = first; i < lines.size(); ++i) out += "\n    " + lines[i];
  const std::string valid = nlohmann::json(out).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return nlohmann::json::parse(valid).get<std::string>();
}

std::string logs_of(const fs::path& dir) {
  if (std::string e = tail_of(dir / "stderr.txt"); !e.empty()) return "; stderr ends:" + e;
  if (std::string o = tail_of(dir / "stdout.txt"); !o.empty()) return "; stderr is empty, stdout ends:" + o;
  return "; stderr and stdout are empty";
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size())
    s.replace(pos, from.size(), to);
  return s;
}

// Removes the run's folder when the run ends, whatever happened.
struct RunFolder {
  fs::path dir;
  ~RunFolder() {
    std::error_code ec;
    if (!dir.empty()) fs::remove_all(dir, ec);
  }
};

class CommandSimulator final : public Simulator {
 public:
  CommandSimulator(std::vector<std::string> argv, std::string program, std::string name, std::string identity,
                   double timeout_s, nlohmann::json defaults, fs::path work_dir, bool seed_dependent)
      : argv_(std::move(argv)),
        program_(std::move(program)),
        name_(std::move(name)),
        identity_(std::move(identity)),
        timeout_s_(timeout_s),
        defaults_(std::move(defaults)),
        work_dir_(std::move(work_dir)),
        seed_dependent_(seed_dependent) {}

  std::string identity() const override { return identity_; }
  nlohmann::json default_settings() const override { return defaults_; }
  bool seed_dependent(const nlohmann::json&) const override { return seed_dependent_; }

  RunOutput run(const nlohmann::json& settings, std::uint64_t seed) const override {
    RunOutput out;
    auto fail = [&](std::string why) {
      out.ok = false;
      out.error = "`" + name_ + "` " + why;
      return out;
    };
    std::error_code ec;
    fs::create_directories(work_dir_, ec);
    std::string tmpl = (work_dir_ / "run-XXXXXX").string();
    if (!::mkdtemp(tmpl.data()))
      return fail("was not run: cannot make a folder in " + work_dir_.string() + ": " + std::strerror(errno));
    RunFolder folder{fs::absolute(tmpl)};
    const fs::path input = folder.dir / "input.json", output = folder.dir / "output.json";
    {
      // The program's input, whole (temporary file + rename, base/atomic_file.hpp) and with numbers
      // only: nlohmann would write a NaN setting as null.
      const nlohmann::json doc{{"seed", seed}, {"settings", settings}};
      if (const auto bad = ricecal::find_non_finite(doc))
        return fail("was not run: its input would hold " + bad->text() + " at " + bad->pointer);
      try {
        ricecal::write_file_atomically(input, doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n",
                                       "runner.command.401");
      } catch (const ricecal::Error& e) {
        return fail("was not run: cannot write " + input.string() + ": " + e.message());
      }
    }
    std::vector<std::string> args;
    for (const auto& a : argv_) {
      std::string s = replace_all(a, "{input}", input.string());
      s = replace_all(s, "{output}", output.string());
      s = replace_all(s, "{seed}", std::to_string(seed));
      args.push_back(replace_all(s, "{dir}", folder.dir.string()));
    }
    const ChildOutcome c =
        detail::run_child(program_, args, folder.dir / "stdout.txt", folder.dir / "stderr.txt", timeout_s_);
    out.seconds = c.seconds;
    char secs[32];
    std::snprintf(secs, sizeof secs, "%g", timeout_s_);
    switch (c.end) {
      case ChildOutcome::End::not_started: return fail("could not start: " + c.start_error);
      case ChildOutcome::End::timed_out:
        return fail("timed out after " + std::string(secs) + " s (timeout_s; its process group was killed)" +
                    logs_of(folder.dir));
      case ChildOutcome::End::signalled: {
        const char* abbrev = ::sigabbrev_np(c.code);
        return fail("was killed by signal " + std::to_string(c.code) +
                    (abbrev ? " (SIG" + std::string(abbrev) + ")" : "") + logs_of(folder.dir));
      }
      case ChildOutcome::End::exited:
        if (c.code != 0) return fail("exited with code " + std::to_string(c.code) + logs_of(folder.dir));
        break;
    }
    if (!fs::exists(output, ec))
      return fail("exited with code 0 but wrote no output file ({output} was " + output.string() + ")" +
                  logs_of(folder.dir));
    nlohmann::json doc;
    try {
      // Any JSON value is read; a document that is not {"responses": ...} gets the message below.
      doc = read_json_file(output.string(), "runner.command.401", JsonReadOptions{.require_object = false});
    } catch (const std::exception& e) {
      return fail("wrote an output file that is not valid JSON: " + std::string(e.what()));
    }
    if (!doc.is_object() || !doc.contains("responses") || !doc["responses"].is_object())
      return fail("wrote an output file without a \"responses\" object; write {\"responses\": {\"name\": number}}");
    if (std::string why = detail::response_problem(doc["responses"]); !why.empty()) return fail("wrote " + why);
    out.responses = std::move(doc["responses"]);
    doc.erase("responses");
    out.detail = std::move(doc);
    out.ok = true;
    return out;
  }

 private:
  std::vector<std::string> argv_;
  std::string program_;
  std::string name_;
  std::string identity_;
  double timeout_s_;
  nlohmann::json defaults_;
  fs::path work_dir_;
  bool seed_dependent_;
};

}  // namespace

bool is_command_spec(const nlohmann::json& spec) { return spec.is_object() && spec.contains("command"); }

std::unique_ptr<Simulator> make_command_simulator(const nlohmann::json& spec, const std::string& path) {
  static const char* const keys[] = {"command",   "name",    "seed_dependent", "settings",
                                     "timeout_s", "version", "work_dir"};
  if (!spec.is_object()) throw Error("study.schema.103", path, "a simulator is an object");
  for (const auto& item : spec.items()) {
    const std::string& k = item.key();  // a plain name: clang 14 cannot capture a structured binding
    if (std::find_if(std::begin(keys), std::end(keys), [&](const char* x) { return k == x; }) == std::end(keys))
      throw Error("study.schema.101", path + "/" + k,
                  "unknown key; a command simulator has command, name, seed_dependent, settings, timeout_s, version, "
                  "work_dir");
  }
  const nlohmann::json& cmd = spec.at("command");
  if (!cmd.is_array() || cmd.empty())
    throw Error("study.schema.103", path + "/command",
                "must be a non-empty array of strings: the program and its arguments, e.g. "
                "[\"python3\", \"sim.py\", \"{input}\", \"{output}\"]");
  std::vector<std::string> argv;
  for (std::size_t i = 0; i < cmd.size(); ++i) {
    if (!cmd[i].is_string())
      throw Error("study.schema.103", path + "/command/" + std::to_string(i), "must be a string");
    argv.push_back(cmd[i].get<std::string>());
  }
  const std::string program = detail::resolve_program(argv[0]);
  if (program.empty())
    throw Error("study.schema.104", path + "/command/0",
                "\"" + argv[0] + "\" is not an executable file" +
                    (argv[0].find('/') == std::string::npos ? " on PATH" : "") +
                    "; give the program's path (and make it executable: chmod +x)");
  auto string_key = [&](const char* key) {
    if (!spec.contains(key)) return std::string();
    if (!spec[key].is_string()) throw Error("study.schema.103", path + "/" + key, "must be a string");
    return spec[key].get<std::string>();
  };
  const std::string name = string_key("name"), version = string_key("version"), work_dir = string_key("work_dir");
  double timeout = kDefaultTimeout;
  if (spec.contains("timeout_s")) {
    const auto& t = spec["timeout_s"];
    if (!t.is_number()) throw Error("study.schema.103", path + "/timeout_s", "must be a number of seconds");
    timeout = t.get<double>();
    if (!(timeout > 0) || !std::isfinite(timeout))
      throw Error("study.schema.104", path + "/timeout_s", "must be a positive number of seconds");
  }
  bool seed_dependent = false;  // the program's responses do not follow the seed unless it says so
  if (spec.contains("seed_dependent")) {
    if (!spec["seed_dependent"].is_boolean())
      throw Error("study.schema.103", path + "/seed_dependent",
                  "must be true or false: whether the program's responses change with {seed}");
    seed_dependent = spec["seed_dependent"].get<bool>();
  }
  nlohmann::json defaults = nlohmann::json::object();
  if (spec.contains("settings")) {
    if (!spec["settings"].is_object()) throw Error("study.schema.103", path + "/settings", "must be an object");
    defaults = spec["settings"];
  }
  nlohmann::json id = {{"argv", argv}, {"files", nlohmann::json::object()}};
  if (!version.empty()) id["version"] = version;
  for (const auto& a : argv)
    if (a.find('{') == std::string::npos)
      if (auto h = file_content_hash(a)) id["files"][a] = "xxh3-128:" + *h;
  const fs::path dir = work_dir.empty() ? fs::temp_directory_path() / "ricecal-runs" : fs::path(work_dir);
  return std::make_unique<CommandSimulator>(argv, program, name.empty() ? fs::path(argv[0]).filename().string() : name,
                                            "command/1 " + canonical_json(id), timeout, std::move(defaults), dir,
                                            seed_dependent);
}

}  // namespace ricecal::calibration
