#include "gpipm/names.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using gpipm::InvalidNameError;
using gpipm::NameKind;
using gpipm::RemapRule;

// Runs `f`, expects InvalidNameError and returns it so the test can check reason and position.
template <typename F>
InvalidNameError expect_invalid(F&& f) {
  try {
    f();
  } catch (const InvalidNameError& e) {
    return e;
  }
  ADD_FAILURE() << "expected InvalidNameError";
  return InvalidNameError("none", "", "", 0);
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(NodeName, Valid) {
  EXPECT_NO_THROW(gpipm::validate_node_name("talker"));
  EXPECT_NO_THROW(gpipm::validate_node_name("_hidden2"));
  EXPECT_NO_THROW(gpipm::validate_node_name("Camera_1"));
}

TEST(NodeName, Invalid) {
  auto e = expect_invalid([] { gpipm::validate_node_name(""); });
  EXPECT_EQ(e.reason(), "must not be empty");

  e = expect_invalid([] { gpipm::validate_node_name("1node"); });
  EXPECT_EQ(e.position(), 0u);
  EXPECT_TRUE(contains(e.reason(), "digit"));

  e = expect_invalid([] { gpipm::validate_node_name("my-node"); });
  EXPECT_EQ(e.position(), 2u);
  EXPECT_EQ(e.kind(), "node name");
  EXPECT_STREQ(e.what(),
               "invalid node name \"my-node\": character '-' is not allowed (only A-Z, a-z, 0-9 and '_') "
               "(position 2)");

  e = expect_invalid([] { gpipm::validate_node_name("a/b"); });
  EXPECT_EQ(e.position(), 1u);
}

TEST(Namespace, Valid) {
  EXPECT_NO_THROW(gpipm::validate_namespace(""));
  EXPECT_NO_THROW(gpipm::validate_namespace("/"));
  EXPECT_NO_THROW(gpipm::validate_namespace("/robot1"));
  EXPECT_NO_THROW(gpipm::validate_namespace("/a/b_c/d2"));
}

TEST(Namespace, Invalid) {
  auto e = expect_invalid([] { gpipm::validate_namespace("robot"); });
  EXPECT_TRUE(contains(e.reason(), "absolute"));
  EXPECT_EQ(e.position(), 0u);

  e = expect_invalid([] { gpipm::validate_namespace("/a//b"); });
  EXPECT_TRUE(contains(e.reason(), "repeated '/'"));
  EXPECT_EQ(e.position(), 3u);

  e = expect_invalid([] { gpipm::validate_namespace("/a/"); });
  EXPECT_TRUE(contains(e.reason(), "end with '/'"));
  EXPECT_EQ(e.position(), 2u);

  e = expect_invalid([] { gpipm::validate_namespace("/a/2b"); });
  EXPECT_TRUE(contains(e.reason(), "digit"));
  EXPECT_EQ(e.position(), 3u);

  e = expect_invalid([] { gpipm::validate_namespace("/~a"); });
  EXPECT_EQ(e.position(), 1u);
  EXPECT_TRUE(contains(e.what(), "\"/~a\""));
}

TEST(Namespace, Normalize) {
  EXPECT_EQ(gpipm::normalize_namespace(""), "/");
  EXPECT_EQ(gpipm::normalize_namespace("/"), "/");
  EXPECT_EQ(gpipm::normalize_namespace("robot/arm"), "/robot/arm");
  EXPECT_EQ(gpipm::normalize_namespace("/robot"), "/robot");
  auto e = expect_invalid([] { gpipm::normalize_namespace("robot//arm"); });
  // Position refers to the string the caller passed.
  EXPECT_EQ(e.name(), "robot//arm");
  EXPECT_EQ(e.position(), 6u);
}

TEST(TopicName, Valid) {
  for (const char* name : {"chatter", "/chatter", "a/b/c", "/a/b_2/c", "~", "~/private", "{node}/out",
                           "/{ns}/x", "~/{node}_state", "_x", "cloud"}) {
    EXPECT_NO_THROW(gpipm::validate_topic_name(name)) << name;
  }
}

TEST(TopicName, Empty) {
  auto e = expect_invalid([] { gpipm::validate_topic_name(""); });
  EXPECT_EQ(e.reason(), "must not be empty");
  EXPECT_EQ(e.kind(), "topic name");
}

TEST(TopicName, DoubleSlash) {
  auto e = expect_invalid([] { gpipm::validate_topic_name("/foo//bar"); });
  EXPECT_EQ(e.reason(), "must not contain repeated '/'");
  EXPECT_EQ(e.position(), 5u);
  EXPECT_STREQ(e.what(), "invalid topic name \"/foo//bar\": must not contain repeated '/' (position 5)");
}

TEST(TopicName, TrailingSlash) {
  auto e = expect_invalid([] { gpipm::validate_topic_name("foo/"); });
  EXPECT_EQ(e.reason(), "must not end with '/'");
  EXPECT_EQ(e.position(), 3u);
  EXPECT_THROW(gpipm::validate_topic_name("/"), InvalidNameError);
  EXPECT_THROW(gpipm::validate_topic_name("~/"), InvalidNameError);
}

TEST(TopicName, LeadingDigitInToken) {
  auto e = expect_invalid([] { gpipm::validate_topic_name("9lives"); });
  EXPECT_EQ(e.position(), 0u);
  e = expect_invalid([] { gpipm::validate_topic_name("/camera/2d/image"); });
  EXPECT_EQ(e.position(), 8u);
  EXPECT_EQ(e.reason(), "a token must not start with a digit");
  // Digits later in a token are fine.
  EXPECT_NO_THROW(gpipm::validate_topic_name("/camera2/d2"));
}

TEST(TopicName, BadCharacters) {
  auto e = expect_invalid([] { gpipm::validate_topic_name("/foo bar"); });
  EXPECT_EQ(e.position(), 4u);
  EXPECT_TRUE(contains(e.what(), "byte 0x20")) << e.what();
  e = expect_invalid([] { gpipm::validate_topic_name("foo-bar"); });
  EXPECT_EQ(e.position(), 3u);
  EXPECT_TRUE(contains(e.reason(), "'-'"));
  e = expect_invalid([] { gpipm::validate_topic_name("a.b"); });
  EXPECT_EQ(e.position(), 1u);
}

TEST(TopicName, TildeOnlyAtTheStartAndFollowedBySlash) {
  auto e = expect_invalid([] { gpipm::validate_topic_name("/foo/~/bar"); });
  EXPECT_EQ(e.position(), 5u);
  EXPECT_TRUE(contains(e.reason(), "first character"));
  e = expect_invalid([] { gpipm::validate_topic_name("~foo"); });
  EXPECT_EQ(e.position(), 1u);
  EXPECT_TRUE(contains(e.reason(), "followed by '/'"));
}

TEST(TopicName, Substitutions) {
  auto e = expect_invalid([] { gpipm::validate_topic_name("{node/x"); });
  EXPECT_EQ(e.position(), 5u);  // '/' inside an open substitution
  e = expect_invalid([] { gpipm::validate_topic_name("a/{node"); });
  EXPECT_TRUE(contains(e.reason(), "without a matching '}'"));
  EXPECT_EQ(e.position(), 2u);
  e = expect_invalid([] { gpipm::validate_topic_name("a}"); });
  EXPECT_EQ(e.position(), 1u);
  e = expect_invalid([] { gpipm::validate_topic_name("a/{}"); });
  EXPECT_TRUE(contains(e.reason(), "empty substitution"));
}

TEST(Expand, RelativeAbsoluteAndPrivate) {
  EXPECT_EQ(gpipm::expand_topic_name("chatter", "talker", "/"), "/chatter");
  EXPECT_EQ(gpipm::expand_topic_name("chatter", "talker", ""), "/chatter");
  EXPECT_EQ(gpipm::expand_topic_name("chatter", "talker", "/robot1"), "/robot1/chatter");
  EXPECT_EQ(gpipm::expand_topic_name("a/b", "talker", "/robot1/arm"), "/robot1/arm/a/b");
  EXPECT_EQ(gpipm::expand_topic_name("/abs/topic", "talker", "/robot1"), "/abs/topic");
  EXPECT_EQ(gpipm::expand_topic_name("~", "talker", "/robot1"), "/robot1/talker");
  EXPECT_EQ(gpipm::expand_topic_name("~/state", "talker", "/robot1"), "/robot1/talker/state");
  EXPECT_EQ(gpipm::expand_topic_name("~/state", "talker", "/"), "/talker/state");
}

TEST(Expand, Substitutions) {
  EXPECT_EQ(gpipm::expand_topic_name("{node}/out", "cam", "/r"), "/r/cam/out");
  EXPECT_EQ(gpipm::expand_topic_name("/x/{node}_info", "cam", "/r"), "/x/cam_info");
  EXPECT_EQ(gpipm::expand_topic_name("{ns}/out", "cam", "/r"), "/r/out");
  EXPECT_EQ(gpipm::expand_topic_name("{namespace}/out", "cam", "/r/s"), "/r/s/out");

  auto e = expect_invalid([] { gpipm::expand_topic_name("a/{robot}", "cam", "/r"); });
  EXPECT_TRUE(contains(e.reason(), "unknown substitution '{robot}'"));
  EXPECT_EQ(e.position(), 2u);

  // In the root namespace "{ns}/out" becomes "//out"; that is reported, not silently fixed.
  e = expect_invalid([] { gpipm::expand_topic_name("{ns}/out", "cam", "/"); });
  EXPECT_EQ(e.kind(), "expanded topic name");
  EXPECT_EQ(e.name(), "//out");
  EXPECT_TRUE(contains(e.what(), "{ns}/out"));
}

TEST(Expand, ValidatesItsInputs) {
  EXPECT_THROW(gpipm::expand_topic_name("a//b", "n", "/"), InvalidNameError);
  auto e = expect_invalid([] { gpipm::expand_topic_name("a", "bad-node", "/"); });
  EXPECT_EQ(e.kind(), "node name");
  e = expect_invalid([] { gpipm::expand_topic_name("a", "n", "relative"); });
  EXPECT_EQ(e.kind(), "namespace");
}

TEST(FullyQualifiedNodeName, RootAndNested) {
  EXPECT_EQ(gpipm::fully_qualified_node_name("/", "talker"), "/talker");
  EXPECT_EQ(gpipm::fully_qualified_node_name("", "talker"), "/talker");
  EXPECT_EQ(gpipm::fully_qualified_node_name("/a/b", "talker"), "/a/b/talker");
  EXPECT_THROW(gpipm::fully_qualified_node_name("/a/", "talker"), InvalidNameError);
}

TEST(RemapRule, Parse) {
  RemapRule r = gpipm::parse_remap_rule("cloud:=/sensor/points");
  EXPECT_EQ(r.node, "");
  EXPECT_EQ(r.from, "cloud");
  EXPECT_EQ(r.to, "/sensor/points");

  r = gpipm::parse_remap_rule("segmenter:cloud:=~/in");
  EXPECT_EQ(r.node, "segmenter");
  EXPECT_EQ(r.from, "cloud");
  EXPECT_EQ(r.to, "~/in");

  r = gpipm::parse_remap_rule("__node:=renamed");
  EXPECT_EQ(r.from, "__node");
  EXPECT_EQ(r.to, "renamed");
  r = gpipm::parse_remap_rule("__name:=renamed");
  EXPECT_EQ(r.from, "__node");

  r = gpipm::parse_remap_rule("cam:__ns:=robot2");
  EXPECT_EQ(r.node, "cam");
  EXPECT_EQ(r.from, "__ns");
  EXPECT_EQ(r.to, "/robot2");
}

TEST(RemapRule, ParseErrorsPointIntoTheRule) {
  auto e = expect_invalid([] { gpipm::parse_remap_rule("cloud=/points"); });
  EXPECT_EQ(e.kind(), "remap rule");
  EXPECT_TRUE(contains(e.reason(), "missing ':='"));

  e = expect_invalid([] { gpipm::parse_remap_rule("a:=b:=c"); });
  EXPECT_EQ(e.position(), 4u);

  e = expect_invalid([] { gpipm::parse_remap_rule("a:b:c:=d"); });
  EXPECT_EQ(e.position(), 3u);

  e = expect_invalid([] { gpipm::parse_remap_rule(":=x"); });
  EXPECT_TRUE(contains(e.reason(), "nothing to remap"));
  e = expect_invalid([] { gpipm::parse_remap_rule("x:="); });
  EXPECT_TRUE(contains(e.reason(), "nothing to remap to"));

  e = expect_invalid([] { gpipm::parse_remap_rule("node:/a//b:=c"); });
  EXPECT_EQ(e.position(), 8u);  // the second '/' of "//" in the whole rule text
  EXPECT_TRUE(contains(e.reason(), "'from' topic name \"/a//b\""));
  EXPECT_TRUE(contains(e.what(), "\"node:/a//b:=c\""));

  e = expect_invalid([] { gpipm::parse_remap_rule("a:=b/"); });
  EXPECT_EQ(e.position(), 4u);
  EXPECT_TRUE(contains(e.reason(), "'to'"));

  e = expect_invalid([] { gpipm::parse_remap_rule("bad-node:a:=b"); });
  EXPECT_EQ(e.position(), 3u);

  e = expect_invalid([] { gpipm::parse_remap_rule("__node:=9x"); });
  EXPECT_EQ(e.position(), 8u);

  e = expect_invalid([] { gpipm::parse_remap_rule("__foo:=x"); });
  EXPECT_TRUE(contains(e.reason(), "unknown special name"));
}

TEST(Resolve, NoRulesIsExpansion) {
  EXPECT_EQ(gpipm::resolve_topic_name("cloud", "seg", "/perception", {}), "/perception/cloud");
}

TEST(Resolve, FromAndToAreExpandedAgainstTheNode) {
  const std::vector<RemapRule> rules{gpipm::parse_remap_rule("cloud:=/sensor/points")};
  EXPECT_EQ(gpipm::resolve_topic_name("cloud", "seg", "/perception", rules), "/sensor/points");
  // The rule's relative "cloud" means /perception/cloud for this node, so an absolute name matches too.
  EXPECT_EQ(gpipm::resolve_topic_name("/perception/cloud", "seg", "/perception", rules), "/sensor/points");
  // ...but not in another namespace where "cloud" is /other/cloud.
  EXPECT_EQ(gpipm::resolve_topic_name("/perception/cloud", "seg", "/other", rules), "/perception/cloud");

  const std::vector<RemapRule> relative_to{gpipm::parse_remap_rule("in:=~/filtered")};
  EXPECT_EQ(gpipm::resolve_topic_name("in", "seg", "/p", relative_to), "/p/seg/filtered");
}

TEST(Resolve, FirstMatchingRuleWins) {
  const std::vector<RemapRule> rules{gpipm::parse_remap_rule("cloud:=/first"),
                                     gpipm::parse_remap_rule("cloud:=/second"),
                                     gpipm::parse_remap_rule("other:=/third")};
  EXPECT_EQ(gpipm::resolve_topic_name("cloud", "seg", "/", rules), "/first");
  EXPECT_EQ(gpipm::resolve_topic_name("other", "seg", "/", rules), "/third");
  EXPECT_EQ(gpipm::resolve_topic_name("unrelated", "seg", "/", rules), "/unrelated");
  // Rules are applied once, not chained: /first is not remapped again.
  const std::vector<RemapRule> chain{gpipm::parse_remap_rule("a:=b"), gpipm::parse_remap_rule("b:=c")};
  EXPECT_EQ(gpipm::resolve_topic_name("a", "n", "/", chain), "/b");
}

TEST(Resolve, NodeSpecificRules) {
  const std::vector<RemapRule> rules{gpipm::parse_remap_rule("seg:cloud:=/seg_cloud"),
                                     gpipm::parse_remap_rule("cloud:=/any_cloud")};
  EXPECT_EQ(gpipm::resolve_topic_name("cloud", "seg", "/", rules), "/seg_cloud");
  EXPECT_EQ(gpipm::resolve_topic_name("cloud", "viewer", "/", rules), "/any_cloud");

  // A node-specific rule after a general one does not override it: order decides.
  const std::vector<RemapRule> general_first{gpipm::parse_remap_rule("cloud:=/any_cloud"),
                                             gpipm::parse_remap_rule("seg:cloud:=/seg_cloud")};
  EXPECT_EQ(gpipm::resolve_topic_name("cloud", "seg", "/", general_first), "/any_cloud");
}

TEST(Resolve, SpecialRulesDoNotTouchTopics) {
  const std::vector<RemapRule> rules{gpipm::parse_remap_rule("__node:=renamed"),
                                     gpipm::parse_remap_rule("seg:__ns:=/robot"),
                                     gpipm::parse_remap_rule("other:__node:=nope")};
  EXPECT_EQ(gpipm::resolve_topic_name("__node", "seg", "/", rules), "/__node");
  EXPECT_EQ(gpipm::resolve_node_name("seg", rules), "renamed");
  EXPECT_EQ(gpipm::resolve_node_name("other", {rules[2]}), "nope");
  EXPECT_EQ(gpipm::resolve_node_name("seg", {}), "seg");
  EXPECT_EQ(gpipm::resolve_namespace("", "seg", rules), "/robot");
  EXPECT_EQ(gpipm::resolve_namespace("", "viewer", rules), "/");
  EXPECT_EQ(gpipm::resolve_namespace("ns1", "viewer", rules), "/ns1");
}

TEST(DdsMapping, ToDds) {
  EXPECT_EQ(gpipm::to_dds_topic_name("/a/b", NameKind::Topic), "rt/a/b");
  EXPECT_EQ(gpipm::to_dds_topic_name("/a/b", NameKind::Request), "rq/a/bRequest");
  EXPECT_EQ(gpipm::to_dds_topic_name("/a/b", NameKind::Reply), "rr/a/bReply");
  EXPECT_THROW(gpipm::to_dds_topic_name("a/b", NameKind::Topic), InvalidNameError);
  EXPECT_THROW(gpipm::to_dds_topic_name("/a/", NameKind::Topic), InvalidNameError);
  EXPECT_THROW(gpipm::to_dds_topic_name("~/a", NameKind::Topic), InvalidNameError);
  EXPECT_THROW(gpipm::to_dds_topic_name("/", NameKind::Topic), InvalidNameError);
}

TEST(DdsMapping, RoundTrip) {
  for (const char* fqn : {"/a", "/a/b", "/robot1/cam/points", "/_x/y_2"}) {
    for (NameKind kind : {NameKind::Topic, NameKind::Request, NameKind::Reply}) {
      const auto back = gpipm::from_dds_topic_name(gpipm::to_dds_topic_name(fqn, kind));
      ASSERT_TRUE(back.has_value()) << fqn;
      EXPECT_EQ(back->first, fqn);
      EXPECT_EQ(back->second, kind);
    }
  }
}

TEST(DdsMapping, ForeignNames) {
  for (const char* name : {"DCPSParticipant", "DCPSPublication", "rt", "rt/", "rtx/a", "rq/a", "rr/aRequest",
                           "rq/Request", "rt/a//b", "rt/a/", "ros_discovery_info", "rt/a b"}) {
    EXPECT_FALSE(gpipm::from_dds_topic_name(name).has_value()) << name;
  }
  // A plain topic whose name happens to end in "Request" stays a topic.
  const auto t = gpipm::from_dds_topic_name("rt/xRequest");
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->first, "/xRequest");
  EXPECT_EQ(t->second, NameKind::Topic);
}

}  // namespace
