#!/usr/bin/python3
"""Generate the C++ layer of gpipm_interfaces from our IDL subset.

For every IDL file (one struct per file, named like the file) this writes
  <out>/include/<module path>/<snake_case name>.hpp   C++ struct, MessageTraits, to_yaml
  <out>/src/<module path>/<snake_case name>.cpp       conversions to/from the idlc C type, YAML
and, for all files together,
  <out>/src/type_registry.cpp                         runtime registry with the embedded IDL text.

The IDL subset (anything else is rejected with "file:line:column: error: ..."):
  * #include "path.idl" plus one #ifndef/#define ... #endif include guard;
  * nested modules, one struct per file, named like the file;
  * members of primitive type (boolean, octet, int8..uint64, float, double), string,
    sequence<T> of those or of structs, fixed one-dimensional arrays T name[N] of primitives,
    and nested structs;
  * constants (integer, float, double, boolean, string) in a module named <Struct>_Constants,
    which become static constexpr members of the C++ struct.
Identifiers are case-sensitive, as with `idlc -f case-sensitive` (so ROS names such as
PointField's INT8 work); an IDL escaped identifier (leading underscore) loses the underscore.

Usage: generate_cpp.py --include-dir DIR --output-dir DIR [--print-outputs] FILE.idl...
FILE paths are relative to (or inside) the include dir, which is also where #include is resolved.
"""

import argparse
import math
import os
import re
import sys

# --------------------------------------------------------------------------------------------
# Errors


class IdlError(Exception):
    """A problem in an IDL file, reported as file:line:column like a compiler."""

    def __init__(self, path, line, column, message):
        super().__init__("%s:%d:%d: error: %s" % (path, line, column, message))


# --------------------------------------------------------------------------------------------
# Lexer

PRIMITIVES = {
    # IDL name: (C++ type, C type, YAML/const category)
    "boolean": ("bool", "bool", "bool"),
    "octet": ("uint8_t", "uint8_t", "uint"),
    "int8": ("int8_t", "int8_t", "int"),
    "uint8": ("uint8_t", "uint8_t", "uint"),
    "int16": ("int16_t", "int16_t", "int"),
    "uint16": ("uint16_t", "uint16_t", "uint"),
    "int32": ("int32_t", "int32_t", "int"),
    "uint32": ("uint32_t", "uint32_t", "uint"),
    "int64": ("int64_t", "int64_t", "int"),
    "uint64": ("uint64_t", "uint64_t", "uint"),
    "float": ("float", "float", "float"),
    "double": ("double", "double", "float"),
}

INTEGER_RANGES = {
    "octet": (0, 2**8 - 1), "int8": (-2**7, 2**7 - 1), "uint8": (0, 2**8 - 1),
    "int16": (-2**15, 2**15 - 1), "uint16": (0, 2**16 - 1),
    "int32": (-2**31, 2**31 - 1), "uint32": (0, 2**32 - 1),
    "int64": (-2**63, 2**63 - 1), "uint64": (0, 2**64 - 1),
}

# Keywords of IDL 4.2 that we recognise, to give a precise message when they are used.
UNSUPPORTED_KEYWORDS = {
    "enum": "IDL enums are not supported; use integer constants in a <Struct>_Constants module",
    "bitmask": "bitmasks are not supported; use integer constants",
    "bitset": "bitsets are not supported",
    "union": "unions are not supported",
    "typedef": "typedefs are not supported; spell the type out",
    "interface": "interfaces are not supported",
    "valuetype": "valuetypes are not supported",
    "exception": "exceptions are not supported",
    "native": "native types are not supported",
    "map": "maps are not supported; use parallel sequences",
    "wstring": "wide strings are not supported; use string",
    "wchar": "wide characters are not supported",
    "char": "char is not supported; use int8/uint8 or string",
    "long": "'long'/'long long' are not supported; use int32/int64",
    "short": "'short' is not supported; use int16",
    "unsigned": "'unsigned' types are not supported; use uint16/uint32/uint64",
    "fixed": "fixed-point types are not supported",
    "any": "'any' is not supported",
    "Object": "'Object' is not supported",
    "ValueBase": "'ValueBase' is not supported",
    "abstract": "abstract types are not supported",
    "local": "local interfaces are not supported",
    "custom": "custom value types are not supported",
    "import": "'import' is not supported; use #include",
    "typeid": "'typeid' is not supported",
    "typeprefix": "'typeprefix' is not supported",
    "component": "components are not supported",
    "home": "homes are not supported",
}
KEYWORDS = set(PRIMITIVES) | set(UNSUPPORTED_KEYWORDS) | {
    "module", "struct", "const", "string", "sequence", "TRUE", "FALSE", "attribute", "readonly",
    "in", "out", "inout", "oneway", "raises", "context", "case", "default", "switch", "void",
    "factory", "private", "public", "supports", "truncatable", "manages", "primarykey",
    "finder", "provides", "uses", "emits", "publishes", "consumes", "eventtype", "port",
    "porttype", "connector", "mirrorport", "getraises", "setraises", "multiple", "setraises",
}

CXX_KEYWORDS = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
    "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept",
    "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await",
    "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast",
    "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto",
    "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
    "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
    "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
    "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local",
    "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using",
    "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
    # C keywords that are not C++ ones (idlc's C output must compile too)
    "restrict",
    # names the generated code itself uses inside a struct or would clash with
    "CType", "NULL",
}

TOKEN_RE = re.compile(r"""
    (?P<ws>[ \t\r\f\v]+)
  | (?P<newline>\n)
  | (?P<line_comment>//[^\n]*)
  | (?P<block_comment>/\*)
  | (?P<float>(?:\d+\.\d*|\.\d+)(?:[eE][+-]?\d+)?[dD]?|\d+[eE][+-]?\d+[dD]?)
  | (?P<hex>0[xX][0-9a-fA-F]+)
  | (?P<int>\d+)
  | (?P<string>"(?:[^"\\\n]|\\.)*")
  | (?P<char_literal>'(?:[^'\\\n]|\\.)*')
  | (?P<ident>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<scope>::)
  | (?P<punct>[{}();<>\[\],=@:+\-*/%|&^~])
""", re.VERBOSE)


