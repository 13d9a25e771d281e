#pragma once
// An external program as a simulator (an EDEM, LIGGGHTS or Yade script, or
// any program that reads JSON and writes JSON):
//   {"command": ["python3", "sim.py", "{input}", "{output}"],
//    "timeout_s": 600,              optional, default 3600
//    "name": "yade-bending",       optional, names it in messages
//    "version": "2",               optional, part of the identity: bump it when
//                                  the program changes in a way ricecal cannot see
//    "settings": {...},            optional, the settings a run starts from
//    "work_dir": "out/tmp",        optional, where the per-run folders go
//    "seed_dependent": true}       optional, default false: the responses follow {seed}
//                                  (a seeded fill or scatter), so a measured condition runs
//                                  with several seeds by default (not part of the identity)
// For each run ricecal makes a folder under work_dir, writes
// {"seed": N, "settings": {...}} to {input}, substitutes {input}, {output},
// {seed} and {dir} (the run's folder) in the arguments, runs the program
// without a shell in its own process group, and reads
// {"responses": {"name": number, ...}, ...anything else...} from {output};
// the rest of that object becomes the run's detail. The folder is removed
// afterwards. A non-zero exit, a signal, a timeout (the whole process group
// is killed), a missing or malformed output, or a response that is not a
// finite number is a failed run whose error says which, with the end of stderr.
//
// Identity (the run store's key): the argument template, the version, and the
// content hash of every argument that names a readable file (the script
// itself, a data file), so an edited script is a new simulator.
#include "calibration/runner/simulator.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace ricecal::calibration {

// Builds the simulator of a {"command": [...]} spec; throws calibration::Error
// naming `path` + the key for a malformed spec (unknown key, empty command,
// timeout <= 0, a program that is not an executable file).
std::unique_ptr<Simulator> make_command_simulator(const nlohmann::json& spec, const std::string& path = "/simulator");

// True when the spec describes an external program (has "command").
bool is_command_spec(const nlohmann::json& spec);

}  // namespace ricecal::calibration
