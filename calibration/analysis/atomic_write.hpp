#pragma once
// Results are never half-written and never hold a number that is not one: text goes to a
// temporary file beside the target, which is then renamed over it (rename is atomic within
// a filesystem, POSIX); a JSON document is refused before anything is written when it holds
// NaN or infinity (nlohmann::json would write null without a word; base/finite.hpp). A
// statistic that is undefined is null beside its reason before it gets here.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace ricecal::calibration {

// Throws calibration::Error analyze.io.100 when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// A JSON output file, dump(1): Error calibration.output.300 (naming the file and the JSON
// pointer) when it would hold NaN or infinity, else written as write_file_atomically does.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::ordered_json& doc);
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& doc);
// The text of a JSON document a verb prints (dump(indent) + "\n"), refused likewise; `what`
// names it ("the result", "the diagnosis").
std::string json_text(const nlohmann::ordered_json& doc, const std::string& what, int indent = 1);
std::string json_text(const nlohmann::json& doc, const std::string& what, int indent = 1);

// record[name] = v, or, when v is not finite (a statistic the data leave undefined), null with
// `why` under record["undefined"][name]: the null of a result always stands beside its reason.
void put_statistic(nlohmann::ordered_json& record, const std::string& name, double v, const std::string& why);

// Throws calibration.output.300 unless every number of `doc` is finite: for a document that a
// text output (report.md, a CSV table, plot data) is rendered from.
void require_finite_output(const nlohmann::ordered_json& doc, const std::string& what);

}  // namespace ricecal::calibration
