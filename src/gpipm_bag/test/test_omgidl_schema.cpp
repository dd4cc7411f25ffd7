// The omgidl front end (libidl through gpipm_interfaces's IDL walk): every schema our interfaces install, the IDL
// constructs the brief lists, and malformed schemas rejected with line:column and the token there.
#include <gtest/gtest.h>

#include <string>

#include "gpipm_bag/message_schema.hpp"

#if GPIPM_BAG_HAVE_INTERFACES
#include "gpipm_interfaces/type_support.hpp"
#endif

using namespace gpipm::bag;

namespace {

SchemaError parse_error(const std::string& text) {
  try {
    MessageSchema::from_omgidl(text);
  } catch (const SchemaError& e) {
    return e;
  }
  ADD_FAILURE() << "schema parsed but should not have:\n" << text;
  return SchemaError("", 0, 0, "");
}

const MemberDef& member(const StructDef& s, const std::string& name) {
  for (const MemberDef& m : s.members)
    if (m.name == name) return m;
  throw std::runtime_error("no member " + name);
}

}  // namespace

TEST(MessageSchema, ParsesEveryInstalledType) {
#if GPIPM_BAG_HAVE_INTERFACES
  std::size_t parsed = 0;
  for (const gpipm_interfaces::TypeSupport* type : gpipm_interfaces::all_types()) {
    SCOPED_TRACE(type->type_name);
    const std::string text = type->omgidl_schema;
    const MessageSchema schema = MessageSchema::from_omgidl(text);
    const StructDef& root = schema.root(type->type_name);
    EXPECT_EQ(root.name, type->type_name);
    EXPECT_FALSE(root.members.empty());
    for (const MemberDef& m : root.members) ASSERT_NE(m.type, nullptr) << m.name;
    ++parsed;
  }
  EXPECT_GE(parsed, 40u);
#else
  GTEST_SKIP() << "built without gpipm_interfaces: the installed schemas are not available";
#endif
}

#if GPIPM_BAG_HAVE_INTERFACES
TEST(MessageSchema, InstalledCameraInfoHasItsFixedArraysAndNestedStructs) {
  const MessageSchema schema = MessageSchema::from_omgidl(gpipm_interfaces::find_type("sensor_msgs::msg::dds_::CameraInfo_")->omgidl_schema);
  const StructDef& info = schema.root("sensor_msgs::msg::dds_::CameraInfo_");
  ASSERT_EQ(info.members.size(), 11u);
  EXPECT_EQ(info.members[0].name, "header");
  EXPECT_EQ(info.members[0].type->spelling(), "std_msgs::msg::dds_::Header_");
  EXPECT_EQ(member(info, "d").type->spelling(), "sequence<double>");
  EXPECT_EQ(member(info, "p").type->spelling(), "double[12]");
  EXPECT_EQ(member(info, "distortion_model").type->kind, TypeNode::Kind::string);
  EXPECT_EQ(member(info, "roi").type->structure->members.back().name, "do_rectify");
  // The ROS spelling of the name finds the same struct, also when the IDL names it as rmw does (dds_, X_).
  EXPECT_EQ(schema.find_struct("sensor_msgs/msg/CameraInfo"), &info);
}
#endif

