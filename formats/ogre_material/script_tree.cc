// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/ogre_material/script_tree.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <utility>

namespace meshpress::formats::ogre_material {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool IsLineEnd(char c) { return c == '\n' || c == '\r'; }
// What ends a word (section 1.1): whitespace, a line end, a brace or a colon.
bool EndsWord(char c) { return IsSpace(c) || IsLineEnd(c) || c == '{' || c == '}' || c == ':'; }

Status LexError(const std::string& file, int line, int column, const std::string& what) {
  return Status(ErrorCode::kInvalidInput, what, Where(file, line, column));
}

}  // namespace

std::string Where(const std::string& file, int line, int column) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

Result<std::vector<Token>> Lex(std::span<const std::uint8_t> bytes, const std::string& file) {
  const std::string_view s(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  std::vector<Token> tokens;
  int line = 1;
  std::size_t line_start = 0;
  int depth = 0;
  struct Open {
    int line, column;
  };
  std::vector<Open> open;  // where each open brace is
  auto column_of = [&](std::size_t at) { return static_cast<int>(at - line_start) + 1; };
  auto newline = [&](std::size_t at) {
    // CR LF counts as one line (for messages); both are line ends for the parser.
    if (s[at] == '\n' || !(at + 1 < s.size() && s[at + 1] == '\n')) {
      ++line;
      line_start = at + 1;
    }
  };
  // One word or punctuation token, with the brace count.
  auto Punctuation = [&](std::string text, int tl, int tc) -> Status {
    TokenKind kind = TokenKind::kWord;
    if (text == "{") {
      kind = TokenKind::kLBrace;
      ++depth;
      open.push_back({tl, tc});
    } else if (text == "}") {
      kind = TokenKind::kRBrace;
      if (depth == 0) return LexError(file, tl, tc, "'}' without a matching '{'");
      --depth;
      open.pop_back();
    } else if (text == ":") {
      kind = TokenKind::kColon;
    } else if (text.size() > 1 && text[0] == '$') {
      kind = TokenKind::kVariable;
    }
    tokens.push_back({kind, std::move(text), tl, tc});
    return Status::Ok();
  };
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    const char next = i + 1 < s.size() ? s[i + 1] : '\0';
    if (IsLineEnd(c)) {
      if (tokens.empty() || tokens.back().kind != TokenKind::kNewline)
        tokens.push_back({TokenKind::kNewline, "", line, column_of(i)});
      newline(i);
      ++i;
      continue;
    }
    if (IsSpace(c)) {
      ++i;
      continue;
    }
    if (c == '/' && next == '/') {
      while (i < s.size() && !IsLineEnd(s[i])) ++i;
      continue;
    }
    if (c == '/' && next == '*') {
      const int at_line = line, at_column = column_of(i);
      // Ends at the first "*/" whose '*' follows the opening '/': "/*/" is a whole comment.
      std::size_t j = i + 1;
      bool closed = false;
      for (; j < s.size(); ++j) {
        if (s[j] == '/' && s[j - 1] == '*') {
          closed = true;
          break;
        }
        if (IsLineEnd(s[j])) newline(j);  // swallowed: no line end token
      }
      if (!closed) return LexError(file, at_line, at_column, "block comment never closed");
      i = j + 1;
      continue;
    }
    const int tl = line, tc = column_of(i);
    if (c == '"') {
      std::string text;
      std::size_t j = i + 1;
      bool backslash = false;  // Ogre's lexer: a backslash waits for the next character
      bool closed = false;
      for (; j < s.size(); ++j) {
        const char d = s[j];
        if (d == '\\') {
          if (backslash) text += '\\';  // the first of two goes in, the second waits
          backslash = true;
          continue;
        }
        if (d == '"' && !backslash) {
          closed = true;
          break;
        }
        if (backslash && d != '"') text += '\\';
        text += d;
        backslash = false;
        if (IsLineEnd(d)) newline(j);
      }
      if (!closed) return LexError(file, tl, tc, "no closing quote for the quote opened here");
      tokens.push_back({TokenKind::kQuote, std::move(text), tl, tc});
      i = j + 1;
      continue;
    }
    // A word, a variable, or a brace or colon standing alone ("{" "}" ":" glue to what
    // follows them at the start of a token: "{abc" and ":Base" are words).
    std::size_t j = i + 1;
    while (j < s.size() && !EndsWord(s[j])) ++j;
    std::string text(s.substr(i, j - i));
    i = j;
    RETURN_IF_ERROR(Punctuation(text, tl, tc));
    // A brace or colon that ends a word is a token of its own.
    if (i < s.size() && (s[i] == '{' || s[i] == '}' || s[i] == ':')) {
      RETURN_IF_ERROR(Punctuation(std::string(1, s[i]), line, column_of(i)));
      ++i;
    }
  }
  if (depth > 0)
    return LexError(file, open.back().line, open.back().column,
                    "'{' never closed (the end of the file is inside this object)");
  return tokens;
}