class Token:
    __slots__ = ("kind", "text", "line", "column")

    def __init__(self, kind, text, line, column):
        self.kind = kind      # ident, keyword, int, float, string, punct, eof
        self.text = text
        self.line = line
        self.column = column

    def describe(self):
        if self.kind == "eof":
            return "end of file"
        return "'%s'" % self.text


class Directive:
    __slots__ = ("name", "argument", "line", "column")

    def __init__(self, name, argument, line, column):
        self.name = name
        self.argument = argument
        self.line = line
        self.column = column


def tokenize(path, text):
    """Split `text` into tokens and preprocessor directives (each keeps its line and column)."""
    tokens = []
    directives = []
    pos = 0
    line = 1
    line_start = 0
    at_line_start = True
    while pos < len(text):
        column = pos - line_start + 1
        if at_line_start:
            match = re.compile(r"[ \t]*#").match(text, pos)
            if match:
                end = text.find("\n", pos)
                end = len(text) if end < 0 else end
                body = text[match.end():end]
                if body.rstrip().endswith("\\"):
                    raise IdlError(path, line, column, "line continuations in directives are not supported")
                body = re.sub(r"//.*$", "", body).strip()
                parts = body.split(None, 1)
                if not parts:
                    raise IdlError(path, line, column, "empty preprocessor directive")
                directives.append(Directive(parts[0], parts[1].strip() if len(parts) > 1 else "",
                                            line, column))
                pos = end
                continue
        match = TOKEN_RE.match(text, pos)
        if not match:
            raise IdlError(path, line, column, "unexpected character %r" % text[pos])
        kind = match.lastgroup
        value = match.group(kind)
        if kind == "newline":
            line += 1
            line_start = match.end()
            at_line_start = True
            pos = match.end()
            continue
        if kind == "block_comment":
            end = text.find("*/", match.end())
            if end < 0:
                raise IdlError(path, line, column, "unterminated /* comment")
            comment = text[pos:end + 2]
            newlines = comment.count("\n")
            if newlines:
                line += newlines
                line_start = pos + comment.rfind("\n") + 1
            pos = end + 2
            continue
        pos = match.end()
        if kind in ("ws", "line_comment"):
            continue
        at_line_start = False
        if kind == "ident":
            if value in KEYWORDS:
                kind = "keyword"
            elif value.startswith("_"):
                value = value[1:]          # IDL escaped identifier
                if not value or value.startswith("_"):
                    raise IdlError(path, line, column, "invalid identifier '_%s'" % value)
        elif kind == "hex":
            kind = "int"
        elif kind == "char_literal":
            raise IdlError(path, line, column, "character literals are not supported")
        elif kind == "scope":
            kind = "punct"
        tokens.append(Token(kind, value, line, column))
    tokens.append(Token("eof", "", line, pos - line_start + 1))
    return tokens, directives


# --------------------------------------------------------------------------------------------
# Model


class TypeRef:
    """A member's type: kind is 'primitive', 'string', 'struct' or 'sequence' (with element)."""

    def __init__(self, kind, name=None, element=None, line=0, column=0):
        self.kind = kind
        self.name = name            # primitive name, or the struct's scoped name (as written, then resolved)
        self.element = element      # TypeRef for sequences
        self.line = line
        self.column = column
        self.struct = None          # resolved StructDef for kind == 'struct'


class Member:
    def __init__(self, name, type_ref, array_size, line, column):
        self.name = name
        self.type = type_ref
        self.array_size = array_size    # None or int
        self.line = line
        self.column = column


class Constant:
    def __init__(self, name, idl_type, value, line, column):
        self.name = name
        self.idl_type = idl_type        # primitive name or 'string'
        self.value = value              # int, float, bool or str
        self.line = line
        self.column = column


class StructDef:
    def __init__(self, scope, name, idl_file, line, column):
        self.scope = scope              # list of module names
        self.name = name
        self.idl_file = idl_file
        self.line = line
        self.column = column
        self.members = []
        self.constants = []

    @property
    def scoped_name(self):
        return "::".join(self.scope + [self.name])

    @property
    def c_name(self):
        return "_".join(self.scope + [self.name])

    @property
    def header(self):
        return "/".join(self.scope + [snake_case(self.name) + ".hpp"])

    @property
    def source(self):
        return "/".join(self.scope + [snake_case(self.name) + ".cpp"])

    @property
    def c_header(self):
        return os.path.splitext(self.idl_file.rel_path)[0] + ".h"


class IdlFile:
    def __init__(self, path, rel_path, text):
        self.path = path                # as given / found, used in messages
        self.rel_path = rel_path        # relative to the include dir, '/'-separated
        self.text = text
        self.includes = []              # IdlFile objects
        self.structs = []
        self.constant_modules = []      # (scope, name, line, column, [Constant])


def snake_case(name):
    """ROS's rule: PointCloud2 -> point_cloud2, TFMessage -> tf_message, BoundingBox3D -> bounding_box3_d."""
    value = re.sub(r"(.)([A-Z][a-z]+)", r"\1_\2", name)
    value = re.sub(r"([a-z0-9])([A-Z])", r"\1_\2", value)
    return value.lower()


# --------------------------------------------------------------------------------------------
# Parser


