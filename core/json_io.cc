#include "core/json_io.h"

#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/file_io.h"

namespace lineseg {

nlohmann::json ToJson(const Vec2& p) { return {p.x(), p.y()}; }

nlohmann::json ToJson(const LineSegment& s) {
  return {s.p0.x(), s.p0.y(), s.p1.x(), s.p1.y()};
}

nlohmann::json ToJson(const Ring& ring) {
  nlohmann::json j = nlohmann::json::array();
  for (const Vec2& p : ring) j.push_back(ToJson(p));
  if (!ring.empty()) j.push_back(ToJson(ring.front()));
  return j;
}

nlohmann::json ToJson(const Polygon& polygon) {
  nlohmann::json j = nlohmann::json::array();
  j.push_back(ToJson(polygon.outer));
  for (const Ring& h : polygon.holes) j.push_back(ToJson(h));
  return j;
}

nlohmann::json ToJson(const MultiPolygon& multi_polygon) {
  nlohmann::json j = nlohmann::json::array();
  for (const Polygon& p : multi_polygon) j.push_back(ToJson(p));
  return j;
}

namespace {
void RequireArray(const nlohmann::json& j, const std::string& where, size_t min_size) {
  if (!j.is_array() || j.size() < min_size) {
    throw Error(where + ": expected an array of at least " + std::to_string(min_size) +
                " elements, found " + JsonExcerpt(j));
  }
}
}  // namespace

namespace {
// A coordinate within +-kMaxJsonCoordinate px.
double Coordinate(const nlohmann::json& v, const std::string& where) {
  const double c = v.get<double>();
  if (!(std::abs(c) <= kMaxJsonCoordinate)) {
    throw Error(where + ": coordinate " + JsonExcerpt(v) + " is outside +-" +
                JsonExcerpt(kMaxJsonCoordinate) + " px");
  }
  return c;
}
}  // namespace

Vec2 Vec2FromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw Error(where + ": expected [x, y], found " + JsonExcerpt(j));
  }
  return Vec2(Coordinate(j[0], where), Coordinate(j[1], where));
}

LineSegment LineSegmentFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 4) {
    throw Error(where + ": expected [x0, y0, x1, y1], found " + JsonExcerpt(j));
  }
  for (const auto& v : j) {
    if (!v.is_number()) throw Error(where + ": coordinates must be numbers");
  }
  return {Vec2(Coordinate(j[0], where), Coordinate(j[1], where)),
          Vec2(Coordinate(j[2], where), Coordinate(j[3], where))};
}