namespace {

class Parser {
 public:
  Parser(const std::vector<Token>& t, const std::string& file, Diagnostics& diag)
      : t_(t), file_(file), diag_(diag) {}

  Result<Script> Run() {
    script_.file = file_;
    RETURN_IF_ERROR(Block(script_.top, true));
    return std::move(script_);
  }

 private:
  bool AtEnd() const { return i_ >= t_.size(); }
  const Token& Peek() const { return t_[i_]; }
  Status Error(const Token& at, const std::string& what) const {
    return Status(ErrorCode::kInvalidInput, what, Where(file_, at.line, at.column));
  }
  void SkipNewlines() {
    while (!AtEnd() && Peek().kind == TokenKind::kNewline) ++i_;
  }

  // Statements up to the `}` that closes this block (consumed) or the end of the tokens.
  Status Block(std::list<Node>& out, bool top) {
    while (!AtEnd()) {
      const Token& tok = Peek();
      if (tok.kind == TokenKind::kRBrace) {
        ++i_;
        if (!top) return Status::Ok();
        continue;  // unreachable: the lexer balances braces
      }
      if (tok.kind != TokenKind::kWord) {  // rule 1: anything but a word starts nothing
        ++i_;
        continue;
      }
      if (tok.text == "import") {
        RETURN_IF_ERROR(ImportStatement(top));
        continue;
      }
      if (tok.text == "set") {
        RETURN_IF_ERROR(SetStatement(out));
        continue;
      }
      RETURN_IF_ERROR(Statement(out));
    }
    return Status::Ok();
  }

  Status ImportStatement(bool top) {
    const Token& at = t_[i_++];
    std::vector<const Token*> parts;
    while (!AtEnd() && parts.size() < 3 && Peek().kind != TokenKind::kNewline &&
           Peek().kind != TokenKind::kRBrace && Peek().kind != TokenKind::kLBrace)
      parts.push_back(&t_[i_++]);
    auto word = [](const Token* t) {
      return t->kind == TokenKind::kWord || t->kind == TokenKind::kQuote;
    };
    if (parts.size() != 3 || !word(parts[0]) || !word(parts[2]))
      return Error(at, "malformed import: expected 'import NAME from FILE' (Ogre aborts here)");
    if (!top)
      diag_.Warn("material", Where(file_, at.line, at.column) +
                                 ": import inside an object: read as a top-level one");
    script_.imports.push_back({parts[0]->text, parts[2]->text, at.line, at.column});
    return Status::Ok();
  }

