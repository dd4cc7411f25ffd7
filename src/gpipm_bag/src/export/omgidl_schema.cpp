#include "gpipm_bag/message_schema.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <limits>
#include <utility>

namespace gpipm::bag {

SchemaError::SchemaError(const std::string& message, int line, int column, std::string token)
    : std::runtime_error(message), line_(line), column_(column), token_(std::move(token)) {}

std::size_t primitive_size(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::boolean:
    case PrimitiveKind::octet:
    case PrimitiveKind::char8:
    case PrimitiveKind::int8:
    case PrimitiveKind::uint8: return 1;
    case PrimitiveKind::int16:
    case PrimitiveKind::uint16: return 2;
    case PrimitiveKind::int32:
    case PrimitiveKind::uint32:
    case PrimitiveKind::float32: return 4;
    case PrimitiveKind::int64:
    case PrimitiveKind::uint64:
    case PrimitiveKind::float64: return 8;
  }
  return 1;
}

const char* primitive_name(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::boolean: return "boolean";
    case PrimitiveKind::octet: return "octet";
    case PrimitiveKind::char8: return "char";
    case PrimitiveKind::int8: return "int8";
    case PrimitiveKind::uint8: return "uint8";
    case PrimitiveKind::int16: return "int16";
    case PrimitiveKind::uint16: return "uint16";
    case PrimitiveKind::int32: return "int32";
    case PrimitiveKind::uint32: return "uint32";
    case PrimitiveKind::int64: return "int64";
    case PrimitiveKind::uint64: return "uint64";
    case PrimitiveKind::float32: return "float";
    case PrimitiveKind::float64: return "double";
  }
  return "?";
}

std::string TypeNode::spelling() const {
  switch (kind) {
    case Kind::primitive: return primitive_name(primitive);
    case Kind::string: {
      const std::string base = wide ? "wstring" : "string";
      return bound ? base + "<" + std::to_string(bound) + ">" : base;
    }
    case Kind::sequence:
      return "sequence<" + element->spelling() + (bound ? ", " + std::to_string(bound) : std::string()) + ">";
    case Kind::array: {
      std::string s = element->spelling();
      for (const std::uint64_t d : dimensions) s += "[" + std::to_string(d) + "]";
      return s;
    }
    case Kind::structure: return structure->name;
    case Kind::enumeration: return enumeration->name;
  }
  return "?";
}

const std::string* EnumDef::name_of(std::int64_t value) const {
  for (const auto& [name, v] : enumerators)
    if (v == value) return &name;
  return nullptr;
}

MessageSchema::MessageSchema() = default;

const TypeNode* MessageSchema::add_node(TypeNode n) {
  nodes_.push_back(std::move(n));
  return &nodes_.back();
}

const TypeNode* MessageSchema::add_primitive(PrimitiveKind kind) {
  TypeNode n;
  n.kind = TypeNode::Kind::primitive;
  n.primitive = kind;
  return add_node(std::move(n));
}
MessageSchema::MessageSchema(MessageSchema&&) noexcept = default;
MessageSchema& MessageSchema::operator=(MessageSchema&&) noexcept = default;
MessageSchema::~MessageSchema() = default;