Ring RingFromJson(const nlohmann::json& j, const std::string& where) {
  RequireArray(j, where, 3);
  Ring ring;
  for (size_t i = 0; i < j.size(); ++i) {
    ring.push_back(Vec2FromJson(j[i], where + "[" + std::to_string(i) + "]"));
  }
  if (ring.size() > 3 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

Polygon PolygonFromJson(const nlohmann::json& j, const std::string& where) {
  RequireArray(j, where, 1);
  Polygon p;
  p.outer = RingFromJson(j[0], where + "[0]");
  for (size_t i = 1; i < j.size(); ++i) {
    p.holes.push_back(RingFromJson(j[i], where + "[" + std::to_string(i) + "]"));
  }
  return p;
}

MultiPolygon MultiPolygonFromJson(const nlohmann::json& j, const std::string& where) {
  RequireArray(j, where, 0);
  MultiPolygon mp;
  for (size_t i = 0; i < j.size(); ++i) {
    mp.push_back(PolygonFromJson(j[i], where + "[" + std::to_string(i) + "]"));
  }
  return mp;
}

namespace {

// Builds the DOM through nlohmann's own SAX DOM builder while keeping the JSON path of the
// value being parsed, so that a limit or an overflow is reported by field.
class LimitedSax {
 public:
  using Dom = nlohmann::detail::json_sax_dom_parser<nlohmann::json>;
  using string_t = nlohmann::json::string_t;
  using binary_t = nlohmann::json::binary_t;

  explicit LimitedSax(nlohmann::json* root) : dom_(*root, /*allow_exceptions=*/false) {}

  bool null() { return Scalar(dom_.null()); }
  bool boolean(bool v) { return Scalar(dom_.boolean(v)); }
  bool number_integer(nlohmann::json::number_integer_t v) { return Scalar(dom_.number_integer(v)); }
  bool number_unsigned(nlohmann::json::number_unsigned_t v) {
    return Scalar(dom_.number_unsigned(v));
  }
  bool number_float(nlohmann::json::number_float_t v, const string_t& s) {
    return Scalar(dom_.number_float(v, s));
  }
  bool string(string_t& v) { return Scalar(dom_.string(v)); }
  bool binary(binary_t& v) { return Scalar(dom_.binary(v)); }
  bool start_object(std::size_t n) { return Open(false) && dom_.start_object(n); }
  bool key(string_t& k) {
    stack_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() { return Close() && dom_.end_object(); }
  bool start_array(std::size_t n) { return Open(true) && dom_.start_array(n); }
  bool end_array() { return Close() && dom_.end_array(); }
  bool parse_error(std::size_t /*position*/, const std::string& token,
                   const nlohmann::detail::exception& e) {
    error_id_ = e.id;
    error_token_ = token;
    error_text_ = e.what();
    return false;
  }

  bool too_deep() const { return too_deep_; }
  int error_id() const { return error_id_; }
  const std::string& error_token() const { return error_token_; }
  const std::string& error_text() const { return error_text_; }

  // The JSON path of the value being parsed, e.g. "lighting.lamps[2]".
  std::string Path() const {
    std::string path;
    for (const Frame& f : stack_) {
      if (f.array) {
        path.append("[").append(std::to_string(f.index)).append("]");
      } else {
        if (!path.empty()) path.append(".");
        path.append(f.key);
      }
    }
    return path.empty() ? std::string("(top level)") : path;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;  // arrays: the element being parsed
    std::string key;        // objects: the key being parsed
  };

  bool Scalar(bool ok) {
    Done();
    return ok;
  }
  bool Open(bool array) {
    if (static_cast<int>(stack_.size()) >= kMaxJsonDepth) {
      too_deep_ = true;
      return false;
    }
    stack_.push_back({array, 0, ""});
    return true;
  }
  bool Close() {
    stack_.pop_back();
    Done();
    return true;
  }
  void Done() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
  }

  Dom dom_;
  std::vector<Frame> stack_;
  bool too_deep_ = false;
  int error_id_ = 0;
  std::string error_token_, error_text_;
};

// True when parsed; false for a syntax error (described in *syntax_error); throws Error for
// the limits and overflows.
bool ParseLimited(const std::string& text, const std::string& source, nlohmann::json* out,
                  std::string* syntax_error) {
  nlohmann::json root;
  LimitedSax sax(&root);
  if (nlohmann::json::sax_parse(text, &sax)) {
    *out = std::move(root);
    return true;
  }
  if (sax.too_deep()) {
    throw Error(source + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                " levels at " + sax.Path().substr(0, 120) + (sax.Path().size() > 120 ? "..." : ""));
  }
  if (sax.error_id() == 406) {  // out_of_range: number overflow
    throw Error(source + ": " + sax.Path() + " = " + sax.error_token().substr(0, 40) +
                " is beyond the range of a double (about +-1.8e308)");
  }
  *syntax_error = sax.error_text();
  return false;
}

// v.dump() for a message: bytes that are not UTF-8 (a hostile or binary input, or a string
// cut inside a multi-byte character) become U+FFFD instead of throwing json's type_error.
std::string DumpForMessage(const nlohmann::json& v) {
  return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void AppendExcerpt(const nlohmann::json& v, size_t max_chars, std::string* out) {
  if (out->size() > max_chars) return;
  if (v.is_array() || v.is_object()) {
    *out += v.is_array() ? "[" : "{";
    bool first = true;
    for (auto it = v.begin(); it != v.end() && out->size() <= max_chars; ++it) {
      if (!first) *out += ",";
      first = false;
      if (v.is_object()) *out += DumpForMessage(nlohmann::json(it.key())) + ":";
      AppendExcerpt(*it, max_chars, out);
    }
    *out += v.is_array() ? "]" : "}";
    return;
  }
  if (v.is_string() && v.get_ref<const std::string&>().size() > max_chars) {
    *out += DumpForMessage(nlohmann::json(v.get_ref<const std::string&>().substr(0, max_chars)));
    return;
  }
  *out += DumpForMessage(v);
}

}  // namespace

nlohmann::json ParseJson(const std::string& text, const std::string& source) {
  nlohmann::json j;
  std::string syntax_error;
  if (ParseLimited(text, source, &j, &syntax_error)) return j;
  // nlohmann's message names the line and column (and quotes the last token: cut short).
  throw Error("malformed JSON in " + source + ": " + syntax_error.substr(0, 300));
}

bool TryParseJson(const std::string& text, const std::string& source, nlohmann::json* out) {
  std::string syntax_error;
  return ParseLimited(text, source, out, &syntax_error);
}

nlohmann::json ReadJsonFile(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxJsonFileBytes) {
    throw Error(path.string() + ": " + std::to_string(size >> 20) +
                " MiB is larger than the JSON input limit of " +
                std::to_string(kMaxJsonFileBytes >> 20) + " MiB");
  }
  return ParseJson(ReadFile(path), path.string());
}

std::string JsonExcerpt(const nlohmann::json& value, size_t max_chars) {
  std::string out;
  AppendExcerpt(value, max_chars, &out);
  if (out.size() > max_chars) out = out.substr(0, max_chars) + "...";
  return out;
}

void RequireSchema(const nlohmann::json& j, const std::string& expected,
                   const std::filesystem::path& path) {
  if (!j.is_object() || !j.contains("schema") || !j["schema"].is_string()) {
    throw Error(path.string() + ": no \"schema\" field; expected \"" + expected + "\"");
  }
  const std::string found = j["schema"].get<std::string>();
  if (found != expected) {
    throw Error(path.string() + ": schema \"" + found + "\", expected \"" + expected + "\"");
  }
}

void WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& j) {
  WriteFileAtomic(path, j.dump(1) + "\n");
}

double RoundTo(double v, int decimals) {
  const double s = std::pow(10.0, decimals);
  return std::round(v * s) / s;
}

}  // namespace lineseg