class Parser:
    def __init__(self, idl_file, tokens):
        self.file = idl_file
        self.tokens = tokens
        self.index = 0

    # token helpers
    def peek(self, offset=0):
        return self.tokens[min(self.index + offset, len(self.tokens) - 1)]

    def advance(self):
        token = self.peek()
        self.index += 1
        return token

    def error(self, token, message):
        return IdlError(self.file.path, token.line, token.column, message)

    def at(self, text):
        token = self.peek()
        return token.kind in ("punct", "keyword") and token.text == text

    def expect(self, text, context):
        token = self.peek()
        if token.kind in ("punct", "keyword") and token.text == text:
            return self.advance()
        raise self.error(token, "expected '%s' %s, found %s" % (text, context, token.describe()))

    def expect_identifier(self, context):
        token = self.peek()
        if token.kind == "ident":
            return self.advance()
        if token.kind == "keyword":
            self.reject_keyword(token)
            raise self.error(token, "expected %s, found keyword '%s' (identifiers are case-sensitive; "
                                    "escape it as '_%s')" % (context, token.text, token.text))
        raise self.error(token, "expected %s, found %s" % (context, token.describe()))

    def reject_keyword(self, token):
        if token.kind == "keyword" and UNSUPPORTED_KEYWORDS.get(token.text):
            raise self.error(token, UNSUPPORTED_KEYWORDS[token.text])

    def reject_annotation(self):
        if self.at("@"):
            token = self.peek()
            name = self.peek(1)
            raise self.error(token, "annotations are not supported (found '@%s')" % name.text)

    # grammar
    def parse(self):
        self.definitions([])
        token = self.peek()
        if token.kind != "eof":
            raise self.error(token, "unexpected %s at top level" % token.describe())

    def definitions(self, scope, closing=None):
        count = 0
        while True:
            token = self.peek()
            if token.kind == "eof" or (closing and self.at(closing)):
                return count
            self.definition(scope)
            count += 1

    def definition(self, scope):
        self.reject_annotation()
        token = self.peek()
        if self.at("module"):
            self.module(scope)
        elif self.at("struct"):
            self.struct(scope)
        elif self.at("const"):
            raise self.error(token, "constants must be declared in a module named <Struct>_Constants "
                                    "(e.g. 'module %s_Constants { const uint8 X = 1; };')"
                             % os.path.splitext(os.path.basename(self.file.rel_path))[0])
        elif token.kind == "keyword":
            self.reject_keyword(token)
            raise self.error(token, "'%s' is not supported here; expected module, struct or const" % token.text)
        else:
            raise self.error(token, "expected module, struct or const, found %s" % token.describe())

    def module(self, scope):
        self.advance()
        name_token = self.expect_identifier("module name")
        name = name_token.text
        check_cxx_identifier(self, name_token, "module")
        self.expect("{", "after module name")
        inner = scope + [name]
        if name.endswith("_Constants"):
            constants = []
            while not self.at("}"):
                self.reject_annotation()
                if not self.at("const"):
                    raise self.error(self.peek(), "a _Constants module may only contain constants, found %s"
                                     % self.peek().describe())
                constants.append(self.constant())
            if not constants:
                raise self.error(name_token, "module '%s' is empty" % name)
            self.file.constant_modules.append((scope, name, name_token.line, name_token.column, constants))
        else:
            if self.definitions(inner, closing="}") == 0:
                raise self.error(name_token, "module '%s' is empty" % name)
        self.expect("}", "to close module '%s'" % name)
        self.expect(";", "after module '%s'" % name)

    def constant(self):
        self.advance()
        type_token = self.peek()
        if type_token.kind == "keyword" and (type_token.text in PRIMITIVES or type_token.text == "string"):
            self.advance()
            if type_token.text == "string" and self.at("<"):
                raise self.error(self.peek(), "bounded strings are not supported")
        else:
            self.reject_keyword(type_token)
            raise self.error(type_token, "constant type must be a primitive or string, found %s"
                             % type_token.describe())
        idl_type = type_token.text
        name_token = self.expect_identifier("constant name")
        check_cxx_identifier(self, name_token, "constant")
        self.expect("=", "after constant name")
        value = self.literal(idl_type)
        self.expect(";", "after constant '%s'" % name_token.text)
        return Constant(name_token.text, idl_type, value, name_token.line, name_token.column)

    def literal(self, idl_type):
        token = self.peek()
        negative = False
        if self.at("-") or self.at("+"):
            negative = self.advance().text == "-"
            token = self.peek()
        if idl_type == "string":
            if token.kind != "string":
                raise self.error(token, "expected a string literal, found %s" % token.describe())
            parts = []
            while self.peek().kind == "string":        # adjacent literals concatenate
                parts.append(decode_string_literal(self, self.advance()))
            if negative:
                raise self.error(token, "a string constant cannot be negative")
            return "".join(parts)
        if idl_type == "boolean":
            if token.kind == "keyword" and token.text in ("TRUE", "FALSE") and not negative:
                self.advance()
                return token.text == "TRUE"
            raise self.error(token, "expected TRUE or FALSE, found %s" % token.describe())
        if token.kind == "int":
            self.advance()
            value = int(token.text, 16) if token.text[:2].lower() == "0x" else int(token.text, 10)
            if token.text != "0" and token.text.startswith("0") and token.text[:2].lower() != "0x":
                raise self.error(token, "octal literals are not supported (found '%s')" % token.text)
            value = -value if negative else value
            if idl_type in INTEGER_RANGES:
                low, high = INTEGER_RANGES[idl_type]
                if not low <= value <= high:
                    raise self.error(token, "value %d is out of range for %s [%d, %d]" % (value, idl_type, low, high))
                self.reject_expression()
                return value
            self.reject_expression()
            return float(value)
        if token.kind == "float":
            self.advance()
            if idl_type not in ("float", "double"):
                raise self.error(token, "floating-point literal '%s' for an integer constant" % token.text)
            self.reject_expression()
            value = float(token.text.rstrip("dD"))
            if not math.isfinite(value) or (idl_type == "float" and abs(value) > 3.4028234663852886e38):
                raise self.error(token, "value %s is out of range for %s" % (token.text, idl_type))
            return -value if negative else value
        raise self.error(token, "expected a literal value for a %s constant, found %s" % (idl_type, token.describe()))

    def reject_expression(self):
        token = self.peek()
        if token.kind == "punct" and token.text in "+-*/%|&^~<>(":
            raise self.error(token, "constant expressions are not supported; write a single literal")

    def struct(self, scope):
        self.advance()
        name_token = self.expect_identifier("struct name")
        name = name_token.text
        if self.at(";"):
            raise self.error(self.peek(), "forward declarations are not supported")
        if self.at(":"):
            raise self.error(self.peek(), "struct inheritance is not supported")
        check_cxx_identifier(self, name_token, "struct")
        struct = StructDef(scope, name, self.file, name_token.line, name_token.column)
        self.expect("{", "after struct name")
        while not self.at("}"):
            if self.peek().kind == "eof":
                raise self.error(self.peek(), "unterminated struct '%s'" % name)
            struct.members.extend(self.members(struct))
        if not struct.members:
            raise self.error(name_token, "struct '%s' has no members" % name)
        self.expect("}", "to close struct '%s'" % name)
        self.expect(";", "after struct '%s'" % name)
        self.file.structs.append(struct)

    def members(self, struct):
        self.reject_annotation()
        type_ref = self.type_spec(allow_sequence=True)
        result = []
        while True:
            name_token = self.expect_identifier("member name")
            check_cxx_identifier(self, name_token, "member")
            array_size = None
            if self.at("["):
                self.advance()
                size_token = self.peek()
                if size_token.kind != "int":
                    raise self.error(size_token, "array size must be an integer literal, found %s"
                                     % size_token.describe())
                self.advance()
                array_size = int(size_token.text, 0) if size_token.text[:2].lower() == "0x" else int(size_token.text)
                if array_size <= 0:
                    raise self.error(size_token, "array size must be positive")
                self.expect("]", "after array size")
                if self.at("["):
                    raise self.error(self.peek(), "multi-dimensional arrays are not supported")
                if type_ref.kind != "primitive":
                    raise self.error(name_token, "fixed arrays are supported for primitive types only "
                                                 "(member '%s'); use a sequence" % name_token.text)
            result.append(Member(name_token.text, type_ref, array_size, name_token.line, name_token.column))
            if self.at(","):
                self.advance()
                continue
            self.expect(";", "after member '%s'" % name_token.text)
            return result

    def type_spec(self, allow_sequence):
        token = self.peek()
        if token.kind == "keyword":
            if token.text in PRIMITIVES:
                self.advance()
                return TypeRef("primitive", token.text, line=token.line, column=token.column)
            if token.text == "string":
                self.advance()
                if self.at("<"):
                    raise self.error(self.peek(), "bounded strings are not supported; use string")
                return TypeRef("string", line=token.line, column=token.column)
            if token.text == "sequence":
                if not allow_sequence:
                    raise self.error(token, "sequences of sequences are not supported")
                self.advance()
                self.expect("<", "after 'sequence'")
                element = self.type_spec(allow_sequence=False)
                if self.at(","):
                    raise self.error(self.peek(), "bounded sequences are not supported; use sequence<T>")
                self.expect(">", "to close 'sequence<'")
                return TypeRef("sequence", element=element, line=token.line, column=token.column)
            self.reject_keyword(token)
            raise self.error(token, "'%s' is not a supported member type" % token.text)
        if token.kind == "ident" or self.at("::"):
            parts = []
            absolute = False
            if self.at("::"):
                self.advance()
                absolute = True
            parts.append(self.expect_identifier("type name").text)
            while self.at("::"):
                self.advance()
                parts.append(self.expect_identifier("type name").text)
            ref = TypeRef("struct", ("::" if absolute else "") + "::".join(parts), line=token.line, column=token.column)
            return ref
        raise self.error(token, "expected a member type, found %s" % token.describe())