namespace {

// "a/b/C" (ROS) and "::a::b::C" both mean "a::b::C".
std::string normalized_name(std::string_view name) {
  std::string out;
  for (const char c : name) {
    if (c == '/') out += "::";
    else out += c;
  }
  if (out.rfind("::", 0) == 0) out.erase(0, 2);
  return out;
}

struct Token {
  enum class Kind { identifier, integer, floating, string, character, punct, end };
  Kind kind = Kind::end;
  std::string text;
  int line = 0;
  int column = 0;
};

std::string describe(const Token& t) { return t.kind == Token::Kind::end ? "end of schema" : "'" + t.text + "'"; }

[[noreturn]] void fail_at(const Token& t, const std::string& what) {
  throw SchemaError("omgidl schema line " + std::to_string(t.line) + ":" + std::to_string(t.column) + ": " + what +
                        " (found " + describe(t) + ")",
                    t.line, t.column, t.kind == Token::Kind::end ? std::string() : t.text);
}

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  int line = 1, column = 1;
  auto advance = [&](std::size_t n) {
    for (std::size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') ++line, column = 1;
      else ++column;
    }
  };
  bool line_start = true;  // only whitespace so far on this line (for preprocessor lines)
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      advance(1);
      line_start = true;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance(1);
      continue;
    }
    if (c == '#' && line_start) {  // #include, #pragma, #ifndef ...: not part of the type model
      while (i < text.size() && text[i] != '\n') advance(1);
      continue;
    }
    line_start = false;
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') advance(1);
      continue;
    }
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      Token start{Token::Kind::punct, "/*", line, column};
      const std::size_t close = text.find("*/", i + 2);
      if (close == std::string_view::npos) fail_at(start, "comment is never closed");
      advance(close + 2 - i);
      continue;
    }
    Token t{Token::Kind::punct, "", line, column};
    const std::size_t begin = i;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) advance(1);
      t.kind = Token::Kind::identifier;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      t.kind = Token::Kind::integer;
      if (c == '0' && i + 1 < text.size() && (text[i + 1] == 'x' || text[i + 1] == 'X')) {
        advance(2);
        while (i < text.size() && std::isxdigit(static_cast<unsigned char>(text[i]))) advance(1);
      } else {
        while (i < text.size()) {
          const char d = text[i];
          if (std::isdigit(static_cast<unsigned char>(d))) advance(1);
          else if (d == '.') t.kind = Token::Kind::floating, advance(1);
          else if ((d == 'e' || d == 'E')) {
            t.kind = Token::Kind::floating;
            advance(1);
            if (i < text.size() && (text[i] == '+' || text[i] == '-')) advance(1);
          } else if (d == 'd' || d == 'D' || d == 'f' || d == 'F') {
            t.kind = Token::Kind::floating;
            advance(1);
            break;
          } else break;
        }
      }
    } else if (c == '"' || c == '\'') {
      t.kind = c == '"' ? Token::Kind::string : Token::Kind::character;
      advance(1);
      while (i < text.size() && text[i] != c && text[i] != '\n') advance(text[i] == '\\' ? 2 : 1);
      if (i >= text.size() || text[i] != c) fail_at(t, "string or character literal is never closed");
      advance(1);
    } else {
      static const char* const two_char[] = {"::", "<<", ">>"};
      std::size_t n = 1;
      for (const char* p : two_char)
        if (text.compare(i, 2, p) == 0) n = 2;
      if (n == 1 && std::string_view("{}[]()<>;:,=@+-*/%|&^~").find(c) == std::string_view::npos)
        fail_at(Token{Token::Kind::punct, std::string(1, c), line, column}, "unexpected character");
      advance(n);
    }
    t.text = std::string(text.substr(begin, i - begin));
    tokens.push_back(std::move(t));
  }
  tokens.push_back(Token{Token::Kind::end, "", line, column});
  return tokens;
}

struct ConstValue {
  bool is_integer = false;
  std::int64_t value = 0;
};

struct Annotations {
  bool key = false;
  bool optional = false;
  bool has_extensibility = false;
  Extensibility extensibility = Extensibility::final_type;
  bool has_value = false;
  std::int64_t value = 0;
  bool has_bit_bound = false;
  std::int64_t bit_bound = 32;
};

}  // namespace

class OmgIdlParser {
 public:
  explicit OmgIdlParser(std::string_view text) : tokens_(tokenize(text)) {}

  MessageSchema run() {
    while (!at_end()) definition();
    for (const auto& [name, def] : schema_.structs_)
      if (!def->defined) {
        Token where{Token::Kind::identifier, name, def->line, def->column};
        fail_at(where, "struct " + name + " is declared but never defined");
      }
    return std::move(schema_);
  }

 private:
  enum class SymbolKind { structure, enumeration, typedef_name, constant, module };