TEST(MessageSchema, ModelsTheIdlConstructsOfTheBrief) {
  const std::string text = R"idl(
    #include "other.idl"
    /* a block
       comment */
    module outer {
      const long N = 2 * (3 + 1);          // 8
      const string NAME = "x";
      typedef double Mat3[3][3];
      typedef sequence<long, 5> Five;
      enum Color { RED, @value(5) GREEN, BLUE };
      module inner {
        @appendable struct Item { @key unsigned long id; string<16> label; };  // XTypes: as its derived struct
        struct Plain { long x; };
      };
      @appendable
      struct Everything : ::outer::inner::Item {
        boolean b; octet o; char c; int8 i8; uint8 u8; short s; unsigned short us;
        long l; unsigned long ul; long long ll; unsigned long long ull; float f; double d;
        int16 i16; uint16 u16; int32 i32; uint32 u32; int64 i64; uint64 u64;
        Color color;
        Mat3 rotation;
        Mat3 two[2];
        long grid[N][2];
        Five five;
        sequence<sequence<inner::Item>> nested;
        ::outer::inner::Item absolute;
        sequence<Everything> recursive;
      };
    };
  )idl";
  const MessageSchema schema = MessageSchema::from_omgidl(text);
  const StructDef& e = schema.root("outer::Everything");
  EXPECT_EQ(e.extensibility, Extensibility::appendable);
  EXPECT_EQ(schema.root("::outer::inner::Item").extensibility, Extensibility::appendable);
  EXPECT_EQ(schema.root("outer::inner::Plain").extensibility, Extensibility::final_type);
  // Inherited members first.
  ASSERT_GE(e.members.size(), 2u);
  EXPECT_EQ(e.members[0].name, "id");
  EXPECT_TRUE(e.members[0].key);
  EXPECT_EQ(e.members[1].type->spelling(), "string<16>");
  EXPECT_EQ(member(e, "us").type->primitive, PrimitiveKind::uint16);
  EXPECT_EQ(member(e, "l").type->primitive, PrimitiveKind::int32);
  EXPECT_EQ(member(e, "ull").type->primitive, PrimitiveKind::uint64);
  EXPECT_EQ(member(e, "f").type->primitive, PrimitiveKind::float32);
  EXPECT_EQ(member(e, "c").type->primitive, PrimitiveKind::char8);
  EXPECT_EQ(member(e, "rotation").type->spelling(), "double[3][3]");
  EXPECT_EQ(member(e, "two").type->spelling(), "double[2][3][3]");
  EXPECT_EQ(member(e, "grid").type->spelling(), "int32[8][2]");
  EXPECT_EQ(member(e, "five").type->spelling(), "sequence<int32, 5>");
  EXPECT_EQ(member(e, "nested").type->spelling(), "sequence<sequence<outer::inner::Item>>");
  EXPECT_EQ(member(e, "absolute").type->structure, &schema.root("outer::inner::Item"));
  EXPECT_EQ(member(e, "recursive").type->element->structure, &e);
  const EnumDef* color = schema.find_enum("outer::Color");
  ASSERT_NE(color, nullptr);
  ASSERT_EQ(color->enumerators.size(), 3u);
  EXPECT_EQ(color->enumerators[1].second, 5);
  EXPECT_EQ(color->enumerators[2].second, 6);
  EXPECT_EQ(*color->name_of(6), "BLUE");
}