  Status SetStatement(std::list<Node>& out) {
    const Token& at = t_[i_++];
    if (AtEnd() || Peek().kind != TokenKind::kVariable)
      return Error(at, "malformed set: expected 'set $name value' (Ogre aborts here)");
    const Token& var = t_[i_++];
    if (AtEnd() || (Peek().kind != TokenKind::kWord && Peek().kind != TokenKind::kQuote))
      return Error(at, "malformed set: " + var.text + " has no value (Ogre aborts here)");
    const Token& value = t_[i_++];
    Node n;
    n.kind = Node::Kind::kSet;
    n.cls = var.text;
    n.values.push_back({value.text, value.kind == TokenKind::kQuote, false});
    n.line = at.line;
    n.column = at.column;
    out.push_back(std::move(n));
    return Status::Ok();
  }

  // Rules 3-5: a statement is an object when a `{` follows it, on its line or a later one.
  Status Statement(std::list<Node>& out) {
    const Token& first = t_[i_++];
    std::vector<const Token*> words;  // after the first
    std::vector<std::string> bases;
    bool colon = false;
    bool block = false;
    while (!AtEnd()) {
      const Token& tok = Peek();
      if (tok.kind == TokenKind::kNewline) {
        std::size_t j = i_;
        while (j < t_.size() && t_[j].kind == TokenKind::kNewline) ++j;
        if (colon && bases.empty()) {  // line ends between ':' and the first base: skipped
          i_ = j;
          continue;
        }
        if (j < t_.size() && t_[j].kind == TokenKind::kLBrace) {
          i_ = j + 1;
          block = true;
        } else {
          i_ = j;
        }
        break;
      }
      if (tok.kind == TokenKind::kLBrace) {
        ++i_;
        block = true;
        break;
      }
      if (tok.kind == TokenKind::kRBrace) break;  // ends this and, in Block, its parent
      ++i_;
      if (tok.kind == TokenKind::kColon) {
        colon = true;
        continue;
      }
      if (colon && (tok.kind == TokenKind::kWord || tok.kind == TokenKind::kQuote)) {
        bases.push_back(tok.text);
        continue;
      }
      words.push_back(&tok);
    }
    Node n;
    n.line = first.line;
    n.column = first.column;
    auto value = [](const Token* t) {
      return Value{t->text, t->kind == TokenKind::kQuote, t->kind == TokenKind::kVariable};
    };
    if (block) {
      n.kind = Node::Kind::kObject;
      std::size_t k = 0;
      n.cls = first.text;
      if (first.text == "abstract" && !words.empty()) {
        n.abstract = true;
        n.cls = words[0]->text;
        k = 1;
      }
      if (k < words.size()) {
        n.name = words[k]->text;
        n.name_is_variable = words[k]->kind == TokenKind::kVariable;
        ++k;
      }
      for (; k < words.size(); ++k) n.values.push_back(value(words[k]));
      n.bases = std::move(bases);
      RETURN_IF_ERROR(Block(n.children, false));
      out.push_back(std::move(n));
      return Status::Ok();
    }
    if (words.empty()) {  // a colon's part is not a value of a property
      diag_.Warn("material", Where(file_, first.line, first.column) + ": '" + first.text +
                                 "' has no value (Ogre: missing property value): ignored");
      return Status::Ok();
    }
    n.kind = Node::Kind::kProperty;
    n.cls = first.text;
    // A property's colon part is dropped, as by Ogre: `texture C:\x.png` names texture C.
    for (const Token* w : words) n.values.push_back(value(w));
    out.push_back(std::move(n));
    return Status::Ok();
  }

  const std::vector<Token>& t_;
  const std::string& file_;
  Diagnostics& diag_;
  std::size_t i_ = 0;
  Script script_;
};

}  // namespace

Result<Script> Parse(const std::vector<Token>& tokens, const std::string& file, Diagnostics& diag) {
  return Parser(tokens, file, diag).Run();
}

// --- section 3 ---------------------------------------------------------------------------