def decode_string_literal(parser, token):
    body = token.text[1:-1]
    out = []
    i = 0
    simple = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", "\"": "\"", "'": "'", "0": "\0",
              "a": "\a", "b": "\b", "f": "\f", "v": "\v", "?": "?"}
    while i < len(body):
        c = body[i]
        if c == "\\":
            i += 1
            e = body[i]
            if e == "x":
                digits = re.match(r"[0-9a-fA-F]{1,2}", body[i + 1:])
                if not digits:
                    raise parser.error(token, "bad \\x escape in string literal")
                out.append(chr(int(digits.group(0), 16)))
                i += 1 + len(digits.group(0))
                continue
            if e not in simple:
                raise parser.error(token, "unsupported escape '\\%s' in string literal" % e)
            out.append(simple[e])
        else:
            out.append(c)
        i += 1
    value = "".join(out)
    if any(c in "\"\\" or ord(c) < 0x20 or ord(c) == 0x7f for c in value):
        # idlc 0.10 copies the text unescaped into a C macro, which then does not compile.
        raise parser.error(token, "string constants cannot contain quotes, backslashes or control characters")
    return value


def check_cxx_identifier(parser, token, what):
    name = token.text
    if name in CXX_KEYWORDS:
        raise parser.error(token, "%s name '%s' is a C++ keyword or reserved by the generated code" % (what, name))
    if "__" in name or name.endswith("_"):
        raise parser.error(token, "%s name '%s' must not contain '__' or end with '_' (reserved in C++/C)"
                           % (what, name))


def check_directives(idl_file, directives):
    """Only #include and a single #ifndef/#define/#endif include guard are allowed."""
    path = idl_file.path
    includes = []
    guard = None
    for index, d in enumerate(directives):
        if d.name == "include":
            match = re.fullmatch(r'"([^"]+)"', d.argument)
            if not match:
                raise IdlError(path, d.line, d.column,
                               "expected #include \"path.idl\", found '#include %s'" % d.argument)
            includes.append((match.group(1), d))
        elif d.name == "ifndef":
            if index != 0 or guard is not None:
                raise IdlError(path, d.line, d.column, "#ifndef is only supported as the include guard, "
                                                       "as the first directive of the file")
            guard = d.argument
            if len(directives) < 2 or directives[1].name != "define" or directives[1].argument != guard:
                raise IdlError(path, d.line, d.column, "include guard '#ifndef %s' must be followed by "
                                                       "'#define %s'" % (guard, guard))
            if directives[-1].name != "endif":
                raise IdlError(path, d.line, d.column, "include guard '#ifndef %s' has no closing #endif "
                                                       "as the last directive" % guard)
        elif d.name == "define":
            if index != 1 or guard is None:
                raise IdlError(path, d.line, d.column, "#define is only supported as part of the include guard")
        elif d.name == "endif":
            if guard is None or index != len(directives) - 1:
                raise IdlError(path, d.line, d.column, "#endif without a matching include guard")
        else:
            raise IdlError(path, d.line, d.column, "preprocessor directive '#%s' is not supported "
                                                   "(only #include and an include guard)" % d.name)
    if guard is None:
        line = directives[0].line if directives else 1
        raise IdlError(path, line, 1, "missing include guard (#ifndef NAME / #define NAME ... #endif): "
                                      "idlc fails when a file is included twice")
    return includes


def check_guard_encloses_everything(idl_file, directives, tokens):
    if not tokens or tokens[0].kind == "eof":
        return
    first, last = tokens[0], tokens[-2] if len(tokens) > 1 else tokens[0]
    opening, closing = directives[1], directives[-1]
    if first.line < opening.line:
        raise IdlError(idl_file.path, first.line, first.column, "declarations before the include guard")
    if last.line > closing.line:
        raise IdlError(idl_file.path, last.line, last.column, "declarations after the include guard's #endif")


# --------------------------------------------------------------------------------------------
# Loading and semantic checks


