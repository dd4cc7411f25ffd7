#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "gpipm/parameter_file.hpp"
#include "gpipm/parameter_store.hpp"

namespace gpipm {
namespace {

const std::string kData = std::string(GPIPM_TEST_DATA_DIR) + "/params";

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "<no exception>";
}

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

TEST(ParameterStore, DeclareReturnsDefaultWithoutOverride) {
  ParameterStore store("/sensor", {});
  EXPECT_EQ(store.declare("rate", 10.0, "frames per second"), ParameterValue(10.0));
  EXPECT_TRUE(store.has("rate"));
  EXPECT_FALSE(store.has("other"));
  EXPECT_EQ(store.get("rate"), ParameterValue(10.0));
}

TEST(ParameterStore, DeclareReturnsOverride) {
  ParameterStore store("/sensor", {{"rate", ParameterValue(15.0), "f.yaml:3"}});
  EXPECT_EQ(store.declare("rate", 10.0, ""), ParameterValue(15.0));
  EXPECT_EQ(store.get("rate"), ParameterValue(15.0));
  EXPECT_EQ(store.list("rate").at(0).source, "f.yaml:3");
  EXPECT_TRUE(store.unused_overrides().empty());
}

TEST(ParameterStore, IntegerOverrideForDoubleBecomesDouble) {
  ParameterStore store("/sensor", {{"rate", ParameterValue(15), "f.yaml:3"},
                                   {"range", ParameterValue(std::vector<int>{1, 2}), "f.yaml:4"},
                                   {"ids", ParameterValue(std::vector<std::string>{}), "f.yaml:5"}});
  const ParameterValue rate = store.declare("rate", 10.0, "");
  EXPECT_EQ(rate.type(), ParameterType::Double);
  EXPECT_EQ(rate, ParameterValue(15.0));
  EXPECT_EQ(store.declare("range", std::vector<double>{0.0}, "").type(),
            ParameterType::DoubleArray);
  // An empty array takes the declared element type.
  EXPECT_EQ(store.declare("ids", std::vector<std::int64_t>{7}, "").type(),
            ParameterType::IntegerArray);
}

TEST(ParameterStore, LaterOverrideWins) {
  ParameterStore store("/sensor", {{"rate", ParameterValue(1.0), "a.yaml:1"},
                                   {"rate", ParameterValue(2.0), "command line"}});
  EXPECT_EQ(store.declare("rate", 0.0, ""), ParameterValue(2.0));
}

TEST(ParameterStore, IllTypedOverrideNamesNodeSourceAndTypes) {
  ParameterStore store("/a/b", {{"x", ParameterValue("fast"), "file.yaml:7"}});
  const std::string message = message_of([&] { store.declare("x", 1.0, ""); });
  EXPECT_TRUE(contains(message,
                       "parameter 'x' of node /a/b from file.yaml:7 is a string, declared as double"))
      << message;
  EXPECT_THROW(
      {
        ParameterStore s("/a/b", {{"x", ParameterValue(1.5), "file.yaml:7"}});
        s.declare("x", 1, "");
      },
      ParameterTypeError);
}

TEST(ParameterStore, DeclaringTwiceThrows) {
  ParameterStore store("/sensor", {});
  store.declare("rate", 1.0, "");
  const std::string message = message_of([&] { store.declare("rate", 1.0, ""); });
  EXPECT_TRUE(contains(message, "'rate'")) << message;
  EXPECT_TRUE(contains(message, "already declared")) << message;
}

TEST(ParameterStore, GetUndeclaredNamesNodeAndCloseNames) {
  ParameterStore store("/sensor", {});
  store.declare("rate", 1.0, "");
  store.declare("scene", "kitchen", "");
  const std::string message = message_of([&] { store.get("rat"); });
  EXPECT_TRUE(contains(message, "/sensor")) << message;
  EXPECT_TRUE(contains(message, "'rat'")) << message;
  EXPECT_TRUE(contains(message, "did you mean 'rate'?")) << message;
  EXPECT_TRUE(contains(message, "declared: rate, scene")) << message;
}

TEST(ParameterStore, SetIsTypeCheckedAndRespectsReadOnly) {
  ParameterStore store("/sensor", {});
  store.declare("rate", 1.0, "");
  store.declare("frame", "world", "", /*read_only=*/true);
  store.set("rate", 3);
  EXPECT_EQ(store.get("rate"), ParameterValue(3.0));
  EXPECT_EQ(store.list("rate").at(0).source, "set");
  EXPECT_THROW(store.set("rate", "fast"), ParameterTypeError);
  EXPECT_EQ(store.get("rate"), ParameterValue(3.0));
  const std::string message = message_of([&] { store.set("frame", "map"); });
  EXPECT_TRUE(contains(message, "read-only")) << message;
  EXPECT_EQ(store.get("frame"), ParameterValue("world"));
  EXPECT_THROW(store.set("nope", 1), ParameterError);
}

TEST(ParameterStore, UnsetDefaultAcceptsAnyType) {
  ParameterStore store("/sensor", {{"anything", ParameterValue("x"), "cli"}});
  EXPECT_EQ(store.declare("anything", ParameterValue(), ""), ParameterValue("x"));
  store.set("anything", 5);
  EXPECT_EQ(store.get("anything"), ParameterValue(5));
}

TEST(ParameterStore, ValidatorCanRefuse) {
  ParameterStore store("/sensor", {});
  store.declare("rate", 1.0, "");
  store.set_validator([&store](const std::string& name, const ParameterValue& value) -> std::string {
    // The store's lock is not held: reading it from here must not deadlock.
    (void)store.get(name);
    return value.get<double>() > 0 ? "" : "must be positive";
  });
  store.set("rate", 2.0);
  const std::string message = message_of([&] { store.set("rate", -1.0); });
  EXPECT_TRUE(contains(message, "must be positive")) << message;
  EXPECT_EQ(store.get("rate"), ParameterValue(2.0));
}

TEST(ParameterStore, ListByPrefix) {
  ParameterStore store("/sensor", {});
  store.declare("filter", true, "enable");
  store.declare("filter.leaf", 0.01, "leaf size", true);
  store.declare("filtering", 1, "");
  store.declare("rate", 1.0, "");
  const auto all = store.list();
  ASSERT_EQ(all.size(), 4u);
  const auto filter = store.list("filter");
  ASSERT_EQ(filter.size(), 2u);
  EXPECT_EQ(filter[0].name, "filter");
  EXPECT_EQ(filter[1].name, "filter.leaf");
  EXPECT_EQ(filter[1].type, ParameterType::Double);
  EXPECT_EQ(filter[1].description, "leaf size");
  EXPECT_TRUE(filter[1].read_only);
}

TEST(ParameterStore, UnusedOverridesAreReportedWithSource) {
  const std::string path = kData + "/sim.params.yaml";
  ParameterStore store("/sensor", load_parameter_file(path, "/sensor"));
  store.declare("rate", 10.0, "");
  store.declare("scene", "empty", "");
  const auto unused = store.unused_overrides();
  ASSERT_EQ(unused.size(), 1u);
  EXPECT_EQ(unused[0].name, "rat");
  const std::string message = message_of([&] { store.check_no_unused_overrides(); });
  EXPECT_TRUE(contains(message, "unknown parameter 'rat' for node /sensor (" + path +
                                    ":4); declared: rate, scene"))
      << message;
  EXPECT_TRUE(contains(message, "did you mean 'rate'?")) << message;
}

TEST(ParameterStore, EveryUnusedOverrideIsListed) {
  ParameterStore store("/sensor", {{"a", ParameterValue(1), "x.yaml:1"},
                                   {"b", ParameterValue(2), "command line"}});
  const std::string message = message_of([&] { store.check_no_unused_overrides(); });
  EXPECT_TRUE(contains(message, "'a'") && contains(message, "x.yaml:1")) << message;
  EXPECT_TRUE(contains(message, "'b'") && contains(message, "command line")) << message;
}

TEST(ParameterStore, WildcardOverridesAreNotRequiredToBeDeclared) {
  ParameterStore store("/sensor", {{"use_sim_time", ParameterValue(true), "x.yaml:3", true}});
  EXPECT_NO_THROW(store.check_no_unused_overrides());
  EXPECT_EQ(store.unused_overrides().size(), 1u);
}

TEST(ParameterStore, ConcurrentSetAndGet) {
  ParameterStore store("/sensor", {});
  store.declare("counter", 0, "");
  std::atomic<bool> failed{false};
  std::thread writer([&] {
    for (int i = 0; i < 2000; ++i) store.set("counter", i);
  });
  std::thread reader([&] {
    for (int i = 0; i < 2000; ++i) {
      if (store.get("counter").type() != ParameterType::Integer) failed = true;
    }
  });
  writer.join();
  reader.join();
  EXPECT_FALSE(failed);
  EXPECT_EQ(store.get("counter"), ParameterValue(1999));
}

}  // namespace
}  // namespace gpipm