namespace {

// Ogre's StringUtil::match with case sensitivity: '*' matches any run.
bool WildcardMatch(std::string_view text, std::string_view pattern) {
  std::size_t t = 0, p = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::string_view BaseName(std::string_view file) {
  const std::size_t slash = file.find_last_of("/\\");
  return slash == std::string_view::npos ? file : file.substr(slash + 1);
}

bool DefinesVariable(const Node& n, const std::string& var) {
  for (const Node& c : n.children)
    if (c.kind == Node::Kind::kSet && c.cls == var) return true;
  return false;
}

class Compiler {
 public:
  Compiler(Script& s, Diagnostics& diag, const ScriptReadOptions& options,
           std::vector<std::string>& importing)
      : s_(s), diag_(diag), options_(options), importing_(importing) {}

  Status Run() {
    RETURN_IF_ERROR(Imports());
    for (Node& n : s_.top)
      if (n.kind == Node::Kind::kObject) RETURN_IF_ERROR(Inherit(n, 0));
    return Status::Ok();
  }

  // Section 3.2 on the non-abstract objects; `scopes` are the enclosing objects' variables.
  void ExpandAll() {
    std::vector<const std::list<Node>*> scopes = {&s_.top};
    for (Node& n : s_.top)
      if (n.kind == Node::Kind::kObject && !n.abstract) Expand(n, scopes);
  }

  std::list<Node> imported;  // objects made available by imports, in import order

 private:
  std::string Here(int line, int column) const { return Where(s_.file, line, column); }

  Status Imports() {
    for (const Import& im : s_.imports) {
      const std::string at = Here(im.line, im.column);
      // Scripts are known by file name, as in Ogre's resource groups.
      auto same = [&](const std::string& file) { return BaseName(file) == BaseName(im.source); };
      if (std::any_of(importing_.begin(), importing_.end(), same) || same(s_.file))
        return Status(ErrorCode::kInvalidInput,
                      "import cycle: '" + im.source + "' is already being imported", at);
      if (static_cast<int>(importing_.size()) >= options_.max_import_depth)
        return Status(ErrorCode::kInvalidInput, "imports nested too deep", at);
      auto cached = opened_.find(im.source);
      if (cached == opened_.end()) {
        // A script that is not there: Ogre logs it and goes on without its objects.
        Result<std::vector<std::uint8_t>> bytes =
            options_.open ? options_.open(im.source)
                          : Result<std::vector<std::uint8_t>>(
                                Status(ErrorCode::kIoError, "no folder to look in"));
        if (!bytes.ok()) {
          diag_.Warn("material", at + ": cannot import '" + im.source +
                                     "': " + bytes.status().message() +
                                     " (Ogre: reference to a non existing object); what "
                                     "derives from it inherits nothing");
          opened_.emplace(im.source, std::nullopt);
          continue;
        }
        ASSIGN_OR_RETURN(std::vector<Token> tokens, Lex(*bytes, im.source));
        ASSIGN_OR_RETURN(Script other, Parse(tokens, im.source, diag_));
        importing_.push_back(s_.file);
        Status compiled = Compile(other, diag_, options_, importing_);
        importing_.pop_back();
        RETURN_IF_ERROR(compiled);
        cached = opened_.emplace(im.source, std::move(other)).first;
      }
      if (!cached->second) continue;  // not there: warned once
      bool found = false;
      for (Node& n : cached->second->top) {
        if (n.kind != Node::Kind::kObject) continue;
        if (im.target == "*" || n.name == im.target) {
          imported.push_back(n);
          found = true;
        }
      }
      if (!found)
        diag_.Warn("material", at + ": import of '" + im.target + "' from '" + im.source +
                                   "': no such object there (Ogre: reference to a non "
                                   "existing object)");
    }
    return Status::Ok();
  }

  // The last top-level object of that name in the script, else among the imported ones.
  Node* Locate(const std::string& name) {
    Node* found = nullptr;
    for (Node& n : s_.top)
      if (n.kind == Node::Kind::kObject && n.name == name) found = &n;
    if (found != nullptr) return found;
    for (Node& n : imported)
      if (n.kind == Node::Kind::kObject && n.name == name) found = &n;
    return found;
  }

  Status Inherit(Node& n, int depth) {
    if (depth > 64)
      return Status(ErrorCode::kInvalidInput, "inheritance nested too deep (a cycle?)",
                    Here(n.line, n.column));
    std::vector<std::string> bases = std::move(n.bases);
    n.bases.clear();
    if (n.inherits.empty()) n.inherits = bases;
    for (const std::string& b : bases) {
      Node* base = Locate(b);
      if (base == nullptr || base == &n) {
        diag_.Warn("material", Here(n.line, n.column) + ": base '" + b + "' of " + n.cls + " '" +
                                   n.name +
                                   "' not found in this script or its imports (Ogre: base "
                                   "object not found): nothing is inherited");
        continue;
      }
      RETURN_IF_ERROR(Inherit(*base, depth + 1));  // its own bases first
      Overlay(*base, n);
    }
    for (Node& c : n.children)
      if (c.kind == Node::Kind::kObject) RETURN_IF_ERROR(Inherit(c, depth + 1));
    return Status::Ok();
  }

  // Ogre's ScriptCompiler::overlayObject: `base` into `d` (section 3.1).
  void Overlay(const Node& base, Node& d) {
    // 1. Variables D does not define.
    std::list<Node> vars;
    for (const Node& c : base.children)
      if (c.kind == Node::Kind::kSet && !DefinesVariable(d, c.cls)) vars.push_back(c);
    // 2.-5. Pairing.
    struct Override {
      const Node* source;
      std::list<Node>::iterator target;
      bool paired = false;
    };
    std::vector<Override> overrides;
    for (const Node& c : base.children)
      if (c.kind != Node::Kind::kSet) overrides.push_back({&c, d.children.end()});
    std::map<const Node*, std::size_t> min_index;
    std::map<const Node*, bool> overridden;
    std::size_t max_index = 0;
    for (auto it = d.children.begin(); it != d.children.end();) {
      if (it->kind != Node::Kind::kObject) {
        ++it;
        continue;
      }
      Node& node = *it;
      min_index[&node] = max_index;
      overridden[&node] = false;
      const bool wildcard = node.name.find('*') != std::string::npos;
      for (std::size_t j = 0; j < overrides.size(); ++j) {
        const Node& src = *overrides[j].source;
        if (src.kind != Node::Kind::kObject || src.cls != node.cls || node.name.empty()) continue;
        const bool wild_match = wildcard && (WildcardMatch(src.name, node.name) ||
                                             (node.name.size() == 1 && src.name.empty()));
        if (src.name != node.name && !wild_match) continue;
        if (!overrides[j].paired) {
          auto target = it;
          if (wild_match) {  // a copy per match, named as the base's child
            target = d.children.insert(it, node);
            target->name = src.name;
          }
          overrides[j].target = target;
          overrides[j].paired = true;
          max_index = std::max(j, max_index);
          min_index[&*target] = max_index;
          overridden[&*target] = true;
        } else {
          diag_.Warn("material", Here(node.line, node.column) + ": " + node.cls + " '" + node.name +
                                     "' overrides a base object another one already overrides "
                                     "(Ogre: duplicate object override)");
        }
        if (!wild_match) break;
      }
      if (wildcard) {
        it = d.children.erase(it);
        continue;
      }
      ++it;
    }
    for (auto it = d.children.begin(); it != d.children.end(); ++it) {
      if (it->kind != Node::Kind::kObject || overridden[&*it]) continue;
      for (std::size_t j = min_index[&*it]; j < overrides.size(); ++j) {
        const Node& src = *overrides[j].source;
        if (src.kind == Node::Kind::kObject && src.name.empty() && it->name.empty() &&
            src.cls == it->cls && !overrides[j].paired) {
          overrides[j].target = it;
          overrides[j].paired = true;
          break;
        }
      }
    }
    // Properties of the base go before all of D's children; unpaired objects before the
    // first paired child, or right after the paired child that precedes them.
    std::list<Node> props;
    auto insert_at = d.children.begin();
    for (Override& o : overrides) {
      if (o.source->kind == Node::Kind::kProperty) {
        props.push_back(*o.source);
      } else if (o.paired) {
        Overlay(*o.source, *o.target);
        insert_at = std::next(o.target);
      } else {
        d.children.insert(insert_at, *o.source);
      }
    }
    d.children.splice(d.children.begin(), props);
    d.children.splice(d.children.begin(), vars);
  }

  // The value of `var` seen from the innermost scope outwards; nullptr when undefined.
  static const Value* Lookup(const std::string& var,
                             const std::vector<const std::list<Node>*>& scopes) {
    for (auto s = scopes.rbegin(); s != scopes.rend(); ++s) {
      const Value* found = nullptr;
      for (const Node& c : **s)
        if (c.kind == Node::Kind::kSet && c.cls == var) found = &c.values[0];
      if (found != nullptr) return found;
    }
    return nullptr;
  }

  // A variable's value, re-tokenised (quotes group words) with its own variables expanded.
  void Substitute(const Value& v, const std::vector<const std::list<Node>*>& scopes,
                  std::vector<Value>& out, int line, int column, int depth) {
    const Value* value = Lookup(v.text, scopes);
    if (value == nullptr) {
      diag_.Warn("material", Here(line, column) + ": undefined variable " + v.text +
                                 " (Ogre: undefined variable): its value is missing");
      return;
    }
    if (depth > 32) {
      diag_.Warn("material", Here(line, column) + ": variable " + v.text +
                                 " refers to itself: its value is missing");
      return;
    }
    const std::vector<std::uint8_t> bytes(value->text.begin(), value->text.end());
    Result<std::vector<Token>> tokens = Lex(bytes, s_.file);
    if (!tokens.ok()) {
      out.push_back({value->text, true, false});
      return;
    }
    for (const Token& t : *tokens) {
      if (t.kind == TokenKind::kNewline) continue;
      if (t.kind == TokenKind::kVariable)
        Substitute({t.text, false, true}, scopes, out, line, column, depth + 1);
      else
        out.push_back({t.text, t.kind == TokenKind::kQuote, false});
    }
  }

  void Expand(Node& n, std::vector<const std::list<Node>*>& scopes) {
    scopes.push_back(&n.children);
    auto expand_values = [&](std::vector<Value>& values, int line, int column) {
      if (std::none_of(values.begin(), values.end(), [](const Value& v) { return v.variable; }))
        return;
      std::vector<Value> out;
      for (const Value& v : values) {
        if (v.variable)
          Substitute(v, scopes, out, line, column, 0);
        else
          out.push_back(v);
      }
      values = std::move(out);
    };
    if (n.name_is_variable) {
      std::vector<Value> name = {{n.name, false, true}};
      expand_values(name, n.line, n.column);
      n.name = name.empty() ? std::string() : name[0].text;
      n.name_is_variable = false;
    }
    expand_values(n.values, n.line, n.column);
    for (Node& c : n.children) {
      if (c.kind == Node::Kind::kProperty)
        expand_values(c.values, c.line, c.column);
      else if (c.kind == Node::Kind::kObject)
        Expand(c, scopes);
    }
    scopes.pop_back();
  }

  Script& s_;
  Diagnostics& diag_;
  const ScriptReadOptions& options_;
  std::vector<std::string>& importing_;
  std::map<std::string, std::optional<Script>> opened_;  // each imported script once
};

}  // namespace

Status Compile(Script& script, Diagnostics& diag, const ScriptReadOptions& options,
               std::vector<std::string>& importing) {
  Compiler c(script, diag, options, importing);
  RETURN_IF_ERROR(c.Run());
  c.ExpandAll();
  return Status::Ok();
}

}  // namespace meshpress::formats::ogre_material