class Workspace:
    def __init__(self, include_dir):
        self.include_dir = os.path.abspath(include_dir)
        self.files = {}           # rel_path -> IdlFile
        self.loading = []         # rel paths being loaded, for cycle detection
        self.structs = {}         # scoped name -> StructDef

    def rel_path_of(self, path):
        absolute = os.path.abspath(path)
        rel = os.path.relpath(absolute, self.include_dir)
        if rel.startswith(".."):
            raise IdlError(path, 1, 1, "file is not inside the include directory %s" % self.include_dir)
        return rel.replace(os.sep, "/")

    def load(self, path, rel_path, included_from=None):
        if rel_path in self.files:
            return self.files[rel_path]
        if rel_path in self.loading:
            cycle = " -> ".join(self.loading[self.loading.index(rel_path):] + [rel_path])
            src, directive = included_from
            raise IdlError(src.path, directive.line, directive.column, "include cycle: %s" % cycle)
        try:
            with open(path, encoding="utf-8") as handle:
                text = handle.read()
        except OSError as error:
            if included_from:
                src, directive = included_from
                raise IdlError(src.path, directive.line, directive.column,
                               "cannot read included file %s: %s" % (path, error.strerror))
            raise IdlError(path, 1, 1, "cannot read file: %s" % error.strerror)
        except UnicodeDecodeError as error:
            raise IdlError(path, 1, 1, "file is not UTF-8: %s" % error)
        idl_file = IdlFile(path, rel_path, text)
        self.loading.append(rel_path)
        tokens, directives = tokenize(path, text)
        includes = check_directives(idl_file, directives)
        check_guard_encloses_everything(idl_file, directives, tokens)
        for include, directive in includes:
            include_path = os.path.join(self.include_dir, include)
            if not os.path.isfile(include_path):
                raise IdlError(path, directive.line, directive.column,
                               "cannot find included file \"%s\" in %s" % (include, self.include_dir))
            idl_file.includes.append(self.load(include_path, include.replace(os.sep, "/"), (idl_file, directive)))
        Parser(idl_file, tokens).parse()
        self.loading.pop()
        self.check_file(idl_file)
        self.files[rel_path] = idl_file
        return idl_file

    def check_file(self, idl_file):
        stem = os.path.splitext(os.path.basename(idl_file.rel_path))[0]
        if not idl_file.rel_path.endswith(".idl"):
            raise IdlError(idl_file.path, 1, 1, "IDL files must end in .idl")
        if len(idl_file.structs) != 1:
            line = idl_file.structs[1].line if len(idl_file.structs) > 1 else 1
            column = idl_file.structs[1].column if len(idl_file.structs) > 1 else 1
            raise IdlError(idl_file.path, line, column,
                           "each file must define exactly one struct, named like the file ('%s'); found %d"
                           % (stem, len(idl_file.structs)))
        struct = idl_file.structs[0]
        if struct.name != stem:
            raise IdlError(idl_file.path, struct.line, struct.column,
                           "struct '%s' must be named like its file '%s'" % (struct.name, stem))
        if struct.scoped_name in self.structs:
            other = self.structs[struct.scoped_name]
            raise IdlError(idl_file.path, struct.line, struct.column, "struct '%s' is already defined in %s"
                           % (struct.scoped_name, other.idl_file.path))
        for scope, name, line, column, constants in idl_file.constant_modules:
            if scope != struct.scope or name != struct.name + "_Constants":
                raise IdlError(idl_file.path, line, column,
                               "constants module '%s' must be named '%s_Constants' and sit next to the struct"
                               % ("::".join(scope + [name]), struct.name))
            struct.constants.extend(constants)
        seen = {}
        for item in struct.members + struct.constants:
            if item.name in seen:
                raise IdlError(idl_file.path, item.line, item.column,
                               "'%s' is declared twice in '%s' (first at line %d)" % (item.name, struct.name, seen[item.name]))
            if item.name == struct.name:
                raise IdlError(idl_file.path, item.line, item.column,
                               "'%s' has the name of its struct, which C++ does not allow" % item.name)
            seen[item.name] = item.line
        reachable = self.reachable_structs(idl_file)
        for member in struct.members:
            ref = member.type.element if member.type.kind == "sequence" else member.type
            if ref.kind == "struct":
                ref.struct = self.resolve(idl_file, struct, ref, reachable)
        self.structs[struct.scoped_name] = struct

    def reachable_structs(self, idl_file):
        result = {}
        stack = list(idl_file.includes)
        while stack:
            f = stack.pop()
            for s in f.structs:
                result[s.scoped_name] = s
            stack.extend(f.includes)
        return result

    def resolve(self, idl_file, struct, ref, reachable):
        name = ref.name
        if name.startswith("::"):
            candidates = [name[2:]]
        else:
            candidates = ["::".join(struct.scope[:depth] + [name]) for depth in range(len(struct.scope), -1, -1)]
        for candidate in candidates:
            if candidate in reachable:
                return reachable[candidate]
        for candidate in candidates:
            if candidate == struct.scoped_name:
                raise IdlError(idl_file.path, ref.line, ref.column, "struct '%s' cannot contain itself" % name)
            if candidate in self.structs:
                other = self.structs[candidate]
                raise IdlError(idl_file.path, ref.line, ref.column,
                               "type '%s' is defined in %s, which this file does not #include"
                               % (name, other.idl_file.rel_path))
        guess = "/".join(struct.scope + [name.split("::")[-1]]) + ".idl"
        raise IdlError(idl_file.path, ref.line, ref.column,
                       "unknown type '%s' (missing #include \"%s\"?)" % (name, guess))


def dependency_order(struct):
    """Structs that `struct` uses, transitively, dependencies first, then `struct` itself."""
    order = []
    seen = set()

    def visit(s):
        if s.scoped_name in seen:
            return
        seen.add(s.scoped_name)
        for member in s.members:
            ref = member.type.element if member.type.kind == "sequence" else member.type
            if ref.kind == "struct":
                visit(ref.struct)
        order.append(s)

    visit(struct)
    return order


# --------------------------------------------------------------------------------------------
# C++ emitters

def cxx_type(type_ref, array_size=None):
    if type_ref.kind == "primitive":
        base = PRIMITIVES[type_ref.name][0]
    elif type_ref.kind == "string":
        base = "std::string"
    elif type_ref.kind == "struct":
        base = "::" + type_ref.struct.scoped_name
    else:
        base = "std::vector<%s>" % cxx_type(type_ref.element)
    if array_size is not None:
        return "std::array<%s, %d>" % (base, array_size)
    return base


