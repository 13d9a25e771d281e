#include "base/detail/strict_json_builder.hpp"

namespace ricecal::detail {

std::size_t string_token_start(std::string_view text, std::size_t end) {
  // text[end - 1] is the closing quote; walk back to the opening one.
  end = end < text.size() ? end : text.size();
  if (end < 2) return 0;
  for (std::size_t i = end - 1; i-- > 0;) {
    if (text[i] != '"') continue;
    std::size_t backslashes = 0;
    while (backslashes < i && text[i - 1 - backslashes] == '\\') ++backslashes;
    if (backslashes % 2 == 0) return i;
  }
  return 0;
}

namespace {

// Tracks the path of every value and stops at the first key `target.back()`
// inside the object at the rest of `target`.
class FirstKeyFinder {
 public:
  using json = nlohmann::json;
  FirstKeyFinder(std::string_view text, const char* const* position, const std::vector<PointerStep>& target)
      : text_(text), position_(position), target_(target) {}

  std::size_t found() const { return found_; }

  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(json::number_integer_t) { return value(); }
  bool number_unsigned(json::number_unsigned_t) { return value(); }
  bool number_float(json::number_float_t, const json::string_t&) { return value(); }
  bool string(json::string_t&) { return value(); }
  bool binary(json::binary_t&) { return value(); }
  bool start_object(std::size_t) { return open(false); }
  bool start_array(std::size_t) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception&) {
    return false;
  }

  bool key(json::string_t& k) {
    frames_.back().key = k;
    if (frames_.size() != target_.size() || target_.back().is_index || k != target_.back().key) return true;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const PointerStep& step = target_[i];
      const bool same = f.is_array ? step.is_index && step.index + 1 == f.count : !step.is_index && step.key == f.key;
      if (!same) return true;
    }
    found_ = string_token_start(text_, static_cast<std::size_t>(*position_ - text_.data()));
    return false;  // found: stop reading
  }

 private:
  struct Frame {
    bool is_array;
    std::size_t count;  // arrays: elements begun so far
    std::string key;    // objects: the current key
  };
  bool value() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().count;
    return true;
  }
  bool open(bool is_array) {
    value();
    frames_.push_back(Frame{is_array, 0, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  std::string_view text_;
  const char* const* position_;
  const std::vector<PointerStep>& target_;
  std::vector<Frame> frames_;
  std::size_t found_ = 0;
};

}  // namespace

std::size_t first_key_offset(std::string_view text, const std::vector<PointerStep>& path) {
  if (path.empty()) return 0;
  const char* position = text.data();
  FirstKeyFinder finder(text, &position, path);
  nlohmann::json::sax_parse(CountingIterator(text.data(), &position), CountingIterator(text.data() + text.size(), &position),
                            &finder);
  return finder.found();
}

}  // namespace ricecal::detail
