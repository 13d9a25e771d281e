#include "base/json_text.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ricecal {

std::string read_text_file(const std::string& path, const std::string& error_id) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(error_id, path, "is a directory, not a file; give the path of a JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(error_id, path, "cannot open the file; check the path and its permissions");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(error_id, path, "cannot read the file");
  return ss.str();
}

nlohmann::json parse_json(const std::string& text, const std::string& source, const std::string& error_id) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // The library reports a byte offset; people read line:column.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string msg = e.what();
    const auto pos = msg.find("syntax error");
    if (pos != std::string::npos) msg = msg.substr(pos);
    throw Error(error_id, source + ":" + std::to_string(line) + ":" + std::to_string(col),
                "not valid JSON (" + msg + "); NaN and Inf are not JSON numbers — write a finite value");
  }
}

nlohmann::json read_json_file(const std::string& path, const std::string& error_id) {
  return parse_json(read_text_file(path, error_id), path, error_id);
}

}  // namespace ricecal