def cxx_string_literal(value):
    out = []
    for ch in value:
        code = ord(ch)
        if ch == "\\":
            out.append("\\\\")
        elif ch == "\"":
            out.append("\\\"")
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        elif code < 0x20 or code == 0x7f:
            out.append("\\%03o" % code)
        elif code > 0x7f:
            out.append("".join("\\%03o" % b for b in ch.encode("utf-8")))
        else:
            out.append(ch)
    return "\"%s\"" % "".join(out)


def cxx_constant(constant):
    if constant.idl_type == "string":
        return "static constexpr const char* %s = %s;" % (constant.name, cxx_string_literal(constant.value))
    cxx = PRIMITIVES[constant.idl_type][0]
    value = constant.value
    if constant.idl_type == "boolean":
        text = "true" if value else "false"
    elif constant.idl_type in ("float", "double"):
        text = repr(float(value))
        if "e" not in text and "." not in text:
            text += ".0"
        if constant.idl_type == "float":
            text += "f"
    elif constant.idl_type == "int64":
        text = "INT64_MIN" if value == -2**63 else "INT64_C(%d)" % value
    elif constant.idl_type == "uint64":
        text = "UINT64_C(%d)" % value
    else:
        text = str(value)
    return "static constexpr %s %s = %s;" % (cxx, constant.name, text)


def header_guard(struct):
    return "GPIPM_GENERATED__" + "__".join(s.upper() for s in struct.scope + [snake_case(struct.name)]) + "_HPP_"


def namespace_open(scope):
    return "namespace %s {" % "::".join(scope)


def namespace_close(scope):
    return "}  // namespace %s" % "::".join(scope)


def member_default(member):
    if member.array_size is not None:
        return "{}"
    kind = member.type.kind
    if kind == "primitive":
        return "{false}" if member.type.name == "boolean" else "{0}"
    return ""


def emit_header(struct, source_rel):
    deps = sorted({(m.type.element if m.type.kind == "sequence" else m.type).struct.header
                   for m in struct.members
                   if (m.type.element if m.type.kind == "sequence" else m.type).kind == "struct"})
    lines = []
    w = lines.append
    w("// Generated by gpipm_interfaces/cmake/generate_cpp.py from %s. Do not edit." % source_rel)
    w("#ifndef %s" % header_guard(struct))
    w("#define %s" % header_guard(struct))
    w("")
    w("#include <array>")
    w("#include <cstdint>")
    w("#include <string>")
    w("#include <vector>")
    w("")
    w("#include \"%s\"" % struct.c_header)
    w("#include \"gpipm_interfaces/cdr_reader.hpp\"")
    w("#include \"gpipm_interfaces/message_traits.hpp\"")
    w("#include \"gpipm_interfaces/yaml_options.hpp\"")
    for dep in deps:
        w("#include \"%s\"" % dep)
    w("")
    w(namespace_open(struct.scope))
    w("")
    w("// C++ form of IDL struct %s (%s)." % (struct.scoped_name, struct.idl_file.rel_path))
    w("struct %s {" % struct.name)
    for constant in struct.constants:
        w("  %s" % cxx_constant(constant))
    if struct.constants:
        w("")
    for member in struct.members:
        w("  %s %s%s;" % (cxx_type(member.type, member.array_size), member.name, member_default(member)))
    w("};")
    w("")
    w("// Member-wise comparison (so a NaN member makes two messages unequal).")
    w("bool operator==(const %s& lhs, const %s& rhs);" % (struct.name, struct.name))
    w("inline bool operator!=(const %s& lhs, const %s& rhs) { return !(lhs == rhs); }"
      % (struct.name, struct.name))
    w("")
    w(namespace_close(struct.scope))
    w("")
    w("namespace gpipm_interfaces {")
    w("class YamlWriter;")
    w("// Writes the members of `msg` as a YAML block mapping at the writer's current position.")
    w("void write_yaml(YamlWriter& writer, const ::%s& msg);" % struct.scoped_name)
    w("// The message as YAML, like `ros2 topic echo` prints it.")
    w("std::string to_yaml(const ::%s& msg, const YamlOptions& options = {});" % struct.scoped_name)
    w("}  // namespace gpipm_interfaces")
    w("")
    w("template <>")
    w("struct gpipm::MessageTraits<::%s> {" % struct.scoped_name)
    w("  using CType = ::%s;" % struct.c_name)
    w("  static constexpr const char* type_name = \"%s\";" % struct.scoped_name)
    w("  static constexpr const char* idl_path = \"%s\";" % struct.idl_file.rel_path)
    w("  static const dds_topic_descriptor_t* descriptor();")
    w("  // Borrows from `msg` (sequence buffers, strings); builds the rest in `arena`. For dds_write only.")
    w("  static void to_c(const ::%s& msg, CType& out, CArena& arena);" % struct.scoped_name)
    w("  // Deep copy out of a DDS-owned sample.")
    w("  static void from_c(const CType& in, ::%s& out);" % struct.scoped_name)
    w("  // Straight from the serialized bytes (one copy); throws gpipm_interfaces::CdrError on a bad buffer.")
    w("  static void from_cdr(gpipm_interfaces::CdrReader& in, ::%s& out);" % struct.scoped_name)
    w("};")
    w("")
    w("#endif  // %s" % header_guard(struct))
    return "\n".join(lines) + "\n"