  // ---- tokens
  const Token& peek(std::size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  bool at_end() const { return peek().kind == Token::Kind::end; }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  bool is(const char* text, std::size_t ahead = 0) const {
    const Token& t = peek(ahead);
    return (t.kind == Token::Kind::punct || t.kind == Token::Kind::identifier) && t.text == text;
  }
  bool accept(const char* text) {
    if (!is(text)) return false;
    next();
    return true;
  }
  void expect(const char* text, const std::string& context) {
    if (!accept(text)) fail_at(peek(), "expected '" + std::string(text) + "' " + context);
  }
  const Token& identifier(const std::string& context) {
    if (peek().kind != Token::Kind::identifier) fail_at(peek(), "expected an identifier " + context);
    if (is_keyword(peek().text)) fail_at(peek(), "expected an identifier " + context + ", not a keyword");
    return next();
  }
  static bool is_keyword(const std::string& s) {
    static const char* const keywords[] = {
        "module",   "struct",  "enum",   "typedef", "const", "union",   "switch", "case",   "default",
        "sequence", "string",  "wstring", "boolean", "octet", "char",   "wchar",  "short",  "long",
        "unsigned", "float",   "double", "int8",    "uint8", "int16",   "uint16", "int32",  "uint32",
        "int64",    "uint64",  "TRUE",   "FALSE",   "fixed", "any",     "interface"};
    for (const char* k : keywords)
      if (s == k) return true;
    return false;
  }

  // ---- scopes and symbols
  std::string qualify(const std::string& name) const {
    std::string q;
    for (const std::string& m : scope_) q += m + "::";
    return q + name;
  }
  void declare(const Token& at, const std::string& qualified, SymbolKind kind) {
    const auto [it, inserted] = symbols_.emplace(qualified, kind);
    if (inserted) return;
    // Modules may be reopened, and a forward-declared struct may be defined once.
    if (it->second == kind && kind == SymbolKind::module) return;
    if (it->second == kind && kind == SymbolKind::structure) return;
    fail_at(at, "'" + qualified + "' is already declared");
  }
  // Resolves a scoped name the IDL way: innermost enclosing scope first.
  std::pair<std::string, SymbolKind> resolve(const Token& at, const std::string& name, bool absolute) const {
    if (absolute) {
      const auto it = symbols_.find(name);
      if (it != symbols_.end()) return *it;
    } else {
      for (std::size_t depth = scope_.size() + 1; depth-- > 0;) {
        std::string candidate;
        for (std::size_t k = 0; k < depth; ++k) candidate += scope_[k] + "::";
        candidate += name;
        const auto it = symbols_.find(candidate);
        if (it != symbols_.end()) return *it;
      }
    }
    fail_at(at, "unknown type or constant '" + name + "'");
  }
  // scoped_name := '::'? identifier ('::' identifier)*
  std::string scoped_name(bool& absolute, const std::string& context) {
    absolute = accept("::");
    std::string name = identifier(context).text;
    while (is("::")) {
      next();
      name += "::" + identifier(context).text;
    }
    return name;
  }

  // ---- annotations: @name, @name(args); the ones that change the encoding are interpreted
  Annotations annotations() {
    Annotations a;
    while (is("@")) {
      next();
      const Token& name_token = identifier("after '@'");
      std::string name = name_token.text;
      while (accept("::")) name = identifier("in annotation name").text;
      std::vector<Token> args;
      if (accept("(")) {
        int depth = 1;
        while (depth > 0) {
          if (at_end()) fail_at(peek(), "annotation @" + name + " is not closed with ')'");
          const Token& t = next();
          if (t.text == "(" && t.kind == Token::Kind::punct) ++depth;
          if (t.text == ")" && t.kind == Token::Kind::punct) --depth;
          if (depth > 0) args.push_back(t);
        }
      }
      const auto flag = [&]() { return args.empty() || args[0].text == "TRUE" || args[0].text == "true"; };
      const auto integer_arg = [&]() -> std::int64_t {
        if (args.size() != 1 || args[0].kind != Token::Kind::integer)
          fail_at(name_token, "annotation @" + name + " needs one integer argument");
        return integer_literal(args[0]);
      };
      if (name == "key") a.key = flag();
      else if (name == "optional") a.optional = flag();
      else if (name == "final") a.has_extensibility = true, a.extensibility = Extensibility::final_type;
      else if (name == "appendable") a.has_extensibility = true, a.extensibility = Extensibility::appendable;
      else if (name == "mutable") a.has_extensibility = true, a.extensibility = Extensibility::mutable_type;
      else if (name == "extensibility") {
        const std::string kind = args.empty() ? std::string() : args.back().text;
        a.has_extensibility = true;
        if (kind == "FINAL") a.extensibility = Extensibility::final_type;
        else if (kind == "APPENDABLE") a.extensibility = Extensibility::appendable;
        else if (kind == "MUTABLE") a.extensibility = Extensibility::mutable_type;
        else fail_at(name_token, "@extensibility needs FINAL, APPENDABLE or MUTABLE");
      } else if (name == "value") a.has_value = true, a.value = integer_arg();
      else if (name == "bit_bound") a.has_bit_bound = true, a.bit_bound = integer_arg();
      // Everything else (@topic, @default, @verbatim, @id, ...) does not change the layout we decode.
    }
    return a;
  }

  // ---- definitions
  void definition() {
    const Annotations notes = annotations();
    const Token& t = peek();
    if (t.kind != Token::Kind::identifier) fail_at(t, "expected a definition (module, struct, enum, typedef, const)");
    if (t.text == "module") return module();
    if (t.text == "struct") return structure(notes);
    if (t.text == "enum") return enumeration(notes);
    if (t.text == "typedef") return type_definition();
    if (t.text == "const") return constant();
    if (t.text == "union" || t.text == "interface" || t.text == "exception" || t.text == "valuetype" ||
        t.text == "bitmask" || t.text == "bitset" || t.text == "native")
      fail_at(t, "'" + t.text + "' declarations are not supported by the exporter");
    fail_at(t, "expected a definition (module, struct, enum, typedef, const)");
  }

  void module() {
    const Nesting nesting(*this, peek());
    next();
    const Token& name = identifier("after 'module'");
    declare(name, qualify(name.text), SymbolKind::module);
    expect("{", "after 'module " + name.text + "'");
    scope_.push_back(name.text);
    while (!is("}")) {
      if (at_end()) fail_at(peek(), "module " + name.text + " is not closed with '}'");
      definition();
    }
    next();
    scope_.pop_back();
    expect(";", "after the '}' of module " + name.text);
  }

  StructDef& struct_named(const Token& at, const std::string& qualified) {
    declare(at, qualified, SymbolKind::structure);
    auto& slot = schema_.structs_[qualified];
    if (!slot) {
      slot = std::make_unique<StructDef>();
      slot->name = qualified;
      slot->line = at.line;
      slot->column = at.column;
    }
    return *slot;
  }

  void structure(const Annotations& notes) {
    next();
    const Token& name = identifier("after 'struct'");
    const std::string qualified = qualify(name.text);
    StructDef& def = struct_named(name, qualified);
    if (accept(";")) return;  // forward declaration
    if (def.defined) fail_at(name, "struct " + qualified + " is defined twice");
    def.line = name.line;
    def.column = name.column;
    if (notes.has_extensibility) def.extensibility = notes.extensibility;
    if (accept(":")) {
      bool absolute = false;
      const Token& base_token = peek();
      const std::string base_name = scoped_name(absolute, "naming the base struct");
      const auto [resolved, kind] = resolve(base_token, base_name, absolute);
      const auto it = schema_.structs_.find(resolved);
      if (kind != SymbolKind::structure || it == schema_.structs_.end() || !it->second->defined)
        fail_at(base_token, "base of struct " + qualified + " must be a defined struct");
      def.members = it->second->members;
    }
    expect("{", "to open struct " + qualified);
    while (!accept("}")) {
      if (at_end()) fail_at(peek(), "struct " + qualified + " is not closed with '}'");
      member(def);
    }
    expect(";", "after the '}' of struct " + qualified);
    def.defined = true;
    schema_.struct_order_.push_back(&def);
  }

  void member(StructDef& def) {
    const Annotations notes = annotations();
    const TypeNode* type = type_spec("for a member of struct " + def.name);
    do {
      const Token& name = identifier("naming a member of struct " + def.name);
      for (const MemberDef& m : def.members)
        if (m.name == name.text) fail_at(name, "struct " + def.name + " has two members named " + name.text);
      MemberDef m;
      m.name = name.text;
      m.type = array_declarator(type);
      m.key = notes.key;
      m.optional = notes.optional;
      m.line = name.line;
      m.column = name.column;
      def.members.push_back(std::move(m));
    } while (accept(","));
    expect(";", "after member '" + def.members.back().name + "' of struct " + def.name);
  }

  void enumeration(const Annotations& notes) {
    next();
    const Token& name = identifier("after 'enum'");
    const std::string qualified = qualify(name.text);
    declare(name, qualified, SymbolKind::enumeration);
    auto def = std::make_unique<EnumDef>();
    def->name = qualified;
    if (notes.has_bit_bound) {
      if (notes.bit_bound < 1 || notes.bit_bound > 32) fail_at(name, "@bit_bound of an enum must be 1..32");
      def->bit_bound = static_cast<std::uint32_t>(notes.bit_bound);
    }
    expect("{", "to open enum " + qualified);
    std::int64_t next_value = 0;
    do {
      const Annotations enumerator_notes = annotations();
      const Token& e = identifier("naming an enumerator of " + qualified);
      const std::int64_t value = enumerator_notes.has_value ? enumerator_notes.value : next_value;
      next_value = value + 1;
      def->enumerators.emplace_back(e.text, value);
      // Enumerators live in the scope that encloses the enum.
      declare(e, qualify(e.text), SymbolKind::constant);
      constants_[qualify(e.text)] = ConstValue{true, value};
    } while (accept(","));
    expect("}", "to close enum " + qualified);
    expect(";", "after the '}' of enum " + qualified);
    schema_.enums_[qualified] = std::move(def);
  }

  void type_definition() {
    next();
    const TypeNode* type = type_spec("after 'typedef'");
    do {
      const Token& name = identifier("naming the typedef");
      const std::string qualified = qualify(name.text);
      declare(name, qualified, SymbolKind::typedef_name);
      typedefs_[qualified] = array_declarator(type);
    } while (accept(","));
    expect(";", "after the typedef");
  }

  void constant() {
    next();
    type_spec("after 'const'");
    const Token& name = identifier("naming the constant");
    expect("=", "after 'const ... " + name.text + "'");
    const ConstValue value = expression();
    expect(";", "after the value of constant " + name.text);
    const std::string qualified = qualify(name.text);
    declare(name, qualified, SymbolKind::constant);
    constants_[qualified] = value;
  }

  // ---- types
  const TypeNode* node(TypeNode n) { return schema_.add_node(std::move(n)); }
  const TypeNode* primitive(PrimitiveKind kind) { return schema_.add_primitive(kind); }

  // `name[2][3]` wraps `element`; an array of an array typedef becomes one array with all dimensions.
  const TypeNode* array_declarator(const TypeNode* element) {
    std::vector<std::uint64_t> dims;
    while (is("[")) {
      const Token& open = next();
      dims.push_back(positive_integer(open, "array dimension"));
      expect("]", "to close the array dimension");
    }
    if (dims.empty()) return element;
    TypeNode n;
    n.kind = TypeNode::Kind::array;
    if (element->kind == TypeNode::Kind::array) {
      dims.insert(dims.end(), element->dimensions.begin(), element->dimensions.end());
      element = element->element;
    }
    n.dimensions = std::move(dims);
    n.element = element;
    return node(std::move(n));
  }

  std::uint64_t positive_integer(const Token& at, const std::string& what) {
    const Token& first = peek();
    const ConstValue v = expression();
    if (!v.is_integer) fail_at(first, what + " must be an integer constant expression");
    if (v.value <= 0) fail_at(first, what + " must be positive, not " + std::to_string(v.value));
    (void)at;
    return static_cast<std::uint64_t>(v.value);
  }

  const TypeNode* type_spec(const std::string& context) {
    const Token& t = peek();
    if (t.kind == Token::Kind::identifier) {
      const std::string& w = t.text;
      struct Simple {
        const char* word;
        PrimitiveKind kind;
      };
      static const Simple simple[] = {
          {"boolean", PrimitiveKind::boolean}, {"octet", PrimitiveKind::octet},   {"char", PrimitiveKind::char8},
          {"int8", PrimitiveKind::int8},       {"uint8", PrimitiveKind::uint8},   {"int16", PrimitiveKind::int16},
          {"uint16", PrimitiveKind::uint16},   {"int32", PrimitiveKind::int32},   {"uint32", PrimitiveKind::uint32},
          {"int64", PrimitiveKind::int64},     {"uint64", PrimitiveKind::uint64}, {"float", PrimitiveKind::float32},
          {"double", PrimitiveKind::float64},  {"short", PrimitiveKind::int16}};
      for (const Simple& s : simple)
        if (w == s.word) {
          next();
          return primitive(s.kind);
        }
      if (w == "long") {
        next();
        if (accept("long")) return primitive(PrimitiveKind::int64);
        if (is("double")) fail_at(peek(), "'long double' is not supported");
        return primitive(PrimitiveKind::int32);
      }
      if (w == "unsigned") {
        next();
        if (accept("short")) return primitive(PrimitiveKind::uint16);
        if (accept("long")) return primitive(accept("long") ? PrimitiveKind::uint64 : PrimitiveKind::uint32);
        fail_at(peek(), "expected 'short' or 'long' after 'unsigned'");
      }
      if (w == "string") {
        next();
        TypeNode n;
        n.kind = TypeNode::Kind::string;
        if (accept("<")) {
          n.bound = positive_integer(t, "string bound");
          expect(">", "to close the string bound");
        }
        return node(std::move(n));
      }
      if (w == "sequence") {
        const Nesting nesting(*this, peek());
        next();
        expect("<", "after 'sequence'");
        TypeNode n;
        n.kind = TypeNode::Kind::sequence;
        n.element = type_spec("as the sequence element");
        if (accept(",")) n.bound = positive_integer(t, "sequence bound");
        // `>>` closes two nested sequences at once.
        if (is(">>")) {
          Token& closing = tokens_[pos_];
          closing.text = ">";
          closing.column += 1;
        } else {
          expect(">", "to close the sequence");
        }
        return node(std::move(n));
      }
      if (w == "wchar" || w == "wstring" || w == "fixed" || w == "any" || w == "Object" || w == "ValueBase")
        fail_at(t, "type '" + w + "' is not supported by the exporter");
      if (is_keyword(w)) fail_at(t, "expected a type " + context);
    } else if (!is("::")) {
      fail_at(t, "expected a type " + context);
    }
    bool absolute = false;
    const Token& name_token = peek();
    const std::string name = scoped_name(absolute, context);
    const auto [resolved, kind] = resolve(name_token, name, absolute);
    switch (kind) {
      case SymbolKind::structure: {
        TypeNode n;
        n.kind = TypeNode::Kind::structure;
        n.structure = schema_.structs_.at(resolved).get();
        return node(std::move(n));
      }
      case SymbolKind::enumeration: {
        TypeNode n;
        n.kind = TypeNode::Kind::enumeration;
        n.enumeration = schema_.enums_.at(resolved).get();
        return node(std::move(n));
      }
      case SymbolKind::typedef_name: return typedefs_.at(resolved);
      case SymbolKind::constant:
      case SymbolKind::module: break;
    }
    fail_at(name_token, "'" + resolved + "' is not a type");
  }

  // ---- constant expressions (integers are evaluated; other literals are accepted and marked non-integer)
  std::int64_t integer_literal(const Token& t) const {
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(t.text.c_str(), &end, 0);
    if (errno == ERANGE || v > static_cast<unsigned long long>(std::numeric_limits<std::int64_t>::max()))
      fail_at(t, "integer literal out of range");
    return static_cast<std::int64_t>(v);
  }

  ConstValue expression() { return binary(0); }

  ConstValue binary(int level) {
    static const std::vector<std::vector<const char*>> levels = {
        {"|"}, {"^"}, {"&"}, {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
    if (level == static_cast<int>(levels.size())) return unary();
    ConstValue left = binary(level + 1);
    for (;;) {
      const char* op = nullptr;
      for (const char* candidate : levels[static_cast<std::size_t>(level)])
        if (peek().kind == Token::Kind::punct && peek().text == candidate) op = candidate;
      if (op == nullptr) return left;
      const Token& op_token = next();
      const ConstValue right = binary(level + 1);
      if (!left.is_integer || !right.is_integer) {
        left.is_integer = false;
        continue;
      }
      const std::string o = op;
      const std::int64_t a = left.value, b = right.value;
      if ((o == "/" || o == "%") && b == 0) fail_at(op_token, "division by zero in a constant expression");
      if (o == "|") left.value = a | b;
      else if (o == "^") left.value = a ^ b;
      else if (o == "&") left.value = a & b;
      else if (o == "<<") left.value = (b < 0 || b > 62) ? 0 : static_cast<std::int64_t>(static_cast<std::uint64_t>(a) << b);
      else if (o == ">>") left.value = (b < 0 || b > 63) ? 0 : a >> b;
      else if (o == "+") left.value = static_cast<std::int64_t>(static_cast<std::uint64_t>(a) + static_cast<std::uint64_t>(b));
      else if (o == "-") left.value = static_cast<std::int64_t>(static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b));
      else if (o == "*") left.value = static_cast<std::int64_t>(static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(b));
      else if (o == "/") left.value = a / b;
      else left.value = a % b;
    }
  }

  ConstValue unary() {
    const Nesting nesting(*this, peek());
    if (peek().kind == Token::Kind::punct && (peek().text == "-" || peek().text == "+" || peek().text == "~")) {
      const std::string op = next().text;
      ConstValue v = unary();
      // Negation in unsigned arithmetic: -INT64_MIN wraps instead of being undefined.
      if (v.is_integer)
        v.value = op == "-" ? static_cast<std::int64_t>(0 - static_cast<std::uint64_t>(v.value))
                            : op == "~" ? ~v.value : v.value;
      return v;
    }
    const Token& t = peek();
    switch (t.kind) {
      case Token::Kind::integer: next(); return ConstValue{true, integer_literal(t)};
      case Token::Kind::floating:
      case Token::Kind::string:
      case Token::Kind::character: next(); return ConstValue{};
      case Token::Kind::punct:
        if (t.text == "(") {
          next();
          const ConstValue v = expression();
          expect(")", "to close the parenthesis");
          return v;
        }
        if (t.text == "::") break;
        fail_at(t, "expected a constant value");
      case Token::Kind::identifier:
        if (t.text == "TRUE" || t.text == "FALSE") {
          next();
          return ConstValue{true, t.text == "TRUE" ? 1 : 0};
        }
        break;
      case Token::Kind::end: fail_at(t, "expected a constant value");
    }
    bool absolute = false;
    const Token& name_token = peek();
    const std::string name = scoped_name(absolute, "in a constant expression");
    const auto [resolved, kind] = resolve(name_token, name, absolute);
    if (kind != SymbolKind::constant) fail_at(name_token, "'" + resolved + "' is not a constant");
    return constants_.at(resolved);
  }

  // Nesting of modules, sequences and constant sub-expressions: a recursive descent over a foreign schema must
  // stop with an error, not overflow the stack (200 levels is far beyond any real IDL).
  class Nesting {
   public:
    Nesting(OmgIdlParser& parser, const Token& at) : parser_(parser) {
      if (++parser_.nesting_ > kMaxNesting) fail_at(at, "nested more than " + std::to_string(kMaxNesting) + " levels deep");
    }
    ~Nesting() { --parser_.nesting_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;

   private:
    OmgIdlParser& parser_;
  };
  static constexpr int kMaxNesting = 200;
  int nesting_ = 0;

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<std::string> scope_;
  std::map<std::string, SymbolKind> symbols_;
  std::map<std::string, const TypeNode*> typedefs_;
  std::map<std::string, ConstValue> constants_;
  MessageSchema schema_;
};

MessageSchema MessageSchema::from_omgidl(std::string_view text) { return OmgIdlParser(text).run(); }

const StructDef* MessageSchema::find_struct(std::string_view qualified_name) const {
  auto it = structs_.find(normalized_name(qualified_name));
  // A ROS name ("pkg/msg/Name") also finds the struct rmw's DDS IDL names "pkg::msg::dds_::Name_".
  if (it == structs_.end() && qualified_name.find('/') != std::string_view::npos) {
    std::string dds = normalized_name(qualified_name);
    const std::size_t last = dds.rfind("::");
    if (last != std::string::npos) it = structs_.find(dds.substr(0, last) + "::dds_::" + dds.substr(last + 2) + "_");
  }
  return it == structs_.end() || !it->second->defined ? nullptr : it->second.get();
}

const StructDef& MessageSchema::root(std::string_view qualified_name) const {
  if (const StructDef* s = find_struct(qualified_name)) return *s;
  std::string defined;
  for (const StructDef* s : struct_order_) defined += (defined.empty() ? "" : ", ") + s->name;
  throw SchemaError("omgidl schema does not define struct '" + std::string(qualified_name) + "' (it defines: " +
                        (defined.empty() ? std::string("no structs") : defined) + ")",
                    0, 0, std::string(qualified_name));
}

const EnumDef* MessageSchema::find_enum(std::string_view qualified_name) const {
  const auto it = enums_.find(normalized_name(qualified_name));
  return it == enums_.end() ? nullptr : it->second.get();
}

std::vector<const StructDef*> MessageSchema::structs() const { return struct_order_; }

}  // namespace gpipm::bag
