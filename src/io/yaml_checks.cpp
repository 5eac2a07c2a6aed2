#include "io/yaml_checks.h"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>

#include <map>

#include "uuvtrack/core/input_error.h"

namespace uuvtrack::yaml_reading {

bool is_valid_utf8(const std::string& text) {
  // RFC 3629, section 4 (the syntax of UTF-8 byte sequences).
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;  // no overlong forms
      if (c == 0xED) hi = 0x9F;  // no surrogates U+D800..U+DFFF
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;  // no overlong forms
      if (c == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
    } else {
      return false;
    }
    if (i + len > n) return false;
    if (s[i + 1] < lo || s[i + 1] > hi) return false;
    for (size_t k = 2; k < len; ++k)
      if (s[i + k] < 0x80 || s[i + k] > 0xBF) return false;
    i += len;
  }
  return true;
}

std::string nested_too_deeply(const std::string& where) {
  return fmt::format("{}: nested too deeply: at most {} levels of lists and maps", where,
                     kMaxNesting);
}

namespace {

class DocumentChecker {
 public:
  DocumentChecker(std::string origin, bool lines) : origin_(std::move(origin)), lines_(lines) {}

  void check(const YAML::Node& node, const std::string& key, int depth) {
    if (++nodes_ > kMaxNodes)
      fail(node, fmt::format("more than {} values (aliases repeated too often?)", kMaxNodes));
    if (node.IsScalar()) {
      check_text(node, key, node.Scalar(), "value");
      return;
    }
    if (!node.IsSequence() && !node.IsMap()) return;
    if (depth >= kMaxNesting) throw InputError(nested_too_deeply(at(node)));
    if (node.IsSequence()) {
      for (size_t i = 0; i < node.size(); ++i)
        check(node[i], fmt::format("{}[{}]", key, i), depth + 1);
      return;
    }
    std::map<std::string, int> first_line;  // key text -> its line (1-based)
    for (const auto& item : node) {
      const YAML::Node& k = item.first;
      std::string name = "?";
      if (k.IsScalar()) {
        check_text(k, key, k.Scalar(), "key");
        name = k.Scalar();
        const std::string path = key.empty() ? name : key + "." + name;
        const int line = k.Mark().line + 1;
        const auto [it, inserted] = first_line.emplace(name, line);
        if (!inserted)
          fail(k, fmt::format("key '{}' appears twice in one map (lines {} and {}): each key may "
                              "be given only once",
                              path, it->second, line));
      } else {
        check(k, key, depth + 1);
      }
      check(item.second, key.empty() ? name : key + "." + name, depth + 1);
    }
  }

 private:
  std::string at(const YAML::Node& node) const {
    if (lines_ && node.Mark().line >= 0) return fmt::format("{}:{}", origin_, node.Mark().line + 1);
    return origin_;
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    throw InputError(fmt::format("{}: {}", at(node), what));
  }
  void check_text(const YAML::Node& node, const std::string& key, const std::string& text,
                  const char* kind) const {
    if (is_valid_utf8(text)) return;
    fail(node, fmt::format("{} under '{}' is not valid UTF-8 text: expected UTF-8", kind,
                           key.empty() ? "(top level)" : key));
  }

  std::string origin_;
  bool lines_;
  size_t nodes_ = 0;
};

}  // namespace

void check_document(const YAML::Node& root, const std::string& origin, bool lines) {
  DocumentChecker(origin, lines).check(root, "", 0);
}

YAML::Node parse_yaml_node(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(nested_too_deeply(fmt::format("{}:{}", origin, e.mark.line + 1)));
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", origin, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  check_document(root, origin);  // duplicate keys, nesting, UTF-8 (yaml_checks.h)
  return root;
}

}  // namespace uuvtrack::yaml_reading