TEST(MessageSchema, SyntaxErrorNamesLineColumnAndToken) {
  const SchemaError e = parse_error("module m {\n  struct S {\n    double x\n    long y;\n  };\n};\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 5);
  EXPECT_EQ(e.token(), "long");
  EXPECT_NE(std::string(e.what()).find("line 4:5"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("'long'"), std::string::npos) << e.what();
}

// libidl 0.10 takes a relative scoped base name (`struct E : inner::Item`) for a second declaration of `inner`;
// the absolute name works (above). Until Debian's libidl is fixed that schema is an error naming the place.
TEST(MessageSchema, RelativeBaseNameIsLibidlsErrorWithItsPlace) {
  const SchemaError e =
      parse_error("module o { module inner { struct I { long a; }; };\n struct E : inner::I { long b; }; };");
  EXPECT_GT(e.line(), 0);
  EXPECT_GT(e.column(), 0);
}

// Annotations the model has no use for are skipped (libidl 0.10's text parser crashed on them without a file name,
// found by bench/fuzz cdr_decoder).
TEST(MessageSchema, UnknownAnnotationsAreSkipped) {
  const MessageSchema schema =
      MessageSchema::from_omgidl("module m { struct S { @unit(\"m\") double d; @foo long c; @foo(3) long e; }; };");
  EXPECT_EQ(schema.root("m::S").members.size(), 3u);
}

TEST(MessageSchema, UnknownTypeReferenceIsNamed) {
  const SchemaError e = parse_error("module m { struct S { Missing field; }; };");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 23);
  EXPECT_EQ(e.token(), "Missing");
  EXPECT_NE(std::string(e.what()).find("'Missing'"), std::string::npos) << e.what();
}

TEST(MessageSchema, RejectsWhatItCannotModel) {
  EXPECT_NE(std::string(parse_error("union U switch (long) { case 1: long a; };").what()).find("not supported"),
            std::string::npos);
  EXPECT_NE(std::string(parse_error("struct S { wstring w; };").what()).find("wstring"), std::string::npos);
  EXPECT_NE(std::string(parse_error("struct S { long a[0]; };").what()).find("positive"), std::string::npos);
  const SchemaError twice = parse_error("struct S { long a; long a; };");
  EXPECT_EQ(twice.column(), 25);
  EXPECT_NE(std::string(twice.what()).find("'a'"), std::string::npos) << twice.what();
  EXPECT_NE(std::string(parse_error("struct S; struct T { sequence<S> s; };").what()).find("S is incomplete"),
            std::string::npos);
  EXPECT_NE(std::string(parse_error("struct S { long a; }").what()).find("end of schema"), std::string::npos);
  EXPECT_NE(std::string(parse_error("struct S { long a; }; /* open").what()).find("comment"), std::string::npos);
  const SchemaError e = parse_error("const string X = \"a\"; struct S { long a[X]; };");
  EXPECT_NE(std::string(e.what()).find("integer"), std::string::npos) << e.what();
}

TEST(MessageSchema, UnknownRootListsTheDefinedStructs) {
  const MessageSchema schema = MessageSchema::from_omgidl("module m { struct A { long x; }; struct B { A a; }; };");
  try {
    schema.root("m::C");
    FAIL() << "no error";
  } catch (const SchemaError& e) {
    EXPECT_NE(std::string(e.what()).find("'m::C'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("m::A, m::B"), std::string::npos) << e.what();
  }
}

// A foreign schema nested absurdly deep (parentheses in a constant, sequences, modules) is an error naming a place,
// not a stack overflow (found by bench/fuzz cdr_decoder): libidl's parser stack stops the deepest, the walk's limit
// of 200 the ones that parse.
TEST(MessageSchema, DeepNestingIsAnErrorNotAStackOverflow) {
  const std::string deep(100000, '(');
  const std::vector<std::string> schemas = {
      "module m { const long N = " + deep + "1; struct S { long x; }; };",
      "module m { const long N = " + std::string(100000, '-') + "1; struct S { long x; }; };",
      [] {
        std::string t = "module m { struct S { ";
        for (int i = 0; i < 50000; ++i) t += "sequence<";
        return t + "long";
      }(),
      [] {
        std::string t;
        for (int i = 0; i < 50000; ++i) t += "module m { ";
        return t;
      }(),
  };
  for (const std::string& text : schemas) EXPECT_GT(parse_error(text).line(), 0);
  std::string sequences = "module m { struct S { ", modules;
  for (int i = 0; i < 300; ++i) sequences += "sequence<";
  sequences += "long";
  for (int i = 0; i < 300; ++i) sequences += "> ";
  for (int i = 0; i < 300; ++i) modules += "module m" + std::to_string(i) + " { ";
  modules += "struct S { long x; };";
  for (int i = 0; i < 300; ++i) modules += " };";
  for (const std::string& text : {sequences + "x; }; };", modules}) {
    const SchemaError e = parse_error(text);
    EXPECT_NE(std::string(e.what()).find("nested more than 200 levels deep"), std::string::npos) << e.what();
  }
  // Real nesting still parses.
  EXPECT_NO_THROW(MessageSchema::from_omgidl(
      "module a { module b { const long N = ((2 + 3) * -(-4)); struct S { sequence<sequence<long>, N> x; }; }; };"));
}
