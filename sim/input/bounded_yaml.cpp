#include "sim/input/bounded_yaml.hpp"

#include <yaml-cpp/eventhandler.h>

#include <map>
#include <sstream>
#include <vector>

#include "sim/input/printable.hpp"

namespace bipednav::sim::input {
namespace {

constexpr std::size_t kKeyChars = 40;  // a longer key is shortened in paths

/// Why the walk stopped (thrown from the event handler to abort the parse at once).
struct Refusal {
  int line;  // 1-based, 0: none
  std::string path;
  std::string what;
};

enum class Kind { kScalar, kMap, kSequence };

bool IsCore(const std::string& tag, const char* name) { return tag == std::string(kCoreTagPrefix) + name; }

/// "" when the tag suits a node of this kind, else what is wrong.
std::string TagProblem(const std::string& tag, Kind kind) {
  if (tag.empty() || tag == "?" || tag == "!") return "";
  const bool scalar_tag = IsCore(tag, "str") || IsCore(tag, "int") || IsCore(tag, "float") ||
                          IsCore(tag, "bool") || IsCore(tag, "null");
  const bool map_tag = IsCore(tag, "map");
  const bool seq_tag = IsCore(tag, "seq");
  if (!scalar_tag && !map_tag && !seq_tag) {
    return "unsupported tag " + TagName(tag) + " (only !!str, !!int, !!float, !!bool, !!null, !!map, !!seq)";
  }
  const char* what = kind == Kind::kMap ? "a map" : kind == Kind::kSequence ? "a list" : "a scalar";
  if ((kind == Kind::kMap && !map_tag) || (kind == Kind::kSequence && !seq_tag) ||
      (kind == Kind::kScalar && !scalar_tag)) {
    return "the tag " + TagName(tag) + " contradicts the value, " + std::string(what);
  }
  return "";
}

class Guard final : public YAML::EventHandler {
 public:
  explicit Guard(const YamlLimits& limits) : limits_(limits) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) throw Refusal{Line(mark), "", "a second YAML document starts here (one document per file)"};
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Begin(mark, Kind::kScalar, "", anchor, nullptr);
    End(anchor, nodes_ - 1);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    Begin(mark, Kind::kScalar, tag, anchor, &value);
    End(anchor, nodes_ - 1);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const int line = Line(mark);
    if (IsKey()) throw Refusal{line, Path(), "keys must be plain names, got an alias"};
    const auto size = anchor_sizes_.find(anchor);
    if (size == anchor_sizes_.end()) {
      throw Refusal{line, ChildPath(), "an alias names the node that contains it (a cycle)"};
    }
    Count(line, size->second);
    Advance();
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Begin(mark, Kind::kSequence, tag, anchor, nullptr);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Begin(mark, Kind::kMap, tag, anchor, nullptr);
  }
  void OnMapEnd() override { Close(); }

 private:
  struct Frame {
    Kind kind;
    std::string path;
    YAML::anchor_t anchor;
    std::size_t first_node;  // index of this collection's own node
    std::size_t index = 0;   // next list element
    bool want_key = true;    // maps: the next node is a key
    std::string key;         // maps: the current key
  };

  static int Line(const YAML::Mark& mark) { return mark.is_null() ? 0 : mark.line + 1; }

  bool IsKey() const { return !stack_.empty() && stack_.back().kind == Kind::kMap && stack_.back().want_key; }

  std::string Path() const { return stack_.empty() ? "" : stack_.back().path; }

  /// The path of the node that comes next (a map value or a list element).
  std::string ChildPath() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    if (f.kind == Kind::kSequence) return f.path + "[" + std::to_string(f.index) + "]";
    return f.path.empty() ? f.key : f.path + "." + f.key;
  }

  void Count(int line, std::size_t n) {
    nodes_ += n;
    if (nodes_ > limits_.max_nodes) {
      throw Refusal{line, ChildPath(),
                    "the document has more than " + std::to_string(limits_.max_nodes) +
                        " nodes once its aliases are expanded (the limit)"};
    }
  }

  void Begin(const YAML::Mark& mark, Kind kind, const std::string& tag, YAML::anchor_t anchor,
             const std::string* scalar) {
    const int line = Line(mark);
    if (IsKey()) {
      if (kind != Kind::kScalar) {
        throw Refusal{line, Path(), std::string("keys must be plain names, got ") + (kind == Kind::kMap ? "a map" : "a list")};
      }
      if (scalar != nullptr && scalar->size() > limits_.max_scalar_chars) {
        throw Refusal{line, Path(), "a key of " + std::to_string(scalar->size()) + " characters (the limit is " +
                                        std::to_string(limits_.max_scalar_chars) + ")"};
      }
      Frame& map = stack_.back();
      map.key = scalar == nullptr ? "~" : Printable(*scalar, kKeyChars);
    } else if (scalar != nullptr && scalar->size() > limits_.max_scalar_chars) {
      throw Refusal{line, ChildPath(), "a value of " + std::to_string(scalar->size()) + " characters (the limit is " +
                                           std::to_string(limits_.max_scalar_chars) + ")"};
    }
    const std::string problem = TagProblem(tag, kind);
    if (!problem.empty()) throw Refusal{line, IsKey() ? Path() : ChildPath(), problem};
    Count(line, 1);
    if (kind == Kind::kScalar) return;
    if (stack_.size() + 1 > limits_.max_depth) {
      throw Refusal{line, ChildPath(), "maps and lists nest deeper than " + std::to_string(limits_.max_depth) +
                                           " levels (the limit)"};
    }
    stack_.push_back(Frame{kind, ChildPath(), anchor, nodes_ - 1, 0, true, ""});
  }

  /// A node is complete: remember an anchored node's expanded size, move the parent on.
  void End(YAML::anchor_t anchor, std::size_t first_node) {
    if (anchor != 0) anchor_sizes_[anchor] = nodes_ - first_node;
    Advance();
  }

  void Close() {
    const Frame f = stack_.back();
    stack_.pop_back();
    End(f.anchor, f.first_node);
  }

  void Advance() {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (f.kind == Kind::kSequence) {
      ++f.index;
    } else {
      f.want_key = !f.want_key;
    }
  }

  const YamlLimits& limits_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, std::size_t> anchor_sizes_;  // only complete nodes
  std::size_t nodes_ = 0;
  int documents_ = 0;
};

std::string Format(const std::string& source, int line, const std::string& path, const std::string& what) {
  std::string out = source;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!path.empty()) out += path + ": ";
  return out + what;
}

}  // namespace

std::string TagName(const std::string& tag) {
  const std::string prefix = kCoreTagPrefix;
  if (tag.rfind(prefix, 0) == 0) return "!!" + tag.substr(prefix.size());
  return Printable(tag, kKeyChars);
}

Result<YAML::Node> LoadBoundedYaml(const std::string& text, const std::string& source, const YamlLimits& limits) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    Guard guard(limits);
    while (parser.HandleNextDocument(guard)) {
    }
    return YAML::Load(text);
  } catch (const Refusal& r) {
    return MakeError(Format(source, r.line, r.path, r.what));
  } catch (const YAML::Exception& e) {
    return MakeError(Format(source, e.mark.is_null() ? 0 : e.mark.line + 1, "", "invalid YAML: " + Printable(e.msg, 200)));
  }
}

}  // namespace bipednav::sim::input
