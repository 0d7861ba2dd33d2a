// SPDX-License-Identifier: GPL-3.0-or-later
// The material plug-in's inside: Ogre's lexer and parser (sections 1 and 2 of
// ogre-material-script.md) and its compiler's tree steps (section 3: imports, inheritance,
// variables), giving the abstract tree that translate.cc turns into model::Material.
#pragma once

#include <cstdint>
#include <list>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "formats/ogre_material/ogre_material.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"

namespace meshpress::formats::ogre_material {

enum class TokenKind : std::uint8_t {
  kWord,
  kQuote,
  kVariable,
  kLBrace,
  kRBrace,
  kColon,
  kNewline
};

struct Token {
  TokenKind kind;
  std::string text;  // a QUOTE without its quotes, `\"` decoded
  int line = 1;
  int column = 1;
};

// Ogre's lexer (section 1). Errors (kInvalidInput, "file:line:column: ..."): a `}` without
// its `{`, a quote or block comment open at the end, braces still open at the end.
Result<std::vector<Token>> Lex(std::span<const std::uint8_t> bytes, const std::string& file);

// A value of a property or object header: a word, a quoted string or a variable reference.
struct Value {
  std::string text;
  bool quoted = false;
  bool variable = false;  // text is the variable's name with its '$'
};

// A node of the abstract tree: an object (`class [name] [values] [: bases] { children }`),
// a property (`name values`) or a variable definition (`set $name value`).
struct Node {
  enum class Kind : std::uint8_t { kObject, kProperty, kSet };
  Kind kind = Kind::kProperty;
  std::string cls;   // object class, property name, or the variable's name for kSet
  std::string name;  // object name ("" when none)
  bool abstract = false;
  bool name_is_variable = false;
  std::vector<Value> values;          // kSet: the one value
  std::vector<std::string> bases;     // left to resolve; Compile empties it
  std::vector<std::string> inherits;  // the bases as written
  std::list<Node> children;           // std::list: inheritance inserts and pairs by position
  int line = 0;
  int column = 0;
};

// An `import` statement.
struct Import {
  std::string target;  // "*" or an object name
  std::string source;  // the script's file name as written
  int line = 0;
  int column = 0;
};

struct Script {
  std::string file;
  std::list<Node> top;  // top-level objects, properties and variables in file order
  std::vector<Import> imports;
};

// Ogre's parser and the concrete-to-abstract step (section 2). Errors: a malformed `import`
// or `set`. Single-word statements are dropped with a warning.
Result<Script> Parse(const std::vector<Token>& tokens, const std::string& file, Diagnostics& diag);

// Section 3 on a parsed script: imports (through options.open, cycles and depth checked),
// then inheritance for every object, then variables in every non-abstract object.
// `importing` is the chain of scripts being imported (for cycle messages).
Status Compile(Script& script, Diagnostics& diag, const ScriptReadOptions& options,
               std::vector<std::string>& importing);

// "file:line:column"
std::string Where(const std::string& file, int line, int column);

}  // namespace meshpress::formats::ogre_material