def emit_source(struct, source_rel):
    name = struct.scoped_name
    qualified = "::" + name
    traits = "gpipm::MessageTraits<%s>" % qualified
    lines = []
    w = lines.append
    w("// Generated by gpipm_interfaces/cmake/generate_cpp.py from %s. Do not edit." % source_rel)
    w("#include \"%s\"" % struct.header)
    w("")
    w("#include \"gpipm_interfaces/detail/c_conversion.hpp\"")
    w("#include \"gpipm_interfaces/yaml_writer.hpp\"")
    w("")
    w(namespace_open(struct.scope))
    w("")
    w("bool operator==(const %s& lhs, const %s& rhs) {" % (struct.name, struct.name))
    comparisons = ["lhs.%s == rhs.%s" % (m.name, m.name) for m in struct.members]
    w("  return " + " &&\n         ".join(comparisons) + ";")
    w("}")
    w("")
    w(namespace_close(struct.scope))
    w("")
    w("const dds_topic_descriptor_t* %s::descriptor() { return &%s_desc; }" % (traits, struct.c_name))
    w("")
    # to_c
    w("void %s::to_c(const %s& msg, CType& out, CArena& arena) {" % (traits, qualified))
    w("  namespace detail = gpipm_interfaces::detail;")
    uses_arena = False
    for m in struct.members:
        where = cxx_string_literal("%s.%s" % (name, m.name))
        t = m.type
        if m.array_size is not None:
            w("  detail::array_to_c(msg.%s, out.%s);" % (m.name, m.name))
        elif t.kind == "primitive":
            w("  out.%s = msg.%s;" % (m.name, m.name))
        elif t.kind == "string":
            w("  out.%s = detail::string_to_c(msg.%s, %s);" % (m.name, m.name, where))
        elif t.kind == "struct":
            w("  gpipm::MessageTraits<::%s>::to_c(msg.%s, out.%s, arena);" % (t.struct.scoped_name, m.name, m.name))
            uses_arena = True
        else:
            e = t.element
            if e.kind == "primitive" and e.name == "boolean":
                w("  detail::bool_sequence_to_c(msg.%s, out.%s, arena, %s);" % (m.name, m.name, where))
                uses_arena = True
            elif e.kind == "primitive":
                w("  detail::borrow_sequence(msg.%s, out.%s, %s);" % (m.name, m.name, where))
            elif e.kind == "string":
                w("  detail::string_sequence_to_c(msg.%s, out.%s, arena, %s);" % (m.name, m.name, where))
                uses_arena = True
            else:
                w("  detail::struct_sequence_to_c(msg.%s, out.%s, arena, %s);" % (m.name, m.name, where))
                uses_arena = True
    if not uses_arena:
        w("  (void)arena;")
    w("}")
    w("")
    # from_c
    w("void %s::from_c(const CType& in, %s& out) {" % (traits, qualified))
    w("  namespace detail = gpipm_interfaces::detail;")
    for m in struct.members:
        where = cxx_string_literal("%s.%s" % (name, m.name))
        t = m.type
        if m.array_size is not None:
            w("  detail::array_from_c(in.%s, out.%s);" % (m.name, m.name))
        elif t.kind == "primitive":
            w("  out.%s = in.%s;" % (m.name, m.name))
        elif t.kind == "string":
            w("  detail::string_from_c(in.%s, out.%s);" % (m.name, m.name))
        elif t.kind == "struct":
            w("  gpipm::MessageTraits<::%s>::from_c(in.%s, out.%s);" % (t.struct.scoped_name, m.name, m.name))
        else:
            e = t.element
            if e.kind == "primitive":
                w("  detail::sequence_from_c(in.%s, out.%s, %s);" % (m.name, m.name, where))
            elif e.kind == "string":
                w("  detail::string_sequence_from_c(in.%s, out.%s, %s);" % (m.name, m.name, where))
            else:
                w("  detail::struct_sequence_from_c(in.%s, out.%s, %s);" % (m.name, m.name, where))
    w("}")
    w("")
    # from_cdr: members in declaration order, as XCDR lays them out for @final structs.
    w("void %s::from_cdr(gpipm_interfaces::CdrReader& in, %s& out) {" % (traits, qualified))
    if not struct.members:
        w("  (void)in;")
        w("  (void)out;")
    for m in struct.members:
        where = cxx_string_literal("%s.%s" % (name, m.name))
        t = m.type
        if m.array_size is not None:
            w("  in.primitive_array(out.%s, %s);" % (m.name, where))
        elif t.kind == "primitive" and t.name == "boolean":
            w("  in.boolean(out.%s, %s);" % (m.name, where))
        elif t.kind == "primitive":
            w("  in.primitive(out.%s, %s);" % (m.name, where))
        elif t.kind == "string":
            w("  in.string(out.%s, %s);" % (m.name, where))
        elif t.kind == "struct":
            w("  gpipm::MessageTraits<::%s>::from_cdr(in, out.%s);" % (t.struct.scoped_name, m.name))
        else:
            e = t.element
            if e.kind == "primitive":
                w("  in.primitive_sequence(out.%s, %s);" % (m.name, where))
            elif e.kind == "string":
                w("  in.string_sequence(out.%s, %s);" % (m.name, where))
            else:
                w("  out.%s.resize(in.struct_sequence_length(%s));" % (m.name, where))
                w("  for (auto& element : out.%s) gpipm::MessageTraits<::%s>::from_cdr(in, element);"
                  % (m.name, e.struct.scoped_name))
    w("}")
    w("")
    # YAML
    w("void gpipm_interfaces::write_yaml(YamlWriter& writer, const %s& msg) {" % qualified)
    for m in struct.members:
        key = cxx_string_literal(m.name)
        t = m.type
        if m.array_size is not None or (t.kind == "sequence" and t.element.kind != "struct"):
            w("  writer.flow_sequence(%s, msg.%s);" % (key, m.name))
        elif t.kind in ("primitive", "string"):
            w("  writer.scalar(%s, msg.%s);" % (key, m.name))
        elif t.kind == "struct":
            w("  writer.begin_map(%s);" % key)
            w("  write_yaml(writer, msg.%s);" % m.name)
            w("  writer.end_map();")
        else:
            w("  {")
            w("    const std::size_t shown = writer.begin_sequence(%s, msg.%s.size());" % (key, m.name))
            w("    for (std::size_t i = 0; i < shown; ++i) {")
            w("      writer.begin_item();")
            w("      write_yaml(writer, msg.%s[i]);" % m.name)
            w("      writer.end_item();")
            w("    }")
            w("    writer.end_sequence(msg.%s.size(), shown);" % m.name)
            w("  }")
    w("}")
    w("")
    w("std::string gpipm_interfaces::to_yaml(const %s& msg, const YamlOptions& options) {" % qualified)
    w("  YamlWriter writer(options);")
    w("  write_yaml(writer, msg);")
    w("  return writer.take();")
    w("}")
    return "\n".join(lines) + "\n"


def raw_string_literal(text):
    delimiter = "idl"
    while (")" + delimiter + "\"") in text:
        delimiter += "_"
    return "R\"%s(%s)%s\"" % (delimiter, text, delimiter)


def schema_text_of_file(idl_file):
    """The file without preprocessor lines (MCAP omgidl schemas are self-contained)."""
    kept = [line for line in idl_file.text.split("\n") if not re.match(r"\s*#", line)]
    text = re.sub(r"\n{3,}", "\n\n", "\n".join(kept))
    return text.strip("\n") + "\n"


def emit_registry(structs):
    lines = []
    w = lines.append
    w("// Generated by gpipm_interfaces/cmake/generate_cpp.py. Do not edit.")
    w("#include \"gpipm_interfaces/type_support.hpp\"")
    w("")
    w("#include <algorithm>")
    w("#include <array>")
    w("#include <cstddef>")
    w("#include <stdexcept>")
    w("#include <string>")
    w("#include <string_view>")
    w("#include <vector>")
    w("")
    for s in structs:
        w("#include \"%s\"" % s.header)
    w("")
    w("namespace gpipm_interfaces {")
    w("namespace {")
    w("")
    w("template <class T>")
    w("std::string c_sample_to_yaml(const void* c_sample, const YamlOptions& options) {")
    w("  T msg;")
    w("  gpipm::MessageTraits<T>::from_c(*static_cast<const typename gpipm::MessageTraits<T>::CType*>(c_sample), msg);")
    w("  return to_yaml(msg, options);")
    w("}")
    w("")
    w("// The text of every IDL file, preprocessor lines removed; each kept once.")
    for index, s in enumerate(structs):
        w("constexpr const char* kIdlText%d =  // %s" % (index, s.idl_file.rel_path))
        w("    %s;" % raw_string_literal(schema_text_of_file(s.idl_file)))
    w("")
    w("struct TypeEntry {")
    w("  TypeSupport support;")
    w("  std::vector<const char*> schema_parts;  // dependencies first, the type itself last")
    w("};")
    w("")
    index_of = {s.scoped_name: i for i, s in enumerate(structs)}
    w("// Sorted by type name, for binary search.")
    w("const std::vector<TypeEntry>& entries() {")
    w("  static const std::vector<TypeEntry> table = {")
    for s in sorted(structs, key=lambda s: s.scoped_name):
        q = "::" + s.scoped_name
        parts = ", ".join("kIdlText%d" % index_of[d.scoped_name] for d in dependency_order(s))
        w("      {{gpipm::MessageTraits<%s>::type_name, gpipm::MessageTraits<%s>::descriptor(),"
          % (q, q))
        w("        gpipm::MessageTraits<%s>::idl_path, &c_sample_to_yaml<%s>}," % (q, q))
        w("       {%s}}," % parts)
    w("  };")
    w("  return table;")
    w("}")
    w("")
    w("const TypeEntry* find_entry(std::string_view type_name) {")
    w("  const auto& table = entries();")
    w("  const auto it = std::lower_bound(table.begin(), table.end(), type_name,")
    w("                                   [](const TypeEntry& entry, std::string_view name) {")
    w("                                     return std::string_view(entry.support.type_name) < name;")
    w("                                   });")
    w("  if (it == table.end() || std::string_view(it->support.type_name) != type_name) {")
    w("    return nullptr;")
    w("  }")
    w("  return &*it;")
    w("}")
    w("")
    w("}  // namespace")
    w("")
    w("const TypeSupport* find_type(std::string_view type_name) {")
    w("  const TypeEntry* entry = find_entry(type_name);")
    w("  return entry == nullptr ? nullptr : &entry->support;")
    w("}")
    w("")
    w("const std::vector<const TypeSupport*>& all_types() {")
    w("  static const std::vector<const TypeSupport*> types = [] {")
    w("    std::vector<const TypeSupport*> result;")
    w("    for (const auto& entry : entries()) {")
    w("      result.push_back(&entry.support);")
    w("    }")
    w("    return result;")
    w("  }();")
    w("  return types;")
    w("}")
    w("")
    w("std::string idl_schema_text(std::string_view type_name) {")
    w("  const TypeEntry* entry = find_entry(type_name);")
    w("  if (entry == nullptr) {")
    w("    throw std::invalid_argument(\"gpipm_interfaces::idl_schema_text: unknown type '\" + std::string(type_name) + \"'\");")
    w("  }")
    w("  std::string text;")
    w("  for (const char* part : entry->schema_parts) {")
    w("    if (!text.empty()) {")
    w("      text += '\\n';")
    w("    }")
    w("    text += part;")
    w("  }")
    w("  return text;")
    w("}")
    w("")
    w("}  // namespace gpipm_interfaces")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------------------------
# Driver


def write_file(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(text)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--include-dir", required=True, help="root of the IDL include tree")
    parser.add_argument("--output-dir", required=True, help="where include/ and src/ are written")
    parser.add_argument("--print-outputs", action="store_true",
                        help="check the IDL and print the files that would be generated, one per line")
    parser.add_argument("files", nargs="+", help="IDL files inside the include dir")
    args = parser.parse_args(argv)

    workspace = Workspace(args.include_dir)
    try:
        requested = []
        for path in args.files:
            if not os.path.isabs(path) and not os.path.exists(path):
                path = os.path.join(workspace.include_dir, path)
            rel = workspace.rel_path_of(path)
            requested.append(workspace.load(path, rel))
        structs = []
        for idl_file in requested:
            for struct in idl_file.structs:
                if struct not in structs:
                    structs.append(struct)
        # every struct reachable through includes must be generated too, or the headers would dangle
        listed = {s.scoped_name for s in structs}
        for idl_file in workspace.files.values():
            for struct in idl_file.structs:
                if struct.scoped_name not in listed:
                    raise IdlError(idl_file.path, struct.line, struct.column,
                                   "'%s' is included by a listed file but is not listed itself"
                                   % struct.scoped_name)
    except IdlError as error:
        print(error, file=sys.stderr)
        return 1

    outputs = []
    for struct in structs:
        outputs.append(("include/" + struct.header, emit_header(struct, struct.idl_file.rel_path)))
        outputs.append(("src/" + struct.source, emit_source(struct, struct.idl_file.rel_path)))
    outputs.append(("src/type_registry.cpp", emit_registry(structs)))

    if args.print_outputs:
        for rel, _ in outputs:
            print(os.path.join(args.output_dir, rel))
        return 0
    for rel, text in outputs:
        write_file(os.path.join(args.output_dir, rel), text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
